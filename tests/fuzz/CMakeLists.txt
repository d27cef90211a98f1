# Replays the fuzzers' regressions and seed corpus through the same entry
# functions (fuzz/entries.cpp), with whatever compiler CI uses.
courier_test(fuzz_regression_test courier::scenario)
target_sources(fuzz_regression_test PRIVATE ${PROJECT_SOURCE_DIR}/fuzz/entries.cpp)
