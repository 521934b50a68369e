"""Device specs: ``serial://DEVICE?baud=N``, ``tcp://HOST:PORT``, ``can://IFACE?id=N``."""
from __future__ import annotations

from dataclasses import dataclass, field
from urllib.parse import parse_qs, urlsplit

_DEFAULTS = {"serial": {"baud": 1_000_000}, "tcp": {}, "can": {}}
# No timeout option: the deadlines are the drivers' (and the rt config's) reply_timeout_ms and
# command_timeout_ms.
_ALLOWED = {"serial": {"baud"}, "tcp": set(), "can": {"id"}}


@dataclass(frozen=True)
class DeviceSpec:
    """A parsed spec. scheme: serial, tcp or can; target: the device path, host or interface;
    port: TCP port (0 otherwise); options: the query values as ints (baud [bit/s], id, ...)."""

    scheme: str
    target: str
    port: int = 0
    options: dict = field(default_factory=dict)
    text: str = ""

    def option(self, name: str, default=None):
        return self.options.get(name, default)


def _int(value: str, spec: str, name: str) -> int:
    try:
        return int(value, 0)
    except ValueError:
        raise ValueError(f"device spec {spec!r}: {name}={value!r} is not an integer") from None


def parse_spec(spec: str) -> DeviceSpec:
    """Parse and check a device spec; ValueError naming the part that is wrong."""
    if not isinstance(spec, str) or "://" not in spec:
        raise ValueError(f"device spec {spec!r}: expected serial://DEVICE?baud=N, "
                         f"tcp://HOST:PORT or can://IFACE?id=N")
    u = urlsplit(spec)
    scheme = u.scheme.lower()
    if scheme not in _DEFAULTS:
        raise ValueError(f"device spec {spec!r}: unknown scheme {u.scheme!r} "
                         f"(serial, tcp, can)")
    query = parse_qs(u.query, keep_blank_values=True, strict_parsing=False)
    options = dict(_DEFAULTS[scheme])
    for key, values in query.items():
        if key not in _ALLOWED[scheme]:
            raise ValueError(f"device spec {spec!r}: unknown option {key!r} for {scheme} "
                             f"(allowed: {', '.join(sorted(_ALLOWED[scheme])) or 'none'})")
        if len(values) != 1:
            raise ValueError(f"device spec {spec!r}: option {key!r} given {len(values)} times")
        options[key] = _int(values[0], spec, key)
    if scheme == "serial":
        target = (u.netloc + u.path) or ""
        if not target.startswith("/"):
            raise ValueError(f"device spec {spec!r}: expected an absolute device path, "
                             f"e.g. serial:///dev/ttyUSB0")
        if options["baud"] <= 0:
            raise ValueError(f"device spec {spec!r}: baud must be > 0")
        return DeviceSpec(scheme, target, 0, options, spec)
    if scheme == "tcp":
        if not u.hostname:
            raise ValueError(f"device spec {spec!r}: missing host")
        try:
            port = u.port
        except ValueError:
            raise ValueError(f"device spec {spec!r}: port is not a number in 0-65535") from None
        if port is None or port == 0:
            raise ValueError(f"device spec {spec!r}: missing port (the WSG default is 1000)")
        return DeviceSpec(scheme, u.hostname, port, options, spec)
    iface = u.netloc
    if not iface or u.path not in ("", "/"):
        raise ValueError(f"device spec {spec!r}: expected can://IFACE?id=N")
    if "id" not in options:
        raise ValueError(f"device spec {spec!r}: missing id (the CAN identifier)")
    if not 0 <= options["id"] <= 0x1FFFFFFF:
        raise ValueError(f"device spec {spec!r}: id {options['id']:#x} is outside 0-0x1FFFFFFF")
    return DeviceSpec(scheme, iface, 0, options, spec)
