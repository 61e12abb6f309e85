file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(i2a ${app_sources})
# gperftools' tcmalloc takes malloc and free over for the whole process: an episode makes and
# frees thousands of small blocks (masks, crops, MuJoCo's model parsing), and glibc's allocator
# was 6% of a bench's samples (docs/architecture.md, "Memory"). Only the command links it:
# the Python module lives in Python's process, whose allocator is Python's business.
pkg_check_modules(TCMALLOC REQUIRED IMPORTED_TARGET libtcmalloc_minimal)
target_link_libraries(i2a PRIVATE i2a_all CLI11::CLI11 PkgConfig::TCMALLOC)
set_target_properties(i2a PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
