#!/usr/bin/python3
"""Datasets (ctest data.record_export_replay): `omniumi record` writes robomimic HDF5 that h5py
reads, scripts/export_zarr.py turns it into UMI's zarr layout, `omniumi replay` recomputes the
compensated wrench from the raw log exactly; bad input is exit 2 with nothing written.

  dataset_test.py OMNIUMI REPO OUTDIR
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile

import h5py
import numpy as np
import zarr


def run(cmd, expect=0):
    p = subprocess.run(cmd, capture_output=True, text=True)
    assert p.returncode == expect, f"{cmd}: exit {p.returncode}\n{p.stdout}\n{p.stderr}"
    return p


def main(omniumi, repo, outdir):
    shutil.rmtree(outdir, ignore_errors=True)
    os.makedirs(outdir)
    h5 = os.path.join(outdir, "cups.hdf5")
    run([omniumi, "record", "--task", "nested_cup_release", "--policy", "ref-tactile",
         "--episodes", "2", "--seed", "4", "--no-depth", "--out", h5])
    assert os.listdir(outdir) == ["cups.hdf5"], os.listdir(outdir)  # no temporary left

    with h5py.File(h5, "r") as f:
        data = f["data"]
        env = json.loads(data.attrs["env_args"])
        assert env["env_name"] == "nested_cup_release" and env["env_kwargs"]["policy"] == "ref-tactile"
        demos = sorted(data.keys())
        assert demos == ["demo_0", "demo_1"], demos
        lengths = []
        for name in demos:
            d = data[name]
            T = int(d.attrs["num_samples"])
            assert T > 50, T
            lengths.append(T)
            obs = d["obs"]
            expect = {"t": ((T,), "float64"), "tcp_pos": ((T, 3), "float64"),
                      "tcp_rot6d": ((T, 6), "float64"), "gripper_width": ((T, 1), "float64"),
                      "f_int": ((T, 1), "float64"), "f_ext": ((T, 6), "float64"),
                      "rgb": ((T, 224, 224, 3), "uint8"), "tactile_z": ((T, 2, 16), "float32"),
                      "tactile_markers": ((T, 2, 63, 2), "float64")}
            for k, (shape, dtype) in expect.items():
                assert obs[k].shape == shape and obs[k].dtype == dtype, (k, obs[k].shape, obs[k].dtype)
            assert "depth" not in obs  # --no-depth
            assert d["actions"].shape == (T, 13)
            dones = d["dones"][()]
            assert dones[-1] == 1 and dones[:-1].sum() == 0, "dones must mark the last step only"
            assert d["rewards"][-1] == float(d.attrs["success"])
            t = obs["t"][()]
            assert np.all(np.diff(t) > 0), "observation times must grow"
            assert int(d.attrs["seed"]) == 4 + demos.index(name)
            assert d["raw/ft"].shape[1] == 6 and d["raw/ft"].shape[0] > 1000
        assert int(data.attrs["total"]) == sum(lengths)

    z = os.path.join(outdir, "cups.zarr")
    run(["/usr/bin/python3", os.path.join(repo, "scripts", "export_zarr.py"), h5, z])
    root = zarr.open(z, mode="r")
    ends = root["meta/episode_ends"][:]
    assert list(ends) == list(np.cumsum(lengths)), (ends, lengths)
    n = sum(lengths)
    for k, shape in [("camera0_rgb", (n, 224, 224, 3)), ("robot0_eef_pos", (n, 3)),
                     ("robot0_eef_rot_axis_angle", (n, 3)), ("robot0_gripper_width", (n, 1)),
                     ("robot0_f_int", (n, 1)), ("robot0_f_ext", (n, 6)),
                     ("tactile_z", (n, 2, 16)), ("action", (n, 13))]:
        assert root["data"][k].shape == shape, (k, root["data"][k].shape)
    # The first sample of each episode is its start pose.
    start = root["data/robot0_demo_start_pose"][:]
    pos = root["data/robot0_eef_pos"][:]
    assert np.allclose(start[ends[0], :3], pos[ends[0]], atol=1e-6)

    csv = os.path.join(outdir, "replay.csv")
    p = run([omniumi, "replay", "--log", h5, "--demo", "1", "--csv", csv])
    print(p.stdout.strip())
    assert "max |diff| to the recording 0)" in p.stdout and "(max |diff| 0)" in p.stdout, p.stdout
    rows = np.loadtxt(csv, delimiter=",", skiprows=1)
    assert rows.shape[1] == 13 and rows.shape[0] > 1000

    # Bad input: exit 2, one line naming the problem, nothing written.
    bad = os.path.join(outdir, "bad")
    for cmd, what in [
        ([omniumi, "record", "--task", "nested_cup_release", "--policy", "ref-tactile",
          "--out", os.path.join(bad, "x.hdf5")], "no directory"),
        ([omniumi, "record", "--task", "nested_cup_release", "--policy", "ref-grasp-force",
          "--out", os.path.join(outdir, "y.hdf5")], "ref-grasp-force"),
        ([omniumi, "record", "--task", "nested_cup_release", "--policy", "ref-tactile",
          "--out", os.path.join(outdir, "y.txt")], ".hdf5"),
        ([omniumi, "replay", "--log", os.path.join(outdir, "missing.hdf5")], "not an HDF5 file"),
        ([omniumi, "replay", "--log", csv], "not an HDF5 file"),
        ([omniumi, "replay", "--log", h5, "--demo", "7"], "no data/demo_7"),
    ]:
        p = run(cmd, expect=2)
        assert what in p.stderr and p.stderr.count("\n") == 1, (cmd, p.stderr)
    assert sorted(os.listdir(outdir)) == ["cups.hdf5", "cups.zarr", "replay.csv"], os.listdir(outdir)

    # DART noise: the executed actions are perturbed (the state moves off the demonstrated path),
    # the labels stay the demonstrator's commands, the noise is in env_args and is seeded.
    with tempfile.TemporaryDirectory() as tmp:
        files = {}
        for name, noise in [("plain", []), ("noisy", ["--noise-pos", "0.004", "--noise-width",
                                                      "0.0005", "--noise-seed", "2"]),
                            ("again", ["--noise-pos", "0.004", "--noise-width", "0.0005",
                                       "--noise-seed", "2"])]:
            files[name] = os.path.join(tmp, name + ".hdf5")
            run([omniumi, "record", "--task", "bottle_pick_place", "--policy", "ref-grasp-force",
                 "--episodes", "1", "--seed", "4", "--no-rgb", "--no-depth",
                 "--out", files[name], *noise])
        def load(name):
            with h5py.File(files[name], "r") as h:
                d = h["data/demo_0"]
                return (json.loads(h["data"].attrs["env_args"])["env_kwargs"]["action_noise"],
                        d["obs/tcp_pos"][()], d["actions"][()])
        (n0, p0, a0), (n1, p1, a1), (n2, p2, a2) = load("plain"), load("noisy"), load("again")
        assert n0["pos_sigma_m"] == 0 and n1["pos_sigma_m"] == 0.004 and n1["seed"] == 2, n1
        k = min(len(p0), len(p1))
        dev = np.abs(p1[:k] - p0[:k]).max()
        assert dev > 1e-3, f"the noise did not move the TCP ({dev} m)"
        assert np.array_equal(p1, p2) and np.array_equal(a1, a2), "same noise seed, other data"
        print(f"datasets: with DART noise the TCP path differs from the plain one by up to "
              f"{1e3 * dev:.1f} mm (sample by sample); the same noise seed repeats it exactly")
    # --depth-downsample stores what the learner computes from the full frames the twin serves.
    with tempfile.TemporaryDirectory() as tmp:
        sys.path.insert(0, os.path.join(repo, "src", "learn"))
        from omniumi_learn.data import downsample_depth

        full, small = os.path.join(tmp, "full.hdf5"), os.path.join(tmp, "small.hdf5")
        for path, extra in [(full, []), (small, ["--depth-downsample", "5"])]:
            run([omniumi, "record", "--task", "nested_cup_release", "--policy", "ref-tactile",
                 "--episodes", "1", "--seed", "4", "--no-rgb", "--out", path, *extra])
        with h5py.File(full, "r") as f, h5py.File(small, "r") as g:
            a, b = f["data/demo_0/obs/depth"][()], g["data/demo_0/obs/depth"][()]
            assert int(g["data"].attrs["depth_downsample"]) == 5
        assert b.shape == (a.shape[0], 48, 64), b.shape
        assert np.array_equal(downsample_depth(a, 5), b), "recorded and learner's block means differ"
        print(f"datasets: depth at 1/5: {os.path.getsize(small) / 1e6:.1f} MB instead of "
              f"{os.path.getsize(full) / 1e6:.1f} MB, identical to the learner's downsampling")
    p = run([omniumi, "record", "--task", "nested_cup_release", "--policy", "ref-tactile",
             "--depth-downsample", "7", "--out", os.path.join(outdir, "z.hdf5")], expect=2)
    assert "does not divide the depth image" in p.stderr, p.stderr
    p = run([omniumi, "record", "--task", "bottle_pick_place", "--policy", "ref-grasp-force",
             "--noise-pos", "-1", "--out", os.path.join(outdir, "z.hdf5")], expect=2)
    assert "--noise-pos" in p.stderr, p.stderr

    # A log whose stamps go back, or are not finite, is refused when it is read (a replay of
    # stamps 0, 1, 0, 1, ... went quadratic).
    with tempfile.TemporaryDirectory() as tmp:
        for ds, edit, what in [("ft_stamp", "swap", "raw/ft_stamp: reading 1 goes back in time"),
                               ("gripper_stamp", "nan", "raw/gripper_stamp: reading 3 has a non-finite stamp")]:
            f = os.path.join(tmp, ds + ".hdf5")
            shutil.copy(h5, f)
            with h5py.File(f, "r+") as h:
                t = h["data/demo_1/raw/" + ds]
                v = t[:]
                if edit == "swap":
                    v[0], v[1] = v[1], v[0]
                else:
                    v[3] = np.nan
                t[...] = v
            p = run([omniumi, "replay", "--log", f, "--demo", "1"], expect=2)
            assert what in p.stderr and p.stderr.count("\n") == 1, (ds, p.stderr)
        # 2^40 readings declared in a few kB (chunked, never written): refused before allocation.
        f = os.path.join(tmp, "huge.hdf5")
        shutil.copy(h5, f)
        with h5py.File(f, "r+") as h:
            del h["data/demo_1/raw/ft_stamp"]
            h["data/demo_1/raw"].create_dataset("ft_stamp", shape=(2**40,), chunks=(1024,), dtype="f8")
        assert os.path.getsize(f) < os.path.getsize(h5) + (1 << 20)
        p = run([omniumi, "replay", "--log", f, "--demo", "1"], expect=2)
        assert "ft_stamp declares more than 134217728 numbers" in p.stderr, p.stderr
        assert p.stderr.count("\n") == 1, p.stderr
    print("datasets: ok")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], sys.argv[3])
