// Client-side state (GL 1.5 tables 6.6-6.8 and 6.17): the vertex arrays of glVertexPointer and
// friends, the pixel store modes of glPixelStore, and the glPushClientAttrib stack.
#pragma once

#include <GL/gl.h>

#include <array>
#include <cstdint>
#include <vector>

namespace glff {

struct ContextImpl;

// Mesa's MAX_CLIENT_ATTRIB_STACK_DEPTH.
constexpr int kClientAttribStackDepth = 16;

// One array as a *Pointer call set it (Mesa keeps the state of a call that only failed the stride
// check, so `stride` may be negative; such an array is never read).
struct ClientArray {
  bool enabled = false;
  GLint size = 4;
  GLenum type = GL_FLOAT;
  GLsizei stride = 0;  // as given; 0 means tightly packed
  const void* pointer = nullptr;
  bool bgra = false;   // size GL_BGRA (EXT_vertex_array_bgra): stored as size 4, components B, G, R, A

  int elementBytes() const;  // bytes of one element of a tightly packed array
  int64_t effectiveStride() const { return stride != 0 ? stride : elementBytes(); }
};

struct PixelStore {
  GLint alignment = 4, rowLength = 0, skipPixels = 0, skipRows = 0, imageHeight = 0, skipImages = 0;
  bool swapBytes = false, lsbFirst = false;
};

// Where the pack state puts an image `width` pixels wide of n components of `bytes` bytes each
// (_mesa_image_row_stride, _mesa_image_address): the stride between rows and the byte offset of
// pixel (0, 0). False where the end of pixel (cols - 1, rows - 1), the last one written, is past what
// 64 bits hold (row length and skip rows near INT_MAX): no memory could hold the buffer such a state
// describes, and nothing is written (Mesa's GLintptr arithmetic would wrap and write elsewhere).
inline bool packLayout(const PixelStore& ps, int64_t width, int n, int bytes, int64_t rows, int64_t cols,
                       int64_t& rowStride, int64_t& origin) {
  const int64_t rowPixels = ps.rowLength > 0 ? ps.rowLength : width;
  const int64_t elem = int64_t(n) * bytes;
  rowStride = rowPixels * elem;
  if (bytes < ps.alignment) rowStride = (rowStride + ps.alignment - 1) / ps.alignment * ps.alignment;
  int64_t skip = 0, lastRow = 0, end = 0;
  if (__builtin_mul_overflow(int64_t(ps.skipRows), rowStride, &skip) ||
      __builtin_mul_overflow(rows - 1, rowStride, &lastRow) || __builtin_add_overflow(skip, lastRow, &end) ||
      __builtin_add_overflow(end, (int64_t(ps.skipPixels) + cols) * elem, &end))
    return false;
  origin = skip + int64_t(ps.skipPixels) * elem;
  return true;
}

enum ArrayIndex : int {
  kVertexArray, kNormalArray, kColorArray, kSecondaryColorArray, kEdgeFlagArray,
  kTexCoordArray,  // unit 0 (the only unit glff has)
  kIndexArray,     // stored only: colour-index mode does not exist
  kFogCoordArray,
  kArrayCount
};

struct ClientArrays {
  // Mesa's initial formats (init_array in varray.c).
  std::array<ClientArray, kArrayCount> a{{
      {false, 4, GL_FLOAT}, {false, 3, GL_FLOAT}, {false, 4, GL_FLOAT}, {false, 3, GL_FLOAT},
      {false, 1, GL_UNSIGNED_BYTE}, {false, 4, GL_FLOAT}, {false, 1, GL_FLOAT}, {false, 1, GL_FLOAT}}};
  bool primitiveRestart = false;  // GL_PRIMITIVE_RESTART_NV via glEnableClientState, stored only

  PixelStore pack, unpack;

  struct Saved {
    GLbitfield mask;
    std::array<ClientArray, kArrayCount> a;
    bool primitiveRestart;
    PixelStore pack, unpack;
  };
  std::vector<Saved> stack;  // glPushClientAttrib
};

// The client array a capability names (GL_VERTEX_ARRAY ...), or nullptr. glEnable/glDisable/
// glIsEnabled accept these in a compatibility context as glEnableClientState does.
ClientArray* clientArrayForCap(ContextImpl& c, GLenum cap);
// glEnableClientState/glDisableClientState without the glBegin/glEnd check; false if `cap` is not a
// client capability (the caller records GL_INVALID_ENUM).
bool setClientState(ContextImpl& c, GLenum cap, bool on);

}  // namespace glff
