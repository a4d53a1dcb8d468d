#!/usr/bin/python3
"""Plot a Fastpow report: error-vs-time scatter with Pareto front, and an
error heatmap over (S, cos alpha).

Reads REPORT.json (written by the report tool) and writes
OUTDIR/error_vs_time.png and OUTDIR/heatmap.png.  Prints the methods on the
Pareto front (lower time and lower max abs error are both better) to stdout.
"""

import argparse
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402

STYLE = {  # kind -> (label, marker, colour)
    "rung": ("rung (Fastpow)", "o", "tab:blue"),
    "peer": ("peer", "s", "tab:orange"),
}
OTHER_STYLE = ("other", "D", "tab:gray")

# Label offsets in points, tried in order until one does not overlap.
LABEL_OFFSETS = [(6, 6), (6, -12), (-6, 6), (-6, -12), (10, 0), (-10, 0),
                 (0, 12), (0, -16), (14, 14), (14, -20), (-14, 14), (-14, -20)]


def as_number(v):
    """float(v) if v is a finite real number, else None."""
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        return None
    v = float(v)
    return v if math.isfinite(v) else None


def collect_points(methods, time_key, floor):
    points, skipped = [], []
    for m in methods:
        name = str(m.get("name", "?"))
        ns = m.get("ns") if isinstance(m.get("ns"), dict) else {}
        t = as_number(ns.get(time_key))
        e = as_number(m.get("max_abs"))
        if t is None or t <= 0:
            skipped.append((name, "time %r missing or non-positive" % ns.get(time_key)))
            continue
        if e is None or e < 0:
            skipped.append((name, "max_abs %r missing or negative" % m.get("max_abs")))
            continue
        points.append({"name": name, "kind": m.get("kind"), "t": t, "e": e,
                       "y": max(e, floor), "floored": e < floor})
    return points, skipped


def pareto_front(points):
    """Points not dominated by another: q dominates p if q.t <= p.t and
    q.e <= p.e with at least one strict.  Uses the true error (not floored)."""
    front = []
    for p in points:
        dominated = any(q is not p and q["t"] <= p["t"] and q["e"] <= p["e"]
                        and (q["t"] < p["t"] or q["e"] < p["e"]) for q in points)
        if not dominated:
            front.append(p)
    front.sort(key=lambda p: (p["t"], p["e"]))
    return front


def overlaps(a, b):
    return not (a.x1 < b.x0 or b.x1 < a.x0 or a.y1 < b.y0 or b.y1 < a.y0)


def place_labels(fig, ax, points):
    """Greedy placement: each label takes the first offset whose box overlaps
    neither the labels already placed nor any marker; if none is free, the
    offset with the fewest overlaps."""
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    r = 6  # half-size of a marker box in pixels
    boxes = []
    for p in points:
        x, y = ax.transData.transform((p["t"], p["y"]))
        boxes.append(matplotlib.transforms.Bbox([[x - r, y - r], [x + r, y + r]]))

    def make(p, off):
        dx, dy = off
        return ax.annotate(p["name"], (p["t"], p["y"]), xytext=(dx, dy),
                           textcoords="offset points", fontsize=8,
                           ha="left" if dx >= 0 else "right",
                           va="bottom" if dy >= 0 else "top", zorder=5)

    for p in sorted(points, key=lambda p: (p["t"], p["y"])):
        best_off, best_n = LABEL_OFFSETS[0], None
        for off in LABEL_OFFSETS:
            ann = make(p, off)
            box = ann.get_window_extent(renderer)
            ann.remove()
            n = sum(overlaps(box, b) for b in boxes)
            if best_n is None or n < best_n:
                best_off, best_n = off, n
            if n == 0:
                break
        ann = make(p, best_off)
        boxes.append(ann.get_window_extent(renderer))


def plot_error_vs_time(data, outdir, floor, time_key):
    methods = data.get("methods") or []
    points, skipped = collect_points(methods, time_key, floor)
    for name, why in skipped:
        print("skipped %s: %s" % (name, why), file=sys.stderr)

    fig, ax = plt.subplots(figsize=(10, 7))
    ax.set_xscale("log")
    ax.set_yscale("log")
    front = pareto_front(points)

    kinds = {}
    for p in points:
        kinds.setdefault(p["kind"] if p["kind"] in STYLE else None, []).append(p)
    for kind, pts in kinds.items():
        label, marker, colour = STYLE.get(kind, OTHER_STYLE)
        normal = [p for p in pts if not p["floored"]]
        if normal:
            ax.scatter([p["t"] for p in normal], [p["y"] for p in normal],
                       marker=marker, color=colour, s=40, zorder=3, label=label)
        floored = [p for p in pts if p["floored"]]
        if floored:
            ax.scatter([p["t"] for p in floored], [p["y"] for p in floored],
                       marker="v", color=colour, s=50, zorder=3,
                       label="%s, error 0 (plotted at %g)" % (label, floor))

    if front:
        xs = [p["t"] for p in front]
        ys = [p["y"] for p in front]
        xmax = max(p["t"] for p in points)
        if xmax > xs[-1]:
            xs.append(xmax * 1.15)
            ys.append(ys[-1])
        ax.plot(xs, ys, drawstyle="steps-post", color="black", lw=1.2,
                alpha=0.7, zorder=2, label="Pareto front")
        ax.scatter([p["t"] for p in front], [p["y"] for p in front], s=180,
                   facecolors="none", edgecolors="black", linewidths=1.3,
                   zorder=4)

    if points:
        ax.margins(0.15)
        place_labels(fig, ax, points)
    else:
        ax.text(0.5, 0.5, "no method with positive time and valid error",
                transform=ax.transAxes, ha="center")
    ax.set_xlabel("time per element [ns] (%s)" % time_key)
    ax.set_ylabel("max absolute error vs. pow (log scale)")
    title = "Accuracy vs. speed: max abs error vs. ns/element (%s)" % time_key
    if data.get("machine"):
        title += "\n%s" % data["machine"]
    ax.set_title(title, fontsize=10)
    ax.grid(True, which="both", alpha=0.25)
    if points:
        ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    path = os.path.join(outdir, "error_vs_time.png")
    fig.savefig(path, dpi=150)
    plt.close(fig)
    return path, front


def cell_edges(centres, log):
    """Cell edges halfway between ascending centres (geometrically if log)."""
    v = np.log(centres) if log else np.asarray(centres, dtype=float)
    if v.size == 1:
        e = np.array([v[0] - 0.5, v[0] + 0.5])
    else:
        mid = (v[1:] + v[:-1]) / 2
        e = np.concatenate(([2 * v[0] - mid[0]], mid, [2 * v[-1] - mid[-1]]))
    return np.exp(e) if log else e


def plot_heatmap(data, outdir, floor, linear, log_s):
    hm = data.get("heatmap")
    if not isinstance(hm, dict):
        print("no heatmap in report; heatmap.png not written", file=sys.stderr)
        return None
    s = np.asarray(hm.get("s", []), dtype=float)
    c = np.asarray(hm.get("cos", []), dtype=float)
    raw = hm.get("abs_error", [])
    rows = [[np.nan if as_number(v) is None else float(v) for v in row]
            for row in raw if isinstance(row, list)]
    ragged = len(rows) != len(raw) or len({len(r) for r in rows}) > 1
    z = np.empty((0, 0)) if ragged or not rows else np.array(rows, dtype=float)
    if s.size == 0 or c.size == 0 or z.shape != (c.size, s.size):
        print("heatmap: abs_error shape %s does not match (len(cos), len(s)) = "
              "(%d, %d); heatmap.png not written" % (z.shape, c.size, s.size),
              file=sys.stderr)
        return None
    z = np.ma.masked_invalid(z)
    fig, ax = plt.subplots(figsize=(8, 6))
    pos = z[z > 0]
    norm, clipped = None, False
    if not linear and pos.size and pos.max() / max(pos.min(), floor) > 100:
        norm = LogNorm(vmin=max(pos.min(), floor), vmax=pos.max())
        clipped = bool((z < norm.vmin).any())
        z = np.ma.maximum(z, norm.vmin)
    if log_s and (s <= 0).any():
        print("heatmap: S has values <= 0; --log-s ignored", file=sys.stderr)
        log_s = False
    mesh = ax.pcolormesh(cell_edges(s, log_s), cell_edges(c, False), z,
                         shading="flat", cmap="viridis", norm=norm)
    if log_s:
        ax.set_xscale("log")
    cb = fig.colorbar(mesh, ax=ax)
    label = "absolute error"
    if norm:
        label += " (log scale"
        label += ", values < %g shown at %g)" % (norm.vmin, norm.vmin) if clipped else ")"
    cb.set_label(label)
    ax.set_xlabel("S (exponent)")
    ax.set_ylabel(r"cos $\alpha$ (base x)")
    ax.set_title("Absolute error of %s over (S, cos $\\alpha$)"
                 % hm.get("method", "?"))
    fig.tight_layout()
    path = os.path.join(outdir, "heatmap.png")
    fig.savefig(path, dpi=150)
    plt.close(fig)
    return path


def main(argv=None):
    ap = argparse.ArgumentParser(
        description="Plot a Fastpow report: OUTDIR/error_vs_time.png (max abs "
                    "error vs. ns/element, log-log, with the Pareto front) and "
                    "OUTDIR/heatmap.png (abs error over S and cos alpha). "
                    "Prints the Pareto-front methods to stdout.")
    ap.add_argument("report", metavar="REPORT.json", help="report written by the report tool")
    ap.add_argument("outdir", metavar="OUTDIR", help="directory for the PNGs (created if missing)")
    ap.add_argument("--time-key", help="key of methods[i].ns to use as time "
                                       "(default: the report's time_key)")
    ap.add_argument("--floor", type=float, default=1e-8,
                    help="errors below this (e.g. 0) are plotted at it (default 1e-8)")
    ap.add_argument("--linear-colour", action="store_true",
                    help="linear colour scale for the heatmap (default: log when "
                         "the errors span more than two decades)")
    ap.add_argument("--log-s", action="store_true",
                    help="log-scale S axis on the heatmap")
    args = ap.parse_args(argv)

    with open(args.report) as f:
        data = json.load(f)
    time_key = args.time_key or data.get("time_key")
    if not time_key:
        ap.error("report has no time_key; pass --time-key")
    os.makedirs(args.outdir, exist_ok=True)

    path, front = plot_error_vs_time(data, args.outdir, args.floor, time_key)
    print("wrote %s" % path, file=sys.stderr)
    hpath = plot_heatmap(data, args.outdir, args.floor, args.linear_colour,
                         args.log_s)
    if hpath:
        print("wrote %s" % hpath, file=sys.stderr)

    print("Pareto front (%s, fastest first):" % time_key)
    for p in front:
        print("  %-24s %-5s %10.4g ns  max_abs %.4g"
              % (p["name"], p["kind"] or "?", p["t"], p["e"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
