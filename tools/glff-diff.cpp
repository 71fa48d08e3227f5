// glff-diff: conformance diff runs. Replays scene files into glff (in process, glff::Context) and
// into Mesa's OSMesa (the real gl* functions; llvmpipe, or softpipe with --driver softpipe), then
// reports per scene where and by how much the images differ and how long each backend took:
// a table on the terminal, report.json for machines, report.html for people (the reference,
// glff's image and a heat map side by side, sortable by error).
//
// Exit status like diff(1): 0 every scene within its tolerance (and the known-differences list
// still true), 1 some scene differs, 2 trouble (unreadable or invalid scene files, bad options).
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "backends.h"
#include "image_diff.h"
#include "random_scene.h"
#include "scene.h"
#include "scene_replay.h"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace glff::conformance;

namespace {

// --- Options: one table drives both the parser and the usage text ---

struct Options {
  std::vector<std::string> inputs;
  std::string out = "out/diff";
  int jobs = 0;
  int shardK = 1, shardN = 1;
  std::string driver = "llvmpipe";
  std::string known;
  bool quiet = false;
  bool images = true;
  int repeat = 1;
  std::vector<std::string> merge;
  std::vector<std::string> only;
  uint32_t randomCount = 0;
  uint32_t randomSeed = 1;
};

struct OptionSpec {
  const char* name;
  const char* arg;  // nullptr for a flag
  const char* help;
  bool (*apply)(Options&, const char*);
};

bool parseInt(const char* s, int& out) {
  char* end = nullptr;
  const long v = std::strtol(s, &end, 10);
  if (!end || *end || v < 0 || v > 1 << 20) return false;
  out = static_cast<int>(v);
  return true;
}

const OptionSpec kOptions[] = {
    {"--out", "DIR", "where the images, report.json and report.html go (default out/diff)",
     [](Options& o, const char* v) { o.out = v; return true; }},
    {"-j", "N", "scenes rendered in parallel (default: every core)",
     [](Options& o, const char* v) { return parseInt(v, o.jobs); }},
    {"--shard", "K/N", "run only the K-th of N slices of the sorted scene list (reports merge with --merge)",
     [](Options& o, const char* v) {
       return std::sscanf(v, "%d/%d", &o.shardK, &o.shardN) == 2 && o.shardN >= 1 && o.shardK >= 1 &&
              o.shardK <= o.shardN;
     }},
    {"--driver", "NAME", "Mesa driver: llvmpipe (default, the reference) or softpipe",
     [](Options& o, const char* v) {
       o.driver = v;
       return o.driver == "llvmpipe" || o.driver == "softpipe";
     }},
    {"--known", "FILE", "known-differences list (default: known-differences.txt beside the scenes)",
     [](Options& o, const char* v) { o.known = v; return true; }},
    {"--repeat", "N", "render each scene N times per backend and report median times (default 1)",
     [](Options& o, const char* v) { return parseInt(v, o.repeat) && o.repeat >= 1; }},
    {"--random", "COUNT", "also run COUNT generated scenes (see --seed)",
     [](Options& o, const char* v) {
       int n;
       if (!parseInt(v, n)) return false;
       o.randomCount = static_cast<uint32_t>(n);
       return true;
     }},
    {"--seed", "S", "first seed of the generated scenes (default 1)",
     [](Options& o, const char* v) {
       int n;
       if (!parseInt(v, n)) return false;
       o.randomSeed = static_cast<uint32_t>(n);
       return true;
     }},
    {"--merge", "REPORT.json", "merge shard reports (repeatable) into one report in --out",
     [](Options& o, const char* v) { o.merge.push_back(v); return true; }},
    {"--only", "SCENE", "run only this scene (a path relative to a scene directory; repeatable)",
     [](Options& o, const char* v) { o.only.push_back(v); return true; }},
    {"--no-images", nullptr, "write no PNGs", [](Options& o, const char*) { o.images = false; return true; }},
    {"--quiet", nullptr, "no progress line, print only differences and the summary",
     [](Options& o, const char*) { o.quiet = true; return true; }},
};

void usage(FILE* f) {
  std::fprintf(f, "usage: glff-diff [options] SCENE.scene|DIR ...\n\n");
  for (const OptionSpec& o : kOptions)
    std::fprintf(f, "  %-22s %s\n", (std::string(o.name) + (o.arg ? std::string(" ") + o.arg : "")).c_str(), o.help);
  std::fprintf(f, "\nexit status: 0 all within tolerance, 1 some differ, 2 trouble\n");
}

// --- Known differences: "path max=N pixels=M reason..." per line ---

struct Known {
  int max = 0, pixels = 0;
  std::string reason;
};

bool loadKnown(const std::string& file, std::map<std::string, Known>& out, std::string& err) {
  std::ifstream in(file);
  if (!in) return true;  // no list: nothing is known
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    std::string path, a, b;
    Known k;
    if (!(s >> path >> a >> b) || std::sscanf(a.c_str(), "max=%d", &k.max) != 1 ||
        std::sscanf(b.c_str(), "pixels=%d", &k.pixels) != 1) {
      err = file + ":" + std::to_string(n) + ": expected `path max=N pixels=M reason`";
      return false;
    }
    std::getline(s, k.reason);
    k.reason.erase(0, k.reason.find_first_not_of(' '));
    if (k.reason.empty()) {
      err = file + ":" + std::to_string(n) + ": a known difference needs its reason";
      return false;
    }
    out[path] = k;
  }
  return true;
}

// --- One scene ---

struct Job {
  std::string id;    // path relative to its root (or random/SEED)
  std::string path;  // file to read; empty for generated scenes
  std::string text;  // generated scene text
};

struct Result {
  std::string id, title, status, detail;
  std::vector<std::string> tags;
  glff::scene::Header header;
  DiffStats stats;
  double mesaRender = 0, mesaTotal = 0, glffRender = 0, glffTotal = 0;
  std::vector<GLenum> mesaErrors, glffErrors;
  std::vector<std::string> diagnostics;
  std::string imgMesa, imgGlff, imgDiff;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

std::string safeName(std::string id) {
  for (char& c : id)
    if (c == '/' || c == '\\' || c == ' ') c = '_';
  if (id.size() > 6 && id.substr(id.size() - 6) == ".scene") id.resize(id.size() - 6);
  return id;
}

Result runScene(const Job& job, const Options& opt, const std::map<std::string, Known>& known) {
  Result r;
  r.id = job.id;
  glff::scene::Scene scene;
  std::vector<glff::scene::Diagnostic> diags;
  const bool ok = job.path.empty() ? glff::scene::parseScene(job.text, job.id, scene, diags)
                                   : glff::scene::loadScene(job.path, scene, diags);
  for (const auto& d : diags) r.diagnostics.push_back(d.to_string());
  if (!ok) {
    r.status = "error";
    r.detail = diags.empty() ? "cannot read the scene" : diags.front().to_string();
    return r;
  }
  r.header = scene.header;
  r.title = scene.header.title;
  r.tags = scene.header.tags;
  const RenderSettings rs = settingsOf(scene.header);
  Image mesa, ours;
  std::vector<double> mr, mt, gr, gt;
  for (int i = 0; i < opt.repeat; ++i) {
    mesa = renderMesa(rs, [&](MesaGL& gl) { glff::scene::replay(scene, gl); });
    ours = renderGlff(rs, [&](glff::Context& gl) { glff::scene::replay(scene, gl); });
    mr.push_back(mesa.renderMs);
    mt.push_back(mesa.totalMs);
    gr.push_back(ours.renderMs);
    gt.push_back(ours.totalMs);
  }
  r.mesaRender = median(mr);
  r.mesaTotal = median(mt);
  r.glffRender = median(gr);
  r.glffTotal = median(gt);
  r.mesaErrors = mesa.errors;
  r.glffErrors = ours.errors;
  // Undrawn pixels hold the clear colour, which the scene sets; take the corner pixel as a guess
  // only when both agree on it, else black.
  uint8_t clear[4] = {0, 0, 0, 0};
  if (!mesa.rgba8.empty() && !ours.rgba8.empty() && std::equal(mesa.rgba8.begin(), mesa.rgba8.begin() + 4, ours.rgba8.begin()))
    std::copy(mesa.rgba8.begin(), mesa.rgba8.begin() + 4, clear);
  r.stats = compare(mesa, ours, clear);

  const auto k = known.find(job.id);
  const int tolMax = k != known.end() ? std::max(k->second.max, scene.header.tolMax) : scene.header.tolMax;
  const int tolPixels = k != known.end() ? std::max(k->second.pixels, scene.header.tolPixels) : scene.header.tolPixels;
  const bool within = r.stats.differing == 0 ||
                      (r.stats.maxDiff <= tolMax && r.stats.differing <= tolPixels && r.stats.coverageMismatch == 0);
  const bool errorsAgree = r.mesaErrors == r.glffErrors;
  const bool withinHeader = r.stats.differing == 0 || (r.stats.maxDiff <= scene.header.tolMax &&
                                                       r.stats.differing <= scene.header.tolPixels &&
                                                       r.stats.coverageMismatch == 0);
  if (!within || !errorsAgree) {
    r.status = "fail";
    r.detail = !errorsAgree ? "GL error sequences differ" : r.stats.to_string();
  } else if (k != known.end() && withinHeader) {
    r.status = "fixed";  // listed as known, but now matches: the list must lose this entry
    r.detail = "listed in the known differences but within the scene's own tolerance now";
  } else {
    r.status = k != known.end() ? "known" : "pass";
    r.detail = k != known.end() ? k->second.reason : (r.stats.differing ? scene.header.tolReason : "");
  }
  // A generated scene that fails is written out, so that it can be rerun and reduced as a file.
  if (r.status == "fail" && job.path.empty()) {
    const std::string file = opt.out + "/" + safeName(job.id) + ".scene";
    std::filesystem::create_directories(opt.out);
    std::ofstream(file) << job.text;
    r.diagnostics.push_back("the generated scene is in " + file);
  }
  if (opt.images) {
    const std::string base = safeName(job.id);
    r.imgMesa = "images/" + base + "-mesa.png";
    r.imgGlff = "images/" + base + "-glff.png";
    r.imgDiff = "images/" + base + "-diff.png";
    std::string err;
    if (!writePng(opt.out + "/" + r.imgMesa, mesa, &err) || !writePng(opt.out + "/" + r.imgGlff, ours, &err) ||
        !writeDiffPng(opt.out + "/" + r.imgDiff, mesa, ours, clear, &err)) {
      r.status = "error";
      r.detail = err;
    }
  }
  return r;
}

// --- Reports ---

json toJson(const Result& r) {
  json j;
  j["scene"] = r.id;
  j["title"] = r.title;
  j["tags"] = r.tags;
  j["status"] = r.status;
  j["detail"] = r.detail;
  j["width"] = r.header.width;
  j["height"] = r.header.height;
  j["tolerance"] = {{"max", r.header.tolMax}, {"pixels", r.header.tolPixels}, {"reason", r.header.tolReason}};
  const DiffStats& s = r.stats;
  j["differing_pixels"] = s.differing;
  j["pixels_off_by_more_than_1"] = s.overOne;
  j["max_difference"] = s.maxDiff;
  j["psnr_db"] = std::isinf(s.psnr) ? json(nullptr) : json(s.psnr);
  j["coverage_mismatches"] = s.coverageMismatch;
  j["first_difference"] = s.firstX >= 0 ? json::array({s.firstX, s.firstY}) : json(nullptr);
  j["ms"] = {{"mesa_render", r.mesaRender}, {"mesa_total", r.mesaTotal}, {"glff_render", r.glffRender},
             {"glff_total", r.glffTotal}};
  j["gl_errors"] = {{"mesa", r.mesaErrors}, {"glff", r.glffErrors}};
  j["diagnostics"] = r.diagnostics;
  j["images"] = {{"mesa", r.imgMesa}, {"glff", r.imgGlff}, {"diff", r.imgDiff}};
  return j;
}

std::string htmlEscape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

void writeHtml(const std::string& path, const json& report) {
  std::ofstream f(path);
  f << "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>glff conformance report</title>\n"
       "<style>body{font-family:sans-serif;margin:1em}table{border-collapse:collapse}"
       "td,th{border:1px solid #ccc;padding:4px;vertical-align:top}th{cursor:pointer;background:#eee}"
       "img{image-rendering:pixelated;width:160px;border:1px solid #888}.fail,.error,.fixed{background:#fdd}"
       ".known{background:#ffd}.pass{background:#dfd}</style></head><body>\n";
  f << "<h1>glff against " << htmlEscape(report.value("reference", std::string())) << "</h1>\n";
  f << "<p id=\"summary\">" << htmlEscape(report.value("summary", std::string()))
    << ". Click a column heading to sort.</p>\n";
  f << "<table id=\"results\"><thead><tr><th>scene</th><th>status</th><th data-num>differing px</th>"
       "<th data-num>&gt;1/255 px</th><th data-num>max diff</th><th data-num>PSNR dB</th>"
       "<th data-num>coverage</th><th data-num>Mesa ms</th><th data-num>glff ms</th>"
       "<th>Mesa (reference)</th><th>glff</th><th>difference</th></tr></thead><tbody>\n";
  for (const json& r : report["scenes"]) {
    const std::string status = r.value("status", "");
    f << "<tr class=\"" << status << "\"><td><b>" << htmlEscape(r.value("scene", "")) << "</b><br>"
      << htmlEscape(r.value("title", "")) << "<br><small>" << htmlEscape(r.value("detail", "")) << "</small></td>";
    f << "<td>" << status << "</td><td>" << r.value("differing_pixels", 0) << "</td><td>"
      << r.value("pixels_off_by_more_than_1", 0) << "</td><td>" << r.value("max_difference", 0) << "</td><td>";
    if (r["psnr_db"].is_null()) f << "inf";
    else f << r["psnr_db"].get<double>();
    f << "</td><td>" << r.value("coverage_mismatches", 0) << "</td><td>" << r["ms"].value("mesa_render", 0.0)
      << "</td><td>" << r["ms"].value("glff_render", 0.0) << "</td>";
    for (const char* k : {"mesa", "glff", "diff"}) {
      const std::string img = r["images"].value(k, "");
      f << "<td>" << (img.empty() ? "" : "<img src=\"" + htmlEscape(img) + "\" alt=\"" + k + "\">") << "</td>";
    }
    f << "</tr>\n";
  }
  f << "</tbody></table>\n<script>\n"
       "document.querySelectorAll('#results th').forEach((th, col) => th.addEventListener('click', () => {\n"
       "  const body = document.querySelector('#results tbody');\n"
       "  const num = th.hasAttribute('data-num');\n"
       "  const dir = th.dataset.dir = th.dataset.dir === 'desc' ? 'asc' : 'desc';\n"
       "  const key = tr => { const t = tr.children[col].textContent; return num ? (t === 'inf' ? Infinity : parseFloat(t)) : t; };\n"
       "  const rows = [...body.rows].sort((a, b) => { const x = key(a), y = key(b); return (x < y ? -1 : x > y ? 1 : 0) * (dir === 'asc' ? 1 : -1); });\n"
       "  rows.forEach(r => body.appendChild(r));\n"
       "}));\n"
       "// report.html#sort=N opens sorted by column N, largest first (used by the headless test).\n"
       "const m = location.hash.match(/sort=(\\d+)/);\n"
       "if (m) document.querySelectorAll('#results th')[+m[1]].click();\n"
       "</script>\n</body></html>\n";
}

std::string summaryOf(const json& scenes) {
  std::map<std::string, int> n;
  for (const json& r : scenes) n[r.value("status", "")]++;
  std::ostringstream s;
  s << scenes.size() << " scenes: " << n["pass"] << " pass, " << n["known"] << " known, " << n["fail"] << " fail, "
    << n["fixed"] << " fixed (remove from the known list), " << n["error"] << " error";
  return s.str();
}

int exitStatus(const json& scenes) {
  int status = 0;
  for (const json& r : scenes) {
    const std::string s = r.value("status", "");
    if (s == "error") return 2;
    if (s == "fail" || s == "fixed") status = 1;
  }
  return status;
}

void printTable(const json& scenes, bool onlyProblems) {
  std::printf("%-58s %-6s %8s %6s %4s %8s %5s %9s %9s\n", "scene", "status", "diff px", ">1 px", "max", "PSNR", "cov",
              "Mesa ms", "glff ms");
  for (const json& r : scenes) {
    const std::string st = r.value("status", "");
    if (onlyProblems && (st == "pass" || st == "known")) continue;
    char psnr[16];
    if (r["psnr_db"].is_null()) std::snprintf(psnr, sizeof psnr, "inf");
    else std::snprintf(psnr, sizeof psnr, "%.1f", r["psnr_db"].get<double>());
    std::printf("%-58s %-6s %8d %6d %4d %8s %5d %9.2f %9.2f\n", r.value("scene", "").c_str(), st.c_str(),
                r.value("differing_pixels", 0), r.value("pixels_off_by_more_than_1", 0), r.value("max_difference", 0),
                psnr, r.value("coverage_mismatches", 0), r["ms"].value("mesa_render", 0.0),
                r["ms"].value("glff_render", 0.0));
    const bool detailIsDiagnostic = !r["diagnostics"].empty() && r["diagnostics"][0] == r.value("detail", "");
    if (st != "pass" && !r.value("detail", "").empty() && !detailIsDiagnostic)
      std::printf("    %s\n", r.value("detail", "").c_str());
    for (const auto& d : r["diagnostics"]) std::printf("    %s\n", d.get<std::string>().c_str());
  }
}

bool writeReports(const Options& opt, json& report) {
  report["summary"] = summaryOf(report["scenes"]);
  std::ofstream(opt.out + "/report.json") << report.dump(2) << "\n";
  writeHtml(opt.out + "/report.html", report);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      usage(stdout);
      return 0;
    }
    const OptionSpec* spec = nullptr;
    for (const OptionSpec& o : kOptions)
      if (a == o.name) spec = &o;
    // -jN as well as -j N, as make and ctest accept.
    if (!spec && a.size() > 2 && a.rfind("-j", 0) == 0) {
      if (!parseInt(a.c_str() + 2, opt.jobs)) {
        std::fprintf(stderr, "glff-diff: bad value for -j: %s\n", a.c_str() + 2);
        return 2;
      }
      continue;
    }
    if (!spec) {
      if (!a.empty() && a[0] == '-') {
        std::fprintf(stderr, "glff-diff: unknown option %s\n", a.c_str());
        usage(stderr);
        return 2;
      }
      opt.inputs.push_back(a);
      continue;
    }
    const char* value = nullptr;
    if (spec->arg) {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "glff-diff: %s needs %s\n", spec->name, spec->arg);
        return 2;
      }
      value = argv[++i];
    }
    if (!spec->apply(opt, value)) {
      std::fprintf(stderr, "glff-diff: bad value for %s: %s\n", spec->name, value ? value : "");
      return 2;
    }
  }
  std::error_code ec;
  fs::create_directories(opt.out + "/images", ec);
  if (ec) {
    std::fprintf(stderr, "glff-diff: cannot create %s: %s\n", opt.out.c_str(), ec.message().c_str());
    return 2;
  }

  if (!opt.merge.empty()) {
    json merged;
    merged["scenes"] = json::array();
    for (const std::string& m : opt.merge) {
      std::ifstream in(m);
      json part;
      try {
        in >> part;
      } catch (const std::exception& e) {
        std::fprintf(stderr, "glff-diff: %s: %s\n", m.c_str(), e.what());
        return 2;
      }
      merged["reference"] = part.value("reference", "");
      const std::string dir = fs::path(m).parent_path().string();
      for (json r : part["scenes"]) {
        for (const char* k : {"mesa", "glff", "diff"}) {
          const std::string img = r["images"].value(k, "");
          if (!img.empty()) r["images"][k] = fs::relative(fs::path(dir) / img, opt.out).string();
        }
        merged["scenes"].push_back(r);
      }
    }
    std::sort(merged["scenes"].begin(), merged["scenes"].end(),
              [](const json& a, const json& b) { return a.value("scene", "") < b.value("scene", ""); });
    writeReports(opt, merged);
    printTable(merged["scenes"], opt.quiet);
    std::printf("%s\n", merged.value("summary", "").c_str());
    return exitStatus(merged["scenes"]);
  }

  if (opt.inputs.empty() && opt.randomCount == 0) {
    usage(stderr);
    return 2;
  }
  // The driver must be chosen before Mesa creates its first context.
  setenv("GALLIUM_DRIVER", opt.driver.c_str(), 1);

  std::vector<Job> jobs;
  std::string knownFile = opt.known;
  for (const std::string& in : opt.inputs) {
    if (fs::is_directory(in)) {
      if (knownFile.empty() && fs::exists(fs::path(in) / "known-differences.txt"))
        knownFile = (fs::path(in) / "known-differences.txt").string();
      for (const auto& e : fs::recursive_directory_iterator(in))
        if (e.is_regular_file() && e.path().extension() == ".scene")
          jobs.push_back({fs::relative(e.path(), in).generic_string(), e.path().string(), ""});
    } else if (fs::exists(in)) {
      jobs.push_back({fs::path(in).filename().string(), in, ""});
    } else {
      std::fprintf(stderr, "glff-diff: %s: no such file or directory\n", in.c_str());
      return 2;
    }
  }
  for (uint32_t i = 0; i < opt.randomCount; ++i) {
    const uint32_t seed = opt.randomSeed + i;
    jobs.push_back({"random/" + std::to_string(seed), "", randomScene(seed)});
  }
  std::sort(jobs.begin(), jobs.end(), [](const Job& a, const Job& b) { return a.id < b.id; });
  if (!opt.only.empty()) {
    std::vector<Job> kept;
    for (const Job& j : jobs)
      if (std::find(opt.only.begin(), opt.only.end(), j.id) != opt.only.end()) kept.push_back(j);
    if (kept.size() != opt.only.size()) {
      std::fprintf(stderr, "glff-diff: --only names a scene that is not in the inputs\n");
      return 2;
    }
    jobs = kept;
  }
  std::vector<Job> mine;
  for (size_t i = 0; i < jobs.size(); ++i)
    if (static_cast<int>(i % opt.shardN) == opt.shardK - 1) mine.push_back(jobs[i]);

  std::map<std::string, Known> known;
  std::string err;
  if (!knownFile.empty() && !loadKnown(knownFile, known, err)) {
    std::fprintf(stderr, "glff-diff: %s\n", err.c_str());
    return 2;
  }

  json report;
  report["reference"] = mesaDescription();
  report["driver"] = opt.driver;
  report["shard"] = std::to_string(opt.shardK) + "/" + std::to_string(opt.shardN);
  std::vector<Result> results(mine.size());
  std::atomic<size_t> next{0}, done{0};
  std::mutex printMu;
  const bool tty = isatty(2) && !opt.quiet;
  const int jobsN = opt.jobs > 0 ? opt.jobs : std::max(1u, std::thread::hardware_concurrency());
  auto worker = [&] {
    for (size_t i; (i = next++) < mine.size();) {
      results[i] = runScene(mine[i], opt, known);
      const size_t d = ++done;
      std::lock_guard<std::mutex> lock(printMu);
      if (tty) std::fprintf(stderr, "\r[%zu/%zu] %-60s", d, mine.size(), mine[i].id.c_str());
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::min<int>(jobsN, static_cast<int>(mine.size())); ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (tty) std::fprintf(stderr, "\r%80s\r", "");

  report["scenes"] = json::array();
  for (const Result& r : results) report["scenes"].push_back(toJson(r));
  // A known entry naming no scene of this run is stale, unless this is a slice or a subset.
  if (opt.shardN == 1 && opt.only.empty())
    for (const auto& [path, k] : known)
      if (std::none_of(mine.begin(), mine.end(), [&](const Job& j) { return j.id == path; }) &&
          std::any_of(opt.inputs.begin(), opt.inputs.end(), [](const std::string& in) { return fs::is_directory(in); }))
        std::fprintf(stderr, "glff-diff: note: known difference %s names no scene here\n", path.c_str());
  writeReports(opt, report);
  printTable(report["scenes"], opt.quiet);
  std::printf("%s; reference %s (%s); report in %s/report.html\n", report.value("summary", "").c_str(),
              report.value("reference", "").c_str(), opt.driver.c_str(), opt.out.c_str());
  return exitStatus(report["scenes"]);
}
