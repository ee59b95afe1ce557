#!/usr/bin/python3
"""Writes the seed corpora (fuzz/corpus/TARGET/) and the regression inputs of the bugs fixed so
far (fuzz/regressions/TARGET/): the inputs are committed; this is how they were made.

  /usr/bin/python3 fuzz/seeds.py
"""
import os
import struct

import msgpack
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))


def write(kind, target, name, data):
    d = os.path.join(HERE, kind, target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def arr(a):
    return {"dtype": str(a.dtype), "shape": list(a.shape), "data": a.tobytes()}


def reply_seeds():
    rows = np.zeros((16, 13))
    rows[:, 3] = 1.0  # 6-D rotation: the identity's first two columns
    rows[:, 7] = 1.0
    rows[:, 9] = 0.04
    write("corpus", "policy_reply", "chunk16_f64", msgpack.packb({"actions": arr(rows)}))
    write("corpus", "policy_reply", "chunk2_f32",
          msgpack.packb({"actions": arr(rows[:2].astype(np.float32))}))
    write("corpus", "policy_reply", "error", msgpack.packb({"error": "model crashed"}))
    write("corpus", "policy_reply", "ok", msgpack.packb({"ok": True}))
    write("corpus", "policy_reply", "obs", msgpack.packb(
        {"obs": {"gripper_width": arr(np.zeros((2, 1))), "rgb": arr(np.zeros((2, 4, 4, 3), np.uint8))}}))
    # Regressions (#20): each crashed, hung or allocated without bound before its fix.
    hdr = b"\x81\xa7actions\x83\xa5dtype\xa7float64\xa5shape\x92\xcf"
    write("regressions", "policy_reply", "rows_2e61_no_data",
          hdr + struct.pack(">Q", 1 << 61) + b"\x0d\xa4data\xc4\x00")
    write("regressions", "policy_reply", "rows_2e62_no_data",
          hdr + struct.pack(">Q", 1 << 62) + b"\x0d\xa4data\xc4\x00")
    write("regressions", "policy_reply", "array_header_2e32", b"\x81\xa1a\xdd\xff\xff\xff\xff")
    write("regressions", "policy_reply", "map_header_2e32", b"\xdf\xff\xff\xff\xff")
    write("regressions", "policy_reply", "nested_100000", b"\x81\xa1a" + b"\x91" * 100000 + b"\xc0")
    write("regressions", "policy_reply", "error_not_utf8",
          b"\x81\xa5error\xa9\xff\xfe boom\n\x00\x01")


LIMIT = "<limit lower='-2' upper='2' effort='10' velocity='1'/>"
INERTIA = "<inertia ixx='0.01' ixy='0' ixz='0' iyy='0.01' iyz='0' izz='0.01'/>"


def link(name, mass="1"):
    return (f"<link name='{name}'><inertial><origin xyz='0.1 0 0'/><mass value='{mass}'/>"
            f"{INERTIA}</inertial></link>")


def joint(name, parent, child, kind="revolute", extra=""):
    return (f"<joint name='{name}' type='{kind}'><parent link='{parent}'/><child link='{child}'/>"
            f"<origin xyz='0 0 0.2' rpy='0 0.1 0'/><axis xyz='0 1 0'/>{LIMIT}{extra}</joint>")


def urdf_seeds():
    write("corpus", "urdf", "two_joints", "<robot name='r'><link name='base'/>" + link("l1") +
          link("tip") + joint("j1", "base", "l1") + joint("j2", "l1", "tip", "prismatic") + "</robot>")
    write("corpus", "urdf", "branch_and_mimic", "<robot name='r'><link name='base'/>" + link("tip") +
          link("finger") + joint("j1", "base", "tip") +
          joint("j2", "tip", "finger", "prismatic", "<mimic joint='j1' multiplier='0.5' offset='0.01'/>") +
          "</robot>")
    write("corpus", "urdf", "fixed_tip", "<robot name='r'><link name='base'/>" + link("a") +
          link("tip") + joint("j1", "base", "a", "continuous") +
          "<joint name='f' type='fixed'><parent link='a'/><child link='tip'/></joint></robot>")
    write("regressions", "urdf", "mass_abc", "<robot name='r'><link name='base'/>" +
          link("tip", "abc") + joint("j1", "base", "tip") + "</robot>")
    write("regressions", "urdf", "mass_nan", "<robot name='r'><link name='base'/>" +
          link("tip", "nan") + joint("j1", "base", "tip") + "</robot>")
    write("regressions", "urdf", "nested_20000",
          "<robot name='r'><link name='base'/>" + "<x>" * 20000 + "</x>" * 20000 + "</robot>")
    write("regressions", "urdf", "joint_loop", "<robot name='r'><link name='base'/><link name='a'/>"
          "<link name='tip'/>" + joint("j0", "base", "a") + joint("j1", "a", "tip") +
          joint("j2", "tip", "a") + "</robot>")


if __name__ == "__main__":
    reply_seeds()
    urdf_seeds()
