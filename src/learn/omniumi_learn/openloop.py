"""How closely a checkpoint's chunks follow recorded demonstrations, open loop.

For evenly spaced samples of a dataset's successful demos, the model is given the recorded
observation window and samples a chunk (the serving path: DDIM with the config's steps, the
batch through the same network); the chunk's rows are compared with the demonstrator's recorded
actions, per channel group: TCP position (mm, and its z alone), force f (N) and width w_g (mm),
the mean and the 90th percentile over rows. On the demonstrations a model trained on this says
how well it fits; on demonstrations recorded on other seeds, how well that fit carries over.
Closed-loop success is a different thing (errors compound); this separates "did not fit" from
"fitted but drifted".

  python3 -m omniumi_learn openloop --checkpoint DIR --data demos.hdf5 [--samples 256]
"""
import argparse
import json
import sys

import numpy as np

from .data import DataError, Demos
from .policy import Checkpoint, CheckpointError
from .train import make_batch

GROUPS = (("position mm", slice(0, 3), 1000.0), ("z mm", slice(2, 3), 1000.0),
          ("force N", slice(9, 12), 1.0), ("width mm", slice(12, 13), 1000.0))


def evaluate(ck, demos, samples, seed=0, batch=32):
    import torch

    cfg = ck.cfg
    idx = np.unique(np.linspace(0, len(demos) - 1, min(samples, len(demos))).astype(np.int64))
    g = torch.Generator().manual_seed(seed)
    errs = []
    for s in range(0, len(idx), batch):
        part = idx[s:s + batch]
        # The training batch of these samples (train.make_batch): the model's inputs and the
        # recorded chunk, both as training sees them.
        low, img, act = make_batch(demos, ck.norm, cfg, part)
        with torch.no_grad():
            pred = ck.model.sample(low, img, g).numpy()
        errs.append(np.abs(ck.norm.decode("action", pred) - ck.norm.decode("action", act.numpy())))
    e = np.concatenate(errs)  # [B, Tp, 13]
    out = {"samples": int(len(idx)), "demos": int(demos.demos)}
    for name, sl, scale in GROUPS:
        # per row: the Euclidean error of the group (one number for position, force)
        v = np.linalg.norm(e[:, :, sl], axis=2).ravel() * scale
        out[name] = {"mean": round(float(v.mean()), 3),
                     "p90": round(float(np.percentile(v, 90)), 3)}
    return out


def main(argv):
    ap = argparse.ArgumentParser(prog="scripts/learn openloop",
                                 description="A checkpoint's predicted chunks against recorded "
                                             "demonstrations (open loop), per channel group.")
    ap.add_argument("--checkpoint", required=True)
    ap.add_argument("--data", required=True, help="an omniumi record dataset (HDF5)")
    ap.add_argument("--samples", type=int, default=256, help="evenly spaced samples (default 256)")
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--json", action="store_true", help="print JSON instead of a table")
    a = ap.parse_args(argv)
    if a.samples < 1 or a.threads < 1:
        print("scripts/learn openloop: --samples and --threads must be at least 1",
              file=sys.stderr)
        return 2
    try:
        ck = Checkpoint(a.checkpoint, threads=a.threads, frozen=False)
        cfg = dict(ck.cfg)
        if cfg["task"] == "":
            cfg["task"] = ck.task
        demos = Demos(a.data, cfg)
        if ck.image is not None and demos.image is not None and \
                tuple(demos.image.shape[1:]) != tuple(ck.meta["image_hw"]):
            raise DataError(f"{a.data}: images of {demos.image.shape[1:]}, the checkpoint reads "
                            f"{tuple(ck.meta['image_hw'])}")
        r = evaluate(ck, demos, a.samples)
    except (CheckpointError, DataError) as e:
        print(f"scripts/learn openloop: {e}", file=sys.stderr)
        return 2
    r["checkpoint"], r["data"] = a.checkpoint, a.data
    if a.json:
        print(json.dumps(r, indent=1))
        return 0
    print(f"{a.checkpoint} on {a.data}: {r['samples']} samples of {r['demos']} demos, "
          f"every row of each predicted chunk against the recorded action")
    print("| group | mean | p90 |\n| --- | --- | --- |")
    for name, _, _ in GROUPS:
        print(f"| {name} | {r[name]['mean']} | {r[name]['p90']} |")
    return 0
