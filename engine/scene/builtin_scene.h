// The paper's Results set-up as a Scene: one model, one point light, a camera framing it.
// Used by celvk-render when no scene file is given and by the golden-image tests.
#pragma once

#include "engine/scene/scene.h"

namespace celvk {

// Points `camera` at `center` from its current viewing direction, far enough that a sphere
// of `radius` fits the field of view with a small margin, with near and far planes hugging
// the sphere (the paper's "automatically center on a specified Model"). `aspect` is the
// target's width / height: a portrait target is fitted by its narrower horizontal fov.
void frameSphere(Camera& camera, const glm::vec3& center, float radius, float aspect = 1.0f);

// The smallest sphere around the bounds' centre that holds every vertex of `mesh`.
float boundingRadius(const Mesh& mesh, const glm::vec3& center);

Scene makeSingleModelScene(Mesh mesh, const Material& material, const Light& light,
                           float aspect = 1.0f);

}  // namespace celvk
