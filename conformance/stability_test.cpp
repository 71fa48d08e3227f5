// Numerical stability: per-vertex lit colours from glff (in each precision mode) and from Mesa
// (llvmpipe) against the double-precision evaluator of the GL equation (exact_lighting.cpp), on
// the stiff and extreme cases and the random states of stiff_cases.h.
//
// Checks, per case: no NaN or Inf in any framebuffer from finite input; glff's default mode gives
// Mesa's colours bit for bit; Precision::Precise is within 1e-6 of the evaluator on every channel
// the evaluator defines. Prints the table of docs/numerical-stability.md.
//   stability_test [--markdown] [--verbose]
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "stiff_cases.h"

using namespace glff::conformance;
using glff::Precision;

namespace {

constexpr double kPreciseBound = 1e-6;  // the promise of Precision::Precise (context.h)

struct Measured {
  double glffErr = 0, mesaErr = 0, preciseErr = 0, fastErr = 0;
  int nonFinite = 0, bitDiffs = 0, compared = 0;
  int undefined = 0;  // channels whose exact value is not a number (0/0, inf*0)
};

Measured measure(const StiffCase& cs, bool verbose) {
  const Image mesa = renderStiffMesa(cs);
  const Image ours = renderStiffGlff(cs, Precision::Mesa);
  const Image precise = renderStiffGlff(cs, Precision::Precise);
  const Image fast = renderStiffGlff(cs, Precision::Fast);
  const std::vector<ExactColors> exact = exactStiffColors(cs);
  Measured m;
  for (size_t k = 0; k < cs.vertices.size(); ++k) {
    for (int c = 0; c < 4; ++c) {
      const size_t i = k * 4 + c;
      const float g = ours.rgbaF[i], r = mesa.rgbaF[i], p = precise.rgbaF[i], f = fast.rgbaF[i];
      for (float x : {g, r, p, f}) m.nonFinite += !std::isfinite(x);
      const bool differs = std::memcmp(&g, &r, sizeof g) != 0;
      m.bitDiffs += differs;
      ++m.compared;
      // The float framebuffer holds the colour sum: primary plus separate specular, each clamped.
      const double e = exact[k].front[c] + (c < 3 ? exact[k].frontSecondary[c] : 0.0);
      if (verbose)
        std::printf("  %s: vertex %zu channel %d glff %.9g Mesa %.9g precise %.9g fast %.9g exact %.9g\n",
                    cs.name.c_str(), k, c, g, r, p, f, e);
      if (!std::isfinite(e)) {  // the exact value is undefined (0/0): nothing to measure
        ++m.undefined;
        continue;
      }
      m.glffErr = std::max(m.glffErr, std::fabs(g - e));
      m.mesaErr = std::max(m.mesaErr, std::fabs(r - e));
      m.preciseErr = std::max(m.preciseErr, std::fabs(p - e));
      m.fastErr = std::max(m.fastErr, std::fabs(f - e));
    }
  }
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  bool markdown = false, verbose = false;
  for (int i = 1; i < argc; ++i) {
    markdown |= std::string(argv[i]) == "--markdown";
    verbose |= std::string(argv[i]) == "--verbose";
  }
  int failures = 0, nonFinite = 0;
  Measured worst;  // over the random states
  if (markdown)
    std::printf("| case | glff (mesa) max error | Mesa max error | glff = Mesa bits | precise | fast |\n"
                "| --- | --- | --- | --- | --- | --- |\n");
  int randomStates = 0;
  for (const StiffCase& cs : stiffCases()) {
    const Measured m = measure(cs, verbose);
    nonFinite += m.nonFinite;
    const bool preciseOk = m.preciseErr <= kPreciseBound;
    if (cs.random) {
      ++randomStates;
      worst.glffErr = std::max(worst.glffErr, m.glffErr);
      worst.mesaErr = std::max(worst.mesaErr, m.mesaErr);
      worst.preciseErr = std::max(worst.preciseErr, m.preciseErr);
      worst.fastErr = std::max(worst.fastErr, m.fastErr);
      worst.bitDiffs += m.bitDiffs;
      worst.compared += m.compared;
    } else if (markdown) {
      std::string note = m.undefined ? " (" + std::to_string(m.undefined) + " channels undefined)" : "";
      std::printf("| %s%s | %.3g | %.3g | %d/%d | %.3g | %.3g |\n", cs.name.c_str(), note.c_str(), m.glffErr,
                  m.mesaErr, m.compared - m.bitDiffs, m.compared, m.preciseErr, m.fastErr);
    } else {
      std::printf("%-52s glff %.3g  Mesa %.3g  identical %d/%d  precise %.3g  fast %.3g%s%s\n", cs.name.c_str(),
                  m.glffErr, m.mesaErr, m.compared - m.bitDiffs, m.compared, m.preciseErr, m.fastErr,
                  m.nonFinite ? "  NON-FINITE" : "", preciseOk ? "" : "  PRECISE ABOVE 1e-6");
    }
    if (m.bitDiffs || m.nonFinite || !preciseOk) {
      ++failures;
      if (cs.random)
        std::printf("%s: %d channels differ from Mesa, %d non-finite, precise error %.3g\n", cs.name.c_str(),
                    m.bitDiffs, m.nonFinite, m.preciseErr);
    }
  }
  if (markdown)
    std::printf("| %d random states (16 vertices each), worst | %.3g | %.3g | %d/%d | %.3g | %.3g |\n", randomStates,
                worst.glffErr, worst.mesaErr, worst.compared - worst.bitDiffs, worst.compared, worst.preciseErr,
                worst.fastErr);
  else
    std::printf("%-52s glff %.3g  Mesa %.3g  identical %d/%d  precise %.3g  fast %.3g\n", "random states, worst",
                worst.glffErr, worst.mesaErr, worst.compared - worst.bitDiffs, worst.compared, worst.preciseErr,
                worst.fastErr);
  std::printf("%d cases, %d failed\n", static_cast<int>(stiffCases().size()), failures);
  if (nonFinite) std::printf("non-finite values in a framebuffer: %d\n", nonFinite);
  return failures ? 1 : 0;
}
