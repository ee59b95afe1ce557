#!/usr/bin/python3
"""Plot the results of `omniumi calibrate --out DIR`.

Usage: plot_calibration.py DIR   (reads DIR/summary.json, DIR/convergence.csv and
DIR/streams_<protocol>.csv; writes DIR/convergence.png: the objective per evaluation, NLopt then
Levenberg-Marquardt; DIR/streams_<protocol>.png: the logged stream against the nominal and the
fitted twin for one log of each protocol (a held-out one where given); DIR/parameters.png: each
parameter's estimate against the nominal (the F/T offsets, nominally 0, are left to
summary.json), with its standard error and whether the logs can identify it). Uses Debian's python3-matplotlib.
"""
import csv
import json
import os
import sys

from plotkit import out_dir, plt, save

UNITS = {"gripper_width": "m", "motor_velocity": "rad/s", "motor_current": "A",
         "block_force": "N", "block_shear": "N", "tactile_left_norm": "m",
         "tactile_right_norm": "m"}


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def plot_convergence(out, summary):
    rows = read_csv(os.path.join(out, "convergence.csv"))
    if not rows:
        return
    k = [int(r["evaluation"]) for r in rows]
    fig, ax = plt.subplots(figsize=(7, 4.2), dpi=110)
    for stage, color, label in (("nlopt", "#4c72b0", "NLopt evaluation"),
                                ("screen", "#55a868", "screened start"),
                                ("levenberg_marquardt", "#dd8452", "Levenberg-Marquardt step")):
        pts = [(int(r["evaluation"]), float(r["objective"])) for r in rows if r["stage"] == stage]
        if pts:
            ax.scatter(*zip(*pts), s=12, color=color, label=label)
    ax.step(k, [float(r["best"]) for r in rows], where="post", color="black", lw=1.5,
            label="best so far")
    ax.set_yscale("log")
    ax.set_xlabel("evaluation (NLopt, the screened starts, then Levenberg-Marquardt steps)")
    ax.set_ylabel("objective: sum over streams of MSE / scale^2")
    ax.set_title(f"omniumi calibrate: {summary['algorithm']}, {summary['stop']}", fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    save(fig, os.path.join(out, "convergence.png"), bbox_inches="tight")


def plot_streams(out, protocol):
    rows = read_csv(os.path.join(out, f"streams_{protocol}.csv"))
    if not rows:
        return
    names = [c[: -len("_logged")] for c in rows[0] if c.endswith("_logged")]
    if protocol == "ft_static":
        names = [n for n in names if n.startswith("ft_f")]
    t = [float(r["t"]) for r in rows]
    fig, axes = plt.subplots(len(names), 1, figsize=(9, 1.9 * len(names) + 0.6), dpi=100,
                             sharex=True, squeeze=False)
    for ax, n in zip(axes[:, 0], names):
        ax.plot(t, [float(r[n + "_logged"]) for r in rows], color="0.55", lw=0.8,
                label="logged (device)")
        ax.plot(t, [float(r[n + "_nominal"]) for r in rows], color="#c44e52", lw=1.0,
                label="nominal twin")
        ax.plot(t, [float(r[n + "_fitted"]) for r in rows], color="#4c72b0", lw=1.0, ls="--",
                label="fitted twin")
        unit = UNITS.get(n, "N" if n.startswith("ft_f") else "N m")
        ax.set_ylabel(f"{n}\n[{unit}]", fontsize=8)
        ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=8, loc="upper right", ncol=3)
    axes[-1, 0].set_xlabel("t [s]")
    fig.suptitle(f"{protocol}: logged vs simulated streams", fontsize=10)
    save(fig, os.path.join(out, f"streams_{protocol}.png"), bbox_inches="tight")


def plot_parameters(out, summary):
    # The F/T offsets have a nominal of 0: their values are in summary.json.
    params = [p for p in summary["params"] if p["nominal"] != 0]
    if not params:
        return
    fig, ax = plt.subplots(figsize=(8, 0.32 * len(params) + 1.2), dpi=110)
    for i, p in enumerate(params):
        nominal, est = p["nominal"], p["estimate"]
        scale = abs(nominal)
        rel = (est - nominal) / scale
        se = p["rel_se"] if p["rel_se"] is not None else float("inf")
        color = "#4c72b0" if p["identifiable"] else "#bbbbbb"
        ax.barh(i, 100 * rel, color=color)
        if se < 1:
            ax.errorbar(100 * rel, i, xerr=100 * 2 * se * abs(est) / scale, color="black",
                        capsize=2, lw=0.8)
    ax.set_yticks(range(len(params)))
    ax.set_yticklabels([p["name"] + ("" if p["identifiable"] else "  (not identifiable)")
                        for p in params], fontsize=7)
    ax.axvline(0, color="black", lw=0.6)
    ax.set_xlabel("estimate vs nominal twin [%], bars: 2 standard errors (grey: not identifiable)")
    ax.invert_yaxis()
    ax.grid(axis="x", alpha=0.3)
    ax.set_title("omniumi calibrate: fitted parameters", fontsize=10)
    save(fig, os.path.join(out, "parameters.png"), bbox_inches="tight")


def main() -> int:
    out = out_dir(__doc__)
    if out is None:
        return 2
    try:
        with open(os.path.join(out, "summary.json")) as f:
            summary = json.load(f)
    except (OSError, ValueError) as e:
        print(f"{out}: {e}", file=sys.stderr)
        return 2
    plot_convergence(out, summary)
    for name in sorted(os.listdir(out)):
        if name.startswith("streams_") and name.endswith(".csv"):
            plot_streams(out, name[len("streams_"):-len(".csv")])
    plot_parameters(out, summary)
    return 0


if __name__ == "__main__":
    sys.exit(main())
