"""Scenes of obstacles (kinopt.collision.scene): signed distances against coal and their
gradients against finite differences; scene files."""

from __future__ import annotations

import json

import coal
import numpy as np
import pytest
from conftest import central_difference

from kinopt import KinoptError
from kinopt.collision import Scene
from kinopt.collision.scene import obstacle_clear, obstacle_near_count

ROT = np.array([[0.0, -1.0, 0.0], [0.6, 0.0, -0.8], [0.8, 0.0, 0.6]])
OBSTACLES = [
    {"type": "sphere", "center": [0.3, 0.1, 0.4], "radius": 0.1},
    {"type": "box", "center": [-0.2, 0.3, 0.2], "size": [0.3, 0.2, 0.1], "rotation": ROT.tolist()},
    {"type": "capsule", "a": [0.0, -0.3, 0.1], "b": [0.2, -0.3, 0.5], "radius": 0.05},
    {"type": "halfspace", "normal": [0.0, 0.0, 2.0], "offset": 0.0},
    {"type": "cylinder", "center": [0.1, 0.4, -0.1], "radius": 0.12, "length": 0.4,
     "rotation": ROT.tolist()},
]
EXACT = [0, 1, 2, 4]  # the obstacles coal measures (not the half-space)


def _coal_shape(ob):
    t = coal.Transform3s()
    if ob["type"] == "sphere":
        t.setTranslation(np.array(ob["center"]))
        return coal.Sphere(ob["radius"]), t
    if ob["type"] == "box":
        t.setTranslation(np.array(ob["center"]))
        t.setRotation(np.array(ob["rotation"]))
        return coal.Box(*ob["size"]), t
    if ob["type"] == "cylinder":  # (coal's axis is its local z, as kinopt's)
        t.setTranslation(np.array(ob["center"]))
        t.setRotation(np.array(ob["rotation"]))
        return coal.Cylinder(ob["radius"], ob["length"]), t
    a, b = np.array(ob["a"]), np.array(ob["b"])
    axis = (b - a) / np.linalg.norm(b - a)
    z = np.array([0.0, 0.0, 1.0])
    v = np.cross(z, axis)
    c = float(z @ axis)
    vx = np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])
    rot = np.eye(3) + vx + vx @ vx / (1 + c)  # z -> axis
    t.setTranslation((a + b) / 2)
    t.setRotation(rot)
    return coal.Capsule(ob["radius"], float(np.linalg.norm(b - a))), t


def test_distances_match_coal_outside_the_obstacles(rng) -> None:
    scene = Scene(OBSTACLES)
    points = rng.uniform(-0.6, 0.8, size=(300, 3))
    radius = 0.03
    d, _ = scene.distances(points, radius)
    checked = 0
    for k in EXACT:
        ob = OBSTACLES[k]
        shape, tf = _coal_shape(ob)
        for i, p in enumerate(points):
            if d[i, k] <= 1e-3:
                continue  # coal reports penetration differently; inside is tested below
            ts = coal.Transform3s()
            ts.setTranslation(p)
            req, res = coal.DistanceRequest(), coal.DistanceResult()
            exact = coal.distance(coal.Sphere(radius), ts, shape, tf, req, res)
            assert d[i, k] == pytest.approx(exact, abs=1e-9), (ob["type"], p)
            checked += 1
    assert checked > 700
    np.testing.assert_allclose(d[:, 3], points[:, 2] - radius)  # the floor z = 0


def test_inside_distances_are_negative_depths() -> None:
    scene = Scene(OBSTACLES[:2])
    d, _ = scene.distances([[0.3, 0.1, 0.4], [-0.2, 0.3, 0.2]])
    assert d[0, 0] == pytest.approx(-0.1) and d[1, 1] == pytest.approx(-0.05)
    cylinder = Scene([OBSTACLES[4]])
    centre, axis = np.array(OBSTACLES[4]["center"]), ROT[:, 2]
    side = ROT[:, 0]
    inside = [centre, centre + 0.15 * axis, centre + 0.1 * side]
    d, g = cylinder.distances(inside)
    np.testing.assert_allclose(d[:, 0], [-0.12, -0.05, -0.02], atol=1e-12)  # side, cap, side
    np.testing.assert_allclose(g[1, 0], axis, atol=1e-12)
    np.testing.assert_allclose(g[2, 0], side, atol=1e-12)


def test_gradients_match_finite_differences(rng) -> None:
    scene = Scene(OBSTACLES)
    for p in rng.uniform(-0.6, 0.8, size=(40, 3)):
        _, g = scene.distances(p)
        fd = central_difference(lambda x: scene.distances(x)[0][0], p, h=1e-7)
        np.testing.assert_allclose(g[0], fd, atol=1e-5)


def test_the_exact_broad_phase_test_agrees_with_the_distance(rng) -> None:
    # obstacle_clear(x, gap) is the distance's own verdict d(x) > gap, for every kind,
    # inside and out, with gaps of either sign, and a nanometre either side of d = gap
    # (on it, rounding may go either way)
    scene = Scene(OBSTACLES)
    points = rng.uniform(-0.6, 0.8, size=(400, 3))
    d, _ = scene.distances(points)
    for k in range(len(scene)):
        for p, dk in zip(points, d[:, k], strict=True):
            for gap in (0.0, 0.02, 0.1, 0.5, -0.01, dk - 1e-9, dk + 1e-9, abs(dk) + 1e-9):
                assert obstacle_clear(scene.rows, k, *p, gap) == (dk > gap), (k, p, gap, dk)


def test_the_batched_test_counts_the_points_within_the_gap(rng) -> None:
    # obstacle_near_count is the number of lanes whose point (p fixed to a joint frame of
    # each lane's frames) has distance <= gap (gap >= 0)
    scene = Scene(OBSTACLES)
    local = np.array([0.05, -0.02, 0.1])
    rotations = np.array([np.linalg.qr(rng.normal(size=(3, 3)))[0] for _ in range(16)])
    origins = rng.uniform(-0.6, 0.8, size=(16, 3))
    # (serial_frames_lanes' layout, (12 k + e) 16 + j: frame 1 of two, lane j rotations[j]
    # and origins[j])
    frames = np.full((2, 12, 16), np.nan)
    frames[1, :9] = rotations.reshape(16, 9).T
    frames[1, 9:] = origins.T
    d, _ = scene.distances(origins + rotations @ local)
    for k in range(len(scene)):
        for gap in (0.0, 0.02, 0.1, 0.3):
            for lanes in (1, 7, 16):
                want = int((d[:lanes, k] <= gap).sum())
                got = obstacle_near_count(scene.rows, k, frames.ravel(), 1, *local, gap, lanes)
                assert got == want


def test_point_clouds_become_spheres_and_scenes_round_trip(tmp_path) -> None:
    cloud = {"type": "points", "points": [[1, 0, 0], [0, 1, 0]], "radius": 0.02}
    scene = Scene([*OBSTACLES, cloud])
    assert len(scene) == 7
    path = tmp_path / "scene.json"
    scene.save(path)
    back = Scene.load(path)
    np.testing.assert_array_equal(back.rows, scene.rows)


@pytest.mark.parametrize(
    ("obstacle", "match"),
    [
        ({"type": "cone"}, "type must be one of"),
        ({"type": "sphere", "center": [0, 0, 0]}, "missing 'radius'"),
        ({"type": "sphere", "center": [0, 0], "radius": 1}, r"center must have shape \(3,\)"),
        ({"type": "sphere", "center": [0, 0, 0], "radius": -1}, "radius must be"),
        ({"type": "box", "center": [0, 0, 0], "size": [1, 0, 1]}, "size must be > 0"),
        (
            {"type": "box", "center": [0, 0, 0], "size": [1, 1, 1], "rotation": [[2, 0, 0]] * 3},
            "rotation",
        ),
        ({"type": "halfspace", "normal": [0, 0, 0]}, "normal must be non-zero"),
        ({"type": "cylinder", "center": [0, 0, 0], "radius": 0.1}, "missing 'length'"),
        ({"type": "cylinder", "center": [0, 0, 0], "radius": 0, "length": 1}, "radius must"),
        (
            {"type": "cylinder", "center": [0, 0, 0], "radius": 1, "length": 1,
             "rotation": np.diag([1.0, 1.0, -1.0]).tolist()},
            "rotation must be a 3x3 rotation",
        ),
        ({"type": "points", "points": [[0, 0]], "radius": 0.1}, r"\(n, 3\)"),
        ("sphere", "must be a dict"),
    ],
)
def test_bad_obstacles_are_named(obstacle, match) -> None:
    with pytest.raises(KinoptError, match=match):
        Scene([{"type": "sphere", "center": [0, 0, 0], "radius": 1}, obstacle])


def test_bad_scene_files(tmp_path) -> None:
    with pytest.raises(KinoptError, match="cannot be read"):
        Scene.load(tmp_path / "none.json")
    (tmp_path / "a.json").write_text("[1, 2]")
    with pytest.raises(KinoptError, match="must be"):
        Scene.load(tmp_path / "a.json")
    (tmp_path / "b.json").write_text(json.dumps({"obstacles": [{"type": "cube"}]}))
    with pytest.raises(KinoptError, match=r"obstacles\[0\].type"):
        Scene.load(tmp_path / "b.json")


def test_a_planar_arm_refuses_a_cylinder_by_name() -> None:
    import kinopt

    scene = Scene([OBSTACLES[0] | {"center": [1.5, 0.5, 0.0]}, OBSTACLES[4]])
    with pytest.raises(KinoptError, match="obstacle 1 is a cylinder; planar arms avoid"):
        kinopt.IKSolver(kinopt.PlanarArm([1.0, 1.0]), scene=scene)


MOVEIT_SCENE = """
name: ""
robot_model_name: panda
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.54, 0.35, -0.37]
          orientation: [0, 0, 0.0740684436475012, 0.9972531602635496]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: shelf
      pose: {position: [1.0, 0.0, 0.5], orientation: [0, 0, 0.7071067811865476, 0.7071067811865476]}
      primitives:
        - {type: box, dimensions: [0.7, 0.04, 0.7]}
        - {type: sphere, dimensions: [0.05]}
      primitive_poses:
        - {position: [0.1, 0.0, 0.0], orientation: [0, 0, 0, 1]}
        - {position: [0.0, 0.2, 0.0], orientation: [0, 0, 0, 1]}
"""


def test_a_moveit_planning_scene_is_read_with_its_poses(tmp_path) -> None:
    """MBM's form: a cylinder (height, radius) turned about z by its quaternion (x, y, z,
    w), and an object whose primitives' poses are relative to the object's pose."""
    path = tmp_path / "scene0001.yaml"
    path.write_text(MOVEIT_SCENE)
    scene = Scene.from_moveit(path)
    can, box, ball = scene.obstacles
    assert can["type"] == "cylinder" and can["name"] == "Can1"
    assert (can["length"], can["radius"]) == (0.14, 0.03)
    a = 2.0 * np.arctan2(0.0740684436475012, 0.9972531602635496)
    turn = np.array([[np.cos(a), -np.sin(a), 0.0], [np.sin(a), np.cos(a), 0.0], [0, 0, 1.0]])
    np.testing.assert_allclose(can["rotation"], turn, atol=1e-12)
    np.testing.assert_allclose(can["center"], [0.54, 0.35, -0.37])
    quarter = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])  # 90 deg about z
    np.testing.assert_allclose(box["rotation"], quarter, atol=1e-12)
    np.testing.assert_allclose(box["center"], [1.0, 0.1, 0.5], atol=1e-12)  # pose * (0.1, 0, 0)
    np.testing.assert_allclose(ball["center"], [0.8, 0.0, 0.5], atol=1e-12)
    assert box["size"] == [0.7, 0.04, 0.7] and ball["radius"] == 0.05
    assert box["name"] == ball["name"] == "shelf"
    d, _ = scene.distances([[0.54, 0.35, -0.37 + 0.07 + 0.01]])  # 1 cm above the can's lid
    assert d[0, 0] == pytest.approx(0.01, abs=1e-12)
    scene.save(tmp_path / "scene.json")
    np.testing.assert_array_equal(Scene.load(tmp_path / "scene.json").rows, scene.rows)


@pytest.mark.parametrize(
    ("text", "match"),
    [
        ("world: {collision_objects: [{id: c, primitives: [{type: cone, dimensions: [1, 1]}],"
         " primitive_poses: [{position: [0, 0, 0]}]}]}", r"\('c'\).primitives\[0\].type must be"),
        ("world: {collision_objects: [{id: b, primitives: [{type: box, dimensions: [1, 1]}],"
         " primitive_poses: [{position: [0, 0, 0]}]}]}", "needs 3 positive dimensions"),
        ("world: {collision_objects: [{id: m, meshes: [{}], mesh_poses: [{}]}]}",
         r"\('m'\).meshes\[0\] must be a shape_msgs/Mesh"),
        ("world: {collision_objects: [{id: n, meshes: [{}], mesh_poses: []}]}",
         "one mesh_poses entry per mesh"),
        ("world: {collision_objects: [{id: p, primitives: [{type: sphere, dimensions: [1]}],"
         " primitive_poses: []}]}", "one primitive_poses entry per primitive"),
        ("world: {collision_objects: [{id: q, primitives: [{type: sphere, dimensions: [1]}],"
         " primitive_poses: [{orientation: [0, 0, 0, 0]}]}]}", "non-zero quaternion"),
        ("world: [", "not valid YAML"),
        ("42", "must be a planning scene"),
    ],
)
def test_bad_moveit_scenes_name_the_object(tmp_path, text, match) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    with pytest.raises(KinoptError, match=match):
        Scene.from_moveit(path)
    with pytest.raises(KinoptError, match="cannot be read"):
        Scene.from_moveit(tmp_path / "missing.yaml")


def _box_mesh(size):
    import trimesh

    return trimesh.creation.box(extents=size)


def _inside_box(points, center, rot, size):
    local = (np.asarray(points) - center) @ rot
    return np.all(np.abs(local) <= 0.5 * np.asarray(size) + 1e-9, axis=-1)


def _check_enclosure(scene, mesh, center, rot, size) -> None:
    """Every sphere centred in the box, none reaching more than 5 mm beyond it (radius less
    its centre's depth), every vertex of the mesh inside some sphere."""
    c, r = scene.rows[:, 1:4], scene.rows[:, 4]
    assert len(scene) > 1 and np.all(scene.rows[:, 0] == scene.rows[0, 0])
    assert np.all(_inside_box(c, center, rot, size))
    depth = np.min(0.5 * np.asarray(size) - np.abs((c - center) @ rot), axis=1)
    assert np.all(r - depth <= 0.005 + 1e-9)
    d, _ = scene.distances(mesh.vertices @ rot.T + center)
    assert np.all(d.min(axis=1) <= 1e-9)


def test_a_mesh_obstacle_is_enclosed_by_spheres_within_its_protrusion(tmp_path) -> None:
    """Issue 33: a mesh obstacle (an STL file, placed by center and rotation; or given inline
    by vertices and faces) becomes spheres that hold every vertex, none reaching more than
    5 mm beyond the mesh; a scene file's relative path is its folder's."""
    size = np.array([0.3, 0.2, 0.1])
    mesh = _box_mesh(size)
    mesh.export(tmp_path / "part.stl")
    rot = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    center = np.array([0.5, 0.1, 0.3])
    pose = {"center": center.tolist(), "rotation": rot.tolist()}
    scene = Scene([{"type": "mesh", "path": str(tmp_path / "part.stl"), **pose}])
    _check_enclosure(scene, mesh, center, rot, size)
    inline = Scene([{"type": "mesh", "vertices": mesh.vertices.tolist(),
                     "faces": mesh.faces.tolist(), **pose}])  # fmt: skip
    _check_enclosure(inline, mesh, center, rot, size)
    (tmp_path / "scene.json").write_text(json.dumps({"obstacles": [
        {"type": "mesh", "path": "part.stl", **pose}]}))  # fmt: skip
    np.testing.assert_array_equal(Scene.load(tmp_path / "scene.json").rows, scene.rows)


def test_a_moveit_mesh_becomes_a_mesh_obstacle(tmp_path) -> None:
    mesh = _box_mesh([0.2, 0.2, 0.2])
    verts = ", ".join(f"{{x: {x}, y: {y}, z: {z}}}" for x, y, z in mesh.vertices)
    tris = ", ".join(f"{{vertex_indices: [{a}, {b}, {c}]}}" for a, b, c in mesh.faces)
    (tmp_path / "scene.yaml").write_text(
        "world: {collision_objects: [{id: crate, pose: {position: [1, 0, 0]}, meshes: "
        f"[{{vertices: [{verts}], triangles: [{tris}]}}], mesh_poses: "
        "[{position: [0, 0, 0.5]}]}]}"
    )
    scene = Scene.from_moveit(tmp_path / "scene.yaml")
    assert scene.obstacles[0]["type"] == "mesh" and scene.obstacles[0]["name"] == "crate"
    assert np.all(_inside_box(scene.rows[:, 1:4], [1.0, 0.0, 0.5], np.eye(3), [0.2] * 3))
    d, _ = scene.distances([[1.0, 0.0, 0.6]])  # the top face's centre
    assert d.min() <= 0.0


@pytest.mark.parametrize(
    ("obstacle", "match"),
    [
        ({"type": "mesh"}, r"obstacles\[0\] \(mesh\) needs a 'path'"),
        ({"type": "mesh", "path": "/no/such/part.stl"}, "is not a file"),
        ({"type": "mesh", "vertices": [[0, 0, 0]], "faces": [[0, 1, 2]]}, "in range"),
        ({"type": "mesh", "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "faces": [[0, 1, 2]],
          "scale": -1}, r"scale must be one positive number"),
        ({"type": "mesh", "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "faces": [[0, 1, 2]],
          "rotation": [[1, 0], [0, 1]]}, "rotation must be a 3x3"),
    ],
)
def test_bad_mesh_obstacles_are_named(obstacle, match) -> None:
    with pytest.raises(KinoptError, match=match):
        Scene([obstacle])


@pytest.mark.parametrize("name", ["scene.json", "scene.yaml"])
def test_a_binary_scene_file_is_refused_by_name(tmp_path, name: str) -> None:
    path = tmp_path / name
    path.write_bytes(bytes([0x7B, 0xCA, 0xFE, 0x00, 0xFF]))
    with pytest.raises(KinoptError, match=rf"scene '.*{name}' is not a text file \(UTF-8\)"):
        Scene.load(path)


def test_a_box_turned_inside_out_is_refused() -> None:
    mirror = [[1, 0, 0], [0, 1, 0], [0, 0, -1]]  # orthogonal, determinant -1
    with pytest.raises(KinoptError, match=r"obstacles\[0\].rotation must be a 3x3 rotation"):
        Scene([{"type": "box", "center": [0, 0, 0], "size": [1, 1, 1], "rotation": mirror}])
