# The Python package (tools/python) under pytest: results equal the CLI's,
# byte for byte where it prints them; errors and their causes; columns with
# and without NumPy; the stub against the module; Python schedulers, open and
# closed loop, in run, plan and compare; the examples. tools/test runs the
# same tests again against the package pip installs in a fresh venv.
if(COURIER_SANITIZE)
  # An instrumented module needs the sanitizer runtimes preloaded into an
  # uninstrumented interpreter; the Release pass runs the suite, and the
  # sanitized build does not register it (tools/test counts one test fewer).
  message(STATUS "courier: python_test runs in builds without COURIER_SANITIZE")
  return()
endif()
if(NOT TARGET courier_python)
  courier_skipped_test(python_test
    "the Python module was not built (needs pybind11: apt-get install pybind11-dev python3-pybind11, and COURIER_PYTHON=ON)")
  return()
endif()
set(python_env
  PYTHONPATH=${PROJECT_BINARY_DIR}/python
  COURIER_BINARY=$<TARGET_FILE:courier>
  COURIER_SOURCE_DIR=${PROJECT_SOURCE_DIR}
  MPLBACKEND=Agg)
add_test(NAME python_test COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
  ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python_test PROPERTIES ENVIRONMENT "${python_env}" TIMEOUT 600)
courier_hermetic(python_test)
