i2a_module(api DEPS i2a_script i2a_perception i2a_world)
if(TARGET i2a_api_tests)
  target_compile_definitions(i2a_api_tests PRIVATE I2A_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
