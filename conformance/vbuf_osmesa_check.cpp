// The draw module's vbuf stage against Mesa: polygon stipple with unfilled polygons, where the
// stipple shader, bound at a draw's first filled triangle, also reaches the lines and points still
// waiting in the vbuf stage's buffer. Which are still there depends on the buffer's size (4096
// bytes over llvmpipe's vertex size, 1020 indices) and on which vertices it shares (the flatshade
// stage copies each triangle's first two; twoside, offset, the clipper and line stipple copy too;
// glDrawElements shares through vsplit's vertex cache). The cases go around every threshold, then
// random draws mix them.
//   vbuf_osmesa_check [-v] [--every K]   (--every K: only every K-th case, for the sanitizer build)
#include <random>

#include "osmesa_check.h"

using namespace glff::conformance;

namespace {

constexpr int kW = 1024, kH = 128;

struct Options {
  GLenum mode = GL_TRIANGLES;  // GL_TRIANGLES, _STRIP, _FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON
  int count = 10;              // primitives (strips and fans: triangles; polygons: each of `sides`)
  int sides = 4;
  GLenum backMode = GL_LINE, frontMode = GL_FILL;
  bool lit = false, colorArray = false, fog = false, separate = false, twoSide = false, flat = false;
  bool offset = false, lineStipple = false, clip = false, indexed = false, cull = false;
  int repeatIndices = 0;  // indexed: every primitive reuses elements 0..k (0: distinct elements)
  uint32_t seed = 1;
};

// Back-facing primitives in a band, then one front-facing filled one in the same draw module
// batch: its first triangle binds the stipple shader.
template <class GL>
void vbufCase(GL& gl, const Options& o) {
  ortho(gl, kW, kH);
  GLubyte pat[128];
  for (int i = 0; i < 128; ++i) pat[i] = (i / 4) % 2 ? 0xAA : 0x55;
  gl.PolygonStipple(pat);
  gl.Enable(GL_POLYGON_STIPPLE);
  gl.PolygonMode(GL_BACK, o.backMode);
  gl.PolygonMode(GL_FRONT, o.frontMode);
  if (o.lit) {
    gl.Enable(GL_LIGHTING);
    gl.Enable(GL_LIGHT0);
  }
  if (o.fog) {
    gl.Enable(GL_FOG);
    gl.Fogi(GL_FOG_MODE, GL_LINEAR);
  }
  if (o.separate) gl.LightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  if (o.twoSide) gl.LightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
  if (o.flat) gl.ShadeModel(GL_FLAT);
  if (o.offset) {
    gl.Enable(GL_POLYGON_OFFSET_LINE);
    gl.PolygonOffset(1, 1);
  }
  if (o.lineStipple) {
    gl.Enable(GL_LINE_STIPPLE);
    gl.LineStipple(2, 0x3F3F);
  }
  if (o.cull) {
    gl.Enable(GL_CULL_FACE);
    gl.CullFace(GL_FRONT);  // the filled primitive is culled too: nothing binds the stipple shader
  }
  // Vertices: a band of columns 3 px apart; clockwise (back-facing) in window space.
  std::vector<float> xy, rgb;
  std::vector<GLuint> elems;
  std::mt19937 rng(o.seed);
  auto vtx = [&](float x, float y) {
    if (o.clip && rng() % 7 == 0) x -= 2000;  // now and then far left of the viewport
    xy.push_back(x);
    xy.push_back(y);
    for (int c = 0; c < 3; ++c) rgb.push_back(static_cast<float>(rng() % 256) / 255.0f);
  };
  const int n = o.count;
  switch (o.mode) {
    case GL_TRIANGLES:
      for (int i = 0; i < n; ++i) {
        const float x = 4.5f + 3 * i;
        vtx(x, 10.5f), vtx(x, 100.5f), vtx(x + 2, 10.5f);
      }
      break;
    case GL_QUADS:
      for (int i = 0; i < n; ++i) {
        const float x = 4.5f + 3 * i;
        vtx(x, 10.5f), vtx(x, 100.5f), vtx(x + 2, 100.5f), vtx(x + 2, 10.5f);
      }
      break;
    case GL_TRIANGLE_STRIP:
    case GL_QUAD_STRIP:
      for (int k = 0; k < n + 2; ++k) vtx(4.5f + 3 * (k / 2), (k % 2) == (o.mode == GL_QUAD_STRIP) ? 10.5f : 100.5f);
      break;
    case GL_TRIANGLE_FAN:
      vtx(4.5f, 120.5f);
      for (int k = 0; k <= n; ++k) vtx(4.5f + 3 * (n - k), 10.5f);
      break;
    default:  // polygons of `sides` vertices, each its own glBegin
      break;
  }
  const int vertsPerFilled = o.mode == GL_QUADS || o.mode == GL_QUAD_STRIP || o.mode == GL_POLYGON ? 4 : 3;
  auto filled = [&](auto&& emit) {  // front-facing (counter-clockwise), right of the band
    emit(1000.0f, 10.0f), emit(1020.0f, 10.0f);
    if (vertsPerFilled == 4) emit(1020.0f, 40.0f), emit(1000.0f, 40.0f);
    else emit(1010.0f, 40.0f);
  };
  if (o.mode == GL_POLYGON) {
    for (int i = 0; i < n; ++i) {
      gl.Begin(GL_POLYGON);
      const float x = 4.5f + 5 * i;
      gl.Vertex2f(x, 10.5f);
      for (int k = 1; k < o.sides - 1; ++k) gl.Vertex2f(x + 4.0f * (k - 1) / std::max(1, o.sides - 3), 100.5f - k);
      gl.Vertex2f(x + 4, 10.5f);
      gl.End();
    }
    gl.Begin(GL_POLYGON);
    filled([&](float x, float y) { gl.Vertex2f(x, y); });
    gl.End();
    return;
  }
  if (o.mode == GL_QUAD_STRIP) {  // the filled quad strip: (1000,10) (1000,40) (1020,10) (1020,40)
    const float q[8] = {1000, 10, 1000, 40, 1020, 10, 1020, 40};
    for (int k = 0; k < 4; ++k) xy.push_back(q[2 * k]), xy.push_back(q[2 * k + 1]), rgb.insert(rgb.end(), {1, 1, 1});
  } else if (o.mode == GL_TRIANGLE_STRIP) {  // a 4-vertex strip: not converted to GL_TRIANGLES
    const float q[8] = {1000, 10, 1020, 10, 1000, 40, 1020, 40};
    for (int k = 0; k < 4; ++k) xy.push_back(q[2 * k]), xy.push_back(q[2 * k + 1]), rgb.insert(rgb.end(), {1, 1, 1});
  } else if (o.mode == GL_TRIANGLE_FAN) {
    const float q[8] = {1000, 10, 1020, 10, 1020, 40, 1000, 40};
    for (int k = 0; k < 4; ++k) xy.push_back(q[2 * k]), xy.push_back(q[2 * k + 1]), rgb.insert(rgb.end(), {1, 1, 1});
  } else {
    filled([&](float x, float y) { xy.push_back(x), xy.push_back(y), rgb.insert(rgb.end(), {1, 1, 1}); });
  }
  const int first = static_cast<int>(xy.size() / 2) - (o.mode == GL_TRIANGLES ? 3 : 4);
  gl.EnableClientState(GL_VERTEX_ARRAY);
  gl.VertexPointer(2, GL_FLOAT, 0, xy.data());
  if (o.colorArray) {
    gl.EnableClientState(GL_COLOR_ARRAY);
    gl.ColorPointer(3, GL_FLOAT, 0, rgb.data());
  }
  const bool separateFilled = o.mode != GL_TRIANGLES && o.mode != GL_QUADS;
  if (o.indexed) {
    const int band = separateFilled ? first : static_cast<int>(xy.size() / 2);
    for (int i = 0; i < band; ++i) elems.push_back(o.repeatIndices ? static_cast<GLuint>(i % o.repeatIndices) : i);
    if (separateFilled) {
      gl.DrawElements(o.mode, static_cast<GLsizei>(elems.size()), GL_UNSIGNED_INT, elems.data());
      const GLuint rest[4] = {GLuint(first), GLuint(first + 1), GLuint(first + 2), GLuint(first + 3)};
      gl.DrawElements(o.mode, 4, GL_UNSIGNED_INT, rest);
    } else {
      // The band's elements may repeat the first few; the filled one keeps its own.
      for (int k = static_cast<int>(elems.size()) - (o.mode == GL_TRIANGLES ? 3 : 4); k < static_cast<int>(elems.size()); ++k)
        elems[k] = k;
      gl.DrawElements(o.mode, static_cast<GLsizei>(elems.size()), GL_UNSIGNED_INT, elems.data());
    }
  } else if (separateFilled) {
    gl.DrawArrays(o.mode, 0, first);
    gl.DrawArrays(o.mode, first, 4);
  } else {
    gl.DrawArrays(o.mode, 0, static_cast<GLsizei>(xy.size() / 2));
  }
}

std::string describe(const Options& o) {
  char b[200];
  std::snprintf(b, sizeof b, "mode %u n %d sides %d back %x front %x%s%s%s%s%s%s%s%s%s%s%s rep %d seed %u", o.mode,
                o.count, o.sides, o.backMode, o.frontMode, o.lit ? " lit" : "", o.colorArray ? " colours" : "",
                o.fog ? " fog" : "", o.separate ? " separate" : "", o.twoSide ? " two-sided" : "", o.flat ? " flat" : "",
                o.offset ? " offset" : "", o.lineStipple ? " line-stipple" : "", o.clip ? " clipped" : "",
                o.indexed ? " indexed" : "", o.cull ? " cull" : "", o.repeatIndices, o.seed);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  Runner R;
  R.options(argc, argv);
  const Setup s{kW, kH, false, 24};
  auto run = [&](const Options& o) { R.run(describe(o), s, [&](auto& gl, auto&) { vbufCase(gl, o); }); };

  // Around each threshold: the vertex size (position, colour, secondary colour, fog, back
  // colours), shared and copied vertices, the index limit, points and lines.
  const GLenum modes[] = {GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON};
  for (GLenum mode : modes)
    for (GLenum back : {GLenum(GL_LINE), GLenum(GL_POINT)})
      for (int state = 0; state < 6; ++state) {
        Options o;
        o.mode = mode;
        o.backMode = back;
        o.lit = state >= 1;
        o.separate = state == 2 || state == 4;
        o.twoSide = state >= 3;
        o.fog = state == 5;
        // The number of primitives that fills the buffer lies between 8 and 200 in every state.
        for (int n : {8, 16, 17, 18, 27, 28, 29, 32, 33, 42, 43, 44, 50, 51, 52, 64, 65, 85, 86, 87, 128, 170, 200}) {
          o.count = n;
          if (mode == GL_POLYGON) {
            for (int sides : {4, 5, 7}) {
              o.sides = sides;
              if (n <= 90) run(o);
            }
          } else {
            run(o);
          }
        }
      }
  // glDrawElements: distinct elements, elements repeated (shared vertices), and the index limit.
  for (GLenum mode : {GLenum(GL_TRIANGLES), GLenum(GL_TRIANGLE_STRIP), GLenum(GL_QUADS)})
    for (int rep : {0, 3, 4, 6, 9})
      for (bool lit : {false, true})
        for (int n : {40, 62, 63, 64, 84, 85, 86, 126, 127, 128, 169, 170, 171, 200, 300}) {
          Options o;
          o.mode = mode;
          o.indexed = true;
          o.repeatIndices = rep;
          o.lit = lit;
          o.count = n;
          run(o);
        }
  // Random mixtures.
  std::mt19937 rng(20261217);
  for (int k = 0; k < 400; ++k) {
    Options o;
    o.seed = rng();
    o.mode = modes[rng() % 6];
    o.count = 1 + static_cast<int>(rng() % 220);
    if (o.mode == GL_POLYGON) o.count = 1 + o.count % 120;
    o.sides = 3 + static_cast<int>(rng() % 6);
    const GLenum pm[3] = {GL_LINE, GL_POINT, GL_FILL};
    o.backMode = pm[rng() % 2];
    o.frontMode = pm[rng() % 3];
    o.lit = rng() % 2;
    o.colorArray = rng() % 2;
    o.fog = rng() % 3 == 0;
    o.separate = o.lit && rng() % 3 == 0;
    o.twoSide = o.lit && rng() % 3 == 0;
    o.flat = rng() % 3 == 0;
    o.offset = rng() % 4 == 0;
    o.lineStipple = rng() % 4 == 0;
    o.clip = rng() % 4 == 0;
    o.indexed = o.mode != GL_POLYGON && rng() % 3 == 0;
    o.repeatIndices = o.indexed && rng() % 2 ? 3 + static_cast<int>(rng() % 8) : 0;
    o.cull = rng() % 8 == 0;
    run(o);
  }
  std::printf("%d passed, %d failed\n", R.passed, R.failed);
  return R.failed ? 1 : 0;
}
