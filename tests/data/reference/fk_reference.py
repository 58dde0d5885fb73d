"""Forward-kinematics reference poses from PyBullet, written to fk.txt beside this file.

Run once by hand, never by the tests: the tests (tests/pybullet_data.rs) only read fk.txt and
never run Python.
Command (from the repository root, with pybullet and numpy installed in a venv):

    /work/venv-pybullet/bin/python tests/data/reference/fk_reference.py

The URDFs are read from ../shared/data (the folder that holds pybullet_data/); set
SPATULA_SHARED_DATA to use another one.

For each robot (fixed base at the origin, identity orientation) it writes 5 joint states: all
zeros (clamped into the limits), then 4 states drawn uniformly inside each movable joint's
limits with numpy.random.default_rng(seed), seeds 1 to 4, in PyBullet's joint order; a joint
without limits (PyBullet reports lower > upper) is drawn from [-pi, pi]. Joints with a <mimic>
tag are set to multiplier * master + offset (PyBullet itself ignores <mimic>), so "joints" lists
every movable joint's value, mimic followers included. Joints are set with resetJointState.

Each link's pose is the URDF link frame in the world, not PyBullet's centre-of-mass frame:
getLinkState(...)[4:6] for the links, and for the root link the base pose (which PyBullet
reports at the centre of mass) times the inverse of its local inertial frame. Quaternions are
(x, y, z, w), normalised to w >= 0; compare them up to sign all the same. getLinkState rounds
to float32 (a double-precision FK of the same URDFs agrees to about 3e-7), so compare with a
tolerance of about 1e-5.
"""

import math
import os
import xml.etree.ElementTree as ET

import numpy as np
import pybullet as p

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.environ.get(
    "SPATULA_SHARED_DATA", os.path.join(HERE, "..", "..", "..", "..", "shared", "data"))
ROBOTS = ["pybullet_data/franka_panda/panda.urdf",
          "pybullet_data/xarm/xarm6_with_gripper.urdf",
          "pybullet_data/kuka_iiwa/model.urdf"]
SEEDS = [1, 2, 3, 4]


def mimics(path):
    """{follower joint name: (master name, multiplier, offset)} from the URDF's <mimic> tags."""
    out = {}
    for joint in ET.parse(path).getroot().iter("joint"):
        m = joint.find("mimic")
        if m is not None:
            out[joint.get("name")] = (m.get("joint"), float(m.get("multiplier", "1")),
                                      float(m.get("offset", "0")))
    return out


def pose(xyz, xyzw):
    q = [float(v) for v in xyzw]
    if q[3] < 0:
        q = [-v for v in q]
    return {"xyz": [float(v) for v in xyz], "xyzw": q}


def robot_reference(rel):
    path = os.path.join(DATA, rel)
    body = p.loadURDF(path, [0, 0, 0], [0, 0, 0, 1], useFixedBase=True)
    movable = []  # (index, name, lower, upper)
    for j in range(p.getNumJoints(body)):
        info = p.getJointInfo(body, j)
        if info[2] in (p.JOINT_REVOLUTE, p.JOINT_PRISMATIC):
            lo, hi = info[8], info[9]
            if lo > hi:
                lo, hi = -math.pi, math.pi
            movable.append((j, info[1].decode(), lo, hi))
    mimic = mimics(path)
    values = [[min(max(0.0, lo), hi) for _, _, lo, hi in movable]]
    for seed in SEEDS:
        rng = np.random.default_rng(seed)
        values.append([float(rng.uniform(lo, hi)) for _, _, lo, hi in movable])

    states = []
    for row in values:
        joints = {name: v for (_, name, _, _), v in zip(movable, row)}
        for name, (master, mult, off) in mimic.items():
            joints[name] = mult * joints[master] + off
        for j, name, _, _ in movable:
            p.resetJointState(body, j, joints[name])
        # Root link frame = base (centre-of-mass) pose * inverse(local inertial frame).
        com_pos, com_orn = p.getBasePositionAndOrientation(body)
        dyn = p.getDynamicsInfo(body, -1)
        inv_pos, inv_orn = p.invertTransform(dyn[3], dyn[4])
        base_pos, base_orn = p.multiplyTransforms(com_pos, com_orn, inv_pos, inv_orn)
        links = {p.getBodyInfo(body)[0].decode(): pose(base_pos, base_orn)}
        for j in range(p.getNumJoints(body)):
            st = p.getLinkState(body, j, computeForwardKinematics=True)
            links[p.getJointInfo(body, j)[12].decode()] = pose(st[4], st[5])
        states.append({"joints": joints, "links": links})
    p.removeBody(body)
    return {"urdf": rel, "states": states}


def main():
    """fk.txt: `robot PATH` (relative to ../shared/data), then per state a `state` line, one
    `joint NAME VALUE` line per movable joint and one `link NAME x y z qx qy qz qw` line per
    link (metres, unit quaternion), numbers as Python's repr writes them."""
    p.connect(p.DIRECT)
    lines = ["# pybullet %s (API %d), numpy %s: tests/data/reference/fk_reference.py"
             % (_pybullet_version(), p.getAPIVersion(), np.__version__),
             "# URDF link frames in the world; getLinkState rounds to float32: compare to ~1e-5"]
    for rel in ROBOTS:
        ref = robot_reference(rel)
        lines.append("robot " + ref["urdf"])
        for st in ref["states"]:
            lines.append("state")
            lines += ["joint %s %r" % (n, v) for n, v in st["joints"].items()]
            lines += ["link %s %s" % (n, " ".join(repr(v) for v in l["xyz"] + l["xyzw"]))
                      for n, l in st["links"].items()]
    p.disconnect()
    with open(os.path.join(HERE, "fk.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")


def _pybullet_version():
    from importlib.metadata import version
    return version("pybullet")


if __name__ == "__main__":
    main()
