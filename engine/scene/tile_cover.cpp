#include "engine/scene/tile_cover.h"

#include <algorithm>
#include <cassert>

namespace celvk {

TileCover::TileCover(std::uint32_t width, std::uint32_t height, std::uint32_t tileSize)
    : width_(width),
      height_(height),
      tile_(tileSize),
      columns_((width + tileSize - 1) / tileSize),
      rows_((height + tileSize - 1) / tileSize),
      marked_(std::size_t(columns_) * rows_, 0) {
  assert(width >= 1 && height >= 1 && tileSize >= 1);
}

void TileCover::mark(const PixelRect& rect, std::int32_t margin) {
  if (rect.empty()) return;
  // 64-bit: a rectangle near INT32_MAX grown by the margin must not wrap.
  const std::int64_t x0 = std::max<std::int64_t>(std::int64_t(rect.x0) - margin, 0);
  const std::int64_t y0 = std::max<std::int64_t>(std::int64_t(rect.y0) - margin, 0);
  const std::int64_t x1 = std::min<std::int64_t>(std::int64_t(rect.x1) + margin, width_);
  const std::int64_t y1 = std::min<std::int64_t>(std::int64_t(rect.y1) + margin, height_);
  if (x0 >= x1 || y0 >= y1) return;
  const std::size_t firstColumn = std::size_t(x0 / tile_),
                    lastColumn = std::size_t((x1 - 1) / tile_);
  const std::size_t firstRow = std::size_t(y0 / tile_), lastRow = std::size_t((y1 - 1) / tile_);
  for (std::size_t row = firstRow; row <= lastRow; ++row)
    std::fill(marked_.begin() + row * columns_ + firstColumn,
              marked_.begin() + row * columns_ + lastColumn + 1, std::uint8_t(1));
}

void TileCover::markAll() {
  std::fill(marked_.begin(), marked_.end(), std::uint8_t(1));
}

std::size_t TileCover::markedTiles() const {
  return std::size_t(std::count(marked_.begin(), marked_.end(), std::uint8_t(1)));
}

std::vector<PixelRect> TileCover::rects() const {
  struct Run {
    std::uint32_t first, end;  // tile columns [first, end)
    std::size_t rect;          // index into the result
  };
  std::vector<PixelRect> result;
  std::vector<Run> above, current;
  for (std::uint32_t row = 0; row < rows_; ++row) {
    current.clear();
    const std::uint8_t* line = marked_.data() + std::size_t(row) * columns_;
    const std::int32_t y1 = std::int32_t(std::min((row + 1) * tile_, height_));
    std::size_t next = 0;  // runs of `above` start left of here are passed
    for (std::uint32_t column = 0; column < columns_;) {
      if (!line[column]) {
        ++column;
        continue;
      }
      const std::uint32_t first = column;
      while (column < columns_ && line[column]) ++column;
      while (next < above.size() && above[next].first < first) ++next;
      if (next < above.size() && above[next].first == first && above[next].end == column) {
        result[above[next].rect].y1 = y1;
        current.push_back({first, column, above[next].rect});
      } else {
        current.push_back({first, column, result.size()});
        result.push_back({std::int32_t(first * tile_), std::int32_t(row * tile_),
                          std::int32_t(std::min(column * tile_, width_)), y1});
      }
    }
    std::swap(above, current);
  }
  return result;
}

bool markProjected(TileCover& cover, const glm::mat4& clipFromObject, const Bounds& bounds,
                   std::span<const Bounds> clusters, std::int32_t margin) {
  // The whole box first: an object outside the view costs no cluster.
  const std::optional<PixelRect> whole =
      projectedRect(clipFromObject, bounds, cover.width(), cover.height());
  if (!whole) return false;
  if (whole->empty()) return true;
  if (clusters.size() <= 1) {
    cover.mark(*whole, margin);
    return true;
  }
  for (const Bounds& cluster : clusters) {
    const std::optional<PixelRect> rect =
        projectedRect(clipFromObject, cluster, cover.width(), cover.height());
    if (!rect) return false;
    cover.mark(*rect, margin);
  }
  return true;
}

}  // namespace celvk
