"""Whether a product's grasps can work with a cell's gripper, and whether the grip carries its weight.

The fingers close along the grasp frame's z axis, symmetrically about its origin (the engine
opens each finger to half the product's extent along it). A grasp works when that axis meets two
opposite faces of the product square on, the pads' contact patches lie inside those faces, and
the gripper opens wide enough. The patch is the radius model's a = delta f^gamma (2.24) at the
gripper's largest force: that circle carries the squeeze and the friction the limit surface
assumes, while the rest of the hemispherical pad curves away and may overhang an edge.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from runner.config.cell import CellConfig
from runner.config.exceptions import ConfigIssue
from runner.config.object import BoxGeometry, CylinderGeometry, Grasp, ObjectConfig
from runner.config.yaml_source import YamlSource

GRAVITY = 9.81  # [m/s^2]
# The pads comply a few degrees, not more: beyond this the squeeze pushes the product sideways [rad].
SQUARE_TOLERANCE = math.radians(5.0)
EPS = 1e-9  # [m]
# Box faces by object axis, the face on the axis' positive side first (front is +x, left is +y).
BOX_FACES = (("front", "back"), ("left", "right"), ("top", "bottom"))


class Contact(NamedTuple):
    """Where the closing axis through the grasp point meets the product, and what keeps the pads off."""

    faces: str  # the faces the pads press on, for messages
    width: float  # their distance apart along the closing axis [m]
    problems: list[str]  # why the pads would not sit on them (empty when they do)


def contact_radius(cell: CellConfig) -> float:
    """Radius of a pad's contact patch at the gripper's largest force, a = delta f^gamma (2.24) [m]."""
    return cell.pad.delta * cell.gripper.max_force**cell.pad.gamma


def _fmt(p: np.ndarray) -> str:
    return "[" + ", ".join(f"{v:.4g}" for v in p) + "]"


def _mm(length: float) -> str:
    return f"{length * 1000:.1f} mm"


def _beyond(axis: int, sign: float) -> str:
    face = BOX_FACES[axis][0 if sign > 0 else 1]
    return {"top": "above the product's top", "bottom": "below the product's bottom"}.get(
        face, f"beyond the product's {face} face"
    )


def _square_problem(angle: float, reference: str) -> list[str]:
    if angle <= SQUARE_TOLERANCE:
        return []
    return [
        f"the closing axis (grasp z) is {math.degrees(angle):.0f} deg off {reference}; the pads "
        f"need two opposite faces square to it (within {math.degrees(SQUARE_TOLERANCE):.0f} deg)"
    ]


def _patch(a: float) -> str:
    return f"the pads' contact patch (radius {_mm(a)} at gripper.max_force)"


def _face_problems(
    p: np.ndarray, offset: float, half: float, axis: int, faces: str, a: float
) -> list[str]:
    """The grasp point `p` lies `offset` from the centre along the in-face `axis`; the face spans
    `half` to either side [m]."""
    off = abs(offset) - half
    if off > EPS:
        where = _beyond(axis, offset)
        return [f"grasp point {_fmt(p)} lies {off:.3g} m {where}: the pads would close on nothing"]
    if off + a > EPS:
        edge = BOX_FACES[axis][0 if offset >= 0 else 1]
        return [
            f"{_patch(a)} overhangs the {edge} edge of the {faces} by {_mm(off + a)}; "
            f"keep the grasp point {_mm(a)} inside the faces"
        ]
    return []


def box_contact(box: BoxGeometry, p: np.ndarray, z: np.ndarray, a: float) -> Contact:
    """Closing axis `z` through `p` (object frame, [m]) against a box; pad patch radius `a` [m]."""
    half = np.array(box.size) / 2
    d = p - np.array([0.0, 0.0, half[2]])
    k = int(np.argmax(np.abs(z)))
    faces = "/".join(BOX_FACES[k]) + " faces"
    problems = _square_problem(math.acos(min(1.0, abs(z[k]))), f"the normal of the {faces}")
    if abs(d[k]) >= half[k]:
        problems.append(
            f"grasp point {_fmt(p)} lies {abs(d[k]) - half[k]:.3g} m {_beyond(k, d[k])}, "
            "outside the product along the closing axis"
        )
    for i in (i for i in range(3) if i != k):
        problems += _face_problems(p, d[i], half[i], i, faces, a)
    return Contact(faces, float(box.size[k]), problems)


def _across_ends(cyl: CylinderGeometry, p: np.ndarray, angle: float, a: float) -> Contact:
    problems = _square_problem(angle, "the cylinder's axis")
    rho = math.hypot(p[0], p[1])
    if rho > cyl.radius + EPS:
        problems.append(
            f"grasp point {_fmt(p)} lies {rho - cyl.radius:.3g} m beside the cylinder: "
            "the pads would close on nothing"
        )
    elif rho + a > cyl.radius + EPS:
        problems.append(
            f"{_patch(a)} overhangs the rim of the end faces by {_mm(rho + a - cyl.radius)}"
        )
    return Contact("end faces", cyl.height, problems)


def _across_diameter(
    cyl: CylinderGeometry, p: np.ndarray, z: np.ndarray, angle: float, a: float
) -> Contact:
    problems = _square_problem(angle, "the cylinder's cross-section")
    across = np.array([z[0], z[1]]) / max(math.hypot(z[0], z[1]), EPS)
    sideways = abs(p[0] * across[1] - p[1] * across[0])  # off the diameter: the pads meet a chord
    if sideways > cyl.radius * math.sin(SQUARE_TOLERANCE):
        problems.append(
            f"grasp point {_fmt(p)} is {_mm(sideways)} off the cylinder's axis: the pads "
            "would meet its side at a slant, not across the diameter"
        )
    problems += _face_problems(p, p[2] - cyl.height / 2, cyl.height / 2, 2, "side", a)
    return Contact("side, across the diameter", 2 * cyl.radius, problems)


def cylinder_contact(cyl: CylinderGeometry, p: np.ndarray, z: np.ndarray, a: float) -> Contact:
    """Closing axis `z` through `p` against an upright cylinder: across its ends or its diameter."""
    along = math.acos(min(1.0, abs(z[2])))
    if along <= math.pi / 4:
        return _across_ends(cyl, p, along, a)
    return _across_diameter(cyl, p, z, math.pi / 2 - along, a)


def grasp_contact(product: ObjectConfig, grasp: Grasp, a: float) -> Contact:
    """Where the pads of `grasp` meet `product`."""
    T = grasp.pose.matrix()
    if isinstance(product.geometry, BoxGeometry):
        return box_contact(product.geometry, T[:3, 3], T[:3, 2], a)
    return cylinder_contact(product.geometry, T[:3, 3], T[:3, 2], a)


def _width_problem(contact: Contact, cell: CellConfig) -> list[str]:
    if contact.width <= cell.gripper.max_width:
        return []
    return [
        f"the pads close across the {contact.faces}, {contact.width:.3g} m apart: wider than cell "
        f"{cell.name!r} opens (gripper.max_width {cell.gripper.max_width:.3g} m)"
    ]


def grasp_issues(src: YamlSource, product: ObjectConfig, cell: CellConfig) -> list[ConfigIssue]:
    """Every grasp whose pads would not both press on opposite faces of the product."""
    a = contact_radius(cell)
    issues = []
    for i, grasp in enumerate(product.grasps):
        contact = grasp_contact(product, grasp, a)
        problems = contact.problems + _width_problem(contact, cell)
        issues += [src.issue(("grasps", i, "pose"), m, rule="grasp.contact") for m in problems]
    return issues


def weight_issues(
    src: YamlSource, product: ObjectConfig, cell: CellConfig, k_s: float
) -> list[ConfigIssue]:
    """The product when its weight times the safety gain k_s exceeds what two pads' friction holds."""
    m, mu, f_max = product.mass, product.mu, cell.gripper.max_force
    need = k_s * m * GRAVITY
    grip = 2 * mu * f_max
    if need <= grip:
        return []
    return [
        src.issue(
            ("mass",),
            f"{m:g} kg needs k_s m g = {k_s:g} * {m:g} * {GRAVITY} = {need:.3g} N "
            f"of friction, but two pads hold at most 2 mu max_force = 2 * {mu:g} * "
            f"{f_max:g} = {grip:.3g} N (cell {cell.name!r})",
            rule="grasp.too_heavy",
        )
    ]


def product_issues(
    src: YamlSource, product: ObjectConfig, cell: CellConfig, k_s: float
) -> list[ConfigIssue]:
    """Why `product` cannot be picked with `cell`'s gripper: its grasps, then its weight."""
    return grasp_issues(src, product, cell) + weight_issues(src, product, cell, k_s)
