#include "random_scene.h"

#include <cstdio>
#include <random>
#include <sstream>

namespace glff::conformance {

namespace {

class Gen {
 public:
  explicit Gen(uint32_t seed) : rng_(seed) {}
  double u(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  int i(int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng_); }
  bool coin(double p = 0.5) { return u(0, 1) < p; }
  // Short decimal spellings: what a person would type, and exact to re-read.
  std::string f(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.3f", v);
    return b;
  }
  std::string vec(int n, double a, double b) {
    std::string s = "{";
    for (int k = 0; k < n; ++k) s += (k ? ", " : "") + f(u(a, b));
    return s + "}";
  }

 private:
  std::mt19937 rng_;
};

}  // namespace

std::string randomScene(uint32_t seed) {
  Gen g(seed);
  std::ostringstream s;
  s << "// @title \"random scene " << seed << "\"\n// @tags random\n";
  s << "// @size " << g.i(48, 96) << " " << g.i(48, 96) << "\n";
  s << "glClearColor(" << g.f(g.u(0, 0.3)) << ", " << g.f(g.u(0, 0.3)) << ", " << g.f(g.u(0, 0.3)) << ", 1.0);\n";
  s << "glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);\n";
  if (g.coin(0.8)) s << "glEnable(GL_DEPTH_TEST);\n";
  s << "glMatrixMode(GL_PROJECTION);\n";
  if (g.coin(0.7)) s << "gluPerspective(" << g.f(g.u(25, 70)) << ", " << g.f(g.u(0.7, 1.4)) << ", 1.0, 20.0);\n";
  else s << "glOrtho(-2.5, 2.5, -2.5, 2.5, -10.0, 10.0);\n";
  s << "glMatrixMode(GL_MODELVIEW);\n";
  s << "gluLookAt(" << g.f(g.u(-2, 2)) << ", " << g.f(g.u(-2, 2)) << ", " << g.f(g.u(4, 6))
    << ", 0, 0, 0, 0, 1, 0);\n";
  if (g.coin(0.8)) s << "glEnable(GL_LIGHTING);\n";
  if (g.coin(0.3)) s << "glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);\n";
  if (g.coin(0.3)) s << "glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);\n";
  if (g.coin(0.3)) s << "glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);\n";
  if (g.coin(0.3)) s << "GLfloat lma[] = " << g.vec(4, 0, 0.5) << ";\nglLightModelfv(GL_LIGHT_MODEL_AMBIENT, lma);\n";
  const int lights = g.i(1, 4);
  for (int l = 0; l < lights; ++l) {
    const int n = g.i(0, 7);
    s << "GLfloat lp" << l << "[] = {" << g.f(g.u(-3, 3)) << ", " << g.f(g.u(-3, 3)) << ", " << g.f(g.u(-1, 4))
      << ", " << (g.coin() ? "1.0" : "0.0") << "};\n";
    s << "glLightfv(GL_LIGHT" << n << ", GL_POSITION, lp" << l << ");\n";
    for (const char* p : {"GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR"})
      if (g.coin(0.6)) s << "glLightfv(GL_LIGHT" << n << ", " << p << ", (GLfloat[])" << g.vec(4, 0, 1) << ");\n";
    if (g.coin(0.3)) {
      s << "glLightfv(GL_LIGHT" << n << ", GL_SPOT_DIRECTION, (GLfloat[])" << g.vec(3, -1, 1) << ");\n";
      s << "glLightf(GL_LIGHT" << n << ", GL_SPOT_CUTOFF, " << g.f(g.u(5, 90)) << ");\n";
      s << "glLightf(GL_LIGHT" << n << ", GL_SPOT_EXPONENT, " << g.f(g.u(0, 128)) << ");\n";
    }
    if (g.coin(0.3)) {
      s << "glLightf(GL_LIGHT" << n << ", GL_CONSTANT_ATTENUATION, " << g.f(g.u(0.1, 2)) << ");\n";
      s << "glLightf(GL_LIGHT" << n << ", GL_LINEAR_ATTENUATION, " << g.f(g.u(0, 1)) << ");\n";
      s << "glLightf(GL_LIGHT" << n << ", GL_QUADRATIC_ATTENUATION, " << g.f(g.u(0, 0.5)) << ");\n";
    }
    s << "glEnable(GL_LIGHT" << n << ");\n";
  }
  const char* faces[] = {"GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK"};
  for (const char* p : {"GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION"})
    if (g.coin(0.5)) s << "glMaterialfv(" << faces[g.i(0, 2)] << ", " << p << ", (GLfloat[])" << g.vec(4, 0, 1) << ");\n";
  if (g.coin(0.7)) s << "glMaterialf(" << faces[g.i(0, 2)] << ", GL_SHININESS, " << g.f(g.coin(0.2) ? 0.0 : g.u(0, 128)) << ");\n";
  if (g.coin(0.3)) {
    const char* modes[] = {"GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION", "GL_AMBIENT_AND_DIFFUSE"};
    s << "glColorMaterial(" << faces[g.i(0, 2)] << ", " << modes[g.i(0, 4)] << ");\nglEnable(GL_COLOR_MATERIAL);\n";
  }
  if (g.coin(0.3)) s << "glShadeModel(GL_FLAT);\n";
  if (g.coin(0.3)) s << "glEnable(GL_NORMALIZE);\n";
  if (g.coin(0.2)) s << "glEnable(GL_RESCALE_NORMAL);\n";
  if (g.coin(0.3)) {
    s << "glEnable(GL_CULL_FACE);\nglCullFace(" << faces[g.i(0, 2)] << ");\n";
    if (g.coin()) s << "glFrontFace(GL_CW);\n";
  }
  if (g.coin(0.2)) {
    const char* funcs[] = {"GL_LEQUAL", "GL_GREATER", "GL_ALWAYS", "GL_NOTEQUAL"};
    s << "glDepthFunc(" << funcs[g.i(0, 3)] << ");\n";
  }
  s << "glRotatef(" << g.f(g.u(-180, 180)) << ", " << g.f(g.u(-1, 1)) << ", " << g.f(g.u(-1, 1)) << ", "
    << g.f(g.u(-1, 1)) << ");\n";
  if (g.coin(0.4)) s << "glScalef(" << g.f(g.u(0.5, 1.5)) << ", " << g.f(g.u(0.5, 1.5)) << ", " << g.f(g.u(0.5, 1.5)) << ");\n";
  s << "glColor4f(" << g.f(g.u(0, 1)) << ", " << g.f(g.u(0, 1)) << ", " << g.f(g.u(0, 1)) << ", 1.0);\n";
  switch (g.i(0, 5)) {
    case 0: s << "glutSolidSphere(" << g.f(g.u(0.8, 1.6)) << ", " << g.i(6, 30) << ", " << g.i(4, 20) << ");\n"; break;
    case 1: s << "glutSolidTorus(" << g.f(g.u(0.2, 0.5)) << ", " << g.f(g.u(0.8, 1.3)) << ", " << g.i(6, 20) << ", " << g.i(8, 30) << ");\n"; break;
    case 2: s << "glutSolidTeapot(" << g.f(g.u(0.7, 1.3)) << ");\n"; break;
    case 3: s << "glutSolidCube(" << g.f(g.u(1, 2)) << ");\n"; break;
    default: {
      const char* modes[] = {"GL_TRIANGLES", "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON"};
      const char* mode = modes[g.i(0, 5)];
      const int n = g.i(3, 16);
      s << "glBegin(" << mode << ");\n";
      for (int v = 0; v < n; ++v) {
        if (g.coin(0.5)) s << "glColor3f(" << g.f(g.u(0, 1)) << ", " << g.f(g.u(0, 1)) << ", " << g.f(g.u(0, 1)) << ");\n";
        s << "glNormal3f(" << g.f(g.u(-1, 1)) << ", " << g.f(g.u(-1, 1)) << ", " << g.f(g.u(0, 1)) << ");\n";
        s << "glVertex3f(" << g.f(g.u(-2.5, 2.5)) << ", " << g.f(g.u(-2.5, 2.5)) << ", " << g.f(g.u(-2, 2)) << ");\n";
      }
      s << "glEnd();\n";
    }
  }
  return s.str();
}

}  // namespace glff::conformance
