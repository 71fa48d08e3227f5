// The main job: the lecture's lit teapot (the "OpenGL Lighting" slide: light at (1,10,-1,1), red
// ambient/diffuse, white specular, shininess 50, local viewer, two-sided), in both variants of the
// "Lighting Coordinates" slide — rotating object (light given before glRotate) and rotating view
// (light given after it) — rendered with glff and with Mesa's OSMesa at the size asked for
// (512x512 by default), written as PNGs with their difference, and reported with timings.
//
//   glff-lecture [--out DIR] [--size N] [--scenes DIR]
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "backends.h"
#include "image_diff.h"
#include "scene.h"
#include "scene_replay.h"

namespace {

using namespace glff::conformance;

// The slide's code lives in the scene corpus, so the main job and the conformance tests run the
// very same calls.
const char* const kVariants[][2] = {
    {"rotating-object", "lecture/04-opengl-example-rotating-object.scene"},
    {"rotating-view", "lecture/05-opengl-example-rotating-view.scene"},
};

}  // namespace

int main(int argc, char** argv) {
  std::string outDir = "out";
  std::string scenes = GLFF_SCENE_DIR;
  int size = 512;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) outDir = argv[++i];
    else if (a == "--size" && i + 1 < argc) size = std::atoi(argv[++i]);
    else if (a == "--scenes" && i + 1 < argc) scenes = argv[++i];
    else {
      std::fprintf(stderr, "usage: %s [--out DIR] [--size N] [--scenes DIR]\n", argv[0]);
      return 2;
    }
  }
  if (size < 1 || size > 16384) {
    std::fprintf(stderr, "glff-lecture: --size must be 1..16384\n");
    return 2;
  }
  std::filesystem::create_directories(outDir);
  std::printf("reference: %s\n", mesaDescription().c_str());
  RenderSettings rs;
  rs.width = rs.height = size;
  const uint8_t clear[4] = {26, 26, 38, 255};
  for (const auto& [variant, file] : kVariants) {
    glff::scene::Scene scene;
    if (!loadSceneOrReport(scenes + "/" + file, scene)) return 2;
    const Image mesa = renderMesa(rs, [&](MesaGL& gl) { glff::scene::replay(scene, gl); });
    const Image ours = renderGlff(rs, [&](glff::Context& gl) { glff::scene::replay(scene, gl); });
    const DiffStats d = compare(mesa, ours, clear);
    std::string err;
    const std::string base = outDir + "/lecture-" + variant;
    if (!writePng(base + "-mesa.png", mesa, &err) || !writePng(base + "-glff.png", ours, &err) ||
        !writeDiffPng(base + "-diff.png", mesa, ours, clear, &err)) {
      std::fprintf(stderr, "%s\n", err.c_str());
      return 2;
    }
    std::printf("%-16s %s\n", variant, d.to_string().c_str());
    std::printf("%-16s render: glff %.2f ms, Mesa %.2f ms (ratio %.1fx); with context: glff %.2f ms, Mesa %.2f ms\n",
                "", ours.renderMs, mesa.renderMs, mesa.renderMs / ours.renderMs, ours.totalMs, mesa.totalMs);
    std::printf("%-16s wrote %s-{mesa,glff,diff}.png\n", "", base.c_str());
  }
  return 0;
}
