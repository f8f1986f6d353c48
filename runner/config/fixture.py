"""Fixtures of a cell: pick tray, shelves with layers and facings, desks, plain boxes."""

from __future__ import annotations

from typing import Annotated, Literal, NamedTuple

import numpy as np
from pydantic import Field, model_validator

from runner.config.types import Name, Pose, PositiveFloat, StrictModel, Vec3, require_unique


class Box(NamedTuple):
    """A collision box: T_world_box puts its centre, size is its full extent [m]. Shapes (4,4), (3,).

    what: the box in a person's words ("the board of layer 'top' of shelf 'left'"), for messages.
    """

    name: str
    T_world_box: np.ndarray
    size: np.ndarray
    what: str = ""

    @property
    def words(self) -> str:
        """`what`, or the quoted name when the box has no words."""
        return self.what or repr(self.name)


def _translation(x: float, y: float, z: float) -> np.ndarray:
    T = np.eye(4)
    T[:3, 3] = (x, y, z)
    return T


class SolidFixture(StrictModel):
    """A fixture that is one solid block standing on its footprint."""

    name: Name = Field(description="Unique in the cell; jobs refer to it.")
    pose: Pose = Field(description="T_world_fixture: centre of the footprint on the floor, z up.")
    size: Vec3 = Field(description="Extent along the fixture's x, y, z [m].")

    @model_validator(mode="after")
    def _sizes(self) -> SolidFixture:
        if any(s <= 0 for s in self.size):
            raise ValueError(f"size must be > 0 in every component, got {self.size}")
        return self

    def collision_boxes(self) -> list[Box]:
        """The fixture as one box in the world frame."""
        T = self.pose.matrix() @ _translation(0.0, 0.0, self.size[2] / 2)
        return [Box(self.name, T, np.array(self.size), f"the {self.type} {self.name!r}")]

    def T_world_top(self) -> np.ndarray:
        """Frame at the centre of the top surface, where products rest. Shape (4, 4)."""
        return self.pose.matrix() @ _translation(0.0, 0.0, self.size[2])


class Tray(SolidFixture):
    """The pick tray products start on."""

    type: Literal["tray"] = Field(default="tray", description="Fixture tag: 'tray'.")


class Desk(SolidFixture):
    """A desk (section 4.1.1) products can be placed on."""

    type: Literal["desk"] = Field(default="desk", description="Fixture tag: 'desk'.")


class BoxFixture(SolidFixture):
    """Any other box-shaped obstacle."""

    type: Literal["box"] = Field(default="box", description="Fixture tag: 'box'.")


class Layer(StrictModel):
    """One shelf board: its height and its facings (slots), evenly spread across the width."""

    name: Name = Field(description="Unique within the shelf, e.g. 'bottom'.")
    height: PositiveFloat = Field(
        description="Height of the board's top surface above the shelf base [m]."
    )
    facings: list[Name] = Field(
        min_length=1, description="Facing names from the shelf's -y side to its +y side."
    )


class Shelf(StrictModel):
    """An open shelf: boards at layer heights, two side panels and a back panel.

    Its frame sits at the centre of the footprint on the floor, x pointing out of
    the open front towards the robot, y across the width, z up.
    """

    type: Literal["shelf"] = Field(default="shelf", description="Fixture tag: 'shelf'.")
    name: Name = Field(description="Unique in the cell; jobs refer to it.")
    pose: Pose = Field(description="T_world_shelf (see the class text).")
    size: Vec3 = Field(description="Depth (x), width (y), height (z) [m].")
    board: PositiveFloat = Field(default=0.02, description="Thickness of boards and panels [m].")
    layers: list[Layer] = Field(min_length=1, description="Boards, bottom to top.")

    @model_validator(mode="after")
    def _layout(self) -> Shelf:
        if any(s <= 0 for s in self.size):
            raise ValueError(f"size must be > 0 in every component, got {self.size}")
        require_unique([layer.name for layer in self.layers], "layer")
        for layer in self.layers:
            if not self.board <= layer.height <= self.size[2]:
                raise ValueError(
                    f"layer {layer.name!r} height {layer.height} m is outside the shelf "
                    f"(board {self.board} m to height {self.size[2]} m)"
                )
            require_unique(layer.facings, f"facing (layer {layer.name!r})")
        return self

    def layer(self, name: str) -> Layer:
        """The layer `name`; KeyError lists the valid names."""
        for layer in self.layers:
            if layer.name == name:
                return layer
        raise KeyError(
            f"shelf {self.name!r} has no layer {name!r}; layers: {[each.name for each in self.layers]}"
        )

    def clearance(self, layer_name: str) -> float:
        """Free height above a layer's board up to the next board or the shelf top [m]."""
        heights = sorted(layer.height for layer in self.layers)
        h = self.layer(layer_name).height
        above = [x for x in heights if x > h]
        return (above[0] - self.board if above else self.size[2]) - h

    def T_world_slot(self, layer_name: str, facing: str) -> np.ndarray:
        """Place frame of a facing: centre of its footprint on the board top, x to the front. Shape (4, 4)."""
        layer = self.layer(layer_name)
        if facing not in layer.facings:
            raise KeyError(
                f"layer {layer_name!r} of shelf {self.name!r} has no facing {facing!r}; "
                f"facings: {layer.facings}"
            )
        depth, width, _ = self.size
        inner = width - 2 * self.board
        slot = inner / len(layer.facings)
        y = -inner / 2 + slot * (layer.facings.index(facing) + 0.5)
        return self.pose.matrix() @ _translation(-self.board / 2, y, layer.height)

    def collision_boxes(self) -> list[Box]:
        """Boards, side panels and back panel in the world frame."""
        depth, width, height = self.size
        t, T = self.board, self.pose.matrix()
        of = f"of shelf {self.name!r}"
        boxes = [
            Box(
                f"{self.name}/{layer.name}",
                T @ _translation(0, 0, layer.height - t / 2),
                np.array([depth, width, t]),
                f"the board of layer {layer.name!r} {of}",
            )
            for layer in self.layers
        ]
        for side, y, sign in (
            ("side_neg", -(width - t) / 2, "-"),
            ("side_pos", (width - t) / 2, "+"),
        ):
            boxes.append(
                Box(
                    f"{self.name}/{side}",
                    T @ _translation(0, y, height / 2),
                    np.array([depth, t, height]),
                    f"the {sign}y side panel {of}",
                )
            )
        boxes.append(
            Box(
                f"{self.name}/back",
                T @ _translation(-(depth - t) / 2, 0, height / 2),
                np.array([t, width, height]),
                f"the back panel {of}",
            )
        )
        return boxes


Fixture = Annotated[Tray | Shelf | Desk | BoxFixture, Field(discriminator="type")]
