#!/usr/bin/python3
"""Exact-tie LOD cases on a 64x64 mipmapped texture, screen-aligned triangle (w = 1):
s = s0 + a*x/64, t = t0 + b*x/64 so that dsdx*W = a, dtdx*H = b, no y variation and
rho^2 = a^2 + b^2 exactly.
 - rho^2 = 1 (lod 0: magnified, since the test is lod > 0),
 - rho^2 = 2, 8, 32 (lod 0.5, 1.5, 2.5: the nearest-mip rounding ties),
 - each also scaled by 1 +/- 2^-10,
with no LOD parameters (special ilog2_sqrt path for *_MIPMAP_NEAREST) and with
GL_TEXTURE_MIN_LOD = 2^-20 (general path: iround(0.5*fast_log2(rho^2))).
usage: run_mipedge.py [variant]"""
import os as _os, sys as _sys
_sys.path.insert(0, _os.path.join(_os.path.dirname(_os.path.abspath(__file__)), '..'))  # model.py, run_persp.py
import sys, os
import numpy as np
import run_mip as R
import mipmodel as M
from model import F, GL_NEAREST, GL_LINEAR, GL_REPEAT
from mipmodel import (GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST,
                      GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR)
M.VARIANT = sys.argv[1] if len(sys.argv) > 1 else None
rng = np.random.default_rng(3)
stats = {}
cases = [(1, 0), (1, 1), (2, 2), (4, 4), (F(2 ** 0.5), F(0))]
for (a, b) in cases:
    for scale in ((1.0,) if os.environ.get("EDGE_FAST") else (1.0, 1 + 2 ** -10, 1 - 2 ** -10)):
        a_, b_ = F(a * scale), F(b * scale)
        s0, t0 = F(1 / 64), F(3 / 64)
        vs = [((F(-1), F(-1), F(0), F(1)), [s0, t0, F(0), F(1)], [F(1)] * 4),
              ((F(1), F(-1), F(0), F(1)), [F(s0 + a_), F(t0 + b_), F(0), F(1)], [F(1)] * 4),
              ((F(-1), F(1), F(0), F(1)), [s0, t0, F(0), F(1)], [F(1)] * 4)]
        for mn in (GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR):
            for mg in (GL_NEAREST, GL_LINEAR):
                for params in ({}, {'minlod': 2.0 ** -20}):
                    key = (f"rho2={float(a_)**2 + float(b_)**2:.6f}", R.NAME[mn], R.NAME[mg], 'minlod' if params else 'plain')
                    R.one(rng, mn, mg, GL_REPEAT, 64, 64, stats, params=params, verts_in=vs, key=key)
tot = totp = 0
for k, v in stats.items():
    lv = " ".join(f"L{l}:{n}" for l, n in sorted(v['levels'].items()))
    print(f"{' '.join(k):40s} pixels {v['pix']:5d} mismatches {v['bad']:4d} mag {v['mag']:4d} {lv}")
    tot += v['bad']; totp += v['pix']
print(f"TOTAL pixels {totp} mismatches {tot} (variant {M.VARIANT})")
