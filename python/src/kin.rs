//! `ikpath.ik` and `ikpath.fk` on batches: the caller's array read in place, the answer written
//! into a fresh numpy array, the interpreter lock released while the library computes.

use numpy::prelude::*;
use numpy::{PyArray3, PyReadonlyArrayDyn};
use pyo3::prelude::*;

use ikpath::robot::{LimitSet, Robot};

use crate::boundary::guard;
use crate::convert::{float64_array, joint_view, joints_at, row_error, PoseView};
use crate::names::limit_set;
use crate::options::RobotArg;

/// Per pose, all eight branches in [`ikpath::kinematics::Branch::ALL`] order into `out` (48 numbers per
/// pose): a branch's joint vector where it has a solution inside `set`, NaN elsewhere. The first
/// failing pose stops the batch with its index.
fn solve_batch(
    robot: &Robot,
    poses: &PoseView<'_>,
    set: LimitSet,
    out: &mut [f64],
) -> Result<(), (usize, ikpath::Error)> {
    for (i, block) in out.chunks_exact_mut(48).enumerate() {
        let pose = poses.pose(i).map_err(|e| (i, e))?;
        let solutions = ikpath::kinematics::ik(robot, &pose).map_err(|e| (i, e))?;
        let inside = solutions.within_limits(robot, set);
        for ((slot, solution), ok) in block.chunks_exact_mut(6).zip(&solutions.solutions).zip(inside) {
            match solution {
                Some(s) if ok => slot.copy_from_slice(&s.q),
                _ => slot.fill(f64::NAN),
            }
        }
    }
    Ok(())
}

/// IK of every pose: `(N, 6)` or `(N, 4, 4)` -> `(N, 8, 6)` float64.
#[pyfunction]
#[pyo3(signature = (robot, poses, limits = "none"))]
pub fn ik<'py>(
    py: Python<'py>,
    robot: &Bound<'py, PyAny>,
    poses: &Bound<'py, PyAny>,
    limits: &str,
) -> PyResult<Bound<'py, PyArray3<f64>>> {
    guard(|| {
        let robot = RobotArg::from_py(robot)?;
        let set = limit_set(limits)?;
        let array: PyReadonlyArrayDyn<'py, f64> = float64_array("poses", poses)?;
        let view = PoseView::new("poses", &array)?;
        // SAFETY: every element is written by `solve_batch` before the array is returned (48 per
        // pose, NaN or a joint value); on an error the array is dropped unread.
        let out = unsafe { PyArray3::<f64>::new(py, [view.len(), 8, 6], false) };
        {
            let mut rw = out.readwrite();
            let slice = rw.as_slice_mut()?;
            let robot = robot.get();
            py.detach(|| solve_batch(robot, &view, set, slice))
                .map_err(|(i, e)| row_error("poses", i, e))?;
        }
        Ok(out)
    })
}

/// FK of every joint vector: `(N, 6)` -> `(N, 4, 4)` float64 homogeneous matrices `base_T_tool`.
#[pyfunction]
pub fn fk<'py>(
    py: Python<'py>,
    robot: &Bound<'py, PyAny>,
    q: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray3<f64>>> {
    guard(|| {
        let robot = RobotArg::from_py(robot)?;
        let array = float64_array("q", q)?;
        let view = joint_view("q", &array)?;
        // SAFETY: every element is written below (16 per joint vector); on an error the array is
        // dropped unread.
        let out = unsafe { PyArray3::<f64>::new(py, [view.nrows(), 4, 4], false) };
        {
            let mut rw = out.readwrite();
            let slice = rw.as_slice_mut()?;
            let robot = robot.get();
            py.detach(|| {
                for (i, block) in slice.chunks_exact_mut(16).enumerate() {
                    let m = ikpath::kinematics::fk_matrix(robot, &joints_at(&view, i)).map_err(|e| (i, e))?;
                    for (k, v) in block.iter_mut().enumerate() {
                        *v = m[(k / 4, k % 4)];
                    }
                }
                Ok(())
            })
            .map_err(|(i, e)| row_error("q", i, e))?;
        }
        Ok(out)
    })
}
