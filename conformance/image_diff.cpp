#include "image_diff.h"

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <sstream>
#include <vector>

namespace glff::conformance {

std::string DiffStats::to_string() const {
  std::ostringstream s;
  s << differing << " differing px, " << overOne << " off by >1, max " << maxDiff << "/255, ";
  if (std::isinf(psnr)) s << "PSNR inf";
  else s << "PSNR " << psnr << " dB";
  s << ", coverage mismatches " << coverageMismatch;
  if (firstX >= 0) s << ", first at (" << firstX << "," << firstY << ")";
  return s.str();
}

namespace {

bool isClear(const uint8_t* p, const uint8_t clear[4]) { return std::memcmp(p, clear, 4) == 0; }

}  // namespace

DiffStats compare(const Image& a, const Image& b, const uint8_t clear[4]) {
  DiffStats d;
  d.pixels = a.width * a.height;
  if (a.width != b.width || a.height != b.height || a.rgba8.size() != b.rgba8.size()) {
    d.differing = d.pixels;
    d.maxDiff = 255;
    return d;
  }
  double se = 0;
  for (int i = 0; i < d.pixels; ++i) {
    const uint8_t* p = &a.rgba8[static_cast<size_t>(i) * 4];
    const uint8_t* q = &b.rgba8[static_cast<size_t>(i) * 4];
    int m = 0;
    for (int c = 0; c < 4; ++c) {
      const int diff = std::abs(int(p[c]) - int(q[c]));
      m = std::max(m, diff);
      if (c < 3) se += double(diff) * diff;
    }
    if (m > 0) {
      if (d.differing == 0) {
        d.firstX = i % a.width;
        d.firstY = i / a.width;
      }
      ++d.differing;
    }
    if (m > 1) ++d.overOne;
    d.maxDiff = std::max(d.maxDiff, m);
    if (isClear(p, clear) != isClear(q, clear)) ++d.coverageMismatch;
    if (!a.rgbaF.empty() && !b.rgbaF.empty()) {
      bool bits = false;
      for (int c = 0; c < 4; ++c) {
        const float x = a.rgbaF[static_cast<size_t>(i) * 4 + c], y = b.rgbaF[static_cast<size_t>(i) * 4 + c];
        if (std::memcmp(&x, &y, sizeof x) != 0) bits = true;
        d.floatMaxDiff = std::max(d.floatMaxDiff, double(std::fabs(x - y)));
      }
      if (bits) ++d.floatDiffering;
    }
  }
  const double mse = se / (3.0 * d.pixels);
  d.psnr = mse == 0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(255.0 * 255.0 / mse);
  return d;
}

namespace {

bool writeRgba(const std::string& path, int w, int h, const std::vector<uint8_t>& rowsBottomUp, std::string* error) {
  auto out = OIIO::ImageOutput::create(path);
  if (!out) {
    if (error) *error = "cannot create " + path + ": " + OIIO::geterror();
    return false;
  }
  OIIO::ImageSpec spec(w, h, 4, OIIO::TypeDesc::UINT8);
  if (!out->open(path, spec)) {
    if (error) *error = "cannot open " + path + ": " + out->geterror();
    return false;
  }
  // PNG rows run top down: start at the last row and step backwards.
  const OIIO::stride_t stride = static_cast<OIIO::stride_t>(w) * 4;
  const uint8_t* last = rowsBottomUp.data() + stride * (h - 1);
  const bool ok = out->write_image(OIIO::TypeDesc::UINT8, last, OIIO::AutoStride, -stride);
  if (!ok && error) *error = "cannot write " + path + ": " + out->geterror();
  out->close();
  return ok;
}

}  // namespace

bool writePng(const std::string& path, const Image& img, std::string* error) {
  return writeRgba(path, img.width, img.height, img.rgba8, error);
}

bool writeDiffPng(const std::string& path, const Image& a, const Image& b, const uint8_t clear[4], std::string* error) {
  if (a.width != b.width || a.height != b.height || a.rgba8.size() != b.rgba8.size()) {
    if (error) *error = "images differ in size";
    return false;
  }
  std::vector<uint8_t> heat(a.rgba8.size());
  for (size_t i = 0; i < a.rgba8.size(); i += 4) {
    int m = 0;
    for (int c = 0; c < 4; ++c) m = std::max(m, std::abs(int(a.rgba8[i + c]) - int(b.rgba8[i + c])));
    uint8_t* h = &heat[i];
    if (isClear(&a.rgba8[i], clear) != isClear(&b.rgba8[i], clear)) {
      h[0] = 0, h[1] = 128, h[2] = 255;
    } else if (m == 0) {
      h[0] = h[1] = h[2] = 0;
    } else {
      // 1/255 is dim yellow; 16/255 and more full red.
      const double t = std::min(1.0, std::log2(double(m)) / 4.0);
      h[0] = 255;
      h[1] = static_cast<uint8_t>(200 * (1.0 - t));
      h[2] = 0;
    }
    h[3] = 255;
  }
  return writeRgba(path, a.width, a.height, heat, error);
}

}  // namespace glff::conformance
