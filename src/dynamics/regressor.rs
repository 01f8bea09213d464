//! The gravity torque's regressor: `g(q) = Y(q) · π`, linear in every link's mass and
//! first moment `π_l = (m_l, m_l c_lx, m_l c_ly, m_l c_lz)` (`c_l` in frame `l`), computed
//! at run time from a chain's geometry. Holding link `l` still against gravity takes, at
//! joint `i ≤ l` (axis `ẑ_{i−1}` through `o_{i−1}`),
//! `ẑ_{i−1} · ((o_l − o_{i−1} + R_l c_l) × m_l g)` with `g` the upward gravity vector:
//! `m_l` multiplies `ẑ_{i−1} · ((o_l − o_{i−1}) × g)` and `m_l c_l` multiplies
//! `ẑ_{i−1} · ((R_l e_k) × g)`. A payload held in the hand adds to link `N`'s columns
//! exactly, so its parameters and link `N`'s are identified only in sum. Allocation-free.

use super::{DynamicsError, JointVector, finite};
use crate::chain::Chain;
use crate::joint::Joint;
use crate::payload::Payload;
use crate::traits::Config;

/// `π_l`: a body's mass and first moment `(m, m c_x, m c_y, m c_z)` in its frame.
pub type Moments = [f64; 4];

/// `Y(q)`, per link: `links[l][i]` holds the coefficients of joint `i`'s gravity torque in
/// link `l`'s [`Moments`] (zero-based, zero for `i > l`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GravityRegressor<const N: usize> {
    /// Per link, per joint, the four coefficients.
    pub links: [[[f64; 4]; N]; N],
}

impl<const N: usize> GravityRegressor<N> {
    /// The columns of a payload held in the hand: link `N`'s (all zero for `N = 0`).
    pub fn payload(&self) -> [[f64; 4]; N] {
        self.links.last().copied().unwrap_or([[0.0; 4]; N])
    }

    /// `Y(q) · π` for `chain`'s links and `payload`: the holding torques `g(q)`.
    pub fn torques(&self, chain: &Chain<N>, payload: &Payload) -> JointVector<N> {
        let mut tau = JointVector::zeros();
        for (link, rows) in chain.links.iter().zip(&self.links) {
            add(&mut tau, rows, &moments(link.mass, link.com));
        }
        add(&mut tau, &self.payload(), &moments(payload.mass, payload.com));
        tau
    }
}

/// `(m, m c)`.
pub fn moments(mass: f64, com: [f64; 3]) -> Moments {
    [mass, mass * com[0], mass * com[1], mass * com[2]]
}

/// `tau += rows · pi`.
fn add<const N: usize>(tau: &mut JointVector<N>, rows: &[[f64; 4]; N], pi: &Moments) {
    for (entry, row) in tau.iter_mut().zip(rows) {
        *entry += row.iter().zip(pi).map(|(y, p)| y * p).sum::<f64>();
    }
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn plus(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    let ([a0, a1, a2], [b0, b1, b2]) = (a, b);
    [a0 + b0, a1 + b1, a2 + b2]
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    plus(a, b.map(|x| -x))
}

/// `m · n`, row-major.
fn multiply(m: &[[f64; 3]; 3], n: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let [n0, n1, n2] = *n;
    m.map(|[a, b, c]| plus(plus(n0.map(|x| a * x), n1.map(|x| b * x)), n2.map(|x| c * x)))
}

/// `Y(q)` of `chain` (every number of `q` finite).
pub fn gravity_regressor<const N: usize>(
    chain: &Chain<N>,
    q: &Config<N>,
) -> Result<GravityRegressor<N>, DynamicsError> {
    finite(q, "q")?;
    // Frames base to hand: joint k's axis and point, link k's origin and rotation.
    let mut rotation = chain.base.rotation;
    let mut origin = chain.base.translation;
    let mut axes = [[0.0; 3]; N];
    let mut points = [[0.0; 3]; N];
    let mut origins = [[0.0; 3]; N];
    let mut rotations = [[[0.0; 3]; 3]; N];
    for k in Joint::<N>::all() {
        let link = k.of(&chain.links);
        *k.of_mut(&mut axes) = [rotation[0][2], rotation[1][2], rotation[2][2]];
        *k.of_mut(&mut points) = origin;
        let (s, c) = libm::sincos(k.entry(q));
        let turned = multiply(&rotation, &[[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]);
        let step = link.fixed.translation;
        origin = plus(origin, turned.map(|row| dot(row, step)));
        rotation = multiply(&turned, &link.fixed.rotation);
        *k.of_mut(&mut origins) = origin;
        *k.of_mut(&mut rotations) = rotation;
    }
    let g = chain.gravity_up;
    let mut regressor = GravityRegressor {
        links: [[[0.0; 4]; N]; N],
    };
    for l in Joint::<N>::all() {
        let (o, r) = (*l.of(&origins), *l.of(&rotations));
        let rows = l.of_mut(&mut regressor.links);
        for i in Joint::<N>::all().take(l.number()) {
            let (z, p) = (*i.of(&axes), *i.of(&points));
            let lever = sub(o, p);
            let row = i.of_mut(rows);
            *row = [
                dot(z, cross(lever, g)),
                dot(z, cross([r[0][0], r[1][0], r[2][0]], g)),
                dot(z, cross([r[0][1], r[1][1], r[2][1]], g)),
                dot(z, cross([r[0][2], r[1][2], r[2][2]], g)),
            ];
        }
    }
    if regressor.links.iter().flatten().flatten().all(|x| x.is_finite()) {
        Ok(regressor)
    } else {
        Err(DynamicsError::NonFinite { what: "regressor" })
    }
}
