# Regression scenario on a Moving AI map, pinned to arena.expected.json; its
# trace is pinned too (arena.trace.jsonl).
name: regression-arena
seed: 44
world: {map: ../maps/arena.map}
deliveries: 4
scheduler: pr1
