"""The RD period against the surface-tension coupling (the paper's Fig. 5D): one series per
initial profile, each point the mean period of the cortex pattern over the averaging window,
its marker the pattern it settled into. Embedded in the `amoeba` binary and run by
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

PROFILES = {"rotation": "#9467bd", "oscillation": "#ff7f0e", "polarisation": "#17becf"}
PATTERNS = {"rotation": "o", "oscillation": "s", "polarisation": "^", "none": "x"}


def main():
    doc = json.load(open(sys.argv[1]))
    points, window = doc["points"], doc["window"]
    title = sys.argv[3] if len(sys.argv) > 3 and sys.argv[3] else (
        "RD period, mean over %g-%g s" % tuple(window))
    fig, ax = plt.subplots(figsize=(6.4, 4.4), dpi=120)
    drawn = {"points": 0, "with_period": 0, "patterns": {}, "series": {}}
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
            if p["period"] is None:
                # No period (a static pattern): drawn on the axis, so it is not lost.
                ax.plot(p["k_sigma"], 0, PATTERNS.get(p["pattern"], "x"), color=colour,
                        mfc="none", ms=8, clip_on=False)
                continue
            drawn["with_period"] += 1
            ax.plot(p["k_sigma"], p["period"], PATTERNS.get(p["pattern"], "x"), color=colour,
                    ms=8, mec="black", mew=0.5)
    ax.set_xlabel("surface tension coupling k_sigma")
    ax.set_ylabel("mean RD period, s")
    ax.set_ylim(bottom=0)
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3)
    handles = [Line2D([], [], color=c, lw=2, label="%s start" % n) for n, c in PROFILES.items()
               if any(p["profile"] == n for p in points)]
    handles += [Line2D([], [], ls="none", marker=m, color="black", mfc="white",
                       label="%s pattern" % k + ("" if k != "none" else " (no period, on axis)"))
                for k, m in PATTERNS.items() if k in drawn["patterns"]]
    ax.legend(handles=handles, fontsize=8, loc="best")
    fig.tight_layout()
    fig.savefig(sys.argv[2])
    print(json.dumps(drawn))


main()
