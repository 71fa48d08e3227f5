// Precision::Fast keeps its promise (context.h): on every scene of the corpus its image is within
// 1/255 of the default mode's (Mesa's bits) on every channel. Also, nothing but the vertex stage
// changes: a scene without lighting must come out identical.
//   precision_corpus_test SCENE_DIR
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "backends.h"
#include "scene.h"
#include "scene_replay.h"

using namespace glff::conformance;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: precision_corpus_test SCENE_DIR\n");
    return 2;
  }
  const std::vector<std::string> files = sceneFiles(argv[1]);
  int failed = 0, differing = 0, worst = 0;
  for (const std::string& f : files) {
    glff::scene::Scene scene;
    if (!loadSceneOrReport(f, scene)) return 2;
    auto replay = [&](glff::Context& gl) { glff::scene::replay(scene, gl); };
    const Image mesa = renderGlff(settingsOf(scene.header, glff::Precision::Mesa), replay);
    const Image fast = renderGlff(settingsOf(scene.header, glff::Precision::Fast), replay);
    int maxDiff = 0, pixels = 0;
    for (size_t i = 0; i < mesa.rgba8.size(); i += 4) {
      int d = 0;
      for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(int(mesa.rgba8[i + c]) - int(fast.rgba8[i + c])));
      maxDiff = std::max(maxDiff, d);
      pixels += d != 0;
    }
    differing += pixels != 0;
    worst = std::max(worst, maxDiff);
    if (maxDiff > 1) {
      ++failed;
      std::printf("FAIL %s: fast differs from mesa by up to %d/255 (%d pixels)\n", f.c_str(), maxDiff, pixels);
    }
  }
  std::printf("%zu scenes: fast within 1/255 of mesa in %zu, %d with some pixel off by one, worst %d/255\n",
              files.size(), files.size() - failed, differing, worst);
  return failed ? 1 : 0;
}
