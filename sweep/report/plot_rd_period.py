"""The RD period against the surface-tension coupling (the paper's Fig. 5D): one series per
initial profile, each point the mean period of the cortex pattern over the averaging window,
its marker the pattern it settled into; a point without a period (a static pattern) is drawn
in a row of its own beneath. Embedded in the `amoeba` binary and run by
`amoeba plot rd-period`, which analyses the runs and feeds the points as JSON; prints what it
drew as one JSON line on stdout.

usage: plot_rd_period.py POINTS.json OUT.png [TITLE]
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")  # no display: files only
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

import figure_check  # noqa: E402

PROFILES = {"rotation": "#9467bd", "oscillation": "#ff7f0e", "polarisation": "#17becf"}
PATTERNS = {"rotation": "o", "oscillation": "s", "polarisation": "^", "none": "x"}


def main():
    doc = json.load(open(sys.argv[1]))
    points, window = doc["points"], doc["window"]
    title = sys.argv[3] if len(sys.argv) > 3 and sys.argv[3] else (
        "RD period, mean over %g-%g s" % tuple(window))
    without = [p for p in points if p["period"] is None]
    # A point without a period (a static pattern) goes to a row of its own under the periods:
    # drawn at 0 s it would read as a period of 0 s.
    if without:
        fig, (ax, row) = plt.subplots(2, 1, figsize=(6.4, 5.0), dpi=120, sharex=True,
                                      gridspec_kw={"height_ratios": [5, 1]}, layout="constrained")
    else:
        fig, ax = plt.subplots(figsize=(6.4, 4.4), dpi=120, layout="constrained")
        row = None
    drawn = {"points": 0, "with_period": 0, "patterns": {}, "series": {}, "no_period": {},
             "period_axis_values": []}
    for profile in sorted({p["profile"] for p in points}):
        ps = sorted((p for p in points if p["profile"] == profile), key=lambda p: p["k_sigma"])
        colour = PROFILES.get(profile, "#333333")
        line = [(p["k_sigma"], p["period"]) for p in ps if p["period"] is not None]
        drawn["series"][profile] = [[k, T] for k, T in line]
        if line:
            ax.plot(*zip(*line), "-", color=colour, lw=1, alpha=0.6)
        for p in ps:
            drawn["points"] += 1
            drawn["patterns"][p["pattern"]] = drawn["patterns"].get(p["pattern"], 0) + 1
            marker = PATTERNS.get(p["pattern"], "x")
            if p["period"] is None:
                drawn["no_period"].setdefault(profile, []).append(p["k_sigma"])
                row.plot(p["k_sigma"], 0, marker, color=colour, mfc="none", ms=8)
                continue
            drawn["with_period"] += 1
            drawn["period_axis_values"].append(p["period"])
            ax.plot(p["k_sigma"], p["period"], marker, color=colour, ms=8, mec="black", mew=0.5)
    ax.set_ylabel("mean RD period, s")
    ax.set_ylim(bottom=0)
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3)
    if row is not None:
        row.set_yticks([])
        row.set_ylim(-1, 1)
        row.set_ylabel("no\nperiod", rotation=0, ha="right", va="center")
        row.grid(axis="x", alpha=0.3)
        ax.tick_params(labelbottom=False)
    (row if row is not None else ax).set_xlabel("surface tension coupling k_sigma")
    handles = [Line2D([], [], color=c, lw=2, label="%s start" % n) for n, c in PROFILES.items()
               if any(p["profile"] == n for p in points)]
    handles += [Line2D([], [], ls="none", marker=m, color="black", mfc="white",
                       label="no pattern" if k == "none" else "%s pattern" % k)
                for k, m in PATTERNS.items() if k in drawn["patterns"]]
    ax.legend(handles=handles, fontsize=8, loc="best")
    drawn["no_period_row"] = row is not None
    drawn.update(figure_check.save(fig, sys.argv[2]))
    print(figure_check.dumps(drawn))


main()
