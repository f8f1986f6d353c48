"""The eye-in-hand camera's three streams (colour, aligned depth, CameraInfo) and the wait for
a frame taken after a moment: a frame from before a motion ended must not be judged after it.

Each frame handed out is given once to `recorder(topic, message)` (the bag), when one is set.
"""

from __future__ import annotations

from collections.abc import Callable

from runner.backends.ros2 import conversions as conv
from runner.backends.ros2 import messages as msg
from runner.backends.ros2.exceptions import StaleFrameError
from runner.backends.ros2.input_stream import InputStream
from runner.backends.ros2.loop_clock import LoopClock

WAIT_STEP = 0.002  # [s] between looks for a new frame


class RgbdStream:
    """The latest colour + depth + info of one camera (`ros2.camera` topics)."""

    def __init__(self, topics, link, sensor_qos) -> None:
        self.topics = topics
        kinds = ((topics.rgb, msg.Image), (topics.depth, msg.Image), (topics.info, msg.CameraInfo))
        self.streams = {
            t: InputStream(t, link.reader(t, kind, sensor_qos), topics.timeout) for t, kind in kinds
        }
        self.recorder: Callable[[str, object], None] | None = None
        self._handed_out: object | None = None

    def fresh(self, since: float) -> bool:
        """Colour and depth stamped at or after `since` [s, the stamps' clock] have come."""
        if any(s.poll() is None for s in self.streams.values()):
            return False
        stamps = (self.streams[t].latest.header.stamp for t in (self.topics.rgb, self.topics.depth))
        return all(conv.seconds(s) >= since for s in stamps)

    def wait(self, since: float, while_waiting: Callable[[float], None]) -> tuple:
        """(rgb, depth, info) messages of the first frame stamped at or after `since` [s];
        StaleFrameError after `timeout` [s] of waiting (wall clock)."""
        waited = LoopClock(tolerance=float("inf"))
        while not self.fresh(since):
            if waited.now() > self.topics.timeout:
                raise StaleFrameError(self.topics.rgb, self.topics.timeout)
            waited.advance(WAIT_STEP, while_waiting)
        frame = tuple(self.streams[t].latest for t in self.streams)
        self._record(frame)
        return frame

    def _record(self, frame: tuple) -> None:
        if self.recorder is not None and self._handed_out is not frame[0]:
            for topic, message in zip(self.streams, frame):
                self.recorder(topic, message)
        self._handed_out = frame[0]
