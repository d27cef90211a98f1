# tools/: everything above sim/, in layers, lowest first. Each folder is one
# CMake target and includes only the folders listed before it (README.md,
# "Architecture"; tests/layering/check_layers.py checks it):
#   io           capped reads, atomic writes, JSON            -> sim
#   scenario     YAML reader, scenarios, profiles, TSPLIB    -> io
#   runs         scenario -> schedule -> execution, reports  -> scenario
#   experiments  batches, estimates, calibration, comparison -> runs
#   cli          the commands, the app, the stepper          -> experiments
# soak/, benchmarks/ and gdb/ sit beside them.
find_package(Threads REQUIRED)
add_subdirectory(io)
add_subdirectory(scenario)
add_subdirectory(runs)
add_subdirectory(experiments)
add_subdirectory(cli)
add_subdirectory(soak)
add_subdirectory(examples)
add_subdirectory(python)
# Install rules and the CMake package (find_package(courier)).
add_subdirectory(package)
