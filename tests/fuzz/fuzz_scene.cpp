// fuzz_scene.cpp -- libFuzzer entry point: parse any bytes; when they parse, the dump must re-parse
// to an equal scene, and replaying into a recorder must not crash.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "../recorder.h"
#include "scene.h"
#include "scene_replay.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace glff::scene;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  Scene s;
  std::vector<Diagnostic> errors;
  const bool ok = parseScene(text, "fuzz.scene", s, errors);
  if (ok != errors.empty()) std::abort();
  for (const auto& e : errors) {
    if (e.line < 1 || e.column < 1 || e.message.empty()) std::abort();
    (void)e.to_string();
  }
  std::string printed = dump(s);  // prints whatever parsed, even with errors
  if (!ok) return 0;
  Scene again;
  std::vector<Diagnostic> errors2;
  if (!parseScene(printed, "dump.scene", again, errors2) || !(again == s)) {
    std::fprintf(stderr, "round trip failed:\n%s\n", printed.c_str());
    for (const auto& e : errors2) std::fprintf(stderr, "%s\n", e.to_string().c_str());
    std::abort();
  }
  if (dump(again) != printed) std::abort();
  // Replay everything but the solid shapes (glu_shapes.h geometry is not under test here and a
  // 1000x1000 sphere would only slow the fuzzer down).
  Scene flat = s;
  std::erase_if(flat.statements, [](const Statement& st) {
    return st.kind == Statement::Glu && st.entry > static_cast<int>(GluShape::Ortho2D);
  });
  testing::Recorder r;
  r.limit = 64;  // the calls still run, only recording stops
  replay(flat, r);
  return 0;
}
