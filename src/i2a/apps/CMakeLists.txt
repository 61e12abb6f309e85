file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(i2a ${app_sources})
target_link_libraries(i2a PRIVATE i2a_all CLI11::CLI11)
set_target_properties(i2a PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
