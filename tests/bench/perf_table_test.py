#!/usr/bin/python3
"""scripts/perf_table.py on real `omniumi perf episode` runs of one short episode, the six ways
`scripts/bench --perf-only` runs them: one table row with six ratios that match the JSON files;
a missing run and runs of other episodes are exit-2 errors.

  perf_table_test.py OMNIUMI
"""

import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

SCRIPT = os.path.join(os.path.dirname(__file__), "..", "..", "scripts", "perf_table.py")
RUNS = {"episode": [], "episode-warm": ["--warm"],
        "episode-every-frame": ["--render-every-frame"],
        "episode-read-images": ["--read-images"],
        "episode-read-images-warm": ["--read-images", "--warm"],
        "episode-read-images-plain": ["--read-images", "--plain-rendering"]}


def table(d):
    p = subprocess.run([sys.executable, SCRIPT, d], capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def main():
    omniumi = sys.argv[1]
    problems = []
    with tempfile.TemporaryDirectory() as tmp:
        for name, flags in RUNS.items():
            subprocess.run([omniumi, "perf", "episode", "--task", "bottle_pick_place", "--policy",
                            "ref-no-grasp-force", "--json", os.path.join(tmp, name + ".json")]
                           + flags, check=True, capture_output=True)
        code, out, err = table(tmp)
        rows = [l for l in out.splitlines() if l.startswith("| bottle_pick_place")]
        if code != 0 or len(rows) != 1:
            problems.append(f"table: exit {code}, rows {rows}, {err}")
        else:
            ratios = [float(x) for x in re.findall(r"([0-9.]+)× \(", rows[0])]
            order = ["episode-every-frame", "episode", "episode-warm",
                     "episode-read-images-plain", "episode-read-images",
                     "episode-read-images-warm"]
            want = [json.load(open(os.path.join(tmp, n + ".json")))["episodes"][0]["ratio"]
                    for n in order]
            if len(ratios) != 6 or any(abs(a - round(b, 2)) > 1e-9 for a, b in zip(ratios, want)):
                problems.append(f"ratios {ratios} against the JSON's {want}")
            if not re.search(r"\| [0-9]+/[0-9]+ \|$", rows[0].rstrip()):
                problems.append(f"frames cell: {rows[0]}")
        other = os.path.join(tmp, "other")
        shutil.copytree(tmp, other, ignore=shutil.ignore_patterns("other"))
        doc = json.load(open(os.path.join(other, "episode-warm.json")))
        doc["episodes"][0]["policy"] = "ref-grasp-force"
        json.dump(doc, open(os.path.join(other, "episode-warm.json"), "w"))
        code, _, err = table(other)
        if code != 2 or "other episodes" not in err:
            problems.append(f"other episodes: exit {code}, {err}")
        os.remove(os.path.join(other, "episode-warm.json"))
        code, _, err = table(other)
        if code != 2 or "episode-warm.json" not in err:
            problems.append(f"missing run: exit {code}, {err}")
    for p in problems:
        print(p)
    print(f"perf_table test: {3 - min(3, len(problems))}/3 cases hold")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
