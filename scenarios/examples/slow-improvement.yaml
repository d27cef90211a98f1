# Pr-III's regime: tour improvement is slow (50 s per 2-opt exchange, a slow
# processor or a costly distance oracle) against legs of about 100 s. pr2
# (Sched-2) keeps the robot at l_0 for every exchange it schedules; pr3 plans
# a prefix of the given tour and drives it while the processor improves the
# rest. `courier compare scenarios/examples/slow-improvement.yaml --trials 100
# --seed 1 --schedulers pr2,pr3`: pr3 is about 9% faster in simulation, the
# paired 95% interval below zero (scheduling/README.md, "Pr-III").
name: slow-improvement
seed: 1
world: {width: 64, height: 64, obstacle_density: 0.2}
deliveries: 20
planning:
  expansion_cost: 0.3
  exchange_cost: 50.0      # t0 of the calibrated default tour model
scheduler: pr3
