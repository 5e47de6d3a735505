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

find_package(Vulkan 1.3 REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)  # profile reports (JSON)
find_package(tinyobjloader REQUIRED)  # OBJ models (Debian's compiled float library)
find_package(Threads REQUIRED)  # glslang's exported targets name Threads::Threads without finding it
find_package(glslang CONFIG REQUIRED)  # GLSL -> SPIR-V at run time (celvk-demo's shader reload)
find_package(TinyGLTF REQUIRED)  # glTF models (Debian's shared library, stb_image inside)
# Debian 12 ships OpenImageIO's CMake package with targets for tools that live in another
# package (openimageio-tools), so find_package(OpenImageIO) fails; pkg-config is complete.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OpenImageIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
find_program(SPIRV_VAL spirv-val REQUIRED)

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
