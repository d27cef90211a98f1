# A Moving AI map (Dragon Age: Origins "arena", 49 x 49) with eight random
# deliveries, planned by Sched-1 with the calibrated default profile. The
# profile was calibrated on random standard worlds, so on this map expect a
# larger prediction error than on standard worlds.
name: arena
seed: 7
world:
  map: ../maps/arena.map
robot:
  speed: 1.0
deliveries: 8
scheduler: pr1
