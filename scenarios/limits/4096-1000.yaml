# Limits (issue 7): the largest world we promise to run -- 4096 x 4096 cells,
# each blocked with probability 0.2 -- with 1,000 deliveries in random order.
# Run every scheduler with --scheduler; pr2 and pr3 need a tour profile (the
# calibrated default tour model covers 4..30 locations): see
# 4096-1000-tour.yaml.
name: 4096-1000
seed: 1
world:
  width: 4096
  height: 4096
  obstacle_density: 0.2
deliveries: 1000
scheduler: pr1
