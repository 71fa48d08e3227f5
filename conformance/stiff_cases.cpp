#include "stiff_cases.h"

#include <cmath>
#include <cstdio>
#include <random>

namespace glff::conformance {

namespace {

ExactVertex vertex(std::array<double, 4> position, std::array<double, 3> normal, std::array<double, 4> color) {
  ExactVertex v;
  v.position = position;
  v.normal = normal;
  v.color = color;
  return v;
}

template <class GL>
void drawPoints(GL& gl, const std::vector<ExactVertex>& vs) {
  const int n = static_cast<int>(vs.size());
  gl.ShadeModel(GL_FLAT);
  for (int k = 0; k < n; ++k) {
    // clip = (tx, 0, 0, w): every eye position lands on pixel k of a one-row buffer.
    GLdouble p[16] = {0};
    p[12] = (2.0 * (k + 0.5) / n) - 1.0;
    p[15] = 1.0;
    gl.MatrixMode(GL_PROJECTION);
    gl.LoadMatrixd(p);
    gl.MatrixMode(GL_MODELVIEW);
    const ExactVertex& v = vs[k];
    gl.Color4d(v.color[0], v.color[1], v.color[2], v.color[3]);
    gl.Begin(GL_POINTS);
    gl.Normal3d(v.normal[0], v.normal[1], v.normal[2]);
    gl.Vertex4d(v.position[0], v.position[1], v.position[2], v.position[3]);
    gl.End();
  }
}

// The same GL calls as a setup for each backend.
#define BOTH(...) [](MesaGL& gl) { __VA_ARGS__; }, [](glff::Context& gl) { __VA_ARGS__; }

std::vector<ExactVertex> fan(int n, const std::function<ExactVertex(int)>& f) {
  std::vector<ExactVertex> v;
  for (int i = 0; i < n; ++i) v.push_back(f(i));
  return v;
}

std::vector<StiffCase> namedCases() {
  std::vector<StiffCase> c;
  // n.h -> 1 with shininess 128: normals tilted by 10^-k radians from the half vector.
  c.push_back({"shininess 128, n.h -> 1",
               BOTH({
                 const GLfloat ks[] = {1, 1, 1, 1}, dir[] = {0, 0, 1, 0};
                 gl.Enable(GL_LIGHTING);
                 gl.Enable(GL_LIGHT0);
                 gl.Lightfv(GL_LIGHT0, GL_POSITION, dir);
                 gl.Materialfv(GL_FRONT, GL_SPECULAR, ks);
                 gl.Materialf(GL_FRONT, GL_SHININESS, 128);
               }),
               fan(16, [](int i) {
                 const double a = std::pow(10.0, -i / 2.0);
                 return vertex({0, 0, 0, 1}, {std::sin(a), 0, std::cos(a)}, {1, 1, 1, 1});
               })});
  c.push_back({"grazing light (n.l = 1e-7 .. 1e-1)",
               BOTH({
                 gl.Enable(GL_LIGHTING);
                 gl.Enable(GL_LIGHT0);
                 const GLfloat dir[] = {1, 0, 0, 0};
                 gl.Lightfv(GL_LIGHT0, GL_POSITION, dir);
               }),
               fan(14, [](int i) {
                 const double e = std::pow(10.0, -7.0 + i / 2.0) * (i % 2 ? -1 : 1);
                 return vertex({0, 0, 0, 1}, {e, 0, 1}, {1, 1, 1, 1});
               })});
  for (double len : {1e-18, 1e18}) {
    char name[64];
    std::snprintf(name, sizeof name, "normals of length %g, GL_NORMALIZE", len);
    c.push_back({name,
                 BOTH({
                   gl.Enable(GL_LIGHTING);
                   gl.Enable(GL_LIGHT0);
                   gl.Enable(GL_NORMALIZE);
                   const GLfloat p[] = {1, 2, 3, 0};
                   gl.Lightfv(GL_LIGHT0, GL_POSITION, p);
                 }),
                 fan(8, [len](int i) {
                   const double a = i * 0.7;
                   return vertex({0, 0, 0, 1}, {len * std::cos(a), len * std::sin(a), len * 0.5}, {1, 1, 1, 1});
                 })});
  }
  c.push_back({"positional light exactly on a vertex",
               BOTH({
                 gl.Enable(GL_LIGHTING);
                 gl.Enable(GL_LIGHT0);
                 const GLfloat p[] = {0.5f, 0.25f, 0, 1};
                 gl.Lightfv(GL_LIGHT0, GL_POSITION, p);
                 gl.Lightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 1);
               }),
               fan(4, [](int i) {
                 return vertex({i == 0 ? 0.5 : 0.5 + i, 0.25, 0, 1}, {0, 0, 1}, {1, 1, 1, 1});
               })});
  for (double k : {0.0, 1e6}) {
    char name[64];
    std::snprintf(name, sizeof name, "attenuation coefficients all %g", k);
    const float kf = static_cast<float>(k);
    c.push_back({name,
                 [kf](MesaGL& gl) {
                   gl.Enable(GL_LIGHTING);
                   gl.Enable(GL_LIGHT0);
                   const GLfloat p[] = {0, 0, 2, 1};
                   gl.Lightfv(GL_LIGHT0, GL_POSITION, p);
                   for (GLenum a : {GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION})
                     gl.Lightf(GL_LIGHT0, a, kf);
                 },
                 [kf](glff::Context& gl) {
                   gl.Enable(GL_LIGHTING);
                   gl.Enable(GL_LIGHT0);
                   const GLfloat p[] = {0, 0, 2, 1};
                   gl.Lightfv(GL_LIGHT0, GL_POSITION, p);
                   for (GLenum a : {GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION})
                     gl.Lightf(GL_LIGHT0, a, kf);
                 },
                 fan(6, [](int i) { return vertex({0.3 * i, 0, 0, 1}, {0, 0, 1}, {1, 1, 1, 1}); })});
  }
  c.push_back({"emission > 1 and negative light colours",
               BOTH({
                 gl.Enable(GL_LIGHTING);
                 gl.Enable(GL_LIGHT0);
                 const GLfloat e[] = {1.5f, -0.5f, 0.25f, 1}, d[] = {-2, 0.5f, 3, 1};
                 gl.Materialfv(GL_FRONT, GL_EMISSION, e);
                 gl.Lightfv(GL_LIGHT0, GL_DIFFUSE, d);
               }),
               fan(6, [](int i) { return vertex({0, 0, 0, 1}, {0.2 * i, 0, 1}, {1, 1, 1, 1}); })});
  c.push_back({"near-singular modelview (scale 1e-6 in z), GL_NORMALIZE",
               BOTH({
                 gl.Enable(GL_LIGHTING);
                 gl.Enable(GL_LIGHT0);
                 gl.Enable(GL_NORMALIZE);
                 const GLfloat p[] = {1, 1, 1, 0};
                 gl.Lightfv(GL_LIGHT0, GL_POSITION, p);
                 gl.Scalef(1, 1, 1e-6f);
               }),
               fan(8, [](int i) {
                 const double a = i * 0.8;
                 return vertex({0, 0, 0, 1}, {std::cos(a), std::sin(a), 1e-3 * i}, {1, 1, 1, 1});
               })});
  c.push_back({"spot exponent 128, cutoff 1 degree",
               BOTH({
                 gl.Enable(GL_LIGHTING);
                 gl.Enable(GL_LIGHT0);
                 const GLfloat p[] = {0, 0, 1, 1}, d[] = {0, 0, -1};
                 gl.Lightfv(GL_LIGHT0, GL_POSITION, p);
                 gl.Lightfv(GL_LIGHT0, GL_SPOT_DIRECTION, d);
                 gl.Lightf(GL_LIGHT0, GL_SPOT_CUTOFF, 1);
                 gl.Lightf(GL_LIGHT0, GL_SPOT_EXPONENT, 128);
               }),
               fan(10, [](int i) { return vertex({1e-3 * i * i, 0, 0, 1}, {0, 0, 1}, {1, 1, 1, 1}); })});
  c.push_back({"local viewer with a vertex at the eye",
               BOTH({
                 gl.Enable(GL_LIGHTING);
                 gl.Enable(GL_LIGHT0);
                 gl.LightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
                 const GLfloat ks[] = {1, 1, 1, 1};
                 gl.Materialfv(GL_FRONT, GL_SPECULAR, ks);
                 gl.Materialf(GL_FRONT, GL_SHININESS, 10);
               }),
               fan(4, [](int i) { return vertex({0, 0, -0.5 * i, 1}, {0, 0, 1}, {1, 1, 1, 1}); })});
  c.push_back({"coordinates of 1e5, positional light",
               BOTH({
                 gl.Enable(GL_LIGHTING);
                 gl.Enable(GL_LIGHT0);
                 const GLfloat p[] = {1e5f, 1e5f, 1e5f, 1};
                 gl.Lightfv(GL_LIGHT0, GL_POSITION, p);
               }),
               fan(6, [](int i) { return vertex({1e5 - 10.0 * i, 1e5, 0, 1}, {0, 0.6, 0.8}, {1, 1, 1, 1}); })});
  return c;
}

// Random lighting state: random lights, materials and a random rigid or scaled modelview.
template <class GL>
void randomState(GL& gl, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1, 1), p(0, 1);
  gl.Enable(GL_LIGHTING);
  if (rng() % 2) gl.LightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
  if (rng() % 3 == 0) gl.LightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  if (rng() % 2) gl.Enable(GL_NORMALIZE);
  gl.Rotatef(360 * p(rng), u(rng), u(rng), u(rng));
  if (rng() % 2) gl.Scalef(0.5f + p(rng), 0.5f + p(rng), 0.5f + p(rng));
  for (GLenum m : {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION}) {
    const GLfloat c[] = {p(rng), p(rng), p(rng), 1};
    gl.Materialfv(GL_FRONT, m, c);
  }
  gl.Materialf(GL_FRONT, GL_SHININESS, 128 * p(rng));
  const int n = 1 + static_cast<int>(rng() % 4);
  for (int i = 0; i < n; ++i) {
    const GLenum L = GL_LIGHT0 + i;
    gl.Enable(L);
    const GLfloat pos[] = {3 * u(rng), 3 * u(rng), 3 * u(rng), (rng() % 2) ? 1.0f : 0.0f};
    gl.Lightfv(L, GL_POSITION, pos);
    for (GLenum m : {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR}) {
      const GLfloat c[] = {p(rng), p(rng), p(rng), 1};
      gl.Lightfv(L, m, c);
    }
    if (rng() % 3 == 0) {
      const GLfloat d[] = {u(rng), u(rng), u(rng)};
      gl.Lightfv(L, GL_SPOT_DIRECTION, d);
      gl.Lightf(L, GL_SPOT_CUTOFF, 90 * p(rng));
      gl.Lightf(L, GL_SPOT_EXPONENT, 128 * p(rng));
    }
    if (rng() % 3 == 0) {
      gl.Lightf(L, GL_CONSTANT_ATTENUATION, 0.2f + p(rng));
      gl.Lightf(L, GL_LINEAR_ATTENUATION, p(rng));
      gl.Lightf(L, GL_QUADRATIC_ATTENUATION, p(rng));
    }
  }
}

}  // namespace

std::vector<StiffCase> stiffCases(int randomStates) {
  std::vector<StiffCase> all = namedCases();
  for (uint32_t seed = 1; seed <= static_cast<uint32_t>(randomStates); ++seed) {
    std::mt19937 rng(seed * 7919u);
    std::uniform_real_distribution<double> u(-2, 2);
    std::vector<ExactVertex> vs;
    for (int i = 0; i < 16; ++i) vs.push_back(vertex({u(rng), u(rng), u(rng), 1}, {u(rng), u(rng), u(rng)}, {1, 1, 1, 1}));
    all.push_back({"random state " + std::to_string(seed), [seed](MesaGL& gl) { randomState(gl, seed); },
                   [seed](glff::Context& gl) { randomState(gl, seed); }, vs, true});
  }
  // The evaluator gets the inputs the pipeline holds: GL keeps vertex data as floats.
  for (StiffCase& c : all)
    for (ExactVertex& v : c.vertices) {
      for (double& x : v.position) x = static_cast<float>(x);
      for (double& x : v.normal) x = static_cast<float>(x);
      for (double& x : v.color) x = static_cast<float>(x);
    }
  return all;
}

namespace {

RenderSettings settingsFor(const StiffCase& c) {
  RenderSettings rs;
  rs.width = static_cast<int>(c.vertices.size());
  rs.height = 1;
  rs.depthBits = 0;
  rs.floatBuffer = true;
  return rs;
}

}  // namespace

Image renderStiffMesa(const StiffCase& c) {
  return renderMesa(settingsFor(c), [&](MesaGL& gl) {
    c.mesaSetup(gl);
    drawPoints(gl, c.vertices);
  });
}

Image renderStiffGlff(const StiffCase& c, glff::Precision precision) {
  RenderSettings rs = settingsFor(c);
  rs.precision = precision;
  return renderGlff(rs, [&](glff::Context& gl) {
    c.glffSetup(gl);
    drawPoints(gl, c.vertices);
  });
}

std::vector<ExactColors> exactStiffColors(const StiffCase& c) {
  glff::ContextConfig cfg;
  cfg.depthBits = 0;
  glff::Context ctx(cfg);
  ctx.setFramebuffer(1, 1, glff::ColorStorage::Float);
  c.glffSetup(ctx);
  ctx.impl().flushCurrent();  // glMaterial outside glBegin reaches the state at a flush (vbo_exec.h)
  std::vector<ExactColors> exact;
  for (const ExactVertex& v : c.vertices) exact.push_back(exactLighting(ctx.impl(), v));
  return exact;
}

}  // namespace glff::conformance
