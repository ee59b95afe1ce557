"""scripts/learn (python3 -m omniumi_learn): train, config, bench."""
import sys


def config_main(argv):
    import argparse

    from . import config as C

    ap = argparse.ArgumentParser(prog="omniumi_learn config",
                                 description="Print the study's config of a task and variant "
                                             "(JSON; edit it and pass it to train --config).")
    ap.add_argument("--task", required=True, choices=sorted(C.TASK_SIGNAL))
    ap.add_argument("--variant", choices=["with", "without"], default="with")
    ap.add_argument("--tiny", action="store_true", help="the tiny test model")
    a = ap.parse_args(argv)
    sys.stdout.write(C.dumps(C.preset(a.task, a.variant, tiny=a.tiny)))
    return 0


def bench_main(argv):
    import argparse
    import time

    import numpy as np

    from .policy import Checkpoint, CheckpointError, LearnedPolicy

    ap = argparse.ArgumentParser(prog="omniumi_learn bench",
                                 description="Inference time per action chunk of a checkpoint "
                                             "(DDIM sampling plus the observation encoding) on "
                                             "synthetic observations of the spec's shapes.")
    ap.add_argument("--checkpoint", required=True)
    ap.add_argument("--threads", type=int, default=1, help="torch threads (default 1: one core)")
    ap.add_argument("--chunks", type=int, default=50)
    ap.add_argument("--eager", action="store_true",
                    help="run the U-Net as Python modules, not the frozen graph serving uses")
    a = ap.parse_args(argv)
    if a.threads < 1 or a.chunks < 1:
        print("omniumi_learn bench: --threads and --chunks must be at least 1", file=sys.stderr)
        return 2
    try:
        ck = Checkpoint(a.checkpoint, threads=a.threads, frozen=not a.eager)
    except CheckpointError as e:
        print(f"omniumi_learn bench: {e}", file=sys.stderr)
        return 2
    rng = np.random.default_rng(0)
    h = ck.cfg["obs_horizon"]
    obs = {"tcp_pos": rng.normal(0, 0.01, (h, 3)), "tcp_rot6d": np.tile([1, 0, 0, 0, 1, 0], (h, 1)),
           "gripper_width": np.full((h, 1), 0.05), "gripper_command": np.full((h, 1), 0.05),
           "f_int": rng.normal(5, 1, (h, 1)), "f_ext": rng.normal(0, 1, (h, 6)),
           "tactile_z": rng.normal(0, 1, (h, 2, 16)).astype(np.float32),
           "depth": rng.uniform(0.2, 0.6, (h, 240, 320)).astype(np.float32)}
    pol = LearnedPolicy(ck)
    pol.reset(0)
    for _ in range(3):
        pol.act(obs)
    times = []
    for _ in range(a.chunks):
        t0 = time.perf_counter()
        pol.act(obs)
        times.append(time.perf_counter() - t0)
    t = np.array(times) * 1e3
    print(f"bench: {a.checkpoint}: {ck.meta['parameters']} parameters, "
          f"{ck.cfg['inference_steps']} DDIM steps, {'eager' if a.eager else 'frozen graph'}, "
          f"{a.threads} thread(s): "
          f"median {np.median(t):.1f} ms per chunk (p90 {np.percentile(t, 90):.1f} ms, "
          f"{a.chunks} chunks)")
    return 0


def resolution_main(argv):
    """The measured cost behind the image size: training speed and inference time of the study's
    model at several depth downsampling factors, on synthetic inputs (the cost, not the accuracy)."""
    import argparse
    import time

    import numpy as np
    import torch

    from . import config as C
    from .model import DiffusionPolicy, parameter_count

    ap = argparse.ArgumentParser(prog="omniumi_learn resolution",
                                 description="Training samples/s (batch 64, --train-threads) and "
                                             "DDIM inference ms per chunk (1 thread) of the study's "
                                             "model for each depth downsampling factor of the "
                                             "240 x 320 frame.")
    ap.add_argument("--factors", default="10,8,5,4,2", help="comma-separated factors")
    ap.add_argument("--task", default="nested_cup_release", choices=sorted(C.TASK_SIGNAL))
    ap.add_argument("--train-threads", type=int, default=2)
    ap.add_argument("--steps", type=int, default=10, help="timed optimiser steps per factor")
    ap.add_argument("--chunks", type=int, default=10, help="timed inferences per factor")
    a = ap.parse_args(argv)
    try:
        factors = [int(x) for x in a.factors.split(",")]
    except ValueError:
        print(f"omniumi_learn resolution: --factors {a.factors}: expected integers like 10,5,2",
              file=sys.stderr)
        return 2
    bad = [f for f in factors if f < 1 or 240 % f or 320 % f]
    if bad or a.steps < 1 or a.chunks < 1 or a.train_threads < 1:
        print(f"omniumi_learn resolution: factors must divide 240 and 320 ({bad}), --steps, "
              "--chunks and --train-threads at least 1", file=sys.stderr)
        return 2
    print("| depth factor | image | parameters | train samples/s | inference ms/chunk |")
    print("| --- | --- | --- | --- | --- |")
    for f in factors:
        cfg = C.preset(a.task, "with")
        cfg["image_downsample"] = f
        hw = (240 // f, 320 // f)
        torch.manual_seed(0)
        model = DiffusionPolicy(cfg, hw)
        opt = torch.optim.AdamW(model.parameters(), lr=cfg["lr"])
        g = torch.Generator().manual_seed(0)
        b, to = cfg["batch_size"], cfg["obs_horizon"]
        low = torch.randn(b, to, model.lowdim, generator=g)
        img = torch.rand(b, to, *hw, generator=g) * 2 - 1
        act = torch.rand(b, cfg["pred_horizon"], C.ACTION_DIM, generator=g) * 2 - 1
        torch.set_num_threads(a.train_threads)
        times = []
        for i in range(a.steps + 2):
            t0 = time.perf_counter()
            loss = model.loss(low, img, act, g)
            opt.zero_grad()
            loss.backward()
            opt.step()
            if i >= 2:
                times.append(time.perf_counter() - t0)
        sps = b / float(np.median(times))
        torch.set_num_threads(1)
        model.eval()
        inf = []
        for i in range(a.chunks + 2):
            t0 = time.perf_counter()
            model.sample(low[:1], img[:1], g)
            if i >= 2:
                inf.append(time.perf_counter() - t0)
        print(f"| {f} | {hw[1]} x {hw[0]} | {parameter_count(model):,} | {sps:.0f} | "
              f"{np.median(inf) * 1e3:.1f} |", flush=True)
    return 0


COMMANDS = {
    "train": ("train one model into a checkpoint directory", None),
    "config": ("print the study's config of a task (JSON)", config_main),
    "bench": ("inference time per chunk of a checkpoint", bench_main),
    "resolution": ("training and inference cost of the model per depth resolution",
                   resolution_main),
    "standin": ("how much of the masked signal the w/o model's inputs still carry", None),
    "openloop": ("a checkpoint's chunks against recorded demonstrations, open loop", None),
    "study": ("record, train and evaluate the 3 tasks x with/without models", None),
}


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if not argv or argv[0] in ("-h", "--help"):
        print("usage: scripts/learn COMMAND [--help]\n\ncommands:")
        for k, (h, _) in COMMANDS.items():
            print(f"  {k:8s} {h}")
        return 0 if argv else 2
    cmd, rest = argv[0], argv[1:]
    if cmd not in COMMANDS:
        print(f"scripts/learn: unknown command '{cmd}' (known: {', '.join(COMMANDS)})",
              file=sys.stderr)
        return 2
    if cmd == "train":
        from .train import main as train_main

        return train_main(rest)
    if cmd == "standin":
        from .standin import main as standin_main

        return standin_main(rest)
    if cmd == "openloop":
        from .openloop import main as openloop_main

        return openloop_main(rest)
    if cmd == "study":
        from .study import main as study_main

        return study_main(rest)
    return COMMANDS[cmd][1](rest)


if __name__ == "__main__":
    sys.exit(main())
