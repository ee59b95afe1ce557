# Demonstration statistics: what the modality-free reference policies take from the
# with-modality reference policy's episodes on training seeds (no suite evaluates them).
# Their defaults; each is also a --param. Written by (do not edit by hand):
#   omniumi demo-stats --seed 800000 --episodes 20 --out models/policies/demo_stats.yaml
# A test recomputes it (tests/tasks/demo_stats_test.cc); src/tasks/demo_stats.h says what
# each statistic measures. value: the median over the episodes; lo/hi: their range.
seed: 800000
episodes: 20
statistics:
  bottle_measured_squeeze_m:  # encoder width at the stall less the encoder width in the air (ref-no-grasp-force)
    from: {task: bottle_pick_place, policy: ref-grasp-force, episodes: 20}
    value: 0.000424755354
    lo: 1.01678277e-05
    hi: 0.000505577979
  bottle_command_squeeze_m:  # encoder width at the stall less the commanded width in the air (ref-demo-command)
    from: {task: bottle_pick_place, policy: ref-grasp-force, episodes: 20}
    value: 0.00354687655
    lo: 0.00313213963
    hi: 0.00362755812
  cup_release_opening_m:  # commanded width when the inner cup dropped less the start command (ref-no-tactile)
    from: {task: nested_cup_release, policy: ref-tactile, episodes: 20}
    value: 0.005425
    lo: 0.0045
    hi: 0.00575
  whiteboard_press_depth_m:  # TCP below its command on the fitted board while pressing, vertical (ref-no-wrench)
    from: {task: whiteboard_erase, policy: ref-wrench, episodes: 20}
    value: 0.00103548022
    lo: 0.000557297796
    hi: 0.00137176473
