// Lighting stage: the GL 1.5 lighting equation (section 2.14.1) per vertex,
//
//   c = e_cm + a_cm*a_cs + sum_i att_i * spot_i * (a_cm*a_cli + (n.VP_i) d_cm*d_cli
//                                                  + f_i (n.h_i)^s_rm s_cm*s_cli)
//
// evaluated in the order and with the arithmetic of the vertex program Mesa builds for it
// (ffvertex_prog.c build_lighting, calculate_light_attenuation; prog_to_nir.c ptn_lit) as llvmpipe
// runs it. Note that GL's specular term uses the half vector h = VP + (0,0,1) (or VP - eye with a
// local viewer), not the reflection vector r of the Phong model.
//
// One kernel, two ways to run it: lightKernel<StaticKey<...>> is specialised on the lighting key
// (the compiler drops what the state does not ask for); lightKernel<RuntimeKey> is the general path
// that reads the same flags at run time. Both execute the same operations, so they give the same
// bits; tests/lighting_test.cpp checks that for every key.
#include <algorithm>
#include <bit>
#include <cmath>

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <immintrin.h>

#include "mesa_rules.h"
#include "pipeline.h"

namespace glff {

namespace {

// perVertexMaterial: some material property comes from the vertex (colour material or glMaterial
// between vertices) rather than from the state. backQuirk: LightingKey::backProductQuirk, which
// only the general kernel handles.
struct RuntimeKey {
  bool twoSide, separate, localViewer, shininessZero, perVertexMaterial, backQuirk;
  explicit RuntimeKey(const LightingKey& k)
      : twoSide(k.twoSide),
        separate(k.separateSpecular),
        localViewer(k.localViewer),
        shininessZero(k.shininessZero),
        perVertexMaterial((k.tracked[0] | k.tracked[1] | k.varyingMat[0] | k.varyingMat[1]) != 0),
        backQuirk(k.backProductQuirk) {}
};

template <bool TwoSide, bool Separate, bool LocalViewer, bool ShininessZero, bool PerVertexMaterial>
struct StaticKey {
  static constexpr bool twoSide = TwoSide, separate = Separate, localViewer = LocalViewer,
                        shininessZero = ShininessZero, perVertexMaterial = PerVertexMaterial, backQuirk = false;
  explicit StaticKey(const LightingKey&) {}
};

// The temporaries of the vertex program Mesa 22.3 builds for lighting (ffvertex_prog.c
// build_lighting), followed as far as the back face's light products read them. Mesa writes a back
// product taken from the vertex with write mask X only (`emit_op2(p, OPCODE_MUL, tmp, 1, ...)`,
// the face index where the mask belongs; the 23.1 NIR rewrite removed it), so its green and blue
// are whatever that register held: an earlier value of the program, or nothing (undefined).
// get_temp takes the lowest free register, reserve_temp keeps it for the whole program, and
// release_temp frees it; only the y and z components matter here.
struct FfvpTemps {
  uint32_t inUse = 0, reserved = 0;
  float y[32], z[32];
  FfvpTemps() {
    std::fill(std::begin(y), std::end(y), mesa::undefinedValue());
    std::fill(std::begin(z), std::end(z), mesa::undefinedValue());
  }
  int get() {
    const int i = std::countr_one(inUse) & 31;
    inUse |= 1u << i;
    return i;
  }
  int reserve() {
    const int i = get();
    reserved |= 1u << i;
    return i;
  }
  void release(int i) {
    if (i >= 0 && !((reserved >> i) & 1u)) inUse &= ~(1u << i);
  }
  void write(int i, float yy, float zz) {
    y[i] = yy;
    z[i] = zz;
  }
  // emit_normalize_vec3's scratch register: its x only.
  void normalizeScratch() { release(get()); }
};

// max(x, 0) as NIR fmax: NaN gives 0.
inline float max0(float x) { return x > 0.0f ? x : 0.0f; }

// The arithmetic the kernel is built with. MesaMath is llvmpipe's (the default precision mode).
// FastMath (Precision::Fast) keeps Mesa's log2 but takes 2^f from a cubic (relative error under
// 8e-5), and normalises the half vector and the eye vector with the CPU's reciprocal square root
// estimate and one Newton step; the light vector, whose dot products decide the spot cone and the
// lit side, stays exact.
struct MesaMath {
  template <bool Fma>
  [[gnu::always_inline]] static float pow(float x, float y) { return mesa::powT<Fma>(x, y); }
  static float rsq(float x) { return mesa::rsq(x); }
  static float rsqHalf(float x) { return mesa::rsq(x); }
};

struct FastMath {
  template <bool Fma>
  [[gnu::always_inline]] static float pow(float x, float y) {
    if (std::fabs(x) < 1.17549435e-38f) return 0.0f;
    float t = mesa::log2ApproxT<Fma>(x) * y;
    t = t < -126.0f ? -126.0f : (t > 127.0f ? 127.0f : t);
    if (t != t) return t;
    const float ip = std::floor(t), f = t - ip;
    const float p = ((0.0779072226f * f + 0.226233534f) * f + 0.695776742f) * f + 0.999927886f;
    return p * std::bit_cast<float>(static_cast<uint32_t>(static_cast<int>(ip) + 127) << 23);
  }
  static float rsq(float x) { return mesa::rsq(x); }
  static float rsqHalf(float x) {
#if defined(__SSE__)
    const float a = std::fabs(x);
    const float y = _mm_cvtss_f32(_mm_rsqrt_ss(_mm_set_ss(a)));
    return y * (1.5f - 0.5f * a * y * y);
#else
    return mesa::rsq(x);
#endif
  }
};

// The LIT instruction (ptn_lit): (1, max(d.x,0), d.x <= 0 ? 0 : pow(max(d.y,0), clamp(d.w)), 1).
template <bool Fma, class M = MesaMath>
[[gnu::always_inline]] inline float litSpecular(float nL, float nH, float shininess) {
  if (0.0f >= nL) return 0.0f;
  // prog_to_nir's LIT clamps the exponent as fmax(fmin(w, 128), -128); llvmpipe's min and max are
  // x86's minps/maxps, which give the second operand when the first is NaN: a NaN shininess is 128.
  float s = shininess < 128.0f ? shininess : 128.0f;
  s = s > -128.0f ? s : -128.0f;
  return M::template pow<Fma>(max0(nH), s);
}

template <bool Fma, class K, class M = MesaMath>
[[gnu::always_inline]] inline void lightKernel(const DerivedState& ds, const VertexBatch& in, VertexOutputs& out) {
  const K k(ds.key);
  const size_t n = in.size();
  const int faces = k.twoSide ? 2 : 1;
  const auto& tracked = ds.key.tracked;
  const auto& varyingMat = ds.key.varyingMat;

  for (size_t v = 0; v < n; ++v) {
    const float N[3] = {out.nrm[0][v], out.nrm[1][v], out.nrm[2][v]};
    float V[3] = {0, 0, 0};
    if (ds.key.needVertexPosition) {
      V[0] = out.pos[0][v];
      V[1] = out.pos[1][v];
      V[2] = out.pos[2][v];
    }
    const float vc[4] = {in.r[v], in.g[v], in.b[v], in.a[v]};

    // The material properties this vertex gives itself (get_material): the vertex colour where
    // colour material tracks it, else the vertex's glMaterial value. pv: which, per face.
    unsigned pv[2] = {0, 0};
    float mv[2][5][4];
    if (k.perVertexMaterial) {
      for (int f = 0; f < faces; ++f) {
        pv[f] = tracked[f] | varyingMat[f];
        for (int prop = 0; prop < 5; ++prop) {
          const unsigned bit = 1u << prop;
          if (tracked[f] & bit) {
            for (int c = 0; c < 4; ++c) mv[f][prop][c] = vc[c];
          } else if (varyingMat[f] & bit) {
            for (int c = 0; c < 4; ++c) mv[f][prop][c] = in.mat[2 * prop + f][c][v];
          }
        }
      }
    }

    // Scene colour per face (get_scenecolor): a constant, or lm_ambient*a_cm + e_cm per vertex
    // when the ambient, diffuse or emission comes from the vertex.
    float col[2][3], alpha[2], colS[2][3] = {{0, 0, 0}, {0, 0, 0}};
    for (int f = 0; f < faces; ++f) {
      const unsigned t = pv[f];
      if (t & (kMatAmbient | kMatDiffuse | kMatEmission)) {
        const float* amb = (t & kMatAmbient) ? mv[f][0] : ds.materialAmbient[f];
        const float* emi = (t & kMatEmission) ? mv[f][3] : ds.emission[f];
        for (int c = 0; c < 3; ++c) col[f][c] = mesa::mad(ds.lightModelAmbient[c], amb[c], emi[c]);
        alpha[f] = (t & kMatDiffuse) ? mv[f][1][3] : ds.sceneColor[f][3];
      } else {
        for (int c = 0; c < 3; ++c) col[f][c] = ds.sceneColor[f][c];
        alpha[f] = ds.sceneColor[f][3];
      }
    }

    // The normalised eye vector for a local viewer, once per vertex.
    float eyeHat[3] = {0, 0, 0};
    if (k.localViewer && !k.shininessZero) {
      const float s = M::rsqHalf(mesa::dp3(V, V));
      for (int c = 0; c < 3; ++c) eyeHat[c] = V[c] * s;
    }

    // The registers the program takes before its light loop: the transformed normal (unless the
    // raw input serves) and its normalisation, lit, dots, the colour accumulators.
    FfvpTemps T;
    int eyeTemp = -1, eyeHatTemp = -1;
    if (k.backQuirk) {
      if (ds.key.eyeSpace || ds.key.normalize || !ds.key.rescale) {
        T.reserve();
        if (ds.key.normalize) T.normalizeScratch();
      }
      T.get();  // lit
      T.get();  // dots
      T.get();  // _col0
      if (k.separate) T.get();
      T.get();  // _bfc0
      if (k.separate) T.get();
    }

    for (int li = 0; li < ds.key.lightCount; ++li) {
      const LightDerived& L = ds.lights[li];
      // VP_pli: unit vector from the vertex to the light.
      float VP[3], d2 = 0, rs = 0;
      int tVP = -1, tDist = -1, tAtt = -1, tHalf = -1;
      if (L.positional) {
        for (int c = 0; c < 3; ++c) VP[c] = L.P[c] - V[c];
        d2 = mesa::dp3(VP, VP);
        rs = M::rsq(d2);
        for (float& c : VP) c *= rs;
        if (k.backQuirk) {
          if (eyeTemp < 0) eyeTemp = T.reserve();
          tVP = T.get();
          tDist = T.get();
          T.write(tVP, VP[1], VP[2]);
          T.write(tDist, rs, rs);
        }
      } else {
        for (int c = 0; c < 3; ++c) VP[c] = L.VPinf[c];
      }
      // Attenuation (calculate_light_attenuation): spot factor, then 1/(k0 + k1 d + k2 d^2).
      bool hasAtt = false;
      float att = 1.0f;
      float spotAtt = 0.0f;
      if (L.spot) {
        const float negVP[3] = {-VP[0], -VP[1], -VP[2]};
        const float spot = mesa::dp3(negVP, L.spotDir);
        const float inside = L.cosCutoff < spot ? 1.0f : 0.0f;  // strict, as nir_slt
        const float spotPow = M::template pow<Fma>(std::fabs(spot), L.spotExponent);
        spotAtt = inside * spotPow;
        att = spotAtt;
        hasAtt = true;
        if (k.backQuirk) {
          const int tSpot = T.get(), tSlt = T.get();
          tAtt = T.get();
          T.write(tSpot, spotPow, spotPow);
          T.write(tSlt, inside, inside);
          T.write(tAtt, spotAtt, spotAtt);
          T.release(tSpot);
          T.release(tSlt);
        }
      }
      if (L.attenuated) {
        // After NIR's rewrites frcp(frsq a) -> fsqrt a and fsqrt a * fsqrt a -> |a|, the distance
        // vector (1, d, d^2) is (rs*d, d, |d2|), dotted with (k0, k1, k2) from the last component.
        const float d = std::sqrt(std::fabs(d2));
        const float dist[3] = {rs * d, d, std::fabs(d2)};
        const float den = mesa::dp3(L.k, dist);
        const float distAtt = 1.0f / den;
        att = L.spot ? distAtt * spotAtt : distAtt;
        hasAtt = true;
        if (k.backQuirk) {
          if (tAtt < 0) tAtt = T.get();
          T.write(tDist, L.spot ? distAtt : den, L.spot ? distAtt : den);
          T.write(tAtt, att, att);
        }
      }
      if (k.backQuirk) T.release(tDist);

      // h_i, always normalised.
      float H[3] = {0, 0, 0};
      if (!k.shininessZero) {
        if (k.localViewer) {
          for (int c = 0; c < 3; ++c) H[c] = VP[c] - eyeHat[c];
          const float s = M::rsqHalf(mesa::dp3(H, H));
          for (float& c : H) c *= s;
          if (k.backQuirk) {
            if (eyeHatTemp < 0) {  // get_eye_position_normalized, the first time
              if (eyeTemp < 0) eyeTemp = T.reserve();
              eyeHatTemp = T.reserve();
              T.normalizeScratch();
            }
            tHalf = T.get();
            T.normalizeScratch();
            T.write(tHalf, H[1], H[2]);
          }
        } else if (!L.positional) {
          for (int c = 0; c < 3; ++c) H[c] = L.Hinf[c];
        } else {
          H[0] = VP[0];
          H[1] = VP[1];
          H[2] = VP[2] + 1.0f;
          const float s = M::rsqHalf(mesa::dp3(H, H));
          for (float& c : H) c *= s;
          if (k.backQuirk) {
            tHalf = T.get();
            T.normalizeScratch();
            T.write(tHalf, H[1], H[2]);
          }
        }
      }
      const float nL = mesa::dp3(N, VP);
      const float nH = k.shininessZero ? nL : mesa::dp3(N, H);

      for (int f = 0; f < faces; ++f) {
        // The back face lights the negated normal: dots = -(n.VP, n.h), the back shininess.
        const float dx = f ? -nL : nL;
        const float dy = f ? -nH : nH;
        const unsigned t = pv[f];
        float amb[3], dif[3], spe[3];
        for (int c = 0; c < 3; ++c) {
          amb[c] = (t & kMatAmbient) ? L.ambient[c] * mv[f][0][c] : L.prodAmbient[f][c];
          dif[c] = (t & kMatDiffuse) ? L.diffuse[c] * mv[f][1][c] : L.prodDiffuse[f][c];
          spe[c] = (t & kMatSpecular) ? L.specular[c] * mv[f][2][c] : L.prodSpecular[f][c];
        }
        if (k.backQuirk) {
          // Each product from the vertex takes a register, ambient, diffuse, specular in turn;
          // the front face's are written whole and freed before the back face takes its own.
          float* prod[3] = {amb, dif, spe};
          int regs[3] = {-1, -1, -1};
          for (int q = 0; q < 3; ++q) {
            if (!(t & (1u << q))) continue;
            regs[q] = T.get();
            if (f == 0) {
              T.write(regs[q], prod[q][1], prod[q][2]);
            } else {
              prod[q][1] = T.y[regs[q]];
              prod[q][2] = T.z[regs[q]];
            }
          }
          for (int r : regs) T.release(r);
        }
        const float shininess = (t & kMatShininess) ? mv[f][4][0] : ds.shininess[f];
        float lx, ly, lz;
        if (hasAtt) {
          // Real LIT even with shininess 0: the exponent is then n.VP itself (a Mesa quirk:
          // dots are all n.VP when material_shininess_is_zero).
          const float shin = k.shininessZero ? dx : shininess;
          lx = att;
          ly = max0(dx) * att;
          lz = litSpecular<Fma, M>(dx, dy, shin) * att;
          for (int c = 0; c < 3; ++c) col[f][c] = mesa::mad(lx, amb[c], col[f][c]);
        } else {
          if (k.shininessZero) {
            // emit_degenerate_lit: (n.VP)^0 is 1 where the light reaches the surface.
            ly = max0(dx);
            lz = 0.0f < dx ? 1.0f : 0.0f;
          } else {
            ly = max0(dx);
            lz = litSpecular<Fma, M>(dx, dy, shininess);
          }
          for (int c = 0; c < 3; ++c) col[f][c] = amb[c] + col[f][c];
        }
        for (int c = 0; c < 3; ++c) col[f][c] = mesa::mad(ly, dif[c], col[f][c]);
        if (k.separate) {
          for (int c = 0; c < 3; ++c) colS[f][c] = mesa::mad(lz, spe[c], colS[f][c]);
        } else {
          for (int c = 0; c < 3; ++c) col[f][c] = mesa::mad(lz, spe[c], col[f][c]);
        }
      }
      if (k.backQuirk) {
        T.release(tHalf);
        T.release(tVP);
        T.release(tAtt);
      }
    }

    for (int f = 0; f < faces; ++f) {
      auto& prim = out.color[f ? kBackPrimary : kFrontPrimary];
      for (int c = 0; c < 3; ++c) prim[c][v] = col[f][c];
      prim[3][v] = alpha[f];
      if (k.separate) {
        auto& sec = out.color[f ? kBackSecondary : kFrontSecondary];
        for (int c = 0; c < 3; ++c) sec[c][v] = colS[f][c];
        sec[3][v] = 1.0f;
      }
    }
  }
}

using Kernel = void (*)(const DerivedState&, const VertexBatch&, VertexOutputs&);

// Each kernel twice: with llvmpipe's fused multiply-adds in pow (compiled for FMA) and without.
template <class K, class M>
#if defined(__x86_64__) || defined(__i386__)
[[gnu::target("fma")]]
#endif
void lightKernelFma(const DerivedState& ds, const VertexBatch& in, VertexOutputs& out) {
  lightKernel<true, K, M>(ds, in, out);
}

template <class K, class M>
void lightKernelNoFma(const DerivedState& ds, const VertexBatch& in, VertexOutputs& out) {
  lightKernel<false, K, M>(ds, in, out);
}

template <int Bits>
using KeyFor = StaticKey<(Bits & 1) != 0, (Bits & 2) != 0, (Bits & 4) != 0, (Bits & 8) != 0, (Bits & 16) != 0>;

template <class M, int... I>
constexpr std::array<std::array<Kernel, sizeof...(I)>, 2> kernelTable(std::integer_sequence<int, I...>) {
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

void lightVertices(const DerivedState& ds, const VertexBatch& in, VertexOutputs& out) {
  if (ds.precision == Precision::Precise) return lightVerticesPrecise(ds, in, out);
  if (ds.key.backProductQuirk) return lightVerticesGeneral(ds, in, out);  // Mesa's quirk in fast mode too
  const RuntimeKey k(ds.key);
  const int bits = (k.twoSide ? 1 : 0) | (k.separate ? 2 : 0) | (k.localViewer ? 4 : 0) |
                   (k.shininessZero ? 8 : 0) | (k.perVertexMaterial ? 16 : 0);
  const auto& table = ds.precision == Precision::Fast ? kFastKernels : kKernels;
  table[mesa::hostHasFma() ? 1 : 0][bits](ds, in, out);
}

void lightVerticesGeneral(const DerivedState& ds, const VertexBatch& in, VertexOutputs& out) {
  if (mesa::hostHasFma()) lightKernelFma<RuntimeKey, MesaMath>(ds, in, out);
  else lightKernelNoFma<RuntimeKey, MesaMath>(ds, in, out);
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
