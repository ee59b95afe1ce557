#!/usr/bin/python3
"""Plot the sweeps of `omniumi bench --out DIR` (a run with --sweep, or rows that differ in one
numeric parameter).

Usage: plot_sweep.py DIR   (reads DIR/sweep.json, writes DIR/sweep.png: one panel per task and
swept key, success rate versus the value for each policy with its Wilson 95 % band). Uses
Debian's python3-matplotlib.
"""
import json
import os
import sys

from plotkit import out_dir, plt, save


def main() -> int:
    out = out_dir(__doc__)
    if out is None:
        return 2
    path = os.path.join(out, "sweep.json")
    with open(path) as f:
        doc = json.load(f)
    sweeps = doc.get("sweeps", [])
    if not sweeps:
        print(f"{path}: no sweeps", file=sys.stderr)
        return 2
    panels = []
    for sw in sweeps:
        k = (sw["task"], sw["key"])
        if k not in panels:
            panels.append(k)
    cols = min(3, len(panels))
    rows = (len(panels) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(5.2 * cols, 3.8 * rows), dpi=110,
                             squeeze=False)
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for i, (task, key) in enumerate(panels):
        ax = axes[i // cols][i % cols]
        for j, sw in enumerate(s for s in sweeps if (s["task"], s["key"]) == (task, key)):
            c = colors[j % len(colors)]
            pts = sw["points"]
            x = [p["value"] for p in pts]
            y = [100 * p["success_rate"] for p in pts]
            lo = [100 * p["ci95"][0] for p in pts]
            hi = [100 * p["ci95"][1] for p in pts]
            n = sorted({p["episodes"] for p in pts})
            label = f"{sw['policy']} (n={'/'.join(map(str, n))})"
            ax.fill_between(x, lo, hi, color=c, alpha=0.18, lw=0)
            ax.plot(x, y, "o-", color=c, lw=1.6, ms=4, label=label)
        ax.set_title(task, fontsize=10)
        ax.set_xlabel(key)
        ax.set_ylabel("success (%), Wilson 95 %")
        ax.set_ylim(-3, 103)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    for i in range(len(panels), rows * cols):
        axes[i // cols][i % cols].axis("off")
    fig.suptitle(f"omniumi bench: suite {doc['suite']}, seed {doc['seed']}", fontsize=11)
    fig.tight_layout()
    save(fig, os.path.join(out, "sweep.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
