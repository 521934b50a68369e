"""The client of ``pivotplan-rt``'s UNIX socket: one request line, one JSON reply line
(the protocol is in docs_rt.md). Every method sends one request and returns the reply as a
dict; a reply ``{"ok": false, "error": ...}`` raises :class:`RtError` with the server's text."""
from __future__ import annotations

import json
import socket
import time

import numpy as np


class RtError(RuntimeError):
    """pivotplan-rt refused a request; the message is the server's error text."""


def _num(x) -> str:
    x = float(x)
    if not np.isfinite(x):
        raise ValueError(f"not a finite number: {x!r}")
    return repr(x)


def _command_name(command) -> str:
    if isinstance(command, str):
        return command
    from .. import _core
    return _core.command_name(command)


class Client:
    """A connection to pivotplan-rt's socket. timeout: seconds to wait for a reply (the loop
    answers within a period, motions of the gripper within its command timeout)."""

    def __init__(self, socket_path, timeout: float = 30.0):
        self.path = str(socket_path)
        self._sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        self._sock.settimeout(timeout)
        self._sock.connect(self.path)
        self._buf = b""

    @classmethod
    def wait(cls, socket_path, timeout: float = 30.0, **kw) -> "Client":
        """Connect, retrying until the socket accepts (or TimeoutError after `timeout` s)."""
        end = time.monotonic() + timeout
        while True:
            try:
                return cls(socket_path, **kw)
            except (FileNotFoundError, ConnectionRefusedError):
                if time.monotonic() > end:
                    raise TimeoutError(f"pivotplan-rt socket {socket_path}: nobody listening "
                                       f"after {timeout} s") from None
                time.sleep(0.02)

    # --- the wire ----------------------------------------------------------------------
    def _readline(self) -> bytes:
        while b"\n" not in self._buf:
            chunk = self._sock.recv(65536)
            if not chunk:
                raise ConnectionError(f"pivotplan-rt closed the socket {self.path}")
            self._buf += chunk
        line, self._buf = self._buf.split(b"\n", 1)
        return line

    def request(self, text: str) -> dict:
        """Send one request (one line, or an events block) and return its reply."""
        self._sock.sendall(text.encode("ascii") + b"\n")
        reply = json.loads(self._readline())
        if not reply.get("ok", False):
            raise RtError(reply.get("error", "request failed"))
        return reply

    # --- commands ------------------------------------------------------------------------
    def grasp(self, force: float | None = None) -> dict:
        """Close until contact, then ramp to force [N] (None: the configured grasp force)."""
        return self.request("grasp" if force is None else f"grasp {_num(force)}")

    def hold(self, force: float) -> dict:
        """Hold a constant grasp force [N]."""
        return self.request(f"hold {_num(force)}")

    def slip_avoidance(self, dynamic: bool = False) -> dict:
        """Slipping avoidance (static part; dynamic=True adds the slip observer's part)."""
        return self.request("slip_avoidance_dynamic" if dynamic else "slip_avoidance")

    def pivot(self) -> dict:
        """Gripper pivoting (the torque-free minimum force)."""
        return self.request("pivot")

    def release(self) -> dict:
        """Ramp the force down, then open."""
        return self.request("release")

    def open(self) -> dict:
        """Open at once."""
        return self.request("open")

    def ack(self) -> dict:
        """Acknowledge a gripper fault (sends AckFault)."""
        return self.request("ack")

    def rebias(self, wait: float | None = 5.0) -> dict:
        """Take the sensors' bias again (fingers open, nothing touching). The loop refuses
        `grasp` until every sensor is biased; with `wait` [s] this returns once they are (the
        status then), or raises TimeoutError after that long. wait=None: return at once."""
        reply = self.request("rebias")
        if wait is None:
            return reply
        end = time.monotonic() + wait
        while True:
            status = self.status()
            if all(s["biased"] for s in status["sensors"]):
                return status
            if time.monotonic() > end:
                raise TimeoutError(f"pivotplan-rt {self.path}: the sensors took no bias in "
                                   f"{wait} s (status: {status['sensors']})")
            time.sleep(0.01)

    def status(self) -> dict:
        """The loop's status (state, mode, force, lateness, sensors, gripper, events, ...)."""
        return self.request("status")

    def set_object(self, name: str | None = None, *, mu: float | None = None) -> dict:
        """Another object of the knowledge base by name, or the current one with another mu
        (fingers open only)."""
        if (name is None) == (mu is None):
            raise ValueError("set_object: give a name or mu=, not both")
        return self.request(f"object {name}" if name is not None else f"object mu={_num(mu)}")

    def load_events(self, planned_q, events) -> dict:
        """Load a plan's switch events: planned_q (samples x joints [rad or m], the joints the
        switch hears, no pivot joint) and events (GraspCommandEvent or (t, command, value,
        sample) tuples; command a GraspCommand or its name)."""
        q = np.atleast_2d(np.asarray(planned_q, float))
        rows = []
        for e in events:
            if hasattr(e, "command"):
                t, c, v, s = e.t, e.command, e.value, e.sample
            else:
                t, c, v, s = e
            rows.append(f"{_num(t)} {_command_name(c)} {_num(v)} {int(s)}")
        lines = [f"events {q.shape[0]} {q.shape[1]} {len(rows)}"]
        lines += [" ".join(_num(x) for x in row) for row in q]
        return self.request("\n".join(lines + rows))

    def fire(self, mode: str) -> dict:
        """Fire the loaded events from the joint states ("joints"), the loop's clock from now
        ("time") or not ("off")."""
        if mode not in ("joints", "time", "off"):
            raise ValueError(f"fire: mode must be joints, time or off, got {mode!r}")
        return self.request(f"fire {mode}")

    def joint_state(self, t: float, q) -> dict:
        """One measured joint state: t [s], q [rad or m]; the reply says whether an event
        fired (``fired``, ``event``)."""
        return self.request("q " + " ".join(_num(x) for x in [t, *np.ravel(q)]))

    def shutdown(self) -> dict:
        """Safe stop (as SIGTERM): the last safe force once more, the gripper disconnect."""
        return self.request("shutdown")

    def close(self) -> None:
        self._sock.close()

    def __enter__(self) -> "Client":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
