// The paper's Scene as CPU data: models (meshes placed in the world with a material),
// materials, lights and a virtual camera. glm only, no Vulkan: the GPU copy is GpuScene.
// Colours are linear RGB in 0..1; positions in world units; angles in degrees.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "scene/camera.h"
#include "scene/mesh.h"

namespace celvk {

// The paper's material: ambient, diffuse, specular and shininess.
struct Material {
  glm::vec3 ambient{0.1f, 0.1f, 0.1f};
  glm::vec3 diffuse{0.8f, 0.8f, 0.8f};
  glm::vec3 specular{0.5f, 0.5f, 0.5f};
  float shininess = 32.0f;  // Phong exponent
  float alpha = 1.0f;       // passed through untouched by the cel shader, as the paper does
};

enum class LightType : std::uint32_t { Point = 0 };

// The paper's light: a position and ambient, diffuse and specular colours.
struct Light {
  LightType type = LightType::Point;
  glm::vec3 position{2.0f, 2.0f, 3.0f};  // world space; the GPU gets it in eye space
  glm::vec3 ambient{0.2f, 0.2f, 0.2f};
  glm::vec3 diffuse{1.0f, 1.0f, 1.0f};
  glm::vec3 specular{1.0f, 1.0f, 1.0f};
};

// One drawn instance: a mesh of the scene placed by a transform, with one material.
struct SceneObject {
  std::uint32_t mesh = 0;      // index into Scene::meshes
  std::uint32_t material = 0;  // index into Scene::materials
  glm::mat4 transform{1.0f};   // object -> world
};

struct Scene {
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<SceneObject> objects;
  std::vector<Light> lights;
  Camera camera;
  glm::vec3 background{0.05f, 0.05f, 0.08f};
};

}  // namespace celvk
