#!/usr/bin/python3
"""Kymograph of a frozen-cell run: the activator sampled on the circle r = R0 against time.

usage: /usr/bin/python3 engine/tools/kymograph.py RUN_DIR OUT.png [--title TEXT]

RUN_DIR is an `amoeba run` output directory (run.h5, scene.json). The activator of every
snapshot is interpolated bilinearly (periodic) at 180 angles on the circle of radius R0 around
the scene's cell centre; the image shows angle (deg, counter-clockwise from +x) against t.
Needs numpy, h5py, matplotlib (Debian's /usr/bin/python3 has them).
"""
import argparse
import json
import os

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def on_circle(field, L, centre, R0, angles):
    """Bilinear periodic interpolation of a cell-centred N x N field ([iy][ix]) on a circle."""
    N = field.shape[0]
    h = L / N
    gx = (centre[0] + R0 * np.cos(angles)) / h - 0.5
    gy = (centre[1] + R0 * np.sin(angles)) / h - 0.5
    x0, y0 = np.floor(gx).astype(int), np.floor(gy).astype(int)
    fx, fy = gx - x0, gy - y0
    x1, y1 = (x0 + 1) % N, (y0 + 1) % N
    x0, y0 = x0 % N, y0 % N
    return ((1 - fx) * (1 - fy) * field[y0, x0] + fx * (1 - fy) * field[y0, x1] +
            (1 - fx) * fy * field[y1, x0] + fx * fy * field[y1, x1])


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("run_dir")
    p.add_argument("out")
    p.add_argument("--title", default="")
    args = p.parse_args()
    scene = json.load(open(os.path.join(args.run_dir, "scene.json")))
    R0, centre = scene["cell"]["R0"], scene["cell"]["center"]
    angles = np.linspace(0, 2 * np.pi, 180, endpoint=False)
    with h5py.File(os.path.join(args.run_dir, "run.h5"), "r") as f:
        L = f["grid"].attrs["L"]
        t = f["snapshots/t"][:]
        a = f["snapshots/a"]
        kymo = np.array([on_circle(a[k], L, centre, R0, angles) for k in range(len(t))])
    fig, ax = plt.subplots(figsize=(8, 3.2))
    im = ax.imshow(kymo.T, origin="lower", aspect="auto", cmap="magma",
                   extent=[t[0], t[-1], 0, 360])
    ax.set_xlabel("t (s)")
    ax.set_ylabel("angle on cortex (deg)")
    ax.set_title(args.title)
    fig.colorbar(im, ax=ax, label="a on r = R0")
    fig.tight_layout()
    fig.savefig(args.out, dpi=100)


if __name__ == "__main__":
    main()
