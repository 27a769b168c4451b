//! The 3D viewer: one self-contained HTML file that shows the robot, its scene, the Cartesian path
//! and the executed trajectories, and plays them, offline from `file://` with nothing installed.
//!
//! The viewer is an output like the trajectory CSV: a writer over plain data. Its callers (the
//! command line's `smooth --view` and `run --view`, the report's `viewer/` folder, the Python
//! module's `Trajectory.to_html`) describe a page as a [`ViewerInput`] (the robot, its geometry
//! model, the scene, a collision checker for the clearance, the path, the executed trajectories by
//! strategy) and call the one [`ViewerData::build`]; [`to_html`] / [`write_html`] turn the data
//! into the page. Nothing in here plans or times anything; with a checker the clearance of every
//! sample the page keeps is the checker's.
//!
//! # What the page embeds
//! - The viewer's script (`src/viewer/assets/viewer.js`): three.js 0.187.0 with its STL, COLLADA
//!   and OBJ loaders and OrbitControls, and the viewer's own source (`src/viewer/web/src/`),
//!   bundled by esbuild (`src/viewer/web/build.sh`, reproducible, committed, so that building the
//!   crate needs neither node nor a network). three.js's MIT licence is quoted in the page.
//! - The data, as JSON inside `<script type="application/json" id="ikpath-data">`, with `<`, `>`,
//!   `&`, U+2028 and U+2029 written as `\u00XX` escapes so that no text from a user's file can end
//!   the element; the page puts every name on screen through `textContent`. Meshes are embedded
//!   once each (deduplicated by content, [`ViewerData::add_mesh`]) as base64.
//!
//! # The data model
//! [`ViewerData`] holds a [`ViewerRobot`] (links in parent-before-child order, each with the fixed
//! transform from its parent's frame, the movable joint that carries it, turning by `sign * q[index]
//! + offset` radians about a unit axis, and its visuals: a mesh or a primitive at an origin), the
//! meshes, the scene's objects and tool ([`ViewerScene`]), the Cartesian path with its uncovered
//! points ([`ViewerPath`]) and one [`StrategyData`] per strategy: sample times and joint vectors
//! (thinned to a display rate, [`StrategyData::from_samples`]), segment spans with their names and
//! kinds, optional clearance per sample and the ghost configurations before and after each
//! reconfiguration. Lengths are metres, angles radians, times seconds, every pose in the robot's
//! base frame (the tool's in the tool frame); a transform is a translation and a unit quaternion
//! `[x, y, z, w]`.
//!
//! # The page's own kinematics and the test hook
//! The page builds the robot as a three.js scene graph, one node per link with local transform
//! `origin * Rot(axis, sign * q[index] + offset)`, in a z-up world that *is* the robot base frame
//! (no display rotation), and poses it at a time by interpolating the embedded samples linearly
//! (a sample time gives the sample itself). [`ViewerRobot::link_frames`] is the same forward
//! kinematics in Rust.
//!
//! Its URL query `?t=SECONDS` (and `&strategy=NAME`) poses the arm at that time (clamped to
//! `[0, duration]`, paused), then the page writes into `<pre id="ikpath-state">` (as text, so
//! HTML-escaped) `{"ready": true, "time": t, "duration": D, "strategy": NAME, "tool_position": [x,
//! y, z], "links": {LINK: [16 numbers, the column-major world transform]}, ...}` read from its own
//! scene graph; the extra fields are `joints` (the interpolated joint vector), `segment`,
//! `clearance`, `overlay`, `webgl` (whether it could render) and `camera` (`view_projection`,
//! column-major, `viewport` `[left, top, width, height]` of the canvas and `window`, the page's
//! inner size, in CSS pixels, so a test can find a link on a screenshot of that size).
//! `&overlay=NAME` (or `none`) picks the strategy drawn as a translucent overlay (by default the
//! first other one). A bad query writes `{"ready": false, "error": "..."}`.
//!
//! # Example
//! ```
//! use ikpath::viewer::{to_html, StrategyData, ViewerData, ViewerRobot};
//! use ikpath::robot::Robot;
//!
//! let robot = Robot::akb_irv1();
//! let mut data = ViewerData::new("demo", ViewerRobot::from_robot(&robot));
//! let times = [0.0, 0.5, 1.0];
//! let joints = [[0.0; 6], [0.2, -0.1, 0.1, 0.0, 0.3, 0.0], [0.4, -0.2, 0.2, 0.0, 0.6, 0.0]];
//! let segments = ["track1", "track1", "track1"];
//! data.strategies.push(StrategyData::from_columns("exact", &times, &joints, &segments, None, 50.0).unwrap());
//! let page = to_html(&data).unwrap();
//! assert!(page.starts_with("<!DOCTYPE html>") && page.contains("id=\"ikpath-state\""));
//! ```

mod base64;
mod data;
mod html;
mod input;
mod models;
mod opw;
mod samples;

pub use data::*;
pub use html::{to_html, write_html, THREE_VERSION};
pub use input::ViewerInput;
