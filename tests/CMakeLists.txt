# Unit tests (pure CPU) and GPU tests (lavapipe, validation layer on, zero messages).
# Labels: unit, gpu, cli. Golden images live in tests/golden; failures write
# <name>-actual.png and <name>-diff.png into the build's tests/output folder.
include(GoogleTest)

set(CELVK_GOLDEN_DIR "${CMAKE_CURRENT_SOURCE_DIR}/golden")
set(CELVK_TEST_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/output")
file(MAKE_DIRECTORY "${CELVK_TEST_OUTPUT_DIR}")

add_executable(celvk_unit_tests
  unit/bench_test.cpp
  unit/builtin_meshes_test.cpp
  unit/camera_test.cpp
  unit/demo_controller_test.cpp
  unit/demo_options_test.cpp
  unit/gltf_edge_cases_test.cpp
  unit/gltf_loader_test.cpp
  unit/gpu_layout_test.cpp
  unit/mesh_clusters_test.cpp
  unit/mesh_topology_test.cpp
  unit/model_file_test.cpp
  unit/obj_loader_test.cpp
  unit/parse_test.cpp
  unit/render_options_test.cpp
  unit/scene_file_test.cpp
  unit/screen_rect_test.cpp
  unit/tile_cover_test.cpp
  unit/timing_stats_test.cpp
  unit/toonify_test.cpp
  unit/toon_lookup_test.cpp
  unit/scene_toon_test.cpp
  unit/gltf_mtoon_test.cpp)
target_link_libraries(celvk_unit_tests PRIVATE celvk_apps GTest::gtest_main)
target_link_libraries(celvk_unit_tests PRIVATE celvk_bench nlohmann_json::nlohmann_json)
# Model and scene file tests: small files in tests/data, the example scenes, and the shared
# third-party assets (CELVK_ASSETS_DIR, overridable by the environment variable).
target_compile_definitions(celvk_unit_tests PRIVATE
  CELVK_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  CELVK_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
  CELVK_ASSETS_DIR="${CELVK_ASSETS_DIR}")
gtest_discover_tests(celvk_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

add_library(celvk_test_support STATIC
  support/gpu_environment.cpp
  support/image_compare.cpp
  support/run_program.cpp)
target_include_directories(celvk_test_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(celvk_test_support PUBLIC celvk_engine GTest::gtest)
target_compile_definitions(celvk_test_support PUBLIC
  CELVK_GOLDEN_DIR="${CELVK_GOLDEN_DIR}"
  CELVK_TEST_OUTPUT_DIR="${CELVK_TEST_OUTPUT_DIR}")

add_executable(celvk_gpu_tests
  gpu/asset_render_test.cpp
  gpu/cel_colors_test.cpp
  gpu/cel_pixel_test.cpp
  gpu/context_test.cpp
  gpu/culling_test.cpp
  gpu/golden_test.cpp
  gpu/hull_outline_test.cpp
  gpu/outline_coverage_test.cpp
  gpu/outline_test.cpp
  gpu/profiler_test.cpp
  gpu/shader_loading_test.cpp
  gpu/shader_reload_test.cpp
  gpu/target_format_test.cpp
  gpu/toon_test.cpp
  gpu/toon_lookup_test.cpp
  gpu/mtoon_test.cpp)
target_link_libraries(celvk_gpu_tests PRIVATE celvk_test_support celvk_apps GTest::gtest_main)
target_compile_definitions(celvk_gpu_tests PRIVATE
  CELVK_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
  CELVK_SHADER_SOURCE_DIR="${PROJECT_SOURCE_DIR}/shaders"
  CELVK_ASSETS_DIR="${CELVK_ASSETS_DIR}")
gtest_discover_tests(celvk_gpu_tests PROPERTIES LABELS gpu DISCOVERY_TIMEOUT 60)

add_executable(celvk_cli_tests cli/render_cli_test.cpp)
target_link_libraries(celvk_cli_tests PRIVATE celvk_test_support GTest::gtest_main)
target_compile_definitions(celvk_cli_tests PRIVATE
  CELVK_RENDER_EXE="$<TARGET_FILE:celvk-render>"
  CELVK_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(celvk_cli_tests celvk-render)
gtest_discover_tests(celvk_cli_tests PROPERTIES LABELS cli DISCOVERY_TIMEOUT 60)

# celvk-render --profile and celvk-bench as a user runs them.
add_executable(celvk_bench_cli_tests cli/bench_cli_test.cpp)
target_link_libraries(celvk_bench_cli_tests PRIVATE celvk_test_support
  nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(celvk_bench_cli_tests PRIVATE
  CELVK_RENDER_EXE="$<TARGET_FILE:celvk-render>"
  CELVK_BENCH_EXE="$<TARGET_FILE:celvk-bench>"
  CELVK_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(celvk_bench_cli_tests celvk-render celvk-bench)
gtest_discover_tests(celvk_bench_cli_tests PROPERTIES LABELS cli DISCOVERY_TIMEOUT 60)
add_subdirectory(demo)
add_subdirectory(reliability)
add_subdirectory(packaging)
