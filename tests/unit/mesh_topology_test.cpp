// Unit tests for isClosedSurface(): it decides whether the back faces of a double-sided
// mesh may be culled, so an open or inconsistently wound mesh must never pass.
#include "engine/scene/mesh_topology.h"

#include <gtest/gtest.h>

#include <utility>

#include "engine/scene/builtin_meshes.h"

namespace celvk {
namespace {

TEST(IsClosedSurface, TheBuiltinMeshesAreClosed) {
  for (const BuiltinMeshInfo& info : builtinMeshes())
    for (std::uint32_t detail : {0u, 1u, 3u}) {
      const std::optional<Mesh> mesh = makeBuiltinMesh(info.name, detail);
      ASSERT_TRUE(mesh.has_value());
      EXPECT_TRUE(isClosedSurface(*mesh)) << info.name << " detail " << detail;
    }
}

TEST(IsClosedSurface, TheCubeIsClosedThroughItsSplitCorners) {
  // 24 vertices, 4 per face: only welding by position joins the faces.
  EXPECT_TRUE(isClosedSurface(makeCube(1.0f)));
}

TEST(IsClosedSurface, AHoleMakesItOpen) {
  Mesh cube = makeCube(1.0f);
  cube.indices.resize(cube.indices.size() - 3);
  EXPECT_FALSE(isClosedSurface(cube));
}

TEST(IsClosedSurface, OneFlippedTriangleMakesItInconsistent) {
  Mesh cube = makeCube(1.0f);
  std::swap(cube.indices[1], cube.indices[2]);
  EXPECT_FALSE(isClosedSurface(cube));
}

TEST(IsClosedSurface, ADoubledTriangleIsNotClosed) {
  Mesh cube = makeCube(1.0f);
  cube.indices.insert(cube.indices.end(), cube.indices.begin(), cube.indices.begin() + 3);
  EXPECT_FALSE(isClosedSurface(cube));
}

TEST(IsClosedSurface, AFlatSheetIsOpenButBothWindingsTogetherClose) {
  Mesh sheet;
  for (const glm::vec3& p : {glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)})
    sheet.vertices.push_back(makeVertex(p, glm::vec3(0, 0, 1)));
  sheet.indices = {0, 1, 2};
  EXPECT_FALSE(isClosedSurface(sheet));
  // Front and back of the sheet: from either side one of them faces the eye, so culling
  // the other changes nothing.
  sheet.indices = {0, 1, 2, 0, 2, 1};
  EXPECT_TRUE(isClosedSurface(sheet));
}

TEST(IsClosedSurface, AnEmptyMeshIsNotClosed) {
  EXPECT_FALSE(isClosedSurface(Mesh{}));
}

}  // namespace
}  // namespace celvk
