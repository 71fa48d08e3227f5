#!/usr/bin/python3
"""rho^2 exactly 1 and one step either side: screen-aligned triangle (w=1), 16x16 texture,
s = scale * xw / 16 + 1/64 (so ds/dx * 16 = scale), t constant.  usage: run_lodedge.py [variant]"""
import sys
import run_lod as L
from model import *
stats = {}
for scale in (1.0, 1.0 + 2**-12, 1.0 - 2**-12, 0.5, 2.0):
    st = {}
    s0 = F(1 / 64); s1 = F(scale * 4 + 1 / 64)
    for minf, magf in ((GL_LINEAR, GL_NEAREST), (GL_NEAREST, GL_LINEAR)):
        vs = [((F(-1), F(-1), F(0), F(1)), [s0, F(0.3), F(0), F(1)], [F(1)] * 4),
              ((F(1), F(-1), F(0), F(1)), [s1, F(0.3), F(0), F(1)], [F(1)] * 4),
              ((F(-1), F(1), F(0), F(1)), [s0, F(0.3), F(0), F(1)], [F(1)] * 4)]
        L.one(minf, magf, GL_REPEAT, 16, 16, st, verts_in=vs)
    for k, v in st.items():
        print(f"scale {scale:.6f} min {k[0]} mag {k[1]}: pixels {v[0]}, minified {v[1]}, visible {v[3]}, mismatches {v[2]}")
