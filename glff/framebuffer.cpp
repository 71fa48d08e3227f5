#include "framebuffer.h"

#include <algorithm>
#include <cstring>

namespace glff {

void Framebuffer::allocate(int w, int h, ColorStorage s, int zbits) {
  // llvmpipe_resource_create zero-fills new resources, depth included. The new buffers are made
  // before anything changes, so a size no memory can hold throws std::bad_alloc (or
  // std::length_error) and leaves the old framebuffer as it was.
  const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
  decltype(color8) newColor8(s == ColorStorage::Unorm8 ? n * 4 : 0, 0);
  decltype(colorF) newColorF(s == ColorStorage::Float ? n * 4 : 0, 0.0f);
  decltype(depth) newDepth(zbits > 0 ? n : 0, 0);
  color8.swap(newColor8);
  colorF.swap(newColorF);
  depth.swap(newDepth);
  width = w;
  height = h;
  storage = s;
  depthBits = zbits;
}

void Framebuffer::fillColor8(int x0, int y0, int x1, int y1, const uint8_t rgba[4], const bool mask[4]) {
  const bool all = mask[0] && mask[1] && mask[2] && mask[3];
  uint32_t pixel;
  std::memcpy(&pixel, rgba, 4);
  for (int y = y0; y < y1; ++y) {
    uint8_t* row = &color8[(static_cast<size_t>(y) * width + x0) * 4];
    if (all) {
      // Whole pixels: one 32-bit store each, which the compiler turns into wide stores.
      for (int x = 0; x < x1 - x0; ++x) std::memcpy(row + 4 * x, &pixel, 4);
    } else {
      for (int x = 0; x < x1 - x0; ++x)
        for (int ch = 0; ch < 4; ++ch)
          if (mask[ch]) row[4 * x + ch] = rgba[ch];
    }
  }
}

void Framebuffer::fillColorF(int x0, int y0, int x1, int y1, const float rgba[4], const bool mask[4]) {
  for (int y = y0; y < y1; ++y) {
    float* row = &colorF[(static_cast<size_t>(y) * width + x0) * 4];
    for (int x = 0; x < x1 - x0; ++x)
      for (int ch = 0; ch < 4; ++ch)
        if (mask[ch]) row[4 * x + ch] = rgba[ch];
  }
}

void Framebuffer::fillDepth(int x0, int y0, int x1, int y1, uint32_t z) {
  for (int y = y0; y < y1; ++y) std::fill_n(&depth[static_cast<size_t>(y) * width + x0], x1 - x0, z);
}

}  // namespace glff
