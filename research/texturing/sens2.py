#!/usr/bin/python3
"""More sensitivity checks: NPOT repeat via integer modulo; no vertex reordering."""
import sys, numpy as np, model, run_pquads, run_persp
from model import *
v = sys.argv[1]
if v == 'npot_mod':
    on, ol = model.aos_nearest_index, model.aos_linear_index
    def ni(s, n, wrap):
        if wrap == GL_REPEAT and n & (n - 1): return int(np.floor(F(F(s) * F(n)))) % n
        return on(s, n, wrap)
    def li(s, n, wrap):
        if wrap == GL_REPEAT and n & (n - 1):
            k = int(np.rint(F(F(s) * F(n * 256)))) - 128; i0 = (k >> 8) % n
            return i0, (i0 + 1) % n, k & 255
        return ol(s, n, wrap)
    model.aos_nearest_index, model.aos_linear_index = ni, li
    exec(open('run_bigcoords.py').read().split('tot = 0')[0])
    for filt in (GL_NEAREST, GL_LINEAR):
        run_pquads.run(GL_RGBA, filt, GL_REPEAT, GL_REPLACE, 'white', 1000, 1)
        run_pquads.run(GL_RGBA, filt, GL_REPEAT, GL_REPLACE, 'white', 7, 5)
elif v == 'noreorder':
    os_ = run_persp.setup
    def setup(verts):
        p = [vv['pos'] for vv in verts]
        X = [run_persp.snap(q[0]) for q in p]; Y = [run_persp.snap(q[1]) for q in p]
        area = (X[0] - X[1]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[0] - Y[1])
        if area < 0:  # pre-swap so that os_ swaps back -> net: no reordering
            verts = [verts[1], verts[0], verts[2]]
        return os_(verts)
    run_persp.setup = setup
    run_persp.run(GL_LINEAR, GL_REPEAT, GL_REPLACE, 4096, 1, tag="s")
