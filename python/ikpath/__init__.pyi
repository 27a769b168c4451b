"""ikpath: optimal inverse-kinematics configuration selection along Cartesian paths for 6-axis arms.

Conventions (the same as the Rust library and the ``ikpath`` command line):

- SI units everywhere: metres and radians (seconds, rad/s, ... for rates and trajectories).
- Base frame = DH frame 0; tool frame = DH frame 6, origin at the end-effector point.
- A pose row is ``[x, y, z, roll, pitch, yaw]`` with ``R = Rz(yaw) @ Ry(pitch) @ Rx(roll)``; a
  pose matrix is the homogeneous ``base_T_tool`` (last row ``[0, 0, 0, 1]``).
- Joint values ``q_i = theta_i - offset_i``, wrapped to ``(-pi, pi]``.
- The eight IK branches have stable labels, :data:`BRANCHES`: ``1``..``4`` front-above,
  front-below, rear-above, rear-below (the paper's configurations), ``1f``..``4f`` their wrist
  flips ``(q4 + pi, -q5, q6 + pi)``.
- Points are 1-based and runs inclusive ``[first, last]`` in every dict (blocks, switches,
  uncovered runs); array rows are 0-based as usual in numpy.
- Limit sets: ``"table1"`` (the robot's own limits; alias ``"robot"``), ``"survey"`` (the paper's
  Section 3.2.1 set: q1, q4, q6 in [-pi, pi], |q2|, |q3|, |q5| <= 5 pi / 6) or ``"none"``.
- Candidate sets: ``4`` (the paper's four configurations) or ``8`` (all branches with their
  2 pi copies inside the limits).

Arrays: every array argument is read as float64. A C- or Fortran-ordered or strided float64
array is read in place (no copy); float32, float16 and integer arrays, and nested lists, are
converted to float64; boolean, complex, string and object arrays are refused with a ValueError.

Errors: bad input (a NaN, a wrong shape or dtype, an unknown name, a malformed file) raises
``ValueError`` with the one-line message the command line prints for it, naming the argument and
row (``poses[3]: pose.position[0] is not finite (NaN)``). An uncoverable path is not an error: the
plan says so (``feasible``, ``metrics["uncovered"]``). A ``RuntimeError`` starting with
``ikpath: internal error`` is a bug of ikpath (a Rust panic stopped at the boundary).

Batch calls (``ik``, ``fk``, ``plan``, ``compare``, ``smooth``) release the GIL while they compute.
"""

import os
from typing import Any, Literal, Optional, Sequence, Tuple, Union, final

import numpy as np
import numpy.typing as npt

__all__ = [
    "BRANCHES",
    "DEFAULTS",
    "PRESETS",
    "Plan",
    "Robot",
    "Trajectory",
    "__version__",
    "compare",
    "experiment",
    "fk",
    "ik",
    "plan",
    "read_path",
    "smooth",
    "suite",
    "suite_rows",
    "to_ros",
]

__version__: str

BRANCHES: list[str]
"""The eight branch labels in slot order: ``['1', '2', '3', '4', '1f', '2f', '3f', '4f']``.
Axis 1 of :func:`ik`'s answer follows this order."""

PRESETS: list[str]
"""The built-in robot names accepted by :class:`Robot` (``'akb-irv1'``, ...)."""

DEFAULTS: dict[str, Any]
"""What every keyword left out means, by keyword name, taken from the Rust library's defaults (the
command line's too; docs/conventions.md section 7.5): ``strategy`` ``'exact'``, ``criterion``
``'reconfiguration'``, ``limits`` ``'table1'`` (the robot's own), ``candidates`` ``8``, ``fixed``
``'1'``, ``home`` zeros, ``weights`` ones, ``tool_speed`` 0.1 m/s, ``speed`` 0.1 m/s, ``rate``
250.0 Hz, ``blend`` True, ``points`` 1000. A keyword whose default is ``None`` takes its value
from here."""

_LimitSetName = Literal["none", "survey", "table1", "robot"]
_StrategyName = Literal["paper", "exact", "fixed", "nearest"]
_CriterionName = Literal["label", "reconfiguration", "time"]
_PathLike = Union[str, "os.PathLike[str]"]
_ArrayLike = npt.ArrayLike
_RobotLike = Union["Robot", _PathLike]
"""Every ``robot`` argument takes a :class:`Robot`, or a preset name or robot file as
:class:`Robot` does."""
_PosesLike = Union[_ArrayLike, _PathLike]
"""A path: ``(N, 6)`` pose rows or ``(N, 4, 4)`` pose matrices (N >= 2), or a path file name
(CSV ``x,y,z,roll,pitch,yaw`` with a header line, or ``.json``) read exactly as the command line's
``--path FILE`` reads it (with the file's name and tool-axis declaration)."""

@final
class Robot:
    """An immutable 6-axis robot of the supported class (the paper's AKB-IRV1 and arms of its
    geometry), validated on construction.

    ``Robot(name_or_file)`` takes a preset name (:data:`PRESETS`) or a robot file, exactly as the
    command line's ``--robot``. Raises ``ValueError`` naming the file, line or field for an unknown
    preset or a bad file. ``package_path`` (folders where a URDF's ``package://`` meshes are found),
    ``srdf`` (MoveIt's SRDF: link pairs never checked) and ``joint_limits`` (MoveIt's
    ``joint_limits.yaml``: the rates it gives replace the robot's, so a URDF robot can be timed)
    are the command line's ``--package-path``, ``--srdf``, ``--joint-limits``; the robot's geometry
    is loaded from them where ``plan`` or ``smooth`` get a ``scene``.
    """

    def __new__(
        cls,
        name_or_file: _PathLike,
        package_path: Optional[Sequence[_PathLike]] = None,
        srdf: Optional[_PathLike] = None,
        joint_limits: Optional[_PathLike] = None,
    ) -> "Robot": ...
    def group_state(self, name: str) -> npt.NDArray[np.float64]:
        """The joint vector (radians, shape (6,)) of a ``group_state`` of the robot's SRDF, as
        ``smooth(start=NAME, home=NAME)`` takes it; ValueError without an SRDF or such a state."""
    @property
    def name(self) -> str:
        """The robot's name."""
    @property
    def source(self) -> str:
        """Where its numbers come from."""
    @property
    def dh(self) -> Optional[npt.NDArray[np.float64]]:
        """Standard (Spong) DH rows ``A_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)``, shape (6, 4):
        columns ``a`` (m), ``alpha`` (rad), ``d`` (m), ``offset`` (rad); ``None`` for a robot given
        by its OPW parameters (an industrial preset, a YAML or URDF file)."""
    @property
    def limits(self) -> npt.NDArray[np.float64]:
        """The robot's own joint limits (limit set ``"table1"``), shape (6, 2): ``[min, max]`` per
        joint, radians, inclusive."""
    def limits_for(self, limits: _LimitSetName) -> npt.NDArray[np.float64]:
        """The limits a limit set selects, shape (6, 2), radians (``-inf``/``inf`` where unbounded)."""
    @property
    def max_velocity(self) -> Optional[npt.NDArray[np.float64]]:
        """Joint velocity limits (magnitudes), rad/s, shape (6,); None if the robot gives none."""
    @property
    def max_acceleration(self) -> Optional[npt.NDArray[np.float64]]:
        """Joint acceleration limits, rad/s^2, shape (6,); None if the robot gives none."""
    @property
    def max_jerk(self) -> Optional[npt.NDArray[np.float64]]:
        """Joint jerk limits, rad/s^3, shape (6,); None if the robot gives none."""

def ik(robot: _RobotLike, poses: _ArrayLike, limits: _LimitSetName = "none") -> npt.NDArray[np.float64]:
    """All eight IK branches of every pose.

    ``poses``: shape ``(N, 6)`` rows ``[x, y, z, roll, pitch, yaw]`` or ``(N, 4, 4)`` matrices
    (a rotation block that is not a rotation matrix is refused).

    Returns shape ``(N, 8, 6)`` float64: ``out[i, b]`` is the joint vector (radians, wrapped to
    ``(-pi, pi]``) of branch ``BRANCHES[b]`` at pose ``i``, or a row of NaN where that branch has no
    solution inside the limit set (``"none"``: where the pose is out of its reach). Every
    non-NaN row reproduces its pose under :func:`fk` to 1e-9. The same numbers as
    ``ikpath ik --pose ... --limits L --json`` (its ``q`` where ``within_limits``).
    """

def fk(robot: _RobotLike, q: _ArrayLike) -> npt.NDArray[np.float64]:
    """Forward kinematics of every joint vector: ``q`` shape ``(N, 6)`` radians -> shape
    ``(N, 4, 4)`` float64 homogeneous matrices ``base_T_tool`` (metres). The same numbers as
    ``ikpath fk --joints ... --json`` (its ``matrix``)."""

def experiment(number: int, points: int = 1000) -> npt.NDArray[np.float64]:
    """The paper's Experiment ``number`` (1-4) sampled at ``points`` points (>= 2, both ends
    included): shape ``(points, 6)`` rows ``[x, y, z, roll, pitch, yaw]``, the very numbers the
    library samples, so ``plan(robot, experiment(3, 200))`` plans the path
    ``ikpath plan --experiment 3 --points 200`` plans."""

def read_path(file: _PathLike) -> npt.NDArray[np.float64]:
    """A path file (CSV ``x,y,z,roll,pitch,yaw`` with a header line, or ``.json``) as shape
    ``(N, 6)`` rows. Roll, pitch, yaw are recomputed from the parsed rotation (equal to the
    file's to rounding); pass the file name itself to :func:`plan`, :func:`compare` or
    :func:`smooth` to plan exactly what the command line plans."""

@final
class Plan:
    """A strategy's plan of a path (returned by :func:`plan`): per point the chosen branch and
    joint vector, the metrics every strategy is judged by, and, for the exact planner, its
    certificate of optimality. Immutable; every property returns a new object."""

    @property
    def strategy(self) -> str:
        """The strategy's name (``"exact"``, ``"paper"``, ...)."""
    def __len__(self) -> int:
        """Number of points."""
    @property
    def labels(self) -> list[Optional[str]]:
        """Per point the chosen branch label; None where the point is uncovered."""
    @property
    def joints(self) -> npt.NDArray[np.float64]:
        """Per point the chosen joint vector, shape (N, 6), radians; NaN rows where uncovered."""
    @property
    def tool_angles(self) -> npt.NDArray[np.float64]:
        """Per point the rotation about the tool z axis (radians) the joints realise on top of the
        path's pose: 0 unless the tool axis is free; NaN where uncovered. Shape (N,)."""
    @property
    def feasible(self) -> bool:
        """Whether every point is covered."""
    @property
    def metrics(self) -> dict[str, Any]:
        """The plan's metrics, the fields of ``ikpath plan --json``: ``feasible`` (bool),
        ``uncovered`` (list of ``[first, last]`` runs), ``label_switches`` (int), ``jumps`` (int or
        None), ``reconfigurations`` (int: label switches plus joint jumps the velocity limits
        cannot make in one nominal time step; None without joint values), ``joint_travel``
        (weighted, radians; None without joint values), ``blocks``, ``switches``."""
    @property
    def blocks(self) -> list[dict[str, Any]]:
        """The blocks: maximal runs of covered points with one label,
        ``{"label": str, "first": int, "last": int}`` (1-based, inclusive)."""
    @property
    def switches(self) -> list[dict[str, Any]]:
        """The label switches, ``{"at": int, "from": str, "to": str}``; ``at`` is the first
        (1-based) point of the new block."""
    @property
    def certificate(self) -> Optional[dict[str, Any]]:
        """The exact planner's certificate: ``status`` (``"optimal"`` or ``"infeasible"`` with
        ``uncovered`` runs), ``cost`` ``{"primary", "secondary"}`` (the proven optimum: primary =
        the criterion's count, secondary = joint travel) and ``stretches`` (per covered stretch
        its ``run`` and optimal ``cost``). None for every other strategy."""
    @property
    def executed_duration(self) -> Optional[float]:
        """The duration of the plan's executed trajectory, seconds: set for the time criterion's
        exact plan (the executed selection's, executed at the plan's tool speed), None otherwise."""
    @property
    def time_selection(self) -> Optional[dict[str, Any]]:
        """The time criterion's executed selection (exact planner, ``criterion="time"``):
        ``executed_duration``, ``stretches`` (per covered stretch the winning contender and its
        executed seconds), ``contenders`` (``name``, ``model_duration``, ``executed_duration``,
        ``verified``, ``stretches``, ``chosen``), ``skipped`` and ``plan``. None for every other
        plan."""
    @property
    def chosen(self) -> list[str]:
        """The contenders whose plans the executed selection kept (``"exact (time)"`` for the
        model optimum, ``"paper"``, ``"fixed 1"``, ...); empty for every other plan."""
    @property
    def options(self) -> dict[str, Any]:
        """The options the plan was made with (strategy, criterion, limits, candidates, timing,
        weights, strategy_options, tool_axis, executed_selection)."""

def plan(
    robot: _RobotLike,
    poses: _PosesLike,
    strategy: _StrategyName = "exact",
    criterion: _CriterionName = "reconfiguration",
    limits: _LimitSetName = "table1",
    candidates: Literal[4, 8] = 8,
    *,
    fixed: str = "1",
    home: Optional[Sequence[float]] = None,
    weights: Optional[Sequence[float]] = None,
    tool_speed: Optional[float] = None,
    tool_axis_step_deg: Optional[float] = None,
    tool_axis_range_deg: Optional[Tuple[float, float]] = None,
    scene: Optional[_PathLike] = None,
) -> Plan:
    """Plans a path: per point one available candidate, chosen by ``strategy``.

    - ``strategy``: ``"exact"`` (the exact planner: provably minimises the criterion's count,
      then weighted joint travel, over the candidate set), ``"paper"`` (the paper's pair-priority
      rule), ``"fixed"`` (one label for the whole path, ``fixed``), ``"nearest"`` (greedy nearest
      in joint space from ``home``, radians, default zeros).
    - ``criterion``: ``"reconfiguration"`` (label switches or joint jumps beyond what the velocity
      limits allow in one nominal time step) or ``"label"`` (label switches only).
    - ``limits``, ``candidates``: the limit set and candidate set (module docs); by default the
      robot's own limits and all eight branches.
    - ``weights``: per-joint weights of joint travel (default all 1).
    - ``scene``: a scene file (``--scene``): candidates that violate its clearances are not used,
      and the exact planner keeps only motions it certifies clear (optimal among clear plans).
    - ``tool_speed`` (m/s, default 0.1): the nominal timing that sets the
      continuity bound of the reconfiguration criterion.
    - ``tool_axis_step_deg`` (and optionally ``tool_axis_range_deg``, degrees): declare the
      rotation about the tool z axis free and sample it at this step (a path file's own
      declaration is used when not given).

    The same plan as ``ikpath plan --strategy S --criterion C --limits L --candidates K --json``
    on the same path, with the same defaults (:data:`DEFAULTS`). Raises ValueError for bad input;
    an uncoverable path gives an infeasible plan, not an error.
    """

@final
class Trajectory:
    """A time-optimal, jerk-limited trajectory along a plan, at rest at both ends (returned by
    :func:`smooth`): tracking segments timed under the joint velocity, acceleration and jerk limits
    and the tool-speed cap, joined by the reconfigurations (stop, move, resume, or a verified blend
    through them). The arrays are the samples at the summary's rate, the ones the trajectory was
    verified on (the rows of ``ikpath smooth --out``). Immutable; every property returns a new
    object."""

    @property
    def time(self) -> npt.NDArray[np.float64]:
        """Sample times, seconds, shape (M,): uniform at the rate, the last sample at the end."""
    @property
    def q(self) -> npt.NDArray[np.float64]:
        """Joint positions at the sample times, shape (M, 6), radians."""
    @property
    def qd(self) -> npt.NDArray[np.float64]:
        """Joint velocities at the sample times, shape (M, 6), rad/s."""
    @property
    def qdd(self) -> npt.NDArray[np.float64]:
        """Joint accelerations at the sample times, shape (M, 6), rad/s^2."""
    @property
    def segment(self) -> list[str]:
        """Per sample the piece it belongs to: ``"track1"``, ``"reconf1"``, ``"track2"``, ..."""
    @property
    def duration(self) -> float:
        """Duration, seconds."""
    @property
    def verified(self) -> bool:
        """Whether every sample verifies: joint limits (by the sampled values and by finite
        differences), tool speed, tool deviation by FK, rest at both ends. The failed checks are
        ``summary["verified"]["failures"]``."""
    @property
    def summary(self) -> dict[str, Any]:
        """The document ``ikpath smooth --json`` prints (radians): ``duration``, ``speed``,
        ``limits``, ``verified``, ``reconfigurations`` (per reconfiguration ``at``, ``from``, ``to``,
        ``start``, ``end``, ``method``, ...), ``rate``, ``samples``, ``stop_duration``, ``segments``,
        ``angle_unit``, ``path``, ``robot``, ``limit_set``, ``strategy``, ``points``,
        ``label_switches``; for the time criterion's exact plan also ``time_selection`` (``chosen``,
        ``speed``, ``rate``, ``blend``, ``contenders``: per contender ``name``, ``model_duration``,
        ``executed_duration``, ``verified``, ``chosen``; ``skipped`` when the path was too long)."""
    def sample(
        self, t: float
    ) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]:
        """Position (rad), velocity (rad/s) and acceleration (rad/s^2) at ``t`` seconds (clamped to
        ``[0, duration]``), three arrays of shape (6,)."""
    def to_html(
        self,
        path: _PathLike,
        *,
        urdf: Optional[_PathLike] = None,
        scene: Optional[_PathLike] = None,
        title: Optional[str] = None,
    ) -> None:
        """Writes a 3D viewer of the trajectory to ``path``: one self-contained HTML page that opens
        offline in any browser, the page ``ikpath smooth --view`` writes (docs/conventions.md
        section 13): the robot from the visual meshes of ``urdf`` (the trajectory's robot's URDF
        file; capsules without it), the path, the trajectory with play, scrub, orbit. ``scene``, a
        scene TOML file, adds its objects and tool and the clearance of every sample. The URL query
        ``?t=SECONDS`` poses the arm and writes its state into ``<pre id="ikpath-state">``. Raises
        ``ValueError`` naming the file for a URDF of another robot, a missing mesh, a bad scene."""
    def __len__(self) -> int:
        """Number of samples."""

def smooth(
    robot: _RobotLike,
    plan_or_poses: Union[Plan, _PosesLike],
    speed: float = 0.1,
    rate: float = 250.0,
    *,
    blend: bool = True,
    strategy: Optional[_StrategyName] = None,
    criterion: Optional[_CriterionName] = None,
    limits: Optional[_LimitSetName] = None,
    candidates: Optional[Literal[4, 8]] = None,
    fixed: Optional[str] = None,
    home: Optional[Union[Sequence[float], str]] = None,
    scene: Optional[_PathLike] = None,
    start: Optional[Union[Sequence[float], str]] = None,
    approach: Optional[float] = None,
    retreat: Optional[float] = None,
    detour_budget: Optional[float] = None,
) -> Trajectory:
    """Turns a plan into a trajectory a controller can run: ``ikpath smooth``.

    - ``plan_or_poses``: a :class:`Plan` (smoothed on its own path, limits and options; no
      planning keyword may then be given), or poses / a path file, planned here with the planning
      keywords and the defaults of :func:`plan` and ``ikpath smooth`` (:data:`DEFAULTS`:
      ``strategy="exact"``, ``criterion="reconfiguration"``, ``limits="table1"``,
      ``candidates=8``, ``fixed="1"``, ``home`` zeros), so ``smooth(robot, poses)`` executes
      ``plan(robot, poses)``.
    - ``speed``: cap on the tool speed while tracking, m/s; ``rate``: sample rate, Hz.
    - ``blend``: try a verified blend through each reconfiguration instead of stopping
      (``False``: ``--no-blend``, stop at every reconfiguration).
    - ``scene``: a scene file (``--scene``): poses are planned in the cell, and the trajectory is
      verified against the scene on every sample and between samples (the summary's
      ``verified.collision_ok``, ``min_clearance``, ``min_clearance_pair``, ``min_clearance_time``).
    - ``start`` / ``home``: the configuration the robot starts in / goes to at the end
      (``--start`` / ``--home``): six joint values, radians, or the name of a ``group_state`` of
      the robot's SRDF (``Robot(..., srdf=)``); the trajectory begins at ``start`` and ends at
      ``home`` (segments ``approach`` and ``home``), and the plan knows the move from the start
      (the nearest strategy starts its search there, else at ``home``). ``approach`` /
      ``retreat``: metres along the tool's -z onto the first point / off the last (tracked lines,
      segments ``approach`` and ``retreat``). In a cell every motion off the path is a detour where
      its direct motion is not clear; ``detour_budget``: milliseconds per detour search
      (``--detour-budget``, default 500). The summary's ``ends`` lists the motions with their
      ``method`` (``direct``, ``detour``, ``line``).

    The same trajectory as ``ikpath smooth`` with the same options on the same path: ``summary``
    is its ``--json`` document, the arrays the rows of its ``--out`` CSV. A trajectory that fails
    a check is returned (``verified`` False, the failures in the summary), as the command line
    writes it and exits 3. Raises ValueError for bad input and for an infeasible plan.
    """

def to_ros(robot: _RobotLike, trajectory: Trajectory, path: Optional[_PathLike] = None) -> dict[str, Any]:
    """The trajectory as a ROS 2 ``trajectory_msgs/msg/JointTrajectory`` (the document of
    ``ikpath smooth --format ros``), as a dict with every field of the message: ``header`` (stamp
    zero, empty ``frame_id``), ``joint_names`` (the robot's: a URDF's joint names, else
    ``joint_1`` .. ``joint_6``), ``points`` (one per sample: ``positions``, ``velocities``,
    ``accelerations`` of 6, ``effort`` empty, ``time_from_start`` ``{sec, nanosec}`` rounded to
    the nearest nanosecond; the first point at 0). Written to ``path`` too when given: YAML for a
    name ending in ``.yaml`` / ``.yml``, JSON otherwise. Raises ValueError when the trajectory was
    made for another robot."""

def compare(
    robot: _RobotLike,
    poses: _PosesLike,
    strategies: Sequence[_StrategyName] = ("paper", "exact", "fixed", "nearest"),
    criterion: _CriterionName = "reconfiguration",
    limits: _LimitSetName = "table1",
    candidates: Literal[4, 8] = 8,
    *,
    fixed: str = "1",
    home: Optional[Sequence[float]] = None,
    weights: Optional[Sequence[float]] = None,
    tool_speed: Optional[float] = None,
    tool_axis_step_deg: Optional[float] = None,
    tool_axis_range_deg: Optional[Tuple[float, float]] = None,
) -> list[dict[str, Any]]:
    """Plans a path with each strategy (the options of :func:`plan`) and tabulates the plans: one
    dict per strategy, in the order given, ready for ``pandas.DataFrame``:
    ``strategy``, ``feasible``, ``uncovered_points``, ``label_switches``, ``reconfigurations``,
    ``joint_travel`` (None where unknown) and ``best``: the metrics (``"uncovered_points"``,
    ``"label_switches"``, ``"reconfigurations"``, ``"joint_travel"``) for which this strategy is
    among the best (lowest; compared among the plans covering the most points)."""

def suite_rows(
    scenario: _PathLike,
    client: Optional[Any] = None,
    partitions: Optional[int] = None,
    *,
    quick: bool = False,
) -> dict[str, Any]:
    """Runs the suite ``scenario`` (a scenario file, or a built-in name as ``ikpath run`` takes
    it: a ``random`` or ``random_availability`` path source) and returns ``{"name", "rows",
    "totals"}``: one dict per path and plan (the strategies, then the time plan ``"exact
    (time)"``; the columns of the results database's ``runs`` table: ``suite``, ``seed``,
    ``robot``, ``strategy``, ``criterion``, ``points``, ``uncoverable``, ``planned``, ``error``,
    ``solved``, ``uncovered``, ``label_switches``, ``jumps``, ``reconfigurations``,
    ``primary_count``, ``joint_travel``, ``model_seconds``, ``executed_seconds``, ``verified``,
    ``plan_time_s``, ``execute_time_s``), in seed order, and per plan its totals over the paths.

    - ``client``: None runs locally, every core; a ``dask.distributed.Client`` runs one task per
      part on its workers (each task on one thread).
    - ``partitions``: the number of contiguous parts of the seed range (the shards ``K/N`` of
      ``ikpath run --shard``); default 1 locally, four per worker thread on a cluster, at most one
      per path.
    - ``quick``: the suite cut to its ``quick_count`` (``--quick``).

    Every row but its two timings is a function of the scenario and the seed: the same rows
    locally, on a cluster, in any partition and from ``ikpath run --db``. Needs neither pandas
    nor Dask (unless ``client`` is given). Raises ValueError for a scenario that is not a suite."""

def suite(
    scenario: _PathLike,
    client: Optional[Any] = None,
    partitions: Optional[int] = None,
    *,
    quick: bool = False,
) -> Any:
    """:func:`suite_rows` as a ``pandas.DataFrame``: one row per path and plan, its columns those
    of :func:`suite_rows`' rows, in that order; ``attrs["totals"]`` the totals per plan,
    ``attrs["suite"]`` the suite's name. Needs pandas (``pip install './python[dask]'``, which
    brings Dask too); raises ImportError naming :func:`suite_rows` without it."""
