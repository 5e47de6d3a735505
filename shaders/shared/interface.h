// The CPU/GPU interface of celvk, written once and included by both C++ and GLSL.
// Every struct the GPU reads and every descriptor set, binding, vertex location and
// limit lives here; the C++ side static_asserts each offset (engine/render/gpu_layout.h).
// UBOs are std140: vec4-sized members only, no vec3, no scalar arrays, named padding.
#ifndef CELVK_SHADERS_SHARED_INTERFACE_H
#define CELVK_SHADERS_SHARED_INTERFACE_H

#ifdef __cplusplus
#include <cstdint>
#include <glm/glm.hpp>
namespace celvk::gpu {
using vec2 = glm::vec2;
using vec3 = glm::vec3;
using vec4 = glm::vec4;
using uvec4 = glm::uvec4;
using mat4 = glm::mat4;
// GLSL mat3x4 is three columns of vec4: the std140/std430 layout of a mat3, without
// the C++ side having to pad a glm::mat3 by hand.
using mat3x4 = glm::mat3x4;
using uint = std::uint32_t;
#endif

// Descriptor sets, split by update frequency (lavapipe has no descriptor indexing).
#define SET_FRAME 0     // per frame: camera matrices, shading settings, lights
#define SET_MATERIAL 1  // per material: the paper's material
// The shadow maps (render/shadow_pass.h): bound once per frame, by the pipelines built with
// shadows only (the CELVK_SHADOWS builds); the Renderer owns the maps, so they are a set of
// their own rather than part of the scene's set 0.
#define SET_SHADOW 2
#define BINDING_SHADOW_MAP 0  // every map, one layer each: a 2D array of depth, texelFetch
#define BINDING_FRAME_UNIFORMS 0
#define BINDING_LIGHTS 1
// The toon lookups (TOON_RAMP, TOON_XTOON): one per scene, bound once per frame with set 0
// (they change with the scene, never between draws), 1x1 white when the scene has none.
#define BINDING_TOON_RAMP 2   // RGBA32F, N x 1: the 1D ramp, read with texelFetch
#define BINDING_TOON_XTOON 3  // RGBA8 UNORM: the X-Toon map, sampled bilinear, clamped
#define BINDING_SHADOWS 4     // ShadowUniforms: the shadow maps' matrices
#define BINDING_MATERIALS 0   // the scene's material array
// The textures of one material, MATERIAL_TEXTURE_COUNT of them, read at constant indices
// (lavapipe has no descriptor indexing): a set per textured material, all white for the
// untextured ones. White is what each slot reads as when the material has no such texture.
#define BINDING_MATERIAL_TEXTURES 1
// The per-material toon data (shade colour, MToon) as a second array beside the paper's
// materials rather than a larger MaterialUniforms: 256 materials of 64 bytes already fill
// the 16 KiB UBO range every device guarantees, the glTF assets use up to ~100 materials
// (so fewer, larger materials would shrink a limit that loaders hit first), and only the
// pipelines with TOON_SHADE or TOON_MTOON read it, so the paper's cel pays nothing.
#define BINDING_TOON_MATERIALS 2
// TextureSetUniforms: how the set's material reads each of its textures.
#define BINDING_TEXTURE_SET 3

// The material texture slots (Material::textures, BINDING_MATERIAL_TEXTURES).
#define MATERIAL_TEXTURE_BASE_COLOR 0  // glTF baseColorTexture: multiplies diffuse and alpha
#define MATERIAL_TEXTURE_EMISSIVE 1    // glTF emissiveTexture: multiplies the emissive colour
// VRMC_materials_mtoon's textures (docs/rendering.md "MToon"), read by TOON_MTOON pipelines.
#define MATERIAL_TEXTURE_SHADE_MULTIPLY 2     // multiplies the shade colour
#define MATERIAL_TEXTURE_SHADING_SHIFT 3      // r, times its scale, added to the shading shift
#define MATERIAL_TEXTURE_MATCAP 4             // sampled by the eye-space normal, added as rim
#define MATERIAL_TEXTURE_RIM_MULTIPLY 5       // multiplies the rim (parametric and matcap)
#define MATERIAL_TEXTURE_OUTLINE_WIDTH 6      // g multiplies the hull's width (vertex stage)
#define MATERIAL_TEXTURE_UV_ANIMATION_MASK 7  // b scales the UV animation
// The face shadow's threshold map (scene/face_shadow.h): r, linear data, read through
// TEXCOORD_0 only where MATERIAL_FLAG_FACE_SHADOW is set, by the TEXTURE_SAMPLE_FACE_SHADOW builds.
#define MATERIAL_TEXTURE_FACE_SHADOW 8
#define MATERIAL_TEXTURE_COUNT 9

// Vertex input locations.
#define LOCATION_POSITION 0
#define LOCATION_NORMAL 1
#define LOCATION_TEXCOORD 2
#define LOCATION_COLOR 3     // RGBA8 UNORM, multiplies the material's diffuse (glTF COLOR_0)
#define LOCATION_MATERIAL 4  // index into the material array, per vertex as in the paper
// The inverted-hull outline's second vertex stream (binding 1): normals averaged over every
// vertex at the same position, so the extruded hull stays closed at hard edges.
#define LOCATION_SMOOTH_NORMAL 5

// The paper has one light; scenes may have up to MAX_LIGHTS point, spot and directional lights.
#define MAX_LIGHTS 8
// Specialization constant id of LIGHT_SLOTS (lighting.glsl): how many light slots the lit
// shaders loop over; MAX_LIGHTS by default, 1 in the one-light pipelines.
#define SPEC_LIGHT_SLOTS 0
// Specialization constant id of TOON_FEATURES (toon.glsl): the TOON_* bits of the toon
// options (engine/scene/toon.h) a cel pipeline is built with; 0, the paper, by default.
#define SPEC_TOON_FEATURES 1
#define TOON_BAND_AA 1u   // each band step smoothed over about one pixel (fwidth)
#define TOON_SPECULAR 2u  // a quantized Blinn-Phong highlight (FrameUniforms::toonSpecular*)
#define TOON_RIM 4u       // a rim light from 1 - N.V (FrameUniforms::rim)
#define TOON_SHADE 8u     // unlit bands tend to a shade colour: mix(shade, base, band)
#define TOON_RAMP 16u     // the band factor from the 1D ramp (BINDING_TOON_RAMP)
#define TOON_XTOON 32u    // the band factor from the X-Toon map (BINDING_TOON_XTOON)
#define TOON_MTOON 64u    // materials with MToon data shade as VRMC_materials_mtoon
// Debug views replace the cel pipelines' colour: TOON_DEBUG_* << TOON_DEBUG_SHIFT, alone.
#define TOON_DEBUG_SHIFT 8u
#define TOON_DEBUG_MASK 0x700u
#define TOON_DEBUG_NORMALS 1u  // eye-space normal, n * 0.5 + 0.5
#define TOON_DEBUG_N_DOT_L 2u  // the pipeline's intensity (L.N), clamped, grey
#define TOON_DEBUG_BAND 3u     // toonify(intensity): band k of M as grey k / M
#define TOON_DEBUG_DEPTH 4u    // eye depth, white at the near plane, black at the far
#define TOON_DEBUG_SHADOW 5u   // the lights' shadow visibility, weighted like the intensity
// The face shadow of the first light: r the map's value, g the threshold t, b lit (1) or not.
#define TOON_DEBUG_FACE_SHADOW 6u
// Specialization constant id of TEXTURE_SAMPLES (common.glsl): the optional material
// texture samples a pipeline compiles, TEXTURE_SAMPLE_* bits; 0 by default. llvmpipe runs
// both sides of a branch on a UBO value, so a sample skipped at run time would still cost.
#define SPEC_TEXTURE_SAMPLES 2
#define TEXTURE_SAMPLE_EMISSIVE 1u  // the emissive texture (a scene with one uses it)
// The face shadows' threshold maps (a scene with a face shadow): cel, cel-pixel and their MToon.
#define TEXTURE_SAMPLE_FACE_SHADOW 2u
// 256 materials of 64 bytes fill the 16 KiB every Vulkan device allows in one UBO range.
#define MAX_MATERIALS 256

#define LIGHT_TYPE_POINT 0u
#define LIGHT_TYPE_SPOT 1u
#define LIGHT_TYPE_DIRECTIONAL 2u

#define MATERIAL_FLAG_BASE_COLOR_TEXTURE 1u
#define MATERIAL_FLAG_ALPHA_MASK 2u  // glTF alphaMode MASK: cut out below params.z (cutOut())
#define MATERIAL_FLAG_UNLIT 4u       // KHR_materials_unlit: the base colour, no light or bands
// glTF alphaMode BLEND: it casts a shadow where its alpha is at least 0.5 (a shadow map holds
// no partial shadow; shadow_cut_out.frag), so a faint glass casts none.
#define MATERIAL_FLAG_BLEND 8u
// A face-shadow material (scene/face_shadow.h): each light's N.L is replaced by its threshold
// map's verdict, the head's axes being FrameUniforms::faceShadows[head], head being the flag
// bits from MATERIAL_FACE_SHADOW_SHIFT up.
#define MATERIAL_FLAG_FACE_SHADOW 16u
#define MATERIAL_FACE_SHADOW_SHIFT 5u
// Face shadows a scene may have (one per model), so heads the flag bits may name.
#define MAX_FACE_SHADOWS 4

// One face shadow's head this frame (FrameUniforms::faceShadows).
struct FaceShadowHead {
  vec4 forward;  // xyz: the head's forward axis F; w: the softness (0: a hard step)
  vec4 right;    // xyz: its right axis R, orthogonal to F; w: unused
};

// Per-frame camera and shading settings (set SET_FRAME, binding BINDING_FRAME_UNIFORMS).
struct FrameUniforms {
  mat4 view;        // world -> eye
  mat4 projection;  // eye -> clip, Vulkan depth 0..1, y down
  // x: M, the number of shading levels (>= 1), chosen by the application at run time.
  // y, z, w: unused, zero.
  uvec4 shading;
  // The toon options (TOON_* pipelines only; zero otherwise). rgb: the highlight colour.
  vec4 toonSpecularColor;
  // x: cos(size), y: cos(size + softness), the N.H where the highlight is fully on and
  // fully off; z, w: unused.
  vec4 toonSpecularShape;
  vec4 rim;  // rgb: rim light colour, a: width (0..1 of the 1 - N.V range)
  // TOON_SHADE: rgb: the shade colour of materials without their own, a: 1 when it
  // overrides the materials' own shade colours too, else 0.
  vec4 toonShade;
  // TOON_XTOON: x: XTOON_AXIS_*, y, z: the near and far eye distances of the depth axis
  // (> 0, near < far), w: the exponent r of the N.V axis (detail = |N.V|^r).
  vec4 xtoon;
  // x: the scene's clock in seconds (Scene::seconds), which MToon's UV animation reads;
  // y, z, w: unused, zero.
  vec4 clock;
  // Per face shadow (MATERIAL_FLAG_FACE_SHADOW): its head's axes this frame in eye space,
  // unit and orthogonal, and its softness.
  FaceShadowHead faceShadows[MAX_FACE_SHADOWS];
};

#define XTOON_AXIS_DEPTH 0u
#define XTOON_AXIS_N_DOT_V 1u

// One light, already transformed into eye coordinates on the CPU once per frame
// (the paper: positions are in eye coordinates before any lighting is computed).
struct Light {
  vec4 eyePosition;  // xyz: position in eye space, w: 1
  // Spot and directional lights: xyz the unit direction the light travels, in eye space;
  // w: cos(cutoff angle) (spot only).
  vec4 eyeDirection;
  vec4 ambient;   // rgb, a unused
  vec4 diffuse;   // rgb, a unused
  vec4 specular;  // rgb, a unused
  vec4 spot;      // x: spot exponent (falloff towards the cutoff), y, z, w: unused
  uvec4 type;     // x: LIGHT_TYPE_*, y, z, w: unused
  // The light's shadow maps (shadows.glsl): x: its first layer in the shadow map array,
  // y: its layer count (0: no shadow, 1: one map, 6: a cube of maps, faces in
  // SHADOW_FACE_* order), z: the constant bias in eye units (orthographic maps; perspective
  // maps: per unit of distance from the light), w: 1 for perspective maps, else 0.
  vec4 shadow;
  // A cube of maps: x, y: its faces' near and far planes (90-degree perspective maps
  // looking along the world axes from the light); z, w: unused.
  vec4 shadowDepthRange;
};

// All lights of the scene (set SET_FRAME, binding BINDING_LIGHTS).
struct LightsUniforms {
  // x: number of lights in use, 1..MAX_LIGHTS; y: the shadows' PCF radius in texels (0:
  // one tap; read like x, see shadows.glsl); z: unused, zero; w: always 0, the index the
  // shaders read x and y at (lightCount() in lighting.glsl says why).
  uvec4 count;
  Light lights[MAX_LIGHTS];
};

// Every layer a light may need: six per light (a point light's cube).
#define MAX_SHADOW_LAYERS (6 * MAX_LIGHTS)
// The faces of a point light's cube of maps: the world axis each looks along.
#define SHADOW_FACE_POSITIVE_X 0u
#define SHADOW_FACE_NEGATIVE_X 1u
#define SHADOW_FACE_POSITIVE_Y 2u
#define SHADOW_FACE_NEGATIVE_Y 3u
#define SHADOW_FACE_POSITIVE_Z 4u
#define SHADOW_FACE_NEGATIVE_Z 5u

// The shadow maps' matrices (set SET_FRAME, binding BINDING_SHADOWS), per frame slot.
struct ShadowUniforms {
  // Eye space -> world space, rotation only: a cube's face is chosen by the world axis the
  // light-to-point direction is closest to, so the cube does not turn with the camera.
  mat4 worldFromEye;
  // Per light with one map: eye space -> its map's clip space (Vulkan depth 0..1). A cube's
  // faces are computed from the direction (shadows.glsl), not read per fragment from here.
  mat4 lights[MAX_LIGHTS];
};

// Push constants of the shadow pass (shadow.vert): object -> the layer's clip space.
struct ShadowConstants {
  mat4 clipFromObject;
};

// The paper's material: one element of the material array.
struct MaterialUniforms {
  vec4 ambient;   // rgb, a unused
  vec4 diffuse;   // rgb; a is the alpha the cel shader passes through untouched
  vec4 specular;  // rgb, a unused
  // x: Phong shininess exponent, y: MATERIAL_FLAG_* bits as a float, z: alpha cutoff,
  // w: emissive blue (ambient.a and specular.a hold its red and green: the array's
  // MAX_MATERIALS * 64 bytes must stay within the 16 KiB every device allows a UBO).
  vec4 params;
};

// The scene's materials (set SET_MATERIAL, binding BINDING_MATERIALS), indexed by the
// vertex's material index.
struct MaterialsUniforms {
  MaterialUniforms items[MAX_MATERIALS];
};

#define MTOON_OUTLINE_NONE 0u
#define MTOON_OUTLINE_WORLD 1u   // width in world units (MToon: metres)
#define MTOON_OUTLINE_SCREEN 2u  // width as a fraction of the target's height

// One material's toon data (scene.h's Material::shadeColor and ::mtoon); flags are floats
// so the shaders blend with them instead of branching on a UBO value (see lighting.glsl).
struct ToonMaterialUniforms {
  vec4 shade;     // rgb: the material's shade colour, a: 1 when it has one, else 0
  vec4 mtoon;     // x: 1 for an MToon material, else 0; y: shading shift, z: shading
                  // toony, w: rim lighting mix
  vec4 mtoonRim;  // rgb: parametric rim colour, a: rim fresnel power (> 0)
  // x: rim lift; y: MTOON_OUTLINE_* as a float; z: outline width (its unit: y);
  // w: outline colour as RGBA8 bits (packUnorm4x8), read with floatBitsToUint.
  vec4 mtoonOutline;
};

// How a material reads one of its textures: uv = (dot(u.xyz, (t, 1)), dot(v.xyz, (t, 1)))
// of the vertex's texture coordinates t, set u.w (0: Vertex::texcoord, 1: ::texcoord1);
// the rows of KHR_texture_transform's matrix. v.w: 1 when MToon's UV animation moves it.
struct TextureSlotUniforms {
  vec4 u;
  vec4 v;
};

// One material set's texture data (set SET_MATERIAL, binding BINDING_TEXTURE_SET): the
// textured material it belongs to, or identity for the untextured materials' set.
struct TextureSetUniforms {
  TextureSlotUniforms slots[MATERIAL_TEXTURE_COUNT];
  // MToon's UV animation: x, y: scroll in UV units per second, z: rotation in radians per
  // second (counter-clockwise about (0.5, 0.5)), w: unused.
  vec4 uvAnimation;
  // x: the shading shift texture's scale (0 without the texture); y, z, w: unused.
  vec4 mtoon;
  // rgb: MToon's matcap factor (0 without a matcap texture), a: unused.
  vec4 matcap;
};

// The scene's toon material data (set SET_MATERIAL, binding BINDING_TOON_MATERIALS),
// indexed like MaterialsUniforms.
struct ToonMaterialsUniforms {
  ToonMaterialUniforms items[MAX_MATERIALS];
};

// Per-draw push constants (112 of the 128 bytes every Vulkan device guarantees).
struct DrawConstants {
  mat4 model;           // object -> world
  mat3x4 normalMatrix;  // object normal -> eye normal: inverse transpose of (view * model)
};

#define OUTLINE_MODE_OVERLAY 0u  // outlines blended over the shaded colour
#define OUTLINE_MODE_MASK 1u     // the debug view: the edge mask alone, white on black

// Push constants of the outline pass.
struct OutlineConstants {
  vec4 color;   // rgb: line colour
  vec4 params;  // x: width in output pixels (>= 1), y: relative depth threshold,
                // z: normal (Sobel) threshold, w: grazing-angle correction strength
  uvec4 mode;   // x: OUTLINE_MODE_*
};

// Push constants of celvk-demo's tuning overlay (apps/demo/overlay_pass.h), which draws
// Dear ImGui's vertex lists: positions in window pixels, clip = position * xy + zw (the
// view's offset in the window folded into zw). Its vertices are ImGui's ImDrawVert.
struct OverlayConstants {
  vec4 transform;
};
#define LOCATION_OVERLAY_POSITION 0  // vec2, window pixels
#define LOCATION_OVERLAY_TEXCOORD 1  // vec2, into the font atlas
#define LOCATION_OVERLAY_COLOR 2     // RGBA8 UNORM, red in the low byte
#define BINDING_OVERLAY_FONT 0       // set 0: the font atlas, RGBA8, sampled bilinear

// Push constants of the inverted-hull outline, after the DrawConstants that GpuScene::draw
// pushes for every object (16 of the 128 bytes every Vulkan device guarantees).
#define HULL_OUTLINE_CONSTANTS_OFFSET 112
struct HullOutlineConstants {
  // x: width in world units (0 when the width is in pixels), y: 2 * width in pixels /
  // viewport width (0 when the width is in world units), z: viewport width / height,
  // w: the line colour as RGBA8 bits (packUnorm4x8), read back with floatBitsToUint; its
  // alpha byte holds HULL_USE_MTOON_* bits (the line is drawn opaque).
  vec4 params;
};
// MToon materials' own outline width / colour (ToonMaterialUniforms::mtoonOutline) replace
// the scene's; off for the mask's black silhouettes, the colour off in the mask.
#define HULL_USE_MTOON_WIDTH 1u
#define HULL_USE_MTOON_COLOR 2u

// The vertex the GPU reads, binding 0, tightly packed (vertex input is not std140).
struct Vertex {
  vec3 position;
  vec3 normal;
  // The two texture coordinate sets a material's textures read (glTF: the first and second
  // TEXCOORD_n its textures name, as they are in the file; OBJ: vt, and 0), read as one vec4
  // at LOCATION_TEXCOORD; 0 when the model has none.
  vec2 texcoord;
  vec2 texcoord1;
  uint color;     // RGBA8, red in the low byte; 0xFFFFFFFF (white) when the model has none
  uint material;  // index into the material array
};

// The skin and morph pre-pass (deform.comp, render/mesh_deformer.h): one set per deformed
// object and frame slot, storage buffers only. It writes the posed Vertex array and the
// posed welded normals that every pass then draws as if they were the mesh's own.
#define DEFORM_GROUP_SIZE 64
#define BINDING_DEFORM_BASE_VERTICES 0  // Vertex[], read as uint words
#define BINDING_DEFORM_BASE_WELDED 1    // vec3[] tightly packed, read as floats
#define BINDING_DEFORM_INFLUENCES 2     // SkinInfluence[] per vertex
#define BINDING_DEFORM_TARGETS 3        // vec4 pairs (position, normal) [target][vertex]
#define BINDING_DEFORM_JOINTS 4         // mat4 pairs (skin, normal) per joint, this frame
#define BINDING_DEFORM_WEIGHTS 5        // float per morph target, this frame
#define BINDING_DEFORM_OUT_VERTICES 6   // Vertex[] as uint words
#define BINDING_DEFORM_OUT_WELDED 7     // vec3[] as floats
#define DEFORM_BINDING_COUNT 8

struct DeformConstants {
  uvec4 counts;  // x: vertices, y: joints (0: not skinned), z: morph targets, w: 0
};

struct SkinInfluence {
  uvec4 joints;
  vec4 weights;  // sum to 1
};

#ifdef __cplusplus
}  // namespace celvk::gpu
#endif

#endif  // CELVK_SHADERS_SHARED_INTERFACE_H
