# Held-out world: a game map (Dragon Age: Origins den312d, Moving AI; tests/data).
world: {map: ../../tests/data/movingai/dao/den312d.map}
deliveries: 12
