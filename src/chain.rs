//! The numbers that describe one serial arm: geometry, masses, limits, gravity.
//!
//! Frames follow Paul (1981) as the paper does: joint `i` turns about the z axis of frame
//! `i − 1`, and frame `i` is fixed in link `i`:
//! `frame_i = frame_{i−1} · RotZ(q_i) · fixed_i`. For a D-H row,
//! `fixed_i = RotZ(offset_i) · TransZ(d_i) · TransX(a_i) · RotX(α_i)` ([`Frame::dh`]).
//! Everything here is plain data (arrays, no heap), so generated code can hold a
//! [`Chain`] in a `const`. [`Chain::check`] holds a chain to the admissible ranges.

mod check;

pub use check::{ChainError, Place, Quantity};

/// A rigid transform from a child frame to its parent: `p_parent = rotation · p_child +
/// translation`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    /// Rotation matrix, row-major: `rotation[r][c]`.
    pub rotation: [[f64; 3]; 3],
    /// Origin of the child frame in the parent frame.
    pub translation: [f64; 3],
}

impl Frame {
    /// The identity transform.
    pub const IDENTITY: Frame = Frame {
        rotation: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        translation: [0.0, 0.0, 0.0],
    };

    /// The fixed part of a Paul D-H row, `RotZ(offset) · TransZ(d) · TransX(a) · RotX(α)`,
    /// from the cosine and sine of `α` and of the joint offset. Passing exact cosines and
    /// sines (0 and ±1 for quarter turns) keeps the structural zeros exact.
    pub const fn dh(
        a: f64,
        d: f64,
        (cos_alpha, sin_alpha): (f64, f64),
        (cos_off, sin_off): (f64, f64),
    ) -> Frame {
        // RotZ(off) · RotX(α), then RotZ(off) · (a, 0, d).
        Frame {
            rotation: [
                [cos_off, -sin_off * cos_alpha, sin_off * sin_alpha],
                [sin_off, cos_off * cos_alpha, -cos_off * sin_alpha],
                [0.0, sin_alpha, cos_alpha],
            ],
            translation: [cos_off * a, sin_off * a, d],
        }
    }
}

/// The travel allowed to one joint.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum JointLimits {
    /// No limits: the joint turns without end.
    Free,
    /// `lower ≤ q ≤ upper` (radians); the span may exceed 2π.
    Range {
        /// Lower limit `q⁻`.
        lower: f64,
        /// Upper limit `q⁺`.
        upper: f64,
    },
}

impl JointLimits {
    /// Whether `q` lies within the limits (always, for a free joint).
    pub fn contains(self, q: f64) -> bool {
        match self {
            JointLimits::Free => true,
            JointLimits::Range { lower, upper } => lower <= q && q <= upper,
        }
    }
}

/// Link `i` with the joint `i` that moves it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Link {
    /// `fixed_i`: frame `i` in the frame obtained by turning frame `i − 1` through `q_i`.
    pub fixed: Frame,
    /// Mass `m_i` (kg).
    pub mass: f64,
    /// Centre of mass in frame `i` (m).
    pub com: [f64; 3],
    /// Inertia tensor about the centre of mass in frame `i` (kg·m²), row-major; zero when
    /// the description gives none.
    pub inertia: [[f64; 3]; 3],
    /// Travel of joint `i`.
    pub limits: JointLimits,
    /// Viscous friction `V_ii` of joint `i` (N·m·s/rad).
    pub friction: f64,
}

/// A serial arm of `N` revolute joints under gravity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Chain<const N: usize> {
    /// Frame 0 in the world (the identity for a D-H table).
    pub base: Frame,
    /// Links `1..=N`, base to hand.
    pub links: [Link; N],
    /// The UPWARD-pointing gravity vector `g` in the base frame (m/s²), the paper's
    /// convention in Eqs. 4–5.
    pub gravity_up: [f64; 3],
}

impl<const N: usize> Chain<N> {
    /// Composite masses `M_i = m_i + M_{i+1}`, `M_N = m_N` (Eq. 2), zero-based.
    pub fn composite_masses(&self) -> [f64; N] {
        let mut masses = [0.0; N];
        let mut total = 0.0;
        for (composite, link) in masses.iter_mut().zip(&self.links).rev() {
            total += link.mass;
            *composite = total;
        }
        masses
    }

    /// Every joint's limits, base to hand.
    pub fn limits(&self) -> [JointLimits; N] {
        self.links.map(|link| link.limits)
    }
}
