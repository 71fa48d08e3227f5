// glff-bench: glff and Mesa's OSMesa side by side in one process, the same scene files, each
// rendered N times per backend (alternating, so machine noise hits both); prints the median render
// time (GL calls to glFinish), the median total (context creation to teardown) and their ratios.
//
//   glff-bench [--repeat N] [--size WxH] SCENE.scene|DIR ...
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "backends.h"
#include "scene.h"
#include "scene_replay.h"

namespace fs = std::filesystem;
using namespace glff::conformance;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 7, width = 0, height = 0;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repeat" && i + 1 < argc) {
      repeat = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--size" && i + 1 < argc) {
      if (std::sscanf(argv[++i], "%dx%d", &width, &height) != 2) return 2;
    } else if (fs::is_directory(a)) {
      for (const std::string& f : sceneFiles(a)) files.push_back(f);
    } else if (fs::exists(a)) {
      files.push_back(a);
    } else {
      std::fprintf(stderr, "usage: glff-bench [--repeat N] [--size WxH] SCENE.scene|DIR ...\n");
      return 2;
    }
  }
  std::sort(files.begin(), files.end());
  std::printf("reference: %s; medians of %d runs\n", mesaDescription().c_str(), repeat);
  std::printf("%-56s %10s %10s %7s %10s %10s %7s\n", "scene", "Mesa ms", "glff ms", "ratio", "Mesa tot", "glff tot",
              "ratio");
  std::vector<double> renderRatios, totalRatios;
  for (const std::string& f : files) {
    glff::scene::Scene scene;
    if (!loadSceneOrReport(f, scene)) return 2;
    RenderSettings rs = settingsOf(scene.header);
    if (width) rs.width = width;
    if (height) rs.height = height;
    std::vector<double> mr, mt, gr, gt;
    for (int i = 0; i < repeat; ++i) {
      const Image m = renderMesa(rs, [&](MesaGL& gl) { glff::scene::replay(scene, gl); });
      const Image g = renderGlff(rs, [&](glff::Context& gl) { glff::scene::replay(scene, gl); });
      mr.push_back(m.renderMs);
      mt.push_back(m.totalMs);
      gr.push_back(g.renderMs);
      gt.push_back(g.totalMs);
    }
    const double r1 = median(mr) / median(gr), r2 = median(mt) / median(gt);
    renderRatios.push_back(r1);
    totalRatios.push_back(r2);
    std::printf("%-56s %10.2f %10.2f %6.1fx %10.2f %10.2f %6.1fx\n", fs::path(f).filename().c_str(), median(mr),
                median(gr), r1, median(mt), median(gt), r2);
  }
  if (!files.empty())
    std::printf("median ratio over %zu scenes: render %.1fx, with context creation %.1fx (Mesa time / glff time)\n",
                files.size(), median(renderRatios), median(totalRatios));
  return 0;
}
