// Unit tests for the camera's eye-space transforms against hand-computed values, the Vulkan
// conventions of its projection (depth 0..1, y down), and the framing of a model by
// frameSphere / makeSingleModelScene. Pure CPU, no Vulkan.
#include "engine/scene/camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/scene/builtin_meshes.h"
#include "engine/scene/builtin_scene.h"

namespace celvk {
namespace {

constexpr float kTolerance = 1e-5f;

std::string text(const glm::vec3& v) {
  // snprintf rather than "(" + std::string: g++ 12 warns falsely (-Wrestrict) on the latter.
  char buffer[96];
  std::snprintf(buffer, sizeof(buffer), "(%g, %g, %g)", v.x, v.y, v.z);
  return buffer;
}

void expectNear(const glm::vec3& actual, const glm::vec3& expected, float tolerance = kTolerance) {
  EXPECT_NEAR(actual.x, expected.x, tolerance) << text(actual) << " vs " << text(expected);
  EXPECT_NEAR(actual.y, expected.y, tolerance) << text(actual) << " vs " << text(expected);
  EXPECT_NEAR(actual.z, expected.z, tolerance) << text(actual) << " vs " << text(expected);
}

void expectParallel(const glm::vec3& actual, const glm::vec3& expected) {
  // Same direction, not just the same line: the normal must not flip.
  expectNear(glm::normalize(actual), glm::normalize(expected));
}

Camera cameraAt(const glm::vec3& eye, const glm::vec3& target, const glm::vec3& up) {
  Camera camera;
  camera.eye = eye;
  camera.target = target;
  camera.up = up;
  return camera;
}

glm::vec4 clipOf(const Camera& camera, float aspect, const glm::vec3& eyePosition) {
  return camera.projection(aspect) * glm::vec4(eyePosition, 1.0f);
}

// glm::lookAt (right-handed): forward f = normalize(target - eye), right s = normalize(f x up),
// up u = s x f; eye coordinates are (s . d, u . d, -f . d) with d = world - eye.

// A turntable's camera: the eye goes round the target about the up axis, at the same
// distance and height, counter-clockwise seen from above; half a turn sees the far side.
TEST(CameraOrbit, TurnsTheEyeAboutTheUpAxisThroughTheTarget) {
  const Camera camera{.eye = {1.0f, 1.5f, 5.0f}, .target = {1.0f, 0.5f, 1.0f}};
  expectNear(orbitAboutUp(camera, 90.0f).eye, {5.0f, 1.5f, 1.0f});    // +z side to +x
  expectNear(orbitAboutUp(camera, 180.0f).eye, {1.0f, 1.5f, -3.0f});  // from behind
  expectNear(orbitAboutUp(camera, 360.0f).eye, camera.eye, 1e-4f);
  const Camera turned = orbitAboutUp(camera, 37.0f);
  EXPECT_NEAR(glm::length(turned.eye - turned.target), glm::length(camera.eye - camera.target),
              kTolerance);
  EXPECT_NEAR(turned.eye.y, camera.eye.y, kTolerance);
  EXPECT_EQ(turned.target, camera.target);
  EXPECT_EQ(turned.up, camera.up);
  EXPECT_EQ(turned.verticalFovDegrees, camera.verticalFovDegrees);
  // About a tilted up vector the eye stays in the plane across it.
  const Camera rolled{.eye = {0.0f, 0.0f, 4.0f}, .up = {1.0f, 0.0f, 0.0f}};
  expectNear(orbitAboutUp(rolled, 180.0f).eye, {0.0f, 0.0f, -4.0f});
  expectNear(orbitAboutUp(rolled, 90.0f).eye, {0.0f, -4.0f, 0.0f});  // right-handed about +x
}

// Time into a turntable: the fraction of a turn, whole turns exactly the start again.
TEST(CameraOrbit, ATurntableAtATimeIsThatFractionOfATurn) {
  const Camera camera{.eye = {1.0f, 1.5f, 5.0f}, .target = {1.0f, 0.5f, 1.0f}};
  expectNear(turntableCamera(camera, 8.0f, 2.0f).eye, orbitAboutUp(camera, 90.0f).eye);
  expectNear(turntableCamera(camera, 8.0f, 12.0f).eye, orbitAboutUp(camera, 180.0f).eye);
  EXPECT_EQ(turntableCamera(camera, 8.0f, 16.0f).eye, turntableCamera(camera, 8.0f, 0.0f).eye);
  EXPECT_EQ(turntableCamera(camera, 2.5f, 5.0f).eye, turntableCamera(camera, 2.5f, 0.0f).eye);
}

TEST(CameraView, LookingDownMinusZIsATranslation) {
  // f = (0,0,-1), s = (0,0,-1) x (0,1,0) = (1,0,0), u = (0,1,0).
  // d = (1,2,3) - (0,0,5) = (1,2,-2) -> (1, 2, -(-1 * -2)) = (1, 2, -2).
  const Camera camera = cameraAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0});
  expectNear(toEyeSpace(camera.view(), {1, 2, 3}), {1, 2, -2});
  expectNear(toEyeSpace(camera.view(), {0, 0, 0}), {0, 0, -5});
  expectNear(toEyeSpace(camera.view(), {0, 0, 5}), {0, 0, 0});
}

TEST(CameraView, LookingDownMinusXTurnsPlusZToTheLeft) {
  // eye (5,0,0): f = (-1,0,0), s = (-1,0,0) x (0,1,0) = (0*0 - 0*1, 0*0 - (-1)*0, -1*1 - 0*0)
  // = (0,0,-1), u = s x f = (0,0,-1) x (-1,0,0) = (0,1,0).
  // world (0,0,1): d = (-5,0,1): x = s.d = -1, y = u.d = 0, z = -f.d = -5 -> (-1, 0, -5).
  // (World +Z is on the camera's left when it looks down -X with +Y up.)
  const Camera camera = cameraAt({5, 0, 0}, {0, 0, 0}, {0, 1, 0});
  expectNear(toEyeSpace(camera.view(), {0, 0, 1}), {-1, 0, -5});
  // world (0,1,0): d = (-5,1,0): (0, 1, -5).
  expectNear(toEyeSpace(camera.view(), {0, 1, 0}), {0, 1, -5});
  // world (3,0,-2): d = (-2,0,-2): x = 2, y = 0, z = -2 -> (2, 0, -2).
  expectNear(toEyeSpace(camera.view(), {3, 0, -2}), {2, 0, -2});
}

TEST(CameraView, RolledUpVector) {
  // eye (0,0,5), up +X: f = (0,0,-1), s = (0,0,-1) x (1,0,0) = (0,-1,0),
  // u = (0,-1,0) x (0,0,-1) = (1,0,0).
  // world (1,2,3): d = (1,2,-2): x = -2, y = 1, z = -(2) = -2 -> (-2, 1, -2).
  const Camera camera = cameraAt({0, 0, 5}, {0, 0, 0}, {1, 0, 0});
  expectNear(toEyeSpace(camera.view(), {1, 2, 3}), {-2, 1, -2});
}

TEST(CameraView, LookingStraightDown) {
  // eye (0,5,0), up -Z: f = (0,-1,0), s = (0,-1,0) x (0,0,-1) = (1,0,0),
  // u = (1,0,0) x (0,-1,0) = (0,0,-1).
  // world (1,0,-2): d = (1,-5,-2): x = 1, y = 2, z = -(5) = -5 -> (1, 2, -5).
  const Camera camera = cameraAt({0, 5, 0}, {0, 0, 0}, {0, 0, -1});
  expectNear(toEyeSpace(camera.view(), {1, 0, -2}), {1, 2, -5});
}

TEST(CameraView, TargetIsOnTheMinusZAxis) {
  const Camera camera = cameraAt({1, 2, 3}, {4, -2, 3}, {0, 1, 0});
  // |target - eye| = |(3,-4,0)| = 5.
  expectNear(toEyeSpace(camera.view(), camera.target), {0, 0, -5});
}

TEST(EyeNormalMatrix, NonUniformScaleUsesInverseTranspose) {
  // model = diag(2,1,1): inverse transpose diag(0.5,1,1); (1,1,0) -> (0.5,1,0). The plain
  // model matrix would give (2,1,0), no longer perpendicular to the scaled surface.
  const glm::mat4 model = glm::scale(glm::mat4(1.0f), {2, 1, 1});
  const glm::mat3 normalMatrix = eyeNormalMatrix(glm::mat4(1.0f), model);
  expectParallel(normalMatrix * glm::vec3(1, 1, 0), {0.5f, 1, 0});
  expectNear(normalMatrix * glm::vec3(1, 1, 0), {0.5f, 1, 0});
}

TEST(EyeNormalMatrix, ScaleThenViewRotation) {
  // view from eye (5,0,0) has rows s = (0,0,-1), u = (0,1,0), -f = (1,0,0) (see above), a pure
  // rotation R, so (R S)^-T = R S^-1: (1,1,0) -> S^-1: (0.5,1,0) -> R: (0, 1, 0.5).
  const glm::mat4 view = cameraAt({5, 0, 0}, {0, 0, 0}, {0, 1, 0}).view();
  const glm::mat4 model = glm::scale(glm::mat4(1.0f), {2, 1, 1});
  expectNear(eyeNormalMatrix(view, model) * glm::vec3(1, 1, 0), {0, 1, 0.5f});
}

TEST(EyeNormalMatrix, RotationOnlyModelIsTheRotation) {
  const glm::mat4 model = glm::rotate(glm::mat4(1.0f), glm::radians(30.0f), {1, 2, 3});
  const glm::mat3 normalMatrix = eyeNormalMatrix(glm::mat4(1.0f), model);
  const glm::mat3 rotation(model);
  for (int column = 0; column < 3; ++column)
    for (int row = 0; row < 3; ++row)
      EXPECT_NEAR(normalMatrix[column][row], rotation[column][row], kTolerance)
          << "column " << column << " row " << row;
  // Hand-computed: a quarter turn about +Z sends the normal (1,0,0) to (0,1,0).
  const glm::mat4 quarterTurn = glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), {0, 0, 1});
  expectNear(eyeNormalMatrix(glm::mat4(1.0f), quarterTurn) * glm::vec3(1, 0, 0), {0, 1, 0});
}

TEST(EyeNormalMatrix, TranslationDoesNotMoveNormals) {
  const glm::mat4 model = glm::translate(glm::mat4(1.0f), {10, -3, 7});
  const glm::mat4 view = cameraAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0}).view();
  expectNear(eyeNormalMatrix(view, model) * glm::vec3(0, 0, 1), {0, 0, 1});
}

TEST(EyeNormalMatrix, NormalsStayPerpendicularToTransformedTangents) {
  // A general affine model and view: whatever the matrices, a tangent t with t . n = 0 maps to
  // (view * model) t, and the mapped normal must stay perpendicular to it.
  glm::mat4 model = glm::translate(glm::mat4(1.0f), {1, 2, 3});
  model = glm::rotate(model, glm::radians(40.0f), {0, 1, 1});
  model = glm::scale(model, {3.0f, 0.5f, 1.5f});
  const glm::mat4 view = cameraAt({2, 3, 6}, {0, 1, 0}, {0, 1, 0}).view();
  const glm::mat3 normalMatrix = eyeNormalMatrix(view, model);
  const glm::mat3 linear(view * model);
  const glm::vec3 normal = glm::normalize(glm::vec3(1, 2, -1));
  for (const glm::vec3 tangent : {glm::vec3(2, -1, 0), glm::vec3(1, 0, 1), glm::vec3(0, 1, 2)}) {
    ASSERT_NEAR(glm::dot(tangent, normal), 0.0f, kTolerance);
    const glm::vec3 eyeTangent = glm::normalize(linear * tangent);
    const glm::vec3 eyeNormal = glm::normalize(normalMatrix * normal);
    EXPECT_NEAR(glm::dot(eyeTangent, eyeNormal), 0.0f, 1e-4f) << text(tangent);
  }
}

TEST(CameraProjection, NearPlaneIsDepthZeroFarPlaneIsDepthOne) {
  Camera camera;
  camera.nearPlane = 0.5f;
  camera.farPlane = 20.0f;
  const glm::vec4 nearPoint = clipOf(camera, 1.5f, {0, 0, -0.5f});
  const glm::vec4 farPoint = clipOf(camera, 1.5f, {0, 0, -20.0f});
  EXPECT_NEAR(nearPoint.z / nearPoint.w, 0.0f, kTolerance);  // OpenGL's convention gives -1
  EXPECT_NEAR(farPoint.z / farPoint.w, 1.0f, kTolerance);
  EXPECT_GT(nearPoint.w, 0.0f);
  EXPECT_GT(farPoint.w, 0.0f);
}

TEST(CameraProjection, HandComputedDepth) {
  // Right-handed, depth 0..1: depth = f / (f - n) * (1 - n / -z). n = 1, f = 3, z = -2:
  // 3 / 2 * (1 - 1 / 2) = 0.75 (OpenGL's -1..1 convention would give 0.5).
  Camera camera;
  camera.nearPlane = 1.0f;
  camera.farPlane = 3.0f;
  const glm::vec4 clip = clipOf(camera, 1.0f, {0, 0, -2});
  EXPECT_NEAR(clip.w, 2.0f, kTolerance);
  EXPECT_NEAR(clip.z / clip.w, 0.75f, kTolerance);
}

TEST(CameraProjection, YPointsDown) {
  Camera camera;
  const glm::vec4 above = clipOf(camera, 1.0f, {0, 1, -5});
  EXPECT_LT(above.y, 0.0f);
  EXPECT_GT(above.w, 0.0f);
  const glm::vec4 below = clipOf(camera, 1.0f, {0, -1, -5});
  EXPECT_GT(below.y, 0.0f);
  // x is not flipped: right stays right.
  EXPECT_GT(clipOf(camera, 1.0f, {1, 0, -5}).x, 0.0f);
}

TEST(CameraProjection, HandComputedFieldOfViewAndAspect) {
  // fov 90: 1 / tan(45) = 1, so eye (0,1,-2) -> clip y = -1 (flipped), w = 2, NDC y = -0.5.
  // aspect 2: x scale 1 / (2 * 1) = 0.5, so eye (1,0,-2) -> clip x = 0.5, NDC x = 0.25.
  Camera camera;
  camera.verticalFovDegrees = 90.0f;
  const glm::vec4 up = clipOf(camera, 2.0f, {0, 1, -2});
  EXPECT_NEAR(up.y / up.w, -0.5f, kTolerance);
  const glm::vec4 right = clipOf(camera, 2.0f, {1, 0, -2});
  EXPECT_NEAR(right.x / right.w, 0.25f, kTolerance);
}

struct FramingCase {
  glm::vec3 eye;
  glm::vec3 target;
  float fovDegrees;
  glm::vec3 center;
  float radius;
};

TEST(FrameSphere, TargetsCentreKeepsDirectionAndFits) {
  const FramingCase cases[] = {
      {{0, 0, 4}, {0, 0, 0}, 45.0f, {0, 0, 0}, 1.0f},
      {{0, 1.5f, 4}, {0, 0, 0}, 45.0f, {3, -2, 1}, 0.25f},
      {{10, 10, 10}, {1, 1, 1}, 30.0f, {-5, 0, 2}, 100.0f},
      {{0, 0, -3}, {0, 0, 0}, 90.0f, {0, 0, 0}, 2.0f},
      {{1, 0, 0}, {0, 0, 0}, 120.0f, {0, 1, 0}, 0.01f},
      {{0, 5, 1}, {0, 0, 0}, 10.0f, {0, 0, 0}, 1.3f},
  };
  for (const FramingCase& c : cases) {
    SCOPED_TRACE("fov " + std::to_string(c.fovDegrees) + " radius " + std::to_string(c.radius));
    Camera camera = cameraAt(c.eye, c.target, {0, 1, 0});
    camera.verticalFovDegrees = c.fovDegrees;
    const glm::vec3 direction = glm::normalize(c.eye - c.target);
    frameSphere(camera, c.center, c.radius);

    expectNear(camera.target, c.center);
    expectNear(glm::normalize(camera.eye - camera.target), direction);
    const float distance = glm::length(camera.eye - camera.target);
    const float halfFov = glm::radians(c.fovDegrees) * 0.5f;
    // The silhouette's half-angle asin(r / d) fits inside half the vertical fov.
    EXPECT_GE(distance * std::sin(halfFov), c.radius);
    EXPECT_GT(camera.nearPlane, 0.0f);
    EXPECT_LT(camera.nearPlane, distance - c.radius);
    EXPECT_LT(distance + c.radius, camera.farPlane);

    // Every point of the sphere lands inside the square view volume (aspect 1).
    const glm::mat4 viewProjection = camera.projection(1.0f) * camera.view();
    const glm::vec3 axes[] = {{1, 0, 0},
                              {-1, 0, 0},
                              {0, 1, 0},
                              {0, -1, 0},
                              {0, 0, 1},
                              {0, 0, -1},
                              glm::normalize(glm::vec3(1, 1, 1)),
                              glm::normalize(glm::vec3(-1, 2, -1))};
    for (const glm::vec3& axis : axes) {
      const glm::vec4 clip = viewProjection * glm::vec4(c.center + c.radius * axis, 1.0f);
      ASSERT_GT(clip.w, 0.0f) << text(axis);
      const glm::vec3 ndc = glm::vec3(clip) / clip.w;
      EXPECT_LE(std::abs(ndc.x), 1.0f) << text(axis);
      EXPECT_LE(std::abs(ndc.y), 1.0f) << text(axis);
      EXPECT_GT(ndc.z, 0.0f) << text(axis);
      EXPECT_LT(ndc.z, 1.0f) << text(axis);
    }
  }
}

TEST(FrameSphere, EyeOnTargetFallsBackToPlusZ) {
  Camera camera = cameraAt({2, 2, 2}, {2, 2, 2}, {0, 1, 0});
  frameSphere(camera, {0, 0, 0}, 1.0f);
  expectNear(camera.target, {0, 0, 0});
  expectNear(glm::normalize(camera.eye - camera.target), {0, 0, 1});
  EXPECT_GT(camera.nearPlane, 0.0f);
  EXPECT_LT(camera.nearPlane, camera.farPlane);
}

TEST(FrameSphere, ZeroRadiusStillGivesAValidFrustum) {
  Camera camera;
  frameSphere(camera, {1, 2, 3}, 0.0f);
  expectNear(camera.target, {1, 2, 3});
  EXPECT_GT(glm::length(camera.eye - camera.target), 0.0f);
  EXPECT_GT(camera.nearPlane, 0.0f);
  EXPECT_LT(camera.nearPlane, camera.farPlane);
}

Mesh meshOf(std::initializer_list<glm::vec3> positions) {
  Mesh mesh;
  for (const glm::vec3& position : positions) mesh.vertices.push_back({position, {0, 0, 1}});
  return mesh;
}

TEST(BoundingRadius, UnitSphereHasRadiusOne) {
  EXPECT_NEAR(boundingRadius(makeSphere(32, 16), {0, 0, 0}), 1.0f, 1e-5f);
  EXPECT_NEAR(boundingRadius(makeSphere(5, 3), {0, 0, 0}), 1.0f, 1e-5f);
}

TEST(BoundingRadius, FarthestVertexFromTheGivenCentre) {
  const Mesh mesh = meshOf({{1, 0, 0}, {-3, 0, 0}, {0, 2, 0}});
  // From the origin: max(1, 3, 2) = 3.
  EXPECT_NEAR(boundingRadius(mesh, {0, 0, 0}), 3.0f, kTolerance);
  // From (-1,0,0): max(2, 2, sqrt(1 + 4)) = sqrt(5).
  EXPECT_NEAR(boundingRadius(mesh, {-1, 0, 0}), std::sqrt(5.0f), kTolerance);
  EXPECT_EQ(boundingRadius(Mesh{}, {0, 0, 0}), 0.0f);
}

TEST(SingleModelScene, OneOfEach) {
  Material material;
  material.diffuse = {0.1f, 0.2f, 0.3f};
  Light light;
  light.position = {-4, 5, 6};
  const Scene scene = makeSingleModelScene(makeSphere(16, 8), material, light);
  ASSERT_EQ(scene.meshes.size(), 1u);
  ASSERT_EQ(scene.materials.size(), 1u);
  ASSERT_EQ(scene.lights.size(), 1u);
  ASSERT_EQ(scene.objects.size(), 1u);
  EXPECT_EQ(scene.objects[0].mesh, 0u);
  ASSERT_EQ(scene.models.size(), 1u);
  EXPECT_EQ(scene.models[0].objectCount, 1u);
  for (const Vertex& vertex : scene.meshes[0].vertices) EXPECT_EQ(vertex.material, 0u);
  EXPECT_EQ(scene.objects[0].transform, glm::mat4(1.0f));
  EXPECT_EQ(scene.meshes[0].vertices.size(), makeSphere(16, 8).vertices.size());
  expectNear(scene.materials[0].diffuse, {0.1f, 0.2f, 0.3f});
  expectNear(scene.lights[0].position, {-4, 5, 6});
}

TEST(SingleModelScene, CameraFramesTheModelsBounds) {
  // A unit sphere moved to (3,0,0): bounds centre (3,0,0), radius 1.
  Mesh mesh = makeSphere(16, 8);
  for (Vertex& vertex : mesh.vertices) vertex.position += glm::vec3(3, 0, 0);
  const Scene scene = makeSingleModelScene(std::move(mesh), Material{}, Light{});
  expectNear(scene.camera.target, {3, 0, 0});
  // Seen slightly from above: the direction (0, 1.5, 4) the scene starts from.
  expectNear(glm::normalize(scene.camera.eye - scene.camera.target),
             glm::normalize(glm::vec3(0, 1.5f, 4)));
  const float distance = glm::length(scene.camera.eye - scene.camera.target);
  EXPECT_GE(distance * std::sin(glm::radians(scene.camera.verticalFovDegrees) * 0.5f),
            1.0f - kTolerance);
  EXPECT_GT(scene.camera.nearPlane, 0.0f);
  EXPECT_LT(scene.camera.nearPlane, distance - 1.0f);
  EXPECT_GT(scene.camera.farPlane, distance + 1.0f);
}

}  // namespace
}  // namespace celvk
