#!/usr/bin/python3
"""Plot the convergence of `omniumi tune --out DIR`.

Usage: plot_tune.py DIR   (reads DIR/convergence.csv and DIR/summary.json, writes
DIR/convergence.png: every evaluation's objective, failed ones marked, the best so far, and the
held-out objective of the initial and the best gains). Uses Debian's python3-matplotlib.
"""
import csv
import json
import os
import sys

from plotkit import out_dir, plt, save


def main() -> int:
    out = out_dir(__doc__)
    if out is None:
        return 2
    path = os.path.join(out, "convergence.csv")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        print(f"{path}: no evaluations", file=sys.stderr)
        return 2
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    k = [int(r["evaluation"]) for r in rows]
    obj = [float(r["objective"]) for r in rows]
    best = [float(r["best_objective"]) for r in rows]
    failed = [r["failed"] == "1" for r in rows]
    fig, ax = plt.subplots(figsize=(7, 4.2), dpi=110)
    ok = [(i, o) for i, o, bad in zip(k, obj, failed) if not bad]
    bad = [(i, o) for i, o, b in zip(k, obj, failed) if b]
    if ok:
        ax.scatter(*zip(*ok), s=14, color="#4c72b0", label="evaluation (training seeds)")
    if bad:
        ax.scatter(*zip(*bad), s=22, marker="x", color="#c44e52",
                   label="failed (unstable / diverged)")
    ax.step(k, best, where="post", color="black", lw=1.5, label="best so far")
    last = k[-1]
    ax.scatter([0], [summary["heldout_initial"]], marker="s", s=40, color="#dd8452",
               label=f"held-out, initial ({summary['heldout_initial']:.3g})", zorder=3)
    ax.scatter([last], [summary["heldout_best"]], marker="D", s=40, color="#55a868",
               label=f"held-out, best ({summary['heldout_best']:.3g})", zorder=3)
    ax.set_yscale("log")
    ax.set_xlabel("evaluation")
    ax.set_ylabel("objective (lower is better)")
    ax.set_title(f"omniumi tune: {summary['problem']} ({summary['algorithm']}, "
                 f"{summary['evaluations']} evaluations)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    save(fig, os.path.join(out, "convergence.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
