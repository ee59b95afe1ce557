"""Demonstrations from `omniumi record` (robomimic HDF5, docs/datasets.md) as training windows.

A sample at step t of a demo is the observation window (t - obs_horizon + 1 .. t, the first
observation repeated before the start, as the twin does at an episode's start) and the action
chunk t .. t + pred_horizon - 1 (the last action repeated past the end: the demonstrator holds
its final command). Only successful demos are used.
"""
import hashlib
import json

import numpy as np

from . import config as C

SPEC_VERSION = 1  # docs/policy_spec.md


class DataError(ValueError):
    """A dataset that cannot be trained on: the message names the file and what is wrong."""


def file_sha256(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def downsample_depth(depth, factor):
    """[..., H, W] depth (m, 0 = invalid) -> [..., H/f, W/f]: the mean of the valid pixels of each
    f x f block, 0 where a block has none. H and W must be multiples of f."""
    depth = np.asarray(depth, dtype=np.float32)
    if factor == 1:
        return depth.copy()
    *lead, h, w = depth.shape
    if h % factor or w % factor:
        raise DataError(f"depth image {h} x {w} is not divisible by image_downsample {factor}")
    blocks = depth.reshape(*lead, h // factor, factor, w // factor, factor)
    valid = blocks > 0
    count = valid.sum(axis=(-3, -1))
    total = np.where(valid, blocks, 0).sum(axis=(-3, -1), dtype=np.float64)
    out = np.zeros(count.shape, dtype=np.float32)
    np.divide(total, count, out=out, where=count > 0, casting="unsafe")
    return out


def lowdim_vector(obs, keys):
    """Concatenate the low-dimensional keys of observation arrays [T, ...] into [T, D] float32."""
    cols = []
    for k in keys:
        a = np.asarray(obs[k])
        cols.append(a.reshape(a.shape[0], -1).astype(np.float32))
        if cols[-1].shape[1] != C.LOWDIM_WIDTH[k]:
            raise DataError(f"observation '{k}' has {cols[-1].shape[1]} values per step, "
                            f"expected {C.LOWDIM_WIDTH[k]}")
    return np.concatenate(cols, axis=1) if cols else np.zeros((0, 0), np.float32)


class Normalizer:
    """Per-channel affine maps of [min, max] on the training set to [-1, 1] (diffusion policy's
    choice). A channel that spans less than MIN_SPAN (m, N, N.m or rotation-matrix units) is
    mapped as if it spanned MIN_SPAN around its middle, so that a constant action channel decodes
    to within MIN_SPAN / 2 of its constant. Stored as JSON with the checkpoint."""

    MIN_SPAN = 1e-3

    def __init__(self, stats):
        self.stats = stats
        self._arr = {k: (np.asarray(v["offset"], np.float32), np.asarray(v["scale"], np.float32))
                     for k, v in stats.items() if k != "image"}

    @staticmethod
    def fit(lowdim, actions, cfg):
        def minmax(x):
            lo = x.min(axis=0).astype(np.float64)
            hi = x.max(axis=0).astype(np.float64)
            scale = 2.0 / np.maximum(hi - lo, Normalizer.MIN_SPAN)
            offset = (hi + lo) / 2.0
            return {"offset": offset.tolist(), "scale": scale.tolist()}

        stats = {"action": minmax(actions),
                 "image": {"max_m": cfg["image_max_m"]}}
        stats["lowdim"] = minmax(lowdim) if lowdim.shape[1] else {"offset": [], "scale": []}
        return Normalizer(stats)

    def encode(self, key, x):
        offset, scale = self._arr[key]
        return ((np.asarray(x, np.float32) - offset) * scale).astype(np.float32)

    def decode(self, key, y):
        offset, scale = self._arr[key]
        return np.asarray(y, np.float64) / scale.astype(np.float64) + offset.astype(np.float64)

    def image(self, depth_m):
        m = float(self.stats["image"]["max_m"])
        return (np.clip(depth_m, 0.0, m) / m * 2.0 - 1.0).astype(np.float32)

    def dumps(self):
        return json.dumps(self.stats, indent=1, sort_keys=True) + "\n"


class Demos:
    """The successful demos of a dataset, in arrays: lowdim [N, D], image [N, h, w] (m) or None,
    actions [N, 13], and per sample the first and last index of its demo."""

    def __init__(self, path, cfg):
        import h5py  # deferred: serving needs no h5py

        self.path = path
        keys = C.lowdim_keys(cfg)
        image = C.image_key(cfg)
        try:
            f = h5py.File(path, "r")
        except OSError as e:
            raise DataError(f"{path}: cannot open as HDF5 ({e})") from None
        with f:
            if "data" not in f:
                raise DataError(f"{path}: no 'data' group (not an omniumi record dataset)")
            data = f["data"]
            version = int(data.attrs.get("omniumi_spec_version", -1))
            if version != SPEC_VERSION:
                raise DataError(f"{path}: observation spec version {version}, this learner reads "
                                f"{SPEC_VERSION}")
            try:
                env = json.loads(data.attrs["env_args"])
                self.task = env["env_name"]
            except (KeyError, ValueError, TypeError):
                raise DataError(f"{path}: data attrs lack a readable 'env_args'") from None
            if cfg["task"] and self.task != cfg["task"]:
                raise DataError(f"{path}: demonstrations of '{self.task}', the config trains "
                                f"'{cfg['task']}'")
            stored = int(data.attrs.get("depth_downsample", 1))  # record --depth-downsample
            factor = cfg["image_downsample"]
            if image and factor % stored:
                raise DataError(f"{path}: depth recorded at 1/{stored} resolution, the config "
                                f"reads 1/{factor} (image_downsample must be a multiple of "
                                f"{stored})")
            self.stored_downsample = stored
            names = sorted((n for n in data if n.startswith("demo_")),
                           key=lambda n: int(n[5:]) if n[5:].isdigit() else -1)
            if not names:
                raise DataError(f"{path}: no demos")
            low, img, act, first, last = [], [], [], [], []
            self.seeds, self.skipped, n = [], 0, 0
            for name in names:
                demo = data[name]
                if int(demo.attrs.get("success", 0)) != 1:
                    self.skipped += 1
                    continue
                obs = demo["obs"]
                missing = [k for k in keys + ([image] if image else []) if k not in obs]
                if missing:
                    raise DataError(f"{path}: {name}/obs lacks '{missing[0]}' (record it: "
                                    "omniumi record without --no-depth)")
                a = np.asarray(demo["actions"], dtype=np.float64)
                t = a.shape[0]
                if a.ndim != 2 or a.shape[1] != C.ACTION_DIM or t == 0:
                    raise DataError(f"{path}: {name}/actions has shape {a.shape}, expected "
                                    f"[T, {C.ACTION_DIM}]")
                if not np.isfinite(a).all():
                    raise DataError(f"{path}: {name}/actions holds non-finite values")
                lv = lowdim_vector({k: obs[k][()] for k in keys}, keys) if keys else \
                    np.zeros((t, 0), np.float32)
                if lv.shape[0] != t:
                    raise DataError(f"{path}: {name}/obs has {lv.shape[0]} steps, actions {t}")
                if not np.isfinite(lv).all():
                    raise DataError(f"{path}: {name}/obs holds non-finite values")
                if image:
                    im = downsample_depth(obs[image][()], factor // stored)
                    if im.shape[0] != t:
                        raise DataError(f"{path}: {name}/obs/{image} has {im.shape[0]} steps, "
                                        f"actions {t}")
                    img.append(np.nan_to_num(im, nan=0.0, posinf=0.0, neginf=0.0))
                low.append(lv)
                act.append(a.astype(np.float32))
                first.append(np.full(t, n, np.int64))
                last.append(np.full(t, n + t - 1, np.int64))
                self.seeds.append(int(demo.attrs.get("seed", -1)))
                n += t
        if n == 0:
            raise DataError(f"{path}: none of its {len(names)} demos succeeded")
        self.lowdim = np.concatenate(low)
        self.image = np.concatenate(img) if image else None
        self.actions = np.concatenate(act)
        self.first = np.concatenate(first)
        self.last = np.concatenate(last)
        self.demos = len(self.seeds)

    def __len__(self):
        return self.actions.shape[0]

    def windows(self, idx, obs_horizon, pred_horizon):
        """Indices of the observation windows [B, To] and action chunks [B, Tp] of samples idx."""
        idx = np.asarray(idx, np.int64)
        o = idx[:, None] + np.arange(-obs_horizon + 1, 1)[None, :]
        o = np.maximum(o, self.first[idx][:, None])
        a = idx[:, None] + np.arange(pred_horizon)[None, :]
        a = np.minimum(a, self.last[idx][:, None])
        return o, a
