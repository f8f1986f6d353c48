"""3D-point visual servoing of the eye-in-hand camera onto a pre-grasp reference image (4.3.1)."""

from pydantic import Field

from runner.config.types import PositiveFloat, StrictModel
from runner.registry import skill


@skill("visual_servo")
class VisualServo:
    """Camera twist v = −λ L e (4.7) on matched 3D keypoints, repeated until the error is small."""

    class Params(StrictModel):
        gain: PositiveFloat = Field(default=0.8, description="Control gain λ of (4.7) [1/s].")
        runs: int = Field(default=3, ge=1, le=10, description="Servo runs in a row (the thesis runs three).")
        tolerance: PositiveFloat = Field(default=0.001, description="Stop under this 3D feature error norm [m].")
        timeout: PositiveFloat = Field(default=10.0, description="Longest duration of one run [s].")
        min_keypoints: int = Field(default=8, ge=4, description="Fewest matched keypoints a run may use.")
