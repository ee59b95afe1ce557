#!/usr/bin/python3
"""Plot `omniumi demo-quality --out DIR` in the manner of the paper's Sec. 4.2 figures.

Usage: plot_demo_quality.py DIR
Reads DIR/traces.csv and DIR/summary.json; writes DIR/signals.png (grasp force, F_z and tactile
||dm||_2 over one demonstration for the three settings), DIR/distances.png (DTW and RMSE to the
human per channel) and, when the study ran them, DIR/ablations.png. Debian's python3-matplotlib.
"""
import csv
import json
import os
import sys

from plotkit import out_dir, plt, save

COLORS = {"human": "#222222", "teleop": "#c44e52", "omniumi": "#4c72b0"}
CHANNELS = [("grasp_force", "grasp force (N)"), ("fz", "F_z (N)"), ("tactile", "tactile ||Δm||₂ (µm)")]


def main() -> int:
    out = out_dir(__doc__)
    if out is None:
        return 2
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    with open(os.path.join(out, "traces.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    t = [float(r["t"]) for r in rows]
    fig, axes = plt.subplots(3, 1, figsize=(8, 7.5), dpi=110, sharex=True)
    for ax, (ch, label) in zip(axes, CHANNELS):
        for setting in ("human", "teleop", "omniumi"):
            key = f"{setting}_{ch}"
            if rows and key in rows[0]:
                ax.plot(t, [float(r[key]) for r in rows], color=COLORS[setting], lw=1.1,
                        label=setting)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[1].set_ylim(bottom=min(-2, axes[1].get_ylim()[0]))
    axes[0].legend(fontsize=8, ncol=3)
    axes[-1].set_xlabel("time (s): grasp 2.5, lift 4, wipe 7-14.5, put down 17.5, release 18.7")
    fig.suptitle(f"eraser pick-wipe-place, seed {s['first_seed']}: direct human vs teleoperation "
                 "vs OmniUMI")
    fig.tight_layout()
    save(fig, os.path.join(out, "signals.png"))

    fig, axes = plt.subplots(1, 2, figsize=(9, 3.6), dpi=110)
    for ax, what in zip(axes, ("dtw_to_human", "rmse_to_human")):
        x = range(len(CHANNELS))
        for k, setting in enumerate(("teleop", "omniumi")):
            vals = [s[what][setting][ch] for ch, _ in CHANNELS]
            # Tactile in mm so the three channels share an axis.
            vals[2] /= 1000.0
            ax.bar([i + 0.38 * k for i in x], vals, width=0.36, color=COLORS[setting],
                   label=setting)
        ax.set_xticks([i + 0.19 for i in x])
        ax.set_xticklabels(["grasp force (N)", "F_z (N)", "tactile (mm)"])
        ax.set_yscale("log")
        ax.set_title(f"{what.split('_')[0].upper()} to the direct human ({s['seeds']} seeds)")
        ax.grid(axis="y", alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    save(fig, os.path.join(out, "distances.png"))

    if "ablations" in s:
        groups = list(s["ablations"].items())
        fig, axes = plt.subplots(1, len(groups), figsize=(4 * len(groups), 3.6), dpi=110)
        if len(groups) == 1:
            axes = [axes]
        for ax, (group, rows_) in zip(axes, groups):
            labels = [str(r["value"]) for r in rows_]
            for ch, label in CHANNELS[:2]:
                ax.plot(labels, [r["dtw_to_human"][ch] for r in rows_], marker="o",
                        label=f"DTW {label}")
            ax.set_title(f"ablation: {group}")
            ax.set_yscale("log")
            ax.grid(alpha=0.3)
            ax.tick_params(axis="x", labelrotation=20)
            ax.legend(fontsize=7)
        fig.tight_layout()
        save(fig, os.path.join(out, "ablations.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
