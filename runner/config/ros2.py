"""The `ros2:` block of a cell: how the `ros2` backend reaches a ROS 2 cell over DDS.

Topic names (without the "rt/" DDS prefix), QoS, rates and watchdog timeouts. The defaults
match common ros2_control drivers (joint_state_broadcaster on /joint_states, a forward
position controller, joint_trajectory_controller), the WSG-50's velocity interface at 50 Hz
(appendix C) and a RealSense on /camera/... ; a real cell renames what differs.
"""

from __future__ import annotations

from typing import Literal

from pydantic import Field

from runner.config.types import PositiveFloat, StrictModel

ArmInterface = Literal["forward_position", "forward_velocity", "joint_trajectory"]


class QosConfig(StrictModel):
    """The DDS QoS of one stream (the ROS 2 profiles "sensor data" and "reliable")."""

    reliability: Literal["best_effort", "reliable"] = Field(
        default="best_effort", description="best_effort (sensor data) or reliable."
    )
    depth: int = Field(
        default=5,
        ge=1,
        le=1000,
        description="History depth (keep last N; 5: rclcpp's sensor data).",
    )


def _reliable() -> QosConfig:
    return QosConfig(reliability="reliable", depth=10)


class ArmTopics(StrictModel):
    """The arm: its joint states in, its command out."""

    joint_states: str = Field(default="joint_states", description="sensor_msgs/JointState in.")
    interface: ArmInterface = Field(
        default="forward_position",
        description="forward_position / forward_velocity (std_msgs/Float64MultiArray, one "
        "value per arm joint, in the cell's arm_joints order) or joint_trajectory "
        "(trajectory_msgs/JointTrajectory, one point a period).",
    )
    forward_position: str = Field(
        default="forward_position_controller/commands",
        description="Topic of the forward position controller.",
    )
    forward_velocity: str = Field(
        default="forward_velocity_controller/commands",
        description="Topic of the forward velocity controller.",
    )
    joint_trajectory: str = Field(
        default="joint_trajectory_controller/joint_trajectory",
        description="Topic of the joint trajectory controller.",
    )
    max_joint_step: PositiveFloat = Field(
        default=0.5,
        description="Largest distance of a set-point from the measured joint position [rad] "
        "(the cell's controller tracks it); a set-point farther away is refused before it "
        "is sent.",
    )


class GripperTopics(StrictModel):
    """The WSG-50: its velocity interface, a force command, its finger joint states."""

    velocity: str = Field(
        default="wsg_50/goal_speed",
        description="std_msgs/Float64 finger opening rate [m/s] (> 0 opens), streamed.",
    )
    command: str = Field(
        default="wsg_50/gripper_command",
        description="control_msgs/GripperCommand: position 0 and max_effort = grasp force [N].",
    )
    joint_states: str = Field(
        default="wsg_50/joint_states",
        description="sensor_msgs/JointState of the finger joints: position = half the "
        "opening [m], effort = grasp force [N].",
    )
    rate: PositiveFloat = Field(default=50.0, description="Velocity command rate [Hz].")


class TactileTopics(StrictModel):
    """The two fingertip sensors, geometry_msgs/WrenchStamped in each sensor frame."""

    left: str = Field(default="tactile/left/wrench", description="Left finger's wrench.")
    right: str = Field(default="tactile/right/wrench", description="Right finger's wrench.")


class CameraTopics(StrictModel):
    """The eye-in-hand RGB-D camera (sensor_msgs/Image rgb8 and 32FC1 [m], CameraInfo)."""

    rgb: str = Field(default="camera/color/image_raw", description="Colour image.")
    depth: str = Field(
        default="camera/aligned_depth_to_color/image_raw", description="Depth aligned to colour."
    )
    info: str = Field(default="camera/color/camera_info", description="Colour camera info.")
    timeout: PositiveFloat = Field(
        default=1.0,
        description="How long rgbd() waits for a frame stamped after it was called [s].",
    )


class WatchdogConfig(StrictModel):
    """How long each input stream may stay silent before the job stops [s]."""

    joint_states: PositiveFloat = Field(default=0.25, description="Arm joint states [s].")
    wrench: PositiveFloat = Field(default=0.25, description="Each tactile stream [s].")
    gripper: PositiveFloat = Field(default=0.5, description="Finger joint states [s].")
    lost: PositiveFloat = Field(
        default=2.0,
        description="On a simulator's /clock: wall seconds of silence after which the cell is "
        "lost (its clock stopped with its streams) [s].",
    )
    connect: PositiveFloat = Field(
        default=10.0, description="Time connect() waits for every stream [s]."
    )


class Ros2Config(StrictModel):
    """A ROS 2 cell over Cyclone DDS; local-only (loopback) unless `interface` names another."""

    domain_id: int = Field(default=0, ge=0, le=232, description="ROS_DOMAIN_ID of the cell.")
    interface: str = Field(
        default="127.0.0.1",
        description="Address of the network interface DDS uses; the loopback by default "
        "(nothing leaves this machine); a cell's address on its robot network opens it.",
    )
    clock: Literal["auto", "wall", "sim"] = Field(
        default="auto",
        description="The backend's clock: wall time, or a simulator's /clock (ROS 2's "
        "use_sim_time); auto follows /clock when the cell publishes one at connect.",
    )
    clock_topic: str = Field(default="clock", description="rosgraph_msgs/Clock in.")
    control_rate: PositiveFloat = Field(
        default=500.0, description="Rate the control loop is kept at [Hz] (a late tick is counted)."
    )
    arm: ArmTopics = Field(
        default_factory=ArmTopics, description="The arm's joint states and command topics."
    )
    gripper: GripperTopics = Field(
        default_factory=GripperTopics, description="The WSG-50's topics and command rate."
    )
    tactile: TactileTopics = Field(
        default_factory=TactileTopics, description="The two fingers' wrench streams (500 Hz)."
    )
    camera: CameraTopics = Field(
        default_factory=CameraTopics, description="The eye-in-hand RGB-D camera's topics."
    )
    events: str = Field(
        default="shelfbot/events",
        description="std_msgs/String JSON events a simulated cell reports (a real one has none).",
    )
    sensor_qos: QosConfig = Field(default_factory=QosConfig, description="QoS of sensor streams.")
    command_qos: QosConfig = Field(default_factory=_reliable, description="QoS of commands.")
    watchdog: WatchdogConfig = Field(
        default_factory=WatchdogConfig,
        description="How stale each input stream may be before the job stops [s].",
    )
