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
celvk_add_gtest_suite(celvk_reliability_cli_tests cli COST 16)

add_executable(celvk_reliability_gpu_tests device_limits_test.cpp)
target_link_libraries(celvk_reliability_gpu_tests PRIVATE celvk_test_support GTest::gtest_main)
celvk_add_gtest_suite(celvk_reliability_gpu_tests gpu OPTIMIZED COST 3)

# The soak run: `celvk-soak --frames 10000` is the documented long run (docs/reliability.md, "Soak");
# CI runs a shorter one with the same checks.
add_executable(celvk-soak soak_main.cpp)
target_link_libraries(celvk-soak PRIVATE celvk_apps)
target_compile_definitions(celvk-soak PRIVATE
  CELVK_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
add_test(NAME soak.short COMMAND celvk-soak --frames 3000 --quiet)
# COST: the longest entry of the asan preset (26 s), so it starts first beside a GPU shard
# instead of running alone at the end.
set_tests_properties(soak.short PROPERTIES LABELS soak TIMEOUT 600 COST 40
                     ENVIRONMENT "${CELVK_TEST_ENVIRONMENT}")

# GPU-assisted validation on top of synchronization validation: what it adds is the
# instrumented shaders (bounds of every descriptor access), so each GPU suite once more,
# whole, with CELVK_GPU_AV=1 read by every Context: the GPU binaries draw every shader, and
# of the demo suite the two tests that draw its pipelines, wireframe, compare view, outline
# and toon variants. The other demo tests (resizing, present paths, signals, bad flags,
# hot reload, benchmark) draw the same shaders; they run with synchronization validation.
set(gpu_av_filter_celvk_demo_tests
  "--gtest_filter=DemoWindowTest.ScriptedKeys*:DemoWindowTest.ToonKeys*")
foreach(suite celvk_gpu_tests celvk_reliability_gpu_tests celvk_demo_tests)
  if(TARGET ${suite})
    add_test(NAME gpu-av.${suite} COMMAND ${suite} ${gpu_av_filter_${suite}})
    set_tests_properties(gpu-av.${suite} PROPERTIES
      LABELS gpu-av ENVIRONMENT "${CELVK_TEST_ENVIRONMENT};CELVK_GPU_AV=1" TIMEOUT 900 COST 30)
  endif()
endforeach()
# The release suite's longest entry (70 s in a fresh Debian 12, where every instrumented
# shader is compiled cold): it starts first, beside the rest.
if(TARGET celvk_gpu_tests)
  set_tests_properties(gpu-av.celvk_gpu_tests PROPERTIES COST 50)
endif()

# The shard entries (label whole, celvk_add_gtest_suite in tests/CMakeLists.txt) are what
# every test preset runs. The asan preset runs them and the soak, not the Xvfb demo tests
# (under ASan on a loaded machine the SIGTERM test's signal came before the demo's handler
# was installed); those run, with validation, in the release preset and under gpu-av.

# The libFuzzer targets live beside, in tests/fuzz (the one add_subdirectory line in
# tests/CMakeLists.txt adds both folders).
add_subdirectory("${CMAKE_CURRENT_SOURCE_DIR}/../fuzz" "${CMAKE_CURRENT_BINARY_DIR}/../fuzz")
