// glff::Context itself: construction, the framebuffer, errors, flushing, state dumps.
#include <glff/context.h>

#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <set>
#include <sstream>

#include "context_impl.h"
#include "mesa_rules.h"
#include "pipeline.h"
#include "raster_threads.h"

namespace glff {

const char* version() { return "0.1.0"; }

void VertexBatch::clear() {
  for (auto* v : {&x, &y, &z, &w, &nx, &ny, &nz, &r, &g, &b, &a, &sr, &sg, &sb, &fog}) v->clear();
  edge.clear();
  for (auto* v : {&s0, &t0, &r0, &q0}) v->clear();
  element.clear();
  ref.clear();
  for (auto& attr : mat)
    if (!attr[0].empty())
      for (auto& comp : attr) comp.clear();
  prims.clear();
}

void VertexBatch::reserve(size_t n) {
  for (auto* v : {&x, &y, &z, &w, &nx, &ny, &nz, &r, &g, &b, &a, &sr, &sg, &sb, &fog}) v->reserve(n);
  edge.reserve(n);
}

void ContextImpl::syncRaster() {
  if (rasterThreads) rasterThreads->finish();
  rasterPending = false;
}

ContextImpl::~ContextImpl() { syncRaster(); }

MatrixStack& ContextImpl::currentStack() {
  switch (matrixMode) {
    case GL_PROJECTION: return projection;
    case GL_TEXTURE: return texture;
    default: return modelview;
  }
}

namespace {

std::string vec(const float* v, int n) {
  std::ostringstream s;
  s << "(";
  for (int i = 0; i < n; ++i) s << (i ? ", " : "") << v[i];
  s << ")";
  return s.str();
}

}  // namespace

std::string ContextImpl::to_string() const {
  std::ostringstream s;
  s << "lighting " << (lighting.enabled ? "on" : "off") << ", shade " << enumName(lighting.shadeModel)
    << ", normalize " << lighting.normalize << ", rescale " << lighting.rescaleNormal << "\n";
  s << "light model: ambient " << vec(lighting.model.ambient.data(), 4) << " local viewer "
    << lighting.model.localViewer << " two side " << lighting.model.twoSide << " " << enumName(lighting.model.colorControl)
    << "\n";
  for (int i = 0; i < kMaxLights; ++i) {
    const LightSource& l = lighting.lights[i];
    if (!l.enabled) continue;
    s << "light " << i << ": ambient " << vec(l.ambient.data(), 4) << " diffuse " << vec(l.diffuse.data(), 4)
      << " specular " << vec(l.specular.data(), 4) << " position(eye) " << vec(l.eyePosition.data(), 4)
      << " spot dir " << vec(l.spotDirection.data(), 3) << " exp " << l.spotExponent << " cutoff " << l.spotCutoff
      << " atten (" << l.constantAttenuation << ", " << l.linearAttenuation << ", " << l.quadraticAttenuation
      << ")\n";
  }
  for (int f = 0; f < 2; ++f) {
    const Material& m = lighting.material[f];
    s << (f ? "back" : "front") << " material: ambient " << vec(m.ambient.data(), 4) << " diffuse "
      << vec(m.diffuse.data(), 4) << " specular " << vec(m.specular.data(), 4) << " emission "
      << vec(m.emission.data(), 4) << " shininess " << m.shininess << "\n";
  }
  if (lighting.colorMaterialEnabled)
    s << "colour material " << enumName(lighting.colorMaterialFace) << " " << enumName(lighting.colorMaterialMode)
      << "\n";
  s << "modelview " << modelview.top().to_string() << "\nprojection " << projection.top().to_string() << "\n";
  return s.str();
}

void warnOnce(const std::string& message) {
  static std::mutex mu;
  static std::set<std::string> warned;
  std::lock_guard<std::mutex> lock(mu);
  if (warned.insert(message).second) std::fprintf(stderr, "glff: warning: %s\n", message.c_str());
}

void warnUnimplemented(const char* name, const char* consequence) {
  warnOnce(std::string(name) + " is not implemented; " + consequence);
}

const char* precisionName(Precision p) {
  switch (p) {
    case Precision::Precise: return "precise";
    case Precision::Fast: return "fast";
    default: return "mesa";
  }
}

bool parsePrecision(const char* name, Precision& out) {
  for (Precision p : {Precision::Mesa, Precision::Precise, Precision::Fast})
    if (name && std::string(name) == precisionName(p)) {
      out = p;
      return true;
    }
  return false;
}

namespace {

Precision resolvePrecision(Precision p) {
  if (p != Precision::Default) return p;
  const char* env = std::getenv("GLFF_PRECISION");
  if (!env) return Precision::Mesa;
  Precision chosen;
  if (parsePrecision(env, chosen)) return chosen;
  warnOnce(std::string("GLFF_PRECISION=") + env + " is not mesa, precise or fast; using mesa");
  return Precision::Mesa;
}

}  // namespace

Context::Context(const ContextConfig& config) : impl_(std::make_unique<ContextImpl>()) {
  ContextImpl& c = *impl_;
  c.owner = this;
  c.config = config;
  c.config.precision = resolvePrecision(config.precision);
  // GL 1.5 table 6.10: light 0 is white; the others are black.
  c.lighting.lights[0].diffuse = {1, 1, 1, 1};
  c.lighting.lights[0].specular = {1, 1, 1, 1};
  c.modelview.stack.assign(1, Matrix());
  c.modelview.maxDepth = kModelviewStackDepth;
  c.projection.stack.assign(1, Matrix());
  c.projection.maxDepth = kProjectionStackDepth;
  c.texture.stack.assign(1, Matrix());
  c.texture.maxDepth = kTextureStackDepth;
  c.batch.reserve(8192);  // enough for most glBegin/glEnd blocks without regrowing
}

Context::~Context() = default;

void Context::setFramebuffer(int width, int height, ColorStorage storage) {
  ContextImpl& c = *impl_;
  c.flushVertices();
  c.fb.allocate(width, height, storage, c.config.depthBits);
  if (!c.viewportInitialised) {
    // The first MakeCurrent sets the viewport and scissor to the window (_mesa_make_current):
    // the viewport clamped to MAX_VIEWPORT_DIMS as glViewport is, the scissor box not.
    c.viewport.setRect(0, 0, width, height);
    c.scissor.x = c.scissor.y = 0;
    c.scissor.width = width;
    c.scissor.height = height;
    c.viewportInitialised = true;
  }
}

Precision Context::precision() const { return impl_->config.precision; }

int Context::width() const { return impl_->fb.width; }
int Context::height() const { return impl_->fb.height; }
ColorStorage Context::colorStorage() const { return impl_->fb.storage; }
int Context::depthBits() const { return impl_->fb.depthBits; }

const void* Context::colorBuffer() {
  impl_->flushVertices();
  if (impl_->fb.storage == ColorStorage::Unorm8) return impl_->fb.color8.data();
  return impl_->fb.colorF.data();
}

const uint32_t* Context::depthBuffer() {
  impl_->flushVertices();
  return impl_->fb.hasDepth() ? impl_->fb.depth.data() : nullptr;
}

namespace {

// Copies the colour buffer out as T per channel, converting each stored channel with `convert`.
template <class T, class Convert>
void readColor(ContextImpl& c, T* dst, bool yUp, Convert convert) {
  c.flushVertices();
  const Framebuffer& fb = c.fb;
  for (int row = 0; row < fb.height; ++row) {
    const int src = yUp ? fb.height - 1 - row : row;
    T* out = dst + static_cast<size_t>(row) * fb.width * 4;
    for (size_t i = 0; i < static_cast<size_t>(fb.width) * 4; ++i) out[i] = convert(static_cast<size_t>(src) * fb.width * 4 + i);
  }
}

}  // namespace

void Context::readRGBA8(uint8_t* dst, bool yUp) {
  const Framebuffer& fb = impl_->fb;
  readColor(*impl_, dst, yUp, [&fb](size_t i) {
    return fb.storage == ColorStorage::Unorm8 ? fb.color8[i] : mesa::floatToUnorm8(fb.colorF[i]);
  });
}

void Context::readRGBAFloat(float* dst, bool yUp) {
  const Framebuffer& fb = impl_->fb;
  readColor(*impl_, dst, yUp,
            [&fb](size_t i) { return fb.storage == ColorStorage::Float ? fb.colorF[i] : fb.color8[i] / 255.0f; });
}

void Context::setFlushCallback(std::function<void()> onFlush) { impl_->onFlush = std::move(onFlush); }

std::string Context::to_string() const { return impl_->to_string(); }

}  // namespace glff
