world: {width: 2, height: 2, obstacle_density: 0}
deliveries: 4
