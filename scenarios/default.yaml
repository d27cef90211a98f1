# The default scenario (tools/run with no argument): a standard world as in
# the paper -- 64 x 64 cells, each blocked with probability 0.2 -- and a dozen
# deliveries in random order.
name: default
seed: 1
world:
  width: 64
  height: 64
  obstacle_density: 0.2
robot:
  speed: 1.0
deliveries: 12
scheduler: pr1
