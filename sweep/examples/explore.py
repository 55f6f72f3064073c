"""A way into a sweep's results from Python: the database with sqlite3 and pandas, one point's
run file with h5py. A starting point for a notebook; every table, column and HDF5 path it
uses is documented in schemas/sweep.sql and schemas/run-file.md.

usage: /usr/bin/python3 sweep/examples/explore.py --db results/default.db [--point ID]
"""
import argparse
import json
import pathlib
import sqlite3

import h5py
import numpy as np
import pandas as pd

parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
parser.add_argument("--db", required=True, help="a sweep database (amoeba sweep --db)")
parser.add_argument("--point", help="the point to open (default: the fastest finished one)")
args = parser.parse_args()

# Read-only, so that a sweep still writing the database is never disturbed.
db = pathlib.Path(args.db)
con = sqlite3.connect(f"file:{db}?mode=ro", uri=True)
points = pd.read_sql_query(
    "SELECT point_id, profile, kC, k_sigma, state, motility_class, margin, shape, rd_pattern, "
    "mean_speed, run_dir, analysis_json FROM points ORDER BY ordinal", con)
con.close()
finished = points[points.state == "finished"]
print(f"{len(points)} points, {len(finished)} finished")
print(finished.groupby(["profile", "motility_class"]).size().rename("points").to_string())
print(finished[["profile", "kC", "k_sigma", "motility_class", "margin", "mean_speed"]]
      .to_string(index=False))

if finished.empty:
    raise SystemExit("no finished point to open")
if args.point:
    chosen = points[points.point_id == args.point]
    if chosen.empty:
        raise SystemExit(f"no point {args.point} in {db}")
    point = chosen.iloc[0]
else:
    point = finished.loc[finished.mean_speed.idxmax()]
# run_dir is absolute; a database moved with its NAME.runs/ folder is found beside it.
run = pathlib.Path(point.run_dir) / "run.h5"
if not run.exists():
    run = db.with_suffix(".runs") / point.point_id / "run.h5"
analysis = json.loads(point.analysis_json) if point.analysis_json else {}


def text(value):
    """An HDF5 string attribute as str (h5py gives bytes for fixed-length strings)."""
    return value.decode() if isinstance(value, bytes) else str(value)


with h5py.File(run, "r") as f:
    status = text(f.attrs["status"])
    scene = json.loads(text(f.attrs["scene"]))  # the resolved scene the run was given
    h = f["grid"].attrs["h"]
    t = f["snapshots/t"][:]
    phi = f["snapshots/phi"][-1]          # (N, N), [iy][ix]: the last snapshot
    com = np.column_stack([f["timeseries/com_x"][:], f["timeseries/com_y"][:]])
    has_flow = "vx" in f["snapshots"]
    if has_flow:
        speed = np.hypot(f["snapshots/vx"][-1], f["snapshots/vy"][-1])

print(f"point {point.point_id}: kC = {point.kC:g}, k_sigma = {point.k_sigma:g}, "
      f"{point.motility_class}")
print(f"run {run.name}: status {status}, {len(t)} snapshots to t = {t[-1]:g} s, "
      f"grid {phi.shape[1]} x {phi.shape[0]}, scene end {scene['time']['end']:g} s")
if "window" in analysis:
    print("classified over t = {:g}-{:g} s".format(*analysis["window"]))
print(f"cell area {phi.sum() * h * h:.4g} um^2, centre moved "
      f"{np.linalg.norm(com[-1] - com[0]):.4g} um")
if has_flow:
    print(f"largest flow speed at the end {speed.max():.4g} um/s")
