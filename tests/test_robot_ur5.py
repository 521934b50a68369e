"""The mobile UR5 from example-robot-data: package:// paths, hulled STL meshes, the
allowed-collision matrix and its cache."""
from __future__ import annotations

import struct
from pathlib import Path

import numpy as np
import pytest

import pivotplan as pp
from _mobile_ur5 import erd_share, mobile_ur5_text, write_mobile_ur5


@pytest.fixture
def cache(tmp_path):
    d = tmp_path / "cache"
    return str(d)


@pytest.fixture
def ur5(tmp_path, cache):
    cfg = write_mobile_ur5(tmp_path)
    return pp.robot_config.load_robot(cfg, cache_dir=cache)


def stl_triangles(path: Path) -> np.ndarray:
    """Triangles (n, 3, 3) of a binary STL, read here (not through assimp)."""
    data = path.read_bytes()
    n = struct.unpack_from("<I", data, 80)[0]
    rec = np.frombuffer(data, dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)),
                                               ("a", "<u2")]), count=n, offset=84)
    return rec["v"].astype(float)


def obj_mesh(path: Path) -> tuple[np.ndarray, np.ndarray]:
    v, f = [], []
    for line in path.read_text().splitlines():
        if line.startswith("v "):
            v.append([float(x) for x in line.split()[1:4]])
        elif line.startswith("f "):
            f.append([int(x) - 1 for x in line.split()[1:4]])
    return np.array(v), np.array(f)


def divergence_volume(tris: np.ndarray) -> float:
    return abs(np.einsum("ij,ij->i", tris[:, 0], np.cross(tris[:, 1], tris[:, 2])).sum()) / 6.0


def test_config_and_package_paths_load_the_mobile_ur5(ur5):
    assert ur5.joint_names == ["base_x", "base_y", "base_yaw", "shoulder_pan_joint",
                               "shoulder_lift_joint", "elbow_joint", "wrist_1_joint",
                               "wrist_2_joint", "wrist_3_joint"]
    o = ur5.options
    assert o.base_joints == ["base_x", "base_y", "base_yaw"]
    assert np.allclose(o.pivot_axis_T, [0, 1, 0])
    assert (o.security_margin, o.object_margin) == (0.01, 0.005)
    assert ur5.gripper_opening == pytest.approx(0.08)
    # The fingers are frozen at half the opening along +-y of the hand.
    q = np.zeros(ur5.dof)
    X_HL = np.linalg.solve(ur5.forward_kinematics(q, "hand"), ur5.forward_kinematics(q, "left_finger"))
    assert X_HL[:3, 3] == pytest.approx([0, 0.04, 0], abs=1e-12)
    erd = erd_share() / "example-robot-data/robots/ur_description/meshes/ur5/collision"
    sources = {Path(r.source_path) for r in ur5.mesh_report}
    assert sources == {erd / f for f in ("base.stl", "shoulder.stl", "upperarm.stl",
                                         "forearm.stl", "wrist1.stl", "wrist2.stl", "wrist3.stl")}


@pytest.mark.parametrize("how", ["package_root", "ros_package_path", "ament_prefix_path"])
def test_package_url_resolution(how, monkeypatch):
    share = erd_share()
    url = "package://example-robot-data/robots/ur_description/urdf/ur5_robot.urdf"
    expected = share / "example-robot-data/robots/ur_description/urdf/ur5_robot.urdf"
    monkeypatch.delenv("ROS_PACKAGE_PATH", raising=False)
    monkeypatch.delenv("AMENT_PREFIX_PATH", raising=False)
    o = pp.ModelOptions()
    if how == "package_root":
        o.package_dirs = [str(share / "example-robot-data")]
    elif how == "ros_package_path":
        monkeypatch.setenv("ROS_PACKAGE_PATH", f"/nonexistent:{share}")
    else:
        monkeypatch.setenv("AMENT_PREFIX_PATH", str(share.parent))
    assert Path(pp.RobotModel.resolve_package_url(url, o)) == expected


def test_unknown_package_is_named_with_where_it_looked(monkeypatch, tmp_path):
    monkeypatch.setenv("ROS_PACKAGE_PATH", str(tmp_path))
    monkeypatch.delenv("AMENT_PREFIX_PATH", raising=False)
    urdf = tmp_path / "r.urdf"
    urdf.write_text("<robot name='r'><link name='a'><collision><geometry>"
                    "<mesh filename='package://no_such_pkg/m.stl'/></geometry></collision>"
                    "</link></robot>")
    with pytest.raises(ValueError, match=r"link 'a'.*package 'no_such_pkg' not found.*"
                                         r"ROS_PACKAGE_PATH " + str(tmp_path)):
        pp.RobotModel.from_urdf(urdf, "a", "a")


def test_meshes_are_hulled_and_the_volume_report_is_right(ur5, cache):
    for r in ur5.mesh_report:
        assert r.mode == pp.MeshCollision.Hull
        assert Path(r.used_path).parent == Path(cache)  # never next to the user's files
        tris = stl_triangles(Path(r.source_path))
        assert r.closed
        assert r.mesh_volume == pytest.approx(divergence_volume(tris), rel=1e-6)
        v, f = obj_mesh(Path(r.used_path))
        assert r.hull_volume == pytest.approx(divergence_volume(v[f]), rel=1e-9)
        assert r.hull_volume >= r.mesh_volume
        # Every mesh vertex lies inside the hull (behind every outward facet plane).
        n = np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]])
        keep = np.linalg.norm(n, axis=1) > 1e-12
        n = n[keep] / np.linalg.norm(n[keep], axis=1)[:, None]
        off = np.einsum("ij,ij->i", n, v[f[keep, 0]])
        pts = tris.reshape(-1, 3)
        assert (pts @ n.T - off).max() < 1e-6
    # Each hull is one convex piece in the collision world; the exact STL meshes are not convex.
    world = pp.CollisionWorld(ur5)
    meshes = [i for i, g in enumerate(ur5.collision_geometries) if g.mesh_report is not None]
    assert len(meshes) == 7
    assert all(world.num_pieces(i) == 1 and world.num_bvh_pieces(i) == 0 for i in meshes)
    exact = pp.robot_config.load_robot(Path(ur5.source).with_suffix(".yaml"), meshes="exact")
    exact_world = pp.CollisionWorld(exact)
    assert sum(exact_world.num_bvh_pieces(i) for i in meshes) >= 5
    summary = ur5.mesh_summary()
    assert "forearm_link/0: forearm.stl -> hull" in summary
    # Second load: every hull from the cache.
    assert all(r.cache_hit for r in pp.robot_config.load_robot(
        Path(ur5.source).with_suffix(".yaml"), cache_dir=cache).mesh_report)


def test_hull_distances_never_exceed_exact_ones_and_agree_on_convex_parts(tmp_path, cache, rng):
    cube = pp.data_path("meshes/unit_cube.obj")
    text = mobile_ur5_text().replace(
        '<link name="hand">',
        f'<link name="hand"><collision><origin xyz="0 0 0.2"/><geometry><mesh filename="{cube}" '
        'scale="0.05 0.05 0.05"/></geometry></collision>')
    (tmp_path / "m.urdf").write_text(text)
    kw = dict(package_dirs=[str(erd_share())], cache_dir=cache)
    hull = pp.RobotModel.from_urdf(tmp_path / "m.urdf", "odom", "tool_frame", **kw)
    exact = pp.RobotModel.from_urdf(tmp_path / "m.urdf", "odom", "tool_frame", meshes="exact", **kw)
    cube_exact = pp.RobotModel.from_urdf(tmp_path / "m.urdf", "odom", "tool_frame",
                                         link_meshes={"hand": "exact"}, **kw)
    wh, we, wc = (pp.CollisionWorld(m) for m in (hull, exact, cube_exact))
    names = [g.name for g in hull.collision_geometries]
    cube_geom = names.index("hand/0")  # the cube comes first
    arm = [names.index(n) for n in ("base_link/0", "shoulder_link/0", "upper_arm_link/0")]
    separated = 0
    for _ in range(60):
        q = rng.uniform(-np.pi, np.pi, hull.dof)
        q[:3] = 0.0
        for a in arm:
            dh = wh.pair_distance(q, a, cube_geom).distance
            de = we.pair_distance(q, a, cube_geom).distance
            if de > 0.0:  # separated: the hull contains the mesh, so it is never farther
                separated += 1
                assert dh <= de + 1e-6
            else:  # the mesh touches the cube, so does its hull
                assert dh <= 1e-6
            # The cube is convex: as a hull or exact it is the same solid.
            dc = wc.pair_distance(q, a, cube_geom).distance
            if dh > 0.0:
                assert dc == pytest.approx(dh, abs=1e-6)
    assert separated > 20
    rep = {r.geometry: r for r in hull.mesh_report}
    assert rep["hand/0"].convex and rep["hand/0"].hull_volume == pytest.approx(0.05 ** 3, rel=1e-9)


class Mt19937_64:
    """std::mt19937_64 (its output sequence is fixed by the C++ standard)."""

    def __init__(self, seed: int):
        self.mt = [0] * 312
        self.mt[0] = seed & 0xFFFFFFFFFFFFFFFF
        for i in range(1, 312):
            prev = self.mt[i - 1]
            self.mt[i] = (6364136223846793005 * (prev ^ (prev >> 62)) + i) & 0xFFFFFFFFFFFFFFFF
        self.i = 312

    def __call__(self) -> int:
        if self.i >= 312:
            for k in range(312):
                x = (self.mt[k] & 0xFFFFFFFF80000000) | (self.mt[(k + 1) % 312] & 0x7FFFFFFF)
                xa = x >> 1
                if x & 1:
                    xa ^= 0xB5026F5AA96619E9
                self.mt[k] = self.mt[(k + 156) % 312] ^ xa
            self.i = 0
        y = self.mt[self.i]
        self.i += 1
        y ^= (y >> 29) & 0x5555555555555555
        y ^= (y << 17) & 0x71D67FFFEDA60000
        y ^= (y << 37) & 0xFFF7EEE000000000
        y ^= y >> 43
        return y & 0xFFFFFFFFFFFFFFFF


def test_mt19937_64_matches_the_standard():
    g = Mt19937_64(5489)  # the standard's check: the 10000th value of the default seed
    for _ in range(9999):
        g()
    assert g() == 9981545732273789042


def brute_force_acm_pairs(robot, samples: int, seed: int) -> dict[tuple[str, str], str]:
    """Never / always over the same samples, every geometry pair through FCL."""
    world = pp.CollisionWorld(robot, acm=pp.AllowedCollisionMatrix())
    geoms = robot.collision_geometries
    frames = robot.frames
    rng = Mt19937_64(seed)
    lo = np.where(np.isfinite(robot.lower), robot.lower, -np.pi)
    hi = np.where(np.isfinite(robot.upper), robot.upper, np.pi)
    hits: dict[tuple[str, str], int] = {}
    for _ in range(samples):
        q = np.array([lo[k] + (hi[k] - lo[k]) * ((rng() >> 11) * 2.0 ** -53)
                      for k in range(robot.dof)])
        now = set()
        for i in range(len(geoms)):
            for j in range(i + 1, len(geoms)):
                a, b = frames[geoms[i].body], frames[geoms[j].body]
                if a != b and world.pair_distance(q, i, j).distance <= 0.0:
                    now.add(tuple(sorted((a, b))))
        for k in now:
            hits[k] = hits.get(k, 0) + 1
    return hits


def test_acm_equals_brute_force_and_needs_few_narrowphase_calls(ur5):
    samples = 60
    acm, stats = pp.AllowedCollisionMatrix.compute_with_stats(ur5, samples=samples)
    hits = brute_force_acm_pairs(ur5, samples, seed=1)
    geoms = ur5.collision_geometries
    bodies = sorted({ur5.frames[g.body] for g in geoms})
    for i, a in enumerate(bodies):
        for b in bodies[i + 1:]:
            reason = acm.reason(a, b)
            if reason == "adjacent":
                continue
            h = hits.get((a, b), 0)
            expected = "never" if h == 0 else "always" if h == samples else None
            assert reason == expected, (a, b, h, reason)
    # Bounded work: far below one FCL call per sampled geometry pair and sample.
    assert stats.narrowphase_calls + stats.bounding_culls + stats.decided_skips <= \
        samples * stats.sampled_geometry_pairs
    assert stats.narrowphase_calls < 0.25 * samples * stats.sampled_geometry_pairs


def test_acm_cache_hits_and_is_invalidated_by_a_urdf_change(tmp_path, cache):
    cfg = write_mobile_ur5(tmp_path)
    robot = pp.robot_config.load_robot(cfg, cache_dir=cache)
    first = pp.AllowedCollisionMatrix.cached(robot, samples=200)
    key = pp.AllowedCollisionMatrix.cache_key(robot, samples=200)
    assert (Path(cache) / f"acm-{key}.yaml").exists()
    assert first == pp.AllowedCollisionMatrix.compute(robot, samples=200)
    (Path(cache) / f"acm-{key}.yaml").write_text(
        first.to_string() + "  - [base_x_link, hand, user]\n")  # marks the file as the source
    second = pp.AllowedCollisionMatrix.cached(robot, samples=200)
    assert second.reason("base_x_link", "hand") == "user"
    # Another elbow limit: another key, the matrix recomputed.
    text = (tmp_path / "mobile_ur5.urdf").read_text()
    changed = text.replace('name="elbow_joint" type="revolute"', 'name="elbow_joint" type="revolute"', 1)
    i = changed.index('name="elbow_joint"')
    j = changed.index("<limit", i)
    k = changed.index("/>", j)
    changed = changed[:j] + '<limit effort="150.0" lower="-1.0" upper="1.0" velocity="3.15"' + changed[k:]
    (tmp_path / "mobile_ur5.urdf").write_text(changed)
    robot2 = pp.robot_config.load_robot(cfg, cache_dir=cache)
    assert pp.AllowedCollisionMatrix.cache_key(robot2, samples=200) != key
    third = pp.AllowedCollisionMatrix.cached(robot2, samples=200)
    assert third.reason("base_x_link", "hand") is None
    assert third == pp.AllowedCollisionMatrix.compute(robot2, samples=200)


def test_dae_meshes_are_hulled_too_and_decomposition_is_refused_by_name(tmp_path, cache):
    # The UR5's visual DAE meshes as collision meshes: the same links, so each DAE hull holds
    # about the STL hull's volume (the two files model the same part).
    text = mobile_ur5_text().replace("/collision/", "/visual/").replace(".stl", ".dae")
    (tmp_path / "dae.urdf").write_text(text)
    kw = dict(package_dirs=[str(erd_share())], cache_dir=cache)
    dae = pp.RobotModel.from_urdf(tmp_path / "dae.urdf", "odom", "tool_frame", **kw)
    (tmp_path / "stl.urdf").write_text(mobile_ur5_text())
    stl = pp.RobotModel.from_urdf(tmp_path / "stl.urdf", "odom", "tool_frame", **kw)
    vs = {r.link: r.hull_volume for r in stl.mesh_report}
    for r in dae.mesh_report:
        assert r.source_path.endswith(".dae")
        assert r.hull_volume == pytest.approx(vs[r.link], rel=0.02), r.link
    with pytest.raises(ValueError, match=r"link 'forearm_link'.*'decompose'"):
        pp.RobotModel.from_urdf(tmp_path / "stl.urdf", "odom", "tool_frame",
                                link_meshes={"forearm_link": "decompose"}, **kw)


def test_cache_folder_precedence(monkeypatch, tmp_path):
    o = pp.ModelOptions()
    monkeypatch.setenv("HOME", str(tmp_path / "home"))
    monkeypatch.delenv("PIVOTPLAN_CACHE_DIR", raising=False)
    monkeypatch.delenv("XDG_CACHE_HOME", raising=False)
    assert pp.RobotModel.cache_dir(o) == str(tmp_path / "home/.cache/pivotplan")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert pp.RobotModel.cache_dir(o) == str(tmp_path / "xdg/pivotplan")
    monkeypatch.setenv("PIVOTPLAN_CACHE_DIR", str(tmp_path / "own"))
    assert pp.RobotModel.cache_dir(o) == str(tmp_path / "own")
    o.cache_dir = str(tmp_path / "field")
    assert pp.RobotModel.cache_dir(o) == str(tmp_path / "field")


def test_cached_matrix_with_an_object_adds_its_contacts_after_the_cache(ur5, cache):
    ur5.attach_object(pp.ObjectModel(name="object", mass=0.2, p_OCog=[0, 0, -0.05],
                                     shape=pp.Shape.box(0.06, 0.06, 0.15), width=0.06,
                                     mu=0.5))
    acm = pp.AllowedCollisionMatrix.cached(ur5, samples=100)
    reference = pp.AllowedCollisionMatrix.compute(ur5, samples=100)
    assert acm == reference
    object_pairs = {(e[0], e[1]) for e in acm.entries() if "object" in e[:2]}
    assert {tuple(sorted(("object", f))) for f in ("left_finger", "right_finger")} <= object_pairs
    key = pp.AllowedCollisionMatrix.cache_key(ur5, samples=100)
    assert "object" not in (Path(cache) / f"acm-{key}.yaml").read_text()
