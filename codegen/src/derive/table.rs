//! The table of entry points a derivation produces, what every printer consumes: for
//! each entry point its [`Kind`] (and so its name and [`Order`]), its straight-line
//! [`Code`], what it does with the values ([`Body`]) and its operation counts.

use crate::expr::{Code, Expr, Let};

/// How many derivatives of the swing angle an entry point computes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Order {
    /// `θ̂_i` alone.
    Value,
    /// `θ̂_i` and `∇θ̂_i` (Eq. 8).
    Gradient,
    /// `θ̂_i`, `∇θ̂_i` and `H(θ̂_i)`.
    Hessian,
}

impl Order {
    /// The three orders, value first.
    pub const ALL: [Order; 3] = [Order::Value, Order::Gradient, Order::Hessian];

    /// `value`, `gradient` or `hessian`: the prefix of a single-joint entry point.
    pub fn name(self) -> &'static str {
        match self {
            Order::Value => "value",
            Order::Gradient => "gradient",
            Order::Hessian => "hessian",
        }
    }

    /// What the order computes, in words.
    pub fn describe(self) -> &'static str {
        match self {
            Order::Value => "value only",
            Order::Gradient => "with its gradient",
            Order::Hessian => "with its gradient and Hessian",
        }
    }
}

/// What an entry point is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Kind {
    /// `terms_joint_i`: the physical terms of Eq. 6 (joint zero-based).
    Terms {
        /// The joint.
        joint: usize,
    },
    /// `value_joint_i_into` and its kin: one joint's swing angle of an order into flat
    /// arrays of one row (`theta[0]`, `gradient[j]`, `hessian[n j + k]`), with the steps
    /// of that joint in the all-joint ones; a printer also gives it the form returning a
    /// `Swing` (`value_joint_i`).
    Swing {
        /// The joint, zero-based.
        joint: usize,
        /// What it computes.
        order: Order,
    },
    /// `values_into`, `gradients_into`, `hessians_into`: every joint into flat arrays.
    Flat {
        /// What it computes.
        order: Order,
    },
    /// `hand_pose_of`.
    HandPose,
    /// `jacobian_of`.
    Jacobian,
}

impl Kind {
    /// The entry point's name: `terms_joint_2`, `gradient_joint_2_into`, `hessians_into`,
    /// ….
    pub fn name(&self) -> String {
        match self {
            Kind::Terms { joint } => format!("terms_joint_{}", joint + 1),
            Kind::Swing { joint, order } => {
                format!("{}_joint_{}_into", order.name(), joint + 1)
            }
            Kind::Flat { order } => match order {
                Order::Value => "values_into",
                Order::Gradient => "gradients_into",
                Order::Hessian => "hessians_into",
            }
            .to_string(),
            Kind::HandPose => "hand_pose_of".to_string(),
            Kind::Jacobian => "jacobian_of".to_string(),
        }
    }

    /// The order of a swing-angle entry point.
    pub fn order(&self) -> Option<Order> {
        match self {
            Kind::Swing { order, .. } | Kind::Flat { order } => Some(*order),
            Kind::Terms { .. } | Kind::HandPose | Kind::Jacobian => None,
        }
    }
}

/// One entry point: its code and what it does with the values.
#[derive(Clone, Debug)]
pub struct EntryPoint {
    /// What it is.
    pub kind: Kind,
    /// Its straight-line code, in segments (a [`Body::Flat`] places them).
    pub code: Code,
    /// What it returns, from the code's values.
    pub body: Body,
    /// Its size.
    pub operations: Operations,
}

/// The size of an entry point's arithmetic (sines, cosines and the runtime's work not
/// counted).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Operations {
    /// Written out as trees, nothing shared (single-joint swing angles only: the
    /// partials of `G` and `S` they read).
    pub tree: Option<u64>,
    /// With every node of the arena computed once (an n-ary sum or product costs
    /// n − 1), plus the quotient rule where the entry point writes it.
    pub shared: usize,
    /// The binary operations (`+ − × ÷`) written, after pairwise common-subexpression
    /// elimination; a negation is free.
    pub emitted: usize,
}

/// The terms of Eq. 6: `u_i1`, `u_i2`, and `‖s*_{i−1}‖²`, whose square root times
/// `scale` is the scale of Eq. 7.
#[derive(Clone, Debug, PartialEq)]
pub struct TermsOut {
    /// `u_i1` (for unit gravity and normalised masses).
    pub u1: Expr,
    /// `u_i2`.
    pub u2: Expr,
    /// `‖s*_{i−1}‖²`.
    pub norm_squared: Expr,
    /// What `u1`, `u2` and `√norm_squared` are multiplied by: 1 where only `θ̂` follows,
    /// `‖g‖` times the mass scale for the physical terms.
    pub scale: f64,
}

/// What an entry point does with its code's values.
#[derive(Clone, Debug, PartialEq)]
#[allow(
    clippy::large_enum_variant,
    reason = "a handful of bodies per arm, read in place by the printers"
)]
pub enum Body {
    /// `terms_joint_i`: the physical terms.
    Terms(TermsOut),
    /// A flat entry point (all joints or one): its steps, which place the code's
    /// segments.
    Flat(Vec<Step>),
    /// The hand pose: position and rotation (row-major).
    Pose {
        /// The origin of the last frame.
        position: [Expr; 3],
        /// Its axes, row-major.
        rotation: [Expr; 9],
    },
    /// The geometric Jacobian, by column (joint), six rows each.
    Jacobian(Vec<[Expr; 6]>),
}

/// An output array of a flat entry point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Array {
    /// `theta[i]`.
    Theta,
    /// `gradient[n i + j]`.
    Gradient,
    /// `hessian[n² i + n j + k]`.
    Hessian,
}

/// One step of a flat entry point. Every swing-angle entry point first answers a
/// configuration that is not finite: `Swing::Invalid`, or for a flat one every state
/// `Invalid` and every entry of its arrays 0.
#[derive(Clone, Debug, PartialEq)]
pub enum Step {
    /// The `let`s of segment `k` of the code.
    Code(usize),
    /// A value of the quotient rule.
    Let(Let),
    /// `array[slot] = value`.
    Store {
        /// The array.
        array: Array,
        /// The entry.
        slot: usize,
        /// Its value.
        value: Expr,
    },
    /// `len` entries of `array` from `start` set to 0.
    Clear {
        /// The array.
        array: Array,
        /// The first entry.
        start: usize,
        /// How many.
        len: usize,
    },
    /// Joint `joint`'s angle classified from its terms (`SwingState::of`): its state set
    /// (`states[joint]`, or the one state of a single-joint entry point) and named
    /// `state` for the [`Step::Regular`] that follows; its angle is written by the
    /// entry point's [`Step::Angles`].
    Classify {
        /// The joint, zero-based.
        joint: usize,
        /// `u_i1`.
        u1: Expr,
        /// `u_i2`.
        u2: Expr,
        /// `‖s*_{i−1}‖²`.
        scale_squared: Expr,
    },
    /// The angles of the joints classified, last: `Atan2(u1, u2)` of each, taken together
    /// (`math::atan2_all`), written to its entry of `theta` by its state
    /// (`SwingState::angle`: the arctangent where regular, 0 by Eq. 7, π inverted).
    Angles(Vec<Angle>),
    /// Steps for a regular angle (the one just classified), and the others'.
    Regular {
        /// Where the state is `Regular`.
        then: Vec<Step>,
        /// Otherwise.
        otherwise: Vec<Step>,
    },
    /// Steps in a block of their own.
    Scope(Vec<Step>),
}

impl Step {
    /// Whether this step classifies a joint, itself or in a step it holds: an entry point
    /// none of whose steps does writes only identically-zero angles (Eq. 7).
    pub fn classifies(&self) -> bool {
        match self {
            Step::Classify { .. } => true,
            Step::Regular { then, otherwise } => then.iter().chain(otherwise).any(Step::classifies),
            Step::Scope(steps) => steps.iter().any(Step::classifies),
            _ => false,
        }
    }
}

/// One joint's angle in a [`Step::Angles`].
#[derive(Clone, Debug, PartialEq)]
pub struct Angle {
    /// The joint, zero-based (its entry of `theta` and of the states; the only one in a
    /// single-joint entry point).
    pub joint: usize,
    /// `u_i1`.
    pub u1: Expr,
    /// `u_i2`.
    pub u2: Expr,
}

/// The size of one entry point, as `swingarm compile --stats` prints it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct EntryStats {
    /// The function's name.
    pub name: String,
    /// See [`Operations`].
    pub operations: Operations,
}
