//! The terms of one joint (`terms_joint_i`) and the kinematics (`hand_pose_of`,
//! `jacobian_of`); a joint's swing angle and its derivatives are [`super::flat`]'s.

use super::forms::SwingForms;
use super::table::{Body, EntryPoint, Kind, Operations, TermsOut};
use crate::expr::{Arena, Expr, Id, Names, Segment, schedule};

/// `terms_joint_i`: the physical terms, `scale` times the normalised ones.
pub(super) fn terms(
    arena: &Arena,
    names: &Names,
    joint: &SwingForms,
    i: usize,
    scale: f64,
) -> EntryPoint {
    let roots = vec![joint.u1, joint.u2, joint.norm_squared];
    let code = schedule(arena, &[Segment::outside(roots.clone())], names);
    let [u1, u2, norm_squared] = take::<3>(&code.roots[0], 0);
    let operations = operations(arena, &roots, code.operations(), None);
    EntryPoint {
        kind: Kind::Terms { joint: i },
        body: Body::Terms(TermsOut {
            u1,
            u2,
            norm_squared,
            scale,
        }),
        code,
        operations,
    }
}

/// `hand_pose_of`.
pub(super) fn hand_pose(
    arena: &Arena,
    names: &Names,
    position: &[Id; 3],
    rotation: &[[Id; 3]; 3],
) -> EntryPoint {
    let roots: Vec<Id> = position
        .iter()
        .chain(rotation.iter().flatten())
        .copied()
        .collect();
    let code = schedule(arena, &[Segment::outside(roots.clone())], names);
    let values = &code.roots[0];
    let body = Body::Pose {
        position: take::<3>(values, 0),
        rotation: take::<9>(values, 3),
    };
    let operations = operations(arena, &roots, code.operations(), None);
    EntryPoint {
        kind: Kind::HandPose,
        code,
        body,
        operations,
    }
}

/// `jacobian_of`: the columns, six rows each.
pub(super) fn jacobian(arena: &Arena, names: &Names, rows: &[Vec<Id>]) -> EntryPoint {
    let n = rows.first().map_or(0, Vec::len);
    // Column by column, as the printer writes them.
    let roots: Vec<Id> = (0..n)
        .flat_map(|k| rows.iter().map(move |row| row[k]))
        .collect();
    let code = schedule(arena, &[Segment::outside(roots.clone())], names);
    let columns = (0..n).map(|k| take::<6>(&code.roots[0], 6 * k)).collect();
    let operations = operations(arena, &roots, code.operations(), None);
    EntryPoint {
        kind: Kind::Jacobian,
        code,
        body: Body::Jacobian(columns),
        operations,
    }
}

/// `values[at..at + K]` as an array.
fn take<const K: usize>(values: &[Expr], at: usize) -> [Expr; K] {
    core::array::from_fn(|k| values[at + k].clone())
}

/// The operation counts of code computing `roots`, `emitted` as written.
fn operations(arena: &Arena, roots: &[Id], emitted: usize, tree: Option<u64>) -> Operations {
    Operations {
        tree,
        shared: arena.operation_count(roots),
        emitted,
    }
}
