# CI's regression check: the paper suite's rows on a few seeds of their own (seeds 1000+), sized
# for 2 cores in a few minutes; of the learned policies, the with-modality checkpoints. .ci/run gates it against benchmarks/baselines/ci.json:
#   omniumi bench --suite ci --baseline benchmarks/baselines/ci.json
# After an intended change of a success rate: add --update-baseline and commit the file.
name: ci
description: the paper's rows on a few seeds, for the CI regression gate
seed: 1000
episodes: 6
rows:
  - task: bottle_pick_place
    policies: [ref-grasp-force, ref-no-grasp-force, models/policies/bottle_pick_place-with]
  - task: nested_cup_release
    policies: [ref-tactile, ref-no-tactile, models/policies/nested_cup_release-with]
  - task: whiteboard_erase
    policies: [ref-wrench, ref-no-wrench, models/policies/whiteboard_erase-with]
    episodes: 3
# The gaps the paper suite shows (50 seeds a row: 50/50 over 0/50 for the bottle and the
# whiteboard): CI fails when a change makes one vanish here, as well as on a regression of a row.
# The cups show none since ref-no-tactile's opening comes from demonstrations in the quantity it
# commands (47/50 against 50/50; README "Demonstration statistics"), so none is gated.
gaps:
  - {better: bottle_pick_place/ref-grasp-force, than: bottle_pick_place/ref-no-grasp-force}
  - {better: whiteboard_erase/ref-wrench, than: whiteboard_erase/ref-no-wrench}
