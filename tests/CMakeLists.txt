# Unit tests (pure CPU) and GPU tests (lavapipe, validation layer on, zero messages).
# Labels: unit, gpu, cli. Golden images live in tests/golden; failures write
# <name>-actual.png and <name>-diff.png into the build's tests/output folder.
find_package(GTest REQUIRED)
include(GoogleTest)

set(CELVK_GOLDEN_DIR "${CMAKE_CURRENT_SOURCE_DIR}/golden")
set(CELVK_TEST_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/output")
file(MAKE_DIRECTORY "${CELVK_TEST_OUTPUT_DIR}")

add_executable(celvk_unit_tests
  unit/builtin_meshes_test.cpp
  unit/camera_test.cpp
  unit/gpu_layout_test.cpp
  unit/parse_test.cpp
  unit/render_options_test.cpp
  unit/toonify_test.cpp)
target_link_libraries(celvk_unit_tests PRIVATE celvk_apps GTest::gtest_main)
gtest_discover_tests(celvk_unit_tests PROPERTIES LABELS unit)

add_library(celvk_test_support STATIC
  support/gpu_environment.cpp
  support/image_compare.cpp)
target_include_directories(celvk_test_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(celvk_test_support PUBLIC celvk_engine GTest::gtest)
target_compile_definitions(celvk_test_support PUBLIC
  CELVK_GOLDEN_DIR="${CELVK_GOLDEN_DIR}"
  CELVK_TEST_OUTPUT_DIR="${CELVK_TEST_OUTPUT_DIR}")

add_executable(celvk_gpu_tests
  gpu/cel_colors_test.cpp
  gpu/context_test.cpp
  gpu/golden_test.cpp
  gpu/shader_loading_test.cpp)
target_link_libraries(celvk_gpu_tests PRIVATE celvk_test_support GTest::gtest_main)
gtest_discover_tests(celvk_gpu_tests PROPERTIES LABELS gpu DISCOVERY_TIMEOUT 60)

add_executable(celvk_cli_tests cli/render_cli_test.cpp)
target_link_libraries(celvk_cli_tests PRIVATE celvk_test_support GTest::gtest_main)
target_compile_definitions(celvk_cli_tests PRIVATE
  CELVK_RENDER_EXE="$<TARGET_FILE:celvk-render>")
add_dependencies(celvk_cli_tests celvk-render)
gtest_discover_tests(celvk_cli_tests PROPERTIES LABELS cli)
