// The lighting kernel, written once over lanes (lanes.h) and included by each object that compiles
// it for an instruction set: lighting.cpp (lanes::Scalar, the general path, the fast precision
// mode), lighting_avx2.cpp and lighting_avx512.cpp. Everything here is in an anonymous namespace,
// so that each object keeps its own copy, compiled for its own instruction set.
//
// The GL 1.5 lighting equation (section 2.14.1) per vertex,
//
//   c = e_cm + a_cm*a_cs + sum_i att_i * spot_i * (a_cm*a_cli + (n.VP_i) d_cm*d_cli
//                                                  + f_i (n.h_i)^s_rm s_cm*s_cli)
//
// evaluated in the order and with the arithmetic of the vertex program Mesa builds for it
// (ffvertex_prog.c build_lighting, calculate_light_attenuation; prog_to_nir.c ptn_lit) as llvmpipe
// runs it. Note that GL's specular term uses the half vector h = VP + (0,0,1) (or VP - eye with a
// local viewer), not the reflection vector r of the Phong model.
//
// lightKernel<StaticKey<...>> is specialised on the lighting key (the compiler drops what the state
// does not ask for); lightKernel<RuntimeKey> is the general path that reads the same flags at run
// time. Both execute the same operations, so they give the same bits; tests/lighting_test.cpp checks
// that for every key and every instruction set.
#pragma once

#include <algorithm>
#include <array>
#include <utility>
#include <bit>
#include <cmath>

#include "lanes.h"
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

// The index of a StaticKey in the kernel tables, from the state's key.
inline int staticKeyBits(const RuntimeKey& k) {
  return (k.twoSide ? 1 : 0) | (k.separate ? 2 : 0) | (k.localViewer ? 4 : 0) | (k.shininessZero ? 8 : 0) |
         (k.perVertexMaterial ? 16 : 0);
}

template <int Bits>
using KeyFor = StaticKey<(Bits & 1) != 0, (Bits & 2) != 0, (Bits & 4) != 0, (Bits & 8) != 0, (Bits & 16) != 0>;

// The temporaries of the vertex program Mesa 22.3 builds for lighting (ffvertex_prog.c
// build_lighting), followed as far as the back face's light products read them. Mesa writes a back
// product taken from the vertex with write mask X only (`emit_op2(p, OPCODE_MUL, tmp, 1, ...)`,
// the face index where the mask belongs; the 23.1 NIR rewrite removed it), so its green and blue
// are whatever that register held: an earlier value of the program, or nothing (undefined).
// get_temp takes the lowest free register, reserve_temp keeps it for the whole program, and
// release_temp frees it; only the y and z components matter here.
template <class L>
struct FfvpTemps {
  using F = typename L::F;
  uint32_t inUse = 0, reserved = 0;
  F y[32], z[32];
  void init() {
    std::fill(std::begin(y), std::end(y), L::splat(mesa::undefinedValue()));
    std::fill(std::begin(z), std::end(z), L::splat(mesa::undefinedValue()));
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
  void write(int i, F yy, F zz) {
    y[i] = yy;
    z[i] = zz;
  }
  // emit_normalize_vec3's scratch register: its x only.
  void normalizeScratch() { release(get()); }
};

// max(x, 0) as NIR fmax: NaN gives 0.
template <class L>
[[gnu::always_inline]] inline typename L::F max0(typename L::F x) {
  return L::select(x > 0.0f, x, L::splat(0.0f));
}

// The arithmetic the kernel is built with. MesaMath is llvmpipe's (the default precision mode), over
// any lanes. FastMath (Precision::Fast, scalar only) keeps Mesa's log2 but takes 2^f from a cubic
// (relative error under 8e-5), and normalises the half vector and the eye vector with the CPU's
// reciprocal square root estimate and one Newton step; the light vector, whose dot products decide
// the spot cone and the lit side, stays exact.
struct MesaMath {
  template <bool Fma, class L>
  [[gnu::always_inline]] static typename L::F pow(typename L::F x, typename L::F y) {
    return mesa::powT<Fma, L>(x, y);
  }
  template <class L>
  [[gnu::always_inline]] static typename L::F rsq(typename L::F x) { return mesa::rsqT<L>(x); }
  template <class L>
  [[gnu::always_inline]] static typename L::F rsqHalf(typename L::F x) { return mesa::rsqT<L>(x); }
};

// The LIT instruction (ptn_lit): (1, max(d.x,0), d.x <= 0 ? 0 : pow(max(d.y,0), clamp(d.w)), 1).
template <bool Fma, class L, class M>
[[gnu::always_inline]] inline typename L::F litSpecular(typename L::F nL, typename L::F nH, typename L::F shininess) {
  // prog_to_nir's LIT clamps the exponent as fmax(fmin(w, 128), -128); llvmpipe's min and max are
  // x86's minps/maxps, which give the second operand when the first is NaN: a NaN shininess is 128.
  auto s = L::select(shininess < 128.0f, shininess, L::splat(128.0f));
  s = L::select(s > -128.0f, s, L::splat(-128.0f));
  return L::select(0.0f >= nL, L::splat(0.0f), M::template pow<Fma, L>(max0<L>(nH), s));
}

// Vertices [begin, end) of the batch, W at a time (end - begin a multiple of L::W).
template <class L, bool Fma, class K, class M>
[[gnu::always_inline]] inline void lightKernel(const DerivedState& ds, const VertexBatch& in, VertexOutputs& out,
                                               size_t begin, size_t end) {
  using F = typename L::F;
  const K k(ds.key);
  const int faces = k.twoSide ? 2 : 1;
  const auto& tracked = ds.key.tracked;
  const auto& varyingMat = ds.key.varyingMat;
  const F zero = L::splat(0.0f), one = L::splat(1.0f);

  for (size_t v = begin; v < end; v += L::W) {
    const F N[3] = {L::load(&out.nrm[0][v]), L::load(&out.nrm[1][v]), L::load(&out.nrm[2][v])};
    F V[3] = {zero, zero, zero};
    if (ds.key.needVertexPosition) {
      V[0] = L::load(&out.pos[0][v]);
      V[1] = L::load(&out.pos[1][v]);
      V[2] = L::load(&out.pos[2][v]);
    }

    // The material properties this vertex gives itself (get_material): the vertex colour where
    // colour material tracks it, else the vertex's glMaterial value. pv: which, per face.
    unsigned pv[2] = {0, 0};
    F mv[2][5][4];
    if (k.perVertexMaterial) {
      const F vc[4] = {L::load(&in.r[v]), L::load(&in.g[v]), L::load(&in.b[v]), L::load(&in.a[v])};
      for (int f = 0; f < faces; ++f) {
        pv[f] = tracked[f] | varyingMat[f];
        for (int prop = 0; prop < 5; ++prop) {
          const unsigned bit = 1u << prop;
          if (tracked[f] & bit) {
            for (int c = 0; c < 4; ++c) mv[f][prop][c] = vc[c];
          } else if (varyingMat[f] & bit) {
            for (int c = 0; c < 4; ++c) mv[f][prop][c] = L::load(&in.mat[2 * prop + f][c][v]);
          }
        }
      }
    }

    // Scene colour per face (get_scenecolor): a constant, or lm_ambient*a_cm + e_cm per vertex
    // when the ambient, diffuse or emission comes from the vertex.
    F col[2][3], alpha[2], colS[2][3] = {{zero, zero, zero}, {zero, zero, zero}};
    for (int f = 0; f < faces; ++f) {
      const unsigned t = pv[f];
      if (t & (kMatAmbient | kMatDiffuse | kMatEmission)) {
        for (int c = 0; c < 3; ++c) {
          const F amb = (t & kMatAmbient) ? mv[f][0][c] : L::splat(ds.materialAmbient[f][c]);
          const F emi = (t & kMatEmission) ? mv[f][3][c] : L::splat(ds.emission[f][c]);
          col[f][c] = mesa::mad(ds.lightModelAmbient[c], amb, emi);
        }
        alpha[f] = (t & kMatDiffuse) ? mv[f][1][3] : L::splat(ds.sceneColor[f][3]);
      } else {
        for (int c = 0; c < 3; ++c) col[f][c] = L::splat(ds.sceneColor[f][c]);
        alpha[f] = L::splat(ds.sceneColor[f][3]);
      }
    }

    // The normalised eye vector for a local viewer, once per vertex.
    F eyeHat[3] = {zero, zero, zero};
    if (k.localViewer && !k.shininessZero) {
      const F s = M::template rsqHalf<L>(mesa::dp3(V, V));
      for (int c = 0; c < 3; ++c) eyeHat[c] = V[c] * s;
    }

    // The registers the program takes before its light loop: the transformed normal (unless the
    // raw input serves) and its normalisation, lit, dots, the colour accumulators.
    FfvpTemps<L> T;
    int eyeTemp = -1, eyeHatTemp = -1;
    if (k.backQuirk) {
      T.init();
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
      const LightDerived& Lt = ds.lights[li];
      // VP_pli: unit vector from the vertex to the light.
      F VP[3], d2 = zero, rs = zero;
      int tVP = -1, tDist = -1, tAtt = -1, tHalf = -1;
      if (Lt.positional) {
        for (int c = 0; c < 3; ++c) VP[c] = Lt.P[c] - V[c];
        d2 = mesa::dp3(VP, VP);
        rs = M::template rsq<L>(d2);
        for (F& c : VP) c *= rs;
        if (k.backQuirk) {
          if (eyeTemp < 0) eyeTemp = T.reserve();
          tVP = T.get();
          tDist = T.get();
          T.write(tVP, VP[1], VP[2]);
          T.write(tDist, rs, rs);
        }
      } else {
        for (int c = 0; c < 3; ++c) VP[c] = L::splat(Lt.VPinf[c]);
      }
      // Attenuation (calculate_light_attenuation): spot factor, then 1/(k0 + k1 d + k2 d^2).
      bool hasAtt = false;
      F att = one;
      F spotAtt = zero;
      if (Lt.spot) {
        const F negVP[3] = {-VP[0], -VP[1], -VP[2]};
        const F spot = mesa::dp3(negVP, Lt.spotDir);
        const F inside = L::select(Lt.cosCutoff < spot, one, zero);  // strict, as nir_slt
        const F spotPow = M::template pow<Fma, L>(L::abs(spot), L::splat(Lt.spotExponent));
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
      if (Lt.attenuated) {
        // After NIR's rewrites frcp(frsq a) -> fsqrt a and fsqrt a * fsqrt a -> |a|, the distance
        // vector (1, d, d^2) is (rs*d, d, |d2|), dotted with (k0, k1, k2) from the last component.
        const F d = L::sqrt(L::abs(d2));
        const F dist[3] = {rs * d, d, L::abs(d2)};
        const F den = mesa::dp3(Lt.k, dist);
        const F distAtt = 1.0f / den;
        att = Lt.spot ? distAtt * spotAtt : distAtt;
        hasAtt = true;
        if (k.backQuirk) {
          if (tAtt < 0) tAtt = T.get();
          T.write(tDist, Lt.spot ? distAtt : den, Lt.spot ? distAtt : den);
          T.write(tAtt, att, att);
        }
      }
      if (k.backQuirk) T.release(tDist);

      // h_i, always normalised.
      F H[3] = {zero, zero, zero};
      if (!k.shininessZero) {
        if (k.localViewer) {
          for (int c = 0; c < 3; ++c) H[c] = VP[c] - eyeHat[c];
          const F s = M::template rsqHalf<L>(mesa::dp3(H, H));
          for (F& c : H) c *= s;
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
        } else if (!Lt.positional) {
          for (int c = 0; c < 3; ++c) H[c] = L::splat(Lt.Hinf[c]);
        } else {
          H[0] = VP[0];
          H[1] = VP[1];
          H[2] = VP[2] + 1.0f;
          const F s = M::template rsqHalf<L>(mesa::dp3(H, H));
          for (F& c : H) c *= s;
          if (k.backQuirk) {
            tHalf = T.get();
            T.normalizeScratch();
            T.write(tHalf, H[1], H[2]);
          }
        }
      }
      const F nL = mesa::dp3(N, VP);
      const F nH = k.shininessZero ? nL : mesa::dp3(N, H);

      for (int f = 0; f < faces; ++f) {
        // The back face lights the negated normal: dots = -(n.VP, n.h), the back shininess.
        const F dx = f ? -nL : nL;
        const F dy = f ? -nH : nH;
        const unsigned t = pv[f];
        F amb[3], dif[3], spe[3];
        for (int c = 0; c < 3; ++c) {
          amb[c] = (t & kMatAmbient) ? Lt.ambient[c] * mv[f][0][c] : L::splat(Lt.prodAmbient[f][c]);
          dif[c] = (t & kMatDiffuse) ? Lt.diffuse[c] * mv[f][1][c] : L::splat(Lt.prodDiffuse[f][c]);
          spe[c] = (t & kMatSpecular) ? Lt.specular[c] * mv[f][2][c] : L::splat(Lt.prodSpecular[f][c]);
        }
        if (k.backQuirk) {
          // Each product from the vertex takes a register, ambient, diffuse, specular in turn;
          // the front face's are written whole and freed before the back face takes its own.
          F* prod[3] = {amb, dif, spe};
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
        const F shininess = (t & kMatShininess) ? mv[f][4][0] : L::splat(ds.shininess[f]);
        F lx, ly, lz;
        if (hasAtt) {
          // Real LIT even with shininess 0: the exponent is then n.VP itself (a Mesa quirk:
          // dots are all n.VP when material_shininess_is_zero).
          const F shin = k.shininessZero ? dx : shininess;
          lx = att;
          ly = max0<L>(dx) * att;
          lz = litSpecular<Fma, L, M>(dx, dy, shin) * att;
          for (int c = 0; c < 3; ++c) col[f][c] = mesa::mad(lx, amb[c], col[f][c]);
        } else {
          if (k.shininessZero) {
            // emit_degenerate_lit: (n.VP)^0 is 1 where the light reaches the surface.
            ly = max0<L>(dx);
            lz = L::select(0.0f < dx, one, zero);
          } else {
            ly = max0<L>(dx);
            lz = litSpecular<Fma, L, M>(dx, dy, shininess);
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
      for (int c = 0; c < 3; ++c) L::store(&prim[c][v], col[f][c]);
      L::store(&prim[3][v], alpha[f]);
      if (k.separate) {
        auto& sec = out.color[f ? kBackSecondary : kFrontSecondary];
        for (int c = 0; c < 3; ++c) L::store(&sec[c][v], colS[f][c]);
        L::store(&sec[3][v], one);
      }
    }
  }
}

template <class L, bool Fma, class K>
void lightRange(const DerivedState& ds, const VertexBatch& in, VertexOutputs& out, size_t begin, size_t end) {
  lightKernel<L, Fma, K, MesaMath>(ds, in, out, begin, end);
}

// The kernel table of an instruction set: [Fma][staticKeyBits], each entry instantiated in the
// object that includes this header.
template <class L, bool Fma, int... I>
constexpr std::array<LightRangeKernel, sizeof...(I)> staticKernels(std::integer_sequence<int, I...>) {
  return {{&lightRange<L, Fma, KeyFor<I>>...}};
}

}  // namespace
}  // namespace glff
