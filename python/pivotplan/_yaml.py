"""Schema checks for the YAML data files: every error names the file and the field."""
from __future__ import annotations

import math
import numbers
import re
import reprlib
from pathlib import Path
from typing import Any

import numpy as np
import yaml


class SchemaError(ValueError):
    """A data file does not match its schema; the message names the file and field."""


# Numbers YAML 1.1 reads as strings ("1e6", "-2.5E-3"): accepted as numbers, as YAML 1.2 does.
_FLOAT_TEXT = re.compile(r"^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)$")


# Error messages echo a bad value bounded: a few aliases make a 500-byte file a value whose repr
# is hundreds of MB.
_ECHO_LIMIT = 80
_echo_repr = reprlib.Repr()
_echo_repr.maxlevel = 3
_echo_repr.maxlist = _echo_repr.maxtuple = _echo_repr.maxset = 10
_echo_repr.maxdict = 6
_echo_repr.maxstring = _echo_repr.maxother = _echo_repr.maxlong = _ECHO_LIMIT


def show(v: Any, limit: int = _ECHO_LIMIT) -> str:
    """repr(v) for an error message, at most `limit` characters (cut with "..."); bounded work
    however big or deeply nested v is."""
    text = _echo_repr.repr(v)
    return text if len(text) <= limit else text[:limit - 3] + "..."


def finite_number(v: Any, where: str, error: type = ValueError) -> float:
    """v as a float if it is a finite real number (not a bool), else `error` "<where>: expected a
    finite number, got <v>". The one check of a number read from a file or a call."""
    x = math.nan
    if isinstance(v, numbers.Real) and not isinstance(v, (bool, np.bool_)):
        try:
            x = float(v)
        except OverflowError:  # an int beyond the float range
            pass
    if not math.isfinite(x):
        raise error(f"{where}: expected a finite number, got {show(v)}")
    return x


# At most this many nodes once aliases are expanded, more than the file's own nodes: an alias
# bomb (ten lists of ten aliases of the previous, eight deep: 10^8 nodes from 500 bytes) is
# refused before anything walks it.
MAX_ALIAS_EXPANSION = 100_000


# libyaml's parser when PyYAML has it (8x faster on the scene files), else PyYAML's own.
_SafeLoader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


class _StrictLoader(_SafeLoader):
    """SafeLoader that refuses duplicate keys (the last would silently win) and nesting deeper
    than 64 levels (mappings in the constructor; with PyYAML's own parser every node while
    composing, before its recursion gets deep)."""

    def compose_node(self, parent, index):
        self._compose_depth = getattr(self, "_compose_depth", 0) + 1
        try:
            if self._compose_depth > 64:
                raise yaml.composer.ComposerError(None, None, "nested deeper than 64 levels",
                                                  self.peek_event().start_mark)
            return super().compose_node(parent, index)
        finally:
            self._compose_depth -= 1

    def get_single_node(self):
        node = super().get_single_node()
        if node is not None:
            _check_alias_expansion(node)
        return node


def _check_alias_expansion(root) -> None:
    """Refuse a document whose aliases expand it by more than MAX_ALIAS_EXPANSION nodes, or
    refer to themselves (infinite expansion). Iterative, each distinct node visited once."""
    expanded: dict[int, int] = {}  # id(node) -> node count with aliases expanded
    open_ids: set[int] = set()
    stack = [(root, False)]
    while stack:
        node, done = stack.pop()
        key = id(node)
        children = _children(node)
        if done:
            open_ids.discard(key)
            n = 1 + sum(expanded[id(c)] for c in children)
            expanded[key] = n
            if n - len(expanded) > MAX_ALIAS_EXPANSION:
                raise yaml.composer.ComposerError(
                    None, None, f"aliases expand to more than {MAX_ALIAS_EXPANSION} nodes "
                    "beyond the file's own (an alias bomb?)", node.start_mark)
            continue
        if key in expanded:
            continue
        if key in open_ids:
            raise yaml.composer.ComposerError(None, None, "an alias refers to the node that "
                                              "contains it (a recursive structure)",
                                              node.start_mark)
        open_ids.add(key)
        stack.append((node, True))
        for c in children:
            if id(c) in open_ids:
                raise yaml.composer.ComposerError(None, None, "an alias refers to the node "
                                                  "that contains it (a recursive structure)",
                                                  c.start_mark)
            if id(c) not in expanded:
                stack.append((c, False))


def _children(node) -> list:
    if isinstance(node, yaml.SequenceNode):
        return node.value
    if isinstance(node, yaml.MappingNode):
        return [x for pair in node.value for x in pair]
    return []


def _mapping(loader, node, deep=False):
    if not hasattr(loader, "_depth"):
        loader._depth = 0
    loader._depth += 1
    try:
        if loader._depth > 64:
            raise yaml.constructor.ConstructorError(None, None, "nested deeper than 64 levels",
                                                    node.start_mark)
        seen = set()
        for key_node, _ in node.value:
            key = loader.construct_object(key_node, deep=deep)
            if key in seen:
                raise yaml.constructor.ConstructorError(
                    None, None, f"duplicate key {show(key)}", key_node.start_mark)
            seen.add(key)
        return _SafeLoader.construct_mapping(loader, node, deep=deep)
    finally:
        loader._depth -= 1


_StrictLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _mapping)


def _int(loader, node):
    try:
        return _SafeLoader.construct_yaml_int(loader, node)
    except ValueError:  # Python refuses ints of more than 4300 digits
        raise yaml.constructor.ConstructorError(None, None, "an integer too long to read",
                                                node.start_mark) from None


_StrictLoader.add_constructor("tag:yaml.org,2002:int", _int)


def load_yaml(path: str | Path) -> Any:
    path = Path(path)
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise FileNotFoundError(f"{path}: cannot be read ({exc.strerror})") from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise SchemaError(f"{path}: not a text file (byte {exc.start} is not UTF-8)") from None
    _check_flow_depth(text, path)
    try:
        return yaml.load(text, Loader=_StrictLoader)
    except RecursionError:
        raise SchemaError(f"{path}: nested too deeply") from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        raise SchemaError(f"{path}: not valid YAML{where}: {getattr(exc, 'problem', exc)}") from None


def _check_flow_depth(text: str, path: Path, limit: int = 64) -> None:
    """Refuse more than `limit` unclosed '[' / '{' before PyYAML parses them: its own scanner is
    quadratic in the number of open flow collections (3000 '[' took 5 s). With libyaml the
    tokens are counted (a bracket in a quoted, plain or block scalar or a comment is text);
    without it, a character scan skips quoted scalars and comments."""
    if text.count("[") + text.count("{") <= limit:
        return
    if _SafeLoader is yaml.SafeLoader:
        _check_flow_depth_chars(text, path, limit)
        return
    opening = (yaml.FlowSequenceStartToken, yaml.FlowMappingStartToken)
    closing = (yaml.FlowSequenceEndToken, yaml.FlowMappingEndToken)
    depth = 0
    try:
        for token in yaml.scan(text, Loader=_SafeLoader):
            if isinstance(token, opening):
                depth += 1
                if depth > limit:
                    raise SchemaError(f"{path}: nested deeper than {limit} levels at line "
                                      f"{token.start_mark.line + 1}")
            elif isinstance(token, closing):
                depth = max(0, depth - 1)
    except yaml.YAMLError as exc:  # libyaml's own limit (1000 levels), else left to the load
        mark = getattr(exc, "problem_mark", None)
        if mark is not None and "nesting depth" in str(getattr(exc, "problem", "")):
            raise SchemaError(f"{path}: nested deeper than {limit} levels at line "
                              f"{mark.line + 1}") from None


def _check_flow_depth_chars(text: str, path: Path, limit: int) -> None:
    """_check_flow_depth without libyaml: quoted scalars and comments are skipped (a quote counts
    where a scalar can start); a block scalar's brackets count."""
    depth, quote, comment, line, prev = 0, "", False, 1, "\n"
    for ch in text:
        if ch == "\n":
            line += 1
            comment = False
        if comment:
            prev = ch
            continue
        if quote:
            if ch == quote and prev != "\\":
                quote = ""
        elif ch in "\"'" and prev in " \t\n[{,:":
            quote = ch
        elif ch == "#" and prev in " \t\n":
            comment = True
        elif ch in "[{":
            depth += 1
            if depth > limit:
                raise SchemaError(f"{path}: nested deeper than {limit} levels at line {line}")
        elif ch in "]}":
            depth = max(0, depth - 1)
        prev = ch


class Fields:
    """Typed access to one mapping of a data file, with errors naming `where.field`."""

    def __init__(self, data: Any, where: str):
        if not isinstance(data, dict):
            raise SchemaError(f"{where}: expected a mapping, got {type(data).__name__}")
        self.data = data
        self.where = where
        self._used: set[str] = set()

    def has(self, key: str) -> bool:
        return key in self.data

    def _get(self, key: str, default: Any) -> Any:
        self._used.add(key)
        if key not in self.data:
            if default is _REQUIRED:
                raise SchemaError(f"{self.where}.{key}: missing")
            return default
        return self.data[key]

    def number(self, key: str, default: Any = None, *, positive: bool = False,
               nonnegative: bool = False) -> float:
        v = _as_number(self._get(key, _REQUIRED if default is None else default))
        finite_number(v, f"{self.where}.{key}", SchemaError)  # v itself in the messages below
        if positive and not v > 0:
            raise SchemaError(f"{self.where}.{key}: must be > 0, got {show(v)}")
        if nonnegative and not v >= 0:
            raise SchemaError(f"{self.where}.{key}: must be >= 0, got {show(v)}")
        return float(v)

    def vector(self, key: str, n: int, default: Any = None) -> list[float]:
        v = self._get(key, _REQUIRED if default is None else default)
        if not isinstance(v, (list, tuple)) or len(v) != n:
            raise SchemaError(f"{self.where}.{key}: expected a list of {n} numbers, got {show(v)}")
        return [finite_number(_as_number(x), f"{self.where}.{key}[{i}]", SchemaError)
                for i, x in enumerate(v)]

    def version(self, key: str = "version", supported: int = 1) -> int:
        """The file format version: `supported` (the default when absent), anything else is
        refused."""
        v = self._get(key, supported)
        if isinstance(v, bool) or v != supported:
            raise SchemaError(f"{self.where}.{key}: version {show(v)} is not supported "
                              f"(this pivotplan reads version {supported})")
        return supported

    def string(self, key: str, default: Any = None, choices: tuple[str, ...] | None = None) -> str:
        v = self._get(key, _REQUIRED if default is None else default)
        if not isinstance(v, str):
            raise SchemaError(f"{self.where}.{key}: expected a string, got {show(v)}")
        if choices and v not in choices:
            raise SchemaError(f"{self.where}.{key}: {show(v)} is not one of {', '.join(choices)}")
        return v

    def mapping(self, key: str, default: Any = None) -> "Fields":
        return Fields(self._get(key, _REQUIRED if default is None else default),
                      f"{self.where}.{key}")

    def raw(self, key: str, default: Any = None) -> Any:
        return self._get(key, _REQUIRED if default is None else default)

    def names(self) -> list[str]:
        """The keys of a mapping whose keys are names (objects, spots, links): each must be a
        non-empty string. YAML reads an unquoted 1 as a number and ~ as null, which str() would
        turn into "1" (merging with a quoted "1") and "None"."""
        for key in self.data:
            if not isinstance(key, str):
                raise SchemaError(f"{self.where}: key {show(key)} is a {_yaml_type(key)}, not a "
                                  f"name (a string; in YAML, quote it)")
            if not key.strip():
                raise SchemaError(f"{self.where}: key {key!r} is an empty name")
        return list(self.data)

    def check_unknown(self) -> None:
        unknown = sorted(set(self.data) - self._used, key=str)  # keys may be str and int
        if unknown:
            names = ", ".join(k if isinstance(k, str) and len(k) <= _ECHO_LIMIT else show(k)
                              for k in unknown)
            raise SchemaError(f"{self.where}: unknown field(s) {names}")


_REQUIRED = object()


def _yaml_type(v: Any) -> str:
    return {type(None): "null", bool: "boolean", int: "number", float: "number"}.get(
        type(v), type(v).__name__)


def _as_number(v: Any) -> Any:
    if isinstance(v, str) and _FLOAT_TEXT.match(v.strip()):
        return float(v)
    return v
