#!/usr/bin/env python3
"""Chemotaxis figure of a sweep over the cue steepness g (sweep/examples/chemotaxis.json).

  amoeba plot chemotaxis --db DB -o FIGURE.png [--within DEG] [--smooth S]

(which runs this script, embedded in the binary, and puts the picture in place only when it
was drawn whole).

Reads every finished point of the database (its axis /effects/chemotaxis/g, its cue angle from
the stored scene, its run.h5 time series) and draws three panels: the centre-of-mass paths,
the angle between the velocity (averaged over --smooth seconds) and the cue against time, and,
against g, how far and how fast the runner turns toward the cue. Its deflection is the angle
it has turned toward the cue relative to the run without a cue (g = 0, which the sweep must
hold); the final deflection is its mean over the last 100 s, and the turning time the first
time the deflection reaches 63 % of it. A run is aligned when its velocity comes within
--within degrees of the cue for good. Prints the table it draws (Markdown).
"""
import argparse
import json
import os
import sqlite3
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import figure_check  # noqa: E402

def points(db):
    con = sqlite3.connect(f"file:{db}?mode=ro", uri=True)
    rows = con.execute(
        "SELECT axes_json, scene_json, run_dir FROM points WHERE state = 'finished'").fetchall()
    out = []
    for axes, scene, run_dir in rows:
        g = json.loads(axes).get("/effects/chemotaxis/g")
        angle = json.loads(scene)["effects"]["chemotaxis"].get("angle", 0.0)
        if g is None:
            sys.exit(f"{db}: a point without the axis /effects/chemotaxis/g")
        out.append((float(g), float(angle), os.path.join(run_dir, "run.h5")))
    if not out:
        sys.exit(f"{db}: no finished point")
    return sorted(out)


def series(path, smooth):
    with h5py.File(path, "r") as f:
        ts = f["timeseries"]
        t, x, y = ts["t"][:], ts["com_x"][:], ts["com_y"][:]
    dt = np.median(np.diff(t))
    w = max(1, int(round(smooth / dt)))
    kernel = np.ones(w) / w
    vx = np.gradient(np.convolve(x, kernel, mode="same"), t)
    vy = np.gradient(np.convolve(y, kernel, mode="same"), t)
    keep = slice(w, len(t) - w)  # the ends of a moving average are biased
    return t, x, y, t[keep], vx[keep], vy[keep]


def angle_to_cue(vx, vy, cue):
    d = np.degrees(np.arctan2(vy, vx) - cue)
    return np.abs((d + 180) % 360 - 180)


def aligned_time(tv, off, within):
    inside = off <= within
    for i in range(len(inside)):
        if inside[i:].all():
            return tv[i]
    return None


def deflection(tv, off, reference):
    """Degrees turned toward the cue relative to the run without a cue, on this run's times."""
    t0, off0 = reference
    return np.interp(tv, t0, off0) - off


def turning(tv, turned):
    final = turned[tv >= tv[-1] - 100].mean()
    if final <= 1:  # not measurably turned
        return final, None
    reached = np.nonzero(turned >= 0.63 * final)[0]
    return final, (tv[reached[0]] if len(reached) else None)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--db", required=True)
    p.add_argument("-o", "--out", required=True)
    p.add_argument("--within", type=float, default=30.0, help="degrees (default 30)")
    p.add_argument("--smooth", type=float, default=20.0, help="seconds (default 20)")
    a = p.parse_args()
    runs = points(a.db)
    reference = None
    for g, cue, path in runs:
        if g == 0:
            _, _, _, tv, vx, vy = series(path, a.smooth)
            reference = (tv, angle_to_cue(vx, vy, cue))
    if reference is None:
        sys.exit(f"{a.db}: no point at g = 0 to measure the deflection against")
    fig, (ax_path, ax_angle, ax_turn) = plt.subplots(1, 3, figsize=(16, 5))
    cmap = plt.get_cmap("viridis")
    table = ["| g (1/um) | final angle to cue (deg) | deflection toward cue (deg) | "
             "turning time (s) | aligned within %g deg | mean speed (um/s) |" % a.within,
             "|---|---|---|---|---|---|"]
    curve = []
    for k, (g, cue, path) in enumerate(runs):
        colour = cmap(k / max(1, len(runs) - 1))
        t, x, y, tv, vx, vy = series(path, a.smooth)
        off = angle_to_cue(vx, vy, cue)
        final, tt = turning(tv, deflection(tv, off, reference)) if g != 0 else (0.0, None)
        at = aligned_time(tv, off, a.within)
        ax_path.plot(x - x[0], y - y[0], color=colour, label=f"g = {g:g} /um")
        ax_angle.plot(tv, off, color=colour)
        if g > 0:
            curve.append((g, final, tt))
        table.append(f"| {g:g} | {off[-1]:.0f} | {final:.1f} | "
                     f"{'%.0f' % tt if tt is not None else '-'} | "
                     f"{'from %.0f s' % at if at is not None else 'no'} | "
                     f"{np.hypot(vx, vy).mean():.3f} |")
    cue = runs[0][1]
    # The cue's direction as a compass in the corner, whatever the paths' extent.
    ax_path.annotate("", xy=(0.88 + 0.08 * np.cos(cue), 0.85 + 0.08 * np.sin(cue)),
                     xytext=(0.88, 0.85), xycoords="axes fraction",
                     arrowprops=dict(arrowstyle="->", lw=2.5, color="crimson"))
    ax_path.text(0.88, 0.95, "cue", color="crimson", transform=ax_path.transAxes, ha="center")
    ax_path.set_aspect("equal", adjustable="datalim")
    ax_path.set_xlabel("x - x(0) (um)")
    ax_path.set_ylabel("y - y(0) (um)")
    ax_path.set_title("centre-of-mass paths (start at 0)")
    ax_path.legend(fontsize=8, loc="lower right")
    ax_angle.axhline(a.within, color="grey", ls="--", lw=1)
    ax_angle.set_xlabel("t (s)")
    ax_angle.set_ylabel("angle between velocity and cue (deg)")
    ax_angle.set_ylim(0, 180)
    ax_angle.set_title(f"velocity against the cue ({a.smooth:g} s average)")
    gs = [g for g, _, _ in curve]
    ax_turn.plot(gs, [d for _, d, _ in curve], "o-", color="crimson")
    ax_turn.set_xscale("log")
    ax_turn.set_xlabel("cue steepness g (1/um)")
    ax_turn.set_ylabel("final deflection toward the cue (deg)", color="crimson")
    ax_turn.set_ylim(bottom=0)
    twin = ax_turn.twinx()
    timed = [(g, tt) for g, _, tt in curve if tt is not None]
    twin.plot([g for g, _ in timed], [tt for _, tt in timed], "s--", color="k")
    twin.set_ylabel("turning time: 63 % of the deflection (s)")
    twin.set_ylim(bottom=0)
    ax_turn.set_title("turning toward the cue against g")
    fig.tight_layout()
    facts = figure_check.save(fig, a.out, dpi=110)
    print("\n".join(table))
    print(figure_check.dumps(facts))


if __name__ == "__main__":
    main()
