# A suite with every row form a sweep and a gap take (a seed of the suite fuzzer, and loadable:
# Sweep.* tests the same forms): a task key and a gains key swept, a ceiling, gaps.
name: sweep_gaps
seed: 800000
episodes: 2
rows:
  - task: nested_cup_release
    policies: [ref-tactile, ref-no-tactile]
    sweep: {wall_stiffness_max: [400, 1000], gains.bilateral.kp: [0.4, 0.6]}
  - task: nested_cup_release
    policy: ref-no-tactile
    label: wide
    params: {opening_m: 0.013}
    max_success: 1.0
  - task: bottle_pick_place
    policy: ref-grasp-force
    params: {gains.virtual_target.k_max: 2500}
    min_success: 0.5
    max_success: 1.0
gaps:
  - {better: "nested_cup_release/ref-tactile[wall_stiffness_max=400 gains.bilateral.kp=0.4]",
     than: "nested_cup_release/ref-no-tactile[wall_stiffness_max=400 gains.bilateral.kp=0.4]",
     by: 0.1}
  - {better: "nested_cup_release/ref-no-tactile[wide]", than: "nested_cup_release/ref-no-tactile[wall_stiffness_max=1000 gains.bilateral.kp=0.6]"}
