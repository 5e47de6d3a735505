// Spatial clusters of a mesh's triangles: boxes much tighter around the surface than the
// mesh's one bounding box, so that the screen area a pass must cover near the objects (the
// outline) can follow their silhouettes. Only bounds: the index buffer is not reordered.
#pragma once

#include <vector>

#include "engine/scene/mesh.h"

namespace celvk {

// The cells of the grid along the longest side of a mesh's box in clusterBounds(): the
// per-frame cost (8 corners projected per cluster) is bounded by about 6 x 16^2 boxes for a
// surface, whatever its triangle count.
inline constexpr int kClusterCells = 16;

// Buckets the triangles by centroid into a grid of cubic cells over `bounds` (the mesh's
// box), `cellsAlongLongest` cells along its longest side, and returns the box of each
// non-empty bucket's triangles (all three vertices, so every triangle lies inside the box of
// its bucket). Empty for a mesh without triangles. Indices must be in range.
std::vector<Bounds> clusterBounds(const Mesh& mesh, const Bounds& bounds,
                                  int cellsAlongLongest = kClusterCells);

}  // namespace celvk
