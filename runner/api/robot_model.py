"""The controller's kinematic model of the cell's arm and hand (Pinocchio, from the cell's URDF):
frame poses, Jacobians, joint limits, the virtual pivot joint of 4.2, and rotation helpers.

Re-exports of runner.robot; a skill imports them from here.
"""

from runner.robot import PIVOT_ACCELERATION, PIVOT_SPEED, Robot, hanging_angle, rot_z

__all__ = ["PIVOT_ACCELERATION", "PIVOT_SPEED", "Robot", "hanging_angle", "rot_z"]
