//! The chain's quantities as [`Train`]s: `s*_{i−1}`, gravity in frame `i − 1`, `u_i1` and
//! `u_i2` (Eqs. 3–5) of every joint, one matrix per joint, built in time polynomial in
//! the joint count.
//!
//! The recursions of [`crate::kinematics`] are linear in the vector they carry: gravity
//! in frame `k + 1` is `g_{k+1}ᵀ = g_kᵀ · RotZ(q_k) · R_k`, and `s*` in homogeneous
//! coordinates is `h_k = A_k(q_k) · h_{k+1}` with `A_k = [RotZ(q_k) R_k, RotZ(q_k) R_k o_k;
//! 0, 1]` (`R_k` the fixed rotation of link `k`, `o_k` its offset of Eq. 3). So
//! `u_i = g_0ᵀ · RotZ(q_1) R_1 ⋯ · B · A_i ⋯ A_n · e₄`, with `B` the constant matrix of
//! Eq. 4 or Eq. 5: a train whose bonds are the vectors' components.

use super::train::{Train, TrigMatrix};
use crate::kinematics::SwingTerms;
use crate::model::{Model, Transform, mat_vec, transpose};

/// `RotZ(q) = Z₀ + cos q · Z_c + sin q · Z_s`, row-major.
const ROT_Z: [[[f64; 3]; 3]; 3] = [
    [[0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 1.0]],
    [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 0.0]],
    [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 0.0]],
];

/// `X · R` for each part `X` of `RotZ`.
fn turned(rotation: &[[f64; 3]; 3]) -> [[[f64; 3]; 3]; 3] {
    ROT_Z.map(|x| {
        core::array::from_fn(|r| {
            core::array::from_fn(|c| (0..3).map(|k| x[r][k] * rotation[k][c]).sum())
        })
    })
}

/// `RotZ(q_k) · R_k` as the gravity recursion's 3 × 3 matrix.
fn gravity_step(rotation: &[[f64; 3]; 3]) -> TrigMatrix {
    TrigMatrix {
        rows: 3,
        cols: 3,
        parts: turned(rotation).map(|m| m.iter().flatten().copied().collect()),
    }
}

/// `A_k`, rows `0..rows` of it (3 for the joint where `B` is applied, 4 otherwise).
fn homogeneous(rotation: &[[f64; 3]; 3], offset: &[f64; 3]) -> [[[f64; 4]; 4]; 3] {
    let parts = turned(rotation);
    core::array::from_fn(|p| {
        core::array::from_fn(|r| {
            if r == 3 {
                return [0.0, 0.0, 0.0, if p == 0 { 1.0 } else { 0.0 }];
            }
            let m = &parts[p][r];
            [m[0], m[1], m[2], (0..3).map(|k| m[k] * offset[k]).sum()]
        })
    })
}

fn matrix4(parts: &[[[f64; 4]; 4]; 3]) -> TrigMatrix {
    TrigMatrix {
        rows: 4,
        cols: 4,
        parts: parts.map(|m| m.iter().flatten().copied().collect()),
    }
}

/// `B · A` for the 3 × 3 `B` of Eq. 4 or 5 and rows 0..3 of `A`: a 3 × 4 matrix.
fn contracted(b: &[[f64; 3]; 3], a: &[[[f64; 4]; 4]; 3]) -> TrigMatrix {
    TrigMatrix {
        rows: 3,
        cols: 4,
        parts: a.map(|m| {
            (0..3)
                .flat_map(|r| (0..4).map(move |c| (0..3).map(|k| b[r][k] * m[k][c]).sum()))
                .collect()
        }),
    }
}

/// Eq. 4: `u_i1 = g_x s_y − g_y s_x = gᵀ B₁ s`.
const EQ4: [[f64; 3]; 3] = [[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, 0.0]];
/// Eq. 5: `u_i2 = −(g_x s_x + g_y s_y) = gᵀ B₂ s`.
const EQ5: [[f64; 3]; 3] = [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 0.0]];

/// The unit vector `e_a` of `len` entries.
fn unit(a: usize, len: usize) -> Vec<f64> {
    (0..len).map(|k| if k == a { 1.0 } else { 0.0 }).collect()
}

/// `s*_{i−1}`, `g` in frame `i − 1`, `u_i1`, `u_i2` of every joint of `model` as trains
/// (empty for an arm without joints).
pub fn swing_trains(model: &Model) -> Vec<SwingTerms<Train>> {
    swing_trains_with(model, &crate::kinematics::mass_offsets(model))
}

/// [`swing_trains`] with the offsets of Eq. 3 given (one per link, as
/// [`crate::kinematics::mass_offsets`] gives the model's own): the trains of one
/// component of terms that are linear in the bodies' masses and first moments.
pub fn swing_trains_with(model: &Model, offsets: &[[f64; 3]]) -> Vec<SwingTerms<Train>> {
    let n = model.dof();
    if n == 0 {
        return Vec::new();
    }
    let steps: Vec<[[[f64; 4]; 4]; 3]> = (0..n)
        .map(|k| homogeneous(&model.links[k].fixed().rotation, &offsets[k]))
        .collect();
    let gravity: Vec<TrigMatrix> = (model.links.iter())
        .map(|link| gravity_step(&link.fixed().rotation))
        .collect();
    let g0 = if model.base == Transform::IDENTITY {
        model.gravity_up
    } else {
        mat_vec(&transpose(&model.base.rotation), &model.gravity_up)
    };
    let e4 = unit(3, 4);
    (0..n)
        .map(|i| {
            let through_gravity = |last: Option<TrigMatrix>| -> Vec<Option<TrigMatrix>> {
                let mut m: Vec<Option<TrigMatrix>> =
                    gravity[..i].iter().cloned().map(Some).collect();
                m.push(last);
                m.extend(steps[i + 1..].iter().map(|s| Some(matrix4(s))));
                m
            };
            let s_star = core::array::from_fn(|a| {
                let mut m: Vec<Option<TrigMatrix>> = vec![None; i];
                m.extend(steps[i..].iter().map(|s| Some(matrix4(s))));
                Train::chain(&unit(a, 4), &m, &e4)
            });
            let g = core::array::from_fn(|a| {
                let mut m: Vec<Option<TrigMatrix>> =
                    gravity[..i].iter().cloned().map(Some).collect();
                m.extend((i..n).map(|_| None));
                Train::chain(&g0, &m, &unit(a, 3))
            });
            let u1 = Train::chain(
                &g0,
                &through_gravity(Some(contracted(&EQ4, &steps[i]))),
                &e4,
            );
            let u2 = Train::chain(
                &g0,
                &through_gravity(Some(contracted(&EQ5, &steps[i]))),
                &e4,
            );
            SwingTerms {
                s_star,
                gravity: g,
                u1,
                u2,
            }
        })
        .collect()
}
