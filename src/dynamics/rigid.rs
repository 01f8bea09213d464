//! The recursions behind Eq. 9 on one configuration's geometry: recursive Newton–Euler for
//! `M q̈ + C q̇ + g`, the composite-rigid-body algorithm for `M`, and a Cholesky
//! factorisation that names the joint whose pivot vanishes.
//!
//! All vectors are in world coordinates (the frame `chain.base` and `chain.gravity_up`
//! are given in), following Paul's labelling: joint `k` (zero-based) turns about `ẑ` of
//! frame `k − 1` through that frame's origin, and link `k` is fixed in frame `k`.

use super::{DynamicsError, Gravity, JointVector, MassMatrix, SINGULAR_TOLERANCE};
use crate::chain::Chain;
use crate::joint::Joint;
use crate::traits::Config;

// Plain arrays rather than nalgebra's types in these loops: the same arithmetic, and
// unoptimised (debug) builds, where tests simulate thousands of steps, run it about ten
// times faster.

/// A vector in world coordinates.
type V3 = [f64; 3];
/// A 3×3 matrix, row-major: `m[r][c]`.
type M3 = [[f64; 3]; 3];

const ZERO: V3 = [0.0; 3];

fn add(a: V3, b: V3) -> V3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn scale(a: V3, s: f64) -> V3 {
    [a[0] * s, a[1] * s, a[2] * s]
}

fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// `m · v`.
fn apply(m: &M3, v: V3) -> V3 {
    [dot(m[0], v), dot(m[1], v), dot(m[2], v)]
}

/// `mᵀ`.
fn transpose(m: &M3) -> M3 {
    [
        [m[0][0], m[1][0], m[2][0]],
        [m[0][1], m[1][1], m[2][1]],
        [m[0][2], m[1][2], m[2][2]],
    ]
}

/// `a · b`.
fn multiply(a: &M3, b: &M3) -> M3 {
    let columns = transpose(b);
    a.map(|row| columns.map(|column| dot(row, column)))
}

/// `r · m · rᵀ`: a tensor given in the frame of `r` expressed in the world.
fn rotate_tensor(r: &M3, m: &M3) -> M3 {
    multiply(r, m).map(|row| r.map(|r_row| dot(row, r_row)))
}

/// The geometry of a chain at one configuration, zero-based by link.
pub(super) struct Geometry<const N: usize> {
    /// Joint `k`'s axis, `ẑ` of frame `k − 1`.
    axis: [V3; N],
    /// A point on joint `k`'s axis: the origin of frame `k − 1`.
    joint: [V3; N],
    /// The origin of frame `k`, where link `k` meets joint `k + 1`.
    tip: [V3; N],
    /// Link `k`'s centre of mass.
    com: [V3; N],
    /// Link `k`'s inertia tensor about its centre of mass.
    inertia: [M3; N],
}

impl<const N: usize> Geometry<N> {
    /// `frame_k = frame_{k−1} · RotZ(q_k) · fixed_k` from `chain.base`.
    pub(super) fn new(chain: &Chain<N>, q: &Config<N>) -> Self {
        let mut r = chain.base.rotation;
        let mut origin = chain.base.translation;
        let mut geometry = Geometry {
            axis: [ZERO; N],
            joint: [ZERO; N],
            tip: [ZERO; N],
            com: [ZERO; N],
            inertia: [[ZERO; 3]; N],
        };
        for k in Joint::<N>::all() {
            let link = k.of(&chain.links);
            *k.of_mut(&mut geometry.axis) = [r[0][2], r[1][2], r[2][2]];
            *k.of_mut(&mut geometry.joint) = origin;
            let (s, c) = libm::sincos(k.entry(q));
            let turned = multiply(&r, &[[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]);
            origin = add(origin, apply(&turned, link.fixed.translation));
            r = multiply(&turned, &link.fixed.rotation);
            *k.of_mut(&mut geometry.tip) = origin;
            *k.of_mut(&mut geometry.com) = add(origin, apply(&r, link.com));
            *k.of_mut(&mut geometry.inertia) = rotate_tensor(&r, &link.inertia);
        }
        geometry
    }

    /// Recursive Newton–Euler: velocities and accelerations outward from the base (which
    /// accelerates upward by `g` to stand in for gravity), forces and moments inward;
    /// `τ_k = ẑ_{k−1} · n_k`, `n_k` the moment link `k − 1` exerts on link `k` about
    /// joint `k`'s point.
    pub(super) fn rnea(
        &self,
        chain: &Chain<N>,
        qd: &JointVector<N>,
        qdd: &JointVector<N>,
        gravity: Gravity,
    ) -> JointVector<N> {
        let (mut omega, mut alpha) = (ZERO, ZERO);
        // The acceleration of the current joint's point, fixed in the previous link.
        let mut accel = match gravity {
            Gravity::On => chain.gravity_up,
            Gravity::Off => ZERO,
        };
        let mut force = [ZERO; N];
        let mut moment = [ZERO; N];
        for k in Joint::<N>::all() {
            let z = *k.of(&self.axis);
            let (rate, acceleration) = (k.entry(qd), k.entry(qdd));
            alpha = add(alpha, add(scale(z, acceleration), scale(cross(omega, z), rate)));
            omega = add(omega, scale(z, rate));
            // The acceleration of a point at `r` from the joint's point, fixed in link k.
            let at = |r: V3| add(accel, add(cross(alpha, r), cross(omega, cross(omega, r))));
            let joint = *k.of(&self.joint);
            let com_accel = at(sub(*k.of(&self.com), joint));
            accel = at(sub(*k.of(&self.tip), joint));
            *k.of_mut(&mut force) = scale(com_accel, k.of(&chain.links).mass);
            let inertia = k.of(&self.inertia);
            *k.of_mut(&mut moment) = add(apply(inertia, alpha), cross(omega, apply(inertia, omega)));
        }
        let mut tau = JointVector::zeros();
        // What link k + 1 receives from link k: force, and moment about joint k + 1.
        let (mut f, mut n) = (ZERO, ZERO);
        for k in Joint::<N>::all().rev() {
            let to_com = sub(*k.of(&self.com), *k.of(&self.joint));
            let to_tip = sub(*k.of(&self.tip), *k.of(&self.joint));
            let force = *k.of(&force);
            n = add(
                add(*k.of(&moment), cross(to_com, force)),
                add(n, cross(to_tip, f)),
            );
            f = add(f, force);
            *k.entry_mut(&mut tau) = dot(*k.of(&self.axis), n);
        }
        tau
    }

    /// The composite-rigid-body algorithm. The links `j..N` are lumped from the hand
    /// inward (mass, first moment and inertia about the world origin); a unit
    /// acceleration of joint `j` needs the force `L` and moment `H` (about the origin) of
    /// that composite body, and `M_ij = ẑ_{i−1} · (H − p_i × L)` for `i ≤ j`, `p_i` a
    /// point on joint `i`'s axis.
    pub(super) fn mass_matrix(&self, chain: &Chain<N>) -> MassMatrix<N> {
        let mut mass_matrix = MassMatrix::zeros();
        let (mut mass, mut first, mut second) = (0.0, ZERO, [ZERO; 3]);
        for j in Joint::<N>::all().rev() {
            let (m, c) = (j.of(&chain.links).mass, *j.of(&self.com));
            mass += m;
            first = add(first, scale(c, m));
            // I_c + m (|c|² 1 − c cᵀ): the inertia about the origin.
            let c2 = dot(c, c);
            let rows = second.iter_mut().zip(j.of(&self.inertia)).zip(c);
            for (r, ((row, inertia_row), c_r)) in rows.enumerate() {
                for (s, ((entry, i_rs), c_s)) in row.iter_mut().zip(inertia_row).zip(c).enumerate() {
                    let identity = if r == s { c2 } else { 0.0 };
                    *entry += i_rs + m * (identity - c_r * c_s);
                }
            }
            // Turning about axis z through p, the world origin moves with p × z.
            let (z, p) = (*j.of(&self.axis), *j.of(&self.joint));
            let origin_velocity = cross(p, z);
            let force = add(scale(origin_velocity, mass), cross(z, first));
            let moment = add(apply(&second, z), cross(first, origin_velocity));
            for i in Joint::<N>::all().take(j.index() + 1) {
                let entry = dot(*i.of(&self.axis), sub(moment, cross(*i.of(&self.joint), force)));
                *i.pair_mut(j, &mut mass_matrix) = entry;
                *j.pair_mut(i, &mut mass_matrix) = entry;
            }
        }
        mass_matrix
    }

    /// `Σ m_k g·c_k`.
    pub(super) fn potential_energy(&self, chain: &Chain<N>) -> f64 {
        chain
            .links
            .iter()
            .zip(self.com.iter())
            .map(|(link, &c)| link.mass * dot(chain.gravity_up, c))
            .sum()
    }
}

/// What counts as zero inertia: [`SINGULAR_TOLERANCE`] times `M`'s largest diagonal entry.
pub(super) fn zero_inertia<const N: usize>(mass: &MassMatrix<N>) -> f64 {
    SINGULAR_TOLERANCE * mass.diagonal().iter().fold(0.0f64, |s, &d| s.max(d))
}

/// The lower Cholesky factor `L` of `M = L Lᵀ`, or the first joint whose pivot is not
/// above [`SINGULAR_TOLERANCE`] times the largest diagonal entry.
pub(super) fn cholesky<const N: usize>(
    mass: &MassMatrix<N>,
) -> Result<MassMatrix<N>, DynamicsError> {
    let zero = zero_inertia(mass);
    let mut lower = MassMatrix::zeros();
    for j in Joint::<N>::all() {
        let before = || Joint::<N>::all().take(j.index());
        let pivot = j.pair(j, mass) - before().map(|k| j.pair(k, &lower) * j.pair(k, &lower)).sum::<f64>();
        if !pivot.is_finite() || pivot <= zero {
            return Err(DynamicsError::SingularMass { joint: j.number() });
        }
        let diagonal = libm::sqrt(pivot);
        *j.pair_mut(j, &mut lower) = diagonal;
        for i in Joint::<N>::all().skip(j.number()) {
            let dot: f64 = before().map(|k| i.pair(k, &lower) * j.pair(k, &lower)).sum();
            *i.pair_mut(j, &mut lower) = (i.pair(j, mass) - dot) / diagonal;
        }
    }
    Ok(lower)
}

/// `x` with `L Lᵀ x = b`, by forward and back substitution.
pub(super) fn solve_cholesky<const N: usize>(
    lower: &MassMatrix<N>,
    b: &JointVector<N>,
) -> JointVector<N> {
    let mut y = JointVector::<N>::zeros();
    for i in Joint::<N>::all() {
        let before = Joint::<N>::all().take(i.index());
        let dot: f64 = before.map(|k| i.pair(k, lower) * k.entry(&y)).sum();
        *i.entry_mut(&mut y) = (i.entry(b) - dot) / i.pair(i, lower);
    }
    let mut x = JointVector::<N>::zeros();
    for i in Joint::<N>::all().rev() {
        let after = Joint::<N>::all().skip(i.number());
        let dot: f64 = after.map(|k| k.pair(i, lower) * k.entry(&x)).sum();
        *i.entry_mut(&mut x) = (i.entry(&y) - dot) / i.pair(i, lower);
    }
    x
}
