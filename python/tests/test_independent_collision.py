"""ikpath's trajectories in a cell, checked by an independent collision library and kinematics.

ikpath certifies its trajectories in a cell (``ikpath smooth --scene FILE``) clear at every sample
and between samples, with its own checker (parry3d-f64 on its own forward kinematics). This module
checks the samples it writes with nothing of ikpath's but the CSV and JSON it prints:

- **Forward kinematics** here, from the URDF's XML (``xml.etree``, numpy): every joint's
  ``<origin xyz rpy>`` and revolute ``<axis>``, fixed joints riding on their parent, each
  ``<collision>`` element at its own ``<origin>``; the tool frame is ``tool0``. It is checked
  against the path file (the approach line's end configuration puts the tool on the path's first
  pose, its start 5 cm back along the tool's -z) and against ``ikpath fk``.
- **Collision and distance** by FCL (python-fcl): the URDF's collision STL files read here (binary
  or ASCII) as FCL BVH meshes, the scene TOML's boxes (full extents), cylinders (along local z,
  centred) and spheres as FCL primitives at ``pose = [x, y, z, roll, pitch, yaw]`` (R = Rz Ry Rx),
  the scene's ``[tool]`` on ``tool0``. Both libraries treat a mesh as its triangles (a surface) and
  a primitive as a solid.
- **What "clear" means** (docs/conventions.md sections 12, 12.1): every robot link and the tool
  against every scene object at the scene's ``clearance``; every two links with geometry that are
  neither joined by a joint nor disabled by the SRDF at ``self_clearance``; the tool against the
  links below the wrist (not on the last two bodies, which carry the tool rigidly or touch it at
  the flange) at ``self_clearance``; pairs named in ``allow`` never. A pair violates when FCL finds
  the shapes in contact or its distance below the required clearance less ``TOL``.

``TOL`` = 1e-5 m: at a sample both sides evaluate the same joint vector on the same float32 STL
vertices (widened exactly), so the distances differ only by the two libraries' GJK stopping
criteria (FCL's 1e-6 m; parry's documented ``1e-6 m + 1e-4 d`` on curved shapes, a few microns at
the distances of this cell). Nothing here checks between the samples (no point of the arm's meshes
moves more than about 3 mm between two 4 ms samples in these runs); the detours' edges and the
straight motions they replace are sampled densely instead (every ``DENSE`` rad).

Tests:

1. The IRB 2400 seam cell with ``--start``, ``--approach``, ``--retreat``, ``--home``: every CSV
   sample clear; FCL's least margin and ikpath's ``min_clearance`` (pair, time, distance) agree.
2. Detours: (a) the seam cell on the fixed label 1, whose transit across the clamp's points is a
   detour; (b) a constructed cell (the seam cell and a sphere on the forearm half-way along the
   move from ``--start``, written to a temporary folder), whose move from the start is a detour.
   Each detour's samples and edges (densely) are clear in FCL, and (negative controls) the straight
   joint motion between its first and last waypoint collides in FCL; so does the direct transit
   ikpath keeps, and reports colliding (exit 3), when the detour search has no time.
3. The kinematics here agree with the path file and with ``ikpath fk`` (so the frames match).
4. The vertex filter and the coverage, on the seam cell and on a constructed one (the seam cell and
   a sphere on the flipped wrist's forearm at the middle point, clear of the other wrist there,
   which removes one label at some points and, with the other label's removals, every candidate at
   others): every candidate (the labelled solutions of ``ikpath ik`` with their 2 pi copies inside
   the URDF's limits) checked in FCL against ``availability --json`` (kept ones not violating,
   removed ones violating, their pair and distance FCL's, ``band`` counted: the least margin within
   TOL of 0, where the two libraries may disagree); the points FCL finds coverable are ikpath's
   covered points and the labelled points of ``plan --scene``, whose motions (straight joint
   motions sampled every ``DENSE`` rad) are clear in FCL but into a point the plan calls blocked.
"""

import itertools
import json
import math
import pathlib
import tomllib
import xml.etree.ElementTree as ET

import fcl
import numpy as np
import pytest

from conftest import ROOT, num, rot_rpy

URDF = ROOT / "robots/abb_irb2400/abb_irb2400_support/urdf/irb2400.urdf"
SRDF = ROOT / "robots/abb_irb2400/abb_irb2400_moveit_config/config/abb_irb2400.srdf"
LIMITS = ROOT / "robots/abb_irb2400/abb_irb2400_moveit_config/config/joint_limits.yaml"
SCENE = ROOT / "experiments/cells/irb2400-seam.toml"
SEAM = ROOT / "experiments/paths/irb2400-seam.csv"
HOME_DEG = ["10", "-5", "5", "0", "20", "0"]
TOL = 1e-5
# the straight motions of the negative controls are sampled every DENSE rad of the largest joint
DENSE = 0.005


# --- the robot, from the URDF's XML ------------------------------------------------------------


def _floats(text, default):
    return np.array([float(v) for v in text.split()]) if text else np.array(default, float)


def _origin(el) -> np.ndarray:
    """The homogeneous matrix of an element's <origin> (identity without one)."""
    o = el.find("origin")
    m = np.eye(4)
    if o is not None:
        m[:3, :3] = rot_rpy(*_floats(o.get("rpy"), [0, 0, 0]))
        m[:3, 3] = _floats(o.get("xyz"), [0, 0, 0])
    return m


def _axis_rotation(axis: np.ndarray, angle: float) -> np.ndarray:
    """Rodrigues' rotation about a unit axis, as a homogeneous matrix."""
    k = axis / np.linalg.norm(axis)
    kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    m = np.eye(4)
    m[:3, :3] = np.eye(3) + math.sin(angle) * kx + (1 - math.cos(angle)) * kx @ kx
    return m


def _resolve(uri: str, urdf: pathlib.Path) -> pathlib.Path:
    """package://PKG/REL as ANCESTOR/REL for an ancestor of the URDF named PKG, or ANCESTOR/PKG/REL."""
    if uri.startswith("package://"):
        pkg, rel = uri[len("package://"):].split("/", 1)
        for d in urdf.resolve().parents:
            for c in ([d / rel] if d.name == pkg else []) + [d / pkg / rel]:
                if c.exists():
                    return c
        raise FileNotFoundError(uri)
    return urdf.parent / uri.removeprefix("file://")


def read_stl(path: pathlib.Path) -> tuple[np.ndarray, np.ndarray]:
    """Vertices (3n x 3, float64) and triangles (n x 3) of a binary or ASCII STL (binary when the
    file's size is the header's triangle count's)."""
    data = path.read_bytes()
    n = int.from_bytes(data[80:84], "little") if len(data) >= 84 else -1
    if len(data) == 84 + 50 * n:
        rec = np.dtype([("normal", "<f4", 3), ("v", "<f4", (3, 3)), ("attr", "<u2")])
        v = np.frombuffer(data, dtype=rec, count=n, offset=84)["v"].reshape(-1, 3).astype(np.float64)
    else:
        words = data.decode("ascii").split()
        v = np.array([[float(w) for w in words[i + 1:i + 4]] for i, w in enumerate(words) if w == "vertex"])
    assert len(v) % 3 == 0 and len(v) > 0, path
    return v, np.arange(len(v)).reshape(-1, 3)


def bvh(vertices: np.ndarray, triangles: np.ndarray) -> fcl.BVHModel:
    m = fcl.BVHModel()
    m.beginModel(len(vertices), len(triangles))
    m.addSubModel(vertices, triangles)
    m.endModel()
    return m


class UrdfRobot:
    """The URDF's kinematic tree and collision elements, with forward kinematics over its six
    revolute joints (in the order they lie from the root to the tool link)."""

    def __init__(self, urdf: pathlib.Path):
        xml = ET.parse(urdf).getroot()
        self.joints = {j.find("child").get("link"): j for j in xml.findall("joint")}
        links = {l.get("name"): l for l in xml.findall("link")}
        roots = [n for n in links if n not in self.joints]
        assert len(roots) == 1, roots
        self.root = roots[0]
        self.tool = "tool0" if "tool0" in links else "flange"
        chain, link = [], self.tool
        while link != self.root:
            chain.append(self.joints[link])
            link = self.joints[link].find("parent").get("link")
        self.movable = [j.get("name") for j in reversed(chain) if j.get("type") in ("revolute", "continuous")]
        assert len(self.movable) == 6, self.movable
        lim = {j.get("name"): j.find("limit") for j in xml.findall("joint")}
        self.lower = np.array([float(lim[n].get("lower")) for n in self.movable])
        self.upper = np.array([float(lim[n].get("upper")) for n in self.movable])
        # every link's parent and its body (the number of movable joints from the root)
        self.parent = {c: j.find("parent").get("link") for c, j in self.joints.items()}
        self.placement = {c: _origin(j) for c, j in self.joints.items()}
        self.axis = {c: _floats(j.find("axis").get("xyz") if j.find("axis") is not None else None, [1, 0, 0])
                     for c, j in self.joints.items()}
        self.order = sorted(links, key=self._depth)
        self.body = {}
        for name in self.order:
            j = self.joints.get(name)
            self.body[name] = 0 if j is None else self.body[self.parent[name]] + (j.get("type") != "fixed")
        # collision elements: (link, origin in the link frame, FCL geometry)
        self.parts, self.mesh_files = [], {}
        for name, l in links.items():
            for c in l.findall("collision"):
                self.parts.append((name, _origin(c), _geometry(c.find("geometry"), urdf)))
                mesh = c.find("geometry/mesh")
                if mesh is not None:
                    self.mesh_files.setdefault(name, []).append((_origin(c), _resolve(mesh.get("filename"), urdf)))
        self.geometric = sorted({p[0] for p in self.parts}, key=self.order.index)

    def _depth(self, link: str) -> int:
        d = 0
        while link in self.parent:
            link, d = self.parent[link], d + 1
        return d

    def fk(self, q) -> dict[str, np.ndarray]:
        """Every link's frame in the base (root) frame at joint vector `q` (URDF joint values)."""
        value = dict(zip(self.movable, q))
        frames = {}
        for name in self.order:
            j = self.joints.get(name)
            if j is None:
                frames[name] = np.eye(4)
                continue
            m = frames[self.parent[name]] @ self.placement[name]
            kind = j.get("type")
            if kind in ("revolute", "continuous"):
                assert j.get("name") in value, f"{j.get('name')}: a movable joint outside the chain"
                m = m @ _axis_rotation(self.axis[name], value[j.get("name")])
            else:
                assert kind == "fixed", kind
            frames[name] = m
        return frames

    def geometric_parent(self, link: str):
        """The nearest ancestor of `link` with collision geometry (None for the root)."""
        p = self.parent.get(link)
        while p is not None and p not in self.geometric:
            p = self.parent.get(p)
        return p

    def adjacent(self, a: str, b: str) -> bool:
        """Parent and child in the tree of the links with geometry (MoveIt's adjacent links)."""
        return self.geometric_parent(a) == b or self.geometric_parent(b) == a


def _geometry(g, base: pathlib.Path):
    """An FCL geometry of a URDF <geometry> or a scene shape table, with a sphere bounding it
    (centre in the shape's frame, radius)."""
    if isinstance(g, dict):
        kind = next(k for k in ("box", "cylinder", "sphere", "mesh") if k in g)
        if kind == "box":
            return fcl.Box(*g["box"]), np.zeros(3), 0.5 * float(np.linalg.norm(g["box"]))
        if kind == "cylinder":
            r, l = g["cylinder"]["radius"], g["cylinder"]["length"]
            return fcl.Cylinder(r, l), np.zeros(3), math.hypot(r, l / 2)
        if kind == "sphere":
            return fcl.Sphere(g["sphere"]["radius"]), np.zeros(3), g["sphere"]["radius"]
        v, t = read_stl(base.parent / g["mesh"])
        return _mesh(v * np.broadcast_to(np.asarray(g.get("scale", 1.0), float), 3), t)
    el = g[0]
    if el.tag == "mesh":
        v, t = read_stl(_resolve(el.get("filename"), base))
        return _mesh(v * _floats(el.get("scale"), [1, 1, 1]), t)
    if el.tag == "box":
        size = _floats(el.get("size"), None)
        return fcl.Box(*size), np.zeros(3), 0.5 * float(np.linalg.norm(size))
    if el.tag == "cylinder":
        r, l = float(el.get("radius")), float(el.get("length"))
        return fcl.Cylinder(r, l), np.zeros(3), math.hypot(r, l / 2)
    assert el.tag == "sphere", el.tag
    return fcl.Sphere(float(el.get("radius"))), np.zeros(3), float(el.get("radius"))


def _mesh(v: np.ndarray, t: np.ndarray):
    centre = 0.5 * (v.min(axis=0) + v.max(axis=0))
    return bvh(v, t), centre, float(np.linalg.norm(v - centre, axis=1).max())


def srdf_disabled(path: pathlib.Path) -> set[frozenset]:
    return {frozenset((d.get("link1"), d.get("link2"))) for d in ET.parse(path).getroot().findall("disable_collisions")}


def transform(m: np.ndarray) -> fcl.Transform:
    return fcl.Transform(m[:3, :3], m[:3, 3])


def pose_matrix(p) -> np.ndarray:
    m = np.eye(4)
    m[:3, :3] = rot_rpy(*p[3:])
    m[:3, 3] = p[:3]
    return m


# --- the cell in FCL ---------------------------------------------------------------------------


class FclCell:
    """The robot, its tool and the scene's objects as FCL objects, and every checked pair.

    A pair whose bounding spheres are more than its clearance plus ``FAR`` apart is not given to
    FCL: the spheres' gap, a lower bound on its distance, stands for the distance. Every other
    pair's distance is FCL's; FCL's contact test runs on those within ``NEAR`` (FCL's distance is
    0, or -1 for a mesh against a primitive, when the shapes meet: both count as contact)."""

    FAR, NEAR = 0.05, 1e-3

    def __init__(self, robot: UrdfRobot, scene_file: pathlib.Path, srdf: pathlib.Path):
        s = tomllib.loads(scene_file.read_text())
        self.robot = robot
        self.clearance = float(s.get("clearance", 0.0))
        self.self_clearance = float(s.get("self_clearance", 0.0))
        allow = {frozenset(p) for p in s.get("allow", [])}
        self.objects = {}
        for o in s.get("object", []):
            geom, centre, radius = _geometry(o, scene_file)
            m = pose_matrix(o["pose"])
            self.objects[o["name"]] = [(fcl.CollisionObject(geom, transform(m)), m[:3, :3] @ centre + m[:3, 3], radius)]
        # the moving parts: (name, frame link, origin in that frame, FCL object, bounding sphere)
        self.moving = [(link, link, origin, fcl.CollisionObject(geom), centre, radius)
                       for link, origin, (geom, centre, radius) in robot.parts]
        t = s.get("tool")
        tool = []
        if t is not None:
            geom, centre, radius = _geometry(t, scene_file)
            on_tool = pose_matrix(t["pose"])
            self.moving.append((t["name"], robot.tool, on_tool, fcl.CollisionObject(geom), centre, radius))
            tool = [t["name"]]
        disabled = srdf_disabled(srdf)
        links = robot.geometric
        pairs = [(a, b, self.clearance) for a in links + tool for b in self.objects]
        pairs += [(a, b, self.self_clearance) for i, a in enumerate(links) for b in links[i + 1:]
                  if not robot.adjacent(a, b) and frozenset((a, b)) not in disabled]
        pairs += [(a, tool[0], self.self_clearance) for a in links if tool and robot.body[a] < 5]
        self.pairs = [p for p in pairs if frozenset(p[:2]) not in allow]

    def place(self, q) -> dict[str, list]:
        """Every named part at `q`: [(FCL object, bounding sphere centre in the base frame, radius)]."""
        frames = self.robot.fk(q)
        placed = dict(self.objects)
        for name, link, origin, obj, centre, radius in self.moving:
            m = frames[link] @ origin
            obj.setTransform(transform(m))
            placed.setdefault(name, []).append((obj, m[:3, :3] @ centre + m[:3, 3], radius))
        return placed

    def distances(self, q) -> list[tuple[str, str, float, float, bool]]:
        """Every checked pair at `q`: (a, b, required clearance, distance, in contact)."""
        placed = self.place(q)
        out = []
        for a, b, c in self.pairs:
            d, contact = math.inf, False
            for oa, ca, ra in placed[a]:
                for ob, cb, rb in placed[b]:
                    gap = float(np.linalg.norm(ca - cb)) - ra - rb
                    if gap > c + self.FAR:
                        d = min(d, gap)
                        continue
                    di = fcl.distance(oa, ob, fcl.DistanceRequest(), fcl.DistanceResult())
                    hit = di <= 0.0 or (
                        di < self.NEAR and fcl.collide(oa, ob, fcl.CollisionRequest(), fcl.CollisionResult()) > 0)
                    d, contact = min(d, max(di, 0.0)), contact or hit
            out.append((a, b, c, d, contact))
        return out

    @staticmethod
    def violating(pairs) -> list[tuple[str, str, float, float]]:
        """The pairs in contact or closer than their clearance less TOL."""
        return [(a, b, c, d) for a, b, c, d, hit in pairs if hit or d < c - TOL]

    def violations(self, q) -> list[tuple[str, str, float, float]]:
        return self.violating(self.distances(q))


@pytest.fixture(scope="module")
def robot() -> UrdfRobot:
    return UrdfRobot(URDF)


@pytest.fixture(scope="module")
def seam_cell(robot) -> FclCell:
    return FclCell(robot, SCENE, SRDF)


# --- the command line ---------------------------------------------------------------------------


def cell_flags(scene=SCENE):
    return ["--robot", URDF, "--srdf", SRDF, "--joint-limits", LIMITS, "--scene", scene, "--path", SEAM]


def read_trajectory(path: pathlib.Path):
    """(time, q, segment) of every row of a trajectory CSV."""
    lines = path.read_text().splitlines()
    head = lines[0].split(",")
    assert head[:7] == ["time", "q1", "q2", "q3", "q4", "q5", "q6"] and head[-1] == "segment", head
    rows = [l.split(",") for l in lines[1:]]
    return [(float(r[0]), np.array([float(v) for v in r[1:7]]), r[-1]) for r in rows]


def all_violations(cell: FclCell, rows) -> list[tuple]:
    return [(t, seg, a, b, c, d) for t, q, seg in rows for a, b, c, d in cell.violations(q)]


def describe(found) -> str:
    return "; ".join(f"t = {t} s ({seg}): {a} - {b} at {d:.6g} m, required {c}" for t, seg, a, b, c, d in found[:10])


def straight(a, b, step=DENSE):
    """The straight joint motion from a to b, sampled every `step` rad of the largest joint travel."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    n = max(2, int(math.ceil(np.max(np.abs(b - a)) / step)) + 1)
    return [a + (b - a) * s for s in np.linspace(0.0, 1.0, n)]


def polyline_violations(cell, waypoints):
    return [(i, a, b, d) for i in range(len(waypoints) - 1)
            for q in straight(waypoints[i], waypoints[i + 1]) for a, b, c, d in cell.violations(q)]


# --- 0. the shapes mean in FCL what they mean in the scene file ------------------------------


def test_fcl_boxes_are_full_extents_and_cylinders_lie_along_z():
    def gap(geom, at):
        ball = fcl.CollisionObject(fcl.Sphere(0.01), fcl.Transform(np.array(at, float)))
        return fcl.distance(fcl.CollisionObject(geom), ball, fcl.DistanceRequest(), fcl.DistanceResult())
    box = fcl.Box(0.2, 0.4, 0.6)
    assert [gap(box, p) for p in ([0.5, 0, 0], [0, 0.5, 0], [0, 0, 0.5])] == pytest.approx([0.39, 0.29, 0.19], abs=1e-9)
    cyl = fcl.Cylinder(0.1, 1.0)
    assert [gap(cyl, p) for p in ([0, 0, 0.7], [0.7, 0, 0], [0, 0.7, 0])] == pytest.approx([0.19, 0.59, 0.59], abs=1e-9)


# --- 1. the seam cell with its ends ---------------------------------------------------------------


@pytest.fixture(scope="module")
def ends_run(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("ends") / "ends.csv"
    doc = cli.json("smooth", *cell_flags(), "--start", "all-zeros", "--approach", "0.05", "--retreat", "0.04",
                   "--degrees", "--home", *HOME_DEG, "--out", out)
    return doc, read_trajectory(out)


def test_the_seam_cell_with_its_ends_is_clear_at_every_sample_in_fcl(ends_run, seam_cell):
    doc, rows = ends_run
    assert doc["verified"]["collision_ok"] is True
    segments = {seg for _, _, seg in rows}
    assert {"approach", "retreat", "home"} <= segments and any(s.startswith("track") for s in segments)
    # the checked pairs: every link and the torch against the objects but the allowed torch - plate
    names = {frozenset(p[:2]) for p in seam_cell.pairs}
    assert frozenset(("torch", "seam_plate")) not in names and frozenset(("torch", "clamp")) in names
    assert frozenset(("link_4", "clamp")) in names and frozenset(("link_1", "link_4")) in names
    assert frozenset(("link_4", "link_6")) not in names  # disabled by the SRDF
    evaluated = [(t, seg, seam_cell.distances(q)) for t, q, seg in rows]
    found = [(t, seg, a, b, c, d) for t, seg, pairs in evaluated for a, b, c, d in seam_cell.violating(pairs)]
    assert not found, describe(found)
    # FCL's least margin over the samples is ikpath's (pair, time and distance)
    v = doc["verified"]
    best = min((d - c, t, a, b, d) for t, _, pairs in evaluated for a, b, c, d, _ in pairs)
    at = min(rows, key=lambda r: abs(r[0] - v["min_clearance_time"]))
    named = [d for a, b, c, d, _ in seam_cell.distances(at[1]) if [a, b] == v["min_clearance_pair"]]
    assert len(named) == 1 and abs(named[0] - v["min_clearance"]) <= TOL, (named, v)
    c = seam_cell.clearance if v["min_clearance_pair"][1] in seam_cell.objects else seam_cell.self_clearance
    assert abs(best[0] - (v["min_clearance"] - c)) <= TOL, (best, v)


# --- 2. detours ---------------------------------------------------------------------------------


def check_detour(cell: FclCell, rows, motion: dict, segment: str):
    """A detour's CSV samples and its edges clear in FCL; its direct motion colliding in FCL."""
    assert motion["method"] == "detour" and motion["detour"]["found"] is True, motion
    waypoints = [np.array(w) for w in motion["detour"]["waypoints"]]
    assert len(waypoints) >= 3
    if "from" in motion:
        assert np.allclose(waypoints[0], motion["from"], atol=1e-9)
        assert np.allclose(waypoints[-1], motion["to"], atol=1e-9)
    mine = [r for r in rows if r[2] == segment]
    assert mine, segment
    found = all_violations(cell, rows)
    assert not found, describe(found)
    edges = polyline_violations(cell, waypoints)
    assert not edges, edges[:5]
    # the negative control: the straight motion the detour replaces collides
    direct = [v for q in straight(waypoints[0], waypoints[-1]) for v in cell.violations(q)]
    assert direct, "the direct motion a detour replaces is clear in FCL"
    return direct


def test_the_transit_across_the_clamp_detours_and_its_direct_motion_collides(cli, seam_cell, tmp_path):
    out = tmp_path / "fixed1.csv"
    doc = cli.json("smooth", *cell_flags(), "--strategy", "fixed", "--fixed", "1", "--out", out)
    transit = doc["transits"][0]
    assert transit["name"] == "transit1"
    direct = check_detour(seam_cell, read_trajectory(out), transit, "transit1")
    assert any("clamp" in (a, b) for a, b, _, _ in direct), direct[:5]
    # with no time to search, ikpath keeps the direct transit and reports it colliding (exit 3):
    # FCL finds the collision in the samples it writes
    out = tmp_path / "fixed1-direct.csv"
    r = cli.run("smooth", *cell_flags(), "--strategy", "fixed", "--fixed", "1", "--detour-budget", "0.001",
                "--out", out, "--json")
    assert r.returncode == 3, r.stderr
    v = json.loads(r.stdout)
    assert v["verified"]["collision_ok"] is False and v["transits"][0]["method"] != "detour"
    rows = read_trajectory(out)
    evaluated = [(t, seg, seam_cell.distances(q)) for t, q, seg in rows]
    found = [(t, seg, a, b, c, d) for t, seg, pairs in evaluated for a, b, c, d in seam_cell.violating(pairs)]
    assert found and {seg for _, seg, *_ in found} == {"transit1"}, describe(found)
    assert any("clamp" in (a, b) for _, _, a, b, _, _ in found), describe(found)
    # and the closest approach ikpath reports is FCL's
    best = min((d - c, t, [a, b], d) for t, _, pairs in evaluated for a, b, c, d, _ in pairs)
    w = v["verified"]
    assert best[2] == w["min_clearance_pair"] and abs(best[3] - w["min_clearance"]) <= TOL, (best, w)


def test_a_sphere_in_the_way_of_the_move_from_the_start_makes_it_a_detour(cli, robot, tmp_path):
    # where the move from the start goes: the seam's first configuration (ikpath's plan, without
    # the sphere); the start: that configuration turned 1.4 rad about the base
    first = cli.json("smooth", *cell_flags(), "--start", *map(num, [0.0] * 6))["ends"][0]["to"]
    goal = np.array(first)
    start = goal.copy()
    start[0] -= 1.4
    assert robot.lower[0] <= start[0]
    # the sphere: on the forearm's (link_4's) mesh half-way along the straight move
    mid = 0.5 * (start + goal)
    frames = robot.fk(mid)
    (origin, mesh), = robot.mesh_files["link_4"]
    v, _ = read_stl(mesh)
    world = (frames["link_4"] @ origin @ np.c_[v, np.ones(len(v))].T).T[:, :3]
    centre = world[np.argmax(world[:, 2])]
    text = SCENE.read_text() + (
        f'\n[[object]]\nname = "ball"\nsphere = {{ radius = 0.05 }}\n'
        f"pose = [{num(centre[0])}, {num(centre[1])}, {num(centre[2])}, 0, 0, 0]\n")
    scene = tmp_path / "ball.toml"
    scene.write_text(text)
    cell = FclCell(robot, scene, SRDF)
    assert not cell.violations(start) and not cell.violations(goal), "the construction blocks an end"
    out = tmp_path / "ball.csv"
    doc = cli.json("smooth", *cell_flags(scene), "--start", *map(num, start), "--detour-budget", "5000", "--out", out)
    move = doc["ends"][0]
    assert move["name"] == "approach" and np.allclose(move["from"], start, atol=1e-12)
    assert np.allclose(move["to"], goal, atol=1e-9), "the sphere changed the plan"
    rows = read_trajectory(out)
    direct = check_detour(cell, rows, move, "approach")
    assert any("ball" in (a, b) for a, b, _, _ in direct), direct[:5]
    assert doc["verified"]["collision_ok"] is True and doc["detours"] == 1


# --- 3. the frames: the kinematics here against the path file and ikpath fk --------------------


def test_the_kinematics_here_put_the_tool_where_ikpath_does(cli, robot, ends_run):
    doc, rows = ends_run
    seam = np.loadtxt(SEAM, delimiter=",", skiprows=1)
    line = doc["ends"][1]
    assert line["method"] == "line"
    on = robot.fk(line["to"])[robot.tool]
    want = pose_matrix(seam[0])
    assert np.linalg.norm(on[:3, 3] - want[:3, 3]) < 1e-6
    assert np.linalg.norm(on[:3, :3] - want[:3, :3]) < 1e-6
    back = robot.fk(line["from"])[robot.tool]
    assert np.linalg.norm(back[:3, 3] - (want[:3, 3] - 0.05 * want[:3, 2])) < 1e-6
    # ikpath fk at samples spread over the trajectory, every segment
    picks = sorted({0, len(rows) - 1, *range(0, len(rows), max(1, len(rows) // 12))})
    for k in picks:
        t, q, seg = rows[k]
        m = np.array(cli.json("fk", "--robot", URDF, "--joints", *map(num, q))["matrix"])
        mine = robot.fk(q)[robot.tool]
        assert np.abs(mine - m).max() < 1e-9, (t, seg, mine, m)


# --- 4. the vertex filter and the coverage -----------------------------------------------------


def in_limit_copies(robot: UrdfRobot, q) -> list[np.ndarray]:
    """The candidates one IK solution gives (docs/conventions.md section 4): every joint vector
    ``q + 2 pi k`` (an integer ``k`` per joint) inside the URDF's joint limits."""
    per_joint = []
    for v, lo, hi in zip(q, robot.lower, robot.upper):
        turns = range(math.ceil((lo - v) / (2 * math.pi)) - 1, math.floor((hi - v) / (2 * math.pi)) + 2)
        per_joint.append([v + k * 2 * math.pi for k in turns if lo <= v + k * 2 * math.pi <= hi])
    return [np.array(c) for c in itertools.product(*per_joint)]


def verdict(pairs) -> tuple[str, float]:
    """FCL's verdict on a joint vector from its pairs and its least margin (``d - c``, -inf on
    contact): ``violates`` (contact, or a margin below -TOL), ``clear`` (every margin at least
    TOL), else ``band`` (the least margin within TOL of 0: the two libraries may differ)."""
    least = min((-math.inf if hit else d - c) for _, _, c, d, hit in pairs)
    return ("violates" if least < -TOL else "clear" if least >= TOL else "band"), least


@pytest.fixture(scope="module")
def seam_solutions(cli) -> list[list[dict]]:
    """``ikpath ik --json`` at every pose of the seam: per point its eight labelled solutions (the
    joint values ``availability --json`` lists only for the candidates it removes)."""
    poses = np.loadtxt(SEAM, delimiter=",", skiprows=1)
    return [cli.json("ik", "--robot", URDF, "--pose", *map(num, p))["solutions"] for p in poses]


def ball_scene(robot: UrdfRobot, solutions, folder: pathlib.Path):
    """The seam cell and a sphere ``ball`` where, at the path's middle point ``P``, the second
    candidate there (label ``lb``, joints ``qb``) meets it and the first (``la``, ``qa``) clears it:
    over the vertices of ``qb``'s meshes on the wrist's bodies (4 to 6, where the two differ), the
    one farthest (FCL's distance) from ``qa``'s arm and tool, the sphere centred on it with a third
    of that distance as its radius. Returns the scene file and ``(P, la, qa, lb, qb, gap)``."""
    p = (len(solutions) + 1) // 2
    there = [(s["label"], in_limit_copies(robot, s["q"])) for s in solutions[p - 1] if s["q"] is not None]
    (la, (qa, *_)), (lb, (qb, *_)) = [(label, c) for label, c in there if c][:2]
    seam = FclCell(robot, SCENE, SRDF)
    arm_a = [o for name, placed in seam.place(qa).items() if name not in seam.objects for o, _, _ in placed]
    frames = robot.fk(qb)
    vertices = []
    for link, meshes in robot.mesh_files.items():
        if robot.body[link] >= 4:
            for origin, mesh in meshes:
                v, _ = read_stl(mesh)
                vertices.append((frames[link] @ origin @ np.c_[v, np.ones(len(v))].T).T[:, :3])
    vertices = np.vstack(vertices)

    def gap(v):
        point = fcl.CollisionObject(fcl.Sphere(1e-9), fcl.Transform(v))
        return min(fcl.distance(o, point, fcl.DistanceRequest(), fcl.DistanceResult()) for o in arm_a)

    gaps = np.array([gap(v) for v in vertices])
    centre, far = vertices[np.argmax(gaps)], float(gaps.max())
    scene = folder / "ball.toml"
    scene.write_text(SCENE.read_text() + (
        f'\n[[object]]\nname = "ball"\nsphere = {{ radius = {num(far / 3)} }}\n'
        f"pose = [{num(centre[0])}, {num(centre[1])}, {num(centre[2])}, 0, 0, 0]\n"))
    return scene, (p, la, qa, lb, qb, far)


def survey(cli, robot: UrdfRobot, solutions, scene: pathlib.Path, folder: pathlib.Path) -> dict:
    """Every candidate of the seam in the cell of `scene` with FCL's pairs and verdict, ikpath's
    availability and plan there."""
    cell = FclCell(robot, scene, SRDF)
    candidates = [{"point": i, "label": s["label"], "q": q, "pairs": (pairs := cell.distances(q)),
                   "verdict": verdict(pairs)}
                  for i, here in enumerate(solutions, 1) for s in here if s["q"] is not None
                  for q in in_limit_copies(robot, s["q"])]
    out = folder / f"{scene.stem}-plan.csv"
    plan = cli.json("plan", *cell_flags(scene), "--out", out)
    rows = [r.split(",") for r in out.read_text().splitlines()[1:]]
    planned = {int(r[0]): (r[1], np.array([float(v) for v in r[2:8]])) for r in rows if r[1]}
    return {"scene": scene, "cell": cell, "candidates": candidates, "plan": plan, "planned": planned,
            "availability": cli.json("availability", *cell_flags(scene))}


@pytest.fixture(scope="module")
def ball(robot, seam_solutions, tmp_path_factory):
    return ball_scene(robot, seam_solutions, tmp_path_factory.mktemp("ball"))


@pytest.fixture(scope="module", params=["seam", "ball"])
def surveyed(request, cli, robot, seam_solutions, tmp_path_factory):
    scene = SCENE if request.param == "seam" else request.getfixturevalue("ball")[0]
    return survey(cli, robot, seam_solutions, scene, tmp_path_factory.mktemp(request.param))


def removed_for_collision(s) -> dict[int, dict]:
    """ikpath's collision entries of `availability --json`, each matched to the one candidate here
    at its point, of its label, with its joints (to 1e-9 rad): candidate index -> entry."""
    matched = {}
    for u in s["availability"]["unavailable"]:
        if u["reason"] != "collision":
            continue
        at = [k for k, c in enumerate(s["candidates"]) if (c["point"], c["label"]) == (u["point"], u["label"])
              and np.abs(c["q"] - u["joints"]).max() < 1e-9]
        assert len(at) == 1 and at[0] not in matched, f"ikpath removes a candidate not enumerated here: {u}"
        matched[at[0]] = u
    return matched


def test_the_vertex_filter_removes_exactly_the_candidates_fcl_finds_too_close(surveyed, robot, seam_solutions):
    """Per candidate (one IK solution of ``ikpath ik`` at one point, each of its 2 pi copies inside
    the URDF's limits), FCL's verdict here against ikpath's (``availability --json``):

    - the candidates are IK solutions: the kinematics here put the tool on the point's pose (1e-6);
    - a (point, label) ikpath lists as ``limits`` or ``unreachable`` has no candidate here, and
      every (point, label) without one is so listed (``unreachable`` where ``ik`` has no solution);
    - each ``collision`` entry is a candidate here (point, label, joints); FCL finds it violating
      (contact, or a pair closer than its clearance by more than TOL) or in the band (least margin
      within TOL of 0); its pair is a checked pair that FCL finds too close, at ikpath's distance
      (to TOL; ikpath's 0 is FCL's contact) and with the scene's clearance for it;
    - every other candidate (ikpath keeps it) is not violating in FCL: every pair at its clearance
      less TOL or farther, no contact;
    - a label is in ikpath's runs at a point exactly when one of its candidates there is kept.
    Prints the counts compared, removed and in the band."""
    s = surveyed
    cands, av = s["candidates"], s["availability"]
    poses = np.loadtxt(SEAM, delimiter=",", skiprows=1)
    for c in cands:
        tool = robot.fk(c["q"])[robot.tool]
        want = pose_matrix(poses[c["point"] - 1])
        assert np.abs(tool - want).max() < 1e-6, (c["point"], c["label"], c["q"])
    enumerated = {(c["point"], c["label"]) for c in cands}
    every = {(i, sol["label"]) for i, here in enumerate(seam_solutions, 1) for sol in here}
    none_here = {(u["point"], u["label"]) for u in av["unavailable"] if u["reason"] != "collision"}
    assert none_here == every - enumerated, sorted(none_here ^ (every - enumerated))[:10]
    unreachable = {(i, sol["label"]) for i, here in enumerate(seam_solutions, 1) for sol in here if sol["q"] is None}
    assert {(u["point"], u["label"]) for u in av["unavailable"] if u["reason"] == "unreachable"} == unreachable
    removed = removed_for_collision(s)
    assert av["cell"]["colliding_candidates"] == len(removed)
    problems = []
    for k, u in removed.items():
        c = cands[k]
        kind, least = c["verdict"]
        if kind == "clear":
            problems.append(f"point {c['point']} label {c['label']}: removed ({u['pair']} at {u['distance']:.6g} m), "
                            f"clear in FCL by {least:.6g} m")
        named = [(req, d, hit) for a, b, req, d, hit in c["pairs"] if frozenset((a, b)) == frozenset(u["pair"])]
        assert len(named) == 1, f"ikpath names a pair not checked here: {u}"
        req, d, hit = named[0]
        assert u["required"] == req, (u, req)
        agrees = (hit or d <= TOL) if u["distance"] == 0 else (not hit and abs(d - u["distance"]) <= TOL)
        if not agrees or (not hit and d >= req + TOL):
            problems.append(f"point {c['point']} label {c['label']}: ikpath {u['pair']} at {u['distance']:.6g} m, "
                            f"FCL {d:.6g} m (contact {hit}), required {req}")
    for k, c in enumerate(cands):
        if k not in removed and c["verdict"][0] == "violates":
            a, b, req, d, hit = min(c["pairs"], key=lambda p: -math.inf if p[4] else p[3] - p[2])
            problems.append(f"point {c['point']} label {c['label']}: kept, FCL {a} - {b} at {d:.6g} m "
                            f"(contact {hit}), required {req}")
    assert not problems, "; ".join(problems[:10])
    kept = {(c["point"], c["label"]) for k, c in enumerate(cands) if k not in removed}
    runs = {(i, label) for label, rs in av["runs"].items() for first, last in rs for i in range(first, last + 1)}
    assert runs == kept, sorted(runs ^ kept)[:10]
    band = [c for c in cands if c["verdict"][0] == "band"]
    print(f"{s['scene'].name}: {len(cands)} candidates compared, {len(removed)} removed for collision, "
          f"{sum(c['verdict'][0] == 'violates' for c in cands)} violating in FCL, {len(band)} in the band")


def test_the_plan_covers_every_point_fcl_finds_coverable_and_its_motions_are_clear_in_fcl(surveyed):
    """Coverage, FCL against ikpath: the points where FCL finds a clear candidate (every margin at
    least TOL) are among those ikpath's availability covers, and those among the points where FCL
    finds a candidate not violating (printed: the points between, decided in the band); ``plan
    --scene --json`` labels every covered point and no other (its CSV), each with a candidate here
    of its label (to 1e-9 rad) that FCL does not find violating; between consecutive labelled
    points, the straight joint motion (the planner's motion model, along the path and across a
    reconfiguration alike) sampled every DENSE rad is clear in FCL, except the motion into a point
    the plan calls ``blocked`` (no clear motion reaches it), which must violate in FCL somewhere."""
    s = surveyed
    cell, cands, av, plan, planned = s["cell"], s["candidates"], s["availability"], s["plan"], s["planned"]
    n = av["points"]
    uncovered = {i for first, last in av["uncovered"] for i in range(first, last + 1)}
    covered = set(range(1, n + 1)) - uncovered
    surely = {c["point"] for c in cands if c["verdict"][0] == "clear"}
    maybe = {c["point"] for c in cands if c["verdict"][0] != "violates"}
    assert surely <= covered <= maybe, (sorted(surely - covered), sorted(covered - maybe))
    assert set(planned) == covered, sorted(set(planned) ^ covered)
    assert {i for first, last in plan["uncovered"] for i in range(first, last + 1)} == uncovered
    assert not plan["motions"].get("detours"), "a detour in the plan: its motion is not the straight one"
    for i, (label, q) in planned.items():
        mine = [c for c in cands if (c["point"], c["label"]) == (i, label) and np.abs(c["q"] - q).max() < 1e-9]
        assert len(mine) == 1 and mine[0]["verdict"][0] != "violates", (i, label, q)
    blocked = set(plan.get("blocked", []))
    assert blocked <= covered
    found, motions = [], 0
    for i in sorted(planned):
        if i - 1 in planned:
            motions += 1
            hits = [(a, b, d) for q in straight(planned[i - 1][1], planned[i][1]) for a, b, c, d in cell.violations(q)]
            if bool(hits) != (i in blocked):
                found.append((i - 1, i, planned[i - 1][0], planned[i][0], i in blocked, hits[:3]))
    assert not found, found[:5]
    print(f"{s['scene'].name}: {len(covered)} of {n} points covered, {len(maybe - surely)} decided in the band, "
          f"{motions} motions sampled, {len(blocked)} blocked")


def test_the_ball_cell_removes_some_candidates_at_some_points_and_every_candidate_at_others(cli, robot, ball):
    """The constructed cell is the harder case. The construction, in FCL: at the middle point the
    second candidate touches the ball, and every part of the first is at least two thirds of the
    vertex's distance from it (less TOL), which exceeds the clearance. ikpath there: it removes
    the second candidate for the ball (naming it), keeps a candidate at that point, and leaves
    points uncovered (every candidate removed) where the seam cell covers every point."""
    scene, (p, la, qa, lb, qb, far) = ball
    cell = FclCell(robot, scene, SRDF)
    at_b = [(a, b, d, hit) for a, b, c, d, hit in cell.distances(qb) if "ball" in (a, b)]
    assert any(hit for *_, hit in at_b), at_b
    assert 2 * far / 3 > cell.clearance + TOL, (far, cell.clearance)
    at_a = [(a, b, d) for a, b, c, d, hit in cell.distances(qa) if "ball" in (a, b) and (hit or d < 2 * far / 3 - TOL)]
    assert not at_a, at_a
    av = cli.json("availability", *cell_flags(scene))
    by_ball = {(u["point"], u["label"]) for u in av["unavailable"] if "ball" in u.get("pair", [])}
    assert (p, lb) in by_ball, sorted(by_ball)
    runs = av["runs"]
    kept = {i for rs in runs.values() for f, l in rs for i in range(f, l + 1)}
    assert any(f <= p <= l for f, l in runs[la]), runs[la]
    assert av["uncovered"] and not cli.json("availability", *cell_flags())["uncovered"]
    mixed = sorted({i for i, _ in by_ball} & kept)
    print(f"ball at the middle point {p}: touches {lb}, clears {la} by {2 * far / 3:.4g} m (clearance "
          f"{cell.clearance}); removed for the ball at {len(by_ball)} (point, label) pairs; points where the "
          f"ball removes a label and another is kept: {mixed}; uncovered: {av['uncovered']}")
