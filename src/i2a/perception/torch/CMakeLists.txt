# The libtorch layer of the CLIP and SAM backends: models.cc, the one translation unit that
# includes libtorch, behind the plain header models.h. It is a shared module that loader.cc opens
# (dlopen) when a sam or clip backend first loads a model, so that a process using the classic
# backends never maps libtorch and the 250 libraries it needs. Built only when libtorch is found.
add_library(i2a_torch_models MODULE models.cc)
target_include_directories(i2a_torch_models PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(i2a_torch_models PRIVATE ${TORCH_LIBRARIES})
target_compile_options(i2a_torch_models PRIVATE ${TORCH_CXX_FLAGS})
set_target_properties(i2a_torch_models PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

add_library(i2a_perception_torch STATIC loader.cc)
target_include_directories(i2a_perception_torch PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(i2a_perception_torch PUBLIC i2a_core PRIVATE ${CMAKE_DL_LIBS})
target_compile_definitions(i2a_perception_torch PRIVATE
  I2A_TORCH_MODULE="$<TARGET_FILE:i2a_torch_models>")
# whatever links the loader gets the module built with it
add_dependencies(i2a_perception_torch i2a_torch_models)

# tests against reference.py, which builds tiny models and the Python reference outputs in the
# system python3 (Debian's python3-torch installs there; a python3 earlier on PATH may lack it)
set(I2A_TORCH_REFERENCE_DIR ${CMAKE_CURRENT_BINARY_DIR}/reference CACHE INTERNAL "")
add_executable(i2a_perception_torch_tests backends_test.cc)
target_link_libraries(i2a_perception_torch_tests PRIVATE i2a_perception GTest::gtest GTest::gtest_main)
target_compile_definitions(i2a_perception_torch_tests PRIVATE
  I2A_SYSTEM_PYTHON="/usr/bin/python3"
  I2A_TORCH_REFERENCE="${CMAKE_CURRENT_SOURCE_DIR}/reference.py"
  I2A_TORCH_REFERENCE_DIR="${I2A_TORCH_REFERENCE_DIR}")
add_test(NAME torch_reference
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/reference.py ${I2A_TORCH_REFERENCE_DIR})
set_tests_properties(torch_reference PROPERTIES FIXTURES_SETUP torch_reference TIMEOUT 300)
gtest_discover_tests(i2a_perception_torch_tests DISCOVERY_TIMEOUT 60
  PROPERTIES ${I2A_TEST_PROPERTIES} FIXTURES_REQUIRED torch_reference)
