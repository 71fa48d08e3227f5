// Differential test of the API: random call sequences (fixed seeds, valid and invalid calls mixed)
// go to glff and to Mesa's OSMesa; after every call both glGetError values must agree, and at the
// end both images must be identical.
//   differential_test [SEEDS] [FIRST_SEED] [--verbose]
#include <array>
#include <cstdio>
#include <sys/wait.h>
#include <unistd.h>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "backends.h"

using namespace glff::conformance;

namespace {

// A call with its arguments fixed, for either backend.
struct Call {
  std::string text;
  std::function<void(MesaGL&)> mesa;
  std::function<void(glff::Context&)> glff;
  GLenum listMode = 0;  // glNewList's mode
};

#define CALL(TEXT, ...) \
  Call { TEXT, [=](MesaGL& gl) { __VA_ARGS__; }, [=](glff::Context& gl) { __VA_ARGS__; } }

class Generator {
 public:
  explicit Generator(uint32_t seed) : rng_(seed), texRng_(seed ^ 0x7e57u) {}

  Call next() {
    for (;;) {
      Call c = any();
      const std::string& t = c.text;
      // glEndList inside a glBegin being compiled can crash Mesa 22.3 (vbo_save_EndList), and so
      // can glCallList there followed by glEndList (dlist_fallback): neither while a glBegin is open.
      if (open_ && (t.rfind("CallList", 0) == 0 || t == "EndList" || t.rfind("NewList", 0) == 0)) continue;
      // A list may call one other list at most, so that lists calling each other stay a chain
      // (64 levels deep at worst) and never branch exponentially.
      if (compiling_ && (t.rfind("CallLists", 0) == 0 || (t.rfind("CallList ", 0) == 0 && calledInList_))) continue;
      if (t.rfind("CallList ", 0) == 0 && compiling_) calledInList_ = true;
      if (t.rfind("NewList ", 0) == 0 && !compiling_ && t.rfind("NewList 0", 0) != 0 && c.listMode != GL_FRONT) {
        compiling_ = true;
        calledInList_ = false;
      }
      if (t == "EndList") compiling_ = false;
      if (t == "Begin (left open)") open_ = true;
      if (t == "End" || t.rfind("Begin/End", 0) == 0) open_ = false;
      return c;
    }
  }

 private:
  bool open_ = false;  // a glBegin of the sequence is still open
  bool compiling_ = false;     // a glNewList of the sequence is open
  bool calledInList_ = false;  // the list being compiled calls another

  Call any() {
    // Texture calls come from a stream of their own, so that a seed's other calls stay the ones it
    // always had (the named seeds reproduce old bugs) with the texture calls inserted among them.
    if (texPick(6) == 0) return texture();
    switch (pick(38)) {
      case 37: return edge();
      // Display lists: names 0 (invalid) to 3, both modes and a bad one; nesting, deletion.
      case 30: {
        const GLuint n = pick(4);
        const GLenum m = std::array<GLenum, 4>{GL_COMPILE, GL_COMPILE_AND_EXECUTE, GL_COMPILE, GL_FRONT}[pick(4)];
        Call c = CALL("NewList " + std::to_string(n) + (m == GL_COMPILE_AND_EXECUTE ? " C&E" : ""), gl.NewList(n, m));
        c.listMode = m;
        return c;
      }
      case 31: case 32: return CALL("EndList", gl.EndList());
      case 33: {
        const GLuint n = pick(4);
        return CALL("CallList " + std::to_string(n), gl.CallList(n));
      }
      case 34: {
        const std::array<GLubyte, 3> names{GLubyte(pick(4)), GLubyte(pick(4)), GLubyte(pick(4))};
        const GLenum t = pick(6) == 0 ? GL_DOUBLE : GL_UNSIGNED_BYTE;
        return CALL("CallLists " + std::to_string(names[0]) + std::to_string(names[1]) + std::to_string(names[2]) + (t == GL_DOUBLE ? " double" : ""), gl.CallLists(3, t, names.data()));
      }
      case 35: {
        const GLuint n = pick(4);
        const GLsizei r = pick(6) == 0 ? -1 : static_cast<GLsizei>(pick(3));
        return CALL("DeleteLists", gl.DeleteLists(n, r));
      }
      case 36: {
        const GLuint b = pick(2);
        return CALL("ListBase " + std::to_string(b), gl.ListBase(b));
      }
      case 24: {
        static const GLbitfield masks[] = {GL_LIGHTING_BIT, GL_ENABLE_BIT, GL_ALL_ATTRIB_BITS, GL_POLYGON_BIT | GL_DEPTH_BUFFER_BIT,
                                           GL_TRANSFORM_BIT | GL_VIEWPORT_BIT, GL_CURRENT_BIT | GL_COLOR_BUFFER_BIT,
                                           GL_FOG_BIT | GL_HINT_BIT, GL_POLYGON_STIPPLE_BIT | GL_ENABLE_BIT,
                                           GL_LINE_BIT, GL_LINE_BIT | GL_ENABLE_BIT};
        const GLbitfield m = masks[pick(10)];
        return CALL("PushAttrib " + std::to_string(m), gl.PushAttrib(m));
      }
      case 26: {
        static const GLenum pnames[] = {GL_FOG_MODE, GL_FOG_DENSITY, GL_FOG_START, GL_FOG_END, GL_FOG_INDEX,
                                        GL_FOG_COORDINATE_SOURCE, GL_FOG_COLOR, GL_FOG_BIT};
        static const GLint enums[] = {GL_LINEAR, GL_EXP, GL_EXP2, GL_FOG_COORDINATE, GL_FRAGMENT_DEPTH, GL_LINE, 3};
        const GLenum p = pnames[pick(8)];
        const GLint e = enums[pick(7)];
        const float v = pick(3) == 0 ? -val() : 4.0f * val();
        if (pick(2)) return CALL("Fogi " + std::to_string(p) + " " + std::to_string(e), gl.Fogi(p, e));
        const float f = p == GL_FOG_MODE || p == GL_FOG_COORDINATE_SOURCE ? static_cast<float>(e) : v;
        return CALL("Fogf " + std::to_string(p) + " " + std::to_string(f), gl.Fogf(p, f));
      }
      case 27: {
        const float v[4] = {val() + 0.5f, val() + 0.5f, val() + 0.5f, val()};
        return CALL("Fogfv colour", gl.Fogfv(GL_FOG_COLOR, v));
      }
      case 28: {
        if (pick(2)) {
          // Factors outside [1, 256] are clamped; an all-ones pattern turns the stage off.
          static const GLint factors[] = {-3, 0, 1, 2, 3, 5, 256, 300};
          const GLint f = factors[pick(8)];
          const GLushort p = pick(4) == 0 ? 0xffff : static_cast<GLushort>(pick(0x10000));
          if (pick(2)) return CALL("LineStipple " + std::to_string(f) + " " + std::to_string(p), gl.LineStipple(f, p));
          return CALL("LineStipple+Enable " + std::to_string(f) + " " + std::to_string(p),
                      gl.LineStipple(f, p); gl.Enable(GL_LINE_STIPPLE));
        }
        const float f = 3.0f * val(), u = pick(3) == 0 ? 0.0f : 1000.0f * val();
        return CALL("PolygonOffset", gl.PolygonOffset(f, u));
      }
      case 29: {
        const float f = 3.0f * val();
        if (pick(4) == 0) {
          std::array<GLubyte, 128> m;
          const uint32_t seed = pick(1u << 30);
          for (size_t i = 0; i < m.size(); ++i) m[i] = static_cast<GLubyte>((seed >> (i % 24)) * 131 + i * 7);
          return CALL("PolygonStipple", gl.PolygonStipple(m.data()));
        }
        if (pick(2)) return CALL("FogCoordf", gl.FogCoordf(f));
        const GLenum t = std::array<GLenum, 3>{GL_FOG_HINT, GL_LINE_SMOOTH_HINT, GL_FOG}[pick(3)];
        const GLenum m = std::array<GLenum, 4>{GL_NICEST, GL_FASTEST, GL_DONT_CARE, GL_FOG}[pick(4)];
        return CALL("Hint", gl.Hint(t, m));
      }
      case 25: return CALL("PopAttrib", gl.PopAttrib());
      case 0: {
        const GLenum c = cap();
        return CALL("Enable " + std::to_string(c), gl.Enable(c));
      }
      case 1: {
        const GLenum c = cap();
        return CALL("Disable " + std::to_string(c), gl.Disable(c));
      }
      case 2: {
        const GLenum l = light(), p = lightParam();
        const float v[4] = {val(), val(), val(), val()};
        return CALL("Lightfv", gl.Lightfv(l, p, v));
      }
      case 3: {
        const GLenum l = light(), p = lightParam();
        const float v = pick(4) == 0 ? -5.0f : (pick(3) == 0 ? 200.0f : val() * 90.0f);
        return CALL("Lightf", gl.Lightf(l, p, v));
      }
      case 4: {
        const GLenum f = face(), p = materialParam();
        const float v[4] = {val(), val(), val(), val()};
        return CALL("Materialfv", gl.Materialfv(f, p, v));
      }
      case 5: {
        const GLenum f = face();
        const float s = pick(4) == 0 ? 200.0f : val() * 128.0f;
        return CALL("Materialf", gl.Materialf(f, GL_SHININESS, s));
      }
      case 6: {
        const GLenum p = pick(5) == 0 ? GL_LIGHT0 : std::array<GLenum, 4>{GL_LIGHT_MODEL_LOCAL_VIEWER, GL_LIGHT_MODEL_TWO_SIDE,
                                                                       GL_LIGHT_MODEL_COLOR_CONTROL, GL_LIGHT_MODEL_AMBIENT}[pick(4)];
        const GLint v = pick(3) == 0 ? GL_SEPARATE_SPECULAR_COLOR : (pick(2) ? GL_SINGLE_COLOR : pick(2));
        return CALL("LightModeli", gl.LightModeli(p, v));
      }
      case 7: {
        const GLenum m = std::array<GLenum, 5>{GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE, GL_COLOR, GL_MODELVIEW}[pick(5)];
        return CALL("MatrixMode " + std::to_string(m), gl.MatrixMode(m));
      }
      case 8: return CALL("PushMatrix", gl.PushMatrix());
      case 9: return CALL("PopMatrix", gl.PopMatrix());
      case 10: {
        const float a = val() * 180, x = val(), y = val(), z = val();
        return CALL("Rotatef", gl.Rotatef(a, x, y, z));
      }
      case 11: {
        const float x = 0.5f + val(), y = 0.5f + val(), z = pick(6) == 0 ? 0.0f : 0.5f + val();
        return CALL("Scalef", gl.Scalef(x, y, z));
      }
      case 12: return CALL("LoadIdentity", gl.LoadIdentity());
      case 13: {
        // On the texture matrix a frustum makes q = -r, 0 for every glTexCoord2f: the NaN coordinates
        // of known-differences.md. There the same picks give an orthographic matrix instead (the
        // mode read at the call; a list compiled in another mode may still run it on the texture).
        const double n = pick(5) == 0 ? -1.0 : 1.0, f = pick(6) == 0 ? n : 10.0;
        return CALL("Frustum", GLint mode = 0; gl.GetIntegerv(GL_MATRIX_MODE, &mode);
                    if (mode == GL_TEXTURE) gl.Ortho(-1, 1, -1, 1, n, f); else gl.Frustum(-1, 1, -1, 1, n, f));
      }
      case 14: {
        // 0x20 is no primitive at all (0xA..0xE are GL 3.2+ adjacency modes Mesa accepts).
        const GLenum mode = pick(12) == 0 ? 0x20 : GL_POINTS + pick(10);
        const int n = static_cast<int>(pick(9));
        std::vector<float> v;
        for (int i = 0; i < n * 6; ++i) v.push_back(val());
        return Call{"Begin/End " + std::to_string(mode) + " x" + std::to_string(n),
                    [=](MesaGL& gl) { prim(gl, mode, v); },
                    [=](glff::Context& gl) { prim(gl, mode, v); }};
      }
      case 15: return CALL("Begin (left open)", gl.Begin(GL_TRIANGLES));
      case 16: return CALL("End", gl.End());
      case 17: {
        const GLenum m = std::array<GLenum, 4>{GL_FLAT, GL_SMOOTH, GL_LINE, GL_FLAT}[pick(4)];
        return CALL("ShadeModel " + std::to_string(m), gl.ShadeModel(m));
      }
      case 18: {
        const GLenum m = face();
        return CALL("CullFace", gl.CullFace(m));
      }
      case 19: {
        const GLenum f = GL_NEVER + pick(9);
        return CALL("DepthFunc", gl.DepthFunc(f));
      }
      case 20: {
        const GLsizei w = pick(6) == 0 ? -1 : static_cast<GLsizei>(pick(64)), h = static_cast<GLsizei>(pick(64));
        return CALL("Viewport", gl.Viewport(0, 0, w, h));
      }
      case 21: {
        const GLenum f = face(), m = std::array<GLenum, 4>{GL_AMBIENT, GL_DIFFUSE, GL_EMISSION, GL_SHININESS}[pick(4)];
        return CALL("ColorMaterial", gl.ColorMaterial(f, m));
      }
      case 22: {
        const GLbitfield mask = pick(8) == 0 ? 0x10u : (GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        return CALL("Clear", gl.Clear(mask));
      }
      default: {
        const GLenum p = std::array<GLenum, 4>{GL_FRONT, GL_FRONT_AND_BACK, GL_BACK, GL_LINE}[pick(4)];
        const GLenum m = std::array<GLenum, 4>{GL_LINE, GL_POINT, GL_FILL, GL_FRONT}[pick(4)];
        return CALL("PolygonMode", gl.PolygonMode(p, m));
      }
    }
  }

  // Texturing: small images, filters, wraps, environments, the enable, texture coordinates, bindings,
  // texgen, the texture matrix, and images copied from the framebuffer (32 x 32; rectangles partly
  // outside it too).
  Call texture() {
    switch (texPick(14)) {
      case 0: {
        static const GLint internals[] = {GL_RGBA, GL_RGB, GL_LUMINANCE, GL_ALPHA, GL_INTENSITY, GL_LUMINANCE_ALPHA, 3, 5};
        static const GLenum formats[] = {GL_RGBA, GL_RGB, GL_LUMINANCE, GL_BGRA, GL_LUMINANCE_ALPHA};
        const GLint internal = internals[texPick(8)];
        const GLenum format = formats[texPick(5)];
        const GLsizei w = static_cast<GLsizei>(1 + texPick(6)), h = static_cast<GLsizei>(1 + texPick(6));
        // Random bytes read as each client type stored with 8 bits (4 bytes a component at most).
        static const GLenum types[] = {GL_UNSIGNED_BYTE, GL_UNSIGNED_BYTE, GL_BYTE, GL_SHORT, GL_INT, GL_UNSIGNED_INT};
        const GLenum type = types[texPick(6)];
        std::vector<GLubyte> data(static_cast<size_t>(w) * h * 4 * 4);
        for (GLubyte& b : data) b = static_cast<GLubyte>(texRng_());
        return CALL("TexImage2D " + std::to_string(internal) + " " + std::to_string(w) + "x" + std::to_string(h) + " type " +
                        std::to_string(type),
                    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
                    gl.TexImage2D(GL_TEXTURE_2D, 0, internal, w, h, 0, format, type, data.data()));
      }
      case 1: {
        static const GLint mins[] = {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST,
                                     GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR};
        const GLint f = mins[texPick(6)];
        const GLint g = texPick(2) ? GL_LINEAR : GL_NEAREST;
        static const GLint wraps[] = {GL_REPEAT, GL_CLAMP_TO_EDGE, GL_CLAMP, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT};
        const GLint ws = wraps[texPick(5)], wt = wraps[texPick(5)];
        return CALL("TexParameter " + std::to_string(f) + " " + std::to_string(g) + " " + std::to_string(ws) + " " +
                        std::to_string(wt),
                    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, f);
                    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, g);
                    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, ws);
                    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wt));
      }
      case 10: {
        // A whole mip chain (random contents per level), so that the mipmap filters have a complete
        // texture to sample; sometimes with a LOD bias or a base level.
        const GLsizei w = static_cast<GLsizei>(1 + texPick(16)), h = static_cast<GLsizei>(1 + texPick(16));
        std::vector<std::vector<GLubyte>> chain;
        for (GLsizei lw = w, lh = h;; lw = std::max(lw / 2, 1), lh = std::max(lh / 2, 1)) {
          chain.emplace_back(static_cast<size_t>(lw) * lh * 4);
          for (GLubyte& b : chain.back()) b = static_cast<GLubyte>(texRng_());
          if (lw == 1 && lh == 1) break;
        }
        const float bias = texPick(3) == 0 ? std::uniform_real_distribution<float>(-2, 2)(texRng_) : 0.0f;
        const GLint base = texPick(4) == 0 ? 1 : 0;
        return CALL("Mip chain " + std::to_string(w) + "x" + std::to_string(h),
                    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
                    for (size_t l = 0, lw = w, lh = h; l < chain.size(); ++l, lw = std::max<size_t>(lw / 2, 1),
                                lh = std::max<size_t>(lh / 2, 1))
                        gl.TexImage2D(GL_TEXTURE_2D, GLint(l), GL_RGBA, GLsizei(lw), GLsizei(lh), 0, GL_RGBA,
                                      GL_UNSIGNED_BYTE, chain[l].data());
                    gl.TexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, bias);
                    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, base));
      }
      case 2: {
        const GLint m = std::array<GLint, 6>{GL_MODULATE, GL_REPLACE, GL_DECAL, GL_BLEND, GL_ADD, GL_LINE}[texPick(6)];
        return CALL("TexEnv " + std::to_string(m), gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, m));
      }
      case 3: return CALL("Enable TEXTURE_2D", gl.Enable(GL_TEXTURE_2D));
      case 4: return CALL("Disable TEXTURE_2D", gl.Disable(GL_TEXTURE_2D));
      case 5: {
        const float s = std::uniform_real_distribution<float>(-2, 2)(texRng_), t = std::uniform_real_distribution<float>(-2, 2)(texRng_);
        return CALL("TexCoord2f", gl.TexCoord2f(s, t));
      }
      case 6: {
        const GLuint n = texPick(3);
        return CALL("BindTexture " + std::to_string(n), gl.BindTexture(GL_TEXTURE_2D, n));
      }
      case 7: {
        // Texgen on s or t (q stays 1: a generated q can be 0, the NaN path of known-differences).
        const GLenum coord = texPick(2) ? GL_S : GL_T;
        const GLint m = std::array<GLint, 6>{GL_OBJECT_LINEAR, GL_EYE_LINEAR, GL_SPHERE_MAP, GL_REFLECTION_MAP,
                                             GL_NORMAL_MAP, GL_LINE}[texPick(6)];
        const bool on = texPick(4) != 0;
        return CALL("TexGen " + std::to_string(coord) + " " + std::to_string(m) + (on ? " on" : " off"),
                    gl.TexGeni(coord, GL_TEXTURE_GEN_MODE, m);
                    if (on) gl.Enable(GL_TEXTURE_GEN_S + (coord - GL_S)); else gl.Disable(GL_TEXTURE_GEN_S + (coord - GL_S)));
      }
      case 8: {
        const GLenum coord = texPick(2) ? GL_S : GL_T;
        const GLenum which = texPick(2) ? GL_OBJECT_PLANE : GL_EYE_PLANE;
        GLfloat plane[4];
        for (GLfloat& x : plane) x = std::uniform_real_distribution<float>(-2, 2)(texRng_);
        return CALL("TexGen plane " + std::to_string(coord) + " " + std::to_string(which),
                    gl.TexGenfv(coord, which, plane));
      }
      case 11: {
        static const GLint internals[] = {GL_RGBA, GL_RGB, GL_LUMINANCE, GL_ALPHA, GL_INTENSITY, GL_LUMINANCE_ALPHA};
        const GLint internal = internals[texPick(6)];
        const GLint border = texPick(4) == 0 ? 1 : 0;
        const GLint x = static_cast<GLint>(texPick(44)) - 8, y = static_cast<GLint>(texPick(44)) - 8;
        const GLsizei w = static_cast<GLsizei>(2 * border + 1 + texPick(12)), h = static_cast<GLsizei>(2 * border + 1 + texPick(12));
        return CALL("CopyTexImage2D " + std::to_string(internal) + " " + std::to_string(x) + "," + std::to_string(y) + " " +
                        std::to_string(w) + "x" + std::to_string(h) + " border " + std::to_string(border),
                    gl.CopyTexImage2D(GL_TEXTURE_2D, 0, internal, x, y, w, h, border));
      }
      case 12: {
        const GLint xo = static_cast<GLint>(texPick(4)), yo = static_cast<GLint>(texPick(4));
        const GLint x = static_cast<GLint>(texPick(44)) - 8, y = static_cast<GLint>(texPick(44)) - 8;
        const GLsizei w = static_cast<GLsizei>(1 + texPick(8)), h = static_cast<GLsizei>(1 + texPick(8));
        return CALL("CopyTexSubImage2D " + std::to_string(xo) + "," + std::to_string(yo) + " from " + std::to_string(x) +
                        "," + std::to_string(y) + " " + std::to_string(w) + "x" + std::to_string(h),
                    gl.CopyTexSubImage2D(GL_TEXTURE_2D, 0, xo, yo, x, y, w, h));
      }
      case 13: {
        // GL_COMBINE: a function for RGB or alpha, or one term's source or operand, or a scale.
        static const GLint modes[] = {GL_REPLACE, GL_MODULATE, GL_ADD, GL_ADD_SIGNED, GL_SUBTRACT, GL_DOT3_RGB,
                                      GL_DOT3_RGBA, GL_MODULATE_ADD_ATI, GL_INTERPOLATE};
        static const GLint sources[] = {GL_TEXTURE, GL_CONSTANT, GL_PRIMARY_COLOR, GL_PREVIOUS, GL_ZERO, GL_ONE};
        static const GLint operands[] = {GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA};
        const uint32_t what = texPick(5), term = texPick(3);
        GLenum pname = GL_TEXTURE_ENV_MODE;
        GLint value = GL_COMBINE;
        switch (what) {
          case 0: pname = texPick(2) ? GL_COMBINE_RGB : GL_COMBINE_ALPHA, value = modes[texPick(9)]; break;
          case 1: pname = (texPick(2) ? GL_SOURCE0_RGB : GL_SOURCE0_ALPHA) + term, value = sources[texPick(6)]; break;
          case 2: pname = (texPick(2) ? GL_OPERAND0_RGB : GL_OPERAND0_ALPHA) + term, value = operands[texPick(4)]; break;
          case 3: pname = texPick(2) ? GL_RGB_SCALE : GL_ALPHA_SCALE, value = 1 << texPick(3); break;
          default: break;
        }
        return CALL("TexEnv combine " + std::to_string(pname) + " " + std::to_string(value),
                    gl.TexEnvi(GL_TEXTURE_ENV, pname, value));
      }
      default: {
        // An affine texture matrix, the mode put back: a projective one (q = 0 somewhere) takes
        // the sampler into NaN coordinates, a known difference.
        const float a = std::uniform_real_distribution<float>(0, 360)(texRng_);
        const float k = std::uniform_real_distribution<float>(0.5f, 2.5f)(texRng_);
        return CALL("TextureMatrix", gl.MatrixMode(GL_TEXTURE); gl.Rotatef(a, 0, 0, 1); gl.Scalef(k, k, 1);
                    gl.MatrixMode(GL_MODELVIEW));
      }
    }
  }

  // Bad input Mesa defines a result for (docs/robustness.md): NaN, infinities and huge values in
  // float arguments, viewport origins beyond the bounds, scissor boxes whose sums overflow.
  Call edge() {
    const float e = edgeValue(), e2 = edgeValue();
    switch (pick(10)) {
      case 0: return CALL("PointSize edge", gl.PointSize(e));
      case 1: return CALL("LineWidth edge", gl.LineWidth(e));
      case 2: return CALL("DepthRange edge", gl.DepthRange(e, e2));
      case 3: return CALL("ClearDepth edge", gl.ClearDepth(e));
      case 4: {
        const GLenum f = GL_NEVER + pick(8);
        return CALL("AlphaFunc edge", gl.Enable(GL_ALPHA_TEST); gl.AlphaFunc(f, e));
      }
      case 5: {
        const GLint x = pick(2) ? 100000 : -2147483647 - 1, y = pick(2) ? -40000 : 2147483647;
        return CALL("Viewport huge origin", gl.Viewport(x, y, 32, 32));
      }
      case 6: {
        const GLint x = static_cast<GLint>(pick(8)), w = pick(2) ? 2147483647 : 5;
        const GLint y = static_cast<GLint>(pick(8)), h = pick(2) ? 2147483647 : 6;
        return CALL("Scissor overflow", gl.Enable(GL_SCISSOR_TEST); gl.Scissor(x, y, w, h));
      }
      case 7: return CALL("Shininess edge", gl.Materialf(GL_FRONT_AND_BACK, GL_SHININESS, e));
      case 8: {
        const GLenum p = pick(2) ? GL_SPOT_EXPONENT : GL_SPOT_CUTOFF;
        return CALL("Spot edge", gl.Lightf(GL_LIGHT0, p, e));
      }
      default: return CALL("ClearColor edge", gl.ClearColor(e, e2, 0.5f, 1));
    }
  }
  float edgeValue() {
    static const float v[] = {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                              -std::numeric_limits<float>::infinity(), 1e38f, -0.0f, 0.0f, 1e-45f, 0.5f, 2.0f, -1.0f};
    return v[pick(sizeof v / sizeof v[0])];
  }

  std::mt19937 rng_, texRng_;
  uint32_t pick(uint32_t n) { return std::uniform_int_distribution<uint32_t>(0, n - 1)(rng_); }
  uint32_t texPick(uint32_t n) { return std::uniform_int_distribution<uint32_t>(0, n - 1)(texRng_); }
  float val() { return std::uniform_real_distribution<float>(-1, 1)(rng_); }
  GLenum cap() {
    static const GLenum caps[] = {GL_LIGHTING, GL_LIGHT0, GL_LIGHT1, GL_COLOR_MATERIAL, GL_NORMALIZE,
                                  GL_RESCALE_NORMAL, GL_CULL_FACE, GL_DEPTH_TEST, 0x1234, GL_LIGHT0 + 8,
                                  GL_FOG, GL_POLYGON_OFFSET_FILL, GL_POLYGON_OFFSET_LINE, GL_POLYGON_OFFSET_POINT,
                                  GL_POLYGON_STIPPLE, GL_LINE_STIPPLE, GL_LINE_STIPPLE};
    return caps[pick(sizeof caps / sizeof caps[0])];
  }
  GLenum light() { return pick(10) == 0 ? GL_LIGHT0 + 8 : GL_LIGHT0 + pick(8); }
  GLenum face() { return std::array<GLenum, 4>{GL_FRONT, GL_BACK, GL_FRONT_AND_BACK, GL_LEFT}[pick(4)]; }
  GLenum lightParam() {
    static const GLenum p[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION, GL_SPOT_DIRECTION, GL_SPOT_EXPONENT,
                               GL_SPOT_CUTOFF, GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION,
                               GL_QUADRATIC_ATTENUATION, GL_SHININESS};
    return p[pick(sizeof p / sizeof p[0])];
  }
  GLenum materialParam() {
    static const GLenum p[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_AMBIENT_AND_DIFFUSE, GL_POSITION};
    return p[pick(sizeof p / sizeof p[0])];
  }
  template <class GL>
  static void prim(GL& gl, GLenum mode, const std::vector<float>& v) {
    gl.Begin(mode);
    for (size_t i = 0; i + 5 < v.size(); i += 6) {
      gl.Normal3f(v[i + 3], v[i + 4], v[i + 5]);
      gl.Color3f(0.5f + 0.5f * v[i + 3], 0.5f + 0.5f * v[i + 4], 0.5f);
      if (i % 12 == 0) gl.TexCoord2f(2 * v[i + 4], 2 * v[i + 5]);  // every other vertex
      gl.Vertex3f(v[i], v[i + 1], v[i + 2]);
    }
    gl.End();
  }
};

}  // namespace

// Renders a sequence in both and says whether the images or the glGetError values differ.
bool sequencesDiffer(const std::vector<Call>& seq) {
  RenderSettings rs;
  rs.width = rs.height = 32;
  std::vector<GLenum> mesaErrs, glffErrs;
  const Image m = renderMesa(rs, [&](MesaGL& gl) {
    for (const Call& c : seq) {
      c.mesa(gl);
      mesaErrs.push_back(gl.GetError());
    }
    gl.End();
  });
  const Image o = renderGlff(rs, [&](glff::Context& gl) {
    for (const Call& c : seq) {
      c.glff(gl);
      glffErrs.push_back(gl.GetError());
    }
    gl.End();
  });
  return m.rgba8 != o.rgba8 || mesaErrs != glffErrs;
}

// sequencesDiffer in a child process: a candidate that crashes Mesa counts as not differing.
bool differsSafely(const std::vector<Call>& seq) {
  std::fflush(stdout);
  const pid_t pid = fork();
  if (pid == 0) _exit(sequencesDiffer(seq) ? 1 : 0);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 1;
}

// Drops calls while the images still differ, and prints what is left: a small failing case.
void minimize(int seed) {
  Generator g(static_cast<uint32_t>(seed));
  std::vector<Call> seq;
  for (int i = 0; i < 60; ++i) seq.push_back(g.next());
  if (!differsSafely(seq)) return;
  for (size_t i = seq.size(); i-- > 0;) {
    std::vector<Call> shorter = seq;
    shorter.erase(shorter.begin() + static_cast<long>(i));
    if (differsSafely(shorter)) seq = shorter;
  }
  std::printf("seed %d reduces to:", seed);
  for (const Call& c : seq) std::printf(" %s;", c.text.c_str());
  std::printf("\n");
}

int main(int argc, char** argv) {
  if (argc > 2 && std::string(argv[1]) == "--print") {  // the calls of one seed
    Generator g(static_cast<uint32_t>(std::atoi(argv[2])));
    for (int i = 0; i < 60; ++i) std::printf("%d: %s\n", i, g.next().text.c_str());
    return 0;
  }
  if (argc > 2 && std::string(argv[1]) == "--minimize") {
    minimize(std::atoi(argv[2]));
    return 0;
  }
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 200;
  const int first = argc > 2 ? std::atoi(argv[2]) : 1;
  const bool verbose = argc > 3 && std::string(argv[3]) == "--verbose";
  int errorMismatches = 0, imageMismatches = 0, calls = 0;
  for (int seed = first; seed < first + seeds; ++seed) {
    Generator g(static_cast<uint32_t>(seed));
    std::vector<Call> seq;
    for (int i = 0; i < 60; ++i) seq.push_back(g.next());
    std::vector<GLenum> mesaErrs, glffErrs;
    RenderSettings rs;
    rs.width = rs.height = 32;
    const Image m = renderMesa(rs, [&](MesaGL& gl) {
      for (const Call& c : seq) {
        c.mesa(gl);
        mesaErrs.push_back(gl.GetError());
      }
      gl.End();  // close a primitive the sequence left open
    });
    const Image o = renderGlff(rs, [&](glff::Context& gl) {
      for (const Call& c : seq) {
        c.glff(gl);
        glffErrs.push_back(gl.GetError());
      }
      gl.End();
    });
    calls += static_cast<int>(seq.size());
    for (size_t i = 0; i < seq.size(); ++i)
      if (mesaErrs[i] != glffErrs[i]) {
        ++errorMismatches;
        if (verbose) std::printf("seed %d call %zu %s: Mesa 0x%x glff 0x%x\n", seed, i, seq[i].text.c_str(), mesaErrs[i], glffErrs[i]);
      }
    if (m.rgba8 != o.rgba8) {
      ++imageMismatches;
      if (verbose) {
        int px = 0;
        for (size_t i = 0; i < m.rgba8.size(); i += 4) px += std::memcmp(&m.rgba8[i], &o.rgba8[i], 4) != 0;
        std::printf("seed %d: images differ in %d pixels; calls:", seed, px);
        for (const Call& c : seq) std::printf(" %s;", c.text.c_str());
        std::printf("\n");
      }
    }
  }
  std::printf("%d sequences, %d calls: %d glGetError mismatches, %d image mismatches\n", seeds, calls, errorMismatches,
              imageMismatches);
  const int failed = (errorMismatches ? 1 : 0) + (imageMismatches ? 1 : 0);
  std::printf("%d passed, %d failed\n", 2 - failed, failed);
  return failed ? 1 : 0;
}
