"""3D-point visual servoing of the eye-in-hand camera onto a pre-grasp reference image (4.3.1)."""

from __future__ import annotations

from runner.api.observations import Intrinsics
from runner.registry import skill
from skills.catalog import VisualServoParams
from skills.servo.reference_view import ReferenceView, T_grasp_camera
from skills.servo.servo_run import ServoResult, loop_period, raise_for_failure, servo_to_pregrasp


@skill("visual_servo")
class VisualServo:
    """Camera twist v = −λ L e (4.7) on matched 3D keypoints, repeated until the error is small."""

    Params = VisualServoParams

    def __init__(self, params: "VisualServo.Params | None" = None) -> None:
        self.params = params or VisualServo.Params()

    def run(self, ctx) -> ServoResult:
        """Servo from wherever R1 left the arm onto the grasp's pre-grasp view; the corrected object pose.

        ctx fields read (by attribute): backend (runner.api.backend.Backend), robot
        (runner.robot.Robot), grasp (the loaded Grasp being executed, file paths resolved: its
        pregrasp pose, image and depth), cell (CellConfig: camera intrinsics and rate, frame
        names, robot base). The product itself is not needed: the grasp carries the view.
        Returns the ServoResult; its T_world_object (4, 4) is the corrected object pose estimate
        in the world, its `metrics` the numbers for the run report.
        Raises skills.servo.exceptions.TooFewKeypointsError or ServoNotConvergedError.
        """
        cam, robot_cfg = ctx.cell.camera, ctx.cell.robot
        intrinsics = Intrinsics(cam.fx, cam.fy, cam.cx, cam.cy, cam.width, cam.height)
        T_g_c = T_grasp_camera(ctx.robot, robot_cfg.grasp_frame, robot_cfg.camera_frame)
        reference = ReferenceView.load(ctx.grasp.pregrasp, intrinsics, T_g_c)
        result = servo_to_pregrasp(ctx.backend, ctx.robot, reference, self.params, robot_cfg.camera_frame,
                                   loop_period(cam.rate, self.params.rate), robot_cfg.base.matrix())
        return raise_for_failure(result, self.params)
