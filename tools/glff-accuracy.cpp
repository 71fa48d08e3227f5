// glff-accuracy: error against run time, for every precision mode (glff::Precision) and for Mesa.
//
//   glff-accuracy [--repeat N] [--only SUBSTRING] [--mesa-only] [--no-tessellation] --json FILE SCENE_DIR
//
// For every corpus scene and every stiff/extreme case (stiff_cases.h), per mode (mesa, precise,
// fast): the error of the per-vertex colours against the double-precision evaluator of the GL
// equation (exact_lighting.cpp), max and mean per colour channel, before and after rounding to
// 8 bits; the pixels that differ from llvmpipe; and the median run time of N renders (GL calls to
// glFinish). Mesa itself is a reference point: its run time on the same scene, and on the stiff
// cases, whose vertices are drawn as points into a float buffer, its per-vertex error too.
// Corpus vertices are seen through ContextImpl::onVertices, called after lighting in every draw.
//
// Then the lecture's question, per-vertex against per-pixel lighting: a sphere of shininess 50 at
// 8 to 512 slices, lit per vertex and interpolated (Gouraud, as GL does), against the same
// equation evaluated exactly at every pixel's point of the true sphere; error and run time side by
// side.
//
// --mesa-only measures only Mesa, for a run under GALLIUM_DRIVER=softpipe (Gallium picks its
// driver once per process); its "pixels differing from llvmpipe" are counted against glff's
// default mode, which is llvmpipe's image on every corpus scene (the scene tests check it).
// tools/accuracy_report.py turns the JSON files into docs/accuracy.md and its plots (./run accuracy).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include "backends.h"
#include "exact_lighting.h"
#include "pipeline.h"
#include "scene.h"
#include "scene_replay.h"
#include "stiff_cases.h"

namespace fs = std::filesystem;
using namespace glff::conformance;
using glff::Precision;
using nlohmann::json;

namespace {

constexpr Precision kModes[] = {Precision::Mesa, Precision::Precise, Precision::Fast};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

// 8-bit value as the framebuffer stores a clamped colour (round to nearest).
int to8(double x) {
  x = x < 0 ? 0 : (x > 1 ? 1 : x);
  return static_cast<int>(x * 255.0 + 0.5);
}

// Error of colour channels against the exact values.
struct ErrorStats {
  double max = 0, sum = 0;
  int max8 = 0;
  double sum8 = 0;
  long n = 0, undefined = 0;
  void add(double got, double exact) {
    if (!std::isfinite(exact)) {  // 0/0 in the equation itself: nothing to measure
      ++undefined;
      return;
    }
    const double e = std::fabs(got - exact);
    const int e8 = std::abs(to8(got) - to8(exact));
    max = std::max(max, std::isfinite(e) ? e : 1.0);
    sum += std::isfinite(e) ? e : 1.0;
    max8 = std::max(max8, e8);
    sum8 += e8;
    ++n;
  }
  json to_json() const {
    if (n == 0) return nullptr;
    return {{"max", max}, {"mean", sum / n}, {"max8", max8}, {"mean8", sum8 / n}, {"channels", n},
            {"undefined", undefined}};
  }
};

int differingPixels(const Image& a, const Image& b) {
  if (a.rgba8.size() != b.rgba8.size()) return -1;
  int n = 0;
  for (size_t i = 0; i < a.rgba8.size(); i += 4) n += std::memcmp(&a.rgba8[i], &b.rgba8[i], 4) != 0;
  return n;
}

// Every lit vertex colour of every draw against the evaluator: the front primary colour, the
// separate specular colour when there is one, and the back colours when two-sided lighting can
// show them.
void observe(glff::Context& gl, ErrorStats& stats, long& litVertices) {
  gl.impl().onVertices = [&stats, &litVertices](const glff::ContextImpl& c, const glff::VertexBatch& b,
                                                const glff::VertexOutputs& o) {
    const glff::Lighting& L = c.lighting;
    if (!L.enabled) return;
    const bool separate = L.model.colorControl == GL_SEPARATE_SPECULAR_COLOR;
    const bool back = L.model.twoSide && !(c.polygon.cullEnabled && c.polygon.cullFace != GL_FRONT);
    for (size_t v = 0; v < b.size(); ++v) {
      const ExactColors e = exactLighting(c, exactVertexOf(c, b, v));
      ++litVertices;
      for (int ch = 0; ch < 4; ++ch) stats.add(o.color[glff::kFrontPrimary][ch][v], e.front[ch]);
      if (separate)
        for (int ch = 0; ch < 3; ++ch) stats.add(o.color[glff::kFrontSecondary][ch][v], e.frontSecondary[ch]);
      if (back) {
        for (int ch = 0; ch < 4; ++ch) stats.add(o.color[glff::kBackPrimary][ch][v], e.back[ch]);
        if (separate)
          for (int ch = 0; ch < 3; ++ch) stats.add(o.color[glff::kBackSecondary][ch][v], e.backSecondary[ch]);
      }
    }
  };
}

json corpusScene(const glff::scene::Scene& scene, const std::string& name, int repeat, bool mesaOnly) {
  auto replay = [&](auto& gl) { glff::scene::replay(scene, gl); };
  json j = {{"name", name}, {"kind", "corpus"}};
  const Image mesa = renderMesa(settingsOf(scene.header, Precision::Mesa), replay);
  std::vector<double> mesaMs;
  if (mesaOnly) {
    const Image ours = renderGlff(settingsOf(scene.header, Precision::Mesa), replay);
    for (int i = 0; i < repeat; ++i) mesaMs.push_back(renderMesa(settingsOf(scene.header, Precision::Mesa), replay).renderMs);
    j["mesa"] = {{"ms", median(mesaMs)}, {"pixels_vs_llvmpipe", differingPixels(mesa, ours)}};
    return j;
  }
  for (Precision p : kModes) {
    ErrorStats stats;
    long lit = 0;
    const Image measured = renderGlff(settingsOf(scene.header, p), [&](glff::Context& gl) {
      observe(gl, stats, lit);
      replay(gl);
    });
    j["modes"][glff::precisionName(p)] = {{"vertex_error", stats.to_json()},
                                          {"lit_vertices", lit},
                                          {"pixels_vs_llvmpipe", differingPixels(measured, mesa)}};
  }
  // Timed round-robin over Mesa and the modes, the modes' order rotating, so that the machine's
  // noise and the caches Mesa leaves cold hit all alike.
  std::vector<double> ms[3];
  for (int i = 0; i < repeat; ++i) {
    mesaMs.push_back(renderMesa(settingsOf(scene.header, Precision::Mesa), replay).renderMs);
    for (int k = 0; k < 3; ++k) {
      const int m = (i + k) % 3;
      ms[m].push_back(renderGlff(settingsOf(scene.header, kModes[m]), replay).renderMs);
    }
  }
  for (int m = 0; m < 3; ++m) j["modes"][glff::precisionName(kModes[m])]["ms"] = median(ms[m]);
  j["mesa"] = {{"ms", median(mesaMs)}, {"pixels_vs_llvmpipe", 0}};
  return j;
}

// Per-vertex colours of a stiff case against the evaluator (the float pixel is the colour sum).
ErrorStats stiffError(const StiffCase& c, const Image& img, const std::vector<ExactColors>& exact) {
  ErrorStats s;
  for (size_t k = 0; k < c.vertices.size(); ++k)
    for (int ch = 0; ch < 4; ++ch)
      s.add(img.rgbaF[k * 4 + ch], exact[k].front[ch] + (ch < 3 ? exact[k].frontSecondary[ch] : 0.0));
  return s;
}

json stiffCase(const StiffCase& c, int repeat, bool mesaOnly) {
  json j = {{"name", c.name}, {"kind", c.random ? "random" : "stiff"}};
  const std::vector<ExactColors> exact = exactStiffColors(c);
  const Image mesa = renderStiffMesa(c);
  j["mesa"] = {{"vertex_error", stiffError(c, mesa, exact).to_json()}};
  std::vector<double> mesaMs, ms[3];
  if (mesaOnly) {
    for (int i = 0; i < repeat; ++i) mesaMs.push_back(renderStiffMesa(c).renderMs);
    j["mesa"]["ms"] = median(mesaMs);
    j["mesa"]["pixels_vs_llvmpipe"] = differingPixels(mesa, renderStiffGlff(c, Precision::Mesa));
    return j;
  }
  j["mesa"]["pixels_vs_llvmpipe"] = 0;
  for (Precision p : kModes) {
    const Image img = renderStiffGlff(c, p);
    j["modes"][glff::precisionName(p)] = {{"vertex_error", stiffError(c, img, exact).to_json()},
                                          {"lit_vertices", c.vertices.size()},
                                          {"pixels_vs_llvmpipe", differingPixels(img, mesa)}};
  }
  for (int i = 0; i < repeat; ++i) {  // as in corpusScene
    mesaMs.push_back(renderStiffMesa(c).renderMs);
    for (int k = 0; k < 3; ++k) {
      const int m = (i + k) % 3;
      ms[m].push_back(renderStiffGlff(c, kModes[m]).renderMs);
    }
  }
  for (int m = 0; m < 3; ++m) j["modes"][glff::precisionName(kModes[m])]["ms"] = median(ms[m]);
  j["mesa"]["ms"] = median(mesaMs);
  return j;
}

// --- Per-vertex against per-pixel lighting ---

constexpr int kSphereSize = 256;
constexpr double kView = 1.1;  // glOrtho(-kView, kView, ...): the unit sphere and a margin

template <class GL>
void litSphere(GL& gl, int slices) {
  gl.ClearColor(0, 0, 0, 0);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.Enable(GL_DEPTH_TEST);
  gl.MatrixMode(GL_PROJECTION);
  gl.Ortho(-kView, kView, -kView, kView, -2, 2);
  gl.MatrixMode(GL_MODELVIEW);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  const GLfloat pos[] = {-1, 1, 2, 0}, diffuse[] = {0.6f, 0.1f, 0.1f, 1}, specular[] = {1, 1, 1, 1};
  gl.Lightfv(GL_LIGHT0, GL_POSITION, pos);
  gl.Materialfv(GL_FRONT, GL_DIFFUSE, diffuse);
  gl.Materialfv(GL_FRONT, GL_SPECULAR, specular);
  gl.Materialf(GL_FRONT, GL_SHININESS, 50);
  glff::shapes::solidSphere(gl, 1.0, slices, slices);
}

json tessellation(int repeat) {
  json rows = json::array();
  RenderSettings rs;
  rs.width = rs.height = kSphereSize;
  rs.precision = Precision::Mesa;
  for (int slices : {8, 16, 32, 64, 128, 256, 512}) {
    std::vector<std::array<double, 4>> exact;  // per pixel, exact colour of the true sphere; w < 0 outside
    const Image img = renderGlff(rs, [&](glff::Context& gl) {
      litSphere(gl, slices);
      gl.Finish();
      gl.impl().flushCurrent();
      // The exact colour at every pixel centre's point of the true sphere (orthographic view).
      for (int y = 0; y < kSphereSize; ++y)
        for (int x = 0; x < kSphereSize; ++x) {
          const double px = ((x + 0.5) / kSphereSize * 2 - 1) * kView, py = ((y + 0.5) / kSphereSize * 2 - 1) * kView;
          const double r2 = px * px + py * py;
          if (r2 >= 0.97) {  // the silhouette: a polygon's edge is not the sphere's
            exact.push_back({0, 0, 0, -1});
            continue;
          }
          const double pz = std::sqrt(1 - r2);
          ExactVertex v;
          v.position = {px, py, pz, 1};
          v.normal = {px, py, pz};
          const ExactColors e = exactLighting(gl.impl(), v);
          exact.push_back({e.front[0], e.front[1], e.front[2], 1});
        }
    });
    ErrorStats err;
    for (size_t i = 0; i < exact.size(); ++i) {
      if (exact[i][3] < 0 || img.rgba8[i * 4 + 3] == 0) continue;
      for (int ch = 0; ch < 3; ++ch) err.add(img.rgba8[i * 4 + ch] / 255.0, exact[i][ch]);
    }
    std::vector<double> glffMs, mesaMs;
    for (int i = 0; i < repeat; ++i) {
      glffMs.push_back(renderGlff(rs, [&](glff::Context& gl) { litSphere(gl, slices); }).renderMs);
      mesaMs.push_back(renderMesa(rs, [&](MesaGL& gl) { litSphere(gl, slices); }).renderMs);
    }
    rows.push_back({{"slices", slices},
                    {"vertices", 2 * slices * (slices + 1)},
                    {"error", err.to_json()},
                    {"glff_ms", median(glffMs)},
                    {"mesa_ms", median(mesaMs)}});
    std::fprintf(stderr, "sphere %3d slices: max error %d/255, mean %.3f/255, glff %.2f ms, Mesa %.2f ms\n", slices,
                 err.max8, err.sum8 / std::max(1L, err.n), median(glffMs), median(mesaMs));
  }
  return rows;
}

// `measure()` in a child process, for the --mesa-only runs: softpipe crashes on some scenes (a
// segmentation fault inside Mesa), which must cost that scene only. (Not for llvmpipe, whose
// rasterizer threads a fork would not carry over.)
json isolated(const std::string& name, const std::function<json()>& measure) {
  int fds[2];
  if (pipe(fds) != 0) return measure();
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    const std::string text = measure().dump();
    for (size_t off = 0; off < text.size();) {
      const ssize_t w = write(fds[1], text.data() + off, text.size() - off);
      if (w <= 0) break;
      off += static_cast<size_t>(w);
    }
    _exit(0);
  }
  close(fds[1]);
  std::string text;
  char buf[4096];
  for (ssize_t r; (r = read(fds[0], buf, sizeof buf)) > 0;) text.append(buf, static_cast<size_t>(r));
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && !text.empty()) return json::parse(text);
  std::fprintf(stderr, "%s: Mesa crashed (%s %d)\n", name.c_str(), WIFSIGNALED(status) ? "signal" : "status",
               WIFSIGNALED(status) ? WTERMSIG(status) : WEXITSTATUS(status));
  return {{"name", name}, {"mesa", {{"crashed", WIFSIGNALED(status) ? WTERMSIG(status) : -1}}}};
}

int usage() {
  std::fprintf(stderr,
               "usage: glff-accuracy [--repeat N] [--only SUBSTRING] [--mesa-only] [--no-tessellation] --json FILE "
               "SCENE_DIR\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 5;
  bool mesaOnly = false, tess = true;
  std::string only, out, dir;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repeat" && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
    else if (a == "--only" && i + 1 < argc) only = argv[++i];
    else if (a == "--json" && i + 1 < argc) out = argv[++i];
    else if (a == "--mesa-only") mesaOnly = true;
    else if (a == "--no-tessellation") tess = false;
    else if (dir.empty() && fs::is_directory(a)) dir = a;
    else return usage();
  }
  if (out.empty() || dir.empty()) return usage();
  const char* driver = std::getenv("GALLIUM_DRIVER");
  json doc = {{"reference", mesaDescription()},
              {"driver", driver ? driver : "llvmpipe"},
              {"repeat", repeat},
              {"mesa_only", mesaOnly}};
  doc["scenes"] = json::array();
  for (const std::string& path : sceneFiles(dir)) {
    const std::string f = fs::relative(path, dir).string();
    if (!only.empty() && f.find(only) == std::string::npos) continue;
    glff::scene::Scene scene;
    if (!loadSceneOrReport(path, scene)) return 2;
    auto measure = [&] { return corpusScene(scene, f, repeat, mesaOnly); };
    doc["scenes"].push_back(mesaOnly ? isolated(f, measure) : measure());
  }
  for (const StiffCase& c : stiffCases(only.empty() ? 20 : 0)) {
    if (!only.empty() && c.name.find(only) == std::string::npos) continue;
    auto measure = [&] { return stiffCase(c, repeat, mesaOnly); };
    doc["scenes"].push_back(mesaOnly ? isolated(c.name, measure) : measure());
  }
  if (tess && only.empty() && !mesaOnly) doc["tessellation"] = tessellation(repeat);
  std::ofstream(out) << doc.dump(1) << "\n";
  std::fprintf(stderr, "%zu scenes and cases measured (%s), written to %s\n", doc["scenes"].size(),
               doc["driver"].get<std::string>().c_str(), out.c_str());
  return 0;
}
