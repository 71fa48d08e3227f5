// Cases run the same GL calls through Mesa's OSMesa (llvmpipe) and through glff::Context in one
// process, and compare what they observed: error codes, query results, read-back bytes, and the
// images (RGBA8 or float). Shared by the *_osmesa_check programs.
#pragma once

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <glff/context.h>

namespace glff::conformance {

struct MesaGL {
#define GLFF_ENTRY(ret, name, params, args) \
  ret name params { return ::gl##name args; }
#include <glff/gl_entry_points.def>
#undef GLFF_ENTRY
};

struct Setup {
  int w = 64, h = 64;
  bool floatBuffer = false;
  int depthBits = 24;
};

// What a case observed, in order: error codes, query results, read-back bytes; then the image.
struct Log {
  std::vector<std::string> lines;
  std::vector<uint8_t> image;
  void add(const std::string& s) { lines.push_back(s); }
};

template <class GL>
struct Rec {
  GL& gl;
  Log& log;
  void err(const char* what) {
    char b[160];
    std::snprintf(b, sizeof b, "%s: err 0x%x", what, gl.GetError());
    log.add(b);
  }
  // All four glGet forms; the arrays are pre-filled so unwritten entries compare too.
  void get(GLenum pname) {
    GLboolean bv[16];
    GLint iv[16];
    GLfloat fv[16];
    GLdouble dv[16];
    std::memset(bv, 0xab, sizeof bv);
    std::memset(iv, 0xab, sizeof iv);
    std::memset(fv, 0xab, sizeof fv);
    std::memset(dv, 0xab, sizeof dv);
    gl.GetBooleanv(pname, bv);
    const GLenum e1 = gl.GetError();
    gl.GetIntegerv(pname, iv);
    const GLenum e2 = gl.GetError();
    gl.GetFloatv(pname, fv);
    const GLenum e3 = gl.GetError();
    gl.GetDoublev(pname, dv);
    const GLenum e4 = gl.GetError();
    std::string s = "get 0x" + hex(pname) + " errs " + hex(e1) + hex(e2) + hex(e3) + hex(e4) + " b";
    for (int i = 0; i < 16; ++i) s += " " + hex(bv[i]);
    s += " i";
    for (int i = 0; i < 16; ++i) s += " " + hex(static_cast<uint32_t>(iv[i]));
    s += " f";
    for (int i = 0; i < 16; ++i) {
      uint32_t u;
      std::memcpy(&u, &fv[i], 4);
      s += " " + hex(u);
    }
    s += " d";
    for (int i = 0; i < 16; ++i) {
      uint64_t u;
      std::memcpy(&u, &dv[i], 8);
      s += " " + hex(u);
    }
    log.add(s);
  }
  // The error after `what`, then every glGet form of each pname.
  template <size_t N>
  void state(const char* what, const GLenum (&pnames)[N]) {
    err(what);
    for (GLenum e : pnames) get(e);
  }
  void bytes(const char* what, const void* p, size_t n) {
    std::string s = std::string(what) + ":";
    const uint8_t* b = static_cast<const uint8_t*>(p);
    for (size_t i = 0; i < n; ++i) {
      char t[4];
      std::snprintf(t, sizeof t, "%02x", b[i]);
      s += t;
    }
    log.add(s);
  }
  static std::string hex(uint64_t v) {
    char b[24];
    std::snprintf(b, sizeof b, "%llx", static_cast<unsigned long long>(v));
    return b;
  }
};

// Runs a case templated on the backend with both and compares.
struct Runner {
  int passed = 0, failed = 0;
  bool verbose = false;
  int every = 1, index = 0;  // run only every `every`-th case (the sanitizer build's sample)

  // The programs' common options: -v prints every case, --every K runs every K-th.
  void options(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
      if (!std::strcmp(argv[i], "-v")) verbose = true;
      if (!std::strcmp(argv[i], "--every") && i + 1 < argc) every = std::max(1, std::atoi(argv[++i]));
    }
  }

  template <class F>
  void run(const std::string& name, const Setup& s, F body) {
    if (index++ % every != 0) return;
    Log mesa, glff;
    {
      OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, s.depthBits, 0, 0, nullptr);
      const size_t bytes = static_cast<size_t>(s.w) * s.h * 4 * (s.floatBuffer ? 4 : 1);
      std::vector<uint8_t> buf(bytes, 0);
      OSMesaMakeCurrent(ctx, buf.data(), s.floatBuffer ? GL_FLOAT : GL_UNSIGNED_BYTE, s.w, s.h);
      MesaGL gl;
      Rec<MesaGL> r{gl, mesa};
      body(gl, r);
      glFinish();
      mesa.image = buf;
      OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
      OSMesaDestroyContext(ctx);
    }
    {
      glff::ContextConfig cfg;
      cfg.depthBits = s.depthBits;
      glff::Context gl(cfg);
      gl.setFramebuffer(s.w, s.h, s.floatBuffer ? glff::ColorStorage::Float : glff::ColorStorage::Unorm8);
      Rec<glff::Context> r{gl, glff};
      body(gl, r);
      gl.Finish();
      glff.image.resize(static_cast<size_t>(s.w) * s.h * 4 * (s.floatBuffer ? 4 : 1));
      if (s.floatBuffer) gl.readRGBAFloat(reinterpret_cast<float*>(glff.image.data()), true);
      else gl.readRGBA8(glff.image.data(), true);
    }
    std::string why;
    const size_t n = std::min(mesa.lines.size(), glff.lines.size());
    for (size_t i = 0; i < n && why.empty(); ++i)
      if (mesa.lines[i] != glff.lines[i]) {
        const std::string& a = mesa.lines[i];
        const std::string& b = glff.lines[i];
        size_t k = 0;
        while (k < a.size() && k < b.size() && a[k] == b[k]) ++k;
        const size_t from = k > 120 ? k - 120 : 0;
        why = "line " + std::to_string(i) + " at char " + std::to_string(k) + "\n    mesa: " + a.substr(0, 60) + " ... " +
              a.substr(from, 240) + "\n    glff: " + b.substr(0, 60) + " ... " + b.substr(from, 240);
      }
    if (why.empty() && mesa.lines.size() != glff.lines.size()) why = "different number of observations";
    if (why.empty() && mesa.image != glff.image) {
      size_t diff = 0, first = SIZE_MAX;
      for (size_t i = 0; i < mesa.image.size(); ++i)
        if (mesa.image[i] != glff.image[i]) {
          ++diff;
          if (first == SIZE_MAX) first = i;
        }
      const size_t px = first / (s.floatBuffer ? 16 : 4);
      why = "image: " + std::to_string(diff) + " bytes differ, first at pixel (" + std::to_string(px % s.w) + ", " +
            std::to_string(px / s.w) + ")";
    }
    const std::string label = name + (s.floatBuffer ? " [float]" : " [rgba8]") +
                              (s.depthBits != 24 ? " [z" + std::to_string(s.depthBits) + "]" : "");
    if (why.empty()) {
      ++passed;
      if (verbose) std::printf("ok   %s\n", label.c_str());
    } else {
      ++failed;
      std::printf("FAIL %s: %s\n", label.c_str(), why.c_str());
    }
  }
};

// A 4x4 RGBA texture of texel bytes (mul * i + add) mod 256, with `filter` both ways, enabled.
template <class GL>
void testTexture(GL& gl, int mul, int add, GLenum filter) {
  GLubyte tex[4 * 4 * 4];
  for (int i = 0; i < 64; ++i) tex[i] = static_cast<GLubyte>(mul * i + add);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
  gl.Enable(GL_TEXTURE_2D);
}

template <class GL>
void ortho(GL& gl, double w, double h) {
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  gl.Ortho(0, w, 0, h, -1, 1);
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
}

}  // namespace glff::conformance
