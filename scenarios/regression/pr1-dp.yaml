# Regression scenario: tests/cli/regression_test.cpp pins its `courier run
# --json` output to pr1-dp.expected.json and its trace to pr1-dp.trace.jsonl,
# byte for byte (tools/update-golden): the DP monitor on a small standard
# world where it plans leg 3 on past pr1-cl's allotment (212 expansions
# against 165; simulated 170.9 s against pr1-cl's 199.3 s).
name: regression-pr1-dp
seed: 11
world: {width: 40, height: 40, obstacle_density: 0.2}
deliveries: 5
planning: {expansion_cost: 0.3}
scheduler: pr1-dp
