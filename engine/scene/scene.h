// The paper's Scene as CPU data: models (meshes placed in the world), materials, textures,
// lights and a virtual camera. glm only, no Vulkan: the GPU copy is GpuScene.
// Colours are linear RGB in 0..1; positions in world units; angles in degrees.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "io/image_file.h"
#include "scene/camera.h"
#include "scene/mesh.h"

namespace celvk {

// The paper's material: ambient, diffuse, specular and shininess.
struct Material {
  std::string name;
  glm::vec3 ambient{0.1f, 0.1f, 0.1f};
  glm::vec3 diffuse{0.8f, 0.8f, 0.8f};
  glm::vec3 specular{0.5f, 0.5f, 0.5f};
  float shininess = 32.0f;  // Phong exponent, >= 1
  float alpha = 1.0f;       // passed through untouched by the cel shader, as the paper does
  // Index into Scene::textures multiplying diffuse (glTF baseColorTexture), -1 for none.
  std::int32_t baseColorTexture = -1;
  bool doubleSided = false;  // drawn without back-face culling
};

enum class TextureFilter : std::uint8_t { Nearest, Linear };
enum class TextureWrap : std::uint8_t { Repeat, ClampToEdge, MirroredRepeat };

// A colour texture: 8-bit RGBA, sRGB-encoded as glTF base colour textures are.
struct Texture {
  std::string name;
  RgbaImage image;
  TextureFilter magFilter = TextureFilter::Linear;
  TextureFilter minFilter = TextureFilter::Linear;
  TextureWrap wrapU = TextureWrap::Repeat;
  TextureWrap wrapV = TextureWrap::Repeat;
};

enum class LightType : std::uint32_t { Point = 0, Spot = 1 };

// The paper's light: a position and ambient, diffuse and specular colours; a spot light
// adds a direction, a cutoff angle and an exponent (falloff towards the cutoff).
struct Light {
  LightType type = LightType::Point;
  glm::vec3 position{2.0f, 2.0f, 3.0f};    // world space; the GPU gets it in eye space
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // spot only: world space, normalized on upload
  float cutoffDegrees = 30.0f;             // spot only: half-angle of the cone, 0..90
  float exponent = 8.0f;                   // spot only: >= 0
  glm::vec3 ambient{0.2f, 0.2f, 0.2f};
  glm::vec3 diffuse{1.0f, 1.0f, 1.0f};
  glm::vec3 specular{1.0f, 1.0f, 1.0f};
};

// One drawn instance: a mesh of the scene placed by a transform. Its materials come from
// the vertices' material indices. A transform with a negative determinant mirrors the
// mesh, and the renderer flips the front face for it.
struct SceneObject {
  std::uint32_t mesh = 0;     // index into Scene::meshes
  glm::mat4 transform{1.0f};  // object -> world
};

// A model as the user sees it: what one file or built-in added (the paper's array of
// models that the demo cycles through).
struct Model {
  std::string name;
  std::uint32_t firstObject = 0;
  std::uint32_t objectCount = 0;
};

struct Scene {
  std::vector<Mesh> meshes;
  std::vector<Material> materials;  // at most MAX_MATERIALS
  std::vector<Texture> textures;
  std::vector<SceneObject> objects;
  std::vector<Model> models;
  std::vector<Light> lights;  // at most MAX_LIGHTS
  Camera camera;
  glm::vec3 background{0.05f, 0.05f, 0.08f};
};

// World-space bounds of the objects [firstObject, firstObject + count) of `scene`.
Bounds objectBounds(const Scene& scene, std::uint32_t firstObject, std::uint32_t count);

}  // namespace celvk
