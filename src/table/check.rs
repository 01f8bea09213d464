//! The checks of a table read back against the arm it is read for: every entry within
//! the limits, on its bin, and settled (`θ̂_i` re-evaluated to zero).

use super::text::Parsed;
use super::{ENTRY_TOLERANCE, FileProblem, TableError};
use crate::admissible::MAX_TRAVEL;
use crate::chain::JointLimits;
use crate::joint::Joint;
use crate::swing::Swing;
use crate::traits::{Config, SwingAngles};

/// Slack of the half-degree test of an entry's bin (degrees): the tabulator clamps to the
/// ends of `K_i`, which may lie a rounding error outside a bin's half degree.
const BIN_SLACK: f64 = 1e-9;

/// `Ok` when every entry of `parsed` passes, else the first failure with its line.
pub(super) fn entries<A: SwingAngles<N>, const N: usize>(
    arm: &A,
    parsed: &Parsed<N>,
) -> Result<(), TableError> {
    let limits = arm.chain().limits();
    for (table, lines) in parsed.table.joints.iter().zip(&parsed.lines) {
        for ((bin, q), &line) in table.entries.iter().zip(lines) {
            entry(arm, &limits, table.joint, *bin, q)
                .map_err(|problem| TableError::File { line, problem })?;
        }
    }
    Ok(())
}

/// `Ok` when `q`, the entry of `joint` for `bin`, is within `limits`, on its bin and
/// settled on `arm`.
fn entry<A: SwingAngles<N>, const N: usize>(
    arm: &A,
    limits: &[JointLimits; N],
    joint: Joint<N>,
    bin: i32,
    q: &Config<N>,
) -> Result<(), FileProblem> {
    for (k, (limits, &value)) in limits.iter().zip(q.iter()).enumerate() {
        let (inside, free) = match *limits {
            JointLimits::Free => (value.abs() <= MAX_TRAVEL, true),
            range => (range.contains(value), false),
        };
        if !inside {
            return Err(FileProblem::Limits {
                joint: k + 1,
                value,
                free,
            });
        }
    }
    let value = joint.entry(q);
    let off = (value.to_degrees() - f64::from(bin)).abs();
    if off.is_nan() || off > 0.5 + BIN_SLACK {
        return Err(FileProblem::OffBin {
            joint: joint.number(),
            value,
            bin,
        });
    }
    match arm.swing_angle(joint, q) {
        Swing::Regular { angle, .. } if angle.abs() <= ENTRY_TOLERANCE => Ok(()),
        Swing::Regular { angle, .. } if angle.is_finite() => Err(FileProblem::Swing {
            joint: joint.number(),
            angle,
        }),
        Swing::Inverted => Err(FileProblem::Swing {
            joint: joint.number(),
            angle: core::f64::consts::PI,
        }),
        _ => Err(FileProblem::Undefined {
            joint: joint.number(),
        }),
    }
}
