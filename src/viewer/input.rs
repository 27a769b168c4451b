//! The one way from ikpath's models and executed trajectories to a page's data
//! ([`ViewerData::build`]): the command line (`smooth --view`, `run --view`), the report
//! (`viewer/<scenario>.html`) and the Python module (`Trajectory.to_html`) all call it.

use rayon::prelude::*;

use super::data::{StrategyData, ViewerData, ViewerPath};
use crate::collision::Checker;
use crate::error::{Error, Result};
use crate::geometry::RobotGeometry;
use crate::path::ToolPath;
use crate::robot::Robot;
use crate::scene::Scene;
use crate::trajectory::Trajectory;

/// What one viewer page shows, as ikpath's own values: the robot and its models, the path and the
/// executed trajectories by strategy name. Plain data; [`ViewerData::build`] turns it into the
/// page's data.
///
/// # Example
/// See [`ViewerData::build`].
#[derive(Debug, Clone)]
pub struct ViewerInput<'a> {
    /// A caption under the robot's name (scenario, path, command).
    pub title: String,
    /// The robot every trajectory was made for.
    pub robot: &'a Robot,
    /// Its geometry model: a URDF's visual meshes; `None` (or the approximate model) draws capsules
    /// from the OPW parameters ([`ViewerData::of_robot`]).
    pub geometry: Option<&'a RobotGeometry>,
    /// The scene's objects and tool, when there is a scene.
    pub scene: Option<&'a Scene>,
    /// A collision checker of the robot in its scene: with one, every sample the page keeps
    /// carries its clearance ([`Checker::clearance`]: the distance of the pair closest to its
    /// required clearance, metres).
    pub checker: Option<&'a Checker>,
    /// The Cartesian path drawn as a line; `None`: the poses of the first trajectory's path.
    pub path: Option<&'a ToolPath>,
    /// 0-based indices of the path points no plan covers (marked in red).
    pub uncovered: Vec<usize>,
    /// The executed trajectories by strategy name, in the order the page offers them (the first
    /// is shown first, the second is its overlay).
    pub strategies: Vec<(String, &'a Trajectory)>,
}

impl<'a> ViewerInput<'a> {
    /// A page of `robot` with nothing else yet.
    pub fn new(title: &str, robot: &'a Robot) -> ViewerInput<'a> {
        ViewerInput {
            title: title.to_string(),
            robot,
            geometry: None,
            scene: None,
            checker: None,
            path: None,
            uncovered: Vec::new(),
            strategies: Vec::new(),
        }
    }
}

impl ViewerData {
    /// The page's data of `input`: the robot from its models ([`ViewerData::of_robot`]), the
    /// scene ([`ViewerData::add_scene`]), the path with its uncovered points, and each trajectory
    /// at its own sample rate thinned to the display rate ([`StrategyData::from_samples`]), with
    /// the clearance of every kept sample when a checker is given. Validated
    /// ([`ViewerData::validate`]).
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] (field `viewer.strategies`) for a trajectory made for another
    /// robot (by name), an uncovered index outside the path, and the errors of
    /// [`ViewerData::of_robot`], [`ViewerData::add_scene`], [`StrategyData::from_samples`] and
    /// [`ViewerData::validate`].
    ///
    /// # Complexity
    /// Linear in the samples and the meshes' bytes; one [`Checker::clearance`] per kept sample (in
    /// parallel).
    ///
    /// # Example
    /// ```
    /// use ikpath::{trajectory, execute::plan_path, path::experiments::experiment, plan::PlanOptions, robot::{LimitSet, Robot}};
    /// use ikpath::viewer::{to_html, ViewerData, ViewerInput};
    /// let (robot, path) = (Robot::akb_irv1(), experiment(1, 20).unwrap());
    /// let o = PlanOptions { limits: LimitSet::Survey, ..Default::default() };
    /// let plan = plan_path(&robot, &path, &o).unwrap();
    /// let t = trajectory::from_plan(&robot, LimitSet::Survey, &path, &plan, &o.settings(&robot, &path).unwrap(),
    ///     &trajectory::Settings::default()).unwrap();
    /// let mut input = ViewerInput::new("Experiment 1, 20 points", &robot);
    /// input.strategies.push(("exact".into(), &t));
    /// let data = ViewerData::build(&input).unwrap();
    /// assert_eq!(data.path.as_ref().unwrap().points.len(), 20);
    /// assert!(to_html(&data).unwrap().contains("ikpath-state"));
    /// ```
    pub fn build(input: &ViewerInput<'_>) -> Result<ViewerData> {
        let mut data = ViewerData::of_robot(&input.title, input.robot, input.geometry)?;
        if let Some(scene) = input.scene {
            data.add_scene(scene)?;
        }
        let poses = match (input.path, input.strategies.first()) {
            (Some(p), _) => Some(p.poses()),
            (None, Some((_, t))) => Some(t.poses()),
            (None, None) => None,
        };
        if let Some(poses) = poses {
            let points: Vec<[f64; 3]> = poses.iter().map(|p| p.position.into()).collect();
            if let Some(&i) = input.uncovered.iter().find(|&&i| i >= points.len()) {
                return Err(Error::invalid_setting(
                    "viewer.uncovered",
                    i,
                    format!("the path has {} points (indices are 0-based)", points.len()),
                ));
            }
            data.path = Some(ViewerPath {
                points,
                uncovered: input.uncovered.clone(),
            });
        }
        for (name, t) in &input.strategies {
            if t.robot().name() != input.robot.name() {
                return Err(Error::invalid_setting(
                    "viewer.strategies",
                    name,
                    format!(
                        "the trajectory was made for robot {}, the page shows robot {}",
                        t.robot().name(),
                        input.robot.name()
                    ),
                ));
            }
            let mut s = StrategyData::from_samples(name, &t.samples()?, None)?;
            if let Some(c) = input.checker {
                let d: Option<Vec<f64>> = s
                    .joints
                    .par_iter()
                    .with_min_len(16)
                    .map(|q| c.clearance(q).closest.map(|p| p.distance))
                    .collect();
                s.clearance = d;
            }
            data.strategies.push(s);
        }
        data.validate()?;
        Ok(data)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::path::experiments::experiment;
    use crate::plan::PlanOptions;
    use crate::robot::LimitSet;

    fn executed(robot: &Robot, path: &ToolPath) -> Trajectory {
        let o = PlanOptions {
            limits: LimitSet::Survey,
            ..Default::default()
        };
        let plan = crate::execute::plan_path(robot, path, &o).unwrap();
        crate::trajectory::from_plan(
            robot,
            LimitSet::Survey,
            path,
            &plan,
            &o.settings(robot, path).unwrap(),
            &crate::trajectory::Settings::default(),
        )
        .unwrap()
    }

    /// The clearance the page carries at a kept sample is the checker's at that sample's joints;
    /// the scene's objects and tool are in the page.
    #[test]
    fn clearance_and_scene_reach_the_page() {
        let robot = Robot::akb_irv1();
        let path = experiment(1, 20).unwrap();
        let t = executed(&robot, &path);
        let scene = Scene::from_toml_str(
            "[[object]]\nname = \"wall\"\nbox = [0.1, 2, 2]\npose = [-1.2, 0, 0, 0, 0, 0]\n\
             [tool]\nname = \"torch\"\ncylinder = { radius = 0.02, length = 0.09 }\npose = [0, 0, 0.045, 0, 0, 0]\n",
            "cell.toml".as_ref(),
        )
        .unwrap();
        let geometry = RobotGeometry::approximate(&robot);
        let checker = Checker::new(&geometry, &scene).unwrap();
        let mut input = ViewerInput::new("cell", &robot);
        input.geometry = Some(&geometry);
        input.scene = Some(&scene);
        input.checker = Some(&checker);
        input.strategies.push(("exact".into(), &t));
        input.uncovered = vec![3];
        let d = ViewerData::build(&input).unwrap();
        let s = &d.strategies[0];
        let c = s.clearance.as_ref().unwrap();
        assert_eq!(c.len(), s.times.len());
        for k in [0, s.times.len() / 2, s.times.len() - 1] {
            let want = checker.clearance(&s.joints[k]).closest.unwrap().distance;
            assert_eq!(c[k], want);
        }
        assert_eq!(d.scene.objects[0].name, "wall");
        assert_eq!(d.scene.tool.as_ref().unwrap().name, "torch");
        assert_eq!(d.path.as_ref().unwrap().uncovered, [3]);
        // the path drawn is the trajectory's own when none is given
        assert_eq!(
            d.path.as_ref().unwrap().points[19],
            <[f64; 3]>::from(path.poses()[19].position)
        );
    }

    #[test]
    fn a_trajectory_of_another_robot_or_a_point_off_the_path_is_refused() {
        let robot = Robot::akb_irv1();
        let path = experiment(1, 20).unwrap();
        let t = executed(&robot, &path);
        let other = Robot::preset("abb-irb2400-10").unwrap();
        let mut input = ViewerInput::new("x", &other);
        input.strategies.push(("exact".into(), &t));
        let e = ViewerData::build(&input).unwrap_err().to_string();
        assert!(e.contains("viewer.strategies") && e.contains(robot.name()), "{e}");
        let mut input = ViewerInput::new("x", &robot);
        input.strategies.push(("exact".into(), &t));
        input.uncovered = vec![20];
        let e = ViewerData::build(&input).unwrap_err().to_string();
        assert!(e.contains("viewer.uncovered"), "{e}");
    }
}
