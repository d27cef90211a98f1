# Sched-2: improve a random initial tour by 2-opt before planning paths.
# The tour profile gives the expected optimal (open, Manhattan) tour length
# D*, lambda and the time of one exchange t0 (planning.exchange_cost is the
# same t0 and may be left out).
name: tour-improvement
seed: 5
world: {width: 64, height: 64, obstacle_density: 0.2}
deliveries: 12
planning:
  expansion_cost: 0.3
tour_profile:
  optimal_length: 190.0
  lambda: 0.2
  exchange_time: 0.5
scheduler: pr2
