# Thin executables over the engine. celvk_apps holds their testable parts (flag parsing).

# Extra compile options of everything in apps/. The asan preset sets -O0: the apps parse
# flags, build scenes and drive the engine, whose -O1 code is where their time goes, and -O0
# halves their compile time (celvk_bench's unity file 17 s to 8 s).
set(CELVK_APPS_COMPILE_OPTIONS "" CACHE STRING
    "Extra compile options for the apps (the asan preset: -O0)")
add_compile_options(${CELVK_APPS_COMPILE_OPTIONS})

add_library(celvk_apps STATIC
  common/output_path.cpp
  common/parse.cpp
  common/process_memory.cpp
  common/process_time.cpp
  common/progress.cpp
  common/clip_choice.cpp
  common/render_options.cpp
  common/render_profile.cpp
  common/render_scene.cpp
  demo/demo_controller.cpp
  demo/demo_options.cpp
  demo/demo_scene.cpp
  demo/demo_script.cpp)
target_link_libraries(celvk_apps PUBLIC celvk_engine)

add_executable(celvk-render render/main.cpp render/sequence.cpp)
target_link_libraries(celvk-render PRIVATE celvk_apps)

# celvk-bench: the sweep, its analysis and its reports are a library so the tests reach them.
add_library(celvk_bench STATIC
  bench/bench_analysis.cpp
  bench/bench_options.cpp
  bench/bench_report.cpp
  bench/bench_sweep.cpp)
target_link_libraries(celvk_bench PUBLIC celvk_apps)

add_executable(celvk-bench bench/main.cpp)
target_link_libraries(celvk-bench PRIVATE celvk_bench)

# Load and upload timings of model files ; a benchmark, not a test.
add_executable(celvk-load-bench load_bench/main.cpp)
target_link_libraries(celvk-load-bench PRIVATE celvk_apps)

# celvk-demo: the windowed demo (GLFW). The controller, options, scene and script parsing are
# in celvk_apps for the unit tests; the window, swapchain and frame loop only here.
add_executable(celvk-demo
  demo/main.cpp
  demo/demo_app.cpp
  demo/demo_app_output.cpp
  demo/demo_window.cpp
  demo/swapchain.cpp
  demo/present_target.cpp
  demo/x11_present.cpp
  demo/shader_reload.cpp
  demo/view_looks.cpp
  demo/overlay_pass.cpp
  demo/tuning_overlay.cpp)
# Xlib and its MIT-SHM extension: the software device's present path (demo/x11_present.h);
# GLFW, X11 and the headers are checked with the other system dependencies (cmake/).
# Dear ImGui's core from libimgui-dev (the overlay draws its lists itself: overlay_pass.h).
target_link_libraries(celvk-demo PRIVATE celvk_apps glfw X11::X11 X11::Xext PkgConfig::imgui)
# The default --shader-source: this source tree's GLSL, as the SPIR-V path comes from the build.
target_compile_definitions(celvk-demo PRIVATE
  CELVK_SHADER_SOURCE_DIR="${PROJECT_SOURCE_DIR}/shaders")
