#include "framebuffer.h"

namespace glff {

void Framebuffer::allocate(int w, int h, ColorStorage s, int zbits) {
  // llvmpipe_resource_create zero-fills new resources, depth included.
  width = w;
  height = h;
  storage = s;
  depthBits = zbits;
  const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
  color8.assign(s == ColorStorage::Unorm8 ? n * 4 : 0, 0);
  colorF.assign(s == ColorStorage::Float ? n * 4 : 0, 0.0f);
  depth.assign(zbits > 0 ? n : 0, 0);
}

}  // namespace glff
