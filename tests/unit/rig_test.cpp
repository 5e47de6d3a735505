// Posing a rig on the CPU (scene/rig.h) against values worked out by hand: a two-joint
// quad built here (parent and child joint, inverse bind matrices, a clip that turns the
// child), its joint matrices, its 0.5/0.5 vertex, a morph target at a quarter of its
// weight, the bounds that must hold every deformed vertex; a node visited along two paths,
// a node given by a matrix, and finding clips by name and by index.
#include <gtest/gtest.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/scene/mesh.h"
#include "engine/scene/rig.h"
#include "engine/scene/scene.h"
#include "tests/unit/animation_test_support.h"

namespace celvk {
namespace {

using animation_test_support::makeSampler;

constexpr float kRigTolerance = 1e-5f;

void expectVec3(const glm::vec3& actual, const glm::vec3& expected, const std::string& what) {
  EXPECT_NEAR(actual.x, expected.x, kRigTolerance) << what;
  EXPECT_NEAR(actual.y, expected.y, kRigTolerance) << what;
  EXPECT_NEAR(actual.z, expected.z, kRigTolerance) << what;
}

void expectMatrixNear(const glm::mat4& actual, const glm::mat4& expected, const std::string& what) {
  for (int column = 0; column < 4; ++column)
    for (int row = 0; row < 4; ++row)
      EXPECT_NEAR(actual[column][row], expected[column][row], kRigTolerance)
          << what << ", column " << column << " row " << row;
}

// A matrix from its four columns (glm's storage order).
glm::mat4 columns(glm::vec4 c0, glm::vec4 c1, glm::vec4 c2, glm::vec4 c3) {
  return glm::mat4(c0, c1, c2, c3);
}

glm::mat4 translation(float x, float y, float z) {
  return columns({1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {x, y, z, 1});
}

// The quad of the two-joint rig, in the joints' bind space (z = 0):
//   v3 (0,2) ---- v2 (2,2)        v0, v1: joint 0 alone; v2: 0.5 joint 0 + 0.5 joint 1;
//    |              |             v3: joint 1 alone.
//   v0 (0,0) ---- v1 (2,0)        One morph target: v3 moves by (0, 0, 4), the rest not.
Mesh quad() {
  Mesh mesh;
  mesh.name = "quad";
  const glm::vec3 normal(0.0f, 0.0f, 1.0f);
  for (const glm::vec3 p :
       {glm::vec3(0, 0, 0), glm::vec3(2, 0, 0), glm::vec3(2, 2, 0), glm::vec3(0, 2, 0)})
    mesh.vertices.push_back(makeVertex(p, normal));
  mesh.indices = {0, 1, 2, 0, 2, 3};
  mesh.skin.resize(4);
  mesh.skin[0] = {glm::uvec4(0, 0, 0, 0), glm::vec4(1, 0, 0, 0)};
  mesh.skin[1] = {glm::uvec4(0, 0, 0, 0), glm::vec4(1, 0, 0, 0)};
  mesh.skin[2] = {glm::uvec4(0, 1, 0, 0), glm::vec4(0.5f, 0.5f, 0, 0)};
  mesh.skin[3] = {glm::uvec4(1, 0, 0, 0), glm::vec4(1, 0, 0, 0)};
  MorphTarget target;
  target.positions = {glm::vec3(0), glm::vec3(0), glm::vec3(0), glm::vec3(0, 0, 4)};
  mesh.targets = {target};
  return mesh;
}

// The rig of quad():
//   node 0 (file node 0): the parent joint, translation (1,0,0), scale 2.
//   node 1 (file node 1): the child joint under node 0, translation (0,1,0).
//   node 2 (file node 2): the mesh's node, a root, morph weight 0.25 at rest.
// Rest worlds: W0 = T(1,0,0) S(2): p -> 2p + (1,0,0); W1 = W0 T(0,1,0): p -> 2p + (1,2,0).
// Inverse bind matrices are their inverses, written out: IB0: p -> (p - (1,0,0)) / 2 and
// IB1: p -> (p - (1,2,0)) / 2, so that the rest pose's joint matrices are the identity.
// Clip 0 "turn": LINEAR rotation of file node 1 from the identity at t = 0 to 90 degrees
// about z at t = 1. Clip 1 "grow": STEP morph weights of file node 2, 1 from t = 0.
Rig quadRig() {
  Rig rig;
  RigNode parent;
  parent.source = 0;
  parent.translation = {1, 0, 0};
  parent.scale = {2, 2, 2};
  RigNode child;
  child.source = 1;
  child.parent = 0;
  child.translation = {0, 1, 0};
  RigNode holder;
  holder.source = 2;
  holder.weights = {0.25f};
  rig.nodes = {parent, child, holder};

  Skin skin;
  skin.joints = {0, 1};
  skin.inverseBind = {
      columns({0.5f, 0, 0, 0}, {0, 0.5f, 0, 0}, {0, 0, 0.5f, 0}, {-0.5f, 0, 0, 1}),
      columns({0.5f, 0, 0, 0}, {0, 0.5f, 0, 0}, {0, 0, 0.5f, 0}, {-0.5f, -1, 0, 1})};
  rig.skins = {skin};
  rig.objects = {RigObject{.object = 0, .node = 2, .skin = 0}};

  Animation turn;
  turn.name = "turn";
  // Quaternions x, y, z, w: the identity, then 90 degrees about z (sin 45, cos 45).
  turn.samplers = {makeSampler(Interpolation::Linear, {0.0f, 1.0f},
                               {0, 0, 0, 1, 0, 0, 0.70710678f, 0.70710678f}, 4)};
  turn.channels = {AnimationChannel{1, AnimatedProperty::Rotation, 0}};
  turn.duration = 1.0f;
  Animation grow;
  grow.name = "grow";
  grow.samplers = {makeSampler(Interpolation::Step, {0.0f}, {1.0f}, 1)};
  grow.channels = {AnimationChannel{2, AnimatedProperty::Weights, 0}};
  rig.animations = {turn, grow};
  return rig;
}

std::vector<SceneObject> pose(const Rig& rig, std::optional<std::uint32_t> clip, float time,
                              const glm::mat4& placement = glm::mat4(1.0f)) {
  std::vector<SceneObject> objects(1);
  poseRig(rig, clip, time, placement, objects);
  return objects;
}

// J1 at the end of "turn": W1 = W0 T(0,1,0) Rz(90): p -> 2 Rz(90) p + (1,2,0), and
// J1 = W1 IB1: p -> Rz(90) (p - (1,2,0)) + (1,2,0), a quarter turn about (1,2,0).
// Rz(90) maps x to y and y to -x; its translation is (1,2,0) - Rz(90)(1,2,0)
// = (1,2,0) - (-2,1,0) = (3,1,0).
const glm::mat4 kTurnedJoint1 = columns({0, 1, 0, 0}, {-1, 0, 0, 0}, {0, 0, 1, 0}, {3, 1, 0, 1});

TEST(RigPose, JointMatricesAreJointWorldTimesInverseBind) {
  const Rig rig = quadRig();
  // At rest W * IB is the identity for both joints (the inverse binds invert the rest).
  const std::vector<SceneObject> rest = pose(rig, std::nullopt, 0.0f);
  ASSERT_EQ(rest[0].joints.size(), 2u);
  expectMatrixNear(rest[0].joints[0], glm::mat4(1.0f), "rest joint 0");
  expectMatrixNear(rest[0].joints[1], glm::mat4(1.0f), "rest joint 1");
  // t = 0 of "turn" is its first key, the identity rotation: the rest pose again.
  expectMatrixNear(pose(rig, 0, 0.0f)[0].joints[1], glm::mat4(1.0f), "turn t = 0");

  const std::vector<SceneObject> turned = pose(rig, 0, 1.0f);
  ASSERT_EQ(turned[0].joints.size(), 2u);
  expectMatrixNear(turned[0].joints[0], glm::mat4(1.0f), "turn t = 1 joint 0 (not animated)");
  expectMatrixNear(turned[0].joints[1], kTurnedJoint1, "turn t = 1 joint 1");
  // After the clip's end it holds the last key.
  expectMatrixNear(pose(rig, 0, 50.0f)[0].joints[1], kTurnedJoint1, "turn t = 50");

  // Halfway, 45 degrees about (1,2,0): c = s = 0.7071068; translation
  // (1,2,0) - R(1,2,0) = (1 - (c - 2s), 2 - (s + 2c), 0) = (1.7071068, -0.1213203, 0).
  const float c = 0.70710678f;
  expectMatrixNear(
      pose(rig, 0, 0.5f)[0].joints[1],
      columns({c, c, 0, 0}, {-c, c, 0, 0}, {0, 0, 1, 0}, {1.7071068f, -0.1213203f, 0, 1}),
      "turn t = 0.5 joint 1");

  // The placement goes into the skinned object's transform, never into its joints (its
  // node's own transform is ignored, glTF 3.7.3).
  const std::vector<SceneObject> placed = pose(rig, 0, 1.0f, translation(0, 0, 5));
  expectMatrixNear(placed[0].transform, translation(0, 0, 5), "placed transform");
  expectMatrixNear(placed[0].joints[1], kTurnedJoint1, "placed joint 1");
}

TEST(RigPose, DeformedPositionMixesTheJointsByTheirWeights) {
  const Mesh mesh = quad();
  SceneObject turned = pose(quadRig(), 0, 1.0f)[0];
  turned.morphWeights = {0.0f};  // skinning alone here
  // v0, v1 follow joint 0 (the identity): where they are.
  expectVec3(deformedPosition(mesh, turned, 0), {0, 0, 0}, "v0");
  expectVec3(deformedPosition(mesh, turned, 1), {2, 0, 0}, "v1");
  // v2 (2,2,0): 0.5 * I (2,2,0) + 0.5 * J1 (2,2,0); J1 (2,2,0) = (-2 + 3, 2 + 1, 0) = (1,3,0)
  // (one unit right of the pivot turned to one unit above it): (1.5, 2.5, 0).
  expectVec3(deformedPosition(mesh, turned, 2), {1.5f, 2.5f, 0}, "v2, half and half");
  // v3 (0,2,0): J1 (0,2,0) = (0 - 2 + 3, 0 + 0 + 1, 0) = (1,1,0): one unit left of the pivot
  // turned to one unit below it.
  expectVec3(deformedPosition(mesh, turned, 3), {1, 1, 0}, "v3");
}

TEST(RigPose, AMorphWeightOfAQuarterMovesAQuarterOfTheOffset) {
  const Mesh mesh = quad();
  // Not skinned (no joint matrices): v3 (0,2,0) + 0.25 * (0,0,4) = (0,2,1); v2 has no offset.
  SceneObject still;
  still.morphWeights = {0.25f};
  expectVec3(deformedPosition(mesh, still, 3), {0, 2, 1}, "v3, unskinned");
  expectVec3(deformedPosition(mesh, still, 2), {2, 2, 0}, "v2, unskinned");
  // No weights at all: no offset (missing weights are 0).
  expectVec3(deformedPosition(mesh, SceneObject{}, 3), {0, 2, 0}, "v3, no weights");

  // The rig gives its node's rest weight 0.25; morphed first, then skinned: with "turn" at
  // t = 1, J1 (0,2,1) = (0 - 2 + 3, 0 + 1, 1) = (1,1,1).
  const SceneObject turned = pose(quadRig(), 0, 1.0f)[0];
  ASSERT_EQ(turned.morphWeights, (std::vector<float>{0.25f}));
  expectVec3(deformedPosition(mesh, turned, 3), {1, 1, 1}, "v3, morphed then skinned");

  // "grow" sets the weight to 1: the whole offset, (0,2,4) under the rest joints.
  const SceneObject grown = pose(quadRig(), 1, 0.5f)[0];
  ASSERT_EQ(grown.morphWeights, (std::vector<float>{1.0f}));
  expectVec3(deformedPosition(mesh, grown, 3), {0, 2, 4}, "v3, grow");
}

TEST(RigPose, DeformedBoundsHoldEveryDeformedVertex) {
  const Mesh mesh = quad();
  const Rig rig = quadRig();
  const Bounds rest = computeBounds(mesh);
  // At rest (identity joints, weight 0.25): the rest box (0..2, 0..2, 0..0) grown by the
  // quarter offset's z of 1: (0,0,0)..(2,2,1).
  const Bounds atRest = deformedBounds(mesh, rest, pose(rig, std::nullopt, 0.0f)[0]);
  expectVec3(atRest.min, {0, 0, 0}, "rest box min");
  expectVec3(atRest.max, {2, 2, 1}, "rest box max");

  std::vector<SceneObject> poses;
  for (const float t : {0.0f, 0.25f, 0.5f, 0.75f, 1.0f}) poses.push_back(pose(rig, 0, t)[0]);
  poses.push_back(pose(rig, 1, 0.0f)[0]);
  SceneObject negative = pose(rig, 0, 0.6f)[0];
  negative.morphWeights = {-0.5f};  // a negative weight moves the other way
  poses.push_back(negative);
  SceneObject unskinned;
  unskinned.morphWeights = {0.75f};
  poses.push_back(unskinned);
  for (std::size_t p = 0; p < poses.size(); ++p) {
    const Bounds box = deformedBounds(mesh, rest, poses[p]);
    for (std::uint32_t v = 0; v < mesh.vertices.size(); ++v) {
      const glm::vec3 position = deformedPosition(mesh, poses[p], v);
      for (int axis = 0; axis < 3; ++axis) {
        EXPECT_GE(position[axis], box.min[axis] - kRigTolerance) << "pose " << p << " vertex " << v;
        EXPECT_LE(position[axis], box.max[axis] + kRigTolerance) << "pose " << p << " vertex " << v;
      }
    }
  }
}

TEST(RigPose, ANodeReachedAlongTwoPathsMovesInBothByOneChannel) {
  // File node 2 is the child of both file nodes 0 (at x = -5) and 1 (at x = 5): two visits.
  Rig rig;
  RigNode left, right, child;
  left.source = 0;
  left.translation = {-5, 0, 0};
  right.source = 1;
  right.translation = {5, 0, 0};
  child.source = 2;
  RigNode leftChild = child, rightChild = child;
  leftChild.parent = 0;
  rightChild.parent = 1;
  rig.nodes = {left, right, leftChild, rightChild};
  rig.objects = {RigObject{.object = 0, .node = 2}, RigObject{.object = 1, .node = 3}};
  Animation lift;
  lift.name = "lift";
  lift.samplers = {makeSampler(Interpolation::Linear, {0.0f, 1.0f}, {0, 0, 0, 0, 3, 0}, 3)};
  lift.channels = {AnimationChannel{2, AnimatedProperty::Translation, 0}};
  lift.duration = 1.0f;
  rig.animations = {lift};

  std::vector<SceneObject> objects(2);
  poseRig(rig, std::nullopt, 0.0f, glm::mat4(1.0f), objects);
  expectMatrixNear(objects[0].transform, translation(-5, 0, 0), "left path at rest");
  expectMatrixNear(objects[1].transform, translation(5, 0, 0), "right path at rest");
  // t = 1: the child moved by (0,3,0) under each parent; the placement (0,0,10) on top.
  poseRig(rig, 0, 1.0f, translation(0, 0, 10), objects);
  expectMatrixNear(objects[0].transform, translation(-5, 3, 10), "left path lifted");
  expectMatrixNear(objects[1].transform, translation(5, 3, 10), "right path lifted");
  EXPECT_TRUE(objects[0].joints.empty());
  // t = 0.5: halfway, (0,1.5,0), in both.
  poseRig(rig, 0, 0.5f, glm::mat4(1.0f), objects);
  expectMatrixNear(objects[0].transform, translation(-5, 1.5f, 0), "left path halfway");
  expectMatrixNear(objects[1].transform, translation(5, 1.5f, 0), "right path halfway");
}

// Node 0 given by a matrix (a shear of x by y, then a move to (7,8,9)) whose TRS fields
// hold other values that must not be used; node 1, its child, at T(0,2,0); node 2 a
// sibling root the clip moves.
Rig matrixRig() {
  Rig rig;
  RigNode sheared;
  sheared.source = 0;
  sheared.matrix = columns({1, 0, 0, 0}, {0.5f, 1, 0, 0}, {0, 0, 1, 0}, {7, 8, 9, 1});
  sheared.translation = {100, 100, 100};
  sheared.scale = {3, 3, 3};
  sheared.weights = {0.0f};
  RigNode child;
  child.source = 1;
  child.parent = 0;
  child.translation = {0, 2, 0};
  RigNode other;
  other.source = 2;
  rig.nodes = {sheared, child, other};
  rig.objects = {RigObject{.object = 0, .node = 0}, RigObject{.object = 1, .node = 1}};
  Animation move;
  move.name = "move";
  move.samplers = {makeSampler(Interpolation::Step, {0.0f}, {1, 1, 1}, 3)};
  move.channels = {AnimationChannel{2, AnimatedProperty::Translation, 0}};
  rig.animations = {move};
  return rig;
}

TEST(RigPose, ANodeGivenByAMatrixKeepsItsMatrix) {
  const Rig rig = matrixRig();
  const glm::mat4 matrix = *rig.nodes[0].matrix;
  // The child: M T(0,2,0), whose translation is M (0,2,0,1) = (0.5*2 + 7, 2 + 8, 9).
  const glm::mat4 childWorld = columns({1, 0, 0, 0}, {0.5f, 1, 0, 0}, {0, 0, 1, 0}, {8, 10, 9, 1});
  for (const std::optional<std::uint32_t> clip :
       {std::optional<std::uint32_t>(), std::optional<std::uint32_t>(0)}) {
    std::vector<SceneObject> objects(2);
    poseRig(rig, clip, 0.5f, glm::mat4(1.0f), objects);
    EXPECT_EQ(objects[0].transform, matrix) << (clip ? "another node animated" : "at rest");
    expectMatrixNear(objects[1].transform, childWorld, clip ? "child, animated" : "child, at rest");
  }
}

// Section 3.11 lets a clip animate the morph weights of a node given by a matrix (only its
// TRS properties may not be targeted), and the loader accepts such a file; the node must
// keep its matrix: applyAnimation (engine/scene/rig.cpp) marks a node animated, and so
// composes it from its TRS fields, only for translation, rotation and scale channels.
TEST(RigPose, AWeightsChannelKeepsTheMatrixOfItsNode) {
  Rig rig = matrixRig();
  Animation blend;
  blend.name = "blend";
  blend.samplers = {makeSampler(Interpolation::Step, {0.0f}, {0.5f}, 1)};
  blend.channels = {AnimationChannel{0, AnimatedProperty::Weights, 0}};
  rig.animations = {blend};
  std::vector<SceneObject> objects(2);
  poseRig(rig, 0, 0.0f, glm::mat4(1.0f), objects);
  EXPECT_EQ(objects[0].morphWeights, (std::vector<float>{0.5f}));
  EXPECT_EQ(objects[0].transform, *rig.nodes[0].matrix);
}

// Finite keys whose curve leaves float's range: two CUBICSPLINE keys of 3e38 one second
// apart, out-tangent 3e38 and in-tangent -3e38, give at s = 0.4
// 0.648 * 3e38 + 0.144 * 3e38 + 0.352 * 3e38 + 0.096 * 3e38 = 3.72e38, past float's
// 3.4e38: the overflowing value is not applied, the weight stays at rest. (The glb fuzzer
// found this as a posed weight of inf.)
TEST(RigPose, AValueThatOverflowsBetweenFiniteKeysIsNotApplied) {
  Rig rig = matrixRig();
  rig.nodes[0].weights = {0.25f};
  Animation wild;
  wild.name = "wild";
  // Per key: in-tangent, value, out-tangent.
  wild.samplers = {makeSampler(Interpolation::CubicSpline, {0.0f, 1.0f},
                               {0.0f, 3e38f, 3e38f, -3e38f, 3e38f, 0.0f}, 1)};
  wild.channels = {AnimationChannel{0, AnimatedProperty::Weights, 0}};
  rig.animations = {wild};
  std::vector<SceneObject> objects(2);
  poseRig(rig, 0, 0.4f, glm::mat4(1.0f), objects);
  ASSERT_EQ(objects[0].morphWeights.size(), 1u);
  EXPECT_EQ(objects[0].morphWeights[0], 0.25f);
  poseRig(rig, 0, 1.0f, glm::mat4(1.0f), objects);  // the key itself is finite: applied
  EXPECT_EQ(objects[0].morphWeights[0], 3e38f);
}

TEST(RigFindAnimation, ByNameThenByIndex) {
  const Rig rig = quadRig();  // clips "turn" and "grow"
  EXPECT_EQ(findAnimation(rig, "turn"), std::optional<std::uint32_t>(0));
  EXPECT_EQ(findAnimation(rig, "grow"), std::optional<std::uint32_t>(1));
  EXPECT_EQ(findAnimation(rig, "0"), std::optional<std::uint32_t>(0));
  EXPECT_EQ(findAnimation(rig, "1"), std::optional<std::uint32_t>(1));
  EXPECT_EQ(findAnimation(rig, "7"), std::nullopt) << "an index past the 2 clips";
  EXPECT_EQ(findAnimation(rig, "2"), std::nullopt);
  EXPECT_EQ(findAnimation(rig, "abc"), std::nullopt);
  EXPECT_EQ(findAnimation(rig, ""), std::nullopt);
  EXPECT_EQ(findAnimation(rig, "1x"), std::nullopt) << "a number must be the whole text";
  EXPECT_EQ(findAnimation(rig, "-1"), std::nullopt);
  EXPECT_EQ(findAnimation(rig, "Turn"), std::nullopt) << "names are case-sensitive";
  EXPECT_EQ(findAnimation(Rig{}, "0"), std::nullopt) << "no clips at all";

  // A name wins over an index: clip 1 named "0" is found for "0".
  Rig named = rig;
  named.animations[1].name = "0";
  EXPECT_EQ(findAnimation(named, "0"), std::optional<std::uint32_t>(1));
}

}  // namespace
}  // namespace celvk
