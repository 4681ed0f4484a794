#include "render/field_raster.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace thermosed {
namespace {

// The continuous pixel index whose centre shows world coordinate w along one axis.
double pixelOf(double w, double focal, double world_per_pixel, int p0, int size) {
  return (w - focal) / world_per_pixel + p0 + size / 2.0 - 0.5;
}

// For each pixel along one axis, the two texels it blends and the weight of the second.
void sampleAxis(int first, int count, double focal, double world_per_pixel, int p0, int size, int nodes,
                int texels, bool interpolate, std::vector<int>& a, std::vector<int>& b, std::vector<float>& w) {
  a.resize(count), b.resize(count), w.resize(count);
  const double centre = p0 + size / 2.0;
  for (int k = 0; k < count; ++k) {
    const double world = focal + (first + k + 0.5 - centre) * world_per_pixel;
    const double u = (world + 0.5) / nodes;  // texture coordinate across the quad
    if (interpolate) {
      const double s = std::clamp(u * texels - 0.5, 0.0, texels - 1.0);  // texel centres at integers
      const int i = std::min(static_cast<int>(s), texels - 1);
      a[k] = i;
      b[k] = std::min(i + 1, texels - 1);
      w[k] = static_cast<float>(s - i);
    } else {
      const int i = std::clamp(static_cast<int>(std::floor(u * texels)), 0, texels - 1);
      a[k] = b[k] = i;
      w[k] = 0.0f;
    }
  }
}

}  // namespace

PixelRect coveredPixels(const FieldPlacement& p) {
  PixelRect r;
  if (p.nx <= 0 || p.ny <= 0 || !(p.world_per_pixel > 0)) return r;
  // A pixel is covered when its centre lies in [-0.5, n - 0.5).
  const int x0 = static_cast<int>(std::ceil(pixelOf(-0.5, p.focal_x, p.world_per_pixel, p.px, p.pw)));
  const int x1 = static_cast<int>(std::ceil(pixelOf(p.nx - 0.5, p.focal_x, p.world_per_pixel, p.px, p.pw)));
  const int y0 = static_cast<int>(std::ceil(pixelOf(-0.5, p.focal_y, p.world_per_pixel, p.py, p.ph)));
  const int y1 = static_cast<int>(std::ceil(pixelOf(p.ny - 0.5, p.focal_y, p.world_per_pixel, p.py, p.ph)));
  r.x = std::max(x0, p.px);
  r.y = std::max(y0, p.py);
  r.width = std::max(0, std::min(x1, p.px + p.pw) - r.x);
  r.height = std::max(0, std::min(y1, p.py + p.ph) - r.y);
  return r;
}

std::array<std::uint32_t, 257> ColorTable::packed() const {
  std::array<std::uint32_t, 257> words;
  for (size_t k = 0; k < words.size(); ++k) std::memcpy(&words[k], rgba[k].data(), 4);
  return words;
}

void rasterField(const FieldPlacement& p, const float* texels, bool interpolate, const ColorTable& table,
                 std::vector<std::uint32_t>& rgba, PixelRect& rect) {
  rect = coveredPixels(p);
  rgba.resize(static_cast<size_t>(rect.width) * rect.height);
  if (rect.width == 0 || rect.height == 0 || p.tw <= 0 || p.th <= 0) return;
  thread_local std::vector<int> ia, ib, ja, jb, index;
  thread_local std::vector<float> wx, wy, row;
  sampleAxis(rect.x, rect.width, p.focal_x, p.world_per_pixel, p.px, p.pw, p.nx, p.tw, interpolate, ia, ib, wx);
  sampleAxis(rect.y, rect.height, p.focal_y, p.world_per_pixel, p.py, p.ph, p.ny, p.th, interpolate, ja, jb, wy);
  row.resize(rect.width);
  index.resize(rect.width);
  const std::array<std::uint32_t, 257> words = table.packed();
  // Three passes a row over restrict pointers, so that each one vectorises: blend the
  // texels, turn values into table indices (ColorTable::indexOf in single precision),
  // look the colours up.
  const int* __restrict a = ia.data();
  const int* __restrict b = ib.data();
  const float* __restrict fx = wx.data();
  float* __restrict value = row.data();
  int* __restrict entry = index.data();
  const int width = rect.width;
  const float lo = static_cast<float>(table.lo);
  const float scale = static_cast<float>(table.entries / (table.hi - table.lo));
  const float last = static_cast<float>(table.entries - 1);
  std::uint32_t* __restrict out = rgba.data();
  for (int y = 0; y < rect.height; ++y, out += width) {
    const float* __restrict r0 = texels + static_cast<size_t>(ja[y]) * p.tw;
    const float* __restrict r1 = texels + static_cast<size_t>(jb[y]) * p.tw;
    const float fy = wy[y];
#pragma omp simd
    for (int x = 0; x < width; ++x) {
      const float top = r0[a[x]] + (r0[b[x]] - r0[a[x]]) * fx[x];
      const float bottom = r1[a[x]] + (r1[b[x]] - r1[a[x]]) * fx[x];
      value[x] = top + (bottom - top) * fy;  // a NaN spreads to the pixels that blend it, as on a GPU
    }
#pragma omp simd
    for (int x = 0; x < width; ++x) {
      const float t = (value[x] - lo) * scale;
      const float clamped = t < 0.0f ? 0.0f : (t > last ? last : t);
      entry[x] = value[x] == value[x] ? static_cast<int>(clamped) : 256;
    }
#pragma omp simd
    for (int x = 0; x < width; ++x) out[x] = words[entry[x]];
  }
}

}  // namespace thermosed
