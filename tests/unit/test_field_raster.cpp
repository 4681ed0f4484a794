// The CPU field raster against what a clamped GL texture would show, computed by hand.
// (Its sources live with the renderer, so it builds only with it.)
#ifdef THERMOSED_WITH_RENDER
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <vector>

#include "render/field_raster.hpp"

using namespace thermosed;

namespace {

// A grey ramp table over [0, 1]: entry k has red = k, so a pixel's red byte is its index.
ColorTable rampTable() {
  ColorTable t;
  for (int k = 0; k < 256; ++k) t.rgba[k] = {static_cast<std::uint8_t>(k), 0, 0, 255};
  t.rgba[256] = {255, 0, 255, 255};
  return t;
}

// 4 x 3 nodes drawn at 10 pixels per node in a 100 x 80 viewport at (20, 10), centred.
FieldPlacement smallField() {
  FieldPlacement p;
  p.nx = p.tw = 4;
  p.ny = p.th = 3;
  p.world_per_pixel = 0.1;
  p.focal_x = 1.5, p.focal_y = 1.0;
  p.px = 20, p.py = 10, p.pw = 100, p.ph = 80;
  return p;
}

int red(const std::vector<std::uint32_t>& rgba, const PixelRect& r, int x, int y) {
  return static_cast<int>(rgba[static_cast<size_t>(y - r.y) * r.width + (x - r.x)] & 0xff);
}

}  // namespace

TEST(FieldRaster, CoversThePixelsWhoseCentresLieInTheQuad) {
  // The quad spans [-0.5, 3.5] x [-0.5, 2.5] nodes = 40 x 30 pixels, centred in the viewport:
  // x from 20 + 50 - 20 = 50 to 90, y from 10 + 40 - 15 = 35 to 65.
  const PixelRect r = coveredPixels(smallField());
  EXPECT_EQ(r.x, 50);
  EXPECT_EQ(r.width, 40);
  EXPECT_EQ(r.y, 35);
  EXPECT_EQ(r.height, 30);
  FieldPlacement clipped = smallField();
  clipped.focal_x = 7.0;  // the field slides left, out of the viewport's left edge
  const PixelRect c = coveredPixels(clipped);
  EXPECT_EQ(c.x, 20);
  EXPECT_EQ(c.width, 15);  // 90 - 55 pixels would end at 35: 35 - 20 remain
}

TEST(FieldRaster, BilinearValuesThenTheTable) {
  const FieldPlacement p = smallField();
  // T = x / 3: a ramp along x, constant along y.
  std::vector<float> texels(12);
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 4; ++i) texels[j * 4 + i] = i / 3.0f;
  std::vector<std::uint32_t> rgba;
  PixelRect r;
  rasterField(p, texels.data(), true, rampTable(), rgba, r);
  ASSERT_EQ(rgba.size(), 40u * 30u);
  for (int x = r.x; x < r.x + r.width; ++x) {
    // Pixel centre in node units; GL_LINEAR clamps to the edge texels outside [0, 3].
    const double node = (x + 0.5 - 70.0) * 0.1 + 1.5;
    const double value = std::clamp(node, 0.0, 3.0) / 3.0;
    const int expected = std::min(255, static_cast<int>(value * 256.0));
    EXPECT_NEAR(red(rgba, r, x, 50), expected, 1) << "pixel column " << x;  // float rounding at entry edges
  }
  EXPECT_EQ(rgba[0] >> 24, 255u);  // opaque
}

TEST(FieldRaster, NearestShowsTheTexelThePixelCentreFallsIn) {
  const FieldPlacement p = smallField();
  std::vector<float> texels(12, 0.0f);
  texels[1 * 4 + 2] = 1.0f;  // node (2, 1) hot, the rest cold
  std::vector<std::uint32_t> rgba;
  PixelRect r;
  rasterField(p, texels.data(), false, rampTable(), rgba, r);
  // Node (2, 1) covers pixels x 70-79, y 45-54.
  EXPECT_EQ(red(rgba, r, 70, 45), 255);
  EXPECT_EQ(red(rgba, r, 79, 54), 255);
  EXPECT_EQ(red(rgba, r, 69, 50), 0);
  EXPECT_EQ(red(rgba, r, 80, 50), 0);
  EXPECT_EQ(red(rgba, r, 75, 44), 0);
  EXPECT_EQ(red(rgba, r, 75, 55), 0);
}

TEST(FieldRaster, NanIsDrawnInTheNanColour) {
  const FieldPlacement p = smallField();
  std::vector<float> texels(12, 0.5f);
  texels[0] = NAN;
  std::vector<std::uint32_t> rgba;
  PixelRect r;
  rasterField(p, texels.data(), false, rampTable(), rgba, r);
  EXPECT_EQ(rgba[0] & 0xffffff, 0xff00ffu);  // magenta: bytes 255, 0, 255
  EXPECT_EQ(red(rgba, r, 75, 50), 128);
}
#endif  // THERMOSED_WITH_RENDER
