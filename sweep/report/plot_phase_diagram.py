"""Phase diagram of a sweep: kC (y) against k_sigma (x), colour = motility class,
marker = shape label, one panel per initial profile; an undetermined point (no rule held) is
hollow, edged in its nearest class's colour. Replicates (points at one place that differ
only in the seed of the initial noise) are one marker: the majority class of the cell, with
its probability written beside it when the replicates disagree (from the database's view
class_frequencies). Points a refinement added (`amoeba sweep --refine`) are drawn smaller, in
proportion to their spacing, and grey segments between neighbouring points of different
classes (points not finished left out) estimate the borders, cut to the panel's grid. The
legend counts each class over the cells; the title names the sweep and its preset. Embedded in
the `amoeba` binary and run by `amoeba plot phase-diagram`, which feeds it the points and the
frequencies as JSON; prints the title, the legend entries, the replicated cells, the number of
border segments of each panel and their extent against the grid's as one JSON line on stdout.

usage: plot_phase_diagram.py POINTS.json CELLS.json OUT.png [TITLE [SWEEP]]
"""
import json
import math
import sys

import matplotlib

matplotlib.use("Agg")  # no display: files only
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

import figure_check  # noqa: E402

from class_style import CLASSES  # noqa: E402
SHAPES = {
    "circular": "o", "oval": "h", "egg": "D", "stadium": "s",
    "fan": "^", "dumbbell": "P", "keratocyte": "*", None: "X",
}


def category(p):
    if p.get("state") == "failed":
        return "failed"
    if p.get("state") != "finished" or p.get("motility_class") not in CLASSES:
        return "unfinished"
    return p["motility_class"]


def nearest(p):
    """The nearest class of an undetermined point, from its stored analysis."""
    a = p.get("analysis_json")
    if isinstance(a, str):
        try:
            a = json.loads(a)
        except ValueError:
            a = None
    return a.get("nearest_class") if isinstance(a, dict) else None


def scaled(locs):
    """(k_sigma, kC) of each location on axes scaled to the unit square."""
    xs = [l[2] for l in locs] or [0]
    ys = [l[1] for l in locs] or [0]
    sx, sy = (max(xs) - min(xs)) or 1.0, (max(ys) - min(ys)) or 1.0
    return {l: (l[2] / sx, l[1] / sy) for l in locs}, sx, sy


def neighbour_distances(locs, pos):
    """Each location's distance to its nearest neighbour (unit-square scaling)."""
    return {a: min((math.dist(pos[a], pos[b]) for b in locs if b != a), default=0.0)
            for a in locs}


def neighbour_spacing(locs, near):
    """Each location's nearest-neighbour distance over the largest such distance (the coarse
    grid's): refined points are drawn smaller, in proportion."""
    top = max(near.values(), default=0.0) or 1.0
    # Only a clearly finer spacing (half or less, as refinement makes) shrinks a marker: an
    # uneven coarse grid keeps one size.
    return {a: near[a] / top if near[a] / top < 0.6 else 1.0 for a in locs}


def estimated_borders(drawn, pos, near, sx, sy):
    """Segments between neighbouring points of different classes: for each such pair, the
    perpendicular bisector across the gap, as long as the gap. Neighbours are Gabriel
    neighbours (no other point within the circle on the pair as diameter): on a grid the
    axis-adjacent pairs, and where refinement added points, the finer pairs. The segments
    join into an estimate of the borders that sharpens where refinement added points."""
    locs = list(drawn)
    pts = [pos[l] for l in locs]
    segments = []
    for i, a in enumerate(locs):
        for b in locs[i + 1:]:
            if drawn[a] == drawn[b]:
                continue
            d = math.dist(pos[a], pos[b])
            if d > 2.5 * max(near[a], near[b]):
                continue
            mid = ((pos[a][0] + pos[b][0]) / 2, (pos[a][1] + pos[b][1]) / 2)
            if any(math.dist(c, mid) <= d / 2 * (1 + 1e-6) for c in pts
                   if c != pos[a] and c != pos[b]):
                continue
            ux, uy = (pos[b][0] - pos[a][0]) / d, (pos[b][1] - pos[a][1]) / d
            h = d / 2
            mx, my = (a[2] + b[2]) / 2, (a[1] + b[1]) / 2
            segments.append(((mx - uy * h * sx, my + ux * h * sy),
                             (mx + uy * h * sx, my - ux * h * sy)))
    return segments


def clipped(segment, box):
    """The part of a segment inside box = (x0, x1, y0, y1), or None (Liang-Barsky). A side of
    zero width (a sweep with one value on that axis) does not clip."""
    (xa, ya), (xb, yb) = segment
    lo, hi = 0.0, 1.0
    for start, delta, low, high in ((xa, xb - xa, box[0], box[1]), (ya, yb - ya, box[2], box[3])):
        if high <= low:
            continue
        if delta == 0:
            if not low <= start <= high:
                return None
            continue
        t0, t1 = sorted(((low - start) / delta, (high - start) / delta))
        lo, hi = max(lo, t0), min(hi, t1)
    if lo >= hi:
        return None
    return ((xa + lo * (xb - xa), ya + lo * (yb - ya)), (xa + hi * (xb - xa), ya + hi * (yb - ya)))


def preset_words(points):
    """The preset the points ran at, for the title: one name, or each with its point count."""
    counts = {}
    for p in points:
        counts[p.get("preset")] = counts.get(p.get("preset"), 0) + 1
    if list(counts) == [None]:
        return "the scenes' own tolerances (no preset)"
    if len(counts) == 1:
        return f"preset {next(iter(counts))}"
    return "presets " + ", ".join(f"{k or 'none'} ({n})" for k, n in
                                  sorted(counts.items(), key=lambda kv: -kv[1]))


def location(p):
    return (str(p.get("profile")), p.get("kC"), p.get("k_sigma"))


def main(points_file, cells_file, out_file, title, sweep):
    with open(points_file) as f:
        points = [p for p in json.load(f)
                  if p.get("kC") is not None and p.get("k_sigma") is not None]
    with open(cells_file) as f:
        frequencies = {}  # location -> rows, most frequent outcome first
        for row in json.load(f):
            frequencies.setdefault(location(row), []).append(row)
    profiles = sorted({str(p.get("profile")) for p in points}) or ["(none)"]
    fig, axes = plt.subplots(1, len(profiles), figsize=(4.6 * len(profiles) + 2.2, 4.6),
                             squeeze=False, sharey=True)
    used_classes, used_shapes, counts, replicated, border_segments = set(), set(), {}, [], {}
    marked = []  # (axes, point, marker area): where each point's marker is, for links to it
    grid_extent, border_extent = {}, {}
    for ax, profile in zip(axes[0], profiles):
        at = {}
        for q in points:
            if str(q.get("profile")) == profile:
                at.setdefault(location(q), []).append(q)
        pos, sx, sy = scaled(list(at))
        near = neighbour_distances(list(at), pos)
        spacing = neighbour_spacing(list(at), near)
        drawn = {}
        for loc, group in at.items():
            p, probability = group[0], 1.0
            rows = frequencies.get(loc, [])
            if len(group) > 1 and rows:
                top = rows[0]
                probability = top["frequency"]
                p = next((q for q in group if category(q) == top["outcome"]), group[0])
                replicated.append({"profile": profile, "kC": loc[1], "k_sigma": loc[2],
                                   "majority": top["outcome"], "probability": probability,
                                   "replicates": top["replicates"]})
            cat = category(p)
            shape = p.get("shape") if p.get("shape") in SHAPES else None
            if cat in ("failed", "unfinished"):
                shape = None
            used_classes.add(cat)
            used_shapes.add(shape)
            counts[cat] = counts.get(cat, 0) + 1
            edge, width = "black", 0.5
            if cat == "undetermined":
                edge, width = CLASSES.get(nearest(p), ("black",))[0], 2.0
            drawn[loc] = cat
            ax.scatter(p["k_sigma"], p["kC"], c=CLASSES[cat][0], marker=SHAPES[shape],
                       s=90 * spacing[loc] ** 2, edgecolors=edge, linewidths=width, zorder=3)
            marked.append((ax, p, 90 * spacing[loc] ** 2))
            if probability < 1:
                ax.annotate(f"{probability:.2f}", (p["k_sigma"], p["kC"]), xytext=(6, 5),
                            textcoords="offset points", fontsize=7, zorder=4)
        # Borders lie between outcomes: a point not finished yet (a refinement under way) is
        # neither a side of one nor in the way of its neighbours.
        known = {l: c for l, c in drawn.items() if c != "unfinished"}
        # The bisector of an outer pair reaches past the last row or column, where no point
        # says anything: cut to the grid.
        box = (min(l[2] for l in at), max(l[2] for l in at), min(l[1] for l in at),
               max(l[1] for l in at)) if at else None  # no point with both axes: no grid
        borders = [c for c in (clipped(b, box) for b in estimated_borders(
            known, pos, neighbour_distances(list(known), pos), sx, sy)) if c is not None]
        border_segments[profile] = len(borders)
        grid_extent[profile] = list(box) if box else None
        ends = [e for b in borders for e in b]
        border_extent[profile] = ([min(e[0] for e in ends), max(e[0] for e in ends),
                                   min(e[1] for e in ends), max(e[1] for e in ends)]
                                  if ends else None)
        for (x0, y0), (x1, y1) in borders:
            ax.plot([x0, x1], [y0, y1], color="#444444", lw=1.2, zorder=2)
        ax.set_title(f"initial profile: {profile}")
        ax.set_xlabel(r"$k_\sigma$")
        ax.axvline(0, color="#bbbbbb", lw=0.8, zorder=1)
        ax.grid(True, color="#eeeeee", zorder=0)
    axes[0][0].set_ylabel(r"$k_C$")
    class_handles = [Line2D([], [], ls="", marker="o", ms=9, mfc=CLASSES[c][0], mec="black",
                            label=f"{CLASSES[c][1]} ({counts[c]})")
                     for c in CLASSES if c in used_classes]
    shape_handles = [Line2D([], [], ls="", marker=SHAPES[s], ms=9, mfc="white", mec="black",
                            label=s if s else "no shape") for s in SHAPES if s in used_shapes]
    class_title = "majority class (p < 1 written)" if replicated else "motility class"
    first = fig.legend(handles=class_handles, title=class_title, loc="upper right",
                       bbox_to_anchor=(1.0, 0.95), frameon=False)
    fig.add_artist(first)
    fig.legend(handles=shape_handles, title="shape", loc="lower right",
               bbox_to_anchor=(1.0, 0.05), frameon=False)
    named = f"sweep {sweep}, {preset_words(points)}"
    full_title = f"{title}\n{named}" if title else f"phase diagram: {named}"
    fig.suptitle(full_title)
    fig.tight_layout(rect=(0, 0, 1 - 2.0 / fig.get_figwidth(), 1))
    dpi = 120
    facts = figure_check.save(fig, out_file, dpi=dpi)
    # Each marker's centre and radius in the picture's pixels (origin top left), so a page can
    # link it to its point. Display coordinates are at the figure's own dpi, origin bottom left.
    scale, height = dpi / fig.dpi, fig.get_figheight() * fig.dpi
    markers = []
    for ax, p, area in marked:
        x, y = ax.transData.transform((p["k_sigma"], p["kC"]))
        markers.append({"point_id": p.get("point_id"), "x": round(float(x * scale), 1),
                        "y": round(float((height - y) * scale), 1),
                        "r": round(max(4.0, 0.5 * area ** 0.5 * dpi / 72), 1)})
    print(figure_check.dumps({"title": full_title, "markers": markers,
                      # as Agg sizes it: truncated, not rounded
                      "picture_size": [int(fig.get_figwidth() * dpi),
                                       int(fig.get_figheight() * dpi)], "legend": [h.get_label() for h in class_handles],
                      "counts": counts, "replicated_cells": replicated,
                      "border_segments": border_segments, "border_extent": border_extent,
                      "grid_extent": grid_extent, **facts}))


if __name__ == "__main__":
    if len(sys.argv) not in (4, 5, 6):
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4] if len(sys.argv) > 4 else "",
         sys.argv[5] if len(sys.argv) > 5 else "(unnamed)")
