"""What every figure of the plot scripts is checked for, in one place: each axis that shows tick
labels has a label, and no two text boxes overlap. `save` writes a figure and measures what the
renderer drew while writing it (the boxes are the PNG's, not an estimate); `place_labels` puts
point labels where they overlap no other text, or leaves them out. Embedded in the `amoeba`
binary and written beside every embedded script it runs, so `import figure_check` finds it both
there and in sweep/report/ when a script runs from the source tree.
"""
import json
import math

import matplotlib.text

_original_draw = matplotlib.text.Text.draw
_drawn = None  # id -> (Text, display box) while save() records, else None


def _text_box(text, renderer):
    # Text's own box: an annotation's box would include its arrow, which is not text.
    return matplotlib.text.Text.get_window_extent(text, renderer)


def _recording_draw(self, renderer):
    _original_draw(self, renderer)
    if _drawn is not None and self.get_visible() and self.get_text().strip():
        _drawn[id(self)] = (self, _text_box(self, renderer))


matplotlib.text.Text.draw = _recording_draw

# Boxes touching by less than this many pixels (rounding, glyph padding) do not overlap.
_SLACK = 0.5


def _overlap(a, b):
    return (min(a.x1, b.x1) - max(a.x0, b.x0) > _SLACK
            and min(a.y1, b.y1) - max(a.y0, b.y0) > _SLACK)


def _overlapping_pairs(texts):
    pairs = []
    for i, (ta, ba) in enumerate(texts):
        for tb, bb in texts[i + 1:]:
            if _overlap(ba, bb):
                pairs.append([ta.get_text(), tb.get_text()])
    return pairs


def _unlabelled_axes(fig, drawn):
    missing = []
    for k, ax in enumerate(fig.axes):
        if not ax.get_visible() or not ax.axison:
            continue
        for name, axis in (("x", ax.xaxis), ("y", ax.yaxis)):
            ticks = axis.majorTicks + axis.minorTicks
            shown = any(id(t.label1) in drawn or id(t.label2) in drawn for t in ticks)
            if shown and not axis.label.get_text().strip():
                missing.append(f"{ax.get_title() or 'axes %d' % k}: {name}")
    return missing


def save(fig, out, **savefig_args):
    """Saves `fig` to `out` and returns the facts of the guard, for the script's JSON line:
    axes_labelled, unlabelled_axes, text_overlaps (pairs of overlapping text boxes) and the
    first of those pairs' texts."""
    global _drawn
    _drawn = {}
    try:
        fig.savefig(out, **savefig_args)
        drawn = _drawn
    finally:
        _drawn = None
    pairs = _overlapping_pairs(list(drawn.values()))
    missing = _unlabelled_axes(fig, drawn)
    return {"axes_labelled": not missing, "unlabelled_axes": missing,
            "text_overlaps": len(pairs), "overlapping_texts": pairs[:10]}


def worst(checks):
    """The guard's facts of several saved pictures (a movie's frames) as one."""
    missing = sorted({m for c in checks for m in c["unlabelled_axes"]})
    top = max(checks, key=lambda c: c["text_overlaps"], default=None)
    return {"axes_labelled": not missing, "unlabelled_axes": missing,
            "text_overlaps": top["text_overlaps"] if top else 0,
            "overlapping_texts": top["overlapping_texts"] if top else []}


# Offsets (points) tried in turn for a label: above its point, then below, right, left, and
# the diagonals, a little further out.
OFFSETS = [(0, 6), (0, -12), (8, -3), (-8, -3), (9, 7), (-9, 7), (9, -13), (-9, -13),
           (0, 16), (0, -22)]


def place_labels(fig, labels, offsets=OFFSETS):
    """`labels`: annotations placed in "offset points", most important first. Each goes to the
    first offset where its box lies inside its axes and overlaps no other text (other labels
    already placed included); a label with no such place is removed. Call after the layout is
    final. Returns the labels placed and the number removed."""
    global _drawn
    for label in labels:
        label.set_in_layout(False)  # moving one must not move the axes the others avoid
    _drawn = {}
    try:
        fig.canvas.draw()
        drawn = _drawn
    finally:
        _drawn = None
    renderer = fig.canvas.get_renderer()
    ours = {id(t) for t in labels}
    taken = [box for key, (_, box) in drawn.items() if key not in ours]
    placed, removed = [], 0
    for label in labels:
        inside = label.axes.get_window_extent(renderer) if label.axes else None
        for dx, dy in offsets:
            label.set_position((dx, dy))
            box = label.get_window_extent(renderer)
            if inside is not None and not (inside.x0 <= box.x0 and box.x1 <= inside.x1
                                           and inside.y0 <= box.y0 and box.y1 <= inside.y1):
                continue
            if not any(_overlap(box, t) for t in taken):
                taken.append(box)
                placed.append(label)
                break
        else:
            label.remove()
            removed += 1
    return placed, removed


def _finite(value):
    """A NaN or an infinity as null: JSON has neither, and the caller parses strict JSON."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {k: _finite(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_finite(v) for v in value]
    return value


def dumps(facts):
    """The facts line every plot script prints: strict JSON (non-finite numbers as null)."""
    return json.dumps(_finite(facts), allow_nan=False)
