#!/usr/bin/python3
"""Tables in the paper's layout from scripts/task-tables results (DIR/<task>/<policy>/*.json)."""
import json
import math
import pathlib
import sys


def wilson(k, n, z=1.96):
    if n == 0:
        return (0.0, 0.0)
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return (max(0.0, c - h), min(1.0, c + h))


def rate(k, n):
    lo, hi = wilson(k, n)
    return f"{100 * k / n:.0f} % [{100 * lo:.0f}, {100 * hi:.0f}] ({k}/{n})" if n else "-"


def load(task_dir):
    out = {}
    for pol in sorted(p for p in task_dir.iterdir() if p.is_dir()):
        eps = [json.loads(f.read_text()) for f in sorted(pol.glob("seed-*.json"))]
        out[pol.name] = eps
    return out


def mean(xs):
    return sum(xs) / len(xs) if xs else float("nan")


def num(x, fmt="{:.1f}"):
    return "-" if x != x else fmt.format(x)


COLUMNS = {
    # task: [(header, function(episodes) -> cell)]
    "bottle_pick_place": [
        ("success (placed, no slip)", lambda e: rate(sum(x["success"] for x in e), len(e))),
        ("slipped", lambda e: rate(sum(x["outcome"] == "slipped" for x in e), len(e))),
        ("mean pad force in the air (N)",
         lambda e: num(mean([x['metrics']['mean_pad_force_N'] for x in e
                             if x['metrics']['mean_pad_force_N'] > 0]))),
        ("max slip, median (mm)",
         lambda e: f"{1e3 * sorted(x['metrics']['slip_m'] for x in e)[len(e) // 2]:.1f}"),
    ],
    "whiteboard_erase": [
        ("Success@5 %", lambda e: rate(sum(x["metrics"]["residual_fraction"] <= 0.05 for x in e), len(e))),
        ("Success@50 %", lambda e: rate(sum(x["metrics"]["residual_fraction"] <= 0.50 for x in e), len(e))),
        ("residual red area, mean", lambda e: f"{100 * mean([x['metrics']['residual_fraction'] for x in e]):.1f} %"),
        ("normal force while wiping, mean / min (N)",
         lambda e: f"{mean([x['metrics']['mean_normal_force_N'] for x in e]):.1f} / "
                   f"{mean([x['metrics']['min_normal_force_N'] for x in e]):.1f}"),
    ],
    "nested_cup_release": [
        ("selective release", lambda e: rate(sum(x["outcome"] == "selective_release" for x in e), len(e))),
        ("both retained", lambda e: rate(sum(x["outcome"] == "both_retained" for x in e), len(e))),
        ("both dropped", lambda e: rate(sum(x["outcome"] == "both_dropped" for x in e), len(e))),
    ],
}


def main():
    root = pathlib.Path(sys.argv[1])
    for task_dir in sorted(p for p in root.iterdir() if p.is_dir()):
        runs = load(task_dir)
        cols = COLUMNS.get(task_dir.name)
        if not cols or not runs:
            continue
        print(f"### {task_dir.name}\n")
        print("| policy | " + " | ".join(h for h, _ in cols) + " |")
        print("| --- |" + " --- |" * len(cols))
        for pol, eps in runs.items():
            if eps:
                print(f"| {pol} | " + " | ".join(f(eps) for _, f in cols) + " |")
        other = {}
        for eps in runs.values():
            for x in eps:
                other[x["outcome"]] = other.get(x["outcome"], 0) + 1
        print("\noutcomes: " + ", ".join(f"{k} {v}" for k, v in sorted(other.items())) + "\n")
    print("Rates with Wilson 95 % intervals; each episode one seed of the default randomisation.")


if __name__ == "__main__":
    main()
