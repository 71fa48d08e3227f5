// glff-bench: glff and Mesa's OSMesa side by side in one process, each workload rendered N times
// per backend (alternating, so machine noise hits both); prints medians and their ratios.
//
//   glff-bench [--repeat N] [--size WxH] SCENE.scene|DIR ...   scene files: the median render time
//                                    (GL calls to glFinish) and total (context creation to teardown)
//   glff-bench --workloads [--repeat N] [--tiny-dir DIR] [--csv FILE]  the workloads of docs/performance.md:
//     heavy-arrays     640 k lit triangles, 8 positional lights, 1024x768, glDrawElements
//     heavy-immediate  the same, glNormal3fv/glVertex3fv per vertex
//     warm-frames      a lit 20 k-triangle sphere from arrays, 512x512, 100 frames in one context:
//                      the first frame and the median of the others
//     tiny-process     glff-tiny-mesa and glff-tiny-glff (tools/tiny.c) as whole processes: wall
//                      time and peak memory
//   glff-bench --scaling FILE.csv [--repeat N]   how the cost of a lit frame from arrays grows with
//                      vertices, lights, resolution and glff's raster threads (steady frames: the
//                      median of the frames after the first), for tools/performance_report.py
//   --threads N        glff's raster threads (GLFF_NUM_THREADS); Mesa keeps its own default
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>

#include "backends.h"
#include "pipeline.h"
#include "raster_threads.h"
#include "scene.h"
#include "scene_replay.h"
#include "workloads.h"

namespace fs = std::filesystem;
using namespace glff::conformance;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void row(const char* name, double mesa, double glff, const char* unit = "ms") {
  std::printf("%-44s %10.2f %10.2f %8.2fx  (%s, Mesa / glff)\n", name, mesa, glff, mesa / glff, unit);
}

template <class GL>
void heavy(GL& gl, const glff::bench::Mesh& m, bool immediate) {
  glff::bench::litState(gl, 1024, 768, 8);
  glff::bench::drawMesh(gl, m, immediate);
}

// Frames of one context: the first, then the median of the rest (each ends with glFinish).
template <class GL>
void frames(GL& gl, const glff::bench::Mesh& m, int n, double& first, double& rest) {
  std::vector<double> t;
  for (int f = 0; f < n; ++f) {
    const auto t0 = std::chrono::steady_clock::now();
    glff::bench::litState(gl, 512, 512, 8);
    gl.Rotatef(3.6f * f, 0, 1, 0);
    glff::bench::drawMesh(gl, m, false);
    gl.Finish();
    t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  first = t[0];
  rest = median(std::vector<double>(t.begin() + 1, t.end()));
}

// A child process: its wall time (ms) and the peak resident memory (MB) it prints (VmHWM, its own
// after exec; rusage would count this process's pages for a forked child).
bool runChild(const std::string& exe, double& ms, double& mb) {
  std::fflush(nullptr);
  int fds[2];
  if (pipe(fds) != 0) return false;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  char* const args[] = {const_cast<char*>(exe.c_str()), nullptr};
  const auto t0 = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int err = posix_spawn(&pid, exe.c_str(), &actions, nullptr, args, environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[1]);
  if (err != 0) {
    close(fds[0]);
    return false;
  }
  std::string out;
  char buf[256];
  for (ssize_t r; (r = read(fds[0], buf, sizeof buf)) > 0;) out.append(buf, static_cast<size_t>(r));
  close(fds[0]);
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return false;
  ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  unsigned sum = 0;
  long kb = 0;
  if (std::sscanf(out.c_str(), "%x %ld", &sum, &kb) != 2) return false;
  mb = kb / 1024.0;
  return true;
}

// What glff runs with: raster threads, the vertex stage's instruction set, FMA.
std::string glffDescription() {
  return std::to_string(glff::rasterThreadCount()) + " raster threads, vertex stage " +
         glff::vertexIsaName(glff::hostVertexIsa()) + (glff::mesa::hostHasFma() ? " with FMA" : " without FMA");
}

FILE* openCsv(const std::string& path) {
  if (path.empty()) return nullptr;
  FILE* f = std::fopen(path.c_str(), "w");
  if (!f) std::fprintf(stderr, "glff-bench: cannot write %s\n", path.c_str());
  return f;
}

int workloads(int repeat, const std::string& tinyDir, const std::string& csvPath) {
  std::printf("reference: %s; medians of %d runs\n", mesaDescription().c_str(), repeat);
  std::printf("glff: %s\n", glffDescription().c_str());
  FILE* csv = openCsv(csvPath);
  if (!csvPath.empty() && !csv) return 2;
  if (csv) std::fprintf(csv, "workload,unit,mesa,glff\n");
  auto row = [&](const char* name, double mesa, double glff, const char* unit = "ms") {
    ::row(name, mesa, glff, unit);
    if (csv) std::fprintf(csv, "\"%s\",%s,%.4f,%.4f\n", name, unit, mesa, glff);
  };
  std::printf("%-44s %10s %10s %9s\n", "workload", "Mesa", "glff", "ratio");
  const glff::bench::Mesh big = glff::bench::sphereMesh(400, 800);
  RenderSettings rs;
  rs.width = 1024;
  rs.height = 768;
  for (bool immediate : {false, true}) {
    std::vector<double> m, g;
    for (int i = 0; i < repeat; ++i) {
      m.push_back(renderMesa(rs, [&](MesaGL& gl) { heavy(gl, big, immediate); }).renderMs);
      g.push_back(renderGlff(rs, [&](glff::Context& gl) { heavy(gl, big, immediate); }).renderMs);
    }
    row(immediate ? "heavy-immediate (640 k triangles, 8 lights)" : "heavy-arrays (640 k triangles, 8 lights)",
        median(m), median(g));
  }
  {
    // Lit and textured (issue 10): a 80 k-triangle sphere filling most of the frame.
    const glff::bench::Mesh textured = glff::bench::sphereMesh(200, 200);
    std::vector<double> m, g;
    auto draw = [&](auto& gl) {
      glff::bench::litState(gl, 1024, 768, 2);
      gl.Translatef(0, 0, 1.6f);
      glff::bench::texturedState(gl);
      glff::bench::drawMesh(gl, textured, false, true);
    };
    for (int i = 0; i < repeat; ++i) {
      m.push_back(renderMesa(rs, [&](MesaGL& gl) { draw(gl); }).renderMs);
      g.push_back(renderGlff(rs, [&](glff::Context& gl) { draw(gl); }).renderMs);
    }
    row("textured-arrays (80 k triangles, mipmaps)", median(m), median(g));
  }
  {
    const glff::bench::Mesh model = glff::bench::sphereMesh(100, 100);
    rs.width = rs.height = 512;
    std::vector<double> mf, mr, gf, gr;
    for (int i = 0; i < std::max(1, repeat / 2); ++i) {
      double first = 0, rest = 0;
      renderMesa(rs, [&](MesaGL& gl) { frames(gl, model, 100, first, rest); });
      mf.push_back(first);
      mr.push_back(rest);
      renderGlff(rs, [&](glff::Context& gl) { frames(gl, model, 100, first, rest); });
      gf.push_back(first);
      gr.push_back(rest);
    }
    row("warm-frames, first frame (20 k triangles)", median(mf), median(gf));
    row("warm-frames, each later frame", median(mr), median(gr));
  }
  std::vector<double> mt, gt, mm, gm;
  for (int i = 0; i < repeat; ++i) {
    double ms = 0, mb = 0;
    if (!runChild(tinyDir + "/glff-tiny-mesa", ms, mb)) {
      std::fprintf(stderr, "glff-bench: cannot run %s/glff-tiny-mesa (--tiny-dir)\n", tinyDir.c_str());
      return 2;
    }
    mt.push_back(ms);
    mm.push_back(mb);
    if (!runChild(tinyDir + "/glff-tiny-glff", ms, mb)) {
      std::fprintf(stderr, "glff-bench: cannot run %s/glff-tiny-glff (--tiny-dir)\n", tinyDir.c_str());
      return 2;
    }
    gt.push_back(ms);
    gm.push_back(mb);
  }
  row("tiny-process, wall time", median(mt), median(gt));
  row("tiny-process, peak memory", median(mm), median(gm), "MB");
  if (csv) std::fclose(csv);
  return 0;
}

// One steady frame of a lit sphere from arrays: the median over `repeat` contexts of the median of
// frames 2..4 of each.
template <class Render>
double steadyFrame(Render render, const glff::bench::Mesh& m, int size, int lights, int repeat) {
  std::vector<double> runs;
  for (int r = 0; r < repeat; ++r) {
    std::vector<double> t;
    render([&](auto& gl) {
      for (int f = 0; f < 4; ++f) {
        const auto t0 = std::chrono::steady_clock::now();
        glff::bench::litState(gl, size, size, lights);
        glff::bench::drawMesh(gl, m, false);
        gl.Finish();
        if (f) t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      }
    });
    runs.push_back(median(t));
  }
  return median(runs);
}

// The scaling experiments, as CSV rows experiment,x,backend,ms.
int scaling(const std::string& csvPath, int repeat) {
  FILE* csv = openCsv(csvPath);
  if (!csv) return 2;
  std::printf("reference: %s; glff: %s\n", mesaDescription().c_str(), glffDescription().c_str());
  std::fprintf(csv, "experiment,x,backend,ms\n");
  auto measure = [&](const char* experiment, double x, const glff::bench::Mesh& m, int size, int lights) {
    RenderSettings rs;
    rs.width = rs.height = size;
    const double mesa = steadyFrame([&](auto body) { renderMesa(rs, [&](MesaGL& gl) { body(gl); }); }, m, size, lights, repeat);
    const double glff = steadyFrame([&](auto body) { renderGlff(rs, [&](glff::Context& gl) { body(gl); }); }, m, size, lights, repeat);
    std::fprintf(csv, "%s,%g,mesa,%.4f\n%s,%g,glff,%.4f\n", experiment, x, mesa, experiment, x, glff);
    std::fflush(csv);
    std::printf("%-12s %10g  Mesa %9.3f ms  glff %9.3f ms  %6.2fx\n", experiment, x, mesa, glff, mesa / glff);
  };
  // Vertices: spheres of about 1e3 to 1e6 distinct vertices (two triangles per vertex), 8 lights.
  for (int k : {32, 100, 316, 1000}) {
    const glff::bench::Mesh m = glff::bench::sphereMesh(2 * k, k / 2);
    measure("vertices", static_cast<double>(m.xyz.size() / 3), m, 512, 8);
  }
  const glff::bench::Mesh mid = glff::bench::sphereMesh(200, 100);  // 40 k triangles
  for (int lights = 0; lights <= 8; lights += 2) measure("lights", lights, mid, 512, lights);
  for (int size : {256, 512, 1024, 2048, 4096}) measure("resolution", size, mid, size, 8);
  std::fclose(csv);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 7, width = 0, height = 0;
  bool runWorkloads = false;
  std::string csvPath, scalingPath;
  std::string tinyDir = fs::path(argv[0]).parent_path().string();
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--workloads") {
      runWorkloads = true;
    } else if (a == "--csv" && i + 1 < argc) {
      csvPath = argv[++i];
    } else if (a == "--scaling" && i + 1 < argc) {
      scalingPath = argv[++i];
    } else if (a == "--threads" && i + 1 < argc) {
      // Read once, at the first draw: set before any context exists.
      setenv("GLFF_NUM_THREADS", argv[++i], 1);
    } else if (a == "--tiny-dir" && i + 1 < argc) {
      tinyDir = argv[++i];
    } else if (a == "--repeat" && i + 1 < argc) {
      repeat = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--size" && i + 1 < argc) {
      if (std::sscanf(argv[++i], "%dx%d", &width, &height) != 2) return 2;
    } else if (fs::is_directory(a)) {
      for (const std::string& f : sceneFiles(a)) files.push_back(f);
    } else if (fs::exists(a)) {
      files.push_back(a);
    } else {
      std::fprintf(stderr,
                   "usage: glff-bench [--threads N] [--repeat N] [--size WxH] SCENE.scene|DIR ...\n"
                   "       glff-bench [--threads N] --workloads [--repeat N] [--tiny-dir DIR] [--csv FILE]\n"
                   "       glff-bench [--threads N] --scaling FILE.csv [--repeat N]\n");
      return 2;
    }
  }
  if (runWorkloads) return workloads(repeat, tinyDir.empty() ? "." : tinyDir, csvPath);
  if (!scalingPath.empty()) return scaling(scalingPath, repeat);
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
