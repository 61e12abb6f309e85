# End-to-end tests: the i2a binary run as a user runs it.
add_executable(i2a_cli_tests cli_test.cc)
target_link_libraries(i2a_cli_tests PRIVATE i2a_llm PkgConfig::HTTPLIB GTest::gtest GTest::gtest_main)
target_compile_definitions(i2a_cli_tests PRIVATE I2A_BINARY="$<TARGET_FILE:i2a>"
                           I2A_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(i2a_cli_tests i2a)
if(Torch_FOUND)
  # the sam and clip backends run end to end on the torch tests' tiny models
  target_compile_definitions(i2a_cli_tests PRIVATE I2A_TORCH_REFERENCE_DIR="${I2A_TORCH_REFERENCE_DIR}")
  gtest_discover_tests(i2a_cli_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES ${I2A_TEST_PROPERTIES} FIXTURES_REQUIRED torch_reference)
else()
  gtest_discover_tests(i2a_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES ${I2A_TEST_PROPERTIES})
endif()

# The program corpus: every tests/programs/*.py runs on its task (see programs_test.cc).
add_executable(i2a_programs_tests programs_test.cc)
target_link_libraries(i2a_programs_tests PRIVATE i2a_bench GTest::gtest GTest::gtest_main)
target_compile_definitions(i2a_programs_tests PRIVATE
                           I2A_PROGRAMS_DIR="${PROJECT_SOURCE_DIR}/tests/programs")
gtest_discover_tests(i2a_programs_tests DISCOVERY_TIMEOUT 60 PROPERTIES ${I2A_TEST_PROPERTIES})

# Kill and resume: `i2a bench` killed with SIGKILL mid-run and resumed (see resume_test.cc).
add_executable(i2a_resume_tests resume_test.cc)
target_link_libraries(i2a_resume_tests PRIVATE i2a_core GTest::gtest GTest::gtest_main)
target_compile_definitions(i2a_resume_tests PRIVATE I2A_BINARY="$<TARGET_FILE:i2a>")
add_dependencies(i2a_resume_tests i2a)
gtest_discover_tests(i2a_resume_tests DISCOVERY_TIMEOUT 60 PROPERTIES ${I2A_TEST_PROPERTIES})

# The trace page in headless Chromium (tests/browser/; skipped when there is no chromium).
add_test(NAME trace_page_in_browser
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/browser/trace_page_test.sh $<TARGET_FILE:i2a>
                 ${CMAKE_CURRENT_BINARY_DIR}/browser)
set_tests_properties(trace_page_in_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

# The web UI in headless Chromium (tests/browser/; skipped when there is no chromium): pointing
# at the true pixels of the objects, which i2a_pointing_clicks gives from the test's side.
add_executable(i2a_pointing_clicks pointing_clicks.cc)
target_link_libraries(i2a_pointing_clicks PRIVATE i2a_agent)
add_test(NAME web_ui_in_browser
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/browser/web_ui_test.sh $<TARGET_FILE:i2a>
                 $<TARGET_FILE:i2a_pointing_clicks> ${CMAKE_CURRENT_BINARY_DIR}/browser_web)
set_tests_properties(web_ui_in_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)

# The web UI's looking again in headless Chromium (tests/browser/; skipped when there is no
# chromium): a stand-in writer whose first program's verify() says not done, then a replan.
add_test(NAME web_looking_again_in_browser
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/browser/web_looking_again_test.sh $<TARGET_FILE:i2a>
                 ${CMAKE_CURRENT_BINARY_DIR}/browser_looking_again)
set_tests_properties(web_looking_again_in_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)

# `i2a serve` under a bounded load on loopback: 8 sessions x 50 runs with hostile requests between
# (see serve_load_test.cc; scripts/serve_rss.py measures its memory over longer runs).
add_executable(i2a_serve_load_tests serve_load_test.cc)
target_link_libraries(i2a_serve_load_tests PRIVATE i2a_core PkgConfig::HTTPLIB GTest::gtest GTest::gtest_main)
target_compile_definitions(i2a_serve_load_tests PRIVATE I2A_BINARY="$<TARGET_FILE:i2a>")
add_dependencies(i2a_serve_load_tests i2a)
gtest_discover_tests(i2a_serve_load_tests DISCOVERY_TIMEOUT 60 PROPERTIES ${I2A_TEST_PROPERTIES})

# Every #include "i2a/MODULE/..." against the module dependencies the CMakeLists declare.
add_test(NAME module_includes
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/module_includes_test.py
                 ${PROJECT_SOURCE_DIR})

# docs/cluster.md's Slurm job array run under a one-node Slurm cluster started on this machine
# (tests/cluster/; skipped only when slurm-wlm and munge cannot be installed)
add_test(NAME slurm_job_array
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cluster/slurm_test.sh $<TARGET_FILE:i2a>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/slurm)
set_tests_properties(slurm_job_array PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180)

# The reader's held-out paraphrases, run by hand (a measurement, not a test: tests/reader/).
add_executable(i2a_reader_heldout reader/heldout.cc)
target_link_libraries(i2a_reader_heldout PRIVATE i2a_agent)
set_target_properties(i2a_reader_heldout PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The interpreter against Debian's CPython: generated programs and the fuzz corpus (see
# differential_test.cc; skipped without /usr/bin/python3).
add_executable(i2a_differential_tests differential_test.cc)
target_link_libraries(i2a_differential_tests PRIVATE i2a_script GTest::gtest GTest::gtest_main)
target_compile_definitions(i2a_differential_tests PRIVATE I2A_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(i2a_differential_tests DISCOVERY_TIMEOUT 60 PROPERTIES ${I2A_TEST_PROPERTIES})
