# The paper's three task tables (Sec. 4.3): each task's reference policy with its modality and
# the one without it, then the learned diffusion policies trained with and without it
# (models/policies, scripts/learn study), 50 episodes each under the task's default
# randomisation.
#   omniumi bench --suite paper          (scripts/bench runs it and prints the tables)
# Episode k of every row runs seed `seed + k`: the policies meet the same randomisations.
name: paper
description: bottle pick-and-place (grasp force), whiteboard erasing (wrench), nested cups (tactile)
seed: 0
episodes: 50
rows:
  - task: bottle_pick_place
    policy: ref-grasp-force
    min_success: 0.9
  - task: bottle_pick_place
    policy: ref-no-grasp-force
  - task: whiteboard_erase
    policy: ref-wrench
    min_success: 0.9
  - task: whiteboard_erase
    policy: ref-no-wrench
  - task: nested_cup_release
    policy: ref-tactile
    min_success: 0.9
  - task: nested_cup_release
    policy: ref-no-tactile
  - task: bottle_pick_place
    policy: models/policies/bottle_pick_place-with
    min_success: 0.9
  - task: bottle_pick_place
    policy: models/policies/bottle_pick_place-without
  - task: whiteboard_erase
    policy: models/policies/whiteboard_erase-with
    min_success: 0.9
  - task: whiteboard_erase
    policy: models/policies/whiteboard_erase-without
  - task: nested_cup_release
    policy: models/policies/nested_cup_release-with
    min_success: 0.9
  - task: nested_cup_release
    policy: models/policies/nested_cup_release-without
  # The strongest modality-free baselines (#18): what an engineer without the sensor would field
  # first, each labelled with what it reads (ref-demo-command: the demonstrations' commanded width,
  # models/policies/demo_stats.yaml).
  - task: bottle_pick_place
    policies: [ref-stall-hold, ref-full-close, ref-demo-command]
    label: encoder
  - task: whiteboard_erase
    policy: ref-ff-force
    label: no F/T
  - task: nested_cup_release
    policy: ref-force-release
    label: motor current
  - task: nested_cup_release
    policy: ref-width-release
    label: encoder
  # The modality-free policies with their one constant chosen on training seeds 800000+ (never an
  # evaluation seed): the midpoint of the longest run of tested values at the best training
  # success, which each sweep's sweep.md prints ("Best for ...: midpoint ...").
  # (run on the ci suite, whose one row of each policy is unlabelled; here the sweep would also
  # make the labelled row's points, a second curve of the same counts)
  #   omniumi bench --suite ci --only nested_cup_release/ref-no-tactile --seed 800000 \
  #     --episodes 20 --sweep opening_m=0.003,0.0035,...,0.0065,0.007,0.008,0.009,0.01,0.012,0.015,0.02
  #   -> "Best for ref-no-tactile: 100 % from 0.006 to 0.02 (9 values); midpoint 0.013"
  #      (55 % at 5 mm, 95 % at 5.5; rerun 2026-12-22, the same counts as when it was chosen)
  #   omniumi bench --suite ci --only whiteboard_erase/ref-no-wrench --seed 800000 \
  #     --episodes 10 --sweep press_depth_m=0.0013,0.003,0.005,0.007,0.009,0.012,0.015,0.02
  #   -> "Best for ref-no-wrench: 100 % from 0.005 to 0.012 (4 values); midpoint 0.0085"
  #      (50 % at 3 mm, 90 % at 15, 0 % at 20)
  - task: nested_cup_release
    policy: ref-no-tactile
    label: opening from training seeds
    params: {opening_m: 0.013}
  - task: whiteboard_erase
    policy: ref-no-wrench
    label: depth from training seeds
    params: {press_depth_m: 0.0085}
# The ablation gaps as the paper states them that this suite shows: each fails the run when it
# no longer does (the lower end of the 95 % interval of the difference above 0). The cups' is not
# gated: with its opening from the demonstrations in the quantity it commands, ref-no-tactile
# releases 47/50 (README "Demonstration statistics"). The learned pairs are not gated: their
# study (docs/learning.md) shows no gap.
gaps:
  - {better: bottle_pick_place/ref-grasp-force, than: bottle_pick_place/ref-no-grasp-force}
  - {better: whiteboard_erase/ref-wrench, than: whiteboard_erase/ref-no-wrench}
