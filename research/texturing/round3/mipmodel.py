"""Bit-exact model (hypothesis) of Mesa 22.3 llvmpipe MIPMAPPED 2D texture sampling.

Extends ../model.py (one level) with: rho^2 per 2x2 quad, the LOD selector
(lp_build_lod_selector), level choice (lp_build_nearest_mip_level /
lp_build_linear_mip_levels), the per-level sizes (lp_build_minify) and the
blend between two levels (AoS: 8-bit weight; SoA: float fma).
All float arithmetic is IEEE float32 (numpy), round-to-nearest-even.

VARIANT (module global, set by the drivers) breaks one rule at a time.
"""
import os as _os, sys as _sys
_sys.path.insert(0, _os.path.join(_os.path.dirname(_os.path.abspath(__file__)), '..'))  # model.py, run_persp.py
import struct
import numpy as np
from model import (F, fma32, daz, u8_to_f, lerp8, ONE_MINUS_EPS, texel_rgba8,
                   GL_NEAREST, GL_LINEAR, GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE,
                   GL_RGBA, GL_RGB, GL_LUMINANCE, GL_ALPHA, GL_INTENSITY, GL_LUMINANCE_ALPHA)

GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST = 0x2700, 0x2701
GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR = 0x2702, 0x2703
MIPF = {  # GL min filter -> (img filter, mip filter)
    GL_NEAREST: (GL_NEAREST, None), GL_LINEAR: (GL_LINEAR, None),
    GL_NEAREST_MIPMAP_NEAREST: (GL_NEAREST, 'nearest'), GL_LINEAR_MIPMAP_NEAREST: (GL_LINEAR, 'nearest'),
    GL_NEAREST_MIPMAP_LINEAR: (GL_NEAREST, 'linear'), GL_LINEAR_MIPMAP_LINEAR: (GL_LINEAR, 'linear')}
VARIANT = None


def fbits(x):
    return struct.unpack('<I', struct.pack('<f', float(F(x))))[0]


def quantize_bias(b):
    """util_quantize_lod_bias: clamp to [-16,16], roundf(lod*256)/256 (all float32)."""
    b = F(min(max(F(b), F(-16)), F(16)))
    x = F(b * F(256))
    r = F(np.sign(x) * np.floor(abs(x) + 0.5))   # roundf: half away from zero
    return F(r / F(256))


def fast_log2(x):
    """lp_build_fast_log2: float(exponent - 128) + mantissa in [1,2)."""
    b = fbits(x)
    ip = F(((b >> 23) & 255) - 128)
    m = struct.unpack('<f', struct.pack('<I', (b & 0x7fffff) | 0x3f800000))[0]
    return F(ip + F(m))


def ilog2_sqrt(x):
    """lp_build_ilog2_sqrt: (extract_exponent(x, bias 1)) >> 1 (arithmetic)."""
    return (((fbits(x) >> 23) & 255) - 126) >> 1


class Sampler:
    """The gallium sampler/view state as st/mesa + llvmpipe derive it from GL state."""

    def __init__(self, levels, fmt, minf, magf, wrap_s, wrap_t, border=(0, 0, 0, 0),
                 tex_bias=0.0, unit_bias=0.0, min_lod=-1000.0, max_lod=1000.0,
                 base_level=0, max_level=1000):
        self.levels = levels            # list of (h, w, 4) uint8 arrays, as the sampler sees them
        self.fmt = fmt
        self.min_img, self.mip = MIPF[minf]
        self.mag = magf
        self.wrap_s, self.wrap_t = wrap_s, wrap_t
        self.border = tuple(F(min(max(x, 0.0), 1.0)) for x in border)
        h0, w0 = levels[0].shape[:2]
        self.w0, self.h0 = w0, h0
        self.pot_w = (w0 & (w0 - 1)) == 0
        self.pot_h = (h0 & (h0 - 1)) == 0
        # st_convert_sampler: lod_bias = quantized(texobj) + quantized(unit), f32 add
        self.bias = F(quantize_bias(tex_bias) + quantize_bias(unit_bias))
        if VARIANT == 'noquant':
            self.bias = F(F(tex_bias) + F(unit_bias))
        if VARIANT == 'nounitbias':
            self.bias = quantize_bias(tex_bias)
        self.min_lod = F(max(F(min_lod), F(0)))     # texparam.c: MAX2(param, 0)
        self.max_lod = F(max_lod)
        # view: first_level = BaseLevel, last_level = min(_MaxLevel, resource last level)
        nlev_full = int(np.floor(np.log2(max(w0 >> base_level, h0 >> base_level, 1)))) + base_level
        self.first = base_level
        self.last = min(max_level, nlev_full, len(levels) - 1)
        # lp_sampler_static_sampler_state
        self.lod_bias_non_zero = self.bias != 0
        self.min_max_lod_equal = self.apply_min_lod = self.apply_max_lod = False
        if self.mip is not None or self.min_img != self.mag:
            if self.min_lod == self.max_lod:
                self.min_max_lod_equal = True
            else:
                self.apply_min_lod = self.min_lod > 0
                self.apply_max_lod = self.max_lod < 14
        # lp_build_sample_soa_code: level_zero_only && max_lod > 0 -> no mip filter
        if self.last == 0 and self.max_lod > 0:
            self.mip = None
        simple = lambda w: w in (GL_REPEAT, GL_CLAMP_TO_EDGE)
        self.aos = simple(wrap_s) and simple(wrap_t)

    def level_size(self, L):
        return max(1, self.w0 >> L), max(1, self.h0 >> L)

    # ------------------------------------------------------------ LOD per quad
    def quad_lod(self, d):
        """d = (dsdx, dtdx, dsdy, dtdy) of the quad (TR-TL, BL-TL).
        Returns (lod_positive, level0, level1, fpart(float32))."""
        dsdx, dtdx, dsdy, dtdy = d
        W, H = self.level_size(self.first)
        if VARIANT == 'rho_level0':
            W, H = self.w0, self.h0
        if VARIANT == 'rho_approx':
            rho = max(F(F(W) * max(abs(dsdx), abs(dsdy))), F(F(H) * max(abs(dtdx), abs(dtdy))))
            rho2 = F(rho * rho)
        else:
            a, b = F(dsdx * F(W)), F(dtdx * F(H)); c, e = F(dsdy * F(W)), F(dtdy * F(H))
            rho2 = max(F(F(a * a) + F(b * b)), F(F(c * c) + F(e * e)))
        fpart = F(0)
        if self.min_max_lod_equal:
            lod = self.min_lod
        else:
            special = not (self.lod_bias_non_zero or self.apply_min_lod or self.apply_max_lod)
            if special and self.mip in (None, 'nearest') and VARIANT != 'no_special':
                ipart = ilog2_sqrt(rho2)
                if VARIANT == 'special_round':
                    ipart = int(np.rint(F(fast_log2(rho2) * F(0.5))))
                pos = rho2 > F(1)
                return pos, *self._levels_nearest(ipart), F(0)
            if VARIANT == 'exact_log2':
                lod = F(0.5 * np.log2(float(rho2))) if rho2 > 0 else F(-64)
            else:
                lod = F(fast_log2(rho2) * F(0.5))
            if self.lod_bias_non_zero:
                lod = F(lod + self.bias)
            if VARIANT == 'minmax_swap':
                if self.apply_min_lod: lod = max(lod, self.min_lod)
                if self.apply_max_lod: lod = min(lod, self.max_lod)
            else:
                if self.apply_max_lod: lod = min(lod, self.max_lod)
                if self.apply_min_lod: lod = max(lod, self.min_lod)
        pos = lod > F(0)
        if VARIANT == 'ge0':
            pos = lod >= F(0)
        if self.mip == 'linear':
            fl = F(np.floor(lod))
            fpart = F(lod - fl)
            ipart = int(fl)
            if VARIANT == 'linear_round':
                ipart = int(np.rint(lod)); fpart = F(lod - F(ipart))
            l0 = ipart + self.first
            if l0 < self.first:
                return pos, self.first, self.first, F(0)
            if l0 >= self.last:
                return pos, self.last, self.last, F(0)
            return pos, l0, l0 + 1, fpart
        if VARIANT == 'nearest_floor':
            ipart = int(np.floor(F(lod + F(0.5))))
        elif VARIANT == 'nearest_trunc':
            ipart = int(np.floor(lod))
        else:
            ipart = int(np.rint(lod))       # lp_build_iround: cvtps2dq, half to even
        return pos, *self._levels_nearest(ipart), F(0)

    def _levels_nearest(self, ipart):
        if self.mip is None:
            return self.first, self.first
        lv = min(max(ipart + self.first, self.first), self.last)
        return lv, lv

    # ------------------------------------------------------------ one level
    def texel(self, L, j, i):
        return tuple(int(x) for x in self.levels[L][j][i])

    def pot(self, L):
        if VARIANT == 'npot_level':
            W, H = self.level_size(L)
            return (W & (W - 1)) == 0, (H & (H - 1)) == 0
        return self.pot_w, self.pot_h

    def aos_sample(self, L, s, t, filt):
        """8-bit path, returns 4 bytes."""
        W, H = self.level_size(L)
        pw, ph = self.pot(L)
        if filt == GL_NEAREST:
            i = aos_nearest_index(s, W, self.wrap_s, pw)
            j = aos_nearest_index(t, H, self.wrap_t, ph)
            return self.texel(L, j, i)
        i0, i1, ws = aos_linear_index(s, W, self.wrap_s, pw)
        j0, j1, wt = aos_linear_index(t, H, self.wrap_t, ph)
        a, b, c, d = self.texel(L, j0, i0), self.texel(L, j0, i1), self.texel(L, j1, i0), self.texel(L, j1, i1)
        return tuple(lerp8(wt, lerp8(ws, a[k], b[k]), lerp8(ws, c[k], d[k])) for k in range(4))

    def soa_sample(self, L, s, t, filt, whack=False):
        """float path; filt NEAREST = true nearest; whack=True: linear with weights (f>0.5)."""
        W, H = self.level_size(L)
        Tf = lambda j, i: tuple(u8_to_f(x) for x in self.texel(L, j, i))
        if filt == GL_NEAREST and not whack:
            return Tf(soa_near(t, H, self.wrap_t, self.pot_h), soa_near(s, W, self.wrap_s, self.pot_w))
        i0, i1, ws = soa_lin(s, W, self.wrap_s, self.pot_w)
        j0, j1, wt = soa_lin(t, H, self.wrap_t, self.pot_h)
        if whack:
            ws = F(1) if ws > F(0.5) else F(0)
            wt = F(1) if wt > F(0.5) else F(0)

        def fetch(j, i):
            if i < 0 or i >= W or j < 0 or j >= H:
                return self.border
            return Tf(j, i)
        a, b, c, d = fetch(j0, i0), fetch(j0, i1), fetch(j1, i0), fetch(j1, i1)
        lerp = lambda w, x, y: fma32(w, F(y - x), x)
        return tuple(lerp(wt, lerp(ws, a[k], b[k]), lerp(ws, c[k], d[k])) for k in range(4))


# ---------------------------------------------------------------- index maths (model.py + pot flag)
def aos_nearest_index(s, n, wrap, pot):
    s = F(s)
    if wrap == GL_REPEAT and not pot:
        fr = min(F(s - np.floor(s)), ONE_MINUS_EPS)
        return int(np.trunc(F(fr * F(n))))
    i = int(np.floor(F(s * F(n))))
    if wrap == GL_REPEAT:
        return i & (n - 1)
    return min(max(i, 0), n - 1)


def aos_linear_index(s, n, wrap, pot):
    s = F(s)
    if wrap == GL_REPEAT and not pot:
        fr = F(s - np.floor(s))
        k = int(np.rint(F(F(fr * F(n)) * F(256)))) - 128
        w = k & 255; i0 = k >> 8
        if i0 < 0:
            i0 = n - 1
        i0 = min(i0, n - 1)
        return i0, (i0 + 1 if i0 != n - 1 else 0), w
    k = int(np.rint(F(s * F(n * 256)))) - 128
    w = k & 255; i0 = k >> 8
    if wrap == GL_REPEAT:
        return i0 & (n - 1), (i0 + 1) & (n - 1), w
    if 0 <= i0 < n - 1:
        return i0, i0 + 1, w
    i0 = min(max(i0, 0), n - 1)
    return i0, i0, w


def soa_near(c, n, wrap, pot):
    c = F(c)
    if wrap in (GL_CLAMP, GL_CLAMP_TO_EDGE):
        return min(max(int(np.trunc(F(c * F(n)))), 0), n - 1)
    return aos_nearest_index(c, n, wrap, pot)


def soa_lin(c, n, wrap, pot):
    c = F(c)
    if wrap == GL_CLAMP:
        u = min(max(F(c * F(n)), F(0)), F(n))
        u = F(u - F(0.5))
        i0 = int(np.floor(u))
        return i0, i0 + 1, F(u - F(i0))
    if wrap == GL_REPEAT and pot:
        u = F(F(c * F(n)) - F(0.5))
        i0 = int(np.floor(u))
        return i0 & (n - 1), (i0 + 1) & (n - 1), F(u - F(i0))
    if wrap == GL_REPEAT:
        fr = F(c - np.floor(c))
        u = F(F(fr * F(n)) - F(0.5))
        i0 = int(np.floor(u)); w = F(u - F(i0))
        if u < 0:
            i0 = n - 1
        return i0, (i0 + 1 if i0 != n - 1 else 0), w
    u = min(F(c * F(n)), F(n))
    u = max(F(u - F(0.5)), F(0))
    i0 = int(np.floor(u))
    return i0, min(i0 + 1, n - 1), F(u - F(i0))


# ---------------------------------------------------------------- whole-frame sampling
def sample_frame(smp, stq, covered, FBW, FBH):
    """stq(gx, gy) -> (s, t) after the 1/q divide, for any pixel (helpers too).
    covered: set of (gx, gy) in gallium coordinates.  Returns {(gx,gy): rgba floats}."""
    cache = {}

    def st(x, y):
        if (x, y) not in cache:
            s, t = stq(x, y)
            cache[(x, y)] = (daz(s), daz(t))
        return cache[(x, y)]

    quad = {}

    def qinfo(qx, qy):
        if (qx, qy) not in quad:
            if VARIANT == 'perpixel':
                raise RuntimeError
            s0, t0 = st(qx, qy); s1, t1 = st(qx + 1, qy); s2, t2 = st(qx, qy + 1)
            quad[(qx, qy)] = smp.quad_lod((F(s1 - s0), F(t1 - t0), F(s2 - s0), F(t2 - t0)))
        return quad[(qx, qy)]

    def pix_info(gx, gy):
        if VARIANT == 'perpixel':
            s0, t0 = st(gx, gy); s1, t1 = st(gx + 1, gy); s2, t2 = st(gx, gy + 1)
            return smp.quad_lod((F(s1 - s0), F(t1 - t0), F(s2 - s0), F(t2 - t0)))
        return qinfo(gx & ~1, gy & ~1)

    out = {}
    same = smp.min_img == smp.mag
    for (gx, gy) in covered:
        s, t = st(gx, gy)
        pos, l0, l1, fp = pix_info(gx, gy)
        if smp.aos:
            if same or pos:
                filt, mip = smp.min_img, smp.mip
            else:
                filt, mip = smp.mag, None
            c = smp.aos_sample(l0, s, t, filt)
            if mip == 'linear':
                if VARIANT == 'w_round':
                    w = int(np.rint(F(fp * F(256))))
                elif VARIANT == 'w_255':
                    w = int(np.trunc(F(fp * F(255))))
                else:
                    w = int(np.trunc(F(fp * F(256))))     # fptosi(fpart * 256)
                if w > 0:
                    c1 = smp.aos_sample(l1, s, t, filt)
                    if VARIANT == 'flerp':
                        c = tuple(int(np.rint(F(F(c[k]) + F(F(fp) * F(c1[k] - c[k]))))) for k in range(4))
                    else:
                        c = tuple(lerp8(w, c[k], c1[k]) for k in range(4))
            out[(gx, gy)] = tuple(u8_to_f(x) for x in c)
            continue
        # float path
        if same:
            c = smp.soa_sample(l0, s, t, smp.min_img)
            if smp.mip == 'linear':
                # need_lerp = any quad of the 8-wide vector has fpart > 0; lerp with max(fpart,0)
                c1 = smp.soa_sample(l1, s, t, smp.min_img)
                if VARIANT == 'flerp_nofma':
                    c = tuple(F(c[k] + F(fp * F(c1[k] - c[k]))) for k in range(4))
                else:
                    c = tuple(fma32(fp, F(c1[k] - c[k]), c[k]) for k in range(4))
            out[(gx, gy)] = c
            continue
        # min != mag on the float path: two quads per 8-wide vector (x aligned to 4)
        vx = gx & ~3
        infos = [pix_info(vx + 2 * k, gy) for k in (0, 1)]
        poss = [inf[0] for inf in infos]
        if smp.min_img == GL_LINEAR:
            lin_mask = pos; need_linear = any(poss); mip_for_nearest = None
        else:
            lin_mask = not pos; need_linear = not all(poss); mip_for_nearest = smp.mip
        if VARIANT == 'noboth':
            need_linear = lin_mask
        if need_linear:
            c = smp.soa_sample(l0, s, t, GL_LINEAR, whack=not lin_mask)
            if smp.mip == 'linear' and any(poss):
                c1 = smp.soa_sample(l1, s, t, GL_LINEAR, whack=not lin_mask)
                c = tuple(fma32(fp, F(c1[k] - c[k]), c[k]) for k in range(4))
        else:
            c = smp.soa_sample(l0, s, t, GL_NEAREST)
            if mip_for_nearest == 'linear':
                c1 = smp.soa_sample(l1, s, t, GL_NEAREST)
                c = tuple(fma32(fp, F(c1[k] - c[k]), c[k]) for k in range(4))
        out[(gx, gy)] = c
    return out
