"""The robot in a rerun recording as its URDF tree: named link frames, animated per joint.

rerun's URDF loader logs the visual and collision geometry of every link, each in the link's
named frame; a joint moves by a new transform between its parent and child frames. The robot's
root link is the base frame `world` (runner.robot.Robot: every pose is in the base frame).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import rerun as rr
import rerun.urdf as rru

from runner.robot import Robot

ROBOT_ENTITY = "world/robot"
JOINTS_ENTITY = "world/robot/joints"  # one child per moving joint, holding its transforms
WORLD_FRAME = "tf#/world"  # rerun's implicit frame of the `world` entity


class RobotTree:
    """The URDF tree of one robot in one recording stream."""

    def __init__(self, stream: rr.RecordingStream, robot: Robot) -> None:
        self.stream = stream
        self.robot = robot
        self.tree = rru.UrdfTree.from_file_path(Path(robot.urdf), ROBOT_ENTITY)
        self.tree.log_to_recording(stream)
        stream.log(
            f"{ROBOT_ENTITY}/base",
            rr.Transform3D(parent_frame=WORLD_FRAME, child_frame=self.tree.root_link().name),
            static=True,
        )

    @property
    def entity(self) -> str:
        """The entity the URDF's geometry is logged under (ROBOT_ENTITY/<robot name>)."""
        return f"{ROBOT_ENTITY}/{self.tree.name}"

    def animate(self, times: np.ndarray, arm: np.ndarray, opening: np.ndarray) -> None:
        """Joint transforms at times (m,) [s]: arm angles (m, n) [rad], finger opening (m,) [m].

        Each finger joint is at `opening` (the half width, as Robot.full_q sets it).
        """
        if len(times) == 0:
            return
        index = [rr.TimeColumn("time", duration=np.asarray(times, float))]
        spec = self.robot.spec
        values = [(name, arm[:, k]) for k, name in enumerate(spec.arm_joints)]
        values += [(name, np.asarray(opening, float)) for name in spec.finger_joints]
        for name, column in values:
            joint = self.tree.get_joint_by_name(name)
            if joint is None:  # Robot.load checked every name of the spec: not reached
                continue
            self.stream.send_columns(
                f"{JOINTS_ENTITY}/{name}",
                indexes=index,
                columns=joint.compute_transform_columns(column, clamp=False),
            )
