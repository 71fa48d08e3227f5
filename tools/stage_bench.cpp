// Microbenchmarks of the pipeline's stages (Google Benchmark): the lighting kernel per lighting key
// and per instruction set the CPU has, the transform, triangle rasterization, glClear, and a plain
// structure-of-arrays lighting loop as the yardstick issue 9 sets the kernel against (the same
// equation for positional, attenuated, specular lights, written the obvious way, with llvmpipe's
// polynomial pow so that it vectorises).
//
//   glff-stage-bench [--benchmark_filter=REGEX] ...   (glff only; glff-bench compares with Mesa)
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include <glff/context.h>

#include "context_impl.h"
#include "mesa_rules.h"
#include "pipeline.h"
#include "raster.h"
#include "validate.h"

namespace {

using namespace glff;

constexpr size_t kVertices = 16384;

// The lighting keys measured: what the state asks for, in the words of the GL calls.
enum Key { kDirectional, kPositional, kSpot, kTwoSide, kLocalViewer, kColorMaterial, kKeys };
const char* const kKeyNames[] = {"directional", "positional+attenuation", "spot", "two-side", "local-viewer",
                                 "color-material"};

void setUp(Context& gl, Key key, int lights) {
  gl.setFramebuffer(64, 64, ColorStorage::Unorm8);
  gl.Enable(GL_LIGHTING);
  gl.Materialf(GL_FRONT_AND_BACK, GL_SHININESS, 40);
  const GLfloat spec[] = {0.8f, 0.8f, 0.8f, 1};
  gl.Materialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
  if (key == kTwoSide) gl.LightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
  if (key == kLocalViewer) gl.LightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
  if (key == kColorMaterial) gl.Enable(GL_COLOR_MATERIAL);
  for (int l = 0; l < lights; ++l) {
    const GLenum L = GL_LIGHT0 + l;
    gl.Enable(L);
    const float a = 6.2831853f * l / lights;
    const GLfloat pos[] = {2 * std::cos(a), 2 * std::sin(a), 1.5f, key == kDirectional ? 0.0f : 1.0f};
    gl.Lightfv(L, GL_POSITION, pos);
    gl.Lightfv(L, GL_SPECULAR, spec);
    if (key != kDirectional) {
      gl.Lightf(L, GL_CONSTANT_ATTENUATION, 0.8f);
      gl.Lightf(L, GL_LINEAR_ATTENUATION, 0.1f);
      gl.Lightf(L, GL_QUADRATIC_ATTENUATION, 0.05f);
    }
    if (key == kSpot) {
      const GLfloat dir[] = {-pos[0], -pos[1], -pos[2]};
      gl.Lightfv(L, GL_SPOT_DIRECTION, dir);
      gl.Lightf(L, GL_SPOT_CUTOFF, 60);
      gl.Lightf(L, GL_SPOT_EXPONENT, 10);
    }
  }
}

void fillBatch(VertexBatch& b, size_t n) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1, 1);
  for (size_t i = 0; i < n; ++i) {
    const float x = u(rng), y = u(rng), z = u(rng), len = std::sqrt(x * x + y * y + z * z) + 1e-3f;
    b.x.push_back(x);
    b.y.push_back(y);
    b.z.push_back(z);
    b.w.push_back(1);
    b.nx.push_back(x / len);
    b.ny.push_back(y / len);
    b.nz.push_back(z / len);
    for (auto* c : {&b.r, &b.g, &b.b, &b.a}) c->push_back(0.5f + 0.5f * u(rng));
  }
}

// A context in a lighting state, its derived state and a batch of vertices with room for outputs.
struct VertexFixture {
  Context gl;
  DerivedState ds;
  VertexBatch b;
  VertexOutputs out;
  VertexFixture(Key key, int lights, bool normalize) {
    setUp(gl, key, lights);
    if (normalize) gl.Enable(GL_NORMALIZE);
    validate(gl.impl(), ds);
    fillBatch(b, kVertices);
    out.resize(b.size(), true, false);
  }
};

// BM_Lighting/key/lights/isa: vertices lit per second.
void BM_Lighting(benchmark::State& state) {
  const Key key = static_cast<Key>(state.range(0));
  const int lights = static_cast<int>(state.range(1));
  const VertexIsa isa = static_cast<VertexIsa>(state.range(2));
  if (!vertexIsaSupported(isa)) {
    state.SkipWithError("instruction set not on this CPU");
    return;
  }
  VertexFixture f(key, lights, false);
  const DerivedState& ds = f.ds;
  const VertexBatch& b = f.b;
  VertexOutputs& out = f.out;
  transformVertices(ds, b, out);
  mesa::DenormalMode restore;
  mesa::DenormalMode::set(true);
  for (auto _ : state) {
    lightVerticesWith(isa, ds, b, out);
    benchmark::DoNotOptimize(out.color[0][0].data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(kVertices));
  state.SetLabel(std::string(kKeyNames[key]) + ", " + std::to_string(lights) + " lights, " + vertexIsaName(isa));
}

void lightingArgs(benchmark::internal::Benchmark* b) {
  for (int isa = 0; isa < 3; ++isa) {
    for (int key = 0; key < kKeys; ++key) b->Args({key, 8, isa});
    for (int lights : {0, 1, 2, 4}) b->Args({kPositional, lights, isa});
  }
}
BENCHMARK(BM_Lighting)->Apply(lightingArgs);

// Compiled for the best instruction set the CPU has (target_clones) at -O3, as a plain loop would be.
__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"))) void plainSoaLighting(
    const VertexBatch& b, const float (&lp)[8][3], std::vector<float>& r, std::vector<float>& g, std::vector<float>& bl) {
  const int lights = 8;
  for (size_t i = 0; i < kVertices; ++i) r[i] = g[i] = bl[i] = 0.2f;
  for (int l = 0; l < lights; ++l) {
    for (size_t i = 0; i < kVertices; ++i) {
      const float vx = lp[l][0] - b.x[i], vy = lp[l][1] - b.y[i], vz = lp[l][2] - b.z[i];
      const float d2 = vx * vx + vy * vy + vz * vz, inv = 1.0f / std::sqrt(d2), d = d2 * inv;
      const float att = 1.0f / (0.8f + 0.1f * d + 0.05f * d2);
      const float nl = (b.nx[i] * vx + b.ny[i] * vy + b.nz[i] * vz) * inv;
      const float hx = vx * inv, hy = vy * inv, hz = vz * inv + 1.0f;
      const float hinv = 1.0f / std::sqrt(hx * hx + hy * hy + hz * hz);
      const float nh = (b.nx[i] * hx + b.ny[i] * hy + b.nz[i] * hz) * hinv;
      const float s = nl > 0 ? mesa::powT<false>(nh > 0 ? nh : 0.0f, 40.0f) : 0.0f;
      const float dif = (nl > 0 ? nl : 0.0f) * att;
      r[i] += dif * 0.3f + s * att * 0.4f;
      g[i] += dif * 0.25f + s * att * 0.4f;
      bl[i] += dif * 0.35f + s * att * 0.4f;
    }
  }
}

// The yardstick: the same positional lights in a plain loop over arrays, one light at a time.
void BM_PlainSoaReference(benchmark::State& state) {
  constexpr int lights = 8;
  VertexBatch b;
  fillBatch(b, kVertices);
  std::vector<float> r(kVertices), g(kVertices), bl(kVertices);
  float lp[8][3];
  for (int l = 0; l < lights; ++l) {
    const float a = 6.2831853f * l / lights;
    lp[l][0] = 2 * std::cos(a);
    lp[l][1] = 2 * std::sin(a);
    lp[l][2] = 1.5f - 3.0f;
  }
  for (auto _ : state) {
    plainSoaLighting(b, lp, r, g, bl);
    benchmark::DoNotOptimize(r.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(kVertices));
  state.SetLabel("8 positional attenuated specular lights");
}
BENCHMARK(BM_PlainSoaReference);


void BM_Transform(benchmark::State& state) {
  VertexFixture f(kPositional, 8, true);
  const DerivedState& ds = f.ds;
  const VertexBatch& b = f.b;
  VertexOutputs& out = f.out;
  for (auto _ : state) {
    transformVertices(ds, b, out);
    viewportAndClipMask(ds, out, b.size());
    benchmark::DoNotOptimize(out.win[0].data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(kVertices));
}
BENCHMARK(BM_Transform);

// Triangles of about `range(0)` pixels each over a 512x512 depth-tested RGBA8 buffer.
void BM_RasterTriangles(benchmark::State& state) {
  const float side = std::sqrt(2.0f * static_cast<float>(state.range(0)));
  Context gl;
  gl.setFramebuffer(512, 512, ColorStorage::Unorm8);
  gl.Enable(GL_DEPTH_TEST);
  ContextImpl& c = gl.impl();
  DerivedState ds;
  validate(c, ds);
  const RasterState rs = makeRasterState(c, ds);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0, 512 - side);
  std::vector<ClipVertex> v(3 * 1024);
  for (size_t i = 0; i < v.size(); i += 3) {
    const float x = u(rng), y = u(rng), z = u(rng) / 512;
    const float xs[3] = {x, x + side, x}, ys[3] = {y, y, y + side};
    for (int k = 0; k < 3; ++k) {
      ClipVertex& p = v[i + k];
      std::memset(&p, 0, sizeof p);
      p.win[0] = xs[k];
      p.win[1] = ys[k];
      p.win[2] = z;
      p.win[3] = 1;
      for (int ch = 0; ch < 4; ++ch) p.color[kFrontPrimary][ch] = 0.25f * static_cast<float>(k + ch % 2);
    }
  }
  for (auto _ : state) {
    gl.Clear(GL_DEPTH_BUFFER_BIT);
    for (size_t i = 0; i < v.size(); i += 3) rasterTriangle(rs, v[i], v[i + 1], v[i + 2], v[i + 2], true);
  }
  state.SetItemsProcessed(state.iterations() * 1024);
  state.SetLabel(vertexIsaName(hostVertexIsa()));
}
BENCHMARK(BM_RasterTriangles)->Arg(2)->Arg(32)->Arg(512)->Arg(8192);

void BM_Clear(benchmark::State& state) {
  Context gl;
  gl.setFramebuffer(static_cast<int>(state.range(0)), static_cast<int>(state.range(0)), ColorStorage::Unorm8);
  for (auto _ : state) gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  state.SetBytesProcessed(state.iterations() * state.range(0) * state.range(0) * 8);
}
BENCHMARK(BM_Clear)->Arg(512)->Arg(2048);

}  // namespace

BENCHMARK_MAIN();
