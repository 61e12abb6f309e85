# giflib writes the episode's animation
find_path(GIF_INCLUDE_DIR gif_lib.h REQUIRED)
find_library(GIF_LIBRARY gif REQUIRED)
i2a_module(trace DEPS i2a_agent ${GIF_LIBRARY})
target_include_directories(i2a_trace PRIVATE ${GIF_INCLUDE_DIR})
# the trace tests run the browser test's wrong program from the source tree
target_compile_definitions(i2a_trace_tests PRIVATE I2A_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
