// Comparison of two renders of one scene, and the images a person looks at.
#pragma once

#include <string>

#include "backends.h"

namespace glff::conformance {

struct DiffStats {
  int pixels = 0;             // pixels compared
  int differing = 0;          // pixels where any channel differs
  int overOne = 0;            // pixels where some channel differs by more than 1/255
  int maxDiff = 0;            // largest channel difference, in 1/255
  double psnr = 0;            // over RGB, infinite when identical
  int coverageMismatch = 0;   // pixels one side drew (differs from the clear colour) and the other not
  int floatDiffering = 0;     // float buffers: pixels whose float bits differ
  double floatMaxDiff = 0;    // float buffers: largest absolute channel difference
  int firstX = -1, firstY = -1;  // the first differing pixel (GL coordinates, y up)
  std::string to_string() const;
};

// `clear` is the RGBA8 value of an undrawn pixel, for the coverage count.
DiffStats compare(const Image& reference, const Image& test, const uint8_t clear[4]);

// Writes `img` (rows bottom-up) as a PNG; returns false with a message on failure.
bool writePng(const std::string& path, const Image& img, std::string* error);
// A heat map of |reference - test|: black where equal, yellow to red with the size of the
// largest channel difference, blue where only one side covers the pixel.
bool writeDiffPng(const std::string& path, const Image& reference, const Image& test, const uint8_t clear[4],
                  std::string* error);

}  // namespace glff::conformance
