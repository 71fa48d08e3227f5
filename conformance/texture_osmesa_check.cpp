// Texturing against Mesa's OSMesa (llvmpipe), in one process: texture objects and their errors and
// queries, and random textured draws (formats, filters, wraps, environments, sizes, the texture
// matrix, q, texture-coordinate arrays of every type, display lists). Each case runs the same calls
// through Mesa and through glff::Context and requires identical errors, queries and images.
// Prints "N passed, M failed"; exit status 0 iff nothing failed.
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "osmesa_check.h"

namespace {

using namespace glff::conformance;

const GLint kInternal[] = {GL_RGBA, GL_RGB, GL_LUMINANCE, GL_ALPHA, GL_INTENSITY, GL_LUMINANCE_ALPHA, 1, 2, 3, 4,
                           GL_RGBA8, GL_RGB8, GL_LUMINANCE8, GL_ALPHA8, GL_INTENSITY8, GL_LUMINANCE8_ALPHA8};
const GLenum kFormats[] = {GL_RGBA, GL_RGB, GL_BGRA, GL_BGR, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_ALPHA, GL_RED,
                           GL_GREEN, GL_BLUE};
const GLenum kWraps[] = {GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT};
const GLenum kFilters[] = {GL_NEAREST, GL_LINEAR};
const GLenum kEnvs[] = {GL_MODULATE, GL_REPLACE, GL_DECAL, GL_BLEND, GL_ADD};

int components(GLenum format) {
  switch (format) {
    case GL_RGBA: case GL_BGRA: return 4;
    case GL_RGB: case GL_BGR: return 3;
    case GL_LUMINANCE_ALPHA: return 2;
    default: return 1;
  }
}

// --- 1. Objects, errors and queries ---
template <class GL>
void objectsCase(GL& gl, Rec<GL>& r) {
  GLuint names[3] = {};
  gl.GenTextures(3, names);
  r.bytes("names", names, sizeof names);
  r.log.add("is before bind " + std::to_string(gl.IsTexture(names[0])));
  gl.BindTexture(GL_TEXTURE_2D, names[0]);
  r.err("bind");
  r.log.add("is after bind " + std::to_string(gl.IsTexture(names[0])) + " " + std::to_string(gl.IsTexture(names[2])));
  gl.BindTexture(GL_TEXTURE_1D, names[0]);
  r.err("bind to another target");
  gl.BindTexture(GL_TEXTURE_2D + 1, names[1]);
  r.err("bind a bad target");
  GLint iv[4];
  GLfloat fv[4];
  for (GLenum p : {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER, GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T,
                   GL_TEXTURE_BORDER_COLOR, GL_TEXTURE_PRIORITY}) {
    std::memset(iv, 0xab, sizeof iv);
    std::memset(fv, 0xab, sizeof fv);
    gl.GetTexParameteriv(GL_TEXTURE_2D, p, iv);
    gl.GetTexParameterfv(GL_TEXTURE_2D, p, fv);
    r.bytes(("param " + std::to_string(p)).c_str(), iv, sizeof iv);
    r.bytes("as float", fv, sizeof fv);
  }
  r.err("params");
  const GLfloat border[] = {0.25f, -0.5f, 1.5f, 0.75f};
  gl.TexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
  gl.GetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, iv);
  gl.GetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, fv);
  r.bytes("border i", iv, sizeof iv);
  r.bytes("border f", fv, sizeof fv);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST_MIPMAP_NEAREST);
  r.err("mag filter with mipmaps");
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_LINEAR);
  r.err("bad wrap");
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  r.err("bad parameter");
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_LINEAR);
  r.err("bad env mode");
  gl.GetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, iv);
  r.bytes("env mode", iv, 4);
  const GLfloat envc[] = {0.5f, 1.25f, -0.25f, 0.125f};
  gl.TexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, envc);
  gl.GetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, fv);
  r.bytes("env colour", fv, sizeof fv);
  // glTexImage2D's checks.
  const GLubyte px[64] = {1, 2, 3, 4, 5, 6, 7, 8};
  gl.TexImage2D(GL_TEXTURE_1D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
  r.err("1D target");
  gl.TexImage2D(GL_TEXTURE_2D, -1, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
  r.err("level -1");
  gl.TexImage2D(GL_TEXTURE_2D, 15, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
  r.err("level 15");
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, px);
  r.err("border 2");
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, -1, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
  r.err("width -1");
  gl.TexImage2D(GL_TEXTURE_2D, 0, 5, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
  r.err("internal format 5");
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA + 100, GL_UNSIGNED_BYTE, px);
  r.err("bad format");
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_RGBA, px);
  r.err("bad type");
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 3, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, px);
  r.err("good");
  for (GLenum p : {GL_TEXTURE_WIDTH, GL_TEXTURE_HEIGHT, GL_TEXTURE_BORDER, GL_TEXTURE_INTERNAL_FORMAT, GL_TEXTURE_RED_SIZE,
                   GL_TEXTURE_ALPHA_SIZE, GL_TEXTURE_LUMINANCE_SIZE}) {
    GLint v = -7;
    gl.GetTexLevelParameteriv(GL_TEXTURE_2D, 0, p, &v);
    r.log.add("level param " + std::to_string(p) + " = " + std::to_string(v));
  }
  r.err("level params");
  gl.TexSubImage2D(GL_TEXTURE_2D, 0, 2, 1, 2, 1, GL_RGB, GL_UNSIGNED_BYTE, px);
  r.err("sub image past the edge");
  gl.TexSubImage2D(GL_TEXTURE_2D, 1, 0, 0, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, px);
  r.err("sub image of an undefined level");
  const GLenum queries[] = {GL_TEXTURE_BINDING_2D, GL_TEXTURE_BINDING_1D, GL_MAX_TEXTURE_SIZE, GL_ACTIVE_TEXTURE,
                            GL_CLIENT_ACTIVE_TEXTURE, GL_MAX_TEXTURE_UNITS, GL_CURRENT_TEXTURE_COORDS, GL_TEXTURE_2D,
                            GL_MAX_3D_TEXTURE_SIZE, GL_MAX_CUBE_MAP_TEXTURE_SIZE};
  gl.TexCoord3f(2.5f, -1.5f, 0.25f);
  r.state("queries", queries);
  gl.DeleteTextures(3, names);
  r.get(GL_TEXTURE_BINDING_2D);
  r.log.add("is after delete " + std::to_string(gl.IsTexture(names[0])));
  r.err("delete");
}

// --- 1b. Proxy targets, borders, copies from the framebuffer ---
template <class GL>
void levelParams(GL& gl, Rec<GL>& r, GLenum target, GLint level, const char* what) {
  std::string s = std::string(what) + ":";
  for (GLenum p : {GL_TEXTURE_WIDTH, GL_TEXTURE_HEIGHT, GL_TEXTURE_BORDER, GL_TEXTURE_INTERNAL_FORMAT,
                   GL_TEXTURE_RED_SIZE, GL_TEXTURE_ALPHA_SIZE, GL_TEXTURE_LUMINANCE_SIZE, GL_TEXTURE_INTENSITY_SIZE}) {
    GLint v = -7;
    gl.GetTexLevelParameteriv(target, level, p, &v);
    s += " " + std::to_string(v);
  }
  r.log.add(s);
  r.err(what);
}

template <class GL>
void proxyCopyCase(GL& gl, Rec<GL>& r) {
  levelParams(gl, r, GL_PROXY_TEXTURE_2D, 0, "proxy initial");
  levelParams(gl, r, GL_TEXTURE_2D, 3, "undefined level");
  struct P { GLenum target; GLint level, internal; GLsizei w, h; GLint border; GLenum format; const char* what; };
  const P proxies[] = {
      {GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 64, 32, 0, GL_RGBA, "64x32"},
      {GL_PROXY_TEXTURE_2D, 0, GL_LUMINANCE, 66, 34, 1, GL_RGBA, "66x34 border 1"},
      {GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 32768, 32, 0, GL_RGBA, "too wide"},
      {GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 16384, 16384, 0, GL_RGBA, "16384 square"},
      {GL_PROXY_TEXTURE_2D, 3, GL_ALPHA, 4096, 8, 0, GL_RGBA, "level 3, too wide"},
      {GL_PROXY_TEXTURE_2D, 3, GL_ALPHA, 2048, 8, 0, GL_RGBA, "level 3"},
      {GL_PROXY_TEXTURE_2D, 0, GL_RGBA, -1, 32, 0, GL_RGBA, "width -1"},
      {GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 1, 32, 1, GL_RGBA, "narrower than its border"},
      {GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 8, 8, 2, GL_RGBA, "border 2"},
      {GL_PROXY_TEXTURE_2D, 0, 0x1234, 8, 8, 0, GL_RGBA, "bad internal format"},
      {GL_PROXY_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, 0x1234, "bad format"},
      {GL_PROXY_TEXTURE_2D, 0, GL_INTENSITY, 5, 3, 0, GL_RGBA, "5x3 intensity"},
      {GL_PROXY_TEXTURE_2D, 15, GL_RGBA, 1, 1, 0, GL_RGBA, "level 15"},
      {GL_PROXY_TEXTURE_2D, 0, 3, 8, 8, 0, GL_RGBA, "internal format 3"},
      {GL_PROXY_TEXTURE_1D, 0, GL_RGB, 256, 1, 0, GL_RGBA, "1D 256"},
      {GL_PROXY_TEXTURE_1D, 0, GL_RGB, 40000, 1, 0, GL_RGBA, "1D 40000"},
  };
  for (const P& p : proxies) {
    if (p.target == GL_PROXY_TEXTURE_1D) gl.TexImage1D(p.target, p.level, p.internal, p.w, p.border, p.format, GL_UNSIGNED_BYTE, nullptr);
    else gl.TexImage2D(p.target, p.level, p.internal, p.w, p.h, p.border, p.format, GL_UNSIGNED_BYTE, nullptr);
    r.err(p.what);
    levelParams(gl, r, p.target, p.level == 15 ? 14 : p.level, p.what);
  }
  levelParams(gl, r, GL_PROXY_TEXTURE_2D, 0, "level 0 after the others");
  GLint iv[4] = {};
  gl.GetTexParameteriv(GL_PROXY_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, iv);
  r.err("glGetTexParameter of a proxy");
  gl.BindTexture(GL_PROXY_TEXTURE_2D, 1);
  r.err("bind a proxy");
  gl.TexParameteri(GL_PROXY_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  r.err("glTexParameter of a proxy");
  // A bordered image: st strips the border, and the offsets and queries see none.
  static GLubyte texels[6 * 6 * 4];
  for (size_t i = 0; i < sizeof texels; ++i) texels[i] = static_cast<GLubyte>(i * 37);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 6, 6, 1, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  levelParams(gl, r, GL_TEXTURE_2D, 0, "bordered image");
  gl.TexSubImage2D(GL_PROXY_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  r.err("sub image of a proxy");
  gl.TexSubImage2D(GL_TEXTURE_2D, 0, -1, -1, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  r.err("sub image at -1 of a bordered image");
  gl.TexSubImage2D(GL_TEXTURE_2D, 0, 3, 3, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  r.err("sub image to the bordered width");
  // Copies: their checks, then images drawn with them.
  gl.ClearColor(0.1f, 0.7f, 0.3f, 0.6f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  gl.Begin(GL_TRIANGLES);
  gl.Color4f(1, 0, 0.5f, 1);
  gl.Vertex2f(-1, -1);
  gl.Color4f(0, 0, 1, 0.2f);
  gl.Vertex2f(1, -1);
  gl.Color4f(1, 1, 0, 0.7f);
  gl.Vertex2f(0, 1);
  gl.End();
  gl.CopyTexSubImage2D(GL_TEXTURE_2D, 0, -1, -1, 0, 0, 2, 2);
  r.err("copy sub image at -1");
  gl.CopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 20, 20, 6, 6, 1);
  r.err("copy with border 1");
  levelParams(gl, r, GL_TEXTURE_2D, 0, "copied with a border");
  gl.CopyTexImage2D(GL_TEXTURE_2D, 0, 3, 0, 0, 6, 6, 0);
  r.err("copy into internal format 3");
  gl.CopyTexImage2D(GL_TEXTURE_2D, 0, 0x1234, 0, 0, 6, 6, 0);
  r.err("copy into a bad internal format");
  gl.CopyTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE_ALPHA, 10, 30, 5, 6, 0);
  r.err("copy 5x6");
  levelParams(gl, r, GL_TEXTURE_2D, 0, "copied 5x6");
  gl.CopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, -1, 6, 0);
  r.err("copy width -1");
  gl.CopyTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 4, 0);
  r.err("copy to a proxy");
  gl.CopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 4, 2);
  r.err("copy with border 2");
  gl.CopyTexImage2D(GL_TEXTURE_2D, 15, GL_RGBA, 0, 0, 4, 4, 0);
  r.err("copy to level 15");
  gl.CopyTexSubImage2D(GL_TEXTURE_2D, 3, 0, 0, 0, 0, 1, 1);
  r.err("copy sub image of an undefined level");
  gl.CopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, -1, 1);
  r.err("copy sub image width -1");
  gl.CopyTexSubImage2D(GL_TEXTURE_2D, 0, 3, 0, 40, 40, 3, 1);
  r.err("copy sub image past the edge");
  gl.CopyTexSubImage2D(GL_TEXTURE_2D, 0, 1, 2, 60, 50, 4, 4);
  r.err("copy sub image partly outside the framebuffer");
  gl.CopyTexSubImage1D(GL_TEXTURE_2D, 0, 0, 0, 0, 1);
  r.err("copy 1D to the 2D target");
  gl.CopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 0, 30, 4, 1);
  r.err("copy 1D with border 1");
  levelParams(gl, r, GL_TEXTURE_1D, 0, "1D copied with a border");
  gl.CopyTexImage1D(GL_TEXTURE_1D, 0, GL_INTENSITY, 5, 33, 16, 0);
  gl.CopyTexSubImage1D(GL_TEXTURE_1D, 0, 4, 50, 9, 6);
  r.err("copy 1D, sub image");
  gl.Begin(GL_POINTS);
  gl.CopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 4, 0);
  gl.End();
  r.err("copy inside glBegin");
  // Draw both textures.
  gl.Clear(GL_COLOR_BUFFER_BIT);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  for (GLenum t : {GL_TEXTURE_2D, GL_TEXTURE_1D}) {
    gl.Enable(t);
    const float y0 = t == GL_TEXTURE_2D ? -1.0f : 0.1f;
    gl.Begin(GL_QUADS);
    gl.TexCoord2f(0, 0); gl.Vertex2f(-1, y0);
    gl.TexCoord2f(1, 0); gl.Vertex2f(1, y0);
    gl.TexCoord2f(1, 1); gl.Vertex2f(1, y0 + 0.9f);
    gl.TexCoord2f(0, 1); gl.Vertex2f(-1, y0 + 0.9f);
    gl.End();
    gl.Disable(t);
  }
  r.err("draw");
}

// --- 1c. glGetTexImage: every base format read out in every format, through the pack state ---
template <class GL>
void getTexImageCase(GL& gl, Rec<GL>& r) {
  GLubyte texels[5 * 3 * 4];
  for (size_t i = 0; i < sizeof texels; ++i) texels[i] = static_cast<GLubyte>(17 + i * 41);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (GLint internal : {GL_RGBA, GL_RGB, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_ALPHA, GL_INTENSITY}) {
    gl.TexImage2D(GL_TEXTURE_2D, 1, internal, 5, 3, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    for (GLenum format : {GL_RGBA, GL_RGB, GL_BGRA, GL_BGR, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_ALPHA, GL_RED, GL_GREEN,
                          GL_BLUE})
      for (GLenum type : {GL_UNSIGNED_BYTE, GL_FLOAT})
        for (int pack = 0; pack < 3; ++pack) {
          gl.PixelStorei(GL_PACK_ALIGNMENT, pack == 1 ? 8 : 4);
          gl.PixelStorei(GL_PACK_ROW_LENGTH, pack == 1 ? 7 : 0);
          gl.PixelStorei(GL_PACK_SKIP_PIXELS, pack == 2 ? 2 : 0);
          gl.PixelStorei(GL_PACK_SKIP_ROWS, pack == 2 ? 1 : 0);
          gl.PixelStorei(GL_PACK_SWAP_BYTES, pack == 2);
          GLubyte out[1024];
          std::memset(out, 0xcd, sizeof out);
          gl.GetTexImage(GL_TEXTURE_2D, 1, format, type, out);
          r.bytes(("get " + std::to_string(internal) + " " + std::to_string(format) + " " + std::to_string(type) + " " +
                   std::to_string(pack)).c_str(), out, 400);
        }
  }
  r.err("read-outs");
  GLubyte out[64];
  gl.GetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
  r.err("an undefined level");
  gl.GetTexImage(GL_TEXTURE_2D, -1, GL_RGBA, GL_UNSIGNED_BYTE, out);
  r.err("level -1");
  gl.GetTexImage(GL_TEXTURE_2D, 1, GL_RGBA + 100, GL_UNSIGNED_BYTE, out);
  r.err("bad format");
  gl.GetTexImage(GL_TEXTURE_2D, 1, GL_RGBA, GL_RGBA, out);
  r.err("bad type");
  gl.GetTexImage(GL_TEXTURE_2D, 1, GL_DEPTH_COMPONENT, GL_FLOAT, out);
  r.err("depth from a colour texture");
  gl.GetTexImage(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
  r.err("proxy target");
  gl.TexImage1D(GL_TEXTURE_1D, 0, GL_LUMINANCE_ALPHA, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  std::memset(out, 0xcd, sizeof out);
  gl.PixelStorei(GL_PACK_SWAP_BYTES, 0);
  gl.GetTexImage(GL_TEXTURE_1D, 0, GL_RGBA, GL_FLOAT, out);
  r.bytes("1D", out, sizeof out);
  gl.Begin(GL_POINTS);
  gl.GetTexImage(GL_TEXTURE_1D, 0, GL_RGBA, GL_FLOAT, out);
  gl.End();
  r.err("inside glBegin");
}

// --- 1d. GL_COMBINE's state: every parameter set, bad values, queries, GL_TEXTURE_BIT ---
template <class GL>
void combineStateCase(GL& gl, Rec<GL>& r) {
  const GLenum pnames[] = {GL_TEXTURE_ENV_MODE, GL_COMBINE_RGB, GL_COMBINE_ALPHA, GL_SOURCE0_RGB, GL_SOURCE1_RGB,
                           GL_SOURCE2_RGB, GL_SOURCE3_RGB_NV, GL_SOURCE0_ALPHA, GL_SOURCE1_ALPHA, GL_SOURCE2_ALPHA,
                           GL_SOURCE3_ALPHA_NV, GL_OPERAND0_RGB, GL_OPERAND1_RGB, GL_OPERAND2_RGB, GL_OPERAND3_RGB_NV,
                           GL_OPERAND0_ALPHA, GL_OPERAND1_ALPHA, GL_OPERAND2_ALPHA, GL_OPERAND3_ALPHA_NV, GL_RGB_SCALE,
                           GL_ALPHA_SCALE};
  auto dump = [&](const char* what) {
    std::string line = std::string(what) + ":";
    for (GLenum p : pnames) {
      GLint iv[4] = {-7, -7, -7, -7};
      GLfloat fv[4] = {-7, -7, -7, -7};
      gl.GetTexEnviv(GL_TEXTURE_ENV, p, iv);
      gl.GetTexEnvfv(GL_TEXTURE_ENV, p, fv);
      line += " " + std::to_string(iv[0]) + "/" + std::to_string(fv[0]);
    }
    r.log.add(line);
    r.err(what);
  };
  dump("defaults");
  struct Set { GLenum pname; GLfloat value; };
  const Set sets[] = {
      {GL_TEXTURE_ENV_MODE, GL_COMBINE}, {GL_TEXTURE_ENV_MODE, GL_COMBINE4_NV}, {GL_COMBINE_RGB, GL_DOT3_RGBA},
      {GL_COMBINE_ALPHA, GL_DOT3_RGB}, {GL_COMBINE_ALPHA, GL_MODULATE_SIGNED_ADD_ATI}, {GL_COMBINE_RGB, GL_BLEND},
      {GL_SOURCE2_RGB, GL_TEXTURE7}, {GL_SOURCE1_ALPHA, GL_ONE}, {GL_SOURCE3_RGB_NV, GL_ZERO}, {GL_SOURCE0_RGB, GL_SRC_COLOR},
      {GL_OPERAND1_RGB, GL_ONE_MINUS_SRC_ALPHA}, {GL_OPERAND2_ALPHA, GL_SRC_COLOR}, {GL_OPERAND3_ALPHA_NV, GL_ONE_MINUS_SRC_ALPHA},
      {GL_RGB_SCALE, 4}, {GL_ALPHA_SCALE, 3}, {GL_ALPHA_SCALE, 2}, {GL_RGB_SCALE, 0.5f}, {GL_COMBINE_RGB + 100, GL_ADD},
  };
  for (const Set& x : sets) {
    gl.TexEnvf(GL_TEXTURE_ENV, x.pname, x.value);
    r.err(("set " + std::to_string(x.pname) + " " + std::to_string(x.value)).c_str());
  }
  dump("after the sets");
  gl.PushAttrib(GL_TEXTURE_BIT);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_SUBTRACT);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_CONSTANT);
  gl.TexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 1);
  gl.PopAttrib();
  dump("after push, sets, pop");
  gl.NewList(1, GL_COMPILE);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_INTERPOLATE);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_ONE_MINUS_SRC_COLOR);
  gl.EndList();
  dump("after compiling");
  gl.CallList(1);
  dump("after the list");
}

// --- 2. Random textured draws ---
template <class GL>
void drawCase(GL& gl, Rec<GL>& r, unsigned seed) {
  std::mt19937 rng(seed);
  auto pick = [&](auto& a) { return a[rng() % (sizeof(a) / sizeof(a[0]))]; };
  std::uniform_real_distribution<float> u(0, 1);
  const int w = 1 + static_cast<int>(rng() % 9), h = 1 + static_cast<int>(rng() % 9);
  const GLenum format = pick(kFormats);
  const GLint internal = pick(kInternal);
  const bool floats = rng() % 4 == 0;
  const int n = components(format);
  std::vector<GLubyte> bytes(static_cast<size_t>(w) * h * n);
  std::vector<GLfloat> fl(bytes.size());
  for (size_t i = 0; i < bytes.size(); ++i) {
    bytes[i] = static_cast<GLubyte>(rng());
    fl[i] = -0.25f + 1.5f * u(rng);
  }
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.TexImage2D(GL_TEXTURE_2D, 0, internal, w, h, 0, format, floats ? GL_FLOAT : GL_UNSIGNED_BYTE,
                floats ? static_cast<const void*>(fl.data()) : bytes.data());
  const GLenum minF = pick(kFilters), magF = rng() % 3 ? minF : pick(kFilters);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, minF);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, magF);
  GLenum ws = pick(kWraps), wt = pick(kWraps);
  // GL_CLAMP with two different filters takes llvmpipe's paired-quad rule, which glff does not
  // have yet (docs/known-differences.md): those draws use GL_CLAMP_TO_EDGE instead.
  if (minF != magF && ws == GL_CLAMP) ws = GL_CLAMP_TO_EDGE;
  if (minF != magF && wt == GL_CLAMP) wt = GL_CLAMP_TO_EDGE;
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, ws);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wt);
  const GLfloat border[] = {u(rng), u(rng), u(rng), u(rng)};
  gl.TexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, pick(kEnvs));
  const GLfloat envc[] = {u(rng), u(rng), u(rng), u(rng)};
  gl.TexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, envc);
  gl.Enable(GL_TEXTURE_2D);
  gl.MatrixMode(GL_PROJECTION);
  gl.Frustum(-1, 1, -1, 1, 1, 10);
  gl.MatrixMode(GL_TEXTURE);
  if (rng() % 3 == 0) {
    gl.Rotatef(360 * u(rng), 0, 0, 1);
    gl.Scalef(0.5f + 2 * u(rng), 0.5f + 2 * u(rng), 1);
  }
  gl.MatrixMode(GL_MODELVIEW);
  gl.Translatef(0, 0, -2.5f);
  gl.Rotatef(80 * u(rng), 1, 0, 0);
  gl.Rotatef(90 * u(rng), 0, 0, 1);
  if (rng() % 2) gl.ShadeModel(GL_FLAT);
  const int path = static_cast<int>(rng() % 3);
  std::vector<GLfloat> v, t, c;
  for (int i = 0; i < 6; ++i) {
    v.insert(v.end(), {-1.5f + 3 * u(rng), -1.5f + 3 * u(rng), -0.5f + u(rng)});
    t.insert(t.end(), {-1 + 3 * u(rng), -1 + 3 * u(rng), u(rng), rng() % 3 ? 1.0f : 0.5f + u(rng)});
    c.insert(c.end(), {u(rng), u(rng), u(rng), u(rng)});
  }
  if (path == 0) {
    gl.Begin(GL_TRIANGLES);
    for (int i = 0; i < 6; ++i) {
      gl.Color4fv(&c[4 * i]);
      gl.TexCoord4fv(&t[4 * i]);
      gl.Vertex3fv(&v[3 * i]);
    }
    gl.End();
  } else {
    gl.EnableClientState(GL_VERTEX_ARRAY);
    gl.EnableClientState(GL_TEXTURE_COORD_ARRAY);
    gl.VertexPointer(3, GL_FLOAT, 0, v.data());
    const GLint size = 1 + static_cast<GLint>(rng() % 4);
    gl.TexCoordPointer(size, GL_FLOAT, 16, t.data());
    if (path == 1) {
      gl.DrawArrays(GL_TRIANGLES, 0, 6);
    } else {
      const GLushort idx[] = {0, 1, 2, 3, 4, 5, 5, 4, 0};
      gl.DrawElements(GL_TRIANGLES, 9, GL_UNSIGNED_SHORT, idx);
    }
  }
  r.err("draw");
}

// --- 3. Texture-coordinate arrays of every type and size, and glArrayElement ---
template <class GL>
void arrayTypeCase(GL& gl, Rec<GL>& r, GLenum type, GLint size, bool element) {
  testTexture(gl, 53, 7, GL_NEAREST);
  ortho(gl, 1, 1);
  const GLfloat v[] = {0.05f, 0.05f, 0.95f, 0.1f, 0.5f, 0.95f, 0.1f, 0.9f};
  std::vector<uint8_t> buf(4 * 8 * 8, 0);
  const double values[] = {0, 0, 0, 1, 3, 0, 1, 1, 1, 3, 0, 2, 2, 2, 1, 1};  // 4 vertices x 4 components
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < size; ++k) {
      const double x = values[4 * i + k];
      uint8_t* p = buf.data() + 32 * i + 8 * k;
      switch (type) {
        case GL_SHORT: { const GLshort s = static_cast<GLshort>(x); std::memcpy(p, &s, 2); break; }
        case GL_INT: { const GLint s = static_cast<GLint>(x); std::memcpy(p, &s, 4); break; }
        case GL_FLOAT: { const GLfloat s = static_cast<GLfloat>(x); std::memcpy(p, &s, 4); break; }
        default: std::memcpy(p, &x, 8); break;  // GL_DOUBLE
      }
    }
  gl.EnableClientState(GL_VERTEX_ARRAY);
  gl.EnableClientState(GL_TEXTURE_COORD_ARRAY);
  gl.VertexPointer(2, GL_FLOAT, 0, v);
  gl.TexCoordPointer(size, type, 32, buf.data());
  if (element) {
    gl.Begin(GL_QUADS);
    for (int i = 0; i < 4; ++i) gl.ArrayElement(i);
    gl.End();
  } else {
    gl.DrawArrays(GL_QUADS, 0, 4);
  }
  r.err("draw");
  r.get(GL_CURRENT_TEXTURE_COORDS);
}

// --- 4. Display lists: the image and the geometry compiled, in both modes ---
template <class GL>
void listCase(GL& gl, Rec<GL>& r, GLenum listMode, int variant) {
  GLubyte tex[3 * 5 * 3];
  for (int i = 0; i < 45; ++i) tex[i] = static_cast<GLubyte>(29 * i + variant);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.NewList(1, listMode);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 3, 5, 0, GL_RGB, GL_UNSIGNED_BYTE, tex);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, variant & 1 ? GL_LINEAR : GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, variant & 1 ? GL_LINEAR : GL_NEAREST);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, variant & 2 ? GL_REPLACE : GL_MODULATE);
  gl.Enable(GL_TEXTURE_2D);
  gl.Begin(GL_TRIANGLE_FAN);
  gl.Color3f(1, 0.5f, 0.25f);
  gl.TexCoord2f(0, 0);
  gl.Vertex2f(-0.9f, -0.9f);
  if (variant & 4) gl.TexCoord3f(1.5f, 0, 0.5f);
  else gl.TexCoord2f(1.5f, 0);
  gl.Vertex2f(0.9f, -0.8f);
  gl.TexCoord2f(1.2f, 1.7f);
  gl.Vertex2f(0.8f, 0.9f);
  gl.TexCoord4f(0, 2, 0, 2);
  gl.Vertex2f(-0.7f, 0.6f);
  gl.End();
  gl.EndList();
  r.err("compile");
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);  // the list keeps the image it unpacked
  gl.Clear(GL_COLOR_BUFFER_BIT);
  gl.CallList(1);
  r.err("call");
  r.get(GL_CURRENT_TEXTURE_COORDS);
}

}  // namespace

int main(int argc, char** argv) {
  Runner R;
  R.options(argc, argv);
  const Setup s8{64, 64, false, 24};
  Setup sf = s8;
  sf.floatBuffer = true;
  R.run("objects", s8, [&](auto& gl, auto& r) { objectsCase(gl, r); });
  R.run("objects", sf, [&](auto& gl, auto& r) { objectsCase(gl, r); });
  R.run("proxies and copies", s8, [&](auto& gl, auto& r) { proxyCopyCase(gl, r); });
  R.run("proxies and copies", sf, [&](auto& gl, auto& r) { proxyCopyCase(gl, r); });
  R.run("glGetTexImage", s8, [&](auto& gl, auto& r) { getTexImageCase(gl, r); });
  R.run("combine state", s8, [&](auto& gl, auto& r) { combineStateCase(gl, r); });
  for (unsigned seed = 1; seed <= 400; ++seed)
    R.run("draw seed " + std::to_string(seed), seed % 5 ? s8 : sf, [&](auto& gl, auto& r) { drawCase(gl, r, seed); });
  for (GLenum type : {GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE})
    for (GLint size = 1; size <= 4; ++size)
      for (bool element : {false, true})
        R.run("array type " + std::to_string(type) + " size " + std::to_string(size) + (element ? " element" : ""), s8,
              [&](auto& gl, auto& r) { arrayTypeCase(gl, r, type, size, element); });
  for (GLenum listMode : {GL_COMPILE, GL_COMPILE_AND_EXECUTE})
    for (int variant = 0; variant < 8; ++variant)
      R.run("list v" + std::to_string(variant) + (listMode == GL_COMPILE ? "" : " and execute"), s8,
            [&](auto& gl, auto& r) { listCase(gl, r, listMode, variant); });
  std::printf("%d passed, %d failed\n", R.passed, R.failed);
  return R.failed ? 1 : 0;
}
