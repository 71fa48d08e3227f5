// The stiff and extreme lighting cases of the stability test and the accuracy report: GL state
// that pushes the equation to its limits (n.h -> 1 at shininess 128, grazing light, normals of
// length 1e-18 and 1e18, a light on a vertex, huge attenuation, near-singular modelviews, a spot
// of 1 degree, coordinates of 1e5), and random states. Each vertex is drawn as one flat-shaded
// point into a one-row float framebuffer, so pixel k holds vertex k's clamped colour exactly: the
// projection puts vertex k on pixel k without touching the eye-space geometry lighting sees, and
// the same measurement works for glff and for Mesa, whose vertex results are not visible otherwise.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "backends.h"
#include "exact_lighting.h"

namespace glff::conformance {

struct StiffCase {
  std::string name;
  // GL state: called on both backends (templated lambdas through two std::functions).
  std::function<void(MesaGL&)> mesaSetup;
  std::function<void(glff::Context&)> glffSetup;
  std::vector<ExactVertex> vertices;
  bool random = false;  // one of the random states
};

// The named cases, then `randomStates` random states of 16 vertices each.
std::vector<StiffCase> stiffCases(int randomStates = 60);

// The per-vertex colours as drawn (rgbaF of a vertices.size() x 1 float image; renderMs timed).
Image renderStiffMesa(const StiffCase& c);
Image renderStiffGlff(const StiffCase& c, glff::Precision precision);

// The double-precision evaluator's colours for every vertex, in the case's state.
std::vector<ExactColors> exactStiffColors(const StiffCase& c);

}  // namespace glff::conformance
