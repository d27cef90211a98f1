# The regime where planning does not pay for itself: an expansion costs 2 s,
# so the profile's first slope c is about 0.5 < 1. Sched-1 then never waits:
# it plans leg 1 not at all and later legs only while the robot travels.
name: expensive-planning
seed: 11
world: {width: 64, height: 64, obstacle_density: 0.2}
deliveries: 12
planning:
  expansion_cost: 2.0
scheduler: pr1
