# An abstract scenario (no grid) for `courier plan`: docs/contracts.md's worked
# example. Sched-1 predicts completion at 26.0.
scheduler: pr1
profile: {speed: 1.0, a: 1.0, b: 3.0, tau_pt: 0.5}
legs: [10, 4, 7]
