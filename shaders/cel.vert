// cel, vertex stage: the paper's colour c and raw intensity, interpolated unquantized.
#version 460
#extension GL_GOOGLE_include_directive : require
#define CELVK_VERTEX_STAGE  // before every include: they declare per stage
#define CELVK_BASE_UV       // material_textures.glsl
#include "common.glsl"
#include "lighting.glsl"
#include "transform.glsl"
#include "toon_features.glsl"
#include "normal_depth.glsl"

layout(location = 0) out vec4 outBaseColor;
// x: the raw intensity; yzw (TOON_SHADE, TOON_MTOON only): the vertex colour, which
// multiplies the shade colour per fragment as it does c. Packed into the slots the paper's
// cel has anyway: three more varyings (shade, material, vertex colour) made it 7 % slower
// on llvmpipe even unused (celvk-bench cel over flat 1.12x with them, 1.05x without).
layout(location = 1) out vec4 outIntensity;
layout(location = 2) out vec4 outTexcoord;
// xyz: for the toon highlights only; w (TOON_SHADE, TOON_MTOON only): the material index.
layout(location = 3) out vec4 outEyePosition;
#ifdef CELVK_SHADOW_TERMS
// The shadowed cel pipeline's build: the intensity split by light (celLightTerms), which
// the fragment stage weighs by each light's visibility there.
layout(location = 4) out vec4 outLightTerms[2];
#endif

void main() {
  EyeVertex v = transformVertex();
  writeOutlineVaryings(v.position, v.normal);
  vec4 diffuse = vertexDiffuse(vertexMaterial());
  vec3 baseColor;
  float intensity;
  celInputs(v.position, v.normal, diffuse.rgb, baseColor, intensity);
  outIntensity.x = intensity;
  outBaseColor = vec4(baseColor, diffuse.a);
  outTexcoord = inTexcoord;
  outEyePosition.xyz = v.position;
  outEyePosition.w = float(inMaterial);  // for alphaMode MASK and the toon options
#ifdef CELVK_SHADOW_TERMS
  float terms[MAX_LIGHTS];
  celLightTerms(v.position, v.normal, terms);
  outLightTerms[0] = vec4(terms[0], terms[1], terms[2], terms[3]);
  outLightTerms[1] = vec4(terms[4], terms[5], terms[6], terms[7]);
#endif
  // Written only for the options that read them: the paper's cel passes nothing more.
  outIntensity.yzw = inColor.rgb;  // for unlit materials and the shade options
}
