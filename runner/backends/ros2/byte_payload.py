"""Image payloads (sequence<uint8>) serialized as one block of bytes instead of one int per pixel.

The cyclonedds binding packs a `sequence[uint8]` element by element (about 0.1 s for a VGA frame);
this machine writes the same CDR (a uint32 length, then the bytes) in one copy and reads it back
as `bytes`. The type object, hence what ROS 2 nodes see, is unchanged.
"""

from __future__ import annotations

from cyclonedds.idl._machinery import PlainCdrV2SequenceOfPrimitiveMachine
from cyclonedds.idl._support import Buffer
from cyclonedds.idl.types import uint8


class BytePayloadMachine(PlainCdrV2SequenceOfPrimitiveMachine):
    """sequence<uint8> <-> bytes, one copy each way."""

    def serialize(self, buffer: Buffer, value, serialize_kind=None, key_enabled=None) -> None:
        buffer.align(4)
        buffer.write("I", 4, len(value))
        buffer.write_bytes(bytes(value))

    def deserialize(self, buffer: Buffer, deserialize_kind=None, key_enabled=None) -> bytes:
        buffer.align(4)
        return buffer.read_bytes(buffer.read("I", 4))


def fast_bytes(datatype: type, member: str) -> type:
    """`datatype` with its sequence<uint8> `member` packed by BytePayloadMachine; returns it."""
    idl = datatype.__idl__
    idl.populate()
    for machine in (idl.v1_machine, idl.v2_machine):
        machine.members_machines[member] = BytePayloadMachine(uint8)
    return datatype
