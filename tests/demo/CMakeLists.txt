# celvk-demo end to end under Xvfb (label demo): scripted input and screenshots, resizing with
# xdotool, the benchmark mode and the headless fallback. Each test starts its own X server
# with xvfb-run; RESOURCE_LOCK keeps two from racing for the same display number.
find_program(XVFB_RUN xvfb-run)
find_program(XDOTOOL xdotool)
if(NOT XVFB_RUN OR NOT XDOTOOL)
  message(WARNING "xvfb-run or xdotool not found (Debian: xvfb, xauth, xdotool; "
                  "scripts/install-deps.sh installs them): the celvk-demo tests are not built")
  return()
endif()

add_executable(celvk_demo_tests demo_window_test.cpp)
target_link_libraries(celvk_demo_tests PRIVATE celvk_test_support nlohmann_json::nlohmann_json
  GTest::gtest_main)
target_compile_definitions(celvk_demo_tests PRIVATE
  CELVK_DEMO_EXE="$<TARGET_FILE:celvk-demo>"
  CELVK_XVFB_RUN="${XVFB_RUN}"
  CELVK_RESIZE_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/resize_demo.sh"
  CELVK_RELOAD_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/reload_demo.sh"
  CELVK_SHADER_SOURCE_DIR="${PROJECT_SOURCE_DIR}/shaders")
add_dependencies(celvk_demo_tests celvk-demo)
gtest_discover_tests(celvk_demo_tests PROPERTIES LABELS demo RESOURCE_LOCK xvfb TIMEOUT 300)
