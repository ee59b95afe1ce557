#!/usr/bin/python3
"""Checks that the paper suite's modality-free constants are what their training sweeps choose.

  check_constants.py RUN_JSON SWEEP_JSON [SWEEP_JSON ...]

RUN_JSON is the run.json of a run of the paper suite's rows (benchmarks/suites/paper.yaml, as
loaded by omniumi bench); each SWEEP_JSON is the sweep.json of one training sweep (the commands in
paper.yaml's comments). For every sweep, the paper rows of the swept policy that set the swept
key must set it to the sweep's chosen value (sweep.json's best.midpoint, bench::BestRunOf), and
the sweep's seeds must not overlap the paper suite's. The rows are found by what they set, not by
their labels.
Prints one line per constant; exit 0 when all hold, 1 when one does not, 2 on unreadable input.
"""

import json
import math
import sys

def load(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        print(f"check_constants: {path}: {e}", file=sys.stderr)
        sys.exit(2)


def row_params(row):
    """A run.json row's params ("key=value" strings) as a dict of floats where they parse."""
    out = {}
    for kv in row.get("params", []):
        key, _, value = kv.partition("=")
        try:
            out[key] = float(value)
        except ValueError:
            out[key] = value
    return out


def check(run, sweeps):
    """(lines, ok) for a run.json and (path, sweep.json) pairs."""
    suite = run["suite"]
    eval_lo = int(suite["seed"])
    eval_hi = eval_lo + max(int(r["episodes"]) for r in suite["rows"])
    lines, ok = [], True
    for path, sweep in sweeps:
        lo = int(sweep["seed"])
        for s in sweep["sweeps"]:
            key, policy, best = s["key"], s["policy"], s.get("best")
            hi = lo + max(int(p["episodes"]) for p in s["points"])
            where = f"{path}: {policy} {key}"
            if best is None:
                lines.append(f"{where}: the sweep chose no value")
                ok = False
                continue
            if lo < eval_hi and eval_lo < hi:
                lines.append(f"{where}: training seeds {lo}-{hi - 1} overlap the evaluation "
                             f"seeds {eval_lo}-{eval_hi - 1}")
                ok = False
            rows = [r for r in suite["rows"]
                    if r["policy"] == policy and key in row_params(r)]
            if not rows:
                lines.append(f"{where}: no paper row of {policy} sets {key}")
                ok = False
            for r in rows:
                value = row_params(r).get(key)
                chosen = best["midpoint"]
                same = isinstance(value, float) and math.isclose(value, chosen, rel_tol=1e-9)
                lines.append(f"{policy} {key}: training seeds {lo}-{hi - 1} choose {chosen:g} "
                             f"({best['success_rate']:.0%} from {best['lo']:g} to {best['hi']:g}); "
                             f"the paper row [{r['label']}] has {value}: "
                             f"{'same' if same else 'DIFFERENT'}")
                ok = ok and same
    return lines, ok


def main(argv):
    if len(argv) < 3 or argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return 0 if len(argv) > 1 and argv[1] in ("-h", "--help") else 2
    run = load(argv[1])
    sweeps = [(p, load(p)) for p in argv[2:]]
    try:
        lines, ok = check(run, sweeps)
    except (KeyError, TypeError, ValueError) as e:
        print(f"check_constants: malformed run.json or sweep.json: {e!r}", file=sys.stderr)
        return 2
    for line in lines:
        print(line)
    print("constants: ok" if ok else "constants: FAILED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
