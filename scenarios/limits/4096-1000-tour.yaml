# Limits (issue 7): 4096-1000.yaml with a tour profile, for pr2 and pr3 (the
# calibrated default tour model covers only 4..16 locations).
#   optimal_length  D* = kappa sqrt(n W H) with n = 1,001 locations and
#                   kappa = 0.95, the calibrated kappa(16) = 0.945 (Manhattan
#                   2-opt tours; Beardwood-Halton-Hammersley's 0.7124 for
#                   Euclidean optimal tours, times 4/pi for Manhattan, plus
#                   about 5% for 2-opt): 0.95 * 129,592 = 123,000 cells.
#   lambda          the calibrated lambda(n) falls as about 4.7 / n
#                   (0.52 at n = 10, 0.29 at n = 16): 4.7 / 1001 = 0.0047.
#   exchange_time   the default exchange cost, 0.05 s (t0 is a scenario
#                   parameter; here it is kept as on standard worlds).
name: 4096-1000-tour
seed: 1
world:
  width: 4096
  height: 4096
  obstacle_density: 0.2
deliveries: 1000
tour_profile: {optimal_length: 123000, lambda: 0.0047, exchange_time: 0.05}
scheduler: pr2
