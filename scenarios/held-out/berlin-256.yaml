# Held-out world: a city street map (Moving AI Berlin_0_256; tests/data).
world: {map: ../../tests/data/movingai/street/Berlin_0_256.map}
deliveries: 12
