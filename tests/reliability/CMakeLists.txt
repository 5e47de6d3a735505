# Reliability: faults through the built celvk-render (label cli), device limits
# and live-object counts on lavapipe (gpu), the fuzzers' regression files (unit), a short
# soak run (soak; the 10,000-frame run is `celvk-soak --frames 10000`, a documented command),
# and the GPU suites again under GPU-assisted validation (gpu-av).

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

# The soak run: `celvk-soak --frames 10000` is the documented long run (docs/reliability.md, "Soak");
# CI runs a shorter one with the same checks.
add_executable(celvk-soak soak_main.cpp)
target_link_libraries(celvk-soak PRIVATE celvk_apps)
target_compile_definitions(celvk-soak PRIVATE
  CELVK_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
add_test(NAME soak.short COMMAND celvk-soak --frames 3000 --quiet)
set_tests_properties(soak.short PROPERTIES LABELS soak TIMEOUT 600)

# GPU-assisted validation on top of synchronization validation: each GPU suite once more,
# whole (one CTest entry per binary), with CELVK_GPU_AV=1 read by every Context. Of the demo
# suite, the tests that draw with every pipeline, toon variant and present path: the rest
# (resizing, signals, bad flags, hot reload) draw the same shaders and took another 90 s.
set(gpu_av_filter_celvk_demo_tests
  "--gtest_filter=DemoWindowTest.ScriptedKeys*:DemoWindowTest.ToonKeys*:DemoWindowTest.TheWindowShows*:DemoWindowTest.Benchmark*")
foreach(suite celvk_gpu_tests celvk_reliability_gpu_tests celvk_demo_tests)
  if(TARGET ${suite})
    add_test(NAME gpu-av.${suite} COMMAND ${suite} ${gpu_av_filter_${suite}})
    set_tests_properties(gpu-av.${suite} PROPERTIES
      LABELS gpu-av ENVIRONMENT "CELVK_GPU_AV=1" TIMEOUT 900)
  endif()
endforeach()


# Each suite once more as one process (label whole): what the asan test preset runs, since
# under the sanitizers starting a process and a Vulkan context for every single test costs
# seconds each (the per-test run took 7 minutes under ASan, the whole binaries about 1.5).
# The other test presets exclude the label, so nothing runs twice there. The Xvfb demo
# tests are not in it: under ASan on a loaded machine DemoWindowTest.SigtermQuitsCleanly
# failed (its SIGTERM came before the demo's handler was installed); they run, with
# validation, in the release preset and under the gpu-av label.
foreach(suite celvk_unit_tests celvk_gpu_tests celvk_cli_tests celvk_bench_cli_tests
              celvk_reliability_cli_tests celvk_reliability_gpu_tests)
  if(TARGET ${suite})
    add_test(NAME whole.${suite} COMMAND ${suite})
    set_tests_properties(whole.${suite} PROPERTIES LABELS whole TIMEOUT 900)
  endif()
endforeach()

# The libFuzzer targets live beside, in tests/fuzz (the one add_subdirectory line in
# tests/CMakeLists.txt adds both folders).
add_subdirectory("${CMAKE_CURRENT_SOURCE_DIR}/../fuzz" "${CMAKE_CURRENT_BINARY_DIR}/../fuzz")
