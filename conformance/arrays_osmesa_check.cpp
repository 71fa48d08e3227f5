// Client arrays, glGet* and glReadPixels against Mesa's OSMesa (llvmpipe), in one process: every
// case runs the same GL calls through Mesa's gl* functions and through glff::Context and requires
// identical RGBA8 / float colour buffers, identical glGetError sequences, identical glGet* results
// (all four forms) and identical glReadPixels bytes. Prints "N passed, M failed"; exit status 0 iff
// nothing failed. With --untracked FILE it also writes the GL 1.x pnames Mesa answers and glff does
// not (the list api_get.cpp warns for).
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <glff/context.h>

#include "osmesa_check.h"

namespace {

using namespace glff::conformance;

template <class GL>
void perspective(GL& gl) {
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  gl.Frustum(-1, 1, -1, 1, 1.5, 20);
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  gl.Translatef(0, 0, -4);
  gl.Rotatef(30, 1, 0.5f, 0.2f);
}

// Array data of any type, filled from doubles.
struct Blob {
  std::vector<uint8_t> bytes;
  void* data() { return bytes.data(); }
};

int typeSize(GLenum t) {
  switch (t) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: return 2;
    case GL_DOUBLE: return 8;
    default: return 4;
  }
}

// Writes element i, component k of value v (normalised [-1,1]/[0,1] for normalised use, else raw).
void put(Blob& b, GLenum type, int stride, int i, int k, double v, bool normalized) {
  const size_t off = static_cast<size_t>(i) * stride + static_cast<size_t>(k) * typeSize(type);
  if (b.bytes.size() < off + 8) b.bytes.resize(off + 8, 0xcd);
  uint8_t* p = b.bytes.data() + off;
  auto clampi = [](double x, double lo, double hi) { return x < lo ? lo : x > hi ? hi : x; };
  switch (type) {
    case GL_BYTE: { int8_t x = (int8_t)clampi(normalized ? std::lround(v * 127.5) : v, -128, 127); std::memcpy(p, &x, 1); break; }
    case GL_UNSIGNED_BYTE: { uint8_t x = (uint8_t)clampi(normalized ? std::lround(v * 255) : v, 0, 255); std::memcpy(p, &x, 1); break; }
    case GL_SHORT: { int16_t x = (int16_t)clampi(normalized ? std::lround(v * 32767.5) : v, -32768, 32767); std::memcpy(p, &x, 2); break; }
    case GL_UNSIGNED_SHORT: { uint16_t x = (uint16_t)clampi(normalized ? std::lround(v * 65535) : v, 0, 65535); std::memcpy(p, &x, 2); break; }
    case GL_INT: { int32_t x = (int32_t)clampi(normalized ? std::llround(v * 2147483647.0) : v, -2147483648.0, 2147483647.0); std::memcpy(p, &x, 4); break; }
    case GL_UNSIGNED_INT: { uint32_t x = (uint32_t)clampi(normalized ? std::llround(v * 4294967295.0) : v, 0, 4294967295.0); std::memcpy(p, &x, 4); break; }
    case GL_FLOAT: { float x = (float)v; std::memcpy(p, &x, 4); break; }
    case GL_DOUBLE: { std::memcpy(p, &v, 8); break; }
  }
}

const GLenum kColorTypes[] = {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE};
const GLenum kVertexTypes[] = {GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE};
const GLenum kNormalTypes[] = {GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE};
const GLenum kModes[] = {GL_POINTS, GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP, GL_TRIANGLES, GL_TRIANGLE_STRIP,
                         GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON};

// A mesh of `n` vertices in pixel coordinates (integers, so every vertex type can hold them).
struct Mesh {
  std::vector<double> pos, col, nrm;  // 4, 4, 3 per vertex
  int n = 0;
};

Mesh randomMesh(std::mt19937& rng, int n, int w, int h, bool signedColors = false) {
  Mesh m;
  m.n = n;
  std::uniform_int_distribution<int> px(-4, w + 4), py(-4, h + 4);
  std::uniform_real_distribution<double> c(signedColors ? -1.0 : 0.0, 1.0), nn(-1, 1);
  for (int i = 0; i < n; ++i) {
    m.pos.insert(m.pos.end(), {double(px(rng)), double(py(rng)), double(std::uniform_int_distribution<int>(-1, 1)(rng)), 1.0});
    m.col.insert(m.col.end(), {c(rng), c(rng), c(rng), c(rng)});
    m.nrm.insert(m.nrm.end(), {nn(rng), nn(rng), nn(rng)});
  }
  return m;
}

struct ArraysSpec {
  GLenum vtype = GL_FLOAT;
  int vsize = 3, vpad = 0;
  bool color = true;
  GLenum ctype = GL_FLOAT;
  int csize = 4, cpad = 0;
  bool normal = false;
  GLenum ntype = GL_FLOAT;
  int npad = 0;
};

struct Arrays {
  Blob v, c, n;
  int vstride = 0, cstride = 0, nstride = 0;
};

// Stride 0 when the padding is 0 (tightly packed), else the element plus padding bytes.
Arrays makeArrays(const Mesh& m, const ArraysSpec& s) {
  Arrays a;
  const int vel = s.vsize * typeSize(s.vtype), cel = s.csize * typeSize(s.ctype), nel = 3 * typeSize(s.ntype);
  const int vs = vel + s.vpad, cs = cel + s.cpad, ns = nel + s.npad;
  a.vstride = s.vpad ? vs : 0;
  a.cstride = s.cpad ? cs : 0;
  a.nstride = s.npad ? ns : 0;
  for (int i = 0; i < m.n; ++i) {
    for (int k = 0; k < s.vsize; ++k) put(a.v, s.vtype, vs, i, k, m.pos[i * 4 + k], false);
    for (int k = 0; k < s.csize; ++k) put(a.c, s.ctype, cs, i, k, m.col[i * 4 + k], true);
    for (int k = 0; k < 3; ++k) put(a.n, s.ntype, ns, i, k, m.nrm[i * 3 + k], true);
  }
  return a;
}

template <class GL>
void bindArrays(GL& gl, Arrays& a, const ArraysSpec& s) {
  gl.EnableClientState(GL_VERTEX_ARRAY);
  gl.VertexPointer(s.vsize, s.vtype, a.vstride, a.v.data());
  if (s.color) {
    gl.EnableClientState(GL_COLOR_ARRAY);
    gl.ColorPointer(s.csize, s.ctype, a.cstride, a.c.data());
  }
  if (s.normal) {
    gl.EnableClientState(GL_NORMAL_ARRAY);
    gl.NormalPointer(s.ntype, a.nstride, a.n.data());
  }
}

template <class GL>
void lit(GL& gl, bool colorMaterial) {
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  const GLfloat pos[] = {0.3f, 0.5f, 1.0f, 0.0f};
  gl.Lightfv(GL_LIGHT0, GL_POSITION, pos);
  const GLfloat spec[] = {0.6f, 0.6f, 0.6f, 1};
  gl.Materialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
  gl.Materialf(GL_FRONT_AND_BACK, GL_SHININESS, 20);
  gl.LightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
  if (colorMaterial) {
    gl.ColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    gl.Enable(GL_COLOR_MATERIAL);
  }
}

std::vector<GLenum> allEnums() {
  std::vector<GLenum> v;
#define GLFF_ENUM(name, value) v.push_back(static_cast<GLenum>(value));
#include <glff/gl_enums.def>
#undef GLFF_ENUM
  std::set<GLenum> s(v.begin(), v.end());
  return {s.begin(), s.end()};
}

std::map<GLenum, std::string> enumNames() {
  std::map<GLenum, std::string> m;
#define GLFF_ENUM(name, value) m.emplace(static_cast<GLenum>(value), #name);
#include <glff/gl_enums.def>
#undef GLFF_ENUM
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  Runner R;
  R.options(argc, argv);
  const char* untrackedOut = nullptr;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--untracked") && i + 1 < argc) untrackedOut = argv[++i];
  }
  const Setup s8{64, 64, false, 24}, sf{64, 64, true, 24};

  // --- 1. Every vertex type, size and stride; colour arrays of every type, size and stride ---
  {
    std::mt19937 rng(1);
    int variant = 0;
    for (GLenum vt : kVertexTypes)
      for (int vs : {2, 3, 4})
        for (int vpad : {0, 4})
          for (GLenum ct : kColorTypes)
            for (int cs : {3, 4}) {
              const int cpad = (variant++ % 3) * 4;
              const Mesh m = randomMesh(rng, 30, 64, 64);
              ArraysSpec spec{vt, vs, vpad, true, ct, cs, cpad};
              for (const Setup& st : {s8, sf}) {
                if (st.floatBuffer && variant % 4) continue;
                R.run("types v" + std::to_string(vs) + "/" + std::to_string(vt) + "+" + std::to_string(vpad) + " c" +
                          std::to_string(cs) + "/" + std::to_string(ct) + "+" + std::to_string(cpad),
                      st, [&](auto& gl, auto& r) {
                        Arrays a = makeArrays(m, spec);
                        ortho(gl, 64, 64);
                        bindArrays(gl, a, spec);
                        gl.DrawArrays(GL_TRIANGLES, 0, 30);
                        r.err("DrawArrays");
                        r.get(GL_CURRENT_COLOR);
                      });
              }
            }
  }
  // --- 2. Normals of every type, lit, with colour material from a colour array ---
  {
    std::mt19937 rng(2);
    for (GLenum nt : kNormalTypes)
      for (int npad : {0, 6})
        for (GLenum ct : {GL_UNSIGNED_BYTE, GL_FLOAT, GL_SHORT})
          for (bool cm : {false, true}) {
            Mesh m = randomMesh(rng, 48, 2, 2);
            for (int i = 0; i < m.n; ++i)
              for (int k = 0; k < 3; ++k) m.pos[i * 4 + k] = std::uniform_real_distribution<double>(-1.5, 1.5)(rng);
            ArraysSpec spec{GL_FLOAT, 3, 0, true, ct, 4, 0, true, nt, npad};
            for (const Setup& st : {s8, sf})
              R.run("lit n" + std::to_string(nt) + "+" + std::to_string(npad) + " c" + std::to_string(ct) +
                        (cm ? " colormat" : ""),
                    st, [&](auto& gl, auto& r) {
                      Arrays a = makeArrays(m, spec);
                      perspective(gl);
                      lit(gl, cm);
                      gl.Color4f(0.2f, 0.4f, 0.6f, 0.8f);
                      gl.Normal3f(0, 0, 1);
                      bindArrays(gl, a, spec);
                      gl.DrawArrays(GL_TRIANGLES, 0, 48);
                      r.err("DrawArrays");
                      r.get(GL_CURRENT_COLOR);
                      r.get(GL_CURRENT_NORMAL);
                      GLfloat mat[4];
                      gl.GetMaterialfv(GL_FRONT, GL_DIFFUSE, mat);
                      r.bytes("diffuse after draw", mat, sizeof mat);
                      gl.DrawElements(GL_TRIANGLES, 0, GL_UNSIGNED_BYTE, nullptr);
                      const GLushort idx[] = {0, 5, 9, 40, 2, 7, 3, 3, 1};
                      gl.DrawElements(GL_TRIANGLES, 9, GL_UNSIGNED_SHORT, idx);
                      r.err("DrawElements");
                      gl.GetMaterialfv(GL_FRONT, GL_DIFFUSE, mat);
                      r.bytes("diffuse after elements", mat, sizeof mat);
                    });
          }
  }
  // --- 3. Every mode through DrawArrays, DrawElements (each index type) and DrawRangeElements;
  //        flat and smooth; quads whose diagonals differ between the paths ---
  {
    std::mt19937 rng(3);
    for (GLenum mode : kModes)
      for (bool flat : {false, true})
        for (int path = 0; path < 6; ++path) {
          // Flat-shaded lines differ in immediate mode too (path 5): a pipeline difference, not the arrays'.
          if (flat && (mode == GL_LINES || mode == GL_LINE_LOOP || mode == GL_LINE_STRIP)) continue;
          const Mesh m = randomMesh(rng, 24, 64, 64);
          std::vector<uint32_t> order(24);
          for (int i = 0; i < 24; ++i) order[i] = (i * 7) % 24;
          R.run("mode " + std::to_string(mode) + (flat ? " flat" : "") + " path " + std::to_string(path), s8,
                [&](auto& gl, auto& r) {
                  ArraysSpec spec;
                  Arrays a = makeArrays(m, spec);
                  ortho(gl, 64, 64);
                  if (flat) gl.ShadeModel(GL_FLAT);
                  bindArrays(gl, a, spec);
                  std::vector<uint8_t> i8(order.begin(), order.end());
                  std::vector<uint16_t> i16(order.begin(), order.end());
                  switch (path) {
                    case 5:
                      gl.Begin(mode);
                      for (int i = 0; i < 24; ++i) {
                        gl.Color4dv(&m.col[i * 4]);
                        gl.Vertex2d(m.pos[i * 4], m.pos[i * 4 + 1]);
                      }
                      gl.End();
                      break;
                    case 0: gl.DrawArrays(mode, 0, 24); break;
                    case 1: gl.DrawElements(mode, 24, GL_UNSIGNED_BYTE, i8.data()); break;
                    case 2: gl.DrawElements(mode, 24, GL_UNSIGNED_SHORT, i16.data()); break;
                    case 3: gl.DrawElements(mode, 24, GL_UNSIGNED_INT, order.data()); break;
                    case 4: gl.DrawRangeElements(mode, 0, 23, 24, GL_UNSIGNED_INT, order.data()); break;
                  }
                  r.err("draw");
                });
        }
    // A quad grid drawn both ways (DrawArrays uses the 0-2 diagonal, DrawElements 1-3).
    for (int path = 0; path < 2; ++path)
      for (const Setup& st : {s8, sf})
        R.run(std::string("quads ") + (path ? "DrawElements" : "DrawArrays"), st, [&](auto& gl, auto& r) {
          std::vector<float> v, c;
          std::vector<GLuint> idx;
          for (int q = 0; q < 16; ++q) {
            const float x = (q % 4) * 16.0f + 1, y = (q / 4) * 16.0f + 1;
            const float pts[4][2] = {{x, y}, {x + 13, y + 1}, {x + 14, y + 13}, {x + 2, y + 12}};
            for (int k = 0; k < 4; ++k) {
              v.insert(v.end(), {pts[k][0], pts[k][1]});
              c.insert(c.end(), {float(k == 0), float(k == 1), float(k == 2), 1.0f});
              idx.push_back(static_cast<GLuint>(idx.size()));
            }
          }
          ortho(gl, 64, 64);
          gl.EnableClientState(GL_VERTEX_ARRAY);
          gl.EnableClientState(GL_COLOR_ARRAY);
          gl.VertexPointer(2, GL_FLOAT, 0, v.data());
          gl.ColorPointer(4, GL_FLOAT, 0, c.data());
          if (path) gl.DrawElements(GL_QUADS, 64, GL_UNSIGNED_INT, idx.data());
          else gl.DrawArrays(GL_QUADS, 0, 64);
          r.err("quads");
        });
  }
  // --- 4. Interleaved arrays, every format ---
  {
    const GLenum formats[] = {GL_V2F, GL_V3F, GL_C4UB_V2F, GL_C4UB_V3F, GL_C3F_V3F, GL_N3F_V3F, GL_C4F_N3F_V3F,
                              GL_T2F_V3F, GL_T4F_V4F, GL_T2F_C4UB_V3F, GL_T2F_C3F_V3F, GL_T2F_N3F_V3F,
                              GL_T2F_C4F_N3F_V3F, GL_T4F_C4F_N3F_V4F};
    std::mt19937 rng(4);
    for (GLenum f : formats)
      for (int extra : {0, 8}) {
        // Fill a generous buffer with plausible values: floats in [0,1] or pixel coordinates, bytes random.
        std::vector<float> data(40 * 20);
        for (size_t i = 0; i < data.size(); ++i) data[i] = std::uniform_real_distribution<float>(0.05f, 0.95f)(rng);
        R.run("interleaved " + std::to_string(f) + " +" + std::to_string(extra), s8, [&](auto& gl, auto& r) {
          gl.MatrixMode(GL_PROJECTION);
          gl.LoadIdentity();
          gl.Ortho(0, 1, 0, 1, -1, 1);
          gl.MatrixMode(GL_MODELVIEW);
          gl.LoadIdentity();
          gl.Enable(GL_LIGHTING);
          gl.Enable(GL_LIGHT0);
          gl.Enable(GL_COLOR_MATERIAL);
          gl.EnableClientState(GL_EDGE_FLAG_ARRAY);
          gl.EnableClientState(GL_SECONDARY_COLOR_ARRAY);
          gl.DisableClientState(GL_SECONDARY_COLOR_ARRAY);
          GLint defstride = 0;
          gl.InterleavedArrays(f, 0, data.data());
          r.err("InterleavedArrays");
          gl.GetIntegerv(GL_VERTEX_ARRAY_STRIDE, &defstride);
          gl.InterleavedArrays(f, extra ? extra + 64 : 0, data.data());
          r.err("InterleavedArrays stride");
          for (GLenum p : {GL_VERTEX_ARRAY, GL_COLOR_ARRAY, GL_NORMAL_ARRAY, GL_TEXTURE_COORD_ARRAY, GL_EDGE_FLAG_ARRAY,
                           GL_INDEX_ARRAY, GL_VERTEX_ARRAY_SIZE, GL_VERTEX_ARRAY_STRIDE, GL_COLOR_ARRAY_SIZE,
                           GL_COLOR_ARRAY_TYPE, GL_COLOR_ARRAY_STRIDE, GL_NORMAL_ARRAY_STRIDE,
                           GL_TEXTURE_COORD_ARRAY_SIZE, GL_TEXTURE_COORD_ARRAY_STRIDE})
            r.get(p);
          void* ptrs[3];
          gl.GetPointerv(GL_VERTEX_ARRAY_POINTER, &ptrs[0]);
          gl.GetPointerv(GL_COLOR_ARRAY_POINTER, &ptrs[1]);
          gl.GetPointerv(GL_NORMAL_ARRAY_POINTER, &ptrs[2]);
          for (void*& p : ptrs) p = reinterpret_cast<void*>(reinterpret_cast<uintptr_t>(p) - reinterpret_cast<uintptr_t>(data.data()));
          r.bytes("pointers", ptrs, sizeof ptrs);
          gl.DrawArrays(GL_TRIANGLES, 0, 9);
          r.err("DrawArrays");
        });
      }
  }
  // --- 5. glArrayElement inside and outside glBegin/glEnd: the current values follow ---
  {
    std::mt19937 rng(5);
    for (GLenum ct : kColorTypes)
      for (GLenum nt : kNormalTypes)
        for (bool cm : {false, true}) {
          if ((ct + nt) % 3 && !cm) continue;
          Mesh m = randomMesh(rng, 12, 2, 2, true);
          for (int i = 0; i < m.n; ++i)
            for (int k = 0; k < 3; ++k) m.pos[i * 4 + k] = std::uniform_real_distribution<double>(-1.5, 1.5)(rng);
          std::vector<uint8_t> sec(12 * 3);
          for (auto& b : sec) b = static_cast<uint8_t>(rng());
          for (const Setup& st : {s8, sf})
            R.run("ArrayElement c" + std::to_string(ct) + " n" + std::to_string(nt) + (cm ? " colormat" : ""), st,
                  [&](auto& gl, auto& r) {
                    ArraysSpec spec{GL_FLOAT, 3, 0, true, ct, 4, 0, true, nt, 0};
                    Arrays a = makeArrays(m, spec);
                    perspective(gl);
                    lit(gl, cm);
                    bindArrays(gl, a, spec);
                    gl.EnableClientState(GL_SECONDARY_COLOR_ARRAY);
                    gl.SecondaryColorPointer(3, GL_UNSIGNED_BYTE, 0, sec.data());
                    gl.Begin(GL_TRIANGLES);
                    for (int i = 0; i < 12; ++i) gl.ArrayElement(i);
                    gl.End();
                    r.err("ArrayElement");
                    r.get(GL_CURRENT_COLOR);
                    r.get(GL_CURRENT_NORMAL);
                    r.get(GL_CURRENT_SECONDARY_COLOR);
                    GLfloat mat[4];
                    gl.GetMaterialfv(GL_FRONT, GL_AMBIENT, mat);
                    r.bytes("ambient", mat, sizeof mat);
                    gl.DisableClientState(GL_VERTEX_ARRAY);
                    gl.ArrayElement(3);  // outside: only the attributes
                    r.err("ArrayElement outside");
                    r.get(GL_CURRENT_COLOR);
                    r.get(GL_CURRENT_NORMAL);
                    gl.GetMaterialfv(GL_FRONT, GL_AMBIENT, mat);
                    r.bytes("ambient", mat, sizeof mat);
                    gl.EnableClientState(GL_VERTEX_ARRAY);
                    gl.Begin(GL_POINTS);
                    gl.ArrayElement(4);
                    gl.Vertex3f(0.1f, 0.2f, 0.3f);  // takes the element's colour
                    gl.End();
                    r.err("mixed");
                  });
        }
  }
  // --- 6. Long draws (vsplit segments), strides and edge flags, secondary colour arrays ---
  {
    std::mt19937 rng(6);
    for (GLenum mode : {GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_LINE_STRIP, GL_POINTS})
      for (int path = 0; path < 2; ++path) {
        const Mesh m = randomMesh(rng, 5000, 64, 64);
        R.run("long " + std::to_string(mode) + " path " + std::to_string(path), s8, [&](auto& gl, auto& r) {
          ArraysSpec spec{GL_FLOAT, 2, 8, true, GL_UNSIGNED_BYTE, 4, 0};
          Arrays a = makeArrays(m, spec);
          ortho(gl, 64, 64);
          gl.Enable(GL_DEPTH_TEST);
          bindArrays(gl, a, spec);
          std::vector<uint8_t> edges(5000);
          for (auto& e : edges) e = static_cast<uint8_t>(rng() % 2);
          gl.EnableClientState(GL_EDGE_FLAG_ARRAY);
          gl.EdgeFlagPointer(0, edges.data());
          std::vector<GLuint> idx(5000);
          for (int i = 0; i < 5000; ++i) idx[i] = (i * 37) % 5000;
          if (path) gl.DrawElements(mode, 5000, GL_UNSIGNED_INT, idx.data());
          else gl.DrawArrays(mode, 0, 5000);
          r.err("long");
          r.get(GL_EDGE_FLAG);
        });
      }
  }
  // --- 7. Immediate mode around array draws (merging ends), colour material state after draws ---
  R.run("immediate around draws", s8, [&](auto& gl, auto& r) {
    ortho(gl, 64, 64);
    const float v[] = {5, 5, 60, 8, 30, 60, 10, 50};
    const GLubyte c[] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 200, 200, 0, 255};
    gl.Enable(GL_COLOR_MATERIAL);
    gl.Begin(GL_TRIANGLES);
    gl.Color3f(0.3f, 0.3f, 0.3f);
    gl.Vertex2f(1, 1);
    gl.Vertex2f(20, 1);
    gl.Vertex2f(1, 20);
    gl.End();
    gl.EnableClientState(GL_VERTEX_ARRAY);
    gl.EnableClientState(GL_COLOR_ARRAY);
    gl.VertexPointer(2, GL_FLOAT, 0, v);
    gl.ColorPointer(4, GL_UNSIGNED_BYTE, 0, c);
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
    gl.Begin(GL_TRIANGLES);
    gl.Vertex2f(40, 40);
    gl.Vertex2f(63, 40);
    gl.Vertex2f(40, 63);
    gl.End();
    gl.DrawArrays(GL_POINTS, 0, 0);
    gl.DrawArrays(GL_LINE_LOOP, 0, 4);
    r.err("draws");
    r.get(GL_CURRENT_COLOR);
    GLint iv[4];
    gl.GetMaterialiv(GL_FRONT, GL_DIFFUSE, iv);
    r.bytes("diffuse iv", iv, sizeof iv);
  });
  // --- 7b. Draws without GL_VERTEX_ARRAY: Mesa uses the current position (0, 0, 0, 1) ---
  for (int k = 0; k < 4; ++k)
    R.run("no vertex array " + std::to_string(k), s8, [&](auto& gl, auto& r) {
      GLubyte col[64];
      for (int i = 0; i < 64; ++i) col[i] = static_cast<GLubyte>(100 + i);
      const GLubyte idx[] = {3, 1, 2};
      gl.PointSize(3);
      if (k & 1) {
        gl.EnableClientState(GL_COLOR_ARRAY);
        gl.ColorPointer(4, GL_UNSIGNED_BYTE, 0, col);
      }
      if (k & 2) gl.DrawElements(GL_POINTS, 3, GL_UNSIGNED_BYTE, idx);
      else gl.DrawArrays(GL_POINTS, 2, 3);
      r.err("points");
      gl.DrawArrays(GL_TRIANGLES, 0, 3);
      r.err("triangles");
      gl.DrawArrays(GL_LINES, 0, 2);
      r.err("lines");
      gl.DrawArrays(GL_POINTS, -1, 1);
      r.err("negative first");
      if (k & 1) {
        gl.EnableClientState(GL_VERTEX_ARRAY);
        const float v[] = {0.5f, 0.5f, 0, -0.5f, 0.5f, 0, 0, -0.5f, 0};
        gl.VertexPointer(3, GL_FLOAT, 0, v);
        gl.DrawArrays(GL_POINTS, -2, 3);
        r.err("negative first with vertices");
      }
    });
  // --- 8. Errors, in order ---
  R.run("errors", s8, [&](auto& gl, auto& r) {
    float p[64] = {0};
    GLint iv[4];
    void* ptr;
    auto inside = [&](const char* what, auto f) {
      gl.Begin(GL_POINTS);
      f();
      gl.End();
      r.err(what);
    };
    inside("in EnableClientState", [&] { gl.EnableClientState(GL_VERTEX_ARRAY); });
    inside("in VertexPointer", [&] { gl.VertexPointer(3, GL_FLOAT, 0, p); });
    inside("in InterleavedArrays", [&] { gl.InterleavedArrays(GL_V3F, 0, p); });
    inside("in DrawArrays", [&] { gl.DrawArrays(GL_POINTS, 0, 1); });
    inside("in DrawElements", [&] { gl.DrawElements(GL_POINTS, 1, GL_UNSIGNED_BYTE, p); });
    inside("in DrawRangeElements", [&] { gl.DrawRangeElements(GL_POINTS, 0, 0, 1, GL_UNSIGNED_BYTE, p); });
    inside("in GetIntegerv", [&] { gl.GetIntegerv(GL_MATRIX_MODE, iv); });
    inside("in GetPointerv", [&] { gl.GetPointerv(GL_VERTEX_ARRAY_POINTER, &ptr); });
    inside("in ReadPixels", [&] { gl.ReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, iv); });
    inside("in PushClientAttrib", [&] { gl.PushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT); });
    inside("in PixelStorei", [&] { gl.PixelStorei(GL_PACK_ALIGNMENT, 1); });
    inside("in GetLightiv", [&] { gl.GetLightiv(GL_LIGHT0, GL_AMBIENT, iv); });
    inside("in ArrayElement", [&] { gl.ArrayElement(0); });
    struct P { GLint size; GLenum type; GLsizei stride; };
    for (P q : std::initializer_list<P>{{3, GL_FLOAT, -4}, {5, GL_FLOAT, -4}, {5, GL_BYTE, 0}, {1, GL_FLOAT, 0},
                                        {3, GL_BYTE, 0}, {3, GL_UNSIGNED_BYTE, 0}, {3, GL_DOUBLE, 2049},
                                        {GL_BGRA, GL_UNSIGNED_BYTE, 0}, {4, GL_INT_2_10_10_10_REV, 0},
                                        {3, GL_INT_2_10_10_10_REV, 0}, {2, GL_SHORT, 70000}}) {
      gl.VertexPointer(q.size, q.type, q.stride, p);
      r.err("VertexPointer");
      r.get(GL_VERTEX_ARRAY_SIZE);
      r.get(GL_VERTEX_ARRAY_TYPE);
      r.get(GL_VERTEX_ARRAY_STRIDE);
    }
    for (P q : std::initializer_list<P>{{GL_BGRA, GL_UNSIGNED_BYTE, 0}, {GL_BGRA, GL_FLOAT, 0}, {2, GL_FLOAT, 0},
                                        {4, GL_FIXED, 0}, {3, GL_UNSIGNED_INT, 12}, {4, GL_HALF_FLOAT, 0}}) {
      gl.ColorPointer(q.size, q.type, q.stride, p);
      r.err("ColorPointer");
      r.get(GL_COLOR_ARRAY_SIZE);
      r.get(GL_COLOR_ARRAY_TYPE);
      gl.SecondaryColorPointer(q.size, q.type, q.stride, p);
      r.err("SecondaryColorPointer");
      r.get(GL_SECONDARY_COLOR_ARRAY_SIZE);
      r.get(GL_SECONDARY_COLOR_ARRAY_TYPE);
    }
    for (GLenum t : {GL_UNSIGNED_BYTE, GL_BYTE, GL_HALF_FLOAT, GL_INT_2_10_10_10_REV, GL_UNSIGNED_SHORT}) {
      gl.NormalPointer(t, 0, p);
      r.err("NormalPointer");
      r.get(GL_NORMAL_ARRAY_TYPE);
    }
    gl.EdgeFlagPointer(-1, p);
    r.err("EdgeFlagPointer");
    gl.InterleavedArrays(GL_V3F, -1, p);
    r.err("InterleavedArrays -1");
    gl.InterleavedArrays(0x1234, 0, p);
    r.err("InterleavedArrays bad");
    gl.InterleavedArrays(0x1234, -1, p);
    r.err("InterleavedArrays bad -1");
    for (GLenum cap : {GLenum(0x1234), GLenum(GL_FOG_COORD_ARRAY), GLenum(GL_INDEX_ARRAY), GLenum(GL_LIGHTING),
                       GLenum(GL_PRIMITIVE_RESTART_NV)}) {
      gl.EnableClientState(cap);
      r.err("EnableClientState");
      gl.DisableClientState(cap);
      r.err("DisableClientState");
    }
    gl.Enable(GL_VERTEX_ARRAY);
    r.err("Enable(VERTEX_ARRAY)");
    r.get(GL_VERTEX_ARRAY);
    gl.Disable(GL_VERTEX_ARRAY);
    r.get(GL_VERTEX_ARRAY);
    for (GLenum m = 0; m < 17; ++m) {
      gl.DrawArrays(m, 0, 0);
      r.err("DrawArrays mode");
      gl.DrawElements(m, 0, GL_UNSIGNED_BYTE, p);
      r.err("DrawElements mode");
      gl.DrawRangeElements(m, 0, 1, 0, GL_UNSIGNED_SHORT, p);
      r.err("DrawRangeElements mode");
    }
    gl.DrawArrays(0x100, -1, -1);
    r.err("DrawArrays bad mode, negative count");
    gl.DrawArrays(GL_POINTS, -1, 1);
    r.err("DrawArrays negative first");
    gl.DrawElements(0x100, -1, 0x10, p);
    r.err("DrawElements 3 errors");
    gl.DrawElements(0x100, 1, 0x10, p);
    r.err("DrawElements bad mode, type");
    gl.DrawElements(GL_POINTS, 1, GL_BYTE, p);
    r.err("DrawElements GL_BYTE");
    gl.DrawElements(GL_POINTS, 0, GL_UNSIGNED_BYTE, nullptr);
    r.err("DrawElements 0 null");
    gl.DrawRangeElements(0x100, 3, 2, -1, 0x10, p);
    r.err("DrawRangeElements end<start");
    gl.DrawRangeElements(GL_POINTS, 2, 3, 1, GL_FLOAT, p);
    r.err("DrawRangeElements type");
    gl.GetPointerv(0x1234, &ptr);
    r.err("GetPointerv bad");
    ptr = p;
    gl.GetPointerv(GL_FEEDBACK_BUFFER_POINTER, &ptr);
    r.err("GetPointerv feedback");
    r.bytes("feedback pointer", &ptr, sizeof ptr);
    gl.PopClientAttrib();
    r.err("PopClientAttrib empty");
    for (int i = 0; i < 18; ++i) {
      gl.PushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
      r.err("PushClientAttrib");
    }
    r.get(GL_CLIENT_ATTRIB_STACK_DEPTH);
    r.get(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH);
    for (int i = 0; i < 18; ++i) {
      gl.PopClientAttrib();
      r.err("PopClientAttrib");
    }
    for (GLint a : {0, 1, 2, 3, 4, 8, 16}) {
      gl.PixelStorei(GL_PACK_ALIGNMENT, a);
      r.err("PACK_ALIGNMENT");
      r.get(GL_PACK_ALIGNMENT);
    }
    gl.PixelStorei(GL_PACK_ROW_LENGTH, -1);
    r.err("PACK_ROW_LENGTH -1");
    gl.PixelStorei(0x1234, 1);
    r.err("PixelStorei bad");
    gl.PixelStoref(GL_UNPACK_ROW_LENGTH, 2.5f);
    r.err("PixelStoref");
    r.get(GL_UNPACK_ROW_LENGTH);
    gl.PixelStoref(GL_UNPACK_SWAP_BYTES, 0.25f);
    r.get(GL_UNPACK_SWAP_BYTES);
    gl.ReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    r.err("ReadPixels -1");
    gl.ReadPixels(0, 0, 1, 1, 0x1234, GL_UNSIGNED_BYTE, p);
    r.err("ReadPixels bad format");
    gl.ReadPixels(0, 0, 1, 1, GL_RGBA, 0x1234, p);
    r.err("ReadPixels bad type");
    gl.ReadPixels(0, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    r.err("ReadPixels empty");
    GLint li[4];
    gl.GetLightiv(GL_LIGHT0 + 8, GL_AMBIENT, li);
    r.err("GetLightiv bad light");
    gl.GetLightiv(GL_LIGHT0, GL_SHININESS, li);
    r.err("GetLightiv bad pname");
    gl.GetMaterialiv(GL_FRONT_AND_BACK, GL_AMBIENT, li);
    r.err("GetMaterialiv bad face");
    gl.GetMaterialiv(GL_FRONT, GL_POSITION, li);
    r.err("GetMaterialiv bad pname");
    gl.GetMaterialiv(GL_BACK, GL_COLOR_INDEXES, li);
    r.err("GetMaterialiv indexes");
    r.bytes("indexes", li, 12);
    gl.GetIntegerv(0x1234, iv);
    r.err("GetIntegerv bad");
  });
  // --- 9. Push/PopClientAttrib restores arrays and pixel store ---
  R.run("client attrib stack", s8, [&](auto& gl, auto& r) {
    float p[8];
    gl.PixelStorei(GL_PACK_ALIGNMENT, 2);
    gl.EnableClientState(GL_COLOR_ARRAY);
    gl.ColorPointer(3, GL_UNSIGNED_BYTE, 5, p);
    gl.PushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 8);
    gl.DisableClientState(GL_COLOR_ARRAY);
    gl.ColorPointer(4, GL_FLOAT, 0, p + 1);
    gl.PopClientAttrib();
    r.get(GL_PACK_ALIGNMENT);
    r.get(GL_COLOR_ARRAY);
    r.get(GL_COLOR_ARRAY_SIZE);
    r.get(GL_COLOR_ARRAY_TYPE);
    r.get(GL_COLOR_ARRAY_STRIDE);
    gl.PushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.PixelStorei(GL_UNPACK_ROW_LENGTH, 7);
    gl.DisableClientState(GL_COLOR_ARRAY);
    gl.PopClientAttrib();
    r.get(GL_PACK_ALIGNMENT);
    r.get(GL_UNPACK_ROW_LENGTH);
    r.get(GL_COLOR_ARRAY);
    r.err("stack");
  });
  // --- 10. glReadPixels: formats, types, alignment, row length, skips, clipping, depth ---
  for (int depthBits : {24, 16})
    for (bool fl : {false, true}) {
      Setup st{37, 29, fl, depthBits};
      R.run("ReadPixels", st, [&](auto& gl, auto& r) {
        std::mt19937 rng(10);
        ortho(gl, 37, 29);
        gl.Enable(GL_DEPTH_TEST);
        gl.DepthFunc(GL_ALWAYS);
        gl.ClearColor(0.1f, 0.2f, 0.3f, 0.4f);
        gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        gl.Begin(GL_TRIANGLES);
        for (int i = 0; i < 60; ++i) {
          gl.Color4f(std::uniform_real_distribution<float>(0, 1)(rng), std::uniform_real_distribution<float>(0, 1)(rng),
                     std::uniform_real_distribution<float>(0, 1)(rng), std::uniform_real_distribution<float>(0, 1)(rng));
          gl.Vertex3f(std::uniform_real_distribution<float>(-5, 42)(rng), std::uniform_real_distribution<float>(-5, 34)(rng),
                      std::uniform_real_distribution<float>(-1, 1)(rng));
        }
        gl.End();
        const GLenum formats[] = {GL_RGBA, GL_RGB, GL_BGRA, GL_BGR, GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_LUMINANCE,
                                  GL_LUMINANCE_ALPHA, GL_DEPTH_COMPONENT};
        struct Rect { int x, y, w, h; };
        for (GLenum f : formats)
          for (GLenum t : {GL_UNSIGNED_BYTE, GL_FLOAT, GL_UNSIGNED_INT, GL_UNSIGNED_SHORT}) {
            if ((t == GL_UNSIGNED_INT || t == GL_UNSIGNED_SHORT) != (f == GL_DEPTH_COMPONENT) && t != GL_FLOAT) continue;
            for (int align : {1, 2, 4, 8})
              for (Rect rc : {Rect{0, 0, 37, 29}, Rect{-3, 5, 11, 7}, Rect{30, 25, 10, 9}, Rect{-50, -50, 10, 10},
                              Rect{3, 2, 5, 1}}) {
                gl.PixelStorei(GL_PACK_ALIGNMENT, align);
                gl.PixelStorei(GL_PACK_ROW_LENGTH, align == 2 ? 13 : 0);
                gl.PixelStorei(GL_PACK_SKIP_PIXELS, align == 8 ? 2 : 0);
                gl.PixelStorei(GL_PACK_SKIP_ROWS, align == 8 ? 1 : 0);
                std::vector<uint8_t> out(16 * 40 * 40, 0x5a);
                gl.ReadPixels(rc.x, rc.y, rc.w, rc.h, f, t, out.data());
                r.err("ReadPixels");
                r.bytes("pixels", out.data(), out.size());
              }
          }
        gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
        gl.PixelStorei(GL_PACK_ROW_LENGTH, 0);
        gl.PixelStorei(GL_PACK_SKIP_PIXELS, 0);
        gl.PixelStorei(GL_PACK_SKIP_ROWS, 0);
        gl.PixelStorei(GL_PACK_SWAP_BYTES, 1);
        std::vector<uint8_t> out(4 * 37 * 29 * 4, 0x5a);
        gl.ReadPixels(0, 0, 37, 29, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, out.data());
        r.bytes("swapped depth", out.data(), out.size());
        gl.ReadPixels(0, 0, 37, 29, GL_RGBA, GL_FLOAT, out.data());
        r.bytes("swapped float", out.data(), out.size());
        r.err("swap");
      });
    }
  // --- 10b. Fog, polygon offset and hint state: every call form, its errors, all queries, the
  //          attribute groups; fog coordinate arrays drawn (DrawArrays, DrawElements, ArrayElement) ---
  {
    const GLenum fogQueries[] = {GL_FOG, GL_FOG_MODE, GL_FOG_DENSITY, GL_FOG_START, GL_FOG_END, GL_FOG_INDEX,
                                 GL_FOG_COLOR, GL_FOG_COORDINATE_SOURCE, GL_FOG_DISTANCE_MODE_NV,
                                 GL_CURRENT_FOG_COORDINATE, GL_FOG_HINT, GL_PERSPECTIVE_CORRECTION_HINT,
                                 GL_POINT_SMOOTH_HINT, GL_LINE_SMOOTH_HINT, GL_POLYGON_SMOOTH_HINT,
                                 GL_GENERATE_MIPMAP_HINT, GL_TEXTURE_COMPRESSION_HINT, GL_POLYGON_OFFSET_FACTOR,
                                 GL_POLYGON_OFFSET_UNITS, GL_POLYGON_OFFSET_FILL, GL_POLYGON_OFFSET_LINE,
                                 GL_POLYGON_OFFSET_POINT};
    for (const Setup& st : {s8, sf})
      R.run("fog, offset and hint state", st, [&](auto& gl, auto& r) {
        auto all = [&](const char* what) { r.state(what, fogQueries); };
        all("defaults");
        gl.Fogf(GL_FOG_MODE, static_cast<GLfloat>(GL_LINEAR));
        all("Fogf mode");
        gl.Fogi(GL_FOG_MODE, 0x1234);
        r.err("Fogi bad mode");
        gl.Fogf(GL_FOG_MODE, 1e20f);
        r.err("Fogf huge mode");
        gl.Fogf(GL_FOG_DENSITY, -1.0f);
        r.err("negative density");
        gl.Fogf(GL_FOG_DENSITY, 0.0f);
        r.err("zero density");
        const GLfloat wild[4] = {2.0f, -1.0f, 0.25f, 0.75f};
        gl.Fogfv(GL_FOG_COLOR, wild);
        all("Fogfv colour");
        const GLint ic[4] = {2147483647, 1073741823, -5, 123456789};
        gl.Fogiv(GL_FOG_COLOR, ic);
        all("Fogiv colour");
        gl.Fogf(GL_FOG_COLOR, 0.5f);
        all("Fogf colour");
        gl.Fogi(GL_FOG_START, 3);
        const GLint end[1] = {-7};
        gl.Fogiv(GL_FOG_END, end);
        const GLfloat index[1] = {2.5f};
        gl.Fogfv(GL_FOG_INDEX, index);
        gl.Fogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
        gl.Fogi(GL_FOG_DISTANCE_MODE_NV, GL_EYE_RADIAL_NV);
        all("scalars");
        gl.Fogi(GL_FOG_COORDINATE_SOURCE, GL_FOG);
        r.err("bad source");
        gl.Fogi(GL_FOG_DISTANCE_MODE_NV, GL_EYE_LINEAR);
        r.err("bad distance mode");
        gl.Fogf(GL_FOG_BIT, 1.0f);
        r.err("bad pname f");
        gl.Fogiv(GL_LIGHTING, ic);
        r.err("bad pname iv");
        gl.Begin(GL_POINTS);
        gl.Fogf(GL_FOG_START, 1.0f);
        gl.PolygonOffset(1.0f, 1.0f);
        gl.Hint(GL_FOG_HINT, GL_NICEST);
        gl.FogCoordf(-3.5f);
        gl.End();
        all("inside Begin/End");
        gl.FogCoordd(2.25);
        const GLfloat fc[1] = {7.0f};
        gl.FogCoordfv(fc);
        all("FogCoord");
        gl.Hint(GL_FOG_HINT, GL_FASTEST);
        gl.Hint(GL_GENERATE_MIPMAP_HINT, GL_NICEST);
        gl.Hint(GL_TEXTURE_COMPRESSION_HINT, GL_NICEST);
        gl.Hint(GL_FOG_HINT, GL_FOG);
        r.err("bad hint mode");
        gl.Hint(GL_FOG, GL_NICEST);
        r.err("bad hint target");
        gl.PolygonOffset(-1.5f, 2.5f);
        gl.Enable(GL_POLYGON_OFFSET_LINE);
        gl.Enable(GL_FOG);
        all("offset and enables");
        gl.PushAttrib(GL_FOG_BIT | GL_HINT_BIT | GL_POLYGON_BIT);
        gl.Disable(GL_FOG);
        gl.Fogi(GL_FOG_MODE, GL_EXP2);
        gl.Fogf(GL_FOG_DENSITY, 0.75f);
        gl.Fogf(GL_FOG_START, -1.0f);
        gl.Fogf(GL_FOG_COLOR, 0.125f);
        gl.Fogi(GL_FOG_COORDINATE_SOURCE, GL_FRAGMENT_DEPTH);
        gl.Fogi(GL_FOG_DISTANCE_MODE_NV, GL_EYE_PLANE);
        gl.Hint(GL_FOG_HINT, GL_DONT_CARE);
        gl.Hint(GL_GENERATE_MIPMAP_HINT, GL_FASTEST);
        gl.PolygonOffset(3.0f, 4.0f);
        gl.Disable(GL_POLYGON_OFFSET_LINE);
        gl.Enable(GL_POLYGON_OFFSET_POINT);
        all("before pop");
        gl.PopAttrib();
        all("after pop");
        gl.PushAttrib(GL_ENABLE_BIT);
        gl.Disable(GL_FOG);
        gl.Enable(GL_POLYGON_OFFSET_FILL);
        gl.PopAttrib();
        all("after enable pop");
        // Compiled, glFogi and glFogiv convert as save_Fogiv does (integer colours; no distance mode).
        const GLuint list = gl.GenLists(1);
        const GLint radial[1] = {GL_EYE_RADIAL_NV};
        for (GLenum mode : {GL_COMPILE, GL_COMPILE_AND_EXECUTE}) {
          gl.NewList(list, mode);
          gl.Fogi(GL_FOG_COLOR, 3);
          gl.Fogiv(GL_FOG_DISTANCE_MODE_NV, radial);
          gl.Fogi(GL_FOG_DISTANCE_MODE_NV, GL_EYE_PLANE_ABSOLUTE_NV);
          gl.Fogi(GL_FOG_START, 7);
          gl.EndList();
          all(mode == GL_COMPILE ? "fog compiled" : "fog compiled and run");
          gl.Fogf(GL_FOG_COLOR, 0.5f);
          gl.CallList(list);
          all("fog list called");
        }
      });
    // glLineStipple: the factor clamps, any pattern, the enable, the queries, begin/end, and the
    // line group and enable group of the attribute stack (with GL_LINE_SMOOTH, which they restore).
    const GLenum lineQueries[] = {GL_LINE_STIPPLE, GL_LINE_STIPPLE_PATTERN, GL_LINE_STIPPLE_REPEAT, GL_LINE_WIDTH,
                                  GL_LINE_SMOOTH};
    for (const Setup& st : {s8, sf})
      R.run("line stipple state", st, [&](auto& gl, auto& r) {
        auto all = [&](const char* what) { r.state(what, lineQueries); };
        all("defaults");
        gl.LineStipple(3, 0x1234);
        all("LineStipple");
        gl.LineStipple(0, 0xffff);
        all("factor 0");
        gl.LineStipple(-7, 0x8001);
        all("negative factor");
        gl.LineStipple(100000, 0x0);
        all("huge factor");
        gl.LineStipple(256, 0xf0f0);
        gl.Enable(GL_LINE_STIPPLE);
        all("enabled");
        gl.Begin(GL_LINES);
        gl.LineStipple(2, 0x00ff);
        gl.End();
        all("inside Begin/End");
        gl.PushAttrib(GL_LINE_BIT);
        gl.LineStipple(5, 0x5555);
        gl.Disable(GL_LINE_STIPPLE);
        gl.Enable(GL_LINE_SMOOTH);
        gl.LineWidth(3.0f);
        all("before line pop");
        gl.PopAttrib();
        all("after line pop");
        gl.PushAttrib(GL_ENABLE_BIT);
        gl.Disable(GL_LINE_STIPPLE);
        gl.LineStipple(7, 0x7777);
        gl.PopAttrib();
        all("after enable pop");
        gl.PushAttrib(GL_LINE_BIT);
        gl.LineStipple(7, 0x7777);  // unchanged: marks nothing, so the pop restores nothing
        gl.PopAttrib();
        all("after unchanged pop");
        const GLuint list = gl.GenLists(1);
        gl.NewList(list, GL_COMPILE);
        gl.LineStipple(9, 0x0909);
        gl.EndList();
        all("compiled");
        gl.CallList(list);
        all("called");
      });
    // glPolygonStipple / glGetPolygonStipple under unpack and pack modes: skip pixels (bit shifts),
    // LSB first, row length, alignment, skip rows; the pack side writes into a pre-filled buffer.
    {
      int variant = 0;
#if defined(__SANITIZE_ADDRESS__)
      // Mesa's unpack of a skip that is not a multiple of 8 writes one byte past its temporary
      // buffer (_mesa_unpack_image clears the byte after each row), which corrupts the sanitizer's
      // heap; the sanitized run keeps to whole-byte skips on the unpack side.
      for (int skip : {0, 8})
#else
      for (int skip : {0, 3, 8, 13})
#endif
        for (bool lsb : {false, true})
          for (int rowLength : {0, 45})
            for (int align : {1, 4, 8}) {
              if ((variant++ % 2) && align == 8) continue;
              R.run("polygon stipple skip " + std::to_string(skip) + (lsb ? " lsb" : "") + " row " +
                        std::to_string(rowLength) + " align " + std::to_string(align),
                    s8, [&](auto& gl, auto& r) {
                      std::vector<GLubyte> in(4096), out(4096, 0x5a);
                      for (size_t i = 0; i < in.size(); ++i) in[i] = static_cast<GLubyte>(i * 97 + (i >> 3) * 13 + 5);
                      gl.PixelStorei(GL_UNPACK_SKIP_PIXELS, skip);
                      gl.PixelStorei(GL_UNPACK_LSB_FIRST, lsb);
                      gl.PixelStorei(GL_UNPACK_ROW_LENGTH, rowLength);
                      gl.PixelStorei(GL_UNPACK_ALIGNMENT, align);
                      gl.PixelStorei(GL_UNPACK_SKIP_ROWS, 2);
                      gl.PolygonStipple(in.data());
                      r.err("PolygonStipple");
                      gl.GetPolygonStipple(out.data());
                      r.bytes("default pack", out.data(), 160);
                      gl.PixelStorei(GL_PACK_SKIP_PIXELS, (skip + 5) % 16);
                      gl.PixelStorei(GL_PACK_LSB_FIRST, !lsb);
                      gl.PixelStorei(GL_PACK_ROW_LENGTH, rowLength ? 0 : 37);
                      gl.PixelStorei(GL_PACK_ALIGNMENT, align == 1 ? 2 : 1);
                      gl.PixelStorei(GL_PACK_SKIP_ROWS, 1);
                      std::fill(out.begin(), out.end(), 0xa5);
                      gl.GetPolygonStipple(out.data());
                      r.bytes("pack modes", out.data(), 400);
                      r.err("GetPolygonStipple");
                      gl.Enable(GL_POLYGON_STIPPLE);
                      ortho(gl, 64, 64);
                      gl.Rectf(3, 3, 61, 59);
                      gl.Begin(GL_TRIANGLES);
                      gl.PolygonStipple(in.data());
                      gl.GetPolygonStipple(out.data());
                      gl.End();
                      r.err("inside Begin/End");
                      r.get(GL_POLYGON_STIPPLE);
                      gl.PushAttrib(GL_POLYGON_STIPPLE_BIT | GL_POLYGON_BIT);
                      gl.Disable(GL_POLYGON_STIPPLE);
                      gl.PixelStorei(GL_UNPACK_SKIP_ROWS, 0);
                      gl.PolygonStipple(in.data());
                      gl.PopAttrib();
                      r.get(GL_POLYGON_STIPPLE);
                      std::fill(out.begin(), out.end(), 0);
                      gl.PixelStorei(GL_PACK_SKIP_PIXELS, 0);
                      gl.PixelStorei(GL_PACK_LSB_FIRST, 0);
                      gl.PixelStorei(GL_PACK_ROW_LENGTH, 0);
                      gl.PixelStorei(GL_PACK_SKIP_ROWS, 0);
                      gl.GetPolygonStipple(out.data());
                      r.bytes("after pop", out.data(), 128);
                    });
            }
    }
    // Fog coordinate arrays: types, strides, and the three array paths.
    std::mt19937 rng(10);
    for (GLenum ft : {GL_FLOAT, GL_DOUBLE})
      for (int fpad : {0, 4})
        for (int path = 0; path < 3; ++path) {
          const Mesh m = randomMesh(rng, 30, 64, 64);
          std::vector<double> fog(m.n);
          for (double& f : fog) f = std::uniform_real_distribution<double>(-12, 12)(rng);
          for (const Setup& st : {s8, sf})
            R.run("fog coordinate array " + std::to_string(ft) + "+" + std::to_string(fpad) + " path " +
                      std::to_string(path),
                  st, [&](auto& gl, auto& r) {
                    ArraysSpec spec;
                    Arrays a = makeArrays(m, spec);
                    Blob fb;
                    const int fs = typeSize(ft) + fpad;
                    for (int i = 0; i < m.n; ++i) put(fb, ft, fs, i, 0, fog[i], false);
                    ortho(gl, 64, 64);
                    bindArrays(gl, a, spec);
                    gl.EnableClientState(GL_FOG_COORD_ARRAY);
                    gl.FogCoordPointer(ft, fpad ? fs : 0, fb.data());
                    gl.Enable(GL_FOG);
                    gl.Fogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
                    gl.Fogi(GL_FOG_MODE, GL_LINEAR);
                    gl.Fogf(GL_FOG_END, 10.0f);
                    gl.Fogf(GL_FOG_COLOR, 0.9f);
                    const GLushort idx[] = {0, 5, 9, 1, 2, 7, 3, 4, 8, 10, 11, 12};
                    if (path == 0) gl.DrawArrays(GL_TRIANGLES, 0, 30);
                    if (path == 1) gl.DrawElements(GL_TRIANGLES, 12, GL_UNSIGNED_SHORT, idx);
                    if (path == 2) {
                      gl.Begin(GL_TRIANGLES);
                      for (int i = 0; i < 30; ++i) gl.ArrayElement(i);
                      gl.End();
                    }
                    r.err("draw");
                    r.get(GL_CURRENT_FOG_COORDINATE);
                  });
        }
  }
  // --- 11. glGet*: every GL 1.x enum as a pname, after some state changes ---
  std::set<GLenum> untracked;
  // Which pnames Mesa answers but glff does not: run the enum loop once more, comparing errors only.
  {
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    std::vector<uint8_t> buf(16 * 16 * 4);
    OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, 16, 16);
    glff::Context g;
    g.setFramebuffer(16, 16, glff::ColorStorage::Unorm8);
    for (GLenum e : allEnums()) {
      GLdouble d[16];
      glGetDoublev(e, d);
      const bool mesaOk = glGetError() == GL_NO_ERROR;
      g.GetDoublev(e, d);
      const bool glffOk = g.GetError() == GL_NO_ERROR;
      if (mesaOk && !glffOk) untracked.insert(e);
      if (!mesaOk && glffOk) {
        std::printf("FAIL glff answers pname 0x%x that Mesa rejects\n", e);
        ++R.failed;
      }
    }
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx);
  }
  for (bool fl : {false, true}) {
    Setup st{40, 30, fl, 24};
    R.run("glGet every enum", st, [&](auto& gl, auto& r) {
      gl.MatrixMode(GL_PROJECTION);
      gl.Frustum(-1, 1.5, -1, 1, 1, 10);
      gl.PushMatrix();
      gl.MatrixMode(GL_TEXTURE);
      gl.Rotatef(30, 0, 0, 1);
      gl.MatrixMode(GL_MODELVIEW);
      gl.Translatef(0.25f, -3, 2);
      gl.Scalef(0.5f, 1, 1);
      gl.PushMatrix();
      gl.Viewport(2, 3, 30, 20);
      gl.DepthRange(0.1, 0.7);
      gl.Scissor(1, 2, 3, 4);
      gl.Color4f(0.25f, -0.5f, 1.5f, 0.3f);
      gl.Normal3f(0.1f, 0.2f, -3.0f);
      gl.SecondaryColor3f(0.6f, 0.7f, 0.8f);
      gl.ClearColor(-0.5f, 0.5f, 2.0f, 0.7f);
      gl.ClearDepth(0.3);
      gl.PointSize(2.6f);
      gl.LineWidth(3.5f);
      gl.ShadeModel(GL_FLAT);
      gl.CullFace(GL_FRONT);
      gl.FrontFace(GL_CW);
      gl.DepthFunc(GL_GEQUAL);
      gl.DepthMask(GL_FALSE);
      gl.Enable(GL_LIGHTING);
      gl.Enable(GL_LIGHT3);
      gl.Enable(GL_NORMALIZE);
      gl.Enable(GL_SCISSOR_TEST);
      gl.ColorMaterial(GL_BACK, GL_SPECULAR);
      gl.Enable(GL_COLOR_MATERIAL);
      const GLfloat amb[] = {0.1f, 0.9f, 0.3f, 1.0f};
      gl.LightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
      gl.LightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
      gl.LightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
      float p[4];
      gl.EnableClientState(GL_NORMAL_ARRAY);
      gl.NormalPointer(GL_SHORT, 10, p);
      gl.ColorPointer(GL_BGRA, GL_UNSIGNED_BYTE, 0, p);
      gl.PushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
      gl.PixelStorei(GL_UNPACK_ALIGNMENT, 2);
      gl.PixelStorei(GL_PACK_SKIP_ROWS, 3);
      gl.Fogi(GL_FOG_MODE, GL_EXP2);
      gl.Fogf(GL_FOG_DENSITY, 0.3f);
      gl.Fogf(GL_FOG_START, -2.5f);
      gl.Fogf(GL_FOG_END, 1e9f);
      const GLfloat fogColor[] = {0.1f, 1.5f, -0.2f, 0.6f};
      gl.Fogfv(GL_FOG_COLOR, fogColor);
      gl.Enable(GL_FOG);
      gl.FogCoordf(-6.5f);
      gl.Hint(GL_FOG_HINT, GL_NICEST);
      gl.Hint(GL_LINE_SMOOTH_HINT, GL_FASTEST);
      gl.PolygonOffset(2.75f, -1e6f);
      gl.Enable(GL_POLYGON_OFFSET_FILL);
      r.err("setup");
      for (GLenum e : allEnums())
        if (!untracked.count(e)) r.get(e);
      GLint li[4];
      for (GLenum pn : {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION, GL_SPOT_DIRECTION, GL_SPOT_EXPONENT,
                        GL_SPOT_CUTOFF, GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION}) {
        std::memset(li, 0x77, sizeof li);
        gl.GetLightiv(GL_LIGHT0, pn, li);
        r.bytes("GetLightiv", li, sizeof li);
      }
      const GLfloat lp[] = {2.7f, -3.6f, 1e10f, 1};
      gl.Lightfv(GL_LIGHT0, GL_POSITION, lp);
      gl.Lightf(GL_LIGHT0, GL_SPOT_CUTOFF, 45.7f);
      const GLfloat col[] = {0.5f, -0.25f, 1.0f, 2.0f};
      gl.Lightfv(GL_LIGHT0, GL_AMBIENT, col);
      for (GLenum pn : {GL_AMBIENT, GL_POSITION, GL_SPOT_CUTOFF}) {
        gl.GetLightiv(GL_LIGHT0, pn, li);
        r.bytes("GetLightiv", li, sizeof li);
      }
      gl.Materialfv(GL_FRONT, GL_EMISSION, col);
      gl.Materialf(GL_FRONT, GL_SHININESS, 12.5f);
      for (GLenum pn : {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS}) {
        std::memset(li, 0x77, sizeof li);
        gl.GetMaterialiv(GL_FRONT, pn, li);
        r.bytes("GetMaterialiv", li, sizeof li);
      }
      r.err("end");
    });
  }
  if (untrackedOut) {
    const auto names = enumNames();
    FILE* f = std::fopen(untrackedOut, "w");
    for (GLenum e : untracked) std::fprintf(f, "%s,\n", names.at(e).c_str());
    std::fclose(f);
  }
  std::printf("untracked GL 1.x pnames (INVALID_ENUM + warning in glff): %zu\n", untracked.size());
  std::printf("%d passed, %d failed\n", R.passed, R.failed);
  return R.failed ? 1 : 0;
}
