// Whether a mesh encloses a volume: what lets the renderer skip the back faces of a
// double-sided mesh that no camera outside it can see.
#pragma once

#include "engine/scene/mesh.h"

namespace celvk {

// True when the triangles form closed, consistently wound surfaces: with vertices at the
// same position counted as one (split seams), every directed edge a->b appears exactly
// once and its twin b->a exactly once. Then every ray from a point outside the mesh first
// meets a front face, and back faces are hidden behind front faces wherever the near plane
// does not cut into the mesh. False for an empty mesh.
bool isClosedSurface(const Mesh& mesh);

}  // namespace celvk
