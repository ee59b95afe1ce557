# A small suite for the runner's tests: the cheapest task, both policies, 2 episodes each.
name: cups_small
seed: 7
episodes: 2
rows:
  - task: nested_cup_release
    policies: [ref-tactile, ref-no-tactile]
