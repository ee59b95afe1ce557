"""What the plot scripts (scripts/plot_*.py, run by omniumi on an output directory) share: the
Agg backend, the one-argument command line, and PNGs written through a temporary renamed into
place, so that a failed plot leaves no half-written file. Debian's python3-matplotlib."""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402,F401  (the scripts take pyplot from here)


def out_dir(doc: str):
    """The output directory, the one argument; None (after printing `doc`) otherwise."""
    if len(sys.argv) != 2:
        print(doc.strip(), file=sys.stderr)
        return None
    return sys.argv[1]


def save(fig, path: str, **kwargs) -> None:
    """fig into path (PNG) atomically, without the build-dependent Software tag; closes fig."""
    tmp = path + ".tmp.png"
    kwargs.setdefault("metadata", {"Software": None})
    fig.savefig(tmp, **kwargs)
    os.replace(tmp, path)
    plt.close(fig)
