# celvk-demo end to end under Xvfb (label demo): scripted input and screenshots, resizing with
# xdotool, the benchmark mode and the headless fallback. Each test starts its own X server
# with xvfb-run, on a display number of its own (demo_window_test.cpp).
# xvfb-run and xdotool are checked with the other system dependencies (cmake/).

add_executable(celvk_demo_tests demo_window_test.cpp overlay_test.cpp)
target_link_libraries(celvk_demo_tests PRIVATE celvk_test_support nlohmann_json::nlohmann_json
  GTest::gtest_main)
target_compile_definitions(celvk_demo_tests PRIVATE
  CELVK_DEMO_EXE="$<TARGET_FILE:celvk-demo>"
  CELVK_XVFB_RUN="${XVFB_RUN}"
  CELVK_RESIZE_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/resize_demo.sh"
  CELVK_CLICK_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/click_overlay.sh"
  CELVK_RENDER_EXE="$<TARGET_FILE:celvk-render>"
  CELVK_RELOAD_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/reload_demo.sh"
  CELVK_SHADER_SOURCE_DIR="${PROJECT_SOURCE_DIR}/shaders"
  CELVK_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
  CELVK_ASSETS_DIR="${CELVK_ASSETS_DIR}")
add_dependencies(celvk_demo_tests celvk-demo celvk-render)
celvk_test_binary(celvk_demo_tests)
# One entry per test (each runs the demo under its own X server for seconds, so the
# process start-up is small beside it); each server's display number is its own, so the
# tests run side by side.
gtest_discover_tests(celvk_demo_tests PROPERTIES LABELS demo TIMEOUT 300 COST 15
                     ENVIRONMENT "${CELVK_TEST_ENVIRONMENT}")
