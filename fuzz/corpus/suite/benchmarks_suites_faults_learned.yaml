# The learned with-modality policies against injected device faults (#20): the reference
# policies ride through every link and camera fault (the faults suite), so these rows ask the
# same of policies that read their modalities every period. Each fault kind at one rate: gripper
# motor 5 and 20 events/s, hub bursts 5/s, camera drops 5/s, F/T 0.5/s (the faults suite's
# settings). The whiteboard's learned policy is left out: its episodes are the slowest and it
# did not learn to wipe (README "Training a policy on the twin's demonstrations"). The README's
# table is this suite's summary:
#   omniumi bench --suite faults_learned
# Episode k of every row runs seed `seed + k` (3000.., the faults suite's seeds).
name: faults_learned
description: the learned with-modality policies (bottle, cup) against injected device faults
seed: 3000
episodes: 10
rows:
  - {task: bottle_pick_place, policy: models/policies/bottle_pick_place-with, label: clean, params: {}}
  - {task: bottle_pick_place, policy: models/policies/bottle_pick_place-with, label: gr5, params: {gripper_fault_rate_hz: 5}}
  - {task: bottle_pick_place, policy: models/policies/bottle_pick_place-with, label: gr20, params: {gripper_fault_rate_hz: 20}}
  - {task: bottle_pick_place, policy: models/policies/bottle_pick_place-with, label: hb5, params: {hub_burst_rate_hz: 5}}
  - {task: bottle_pick_place, policy: models/policies/bottle_pick_place-with, label: cd5, params: {camera_drop_rate_hz: 5}}
  - {task: bottle_pick_place, policy: models/policies/bottle_pick_place-with, label: ft0p5, params: {ft_fault_rate_hz: 0.5}}
  - {task: nested_cup_release, policy: models/policies/nested_cup_release-with, label: clean, params: {}}
  - {task: nested_cup_release, policy: models/policies/nested_cup_release-with, label: gr5, params: {gripper_fault_rate_hz: 5}}
  - {task: nested_cup_release, policy: models/policies/nested_cup_release-with, label: gr20, params: {gripper_fault_rate_hz: 20}}
  - {task: nested_cup_release, policy: models/policies/nested_cup_release-with, label: hb5, params: {hub_burst_rate_hz: 5}}
  - {task: nested_cup_release, policy: models/policies/nested_cup_release-with, label: cd5, params: {camera_drop_rate_hz: 5}}
  - {task: nested_cup_release, policy: models/policies/nested_cup_release-with, label: ft0p5, params: {ft_fault_rate_hz: 0.5}}
