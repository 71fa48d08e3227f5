#include "backends.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace glff::conformance {

namespace {

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void toBytes(Image& img) {
  img.rgba8.resize(img.rgbaF.size());
  for (size_t i = 0; i < img.rgbaF.size(); ++i) {
    const float c = img.rgbaF[i];
    img.rgba8[i] = c > 0.0f ? (c < 1.0f ? static_cast<uint8_t>(c * 255.0f + 0.5f) : 255) : 0;
  }
}

}  // namespace

RenderSettings settingsOf(const glff::scene::Header& h, glff::Precision precision) {
  RenderSettings rs;
  rs.width = h.width;
  rs.height = h.height;
  rs.depthBits = h.depthBits;
  rs.floatBuffer = h.floatBuffer;
  rs.precision = precision;
  return rs;
}

std::vector<std::string> sceneFiles(const std::string& dir) {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".scene") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

bool loadSceneOrReport(const std::string& path, glff::scene::Scene& out) {
  std::vector<glff::scene::Diagnostic> diags;
  if (glff::scene::loadScene(path, out, diags)) return true;
  for (const auto& d : diags) std::fprintf(stderr, "%s\n", d.to_string().c_str());
  if (diags.empty()) std::fprintf(stderr, "%s: cannot read the file\n", path.c_str());
  return false;
}

Image renderMesa(const RenderSettings& s, const std::function<void(MesaGL&)>& scene) {
  Image img;
  img.width = s.width;
  img.height = s.height;
  const auto t0 = std::chrono::steady_clock::now();
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, s.depthBits, 0, 0, nullptr);
  if (!ctx) return img;
  const size_t n = static_cast<size_t>(s.width) * s.height * 4;
  std::vector<uint8_t> buf8;
  if (s.floatBuffer) {
    img.rgbaF.assign(n, 0.0f);
    OSMesaMakeCurrent(ctx, img.rgbaF.data(), GL_FLOAT, s.width, s.height);
  } else {
    img.rgba8.assign(n, 0);
    OSMesaMakeCurrent(ctx, img.rgba8.data(), GL_UNSIGNED_BYTE, s.width, s.height);
  }
  MesaGL gl;
  const auto t1 = std::chrono::steady_clock::now();
  scene(gl);
  glFinish();
  img.renderMs = msSince(t1);
  for (GLenum e; (e = glGetError()) != GL_NO_ERROR && img.errors.size() < 16;) img.errors.push_back(e);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(ctx);
  img.totalMs = msSince(t0);
  if (s.floatBuffer) toBytes(img);
  return img;
}

Image renderGlff(const RenderSettings& s, const std::function<void(glff::Context&)>& scene) {
  Image img;
  img.width = s.width;
  img.height = s.height;
  const auto t0 = std::chrono::steady_clock::now();
  glff::ContextConfig config;
  config.depthBits = s.depthBits >= 24 ? 24 : s.depthBits >= 16 ? 16 : 0;
  config.precision = s.precision;
  glff::Context ctx(config);
  ctx.setFramebuffer(s.width, s.height, s.floatBuffer ? ColorStorage::Float : ColorStorage::Unorm8);
  const auto t1 = std::chrono::steady_clock::now();
  scene(ctx);
  ctx.Finish();
  img.renderMs = msSince(t1);
  for (GLenum e; (e = ctx.GetError()) != GL_NO_ERROR && img.errors.size() < 16;) img.errors.push_back(e);
  const size_t n = static_cast<size_t>(s.width) * s.height * 4;
  if (s.floatBuffer) {
    img.rgbaF.resize(n);
    ctx.readRGBAFloat(img.rgbaF.data(), true);
    toBytes(img);
  } else {
    img.rgba8.resize(n);
    ctx.readRGBA8(img.rgba8.data(), true);
  }
  img.totalMs = msSince(t0);
  return img;
}

std::string mesaDescription() {
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
  if (!ctx) return "OSMesa unavailable";
  uint8_t px[4 * 4];
  OSMesaMakeCurrent(ctx, px, GL_UNSIGNED_BYTE, 2, 2);
  std::string d = std::string(reinterpret_cast<const char*>(glGetString(GL_RENDERER))) + ", OpenGL " +
                  reinterpret_cast<const char*>(glGetString(GL_VERSION));
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(ctx);
  return d;
}

}  // namespace glff::conformance
