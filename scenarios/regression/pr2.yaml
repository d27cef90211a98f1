# Regression scenario: tests/cli/regression_test.cpp pins its `courier run
# --json` output to pr2.expected.json, byte for byte (tools/update-golden).
name: regression-pr2
seed: 42
world: {width: 32, height: 24, obstacle_density: 0.2}
deliveries: 6
planning: {expansion_cost: 0.3}
tour_profile: {optimal_length: 70.0, lambda: 0.2, exchange_time: 0.5}
scheduler: pr2
