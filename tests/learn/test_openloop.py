"""The open-loop comparison (src/learn/omniumi_learn/openloop.py): a model that returns the
recorded chunk scores 0, one that is off by a known amount scores that amount, per group."""
import numpy as np
import torch

from omniumi_learn import config as C
from omniumi_learn.__main__ import main
from omniumi_learn.openloop import evaluate


class Identity:
    def encode(self, key, x):
        return np.asarray(x, np.float32)

    def decode(self, key, y):
        return np.asarray(y, np.float64)

    def image(self, x):
        return np.asarray(x, np.float32)


class Demos:
    """Two demos of 30 steps; the observation carries the sample's index, the actions a ramp."""

    def __init__(self):
        n = 60
        self.lowdim = np.arange(n, dtype=np.float32)[:, None]
        self.image = None
        t = np.arange(n, dtype=np.float64)
        self.actions = np.stack([t * 0.001 * (c + 1) for c in range(C.ACTION_DIM)], axis=1)
        self.first = np.repeat([0, 30], 30)
        self.last = np.repeat([29, 59], 30)
        self.demos = 2

    def __len__(self):
        return 60

    def windows(self, idx, obs_horizon, pred_horizon):
        idx = np.asarray(idx, np.int64)
        o = np.maximum(idx[:, None] + np.arange(-obs_horizon + 1, 1)[None, :],
                       self.first[idx][:, None])
        a = np.minimum(idx[:, None] + np.arange(pred_horizon)[None, :], self.last[idx][:, None])
        return o, a


class Model:
    """Returns the recorded chunk of the sample its observation names, plus an offset."""

    def __init__(self, demos, offset):
        self.demos, self.offset = demos, offset

    def sample(self, low, img, g):
        idx = low[:, -1, 0].numpy().astype(np.int64)
        _, a = self.demos.windows(idx, 2, 16)
        return torch.from_numpy(self.demos.actions[a] + self.offset)


class Ck:
    def __init__(self, model):
        self.cfg = {"obs_horizon": 2, "pred_horizon": 16}
        self.norm = Identity()
        self.model = model


def test_the_recorded_chunk_scores_zero_and_an_offset_scores_the_offset():
    d = Demos()
    r = evaluate(Ck(Model(d, 0.0)), d, samples=40, batch=7)
    assert r["samples"] == 40 and r["demos"] == 2
    for g in ("position mm", "z mm", "force N", "width mm"):
        assert r[g]["mean"] == 0.0 and r[g]["p90"] == 0.0, (g, r[g])
    off = np.zeros(C.ACTION_DIM)
    off[2] = 0.004  # 4 mm in z
    off[9:12] = [3.0, 0.0, 4.0]  # 5 N
    r = evaluate(Ck(Model(d, off)), d, samples=40)
    assert abs(r["position mm"]["mean"] - 4.0) < 1e-6 and abs(r["z mm"]["mean"] - 4.0) < 1e-6
    assert abs(r["force N"]["mean"] - 5.0) < 1e-6 and r["width mm"]["mean"] == 0.0


def test_bad_arguments_are_one_line_errors(tmp_path, capsys):
    assert main(["openloop", "--checkpoint", str(tmp_path), "--data", "x.hdf5"]) == 2
    err = capsys.readouterr().err.strip()
    assert "not a checkpoint" in err and len(err.splitlines()) == 1, err
    assert main(["openloop", "--checkpoint", str(tmp_path), "--data", "x", "--samples",
                 "0"]) == 2
