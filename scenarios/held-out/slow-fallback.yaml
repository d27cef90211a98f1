# Held-out motion model: the standard world, unplanned travel at 0.2 of v.
world: {width: 64, height: 64}
deliveries: 12
motion: {unplanned_speed_factor: 0.2}
