"""Input fuzzing of pivotplan's loaders and validators (used by test_fuzz_inputs.py).

Five kinds of input, each mutated from a valid one by a seeded generator (case i of kind k with
seed s is always the same input):

- ``urdf``: the bundled URDF with numbers replaced (nan, inf, garbage, negative, zero, huge,
  missing or extra tokens), elements deleted or duplicated, joint types changed, names clashed,
  deep chains and wide trees added, mesh collision elements added, bytes truncated or flipped;
- ``scene`` and ``knowledge``: the bundled scene / knowledge-base YAML with values replaced by
  other types and bad numbers, keys deleted, added or duplicated, versions changed, nesting,
  binary bytes and truncation;
- ``options``: PlannerOptions with random field values (a MotionPlanner is built with them);
- ``request``: plan_pick_and_place keyword fields, picks and places (spots, points, 4x4 frames)
  resolved and validated by the planner (Planner.request and the C++ request checks; nothing
  is planned).

The oracle: an input either loads completely or is refused with a ValueError (or a KeyError
for an unknown name) whose message names where (the file, the field). Loaded completely means,
checked against an independent reading of the same input (ElementTree for the URDF, plain
PyYAML for the data files, a table of the documented ranges for options and requests): every
link below the root is a body, every <collision> of those links is a collision geometry with
the file's dimensions, every joint has the file's type and finite values; every obstacle, spot
and object of a data file is there with the file's numbers; every accepted option or request
value is in its documented range and finite. Any other exception, or a silent drop or change,
is a failure.
"""
from __future__ import annotations

import copy
import math
import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

import pivotplan as pp
from pivotplan import _core
from pivotplan.robot_config import RobotConfig

DATA = Path(pp.__file__).parent / "data"
URDF = DATA / "urdf" / "donbot.urdf"
ROBOT_YAML = DATA / "urdf" / "donbot.yaml"
SCENES = sorted((DATA / "scenes").glob("*.yaml"))
OBJECTS = DATA / "objects.yaml"
MESH = DATA / "meshes" / "unit_cube.obj"
KINDS = ("urdf", "scene", "knowledge", "options", "request")
_CLoader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
_CDumper = getattr(yaml, "CSafeDumper", yaml.SafeDumper)
REFUSALS = (ValueError, KeyError)


@dataclass
class Outcome:
    kind: str
    case: int
    verdict: str  # "loaded", "refused" or "failure"
    mutation: str
    detail: str = ""


class Failure(Exception):
    """The oracle's verdict against the code under test."""


# -- bad values ----------------------------------------------------------------------------------
BAD_NUMBER_TEXT = ["nan", "NaN", "inf", "-inf", "Infinity", "1e999", "-1e999", "abc", "", " ",
                   "0x10", "1,5", "1..2", "--1", "1e", "0", "-0", "-1", "-0.5", "1e-320",
                   "1e300", "3.4e38", "+", "٣", "1 2", "nan nan nan", "0.1abc", "1_000"]


def bad_number_text(rng) -> str:
    if rng.random() < 0.7:
        return BAD_NUMBER_TEXT[rng.integers(len(BAD_NUMBER_TEXT))]
    return repr(float(rng.choice([-1, 1]) * 10.0 ** rng.uniform(-12, 12)))


def bad_value(rng):
    """A replacement for any YAML value: wrong types, bad numbers, odd strings."""
    pool = [math.nan, math.inf, -math.inf, 0, -1, -1e-9, 1e300, -1e300, 1e-320, True, False,
            None, "", "x", "1e6", "nan", ".inf", [], [1], [1, 2], [1, 2, 3, 4], {}, {"a": 1},
            2 ** 64, -(2 ** 63), 0.5, 3, "floor", "layer_0.60", [math.nan, 0, 0],
            [0, 0, math.inf], ["a", "b", "c"], [[1, 2, 3]], "\x00", "€" * 3]
    if rng.random() < 0.25:
        return float(rng.normal() * 10.0 ** rng.integers(-3, 4))
    return copy.deepcopy(pool[rng.integers(len(pool))])


# -- URDF --------------------------------------------------------------------------------------
NUMERIC_ATTRS = {"xyz", "rpy", "size", "radius", "length", "lower", "upper", "velocity",
                 "effort", "scale", "value", "ixx", "ixy", "ixz", "iyy", "iyz", "izz"}
JOINT_TYPES = ["revolute", "continuous", "prismatic", "fixed", "floating", "planar", "banana",
               ""]


def _elements(root):
    return [e for e in root.iter() if e is not root]


def _parents(root):
    return {c: p for p in root.iter() for c in p}


def _mutate_number(root, rng):
    cands = [(e, a) for e in root.iter() for a in e.attrib if a in NUMERIC_ATTRS]
    e, a = cands[rng.integers(len(cands))]
    tokens = e.attrib[a].split()
    r = rng.random()
    if r < 0.5 and tokens:
        tokens[rng.integers(len(tokens))] = bad_number_text(rng)
        e.attrib[a] = " ".join(tokens)
    elif r < 0.65 and tokens:
        e.attrib[a] = " ".join(tokens[:-1])  # a token missing
    elif r < 0.75:
        e.attrib[a] = " ".join(tokens + ["1"])  # one too many
    elif r < 0.85:
        del e.attrib[a]
    else:
        e.attrib[a] = bad_number_text(rng)
    return f"number {e.tag}.{a}={e.attrib.get(a, '<deleted>')!r}"


def _delete(root, rng):
    els = _elements(root)
    e = els[rng.integers(len(els))]
    _parents(root)[e].remove(e)
    return f"delete <{e.tag} {e.attrib.get('name', '')}>"


def _duplicate(root, rng):
    els = _elements(root)
    e = els[rng.integers(len(els))]
    parent = _parents(root)[e]
    parent.insert(list(parent).index(e) + 1, copy.deepcopy(e))
    return f"duplicate <{e.tag} {e.attrib.get('name', '')}>"


def _joint_type(root, rng):
    joints = root.findall("joint")
    j = joints[rng.integers(len(joints))]
    j.attrib["type"] = JOINT_TYPES[rng.integers(len(JOINT_TYPES))]
    return f"joint {j.attrib.get('name')} type={j.attrib['type']!r}"


def _rename(root, rng):
    names = [e.attrib["name"] for e in root.iter() if e.tag in ("link", "joint") and
             "name" in e.attrib]
    cands = [(e, a) for e in root.iter() for a in ("name", "link") if a in e.attrib and
             e.tag in ("link", "joint", "parent", "child")]
    e, a = cands[rng.integers(len(cands))]
    new = names[rng.integers(len(names))] if rng.random() < 0.7 else _choice(rng, ["", "x", " "])
    e.attrib[a] = new
    return f"rename <{e.tag}>.{a}={new!r}"


def _chain(root, rng):
    """A chain (or a fan) of links off a random link, each with a collision box."""
    links = [e.attrib["name"] for e in root.findall("link")]
    parent = links[rng.integers(len(links))]
    n = int(10 ** rng.uniform(0, 3.4))  # 1 .. 2500
    fan = rng.random() < 0.3
    for k in range(n):
        name = f"fz_{k}"
        link = ET.SubElement(root, "link", name=name)
        col = ET.SubElement(link, "collision")
        ET.SubElement(col, "origin", xyz="0 0 0.01", rpy="0 0 0")
        geo = ET.SubElement(col, "geometry")
        ET.SubElement(geo, "box", size="0.01 0.01 0.01")
        jt = "fixed" if rng.random() < 0.5 else JOINT_TYPES[rng.integers(3)]
        j = ET.SubElement(root, "joint", name=f"fz_j{k}", type=jt)
        ET.SubElement(j, "parent", link=parent if fan or k == 0 else f"fz_{k - 1}")
        ET.SubElement(j, "child", link=name)
        ET.SubElement(j, "origin", xyz="0 0 0.01", rpy="0 0 0")
        ET.SubElement(j, "axis", xyz="0 0 1")
        ET.SubElement(j, "limit", lower="-1", upper="1", velocity="1", effort="1")
    return f"{'fan' if fan else 'chain'} of {n} links off {parent}"


def _mesh(root, rng):
    links = root.findall("link")
    link = links[rng.integers(len(links))]
    col = ET.SubElement(link, "collision")
    geo = ET.SubElement(col, "geometry")
    fname = _choice(rng, [str(MESH), "file://" + str(MESH), "missing.stl", "package://nopkg/x.stl",
                        "", str(DATA / "objects.yaml")])
    mesh = ET.SubElement(geo, "mesh", filename=str(fname))
    if rng.random() < 0.6:
        scale = [f"{rng.uniform(0.01, 2):.3f}" for _ in range(3)]
        if rng.random() < 0.5:
            scale[rng.integers(3)] = bad_number_text(rng)
        mesh.attrib["scale"] = " ".join(scale)
    return f"mesh on {link.attrib.get('name')}: {fname} scale={mesh.attrib.get('scale')}"


def _geometry(root, rng):
    geos = root.findall(".//collision/geometry")
    g = geos[rng.integers(len(geos))]
    r = rng.random()
    if r < 0.3:
        for c in list(g):
            g.remove(c)
        return "empty <geometry>"
    if r < 0.6:
        ET.SubElement(g, _choice(rng, ["box", "sphere", "cylinder"]), size="0.1 0.1 0.1",
                      radius="0.1", length="0.1")
        return "two shapes in a <geometry>"
    for c in list(g):
        c.tag = _choice(rng, ["cone", "capsule", "Box", "mesh"])
    return "unknown or mis-spelt shape"


URDF_MUTATORS = [(_mutate_number, 0.4), (_delete, 0.12), (_duplicate, 0.1), (_joint_type, 0.1),
                 (_rename, 0.08), (_chain, 0.06), (_mesh, 0.06), (_geometry, 0.08)]


def _choice(rng, seq):
    """A random item of seq as the Python object it is (numpy's choice makes numpy scalars)."""
    return seq[int(rng.integers(len(seq)))]


def _pick(rng, weighted):
    w = np.array([p for _, p in weighted])
    return weighted[rng.choice(len(weighted), p=w / w.sum())][0]


def _byte_mutation(text: str, rng) -> tuple[str, str]:
    b = bytearray(text.encode())
    r = rng.random()
    if r < 0.4:
        k = int(rng.integers(len(b)))
        return b[:k].decode(errors="ignore"), f"truncate at {k}"
    k = int(rng.integers(len(b)))
    junk = bytes(rng.integers(0, 256, int(rng.integers(1, 8)), dtype=np.uint8))
    b[k:k] = junk
    return b.decode("latin-1"), f"insert {junk!r} at {k}"


class UrdfFuzz:
    def __init__(self, workdir: Path):
        self.text = URDF.read_text()
        self.tree = ET.fromstring(self.text)
        self.cfg = RobotConfig.load(ROBOT_YAML)
        self.options = self.cfg.options()
        self.options.cache_dir = str(workdir / "cache")
        self.path = workdir / "fuzz.urdf"

    def make(self, rng) -> tuple[str, str]:
        if rng.random() < 0.08:
            text, what = _byte_mutation(self.text, rng)
            return text, what
        root = copy.deepcopy(self.tree)
        done = [_pick(rng, URDF_MUTATORS)(root, rng) for _ in range(int(rng.integers(1, 4)))]
        return ET.tostring(root, encoding="unicode"), "; ".join(done)

    def run(self, rng) -> tuple[str, str]:
        text, what = self.make(rng)
        self.what = what
        self.path.write_text(text, encoding="utf-8", errors="surrogateescape")
        try:
            model = pp.RobotModel.from_urdf_options(str(self.path), self.cfg.root, self.cfg.tip,
                                                    self.options)
        except REFUSALS as exc:
            _named(exc, [str(self.path)], what)
            return "refused", what
        except Exception as exc:  # noqa: BLE001 - any other type is the finding
            raise Failure(f"{type(exc).__name__}: {exc}") from None
        _oracle(check_urdf_complete, model, text, self.cfg.root)
        return "loaded", what


def _floats(text: str | None, n: int, what: str) -> list[float]:
    """The file's numbers as Python reads them; a value the model accepted but Python cannot
    read as n finite numbers is a silent misreading. (Plain Python: numpy's per-call overhead
    dominated the oracle on long chains.)"""
    try:
        v = [float(t) for t in (text or "").split()]
    except ValueError:
        raise Failure(f"{what}: loaded, but {text!r} is not {n} numbers") from None
    if len(v) != n or not all(math.isfinite(x) for x in v):
        raise Failure(f"{what}: loaded, but {text!r} is not {n} finite numbers")
    return v


# Characters XML 1.0 forbids (TinyXML, urdfdom's parser, reads them; expat does not): mapped to
# private-use characters so that ElementTree can read the same file and names still compare.
_XML_BAD = {c: 0xE000 + c for c in [*range(0, 9), 11, 12, *range(14, 32)]}


def _xml_safe(text: str) -> str:
    return text.translate(_XML_BAD)


def _name(s: str) -> str:
    s = re.sub(r"[^A-Za-z0-9_:.\-]", "_", s)
    return s if re.match(r"[A-Za-z_:]", s) else "_" + s


def _xml_repair(text: str) -> str:
    """What TinyXML tolerates and expat does not, made well-formed without changing an element
    or attribute the loader reads: the XML declaration's content (skipped), '<!' opening no
    comment (an unknown node), '<' in an attribute value and a bare '&' (kept as text), '--' in
    a comment, characters no XML name may hold in names ('_': the loader refuses the names it
    reads misspelt; the others pass in both readings)."""
    text = _xml_safe(text)
    text = re.sub(r"^\s*<\?xml.*?\?>", "", text, count=1, flags=re.S)
    text = re.sub(r"<!(?!--|\[CDATA\[|DOCTYPE)[^>]*>", "", text)
    text = re.sub(r"<!--(.*?)-->", lambda m: "<!--" + m.group(1).replace("-", " ") + "-->",
                  text, flags=re.S)
    text = re.sub(r"&(?!#\d+;|#x[0-9a-fA-F]+;|[A-Za-z]+;)", "&amp;", text)
    text = re.sub(r"(=\s*)(\"[^\"]*\"|'[^']*')",
                  lambda m: m.group(1) + m.group(2).replace("<", "&lt;"), text)
    text = re.sub(r"(<\/?)([^\s/>!?]+)", lambda m: m.group(1) + _name(m.group(2)), text)
    return re.sub(r"(\s)([^\s=<>/\"']+)(\s*=\s*[\"'])",
                  lambda m: m.group(1) + _name(m.group(2)) + m.group(3), text)


def _close(a, b, atol=0.0, rtol=0.0) -> bool:
    return len(a) == len(b) and all(abs(x - y) <= atol + rtol * abs(y) for x, y in zip(a, b))


def check_urdf_complete(model, text: str, root_name: str) -> None:
    """Every link below the root a body, with every <collision> of the file as a geometry of
    the file's dimensions and pose; every joint's type and numbers as in the file."""
    try:
        xml = ET.fromstring(_xml_safe(text))
    except ET.ParseError:
        try:
            xml = ET.fromstring(_xml_repair(text))
        except ET.ParseError as exc:
            raise Failure(f"loaded a file ElementTree cannot parse ({exc})") from None
    links = {}
    for e in xml.findall("link"):
        if e.attrib.get("name") in links:
            raise Failure(f"loaded with the link {e.attrib.get('name')!r} twice")
        links[e.attrib.get("name")] = e
    children: dict[str, list] = {}
    for j in xml.findall("joint"):
        p, c = j.find("parent"), j.find("child")
        children.setdefault(p.attrib.get("link") if p is not None else None, []).append(j)
    below, stack = [], [root_name]
    joint_of = {}
    while stack:
        name = stack.pop()
        below.append(name)
        for j in children.get(name, []):
            c = j.find("child").attrib.get("link")
            joint_of[c] = j
            stack.append(c)
    frames = [_xml_safe(f) for f in model.frames]
    if sorted(frames) != sorted(below):
        raise Failure(f"bodies {len(frames)} != links below the root {len(below)}: "
                      f"missing {sorted(set(below) - set(frames))[:5]}, "
                      f"extra {sorted(set(frames) - set(below))[:5]}")
    geoms: dict[int, list] = {}
    for g in model.collision_geometries:
        geoms.setdefault(g.body, []).append(g)
    for index, name in enumerate(frames):
        cols = links[name].findall("collision")
        got = geoms.get(index, [])
        if len(got) != len(cols):
            raise Failure(f"link {name!r}: {len(cols)} <collision> in the file, {len(got)} "
                          f"collision geometries in the model")
        for k, (col, g) in enumerate(zip(cols, got)):
            _check_collision(col, g, f"link {name!r} <collision> {k}")
    dofs = {n: (str(t).lower(), lo, hi, v) for n, t, lo, hi, v in zip(
        model.joint_names, model.joint_types, model.lower.tolist(), model.upper.tolist(),
        model.velocity_limits.tolist())}
    for j in joint_of.values():
        _check_joint(dofs, j)


def _check_collision(col, g, where: str) -> None:
    X = g.X_BS.tolist()
    if not all(math.isfinite(v) for row in X for v in row):
        raise Failure(f"{where}: non-finite pose")
    o = col.find("origin")
    if o is not None:
        xyz = _floats(o.attrib.get("xyz", "0 0 0"), 3, f"{where} origin xyz")
        rpy = _floats(o.attrib.get("rpy", "0 0 0"), 3, f"{where} origin rpy")
        if not _close([X[0][3], X[1][3], X[2][3]], xyz, atol=1e-9):
            raise Failure(f"{where}: origin {[X[0][3], X[1][3], X[2][3]]} != file {xyz}")
        R = _rpy_ref(*rpy)
        if not _close([v for row in X[:3] for v in row[:3]], R.ravel().tolist(), atol=1e-9):
            raise Failure(f"{where}: origin rotation differs from the file's rpy {rpy}")
    shape = list(col.find("geometry"))[0]
    s = g.shape
    kind = s.type.name.lower()
    if kind != shape.tag:
        raise Failure(f"{where}: a {shape.tag} in the file became a {kind}")
    if kind == "box":
        dims, got = _floats(shape.attrib.get("size"), 3, f"{where} size"), s.size.tolist()
    elif kind == "sphere":
        dims, got = _floats(shape.attrib.get("radius"), 1, f"{where} radius"), [s.radius]
    elif kind == "cylinder":
        dims = (_floats(shape.attrib.get("radius"), 1, f"{where} radius")
                + _floats(shape.attrib.get("length"), 1, f"{where} length"))
        got = [s.radius, s.length]
    else:
        dims = _floats(shape.attrib.get("scale", "1 1 1"), 3, f"{where} scale")
        got = s.scale.tolist()
    if not (all(math.isfinite(v) for v in got) and _close(got, dims, rtol=1e-12)):
        raise Failure(f"{where}: {kind} {got} != file {dims}")
    if kind != "mesh" and not all(v > 0 for v in got):
        raise Failure(f"{where}: non-positive dimension {got} loaded")


def _check_joint(dofs: dict, j) -> None:
    """A joint of the file against the model's dofs (name -> type, lower, upper, velocity)."""
    jt = j.attrib.get("type")
    name = j.attrib.get("name")
    where = f"joint {name!r}"
    origin = j.find("origin")
    for a in ("xyz", "rpy"):
        _floats(origin.attrib.get(a, "0 0 0") if origin is not None else "0 0 0", 3,
                f"{where} origin {a}")
    if name in dofs:
        got, lo, hi, velocity = dofs[name]
        if jt not in ("revolute", "continuous", "prismatic") or got != jt:
            raise Failure(f"{where}: a {jt!r} joint in the file is a {got} dof")
        lim = j.find("limit")
        vel = _floats(lim.attrib.get("velocity") if lim is not None else None, 1, f"{where} velocity")
        if not (velocity == vel[0] > 0):
            raise Failure(f"{where}: velocity limit {velocity} != file {vel[0]}")
        if jt == "continuous":
            if not (lo == -math.inf and hi == math.inf):
                raise Failure(f"{where}: continuous with limits {lo}, {hi}")
        else:
            want = [_floats(lim.attrib.get(a, "0"), 1, f"{where} {a}")[0] for a in ("lower", "upper")]
            if not (math.isfinite(lo) and math.isfinite(hi) and lo <= hi and [lo, hi] == want):
                raise Failure(f"{where}: limits {lo}, {hi} loaded, file {want}")
    elif jt not in ("fixed", "revolute", "continuous", "prismatic"):
        # off the chain: a floating / planar joint is frozen; any other type must be refused
        if jt not in ("floating", "planar"):
            raise Failure(f"{where}: type {jt!r} loaded")


# -- YAML data files ---------------------------------------------------------------------------
def _paths(node, prefix=()):
    """Every (path, value) in a YAML tree, containers included."""
    yield prefix, node
    if isinstance(node, dict):
        for k, v in node.items():
            yield from _paths(v, prefix + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from _paths(v, prefix + (i,))


def _set(tree, path, value):
    node = tree
    for k in path[:-1]:
        node = node[k]
    node[path[-1]] = value


def _yaml_tree_mutation(tree, rng) -> str:
    paths = [p for p, _ in _paths(tree) if p]
    if not paths:  # everything deleted already
        return "empty"
    path = paths[rng.integers(len(paths))]
    r = rng.random()
    node = tree
    for k in path[:-1]:
        node = node[k]
    if r < 0.55:
        v = bad_value(rng)
        _set(tree, path, v)
        return f"value {'.'.join(map(str, path))} = {v!r}"
    if r < 0.75:
        del node[path[-1]]
        return f"delete {'.'.join(map(str, path))}"
    if r < 0.85 and isinstance(node, dict):
        node[_choice(rng, ["extra", "Name", "pose ", 1, "shape"])] = bad_value(rng)
        return f"add a key under {'.'.join(map(str, path[:-1]))}"
    if r < 0.92 and isinstance(node, list):
        node.append(copy.deepcopy(node[path[-1]]))
        return f"duplicate list item {'.'.join(map(str, path))}"
    v = bad_value(rng)
    _set(tree, path, {"deep": [[[[v]]]]})
    return f"nested {'.'.join(map(str, path))}"


def _yaml_text_mutation(text: str, rng) -> tuple[str, str]:
    r = rng.random()
    lines = text.splitlines(keepends=True)
    if r < 0.3:
        k = int(rng.integers(len(lines)))
        lines.insert(k, lines[k])  # a duplicate key, or a duplicate list line
        return "".join(lines), f"duplicate line {k + 1}"
    if r < 0.45:
        return "[" * int(rng.integers(50, 3000)) + text, "deep nesting"
    if r < 0.55:
        return text.replace("version: 1", f"version: {_choice(rng, ['2', '0', '1.0', 'x', ''])}"), \
            "version"
    if r < 0.65:
        return "\t" + text, "leading tab"
    return _byte_mutation(text, rng)


def _reference_yaml(text: str):
    """The mutated file as plain PyYAML reads it (1e6-style numbers as numbers, as the loader
    does), or raises."""
    data = yaml.load(text, Loader=_CLoader)

    def fix(v):
        if isinstance(v, str) and re.match(r"^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)$", v.strip()):
            return float(v)
        if isinstance(v, dict):
            return {k: fix(x) for k, x in v.items()}
        if isinstance(v, list):
            return [fix(x) for x in v]
        return v
    return fix(data)


class YamlFuzz:
    def __init__(self, workdir: Path, kind: str):
        self.kind = kind
        self.sources = SCENES if kind == "scene" else [OBJECTS]
        self.texts = [p.read_text() for p in self.sources]
        self.trees = [yaml.load(t, Loader=_CLoader) for t in self.texts]
        self.path = workdir / f"fuzz_{kind}.yaml"

    def make(self, rng) -> tuple[bytes, str]:
        i = int(rng.integers(len(self.texts)))
        if rng.random() < 0.3:
            text, what = _yaml_text_mutation(self.texts[i], rng)
        else:
            tree = copy.deepcopy(self.trees[i])
            what = "; ".join(_yaml_tree_mutation(tree, rng) for _ in range(int(rng.integers(1, 4))))
            text = yaml.dump(tree, Dumper=_CDumper, sort_keys=False, allow_unicode=True)
        return text.encode("utf-8", errors="surrogateescape"), what

    def run(self, rng) -> tuple[str, str]:
        raw, what = self.make(rng)
        self.what = what
        self.path.write_bytes(raw)
        load = pp.Scene.load if self.kind == "scene" else pp.KnowledgeBase.load
        try:
            loaded = load(self.path)
        except REFUSALS as exc:
            _named(exc, [str(self.path)], what)
            return "refused", what
        except Exception as exc:  # noqa: BLE001
            raise Failure(f"{type(exc).__name__}: {exc}") from None
        try:
            ref = _reference_yaml(raw.decode("utf-8"))
        except Exception as exc:  # noqa: BLE001
            raise Failure(f"loaded a file plain YAML cannot read ({type(exc).__name__})") from None
        _oracle(check_scene_complete if self.kind == "scene" else check_knowledge_complete,
                loaded, ref)
        return "loaded", what


def _num(v, what):
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise Failure(f"{what}: loaded from {v!r}")
    return float(v)


def _vec(v, n, what):
    if not isinstance(v, list) or len(v) != n:
        raise Failure(f"{what}: loaded from {v!r}")
    return np.array([_num(x, f"{what}[{i}]") for i, x in enumerate(v)])


def _rpy_ref(r, p, y):
    def rot(axis, a):
        c, s = math.cos(a), math.sin(a)
        i, j = [(1, 2), (2, 0), (0, 1)][axis]
        R = np.eye(3)
        R[i, i], R[i, j], R[j, i], R[j, j] = c, -s, s, c
        return R
    return rot(2, y) @ rot(1, p) @ rot(0, r)


def check_scene_complete(scene, ref) -> None:
    items = ref.get("objects", [])
    obs = scene.obstacles
    if len(obs) != len(items):
        raise Failure(f"{len(items)} objects in the file, {len(obs)} obstacles loaded")
    for o, item in zip(obs, items):
        if o.name != item["name"]:
            raise Failure(f"obstacle {o.name!r} != file {item['name']!r}")
        sh = item["shape"]
        kind = o.shape.type.name.lower()
        if kind != sh["type"]:
            raise Failure(f"{o.name}: a {sh['type']} became a {kind}")
        if kind == "box":
            got, want = np.asarray(o.shape.size), _vec(sh["size"], 3, f"{o.name}.size")
        elif kind == "cylinder":
            got = [o.shape.radius, o.shape.length]
            want = [_num(sh["radius"], "radius"), _num(sh["length"], "length")]
        else:
            got, want = [o.shape.radius], [_num(sh["radius"], "radius")]
        if not np.allclose(got, want, rtol=1e-12, atol=0) or not np.all(np.asarray(got) > 0):
            raise Failure(f"{o.name}: dims {list(got)} != file {list(want)}")
        pose = item.get("pose", {"xyz": [0, 0, 0]})
        X = np.asarray(o.X_WS)
        xyz = _vec(pose["xyz"], 3, f"{o.name}.xyz")
        R = _rpy_ref(*_vec(pose.get("rpy", [0, 0, 0]), 3, f"{o.name}.rpy"))
        if not (np.allclose(X[:3, 3], xyz, atol=1e-12) and np.allclose(X[:3, :3], R, atol=1e-9)):
            raise Failure(f"{o.name}: pose differs from the file")
    for key, spots in (("pick_spots", scene.pick_spots), ("place_spots", scene.place_spots)):
        want = ref.get(key) or {}
        if sorted(map(str, want)) != sorted(spots):
            raise Failure(f"{key}: {sorted(map(str, want))} in the file, {sorted(spots)} loaded")
        for name, s in spots.items():
            w = want[name]
            fwd = _vec(w.get("forward", [1.0, 0.0, 0.0]), 3, f"{name}.forward")
            if (not np.array_equal(s.xy, _vec(w["xy"], 2, f"{name}.xy"))
                    or s.surface != w["surface"] or not np.array_equal(s.forward, fwd)):
                raise Failure(f"spot {name}: differs from the file")
            face = scene.world.obstacle(s.surface).support_face()
            if face is None or not face.covers(np.asarray(s.xy, float)):
                raise Failure(f"spot {name}: not on the top face of {s.surface!r}")
    if sorted(map(str, ref.get("assignments") or {})) != sorted(scene.assignments):
        raise Failure("assignments differ from the file")


def check_knowledge_complete(kb, ref) -> None:
    objs = ref["objects"]
    if sorted(map(str, objs)) != kb.names():
        raise Failure(f"objects {sorted(map(str, objs))} in the file, {kb.names()} loaded")
    for name, w in objs.items():
        o = kb[str(name)]
        for field in ("mass", "mu"):
            if not (getattr(o, field) == _num(w[field], f"{name}.{field}") > 0):
                raise Failure(f"{name}.{field}: {getattr(o, field)} != file {w[field]!r}")
        if not np.allclose(o.p_OCog, _vec(w["cog"], 3, f"{name}.cog"), rtol=0, atol=0):
            raise Failure(f"{name}.cog differs")
        sc = w.get("shape_center", w["cog"])
        if not np.array_equal(np.asarray(o.X_OS)[:3, 3], _vec(sc, 3, f"{name}.shape_center")):
            raise Failure(f"{name}.shape_center differs")
        sh = w["shape"]
        if sh["type"] == "box":
            size = _vec(sh["size"], 3, f"{name}.size")
        else:
            r, h = _num(sh["radius"], "radius"), _num(sh["length"], "length")
            size = np.array([2 * r, 2 * r, h])
        if not (np.array_equal(o.extent(), size) and np.all(size > 0)):
            raise Failure(f"{name}.size {o.extent()} != file {size}")
        width = _num(w.get("width", size[0]), f"{name}.width")
        if not (o.width == width > 0):
            raise Failure(f"{name}.width {o.width} != file {width}")


# -- planner options ---------------------------------------------------------------------------
POS = "positive"  # > 0, finite
# Documented ranges (PlannerOptions docs and motion_planner.hpp), written out independently.
OPTION_RANGES = {
    "dt": POS, "max_steps": ("int", 1, 10 ** 6), "qp_tolerance": POS,
    "influence_distance": POS, "security_margin": ("margin",), "object_margin": ("margin",),
    "damper_gain": ("half-open", 0.0, 1.0), "damping": POS, "goal_weight": POS,
    "pivot_weight": ("nonneg",), "max_verticality_error": ("pos-or-inf",),
    "base_cost": POS, "pivot_cost": POS, "pivot_hold_cost": POS,
    "stuck_steps": ("int", 1, 2 ** 31 - 1), "stuck_velocity": ("nonneg",),
    "acm_samples": ("int", 1, 2 ** 31 - 1),
    "gains.gain": POS, "gains.max_linear_velocity": POS, "gains.max_angular_velocity": POS,
    "gains.position_tolerance": POS, "gains.angle_tolerance": POS,
    "limits.velocity_scale": ("half-open", 0.0, 1.0), "limits.position_gain": ("half-open", 0.0, 1.0),
    "limits.position_margin": ("nonneg",), "limits.max_acceleration": ("pos-or-inf",),
    "limits.max_base_acceleration": ("pos-or-inf",),
}
SOLVERS = ["", "daqp", "proxqp", "ipopt", "osqp", "DAQP", "garbage", " daqp"]


# Unset (NaN) planner margins fall back to the robot config's, else these (motion_planner.hpp).
DEFAULT_MARGINS = {"security_margin": 0.015, "object_margin": 0.005}


def _in_range(name: str, v, o, robot=None) -> bool:
    rule = OPTION_RANGES[name]
    if rule == POS:
        return v > 0 and math.isfinite(v)
    kind = rule[0]
    if kind == "int":
        return rule[1] <= v <= rule[2]
    if kind == "margin":  # NaN: unset, the margin used is the robot config's or the default
        if math.isnan(v):
            own = getattr(robot.options, name) if robot is not None else math.nan
            v = own if not math.isnan(own) else DEFAULT_MARGINS[name]
        return 0 <= v < o.influence_distance
    if kind == "half-open":
        return rule[1] < v <= rule[2]
    if kind == "nonneg":
        return v >= 0 and math.isfinite(v)
    return v > 0 and not math.isnan(v)  # pos-or-inf


def _option_value(rng, is_int: bool):
    if is_int:
        return int(rng.choice([0, -1, 1, 2, 15, 800, 10 ** 6, 10 ** 6 + 1, 2 ** 31 - 1,
                               -(2 ** 31), int(rng.integers(-100, 5000))]))
    pool = [math.nan, math.inf, -math.inf, 0.0, -0.0, -1.0, 1e-300, 1e300, 0.5, 1.0, 1.0001,
            0.015, 0.1, 0.2]
    if rng.random() < 0.4:
        return float(10.0 ** rng.uniform(-6, 3) * rng.choice([1, 1, 1, -1]))
    return float(pool[rng.integers(len(pool))])


class OptionsFuzz:
    def __init__(self):
        self.model = pp.RobotModel.default()
        self.acm = pp.Planner(self.model, pp.Scene.builtin("shelf")).allowed_collisions

    def run(self, rng) -> tuple[str, str]:
        o = pp.PlannerOptions()
        names = list(OPTION_RANGES)
        chosen = [names[i] for i in rng.choice(len(names), int(rng.integers(1, 4)), replace=False)]
        for name in chosen:
            owner = o
            parts = name.split(".")
            for p in parts[:-1]:
                owner = getattr(owner, p)
            is_int = isinstance(getattr(owner, parts[-1]), int)
            setattr(owner, parts[-1], _option_value(rng, is_int))
            if len(parts) == 2:
                setattr(o, parts[0], owner)
        if rng.random() < 0.2:
            o.solver = SOLVERS[rng.integers(len(SOLVERS))]
        values = {n: _get(o, n) for n in OPTION_RANGES}
        what = ", ".join(f"{n}={values[n]!r}" for n in chosen) + f", solver={o.solver!r}"
        self.what = what
        bad = [n for n in OPTION_RANGES if not _in_range(n, values[n], o, self.model)]
        try:
            _core.MotionPlanner(self.model, o, self.acm)
        except REFUSALS as exc:
            if not bad and o.solver in ("", "daqp", "proxqp", "ipopt"):
                raise Failure(f"refused in-range options: {exc}") from None
            _named(exc, [f"PlannerOptions.{n}" for n in bad] + ["solver"] * (not bad), what)
            return "refused", what
        except Exception as exc:  # noqa: BLE001
            raise Failure(f"{type(exc).__name__}: {exc}") from None
        if bad:
            raise Failure(f"accepted out-of-range {', '.join(f'{n}={values[n]!r}' for n in bad)}")
        if o.solver not in ("", "daqp", "proxqp", "ipopt"):
            raise Failure(f"accepted the solver {o.solver!r}")
        return "loaded", what


def _get(o, name):
    for p in name.split("."):
        o = getattr(o, p)
    return o


# -- pick-and-place requests -------------------------------------------------------------------
REQUEST_RANGES = {  # documented in pick_and_place.hpp
    "pregrasp_distance": POS, "preplace_distance": POS, "retreat_distance": POS,
    "grasp_time": POS, "verify_step": POS, "grasp_force": POS, "lift_height": ("nonneg",),
    "open_margin": ("nonneg",), "support_tolerance": ("nonneg",),
    "switch_threshold": ("nonneg",), "switch_min_duration": ("nonneg",),
}
BOOL_FIELDS = ("hold_angle", "require_support", "lock_pivot")


def _request_value(rng):
    r = rng.random()
    if r < 0.6:
        return _option_value(rng, False)
    if r < 0.7:
        return bool(rng.integers(2))
    return bad_value(rng)


class RequestFuzz:
    def __init__(self):
        self.model = pp.RobotModel.default()
        self.planner = pp.Planner(self.model, pp.Scene.builtin("shelf"))
        self.kb = self.planner.knowledge
        for name in ("A", "B"):
            self.planner.scene.put(self.kb[name], self.planner.scene.assignments[name][0])

    def _where(self, rng, kind):
        scene = self.planner.scene
        spots = list(scene.pick_spots if kind == "pick" else scene.place_spots)
        r = rng.random()
        if r < 0.25:
            return None
        if r < 0.45:
            return _choice(rng, spots + ["nowhere", "floor"])
        if r < 0.75:
            p = np.array([rng.uniform(0.5, 2.6), rng.uniform(-0.6, 0.6), rng.uniform(-0.1, 1.6)])
            if rng.random() < 0.3:  # on a layer, or on the floor, within the tolerance
                p[0] = rng.uniform(2.0, 2.5)
                p[2] = rng.choice([0.2, 0.6, 0.93, 1.31, 0.0]) + rng.uniform(-0.01, 0.03)
            if rng.random() < 0.1:
                p[rng.integers(3)] = rng.choice([math.nan, math.inf])
            return p
        if r < 0.9:
            X = np.eye(4)
            X[:3, :3] = _core.grasp_frame(np.zeros(3), [math.cos(a := rng.uniform(-3, 3)),
                                                        math.sin(a), 0])[:3, :3]
            X[:3, 3] = [rng.uniform(2.0, 2.5), rng.uniform(-0.4, 0.4),
                        rng.choice([0.2, 0.6, 0.93]) + 0.2]
            if rng.random() < 0.5:
                X[rng.integers(4), rng.integers(4)] += rng.choice([0.1, math.nan, 1.0])
            return X
        return bad_value(rng)

    def run(self, rng) -> tuple[str, str]:
        obj = _choice(rng, ["A", "B", "C", "D", "E"] + (["Z"] if rng.random() < 0.05 else []))
        pick, place = self._where(rng, "pick"), self._where(rng, "place")
        fields = {}
        names = list(REQUEST_RANGES) + list(BOOL_FIELDS) + ["start_angle", "goal_angle", "q0"]
        for name in [names[i] for i in rng.choice(len(names), int(rng.integers(0, 4)),
                                                  replace=False)]:
            fields[name] = _request_value(rng)
            if name == "q0" and rng.random() < 0.5:
                fields[name] = rng.uniform(-2, 2, int(rng.choice([9, 9, 8, 10])))
        what = f"{obj} pick={_short(pick)} place={_short(place)} " + ", ".join(
            f"{k}={_short(v)}" for k, v in fields.items())
        self.what = what
        try:
            r, info, _, _ = self.planner.request(obj, pick=pick, place=place, **fields)
            _core.validate_request(r, self.model.robot_dof)
            _core.validate_request_in_scene(r, self.planner.scene.world)
        except REFUSALS as exc:
            needles = list(fields) + ["pick", "place", "p_WPlace", "p_WPick", "object",
                                      "grasp frame", repr(obj)]
            if any(k.startswith("switch_") for k in fields):
                needles.append("switching.")  # the C++ field of switch_threshold / _min_duration
            _named(exc, needles, what)
            return "refused", what
        except Exception as exc:  # noqa: BLE001
            raise Failure(f"{type(exc).__name__}: {exc}") from None
        self._check_accepted(r, info, fields)
        return "loaded", what

    def _check_accepted(self, r, info, fields) -> None:
        for name, v in fields.items():
            if name in REQUEST_RANGES:
                got = getattr(r.switching, name[len("switch_"):]) if name.startswith("switch_") \
                    else getattr(r, name)
                if isinstance(v, bool) or got != v:
                    raise Failure(f"{name}: {v!r} became {got!r}")
                rule = REQUEST_RANGES[name]
                if not (got > 0 and math.isfinite(got) if rule == POS else
                        got >= 0 and math.isfinite(got)):
                    raise Failure(f"accepted {name} = {got!r}")
            elif name in BOOL_FIELDS and not isinstance(v, bool):
                raise Failure(f"{name}: {v!r} (a {type(v).__name__}) accepted as a bool")
        if r.require_support:
            _check_supported(self.planner.scene, r, info)


def _check_supported(scene, r, info) -> None:
    """Independent support check for the shelf scene (axis-aligned boxes): the CoG over a box's
    top face, the bottom within [-2 mm, tolerance] of it."""
    p = np.asarray(r.p_WPlace)
    bottom = p[2] - (float(info.bounds_hi()[2]))
    X = _core.grasp_frame(p, np.asarray(r.forward_place))
    cog = X[:3, :3] @ np.asarray(info.p_OCog) + p
    for o in scene.obstacles:
        if o.name in (info.name,):
            continue
        c = np.asarray(o.X_WS)[:3, 3]
        if o.shape.type.name == "Box":  # axis-aligned in this scene
            s = np.asarray(o.shape.size)
            top = c[2] + s[2] / 2
            over = abs(cog[0] - c[0]) <= s[0] / 2 + 1e-9 and abs(cog[1] - c[1]) <= s[1] / 2 + 1e-9
        else:  # an upright cylinder (an item standing on the floor)
            top = c[2] + o.shape.length / 2
            over = math.hypot(cog[0] - c[0], cog[1] - c[1]) <= o.shape.radius + 1e-9
        if over and -0.002 <= bottom - top <= r.support_tolerance:
            return
    raise Failure(f"accepted an unsupported place {p} (bottom {bottom:.4f})")


def _oracle(check, *args) -> None:
    """Run a completeness check; the check's own errors (an input it did not foresee) are
    reported as failures to look at, not as crashes of the harness."""
    try:
        check(*args)
    except Failure:
        raise
    except Exception as exc:  # noqa: BLE001
        raise Failure(f"the oracle could not check the loaded input ({type(exc).__name__}: "
                      f"{exc})") from None


def _short(v) -> str:
    if isinstance(v, np.ndarray):
        return np.array2string(v.ravel(), precision=3, max_line_width=200)
    return repr(v)[:60]


def _named(exc, needles, what) -> None:
    """A refusal must say where: one of the needles (file path, field names) in its message."""
    msg = str(exc.args[0]) if exc.args else ""
    if not msg.strip():
        raise Failure(f"{type(exc).__name__} with an empty message")
    if not any(n and n in msg for n in needles):
        raise Failure(f"refused without naming where ({type(exc).__name__}: {msg[:300]}); "
                      f"expected one of {needles[:6]}")


# -- the driver --------------------------------------------------------------------------------
class Fuzz:
    """All kinds; case i of kind k with seed s is the same input on every run."""

    def __init__(self, workdir: Path, seed: int = 0, kinds=KINDS):
        workdir.mkdir(parents=True, exist_ok=True)
        self.seed = seed
        self.runners = {}
        for k in kinds:
            if k == "urdf":
                self.runners[k] = UrdfFuzz(workdir)
            elif k in ("scene", "knowledge"):
                self.runners[k] = YamlFuzz(workdir, k)
            elif k == "options":
                self.runners[k] = OptionsFuzz()
            else:
                self.runners[k] = RequestFuzz()

    def case(self, kind: str, i: int) -> Outcome:
        runner = self.runners[kind]
        runner.what = ""
        rng = np.random.default_rng([self.seed, KINDS.index(kind), i])
        try:
            verdict, what = runner.run(rng)
            return Outcome(kind, i, verdict, what)
        except Failure as f:
            return Outcome(kind, i, "failure", runner.what, str(f))
