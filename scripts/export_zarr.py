#!/usr/bin/python3
"""Export an `omniumi record` dataset (robomimic HDF5) to UMI's zarr replay-buffer layout.

  scripts/export_zarr.py demos.hdf5 demos.zarr

UMI's keys (data/camera0_rgb, data/robot0_eef_pos, data/robot0_eef_rot_axis_angle,
data/robot0_gripper_width, data/robot0_demo_start_pose, data/robot0_demo_end_pose,
meta/episode_ends) plus OmniUMI's force and touch channels: data/robot0_f_int,
data/robot0_f_ext, data/tactile_z, data/tactile_markers, data/camera0_depth and the 13-D
data/action. Poses are in the robot base frame (the episode-start pose composed with the
recorded relative pose), rotations as axis-angle. Written to OUT.tmp, then renamed.
Uses Debian's python3-h5py, python3-zarr and python3-numpy.
"""
import argparse
import os
import shutil
import sys

import h5py
import numpy as np
import zarr


def rot6d_to_matrix(r6):
    """[..., 6] (first two columns of R, column-major) -> [..., 3, 3] (Gram-Schmidt)."""
    a, b = r6[..., 0:3], r6[..., 3:6]
    c0 = a / np.linalg.norm(a, axis=-1, keepdims=True)
    b = b - np.sum(c0 * b, axis=-1, keepdims=True) * c0
    c1 = b / np.linalg.norm(b, axis=-1, keepdims=True)
    c2 = np.cross(c0, c1)
    return np.stack([c0, c1, c2], axis=-1)


def matrix_to_axis_angle(R):
    """[..., 3, 3] -> [..., 3] rotation vectors."""
    cos = np.clip((np.trace(R, axis1=-2, axis2=-1) - 1.0) / 2.0, -1.0, 1.0)
    angle = np.arccos(cos)
    w = np.stack([R[..., 2, 1] - R[..., 1, 2], R[..., 0, 2] - R[..., 2, 0],
                  R[..., 1, 0] - R[..., 0, 1]], axis=-1)
    s = np.sin(angle)
    small = s < 1e-8
    scale = np.where(small, 0.5, angle / (2.0 * np.where(small, 1.0, s)))
    out = w * scale[..., None]
    # Near pi the antisymmetric part vanishes: take the axis from the diagonal.
    near_pi = (angle > np.pi - 1e-4)
    if np.any(near_pi):
        for idx in zip(*np.nonzero(near_pi)):
            Ri = R[idx]
            axis = np.sqrt(np.clip((np.diag(Ri) + 1.0) / 2.0, 0.0, None))
            k = int(np.argmax(axis))
            axis = (Ri[:, k] + np.eye(3)[k]) / (2.0 * axis[k])
            out[idx] = axis / np.linalg.norm(axis) * angle[idx]
    return out


def pose6(T):
    return np.concatenate([T[..., :3, 3], matrix_to_axis_angle(T[..., :3, :3])], axis=-1)


def export(src, dst):
    with h5py.File(src, "r") as f:
        if "data" not in f:
            raise ValueError(f"{src}: no data/ group (not an omniumi record dataset)")
        names = sorted(f["data"].keys(), key=lambda n: int(n.split("_")[1]))
        if not names:
            raise ValueError(f"{src}: no demos")
        cols, ends, n = {}, [], 0

        def add(key, arr):
            cols.setdefault(key, []).append(np.asarray(arr))

        for name in names:
            d = f["data"][name]
            obs = d["obs"]
            T = int(d.attrs["num_samples"])
            if T == 0:
                continue
            T_base_start = d["context/T_base_start"][()]
            R_rel = rot6d_to_matrix(obs["tcp_rot6d"][()])
            T_rel = np.tile(np.eye(4), (T, 1, 1))
            T_rel[:, :3, :3] = R_rel
            T_rel[:, :3, 3] = obs["tcp_pos"][()]
            T_abs = T_base_start[None] @ T_rel
            pose = pose6(T_abs)
            add("robot0_eef_pos", pose[:, :3].astype(np.float32))
            add("robot0_eef_rot_axis_angle", pose[:, 3:].astype(np.float32))
            add("robot0_gripper_width", obs["gripper_width"][()].astype(np.float32))
            add("robot0_demo_start_pose", np.repeat(pose[:1], T, axis=0).astype(np.float32))
            add("robot0_demo_end_pose", np.repeat(pose[-1:], T, axis=0).astype(np.float32))
            add("robot0_f_int", obs["f_int"][()].astype(np.float32))
            add("robot0_f_ext", obs["f_ext"][()].astype(np.float32))
            add("action", d["actions"][()].astype(np.float32))
            for src_key, dst_key in [("rgb", "camera0_rgb"), ("depth", "camera0_depth"),
                                     ("tactile_z", "tactile_z"),
                                     ("tactile_markers", "tactile_markers")]:
                if src_key in obs:
                    add(dst_key, obs[src_key][()])
            n += T
            ends.append(n)

    tmp = dst.rstrip("/") + ".tmp"
    shutil.rmtree(tmp, ignore_errors=True)
    root = zarr.open_group(tmp, mode="w")
    data = root.create_group("data")
    for key, parts in cols.items():
        arr = np.concatenate(parts, axis=0)
        chunks = (1,) + arr.shape[1:] if arr.ndim >= 3 else (min(len(arr), 4096),) + arr.shape[1:]
        data.create_dataset(key, data=arr, chunks=chunks)
    meta = root.create_group("meta")
    meta.create_dataset("episode_ends", data=np.asarray(ends, dtype=np.int64))
    root.attrs["source"] = os.path.basename(src)
    shutil.rmtree(dst, ignore_errors=True)
    os.rename(tmp, dst)
    return len(ends), n


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog=__doc__.split("\n\n", 1)[1])
    ap.add_argument("input", help="dataset .hdf5 from omniumi record")
    ap.add_argument("output", help="zarr directory to write (replaced)")
    args = ap.parse_args()
    if not os.path.isfile(args.input):
        print(f"export_zarr: {args.input}: no such file", file=sys.stderr)
        return 2
    try:
        episodes, samples = export(args.input, args.output)
    except (OSError, KeyError, ValueError) as e:
        print(f"export_zarr: {e}", file=sys.stderr)
        return 2
    print(f"{args.output}: {episodes} episodes, {samples} samples")
    return 0


if __name__ == "__main__":
    sys.exit(main())
