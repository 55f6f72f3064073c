"""Pictures of one run file: plot_run.py RUN.h5 PICTURES.json [--analysis A.json] [--time T]
[--fps F] [--title T].

PICTURES: a list of {kind, out}, kind one of trajectory | series | vacf | timeline | kymograph |
flow | movie, all drawn by this one process (one interpreter start and one read of the run for
all of a point's pictures). Prints one JSON line on stdout: per picture, whether it was drawn and
what was drawn (axis ranges, counts), so a caller can check the content, not only the file; or
why it was not.
Fields are stored [row = y][column = x] at cell centres x = origin + (i + 1/2) h.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.figure  # noqa: E402
import matplotlib.lines  # noqa: E402
import matplotlib.patches  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import contourpy  # noqa: E402  (matplotlib's own contour engine since 3.6)
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402

import figure_check  # noqa: E402
from class_style import CLASSES  # noqa: E402


class Run:
    def __init__(self, path):
        self.f = h5py.File(path, "r")
        g = self.f["grid"].attrs
        self.L, self.N = float(g["L"]), int(g["N"])
        self.h = self.L / self.N
        self.scene = json.loads(self.f.attrs["scene"])
        self.series = {k: np.asarray(v) for k, v in self.f["timeseries"].items()}
        self.times = np.asarray(self.f["snapshots/t"])
        self.origins = np.asarray(self.f["snapshots/origin"]).reshape(-1, 2)

    def field(self, name, i):
        # float32 files (output.precision) are drawn from the doubles they round to, as the
        # analysis reads them; a field the run did not keep is named, not a KeyError.
        if not self.has(name):
            kept = [k for k in self.f["snapshots"] if k not in ("t", "origin")]
            raise SystemExit(f"run file has no /snapshots/{name} (the run kept {', '.join(kept)})")
        return np.asarray(self.f["snapshots/" + name][i], dtype=np.float64)

    def has(self, name):
        return ("snapshots/" + name) in self.f

    def centred(self, name, i, shift):
        return np.roll(np.roll(self.field(name, i), shift[1], axis=0), shift[0], axis=1)

    def centre_shift(self, i):
        """Whole-cell shift that moves the cell (phi > 1/2) to the box centre, and the cell's
        centre relative to the box centre after the shift (physical units)."""
        phi = self.field("phi", i)
        N = self.N
        ang = 2 * np.pi * (np.arange(N) + 0.5) / N
        w = phi > 0.5
        if not w.any():
            return (0, 0), np.zeros(2)
        cx = np.angle(np.sum(w * np.exp(1j * ang)[None, :])) % (2 * np.pi)
        cy = np.angle(np.sum(w * np.exp(1j * ang)[:, None])) % (2 * np.pi)
        ix, iy = cx / (2 * np.pi) * N - 0.5, cy / (2 * np.pi) * N - 0.5
        shift = (int(round(N / 2 - 0.5 - ix)), int(round(N / 2 - 0.5 - iy)))
        rest = np.array([ix + shift[0] - (N / 2 - 0.5), iy + shift[1] - (N / 2 - 0.5)]) * self.h
        return shift, rest

    def local_coords(self):
        """Cell-centre coordinates of the grid relative to the box centre."""
        x = (np.arange(self.N) + 0.5) * self.h - 0.5 * self.L
        return np.meshgrid(x, x)

    def com_at(self, t):
        s = self.series
        return np.array([np.interp(t, s["t"], s["com_x"]), np.interp(t, s["t"], s["com_y"])])

    def vel_at(self, t):
        s = self.series
        return np.array([np.interp(t, s["t"], s["vel_x"]), np.interp(t, s["t"], s["vel_y"])])


def bilinear(f, h, L, x, y):
    """Periodic bilinear sample of a cell-centred field at coordinates relative to the box
    centre."""
    N = f.shape[0]
    gx, gy = (x + 0.5 * L) / h - 0.5, (y + 0.5 * L) / h - 0.5
    x0, y0 = np.floor(gx).astype(int), np.floor(gy).astype(int)
    tx, ty = gx - x0, gy - y0
    x0, y0, x1, y1 = x0 % N, y0 % N, (x0 + 1) % N, (y0 + 1) % N
    return ((1 - tx) * (1 - ty) * f[y0, x0] + tx * (1 - ty) * f[y0, x1]
            + (1 - tx) * ty * f[y1, x0] + tx * ty * f[y1, x1])


def contour_paths(X, Y, phi):
    """The cell contour (phi = 1/2) as polylines, from matplotlib's contour engine itself (no
    figure or artist made for it)."""
    return [np.asarray(v) for v in contourpy.contour_generator(X, Y, phi).lines(0.5)
            if len(v) > 2]


def snapshot_indices(run, count):
    n = len(run.times)
    return sorted(set(np.linspace(0, n - 1, min(count, n)).round().astype(int).tolist()))


def trajectory(run, out, args):
    """The centre-of-mass path with the cell's contour (coloured by activator) at 8 snapshots,
    each labelled with its time where the label overlaps no other text (snapshots at one place
    share a label). The axes hold the path
    and the contours, no more; when that makes the cell small (a runner's long path), a second
    panel draws the same contours side by side at a scale where their shapes show."""
    s = run.series
    x, y = s["com_x"], s["com_y"]
    R0 = float(run.scene.get("cell", {}).get("R0", 5.0))
    X, Y = run.local_coords()
    picks = snapshot_indices(run, 8)
    amax = max(float(np.max(run.field("a", i))) for i in picks) or 1.0
    norm = plt.Normalize(0, amax)
    cells = []  # (time, contour paths relative to the cell centre, activator along them, place)
    for i in picks:
        shift, rest = run.centre_shift(i)
        phi, a = run.centred("phi", i, shift), run.centred("a", i, shift)
        paths = [(v - rest, bilinear(a, run.h, run.L, v[:, 0], v[:, 1]))
                 for v in contour_paths(X, Y, phi)]
        cells.append((float(run.times[i]), paths, run.com_at(run.times[i])))
    points = [np.column_stack([x, y])] + [v + place for _, paths, place in cells
                                          for v, _ in paths]
    lo, hi = np.min([p.min(axis=0) for p in points], axis=0), np.max(
        [p.max(axis=0) for p in points], axis=0)
    span = float(max(hi - lo))
    small = span > 8 * R0  # a cell of diameter 2 R0 under a quarter of the axes: a dot
    fig, axes = plt.subplots(1, 2 if small else 1, figsize=(13, 5.2) if small else (7, 6),
                             squeeze=False, layout="constrained")
    ax = axes[0][0]
    ax.plot(x, y, "k-", lw=1)

    def draw(ax, v, vals, place, lw):
        pts = (v + place).reshape(-1, 1, 2)
        line = LineCollection(np.concatenate([pts[:-1], pts[1:]], axis=1), cmap="viridis",
                              norm=norm, lw=lw)
        line.set_array(0.5 * (vals[:-1] + vals[1:]))
        ax.add_collection(line)
        return line

    line, labels = None, []
    for t, paths, place in cells:
        for v, vals in paths:
            line = draw(ax, v, vals, place, 2 if not small else 1)
        if small:
            ax.plot(*place, "o", color="k", ms=3)
    # Consecutive snapshots within R0 of each other (a cell that stays put) share one label,
    # "first-last s": eight labels at one place could only be stacked or dropped.
    groups = []
    for t, _, place in cells:
        if groups and np.hypot(*(place - groups[-1][2])) < R0:
            groups[-1][1] = t
        else:
            groups.append([t, t, place])
    for first, last, place in groups:
        text = f"{first:.0f} s" if first == last else f"{first:.0f}-{last:.0f} s"
        labels.append(ax.annotate(text, place, xytext=(0, 6), textcoords="offset points",
                                  fontsize=7, ha="center", va="bottom"))
    # The path and contours with a margin, the shorter side widened to half the longer so a
    # straight run is not a sliver; never more than that.
    margin = 0.5 * R0
    lo, hi = lo - margin, hi + margin
    mid, half = 0.5 * (lo + hi), 0.5 * (hi - lo)
    half = np.maximum(half, 0.5 * half.max())
    xlim = [float(mid[0] - half[0]), float(mid[0] + half[0])]
    ylim = [float(mid[1] - half[1]), float(mid[1] + half[1])]
    ax.set_xlim(xlim)
    ax.set_ylim(ylim)
    ax.set_aspect("equal")
    ax.set_xlabel("x, um")
    ax.set_ylabel("y, um")
    ax.set_title("path of the centre of mass" if small else
                 "path and cell contours", fontsize=10)
    if small:
        # The same contours, each about its own centre, four to a row, 3 R0 apart.
        sx = axes[0][1]
        step = 3.0 * R0
        for k, (t, paths, _) in enumerate(cells):
            slot = np.array([(k % 4) * step, -(k // 4) * step])
            for v, vals in paths:
                draw(sx, v, vals, slot, 2)
            sx.plot(*slot, "+", color="k", ms=5)
            labels.append(sx.annotate(f"{t:.0f} s", slot + [0, -1.25 * R0], xytext=(0, 0),
                                      textcoords="offset points", fontsize=8, ha="center",
                                      va="top"))
        rows = (len(cells) + 3) // 4
        sx.set_xlim(-0.5 * step, 3.5 * step)
        sx.set_ylim(-(rows - 0.5) * step, 0.5 * step)
        sx.set_aspect("equal")
        sx.set_xlabel("x - x_c, um")
        sx.set_ylabel("y - y_c, um")
        sx.set_title("cell contours about their centres", fontsize=10)
    if line is not None:
        fig.colorbar(line, ax=axes.ravel().tolist(), label="activator a on the contour")
    fig.suptitle(args.title or "trajectory and cell contours (coloured by activator)")
    placed, removed = figure_check.place_labels(fig, labels)
    facts = figure_check.save(fig, out, dpi=110)
    return {"xlim": xlim, "ylim": ylim, "margin": margin, "contours": len(cells),
            "path_extent": [float(x.min()), float(x.max()), float(y.min()), float(y.max())],
            "content_extent": [float(lo[0] + margin), float(hi[0] - margin),
                               float(lo[1] + margin), float(hi[1] - margin)],
            "shapes_panel": small,
            "time_labels": {"placed": len(placed), "removed": removed,
                            "texts": [t.get_text() for t in placed]},
            **facts}


def series(run, out, args):
    s = run.series
    t = s["t"]
    speed = np.hypot(s["vel_x"], s["vel_y"])
    pol = np.hypot(s["polarity_x"], s["polarity_y"])
    angle = np.degrees(np.unwrap(np.arctan2(s["polarity_y"], s["polarity_x"])))
    fig, axes = plt.subplots(4, 1, figsize=(8, 9), sharex=True)
    for ax, v, label in zip(axes, [speed, s["elongation"], pol, angle],
                            ["speed, um/s", "elongation log2(a/b)", "polarity |P|",
                             "RD angle (of P), deg"]):
        ax.plot(t, v, lw=1)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("t, s")
    axes[0].set_title(args.title or "time series")
    fig.tight_layout()
    facts = figure_check.save(fig, out, dpi=110)
    return {"samples": int(len(t)), "t": [float(t[0]), float(t[-1])],
            "max_speed": float(speed.max()), **facts}


def timeline(run, out, args):
    """The class of each sliding window of the analysis (its `timeline`): a bar per window over
    its span, coloured by class, and the window's margin below (negative: no rule held, the bar
    is drawn in its nearest class's colour, hollow)."""
    a = json.load(open(args.analysis))
    windows = a.get("timeline") or []
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 5), sharex=True,
                                      gridspec_kw={"height_ratios": [2, 1]})
    used = []
    for i, w in enumerate(windows):
        cls = w["motility_class"]
        shown = w["nearest_class"] if cls == "undetermined" else cls
        colour = CLASSES.get(shown, ("#000000", shown))[0]
        top.barh(i, w["t1"] - w["t0"], left=w["t0"], height=0.8,
                 color=colour if cls != "undetermined" else "none", edgecolor=colour)
        if cls not in used:
            used.append(cls)
    top.set_ylabel("window")
    top.set_yticks([])
    handles = [matplotlib.patches.Patch(color=CLASSES.get(c, ("#000000", c))[0],
                                        label=CLASSES.get(c, (None, c))[1]) for c in used]
    if handles:
        top.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1), fontsize=8)
    centres = [(w["t0"] + w["t1"]) / 2 for w in windows]
    bottom.plot(centres, [w["margin"] for w in windows], "o-", ms=3)
    bottom.axhline(0, color="k", lw=0.5)
    bottom.set_ylabel("margin")
    bottom.set_xlabel("t, s")
    top.set_title(args.title or "class of each %g s window" % (
        windows[0]["t1"] - windows[0]["t0"] if windows else 0))
    fig.tight_layout()
    facts = figure_check.save(fig, out, dpi=110)
    # The classes in time order, runs of one class merged: what a reader sees in the bars.
    runs = []
    for w in windows:
        if not runs or runs[-1] != w["motility_class"]:
            runs.append(w["motility_class"])
    return {"windows": len(windows), "class_runs": runs, **facts}


def vacf(run, out, args):
    a = json.load(open(args.analysis))
    f = a["features"]
    values = np.asarray(f["vacf"] or [], dtype=float)
    lag = float(f["vacf_lag_step"] or 0)
    fig, ax = plt.subplots(figsize=(7, 4))
    lags = lag * np.arange(len(values))
    ax.plot(lags, values, "o-", ms=3)
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xlabel("lag, s")
    ax.set_ylabel("velocity autocorrelation")
    # No class in the title: a plot must be usable for labelling without classifier output.
    ax.set_title(args.title or "velocity autocorrelation function")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    facts = figure_check.save(fig, out, dpi=110)
    return {"lags": int(len(values)), "lag_step": lag, **facts}


def kymograph(run, out, args):
    """Cortex activator against angle (from +x, counter-clockwise, about the cell centre) and
    time: the largest activator along each ray, which follows the cortex whatever the shape."""
    angles = np.linspace(0, 2 * np.pi, 180, endpoint=False)
    R0 = float(run.scene.get("cell", {}).get("R0", 5.0))
    radii = np.linspace(0, min(2 * R0, 0.5 * run.L), 60)
    rows = []
    for i in range(len(run.times)):
        shift, rest = run.centre_shift(i)
        a = run.centred("a", i, shift)
        xs = rest[0] + radii[None, :] * np.cos(angles)[:, None]
        ys = rest[1] + radii[None, :] * np.sin(angles)[:, None]
        rows.append(bilinear(a, run.h, run.L, xs, ys).max(axis=1))
    img = np.array(rows).T
    fig, ax = plt.subplots(figsize=(9, 4))
    t = run.times
    im = ax.imshow(img, aspect="auto", origin="lower", cmap="magma",
                   extent=[t[0], t[-1] if len(t) > 1 else t[0] + 1, 0, 360])
    fig.colorbar(im, ax=ax, label="cortex activator a")
    ax.set_xlabel("t, s")
    ax.set_ylabel("angle, deg")
    ax.set_title(args.title or "kymograph of the cortex activator")
    fig.tight_layout()
    facts = figure_check.save(fig, out, dpi=110)
    return {"angles": int(img.shape[0]), "times": int(img.shape[1]), **facts}


def flow(run, out, args):
    """Co-moving flows at one snapshot (the paper's Figs. 4 and 5), both with the cell's velocity
    subtracted and on one colour scale of speed: the cytosol coloured by its flow speed with
    streamlines, the cortex by its tangential flow as arrows along the contour. An arrow from
    the cell centre along the activator polarity P (the run's polarity series) marks where the
    cell is polarised, as the paper draws it."""
    if not run.has("vx"):
        raise SystemExit("the run has no flow (no velocity snapshots)")
    i = (int(np.argmin(np.abs(run.times - args.time))) if args.time is not None
         else len(run.times) - 1)
    t = float(run.times[i])
    shift, rest = run.centre_shift(i)
    phi = run.centred("phi", i, shift)
    v = run.vel_at(t)
    vx, vy = run.centred("vx", i, shift) - v[0], run.centred("vy", i, shift) - v[1]
    X, Y = run.local_coords()
    inside = phi > 0.5
    speed = np.where(inside, np.hypot(vx, vy), np.nan)
    arrows = []  # (points, tangential speed, unit tangents) along each contour
    for path in contour_paths(X, Y, phi):
        p = path[::3]
        pu = bilinear(vx, run.h, run.L, p[:, 0], p[:, 1])
        pw = bilinear(vy, run.h, run.L, p[:, 0], p[:, 1])
        tang = np.gradient(p, axis=0)
        tang /= np.maximum(np.linalg.norm(tang, axis=1, keepdims=True), 1e-12)
        arrows.append((p, pu * tang[:, 0] + pw * tang[:, 1], tang))
    cytosolic = float(np.nanmax(speed)) if inside.any() else 0.0
    cortical = max((float(np.max(np.abs(ut))) for _, ut, _ in arrows), default=0.0)
    norm = plt.Normalize(0, max(cytosolic, cortical) or 1.0)
    cmap = plt.get_cmap("viridis")
    s = run.series
    P = np.array([np.interp(t, s["t"], s["polarity_x"]), np.interp(t, s["t"], s["polarity_y"])])
    R0 = float(run.scene.get("cell", {}).get("R0", 5.0))
    extent = [X.min() - run.h / 2, X.max() + run.h / 2, Y.min() - run.h / 2, Y.max() + run.h / 2]
    fig, axes = plt.subplots(1, 2, figsize=(12, 5.4), layout="constrained")
    ax = axes[0]
    ax.set_facecolor("#e6e6e6")  # outside the cell: no cytosol
    im = ax.imshow(speed, origin="lower", cmap=cmap, norm=norm, extent=extent)
    lines = ax.streamplot(X, Y, np.where(inside, vx, 0.0), np.where(inside, vy, 0.0), color="w",
                          density=1.2, linewidth=0.8, arrowsize=0.8)
    ax.set_title(f"cytosolic flow (t = {t:.0f} s)", fontsize=10)
    ax = axes[1]
    q = None
    for p, ut, tang in arrows:
        q = ax.quiver(p[:, 0], p[:, 1], ut * tang[:, 0], ut * tang[:, 1], np.abs(ut), cmap=cmap,
                      norm=norm, angles="xy")
    ax.set_title("cortical flow, tangential (arrow length = speed)", fontsize=10)
    drawn_arrow = bool(np.hypot(*P) > 0)
    for ax in axes:
        ax.contour(X, Y, phi, levels=[0.5], colors="k", linewidths=1)
        if drawn_arrow:
            # Direction only: |P| is in the legend; a fixed length keeps a weak polarity visible.
            tip = rest + 0.8 * R0 * P / np.hypot(*P)
            ax.annotate("", xy=tip, xytext=rest, arrowprops=dict(arrowstyle="-|>", color="red",
                                                                 lw=2, mutation_scale=18))
        ax.set_xlim(extent[0], extent[1])
        ax.set_ylim(extent[2], extent[3])
        ax.set_aspect("equal")
        ax.set_xlabel("x - x_c, um")
        ax.set_ylabel("y - y_c, um")
    if drawn_arrow:
        axes[1].legend(handles=[plt.Line2D([], [], color="red", lw=2, marker=">", ms=6,
                                           label=f"polarity P, |P| = {np.hypot(*P):.2f}")],
                       loc="upper right", fontsize=8)
    quantity = "flow speed in the cell's frame, um/s"
    fig.colorbar(im, ax=axes.tolist(), label=quantity, shrink=0.9)
    fig.suptitle(args.title or "flows in the cell's frame")
    facts = figure_check.save(fig, out, dpi=110)
    return {"snapshot": i, "t": t, "max_cytosolic": cytosolic, "max_cortical": cortical,
            "labels": {a.get_title(): [a.get_xlabel(), a.get_ylabel()] for a in axes},
            "colorbar": {"quantity": quantity, "limits": [float(norm.vmin), float(norm.vmax)]},
            # The cortex arrows and the cytosol image map through one normalisation.
            "shared_scale": q is not None and q.norm is im.norm and q.cmap is im.cmap,
            "streamlines": len(lines.lines.get_segments()),
            "polarity_arrow": drawn_arrow, "polarity": [float(P[0]), float(P[1])], **facts}


def lab_ticks(lo, width, step=5.0):
    """Multiples of `step` inside [lo, lo + width]: a moving box's tick positions in the lab frame."""
    first = np.ceil(lo / step - 1e-9) * step
    return [float(v) for v in np.arange(first, lo + width + 1e-9, step)]


def tick_text(v):
    return f"{v:g}".replace("-", "\u2212") if v != 0 else "0"  # matplotlib's minus sign


class TextStamps:
    """Each distinct text of a movie rendered once, by matplotlib's own renderer, at an integer
    pixel anchor on white, and stamped into frames from then on: drawing the same tick label
    again in every frame is most of what a frame would cost. Texts placed at integer pixels in
    the figure too render to the same pixels, which the movie checks on its guarded frames."""

    def __init__(self, fontsize):
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        self.fig = matplotlib.figure.Figure(figsize=(3, 0.6), dpi=100)
        FigureCanvasAgg(self.fig)
        self.fontsize, self.cache = fontsize, {}
        self.anchor = (150, 30)  # pixels from the bottom left of the stamp's canvas

    def stamp(self, text, ha, va):
        key = (text, ha, va)
        if key not in self.cache:
            self.fig.texts.clear()
            self.fig.text(*self.anchor, text, transform=None, ha=ha, va=va, fontsize=self.fontsize)
            self.fig.canvas.draw()
            rgb = np.asarray(self.fig.canvas.buffer_rgba())[:, :, :3]
            rows, cols = np.nonzero((rgb < 255).any(axis=2))
            if len(rows) == 0:
                self.cache[key] = None
            else:
                top = self.fig.canvas.get_width_height()[1] - self.anchor[1]  # anchor's row
                r0, c0 = rows.min(), cols.min()
                self.cache[key] = (rgb[r0:rows.max() + 1, c0:cols.max() + 1].copy(),
                                   r0 - top, c0 - self.anchor[0])
        return self.cache[key]

    def put(self, frame, text, ha, va, x, y):
        """Stamps `text` into the RGBA frame with its anchor at pixel (x, y) from the bottom
        left, darkening what is there (the stamps sit on white). Returns its box (x0, y0, x1,
        y1) in the same coordinates, or None for an empty text."""
        got = self.stamp(text, ha, va)
        if got is None:
            return None
        pixels, dr, dc = got
        row, col = frame.shape[0] - y + dr, x + dc
        h, w = pixels.shape[:2]
        region = frame[row:row + h, col:col + w, :3]
        np.minimum(region, pixels[:region.shape[0], :region.shape[1]], out=region)
        return (col, frame.shape[0] - row - h, col + w, frame.shape[0] - row)


def boxes_overlap(a, b):
    return min(a[2], b[2]) > max(a[0], b[0]) and min(a[3], b[3]) > max(a[1], b[1])


def movie(run, out, args):
    """One frame per snapshot: activator with the cell contour, in the box frame, the ticks in
    lab coordinates. What does not change (frame, axis labels) is drawn once and kept as a
    background; a frame restores it, writes the field's pixels itself (an integer number of
    pixels a grid cell), draws the contour and tick marks, and stamps its texts from
    TextStamps. Frames go to ffmpeg as raw pixels. The first, the last and the frames with the
    longest tick labels are also drawn whole by matplotlib and checked by figure_check; the
    movie's own frame must then be the same pixels (`frames_as_drawn_whole`)."""
    n, L, N = len(run.times), run.L, run.N
    X, Y = run.local_coords()
    X, Y = X + 0.5 * L, Y + 0.5 * L  # box coordinates: the axes span [0, L] in every frame
    amax = max(float(np.max(run.field("a", i))) for i in snapshot_indices(run, 10)) or 1.0
    scale = max(1, 384 // N)  # pixels a grid cell: about the 480 px the report shows
    side = scale * N
    left, right, bottom, top = 72, 24, 64, 40
    width, height = side + left + right, side + bottom + top
    fig = plt.figure(figsize=(width / 100, height / 100), dpi=100)
    ax = fig.add_axes([left / width, bottom / height, side / width, side / height])
    # Coloured here through the colour map's table (one lookup a pixel).
    lut = (plt.get_cmap("viridis")(np.linspace(0, 1, 256))[:, :3] * 255).astype(np.uint8)

    def coloured(a):
        return lut[np.clip((a / amax * 255).astype(int), 0, 255)]

    ax.set_xlim(0, L)
    ax.set_ylim(0, L)
    ax.set_xticks([])
    ax.set_yticks([])
    fontsize = 10
    ax.text(0.5, -40 / side, "x, um", transform=ax.transAxes, ha="center", va="top",
            fontsize=fontsize)
    ax.text(-58 / side, 0.5, "y, um", transform=ax.transAxes, ha="right", va="center",
            rotation=90, fontsize=fontsize)
    im = ax.imshow(coloured(run.field("a", 0)), origin="lower", interpolation="nearest",
                   extent=[0, L, 0, L], animated=True)
    contour = LineCollection([], colors="w", linewidths=1, animated=True)
    ax.add_collection(contour)
    tick_style = dict(color="k", clip_on=False, animated=True, linestyle="none", markersize=3.5)
    xmarks = ax.plot([], [], marker=matplotlib.lines.TICKDOWN, **tick_style)[0]
    ymarks = ax.plot([], [], marker=matplotlib.lines.TICKLEFT, **tick_style)[0]
    spines = list(ax.spines.values())  # drawn over the field's pixels, as a whole draw does
    changing = [im, contour, xmarks, ymarks, *spines]
    for a in spines:
        a.set_animated(True)
    stamps = TextStamps(fontsize)

    def show(i, whole=False):
        """Sets frame i's contour and tick marks (and its field, for a whole drawing); returns
        its changing texts, (text, ha, va, x, y) with integer pixel anchors."""
        ox, oy = run.origins[i]
        if whole:  # a blitted frame writes the field's pixels itself
            im.set_data(coloured(run.field("a", i)))
        contour.set_segments(contour_paths(X, Y, run.field("phi", i)))
        tx, ty = lab_ticks(ox, L), lab_ticks(oy, L)
        xmarks.set_data([v - ox for v in tx], [0] * len(tx))
        ymarks.set_data([0] * len(ty), [v - oy for v in ty])
        return ([(f"t = {run.times[i]:.1f} s", "center", "bottom", left + side // 2,
                  bottom + side + 10)]
                + [(tick_text(v), "center", "top", left + int(round((v - ox) / L * side)),
                    bottom - 6) for v in tx]
                + [(tick_text(v), "right", "center", left - 6,
                    bottom + int(round((v - oy) / L * side))) for v in ty])

    def blit(i):
        """Frame i from the background: its pixels, the texts stamped and their boxes."""
        texts = show(i)
        fig.canvas.restore_region(background)
        frame = np.asarray(fig.canvas.buffer_rgba())
        cells = coloured(run.field("a", i))[::-1]  # rows top down
        frame[top:top + side, left:left + side, :3] = np.repeat(np.repeat(cells, scale, 0),
                                                                 scale, 1)
        for a in changing[1:]:
            ax.draw_artist(a)
        boxes = [stamps.put(frame, *t) for t in texts]
        return frame, texts, [b for b in boxes if b is not None]

    ffmpeg = shutil.which("ffmpeg")
    mp4 = out.endswith(".mp4")
    if mp4 and not ffmpeg:
        raise SystemExit("an .mp4 needs ffmpeg (Debian package ffmpeg); ask for a .gif")
    longest = [max(range(n), key=lambda i: sum(len(tick_text(v)) for v in lab_ticks(o[i], L)))
               for o in (run.origins[:, 0], run.origins[:, 1])]
    guarded = sorted({0, n - 1, *(int(i) for i in longest)})
    checks, whole = [], {}
    encoder, frames, differing, stamped_overlaps, texts = None, [], 0, 0, []
    tmp = tempfile.mkdtemp(prefix="amoeba-render-")
    try:
        for i in guarded:
            drawn = [ax.text(x, y, s, transform=None, ha=ha, va=va, fontsize=fontsize)
                     for s, ha, va, x, y in show(i, whole=True)]
            for a in changing:
                a.set_animated(False)
            checks.append(figure_check.save(fig, os.path.join(tmp, "frame.png"), dpi=100))
            whole[i] = np.asarray(fig.canvas.buffer_rgba()).copy()
            for a in changing:
                a.set_animated(True)
            for t in drawn:
                t.remove()
        fig.canvas.draw()
        background = fig.canvas.copy_from_bbox(fig.bbox)
        if mp4:
            # veryfast: half the encoding time of x264's default, the file about as large at
            # these flat colours.
            encoder = subprocess.Popen(
                [ffmpeg, "-loglevel", "error", "-y", "-f", "rawvideo", "-pix_fmt", "rgba", "-s",
                 f"{width}x{height}", "-framerate", str(args.fps), "-i", "-", "-vf",
                 "scale=trunc(iw/2)*2:trunc(ih/2)*2", "-c:v", "libx264", "-preset", "veryfast",
                 "-pix_fmt", "yuv420p", "-r", str(args.fps), out], stdin=subprocess.PIPE)
        for i in range(n):
            frame, texts, boxes = blit(i)
            stamped_overlaps += int(sum(boxes_overlap(a, b) for k, a in enumerate(boxes)
                                        for b in boxes[k + 1:]))
            if i in whole:
                differing = max(differing, int(np.count_nonzero((frame != whole[i]).any(axis=2))))
            pixels = frame.tobytes()
            if encoder:
                encoder.stdin.write(pixels)
            else:  # a gif keeps its frames until the end: palette them now (a quarter the bytes)
                from PIL import Image
                frames.append(Image.frombuffer("RGBA", (width, height), pixels, "raw", "RGBA", 0, 1)
                              .convert("RGB").convert("P"))
        plt.close(fig)
        if encoder:
            encoder.stdin.close()
            if encoder.wait() != 0:
                raise SystemExit("ffmpeg failed to encode the movie")
        else:
            frames[0].save(out, save_all=True, append_images=frames[1:],
                           duration=int(1000 / args.fps), loop=0)
    finally:
        if encoder and encoder.poll() is None:
            encoder.kill()
        shutil.rmtree(tmp, ignore_errors=True)
    facts = figure_check.worst(checks)
    return {"frames": n, "format": "mp4" if mp4 else "gif", "width": width, "height": height,
            "pixels_per_cell": scale, "checked_frames": guarded,
            # pixels of a checked frame where the movie's own frame and matplotlib's whole
            # drawing of it differ
            "frames_as_drawn_whole": differing,
            # the tick labels the last frame stamped, read back as numbers
            "last_frame_ticks": {axis: [float(t.replace("\u2212", "-"))
                                        for t, _, va, _, _ in texts if va == along]
                                 for axis, along in (("x", "top"), ("y", "center"))},
            **facts, "text_overlaps": facts["text_overlaps"] + stamped_overlaps}


def main():
    p = argparse.ArgumentParser()
    p.add_argument("run")
    p.add_argument("pictures", help="JSON list of {kind, out}")
    p.add_argument("--analysis")
    p.add_argument("--time", type=float)
    p.add_argument("--fps", type=float, default=10)
    p.add_argument("--title")
    args = p.parse_args()
    run = Run(args.run)
    outcomes = []
    for job in json.load(open(args.pictures)):
        try:
            facts = globals()[job["kind"]](run, job["out"], args)
            facts["kind"] = job["kind"]
            outcomes.append({"drawn": True, "facts": facts})
        except (Exception, SystemExit) as e:  # this picture fails; the others are still drawn
            plt.close("all")
            outcomes.append({"drawn": False, "error": f"{type(e).__name__}: {e}"})
    print(figure_check.dumps(outcomes))


if __name__ == "__main__":
    sys.exit(main())
