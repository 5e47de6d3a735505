// Unit tests for the outline pass's tile coverage (scene/tile_cover.h): the tiles marked
// must hold every pixel within the margin of what an object can cover (or lines would be
// lost), and the scissor rectangles read back must be disjoint (no pixel shaded twice) and
// cover exactly the marked tiles, at any target size. Pure CPU.
#include "engine/scene/tile_cover.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <random>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/scene/builtin_meshes.h"
#include "engine/scene/camera.h"
#include "engine/scene/mesh_clusters.h"

namespace celvk {
namespace {

// Per pixel: how many of `rects` hold it.
std::vector<int> coverCount(const std::vector<PixelRect>& rects, std::uint32_t width,
                            std::uint32_t height) {
  std::vector<int> count(std::size_t(width) * height, 0);
  for (const PixelRect& r : rects)
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x) ++count[std::size_t(y) * width + x];
  return count;
}

void expectRectsAreTheMarkedTiles(const TileCover& cover) {
  const std::vector<PixelRect> rects = cover.rects();
  for (const PixelRect& r : rects) {
    ASSERT_FALSE(r.empty());
    ASSERT_GE(r.x0, 0);
    ASSERT_GE(r.y0, 0);
    ASSERT_LE(r.x1, int(cover.width()));
    ASSERT_LE(r.y1, int(cover.height()));
  }
  const std::vector<int> count = coverCount(rects, cover.width(), cover.height());
  std::size_t wrong = 0;
  for (std::uint32_t y = 0; y < cover.height(); ++y)
    for (std::uint32_t x = 0; x < cover.width(); ++x) {
      const int expected = cover.marked(x / cover.tileSize(), y / cover.tileSize()) ? 1 : 0;
      wrong += count[std::size_t(y) * cover.width() + x] != expected;
    }
  EXPECT_EQ(wrong, 0u) << "pixels shaded twice, or marked but missed, or unmarked but shaded";
  EXPECT_LE(rects.size(), cover.markedTiles());
}

TEST(TileCover, MarksTheTilesOfTheGrownRectangleAtOddSizes) {
  std::mt19937 random(7);
  for (const std::uint32_t tile : {4u, 8u, 16u, 32u}) {
    constexpr std::uint32_t kWidth = 197, kHeight = 131;
    for (int round = 0; round < 40; ++round) {
      TileCover cover(kWidth, kHeight, tile);
      std::vector<std::pair<PixelRect, int>> marks;
      for (int i = 0; i < 1 + round % 5; ++i) {
        std::uniform_int_distribution<int> x(-20, int(kWidth) + 20), y(-20, int(kHeight) + 20);
        std::uniform_int_distribution<int> size(0, 60), margin(0, 9);
        const int x0 = x(random), y0 = y(random);
        const PixelRect rect{x0, y0, x0 + size(random), y0 + size(random)};
        const int m = margin(random);
        cover.mark(rect, m);
        marks.push_back({rect, m});
      }
      // Brute force: a tile is marked exactly when one of its pixels is in a grown rectangle.
      for (std::uint32_t row = 0; row < cover.rows(); ++row)
        for (std::uint32_t column = 0; column < cover.columns(); ++column) {
          bool expected = false;
          for (std::uint32_t y = row * tile; y < std::min((row + 1) * tile, kHeight); ++y)
            for (std::uint32_t x = column * tile; x < std::min((column + 1) * tile, kWidth); ++x)
              for (const auto& [r, m] : marks)
                expected = expected || (!r.empty() && int(x) >= r.x0 - m && int(x) < r.x1 + m &&
                                        int(y) >= r.y0 - m && int(y) < r.y1 + m);
          ASSERT_EQ(cover.marked(column, row), expected)
              << "tile " << column << "," << row << " of size " << tile << ", round " << round;
        }
      expectRectsAreTheMarkedTiles(cover);
    }
  }
}

TEST(TileCover, EmptyRectanglesMarkNothingAndAllIsOneRectangle) {
  TileCover cover(100, 50, 16);
  cover.mark(PixelRect{30, 20, 30, 40}, 8);    // zero width: nothing covered, no margin
  cover.mark(PixelRect{200, 10, 220, 20}, 8);  // off the target
  EXPECT_EQ(cover.markedTiles(), 0u);
  EXPECT_TRUE(cover.rects().empty());
  cover.markAll();
  const std::vector<PixelRect> all = cover.rects();
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0].x0, 0);
  EXPECT_EQ(all[0].y0, 0);
  EXPECT_EQ(all[0].x1, 100);  // the cut last column and row end at the target's edge
  EXPECT_EQ(all[0].y1, 50);
}

TEST(TileCover, MergesRunsOfTheSameColumnsIntoTallRectangles) {
  TileCover cover(160, 160, 16);
  cover.mark(PixelRect{16, 16, 64, 96}, 0);  // a block of 3 x 5 tiles: one draw
  EXPECT_EQ(cover.rects().size(), 1u);
  cover.mark(PixelRect{80, 48, 96, 64}, 0);   // a second run in one of its rows
  cover.mark(PixelRect{16, 96, 48, 112}, 0);  // a narrower row below: a new rectangle
  const std::vector<PixelRect> rects = cover.rects();
  ASSERT_EQ(rects.size(), 3u);
  EXPECT_EQ(rects[0].x0, 16);
  EXPECT_EQ(rects[0].y1, 96);
  EXPECT_EQ(rects[1].x0, 80);
  EXPECT_EQ(rects[2].y0, 96);
  expectRectsAreTheMarkedTiles(cover);
}

// The pixels a triangle can cover, conservatively: the bounding rectangle of its part in
// front of the near plane, projected. Empty when nothing of it is in front.
PixelRect triangleRect(const glm::mat4& clipFromObject, const std::array<glm::vec3, 3>& t,
                       std::uint32_t width, std::uint32_t height) {
  std::array<glm::vec4, 3> clip;
  for (int i = 0; i < 3; ++i) clip[i] = clipFromObject * glm::vec4(t[i], 1.0f);
  std::vector<glm::vec4> points;
  for (int i = 0; i < 3; ++i) {
    const glm::vec4 &a = clip[i], &b = clip[(i + 1) % 3];
    if (a.z >= 0.0f) points.push_back(a);
    if ((a.z < 0.0f) != (b.z < 0.0f)) points.push_back(glm::mix(a, b, a.z / (a.z - b.z)));
  }
  if (points.empty()) return {};
  glm::vec2 low(1e30f), high(-1e30f);
  for (const glm::vec4& p : points) {
    const glm::vec2 pixel = (glm::vec2(p) / p.w * 0.5f + 0.5f) * glm::vec2(width, height);
    low = glm::min(low, pixel);
    high = glm::max(high, pixel);
  }
  // Pixels whose centre may be inside.
  const glm::vec2 size(width, height);
  const glm::vec2 first = glm::clamp(glm::floor(low - 0.5f), glm::vec2(0.0f), size);
  const glm::vec2 last = glm::clamp(glm::ceil(high + 0.5f), glm::vec2(0.0f), size);
  return {int(first.x), int(first.y), int(last.x), int(last.y)};
}

TEST(TileCover, MarkProjectedHoldsEveryTriangleInViewAndSkipsWhatIsOutside) {
  const Mesh knot = makeTorusKnot(2, 3, 0.12f, 256, 24);
  const Bounds bounds = computeBounds(knot);
  const std::vector<Bounds> clusters = clusterBounds(knot, bounds);
  ASSERT_GT(clusters.size(), 8u);
  constexpr std::uint32_t kWidth = 331, kHeight = 187;
  constexpr int kMargin = 3;
  // Framed, close up, cut by the near plane (eye inside the box), and looking away.
  const std::array<Camera, 4> cameras{{
      {.eye = {0.3f, 1.0f, 3.5f}},
      {.eye = {0.2f, 0.1f, 1.6f}, .target = {0.5f, 0.0f, 0.0f}},
      {.eye = {0.9f, 0.1f, 0.2f}, .target = {0.0f, 0.3f, -1.0f}, .nearPlane = 0.05f},
      {.eye = {0.0f, 0.0f, 4.0f}, .target = {0.0f, 0.0f, 8.0f}},
  }};
  for (std::size_t c = 0; c < cameras.size(); ++c) {
    const glm::mat4 model = glm::rotate(glm::mat4(1.0f), 0.4f, glm::vec3(1.0f, 0.2f, 0.0f));
    const glm::mat4 clipFromObject =
        cameras[c].projection(float(kWidth) / float(kHeight)) * cameras[c].view() * model;
    TileCover cover(kWidth, kHeight, 16);
    ASSERT_TRUE(markProjected(cover, clipFromObject, bounds, clusters, kMargin));
    std::size_t missed = 0, drawn = 0, cut = 0;
    for (std::size_t t = 0; t < knot.triangleCount(); ++t) {
      const std::array<glm::vec3, 3> triangle{knot.vertices[knot.indices[t * 3]].position,
                                              knot.vertices[knot.indices[t * 3 + 1]].position,
                                              knot.vertices[knot.indices[t * 3 + 2]].position};
      const PixelRect r = triangleRect(clipFromObject, triangle, kWidth, kHeight);
      if (r.empty()) continue;
      ++drawn;
      int behind = 0;
      for (const glm::vec3& p : triangle) behind += (clipFromObject * glm::vec4(p, 1.0f)).z < 0.0f;
      cut += behind == 1 || behind == 2;
      // Its pixels and the margin around them, within the target.
      for (int y = std::max(r.y0 - kMargin, 0); y < std::min(r.y1 + kMargin, int(kHeight)); ++y)
        for (int x = std::max(r.x0 - kMargin, 0); x < std::min(r.x1 + kMargin, int(kWidth)); ++x)
          missed += !cover.marked(x / 16, y / 16);
    }
    EXPECT_EQ(missed, 0u) << "camera " << c;
    if (c == 2) {
      EXPECT_GT(cut, 0u) << "the near plane should cut the knot";
    }
    if (c == 3) {
      EXPECT_EQ(drawn, 0u);
      EXPECT_EQ(cover.markedTiles(), 0u) << "the knot is behind the eye";
    } else {
      EXPECT_GT(drawn, 0u);
    }
    if (c == 0) {  // framed: the clusters follow the knot, the box's rectangle does not
      TileCover boxOnly(kWidth, kHeight, 16);
      ASSERT_TRUE(markProjected(boxOnly, clipFromObject, bounds, {}, kMargin));
      EXPECT_LT(double(cover.markedTiles()), 0.8 * double(boxOnly.markedTiles()));
    }
  }
}

}  // namespace
}  // namespace celvk
