"""The learned-policy study (scripts/learn study): for each task, record demonstrations with the
with-modality reference policy (DART noise, training seeds), train the "with" and the "w/o"
model (same everything but the observation mask), and evaluate both through `omniumi bench` on
held-out seeds beside the reference policies on the same seeds (the demonstrator's own success:
the imitation gap). Every stage is cached by the hash of its inputs: a rerun skips what is done,
a killed run resumes (training from its last save, the benchmark from its episodes.jsonl).
"""
import argparse
import hashlib
import json
import os
import shutil
import subprocess
import sys
import time

from . import config as C
from .data import file_sha256

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(
    __file__)))))
DEMONSTRATOR = {"bottle_pick_place": "ref-grasp-force", "whiteboard_erase": "ref-wrench",
                "nested_cup_release": "ref-tactile"}
WITHOUT_REF = {"bottle_pick_place": "ref-no-grasp-force", "whiteboard_erase": "ref-no-wrench",
               "nested_cup_release": "ref-no-tactile"}
# DART noise of the recordings (the same for every task: not tuned per task).
NOISE = {"pos": 0.002, "width": 0.0003, "rot": 0.0, "tau": 0.5}
# Recording order when tasks record side by side: the longest episodes first.
RECORD_ORDER = ("whiteboard_erase", "bottle_pick_place", "nested_cup_release")
FILES_TO_EXPORT = ("config.json", "normalizer.json", "meta.json", "weights.pt", "loss.csv",
                   "loss.png", "timing.json")
TRAIN_THREADS = 1  # torch threads per model


def key_of(obj):
    return hashlib.sha256(json.dumps(obj, sort_keys=True).encode()).hexdigest()


def log(msg):
    print(f"study: {msg}", flush=True)


def run_logged(cmd, logfile, **kw):
    with open(logfile, "a") as f:
        f.write("$ " + " ".join(cmd) + "\n")
        f.flush()
        p = subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT, **kw)
    if p.returncode != 0:
        with open(logfile) as f:
            tail = f.read().splitlines()[-5:]
        raise RuntimeError(f"{cmd[0]} {cmd[1]} failed (exit {p.returncode}); {logfile}:\n  " +
                           "\n  ".join(tail))


def stage_record(a, task, out):
    path = os.path.join(out, "demos", f"{task}.hdf5")
    inputs = {"task": task, "policy": DEMONSTRATOR[task], "episodes": a.demos,
              "seed": a.train_seed, "noise": NOISE, "noise_seed": a.noise_seed,
              "depth_downsample": C.DEFAULTS["image_downsample"],
              "omniumi_sha256": file_sha256(a.omniumi)}
    key = key_of(inputs)
    cached = os.path.exists(path) and os.path.exists(path + ".key") and \
        os.path.exists(path + ".json") and open(path + ".key").read() == key
    if cached:
        log(f"record {task}: cached ({path})")
        return path, json.load(open(path + ".json"))
    os.makedirs(os.path.dirname(path), exist_ok=True)
    log(f"record {task}: {a.demos} demos with {DEMONSTRATOR[task]}, seeds {a.train_seed}.."
        f"{a.train_seed + a.demos - 1}, DART noise {NOISE}")
    t0 = time.perf_counter()
    run_logged([a.omniumi, "record", "--task", task, "--policy", DEMONSTRATOR[task],
                "--episodes", str(a.demos), "--seed", str(a.train_seed), "--no-rgb",
                "--depth-downsample", str(C.DEFAULTS["image_downsample"]),
                "--noise-pos", str(NOISE["pos"]), "--noise-width", str(NOISE["width"]),
                "--noise-rot", str(NOISE["rot"]), "--noise-tau", str(NOISE["tau"]),
                "--noise-seed", str(a.noise_seed), "--out", path],
               os.path.join(out, "demos", f"{task}.log"))
    import h5py

    with h5py.File(path, "r") as f:
        d = f["data"]
        ok = sum(int(d[n].attrs["success"]) for n in d)
        info = {"demos": len(d), "successful": ok, "samples": int(d.attrs["total"]),
                "mb": round(os.path.getsize(path) / 1e6, 1),
                "record_s": round(time.perf_counter() - t0, 1),
                "seeds": [a.train_seed, a.train_seed + a.demos - 1]}
    with open(path + ".json", "w") as f:
        json.dump(info, f, indent=1)
    with open(path + ".key", "w") as f:
        f.write(key)
    log(f"record {task}: {ok}/{info['demos']} demos successful, {info['samples']} samples, "
        f"{info['mb']} MB, {info['record_s']:.0f} s")
    return path, info


def stage_train(a, task, variant, data, out):
    cfg = C.preset(task, variant, tiny=a.tiny)
    if a.steps:
        cfg["steps"] = a.steps
    ck = os.path.join(out, "checkpoints", f"{task}-{variant}")
    # Each model trains on one torch thread (the models train side by side, one per core: one
    # thread per model is faster per core than two, and the checkpoint bytes depend on the
    # thread count, so the key names it).
    key = key_of({"dataset": file_sha256(data), "config": cfg, "threads": TRAIN_THREADS})
    keyfile = os.path.join(ck, "study.key")
    done = os.path.join(ck, "timing.json")
    resume = False
    if os.path.exists(keyfile) and open(keyfile).read() == key:
        import torch

        st = torch.load(os.path.join(ck, "state.pt")) if os.path.exists(
            os.path.join(ck, "state.pt")) else None
        if st is not None and st["step"] >= cfg["steps"] and os.path.exists(done):
            log(f"train {task}-{variant}: cached ({ck})")
            return ck
        resume = st is not None
    elif os.path.exists(ck):
        shutil.rmtree(ck)  # trained from other inputs
    os.makedirs(ck, exist_ok=True)
    with open(keyfile, "w") as f:
        f.write(key)
    log(f"train {task}-{variant}: mask {cfg['mask'] or 'none'}, {cfg['steps']} steps" +
        (" (resuming)" if resume else ""))
    cmd = [sys.executable, "-m", "omniumi_learn", "train", "--data", data, "--out", ck,
           "--config", os.path.join(ck, "study-config.json"), "--threads", str(TRAIN_THREADS)]
    with open(os.path.join(ck, "study-config.json"), "w") as f:
        f.write(C.dumps(cfg))
    if resume:
        cmd.append("--resume")
    env = dict(os.environ, PYTHONPATH=os.path.join(REPO, "src", "learn"))
    # Progress lines go to the terminal as they come, named by model (several train at once),
    # and to the checkpoint's train.log.
    name = f"{task}-{variant}"
    with open(os.path.join(ck, "train.log"), "a") as logf, subprocess.Popen(
            cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True) as p:
        tail = []
        for line in p.stdout:
            logf.write(line)
            logf.flush()
            tail = (tail + [line.rstrip()])[-5:]
            print(f"{name}: {line.rstrip()}", flush=True)
    if p.returncode != 0:
        raise RuntimeError(f"training {name} failed (exit {p.returncode}):\n  " +
                           "\n  ".join(tail))
    return ck


def stage_eval(a, rows, out):
    lines = [f"name: learned\nseed: {a.eval_seed}\nepisodes: {a.eval_episodes}\nrows:"]
    for task, policy, label in rows:
        lines.append(f"  - task: {task}\n    policy: {policy}\n    label: \"{label}\"")
    suite = "\n".join(lines) + "\n"
    ck_hashes = [file_sha256(os.path.join(p, "weights.pt")) for _, p, _ in rows
                 if os.path.isdir(p)]
    key = key_of({"suite": suite, "weights": ck_hashes, "omniumi": file_sha256(a.omniumi)})
    run_dir = os.path.join(out, "eval")
    suite_path = os.path.join(out, "eval.yaml")
    keyfile = os.path.join(out, "eval.key")
    fresh = not (os.path.exists(keyfile) and open(keyfile).read() == key)
    if fresh and os.path.exists(run_dir):
        shutil.rmtree(run_dir)
    with open(suite_path, "w") as f:
        f.write(suite)
    with open(keyfile, "w") as f:
        f.write(key)
    if os.path.exists(os.path.join(run_dir, "summary.json")):
        log(f"evaluate: cached ({run_dir})")
        return run_dir
    resume = os.path.exists(os.path.join(run_dir, "episodes.jsonl"))
    log(f"evaluate: {len(rows)} rows x {a.eval_episodes} episodes, seeds {a.eval_seed}.."
        f"{a.eval_seed + a.eval_episodes - 1}" + (" (resuming)" if resume else ""))
    cmd = [a.omniumi, "bench", "--suite", suite_path, "--out", run_dir, "--threads",
           str(a.threads), "--videos", "failures", "--videos-per-row", "1"]
    if resume:
        cmd.append("--resume")
    p = subprocess.run(cmd)
    if p.returncode != 0:
        raise RuntimeError(f"omniumi bench failed (exit {p.returncode})")
    return run_dir


def inference_ms(ck):
    env = dict(os.environ, PYTHONPATH=os.path.join(REPO, "src", "learn"))
    p = subprocess.run([sys.executable, "-m", "omniumi_learn", "bench", "--checkpoint", ck,
                        "--threads", "1", "--chunks", "30"], capture_output=True, text=True,
                       env=env)
    if p.returncode != 0:
        return None
    return float(p.stdout.split("median ")[1].split(" ms")[0])


def plot_curves(path, cks):
    import csv

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    tasks = sorted({t for t, _ in cks})
    fig, axes = plt.subplots(1, len(tasks), figsize=(4 * len(tasks), 3.2), dpi=100,
                             squeeze=False)
    for ax, task in zip(axes[0], tasks):
        for variant in ("with", "without"):
            ck = cks.get((task, variant))
            if ck is None:
                continue
            with open(os.path.join(ck, "loss.csv")) as f:
                rows = [(int(r["step"]), float(r["loss"])) for r in csv.DictReader(f)]
            label = "with " + C.TASK_SIGNAL[task] if variant == "with" else \
                "w/o " + C.TASK_SIGNAL[task]
            ax.plot([r[0] for r in rows], [r[1] for r in rows], lw=1.2, label=label)
        ax.set_yscale("log")
        ax.set_title(task, fontsize=9)
        ax.set_xlabel("optimiser step")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    pred = C.preset(tasks[0], "with", tiny=False).get("prediction", "sample")
    axes[0][0].set_ylabel("x0 MSE" if pred == "sample" else "noise-prediction MSE")
    fig.tight_layout()
    fig.savefig(path, metadata={"Software": None})
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(
        prog="scripts/learn study",
        description="Record, train the 3 tasks x with/without models and evaluate them through "
                    "omniumi bench beside the reference policies; each stage cached by its "
                    "inputs' hash (rerun to resume).")
    ap.add_argument("--out", default=os.path.join(REPO, "results", "learned"),
                    help="study directory (default results/learned)")
    ap.add_argument("--omniumi", default=os.path.join(REPO, "build", "bin", "omniumi"))
    ap.add_argument("--tasks", nargs="+", default=sorted(C.TASK_SIGNAL),
                    choices=sorted(C.TASK_SIGNAL))
    ap.add_argument("--demos", type=int, default=100, help="demonstrations per task")
    ap.add_argument("--train-seed", type=int, default=900000,
                    help="seed of the first demonstration (then +1 each)")
    ap.add_argument("--noise-seed", type=int, default=1, help="DART noise seed")
    ap.add_argument("--eval-seed", type=int, default=0,
                    help="first evaluation seed (the paper suite's seeds: 0..49)")
    ap.add_argument("--eval-episodes", type=int, default=50)
    ap.add_argument("--steps", type=int, help="optimiser steps per model (default: the config's)")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--tiny", action="store_true", help="the tiny model (a quick trial)")
    ap.add_argument("--no-eval", action="store_true",
                    help="record and train only (the evaluation is the long stage: ~1 h on 2 "
                         "cores when the learned policies run to their time limits)")
    ap.add_argument("--export", metavar="DIR",
                    help="copy the trained checkpoints (no optimiser state) to DIR/TASK-VARIANT")
    a = ap.parse_args(argv)
    if a.demos < 1 or a.eval_episodes < 1 or a.threads < 1 or (a.steps is not None and
                                                               a.steps < 1):
        print("scripts/learn study: --demos, --eval-episodes, --threads and --steps must be at "
              "least 1", file=sys.stderr)
        return 2
    train = range(a.train_seed, a.train_seed + a.demos)
    evals = range(a.eval_seed, a.eval_seed + a.eval_episodes)
    if train.start < evals.stop and evals.start < train.stop:
        print(f"scripts/learn study: training seeds {train.start}..{train.stop - 1} overlap "
              f"the evaluation seeds {evals.start}..{evals.stop - 1}", file=sys.stderr)
        return 2
    if not os.access(a.omniumi, os.X_OK):
        print(f"scripts/learn study: --omniumi {a.omniumi}: not an executable (build first: "
              "scripts/test)", file=sys.stderr)
        return 2
    os.makedirs(a.out, exist_ok=True)
    t0 = time.perf_counter()
    try:
        infos, cks, rows, datas = {}, {}, [], {}
        # `omniumi record` runs on one core: the tasks record side by side, the longest first.
        from concurrent.futures import ThreadPoolExecutor

        order = sorted(a.tasks, key=lambda t: RECORD_ORDER.index(t))
        with ThreadPoolExecutor(max_workers=min(a.threads, len(order))) as pool:
            futures = {t: pool.submit(stage_record, a, t, a.out) for t in order}
            for task in order:
                datas[task], infos[task] = futures[task].result()
        infos = {t: infos[t] for t in a.tasks}
        # The models train side by side, one per core (--threads of them at once).
        with ThreadPoolExecutor(max_workers=a.threads) as pool:
            futures = {(t, v): pool.submit(stage_train, a, t, v, datas[t], a.out)
                       for t in a.tasks for v in ("with", "without")}
            for k, f in futures.items():
                cks[k] = f.result()
        for task in a.tasks:
            sig = C.TASK_SIGNAL[task]
            rows += [(task, cks[(task, "with")], f"learned, with {sig}"),
                     (task, cks[(task, "without")], f"learned, w/o {sig}"),
                     (task, DEMONSTRATOR[task], "reference (the demonstrator)"),
                     (task, WITHOUT_REF[task], f"reference, w/o {sig}")]
        run_dir = None if a.no_eval else stage_eval(a, rows, a.out)
    except (RuntimeError, ValueError, OSError) as e:
        print(f"scripts/learn study: {e}", file=sys.stderr)
        return 1
    plot_curves(os.path.join(a.out, "loss_curves.png"), cks)
    report = write_report(a, infos, cks, run_dir, datas)
    if a.export:
        for (task, variant), ck in cks.items():
            dst = os.path.join(a.export, f"{task}-{variant}")
            os.makedirs(dst, exist_ok=True)
            for n in FILES_TO_EXPORT:
                shutil.copyfile(os.path.join(ck, n), os.path.join(dst, n))
        log(f"exported {len(cks)} checkpoints to {a.export}")
    log(f"done in {(time.perf_counter() - t0) / 60:.1f} min: {report}")
    return 0


def write_report(a, infos, cks, run_dir, datas):
    out = ["# Learned-policy study", "",
           f"Demonstrations: the with-modality reference policy, seeds {a.train_seed}.."
           f"{a.train_seed + a.demos - 1} (DART noise {NOISE}, noise seed {a.noise_seed}); "
           "evaluation: " + ("not run (--no-eval)" if run_dir is None else
                             f"seeds {a.eval_seed}..{a.eval_seed + a.eval_episodes - 1}") + ".",
           "",
           "| task | demos recorded | successful (used) | samples | dataset MB | record s |",
           "| --- | --- | --- | --- | --- | --- |"]
    for task, i in infos.items():
        out.append(f"| {task} | {i['demos']} | {i['successful']} | {i['samples']} | {i['mb']} "
                   f"| {i['record_s']} |")
    out += ["", "| model | parameters | steps | train min | samples/s | final loss | "
            "inference ms/chunk (1 thread) |", "| --- | --- | --- | --- | --- | --- | --- |"]
    for (task, variant), ck in cks.items():
        meta = json.load(open(os.path.join(ck, "meta.json")))
        cfg = json.load(open(os.path.join(ck, "config.json")))
        timing = json.load(open(os.path.join(ck, "timing.json")))
        import csv

        with open(os.path.join(ck, "loss.csv")) as f:
            loss = list(csv.DictReader(f))[-1]["loss"]
        ms = inference_ms(ck)
        out.append(f"| {task}-{variant} | {meta['parameters']} | {cfg['steps']} | "
                   f"{timing['wall_s'] / 60:.1f} | {timing['samples_per_s']} | {loss} | "
                   f"{ms if ms is not None else '?'} |")
    out += ["", "Timing of a resumed model counts its last run only.", ""]
    from .standin import analyse

    out += ["What the w/o model's low-dimensional inputs still say about the masked signal "
            "(`scripts/learn standin`: ridge on the other keys at t and t - 1, fitted on 80 % of "
            "the successful demos, R^2 on the rest):", "",
            "| task | masked | R^2 from all other inputs | best single input | its R^2 |",
            "| --- | --- | --- | --- | --- |"]
    for task in infos:
        try:
            r = analyse(datas[task], task)
        except ValueError as e:  # too few successful demos to fit and score
            out.append(f"| {task} | {C.TASK_SIGNAL[task]} | - ({e}) | - | - |")
            continue
        out.append(f"| {task} | {r['signal']} | {r['r2_all_inputs']} | {r['best_input']} | "
                   f"{r['r2_best_input']} |")
    out.append("")
    if run_dir is None:
        out.append("(not evaluated: --no-eval)")
    else:
        with open(os.path.join(run_dir, "summary.md")) as f:
            out.append(f.read())
    path = os.path.join(a.out, "results.md")
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")
    print("\n".join(out))
    return path
