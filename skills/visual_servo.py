"""3D-point visual servoing of the eye-in-hand camera onto a pre-grasp reference image (4.3.1)."""

from __future__ import annotations

import numpy as np

from runner.api import Intrinsics, StageContext, StageResult, StageSkill, skill
from skills.catalog import VisualServoParams
from skills.servo.reference_view import ReferenceView, T_grasp_camera
from skills.servo.servo_run import ServoResult, loop_period, raise_for_failure, servo_to_pregrasp


@skill("visual_servo", snapshots=True)
class VisualServo(StageSkill):
    """Camera twist v = −λ L e (4.7) on matched 3D keypoints, repeated until the error is small."""

    Params = VisualServoParams

    def __init__(self, params: VisualServo.Params | None = None) -> None:
        super().__init__(params or VisualServo.Params())

    def run(self, ctx: StageContext) -> StageResult:
        """Servo onto the grasp's pre-grasp view; the result carries the corrected object pose
        T_base_object (4, 4) and the servo's numbers (runs, final error [m], frames, keypoints)."""
        result = self.servo(ctx)
        T_base_object = np.linalg.solve(ctx.cell.robot.base.matrix(), result.T_world_object)
        return StageResult(str(result), result.metrics, T_base_object)

    def servo(self, ctx: StageContext) -> ServoResult:
        """Servo from wherever R1 left the arm onto the grasp's pre-grasp view (4.3.1).

        Reads the cell (camera intrinsics and rate, frame names, robot base), the robot model and
        the grasp (its pre-grasp pose, image and depth); the product itself is not needed: the
        grasp carries the view. Returns the ServoResult; its T_world_object (4, 4) is the corrected
        object pose estimate in the world.
        Raises skills.servo.exceptions.TooFewKeypointsError or ServoNotConvergedError.
        """
        cam, robot_cfg = ctx.cell.camera, ctx.cell.robot
        intrinsics = Intrinsics(cam.fx, cam.fy, cam.cx, cam.cy, cam.width, cam.height)
        T_g_c = T_grasp_camera(ctx.robot, robot_cfg.grasp_frame, robot_cfg.camera_frame)
        reference = ReferenceView.load(ctx.grasp.pregrasp, intrinsics, T_g_c)
        result = servo_to_pregrasp(
            ctx,
            ctx.robot,
            reference,
            self.params,
            robot_cfg.camera_frame,
            loop_period(cam.rate, self.params.rate),
            robot_cfg.base.matrix(),
        )
        return raise_for_failure(result, self.params)
