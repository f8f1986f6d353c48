"""Writes ur5e_wsg50.urdf: a UR5e-like arm + the same WSG-50 hand and camera as the iiwa cell.

Kinematics are Universal Robots' published standard DH parameters of the UR5e
(T_{i-1,i} = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)); link frame i is DH frame i-1 turned by
theta_i, so the origin of joint i+1 in link i is (a_i, 0, d_i) with rpy (alpha_i, 0, 0) and
every joint turns about its link's z. Zero pose: the arm stretched horizontally along -x.
Collision bodies are cylinders sized like the real links (the upper arm 0.138 m and the forearm
0.007 m out along the joint axes, as on the real arm, so the DH line stays their kinematics);
masses are the vendor's, inertias solid-cylinder estimates. The hand, its pads, the grasp frame
and the camera come from generate_iiwa7_wsg50.py unchanged, on the flange (DH frame 6).
Run: `.venv/bin/python cells/urdf/generate_ur5e_wsg50.py`.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import NamedTuple

from generate_iiwa7_wsg50 import cylinder_inertia, end_effector, geometry_pair

HALF_PI = math.pi / 2


class DHJoint(NamedTuple):
    """One arm joint: DH d [m], a [m], alpha [rad], limit [rad], speed [rad/s], effort [N m]."""

    name: str
    d: float
    a: float
    alpha: float
    limit: float
    speed: float
    effort: float


class Cylinder(NamedTuple):
    """A cylinder in its link frame: centre (3,) [m], rpy [rad] (its axis is local z), radius,
    length [m]."""

    centre: tuple[float, float, float]
    rpy: tuple[float, float, float]
    radius: float
    length: float


class Link(NamedTuple):
    """An arm link: its name, mass [kg] (vendor data) and cylinder bodies."""

    name: str
    mass: float
    bodies: tuple[Cylinder, ...]


# UR5e data sheet: +-360 deg on every joint at 180 deg/s. The elbow is narrowed to +-180 deg, as in
# Universal Robots' own description package: past that the forearm folds through the upper arm.
ARM = (
    DHJoint("shoulder_pan_joint", 0.1625, 0.0, HALF_PI, 2 * math.pi, math.pi, 150.0),
    DHJoint("shoulder_lift_joint", 0.0, -0.425, 0.0, 2 * math.pi, math.pi, 150.0),
    DHJoint("elbow_joint", 0.0, -0.3922, 0.0, math.pi, math.pi, 150.0),
    DHJoint("wrist_1_joint", 0.1333, 0.0, HALF_PI, 2 * math.pi, math.pi, 28.0),
    DHJoint("wrist_2_joint", 0.0997, 0.0, -HALF_PI, 2 * math.pi, math.pi, 28.0),
    DHJoint("wrist_3_joint", 0.0996, 0.0, 0.0, 2 * math.pi, math.pi, 28.0),
)
ALONG_X = (0.0, HALF_PI, 0.0)
ALONG_Z = (0.0, 0.0, 0.0)
LINKS = (
    Link("base_link", 4.0, (Cylinder((0, 0, 0.045), ALONG_Z, 0.075, 0.09),)),
    Link("shoulder_link", 3.761, (Cylinder((0, 0, 0.15), ALONG_Z, 0.06, 0.15),)),
    Link(
        "upper_arm_link",
        8.058,
        (
            Cylinder((0, 0, 0.13), ALONG_Z, 0.06, 0.14),
            Cylinder((-0.2125, 0, 0.138), ALONG_X, 0.045, 0.305),
        ),
    ),
    Link(
        "forearm_link",
        2.846,
        (
            Cylinder((0, 0, 0.07), ALONG_Z, 0.05, 0.17),
            Cylinder((-0.195, 0, 0.007), ALONG_X, 0.038, 0.29),
        ),
    ),
    Link("wrist_1_link", 1.37, (Cylinder((0, 0, 0.07), ALONG_Z, 0.045, 0.16),)),
    Link("wrist_2_link", 1.3, (Cylinder((0, 0, 0.015), ALONG_Z, 0.045, 0.09),)),
    Link("wrist_3_link", 0.365, (Cylinder((0, 0, 0.03), ALONG_Z, 0.045, 0.12),)),
)


def _triple(values: tuple[float, float, float]) -> str:
    """URDF 'x y z' text."""
    return " ".join(f"{v:.10g}" for v in values)


def arm_link(link: Link) -> str:
    """A link with its cylinders; the inertia is its first cylinder's, carrying the whole mass."""
    main = link.bodies[0]
    inertial = (
        f'    <inertial><origin xyz="{_triple(main.centre)}" rpy="{_triple(main.rpy)}"/>'
        f'<mass value="{link.mass}"/>'
        f"{cylinder_inertia(link.mass, main.radius, main.length)}</inertial>\n"
    )
    shapes = "".join(
        geometry_pair(
            _triple(b.centre),
            _triple(b.rpy),
            f'<cylinder radius="{b.radius}" length="{b.length}"/>',
        )
        for b in link.bodies
    )
    return f'  <link name="{link.name}">\n{inertial}{shapes}  </link>\n'


def arm_joint(joint: DHJoint, parent: str, child: str, previous: DHJoint | None) -> str:
    """Revolute joint about local z, placed by the previous joint's DH (a, d, alpha)."""
    xyz = (0.0, 0.0, 0.0) if previous is None else (previous.a, 0.0, previous.d)
    rpy = (0.0, 0.0, 0.0) if previous is None else (previous.alpha, 0.0, 0.0)
    return (
        f'  <joint name="{joint.name}" type="revolute">\n'
        f'    <parent link="{parent}"/><child link="{child}"/>\n'
        f'    <origin xyz="{_triple(xyz)}" rpy="{_triple(rpy)}"/><axis xyz="0 0 1"/>\n'
        f'    <limit lower="{-joint.limit:.10f}" upper="{joint.limit:.10f}" '
        f'velocity="{joint.speed:.10f}" effort="{joint.effort}"/>\n  </joint>\n'
    )


def flange() -> str:
    """DH frame 6 (d6 beyond wrist 3, no twist) carrying the hand."""
    return end_effector("wrist_3_link", "flange", "flange_joint", ARM[-1].d)


def urdf() -> str:
    """The whole robot description."""
    parts = [
        '<?xml version="1.0"?>\n<!-- generated by generate_ur5e_wsg50.py; do not edit -->\n',
        '<robot name="ur5e_wsg50">\n',
        arm_link(LINKS[0]),
    ]
    for i, joint in enumerate(ARM):
        previous = ARM[i - 1] if i else None
        parent, child = LINKS[i].name, LINKS[i + 1].name
        parts += [arm_link(LINKS[i + 1]), arm_joint(joint, parent, child, previous)]
    parts += [flange(), "</robot>\n"]
    return "".join(parts)


if __name__ == "__main__":
    Path(__file__).with_name("ur5e_wsg50.urdf").write_text(urdf())
