// Mesa's vbo module against glff's copy of it (glff/vbo_exec.h), in one process with OSMesa: which
// vertices form one draw, when a glColor or glMaterial reaches the current state, colour material
// with every kind of draw, glMaterial in display lists, glPopAttrib around vertex-format values,
// and the back-face light products of two-sided lighting. Each case runs the same calls through
// Mesa and through glff::Context and requires identical images, errors and queries.
// Prints "N passed, M failed"; exit status 0 iff nothing failed.
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "osmesa_check.h"

namespace {

using namespace glff::conformance;

const GLenum kModes[] = {GL_POINTS, GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP, GL_TRIANGLES,
                         GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON};
const GLenum kCmModes[] = {GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_AMBIENT_AND_DIFFUSE};
const GLenum kFaces[] = {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK};

template <class GL>
void light(GL& gl, bool twoSide) {
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  const GLfloat pos[] = {0.3f, 0.4f, 1, 0};
  gl.Lightfv(GL_LIGHT0, GL_POSITION, pos);
  const GLfloat spec[] = {0.7f, 0.6f, 0.5f, 1};
  gl.Lightfv(GL_LIGHT0, GL_SPECULAR, spec);
  gl.Materialf(GL_FRONT_AND_BACK, GL_SHININESS, 12);
  const GLfloat ms[] = {0.4f, 0.4f, 0.4f, 1};
  gl.Materialfv(GL_FRONT_AND_BACK, GL_SPECULAR, ms);
  if (twoSide) gl.LightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
}

// A fan of 8 triangles around the centre with normals tilted outwards; `back` winds it clockwise.
struct Fan {
  std::vector<GLfloat> v, n, c;
  explicit Fan(bool back) {
    auto add = [&](float x, float y, float r, float g, float b) {
      v.insert(v.end(), {x, y, 0});
      const float l = std::sqrt(x * x + y * y + 1);
      n.insert(n.end(), {x / l, y / l, 1 / l});
      c.insert(c.end(), {r, g, b, 1});
    };
    add(0, 0, 0.9f, 0.9f, 0.9f);
    for (int i = 0; i <= 8; ++i) {
      const float a = (back ? -1.0f : 1.0f) * 6.2831853f * i / 8;
      add(0.8f * std::cos(a), 0.8f * std::sin(a), 0.5f + 0.5f * std::cos(a), 0.5f + 0.5f * std::sin(a), 0.3f);
    }
  }
  GLsizei count() const { return static_cast<GLsizei>(v.size() / 3); }
};

// --- 1. Colour material with every draw path, the colour given before, after or not at all ---
template <class GL>
void colorMaterialCase(GL& gl, Rec<GL>& r, int cmMode, int face, int path, int when, bool colorArray, bool twoSide) {
  light(gl, twoSide);
  const Fan fan(twoSide && face == 1);
  const GLfloat grey[] = {0.5f, 0.5f, 0.5f, 1}, blue[] = {0.1f, 0.2f, 0.8f, 1};
  gl.Materialfv(GL_FRONT_AND_BACK, kCmModes[cmMode], grey);
  if (when == 1) gl.Color4f(0.8f, 0.3f, 0.2f, 1);
  gl.ColorMaterial(kFaces[face], kCmModes[cmMode]);
  gl.Enable(GL_COLOR_MATERIAL);
  if (when == 2) gl.Color4f(0.2f, 0.7f, 0.3f, 1);
  if (when == 3) gl.Materialfv(GL_FRONT_AND_BACK, kCmModes[cmMode], blue);  // tracked: ignored
  gl.EnableClientState(GL_VERTEX_ARRAY);
  gl.EnableClientState(GL_NORMAL_ARRAY);
  gl.VertexPointer(3, GL_FLOAT, 0, fan.v.data());
  gl.NormalPointer(GL_FLOAT, 0, fan.n.data());
  if (colorArray) {
    gl.EnableClientState(GL_COLOR_ARRAY);
    gl.ColorPointer(4, GL_FLOAT, 0, fan.c.data());
  }
  GLuint idx[16];
  for (GLuint i = 0; i < 16; ++i) idx[i] = i;
  auto draw = [&] {
    switch (path) {
      case 0: gl.DrawArrays(GL_TRIANGLE_FAN, 0, fan.count()); break;
      case 1: gl.DrawElements(GL_TRIANGLE_FAN, fan.count(), GL_UNSIGNED_INT, idx); break;
      case 2:
        gl.Begin(GL_TRIANGLE_FAN);
        for (int i = 0; i < fan.count(); ++i) gl.ArrayElement(i);
        gl.End();
        break;
      case 3:  // immediate mode, the colour per vertex only where the array would give it
        gl.Begin(GL_TRIANGLE_FAN);
        for (int i = 0; i < fan.count(); ++i) {
          gl.Normal3fv(&fan.n[3 * i]);
          if (colorArray) gl.Color4fv(&fan.c[4 * i]);
          gl.Vertex3fv(&fan.v[3 * i]);
        }
        gl.End();
        break;
      default: {  // a display list of the array draw, called twice
        gl.NewList(1, GL_COMPILE);
        gl.DrawArrays(GL_TRIANGLE_FAN, 0, fan.count());
        gl.EndList();
        gl.CallList(1);
        gl.CallList(1);
      }
    }
  };
  draw();
  r.err("draw");
  r.get(GL_CURRENT_COLOR);
  if (when == 4) {  // a colour between two draws
    gl.Color4f(0.9f, 0.9f, 0.1f, 1);
    gl.Translatef(0.05f, 0, 0);
    draw();
  }
  r.err("second draw");
  GLfloat m[4];
  gl.GetMaterialfv(GL_FRONT, kCmModes[cmMode] == GL_AMBIENT_AND_DIFFUSE ? GL_DIFFUSE : kCmModes[cmMode], m);
  r.bytes("front material", m, sizeof m);
}

// --- 2. A new attribute, or a larger one, half-way through a primitive (wrap_upgrade_vertex) ---
template <class GL>
void midPrimitiveCase(GL& gl, Rec<GL>& r, GLenum mode, int attr, int at, bool flat, bool clip, bool depth) {
  if (flat) gl.ShadeModel(GL_FLAT);
  if (depth) gl.Enable(GL_DEPTH_TEST);
  gl.MatrixMode(GL_PROJECTION);
  gl.Frustum(-1, 1, -1, 1, 1, 10);
  gl.MatrixMode(GL_MODELVIEW);
  gl.Translatef(0, 0, -2.5f);
  if (attr >= 3) light(gl, false);
  gl.Color3f(0.3f, 0.6f, 0.9f);
  std::mt19937 rng(static_cast<unsigned>(mode * 131 + attr * 17 + at));
  std::uniform_real_distribution<float> u(-1.2f, 1.2f), z(-0.8f, 0.8f);
  gl.PointSize(3);
  gl.Begin(mode);
  for (int i = 0; i < 12; ++i) {
    if (i == at) {
      switch (attr) {
        case 0: gl.Color3f(0.9f, 0.2f, 0.1f); break;
        case 1: gl.Color4f(0.9f, 0.8f, 0.1f, 0.5f); break;
        case 2: gl.SecondaryColor3f(0.2f, 0.2f, 0.9f); break;
        case 3: gl.Normal3f(0.3f, 0.2f, 0.9f); break;
        case 4: {
          const GLfloat red[] = {1, 0.1f, 0.1f, 1};
          gl.Materialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
          break;
        }
        case 5: gl.EdgeFlag(GL_FALSE); break;
        default: gl.FogCoordf(0.5f); break;
      }
    }
    if (attr >= 3 && i >= at) gl.Normal3f(u(rng) * 0.5f, u(rng) * 0.5f, 1);
    if (attr == 0 && i > at) gl.Color4f(0.1f * i, 0.9f, 0.2f, 1);  // and then a larger size
    const float x = u(rng), y = u(rng);
    if (clip && i == 5) gl.Vertex3f(x * 3, y, z(rng));
    else if (i % 3 == 2) gl.Vertex2f(x, y);
    else gl.Vertex3f(x, y, z(rng));
  }
  gl.End();
  r.err("end");
  r.get(GL_CURRENT_COLOR);
}

// --- 3. Draws longer than the 512 KiB vertex buffer (vbo_exec_vtx_wrap) ---
template <class GL>
void wrapCase(GL& gl, Rec<GL>& r, GLenum mode, int vertices, int extraFloats, int clipAt, bool textured = false) {
  gl.ShadeModel(GL_SMOOTH);
  if (textured) {
    // glTexCoord2f joins the format: two more floats a vertex, so the buffer wraps elsewhere.
    testTexture(gl, 37, 11, GL_LINEAR);
  }
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LEQUAL);
  // Warm the buffer with a small draw first, so that the wrap point depends on what came before.
  gl.Begin(GL_TRIANGLES);
  gl.Vertex2f(-1, -1);
  gl.Vertex2f(-0.9f, -1);
  gl.Vertex2f(-1, -0.9f);
  gl.End();
  std::mt19937 rng(static_cast<unsigned>(mode + vertices));
  std::uniform_real_distribution<float> u(-1, 1);
  gl.Begin(mode);
  for (int i = 0; i < vertices; ++i) {
    if (extraFloats >= 3) gl.Normal3f(0, 0, 1);
    if (extraFloats >= 6) gl.FogCoordf(0.1f);
    if (textured) gl.TexCoord2f((i % 5) * 0.3f, (i % 9) * 0.2f);
    // Most of the geometry is zero-sized in a corner; every 97th primitive draws visibly.
    const bool visible = (i / 4) % 97 == 0;
    gl.Color3f((i % 7) / 7.0f, (i % 11) / 11.0f, (i % 13) / 13.0f);
    if (i == clipAt) gl.Vertex3f(4, 4, 0);
    else if (visible) gl.Vertex3f(u(rng), u(rng), 0);
    else gl.Vertex3f(0.95f, 0.95f, 0);
  }
  gl.End();
  r.err("end");
}

// --- 4. glMaterial in display lists, around primitives with glMaterial between their vertices ---
template <class GL>
void listMaterialCase(GL& gl, Rec<GL>& r, int variant, GLenum listMode) {
  const GLfloat blue[] = {0, 0, 1, 1}, red[] = {1, 0, 0, 1}, green[] = {0, 1, 0, 1};
  gl.MatrixMode(GL_PROJECTION);
  gl.Ortho(-1, 1, -1, 1, -0.5, 1000);
  gl.MatrixMode(GL_MODELVIEW);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  gl.NewList(1, listMode);
  gl.Normal3f(0, 0, .7f);
  if (variant != 3) gl.Materialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, blue);
  gl.Begin(GL_TRIANGLES);
  if (variant == 1) gl.Materialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
  gl.Vertex3f(-.9f, .9f, -30);
  gl.Vertex3f(-.9f, -.9f, -30);
  if (variant == 0 || variant == 2 || variant == 3) gl.Materialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
  if (variant == 4) gl.Materialfv(GL_FRONT, GL_DIFFUSE, red);
  if (variant == 5) gl.Materialfv(GL_FRONT_AND_BACK, GL_SPECULAR, green);
  gl.Vertex3f(.9f, 0, -30);
  gl.End();
  if (variant == 2) gl.ShadeModel(GL_FLAT);
  gl.Materialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, blue);
  gl.Begin(GL_TRIANGLES);
  gl.Vertex3f(-.5f, .5f, -30);
  gl.Vertex3f(-.5f, -.5f, -30);
  gl.Vertex3f(.5f, 0, -30);
  gl.End();
  gl.EndList();
  r.err("compile");
  gl.CallList(1);
  gl.Translatef(0.3f, 0.2f, 0);
  gl.CallList(1);
  r.err("call");
  GLfloat m[4];
  gl.GetMaterialfv(GL_FRONT, GL_DIFFUSE, m);
  r.bytes("diffuse", m, sizeof m);
}

// --- 5. glPopAttrib around values still in the vertex format ---
template <class GL>
void popAttribCase(GL& gl, Rec<GL>& r, int variant, GLbitfield mask) {
  light(gl, false);
  const GLfloat grey[] = {0.5f, 0.5f, 0.5f, 1}, red[] = {0.9f, 0.1f, 0.1f, 1};
  gl.ColorMaterial(GL_FRONT, GL_DIFFUSE);
  if (variant & 1) gl.Enable(GL_COLOR_MATERIAL);
  gl.Materialfv(GL_FRONT, GL_DIFFUSE, grey);
  gl.PushAttrib(mask);
  if (variant & 2) gl.ColorMaterial(GL_FRONT, GL_AMBIENT);
  gl.Materialfv(GL_FRONT, GL_DIFFUSE, red);
  if (variant & 4) gl.Color3f(0.1f, 0.8f, 0.2f);
  if (variant & 8) gl.Enable(GL_COLOR_MATERIAL);
  if (variant & 16) {
    gl.Begin(GL_TRIANGLES);
    gl.Vertex2f(-1, -1);
    gl.Vertex2f(0, -1);
    gl.Vertex2f(-1, 0);
    gl.End();
  }
  gl.PopAttrib();
  r.err("pop");
  GLfloat m[4];
  gl.GetMaterialfv(GL_FRONT, GL_DIFFUSE, m);
  r.bytes("diffuse", m, sizeof m);
  r.get(GL_CURRENT_COLOR);
  gl.Begin(GL_TRIANGLES);
  gl.Normal3f(0, 0, 1);
  gl.Vertex2f(-0.5f, -0.5f);
  gl.Vertex2f(0.9f, -0.5f);
  gl.Vertex2f(0, 0.9f);
  gl.End();
  r.err("draw");
}

// --- 6. Two-sided lighting, back light products from the vertex (lighting.cpp FfvpTemps) ---
template <class GL>
void backProductCase(GL& gl, Rec<GL>& r, int cmMode, int face, bool positional, float shininess) {
  const GLfloat la[] = {0.1f, 0.2f, 0.3f, 1}, ld[] = {0.25f, 0.35f, 0.45f, 1}, ls[] = {0.15f, 0.55f, 0.65f, 1};
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  gl.Lightfv(GL_LIGHT0, GL_AMBIENT, la);
  gl.Lightfv(GL_LIGHT0, GL_DIFFUSE, ld);
  gl.Lightfv(GL_LIGHT0, GL_SPECULAR, ls);
  const GLfloat pos[] = {0.2f, 0.3f, positional ? 2.0f : 1.0f, positional ? 1.0f : 0.0f};
  gl.Lightfv(GL_LIGHT0, GL_POSITION, pos);
  const GLfloat zero[] = {0, 0, 0, 0};
  gl.LightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
  gl.LightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  const GLfloat ma[] = {0.9f, 0.8f, 0.4f, 1}, md[] = {0.3f, 0.7f, 0.2f, 1}, mspec[] = {0.6f, 0.1f, 0.8f, 1};
  gl.Materialfv(GL_FRONT_AND_BACK, GL_AMBIENT, ma);
  gl.Materialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, md);
  gl.Materialfv(GL_FRONT_AND_BACK, GL_SPECULAR, mspec);
  gl.Materialf(GL_FRONT_AND_BACK, GL_SHININESS, shininess);
  if (face < 3) {
    gl.ColorMaterial(kFaces[face], kCmModes[cmMode]);
    gl.Enable(GL_COLOR_MATERIAL);
  }
  gl.ShadeModel(GL_FLAT);
  gl.Begin(GL_TRIANGLES);
  gl.Color3f(0.5f, 0.6f, 0.7f);
  if (face == 3) {  // per-vertex materials of both faces, different: the back reads the front's register
    const GLfloat front[] = {0.2f, 0.9f, 0.4f, 1}, back[] = {0.8f, 0.3f, 0.6f, 1};
    gl.Materialfv(GL_FRONT, kCmModes[cmMode], front);
    gl.Materialfv(GL_BACK, kCmModes[cmMode], back);
  }
  gl.Normal3f(0, 0, -1);
  gl.Vertex2f(-1, -1);
  gl.Vertex2f(-1, 3);
  gl.Vertex2f(3, -1);
  gl.End();
  r.err("draw");
}

}  // namespace

int main(int argc, char** argv) {
  Runner R;
  R.options(argc, argv);
  const Setup s8{64, 64, false, 24}, sf{64, 64, true, 24};

  // 1: 5 modes x 3 faces x 5 paths x 5 moments x colour array on/off x one/two-sided.
  for (int cm = 0; cm < 5; ++cm)
    for (int face = 0; face < 3; ++face)
      for (int path = 0; path < 5; ++path)
        for (int when = 0; when < 5; ++when)
          for (bool array : {false, true})
            for (bool two : {false, true}) {
              if (two && (path % 2 || when % 2)) continue;  // a sample of the two-sided half
              // A back face with its ambient, diffuse or specular from the vertex reads undefined
              // registers in Mesa 22.3 (docs/known-differences.md): not compared.
              if (two && face == 1 && cm != 0 && (array || path == 4)) continue;
              R.run("colour material mode " + std::to_string(cm) + " face " + std::to_string(face) + " path " +
                        std::to_string(path) + " when " + std::to_string(when) + (array ? " array" : "") +
                        (two ? " two-sided" : ""),
                    s8, [&](auto& gl, auto& r) { colorMaterialCase(gl, r, cm, face, path, when, array, two); });
            }
  // 2: every mode, seven attribute calls, at every vertex, smooth and flat, clipped or not.
  for (GLenum mode : kModes)
    for (int attr = 0; attr < 7; ++attr)
      for (int at = 0; at < 12; ++at)
        for (int variant = 0; variant < 4; ++variant) {
          if ((at + variant) % 2 && attr != 0) continue;
          R.run("mid-primitive mode " + std::to_string(mode) + " attr " + std::to_string(attr) + " at " +
                    std::to_string(at) + " v" + std::to_string(variant),
                variant == 3 ? sf : s8,
                [&](auto& gl, auto& r) { midPrimitiveCase(gl, r, mode, attr, at, variant & 1, variant & 2, variant == 1); });
        }
  // 3: long draws around the wrap points of three vertex sizes (6, 9 and 10 floats), with a
  // clipped vertex before and after the wrap; line loops long enough to wrap twice.
  for (GLenum mode : kModes) {
    if (mode == GL_POINTS) continue;
    for (int extra : {0, 3, 6, 8}) {
      const bool textured = extra == 8;  // the 6-float vertex with texture coordinates: 8 floats
      const int floatsPerVertex = 3 + 3 + (extra >= 3 && !textured ? 3 : 0) + (extra == 6 ? 1 : 0) + (textured ? 2 : 0);
      const int wrapAt = (512 * 1024 - 3 * 24) / (4 * floatsPerVertex) - 1;
      for (int clipAt : {-1, wrapAt - 37, wrapAt + 101}) {
        const int n = mode == GL_LINE_LOOP ? 2 * wrapAt + 500 : wrapAt + 900;
        R.run("wrap mode " + std::to_string(mode) + " floats " + std::to_string(floatsPerVertex) + " clip " +
                  std::to_string(clipAt) + (textured ? " textured" : ""),
              s8, [&](auto& gl, auto& r) { wrapCase(gl, r, mode, n, textured ? 0 : extra, clipAt, textured); });
      }
    }
  }
  // 4
  for (int variant = 0; variant < 6; ++variant)
    for (GLenum listMode : {GL_COMPILE, GL_COMPILE_AND_EXECUTE})
      R.run("list material v" + std::to_string(variant) + (listMode == GL_COMPILE ? "" : " and execute"), s8,
            [&](auto& gl, auto& r) { listMaterialCase(gl, r, variant, listMode); });
  // 5
  for (int variant = 0; variant < 32; ++variant)
    for (GLbitfield mask : {GLbitfield(GL_LIGHTING_BIT), GLbitfield(GL_CURRENT_BIT),
                            GLbitfield(GL_LIGHTING_BIT | GL_CURRENT_BIT), GLbitfield(GL_ALL_ATTRIB_BITS)})
      R.run("pop attrib v" + std::to_string(variant) + " mask " + std::to_string(mask), s8,
            [&](auto& gl, auto& r) { popAttribCase(gl, r, variant, mask); });
  // 6: the back products where Mesa's registers hold defined values: colour material on both faces
  // (the back product reuses the front's register) or on the front face alone.
  for (int cm = 1; cm < 5; ++cm)
    for (int face = 0; face < 4; ++face)
      for (bool positional : {false, true})
        for (float shininess : {0.0f, 10.0f}) {
          if (face == 1) continue;  // undefined registers (docs/known-differences.md)
          R.run("back products mode " + std::to_string(cm) + " face " + std::to_string(face) +
                    (positional ? " positional" : "") + " shininess " + std::to_string(shininess),
                sf, [&](auto& gl, auto& r) { backProductCase(gl, r, cm, face, positional, shininess); });
        }
  std::printf("%d passed, %d failed\n", R.passed, R.failed);
  return R.failed ? 1 : 0;
}
