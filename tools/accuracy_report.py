#!/usr/bin/python3
"""docs/accuracy.md and its plots from glff-accuracy's JSON (./run accuracy runs both).

    accuracy_report.py LLVMPIPE.json SOFTPIPE.json DOCS_DIR

LLVMPIPE.json is the full run (glff's three precision modes and llvmpipe); SOFTPIPE.json the
--mesa-only run under GALLIUM_DRIVER=softpipe. Writes DOCS_DIR/accuracy.md,
DOCS_DIR/img/accuracy.png (error against run time) and DOCS_DIR/img/tessellation.png.
"""
import json
import os
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

MODES = ["mesa", "precise", "fast"]
KINDS = [("corpus", "corpus scenes"), ("stiff", "stiff and extreme cases"), ("random", "random lighting states")]
FLOOR = 1e-10  # where an error of exactly 0 is drawn on a log axis
STYLE = {
    "mesa": dict(marker="o", color="tab:blue", label="glff mesa (default)"),
    "precise": dict(marker="s", color="tab:green", label="glff precise"),
    "fast": dict(marker="^", color="tab:orange", label="glff fast"),
    "llvmpipe": dict(marker="x", color="black", label="Mesa llvmpipe"),
    "softpipe": dict(marker="+", color="tab:gray", label="Mesa softpipe"),
}


def fmt(x, digits=2):
    if x is None:
        return "-"
    if isinstance(x, int) or x == 0:
        return str(int(x))
    return f"{x:.{digits}g}"


def median(xs):
    xs = [x for x in xs if x is not None]
    return statistics.median(xs) if xs else None


def worst(xs):
    xs = [x for x in xs if x is not None]
    return max(xs) if xs else None


def err(entry, key):
    e = entry.get("vertex_error")
    return None if not e else e[key]


def summary_rows(scenes, soft):
    rows = []
    for m in MODES:
        ms = [s["modes"][m]["ms"] for s in scenes]
        ratios = [s["mesa"]["ms"] / s["modes"][m]["ms"] for s in scenes if s["modes"][m]["ms"] > 0]
        px = [s["modes"][m]["pixels_vs_llvmpipe"] for s in scenes]
        rows.append([
            f"glff {m}", fmt(median(ms), 3), fmt(median(ratios), 3),
            fmt(worst(err(s["modes"][m], "max") for s in scenes)),
            fmt(median(err(s["modes"][m], "mean") for s in scenes)),
            fmt(worst(err(s["modes"][m], "max8") for s in scenes)),
            fmt(median(err(s["modes"][m], "mean8") for s in scenes)),
            f"{sum(1 for p in px if p)} ({sum(px)} px)",
        ])
    rows.append([
        "Mesa llvmpipe", fmt(median(s["mesa"]["ms"] for s in scenes), 3), "1",
        *(("= glff mesa",) * 4 if scenes[0]["kind"] == "corpus" else (
            fmt(worst(err(s["mesa"], "max") for s in scenes)), fmt(median(err(s["mesa"], "mean") for s in scenes)),
            fmt(worst(err(s["mesa"], "max8") for s in scenes)), fmt(median(err(s["mesa"], "mean8") for s in scenes)))),
        "0 (the reference)",
    ])
    ok = [soft[s["name"]] for s in scenes if s["name"] in soft and "ms" in soft[s["name"]]["mesa"]]
    crashed = [s["name"] for s in scenes if s["name"] in soft and "crashed" in soft[s["name"]]["mesa"]]
    if ok:
        by_name = {s["name"]: s for s in scenes}
        ratios = [by_name[o["name"]]["mesa"]["ms"] / o["mesa"]["ms"] for o in ok if o["mesa"]["ms"] > 0]
        px = [o["mesa"]["pixels_vs_llvmpipe"] for o in ok]
        corpus = scenes[0]["kind"] == "corpus"
        rows.append([
            "Mesa softpipe", fmt(median(o["mesa"]["ms"] for o in ok), 3), fmt(median(ratios), 3),
            *(("not visible",) * 4 if corpus else (
                fmt(worst(err(o["mesa"], "max") for o in ok)), fmt(median(err(o["mesa"], "mean") for o in ok)),
                fmt(worst(err(o["mesa"], "max8") for o in ok)), fmt(median(err(o["mesa"], "mean8") for o in ok)))),
            f"{sum(1 for p in px if p)} ({sum(px)} px)" + (f"; crashed on {len(crashed)}" if crashed else ""),
        ])
    return rows, crashed


def table(header, rows):
    out = ["| " + " | ".join(header) + " |", "| " + " | ".join("---" for _ in header) + " |"]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(out)


def cell(e, px=None, ms=None, hidden=False):
    parts = []
    if hidden:
        parts.append("vertices not visible")
    elif e and e.get("vertex_error"):
        v = e["vertex_error"]
        parts.append(f"{fmt(v['max'])} / {fmt(v['mean'])} ({v['max8']}, {fmt(v['mean8'])})")
    else:
        parts.append("unlit")
    if px is not None:
        parts.append(f"{px} px")
    if ms is not None:
        parts.append(f"{ms:.3g} ms")
    return " · ".join(parts)


def findings(full, soft):
    corpus = [s for s in full["scenes"] if s["kind"] == "corpus"]
    lit = [s for s in corpus if s["modes"]["mesa"]["lit_vertices"] >= 1000]
    speed = {m: median(s["modes"]["mesa"]["ms"] / s["modes"][m]["ms"] for s in lit) for m in ("precise", "fast")}
    differ = {m: sum(1 for s in corpus if s["modes"][m]["pixels_vs_llvmpipe"]) for m in MODES}
    bad = [s["name"] for s in corpus if (err(s["modes"]["mesa"], "max") or 0) > 1 / 255]
    sp = [soft[s["name"]]["mesa"] for s in corpus if s["name"] in soft and "ms" in soft[s["name"]]["mesa"]]
    return [
        "What the numbers say:",
        "",
        f"* **mesa** gives llvmpipe's image on all {len(corpus)} corpus scenes ({differ['mesa']} differ), so its "
        "error is Mesa's: float rounding (about 1e-7) and llvmpipe's 16-bit pow (up to a few 1e-6), except where "
        "Mesa departs from the equation (a degenerate case's NaN, clamped to 1; the shininess-0 and two-sided "
        f"quirks of docs/matching-mesa.md): {len(bad)} scenes with a vertex more than 1/255 off" + (" (" + ", ".join(f"`{b}`" for b in bad) + ")" if bad else "") + ".",
        f"* **precise** is within {fmt(worst(err(s['modes']['precise'], 'max') for s in full['scenes']))} of the "
        f"exact equation on every scene and case; {differ['precise']} corpus scenes then differ from llvmpipe, "
        "mostly by a pixel whose value sat on an 8-bit rounding boundary, over whole areas where Mesa departs "
        "from the equation. "
        f"On the {len(lit)} corpus scenes with 1000 lit vertices or more its run time is "
        f"{fmt(1 / speed['precise'], 3)} times mesa's (median).",
        f"* **fast** stays within 1/255 of mesa ({differ['fast']} scenes have a pixel one step off) and costs "
        f"{fmt(1 / speed['fast'], 3)} times mesa's run time on the same scenes: lighting is a small part of a "
        "draw here, most of the time goes to rasterization, so cheaper arithmetic in the vertex stage buys "
        "little.",
        f"* **softpipe** is faster than llvmpipe on these small scenes (no shader compilation; median "
        f"{fmt(median(o['ms'] for o in sp), 3)} ms against {fmt(median(s['mesa']['ms'] for s in corpus), 3)} ms), "
        f"rasterizes {sum(1 for o in sp if o['pixels_vs_llvmpipe'])} of the scenes differently, and crashed on "
        f"{sum(1 for s in corpus if 'crashed' in soft.get(s['name'], {}).get('mesa', {}))}.",
        "",
    ]


def plot_accuracy(full, soft, path):
    fig, axes = plt.subplots(1, 2, figsize=(13, 5.5))
    for ax, kinds, title in ((axes[0], ["corpus"], "corpus scenes"),
                             (axes[1], ["stiff", "random"], "stiff and extreme cases, random states")):
        scenes = [s for s in full["scenes"] if s["kind"] in kinds]
        for m in MODES:
            xs = [s["modes"][m]["ms"] for s in scenes if err(s["modes"][m], "max") is not None]
            ys = [max(err(s["modes"][m], "max"), FLOOR) for s in scenes if err(s["modes"][m], "max") is not None]
            ax.scatter(xs, ys, s=18, alpha=0.6, **STYLE[m])
        # llvmpipe: its own time; its per-vertex error is glff mesa's on the corpus (identical
        # pixels on every scene), measured directly on the stiff cases.
        src = (lambda s: s["modes"]["mesa"]) if "corpus" in kinds else (lambda s: s["mesa"])
        pts = [(s["mesa"]["ms"], err(src(s), "max")) for s in scenes if err(src(s), "max") is not None]
        ax.scatter([p[0] for p in pts], [max(p[1], FLOOR) for p in pts], s=18, alpha=0.6, **STYLE["llvmpipe"])
        if "corpus" not in kinds:
            sp = [soft[s["name"]]["mesa"] for s in scenes if s["name"] in soft and "ms" in soft[s["name"]]["mesa"]]
            pts = [(e["ms"], err(e, "max")) for e in sp if err(e, "max") is not None]
            ax.scatter([p[0] for p in pts], [max(p[1], FLOOR) for p in pts], s=30, alpha=0.8, **STYLE["softpipe"])
        else:
            sp = [soft[s["name"]]["mesa"]["ms"] for s in scenes if s["name"] in soft and "ms" in soft[s["name"]]["mesa"]]
            ax.scatter(sp, [FLOOR * 0.3] * len(sp), s=30, alpha=0.5, marker="+", color="tab:gray",
                       label="Mesa softpipe (time only)")
        ax.axhline(1 / 255, color="red", lw=0.8, ls="--")
        ax.text(0.01, 1 / 255 * 1.3, "1/255", color="red", fontsize=8, transform=ax.get_yaxis_transform())
        ax.axhline(1e-6, color="green", lw=0.8, ls=":")
        ax.text(0.01, 1.3e-6, "1e-6", color="green", fontsize=8, transform=ax.get_yaxis_transform())
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("run time, ms (median; GL calls to glFinish)")
        ax.set_ylabel("largest per-vertex colour error against the exact equation")
        ax.set_title(title)
        ax.grid(True, which="both", alpha=0.2)
        ax.legend(fontsize=8, loc="center right")
    fig.suptitle(f"error against run time ({full['reference']}); 0 drawn at {FLOOR:g}")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_tessellation(rows, path):
    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 4.5))
    sl = [r["slices"] for r in rows]
    a.loglog(sl, [r["error"]["max8"] for r in rows], "o-", label="largest pixel error")
    a.loglog(sl, [r["error"]["mean8"] for r in rows], "s-", label="mean pixel error")
    a.axhline(1, color="red", lw=0.8, ls="--")
    a.set_xlabel("sphere slices (= stacks)")
    a.set_ylabel("error, 1/255 steps (Gouraud against exact per pixel)")
    a.set_title("per-vertex against per-pixel lighting, shininess 50")
    a.grid(True, which="both", alpha=0.2)
    a.legend(fontsize=8)
    b.loglog(sl, [r["glff_ms"] for r in rows], "o-", label="glff")
    b.loglog(sl, [r["mesa_ms"] for r in rows], "x-", color="black", label="Mesa llvmpipe")
    b.set_xlabel("sphere slices (= stacks)")
    b.set_ylabel("run time, ms (median)")
    b.set_title("cost of the tessellation (256x256)")
    b.grid(True, which="both", alpha=0.2)
    b.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    full = json.load(open(sys.argv[1]))
    softdoc = json.load(open(sys.argv[2]))
    docs = sys.argv[3]
    soft = {s["name"]: s for s in softdoc["scenes"]}
    os.makedirs(os.path.join(docs, "img"), exist_ok=True)
    plot_accuracy(full, soft, os.path.join(docs, "img", "accuracy.png"))
    tess = full.get("tessellation", [])
    if tess:
        plot_tessellation(tess, os.path.join(docs, "img", "tessellation.png"))

    md = [
        "# Error against run time",
        "",
        "<!-- Generated by `./run accuracy` (tools/glff-accuracy.cpp, tools/accuracy_report.py); do not edit. -->",
        "",
        f"Reference: {full['reference']}; softpipe run: {softdoc['reference']}. Times are medians of "
        f"{full['repeat']} renders (the scene's GL calls up to glFinish), glff's modes and Mesa timed in turn "
        "in one process on a shared 2-core machine: read ratios, not absolute times.",
        "",
        "glff's vertex stage has three precision modes (`glff::Precision`, chosen by `ContextConfig::precision`, "
        "the OSMesa attribute `OSMESA_GLFF_PRECISION`, or `GLFF_PRECISION=mesa|precise|fast`):",
        "",
        "* **mesa** (the default): llvmpipe's arithmetic, bit for bit.",
        "* **precise**: the GL 1.5 lighting equation in double, rounded to float once; promised within 1e-6 of "
        "the exact equation (checked by `stability_test`).",
        "* **fast**: a cubic 2^x in pow, the reciprocal-square-root estimate with one Newton step for the "
        "half and eye vectors, and no back-face lighting where culling hides every back face; promised within "
        "1/255 of mesa on every corpus scene (checked by `precision_corpus_test`).",
        "",
        "**Error** is the per-vertex colour after lighting and the [0,1] clamp against "
        "`conformance/exact_lighting.cpp`, the GL equation in double written from the specification: "
        "`max / mean` in colour units (1/255 = 0.0039), then `(max, mean)` after both are rounded to 8 bits, "
        "in 1/255 steps. Corpus vertices are read from inside glff (`ContextImpl::onVertices`); Mesa's are not "
        "visible there, but llvmpipe's equal glff mesa's wherever their images are identical, which they are "
        "on every corpus scene. On the stiff cases every vertex is drawn as a point into a float buffer, so "
        "both Mesa drivers' errors are measured directly. **px**: pixels that differ from llvmpipe's image.",
        "",
        "![error against run time](img/accuracy.png)",
        "",
    ]
    md += findings(full, soft)
    for kind, title in KINDS:
        scenes = [s for s in full["scenes"] if s["kind"] == kind]
        if not scenes:
            continue
        rows, crashed = summary_rows(scenes, soft)
        md += [f"## {title[0].upper() + title[1:]} ({len(scenes)})", "",
               table(["", "median ms", "median speed-up over llvmpipe", "worst max error", "median mean error",
                      "worst 8-bit max", "median 8-bit mean", "scenes differing from llvmpipe"], rows), ""]
        if crashed:
            md += ["softpipe crashed (segmentation fault inside Mesa) on: " + ", ".join(f"`{c}`" for c in crashed), ""]
        md += ["<details><summary>every " + ("scene" if kind == "corpus" else "case") + "</summary>", ""]
        header = ["", "lit vertices"] + [f"glff {m}" for m in MODES] + ["llvmpipe", "softpipe"]
        body = []
        for s in scenes:
            sp = soft.get(s["name"], {}).get("mesa", {})
            corpus = kind == "corpus"
            spcell = "crashed" if "crashed" in sp else cell(sp, sp.get("pixels_vs_llvmpipe"), sp.get("ms"), corpus)
            body.append([s["name"], s["modes"]["mesa"]["lit_vertices"]] +
                        [cell(s["modes"][m], s["modes"][m]["pixels_vs_llvmpipe"], s["modes"][m]["ms"]) for m in MODES] +
                        [cell(s["mesa"], None, s["mesa"]["ms"], corpus), spcell])
        md += [table(header, body), "", "</details>", ""]
    if tess:
        need = next((r for r in tess if r["error"]["max8"] <= 4), None)
        mean_ok = next((r for r in tess if r["error"]["mean8"] < 1), None)
        md += [
            "## Per-vertex against per-pixel lighting",
            "",
            "The lecture's equation is evaluated per vertex and interpolated (Gouraud, as GL does); how far is "
            "that from the equation evaluated at every pixel? A unit sphere (`glutSolidSphere`, slices = stacks) "
            "with a directional light, a red diffuse and a white specular of shininess 50, 256x256, orthographic; "
            "the exact image takes each pixel centre's point of the true sphere, through the same evaluator. "
            "Pixels within 1.5% of the silhouette are left out (a polygon's edge is not the sphere's). Error in "
            "1/255 steps over the RGB channels of the sphere's pixels; glff in its default mode.",
            "",
            "![tessellation](img/tessellation.png)",
            "",
            table(["slices", "vertices", "largest error", "mean error", "glff ms", "llvmpipe ms"],
                  [[r["slices"], r["vertices"], r["error"]["max8"], fmt(r["error"]["mean8"], 3),
                    fmt(r["glff_ms"], 3), fmt(r["mesa_ms"], 3)] for r in tess]),
            "",
            "The highlight is what needs vertices: Gouraud shading can only place a highlight's peak on a vertex, "
            "and a shininess-50 highlight falls to half its peak within about 10 degrees of it."
            + (f" The mean error drops below one 1/255 step at {mean_ok['slices']} slices ({mean_ok['vertices']} "
               "vertices)," if mean_ok else "")
            + (f" the largest error to 4 steps or fewer at {need['slices']} slices ({need['vertices']} vertices),"
               if need else "")
            + " and the run time grows with the vertex count from there on.",
            "",
        ]
    with open(os.path.join(docs, "accuracy.md"), "w") as f:
        f.write("\n".join(md))


if __name__ == "__main__":
    main()
