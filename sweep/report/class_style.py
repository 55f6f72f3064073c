"""How the plot scripts draw the motility classes: one colour and one name per class, the
paper's five first, then what has no class. Embedded in the `amoeba` binary and written beside
every embedded script it runs (as figure_check.py is), so the phase diagram and the class
timeline draw a class alike.
"""
CLASSES = {
    "stationary": ("#7f7f7f", "stationary"),
    "persistent_runner": ("#1f77b4", "persistent runner"),
    "alternating_runner": ("#ff7f0e", "alternating runner"),
    "circular_runner": ("#2ca02c", "circular runner"),
    "run_and_turn": ("#d62728", "run-and-turn"),
    "undetermined": ("#ffffff", "undetermined"),
    "failed": ("#000000", "failed"),
    "unfinished": ("#dddddd", "not finished"),
}
