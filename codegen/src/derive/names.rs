//! The names of the quantities the paper names, for the nodes that compute them: what
//! generated code calls its `let`s, so that a reviewer reads `u1_j2` and `s_star_1_x`
//! rather than numbers (anonymous nodes are numbered by [`crate::expr::schedule`]).
//!
//! Joints are numbered from 1 (`u1_j2` is `u_21`, joint 2's first term), frames from 0
//! (`s_star_1_x` is the x component of `s*_1`, which joint 2 reads; `g_1_x` gravity's in
//! frame 1); partials name the joint they are taken along (`du1_j2_q3`, `ds_star_1_x_q3`,
//! `d2u1_j2_q3_q4`).

use super::forms::{Side, SwingForms};
use crate::expr::{Id, Name, Names};
use crate::kinematics::FrameExpr;

const AXES: [&str; 3] = ["x", "y", "z"];

/// The names of a derivation's quantities; where two quantities are one node, the first
/// named here (swing terms, then partials, then frames) keeps it.
pub(super) fn names(
    joints: &[SwingForms],
    frames: &[FrameExpr<Id>],
    jacobian: &[Vec<Id>],
) -> Names {
    let mut names = Names::new();
    let mut name = |id: Id, text: String| {
        names.entry(id).or_insert_with(|| Name::new(text));
    };
    for (i, joint) in joints.iter().enumerate() {
        let frame = i;
        name(joint.u1, format!("u1_j{}", i + 1));
        name(joint.u2, format!("u2_j{}", i + 1));
        for (axis, (&s, &g)) in AXES.iter().zip(joint.s_star.iter().zip(&joint.gravity)) {
            name(s, format!("s_star_{frame}_{axis}"));
            name(g, format!("g_{frame}_{axis}"));
        }
        name(joint.norm_squared, format!("s_star_{frame}_norm2"));
    }
    for (i, joint) in joints.iter().enumerate() {
        let n = joint.first.len();
        for j in 0..n {
            let [a, b] = joint.first[j];
            name(a, format!("du1_j{}_q{}", i + 1, j + 1));
            name(b, format!("du2_j{}_q{}", i + 1, j + 1));
            let vector = side_vector(Side::of(j, i), i);
            for (axis, &d) in AXES.iter().zip(&joint.side_first[j]) {
                name(d, format!("d{vector}_{axis}_q{}", j + 1));
            }
            for k in j..n {
                let [a, b] = joint.second[j][k];
                name(a, format!("d2u1_j{}_q{}_q{}", i + 1, j + 1, k + 1));
                name(b, format!("d2u2_j{}_q{}_q{}", i + 1, j + 1, k + 1));
                for (axis, &d) in AXES.iter().zip(&joint.side_second[j][k]) {
                    name(d, format!("d2{vector}_{axis}_q{}_q{}", j + 1, k + 1));
                }
            }
        }
    }
    for (k, frame) in frames.iter().enumerate() {
        for (r, axis) in AXES.iter().enumerate() {
            name(frame.origin[r], format!("p_{k}_{axis}"));
            for c in 0..3 {
                name(frame.rotation[r][c], format!("r_{k}_{}{}", r + 1, c + 1));
            }
        }
    }
    for (r, row) in jacobian.iter().enumerate() {
        for (c, &id) in row.iter().enumerate() {
            name(id, format!("jacobian_{}_{}", r + 1, c + 1));
        }
    }
    names
}

/// `g_F` or `s_star_F`, the vector of `side` in frame `F = i` (joint `i + 1`'s).
fn side_vector(side: Side, frame: usize) -> String {
    match side {
        Side::Gravity => format!("g_{frame}"),
        Side::Mass => format!("s_star_{frame}"),
    }
}
