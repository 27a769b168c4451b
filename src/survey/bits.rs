//! The layout of a survey point's bit mask: one bit per (limit set, branch), 8 bits per limit set in
//! a fixed slot, so that every count, CSV column and picture reads the same bits.

use crate::kinematics::Branch;
use crate::robot::LimitSet;

/// Slot of a limit set in a point's bit mask: `none` 0, `survey` 1, `table1` 2 (fixed, whatever the
/// settings ask for).
pub(crate) fn set_slot(set: LimitSet) -> usize {
    match set {
        LimitSet::None => 0,
        LimitSet::Survey => 1,
        LimitSet::Table1 => 2,
    }
}

/// The bit of (limit set, branch) in a point's mask: `1 << (8 * set_slot + branch.index())`.
pub(crate) fn bit(set: LimitSet, branch: Branch) -> u32 {
    1u32 << (8 * set_slot(set) + branch.index())
}

/// The 8 bits of one limit set in a point's mask.
pub(crate) fn set_mask(set: LimitSet) -> u32 {
    0xffu32 << (8 * set_slot(set))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bit_layout() {
        assert_eq!(bit(LimitSet::None, Branch::ALL[0]), 1);
        assert_eq!(bit(LimitSet::Table1, Branch::ALL[7]), 1 << 23);
        assert_eq!(set_mask(LimitSet::Survey), 0xff00);
        let all = LimitSet::ALL.iter().flat_map(|s| Branch::ALL.map(|b| bit(*s, b)));
        assert_eq!(all.fold(0, |m, b| m | b), 0x00ff_ffff);
    }
}
