# libFuzzer targets for the model loaders and the scene-file parser. Built only
# with CELVK_BUILD_FUZZERS (the asan preset turns it on; it needs clang, which also compiles
# the engine with -fsanitize=fuzzer-no-link there, so the loaders' own code gives coverage).
# tests/fuzz/run.sh runs each for a bounded time on seed corpora; scripts/test.sh calls it.
option(CELVK_BUILD_FUZZERS "Build the libFuzzer targets (clang only; see the asan preset)" OFF)
if(NOT CELVK_BUILD_FUZZERS)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "CELVK_BUILD_FUZZERS needs clang (libFuzzer); use the asan preset")
endif()

function(celvk_add_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE celvk_engine nlohmann_json::nlohmann_json)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE ${ARGN})
endfunction()

celvk_add_fuzzer(celvk-fuzz-gltf fuzz_gltf.cpp CELVK_FUZZ_EXTENSION=".gltf")
celvk_add_fuzzer(celvk-fuzz-glb fuzz_gltf.cpp CELVK_FUZZ_EXTENSION=".glb")
celvk_add_fuzzer(celvk-fuzz-obj fuzz_obj.cpp)
celvk_add_fuzzer(celvk-fuzz-scene fuzz_scene.cpp
  CELVK_FUZZ_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
