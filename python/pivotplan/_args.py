"""argparse ``type=`` functions that refuse a bad value with a message naming the bound; argparse
puts the option in front ("argument --port: must be an integer in [0, 65535], got '99999'")."""
from __future__ import annotations

import argparse
import math


def integer(lo: int | None = None, hi: int | None = None):
    """An int in [lo, hi] (either bound optional)."""
    def parse(text: str) -> int:
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected an integer, got {text!r}") from None
        if (lo is not None and v < lo) or (hi is not None and v > hi):
            raise argparse.ArgumentTypeError(f"must be an integer {_range(lo, hi, '[', ']')}, "
                                             f"got {text!r}")
        return v
    parse.__name__ = "integer"  # argparse names the type in "invalid <name> value"
    return parse


def number(lo: float | None = None, hi: float | None = None, *, lo_open: bool = False,
           hi_open: bool = False):
    """A finite float in the range [lo, hi] ((lo, ... with lo_open; ..., hi) with hi_open;
    either bound optional). nan and inf are refused."""
    def parse(text: str) -> float:
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
        bad = (not math.isfinite(v)
               or (lo is not None and (v <= lo if lo_open else v < lo))
               or (hi is not None and (v >= hi if hi_open else v > hi)))
        if bad:
            within = _range(lo, hi, "(" if lo_open else "[", ")" if hi_open else "]")
            raise argparse.ArgumentTypeError(f"must be a finite number{' ' + within if within else ''}, "
                                             f"got {text!r}")
        return v
    parse.__name__ = "number"
    return parse


def nonempty(text: str) -> str:
    """A string that is not empty (or only blanks)."""
    if not text.strip():
        raise argparse.ArgumentTypeError("must not be empty")
    return text


def _range(lo, hi, left: str, right: str) -> str:
    if lo is not None and hi is not None:
        return f"in {left}{lo:g}, {hi:g}{right}"
    if lo is not None:
        return f"{'>' if left == '(' else '>='} {lo:g}"
    if hi is not None:
        return f"{'<' if right == ')' else '<='} {hi:g}"
    return ""
