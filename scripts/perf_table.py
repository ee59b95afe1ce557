#!/usr/bin/python3
"""The README's whole-episode table from the JSON files of `omniumi perf episode` runs.

  perf_table.py DIR

DIR holds the JSON files that `scripts/bench --perf-only` writes (perf episode --json):
episode.json (frames drawn when read, cold), episode-warm.json (--warm), episode-every-frame.json
(--render-every-frame), episode-read-images.json (--read-images), episode-read-images-warm.json
(--read-images --warm) and episode-read-images-plain.json (--read-images --plain-rendering).
Prints a Markdown table: per episode, the wall / bare-physics ratio of each run with its wall time,
the stage shares of the warm run and the frames it drew. Exit 2 when a file is missing or
unreadable, or when the runs do not hold the same episodes.
"""

import json
import sys

RUNS = [
    ("episode-every-frame", "every frame drawn at its tick"),
    ("episode", "drawn when read, cold"),
    ("episode-warm", "drawn when read, warm"),
    ("episode-read-images-plain", "reads both images, plain path, cold"),
    ("episode-read-images", "reads both images, lean, cold"),
    ("episode-read-images-warm", "reads both images, lean, warm"),
]


def load(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        print(f"perf_table: {path}: {e}", file=sys.stderr)
        sys.exit(2)


def main(argv):
    if len(argv) != 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    runs = {}
    for name, _ in RUNS:
        doc = load(f"{argv[1]}/{name}.json")
        try:
            runs[name] = {(e["task"], e["policy"]): e for e in doc["episodes"]}
        except (KeyError, TypeError) as e:
            print(f"perf_table: {argv[1]}/{name}.json: no episodes ({e})", file=sys.stderr)
            return 2
    keys = list(runs["episode"])
    for name, _ in RUNS:
        if set(runs[name]) != set(keys):
            print(f"perf_table: {name}.json holds other episodes than episode.json", file=sys.stderr)
            return 2
    head = ["episode", "simulated (s)"] + [label for _, label in RUNS]
    head += ["% of wall, warm when read: physics / rendering / set-up / sensing + control",
             "frames drawn / taken"]
    print("| " + " | ".join(head) + " |")
    print("|" + " --- |" * len(head))
    for key in keys:
        cells = [f"{key[0]} / {key[1]}", f"{runs['episode'][key]['sim_seconds']:.1f}"]
        for name, _ in RUNS:
            e = runs[name][key]
            cells.append(f"{e['ratio']:.2f}× ({e['wall_seconds']:.2f} s)")
        w = runs["episode-warm"][key]
        st, wall = w["stage_seconds"], w["wall_seconds"]
        share = [st["physics"], st["rendering"] + st["image_noise"], st["setup"],
                 st["sensing"] + st["control"]]
        cells.append(" / ".join(f"{100 * s / wall:.0f}" for s in share))
        cells.append(f"{w['frames_rendered']}/{w['frames_taken']}")
        print("| " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
