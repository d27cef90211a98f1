# Held-out world: a synthetic MAPF-style warehouse, 161 x 63, shelf blocks of
# 10 x 2 cells in rows with aisles between (scenarios/maps/README.md says how
# it is drawn; like Moving AI's warehouse-10-20-10-2-1, not that file).
world: {map: ../maps/warehouse-synthetic-161x63.map}
deliveries: 12
