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
    /// A serial chain read from a URDF: each joint turns about its own unit axis after a
    /// fixed origin (xyz + rpy). It is mapped onto the same frames: frame `i − 1` is
    /// joint `i`'s frame turned so that z is its axis, and frame `n` is the tip link's.
    Urdf,
}

impl Convention {
    /// The name a description uses for this convention.
    pub fn name(self) -> &'static str {
        match self {
            Convention::DhPaul => "dh-paul",
            Convention::Urdf => "urdf",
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

/// A rigid transform from a child frame to its parent: `p_parent = rotation · p_child +
/// translation`, rotation row-major.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transform {
    /// Rotation matrix, row-major; column `c` is the child's axis `c` in the parent.
    pub rotation: [[f64; 3]; 3],
    /// The child's origin in the parent.
    pub translation: [f64; 3],
}

impl Transform {
    /// The identity.
    pub const IDENTITY: Transform = Transform {
        rotation: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        translation: [0.0, 0.0, 0.0],
    };

    /// A pure rotation.
    pub fn rotation(rotation: [[f64; 3]; 3]) -> Transform {
        Transform {
            rotation,
            translation: [0.0; 3],
        }
    }

    /// `self · child`: the child of `child` in `self`'s parent.
    pub fn then(&self, child: &Transform) -> Transform {
        Transform {
            rotation: mat_mul(&self.rotation, &child.rotation),
            translation: self.apply(&child.translation),
        }
    }

    /// The inverse transform (parent in child).
    pub fn inverse(&self) -> Transform {
        let rotation = transpose(&self.rotation);
        let t = mat_vec(&rotation, &self.translation);
        Transform {
            rotation,
            translation: t.map(|x| -x),
        }
    }

    /// A point of the child frame in the parent frame.
    pub fn apply(&self, p: &[f64; 3]) -> [f64; 3] {
        let r = mat_vec(&self.rotation, p);
        core::array::from_fn(|k| r[k] + self.translation[k])
    }
}

/// `a · b` for 3×3 matrices.
pub fn mat_mul(a: &[[f64; 3]; 3], b: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    core::array::from_fn(|r| core::array::from_fn(|c| (0..3).map(|k| a[r][k] * b[k][c]).sum()))
}

/// `m · v`.
pub fn mat_vec(m: &[[f64; 3]; 3], v: &[f64; 3]) -> [f64; 3] {
    core::array::from_fn(|r| (0..3).map(|k| m[r][k] * v[k]).sum())
}

/// `mᵀ`.
pub fn transpose(m: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    core::array::from_fn(|r| core::array::from_fn(|c| m[c][r]))
}

/// A Paul D-H row's constants: `RotZ(offset) · TransZ(d) · TransX(a) · RotX(α)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DhRow {
    /// Link length `a_i` (m).
    pub a: f64,
    /// Link offset `d_i` (m).
    pub d: f64,
    /// Twist `α_i`.
    pub alpha: Angle,
    /// Constant added to the joint variable: the D-H angle is `θ_i = q_i + offset`.
    pub offset: Angle,
}

/// Where frame `i` sits in frame `i − 1` turned through `q_i`: the constant part of one
/// step of the chain.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Geometry {
    /// A Paul D-H row.
    Dh(DhRow),
    /// A general rigid transform (a URDF chain's origins and axes, composed).
    Transform(Transform),
}

/// One link of the chain together with the joint that moves it (joint `i` moves link `i`).
#[derive(Clone, Debug, PartialEq)]
pub struct Link {
    /// The joint's name in the source (a URDF joint), if it has one.
    pub name: Option<String>,
    /// `fixed_i`: frame `i` in frame `i − 1` turned through `q_i`.
    pub geometry: Geometry,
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

impl Link {
    /// `fixed_i` as a transform, with exact cosines and sines for a D-H row
    /// (`RotZ(offset) · TransZ(d) · TransX(a) · RotX(α)`).
    pub fn fixed(&self) -> Transform {
        match &self.geometry {
            Geometry::Dh(DhRow {
                a,
                d,
                alpha,
                offset,
            }) => {
                let (ca, sa) = alpha.cos_sin();
                let (co, so) = offset.cos_sin();
                Transform {
                    rotation: [
                        [co, -so * ca, so * sa],
                        [so, co * ca, -co * sa],
                        [0.0, sa, ca],
                    ],
                    translation: [co * a, so * a, *d],
                }
            }
            Geometry::Transform(transform) => *transform,
        }
    }

    /// The D-H row, when the link was described by one.
    pub fn dh(&self) -> Option<DhRow> {
        match self.geometry {
            Geometry::Dh(row) => Some(row),
            Geometry::Transform(_) => None,
        }
    }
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
    /// Frame 0 in the base frame: the identity for a D-H table; for a URDF chain, where
    /// the first joint's frame sits in the base link, turned so that z is its axis.
    pub base: Transform,
    /// Links `1..=n`, base to hand; never empty.
    pub links: Vec<Link>,
    /// How precisely the description wrote the angles its frames are made of.
    pub precision: Precision,
    /// The inertial numbers taken at run time (none unless the description declares a
    /// payload or `parameters`).
    pub parameters: Parameters,
}

/// How precisely a description wrote the angles of its chain's frames: what its rounding
/// alone can make of a joint's conditioning (`describe::precision`).
///
/// A joint whose conditioning `max_q |u_i| / (|s*_{i−1}| |g|)` (the product of the sines
/// of the angles `s*_{i−1}` and `g` make with its axis) is at most [`Precision::bound`] is
/// *degenerate to within the description's precision*: tilting frames by the rounding of
/// the quarter turns the file wrote, `rounded` angles of at most `rounding` each, turns an
/// axis by at most `rounded · rounding`, so a conditioning that small is what rounding
/// alone leaves of a joint parallel to gravity (or to its load's centre of mass).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Precision {
    /// The largest rounding among the chain's rounded quarter turns (rad): half a unit in
    /// the last written digit; 0 when the chain wrote none.
    pub rounding: f64,
    /// How many rounded quarter turns the chain's frames compose.
    pub rounded: usize,
}

impl Precision {
    /// A description whose quarter turns are exact (a D-H table, `"pi/2"`).
    pub const EXACT: Precision = Precision {
        rounding: 0.0,
        rounded: 0,
    };

    /// Counts one rounded quarter turn of rounding `rounding`.
    pub fn add(&mut self, rounding: f64) {
        self.rounded += 1;
        self.rounding = self.rounding.max(rounding);
    }

    /// Both counts together.
    pub fn join(&mut self, other: Precision) {
        self.rounded += other.rounded;
        self.rounding = self.rounding.max(other.rounding);
    }

    /// The conditioning at or below which a joint is degenerate to within the
    /// description's precision: `rounded · rounding`; 0 (only exact degeneracy) when the
    /// description rounded nothing.
    pub fn bound(&self) -> f64 {
        self.rounded as f64 * self.rounding
    }
}

impl Model {
    /// The number of joints `n`.
    pub fn dof(&self) -> usize {
        self.links.len()
    }
}

/// The inertial numbers a generated arm takes at run time: a payload held in the hand
/// and the masses and centres of mass of chosen links, each with the description's value
/// as its default.
///
/// The swing terms are linear in each body's mass and first moment (Eq. 3), so the
/// derivation keeps them as symbols ([`crate::derive::parametric`]).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Parameters {
    /// The payload, when the description declares one (`[payload]`): its mass and
    /// centre of mass are parameters, its values the defaults.
    pub payload: Option<Payload>,
    /// The links whose mass or centre of mass is a parameter, base to hand, each once.
    pub links: Vec<LinkParameters>,
}

/// A payload as described: a rigid body fixed to frame `n`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Payload {
    /// Mass (kg), the default of `payload_mass`.
    pub mass: f64,
    /// Centre of mass in frame `n` (m), the default of `payload_com`.
    pub com: [f64; 3],
    /// Inertia about the centre of mass in frame `n` (kg·m²), if given (a point mass
    /// otherwise); it does not enter the swing angles.
    pub inertia: Option<[[f64; 3]; 3]>,
}

/// Which numbers of one link are parameters.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LinkParameters {
    /// The link, zero-based (link `link + 1` of the paper).
    pub link: usize,
    /// `link{i}_mass` is a parameter.
    pub mass: bool,
    /// `link{i}_com` is a parameter.
    pub com: bool,
}

/// The body a parameter belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Body {
    /// The payload, fixed to frame `n`.
    Payload,
    /// Link `k + 1` (zero-based `k`).
    Link(usize),
}

impl Body {
    /// `payload` or `link3`: the prefix of the body's parameter names.
    pub fn prefix(self) -> String {
        match self {
            Body::Payload => "payload".to_string(),
            Body::Link(k) => format!("link{}", k + 1),
        }
    }
}

/// One scalar parameter: a body's mass or one coordinate of its centre of mass.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Scalar {
    /// Whose number it is.
    pub body: Body,
    /// `None` for the mass, `Some(a)` for coordinate `a` (0 = x) of the centre of mass.
    pub axis: Option<usize>,
}

impl Scalar {
    /// The name a user writes: `payload_mass`, `link7_com.x`.
    pub fn name(self) -> String {
        match self.axis {
            None => format!("{}_mass", self.body.prefix()),
            Some(a) => format!("{}_com.{}", self.body.prefix(), ["x", "y", "z"][a]),
        }
    }

    /// The name as an identifier: `payload_mass`, `link7_com_x`.
    pub fn ident(self) -> String {
        self.name().replace('.', "_")
    }

    /// The field of the parameter type it is read from (`payload_com`) and its index
    /// (`Some(0)` for `.x`).
    pub fn field(self) -> (String, Option<usize>) {
        match self.axis {
            None => (format!("{}_mass", self.body.prefix()), None),
            Some(a) => (format!("{}_com", self.body.prefix()), Some(a)),
        }
    }
}

impl Parameters {
    /// Whether the description has no run-time parameters.
    pub fn is_empty(&self) -> bool {
        self.payload.is_none() && self.links.is_empty()
    }

    /// Every scalar parameter, in the order of the parameter type's fields: the
    /// payload's mass and centre of mass, then each link's, base to hand.
    pub fn scalars(&self) -> Vec<Scalar> {
        let mut out = Vec::new();
        let mut body = |body: Body, mass: bool, com: bool| {
            if mass {
                out.push(Scalar { body, axis: None });
            }
            if com {
                out.extend((0..3).map(|a| Scalar {
                    body,
                    axis: Some(a),
                }));
            }
        };
        if self.payload.is_some() {
            body(Body::Payload, true, true);
        }
        for link in &self.links {
            body(Body::Link(link.link), link.mass, link.com);
        }
        out
    }

    /// The parameters of link `k` (zero-based), if any.
    pub fn of_link(&self, k: usize) -> Option<&LinkParameters> {
        self.links.iter().find(|l| l.link == k)
    }
}

impl Model {
    /// The default of `scalar`: the description's value.
    pub fn default_of(&self, scalar: Scalar) -> f64 {
        let (mass, com) = match scalar.body {
            Body::Payload => match &self.parameters.payload {
                Some(p) => (p.mass, p.com),
                None => (0.0, [0.0; 3]),
            },
            Body::Link(k) => (self.links[k].mass, self.links[k].com),
        };
        match scalar.axis {
            None => mass,
            Some(a) => com[a],
        }
    }

    /// The arm with every parameter at its default and no parameters left: the payload,
    /// when its mass is not zero, merged into link `n` (mass, centre of mass, and
    /// inertia about the new centre by the parallel-axis theorem). What the fixed-value
    /// entry points are derived from.
    pub fn at_defaults(&self) -> Model {
        let mut model = self.clone();
        model.parameters = Parameters::default();
        let (Some(payload), Some(hand)) = (&self.parameters.payload, model.links.last_mut()) else {
            return model;
        };
        let mass = hand.mass + payload.mass;
        if payload.mass == 0.0 || mass == 0.0 {
            return model;
        }
        let com: [f64; 3] = core::array::from_fn(|k| {
            (hand.mass * hand.com[k] + payload.mass * payload.com[k]) / mass
        });
        let inertia = match (hand.inertia, payload.inertia) {
            (None, None) if hand.mass == 0.0 => None,
            (link, held) => {
                let zero = [[0.0; 3]; 3];
                let mut sum = [[0.0; 3]; 3];
                for (m, c, tensor) in [
                    (hand.mass, hand.com, link.unwrap_or(zero)),
                    (payload.mass, payload.com, held.unwrap_or(zero)),
                ] {
                    let d: [f64; 3] = core::array::from_fn(|k| c[k] - com[k]);
                    let squared = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
                    for r in 0..3 {
                        for s in 0..3 {
                            let identity = if r == s { squared } else { 0.0 };
                            sum[r][s] += tensor[r][s] + m * (identity - d[r] * d[s]);
                        }
                    }
                }
                Some(sum)
            }
        };
        hand.mass = mass;
        hand.com = com;
        hand.inertia = inertia;
        model
    }
}
