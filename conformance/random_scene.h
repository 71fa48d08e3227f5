// Scenes generated from a seed, so conformance runs can cover far more combinations of state than
// anyone writes by hand. The same seed always gives the same scene text (scene-file syntax).
#pragma once

#include <cstdint>
#include <string>

namespace glff::conformance {

std::string randomScene(uint32_t seed);

}  // namespace glff::conformance
