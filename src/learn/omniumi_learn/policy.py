"""A trained checkpoint as a policy: observations of the spec ([obs_horizon, ...] arrays, as the
twin sends them and omniumi.Env returns them) -> an action chunk [exec_steps, 13]."""
import json
import os

import numpy as np
import torch

from . import config as C
from .data import SPEC_VERSION, Normalizer, downsample_depth, lowdim_vector
from .model import DiffusionPolicy

# The spec's limits on an action row (docs/policy_spec.md): predictions are clipped to them.
MAX_FORCE_N = 100.0
MAX_WIDTH_M = 0.1


class CheckpointError(ValueError):
    pass


class Checkpoint:
    """The model of a checkpoint directory, loaded once and shared by every episode."""

    def __init__(self, path, threads=1, frozen=True):
        self.path = path
        need = ("config.json", "normalizer.json", "meta.json", "weights.pt")
        for n in need:
            if not os.path.isfile(os.path.join(path, n)):
                raise CheckpointError(f"{path}: not a checkpoint (no {n}; train one with "
                                      "scripts/learn train)")
        try:
            self.cfg = C.load(os.path.join(path, "config.json"))
            with open(os.path.join(path, "normalizer.json")) as f:
                self.norm = Normalizer(json.load(f))
            with open(os.path.join(path, "meta.json")) as f:
                self.meta = json.load(f)
        except (ValueError, KeyError, TypeError) as e:
            raise CheckpointError(f"{path}: {e}") from None
        if self.meta.get("omniumi_spec_version") != SPEC_VERSION:
            raise CheckpointError(f"{path}: trained on spec version "
                                  f"{self.meta.get('omniumi_spec_version')}, this twin speaks "
                                  f"{SPEC_VERSION}")
        self.task = self.meta.get("task", self.cfg["task"])
        self.keys = C.lowdim_keys(self.cfg)
        self.image = C.image_key(self.cfg)
        torch.set_num_threads(threads)
        self.model = DiffusionPolicy(self.cfg, tuple(self.meta["image_hw"]))
        try:
            state = torch.load(os.path.join(path, "weights.pt"))
            self.model.load_state_dict({k: v.float() for k, v in state.items()})
        except Exception as e:  # torch.load raises pickle, zip and runtime errors alike
            raise CheckpointError(f"{path}/weights.pt: cannot load ({type(e).__name__}: "
                                  f"{str(e).splitlines()[0] if str(e) else ''})") from None
        self.model.eval()
        if frozen:
            self.model.freeze_for_inference()

    def needs(self):
        """Spec options an episode must have on for this model (e.g. depth=1, tactile_z=1)."""
        out = {}
        if self.image:
            out[self.image] = 1
        if "tactile_z" in self.keys:
            out["tactile_z"] = 1
        return out

    def check_episode(self, task, spec):
        if task != self.task:
            raise CheckpointError(f"checkpoint {self.path} was trained on {self.task}, "
                                  f"the episode is {task}")
        h = int(spec.get("horizon", 1))
        if h < 1:
            raise CheckpointError(f"obs_horizon {h}")
        for k, v in self.needs().items():
            if int(spec.get(k, 0)) != v:
                raise CheckpointError(f"checkpoint {self.path} reads '{k}': run with "
                                      f"--param {k}=1")

    def act(self, obs, generator):
        """obs: spec arrays [H, ...] (H >= 1: the last obs_horizon are used, the first repeated
        if fewer) -> chunk [exec_steps, 13] float64."""
        To = self.cfg["obs_horizon"]
        pick = lambda a: np.asarray(a)[np.maximum(np.arange(len(a) - To, len(a)), 0)]  # noqa
        missing = [k for k in self.keys + ([self.image] if self.image else []) if k not in obs]
        if missing:
            raise CheckpointError(f"the observation lacks '{missing[0]}' "
                                  f"(this model reads {', '.join(self.keys)})")
        low = lowdim_vector({k: pick(obs[k]) for k in self.keys}, self.keys) if self.keys else \
            np.zeros((To, 0), np.float32)
        if not np.isfinite(low).all():
            bad = [k for k in self.keys if not np.isfinite(np.asarray(obs[k], float)).all()]
            raise CheckpointError(f"observation '{bad[0] if bad else '?'}' is not finite")
        low_t = torch.from_numpy(self.norm.encode("lowdim", low))[None]
        img_t = None
        if self.image:
            im = downsample_depth(pick(obs[self.image]), self.cfg["image_downsample"])
            im = np.nan_to_num(im, nan=0.0, posinf=0.0, neginf=0.0)
            img_t = torch.from_numpy(self.norm.image(im))[None]
        with torch.inference_mode():
            x = self.model.sample(low_t, img_t, generator)[0].numpy()
        chunk = self.norm.decode("action", x)[: self.cfg["exec_steps"]]
        f = chunk[:, 9:12]
        n = np.linalg.norm(f, axis=1, keepdims=True)
        chunk[:, 9:12] = np.where(n > MAX_FORCE_N, f * (MAX_FORCE_N / np.maximum(n, 1e-12)), f)
        chunk[:, 12] = np.clip(chunk[:, 12], 0.0, MAX_WIDTH_M)
        return chunk


class LearnedPolicy:
    """One episode of a checkpoint: reset(seed), then act(obs) per chunk. The DDIM start noise
    of chunk k comes from (seed, k): the same episode gives the same actions."""

    def __init__(self, checkpoint):
        self.ckpt = checkpoint if isinstance(checkpoint, Checkpoint) else Checkpoint(checkpoint)
        self.gen = torch.Generator()
        self.reset(0)

    def reset(self, seed):
        self.seed = int(seed) & ((1 << 62) - 1)
        self.calls = 0

    def act(self, obs, context=None):
        self.gen.manual_seed((self.seed * 1_000_003 + self.calls) & ((1 << 63) - 1))
        self.calls += 1
        return self.ckpt.act(obs, self.gen)
