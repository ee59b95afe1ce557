"""Configs of src/learn/omniumi_learn: the ablation is the mask alone; bad configs are refused."""
import json

import pytest

from omniumi_learn import config as C


@pytest.mark.parametrize("task", sorted(C.TASK_SIGNAL))
def test_with_and_without_differ_in_the_mask_alone(task):
    w = C.preset(task, "with")
    wo = C.preset(task, "without")
    diff = sorted(k for k in C.DEFAULTS if w[k] != wo[k])
    assert diff == ["mask"], diff
    assert w["mask"] == [] and wo["mask"] == [C.TASK_SIGNAL[task]]
    # the signal is read by the "with" model and by no other key of the "without" one
    assert C.TASK_SIGNAL[task] in C.lowdim_keys(w)
    assert C.TASK_SIGNAL[task] not in C.lowdim_keys(wo)
    assert set(C.lowdim_keys(w)) - set(C.lowdim_keys(wo)) == {C.TASK_SIGNAL[task]}


def test_tiny_presets_differ_in_the_mask_alone_too():
    w = C.preset("bottle_pick_place", "with", tiny=True)
    wo = C.preset("bottle_pick_place", "without", tiny=True)
    assert sorted(k for k in w if w[k] != wo[k]) == ["mask"]


@pytest.mark.parametrize("change, message", [
    ({"steps": 0}, "'steps': must be at least 1"),
    ({"lr": float("nan")}, "'lr': must be finite"),
    ({"mask": ["f_force"]}, "unknown observation key 'f_force'"),
    ({"down_dims": [30, 64]}, "multiples of n_groups"),
    ({"pred_horizon": 14, "down_dims": [32, 64, 128]}, "divisible by 2^"),
    ({"exec_steps": 17}, "'exec_steps' must not exceed"),
    ({"batch": 3}, "unknown config key 'batch'"),
    ({"steps": True}, "'steps': expected int"),
    ({"image": "rgb"}, "config 'image'"),
    ({"prediction": "v"}, "config 'prediction': expected 'epsilon' or 'sample'"),
])
def test_bad_configs_name_the_key(tmp_path, change, message):
    cfg = C.preset("nested_cup_release", "with")
    cfg.update(change)
    p = tmp_path / "c.json"
    p.write_text(json.dumps(cfg))
    with pytest.raises(C.ConfigError, match=message.replace("^", r"\^")):
        C.load(str(p))


def test_a_config_file_round_trips(tmp_path):
    cfg = C.preset("whiteboard_erase", "without")
    p = tmp_path / "c.json"
    p.write_text(C.dumps(cfg))
    assert C.load(str(p)) == cfg


def test_not_json_is_refused(tmp_path):
    p = tmp_path / "c.json"
    p.write_text("{steps: 3")
    with pytest.raises(C.ConfigError, match="not JSON"):
        C.load(str(p))
