# Held-out world: a maze (Moving AI maze512-32-9, 512 x 512, corridors 32
# wide; tests/data), where a leg's true distance is about 4 times its
# Manhattan distance.
world: {map: ../../tests/data/movingai/maze/maze512-32-9.map}
deliveries: 12
