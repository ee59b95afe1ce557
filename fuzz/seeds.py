#!/usr/bin/python3
"""Writes the seed corpora (fuzz/corpus/TARGET/) and the regression inputs of the bugs fixed so
far (fuzz/regressions/TARGET/): the inputs are committed; this is how they were made.

  /usr/bin/python3 fuzz/seeds.py
"""
import glob
import os
import shutil
import struct

import h5py
import msgpack
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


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


def copy(target, pattern):
    """The repository's own files of a kind, as seeds (file names keep their directory)."""
    d = os.path.join(HERE, "corpus", target)
    os.makedirs(d, exist_ok=True)
    for f in sorted(glob.glob(os.path.join(ROOT, pattern))):
        rel = os.path.relpath(f, ROOT).replace("/", "_")
        shutil.copyfile(f, os.path.join(d, rel))


def yaml_seeds():
    copy("suite", "benchmarks/suites/*.yaml")
    copy("suite", "tests/fixtures/suites/*.yaml")
    copy("tune_problem", "benchmarks/tune/*.yaml")
    copy("sensor_profile", "models/sensors/*.yaml")
    copy("scene_config", "scenes/*.yaml")
    copy("scene_config", "models/gripper/*.yaml")
    write("corpus", "gains", "all_sections",
          "virtual_target:\n  k_min: 400\n  k_max: 2000\n  f_scale: 10\n  shape: exponential\n"
          "hybrid:\n  damping_ratio: 0.7\n  joint_stiffness: [600, 600, 600, 600, 250, 150, 50]\n"
          "  joint_damping: [50, 50, 50, 50, 30, 25, 15]\n"
          "bilateral:\n  kp: 0.5\n  kd: 0.02\n  a: 1.0\n  b_l: 0.1\n")
    write("corpus", "gains", "schedule_only", "virtual_target:\n  k_max: 1500\n  shape: linear\n")


def raw_log_seed(monitored=False):
    """A three-reading raw device log in the layout `omniumi record` writes (data/demo_0/raw);
    `monitored`: the layout since the gripper monitor's inputs are kept (motor_angle,
    motor_current_applied, gripper_monitor_*), which the replay runs the monitor on."""
    d = os.path.join(HERE, "corpus", "raw_log")
    os.makedirs(d, exist_ok=True)
    path = os.path.join(d, "three_readings_monitored.hdf5" if monitored else "three_readings.hdf5")
    n, m = 3, 2
    pose = np.tile(np.eye(4).reshape(1, 16), (n, 1))
    with h5py.File(path, "w", libver="earliest", track_order=False) as f:
        raw = f.create_group("data/demo_0/raw")
        raw["ft_stamp"] = np.arange(n) * 0.001
        raw["ft"] = np.full((n, 6), 0.5)
        raw["ft_pose"] = pose
        raw["ft_wrench_ee"] = np.zeros((n, 6))
        raw["gripper_stamp"] = np.arange(m) * 0.002
        for k in ("motor_current", "motor_velocity", "gripper_width", "grasp_force"):
            raw[k] = np.full(m, 0.1)
        a = raw.attrs
        if monitored:
            raw["motor_angle"] = np.array([0.5, 0.5001])
            raw["motor_current_applied"] = np.full(m, 0.1)
            for k, v in (("gripper_monitor_jump_margin_rad", 0.05),
                         ("gripper_monitor_drift_rad_per_s", 5.0),
                         ("gripper_monitor_spike_current_A", 3.0),
                         ("gripper_monitor_width_per_rad", 0.02)):
                a[k] = v
        a["payload_mass_kg"] = 0.3
        for k in ("payload_com_m", "force_bias_N", "torque_bias_Nm"):
            a[k] = np.zeros(3)
        a["g_world"] = np.array([0.0, 0.0, -9.81])
        a["T_sensor_ee"] = np.eye(4).reshape(16)
        for k, v in (("ft_cutoff_hz", 50.0), ("ft_rate_hz", 1000.0), ("k_tau_Nm_per_A", 0.1),
                     ("r_g_m", 0.02), ("grasp_cutoff_hz", 20.0), ("grasp_rate_hz", 500.0),
                     ("grasp_friction_compensation", 1.0), ("coulomb_Nm", 0.01),
                     ("viscous_Nms", 0.001), ("velocity_deadband", 0.05)):
            a[k] = v


MJCF_BOX = """<mujoco model="box">
  <option timestep="0.002" gravity="0 0 -9.81"/>
  <worldbody>
    <geom type="plane" size="1 1 0.1"/>
    <body name="box" pos="0 0 0.2"><freejoint/><geom type="box" size="0.05 0.05 0.05" mass="0.3"/></body>
  </worldbody>
</mujoco>"""

MJCF_ARM = """<mujoco model="arm">
  <compiler angle="radian"/>
  <default><joint damping="0.1" limited="true" range="-2 2"/></default>
  <worldbody>
    <body name="l1" pos="0 0 0.1"><joint name="j1" axis="0 0 1"/>
      <geom type="capsule" fromto="0 0 0 0 0 0.3" size="0.03"/>
      <body name="l2" pos="0 0 0.3"><joint name="j2" axis="0 1 0"/>
        <geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.03"/>
        <site name="tip" pos="0.3 0 0"/>
      </body>
    </body>
  </worldbody>
  <actuator><motor joint="j1" gear="10"/><position joint="j2" kp="50"/></actuator>
  <sensor><force site="tip"/><torque site="tip"/></sensor>
</mujoco>"""


def mjcf_seeds():
    write("corpus", "mjcf", "box", MJCF_BOX)
    write("corpus", "mjcf", "arm", MJCF_ARM)


if __name__ == "__main__":
    reply_seeds()
    urdf_seeds()
    yaml_seeds()
    raw_log_seed()
    raw_log_seed(monitored=True)
    mjcf_seeds()
