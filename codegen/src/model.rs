//! The validated, source-independent description of one serial arm.
//!
//! A [`Model`] is what every later stage reads: the derivation, the emitters and the
//! numeric reference (through the command line). It keeps exact angles exact, so a
//! twist written as `"-pi/2"` has a cosine of exactly zero.

use crate::angle::Angle;

/// The kinematic convention a description is written in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Convention {
    /// Paul (1981): `A_i = RotZ(q_i + offset_i) · TransZ(d_i) · TransX(a_i) · RotX(α_i)`;
    /// joint `i` turns about the z axis of frame `i − 1`; link `i` is fixed in frame `i`.
    DhPaul,
}

impl Convention {
    /// The name a description uses for this convention.
    pub fn name(self) -> &'static str {
        match self {
            Convention::DhPaul => "dh-paul",
        }
    }
}

/// The travel a joint is allowed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Limits {
    /// The joint turns without end (the planar arm of the paper's Sec. 6.1).
    Free,
    /// The joint stays within `lower ≤ q ≤ upper` (radians; the span may exceed 2π).
    Range {
        /// Lower limit `q⁻`.
        lower: Angle,
        /// Upper limit `q⁺`.
        upper: Angle,
    },
}

/// One link of the chain together with the joint that moves it (joint `i` moves link `i`).
#[derive(Clone, Debug, PartialEq)]
pub struct Link {
    /// D-H link length `a_i` (m).
    pub a: f64,
    /// D-H link offset `d_i` (m).
    pub d: f64,
    /// D-H twist `α_i`.
    pub alpha: Angle,
    /// Constant added to the joint variable: the D-H angle is `θ_i = q_i + offset`.
    pub offset: Angle,
    /// Link mass `m_i` (kg), finite and non-negative.
    pub mass: f64,
    /// Centre of mass of link `i`, expressed in frame `i` (m).
    pub com: [f64; 3],
    /// Inertia tensor about the centre of mass in frame `i` (kg·m²), symmetric and
    /// positive semi-definite, if the description gives one.
    pub inertia: Option<[[f64; 3]; 3]>,
    /// Travel of joint `i`.
    pub limits: Limits,
    /// Viscous friction coefficient `V_ii` of joint `i` (N·m·s/rad), non-negative.
    pub friction: f64,
}

/// A validated serial arm.
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    /// The arm's name, a Rust identifier (it names the generated type).
    pub name: String,
    /// Free text describing the arm, if any.
    pub summary: Option<String>,
    /// The kinematic convention.
    pub convention: Convention,
    /// The UPWARD-pointing gravity vector `g` in the base frame (m/s²), as the paper's
    /// Eqs. 4–5 use it; never zero.
    pub gravity_up: [f64; 3],
    /// Links `1..=n`, base to hand; never empty.
    pub links: Vec<Link>,
}

impl Model {
    /// The number of joints `n`.
    pub fn dof(&self) -> usize {
        self.links.len()
    }
}
