# The Python package `courier`: courier/ (its Python half: signatures,
# docstrings, the .pyi stub) and the extension courier._courier (pybind11),
# built when Debian's pybind11-dev (and a Python 3 with its headers) is found;
# tools/setup installs it, with python3-numpy, python3-pytest and
# python3-matplotlib for the tests and the example. The extension links the
# static libraries (position-independent, see the top-level CMakeLists.txt);
# the package lands in BUILD/python/courier/, so that
#   PYTHONPATH=build/release/python python3 -c 'import courier'
# works; `cmake --install` puts it in COURIER_PYTHON_INSTALL_DIR, and
# `pip install .` (pyproject.toml, tools/python/build_backend.py) builds the
# target courier_python and installs the same package.
#
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python 3 interpreter")
endif()
if(NOT COURIER_PYTHON)
  message(STATUS "courier: the Python module is not built (COURIER_PYTHON=OFF)")
  return()
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT (Python3_Development.Module_FOUND AND pybind11_FOUND))
  message(STATUS "courier: no pybind11 or Python headers; the Python module is not built "
                 "(apt-get install pybind11-dev python3-dev)")
  return()
endif()

set(package_files __init__.py __init__.pyi py.typed)
foreach(file IN LISTS package_files)
  configure_file(courier/${file} ${PROJECT_BINARY_DIR}/python/courier/${file} COPYONLY)
endforeach()
pybind11_add_module(courier_python MODULE courier_module.cpp)
target_link_libraries(courier_python PRIVATE courier::cli)
courier_warnings(courier_python)
set_target_properties(courier_python PROPERTIES OUTPUT_NAME _courier
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/courier)

set(COURIER_PYTHON_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages
  CACHE PATH "Where cmake --install puts the Python package")
install(TARGETS courier_python LIBRARY DESTINATION ${COURIER_PYTHON_INSTALL_DIR}/courier)
list(TRANSFORM package_files PREPEND courier/)
install(FILES ${package_files} DESTINATION ${COURIER_PYTHON_INSTALL_DIR}/courier)
