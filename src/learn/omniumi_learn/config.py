"""Training configurations: architecture, observation mask, seed and budget of one model.

A config is a flat JSON object. The study's "with X" and "w/o X" models of a task come from
`preset(task, variant)` and differ in `mask` alone (tests/learn/test_config.py checks that).
"""
import json
import math

# The spec's low-dimensional observation keys (docs/policy_spec.md) and their widths per step,
# in the order they are concatenated into the model's input.
LOWDIM_KEYS = (
    ("tcp_pos", 3),
    ("tcp_rot6d", 6),
    ("gripper_width", 1),
    ("gripper_command", 1),
    ("f_int", 1),
    ("f_ext", 6),
    ("tactile_z", 32),
)
LOWDIM_WIDTH = dict(LOWDIM_KEYS)
IMAGE_KEYS = ("depth",)
ACTION_DIM = 13

# The interaction signal of each task: what its "w/o" model does not see (the paper's ablations).
TASK_SIGNAL = {
    "bottle_pick_place": "f_int",
    "whiteboard_erase": "f_ext",
    "nested_cup_release": "tactile_z",
}

DEFAULTS = {
    "task": "",
    "obs_horizon": 2,  # UMI's
    "pred_horizon": 16,  # rows per predicted chunk
    "exec_steps": 8,  # rows executed before the next inference (receding horizon)
    "lowdim_keys": [k for k, _ in LOWDIM_KEYS],
    "mask": [],  # observation keys removed (the ablation)
    "image": "depth",  # "depth" or "" (none)
    "image_downsample": 5,  # block mean: 240 x 320 depth -> 48 x 64
    "image_max_m": 1.5,  # depth clipped to [0, max] before scaling to [-1, 1]
    "image_channels": [16, 32, 64, 64],  # CNN, stride 2 each
    "image_feature": 64,
    "down_dims": [32, 64, 128],  # 1-D U-Net widths (1.69 M parameters with the CNN)
    "diffusion_step_embed": 64,
    "kernel_size": 5,
    "n_groups": 8,
    "train_timesteps": 100,  # DDPM, squared-cosine schedule
    "inference_steps": 16,  # DDIM, eta = 0
    "prediction": "sample",  # what the U-Net predicts: "sample" (x0) or "epsilon" (the noise)
    "batch_size": 64,
    "steps": 4000,  # optimiser steps (the budget: ~15 min on 2 cores)
    "lr": 1e-3,
    "weight_decay": 1e-6,
    "warmup_steps": 200,
    "ema_max_decay": 0.999,
    "seed": 0,
    "log_every": 50,
    "save_every": 1000,
}

# A model small enough for the smoke test and the unit tests (seconds, not minutes).
TINY = {
    "image_channels": [4, 8],
    "image_feature": 8,
    "down_dims": [16, 32],
    "diffusion_step_embed": 16,
    "n_groups": 4,
    "batch_size": 16,
    "steps": 40,
    "warmup_steps": 5,
    "log_every": 10,
    "save_every": 20,
    "inference_steps": 4,
    "lr": 1e-3,
}


class ConfigError(ValueError):
    """A config that cannot be trained: the message names the key."""


def validate(cfg):
    unknown = sorted(set(cfg) - set(DEFAULTS))
    if unknown:
        raise ConfigError(f"unknown config key '{unknown[0]}' (known: {', '.join(DEFAULTS)})")
    for k, v in DEFAULTS.items():
        if k not in cfg:
            raise ConfigError(f"config lacks '{k}'")
        x = cfg[k]
        if isinstance(v, float):
            ok = isinstance(x, (int, float)) and not isinstance(x, bool)
        elif isinstance(v, int):
            ok = isinstance(x, int) and not isinstance(x, bool)
        elif isinstance(v, list):
            item = str if k in ("lowdim_keys", "mask") else int
            ok = isinstance(x, list) and all(isinstance(i, item) and not isinstance(i, bool)
                                             for i in x)
        else:
            ok = isinstance(x, type(v))
        if not ok:
            raise ConfigError(f"config '{k}': expected {type(v).__name__} like {v!r}, got {x!r}")
        if isinstance(v, float) and not math.isfinite(x):
            raise ConfigError(f"config '{k}': must be finite, got {x!r}")
    for k in cfg["lowdim_keys"] + cfg["mask"]:
        if k not in LOWDIM_WIDTH and k not in IMAGE_KEYS:
            raise ConfigError(f"config: unknown observation key '{k}'")
    if cfg["prediction"] not in ("epsilon", "sample"):
        raise ConfigError(f"config 'prediction': expected 'epsilon' or 'sample', got "
                          f"{cfg['prediction']!r}")
    if cfg["image"] not in ("",) + IMAGE_KEYS:
        raise ConfigError(f"config 'image': expected '' or one of {IMAGE_KEYS}, got {cfg['image']!r}")
    positive = ("obs_horizon", "pred_horizon", "exec_steps", "image_downsample", "image_feature",
                "diffusion_step_embed", "kernel_size", "n_groups", "train_timesteps",
                "inference_steps", "batch_size", "steps", "log_every", "save_every")
    for k in positive:
        if cfg[k] < 1:
            raise ConfigError(f"config '{k}': must be at least 1, got {cfg[k]}")
    if cfg["exec_steps"] > cfg["pred_horizon"]:
        raise ConfigError("config 'exec_steps' must not exceed 'pred_horizon'")
    if cfg["inference_steps"] > cfg["train_timesteps"]:
        raise ConfigError("config 'inference_steps' must not exceed 'train_timesteps'")
    if cfg["pred_horizon"] % (2 ** (len(cfg["down_dims"]) - 1)):
        raise ConfigError("config 'pred_horizon' must be divisible by 2^(len(down_dims) - 1)")
    for k in ("down_dims", "image_channels"):
        if not cfg[k] or any(c < 1 or c % cfg["n_groups"] for c in cfg[k]):
            raise ConfigError(f"config '{k}': positive multiples of n_groups "
                              f"({cfg['n_groups']}) expected, got {cfg[k]}")
    if not 0.0 <= cfg["ema_max_decay"] < 1.0:
        raise ConfigError("config 'ema_max_decay' must be in [0, 1)")
    if not cfg["lr"] > 0.0:
        raise ConfigError("config 'lr' must be positive")
    return cfg


def preset(task, variant, tiny=False, **overrides):
    """The study's config of `task` with its interaction signal ("with") or without it
    ("without"); `tiny` for tests. Everything but `mask` is the same for both variants."""
    if task not in TASK_SIGNAL:
        raise ConfigError(f"unknown task '{task}' (known: {', '.join(TASK_SIGNAL)})")
    if variant not in ("with", "without"):
        raise ConfigError(f"variant '{variant}': expected 'with' or 'without'")
    cfg = json.loads(json.dumps(DEFAULTS))
    cfg["task"] = task
    if tiny:
        cfg.update(TINY)
    cfg.update(overrides)
    cfg["mask"] = [TASK_SIGNAL[task]] if variant == "without" else []
    return validate(cfg)


def lowdim_keys(cfg):
    """The low-dimensional keys the model reads: the config's, less the mask."""
    return [k for k in cfg["lowdim_keys"] if k not in cfg["mask"]]


def image_key(cfg):
    return cfg["image"] if cfg["image"] and cfg["image"] not in cfg["mask"] else ""


def load(path):
    try:
        with open(path) as f:
            cfg = json.load(f)
    except OSError as e:
        raise ConfigError(f"{path}: {e.strerror}") from None
    except json.JSONDecodeError as e:
        raise ConfigError(f"{path}: not JSON ({e})") from None
    if not isinstance(cfg, dict):
        raise ConfigError(f"{path}: expected a JSON object")
    merged = json.loads(json.dumps(DEFAULTS))
    merged.update(cfg)
    try:
        return validate(merged)
    except ConfigError as e:
        raise ConfigError(f"{path}: {e}") from None


def dumps(cfg):
    return json.dumps(cfg, indent=1, sort_keys=True) + "\n"
