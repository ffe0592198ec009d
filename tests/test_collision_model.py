"""Robot collision models (kinopt.collision.model): spheres that enclose each link's URDF
collision geometry, their protrusion, self-collision pairs, files."""

from __future__ import annotations

import json

import numpy as np
import pytest
import trimesh
from robots import ROBOTS_DIR

import kinopt
from kinopt import KinoptError, KinoptWarning, Robot
from kinopt.collision import CollisionModel, resolve_mesh_path, robot_collision_model
from kinopt.collision.model import find_srdf
from kinopt.collision.spherefit import box_solid, cylinder_solid, fit_spheres

PANDA = ROBOTS_DIR / "panda_description/urdf/panda.urdf"
SRDF = ROBOTS_DIR / "panda_description/srdf/panda.srdf"
KINOVA = ROBOTS_DIR / "kinova_description/robots/kinova.urdf"


def _inside(points, centers, radii, slack=1e-12):
    d = np.linalg.norm(points[:, None, :] - centers[None], axis=2) - radii[None]
    return (d <= slack).any(axis=1)


@pytest.fixture(scope="module")
def panda_model():
    return robot_collision_model(PANDA, srdf=SRDF)


def _shell(centers, radii, rng, count=20_000):
    """Random points on the spheres' surfaces."""
    dirs = rng.normal(size=(count, 3))
    dirs /= np.linalg.norm(dirs, axis=1, keepdims=True)
    k = rng.integers(0, len(radii), count)
    return centers[k] + radii[k, None] * dirs


@pytest.mark.parametrize("size", [(0.3, 0.1, 0.05), (0.2, 0.2, 0.002)])
def test_a_fitted_box_is_enclosed_and_protrudes_at_most_its_bound(size, rng) -> None:
    """The box's whole surface is inside the spheres, no sphere point is farther from the box
    than the bound the fit states, and that bound is within the 1 cm asked. The second box
    (2 mm thick, thinner than twice the pad) takes the sliver path."""
    size = np.array(size)
    centers, radii, bound = fit_spheres([box_solid(size, 0.002)], 0.01)
    face = rng.integers(0, 3, 20_000)
    surface = (rng.random((20_000, 3)) - 0.5) * size
    surface[np.arange(20_000), face] = np.sign(rng.random(20_000) - 0.5) * size[face] / 2
    assert _inside(surface, centers, radii).all()
    outside = np.linalg.norm(np.maximum(np.abs(_shell(centers, radii, rng)) - size / 2, 0.0),
                             axis=1)  # fmt: skip
    assert outside.max() <= bound + 1e-12 <= 0.01 + 1e-12
    assert outside.max() > 0.5 * bound  # the bound is not loose


def test_a_fitted_cylinder_is_enclosed_and_protrudes_at_most_its_bound(rng) -> None:
    radius, length = 0.05, 0.3
    centers, radii, bound = fit_spheres([cylinder_solid(radius, length, 0.002)], 0.01)
    phi = 2 * np.pi * rng.random(20_000)
    z = (rng.random(20_000) - 0.5) * length
    side = np.column_stack([radius * np.cos(phi), radius * np.sin(phi), z])
    rho = radius * np.sqrt(rng.random(5000))
    cap = np.column_stack([rho * np.cos(phi[:5000]), rho * np.sin(phi[:5000]),
                           np.sign(z[:5000]) * length / 2])  # fmt: skip
    assert _inside(np.vstack([side, cap]), centers, radii).all()
    shell = _shell(centers, radii, rng)
    radial = np.maximum(np.linalg.norm(shell[:, :2], axis=1) - radius, 0.0)
    axial = np.maximum(np.abs(shell[:, 2]) - length / 2, 0.0)
    assert np.hypot(radial, axial).max() <= bound + 1e-12 <= 0.01 + 1e-12


def _link_meshes(urdf):
    """(link name, trimesh in the link frame) of each mesh collision element of a URDF."""
    import yourdfpy

    robot = yourdfpy.URDF.load(str(urdf), build_scene_graph=False, load_meshes=False)
    for link in robot.robot.links:
        for col in link.collisions:
            if col.geometry.mesh is None:
                continue
            mesh = trimesh.load(resolve_mesh_path(col.geometry.mesh.filename, urdf.parent),
                                force="mesh")  # fmt: skip
            mesh.apply_transform(np.eye(4) if col.origin is None else col.origin)
            yield link.name, mesh


def _solids(mesh):
    """The bodies of a mesh as solids whose signed distance is right: each watertight body
    itself, any other its convex hull (the distance to their union is the least of them)."""
    mesh = mesh.copy()
    mesh.merge_vertices(merge_tex=True, merge_norm=True)
    for body in mesh.split(only_watertight=False):
        if body.is_watertight:
            yield body
        elif (
            len(body.vertices) >= 4 and np.linalg.matrix_rank(body.vertices - body.vertices[0]) == 3
        ):
            yield body.convex_hull


@pytest.mark.parametrize("name", ["panda", "ur5", "kinova", "xarm7"])
def test_every_mesh_vertex_is_enclosed_and_no_link_protrudes_over_1_cm(name, rng) -> None:
    """Issue 33's protrusion: each link's stated protrusion is at most 1 cm, every vertex and
    surface sample of its collision mesh is inside its spheres, and no point of the spheres
    lies farther from the mesh than that (sampled: the distance from the solid — the mesh,
    or the convex hull of a mesh that is not watertight — of points on the spheres)."""
    from robots import urdf_path

    urdf = urdf_path(name)
    model = robot_collision_model(urdf)
    for link, mesh in _link_meshes(urdf):
        centers, radii = model.spheres_of(link)
        samples, _ = trimesh.sample.sample_surface(mesh, 5000, seed=7)
        assert _inside(np.vstack([mesh.vertices, samples]), centers, radii).all(), link
        assert model.protrusion[link] <= 0.01 + 1e-12, link
        shell = _shell(centers, radii, rng, 3000)
        outside = np.min([np.maximum(-trimesh.proximity.signed_distance(solid, shell), 0.0)
                          for solid in _solids(mesh)], axis=0)  # fmt: skip
        assert outside.max() <= model.protrusion[link] + 1e-6, link
    print(
        name, {k: (round(1000 * v, 2), model.links.count(k)) for k, v in model.protrusion.items()}
    )


def test_fitted_spheres_are_kept_on_disk_and_refitted_when_unreadable(tmp_path, monkeypatch,
                                                                     capfd) -> None:  # fmt: skip
    """A second build reads every link's spheres from the cache (nothing fitted, nothing
    said); a damaged entry is fitted again; the folder can be set by KINOPT_CACHE_DIR."""
    from kinopt.collision.model import build_collision_model, sphere_cache_dir

    monkeypatch.setenv("KINOPT_CACHE_DIR", str(tmp_path))
    urdf = tmp_path / "box.urdf"
    urdf.write_text(BOX_ARM)
    robot = Robot.from_urdf(urdf)
    first = build_collision_model(urdf, robot)
    assert "fitting collision spheres to box.urdf" in capfd.readouterr().err
    files = sorted(sphere_cache_dir().glob("*.json"))
    assert sphere_cache_dir() == tmp_path / "spheres" and len(files) == 2
    again = build_collision_model(urdf, robot)
    assert capfd.readouterr().err == ""
    np.testing.assert_array_equal(again.radii, first.radii)
    files[0].write_text("{")
    refit = build_collision_model(urdf, robot)  # (said once per process: not again here)
    np.testing.assert_array_equal(refit.radii, first.radii)
    assert json.loads(files[0].read_text())["radii"]  # written again, whole
    with pytest.raises(KinoptError, match="pad must be < protrusion / 2"):
        build_collision_model(urdf, robot, protrusion=0.004)


def test_sphere_sets_read_from_a_spherized_urdf_and_a_curobo_file(tmp_path) -> None:
    """Both readers give the spheres as written, with pairs chosen as for a fitted model
    (adjacent links and SRDF-disabled pairs left out); malformed files are refused by name."""
    from kinopt.collision import curobo_sphere_model, spherized_urdf_model

    robot = Robot.from_urdf(PANDA)
    spheres = {"panda_link1": [([0.0, -0.08, 0.0], 0.06)], "panda_link3": [([0, 0, -0.06], 0.05)],
               "panda_link7": [([0.0, 0.0, 0.07], 0.045), ([0.02, 0.04, 0.08], 0.024)]}  # fmt: skip
    lines = ["collision_spheres:"]
    for link, items in spheres.items():
        lines.append(f"  {link}:")
        lines += [f'    - "center": {list(c)}\n      "radius": {r}' for c, r in items]
    (tmp_path / "panda_spheres.yml").write_text("\n".join(lines) + "\n")
    model = curobo_sphere_model(tmp_path / "panda_spheres.yml", robot, srdf=SRDF)
    assert model.links == ["panda_link1", "panda_link3", "panda_link7", "panda_link7"]
    np.testing.assert_array_equal(model.radii, [0.06, 0.05, 0.045, 0.024])
    assert ("panda_link1", "panda_link7") in model.pairs and model.protrusion == {}
    assert ("panda_link1", "panda_link3") not in model.pairs  # the SRDF disables it
    (tmp_path / "bad.yml").write_text("collision_spheres:\n  panda_link1:\n    - radius: 0.1\n")
    with pytest.raises(KinoptError, match="sphere 0 of link 'panda_link1' needs 'center'"):
        curobo_sphere_model(tmp_path / "bad.yml", robot)
    (tmp_path / "neg.yml").write_text(
        'collision_spheres:\n  panda_link1:\n    - {"center": [0, 0, 0], "radius": -1}\n'
    )
    with pytest.raises(KinoptError, match="radius > 0"):
        curobo_sphere_model(tmp_path / "neg.yml", robot)
    with pytest.raises(KinoptError, match="collision_spheres"):
        (tmp_path / "none.yml").write_text("robot_cfg: {kinematics: {}}\n")
        curobo_sphere_model(tmp_path / "none.yml", robot)

    urdf = tmp_path / "arm.urdf"
    text = BOX_ARM.replace('<box size="0.2 0.2 0.1"/>', '<sphere radius="0.1"/>')
    urdf.write_text(
        text.replace('<cylinder radius="0.04" length="0.4"/>', '<sphere radius="0.05"/>')
    )
    arm = spherized_urdf_model(urdf, Robot.from_urdf(urdf))
    assert arm.links == ["base", "arm"] and arm.pairs == []  # one joint joins them
    np.testing.assert_allclose(arm.centers, [[0, 0, 0], [0.2, 0, 0]])
    urdf.write_text(BOX_ARM)
    with pytest.raises(
        KinoptError, match="link 'base' has collision geometry that is not a sphere"
    ):
        spherized_urdf_model(urdf, Robot.from_urdf(urdf))


BOX_ARM = """<robot name="boxes">
  <link name="base"><collision><geometry><box size="0.2 0.2 0.1"/></geometry></collision></link>
  <link name="arm"><collision><origin xyz="0.2 0 0"/>
    <geometry><cylinder radius="0.04" length="0.4"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="arm"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>
"""


def test_panda_meshes_are_inside_their_spheres(panda_model) -> None:
    import yourdfpy

    urdf = yourdfpy.URDF.load(str(PANDA), build_scene_graph=False, load_meshes=False)
    for link in urdf.robot.links:
        for col in link.collisions:
            if col.geometry.mesh is None:
                continue
            mesh = trimesh.load(
                resolve_mesh_path(col.geometry.mesh.filename, PANDA.parent), force="mesh"
            )
            origin = np.eye(4) if col.origin is None else col.origin
            samples, _ = trimesh.sample.sample_surface(mesh, 5000, seed=7)
            pts = np.vstack([mesh.vertices, samples]) @ origin[:3, :3].T + origin[:3, 3]
            centers, radii = panda_model.spheres_of(link.name)
            assert _inside(pts, centers, radii).all(), link.name
    assert 0.0 < panda_model.max_protrusion <= 0.01 + 1e-12  # documented, and bounded


def test_self_collision_pairs_leave_out_adjacent_and_srdf_disabled_links(panda_model) -> None:
    pairs = {frozenset(p) for p in panda_model.pairs}
    assert frozenset(("panda_link3", "panda_link4")) not in pairs  # adjacent
    assert frozenset(("panda_link0", "panda_link2")) not in pairs  # SRDF: never collide
    assert frozenset(("panda_link1", "panda_link7")) in pairs
    bare = robot_collision_model(PANDA)
    assert len(bare.pairs) > len(panda_model.pairs)


def test_links_fixed_to_each_other_are_never_a_pair() -> None:
    """Kinova's SRDF disables no pair, and its hand (link 6), end effector, fingers and
    finger tips are welded by fixed joints: their spheres overlap at every configuration,
    which made every collision-aware solve with self-collision refuse its start. They are
    one rigid body now, never a pair; nor is that body against link 5 (one joint joins
    them)."""
    model = robot_collision_model(KINOVA, srdf=find_srdf(KINOVA))
    hand = {"j2s6s200_link_6", "j2s6s200_link_finger_1", "j2s6s200_link_finger_tip_1",
            "j2s6s200_link_finger_2", "j2s6s200_link_finger_tip_2"}  # fmt: skip
    assert hand <= set(model.links)
    for a, b in model.pairs:
        assert not {a, b} <= hand, (a, b)
        assert not ({a, b} & hand and {a, b} & {"j2s6s200_link_5"}), (a, b)
    assert ("j2s6s200_link_2", "j2s6s200_link_finger_tip_1") in model.pairs


def test_kinova_solves_among_obstacles_with_self_collision() -> None:
    """The refusal of issue 33: Kinova's collision-aware IK with self-collision on."""
    from robots import CHAINS

    _, base, tip = CHAINS["kinova"]
    kinova = kinopt.SerialChain.from_urdf(KINOVA, base_link=base, tip_link=tip)
    scene = kinopt.Scene([{"type": "sphere", "center": [0.6, -0.5, 0.2], "radius": 0.1}])
    solver = kinopt.IKSolver(kinova, scene=scene, margin=0.01, time_budget=None, restarts=60)
    q0 = np.array([0.0, 2.9, 1.3, -2.07, 1.4, 0.0])  # Kinova's home posture
    assert min(solver.bodies.clearances(q0, scene).values()) > 0.01
    rng = np.random.default_rng(3)
    targets = []
    while len(targets) < 8:  # configurations 1.5 cm clear of the sphere and of themselves
        q = kinova.random_configuration(rng)
        if min(solver.bodies.clearances(q, scene).values()) >= 0.015:
            targets.append(kinova.fk(q))
    solved = 0
    for target in targets:
        res = solver.solve(target, q0=q0)
        solved += res.success
        if res.success:
            assert min(solver.bodies.clearances(res.q, scene).values()) >= 0.01 - 1e-9
    assert solved >= 6


ALWAYS_TOUCHING = """<robot name="two">
  <link name="base"><collision><geometry><sphere radius="0.2"/></geometry></collision></link>
  <link name="middle"/>
  <link name="tip"><collision><geometry><sphere radius="0.2"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="middle"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="middle"/><child link="tip"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>
"""


def test_a_pair_that_always_overlaps_is_dropped_with_a_warning(tmp_path) -> None:
    """base and tip are not adjacent (middle has no geometry), and their spheres sit on the
    same axis origin: no configuration clears them. An SRDF that leaves the pair on gets a
    warning that names it, and the pair is dropped; without an SRDF the sampled filter
    drops it quietly, as before."""
    urdf = tmp_path / "two.urdf"
    urdf.write_text(ALWAYS_TOUCHING)
    srdf = tmp_path / "two.srdf"
    srdf.write_text('<robot name="two"></robot>')
    with pytest.warns(KinoptWarning, match=r"pair \('base', 'tip'\) overlaps .* every one of 501"):
        model = robot_collision_model(urdf, srdf=srdf)
    assert model.pairs == []
    assert robot_collision_model(urdf).pairs == []


def test_world_spheres_follow_the_links(panda_model) -> None:
    robot = Robot.from_urdf(PANDA)
    q = robot.neutral()
    q[0] = 0.7
    spheres = panda_model.world_spheres(robot, q)
    i = panda_model.links.index("panda_link4")
    t = robot.frame_pose(q, "panda_link4")
    np.testing.assert_allclose(spheres[i, :3], t[:3, :3] @ panda_model.centers[i] + t[:3, 3])
    assert spheres[i, 3] == panda_model.radii[i]


def test_a_model_saves_loads_and_can_be_edited(panda_model, tmp_path) -> None:
    path = tmp_path / "panda_spheres.json"
    panda_model.save(path)
    back = CollisionModel.load(path)
    np.testing.assert_array_equal(back.centers, panda_model.centers)
    assert back.pairs == panda_model.pairs and back.protrusion == panda_model.protrusion
    data = back.to_dict()
    data["spheres"][0]["radius"] = -1.0
    with pytest.raises(KinoptError, match="radii must be > 0"):
        CollisionModel.from_dict(data)
    with pytest.raises(KinoptError, match="is not JSON"):
        (tmp_path / "bad.json").write_text("{")
        CollisionModel.load(tmp_path / "bad.json")
    with pytest.raises(KinoptError, match="spheres"):
        CollisionModel.from_dict({"balls": []})
    with pytest.raises(KinoptError, match="must join two different links"):
        CollisionModel(["a"], [[0, 0, 0]], [0.1], pairs=[("a", "b")])


def test_mesh_paths_resolve_or_say_where_they_looked(tmp_path) -> None:
    found = resolve_mesh_path(
        "package://example-robot-data/robots/panda_description/meshes/collision/link0.stl",
        PANDA.parent,
    )
    assert found.is_file()
    with pytest.raises(KinoptError, match="not found in"):
        resolve_mesh_path("package://nowhere/mesh.stl", tmp_path)
    with pytest.raises(KinoptError, match="not found"):
        resolve_mesh_path("missing.stl", tmp_path)


def test_sphere_distances_never_exceed_coals_mesh_distances(panda_model, rng) -> None:
    """The spheres enclose the meshes, so their distance is a lower bound of the exact one
    (coal on the URDF's collision meshes): a positive sphere distance proves no contact."""
    import pinocchio as pin

    model = pin.buildModelFromUrdf(str(PANDA))
    geom = pin.buildGeomFromUrdf(
        model, str(PANDA), pin.GeometryType.COLLISION, package_dirs=[str(ROBOTS_DIR.parents[1])]
    )
    link_of = [model.frames[g.parentFrame].name for g in geom.geometryObjects]
    wanted = {frozenset(p) for p in panda_model.pairs}
    for i in range(len(link_of)):
        for j in range(i + 1, len(link_of)):
            if frozenset((link_of[i], link_of[j])) in wanted:
                geom.addCollisionPair(pin.CollisionPair(i, j))
    data, gdata = model.createData(), pin.GeometryData(geom)
    robot = Robot.from_urdf(PANDA)
    checked = 0
    for _ in range(20):
        q = robot.neutral()
        q[:7] = rng.uniform(robot.lower[:7], robot.upper[:7])
        qp = pin.neutral(model)
        qp[:7], qp[7], qp[8] = q[:7], q[7], q[7]
        pin.computeDistances(model, data, geom, gdata, qp)
        spheres = panda_model.world_spheres(robot, q)
        for k, pair in enumerate(geom.collisionPairs):
            a, b = link_of[pair.first], link_of[pair.second]
            sa = spheres[[n == a for n in panda_model.links]]
            sb = spheres[[n == b for n in panda_model.links]]
            d = (
                np.linalg.norm(sa[:, None, :3] - sb[None, :, :3], axis=2)
                - sa[:, None, 3]
                - sb[None, :, 3]
            )
            exact = gdata.distanceResults[k].min_distance
            assert d.min() <= exact + 1e-9, (a, b, d.min(), exact)
            checked += 1
    assert checked > 100
