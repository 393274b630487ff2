"""The wire protocol of simserver (docs/protocol.md): a 4-byte big-endian
length, then one Envelope of proto/fetchworld.proto. FetchWorldEnv (env.py)
puts the Gymnasium API on it.
"""

import socket
import struct

from ._wire import wire

PROTOCOL_MAJOR = 1
PROTOCOL_MINOR = 4
MAX_FRAME_BYTES = 16 << 20  # what the server may send


class ServerError(Exception):
    """An Error envelope from the server; fatal ones close the connection."""


class Client:
    def __init__(self, host="127.0.0.1", port=None, timeout=5.0):
        self._sock = socket.create_connection((host, port), timeout=timeout)
        self._sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        self._buffer = b""
        self._next_id = 1
        self._pending = []  # envelopes received while waiting for something else

    def close(self):
        self._sock.close()

    def send_envelope(self, envelope):
        data = envelope.SerializeToString()
        self._sock.sendall(struct.pack(">I", len(data)) + data)

    def _read_envelope(self):
        while True:
            if len(self._buffer) >= 4:
                (length,) = struct.unpack(">I", self._buffer[:4])
                if length > MAX_FRAME_BYTES:
                    raise ServerError(f"frame of {length} bytes exceeds the limit")
                if len(self._buffer) >= 4 + length:
                    envelope = wire.Envelope()
                    envelope.ParseFromString(self._buffer[4 : 4 + length])
                    self._buffer = self._buffer[4 + length :]
                    return envelope
            chunk = self._sock.recv(65536)
            if not chunk:
                raise ConnectionError("the server closed the connection")
            self._buffer += chunk

    def receive(self):
        """The next envelope: a percept, a reply or an error."""
        if self._pending:
            return self._pending.pop(0)
        envelope = self._read_envelope()
        if envelope.HasField("error") and envelope.error.fatal:
            raise ServerError(envelope.error.message)
        return envelope

    def hello(self, role=wire.ROLE_AGENT, name="python", vision=wire.VISION_OBJECT, token=""):
        """Says Hello; returns the Welcome, or raises ServerError."""
        envelope = wire.Envelope(protocol_major=PROTOCOL_MAJOR, request_id=self._take_id())
        envelope.hello.protocol_major = PROTOCOL_MAJOR
        envelope.hello.protocol_minor = PROTOCOL_MINOR
        envelope.hello.role = role
        envelope.hello.name = name
        envelope.hello.options.vision = vision
        envelope.hello.options.token = token
        self.send_envelope(envelope)
        while True:
            reply = self._read_envelope()
            if reply.HasField("welcome"):
                return reply.welcome
            if reply.HasField("error"):
                raise ServerError(reply.error.message)
            self._pending.append(reply)

    def send(self, command):
        """Sends a wire.Command; returns its request id."""
        envelope = wire.Envelope(protocol_major=PROTOCOL_MAJOR, request_id=self._take_id())
        envelope.command.CopyFrom(command)
        self.send_envelope(envelope)
        return envelope.request_id

    def await_reply(self, request_id):
        """The CommandReply to request_id; what comes before it waits for receive()."""
        while True:
            envelope = self._read_envelope()
            if envelope.HasField("reply") and envelope.request_id == request_id:
                return envelope.reply
            if envelope.HasField("error") and envelope.error.fatal:
                raise ServerError(envelope.error.message)
            self._pending.append(envelope)

    def next_percept(self):
        while True:
            envelope = self.receive()
            if envelope.HasField("percept"):
                return envelope.percept

    def _take_id(self):
        request_id = self._next_id
        self._next_id += 1
        return request_id


def wait():
    """The command that does nothing for a frame (and, in lockstep, ends the turn)."""
    command = wire.Command()
    command.wait.SetInParent()
    return command
