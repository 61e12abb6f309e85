# The instruct2act Python package: the extension module _core (pybind11, Debian's pybind11-dev)
# linked from the module libraries, and the pure-Python files beside it, all in
# build/python/instruct2act/ (PYTHONPATH=build/python). Not part of `all`: `make python` (and
# `make test`) build the target i2a_python, so `make demo` needs no Python.
# the system python3, which has Debian's numpy and pytest (a python3 earlier on PATH may not)
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "pybind11 or the Python headers not found: the Python package is left out")
  return()
endif()

set(I2A_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/instruct2act)
file(GLOB python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
pybind11_add_module(i2a_python_core MODULE ${python_sources})
target_link_libraries(i2a_python_core PRIVATE i2a_bench i2a_trace)
set_target_properties(i2a_python_core PROPERTIES OUTPUT_NAME _core EXCLUDE_FROM_ALL ON
                      LIBRARY_OUTPUT_DIRECTORY ${I2A_PYTHON_DIR})

# the pure-Python files, copied on every build so that an edit is picked up
file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/instruct2act/*.py)
set(copied "")
foreach(f ${package_files})
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${I2A_PYTHON_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${I2A_PYTHON_DIR}/${name}
                     DEPENDS ${f})
  list(APPEND copied ${I2A_PYTHON_DIR}/${name})
endforeach()
add_custom_target(i2a_python DEPENDS ${copied})
# the tests compare records with the command line's
add_dependencies(i2a_python i2a_python_core i2a)

# the pytest files, one CTest test each, so that ctest's summary counts them; their environment:
# the package from this build, the i2a binary the records are compared with, the build folder
# that `pip install ./python` reuses, and scratch files under the build tree
set(python_test_env PYTHONPATH=${PROJECT_BINARY_DIR}/python I2A_BINARY=${PROJECT_BINARY_DIR}/i2a
    I2A_BUILD_DIR=${PROJECT_BINARY_DIR} TEST_TMPDIR=${I2A_TEST_TMPDIR})
file(GLOB python_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/python/test_*.py)
foreach(t ${python_tests})
  get_filename_component(name ${t} NAME_WE)
  add_test(NAME python_${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python_${name} PROPERTIES TIMEOUT 600 ENVIRONMENT "${python_test_env}")
endforeach()
