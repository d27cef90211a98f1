# A small world with given cells: the robot at the top left delivers to three
# corners of a 16 x 12 random world. Cells are [x, y], x the column, y the row.
name: corridor
seed: 6
world:
  width: 16
  height: 12
  obstacle_density: 0.15
robot:
  start: [0, 0]
  speed: 2.0
deliveries: [[15, 0], [15, 11], [0, 11]]
planning:
  expansion_cost: 0.15
scheduler: pr1
