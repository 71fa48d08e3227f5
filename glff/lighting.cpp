// Lighting stage: the per-vertex lighting of lighting_kernel.h, dispatched to the instruction set
// the CPU has (lanes.h: AVX-512 16 vertices at a time, AVX2 8, else scalar), the fast precision
// mode's kernels, the general path, the precise mode (double, below) and the vertex colour clamp.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <immintrin.h>

#include "lighting_kernel.h"

namespace glff {

namespace {

// Precision::Fast, scalar: Mesa's log2, 2^f from a cubic (relative error under 8e-5), the half and
// eye vectors normalised with the CPU's reciprocal square root estimate and one Newton step; the
// light vector, whose dot products decide the spot cone and the lit side, stays exact. (Scalar
// only: the estimate's bits differ between SSE and AVX-512.)
struct FastMath {
  template <bool Fma, class L>
  [[gnu::always_inline]] static float pow(float x, float y) {
    static_assert(L::W == 1);
    if (std::fabs(x) < 1.17549435e-38f) return 0.0f;
    float t = mesa::log2ApproxT<Fma>(x) * y;
    t = t < -126.0f ? -126.0f : (t > 127.0f ? 127.0f : t);
    if (t != t) return t;
    const float ip = lanes::Scalar::floorClamped(t), f = t - ip;
    const float p = ((0.0779072226f * f + 0.226233534f) * f + 0.695776742f) * f + 0.999927886f;
    return p * std::bit_cast<float>(static_cast<uint32_t>(static_cast<int>(ip) + 127) << 23);
  }
  template <class L>
  [[gnu::always_inline]] static float rsq(float x) { return mesa::rsq(x); }
  template <class L>
  [[gnu::always_inline]] static float rsqHalf(float x) {
#if defined(__SSE__)
    const float a = std::fabs(x);
    const float y = _mm_cvtss_f32(_mm_rsqrt_ss(_mm_set_ss(a)));
    return y * (1.5f - 0.5f * a * y * y);
#else
    return mesa::rsq(x);
#endif
  }
};

using Kernel = void (*)(const DerivedState&, const VertexBatch&, VertexOutputs&);

// The scalar kernels, each twice: with llvmpipe's fused multiply-adds in pow (compiled for FMA)
// and without.
template <class K, class M>
#if defined(__x86_64__) || defined(__i386__)
[[gnu::target("fma")]]
#endif
void lightKernelFma(const DerivedState& ds, const VertexBatch& in, VertexOutputs& out, size_t begin, size_t end) {
  lightKernel<lanes::Scalar, true, K, M>(ds, in, out, begin, end);
}

template <class K, class M>
void lightKernelNoFma(const DerivedState& ds, const VertexBatch& in, VertexOutputs& out, size_t begin, size_t end) {
  lightKernel<lanes::Scalar, false, K, M>(ds, in, out, begin, end);
}

template <class M, int... I>
constexpr std::array<std::array<LightRangeKernel, sizeof...(I)>, 2> kernelTable(std::integer_sequence<int, I...>) {
  return {{{&lightKernelNoFma<KeyFor<I>, M>...}, {&lightKernelFma<KeyFor<I>, M>...}}};
}

constexpr auto kKernels = kernelTable<MesaMath>(std::make_integer_sequence<int, 32>{});
constexpr auto kFastKernels = kernelTable<FastMath>(std::make_integer_sequence<int, 32>{});

// --- Precision::Precise: the GL 1.5 equation (section 2.14.1) in double, in eye space ---
// (Written apart from conformance/exact_lighting.cpp on purpose: that evaluator is the oracle this
// mode is tested against, and must not share its code.)

using glm::dvec3;

dvec3 unit(const dvec3& v) {
  const double l = glm::length(v);
  return l > 0 ? v / l : dvec3(0);
}

void lightVerticesPrecise(const DerivedState& ds, const VertexBatch& in, VertexOutputs& out) {
  const Lighting& L = *ds.lighting;
  const glm::dmat4 M = glm::dmat4(glm::make_mat4(ds.eyeFromObject->m));
  // n' = n M^-1 for the row normal: the inverse transpose of the upper 3x3 on the column normal.
  const glm::dmat3 normalFromObject = glm::transpose(glm::inverse(glm::dmat3(M)));
  const glm::dmat3 inv = glm::inverse(glm::dmat3(M));
  // GL_RESCALE_NORMAL: 1 / |third row of M^-1| (section 2.11.3).
  const double rescale = 1.0 / glm::length(dvec3(inv[0][2], inv[1][2], inv[2][2]));
  const auto& tracked = ds.key.tracked;
  const auto& varyingMat = ds.key.varyingMat;
  const int faces = ds.key.twoSide ? 2 : 1;
  for (size_t v = 0; v < in.size(); ++v) {
    const glm::dvec4 e = M * glm::dvec4(in.x[v], in.y[v], in.z[v], in.w[v]);
    const dvec3 V = dvec3(e) / e.w;
    dvec3 n = normalFromObject * dvec3(in.nx[v], in.ny[v], in.nz[v]);
    if (L.normalize) n = unit(n);
    else if (L.rescaleNormal) n *= rescale;
    const double vc[4] = {in.r[v], in.g[v], in.b[v], in.a[v]};
    for (int f = 0; f < faces; ++f) {
      const Material& mat = L.material[f];
      const unsigned pv = tracked[f] | varyingMat[f];
      // A property of this vertex: the vertex colour where colour material tracks it, else its
      // glMaterial between vertices, else the state.
      auto prop = [&](int p, int c) -> double {
        if (tracked[f] & (1u << p)) return vc[c];
        if (varyingMat[f] & (1u << p)) return in.mat[2 * p + f][c][v];
        return mat.property(p)[c];
      };
      const double shininess = (pv & kMatShininess) ? in.mat[8 + f][0][v] : mat.shininess;
      const dvec3 N = f ? -n : n;
      double primary[3], secondary[3] = {0, 0, 0};
      for (int c = 0; c < 3; ++c) primary[c] = prop(3, c) + prop(0, c) * L.model.ambient[c];
      for (const LightSource& l : L.lights) {
        if (!l.enabled) continue;
        const dvec3 P(l.eyePosition[0], l.eyePosition[1], l.eyePosition[2]);
        dvec3 VP;
        double att = 1;
        if (l.eyePosition[3] != 0) {
          const dvec3 d = P / static_cast<double>(l.eyePosition[3]) - V;
          const double dist = glm::length(d);
          VP = unit(d);
          att = 1.0 / (l.constantAttenuation + l.linearAttenuation * dist + l.quadraticAttenuation * dist * dist);
        } else {
          VP = unit(P);
        }
        double spot = 1;
        if (l.spotCutoff != 180.0f) {
          const double c = -glm::dot(VP, unit(dvec3(l.spotDirection[0], l.spotDirection[1], l.spotDirection[2])));
          spot = c >= std::cos(l.spotCutoff * M_PI / 180.0) ? std::pow(std::max(c, 0.0), double(l.spotExponent)) : 0.0;
        }
        const double nl = glm::dot(N, VP);
        const dvec3 eye = L.model.localViewer ? unit(-V) : dvec3(0, 0, 1);
        const dvec3 h = unit(VP + eye);
        const double spec = nl > 0 ? std::pow(std::max(glm::dot(N, h), 0.0), shininess) : 0.0;
        for (int c = 0; c < 3; ++c) {
          const double a = prop(0, c) * l.ambient[c];
          const double d = std::max(nl, 0.0) * prop(1, c) * l.diffuse[c];
          const double s = spec * prop(2, c) * l.specular[c];
          primary[c] += att * spot * (a + d);
          (ds.key.separateSpecular ? secondary[c] : primary[c]) += att * spot * s;
        }
      }
      auto& prim = out.color[f ? kBackPrimary : kFrontPrimary];
      for (int c = 0; c < 3; ++c) prim[c][v] = static_cast<float>(primary[c]);
      prim[3][v] = static_cast<float>(prop(1, 3));
      if (ds.key.separateSpecular) {
        auto& sec = out.color[f ? kBackSecondary : kFrontSecondary];
        for (int c = 0; c < 3; ++c) sec[c][v] = static_cast<float>(secondary[c]);
        sec[3][v] = 1.0f;
      }
    }
  }
}

}  // namespace

VertexIsa hostVertexIsa() {
  static const VertexIsa isa = [] {
    VertexIsa best = VertexIsa::Scalar;
    for (VertexIsa i : {VertexIsa::Avx2, VertexIsa::Avx512})
      if (vertexIsaSupported(i)) best = i;
    if (const char* env = std::getenv("GLFF_ISA")) {
      for (VertexIsa i : {VertexIsa::Scalar, VertexIsa::Avx2, VertexIsa::Avx512})
        if (std::strcmp(env, vertexIsaName(i)) == 0 && i < best) best = i;
    }
    return best;
  }();
  return isa;
}

bool vertexIsaSupported(VertexIsa isa) {
#if defined(__x86_64__) || defined(__i386__)
  switch (isa) {
    case VertexIsa::Scalar: return true;
    case VertexIsa::Avx2:
      return vertexKernelsAvx2(false) && __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case VertexIsa::Avx512:
      return vertexKernelsAvx512(false) && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("fma");
  }
#endif
  return isa == VertexIsa::Scalar;
}

const VertexKernels* vertexKernels(VertexIsa isa) {
  const bool fma = mesa::hostHasFma();
  switch (isa) {
    case VertexIsa::Avx2: return vertexKernelsAvx2(fma);
    case VertexIsa::Avx512: return vertexKernelsAvx512(fma);
    default: return nullptr;
  }
}

const char* vertexIsaName(VertexIsa isa) {
  switch (isa) {
    case VertexIsa::Avx2: return "avx2";
    case VertexIsa::Avx512: return "avx512";
    default: return "scalar";
  }
}

void lightVerticesWith(VertexIsa isa, const DerivedState& ds, const VertexBatch& in, VertexOutputs& out) {
  if (ds.precision == Precision::Precise) return lightVerticesPrecise(ds, in, out);
  if (ds.key.backProductQuirk) return lightVerticesGeneral(ds, in, out);  // Mesa's quirk in fast mode too
  // GLFF_GENERAL_LIGHTING=1: every Mesa-precision draw on the general path (the corpus test
  // corpus_general_lighting shows it gives the specialised kernels' images).
  static const bool forceGeneral = [] {
    const char* e = std::getenv("GLFF_GENERAL_LIGHTING");
    return e && *e && *e != '0';
  }();
  if (forceGeneral && ds.precision == Precision::Mesa) return lightVerticesGeneral(ds, in, out);
  const int bits = staticKeyBits(RuntimeKey(ds.key));
  const bool fma = mesa::hostHasFma();
  const size_t n = in.size();
  size_t done = 0;
  if (ds.precision != Precision::Fast && isa != VertexIsa::Scalar) {
    // Whole groups of lanes in the vector kernel, the rest in the scalar one: the same bits.
    const VertexKernels* k = vertexKernels(isa);
    done = n - n % static_cast<size_t>(k->lanes);
    if (done) k->light[bits](ds, in, out, 0, done);
  }
  const auto& table = ds.precision == Precision::Fast ? kFastKernels : kKernels;
  if (done < n) table[fma ? 1 : 0][bits](ds, in, out, done, n);
}

int lightingKernelIndex(const LightingKey& key) { return staticKeyBits(RuntimeKey(key)); }

void lightVertices(const DerivedState& ds, const VertexBatch& in, VertexOutputs& out) {
  lightVerticesWith(hostVertexIsa(), ds, in, out);
}

void lightVerticesGeneral(const DerivedState& ds, const VertexBatch& in, VertexOutputs& out) {
  if (mesa::hostHasFma()) lightKernelFma<RuntimeKey, MesaMath>(ds, in, out, 0, in.size());
  else lightKernelNoFma<RuntimeKey, MesaMath>(ds, in, out, 0, in.size());
}

void clampColors(const DerivedState& ds, VertexOutputs& out, size_t n) {
  // do_clamp_vertex_color (draw_llvm.c): every colour output to [0,1] after the vertex shader.
  const bool back = ds.key.enabled && ds.key.twoSide;
  const bool secondary = ds.colorSum;
  for (int slot = 0; slot < 4; ++slot) {
    if ((slot >= kBackPrimary && !back) || ((slot & 1) && !secondary)) continue;
    for (auto& ch : out.color[slot])
      for (size_t i = 0; i < n; ++i) ch[i] = mesa::clamp01(ch[i]);
  }
}

}  // namespace glff
