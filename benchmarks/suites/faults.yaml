# Success against the device fault rate (#20): each task's reference policy with its modality
# while a simulated device injects faults. F/T rows (ft*): the F/T injects faults of every kind (dropout, NaN/Inf, saturation, a stuck reading,
# bias jumps; mean length 0.05 s) at 0, 0.1, 0.5 and 2 events per second. The hardware-shared
# monitor flags each; a wrench unusable for 0.1 s (dropout, NaN/Inf, stuck) stops the episode
# as device_fault (models/sensors/default.yaml ft.monitor). Gripper rows (gr*): the gripper motor
# injects encoder glitches (1 rad of false counts) and current spikes (2 A), mean length 0.01 s,
# at 1, 5 and 20 events per second; the hardware-shared gripper monitor drops each flagged
# reading, and encoder or current unusable for 0.1 s stops the episode (gripper.monitor).
# Link rows: the tracker loses tracking (tl1: 1 loss per second, mean 0.2 s) or the hub stalls in
# latency bursts (hb1, hb5: 1 or 5 bursts per second, 0.05 s long, 0.05 s extra delay) or
# drops half of all samples (hd0p5: each sample of each link with probability 0.5); the
# hub's freshness check flags the stale modality and the frame holds its newest sample. Camera
# rows (cd1, cd5: 1 or 5 drop events per second, mean 0.2 s, no frame delivered): the bottle and
# the whiteboard, whose reference policies read the depth camera (to find the bottle, the eraser
# and the board); the cup's reads no camera.
# The README's fault-rate tables are this suite's summary:
#   omniumi bench --suite faults
# Episode k of every row runs seed `seed + k` (seeds 3000..; disjoint from the paper suite's).
name: faults
description: success of each task's with-modality policy against the injected F/T and gripper fault rates
seed: 3000
episodes: 10
rows:
  - {task: bottle_pick_place, policy: ref-grasp-force, label: ft0, params: {ft_fault_rate_hz: 0}}
  - {task: bottle_pick_place, policy: ref-grasp-force, label: ft0p1, params: {ft_fault_rate_hz: 0.1}}
  - {task: bottle_pick_place, policy: ref-grasp-force, label: ft0p5, params: {ft_fault_rate_hz: 0.5}}
  - {task: bottle_pick_place, policy: ref-grasp-force, label: ft2, params: {ft_fault_rate_hz: 2}}
  - {task: whiteboard_erase, policy: ref-wrench, label: ft0, params: {ft_fault_rate_hz: 0}}
  - {task: whiteboard_erase, policy: ref-wrench, label: ft0p1, params: {ft_fault_rate_hz: 0.1}}
  - {task: whiteboard_erase, policy: ref-wrench, label: ft0p5, params: {ft_fault_rate_hz: 0.5}}
  - {task: whiteboard_erase, policy: ref-wrench, label: ft2, params: {ft_fault_rate_hz: 2}}
  - {task: nested_cup_release, policy: ref-tactile, label: ft0, params: {ft_fault_rate_hz: 0}}
  - {task: nested_cup_release, policy: ref-tactile, label: ft0p1, params: {ft_fault_rate_hz: 0.1}}
  - {task: nested_cup_release, policy: ref-tactile, label: ft0p5, params: {ft_fault_rate_hz: 0.5}}
  - {task: nested_cup_release, policy: ref-tactile, label: ft2, params: {ft_fault_rate_hz: 2}}
  - {task: bottle_pick_place, policy: ref-grasp-force, label: gr1, params: {gripper_fault_rate_hz: 1}}
  - {task: bottle_pick_place, policy: ref-grasp-force, label: gr5, params: {gripper_fault_rate_hz: 5}}
  - {task: bottle_pick_place, policy: ref-grasp-force, label: gr20, params: {gripper_fault_rate_hz: 20}}
  - {task: whiteboard_erase, policy: ref-wrench, label: gr1, params: {gripper_fault_rate_hz: 1}}
  - {task: whiteboard_erase, policy: ref-wrench, label: gr5, params: {gripper_fault_rate_hz: 5}}
  - {task: whiteboard_erase, policy: ref-wrench, label: gr20, params: {gripper_fault_rate_hz: 20}}
  - {task: nested_cup_release, policy: ref-tactile, label: gr1, params: {gripper_fault_rate_hz: 1}}
  - {task: nested_cup_release, policy: ref-tactile, label: gr5, params: {gripper_fault_rate_hz: 5}}
  - {task: nested_cup_release, policy: ref-tactile, label: gr20, params: {gripper_fault_rate_hz: 20}}
  - {task: bottle_pick_place, policy: ref-grasp-force, label: tl1, params: {tracker_loss_rate_hz: 1}}
  - {task: bottle_pick_place, policy: ref-grasp-force, label: hb1, params: {hub_burst_rate_hz: 1}}
  - {task: bottle_pick_place, policy: ref-grasp-force, label: hb5, params: {hub_burst_rate_hz: 5}}
  - {task: whiteboard_erase, policy: ref-wrench, label: tl1, params: {tracker_loss_rate_hz: 1}}
  - {task: whiteboard_erase, policy: ref-wrench, label: hb1, params: {hub_burst_rate_hz: 1}}
  - {task: whiteboard_erase, policy: ref-wrench, label: hb5, params: {hub_burst_rate_hz: 5}}
  - {task: nested_cup_release, policy: ref-tactile, label: tl1, params: {tracker_loss_rate_hz: 1}}
  - {task: nested_cup_release, policy: ref-tactile, label: hb1, params: {hub_burst_rate_hz: 1}}
  - {task: nested_cup_release, policy: ref-tactile, label: hb5, params: {hub_burst_rate_hz: 5}}
  - {task: bottle_pick_place, policy: ref-grasp-force, label: cd1, params: {camera_drop_rate_hz: 1}}
  - {task: bottle_pick_place, policy: ref-grasp-force, label: cd5, params: {camera_drop_rate_hz: 5}}
  - {task: whiteboard_erase, policy: ref-wrench, label: cd1, params: {camera_drop_rate_hz: 1}}
  - {task: whiteboard_erase, policy: ref-wrench, label: cd5, params: {camera_drop_rate_hz: 5}}
  - {task: bottle_pick_place, policy: ref-grasp-force, label: hd0p5, params: {hub_drop_probability: 0.5}}
  - {task: whiteboard_erase, policy: ref-wrench, label: hd0p5, params: {hub_drop_probability: 0.5}}
  - {task: nested_cup_release, policy: ref-tactile, label: hd0p5, params: {hub_drop_probability: 0.5}}
