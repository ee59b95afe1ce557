#!/usr/bin/python3
"""Record -> train -> serve -> run, end to end (ctest learn.smoke, under 3 minutes):

  smoke_test.py OMNIUMI REPO OUTDIR

records 3 nested-cup demonstrations (training seeds, docs/learning.md), trains the tiny model for
40 steps and checks that the loss fell; trains it again (same bytes), cut at step 20 and resumed
(same bytes); reloads the checkpoint twice (same actions); serves it with
scripts/policy_server.py --checkpoint and runs a whole episode through
`omniumi run --policy tcp://...` without a policy_error; bad input exits 2 with one line.
"""
import csv
import json
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from free_port import free_port  # noqa: E402

TRAIN_SEED = 900000  # the training range starts here; evaluation seeds are below 100000


def run(cmd, expect=0, **kw):
    p = subprocess.run(cmd, capture_output=True, text=True, **kw)
    assert p.returncode == expect, f"{cmd}: exit {p.returncode}\n{p.stdout}\n{p.stderr}"
    return p


def same_checkpoint(a, b):
    """Every file but timing.json byte for byte."""
    names = sorted(n for n in os.listdir(a) if n != "timing.json")
    assert names == sorted(n for n in os.listdir(b) if n != "timing.json"), (a, b)
    for n in names:
        with open(os.path.join(a, n), "rb") as fa, open(os.path.join(b, n), "rb") as fb:
            assert fa.read() == fb.read(), f"{a}/{n} and {b}/{n} differ"
    return names


def main(omniumi, repo, outdir):
    shutil.rmtree(outdir, ignore_errors=True)
    os.makedirs(outdir)
    learn = [os.path.join(repo, "scripts", "learn")]
    h5 = os.path.join(outdir, "cups.hdf5")
    run([omniumi, "record", "--task", "nested_cup_release", "--policy", "ref-tactile",
         "--episodes", "3", "--seed", str(TRAIN_SEED), "--no-rgb", "--out", h5])

    train = learn + ["train", "--data", h5, "--task", "nested_cup_release", "--tiny"]
    a = os.path.join(outdir, "a")
    p = run(train + ["--out", a])
    assert "ETA" in p.stdout and "loss" in p.stdout, p.stdout  # progress lines
    with open(os.path.join(a, "loss.csv")) as f:
        rows = [(int(r["step"]), float(r["loss"])) for r in csv.DictReader(f)]
    assert len(rows) == 4 and rows[-1][0] == 40, rows
    assert rows[-1][1] < rows[0][1], f"the loss did not fall: {rows}"
    meta = json.load(open(os.path.join(a, "meta.json")))
    assert meta["demos"] == 3 and meta["omniumi_spec_version"] == 1 and \
        len(meta["dataset_sha256"]) == 64, meta
    assert os.path.getsize(os.path.join(a, "loss.png")) > 1000

    b = os.path.join(outdir, "b")
    run(train + ["--out", b])
    same = same_checkpoint(a, b)
    c = os.path.join(outdir, "c")
    run(train + ["--out", c, "--stop-at", "20"])
    p = run(train + ["--out", c, "--resume"])
    assert "resuming" in p.stdout, p.stdout
    same_checkpoint(a, c)
    print(f"learn.smoke: loss {rows[0][1]:.3f} -> {rows[-1][1]:.3f}; identical runs and a "
          f"resumed one give the same {', '.join(same)}")

    # The reloaded checkpoint acts the same, on an observation window from the dataset.
    sys.path.insert(0, os.path.join(repo, "src", "learn"))
    from omniumi_learn.policy import Checkpoint, LearnedPolicy

    with h5py.File(h5, "r") as f:
        o = f["data/demo_1/obs"]
        obs = {k: o[k][10:12] for k in o}
    chunks = []
    for _ in range(2):
        pol = LearnedPolicy(Checkpoint(a))
        pol.reset(3)
        chunks.append(pol.act(obs))
    assert chunks[0].shape == (8, 13) and np.isfinite(chunks[0]).all(), chunks[0].shape
    assert np.array_equal(chunks[0], chunks[1]), "a reloaded checkpoint gave other actions"

    # Bad input: one line, exit 2, nothing written.
    bad = os.path.join(outdir, "bad")
    e = run(learn + ["train", "--data", os.path.join(outdir, "none.hdf5"), "--task",
                     "nested_cup_release", "--out", bad], expect=2)
    assert "no such file" in e.stderr and len(e.stderr.strip().splitlines()) == 1, e.stderr
    e = run(learn + ["train", "--data", h5, "--task", "bottle_pick_place", "--out", bad],
            expect=2)
    assert "demonstrations of 'nested_cup_release'" in e.stderr, e.stderr
    e = run(train + ["--out", a], expect=2)
    assert "already holds a checkpoint" in e.stderr, e.stderr
    assert not os.path.exists(bad), os.listdir(bad)
    server = os.path.join(repo, "scripts", "policy_server.py")
    e = run([sys.executable, server, "--checkpoint", outdir], expect=2)
    assert "not a checkpoint" in e.stderr, e.stderr

    # Served over the protocol: a whole episode, no policy_error.
    port = free_port()
    srv = subprocess.Popen([sys.executable, server, "--checkpoint", a, "--bind",
                            f"tcp://127.0.0.1:{port}", "--log"], stdout=subprocess.PIPE, text=True)
    try:
        line = srv.stdout.readline()
        assert "policy_server: checkpoint:" in line, line
        out = os.path.join(outdir, "run.json")
        run([omniumi, "run", "--task", "nested_cup_release", "--seed", "7", "--policy",
             f"tcp://127.0.0.1:{port}", "--param", "rgb=0", "--param", "tactile_markers=0",
             "--json", out])
        res = json.load(open(out))
    finally:
        srv.terminate()
        log = srv.communicate(timeout=20)[0]
    acts = log.count(" act ")
    assert res["outcome"] != "policy_error", res["reason"]
    assert acts >= 1 and "error" not in log, log
    print(f"learn.smoke: served episode ended '{res['outcome']}' ({res['reason']}) after "
          f"{acts} chunks, {res['sim_seconds']:.1f} s simulated")
    # In-process through omniumi.Env (where the bindings are built): the same observations as
    # over the protocol, so the same actions and the same episode as the served one.
    try:
        import omniumi as bindings
    except ImportError:
        print("learn.smoke: import omniumi unavailable (no bindings): in-process run skipped")
    else:
        env = bindings.Env("nested_cup_release", seed=7, rgb=False, tactile_markers=False)
        obs, info = env.reset()
        pol = LearnedPolicy(Checkpoint(a))
        pol.reset(7)
        done = False
        while not done:
            obs, reward, terminated, truncated, info = env.step(pol.act(obs))
            done = terminated or truncated
        assert info["outcome"] == res["outcome"], (info["outcome"], res["outcome"])
        assert pol.calls == acts, (pol.calls, acts)
        print(f"learn.smoke: in-process omniumi.Env episode: '{info['outcome']}' after "
              f"{pol.calls} chunks, as served")

    # Named directly: the twin starts a server per worker itself and stops it at the end.
    suite = os.path.join(outdir, "suite.yaml")
    with open(suite, "w") as f:
        f.write(f"name: learned\nseed: 11\nepisodes: 2\nrows:\n"
                f"  - task: nested_cup_release\n    policy: {a}\n")
    bench = os.path.join(outdir, "bench")
    run([omniumi, "bench", "--suite", suite, "--threads", "2", "--out", bench])
    with open(os.path.join(bench, "episodes.jsonl")) as f:
        eps = [json.loads(line) for line in f]
    assert len(eps) == 2 and all(e["outcome"] != "policy_error" for e in eps), eps
    left = subprocess.run(["pgrep", "-f", f"--checkpoint {a}"], capture_output=True, text=True)
    assert left.stdout.strip() == "", f"servers left running: {left.stdout}"
    print(f"learn.smoke: bench --threads 2 with the checkpoint as a row: "
          f"{', '.join(e['outcome'] for e in eps)}; no server left")
    print("learn.smoke: ok")


if __name__ == "__main__":
    main(*sys.argv[1:4])
