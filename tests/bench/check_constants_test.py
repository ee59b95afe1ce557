#!/usr/bin/python3
"""scripts/check_constants.py on small run.json / sweep.json files: it passes when the paper row
holds the sweep's choice on disjoint seeds, and fails on another value (whatever the row's label),
overlapping seeds, a missing row or unreadable input."""

import json
import os
import subprocess
import sys
import tempfile

SCRIPT = os.path.join(os.path.dirname(__file__), "..", "..", "scripts", "check_constants.py")


def run_json(opening, seed=0):
    rows = [{"task": "nested_cup_release", "policy": "ref-no-tactile", "episodes": 50,
             "label": "opening from training seeds", "params": [f"opening_m={opening}"]},
            {"task": "nested_cup_release", "policy": "ref-tactile", "episodes": 50, "label": ""}]
    return {"shard": {}, "suite": {"name": "paper", "seed": seed, "rows": rows}}


def sweep_json(seed=800000, midpoint=0.013):
    points = [{"value": v, "episodes": 20, "successes": 20, "success_rate": 1.0,
               "row": f"nested_cup_release/ref-no-tactile[opening_m={v}]"} for v in (0.006, 0.02)]
    return {"format": "omniumi.bench.sweep/1", "seed": seed, "suite": "ci",
            "sweeps": [{"key": "opening_m", "policy": "ref-no-tactile", "points": points,
                        "best": {"lo": 0.006, "hi": 0.02, "midpoint": midpoint,
                                 "success_rate": 1.0, "values": 2}}]}


def check(tmp, run, sweep, raw_sweep=None):
    rp, sp = os.path.join(tmp, "run.json"), os.path.join(tmp, "sweep.json")
    with open(rp, "w", encoding="utf-8") as f:
        json.dump(run, f)
    with open(sp, "w", encoding="utf-8") as f:
        f.write(raw_sweep if raw_sweep is not None else json.dumps(sweep))
    p = subprocess.run([sys.executable, SCRIPT, rp, sp], capture_output=True, text=True)
    return p.returncode, p.stdout + p.stderr


def main():
    problems = []

    def expect(name, got, rc, needle):
        code, out = got
        if code != rc or needle not in out:
            problems.append(f"{name}: exit {code} (expected {rc}), output:\n{out}")

    with tempfile.TemporaryDirectory() as tmp:
        expect("same value", check(tmp, run_json(0.013), sweep_json()), 0, "same")
        expect("other value", check(tmp, run_json(0.0045), sweep_json()), 1, "DIFFERENT")
        expect("overlapping seeds", check(tmp, run_json(0.013), sweep_json(seed=20)), 1,
               "overlap the evaluation seeds 0-49")
        no_row = run_json(0.013)
        no_row["suite"]["rows"][0]["params"] = []
        expect("missing row", check(tmp, no_row, sweep_json()), 1,
               "no paper row of ref-no-tactile sets opening_m")
        relabelled = run_json(0.0045)
        relabelled["suite"]["rows"][0]["label"] = "hand-typed"
        expect("found by its params, not its label", check(tmp, relabelled, sweep_json()), 1,
               "DIFFERENT")
        expect("unreadable", check(tmp, run_json(0.013), None, raw_sweep="{"), 2, "sweep.json")
    for p in problems:
        print(p)
    print(f"check_constants test: {6 - len(problems)}/6 cases hold")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
