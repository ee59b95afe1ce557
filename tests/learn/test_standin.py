"""The stand-in measurement (src/learn/omniumi_learn/standin.py) on synthetic datasets: a masked
signal that is a function of the other inputs scores R^2 near 1, an independent one near 0."""
import json

import h5py
import numpy as np
import pytest

from omniumi_learn import config as C
from omniumi_learn.__main__ import main
from omniumi_learn.standin import analyse


def write(path, f_int_of):
    rng = np.random.default_rng(0)
    with h5py.File(path, "w") as f:
        data = f.create_group("data")
        data.attrs["omniumi_spec_version"] = 1
        data.attrs["env_args"] = json.dumps({"env_name": "bottle_pick_place"})
        for i in range(10):
            d = data.create_group(f"demo_{i}")
            d.attrs["success"] = 1
            t = 400
            obs = {k: rng.normal(0, 1, (t, w)) for k, w in C.LOWDIM_KEYS}
            obs["tactile_z"] = obs["tactile_z"].reshape(t, 2, 16)
            cmd, width = obs["gripper_command"][:, 0], obs["gripper_width"][:, 0]
            obs["f_int"] = f_int_of(cmd, width, rng)[:, None]
            d.create_dataset("actions", data=np.zeros((t, C.ACTION_DIM)))
            for k, v in obs.items():
                d.create_dataset(f"obs/{k}", data=v)


def test_a_signal_the_other_inputs_determine_scores_high(tmp_path):
    p = str(tmp_path / "d.hdf5")
    write(p, lambda cmd, width, rng: 40.0 * (cmd - width))
    r = analyse(p, "bottle_pick_place")
    assert r["r2_all_inputs"] > 0.99
    assert r["best_input"] == "gripper_command - gripper_width" and r["r2_best_input"] > 0.99


def test_an_independent_signal_scores_near_zero(tmp_path):
    p = str(tmp_path / "d.hdf5")
    write(p, lambda cmd, width, rng: rng.normal(0, 1, cmd.shape))
    r = analyse(p, "bottle_pick_place")
    assert abs(r["r2_all_inputs"]) < 0.1 and r["r2_best_input"] < 0.1


def test_bad_input_exits_2(tmp_path, capsys):
    assert main(["standin", "--data", str(tmp_path / "none.hdf5"), "--task",
                 "bottle_pick_place"]) == 2
    assert "none.hdf5" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main(["standin", "--data", "x", "--task", "no_such_task"])
