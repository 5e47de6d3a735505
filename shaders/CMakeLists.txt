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
    cel_pixel.frag
    flat.frag
    fullscreen.vert
    outline.frag
    hull_outline.vert
    hull_outline.frag
    deform.comp
    overlay.vert
    overlay.frag)

set(CELVK_SHADER_OUTPUT_DIR "${CMAKE_BINARY_DIR}/shaders" CACHE INTERNAL "")
set(spirv_outputs)

# Compiles one stage; `suffix` names a variant built with extra -D definitions.
function(celvk_compile_shader source suffix)
  set(input "${CMAKE_CURRENT_SOURCE_DIR}/${source}")
  set(output "${CELVK_SHADER_OUTPUT_DIR}/${source}${suffix}.spv")
  set(depfile "${CELVK_SHADER_OUTPUT_DIR}/${source}${suffix}.d")
  add_custom_command(
    OUTPUT "${output}"
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${CELVK_SHADER_OUTPUT_DIR}"
    COMMAND "${GLSLANG_VALIDATOR}" --quiet --target-env vulkan1.3 -g0 ${ARGN}
            -I${CMAKE_CURRENT_SOURCE_DIR} --depfile "${depfile}" -o "${output}" "${input}"
    COMMAND "${SPIRV_VAL}" --target-env vulkan1.3 "${output}"
    DEPENDS "${input}"
    DEPFILE "${depfile}"
    COMMENT "GLSL -> SPIR-V: ${source}${suffix}"
    VERBATIM)
  set(spirv_outputs ${spirv_outputs} "${output}" PARENT_SCOPE)
  string(REPLACE ";" " " defines "${ARGN}")
  set_property(GLOBAL APPEND PROPERTY CELVK_SHADER_VARIANTS "${source}${suffix}.spv ${source} ${defines}")
endfunction()

foreach(source IN LISTS CELVK_SHADER_SOURCES)
  celvk_compile_shader(${source} "")
endforeach()

# With the outline on, the scene pass also writes eye normal and depth for the edge
# detector: a second build of each shading fragment shader, so the pipelines used with
# the outline off write nothing extra (the outline costs nothing when off).
set(CELVK_NORMAL_DEPTH_SOURCES flat.frag gouraud.frag phong.frag cel.frag cel_pixel.frag
    textured_color.frag)
foreach(source IN LISTS CELVK_NORMAL_DEPTH_SOURCES)
  celvk_compile_shader(${source} ".normal-depth" -DCELVK_WRITE_NORMAL_DEPTH)
endforeach()

# With shadows on, the lit shaders read the shadow maps: a third build of each, so the
# pipelines used with shadows off read nothing extra. gouraud and cel-vertex light their
# vertices, so they look up there; phong and cel-pixel per fragment; cel computes its
# intensity per vertex, split by light (CELVK_SHADOW_TERMS), and weighs it per fragment.
foreach(source IN ITEMS gouraud.vert cel_vertex.vert phong.frag cel.frag cel_pixel.frag)
  celvk_compile_shader(${source} ".shadows" -DCELVK_SHADOWS)
endforeach()
foreach(source IN ITEMS phong.frag cel.frag cel_pixel.frag)
  celvk_compile_shader(${source} ".normal-depth.shadows" -DCELVK_WRITE_NORMAL_DEPTH -DCELVK_SHADOWS)
endforeach()
celvk_compile_shader(cel.vert ".shadows" -DCELVK_SHADOW_TERMS)
celvk_compile_shader(shadow.vert "")
# Objects with alphaMode MASK materials cast through a fragment stage that cuts them out.
celvk_compile_shader(shadow.vert ".cut-out" -DCELVK_SHADOW_CUT_OUT)
celvk_compile_shader(shadow_cut_out.frag "")

# Every variant with its source and definitions, for celvk-demo's shader hot reload,
# which recompiles them the same way (apps/demo/shader_reload.h).
get_property(variants GLOBAL PROPERTY CELVK_SHADER_VARIANTS)
list(JOIN variants "\n" variants)
file(CONFIGURE OUTPUT "${CELVK_SHADER_OUTPUT_DIR}/shader-variants.txt" CONTENT "${variants}\n")

add_custom_target(celvk_shaders ALL DEPENDS ${spirv_outputs})
