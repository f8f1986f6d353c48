"""A recorded bag as the replay backend reads it: every message in the order it was recorded,
each on the recorded backend's clock.

The bag (runner.backends.ros2.bag_recorder) holds what the ros2 backend took and sent, in that
order, stamped with the wall time it was written. A run on a simulator's /clock kept time on
that clock: a message's time is then the latest /clock value recorded before it [s], else its
wall time [s]. Messages are decoded when first asked for (a refill's bag holds ~10^6).
"""

from __future__ import annotations

import bisect
from pathlib import Path

import numpy as np
from rosbags.rosbag2 import Reader

from runner.backends.ros2 import conversions as conv
from runner.backends.ros2.bag_recorder import typestore
from runner.backends.ros2.exceptions import BagError


def ros_topic(name: str) -> str:
    """A cell's topic name as the bag writes it ("joint_states" -> "/joint_states")."""
    return "/" + name.lstrip("/")


class BagTimeline:
    """The messages of one bag by index (recording order), their times [s], by topic."""

    def __init__(self, bag: Path, clock_topic: str = "clock") -> None:
        self.path = Path(bag)
        self._store = typestore()
        self._decoded: dict[int, object] = {}
        self._read(clock_topic)

    def _read(self, clock_topic: str) -> None:
        topics, types, raws, wall = [], {}, [], []
        try:
            with Reader(self.path) as reader:
                for connection, t, raw in reader.messages():
                    topics.append(connection.topic)
                    types[connection.topic] = connection.msgtype
                    raws.append(raw)
                    wall.append(t * 1e-9)
        except Exception as exc:  # rosbags' own errors for a missing, broken or foreign bag
            raise BagError(self.path, f"rosbags cannot read it: {exc}") from exc
        if not raws:
            raise BagError(self.path, "the bag holds no messages")
        self.topics, self.types, self._raw = topics, types, raws
        self.index: dict[str, list[int]] = {}
        for i, name in enumerate(topics):
            self.index.setdefault(name, []).append(i)
        self.times = self._times(ros_topic(clock_topic), np.array(wall))

    def _times(self, clock: str, wall: np.ndarray) -> np.ndarray:
        """Each message's time [s]: the latest /clock before it (the first for those before
        the first), or its wall time when the bag has no /clock."""
        ticks = self.index.get(clock, [])
        if not ticks:
            return wall
        values = np.array([conv.seconds(self.message(i).clock) for i in ticks])
        after = np.searchsorted(np.array(ticks), np.arange(len(wall)), side="right") - 1
        return values[np.maximum(after, 0)]

    def __len__(self) -> int:
        return len(self._raw)

    def message(self, i: int):
        """Message `i`, decoded (rosbags' ROS 2 types: the fields of the IDL ones)."""
        if i not in self._decoded:
            self._decoded[i] = self._store.deserialize_cdr(self._raw[i], self.types[self.topics[i]])
        return self._decoded[i]

    def latest(self, topic: str, before: int) -> int | None:
        """Index of the last message of `topic` recorded before index `before`, None if none."""
        where = self.index.get(ros_topic(topic), [])
        k = bisect.bisect_left(where, before)
        return where[k - 1] if k > 0 else None

    def following(self, topic: str, at: int) -> int | None:
        """Index of the first message of `topic` at or after index `at`, None if none."""
        where = self.index.get(ros_topic(topic), [])
        k = bisect.bisect_left(where, at)
        return where[k] if k < len(where) else None

    def count(self, topic: str) -> int:
        """How many messages of `topic` the bag holds."""
        return len(self.index.get(ros_topic(topic), []))
