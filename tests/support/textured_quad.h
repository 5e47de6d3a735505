// A quad over x, y in -1..1 facing +z for the texture tests: its first texture coordinates
// run 0..1 left to right (v down the image, top to bottom), its second set mirrors u.
#pragma once

#include "engine/scene/mesh.h"

namespace celvk::test {

inline Mesh texturedQuad() {
  Mesh mesh;
  mesh.name = "quad";
  for (const glm::vec2 corner :
       {glm::vec2(0, 0), glm::vec2(1, 0), glm::vec2(1, 1), glm::vec2(0, 1)}) {
    Vertex vertex = makeVertex({corner.x * 2.0f - 1.0f, corner.y * 2.0f - 1.0f, 0.0f}, {0, 0, 1});
    vertex.texcoord = {corner.x, 1.0f - corner.y};
    vertex.texcoord1 = {1.0f - corner.x, 1.0f - corner.y};
    mesh.vertices.push_back(vertex);
  }
  mesh.indices = {0, 1, 2, 0, 2, 3};
  return mesh;
}

}  // namespace celvk::test
