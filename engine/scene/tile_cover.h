// Which parts of a target a screen pass must shade, on a grid of square tiles: marked from
// the pixel rectangles of what is on screen, read back as a few disjoint scissor
// rectangles. The outline pass shades only near the objects this way (docs/rendering.md "Sobel").
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "engine/scene/screen_rect.h"

namespace celvk {

class TileCover {
 public:
  // A grid of `tileSize` x `tileSize` tiles over a `width` x `height` target (the last
  // column and row may be cut by the target's edge); nothing marked. All three >= 1.
  TileCover(std::uint32_t width, std::uint32_t height, std::uint32_t tileSize);

  // Marks every tile that holds a pixel of `rect` grown by `margin` pixels on each side;
  // an empty `rect` marks nothing.
  void mark(const PixelRect& rect, std::int32_t margin);
  void markAll();

  std::uint32_t width() const { return width_; }
  std::uint32_t height() const { return height_; }
  std::uint32_t tileSize() const { return tile_; }
  std::uint32_t columns() const { return columns_; }
  std::uint32_t rows() const { return rows_; }
  bool marked(std::uint32_t column, std::uint32_t row) const {
    return marked_[std::size_t(row) * columns_ + column] != 0;
  }
  std::size_t markedTiles() const;

  // Disjoint rectangles, in pixels clipped to the target, whose union is exactly the marked
  // tiles: each run of consecutive marked tiles in a tile row, extended downwards while the
  // rows below hold a run of the same columns. Top to bottom, then left to right.
  std::vector<PixelRect> rects() const;

 private:
  std::uint32_t width_, height_, tile_, columns_, rows_;
  std::vector<std::uint8_t> marked_;  // row-major, columns_ x rows_
};

// Marks the tiles within `margin` pixels of what an object can cover under
// `clipFromObject` (projection * view * model): nothing when its box `bounds` lies outside
// the view volume, else the screen rectangle of each of its `clusters` (boxes inside
// `bounds` holding all its triangles, mesh_clusters.h; none: `bounds` itself). False when a
// box has no rectangle (projectedRect): the caller must then cover the whole target.
bool markProjected(TileCover& cover, const glm::mat4& clipFromObject, const Bounds& bounds,
                   std::span<const Bounds> clusters, std::int32_t margin);

}  // namespace celvk
