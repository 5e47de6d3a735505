// Runtime checks of the CPU/GPU interface beyond the offsets gpu_layout.h static_asserts:
// std140 size rules, the limits and set numbers, and the mat3 -> mat3x4 packing the shader
// reads back with mat3(draw.normalMatrix). Including gpu_layout.h compiles its static_asserts.
#include "engine/render/gpu_layout.h"

#include <gtest/gtest.h>

#include <cstddef>
#include <set>
#include <type_traits>

#include <glm/glm.hpp>

#include "engine/scene/camera.h"
#include "engine/scene/mesh.h"

namespace celvk {
namespace {

constexpr std::size_t kStd140Alignment = 16;  // a UBO struct's base alignment is vec4's

TEST(GpuLayout, UniformStructSizesAreStd140Multiples) {
  // std140 rounds a struct up to a multiple of 16, so a C++ size that is not one means the
  // buffer the CPU fills is shorter than the block the GPU reads (or an array stride is off).
  EXPECT_EQ(sizeof(gpu::FrameUniforms) % kStd140Alignment, 0u);
  EXPECT_EQ(sizeof(gpu::Light) % kStd140Alignment, 0u);
  EXPECT_EQ(sizeof(gpu::LightsUniforms) % kStd140Alignment, 0u);
  EXPECT_EQ(sizeof(gpu::MaterialUniforms) % kStd140Alignment, 0u);
  EXPECT_EQ(sizeof(gpu::ToonMaterialUniforms) % kStd140Alignment, 0u);
}

TEST(GpuLayout, MembersAreVec4Sized) {
  // No vec3, no scalars: every UBO member the C++ side declares is a whole vec4 or mat4.
  EXPECT_EQ(sizeof(gpu::vec4), 16u);
  EXPECT_EQ(sizeof(gpu::uvec4), 16u);
  EXPECT_EQ(sizeof(gpu::mat4), 64u);
  EXPECT_EQ(sizeof(gpu::mat3x4), 48u);  // three vec4 columns: std140's mat3
  EXPECT_EQ(sizeof(gpu::FrameUniforms), 2 * sizeof(gpu::mat4) + sizeof(gpu::uvec4) +
                                            6 * sizeof(gpu::vec4) +
                                            MAX_FACE_SHADOWS * sizeof(gpu::FaceShadowHead));
  EXPECT_EQ(sizeof(gpu::FaceShadowHead), 2 * sizeof(gpu::vec4));
  EXPECT_EQ(sizeof(gpu::Light), 9 * sizeof(gpu::vec4));
  EXPECT_EQ(sizeof(gpu::MaterialUniforms), 4 * sizeof(gpu::vec4));
  EXPECT_EQ(sizeof(gpu::ToonMaterialUniforms), 4 * sizeof(gpu::vec4));
  EXPECT_EQ(sizeof(gpu::TextureSetUniforms), (2 * MATERIAL_TEXTURE_COUNT + 3) * sizeof(gpu::vec4));
}

TEST(GpuLayout, LightArrayMatchesMaxLights) {
  EXPECT_GE(MAX_LIGHTS, 1);
  constexpr std::size_t arrayLength = std::extent_v<decltype(gpu::LightsUniforms::lights)>;
  EXPECT_EQ(arrayLength, static_cast<std::size_t>(MAX_LIGHTS));
  EXPECT_EQ(sizeof(gpu::LightsUniforms),
            offsetof(gpu::LightsUniforms, lights) + arrayLength * sizeof(gpu::Light));
  // The array stride is the struct size (a multiple of 16, as std140 requires).
  gpu::LightsUniforms lights{};
  const auto* base = reinterpret_cast<const std::byte*>(&lights);
  EXPECT_EQ(reinterpret_cast<const std::byte*>(&lights.lights[1]) - base,
            static_cast<std::ptrdiff_t>(16 + sizeof(gpu::Light)));
}

TEST(GpuLayout, SetsAndBindingsAreDistinct) {
  EXPECT_NE(SET_FRAME, SET_MATERIAL);
  EXPECT_NE(SET_SHADOW, SET_FRAME);
  EXPECT_NE(SET_SHADOW, SET_MATERIAL);
  for (const int binding :
       {BINDING_FRAME_UNIFORMS, BINDING_LIGHTS, BINDING_TOON_RAMP, BINDING_TOON_XTOON})
    EXPECT_NE(binding, BINDING_SHADOWS);
  // Two bindings in the same set must differ.
  EXPECT_NE(BINDING_FRAME_UNIFORMS, BINDING_LIGHTS);
  const std::set<int> materialBindings{BINDING_MATERIALS, BINDING_MATERIAL_TEXTURES,
                                       BINDING_TOON_MATERIALS, BINDING_TEXTURE_SET};
  EXPECT_EQ(materialBindings.size(), 4u);
  for (const int binding : {BINDING_FRAME_UNIFORMS, BINDING_LIGHTS})
    for (const int lookup : {BINDING_TOON_RAMP, BINDING_TOON_XTOON}) EXPECT_NE(binding, lookup);
  EXPECT_NE(BINDING_TOON_RAMP, BINDING_TOON_XTOON);
  const std::set<int> locations{LOCATION_POSITION, LOCATION_NORMAL, LOCATION_TEXCOORD,
                                LOCATION_COLOR, LOCATION_MATERIAL};
  EXPECT_EQ(locations.size(), 5u);
}

TEST(GpuLayout, VertexColorIsRgba8WithRedInTheLowByte) {
  // The pipeline reads Vertex::color as R8G8B8A8_UNORM: byte 0 of the uint is red.
  gpu::Vertex vertex{};
  vertex.color = 0x44332211u;
  const auto* bytes = reinterpret_cast<const unsigned char*>(&vertex.color);
  EXPECT_EQ(bytes[0], 0x11);
  EXPECT_EQ(bytes[3], 0x44);
}

TEST(GpuLayout, DrawConstantsFitGuaranteedPushConstants) {
  EXPECT_LE(sizeof(gpu::DrawConstants), 128u);
  EXPECT_EQ(sizeof(gpu::DrawConstants) % 4, 0u);  // push-constant ranges are multiples of 4
}

TEST(GpuLayout, VertexIsTightlyPackedAndTheMeshVertex) {
  // gpu_scene uploads Mesh::vertices byte for byte with the pipeline's stride sizeof(gpu::Vertex).
  EXPECT_TRUE((std::is_same_v<Vertex, gpu::Vertex>));
  // position 3 + normal 3 + two texcoords of 2 floats, packed colour and material index: 12
  // words (deform.comp's kVertexWords).
  EXPECT_EQ(sizeof(gpu::Vertex), 12 * sizeof(std::uint32_t));
  EXPECT_TRUE(std::is_trivially_copyable_v<gpu::Vertex>);
}

TEST(GpuLayout, Mat3x4FromMat3KeepsTheUpperRows) {
  // The shader reads mat3(draw.normalMatrix): rows 0..2 of each column. glm::mat3x4(mat3) must
  // put m[c][r] at [c][r] and zero the padding row.
  glm::mat3 m;
  for (int column = 0; column < 3; ++column)
    for (int row = 0; row < 3; ++row)
      m[column][row] = static_cast<float>(1 + 3 * column + row);  // 1..9, all distinct
  const gpu::mat3x4 packed(m);
  for (int column = 0; column < 3; ++column) {
    for (int row = 0; row < 3; ++row)
      EXPECT_EQ(packed[column][row], m[column][row]) << "column " << column << " row " << row;
    EXPECT_EQ(packed[column][3], 0.0f) << "column " << column;
  }
  // And the bytes: column c starts at 16 c, as std140 lays out a mat3.
  const auto* floats = reinterpret_cast<const float*>(&packed);
  EXPECT_EQ(floats[4], m[1][0]);
  EXPECT_EQ(floats[8], m[2][0]);
  EXPECT_EQ(floats[9], m[2][1]);
  // Round trip: the GLSL mat3() of it is the original.
  EXPECT_EQ(glm::mat3(packed), m);
}

TEST(GpuLayout, DrawConstantsCarryTheEyeNormalMatrix) {
  // What gpu_scene writes for a non-uniform scale: diag(2,1,1) -> normal matrix diag(0.5,1,1).
  const glm::mat4 model(glm::vec4(2, 0, 0, 0), glm::vec4(0, 1, 0, 0), glm::vec4(0, 0, 1, 0),
                        glm::vec4(0, 0, 0, 1));
  const gpu::DrawConstants draw{
      .model = model, .normalMatrix = glm::mat3x4(eyeNormalMatrix(glm::mat4(1.0f), model))};
  EXPECT_FLOAT_EQ(draw.normalMatrix[0][0], 0.5f);
  EXPECT_FLOAT_EQ(draw.normalMatrix[1][1], 1.0f);
  EXPECT_FLOAT_EQ(draw.normalMatrix[2][2], 1.0f);
  EXPECT_EQ(draw.normalMatrix[0][3], 0.0f);
  EXPECT_EQ(draw.model[0][0], 2.0f);
}

}  // namespace
}  // namespace celvk
