"""Training one diffusion policy from one dataset and one config into a checkpoint directory.

Checkpoint directory (written file by file through a temporary and a rename):
  config.json      the config (architecture, mask, seed, budget)
  normalizer.json  per-channel maps fitted on the training set
  meta.json        spec version, dataset sha256, demos, samples, image size, parameter count
  weights.pt       the EMA weights, float16 (what serving loads)
  state.pt         float32 model, EMA, optimiser and step (what --resume loads; not needed to serve)
  loss.csv, loss.png  the training curve
  timing.json      wall time and speed (the one file that differs between identical runs)
Same seed, dataset and thread count give the same bytes in every file but timing.json.
"""
import csv
import io
import json
import math
import os
import sys
import time

import numpy as np
import torch

from . import config as C
from .data import SPEC_VERSION, Demos, Normalizer, file_sha256
from .model import DiffusionPolicy, parameter_count


def write_atomic(path, data):
    tmp = f"{path}.tmp-{os.getpid()}"
    with open(tmp, "wb") as f:
        f.write(data.encode() if isinstance(data, str) else data)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def canonical(obj):
    """A copy with every tensor in storage of its own and every string interned, so that equal
    states pickle to equal bytes whether they were computed or loaded (pickle memoises by
    object identity)."""
    if torch.is_tensor(obj):
        return obj.detach().clone()
    if isinstance(obj, str):
        return sys.intern(obj)
    if isinstance(obj, dict):
        return {canonical(k): canonical(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return type(obj)(canonical(v) for v in obj)
    return obj


def torch_bytes(obj):
    buf = io.BytesIO()
    torch.save(canonical(obj), buf)
    return buf.getvalue()


def set_determinism(threads):
    torch.set_num_threads(threads)
    torch.use_deterministic_algorithms(True)


def lr_at(cfg, step):
    """Linear warm-up, then cosine decay to 0 over the budget (diffusion policy's schedule)."""
    w = cfg["warmup_steps"]
    if step < w:
        return cfg["lr"] * (step + 1) / w
    p = (step - w) / max(1, cfg["steps"] - w)
    return cfg["lr"] * 0.5 * (1.0 + math.cos(math.pi * min(1.0, p)))


def ema_decay(cfg, step):
    """Warm-up of the EMA (diffusion policy's EMAModel: power 2/3), capped at ema_max_decay."""
    return min(cfg["ema_max_decay"], 1.0 - (1.0 + step) ** (-2.0 / 3.0))


class Batches:
    """Sample indices of step k: a permutation per epoch drawn from (seed, epoch), so that a
    resumed run sees the batches an uninterrupted one would."""

    def __init__(self, n, batch, seed):
        self.n, self.batch, self.seed = n, batch, seed
        self.per_epoch = max(1, n // batch)
        self._epoch, self._perm = -1, None

    def __call__(self, step):
        epoch, k = divmod(step, self.per_epoch)
        if epoch != self._epoch:
            rng = np.random.default_rng([self.seed, epoch])
            self._perm = rng.permutation(self.n)
            self._epoch = epoch
        idx = self._perm[k * self.batch:(k + 1) * self.batch]
        if idx.shape[0] < self.batch:  # fewer samples than a batch: draw with replacement
            rng = np.random.default_rng([self.seed, epoch, k])
            idx = rng.integers(0, self.n, self.batch)
        return idx


def make_batch(demos, norm, cfg, idx):
    o, a = demos.windows(idx, cfg["obs_horizon"], cfg["pred_horizon"])
    low = torch.from_numpy(norm.encode("lowdim", demos.lowdim[o]))
    img = None
    if demos.image is not None:
        img = torch.from_numpy(norm.image(demos.image[o]))
    act = torch.from_numpy(norm.encode("action", demos.actions[a]))
    return low, img, act


def plot_loss(path, rows, title, ylabel):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    steps = [r[0] for r in rows]
    fig, ax = plt.subplots(figsize=(6, 3.5), dpi=100)
    ax.plot(steps, [r[1] for r in rows], lw=1.2, label="training loss (mean over the interval)")
    ax.set_yscale("log")
    ax.set_xlabel("optimiser step")
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", metadata={"Software": None})
    plt.close(fig)
    write_atomic(path, buf.getvalue())


def train(data_path, cfg, out, threads=2, resume=False, stop_at=None, log=print):
    """Train `cfg` on `data_path` into directory `out`; returns the checkpoint's meta dict.
    stop_at: save and return after that step (a run cut short on purpose; --resume goes on)."""
    set_determinism(threads)
    t_start = time.perf_counter()
    state_path = os.path.join(out, "state.pt")
    if resume:
        if not os.path.exists(state_path):
            raise FileNotFoundError(f"--resume: {out} holds no state.pt to resume from")
        with open(os.path.join(out, "config.json")) as f:
            saved = json.load(f)
        if {k: v for k, v in saved.items() if k != "steps"} != \
                {k: v for k, v in cfg.items() if k != "steps"}:
            raise ValueError(f"--resume: {out}/config.json differs from this config (beyond "
                             "'steps'): train into a fresh directory")
    elif os.path.exists(os.path.join(out, "config.json")):
        raise FileExistsError(f"{out} already holds a checkpoint: pass --resume or a new --out")
    digest = file_sha256(data_path)
    demos = Demos(data_path, cfg)
    low_all = demos.lowdim
    norm = Normalizer.fit(low_all, demos.actions, cfg)
    hw = demos.image.shape[1:] if demos.image is not None else (0, 0)
    torch.manual_seed(cfg["seed"])
    model = DiffusionPolicy(cfg, hw)
    ema = DiffusionPolicy(cfg, hw)
    ema.load_state_dict(model.state_dict())
    ema.requires_grad_(False)
    opt = torch.optim.AdamW(model.parameters(), lr=cfg["lr"], weight_decay=cfg["weight_decay"])
    step, rows = 0, []
    if resume:
        st = torch.load(state_path)
        if st["dataset_sha256"] != digest:
            raise ValueError(f"--resume: {out} was trained on another dataset (sha256 "
                             f"{st['dataset_sha256'][:12]}..., this one {digest[:12]}...)")
        model.load_state_dict(st["model"])
        ema.load_state_dict(st["ema"])
        opt.load_state_dict(st["opt"])
        step, rows = st["step"], st["rows"]
        log(f"train: resuming {out} at step {step} of {cfg['steps']}")
    os.makedirs(out, exist_ok=True)
    meta = {
        "omniumi_spec_version": SPEC_VERSION,
        "task": demos.task,
        "dataset": os.path.basename(data_path),
        "dataset_sha256": digest,
        "demos": demos.demos,
        "demos_skipped_unsuccessful": demos.skipped,
        "demo_seeds": [min(demos.seeds), max(demos.seeds)],
        "samples": len(demos),
        "image_hw": list(hw),
        "lowdim_keys": C.lowdim_keys(cfg),
        "image": C.image_key(cfg),
        "parameters": parameter_count(model),
        "torch": torch.__version__,
        "threads": threads,
    }
    write_atomic(os.path.join(out, "config.json"), C.dumps(cfg))
    write_atomic(os.path.join(out, "normalizer.json"), norm.dumps())
    write_atomic(os.path.join(out, "meta.json"), json.dumps(meta, indent=1, sort_keys=True) + "\n")
    log(f"train: {demos.task}, {demos.demos} demos ({demos.skipped} unsuccessful left out), "
        f"{len(demos)} samples, image {hw[0]}x{hw[1]}, mask {cfg['mask'] or 'none'}, "
        f"{meta['parameters']} parameters, {cfg['steps']} steps of {cfg['batch_size']}, "
        f"{threads} threads")

    batches = Batches(len(demos), cfg["batch_size"], cfg["seed"])
    gen = torch.Generator()
    acc, n_acc = 0.0, 0
    t0, s0 = time.perf_counter(), step

    def save():
        write_atomic(os.path.join(out, "weights.pt"),
                     torch_bytes({k: v.half() for k, v in ema.state_dict().items()}))
        write_atomic(state_path, torch_bytes({
            "model": model.state_dict(), "ema": ema.state_dict(), "opt": opt.state_dict(),
            "step": step, "rows": rows, "dataset_sha256": digest}))
        text = io.StringIO()
        w = csv.writer(text, lineterminator="\n")
        w.writerow(["step", "loss"])
        w.writerows([[s, f"{v:.6g}"] for s, v in rows])
        write_atomic(os.path.join(out, "loss.csv"), text.getvalue())
        if rows:
            plot_loss(os.path.join(out, "loss.png"), rows,
                      f"{demos.task}, mask {cfg['mask'] or 'none'}: {step} steps",
                      "noise-prediction MSE" if cfg["prediction"] == "epsilon"
                      else "clean-chunk (x0) MSE, normalised")

    model.train()
    end = cfg["steps"] if stop_at is None else min(cfg["steps"], stop_at)
    while step < end:
        for g in opt.param_groups:
            g["lr"] = lr_at(cfg, step)
        low, img, act = make_batch(demos, norm, cfg, batches(step))
        gen.manual_seed(cfg["seed"] * 1_000_003 + step)
        loss = model.loss(low, img, act, gen)
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()
        d = ema_decay(cfg, step)
        with torch.no_grad():
            for pe, pm in zip(ema.parameters(), model.parameters()):
                pe.mul_(d).add_(pm.detach(), alpha=1.0 - d)
        value = float(loss)
        if not math.isfinite(value):
            raise FloatingPointError(f"training loss became {value} at step {step}: lower lr")
        acc += value
        n_acc += 1
        step += 1
        if step % cfg["log_every"] == 0 or step == cfg["steps"]:
            rows.append([step, acc / n_acc])
            dt = time.perf_counter() - t0
            rate = (step - s0) / dt if dt > 0 else 0.0
            eta = (cfg["steps"] - step) / rate if rate > 0 else 0.0
            log(f"train: step {step}/{cfg['steps']} loss {acc / n_acc:.4f} "
                f"{rate * cfg['batch_size']:.0f} samples/s ETA {eta / 60:.1f} min")
            acc, n_acc = 0.0, 0
        if step % cfg["save_every"] == 0 or step == end:
            save()
    if step == s0:  # resumed a finished run: nothing to do, write nothing new but the timing
        log(f"train: {out} already trained {step} steps")
    timing = {"wall_s": round(time.perf_counter() - t_start, 3),
              "steps_this_run": step - s0,
              "samples_per_s": round((step - s0) * cfg["batch_size"] /
                                     max(1e-9, time.perf_counter() - t0), 1)}
    write_atomic(os.path.join(out, "timing.json"), json.dumps(timing, indent=1) + "\n")
    meta["timing"] = timing
    meta["final_loss"] = rows[-1][1] if rows else None
    return meta


def main(argv=None):
    import argparse

    ap = argparse.ArgumentParser(
        prog="omniumi_learn train",
        description="Train one diffusion policy from an omniumi record dataset into a "
                    "checkpoint directory (config, normaliser, EMA weights, loss curve).")
    ap.add_argument("--data", required=True, help="robomimic HDF5 from 'omniumi record'")
    ap.add_argument("--out", required=True, help="checkpoint directory (created)")
    src = ap.add_mutually_exclusive_group(required=True)
    src.add_argument("--config", help="config JSON (keys: python3 -m omniumi_learn config)")
    src.add_argument("--task", choices=sorted(C.TASK_SIGNAL), help="the study's preset of TASK")
    ap.add_argument("--variant", choices=["with", "without"], default="with",
                    help="with the task's interaction signal or without it (the ablation mask)")
    ap.add_argument("--tiny", action="store_true", help="the tiny test model (--task only)")
    ap.add_argument("--steps", type=int, help="override the config's optimiser steps")
    ap.add_argument("--seed", type=int, help="override the config's seed")
    ap.add_argument("--threads", type=int, default=2, help="torch threads (default 2)")
    ap.add_argument("--resume", action="store_true",
                    help="continue the run in --out from its last save (up to --steps)")
    ap.add_argument("--stop-at", type=int, metavar="STEP",
                    help="save and stop after STEP steps (then --resume continues the same run)")
    a = ap.parse_args(argv)
    try:
        if a.config:
            cfg = C.load(a.config)
        else:
            cfg = C.preset(a.task, a.variant, tiny=a.tiny)
        if a.steps is not None:
            cfg["steps"] = a.steps
        if a.seed is not None:
            cfg["seed"] = a.seed
        C.validate(cfg)
        if a.threads < 1:
            raise C.ConfigError(f"--threads {a.threads}: must be at least 1")
        if not os.path.isfile(a.data):
            raise C.ConfigError(f"--data {a.data}: no such file")
        if a.stop_at is not None and a.stop_at < 1:
            raise C.ConfigError(f"--stop-at {a.stop_at}: must be at least 1")
        meta = train(a.data, cfg, a.out, threads=a.threads, resume=a.resume, stop_at=a.stop_at,
                     log=lambda s: print(s, flush=True))
    except (ValueError, OSError) as e:  # ConfigError, DataError, resume mismatches, files
        print(f"omniumi_learn train: {e}", file=sys.stderr)
        return 2
    print(f"train: wrote {a.out} (final loss {meta['final_loss']}, "
          f"{meta['timing']['wall_s']:.1f} s)")
    return 0
