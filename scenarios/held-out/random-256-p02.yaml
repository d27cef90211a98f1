# Held-out world: random 256 x 256 at density 0.2 (the standard density,
# 16 times the area), planned with `profile: auto` (the default here).
world: {width: 256, height: 256, obstacle_density: 0.2}
deliveries: 12
