// The colour and depth buffers, stored top row first like llvmpipe's resources (gallium y down).
#pragma once

#include <glff/context.h>

#include <cstdint>
#include <vector>

#include "stage_arrays.h"

namespace glff {

struct Framebuffer {
  int width = 0;
  int height = 0;
  ColorStorage storage = ColorStorage::Unorm8;
  // Stage arrays (stage_arrays.h): a large buffer is backed by huge pages.
  StageArray<uint8_t> color8;    // RGBA, 4 bytes a pixel (Unorm8)
  StageArray<float> colorF;      // RGBA, 4 floats a pixel (Float)
  StageArray<uint32_t> depth;    // Z in the low depthBits bits
  int depthBits = 24;

  void allocate(int w, int h, ColorStorage s, int zbits);
  // glClear's fills of the rectangle [x0,x1) x [y0,y1): the colour channels `mask` lets through
  // (RGBA8 bytes or floats, by the storage), the depth value.
  void fillColor8(int x0, int y0, int x1, int y1, const uint8_t rgba[4], const bool mask[4]);
  void fillColorF(int x0, int y0, int x1, int y1, const float rgba[4], const bool mask[4]);
  void fillDepth(int x0, int y0, int x1, int y1, uint32_t z);
  bool hasDepth() const { return depthBits > 0 && !depth.empty(); }
  uint32_t depthMax() const { return depthBits == 16 ? 0xffffu : 0xffffffu; }
};

}  // namespace glff
