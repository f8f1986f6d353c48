"""ROS 2 messages <-> the typed observations of runner.api, and stamps <-> seconds.

Pure functions. Units: SI, radians; a stamp is wall time [s] (builtin_interfaces/Time).
"""

from __future__ import annotations

import numpy as np

from runner.api.exceptions import UnknownFrameError
from runner.api.observations import FINGERS, FingerWrench, GripperState, Intrinsics
from runner.api.observations import JointState as ApiJointState
from runner.backends.ros2 import messages as msg
from runner.backends.ros2.exceptions import JointStateMismatchError


def stamp(t: float) -> msg.Time:
    """builtin_interfaces/Time of `t` [s]."""
    sec = int(np.floor(t))
    return msg.Time(sec=sec, nanosec=min(int(round((t - sec) * 1e9)), 999_999_999))


def seconds(time: msg.Time) -> float:
    """`time` in seconds [s]."""
    return time.sec + time.nanosec * 1e-9


def header(t: float, frame: str = "") -> msg.Header:
    """std_msgs/Header stamped `t` [s] in `frame`."""
    return msg.Header(stamp=stamp(t), frame_id=frame)


def select(message: msg.JointState, names: tuple[str, ...], topic: str) -> list[int]:
    """Index in `message` of each of `names`; JointStateMismatchError names the missing ones."""
    index = {n: i for i, n in enumerate(message.name)}
    missing = [n for n in names if n not in index]
    if missing:
        raise JointStateMismatchError(topic, missing, list(message.name))
    return [index[n] for n in names]


def arm_state(
    message: msg.JointState, names: tuple[str, ...], topic: str, t: float
) -> ApiJointState:
    """The arm joints `names` of a joint state [rad, rad/s], stamped `t` [s] (the backend clock)."""
    idx = select(message, names, topic)
    v = np.asarray(message.velocity, dtype=float)
    velocity = v[idx] if len(v) == len(message.name) else np.zeros(len(idx))
    return ApiJointState(names, np.asarray(message.position, dtype=float)[idx], velocity, t)


def joint_state(
    t: float, names: tuple[str, ...], q: np.ndarray, v: np.ndarray, effort: np.ndarray | None = None
) -> msg.JointState:
    """sensor_msgs/JointState of positions q, velocities v (and efforts), stamped `t` [s]."""
    e = [] if effort is None else [float(x) for x in effort]
    return msg.JointState(header(t), list(names), [float(x) for x in q], [float(x) for x in v], e)


def gripper_joint_state(t: float, names: tuple[str, ...], g: GripperState) -> msg.JointState:
    """The finger joints: each at half the opening [m], half the speed, the grasp force [N]."""
    n = len(names)
    return joint_state(t, names, [g.width / 2] * n, [g.velocity / 2] * n, [g.force] * n)


def gripper_state(message: msg.JointState, t: float) -> GripperState:
    """Opening [m] (the finger joints' sum), grasp force [N] (their mean effort), speed [m/s]."""
    n = max(len(message.position), 1)
    force = float(np.mean(message.effort)) if len(message.effort) else 0.0
    return GripperState(
        float(np.sum(message.position)), force, float(np.sum(message.velocity)) * (n > 0), t
    )


def wrench(t: float, w: FingerWrench) -> msg.WrenchStamped:
    """geometry_msgs/WrenchStamped of a finger wrench in its sensor frame."""
    f, m = w.force, w.torque
    return msg.WrenchStamped(
        header(t, w.frame),
        msg.Wrench(msg.Vector3(*map(float, f)), msg.Vector3(*map(float, m))),
    )


def finger_wrench(message: msg.WrenchStamped, t: float) -> FingerWrench:
    """The finger wrench [N, N m] of a WrenchStamped, stamped `t` [s]."""
    f, m = message.wrench.force, message.wrench.torque
    return FingerWrench(
        np.array([f.x, f.y, f.z]), np.array([m.x, m.y, m.z]), message.header.frame_id, t
    )


def rgb_image(t: float, rgb: np.ndarray, frame: str) -> msg.Image:
    """sensor_msgs/Image "rgb8" of a colour image (h, w, 3) uint8."""
    h, w = rgb.shape[:2]
    data = np.ascontiguousarray(rgb, dtype=np.uint8).tobytes()
    return msg.Image(header(t, frame), h, w, "rgb8", 0, 3 * w, data)


def depth_image(t: float, depth: np.ndarray, frame: str) -> msg.Image:
    """sensor_msgs/Image "32FC1" of a depth image (h, w) [m], little-endian."""
    h, w = depth.shape
    data = np.ascontiguousarray(depth, dtype="<f4").tobytes()
    return msg.Image(header(t, frame), h, w, "32FC1", 0, 4 * w, data)


def image_array(message: msg.Image) -> np.ndarray:
    """The pixels of an "rgb8" (h, w, 3) uint8 or "32FC1" (h, w) float32 [m] image."""
    h, w = message.height, message.width
    if message.encoding == "rgb8":
        return np.frombuffer(bytes(message.data), np.uint8).reshape(h, w, 3)
    return np.frombuffer(bytes(message.data), "<f4").reshape(h, w).astype(np.float32)


def camera_info(t: float, k: Intrinsics, frame: str) -> msg.CameraInfo:
    """sensor_msgs/CameraInfo of pinhole intrinsics [px], no distortion."""
    K = [k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0]
    P = [k.fx, 0.0, k.cx, 0.0, 0.0, k.fy, k.cy, 0.0, 0.0, 0.0, 1.0, 0.0]
    return msg.CameraInfo(header(t, frame), k.height, k.width, "plumb_bob", [0.0] * 5, K, p=P)


def intrinsics(message: msg.CameraInfo) -> Intrinsics:
    """Pinhole intrinsics [px] of a CameraInfo."""
    K = message.k
    return Intrinsics(K[0], K[4], K[2], K[5], message.width, message.height)


def finger_topic(tactile, finger: str) -> str:
    """The wrench topic of `finger` in the cell's `ros2.tactile` block; UnknownFrameError lists
    the fingers."""
    if finger not in FINGERS:
        raise UnknownFrameError(finger, list(FINGERS))
    return getattr(tactile, finger)
