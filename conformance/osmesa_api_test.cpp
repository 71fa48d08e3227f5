// The drop-in's OSMesa semantics against Mesa's, through the C ABI: both libraries are loaded with
// dlopen (RTLD_LOCAL, so their identical symbol names do not collide) and driven by the same call
// sequence. Every colour format and type OSMesa accepts, OSMESA_Y_UP, OSMESA_ROW_LENGTH, the depth
// and stencil formats it picks, the formats MakeCurrent rejects, and when the user's buffer is
// written must agree byte for byte.
//
//   osmesa_api_test LIBGLFF_OSMESA.so [LIBOSMESA.so]
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

struct Lib {
  void* handle = nullptr;
  std::string name;
  template <class F>
  F fn(const char* sym) const {
    void* p = dlsym(handle, sym);
    if (!p) {
      std::fprintf(stderr, "%s: missing %s\n", name.c_str(), sym);
      std::exit(2);
    }
    return reinterpret_cast<F>(p);
  }
};

// The calls a test uses, looked up in one library.
struct Api {
  decltype(&OSMesaCreateContextExt) CreateContextExt;
  decltype(&OSMesaMakeCurrent) MakeCurrent;
  decltype(&OSMesaDestroyContext) DestroyContext;
  decltype(&OSMesaPixelStore) PixelStore;
  decltype(&OSMesaGetIntegerv) GetIntegerv;
  decltype(&OSMesaGetDepthBuffer) GetDepthBuffer;
  decltype(&OSMesaGetColorBuffer) GetColorBuffer;
  decltype(&glClearColor) ClearColor;
  decltype(&glClear) Clear;
  decltype(&glEnable) Enable;
  decltype(&glBegin) Begin;
  decltype(&glEnd) End;
  decltype(&glColor4f) Color4f;
  decltype(&glVertex3f) Vertex3f;
  decltype(&glNormal3f) Normal3f;
  decltype(&glFinish) Finish;
  decltype(&glFlush) Flush;
  explicit Api(const Lib& l)
      : CreateContextExt(l.fn<decltype(CreateContextExt)>("OSMesaCreateContextExt")),
        MakeCurrent(l.fn<decltype(MakeCurrent)>("OSMesaMakeCurrent")),
        DestroyContext(l.fn<decltype(DestroyContext)>("OSMesaDestroyContext")),
        PixelStore(l.fn<decltype(PixelStore)>("OSMesaPixelStore")),
        GetIntegerv(l.fn<decltype(GetIntegerv)>("OSMesaGetIntegerv")),
        GetDepthBuffer(l.fn<decltype(GetDepthBuffer)>("OSMesaGetDepthBuffer")),
        GetColorBuffer(l.fn<decltype(GetColorBuffer)>("OSMesaGetColorBuffer")),
        ClearColor(l.fn<decltype(ClearColor)>("glClearColor")),
        Clear(l.fn<decltype(Clear)>("glClear")),
        Enable(l.fn<decltype(Enable)>("glEnable")),
        Begin(l.fn<decltype(Begin)>("glBegin")),
        End(l.fn<decltype(End)>("glEnd")),
        Color4f(l.fn<decltype(Color4f)>("glColor4f")),
        Vertex3f(l.fn<decltype(Vertex3f)>("glVertex3f")),
        Normal3f(l.fn<decltype(Normal3f)>("glNormal3f")),
        Finish(l.fn<decltype(Finish)>("glFinish")),
        Flush(l.fn<decltype(Flush)>("glFlush")) {}
};

struct Case {
  GLenum format, type;
  int depth, stencil;
  bool yUp;
  int rowLength;  // 0, or the pixels from one row to the next (less than the width: rows overlap)
  int width = 37, height = 23;  // past 16384 the viewport is clamped to MAX_VIEWPORT_DIMS
};

struct Result {
  GLboolean made = GL_FALSE;
  std::vector<uint8_t> beforeFlush, color, depth;
  GLint ints[6] = {};
  GLint depthW = 0, depthH = 0, depthBpv = 0;
  GLboolean depthOk = GL_FALSE;
};

int bytesPerPixel(GLenum format, GLenum type) {
  const int ch = format == OSMESA_RGB ? 3 : 4;
  if (type == GL_UNSIGNED_SHORT_5_6_5) return 2;
  return ch * (type == GL_UNSIGNED_BYTE ? 1 : type == GL_UNSIGNED_SHORT ? 2 : 4);
}

Result run(const Api& gl, const Case& c) {
  const int W = c.width, H = c.height;
  Result r;
  OSMesaContext ctx = gl.CreateContextExt(c.format, c.depth, c.stencil, 0, nullptr);
  if (!ctx) return r;
  const int stride = std::max(c.rowLength, W) * bytesPerPixel(c.format, c.type);
  std::vector<uint8_t> buf(static_cast<size_t>(stride) * H, 0xA5);  // a pattern glFinish must overwrite
  r.made = gl.MakeCurrent(ctx, buf.data(), c.type, W, H);
  if (r.made) {
    gl.PixelStore(OSMESA_Y_UP, c.yUp ? 1 : 0);
    if (c.rowLength) gl.PixelStore(OSMESA_ROW_LENGTH, c.rowLength);
    gl.ClearColor(0.25f, 0.5f, 0.75f, 1.0f);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.Enable(GL_DEPTH_TEST);
    gl.Begin(GL_TRIANGLES);
    gl.Color4f(1.0f, 0.2f, 0.1f, 0.8f);
    gl.Vertex3f(-0.9f, -0.8f, 0.3f);
    gl.Color4f(0.1f, 0.9f, 0.3f, 0.4f);
    gl.Vertex3f(0.8f, -0.5f, -0.2f);
    gl.Color4f(0.2f, 0.3f, 1.0f, 1.0f);
    gl.Vertex3f(0.1f, 0.9f, 0.6f);
    gl.End();
    r.beforeFlush = buf;  // OSMesa writes the user's buffer only at glFlush/glFinish
    gl.Finish();
    r.color = buf;
    const GLint names[6] = {OSMESA_WIDTH, OSMESA_HEIGHT, OSMESA_FORMAT, OSMESA_TYPE, OSMESA_ROW_LENGTH, OSMESA_Y_UP};
    for (int i = 0; i < 6; ++i) gl.GetIntegerv(names[i], &r.ints[i]);
    void* z = nullptr;
    r.depthOk = gl.GetDepthBuffer(ctx, &r.depthW, &r.depthH, &r.depthBpv, &z);
    if (r.depthOk && z) {
      const auto* p = static_cast<const uint8_t*>(z);
      r.depth.assign(p, p + static_cast<size_t>(r.depthW) * r.depthH * r.depthBpv);
    }
  }
  gl.MakeCurrent(nullptr, nullptr, 0, 0, 0);
  gl.DestroyContext(ctx);
  return r;
}

}  // namespace

// Where Mesa corrupts memory, glff refuses (docs/robustness.md): OSMesaPixelStore(OSMESA_ROW_LENGTH,
// -5) keeps the row length it had, and a draw and glFinish then write only the user's buffer
// (guard bytes on both sides stay as they were). Run on glff alone: Mesa 22.3 writes before the
// buffer here.
bool refusesNegativeRowLength(const Api& gl) {
  constexpr int W = 16, H = 8, kGuard = 4096;
  OSMesaContext ctx = gl.CreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!ctx) return false;
  std::vector<uint8_t> mem(kGuard + W * H * 4 + kGuard, 0x5A);
  uint8_t* buf = mem.data() + kGuard;
  if (!gl.MakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) return false;
  gl.PixelStore(OSMESA_ROW_LENGTH, 12);
  gl.PixelStore(OSMESA_ROW_LENGTH, -5);
  GLint row = 0;
  gl.GetIntegerv(OSMESA_ROW_LENGTH, &row);
  gl.ClearColor(1, 0, 0, 1);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  gl.Begin(GL_TRIANGLES);
  gl.Vertex3f(-1, -1, 0);
  gl.Vertex3f(1, -1, 0);
  gl.Vertex3f(0, 1, 0);
  gl.End();
  gl.Finish();
  bool guards = true;
  for (int i = 0; i < kGuard; ++i) guards &= mem[i] == 0x5A && mem[mem.size() - 1 - i] == 0x5A;
  gl.MakeCurrent(nullptr, nullptr, 0, 0, 0);
  gl.DestroyContext(ctx);
  std::printf("%s negative OSMESA_ROW_LENGTH refused (row length %d, guards %s)\n", row == 12 && guards ? "same" : "DIFF",
              row, guards ? "intact" : "overwritten");
  return row == 12 && guards;
}

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s LIBGLFF_OSMESA.so [LIBOSMESA.so]\n", argv[0]);
    return 2;
  }
  Lib ours{dlopen(argv[1], RTLD_NOW | RTLD_LOCAL), argv[1]};
  Lib mesa{dlopen(argc > 2 ? argv[2] : "libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL), "Mesa OSMesa"};
  if (!ours.handle || !mesa.handle) {
    std::fprintf(stderr, "dlopen failed: %s\n", dlerror());
    return 2;
  }
  const Api a(ours), b(mesa);
  std::vector<Case> cases;
  for (GLenum f : {GLenum(OSMESA_RGBA), GLenum(OSMESA_BGRA), GLenum(OSMESA_ARGB), GLenum(OSMESA_RGB)})
    for (GLenum t : {GLenum(GL_UNSIGNED_BYTE), GLenum(GL_FLOAT), GLenum(GL_UNSIGNED_SHORT)})
      for (bool up : {true, false}) cases.push_back({f, t, 24, 0, up, 0});
  cases.push_back({OSMESA_RGB_565, GL_UNSIGNED_SHORT_5_6_5, 16, 0, true, 0});
  cases.push_back({OSMESA_RGBA, GL_UNSIGNED_BYTE, 24, 8, true, 50});   // row length, Z24S8
  cases.push_back({OSMESA_RGBA, GL_UNSIGNED_BYTE, 16, 0, false, 40});  // Z16
  cases.push_back({OSMESA_RGBA, GL_UNSIGNED_BYTE, 24, 0, true, 20});   // rows overlap
  cases.push_back({OSMESA_RGBA, GL_UNSIGNED_BYTE, 24, 0, false, 30});
  // Wider or taller than MAX_VIEWPORT_DIMS: the clear covers the whole buffer, the triangle only
  // the clamped viewport.
  cases.push_back({OSMESA_RGBA, GL_UNSIGNED_BYTE, 24, 0, true, 0, 16390, 3});
  cases.push_back({OSMESA_BGRA, GL_FLOAT, 16, 0, false, 0, 2, 16400});
  cases.push_back({OSMESA_RGBA, GL_UNSIGNED_BYTE, 0, 8, true, 0});     // stencil only: no depth
  cases.push_back({OSMESA_RGBA, GL_UNSIGNED_BYTE, 8, 0, true, 0});     // too few depth bits: none
  cases.push_back({OSMESA_BGR, GL_UNSIGNED_BYTE, 24, 0, true, 0});     // MakeCurrent fails
  cases.push_back({OSMESA_RGB_565, GL_UNSIGNED_BYTE, 24, 0, true, 0}); // wrong type: fails
  cases.push_back({OSMESA_COLOR_INDEX, GL_UNSIGNED_BYTE, 24, 0, true, 0});
  int failed = 0;
  for (const Case& c : cases) {
    const Result x = run(a, c), y = run(b, c);
    std::string what;
    if (x.made != y.made) what += " MakeCurrent";
    if (x.beforeFlush != y.beforeFlush) what += " buffer-before-flush";
    if (x.color != y.color) {
      size_t n = 0;
      for (size_t i = 0; i < std::min(x.color.size(), y.color.size()); ++i) n += x.color[i] != y.color[i];
      what += " colour(" + std::to_string(n) + " bytes)";
      if (std::getenv("OSMESA_API_TEST_VERBOSE")) {
        int shown = 0;
        for (size_t i = 0; i < std::min(x.color.size(), y.color.size()) && shown < 12; ++i)
          if (x.color[i] != y.color[i]) {
            std::printf("  byte %zu: glff %d mesa %d\n", i, x.color[i], y.color[i]);
            ++shown;
          }
      }
    }
    if (std::memcmp(x.ints, y.ints, sizeof x.ints) != 0) what += " GetIntegerv";
    if (x.depthOk != y.depthOk || x.depthW != y.depthW || x.depthBpv != y.depthBpv) what += " depth-format";
    if (x.depth != y.depth) what += " depth-values";
    // Known difference (docs/known-differences.md): llvmpipe garbles the 3-channel 8- and 16-bit
    // formats (overlapping 4-byte pixel writes); glff writes the image a user expects. A listed
    // difference that disappears fails too, so the list stays true.
    const bool known = c.format == OSMESA_RGB && c.type != GL_FLOAT;
    const bool colourOnly = x.color != y.color && what.rfind(" colour(", 0) == 0 && what.find(')') == what.size() - 1;
    const bool ok = known ? colourOnly : what.empty();
    std::printf("%s format 0x%x type 0x%x depth %d stencil %d y_up %d row %d%s\n",
                ok ? (known ? "known" : "same") : (known ? "FIXED?" : "DIFF"), c.format, c.type, c.depth, c.stencil,
                c.yUp, c.rowLength, what.c_str());
    failed += !ok;
  }
  failed += !refusesNegativeRowLength(a);
  std::printf("%zu passed, %d failed\n", cases.size() + 1 - failed, failed);
  return failed ? 1 : 0;
}
