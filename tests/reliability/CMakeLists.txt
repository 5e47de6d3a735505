# Reliability (issue 7): faults through the built celvk-render (label cli), device limits
# and live-object counts on lavapipe (gpu), the fuzzers' regression files (unit), the soak
# run (soak; the 10,000-frame run is `celvk-soak --frames 10000`, label soak-long, not run by
# default), and the GPU suites again under GPU-assisted validation (gpu-av).

add_executable(celvk_reliability_cli_tests fault_cli_test.cpp)
target_link_libraries(celvk_reliability_cli_tests PRIVATE celvk_test_support GTest::gtest_main)
target_compile_definitions(celvk_reliability_cli_tests PRIVATE
  CELVK_RENDER_EXE="$<TARGET_FILE:celvk-render>"
  CELVK_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  CELVK_RELIABILITY_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(celvk_reliability_cli_tests celvk-render)
gtest_discover_tests(celvk_reliability_cli_tests PROPERTIES LABELS cli)

add_executable(celvk_reliability_gpu_tests device_limits_test.cpp)
target_link_libraries(celvk_reliability_gpu_tests PRIVATE celvk_test_support GTest::gtest_main)
gtest_discover_tests(celvk_reliability_gpu_tests PROPERTIES LABELS gpu DISCOVERY_TIMEOUT 60)

# GPU-assisted validation on top of synchronization validation: each GPU suite once more,
# whole (one CTest entry per binary), with CELVK_GPU_AV=1 read by every Context.
foreach(suite celvk_gpu_tests celvk_reliability_gpu_tests celvk_demo_tests)
  if(TARGET ${suite})
    add_test(NAME gpu-av.${suite} COMMAND ${suite})
    set_tests_properties(gpu-av.${suite} PROPERTIES
      LABELS gpu-av ENVIRONMENT "CELVK_GPU_AV=1" TIMEOUT 900)
  endif()
endforeach()

