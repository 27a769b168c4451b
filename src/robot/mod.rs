//! The immutable robot description: the arm's OPW parameters (the one kinematic model the solver
//! reads), optional fixed base and tool frames, joint limits, rates and where each number comes from.
//!
//! Conventions: lengths in metres, angles in radians; limits are inclusive and apply to joint
//! values `q`. A `Robot` is validated once, at construction, and never changes: the kinematics
//! functions take it by reference (Pinocchio's model / data split).
//!
//! Every robot is of the OPW class (an ortho-parallel base and a spherical wrist, see [`opw`]'s
//! docs and [`OpwParameters`]); robot *kinds* are loaders that produce the same `Robot`:
//! - presets compiled into the binary ([`Robot::preset`], [`PRESETS`]): the paper's AKB-IRV1 and
//!   every arm parameter set rs-opw-kinematics 3.0.0 ships (`robots/presets/*.toml`);
//! - ikpath robot TOML files, either standard-DH rows of the paper's class (converted to OPW at
//!   load: [`to_opw`]) or OPW parameters ([`Robot::from_toml_str`]);
//! - ROS-Industrial opw_kinematics parameter YAML ([`Robot::from_yaml_str`]);
//! - URDF ([`Robot::from_urdf_str`]), whose tool link (e.g. `tool0`) becomes the tool frame.
//!
//! The solver never asks where a robot came from. The tool pose ikpath reports (`base_T_tool`) is
//! the tool frame in the base frame: the OPW flange (for a DH robot, DH frame 6) unless a loader set a
//! tool frame, in the model base frame unless a loader set a base frame.
//!
//! One idea per file: [`Robot`] itself (`description.rs`), joint vectors and [`wrap`] (`joints.rs`),
//! [`JointLimit`] and [`LimitSet`] (`joint_limits.rs`), [`Rates`], [`Provenance`], the OPW model
//! and its forward kinematics (`opw.rs`), DH rows and their conversion (`dh.rs`), the scale checks
//! every robot passes (`ranges.rs`), the robot as plain data for other processes (`record.rs`); the loaders, each adding its constructor to `Robot`: robot
//! TOML (`file.rs`), YAML (`yaml.rs`), URDF (`urdf.rs`), a name or a file by its extension
//! (`load.rs`), the presets (`presets.rs`).

mod description;
mod dh;
mod file;
mod joint_limits;
mod joints;
mod load;
pub(crate) mod opw;
mod presets;
mod provenance;
mod ranges;
mod rates;
mod record;
mod urdf;
mod yaml;

pub use description::{Robot, DEFAULT_JOINT_NAMES};
pub use dh::{check_dh_class, to_opw, DhRow, DH_TWISTS};
pub use file::to_opw_toml;
pub use joint_limits::{JointLimit, LimitSet, LimitViolation, SURVEY_LIMITS};
pub use joints::{wrap, Joints};
pub use opw::{joint_from_model, OpwParameters};
pub use presets::{preset_info, PresetInfo, PRESETS};
pub use provenance::Provenance;
pub use ranges::{check_dh_ranges, check_ranges};
pub use rates::Rates;
pub use record::{FrameRecord, RobotRecord};
