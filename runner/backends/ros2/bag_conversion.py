"""A ros2 run's bag (MCAP, runner.backends.ros2.bag_recorder) converted to a rerun recording.

rerun's own MCAP importer (the SDK's `log_file_from_path`, as `rerun mcap convert`) turns the
standard messages it knows into archetypes: JointState -> Scalars per joint (position,
velocity, effort), Image -> Image / DepthImage, CameraInfo -> Pinhole, Float64MultiArray ->
Scalars, String -> TextDocument; the rest it keeps as raw messages. This module adds, from the
same bag read with rosbags, the series it leaves unplotted: each WrenchStamped's force [N] and
torque [N m], a GripperCommand's max_effort [N], a Float64's value (the WSG-50 speed [m/s]).
All on rerun's timeline `message_log_time` (the bag's receive time), beside the importer's.
"""

from __future__ import annotations

from pathlib import Path
from typing import NamedTuple

import numpy as np
import rerun as rr
from rosbags.rosbag2 import Reader

from runner.backends.ros2.bag_recorder import typestore
from runner.backends.ros2.exceptions import BagError

TIMELINE = "message_log_time"  # the timeline rerun's MCAP importer writes receive times on
APPLICATION = "shelfbot_bag"


class Series(NamedTuple):
    """One added plot: entity path, component names, values (m, k), receive times [ns] (m,)."""

    entity: str
    names: tuple[str, ...]
    values: np.ndarray
    times: np.ndarray


class Conversion(NamedTuple):
    """What bag_to_rrd wrote: the .rrd, the bag's topics, the series added beside rerun's own."""

    rrd: Path
    topics: tuple[str, ...]
    series: tuple[str, ...]


def _wrench(m) -> dict[str, list[float]]:
    f, t = m.wrench.force, m.wrench.torque
    return {"force": [f.x, f.y, f.z], "torque": [t.x, t.y, t.z]}


# ROS type -> (the added series' names, the message's values); units in the module docstring
ADDED = {
    "geometry_msgs/msg/WrenchStamped": (
        {"force": ("fx", "fy", "fz"), "torque": ("tx", "ty", "tz")},
        _wrench,
    ),
    "control_msgs/msg/GripperCommand": (
        {"max_effort": ("max_effort",)},
        lambda m: {"max_effort": [m.max_effort]},
    ),
    "std_msgs/msg/Float64": ({"data": ("data",)}, lambda m: {"data": [m.data]}),
}


def mcap_of(bag: Path) -> Path:
    """The .mcap file of `bag`: the file itself, a bag folder, or a run folder holding one."""
    bag = Path(bag)
    if bag.is_file() and bag.suffix == ".mcap":
        return bag
    found = sorted(bag.glob("*.mcap")) or sorted(bag.glob("*/*.mcap"))
    if not bag.exists() or len(found) != 1:
        raise BagError(bag, f"{len(found)} .mcap file(s) found" if bag.exists() else "no such path")
    return found[0]


def added_series(mcap: Path) -> tuple[tuple[str, ...], list[Series]]:
    """The bag's topics and the series of the messages rerun's importer leaves unplotted."""
    store, rows = typestore(), {}
    try:
        with Reader(mcap.parent) as reader:
            topics = tuple(sorted(c.topic for c in reader.connections))
            wanted = [c for c in reader.connections if c.msgtype in ADDED]
            for connection, t, raw in reader.messages(wanted):
                message = store.deserialize_cdr(raw, connection.msgtype)
                for key, values in ADDED[connection.msgtype][1](message).items():
                    rows.setdefault((connection.topic, connection.msgtype, key), []).append(
                        (t, values)
                    )
    except Exception as exc:  # rosbags raises its own errors for a broken or foreign bag
        raise BagError(mcap, f"rosbags cannot read it: {exc}") from exc
    return topics, [_series(key, samples) for key, samples in rows.items()]


def _series(key: tuple[str, str, str], samples: list) -> Series:
    topic, msgtype, field = key
    names = ADDED[msgtype][0][field]
    times = np.array([t for t, _ in samples], dtype=np.int64)
    return Series(f"{topic}/{field}", names, np.array([v for _, v in samples], float), times)


def bag_to_rrd(bag: Path, rrd: Path) -> Conversion:
    """Write the rerun recording `rrd` of `bag` (a bag folder, its .mcap, or a run folder)."""
    mcap = mcap_of(bag)
    topics, series = added_series(mcap)
    rrd = Path(rrd)
    rrd.parent.mkdir(parents=True, exist_ok=True)
    recording = rr.RecordingStream(APPLICATION)
    recording.save(rrd)
    recording.log_file_from_path(mcap)
    for s in series:
        _send(recording, s)
    recording.flush()
    recording.disconnect()
    return Conversion(rrd, topics, tuple(s.entity for s in series))


def _send(recording: rr.RecordingStream, s: Series) -> None:
    recording.log(s.entity, rr.SeriesLines(names=list(s.names)), static=True)
    recording.send_columns(
        s.entity,
        indexes=[rr.TimeColumn(TIMELINE, timestamp=s.times.astype("datetime64[ns]"))],
        columns=rr.Scalars.columns(scalars=s.values),
    )
