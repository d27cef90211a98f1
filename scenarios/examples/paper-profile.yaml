# The paper's one-slope profile instead of the calibrated convex one, with the
# figures our calibration measured for it (a, b, tau_pt = expansions per cell
# x expansion cost). Compare `courier run` on this file and on default.yaml:
# the one-slope model predicts a faster tour than the simulation delivers.
name: paper-profile
seed: 1
world: {width: 64, height: 64, obstacle_density: 0.2}
deliveries: 12
profile: {speed: 1.0, a: 1.044, b: 2.93, tau_pt: 0.942}
scheduler: pr1
