#!/usr/bin/python3
"""A benchmark run killed with SIGKILL at seeded random moments and resumed after each kill ends
with a summary.json byte-identical to an uninterrupted run's, every episode in episodes.jsonl
exactly once, and no leftovers.

  bench_random_kill_test.py OMNIUMI SUITE WORK_DIR [--kills N] [--seed S] [--episodes E]

Each kill lands uniformly in [0, the time the rest of the run would take] (the uninterrupted
run's wall time, scaled by the share of episodes still to do), so kills fall during start-up,
mid-episode, while records are written and near the end. A run that finishes before its next
kill is checked and a fresh one started, until there have been N kills in all.
"""
import argparse
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import time


def bench(omniumi, suite, out, episodes, resume, log):
    """Starts a run; its stderr goes to `log` (a pipe could fill and stall it before a kill)."""
    cmd = [omniumi, "bench", "--suite", suite, "--episodes", str(episodes), "--threads", "2",
           "--out", out]
    if resume:
        cmd.append("--resume")
    with open(log, "w", encoding="utf-8") as err:
        return subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=err)


def finish(p, log):
    p.wait()
    with open(log, encoding="utf-8") as f:
        assert p.returncode == 0, f.read()


def done_count(out):
    try:
        with open(os.path.join(out, "episodes.jsonl"), encoding="utf-8") as f:
            return sum(1 for line in f if line.endswith("\n"))
    except FileNotFoundError:
        return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("omniumi")
    ap.add_argument("suite")
    ap.add_argument("work")
    ap.add_argument("--kills", type=int, default=10)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--episodes", type=int, default=3)
    a = ap.parse_args()
    root = os.path.join(a.work, f"random_kill.{os.getpid()}")
    shutil.rmtree(root, ignore_errors=True)
    os.makedirs(root)
    ref, out = os.path.join(root, "ref"), os.path.join(root, "killed")

    t0 = time.monotonic()
    log = os.path.join(root, "stderr.txt")
    finish(bench(a.omniumi, a.suite, ref, a.episodes, False, log), log)
    full = time.monotonic() - t0
    total = done_count(ref)
    print(f"uninterrupted: {total} episodes in {full:.1f} s")

    with open(os.path.join(ref, "summary.json"), "rb") as f:
        want = f.read()

    def verify(out):
        with open(os.path.join(out, "summary.json"), "rb") as f:
            assert f.read() == want, f"{out}/summary.json differs from the uninterrupted run's"
        with open(os.path.join(out, "episodes.jsonl"), encoding="utf-8") as f:
            ords = [json.loads(line)["ordinal"] for line in f]
        assert sorted(ords) == list(range(total)), f"episodes by ordinal: {sorted(ords)}"
        junk = [n for n in os.listdir(out) if n.startswith(".") or ".tmp" in n or "partial" in n]
        assert not junk, f"left in the run directory: {junk}"

    # Runs killed and resumed until each finishes; a run that finishes before its next kill is
    # checked and a new one started. After N kills in all, the last run resumes to its end.
    rng = random.Random(a.seed)
    kills, runs = 0, 0
    out = os.path.join(root, "run0")
    while True:
        left = total - done_count(out)
        delay = rng.uniform(0.0, full * max(left, 1) / total)
        p = bench(a.omniumi, a.suite, out, a.episodes, True, log)
        try:
            p.wait(timeout=None if kills >= a.kills else delay)
        except subprocess.TimeoutExpired:
            p.send_signal(signal.SIGKILL)
            p.wait()
            kills += 1
            print(f"kill {kills}: after {delay:.2f} s, {done_count(out)}/{total} episodes kept")
            continue
        finish(p, log)
        verify(out)
        runs += 1
        print(f"run {runs} finished and checked ({kills} kills so far)")
        if kills >= a.kills:
            break
        out = os.path.join(root, f"run{runs}")
    shutil.rmtree(root)
    print(f"random kills: ok, {kills} kills over {runs} run(s), each summary.json identical, "
          f"{total} episodes once each")


if __name__ == "__main__":
    sys.exit(main())
