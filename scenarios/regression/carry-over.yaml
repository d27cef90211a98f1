# Regression scenario: Sched-1 with unused deliberation carried over to the
# next leg (planning.carry_over), pinned to carry-over.expected.json.
name: regression-carry-over
seed: 43
world: {width: 32, height: 24, obstacle_density: 0.2}
deliveries: 6
planning: {expansion_cost: 0.3, carry_over: true}
scheduler: pr1
