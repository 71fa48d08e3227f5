// glPolygonStipple and glGetPolygonStipple (GL 1.5 sections 3.5.2 and 6.1.6): the 32x32 pattern
// read and written as a GL_BITMAP image under the unpack and pack pixel-store modes, the way Mesa
// 22.3 does it (main/pack.c _mesa_unpack_polygon_stipple, _mesa_pack_polygon_stipple,
// _mesa_pack_bitmap; main/image.c _mesa_unpack_image, _mesa_image_offset), including how a
// GL_UNPACK_SKIP_PIXELS / GL_PACK_SKIP_PIXELS that is not a multiple of 8 moves single bits.
#include <cstring>

#include "client_arrays.h"
#include "context_impl.h"

namespace glff {

namespace {

constexpr int kStippleSize = 32;
constexpr int kStippleRowBytes = kStippleSize / 8;

// Byte offset of a row of a GL_BITMAP image (_mesa_image_offset): rows of GL_*_ROW_LENGTH pixels
// (or the width) padded to the alignment, after the skipped rows and whole skipped bytes.
size_t bitmapRowOffset(const PixelStore& ps, int row) {
  const int64_t pixelsPerRow = ps.rowLength > 0 ? ps.rowLength : kStippleSize;
  const int64_t align = ps.alignment;
  const int64_t bytesPerRow = align * ((pixelsPerRow + 8 * align - 1) / (8 * align));
  return static_cast<size_t>((int64_t(ps.skipRows) + row) * bytesPerRow + ps.skipPixels / 8);  // GLintptr, as Mesa
}

uint8_t reverseBits(uint8_t b) {
  uint8_t r = 0;
  for (int i = 0; i < 8; ++i)
    if (b & (1u << i)) r |= static_cast<uint8_t>(0x80u >> i);
  return r;
}

// Moves `width` bits from src (starting at bit mask srcMask, stepping srcStep) to dst (starting at
// dstMask, stepping dstStep); each destination byte is cleared when the copy reaches it, as Mesa's
// loops clear it, and so is the byte after the last one filled.
template <class Step>
void copyBits(const uint8_t* s, uint8_t srcMask, Step srcNext, uint8_t* d, uint8_t dstMask, Step dstNext,
              uint8_t srcWrapAt, uint8_t dstWrapAt, uint8_t srcRestart, uint8_t dstRestart, int width) {
  *d = 0;
  for (int i = 0; i < width; ++i) {
    if (*s & srcMask) *d |= dstMask;
    if (srcMask == srcWrapAt) {
      srcMask = srcRestart;
      ++s;
    } else {
      srcMask = srcNext(srcMask);
    }
    if (dstMask == dstWrapAt) {
      dstMask = dstRestart;
      *++d = 0;
    } else {
      dstMask = dstNext(dstMask);
    }
  }
}

uint8_t down(uint8_t m) { return static_cast<uint8_t>(m >> 1); }
uint8_t up(uint8_t m) { return static_cast<uint8_t>(m << 1); }

// glPolygonStipple's 32x32 bitmap through the unpack pixel store (_mesa_unpack_polygon_stipple).
StipplePattern unpackStipple(const PixelStore& ps, const GLubyte* mask) {
  StipplePattern out;
  const int skip = ps.skipPixels & 7;
  for (int row = 0; row < kStippleSize; ++row) {
    const uint8_t* src = mask + bitmapRowOffset(ps, row);
    uint8_t bytes[kStippleRowBytes + 1];
    if (skip) {
      // Bit by bit, into MSB-first bytes; GL_UNPACK_LSB_FIRST reads the source from bit 0 up.
      if (ps.lsbFirst) copyBits(src, static_cast<uint8_t>(1u << skip), up, bytes, 0x80, down, 0x80, 1, 1, 0x80, 32);
      else copyBits(src, static_cast<uint8_t>(0x80u >> skip), down, bytes, 0x80, down, 1, 1, 0x80, 0x80, 32);
    } else {
      std::memcpy(bytes, src, kStippleRowBytes);
      if (ps.lsbFirst)
        for (int i = 0; i < kStippleRowBytes; ++i) bytes[i] = reverseBits(bytes[i]);
    }
    out[row] = (uint32_t(bytes[0]) << 24) | (uint32_t(bytes[1]) << 16) | (uint32_t(bytes[2]) << 8) | uint32_t(bytes[3]);
  }
  return out;
}

void setStipple(ContextImpl& c, const StipplePattern& p) {
  GLFF_OUTSIDE_BEGIN_END(c);
  c.flushVertices();
  c.changed(GL_POLYGON_STIPPLE_BIT);
  c.polygonStipple = p;
}

}  // namespace

void Context::exec_PolygonStipple(const GLubyte* mask) {
  ContextImpl& c = *impl_;
  // Between glBegin and glEnd nothing is read: the error comes first (save_PolygonStipple too).
  if (listRecording(c)) {
    if (listInsideBeginEnd(c)) return listCompileError(c, GL_INVALID_OPERATION);
  } else {
    GLFF_OUTSIDE_BEGIN_END(c);
  }
  if (!mask) {  // no buffer objects: a null pointer unpacks nothing
    GLFF_OUTSIDE_BEGIN_END(c);
    c.flushVertices();
    return c.changed(GL_POLYGON_STIPPLE_BIT);
  }
  // Compiled, the bitmap is unpacked with the pixel store of compile time (save_PolygonStipple).
  const StipplePattern p = unpackStipple(c.arrays.unpack, mask);
  if (!listCompileState(c, [p](Context& x) { setStipple(x.impl(), p); })) return;
  setStipple(c, p);
}

void Context::exec_GetPolygonStipple(GLubyte* mask) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  if (!mask) return;
  const PixelStore& ps = c.arrays.pack;
  const int skip = ps.skipPixels & 7;
  for (int row = 0; row < kStippleSize; ++row) {
    const uint32_t p = c.polygonStipple[row];
    const uint8_t src[kStippleRowBytes] = {uint8_t(p >> 24), uint8_t(p >> 16), uint8_t(p >> 8), uint8_t(p)};
    uint8_t* dst = mask + bitmapRowOffset(ps, row);
    if (!skip) {
      std::memcpy(dst, src, kStippleRowBytes);
      if (ps.lsbFirst)
        for (int i = 0; i < kStippleRowBytes; ++i) dst[i] = reverseBits(dst[i]);
    } else if (ps.lsbFirst) {
      copyBits(src, 0x80, down, dst, static_cast<uint8_t>(1u << skip), up, 1, 0x80, 0x80, 1, 32);
    } else {
      copyBits(src, 0x80, down, dst, static_cast<uint8_t>(0x80u >> skip), down, 1, 1, 0x80, 0x80, 32);
    }
  }
}

}  // namespace glff
