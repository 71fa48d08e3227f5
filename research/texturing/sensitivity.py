#!/usr/bin/python3
"""Sensitivity check: perturb one rule of the model at a time and show that
the experiments detect it (mismatch counts must become non-zero)."""
import sys, numpy as np
import model, run_persp, run_pquads
from model import *
variant = sys.argv[1]
if variant == 'nofma':          # interpolation with separate mul+add
    def interp(coefs, px, py):
        ev = lambda cf: F(F(cf[2] * F(py)) + F(F(cf[1] * F(px)) + cf[0]))
        w = ev(coefs['w']); oow = F(F(1) / w)
        return {k: F(ev(cf) * oow) for k, cf in coefs.items() if k != 'w'}
    run_persp.interp = interp
elif variant == 'lerp_trunc':   # lerp without the +128 rounding
    model.lerp8 = lambda w, a, b: (a + ((w * (b - a)) >> 8)) & 255
elif variant == 'lerp_256':     # weight scaled to [0,256]
    model.lerp8 = lambda w, a, b: (a + ((w * (b - a) + (w >> 7) * (b - a) + 128) >> 8)) & 255
elif variant == 'round_trunc':  # linear coord via floor(s*W*256) instead of round-half-even
    old = model.aos_linear_index
    def ali(s, n, wrap):
        if wrap == GL_REPEAT and (n & (n - 1)) != 0:
            return old(s, n, wrap)
        k = int(np.floor(F(F(s) * F(n * 256)))) - 128
        w = k & 255; i0 = k >> 8
        if wrap == GL_REPEAT: return i0 & (n - 1), (i0 + 1) & (n - 1), w
        if 0 <= i0 < n - 1: return i0, i0 + 1, w
        i0 = min(max(i0, 0), n - 1); return i0, i0, w
    model.aos_linear_index = ali
elif variant == 'float_lerp':   # float bilinear instead of 8-bit fixed point
    def sa(tex, fb, s, t, filt, ws, wt):
        if filt == GL_NEAREST: return old_sa(tex, fb, s, t, filt, ws, wt)
        tw, th = len(tex[0]), len(tex)
        def lin(c, n):
            u = F(F(F(c) * F(n)) - F(0.5)); i0 = int(np.floor(u)); return i0, F(u - F(i0))
        i0, fs = lin(s, tw); j0, ft = lin(t, th)
        wrapi = lambda i, n, w: (i % n) if w == GL_REPEAT else min(max(i, 0), n - 1)
        T = lambda j, i: [u8_to_f(x) for x in texel_rgba8(fb, tex[wrapi(j, th, wt)][wrapi(i, tw, ws)])]
        a, b, c, d = T(j0, i0), T(j0, i0 + 1), T(j0 + 1, i0), T(j0 + 1, i0 + 1)
        L = lambda w, x, y: fma32(w, F(y - x), x)
        return tuple(L(ft, L(fs, a[k], b[k]), L(fs, c[k], d[k])) for k in range(4))
    old_sa = model.sample_aos; model.sample_aos = sa
elif variant == 'div255':       # unorm8->float as x/255 (correctly rounded)
    model.u8_to_f = lambda b: F(np.float64(b) / 255.0)
elif variant == 'decal_lrp':    # decal as fma-based lerp
    old_te = model.texenv
    def te(mode, fb, tex, col):
        if mode != GL_DECAL or fb != GL_RGBA: return old_te(mode, fb, tex, col)
        ta = F(tex[3]); out = [fma32(ta, F(F(tex[k]) - F(col[k])), F(col[k])) for k in range(3)] + [F(col[3])]
        return tuple(f_to_u8(x) for x in out)
    model.texenv = te
for m in (run_persp, run_pquads):
    for name in ('sample', 'texenv', 'lerp8', 'u8_to_f', 'aos_linear_index', 'sample_aos'):
        pass
# model functions are looked up through module globals of model; re-export
run_persp.sample = model.sample; run_persp.texenv = model.texenv
run_pquads.sample = model.sample; run_pquads.texenv = model.texenv
which = sys.argv[2] if len(sys.argv) > 2 else 'persp'
if which == 'persp':
    run_persp.run(GL_LINEAR, GL_REPEAT, GL_REPLACE, 4096, 1, tag="s")
    run_persp.run(GL_LINEAR, GL_REPEAT, GL_DECAL, 16, 16)
else:
    run_pquads.run(GL_RGBA, GL_LINEAR, GL_REPEAT, GL_REPLACE, 'white', 4, 4)
    run_pquads.run(GL_RGBA, GL_LINEAR, GL_REPEAT, GL_DECAL, 'random', 4, 4)
    run_pquads.run(GL_RGBA, GL_LINEAR, GL_CLAMP, GL_REPLACE, 'white', 4, 4)
