#!/usr/bin/python3
"""`import omniumi` (ctest python.env): obs keys, shapes and dtypes against the spec, an episode
stepped from Python with a reference policy behind the spec, and bad actions rejected."""
import sys

import numpy as np
import omniumi


def check_obs(obs, keys, horizon):
    names = {k["name"] for k in keys}
    assert set(obs) == names, f"obs keys {sorted(obs)} != spec {sorted(names)}"
    for k in keys:
        a = obs[k["name"]]
        assert isinstance(a, np.ndarray), k["name"]
        assert a.dtype == np.dtype(k["dtype"]), f"{k['name']}: {a.dtype} != {k['dtype']}"
        assert a.shape == (horizon,) + tuple(k["shape"]), f"{k['name']}: {a.shape}"


def main():
    # All modalities on: the images too (OSMesa).
    env = omniumi.Env("nested_cup_release", seed=1, obs_horizon=3)
    keys = env.observation_keys()
    assert {"rgb", "depth", "tactile_z", "tactile_markers", "f_int", "f_ext", "tcp_pos",
            "tcp_rot6d", "gripper_width"} <= {k["name"] for k in keys}
    obs, info = env.reset()
    check_obs(obs, keys, 3)
    assert obs["rgb"].shape[1:] == (224, 224, 3) and obs["rgb"].dtype == np.uint8
    assert set(info["context"]) == {k["name"] for k in omniumi.context_keys()}
    hold = np.array([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, float(obs["gripper_command"][-1, 0])])
    obs, reward, terminated, truncated, info = env.step(hold)
    check_obs(obs, keys, 3)
    assert obs["rgb"].max() > 0, "the fisheye image is black"
    assert (obs["depth"][-1] > 0).mean() > 0.5, "most depth pixels invalid"
    assert obs["t"][-1] > obs["t"][0], "the horizon's steps are not in time order"
    assert reward == 0.0 and not terminated and not truncated

    for bad, why in [(np.full(13, np.nan), "not finite"), (np.zeros(12), "shape"),
                     (np.zeros((2, 13)), "degenerate")]:
        try:
            env.step(bad)
        except ValueError as e:
            assert why in str(e), f"{why!r} not in {e}"
        else:
            raise AssertionError(f"action {bad} accepted")

    # An episode with a reference policy acting on the spec observations: the built-in
    # result (omniumi run --task nested_cup_release --policy ref-tactile --seed 0).
    env = omniumi.Env("nested_cup_release", seed=0, rgb=False, depth=False)
    obs, info = env.reset()
    assert "rgb" not in obs and "depth" not in obs
    policy = omniumi.ReferencePolicy("ref-tactile")
    policy.reset(0)
    done, steps = False, 0
    while not done:
        obs, reward, terminated, truncated, end = env.step(policy.act(obs, env.context))
        done = terminated or truncated
        steps += 1
    print("episode:", end["outcome"], "after", steps, "chunks; reward", reward)
    assert end["success"] and reward == 1.0 and terminated, end
    assert end["outcome"] == "selective_release", end
    try:
        env.step(hold)
    except RuntimeError as e:
        assert "reset" in str(e)
    else:
        raise AssertionError("step after the end accepted")
    try:
        omniumi.Env("nested_cup_release", no_such_param=1.0)
    except ValueError as e:
        assert "no_such_param" in str(e), e
    else:
        raise AssertionError("unknown parameter accepted")
    # docs/policy_spec.md documents every key.
    import os
    spec = open(os.path.join(os.environ["OMNIUMI_DATA_DIR"], "docs", "policy_spec.md")).read()
    for k in omniumi.observation_keys() + omniumi.context_keys():
        assert f"| `{k['name']}` | {k['dtype']} |" in spec, f"docs/policy_spec.md lacks {k['name']}"
    print("python.env: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
