# scripts/install-deps.sh installs everything the build and the tests use (label unit): every
# system header the compiler included (Ninja's dependency log), library, program and Vulkan
# manifest must come from a listed package or a hard Depends of one. The second test is the
# break check: without libxrandr-dev (only a Recommends of libglfw3-dev, needed by
# GLFW/glfw3native.h) the first must fail and name it. Needs Ninja's log; skipped without dpkg.
if(NOT CMAKE_GENERATOR STREQUAL "Ninja")
  return()
endif()

# The runtime libraries the Vulkan manifests load, the sanitizer runtime and symbolizer the
# asan preset uses: files the build's own logs do not name.
set(system_files ${GLSLANG_VALIDATOR} ${SPIRV_VAL} ${XVFB_RUN} ${XAUTH} ${XDOTOOL}
                 ${CELVK_LAVAPIPE_ICD} ${CELVK_VALIDATION_LAYER})
foreach(manifest ${CELVK_LAVAPIPE_ICD} ${CELVK_VALIDATION_LAYER})
  file(READ "${manifest}" manifest_text)
  # A driver's manifest names its library under "ICD", a layer's under "layer".
  string(JSON library ERROR_VARIABLE not_a_driver GET "${manifest_text}" ICD library_path)
  if(not_a_driver)
    string(JSON library ERROR_VARIABLE not_a_layer GET "${manifest_text}" layer library_path)
  endif()
  if(library AND IS_ABSOLUTE "${library}")
    list(APPEND system_files "${library}")
  elseif(library)
    find_library(manifest_library_${library} NAMES ${library} PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE})
    if(manifest_library_${library})
      list(APPEND system_files "${manifest_library_${library}}")
    endif()
  endif()
endforeach()
find_program(CELVK_CLANGXX clang++)
find_program(CELVK_LLVM_SYMBOLIZER llvm-symbolizer)
if(CELVK_CLANGXX)
  execute_process(COMMAND ${CELVK_CLANGXX} -print-file-name=libclang_rt.asan-${CMAKE_SYSTEM_PROCESSOR}.a
                  OUTPUT_VARIABLE asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  list(APPEND system_files ${CELVK_CLANGXX})
  if(IS_ABSOLUTE "${asan_runtime}" AND EXISTS "${asan_runtime}")
    list(APPEND system_files "${asan_runtime}")
  endif()
endif()
if(CELVK_LLVM_SYMBOLIZER)
  list(APPEND system_files ${CELVK_LLVM_SYMBOLIZER})
endif()

set(check "${CMAKE_CURRENT_SOURCE_DIR}/check_packages.sh")
add_test(NAME packaging.install_deps_covers_every_system_file
         COMMAND ${check} --build ${CMAKE_BINARY_DIR} --ninja ${CMAKE_MAKE_PROGRAM} ${system_files})
add_test(NAME packaging.a_package_missing_from_the_list_is_found
         COMMAND ${check} --build ${CMAKE_BINARY_DIR} --ninja ${CMAKE_MAKE_PROGRAM}
                 --expect-missing libxrandr-dev ${system_files})
set_tests_properties(packaging.install_deps_covers_every_system_file
                     packaging.a_package_missing_from_the_list_is_found
                     PROPERTIES LABELS unit SKIP_RETURN_CODE 77 TIMEOUT 120)
