# Held-out world for auto calibration (README, "Predictions on other worlds"):
# random 128 x 128 at density 0.3, planned with `profile: auto` (the default here).
world: {width: 128, height: 128, obstacle_density: 0.3}
deliveries: 12
