"""Writes iiwa7_wsg50.urdf: LBR iiwa 7 R800 + WSG-50-like gripper + eye-in-hand camera.

Kinematics follow the KUKA data sheet (link offsets 0.34, 0.40, 0.40, 0.126 m, zero pose
straight up); masses and inertias are solid-cylinder/box estimates of the same primitives
used for collision. Run: `.venv/bin/python cells/urdf/generate_iiwa7_wsg50.py`.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import NamedTuple

DEG = math.pi / 180.0


class ArmJoint(NamedTuple):
    """One arm joint: offset from the previous joint along z [m], axis, limits."""

    z: float
    axis: str
    limit_deg: float
    speed_deg: float
    effort: float


class LinkBody(NamedTuple):
    """Primitive body of one link: cylinder along z from z0 to z1 [m], radius [m], mass [kg]."""

    z0: float
    z1: float
    radius: float
    mass: float


# Data sheet LBR iiwa 7 R800: 0.34 = 0.15 + 0.19, 0.40 = 0.21 + 0.19 (twice), 0.126 = 0.081 + 0.045.
ARM = (
    ArmJoint(0.15, "0 0 1", 170, 98, 176),
    ArmJoint(0.19, "0 1 0", 120, 98, 176),
    ArmJoint(0.21, "0 0 1", 170, 100, 110),
    ArmJoint(0.19, "0 -1 0", 120, 130, 110),
    ArmJoint(0.21, "0 0 1", 170, 140, 110),
    ArmJoint(0.19, "0 1 0", 120, 180, 40),
    ArmJoint(0.081, "0 0 1", 175, 180, 40),
)
# Cylinders are shortened near the joints so that link i and i+2 never touch when the arm is
# straight; adjacent links overlap at their joint and are excluded from self-collision.
BODIES = (
    LinkBody(0.0, 0.13, 0.075, 4.0),  # iiwa_link_0 (base)
    LinkBody(0.02, 0.15, 0.065, 3.4),  # iiwa_link_1
    LinkBody(0.0, 0.15, 0.065, 3.4),  # iiwa_link_2
    LinkBody(0.05, 0.17, 0.062, 3.2),  # iiwa_link_3
    LinkBody(0.0, 0.15, 0.06, 2.7),  # iiwa_link_4
    LinkBody(0.05, 0.17, 0.058, 1.7),  # iiwa_link_5
    LinkBody(0.0, 0.06, 0.058, 1.8),  # iiwa_link_6
    LinkBody(0.02, 0.04, 0.045, 0.3),  # iiwa_link_7
)
FLANGE_Z = 0.045  # joint 7 -> flange [m]
PALM_SIZE = (0.05, 0.146, 0.072)  # WSG-50 housing x, y (finger travel), z [m]
PALM_Z = 0.012  # adapter plate between flange and housing [m]
FINGER_SIZE = (0.02, 0.012, 0.075)  # finger x, y, z [m]
PAD_RADIUS = 0.025  # SUNTouch hemispherical pad radius [m]
PAD_THICKNESS = 0.01  # pad cylinder along the grasp axis [m]
MAX_OPENING = 0.055  # each finger's opening from centre [m] (110 mm stroke)
GRASP_Z = PALM_Z + PALM_SIZE[2] + FINGER_SIZE[2] - PAD_RADIUS  # flange -> pad centres [m]
CAMERA_SIZE = (0.025, 0.09, 0.025)  # D435i body [m]
CAMERA_XYZ = (-0.06, 0.0, 0.045)  # flange -> camera body [m]


def cylinder_inertia(mass: float, radius: float, length: float) -> str:
    """URDF inertia of a solid cylinder along z [kg m^2]."""
    ixx = mass * (3 * radius**2 + length**2) / 12.0
    izz = mass * radius**2 / 2.0
    return f'<inertia ixx="{ixx:.6g}" iyy="{ixx:.6g}" izz="{izz:.6g}" ixy="0" ixz="0" iyz="0"/>'


def box_inertia(mass: float, size: tuple[float, float, float]) -> str:
    """URDF inertia of a solid box [kg m^2]."""
    x, y, z = size
    return (
        f'<inertia ixx="{mass * (y * y + z * z) / 12:.6g}" iyy="{mass * (x * x + z * z) / 12:.6g}" '
        f'izz="{mass * (x * x + y * y) / 12:.6g}" ixy="0" ixz="0" iyz="0"/>'
    )


def geometry_pair(xyz: str, rpy: str, shape: str) -> str:
    """Visual and collision elements sharing one primitive."""
    origin = f'<origin xyz="{xyz}" rpy="{rpy}"/>'
    return (
        f"    <visual>{origin}<geometry>{shape}</geometry></visual>\n"
        f"    <collision>{origin}<geometry>{shape}</geometry></collision>\n"
    )


def arm_link(index: int, body: LinkBody) -> str:
    """An arm link with its cylinder body."""
    length = body.z1 - body.z0
    centre = f"0 0 {(body.z0 + body.z1) / 2:.4f}"
    shape = f'<cylinder radius="{body.radius}" length="{length:.4f}"/>'
    return (
        f'  <link name="iiwa_link_{index}">\n'
        f'    <inertial><origin xyz="{centre}"/><mass value="{body.mass}"/>'
        f"{cylinder_inertia(body.mass, body.radius, length)}</inertial>\n"
        f"{geometry_pair(centre, '0 0 0', shape)}  </link>\n"
    )


def arm_joint(index: int, joint: ArmJoint) -> str:
    """Revolute arm joint `iiwa_joint_<index>` with data-sheet limits."""
    return (
        f'  <joint name="iiwa_joint_{index}" type="revolute">\n'
        f'    <parent link="iiwa_link_{index - 1}"/><child link="iiwa_link_{index}"/>\n'
        f'    <origin xyz="0 0 {joint.z}" rpy="0 0 0"/><axis xyz="{joint.axis}"/>\n'
        f'    <limit lower="{-joint.limit_deg * DEG:.10f}" upper="{joint.limit_deg * DEG:.10f}" '
        f'velocity="{joint.speed_deg * DEG:.10f}" effort="{joint.effort}"/>\n  </joint>\n'
    )


def fixed_joint(name: str, parent: str, child: str, xyz: str, rpy: str = "0 0 0") -> str:
    """A fixed joint."""
    return (
        f'  <joint name="{name}" type="fixed"><parent link="{parent}"/><child link="{child}"/>'
        f'<origin xyz="{xyz}" rpy="{rpy}"/></joint>\n'
    )


def frame_link(name: str) -> str:
    """A massless link used as a named frame."""
    return f'  <link name="{name}"/>\n'


def box_link(name: str, size: tuple[float, float, float], mass: float, xyz: str) -> str:
    """A link with one box body centred at xyz."""
    shape = f'<box size="{size[0]} {size[1]} {size[2]}"/>'
    return (
        f'  <link name="{name}">\n    <inertial><origin xyz="{xyz}"/><mass value="{mass}"/>'
        f"{box_inertia(mass, size)}</inertial>\n{geometry_pair(xyz, '0 0 0', shape)}  </link>\n"
    )


def finger(side: str, sign: int) -> str:
    """Prismatic finger (opening from centre along flange y) with its round soft pad."""
    fz = PALM_Z + PALM_SIZE[2]
    body = box_link(
        f"wsg_finger_{side}",
        FINGER_SIZE,
        0.05,
        f"0 {sign * (FINGER_SIZE[1] / 2 + PAD_THICKNESS):.4f} {FINGER_SIZE[2] / 2:.4f}",
    )
    joint = (
        f'  <joint name="wsg_finger_{side}_joint" type="prismatic">\n'
        f'    <parent link="wsg_palm"/><child link="wsg_finger_{side}"/>\n'
        f'    <origin xyz="0 0 {fz:.4f}"/><axis xyz="0 {sign} 0"/>\n'
        f'    <limit lower="0" upper="{MAX_OPENING}" velocity="0.42" effort="80"/>\n  </joint>\n'
    )
    # Pad: cylinder of radius PAD_RADIUS whose axis is the grasp axis; its inner face is the contact.
    pad_rpy = f"{math.pi / 2:.10f} 0 0"
    pad_xyz = f"0 {sign * PAD_THICKNESS / 2:.4f} 0"
    shape = f'<cylinder radius="{PAD_RADIUS}" length="{PAD_THICKNESS}"/>'
    pad = (
        f'  <link name="wsg_fingertip_{side}">\n    <inertial><origin xyz="{pad_xyz}"/>'
        f'<mass value="0.02"/>{cylinder_inertia(0.02, PAD_RADIUS, PAD_THICKNESS)}</inertial>\n'
        f"{geometry_pair(pad_xyz, pad_rpy, shape)}  </link>\n"
    )
    pad_joint = fixed_joint(
        f"wsg_fingertip_{side}_joint",
        f"wsg_finger_{side}",
        f"wsg_fingertip_{side}",
        f"0 0 {GRASP_Z - fz:.4f}",
    )
    return body + joint + pad + pad_joint


def end_effector(
    wrist: str = "iiwa_link_7",
    flange: str = "iiwa_link_ee",
    flange_joint: str = "iiwa_joint_ee",
    flange_z: float = FLANGE_Z,
) -> str:
    """Flange `flange_z` [m] beyond the `wrist` link, WSG-50 housing, fingers, camera, frames."""
    palm_xyz = f"0 0 {PALM_Z + PALM_SIZE[2] / 2:.4f}"
    cam_xyz = " ".join(f"{v}" for v in CAMERA_XYZ)
    # grasp_frame: x = flange z (approach), z = flange y (actuation axis, left finger side).
    # camera_optical_frame: z = flange z (forward), x = flange y, y = -flange x.
    return (
        frame_link(flange)
        + fixed_joint(flange_joint, wrist, flange, f"0 0 {flange_z}")
        + box_link("wsg_palm", PALM_SIZE, 1.2, palm_xyz)
        + fixed_joint("wsg_palm_joint", flange, "wsg_palm", "0 0 0")
        + finger("left", 1)
        + finger("right", -1)
        + frame_link("grasp_frame")
        + fixed_joint(
            "grasp_frame_joint",
            flange,
            "grasp_frame",
            f"0 0 {GRASP_Z:.4f}",
            f"{-math.pi / 2:.10f} {-math.pi / 2:.10f} 0",
        )
        + box_link("camera_link", CAMERA_SIZE, 0.072, "0 0 0")
        + fixed_joint("camera_joint", flange, "camera_link", cam_xyz)
        + frame_link("camera_optical_frame")
        + fixed_joint(
            "camera_optical_joint",
            "camera_link",
            "camera_optical_frame",
            f"0 0 {CAMERA_SIZE[2] / 2}",
            f"0 0 {math.pi / 2:.10f}",
        )
    )


def urdf() -> str:
    """The whole robot description."""
    parts = [
        '<?xml version="1.0"?>\n<!-- generated by generate_iiwa7_wsg50.py; do not edit -->\n',
        '<robot name="iiwa7_wsg50">\n',
        arm_link(0, BODIES[0]),
    ]
    for i, joint in enumerate(ARM, start=1):
        parts += [arm_link(i, BODIES[i]), arm_joint(i, joint)]
    parts += [end_effector(), "</robot>\n"]
    return "".join(parts)


if __name__ == "__main__":
    Path(__file__).with_name("iiwa7_wsg50.urdf").write_text(urdf())
