"""Bindings of the collision world: behaviour and bad input."""
import math

import numpy as np
import pytest

import pivotplan as pp


def pose(p, yaw=0.0):
    X = np.eye(4)
    c, s = math.cos(yaw), math.sin(yaw)
    X[:3, :3] = [[c, -s, 0], [s, c, 0], [0, 0, 1]]
    X[:3, 3] = p
    return X


@pytest.fixture(scope="module")
def model():
    return pp.RobotModel.default()


@pytest.fixture(scope="module")
def acm(model):
    return pp.AllowedCollisionMatrix.compute(model, samples=300, seed=2)


def test_distances_follow_the_base(model, acm):
    world = pp.CollisionWorld(model, acm)
    # A box in front of the base (base box: 0.80 x 0.56 x 0.60 centred at x=0, z=0.3).
    e = world.add_environment_object("crate", pp.Shape.box(0.2, 0.2, 0.2), pose([1.0, 0.0, 0.1]))
    assert world.geometry_names[e] == "crate"
    q = np.zeros(model.dof)
    q[4] = -1.57  # shoulder lift: arm up, away from the crate
    near = [p for p in world.distances(q, 1.0) if p.b == e]
    base = world.geometry_index("base_link/0")
    (pair,) = [p for p in near if p.a == base]
    assert pair.body_b == -1
    assert pair.distance == pytest.approx(1.0 - 0.1 - 0.4, abs=1e-4)
    np.testing.assert_allclose(pair.n_W, [1, 0, 0], atol=1e-6)
    np.testing.assert_allclose(pair.p_WB - pair.p_WA, pair.distance * pair.n_W, atol=1e-6)
    # Driving the base 0.3 m towards the crate shortens the distance by 0.3 m.
    q[0] = 0.3
    (pair2,) = [p for p in world.distances(q, 1.0) if p.a == base and p.b == e]
    assert pair2.distance == pytest.approx(pair.distance - 0.3, abs=1e-4)
    # ... and into it: penetration is negative, and any_collision sees it.
    q[0] = 0.7
    assert world.min_distance(q).distance < 0.0
    assert world.any_collision(q)
    q[0] = 0.0
    dmin = world.min_distance(q).distance  # may be a self pair (arm above the base)
    assert dmin > 0.0
    assert not world.any_collision(q)
    assert not world.any_collision(q, margin=0.9 * dmin)
    assert world.any_collision(q, margin=1.1 * dmin)
    assert dmin == pytest.approx(min(p.distance for p in world.distances(q, 2.0)), abs=1e-9)
    np.testing.assert_allclose(world.geometry_pose(e), pose([1.0, 0.0, 0.1]))
    assert world.geometry_body(base) == "base_link"
    world.clear_environment()
    assert world.num_geometries == world.num_robot_geometries


def test_influence_distance_filters(model, acm):
    world = pp.CollisionWorld(model, acm)
    world.add_environment_object("far", pp.Shape.sphere(0.1), pose([3.0, 0.0, 0.5]))
    q = np.zeros(model.dof)
    q[4] = -1.57
    assert all(p.b != world.num_robot_geometries for p in world.distances(q, 0.5))
    assert any(p.b == world.num_robot_geometries for p in world.distances(q, 5.0))
    for p in world.distances(q, 5.0):
        assert world.is_pair_checked(p.a, p.b)
        assert p.distance < 5.0


def test_acm_round_trip_and_overrides(model, acm, tmp_path):
    assert acm.reason("shoulder_link", "upper_arm_link") == "adjacent"
    assert not acm.is_allowed("forearm_link", "base_link")
    again = pp.AllowedCollisionMatrix.compute(model, samples=300, seed=2)
    assert again == acm
    path = tmp_path / "acm.yaml"
    acm.save(str(path))
    assert pp.AllowedCollisionMatrix.load(str(path)) == acm
    import yaml  # the text is YAML

    doc = yaml.safe_load(acm.to_string())
    assert doc["version"] == 1 and len(doc["pairs"]) == len(acm)
    acm2 = pp.AllowedCollisionMatrix.from_string(acm.to_string())
    acm2.allow("forearm_link", "base_link")
    assert acm2.reason("forearm_link", "base_link") == "user"
    acm2.disallow("shoulder_link", "upper_arm_link")
    assert not acm2.is_allowed("shoulder_link", "upper_arm_link")
    world = pp.CollisionWorld(model, acm2)
    assert not world.is_pair_checked(world.geometry_index("forearm_link/1"),
                                     world.geometry_index("base_link/0"))


def test_object_allowed_against_fingers():
    model = pp.RobotModel.default()
    robot_acm = pp.AllowedCollisionMatrix.compute(model, samples=200, seed=1)
    X_OS = np.eye(4)
    X_OS[2, 3] = -0.06
    model.attach_object(pp.ObjectModel(name="object", mass=0.3, p_OCog=[0, 0, -0.06],
                                       shape=pp.Shape.box(0.07, 0.06, 0.16), X_OS=X_OS,
                                       width=0.07, mu=0.5))
    world = pp.CollisionWorld(model, robot_acm)
    assert world.acm.reason("object", "gripper_left_finger_link") == "object"
    assert not world.acm.is_allowed("object", "base_link")
    q = np.zeros(model.dof)
    q[4] = -1.2
    for p in world.distances(q, 0.3):
        names = {world.geometry_body(p.a), world.geometry_body(p.b)}
        assert not ("object" in names and any("finger" in n for n in names))
    # The model changed after the world was built: a clear error.
    model.detach_object()
    with pytest.raises(ValueError, match="build a new CollisionWorld"):
        world.distances(np.zeros(model.dof), 0.3)


def test_unit_cube_mesh_matches_box(model):
    cube = str(pp.data_path("meshes/unit_cube.obj"))
    world = pp.CollisionWorld(model)
    q = np.zeros(model.dof)
    q[4] = -1.57
    m = world.add_environment_object("mesh", pp.Shape.mesh(cube, [0.2, 0.2, 0.2]), pose([1.0, 0.2, 0.1], 0.4))
    b = world.add_environment_object("box", pp.Shape.box(0.2, 0.2, 0.2), pose([1.0, 0.2, 0.1], 0.4))
    base = world.geometry_index("base_link/0")
    dm = world.pair_distance(q, base, m).distance
    db = world.pair_distance(q, base, b).distance
    assert dm == pytest.approx(db, abs=1e-6)
    assert dm > 0.3


def test_bad_input(model, tmp_path):
    world = pp.CollisionWorld(model)
    with pytest.raises(ValueError, match="influence_distance"):
        world.distances(np.zeros(model.dof), -1.0)
    with pytest.raises(ValueError):
        world.distances(np.zeros(model.dof + 1), 0.3)
    bad = np.eye(4)
    bad[0, 0] = 2.0
    with pytest.raises(ValueError, match="shelf X_WS"):
        world.add_environment_object("shelf", pp.Shape.box(1, 1, 1), bad)
    with pytest.raises(ValueError, match="gone.stl"):
        world.add_environment_object("m", pp.Shape.mesh(str(tmp_path / "gone.stl")), np.eye(4))
    garbage = tmp_path / "garbage.obj"
    garbage.write_text("this is not a mesh\n")
    with pytest.raises(ValueError, match="garbage.obj"):
        world.add_environment_object("g", pp.Shape.mesh(str(garbage)), np.eye(4))
    with pytest.raises(ValueError, match="mesh_mode"):
        pp.CollisionWorld(model, mesh_mode="hull")
    with pytest.raises(ValueError, match="acm.yaml:3"):
        pp.AllowedCollisionMatrix.from_string("version: 1\npairs:\n  - [a, b]\n", "acm.yaml")
    with pytest.raises(ValueError, match="geometry"):
        world.geometry_index("nope")


def test_an_edited_mesh_file_is_read_again(model, acm, tmp_path):
    # Loaded meshes are shared between worlds for the process; a changed file is not.
    cube = pp.data_path("meshes/unit_cube.obj").read_text()
    path = tmp_path / "cube.obj"
    path.write_text(cube)
    q = np.zeros(model.dof)
    X = pose([3.0, 0.0, 0.5])

    def distance():
        world = pp.CollisionWorld(model, acm)
        g = world.add_environment_object("cube", pp.Shape.mesh(str(path)), X)
        return min(world.pair_distance(q, a, g).distance for a in range(world.num_robot_geometries))

    d1 = distance()
    assert distance() == d1
    path.write_text(cube.replace("0.5", "0.75"))  # edge 1.5 m: the near face 0.25 m closer
    assert distance() == pytest.approx(d1 - 0.25, abs=1e-6)
