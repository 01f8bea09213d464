//! The closed forms of one joint's swing angle, as arena nodes: `u_i1`, `u_i2`, `s*_{i−1}`,
//! gravity in frame `i − 1`, `‖s*_{i−1}‖²`, the partials of `u` (for the single-joint
//! entry points, finished by the runtime's quotient rule) and those of the projected
//! vectors `G`, `S` (for the flat entry points, which emit the quotient rule).

use crate::expr::{Arena, Id};
use crate::kinematics::SwingTerms;
use crate::trig::JointFacts;

/// Which projected vector a joint's angle moves: `G = g_x + i g_y` (gravity in frame
/// `i − 1`, moved by the joints before `i`) or `S = s*_x + i s*_y` (the first moment,
/// moved by joint `i` and those after).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Side {
    /// `G`, joints `1 … i − 1`.
    Gravity,
    /// `S`, joints `i … n`.
    Mass,
}

impl Side {
    /// The side joint `j` (zero-based) moves for the swing angle of joint `i`.
    pub fn of(j: usize, i: usize) -> Side {
        if j < i { Side::Gravity } else { Side::Mass }
    }
}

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
    /// `‖s*_{i−1}‖²`, the scale of Eq. 7 (squared, for unit gravity).
    pub norm_squared: Id,
    /// `∂u_i1/∂q_j`, `∂u_i2/∂q_j` for each `j` (zero where the facts prune them).
    pub first: Vec<[Id; 2]>,
    /// `∂²u/∂q_j∂q_k` for `j ≤ k`, row-major upper triangle (zero where pruned).
    pub second: Vec<Vec<[Id; 2]>>,
    /// `∂V/∂q_j` (x and y) of the vector `V` joint `j` moves (zero where pruned).
    pub side_first: Vec<[Id; 2]>,
    /// `∂²V/∂q_j∂q_k` for `j ≤ k` on one side (zero across sides and where pruned).
    pub side_second: Vec<Vec<[Id; 2]>>,
}

impl SwingForms {
    /// The forms of joint `i` (zero-based) of an arm of `n` joints from its terms, pruned
    /// by its facts.
    pub fn new(
        arena: &mut Arena,
        terms: &SwingTerms<Id>,
        facts: JointFacts,
        i: usize,
        n: usize,
    ) -> Self {
        let pruned = |j: usize| {
            facts.is_degenerate() || facts.gradient_constant.get(j).is_some_and(Option::is_some)
        };
        let squares: Vec<Id> = (terms.s_star.iter())
            .map(|&s| arena.product(&[s, s]))
            .collect();
        let norm_squared = arena.sum(&squares);
        let (u, g, s) = (
            [terms.u1, terms.u2],
            [terms.gravity[0], terms.gravity[1]],
            [terms.s_star[0], terms.s_star[1]],
        );
        let first = partials(arena, n, &|j| if pruned(j) { None } else { Some(u) });
        let second = second_partials(arena, &first, &|j, k| !(pruned(j) || pruned(k)));
        let vector = |j: usize| match Side::of(j, i) {
            Side::Gravity => g,
            Side::Mass => s,
        };
        let side_first = partials(arena, n, &|j| {
            if pruned(j) { None } else { Some(vector(j)) }
        });
        let side_second = second_partials(arena, &side_first, &|j, k| {
            !(pruned(j) || pruned(k)) && Side::of(j, i) == Side::of(k, i)
        });
        SwingForms {
            facts,
            u1: terms.u1,
            u2: terms.u2,
            s_star: terms.s_star,
            gravity: terms.gravity,
            norm_squared,
            first,
            second,
            side_first,
            side_second,
        }
    }

    /// Whether the swing angle is identically zero (Eq. 7 everywhere, exactly or to
    /// within the description's precision).
    pub fn is_zero(&self) -> bool {
        self.facts.is_degenerate()
    }

    /// Whether entry `j` of the gradient is computed (not proven constant).
    pub fn computed(&self, j: usize) -> bool {
        self.facts
            .gradient_constant
            .get(j)
            .is_some_and(Option::is_none)
    }

    /// The proven constant of entry `j` of the gradient, if any.
    pub fn known(&self, j: usize) -> Option<f64> {
        self.facts.gradient_constant.get(j).copied().flatten()
    }
}

/// `∂f/∂q_j` of both of `of(j)` for each joint `j`, zeros where it is `None`.
fn partials(arena: &mut Arena, n: usize, of: &dyn Fn(usize) -> Option<[Id; 2]>) -> Vec<[Id; 2]> {
    let zero = arena.number(0.0);
    (0..n)
        .map(|j| match of(j) {
            Some([a, b]) => [arena.derivative(a, j), arena.derivative(b, j)],
            None => [zero, zero],
        })
        .collect()
}

/// `∂(first[j])/∂q_k` for `j ≤ k` where `wanted(j, k)`, zeros elsewhere.
fn second_partials(
    arena: &mut Arena,
    first: &[[Id; 2]],
    wanted: &dyn Fn(usize, usize) -> bool,
) -> Vec<Vec<[Id; 2]>> {
    let zero = arena.number(0.0);
    let n = first.len();
    (0..n)
        .map(|j| {
            (0..n)
                .map(|k| {
                    if k < j || !wanted(j, k) {
                        [zero, zero]
                    } else {
                        let [a, b] = first[j];
                        [arena.derivative(a, k), arena.derivative(b, k)]
                    }
                })
                .collect()
        })
        .collect()
}
