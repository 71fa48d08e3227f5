#!/usr/bin/python3
"""Mipmap completeness as Mesa 22.3 applies it (_mesa_test_texobj_completeness), observed:
each level L is filled with one colour C(L); a full-screen pair of triangles with vertex
colour (255,0,0,255), GL_REPLACE, s,t chosen so that rho (texels of level 0 per pixel) is the number given, hence a known level.
The output is either C(level) (textured) or red (untextured: the unit counts as off).
usage: run_complete.py"""
import os as _os, sys as _sys
_sys.path.insert(0, _os.path.join(_os.path.dirname(_os.path.abspath(__file__)), '..'))  # model.py, run_persp.py
import subprocess, os
import numpy as np
HERE = os.path.dirname(os.path.abspath(__file__))
GL_RGBA, GL_RGB, GL_RGBA8, GL_LUMINANCE = 0x1908, 0x1907, 0x8058, 0x1909
GL_NEAREST, GL_LINEAR, NMN, LML = 0x2600, 0x2601, 0x2700, 0x2703
BASE, MAXL, MINLOD, MAXLOD = 0x813C, 0x813D, 0x813A, 0x813B


def col(L):
    return (40 * L + 10, 200 - 20 * L, 77, 255)


def scene(levels, minf, extra=(), rho=1.0, fmt_data=GL_RGBA):
    """levels: list of (L, w, h, ifmt); rho = texels of level 0 per pixel (both axes)."""
    sc = ["fb 64 64", "newtex"]
    for (L, w, h, ifmt) in levels:
        c = col(L)
        px = list(c[:3]) if fmt_data == GL_RGB else list(c)
        sc.append(f"level {L} {w} {h} {ifmt} {fmt_data} " + " ".join(str(v) for v in px * (w * h)))
    sc += [f"filter {minf} {GL_NEAREST}", f"env {0x1E01}", "identity"] + list(extra)
    sc.append("tris 2")
    w0 = levels[0][1] << levels[0][0]
    S = float(rho) * 64 / w0
    for (x, y, s, t) in ((-1, -1, 0, 0), (1, -1, S, 0), (1, 1, S, S), (-1, -1, 0, 0), (1, 1, S, S), (-1, 1, 0, S)):
        sc.append(f"{x} {y} 0 1 {s} {t} 0 1 1 0 0 1")
    sc.append("end")
    scf = os.path.join(HERE, f"sc_cp_{os.getpid()}.txt"); of = os.path.join(HERE, f"o_cp_{os.getpid()}.rgba")
    open(scf, "w").write("\n".join(sc) + "\n")
    subprocess.run([os.path.join(HERE, "texprobe"), scf, of], check=True)
    img = np.fromfile(of, dtype=np.uint8).reshape(64, 64, 4)
    vals = {tuple(int(v) for v in img[y, x]) for y in range(64) for x in range(64)}
    names = []
    for v in sorted(vals):
        if v == (255, 0, 0, 255):
            names.append("untextured")
        else:
            L = [L for L in range(16) if col(L)[:3] == v[:3]]
            names.append(f"level {L[0]}" if L else f"colour {v}")
    return names


def chain(w, h, ifmt=GL_RGBA, start=0, stop=None):
    out = []; L = 0
    while True:
        if L >= start and (stop is None or L <= stop):
            out.append((L, w, h, ifmt))
        if w == 1 and h == 1:
            break
        w, h = max(1, w // 2), max(1, h // 2); L += 1
    return out


cases = []
full = chain(16, 16)                                       # 16x16 .. 1x1 (levels 0..4)
cases.append(("full chain 16x16, NEAREST_MIPMAP_NEAREST, rho 4 (level 2 expected)", full, NMN, (), 4))
cases.append(("full chain, rho 64 (beyond the last level: clamped to 4)", full, NMN, (), 64))
cases.append(("level 2 missing", [l for l in full if l[0] != 2], NMN, (), 4))
cases.append(("level 4 (1x1) missing", full[:-1], NMN, (), 4))
cases.append(("level 4 missing, MAX_LEVEL 3", full[:-1], NMN, (f"texi {MAXL} 3",), 64))
cases.append(("level 1 is 8x4 instead of 8x8", [(L, w, h if L != 1 else 4, f) for (L, w, h, f) in full], NMN, (), 4))
cases.append(("level 1 is 16x16 (no halving)", [(L, w if L != 1 else 16, h if L != 1 else 16, f) for (L, w, h, f) in full], NMN, (), 4))
cases.append(("level 3 internal format GL_RGB (others GL_RGBA)", [(L, w, h, GL_RGB if L == 3 else f) for (L, w, h, f) in full], NMN, (), 4))
cases.append(("level 3 internal format GL_RGBA8 (others GL_RGBA)", [(L, w, h, GL_RGBA8 if L == 3 else f) for (L, w, h, f) in full], NMN, (), 4))
cases.append(("all levels GL_RGBA8", [(L, w, h, GL_RGBA8) for (L, w, h, f) in full], NMN, (), 4))
cases.append(("level 2 missing, min filter GL_LINEAR", [l for l in full if l[0] != 2], GL_LINEAR, (), 4))
cases.append(("only level 0, GL_NEAREST_MIPMAP_NEAREST", full[:1], NMN, (), 4))
cases.append(("only level 0, MAX_LEVEL 0", full[:1], NMN, (f"texi {MAXL} 0",), 4))
cases.append(("levels 0..2, MAX_LEVEL 2, rho 64", chain(16, 16, stop=2), NMN, (f"texi {MAXL} 2",), 64))
cases.append(("levels 0..2, MAX_LEVEL 2, MAX_LOD 1, rho 64", chain(16, 16, stop=2), NMN, (f"texi {MAXL} 2", f"texf {MAXLOD} 1.0"), 64))
cases.append(("levels 1..4 only, BASE_LEVEL 1, rho 4 (level 2 expected)", chain(16, 16, start=1), NMN, (f"texi {BASE} 1",), 4))
cases.append(("levels 1..4 only, BASE_LEVEL 0", chain(16, 16, start=1), NMN, (), 2))
cases.append(("full, BASE_LEVEL 2, rho 4 (level 2, magnified at base 2)", full, NMN, (f"texi {BASE} 2",), 4))
cases.append(("full, BASE_LEVEL 2, MAX_LEVEL 1 (max < base), mip filter", full, NMN, (f"texi {BASE} 2", f"texi {MAXL} 1"), 1))
cases.append(("full, BASE_LEVEL 2, MAX_LEVEL 1 (max < base), GL_LINEAR", full, GL_LINEAR, (f"texi {BASE} 2", f"texi {MAXL} 1"), 1))
cases.append(("full, BASE_LEVEL 5 (no image there), GL_LINEAR", full, GL_LINEAR, (f"texi {BASE} 5",), 1))
cases.append(("full, MIN_LOD 2.5, rho 1", full, NMN, (f"texf {MINLOD} 2.5",), 1))
cases.append(("full, MIN_LOD = MAX_LOD = 3, rho 64", full, NMN, (f"texf {MINLOD} 3.0", f"texf {MAXLOD} 3.0"), 64))
cases.append(("full, MIN_LOD 3 > MAX_LOD 1, rho 64 (max applied first, then min)", full, NMN, (f"texf {MINLOD} 3.0", f"texf {MAXLOD} 1.0"), 64))
cases.append(("full, MIN_LOD 3 > MAX_LOD 1, rho 1", full, NMN, (f"texf {MINLOD} 3.0", f"texf {MAXLOD} 1.0"), 1))
cases.append(("full, MIN_LOD 1.5, rho 1 (iround(1.5) = 2)", full, NMN, (f"texf {MINLOD} 1.5",), 1))
cases.append(("full, MIN_LOD 0.5, rho 1 (iround(0.5) = 0: lod > 0 so minified, level 0)", full, NMN, (f"texf {MINLOD} 0.5",), 1))
cases.append(("full, MIN_LOD = MAX_LOD = 1, LOD_BIAS 2, rho 1 (bias not added)", full, NMN, (f"texf {MINLOD} 1.0", f"texf {MAXLOD} 1.0", "texf 34049 2.0"), 1))
cases.append(("full, LOD_BIAS 2, rho 1", full, NMN, ("texf 34049 2.0",), 1))
cases.append(("full, LOD_BIAS 2, unit LOD_BIAS -1, rho 1", full, NMN, ("texf 34049 2.0", "envf 34048 34049 -1.0"), 1))
cases.append(("full, LOD_BIAS 20 (clamped to 16), unit bias -13, rho 1 (16-13 = 3)", full, NMN, ("texf 34049 20.0", "envf 34048 34049 -13.0"), 1))
cases.append(("full, MAX_LOD -1, rho 64", full, NMN, (f"texf {MAXLOD} -1.0",), 64))
cases.append(("NPOT 13x7 chain 13x7,6x3,3x1,1x1, rho 2 (level 1 expected)", chain(13, 7), NMN, (), 2))
cases.append(("NPOT 13x7 with level 1 = 7x4 (rounded up)", [(L, (7 if L == 1 else w), (4 if L == 1 else h), f) for (L, w, h, f) in chain(13, 7)], NMN, (), 2))
cases.append(("non-square 16x4 chain down to 1x1 (16x4,8x2,4x1,2x1,1x1)", chain(16, 4), NMN, (), 16))
cases.append(("16x4 chain stopping at 4x1 (levels 3,4 missing)", chain(16, 4, stop=2), NMN, (), 16))
cases.append(("full, level 3 respecified afterwards as 0x0", full + [(3, 0, 0, GL_RGBA)], NMN, (), 4))
cases.append(("full, extra level 5 (1x1) beyond the chain", full + [(5, 1, 1, GL_RGBA)], NMN, (), 64))
for (name, lv, mf, extra, span) in cases:
    print(f"{name:75s}: {', '.join(scene(lv, mf, extra, span))}")
