"""A DDS participant on one ROS 2 domain, on the loopback interface unless told otherwise.

Local-only by default (the project's rule for anything on a network): Cyclone DDS is given
one interface (127.0.0.1), multicast off, and localhost as its only peer, so nothing leaves
this machine. A cell on a robot network is reached by naming that interface's address in
the cell's `ros2.interface` (or `--interface` of `shelfbot ros2 sim-driver`).
Topics carry ROS 2 names: "rt/" + the ROS topic name, the ROS 2 DDS convention.
"""

from __future__ import annotations

from cyclonedds.core import DDSException
from cyclonedds.domain import Domain, DomainParticipant
from cyclonedds.internal import InvalidSample
from cyclonedds.pub import DataWriter
from cyclonedds.qos import Policy, Qos
from cyclonedds.sub import DataReader
from cyclonedds.topic import Topic

from runner.api.config import Ros2Config
from runner.api.exceptions import BackendConnectionError

LOOPBACK = "127.0.0.1"
# The UDP receive buffer asked for (the kernel grants up to net.core.rmem_max): Cyclone's 1 MiB
# default held half an RGB-D frame pair; a client busy for a moment then lost wrench samples
# behind the images (UDP RcvbufErrors) and its watchdog stopped the job.
RECEIVE_BUFFER = "16MiB"


def cyclone_config(interface: str = LOOPBACK) -> str:
    """The Cyclone DDS XML configuration for one interface (peers only localhost on the loopback),
    asking for a RECEIVE_BUFFER socket receive buffer."""
    loopback = interface in (LOOPBACK, "localhost", "lo")
    multicast = "false" if loopback else "default"
    peers = '<Peers><Peer Address="localhost"/></Peers>' if loopback else ""
    return (
        '<CycloneDDS><Domain Id="any"><General><Interfaces>'
        f'<NetworkInterface address="{interface}"/></Interfaces>'
        f"<AllowMulticast>{multicast}</AllowMulticast></General>"
        f'<Internal><SocketReceiveBufferSize min="default" max="{RECEIVE_BUFFER}"/></Internal>'
        f"<Discovery>{peers}<ParticipantIndex>auto</ParticipantIndex>"
        "<MaxAutoParticipantIndex>100</MaxAutoParticipantIndex></Discovery>"
        "</Domain></CycloneDDS>"
    )


def qos(reliability: str, depth: int) -> Qos:
    """DDS QoS of a stream: reliability ("reliable"/"best_effort"), keep-last `depth`, volatile."""
    kind = Policy.Reliability.Reliable(0) if reliability == "reliable" else None
    policies = [Policy.History.KeepLast(depth), Policy.Durability.Volatile]
    return Qos(kind or Policy.Reliability.BestEffort, *policies)


def _configured(domain_id: int, interface: str) -> Domain | None:
    """The domain configured for `interface`; None when this process has configured it already
    (a driver and a client in one process: its participants share the first configuration)."""
    try:
        return Domain(domain_id, cyclone_config(interface))
    except DDSException as exc:
        if exc.code != DDSException.DDS_RETCODE_PRECONDITION_NOT_MET:
            raise
        return None


class Participant:
    """One DDS domain participant; makes ROS 2 topics' readers and writers."""

    def __init__(self, domain_id: int, interface: str = LOOPBACK) -> None:
        try:
            self._domain = _configured(domain_id, interface)
            self.dds = DomainParticipant(domain_id)
        except DDSException as exc:  # a bad interface address, a domain id out of range
            raise BackendConnectionError("ros2", f"DDS domain {domain_id}: {exc}") from exc
        self.domain_id = domain_id
        self._topics: dict[str, Topic] = {}

    @classmethod
    def of(cls, config: Ros2Config) -> Participant:
        """The participant a cell's `ros2:` block names."""
        return cls(config.domain_id, config.interface)

    def topic(self, name: str, datatype: type) -> Topic:
        """The DDS topic of the ROS 2 topic `name` (e.g. "joint_states" -> "rt/joint_states")."""
        key = "rt/" + name.lstrip("/")
        if key not in self._topics:
            self._topics[key] = Topic(self.dds, key, datatype)
        return self._topics[key]

    def writer(self, name: str, datatype: type, stream_qos: Qos) -> DataWriter:
        """A writer on the ROS 2 topic `name`."""
        return DataWriter(self.dds, self.topic(name, datatype), qos=stream_qos)

    def reader(self, name: str, datatype: type, stream_qos: Qos) -> DataReader:
        """A reader on the ROS 2 topic `name`."""
        return DataReader(self.dds, self.topic(name, datatype), qos=stream_qos)


def take(reader: DataReader, n: int = 64) -> list:
    """The data samples waiting on `reader`, oldest first (instance-state notices left out: a
    writer that leaves sends one)."""
    return [m for m in reader.take(N=n) if not isinstance(m, InvalidSample)]
