"""Device specs: each scheme parses to its parts; every malformed spec names what is wrong."""
import pytest

from pivotplan.io import parse_spec


def test_specs_parse_to_their_parts():
    s = parse_spec("serial:///dev/ttyUSB0?baud=115200")
    assert (s.scheme, s.target, s.option("baud")) == ("serial", "/dev/ttyUSB0", 115200)
    assert parse_spec("serial:///dev/ttyACM1").option("baud") == 1_000_000
    t = parse_spec("tcp://192.168.1.20:1000")
    assert (t.scheme, t.target, t.port) == ("tcp", "192.168.1.20", 1000)
    c = parse_spec("can://can0?id=0x100")
    assert (c.scheme, c.target, c.option("id")) == ("can", "can0", 256)


@pytest.mark.parametrize("spec, needle", [
    ("ttyUSB0", "expected"),
    ("usb:///dev/x", "unknown scheme"),
    ("serial://dev/ttyUSB0", "absolute device path"),
    ("serial:///dev/ttyUSB0?baud=fast", "baud='fast'"),
    ("serial:///dev/ttyUSB0?parity=1", "unknown option 'parity'"),
    ("tcp://host", "missing port"),
    ("tcp://host:99999", "port"),
    ("can://can0", "missing id"),
    ("can://can0?id=0x40000000", "outside"),
    # no timeout option (the deadlines are reply_timeout_ms / command_timeout_ms)
    ("tcp://host:1000?timeout_ms=5", "unknown option 'timeout_ms'"),
    ("can://can0?id=1&timeout_ms=5", "unknown option 'timeout_ms'"),
])
def test_bad_specs_name_the_problem(spec, needle):
    with pytest.raises(ValueError, match=needle):
        parse_spec(spec)
