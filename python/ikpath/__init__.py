"""ikpath: choose, along a Cartesian tool path, which IK configuration a 6-axis arm uses at every
point, prove the choice optimal, and time it into a trajectory.

The functions are those of the Rust library, with numpy arrays in and out; see ``__init__.pyi``
for every signature, shape and unit.
"""

from ikpath._ikpath import (
    BRANCHES,
    DEFAULTS,
    PRESETS,
    Plan,
    Robot,
    Trajectory,
    __version__,
    compare,
    experiment,
    fk,
    ik,
    plan,
    read_path,
    smooth,
    to_ros,
)
from ikpath._suite import suite, suite_rows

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
