# Held-out world: rooms joined by doors (Moving AI room map 32room_000,
# 512 x 512, 32 x 32 rooms; tests/data).
world: {map: ../../tests/data/movingai/room/32room_000.map}
deliveries: 12
