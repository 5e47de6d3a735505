// Unit tests for projectedRect(): the screen rectangle the outline pass is limited to must
// hold every pixel the box's contents can cover (or the outline would lose lines), and be
// tight enough to save work. Pure CPU.
#include "engine/scene/screen_rect.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/scene/camera.h"

namespace celvk {
namespace {

constexpr std::uint32_t kScreenWidth = 1280, kScreenHeight = 720;

glm::mat4 clipFromWorld(const glm::vec3& eye) {
  const Camera camera{.eye = eye, .target = glm::vec3(0.0f)};
  return camera.projection(float(kScreenWidth) / float(kScreenHeight)) * camera.view();
}

TEST(ProjectedRect, HoldsEveryProjectedPointOfTheBoxAndIsTight) {
  const Bounds box{glm::vec3(-0.7f, -1.2f, -0.4f), glm::vec3(0.9f, 0.5f, 0.6f)};
  const glm::mat4 model = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0.3f, 0.1f, 0.0f)),
                                      0.6f, glm::vec3(0.3f, 1.0f, 0.2f));
  const glm::mat4 clipFromObject = clipFromWorld(glm::vec3(1.0f, 1.5f, 4.0f)) * model;
  const std::optional<PixelRect> rect =
      projectedRect(clipFromObject, box, kScreenWidth, kScreenHeight);
  ASSERT_TRUE(rect.has_value());
  ASSERT_FALSE(rect->empty());
  glm::vec2 low(1e9f), high(-1e9f);
  constexpr int kSteps = 12;
  for (int i = 0; i <= kSteps; ++i)
    for (int j = 0; j <= kSteps; ++j)
      for (int k = 0; k <= kSteps; ++k) {
        const glm::vec3 t = glm::vec3(i, j, k) / float(kSteps);
        const glm::vec4 clip = clipFromObject * glm::vec4(glm::mix(box.min, box.max, t), 1.0f);
        const glm::vec2 pixel =
            (glm::vec2(clip) / clip.w * 0.5f + 0.5f) * glm::vec2(kScreenWidth, kScreenHeight);
        low = glm::min(low, pixel);
        high = glm::max(high, pixel);
        // The pixel whose area holds this point must be inside the rectangle.
        EXPECT_GE(int(pixel.x), rect->x0);
        EXPECT_LT(int(pixel.x), rect->x1);
        EXPECT_GE(int(pixel.y), rect->y0);
        EXPECT_LT(int(pixel.y), rect->y1);
      }
  // At most one pixel more than the projected extremes on each side.
  EXPECT_LE(low.x - float(rect->x0), 1.0f);
  EXPECT_LE(low.y - float(rect->y0), 1.0f);
  EXPECT_LE(float(rect->x1) - high.x, 2.0f);
  EXPECT_LE(float(rect->y1) - high.y, 2.0f);
}

TEST(ProjectedRect, ClipsToTheTargetAndIsEmptyOffScreen) {
  const glm::mat4 clip = clipFromWorld(glm::vec3(0.0f, 0.0f, 4.0f));
  const Bounds huge{glm::vec3(-50.0f, -50.0f, -1.0f), glm::vec3(50.0f, 50.0f, 1.0f)};
  const std::optional<PixelRect> all = projectedRect(clip, huge, kScreenWidth, kScreenHeight);
  ASSERT_TRUE(all.has_value());
  EXPECT_EQ(all->x0, 0);
  EXPECT_EQ(all->y0, 0);
  EXPECT_EQ(all->x1, int(kScreenWidth));
  EXPECT_EQ(all->y1, int(kScreenHeight));

  const Bounds right{glm::vec3(20.0f, -0.5f, -0.5f), glm::vec3(21.0f, 0.5f, 0.5f)};
  const std::optional<PixelRect> none = projectedRect(clip, right, kScreenWidth, kScreenHeight);
  ASSERT_TRUE(none.has_value());
  EXPECT_TRUE(none->empty());
}

TEST(ProjectedRect, CutsABoxThatReachesBehindTheEyeAtTheNearPlane) {
  const glm::mat4 clip = clipFromWorld(glm::vec3(0.0f, 0.0f, 4.0f));
  const Bounds behind{glm::vec3(-1.0f, -1.0f, 5.0f), glm::vec3(1.0f, 1.0f, 6.0f)};
  const std::optional<PixelRect> none = projectedRect(clip, behind, kScreenWidth, kScreenHeight);
  ASSERT_TRUE(none.has_value());
  EXPECT_TRUE(none->empty());

  // Beside the eye, from 1 unit in front of it to 1 behind: only its front part is drawn,
  // on the right of the image.
  const Bounds beside{glm::vec3(0.5f, -0.2f, 3.0f), glm::vec3(1.5f, 0.2f, 5.0f)};
  const std::optional<PixelRect> rect = projectedRect(clip, beside, kScreenWidth, kScreenHeight);
  ASSERT_TRUE(rect.has_value());
  ASSERT_FALSE(rect->empty());
  EXPECT_GT(rect->x0, int(kScreenWidth) / 2);
  EXPECT_EQ(rect->x1, int(kScreenWidth));
  constexpr int kSteps = 40;
  std::size_t visible = 0;
  for (int i = 0; i <= kSteps; ++i)
    for (int j = 0; j <= kSteps; ++j)
      for (int k = 0; k <= kSteps; ++k) {
        const glm::vec3 t = glm::vec3(i, j, k) / float(kSteps);
        const glm::vec4 c = clip * glm::vec4(glm::mix(beside.min, beside.max, t), 1.0f);
        if (c.z < 0.0f) continue;  // in front of the near plane: not drawn
        const glm::vec2 pixel =
            (glm::vec2(c) / c.w * 0.5f + 0.5f) * glm::vec2(kScreenWidth, kScreenHeight);
        if (pixel.x < 0.0f || pixel.y < 0.0f || pixel.x >= kScreenWidth || pixel.y >= kScreenHeight)
          continue;
        ++visible;
        EXPECT_GE(int(pixel.x), rect->x0);
        EXPECT_LT(int(pixel.x), rect->x1);
        EXPECT_GE(int(pixel.y), rect->y0);
        EXPECT_LT(int(pixel.y), rect->y1);
      }
  EXPECT_GT(visible, 100u);
}

TEST(ProjectedRect, IsEmptyOutsideEachPlaneOfTheViewVolume) {
  const glm::mat4 clip = clipFromWorld(glm::vec3(0.0f, 0.0f, 4.0f));
  for (const glm::vec3 offset : {glm::vec3(-30, 0, 0), glm::vec3(0, 30, 0), glm::vec3(0, -30, 0),
                                 glm::vec3(0, 0, -200)}) {  // left, up, down, past the far plane
    const Bounds box{offset - glm::vec3(0.5f), offset + glm::vec3(0.5f)};
    const std::optional<PixelRect> rect = projectedRect(clip, box, kScreenWidth, kScreenHeight);
    ASSERT_TRUE(rect.has_value());
    EXPECT_TRUE(rect->empty()) << offset.x << " " << offset.y << " " << offset.z;
  }
  const Bounds nan{glm::vec3(NAN), glm::vec3(1.0f)};
  EXPECT_FALSE(projectedRect(clip, nan, kScreenWidth, kScreenHeight).has_value());
}

}  // namespace
}  // namespace celvk
