cmake_minimum_required(VERSION 3.25)
project(instruct2act VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
# every module's static library is linked into the Python extension module too, a shared object
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
option(I2A_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

# Debian's mujocoConfig.cmake names a qhull include folder that no package installs, so the
# library and headers are found directly
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
# only core and imgproc: Debian's imgcodecs and videoio link GDAL, Qt, GStreamer and FFmpeg, and
# PNG, the one image format the project reads and writes, goes through libpng (core/image.cc)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
find_package(PNG REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
# cpp-httplib (HTTP client and server) ships a compiled library found through pkg-config;
# OpenSSL gives SHA-256 for replay keys
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(OpenSSL REQUIRED)
# ICU (Unicode classes and case mapping) and zlib for CLIP's tokenizer and its gzip vocabulary
find_package(ICU REQUIRED COMPONENTS uc)
find_package(ZLIB REQUIRED)
# libtorch (Debian's libtorch-dev) runs the sam and clip backends; without it the build leaves
# them out and names them in its errors
find_package(Torch QUIET)
if(Torch_FOUND)
  message(STATUS "libtorch found: the sam and clip perception backends are built")
else()
  message(STATUS "libtorch not found: the sam and clip perception backends are left out")
endif()

enable_testing()
include(GoogleTest)
# Every test's temporary files go under the build tree (GoogleTest's TempDir() reads
# TEST_TMPDIR), so two builds testing at once on one machine never share a file.
set(I2A_TEST_TMPDIR ${CMAKE_BINARY_DIR}/test-tmp)
file(MAKE_DIRECTORY ${I2A_TEST_TMPDIR})
set(I2A_TEST_PROPERTIES TIMEOUT 600 ENVIRONMENT TEST_TMPDIR=${I2A_TEST_TMPDIR})

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# i2a_module(NAME DEPS ...): one static library per folder under src/i2a/, built from every .cc
# that is not a test, a benchmark or a fuzz target; NAME_test.cc files form the module's test
# binary, NAME_benchmark.cc files join the shared benchmark binary.
set(I2A_BENCHMARK_SOURCES "" CACHE INTERNAL "")
set(I2A_MODULES "" CACHE INTERNAL "")
function(i2a_module name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB all_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
  set(lib_sources "")
  set(test_sources "")
  set(bench_sources "")
  foreach(src ${all_sources})
    if(src MATCHES "_test\\.cc$")
      list(APPEND test_sources ${src})
    elseif(src MATCHES "_benchmark\\.cc$")
      list(APPEND bench_sources ${src})
    elseif(src MATCHES "_fuzz\\.cc$")
    else()
      list(APPEND lib_sources ${src})
    endif()
  endforeach()
  add_library(i2a_${name} STATIC ${lib_sources})
  target_include_directories(i2a_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(i2a_${name} PUBLIC ${ARG_DEPS})
  set(I2A_MODULES ${I2A_MODULES} i2a_${name} CACHE INTERNAL "")
  if(test_sources)
    add_executable(i2a_${name}_tests ${test_sources})
    target_link_libraries(i2a_${name}_tests PRIVATE i2a_${name} GTest::gtest GTest::gmock GTest::gtest_main)
    gtest_discover_tests(i2a_${name}_tests DISCOVERY_TIMEOUT 60 PROPERTIES ${I2A_TEST_PROPERTIES})
  endif()
  foreach(b ${bench_sources})
    set(I2A_BENCHMARK_SOURCES ${I2A_BENCHMARK_SOURCES} ${b} CACHE INTERNAL "")
  endforeach()
endfunction()

# modules in dependency order (each depends only on those above it)
foreach(m core assets world tasks script perception api llm speech agent bench trace web)
  if(EXISTS ${PROJECT_SOURCE_DIR}/src/i2a/${m}/CMakeLists.txt)
    add_subdirectory(src/i2a/${m})
  endif()
endforeach()

# libi2a: every module in one library for users of the project
add_library(i2a_all INTERFACE)
target_link_libraries(i2a_all INTERFACE ${I2A_MODULES})

add_subdirectory(src/i2a/apps)

if(I2A_BENCHMARK_SOURCES)
  add_executable(i2a_benchmarks ${I2A_BENCHMARK_SOURCES})
  target_link_libraries(i2a_benchmarks PRIVATE i2a_all benchmark::benchmark benchmark::benchmark_main)
  # benchmarks that run corpus programs read them from the source tree
  target_compile_definitions(i2a_benchmarks PRIVATE I2A_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# libFuzzer targets (make fuzz): the interpreter and what it links, with sanitizers that abort on
# the first report so that libFuzzer records it
if(I2A_FUZZ)
  set(I2A_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=all)
  foreach(lib i2a_core i2a_script)
    target_compile_options(${lib} PRIVATE ${I2A_SANITIZERS} -fsanitize=fuzzer-no-link)
  endforeach()
  add_executable(i2a_script_fuzz src/i2a/script/script_fuzz.cc)
  target_compile_options(i2a_script_fuzz PRIVATE ${I2A_SANITIZERS} -fsanitize=fuzzer)
  target_link_options(i2a_script_fuzz PRIVATE ${I2A_SANITIZERS} -fsanitize=fuzzer)
  target_link_libraries(i2a_script_fuzz PRIVATE i2a_script)
  set_target_properties(i2a_script_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  # the web server's request parsing, alone: it needs only i2a_core
  add_executable(i2a_web_fuzz src/i2a/web/requests_fuzz.cc src/i2a/web/requests.cc)
  target_compile_options(i2a_web_fuzz PRIVATE ${I2A_SANITIZERS} -fsanitize=fuzzer)
  target_link_options(i2a_web_fuzz PRIVATE ${I2A_SANITIZERS} -fsanitize=fuzzer)
  target_link_libraries(i2a_web_fuzz PRIVATE i2a_core)
  set_target_properties(i2a_web_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endif()

# the instruct2act Python package (python/; `make python`)
add_subdirectory(python)

if(EXISTS ${PROJECT_SOURCE_DIR}/tests/CMakeLists.txt)
  add_subdirectory(tests)
endif()
