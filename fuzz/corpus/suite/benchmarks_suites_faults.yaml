# Success against the F/T fault rate (#20): each task's reference policy with its modality while
# the simulated F/T injects faults of every kind (dropout, NaN/Inf, saturation, a stuck reading,
# bias jumps; mean length 0.05 s) at 0, 0.1, 0.5 and 2 events per second. The hardware-shared
# monitor flags each; a wrench unusable for 0.1 s (dropout, NaN/Inf, stuck) stops the episode
# as device_fault (models/sensors/default.yaml ft.monitor). The README's fault-rate table is this
# suite's summary:
#   omniumi bench --suite faults
# Episode k of every row runs seed `seed + k` (seeds 3000..; disjoint from the paper suite's).
name: faults
description: success of each task's with-modality policy against the injected F/T fault rate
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
