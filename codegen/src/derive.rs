//! Derivation: from a [`Model`], the closed forms every entry point needs, as nodes of one
//! [`Arena`] — per joint `u_i1`, `u_i2` (Eqs. 4–5), `s*_{i−1}` (for Eq. 7's scale), their
//! first and second partial derivatives; the hand pose and the geometric Jacobian.
//!
//! Structural facts decided at compile time on the canonical trig-polynomial form
//! ([`crate::trig::facts`]) prune the work: a joint whose swing angle is identically zero
//! gets no terms at all, and where an entry of `∇θ̂_i` is identically constant (−1 for
//! joint `i` itself, Sec. 3.2; 0 where `u` ignores a joint) its partials, and its row and
//! column of the Hessian, are never built.

use crate::expr::{Arena, Id};
use crate::kinematics;
use crate::model::Model;
pub use crate::trig::JointFacts;

/// The closed forms of one joint's swing angle.
#[derive(Clone, Debug)]
pub struct SwingForms {
    /// The facts used.
    pub facts: JointFacts,
    /// `u_i1`.
    pub u1: Id,
    /// `u_i2`.
    pub u2: Id,
    /// `s*_{i−1}` in frame `i − 1`.
    pub s_star: [Id; 3],
    /// The upward gravity direction (unit length) in frame `i − 1`: it depends on
    /// `q_1 … q_{i−1}` only, as `s*_{i−1}` depends on `q_i … q_n` only, so
    /// `θ̂_i = arg(g_x + i g_y) − arg(s*_x + i s*_y) + π` splits, and its Hessian is
    /// block-diagonal (what the flat entry points use).
    pub gravity: [Id; 3],
    /// `∂u_i1/∂q_j`, `∂u_i2/∂q_j` for each `j` (zero where the facts prune them).
    pub first: Vec<[Id; 2]>,
    /// `∂²u/∂q_j∂q_k` for `j ≤ k`, row-major upper triangle (zero where pruned).
    pub second: Vec<Vec<[Id; 2]>>,
}

/// Everything derived for one arm.
pub struct Derivation {
    /// The arena holding every expression.
    pub arena: Arena,
    /// One entry per joint, base to hand.
    pub joints: Vec<SwingForms>,
    /// `‖g‖`. The swing terms are derived for unit gravity (the direction of `g`): the
    /// physical `u_i1`, `u_i2` (torques, Eq. 30) are these times `‖g‖`.
    pub gravity_norm: f64,
    /// Hand position in the base frame.
    pub position: [Id; 3],
    /// Hand rotation, row-major.
    pub rotation: [[Id; 3]; 3],
    /// Geometric Jacobian, six rows of `n`.
    pub jacobian: Vec<Vec<Id>>,
}

/// Derives every closed form of `model`, deciding its structural facts first.
pub fn derive(model: &Model) -> Derivation {
    let n = model.dof();
    let mut arena = Arena::new();
    // θ̂ = Atan2(u1, u2) does not change when both terms scale, so they are derived for
    // unit gravity: no node multiplies by ‖g‖. `terms_joint_i` scales back.
    let g = model.gravity_up;
    let gravity_norm = (g[0] * g[0] + g[1] * g[1] + g[2] * g[2]).sqrt();
    let unit = Model {
        gravity_up: g.map(|x| x / gravity_norm),
        ..model.clone()
    };
    let terms = kinematics::swing_terms(&unit, &mut arena);
    let zero = arena.number(0.0);
    let mut joints = Vec::with_capacity(n);
    for (t, facts) in terms.iter().zip(crate::trig::facts(model)) {
        let pruned = |j: usize| {
            facts.swing_identically_zero
                || facts.gradient_constant.get(j).is_some_and(Option::is_some)
        };
        let mut first = Vec::with_capacity(n);
        for j in 0..n {
            first.push(if pruned(j) {
                [zero, zero]
            } else {
                [arena.derivative(t.u1, j), arena.derivative(t.u2, j)]
            });
        }
        let mut second = Vec::with_capacity(n);
        for j in 0..n {
            let mut row = Vec::with_capacity(n);
            for k in 0..n {
                row.push(if k < j || pruned(j) || pruned(k) {
                    [zero, zero]
                } else {
                    [
                        arena.derivative(first[j][0], k),
                        arena.derivative(first[j][1], k),
                    ]
                });
            }
            second.push(row);
        }
        joints.push(SwingForms {
            facts,
            u1: t.u1,
            u2: t.u2,
            s_star: t.s_star,
            gravity: t.gravity,
            first,
            second,
        });
    }
    let frames = kinematics::frames(model, &mut arena);
    let jacobian = kinematics::jacobian(&mut arena, &frames);
    let hand = frames.last().cloned();
    let (position, rotation) = match hand {
        Some(hand) => (hand.origin, hand.rotation),
        None => ([zero; 3], [[zero; 3]; 3]),
    };
    Derivation {
        arena,
        joints,
        gravity_norm,
        position,
        rotation,
        jacobian,
    }
}
