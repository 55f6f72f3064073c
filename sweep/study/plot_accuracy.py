"""Figures of the accuracy study: plot_accuracy.py DATA.json COST.png SCALING.png.

COST.png: median relative error against CPU seconds per simulated second, log-log, one curve
per ladder of numerical choices (left: runner speed of the motile scenes; right: RD period of
the frozen-cell scenes), each rung labelled where its label overlaps no other text. SCALING.png:
cost against grid size N with the fitted exponent. Prints what the guard of figure_check found
in each as one JSON line."""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# Beside this script when `amoeba bench` runs it; in sweep/report/ in the source tree.
sys.path.append(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "report"))
import figure_check  # noqa: E402

data = json.load(open(sys.argv[1]))
fig, axes = plt.subplots(1, 2, figsize=(12, 5))
titles = {"motile": "motile scenes: runner speed", "frozen": "frozen cell: RD period"}
# One colour per ladder, the same in both panels (more ladders than the default cycle has).
groups = list(dict.fromkeys(c["group"] for c in data["curves"]))
colour = {g: plt.get_cmap("tab20")(i % 20) for i, g in enumerate(groups)}
labels = []
for ax, panel in zip(axes, ["motile", "frozen"]):
    drawn = False
    for curve in data["curves"]:
        if curve["panel"] != panel:
            continue
        pts = curve["points"]
        ax.loglog([p["cost"] for p in pts], [p["error"] for p in pts], "o-", label=curve["group"],
                  color=colour[curve["group"]])
        for p in pts:
            labels.append(ax.annotate(p["label"], (p["cost"], p["error"]), fontsize=6,
                                      alpha=0.7, textcoords="offset points", xytext=(3, 3)))
        drawn = True
    ax.set_xlabel("CPU seconds per simulated second")
    ax.set_ylabel("median relative error against the ladder's finest rung")
    ax.set_title(titles[panel])
    ax.grid(True, which="both", alpha=0.3)
    if drawn:
        ax.legend(fontsize=8)
    else:
        ax.text(0.5, 0.5, "no finished ladder", ha="center", transform=ax.transAxes)
fig.suptitle("What accuracy costs" + (" (quick check)" if data.get("quick") else ""))
fig.tight_layout()
# Rungs of neighbouring ladders lie close: a label goes where it overlaps no text, or is left
# out (its rung is still a marker on its curve).
placed, removed = figure_check.place_labels(fig, labels, [(3, 3)] + figure_check.OFFSETS)
facts = {"cost": {"point_labels": {"placed": len(placed), "removed": removed},
                  **figure_check.save(fig, sys.argv[2], dpi=120)}}

fig, ax = plt.subplots(figsize=(6, 5))
for panel, marker in [("motile", "o"), ("frozen", "s")]:
    s = data["scaling"].get(panel)
    if not s or not s["points"]:
        continue
    N = [p[0] for p in s["points"]]
    c = [p[1] for p in s["points"]]
    label = panel if s["exponent"] is None else f"{panel}: cost ~ N^{s['exponent']:.2f}"
    ax.loglog(N, c, marker + "-", label=label)
ax.set_xlabel("N (cells per side)")
ax.set_ylabel("CPU seconds per simulated second")
ax.set_title("Cost against grid size (fixed eps)")
ax.grid(True, which="both", alpha=0.3)
ax.legend()
fig.tight_layout()
facts["scaling"] = figure_check.save(fig, sys.argv[3], dpi=120)
print(json.dumps(facts))
