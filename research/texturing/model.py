"""Bit-exact model (hypothesis) of Mesa 22.3 llvmpipe GL 1.x 2D texturing.

All float arithmetic is IEEE float32 (numpy), round-to-nearest-even.
See README for the Mesa functions each rule comes from.
"""
import numpy as np

F = np.float32
GL_NEAREST, GL_LINEAR = 0x2600, 0x2601
GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE = 0x2901, 0x2900, 0x812F
GL_MODULATE, GL_DECAL, GL_REPLACE, GL_BLEND, GL_ADD = 0x2100, 0x2101, 0x1E01, 0x0BE2, 0x0104
GL_ALPHA, GL_RGB, GL_RGBA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY = \
    0x1906, 0x1907, 0x1908, 0x1909, 0x190A, 0x8049

INV255 = F(1.0 / 255.0)          # lp_build_unsigned_norm_to_float: (float)x * (float)(1/255.)
ONE_MINUS_EPS = F(np.nextafter(F(1), F(0)))


def daz(x):
    """llvmpipe runs with MXCSR DAZ|FTZ: denormal inputs/results are zero."""
    x = F(x)
    return F(0.0) * np.sign(x) if (x != 0 and abs(x) < np.finfo(F).tiny) else x


def u8_to_f(b):
    return F(b) * INV255


def f_to_u8(x):
    """fs output clamp [0,1] then lp_build_conv: iround(x*255) (cvtps2dq, half-even)."""
    x = np.minimum(np.maximum(F(x), F(0)), F(1))
    return int(np.rint(F(x * F(255))))


def fma32(a, b, c):
    """Exact fused multiply-add rounded once to float32."""
    from fractions import Fraction
    a, b, c = F(a), F(b), F(c)
    exact = Fraction(float(a)) * Fraction(float(b)) + Fraction(float(c))
    r = F(float(exact))  # may be double-rounded; fix below
    cands = [r, np.nextafter(r, F(np.inf)), np.nextafter(r, F(-np.inf))]
    best = min(cands, key=lambda v: (abs(Fraction(float(v)) - exact),
                                     int(np.frombuffer(F(v).tobytes(), np.uint32)[0]) & 1))
    return F(best)


def texel_rgba8(fmt_base, texel_bytes):
    """8-bit RGBA the sampler sees for a stored texel (after format swizzle)."""
    if fmt_base == GL_RGBA:
        r, g, b, a = texel_bytes
    elif fmt_base == GL_RGB:
        r, g, b = texel_bytes; a = 255
    elif fmt_base == GL_LUMINANCE:
        r = g = b = texel_bytes[0]; a = 255
    elif fmt_base == GL_ALPHA:
        r = g = b = 0; a = texel_bytes[0]
    elif fmt_base == GL_INTENSITY:
        r = g = b = a = texel_bytes[0]
    elif fmt_base == GL_LUMINANCE_ALPHA:
        r = g = b = texel_bytes[0]; a = texel_bytes[1]
    return (r, g, b, a)


# ---------------------------------------------------------------- AoS (8-bit)
def aos_nearest_index(s, n, wrap):
    s = F(s)
    if wrap == GL_REPEAT and (n & (n - 1)) != 0:
        fr = F(s - np.floor(s))
        fr = min(fr, ONE_MINUS_EPS)                 # lp_build_fract_safe
        return int(np.trunc(F(fr * F(n))))          # itrunc
    i = int(np.floor(F(s * F(n))))                  # lp_build_ifloor(s*size)
    if wrap == GL_REPEAT:
        return i & (n - 1)
    return min(max(i, 0), n - 1)                    # CLAMP_TO_EDGE


def aos_linear_index(s, n, wrap):
    """returns i0, i1, weight(0..255)"""
    s = F(s)
    if wrap == GL_REPEAT and (n & (n - 1)) != 0:
        fr = F(s - np.floor(s))                     # lp_build_fract (not safe)
        u = F(F(fr * F(n)) * F(256))
        k = int(np.rint(u)) - 128
        w = k & 255
        i0 = k >> 8
        if i0 < 0:
            i0 = n - 1
        i0 = min(i0, n - 1)
        i1 = i0 + 1 if i0 != n - 1 else 0
        return i0, i1, w
    u = F(s * F(n * 256))                           # s * (float)(size << 8)
    k = int(np.rint(u)) - 128                       # iround (half even) - 128
    w = k & 255
    i0 = k >> 8                                     # arithmetic shift = floor
    if wrap == GL_REPEAT:
        return i0 & (n - 1), (i0 + 1) & (n - 1), w
    # CLAMP_TO_EDGE
    if 0 <= i0 < n - 1:
        return i0, i0 + 1, w
    i0 = min(max(i0, 0), n - 1)
    return i0, i0, w


def lerp8(w, a, b):
    """lp_build_lerp, 8-bit unorm, prescaled weight in [0,255] (pmulhrsw path)."""
    return (a + ((w * (b - a) + 128) >> 8)) & 255


def sample_aos(tex, fmt_base, s, t, filt, wrap_s, wrap_t):
    th, tw = len(tex), len(tex[0])
    T = lambda j, i: texel_rgba8(fmt_base, tex[j][i])
    if filt == GL_NEAREST:
        i = aos_nearest_index(s, tw, wrap_s)
        j = aos_nearest_index(t, th, wrap_t)
        c = T(j, i)
    else:
        i0, i1, ws = aos_linear_index(s, tw, wrap_s)
        j0, j1, wt = aos_linear_index(t, th, wrap_t)
        a, b, c_, d = T(j0, i0), T(j0, i1), T(j1, i0), T(j1, i1)
        c = tuple(lerp8(wt, lerp8(ws, a[k], b[k]), lerp8(ws, c_[k], d[k])) for k in range(4))
    return tuple(u8_to_f(x) for x in c)


# --------------------------------------------------------------- SoA (float)
def soa_sample(tex, fmt_base, s, t, filt, wrap_s, wrap_t, border):
    th, tw = len(tex), len(tex[0])
    Tf = lambda j, i: tuple(u8_to_f(x) for x in texel_rgba8(fmt_base, tex[j][i]))

    def near(c, n, wrap):
        c = F(c)
        if wrap in (GL_CLAMP, GL_CLAMP_TO_EDGE):
            return min(max(int(np.trunc(F(c * F(n)))), 0), n - 1)
        if wrap == GL_REPEAT:
            return aos_nearest_index(c, n, wrap)      # same formulas as AoS
        raise NotImplementedError

    def lin(c, n, wrap):
        c = F(c)
        if wrap == GL_CLAMP:
            u = F(c * F(n))
            u = min(max(u, F(0)), F(n))
            u = F(u - F(0.5))
            i0 = int(np.floor(u))
            w = F(u - F(i0))
            return i0, i0 + 1, w
        if wrap == GL_REPEAT and (n & (n - 1)) == 0:
            u = F(F(c * F(n)) - F(0.5))
            i0 = int(np.floor(u)); w = F(u - F(i0))
            return i0 & (n - 1), (i0 + 1) & (n - 1), w
        if wrap == GL_REPEAT:
            fr = F(c - np.floor(c))
            u = F(F(fr * F(n)) - F(0.5))
            i0 = int(np.floor(u)); w = F(u - F(i0))
            if u < 0:
                i0 = n - 1
            return i0, (i0 + 1 if i0 != n - 1 else 0), w
        if wrap == GL_CLAMP_TO_EDGE:
            u = min(F(c * F(n)), F(n))
            u = max(F(u - F(0.5)), F(0))
            i0 = int(np.floor(u)); w = F(u - F(i0))
            return i0, min(i0 + 1, n - 1), w
        raise NotImplementedError

    if filt == GL_NEAREST:
        return Tf(near(t, th, wrap_t), near(s, tw, wrap_s))
    i0, i1, ws = lin(s, tw, wrap_s)
    j0, j1, wt = lin(t, th, wrap_t)
    bc = tuple(F(min(max(x, 0.0), 1.0)) for x in border)

    def fetch(j, i):
        if i < 0 or i >= tw or j < 0 or j >= th:
            return bc
        return Tf(j, i)
    a, b, c, d = fetch(j0, i0), fetch(j0, i1), fetch(j1, i0), fetch(j1, i1)
    lerp = lambda w, x, y: fma32(w, F(y - x), x)    # lp_build_lerp float -> fmuladd
    return tuple(lerp(wt, lerp(ws, a[k], b[k]), lerp(ws, c[k], d[k])) for k in range(4))


def sample(tex, fmt_base, s, t, filt, wrap_s, wrap_t, border=(0, 0, 0, 0)):
    s, t = daz(s), daz(t)
    simple = lambda w: w in (GL_REPEAT, GL_CLAMP_TO_EDGE)
    if simple(wrap_s) and simple(wrap_t):
        return sample_aos(tex, fmt_base, s, t, filt, wrap_s, wrap_t)
    return soa_sample(tex, fmt_base, s, t, filt, wrap_s, wrap_t, border)


# ------------------------------------------------------------------ texenv
def texenv(mode, fmt_base, tex, col):
    tex = tuple(F(x) for x in tex); col = tuple(F(x) for x in col)
    rgb_from_tex = fmt_base != GL_ALPHA
    a_from_tex = fmt_base in (GL_RGBA, GL_ALPHA, GL_INTENSITY, GL_LUMINANCE_ALPHA)
    out = list(col)
    if mode == GL_REPLACE:
        if rgb_from_tex: out[0:3] = tex[0:3]
        if a_from_tex: out[3] = tex[3]
    elif mode == GL_MODULATE:
        if rgb_from_tex: out[0:3] = [F(tex[k] * col[k]) for k in range(3)]
        if a_from_tex: out[3] = F(tex[3] * col[3])
    elif mode == GL_DECAL:
        if fmt_base == GL_RGB:
            out[0:3] = tex[0:3]
        elif fmt_base == GL_RGBA:
            ta = tex[3]
            out[0:3] = [F(F(tex[k] * ta) + F(col[k] * F(F(1) - ta))) for k in range(3)]
        # alpha always previous
    else:
        raise NotImplementedError
    return tuple(f_to_u8(x) for x in out)
