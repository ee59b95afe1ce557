"""How much of a masked signal the "w/o" model's remaining inputs still carry.

For a task's interaction signal X (f_int, f_ext, tactile_z), a ridge regression predicts X at
step t from the other low-dimensional observation keys at t and t - 1 (what the w/o model reads,
images aside), fitted on the first 80 % of the successful demos and scored on the rest (R^2,
variance-weighted over X's channels). The best single input channel is reported too, scored
against X's first principal component. A high R^2 means a signal stood in for the masked one:
the ablation removes a key, not the information.

  python3 -m omniumi_learn standin --data demos.hdf5 --task bottle_pick_place
"""
import argparse
import json
import sys

import numpy as np

from . import config as C
from .data import Demos

DERIVED = {"gripper_command - gripper_width": ("gripper_command", "gripper_width")}


def load(path, task):
    """The successful demos through the learner's own loader (data.Demos: spec version, task,
    finite values): the masked signal [N, w], the w/o model's inputs at t and t - 1 (the earlier
    step repeated at a demo's start, as in training windows) and each sample's demo number."""
    sig = C.TASK_SIGNAL[task]
    cfg = C.preset(task, "with")
    cfg["image"] = ""
    demos = Demos(path, cfg)
    if demos.demos < 5:
        raise ValueError(f"{path}: {demos.demos} successful demos; need at least 5")
    keys = C.lowdim_keys(cfg)
    bounds = np.cumsum([0] + [C.LOWDIM_WIDTH[k] for k in keys])
    col = {k: demos.lowdim[:, bounds[i]:bounds[i + 1]].astype(np.float64)
           for i, k in enumerate(keys)}
    inputs = [k for k in keys if k != sig]
    cur = [col[k] for k in inputs]
    names = [f"{k}[{i}]" for k in inputs for i in range(C.LOWDIM_WIDTH[k])]
    for n, (a, b) in DERIVED.items():
        if a in inputs and b in inputs:
            cur.append(col[a] - col[b])
            names.append(n)
    x = np.concatenate(cur, axis=1)
    idx = np.arange(len(demos))
    prev = demos.windows(idx, 2, 1)[0][:, 0]
    demo_of = np.unique(demos.first, return_inverse=True)[1]
    return sig, np.concatenate([x, x[prev]], axis=1), names, col[sig], demo_of, demos.demos


def r2(y, p):
    ss = ((y - y.mean(axis=0)) ** 2).sum()
    return float(1.0 - ((y - p) ** 2).sum() / ss) if ss > 0 else float("nan")


def analyse(path, task, ridge=1e-3):
    sig, x, names, y, demo_of, n_demos = load(path, task)
    split = int(round(0.8 * n_demos))
    train = demo_of < split
    xtr, ytr, xte, yte = x[train], y[train], x[~train], y[~train]
    mu, sd = xtr.mean(axis=0), xtr.std(axis=0)
    sd[sd < 1e-12] = 1.0
    ztr, zte = (xtr - mu) / sd, (xte - mu) / sd
    ymu = ytr.mean(axis=0)
    a = np.c_[ztr, np.ones(len(ztr))]
    w = np.linalg.solve(a.T @ a + ridge * len(a) * np.eye(a.shape[1]), a.T @ (ytr - ymu))
    full = r2(yte, np.c_[zte, np.ones(len(zte))] @ w + ymu)
    # X's dominant direction (one channel for f_int), and the one input that explains it best.
    u = np.linalg.svd(ytr - ymu, full_matrices=False)[2][0]
    ptr, pte = (ytr - ymu) @ u, (yte - ymu) @ u
    best = (None, -np.inf)
    for j, name in enumerate(names):  # the current step's channels
        if np.ptp(xtr[:, j]) > 0:
            s = r2(pte[:, None], np.polyval(np.polyfit(xtr[:, j], ptr, 1), xte[:, j])[:, None])
            best = max(best, (name, s), key=lambda b: b[1])
    return {"task": task, "signal": sig, "demos_fit": split, "demos_scored": n_demos - split,
            "samples_scored": int(len(yte)), "r2_all_inputs": round(full, 3),
            "best_input": best[0], "r2_best_input": round(best[1], 3)}


def main(argv=None):
    ap = argparse.ArgumentParser(prog="omniumi_learn standin",
                                 description="R^2 of the task's masked signal predicted from the "
                                             "w/o model's low-dimensional inputs (ridge on 80 % of "
                                             "the successful demos, scored on the rest).")
    ap.add_argument("--data", required=True, help="an omniumi record dataset (.hdf5)")
    ap.add_argument("--task", required=True, choices=sorted(C.TASK_SIGNAL))
    ap.add_argument("--json", action="store_true", help="print JSON")
    a = ap.parse_args(argv)
    try:
        res = analyse(a.data, a.task)
    except (OSError, KeyError, ValueError) as e:
        print(f"omniumi_learn standin: {e}", file=sys.stderr)
        return 2
    if a.json:
        print(json.dumps(res))
    else:
        print(f"{res['task']}: {res['signal']} from the other inputs: R^2 {res['r2_all_inputs']} "
              f"({res['samples_scored']} samples of {res['demos_scored']} held-out demos); best "
              f"single input {res['best_input']}: R^2 {res['r2_best_input']}")
    return 0
