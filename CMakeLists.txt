# celvk: a small Vulkan renderer built around the cel shading of Steelman's paper.
# Layout: engine/ (library, no window), shaders/ (GLSL -> SPIR-V at build time),
# apps/ (thin executables), tests/ (GoogleTest + CTest).
cmake_minimum_required(VERSION 3.25)
project(celvk VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CELVK_ENABLE_VALIDATION
       "Enable the Khronos validation layer by default in the apps (CELVK_VALIDATION=0/1 overrides)"
       OFF)
option(CELVK_BUILD_TESTS "Build the test suite" ON)
set(CELVK_ASSETS_DIR "${CMAKE_SOURCE_DIR}/../shared/assets" CACHE PATH
    "Third-party test assets (tests that need them are skipped when the folder is absent)")

# System dependencies, each with the Debian package that provides it (cmake/: one line per
# miss, then one fatal line; tests/packaging/ keeps scripts/install-deps.sh in step).
list(APPEND CMAKE_MODULE_PATH "${CMAKE_SOURCE_DIR}/cmake")
include(SystemDependencies)
celvk_require_package(pkg-config PkgConfig)
celvk_require_package(libvulkan-dev Vulkan 1.3)
celvk_require_package(libglm-dev glm)
celvk_require_package(nlohmann-json3-dev nlohmann_json 3)  # profile reports (JSON)
celvk_require_package(libtinyobjloader-dev tinyobjloader)  # OBJ (Debian's compiled float library)
celvk_require_package(libc6-dev Threads)  # glslang's exported targets name Threads::Threads
celvk_require_package(glslang-dev glslang CONFIG)  # GLSL -> SPIR-V at run time (shader reload)
celvk_require_package(libtinygltf-dev TinyGLTF)  # glTF models (Debian's shared library, stb_image)
celvk_require_package(libpng-dev PNG)  # PNG output, and input beside stb_image (io/image_file.cpp)
# Debian 12 ships OpenImageIO's CMake package with targets for tools that live in another
# package (openimageio-tools), so find_package(OpenImageIO) fails; pkg-config is complete.
if(PkgConfig_FOUND)
  pkg_check_modules(OpenImageIO QUIET IMPORTED_TARGET OpenImageIO)
endif()
if(NOT OpenImageIO_FOUND)
  celvk_missing("pkg-config module OpenImageIO" libopenimageio-dev)
endif()
# Animated WebP (io/animated_image.cpp): libwebp's WebPAnimEncoder (libwebpmux) writes it,
# WebPAnimDecoder (libwebpdemux) reads it back with its frame times, which OpenImageIO 2.4
# does not report.
if(PkgConfig_FOUND)
  pkg_check_modules(webp QUIET IMPORTED_TARGET libwebpmux libwebpdemux)
endif()
if(NOT webp_FOUND)
  celvk_missing("pkg-config modules libwebpmux and libwebpdemux" libwebp-dev)
endif()
celvk_require_program(glslang-tools GLSLANG_VALIDATOR glslangValidator)
celvk_require_program(spirv-tools SPIRV_VAL spirv-val)
# celvk-demo: GLFW, Xlib and MIT-SHM (apps/demo/x11_present.h), and XRandR, which
# GLFW/glfw3native.h includes but libglfw3-dev only Recommends.
celvk_require_package(libglfw3-dev glfw3 3.3)
celvk_require_package(libx11-dev X11)
celvk_require_header(libx11-dev X11/Xlib.h)
celvk_require_header(libxext-dev X11/extensions/XShm.h X11/Xlib.h)
celvk_require_header(libxrandr-dev X11/extensions/Xrandr.h X11/Xlib.h)
# celvk-demo's tuning overlay: Dear ImGui's core (libimgui.a; its backends are not used).
if(PkgConfig_FOUND)
  pkg_check_modules(imgui QUIET IMPORTED_TARGET imgui)
endif()
if(NOT imgui_FOUND)
  celvk_missing("pkg-config module imgui" libimgui-dev)
endif()
if(CELVK_BUILD_TESTS)
  celvk_require_package(libgtest-dev GTest)
  # What the tests run: Xvfb and xdotool for the window tests, lavapipe and the
  # validation layer for every GPU test.
  celvk_require_program(xvfb XVFB_RUN xvfb-run)
  celvk_require_program(xauth XAUTH xauth)
  celvk_require_program(xdotool XDOTOOL xdotool)
  celvk_require_file(mesa-vulkan-drivers CELVK_LAVAPIPE_ICD lvp_icd.${CMAKE_SYSTEM_PROCESSOR}.json
                     /usr/share/vulkan/icd.d)
  celvk_require_file(vulkan-validationlayers CELVK_VALIDATION_LAYER
                     VkLayer_khronos_validation.json /usr/share/vulkan/explicit_layer.d)
endif()
celvk_check_dependencies()

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
                    -Wno-missing-field-initializers)
# Vulkan clip space: depth 0..1 (glm defaults to OpenGL's -1..1).
add_compile_definitions(GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS)

add_subdirectory(shaders)
add_subdirectory(engine)
add_subdirectory(apps)
if(CELVK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
