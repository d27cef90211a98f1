# Regression scenario: tests/cli/regression_test.cpp pins its `courier run
# --json` output to pr1-cl.expected.json, byte for byte (tools/update-golden):
# the closed loop on a standard world, planning each leg by its expected use
# and re-solving at every arrival and slice end.
name: regression-pr1-cl
seed: 42
world: {width: 64, height: 64, obstacle_density: 0.2}
deliveries: 8
planning: {expansion_cost: 0.3}
scheduler: pr1-cl
