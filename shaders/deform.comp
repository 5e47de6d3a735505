// The skin and morph pre-pass: one invocation per vertex of a deformed object. Morph
// offsets first, then linear blend skinning (glTF 3.7.3: the joints' matrices mixed by
// the weights), normals by the joints' normal matrices, so that every later pass (shadow,
// scene, outline hull) draws the posed vertices unchanged.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared/interface.h"

layout(local_size_x = DEFORM_GROUP_SIZE) in;

layout(push_constant) uniform DeformBlock {
  DeformConstants deform;
};

layout(std430, set = 0, binding = BINDING_DEFORM_BASE_VERTICES) readonly buffer BaseVertices {
  uint baseVertices[];
};
layout(std430, set = 0, binding = BINDING_DEFORM_BASE_WELDED) readonly buffer BaseWelded {
  float baseWelded[];
};
layout(std430, set = 0, binding = BINDING_DEFORM_INFLUENCES) readonly buffer Influences {
  SkinInfluence influences[];
};
layout(std430, set = 0, binding = BINDING_DEFORM_TARGETS) readonly buffer Targets {
  vec4 targets[];
};
layout(std430, set = 0, binding = BINDING_DEFORM_JOINTS) readonly buffer Joints {
  mat4 joints[];
};
layout(std430, set = 0, binding = BINDING_DEFORM_WEIGHTS) readonly buffer Weights {
  float weights[];
};
layout(std430, set = 0, binding = BINDING_DEFORM_OUT_VERTICES) writeonly buffer OutVertices {
  uint outVertices[];
};
layout(std430, set = 0, binding = BINDING_DEFORM_OUT_WELDED) writeonly buffer OutWelded {
  float outWelded[];
};

const uint kVertexWords = 12u;  // Vertex: position, normal, two texcoords, colour, material

vec3 readVec3(uint word) {
  return uintBitsToFloat(uvec3(baseVertices[word], baseVertices[word + 1u],
                               baseVertices[word + 2u]));
}

void writeVec3(uint word, vec3 value) {
  const uvec3 bits = floatBitsToUint(value);
  outVertices[word] = bits.x;
  outVertices[word + 1u] = bits.y;
  outVertices[word + 2u] = bits.z;
}

vec3 unitOr(vec3 v, vec3 fallback) {
  const float len = length(v);
  return len > 1e-20 ? v / len : fallback;
}

void main() {
  const uint vertex = gl_GlobalInvocationID.x;
  const uint vertexCount = deform.counts.x;
  if (vertex >= vertexCount) return;
  const uint word = vertex * kVertexWords;
  vec3 position = readVec3(word);
  vec3 normal = readVec3(word + 3u);
  vec3 welded = vec3(baseWelded[vertex * 3u], baseWelded[vertex * 3u + 1u],
                     baseWelded[vertex * 3u + 2u]);

  for (uint t = 0u; t < deform.counts.z; ++t) {
    const float weight = weights[t];
    if (weight == 0.0) continue;
    const uint pair = (t * vertexCount + vertex) * 2u;
    position += weight * targets[pair].xyz;
    normal += weight * targets[pair + 1u].xyz;
    welded += weight * targets[pair + 1u].xyz;
  }

  const uint jointCount = deform.counts.y;
  if (jointCount > 0u) {
    const SkinInfluence influence = influences[vertex];
    mat4 skin = mat4(0.0);
    mat3 normalSkin = mat3(0.0);
    for (int k = 0; k < 4; ++k) {
      const uint joint = min(influence.joints[k], jointCount - 1u);
      skin += influence.weights[k] * joints[joint * 2u];
      normalSkin += influence.weights[k] * mat3(joints[joint * 2u + 1u]);
    }
    position = (skin * vec4(position, 1.0)).xyz;
    normal = normalSkin * normal;
    welded = normalSkin * welded;
  }
  normal = unitOr(normal, vec3(0.0, 0.0, 1.0));
  welded = unitOr(welded, normal);

  writeVec3(word, position);
  writeVec3(word + 3u, normal);
  for (uint w = 6u; w < kVertexWords; ++w) outVertices[word + w] = baseVertices[word + w];
  outWelded[vertex * 3u] = welded.x;
  outWelded[vertex * 3u + 1u] = welded.y;
  outWelded[vertex * 3u + 2u] = welded.z;
}
