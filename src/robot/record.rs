//! A robot as plain data ([`RobotRecord`]), for sending it to another process (Python's pickle, a
//! Dask worker): every field of the [`Robot`], numbers bit for bit, rebuilt through the same
//! validation as every other robot ([`Robot::from_record`]), so a record from anywhere is checked
//! as a robot file is.

use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

use super::description::Robot;
use super::dh::{check_dh_class, check_dh_finite, to_opw, DhRow};
use super::joint_limits::JointLimit;
use super::opw::OpwParameters;
use super::provenance::Provenance;
use super::ranges::check_dh_ranges;
use super::rates::Rates;
use crate::error::{Error, Result};
use crate::pose::Pose;

/// A fixed frame as plain data: position (metres) and the rotation matrix's rows.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FrameRecord {
    /// Position, metres.
    pub position: [f64; 3],
    /// The rotation matrix, row by row.
    pub rotation: [[f64; 3]; 3],
}

impl FrameRecord {
    /// The frame of `pose`, every number as it is.
    pub fn of(pose: &Pose) -> FrameRecord {
        let m = pose.rotation.matrix();
        FrameRecord {
            position: [pose.position.x, pose.position.y, pose.position.z],
            rotation: std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)])),
        }
    }

    /// The pose (its rotation is checked by the robot that takes it, [`Robot::with_frames`]).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite number.
    pub fn pose(&self) -> Result<Pose> {
        let r = self.rotation;
        Pose::from_parts(Vector3::from(self.position), Matrix3::from_fn(|i, j| r[i][j]))
    }
}

/// Every field of a [`Robot`] as plain data (serde: Serialize, Deserialize).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotRecord {
    /// [`Robot::name`].
    pub name: String,
    /// [`Robot::source`].
    pub source: String,
    /// [`Robot::provenance`].
    pub provenance: Provenance,
    /// [`Robot::dh`].
    pub dh: Option<[DhRow; 6]>,
    /// [`Robot::opw`].
    pub opw: OpwParameters,
    /// [`Robot::base_frame`].
    pub base: Option<FrameRecord>,
    /// [`Robot::tool_frame`].
    pub tool: Option<FrameRecord>,
    /// [`Robot::limits`].
    pub limits: [JointLimit; 6],
    /// [`Robot::rates`].
    pub rates: Rates,
    /// The joints' own names, where the description gave them.
    pub joint_names: Option<[String; 6]>,
}

impl Robot {
    /// The robot as plain data: [`Robot::from_record`] gives it back, equal field for field.
    ///
    /// # Example
    /// ```
    /// use ikpath::robot::Robot;
    /// let r = Robot::preset("abb-irb2400-10").unwrap();
    /// assert_eq!(Robot::from_record(r.to_record()).unwrap(), r);
    /// ```
    pub fn to_record(&self) -> RobotRecord {
        RobotRecord {
            name: self.name.clone(),
            source: self.source.clone(),
            provenance: self.provenance.clone(),
            dh: self.dh,
            opw: self.model.opw,
            base: self.model.base.as_ref().map(FrameRecord::of),
            tool: self.model.tool.as_ref().map(FrameRecord::of),
            limits: self.limits,
            rates: self.rates,
            joint_names: self.joint_names.clone(),
        }
    }

    /// The robot of a record, validated as every robot is ([`Robot::from_opw`], then
    /// [`Robot::with_frames`] and [`Robot::with_joint_names`]).
    ///
    /// # Errors
    /// The validation's errors; [`Error::InvalidSetting`] (field `dh`) for DH rows given with a
    /// base or tool frame, or whose OPW parameters ([`to_opw`]) are not the record's.
    ///
    /// # Example
    /// ```
    /// use ikpath::robot::Robot;
    /// let mut rec = Robot::akb_irv1().to_record();
    /// assert_eq!(Robot::from_record(rec.clone()).unwrap(), Robot::akb_irv1());
    /// rec.opw.c2 = 0.5; // no longer what its DH rows give
    /// assert!(Robot::from_record(rec).is_err());
    /// ```
    pub fn from_record(record: RobotRecord) -> Result<Robot> {
        let base = record.base.map(|f| f.pose()).transpose()?;
        let tool = record.tool.map(|f| f.pose()).transpose()?;
        let mut r = Robot::from_opw(&record.name, &record.source, record.opw, record.limits, record.rates)?;
        if base.is_some() || tool.is_some() {
            r = r.with_frames(base, tool)?;
        }
        if let Some(names) = record.joint_names {
            r = r.with_joint_names(names)?;
        }
        r = r.with_provenance(&record.name, record.provenance);
        if let Some(dh) = record.dh {
            check_dh_finite(&dh)?;
            check_dh_ranges(&dh)?;
            check_dh_class(&dh)?;
            if base.is_some() || tool.is_some() || to_opw(&dh) != record.opw {
                return Err(Error::invalid_setting(
                    "dh",
                    format!("{:?}", dh[0]),
                    "the DH rows do not give the record's OPW parameters (or come with a base or tool frame)",
                ));
            }
            r.dh = Some(dh);
        }
        Ok(r)
    }
}
