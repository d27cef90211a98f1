# Path-planning profile calibrated by `courier calibrate` (do not edit by hand).
# Expected travel seconds per cell y against deliberation seconds per cell x:
# the lower convex hull of the pooled sum(T_i) / sum(d_i) over 12000 legs.
profile:
  breakpoints:
    - [0, 2.9296665741059296]
    - [0.075, 2.6675145041026456]
    - [0.15, 2.415003704535805]
    - [0.22499999999999998, 2.216707201210207]
    - [0.3, 2.0510321003373675]
    - [0.44999999999999996, 1.8619231261775842]
    - [0.6, 1.745311948118995]
    - [0.75, 1.635112526075027]
    - [0.8999999999999999, 1.52638209718783]
    - [1.2, 1.3683235154352278]
    - [1.5, 1.2496754915438137]
    - [1.7999999999999998, 1.1767800036298346]
    - [2.4, 1.113567898306258]
    - [3, 1.0852335875304542]
    - [3.5999999999999996, 1.0678724539299276]
    - [4.8, 1.052202766435636]
    - [6, 1.0453479277285906]
    - [7.199999999999999, 1.044245777643576]
    - [9.6, 1.0438621884853985]
calibration:
  world: {width: 64, height: 64, obstacle_density: 0.2}
  legs: 12000
  seed: 1
  expansion_cost: 0.3
  speed: 1
  motion: {unplanned_speed_factor: 0.4465, wall_following_speed_factor: 1}
  paper_form: {a: 1.0438621884853985, b: 2.9296665741059296, tau_pt: 0.9422678709857918, speed: 1}
  expansions_per_cell: 3.1408929032859727
  expansions_per_cell_cv: 0.5583394686526393
  fallback_length_ratio: 1.3080961253383019
