//! The report's viewer pages: a scenario's executed trajectories as one 3D viewer page
//! (`ikpath::viewer`), written to `viewer/<scenario>.html` for the scenarios whose strategies
//! differ and by `ikpath run --view`.

use std::path::Path as FsPath;

use super::run::{ScenarioResult, SingleResult, StrategyResult};
use super::scenario::Scenario;
use crate::error::{Error, Result};
use crate::geometry::RobotGeometry;
use crate::plan::registry::StrategyKind;
use crate::trajectory::Trajectory;
use crate::viewer::{ViewerData, ViewerInput};

/// The name the page gives the exact planner's plan under the time criterion.
pub(crate) const TIME_PLAN: &str = "exact (time)";

/// The trajectory of a strategy that executed in one piece: over the whole path, or over its one
/// covered stretch where the points before or after it are uncovered; `None` for a plan executed
/// stretch by stretch around uncovered points inside the path (the page plays one continuous
/// motion), not executed, or without a path.
fn one_piece(sr: &StrategyResult) -> Option<&Trajectory> {
    match sr.smoothing.as_ref()?.as_ref().ok()?.as_slice() {
        [one] => Some(&one.trajectory),
        _ => None,
    }
}

/// The strategies a scenario's page offers, in its order: the paper's rule first and the exact
/// planner second (so that it is the first one's overlay), then the others in the scenario's
/// order, then the exact planner under the time criterion where its plan differs from the exact
/// planner's; each only where it executed in one piece.
pub(crate) fn page_strategies(s: &SingleResult) -> Vec<(String, &Trajectory)> {
    let rank = |k: StrategyKind| match k {
        StrategyKind::Paper => 0,
        StrategyKind::Exact => 1,
        _ => 2,
    };
    let mut order: Vec<&StrategyResult> = s.strategies.iter().collect();
    order.sort_by_key(|x| rank(x.strategy)); // stable: the scenario's order among the others
    let mut out: Vec<(String, &Trajectory)> = order
        .iter()
        .filter_map(|x| one_piece(x).map(|t| (x.strategy.name().to_string(), t)))
        .collect();
    if let Some(t) = &s.exact_time {
        let exact = s
            .strategies
            .iter()
            .find(|x| x.strategy == StrategyKind::Exact)
            .and_then(|x| x.plan.as_ref().ok());
        let differs = match (&t.plan, exact) {
            (Ok(p), Some(e)) => p.choice() != e.choice(),
            _ => true,
        };
        if let (true, Some(traj)) = (differs, one_piece(t)) {
            out.push((TIME_PLAN.to_string(), traj));
        }
    }
    out
}

/// The robot's geometry model for the page: a cell's (its collision shapes), else a URDF robot
/// file's (visual meshes, else collision shapes); `None` (capsules) for a preset or another robot
/// file.
///
/// # Errors
/// As [`RobotGeometry::from_urdf_file`] (a mesh that cannot be found or read).
pub(crate) fn geometry_of(scenario: &Scenario) -> Result<Option<RobotGeometry>> {
    // a cell's model is drawn by its collision shapes, so that the page of a compiled-in cell
    // (whose robot carries no visual meshes) is the page of the same cell read from its files
    if let Some(g) = scenario.cell.geometry() {
        return Ok(Some(g.clone().without_visuals()));
    }
    match &scenario.robot_file {
        Some(f) if f.extension().is_some_and(|e| e.eq_ignore_ascii_case("urdf")) && f.is_file() => {
            RobotGeometry::from_urdf_file(&scenario.robot, f, &[]).map(Some)
        }
        _ => Ok(None),
    }
}

/// The page of a single-path scenario: its robot (from its URDF's meshes, else capsules), its
/// path with the points no candidate covers, and the strategies of [`page_strategies`]; `None`
/// when the scenario has no path (published availability) or none of its strategies executed in
/// one piece.
///
/// # Errors
/// As [`geometry_of`] and [`ViewerData::build`].
pub(crate) fn scenario_page(r: &ScenarioResult, s: &SingleResult) -> Result<Option<ViewerData>> {
    let Some(path) = &s.path else { return Ok(None) };
    let strategies = page_strategies(s);
    if strategies.is_empty() {
        return Ok(None);
    }
    let sc = &r.scenario;
    let geometry = geometry_of(sc)?;
    let mut input = ViewerInput::new(&format!("{}: {}", sc.name, sc.description), &sc.robot);
    input.geometry = geometry.as_ref();
    input.path = Some(path);
    input.uncovered = s
        .availability
        .uncovered()
        .iter()
        .flat_map(|run| run.first - 1..run.last)
        .collect();
    input.strategies = strategies;
    ViewerData::build(&input).map(Some)
}

/// Writes the page of a scenario that `ikpath run --view FILE` names (atomically).
///
/// # Errors
/// [`Error::InvalidSetting`] (field `--view`) for a suite, a scenario without a path, or one
/// none of whose strategies executed in one piece; the errors of [`scenario_page`] and
/// [`crate::viewer::write_html`].
pub(crate) fn write_run_page(file: &FsPath, r: &ScenarioResult) -> Result<()> {
    let refuse = |reason: String| Error::invalid_setting("--view", file.display(), reason);
    let super::run::Outcome::Single(s) = &r.outcome else {
        return Err(refuse(format!(
            "scenario {} is a suite of paths; the viewer shows one path",
            r.scenario.name
        )));
    };
    match scenario_page(r, s)? {
        Some(data) => crate::viewer::write_html(file, &data),
        None => Err(refuse(format!(
            "scenario {}: no strategy executed in one piece (a path with poses, no uncovered point inside its covered stretch, smoothing enabled)",
            r.scenario.name
        ))),
    }
}

/// Writes the page of a scenario whose strategies differ into the report folder, as
/// `viewer/<scenario>.html`, and returns that relative path and the strategies it shows; `None`
/// where [`scenario_page`] has no page.
///
/// # Errors
/// As [`scenario_page`]; [`Error::Io`] when the file cannot be written.
pub(super) fn write_report_page(
    w: &mut super::folder::Writer,
    r: &ScenarioResult,
    s: &SingleResult,
) -> Result<Option<(String, Vec<String>)>> {
    let Some(data) = scenario_page(r, s)? else {
        return Ok(None);
    };
    let rel = format!("viewer/{}.html", r.scenario.name);
    w.put(&rel, &crate::viewer::to_html(&data)?)?;
    Ok(Some((rel, data.strategies.into_iter().map(|x| x.name).collect())))
}
