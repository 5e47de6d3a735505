# GLSL -> SPIR-V at build time, from an explicit list, into the build tree only.
# glslangValidator writes a depfile so edits to #included files (shared/interface.h,
# *.glsl) rebuild the stages that use them; spirv-val checks every output.
set(CELVK_SHADER_SOURCES
    mesh.vert
    gouraud.vert
    cel.vert
    cel_vertex.vert
    gouraud.frag
    textured_color.frag
    phong.frag
    cel.frag
    flat.frag)

set(CELVK_SHADER_OUTPUT_DIR "${CMAKE_BINARY_DIR}/shaders" CACHE INTERNAL "")
set(spirv_outputs)
foreach(source IN LISTS CELVK_SHADER_SOURCES)
  set(input "${CMAKE_CURRENT_SOURCE_DIR}/${source}")
  set(output "${CELVK_SHADER_OUTPUT_DIR}/${source}.spv")
  set(depfile "${CELVK_SHADER_OUTPUT_DIR}/${source}.d")
  add_custom_command(
    OUTPUT "${output}"
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${CELVK_SHADER_OUTPUT_DIR}"
    COMMAND "${GLSLANG_VALIDATOR}" --quiet --target-env vulkan1.3 -g0
            -I${CMAKE_CURRENT_SOURCE_DIR} --depfile "${depfile}" -o "${output}" "${input}"
    COMMAND "${SPIRV_VAL}" --target-env vulkan1.3 "${output}"
    DEPENDS "${input}"
    DEPFILE "${depfile}"
    COMMENT "GLSL -> SPIR-V: ${source}"
    VERBATIM)
  list(APPEND spirv_outputs "${output}")
endforeach()

add_custom_target(celvk_shaders ALL DEPENDS ${spirv_outputs})
