#!/usr/bin/python3
"""Plot raw vs compensated F/T forces per pose from `omniumi calibrate-ft --out DIR`.

Usage: plot_ft_calibration.py DIR   (reads DIR/samples.csv, writes DIR/forces.png)
Uses Debian's python3-matplotlib and python3-numpy (scripts/install-deps installs them).
"""
import csv
import os
import sys

from plotkit import out_dir, plt, save
import numpy as np  # noqa: E402


def main() -> int:
    out = out_dir(__doc__)
    if out is None:
        return 2
    path = os.path.join(out, "samples.csv")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        print(f"{path}: no samples", file=sys.stderr)
        return 2
    pose = np.array([int(r["pose"]) for r in rows])
    n = pose.max() + 1
    fig, axes = plt.subplots(1, 2, figsize=(11, 4), sharey=True)
    for ax, prefix, title in ((axes[0], "raw", "raw"), (axes[1], "comp", "gravity-compensated")):
        for axis, colour in zip("xyz", ("tab:red", "tab:green", "tab:blue")):
            v = np.array([float(r[f"{prefix}_f{axis}"]) for r in rows])
            means = [v[pose == k].mean() for k in range(n)]
            spread = max(means) - min(means)
            ax.plot(np.arange(len(v)) / 1000.0 * 0 + pose + (np.arange(len(v)) % 1000) / 1000.0,
                    v, color=colour, lw=0.6, alpha=0.8,
                    label=f"F{axis} (spread {spread:.2f} N)")
        ax.set_title(f"{title} force per pose")
        ax.set_xlabel("pose (1 s recorded at each)")
        ax.grid(alpha=0.3)
        ax.legend(loc="best", fontsize=8)
    axes[0].set_ylabel("force in the sensor frame [N]")
    fig.suptitle("omniumi calibrate-ft: F/T payload identification and gravity compensation")
    fig.tight_layout()
    save(fig, os.path.join(out, "forces.png"), dpi=120)
    return 0


if __name__ == "__main__":
    sys.exit(main())
