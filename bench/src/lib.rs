//! The K-1207i's swing angles behind C-ABI-style entry points, for counting instructions
//! (`bench/instructions.sh`, with `src/bin/instructions.rs`) and timing (`benches/flat.rs`);
//! [`control`], the controller's work per step, counted and under callgrind; [`chain`],
//! the general spatial chains of the compile-cost benchmark.
//!
//! Every entry point has the shape `fn(q: &[f64; 7], theta: &mut [f64; 7], grad: &mut
//! [f64; 49], hess: &mut [f64; 343])` (row-major, both Hessian triangles, every entry
//! written) or its prefix, and is `#[inline(never)]` so that a profiler sees one call per
//! evaluation. `generated/…` variants call the flat entry points the compiler emits
//! (`K1207i::hessians_into`, `K1207i::hessian_joint_2_into` and their kin; the joint-2
//! ones write row 2 of the arrays); `structured/…` ones the `Swing`-returning
//! entry points of the runtime's traits, copied into the same arrays; `reference/…` the
//! numeric reference (plain `f64` for values, num-dual dual and hyper-dual numbers for
//! derivatives).

pub mod chain;
pub mod control;
pub mod held;

use std::sync::LazyLock;

use swingarm::{Config, Joint, Reference, Swing, SwingAngles};
use swingarm_generated::{K1207i, K1207iParams};

/// Joints of the K-1207i.
pub const N: usize = 7;

/// The outputs of one evaluation.
#[derive(Clone, Debug, PartialEq)]
pub struct Outputs {
    /// `θ̂_i`.
    pub theta: [f64; N],
    /// `∂θ̂_i/∂q_j` at `N i + j`.
    pub gradient: [f64; N * N],
    /// `∂²θ̂_i/∂q_j∂q_k` at `N² i + N j + k`.
    pub hessian: [f64; N * N * N],
}

impl Default for Outputs {
    fn default() -> Self {
        Outputs {
            theta: [0.0; N],
            gradient: [0.0; N * N],
            hessian: [0.0; N * N * N],
        }
    }
}

/// What one evaluation computes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Order {
    /// `θ̂` alone.
    Value,
    /// `θ̂` and `∇θ̂`.
    Gradient,
    /// `θ̂`, `∇θ̂` and the Hessians.
    Hessian,
}

/// One way of evaluating.
#[derive(Clone, Copy, Debug)]
pub struct Variant {
    /// `implementation/what`, e.g. `generated/hessians`.
    pub name: &'static str,
    /// What it computes.
    pub order: Order,
    /// The entry point.
    pub run: fn(&[f64; N], &mut Outputs),
}

/// Every variant, generated first.
pub const VARIANTS: [Variant; 24] = [
    variant("generated/values", Order::Value, generated_values),
    variant("generated/gradients", Order::Gradient, generated_gradients),
    variant("generated/hessians", Order::Hessian, generated_hessians),
    variant("baked/values", Order::Value, baked_values),
    variant("baked/gradients", Order::Gradient, baked_gradients),
    variant("baked/hessians", Order::Hessian, baked_hessians),
    variant("parameterised/values", Order::Value, parameterised_values),
    variant(
        "parameterised/gradients",
        Order::Gradient,
        parameterised_gradients,
    ),
    variant(
        "parameterised/hessians",
        Order::Hessian,
        parameterised_hessians,
    ),
    variant(
        "generated/joint2_value",
        Order::Value,
        generated_joint2_value,
    ),
    variant(
        "generated/joint2_gradient",
        Order::Gradient,
        generated_joint2_gradient,
    ),
    variant(
        "generated/joint2_hessian",
        Order::Hessian,
        generated_joint2_hessian,
    ),
    variant(
        "structured/joint2_value",
        Order::Value,
        structured_joint2_value,
    ),
    variant(
        "structured/joint2_gradient",
        Order::Gradient,
        structured_joint2_gradient,
    ),
    variant(
        "structured/joint2_hessian",
        Order::Hessian,
        structured_joint2_hessian,
    ),
    variant("structured/values", Order::Value, structured_values),
    variant(
        "structured/gradients",
        Order::Gradient,
        structured_gradients,
    ),
    variant("structured/hessians", Order::Hessian, structured_hessians),
    variant("reference/values", Order::Value, reference_values),
    variant("reference/gradients", Order::Gradient, reference_gradients),
    variant("reference/hessians", Order::Hessian, reference_hessians),
    variant(
        "reference/joint2_value",
        Order::Value,
        reference_joint2_value,
    ),
    variant(
        "reference/joint2_gradient",
        Order::Gradient,
        reference_joint2_gradient,
    ),
    variant(
        "reference/joint2_hessian",
        Order::Hessian,
        reference_joint2_hessian,
    ),
];

const fn variant(name: &'static str, order: Order, run: fn(&[f64; N], &mut Outputs)) -> Variant {
    Variant { name, order, run }
}

/// The variant called `name`.
pub fn find(name: &str) -> Option<Variant> {
    VARIANTS.iter().copied().find(|v| v.name == name)
}

/// `count` configurations inside the K-1207i's limits, the same on every run (a fixed
/// linear congruential sequence), away from the degenerate cases.
pub fn configurations(count: usize) -> Vec<[f64; N]> {
    let mut state: u64 = 0x5eed_1207;
    let mut next = move || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let limits = K1207i::CHAIN.limits();
    (0..count)
        .map(|_| {
            core::array::from_fn(|k| match limits[k] {
                swingarm::JointLimits::Range { lower, upper } => {
                    lower + (upper - lower) * (0.1 + 0.8 * next())
                }
                swingarm::JointLimits::Free => -3.0 + 6.0 * next(),
            })
        })
        .collect()
}

/// θ̂ of every joint.
#[inline(never)]
pub fn k1207i_values(q: &[f64; N], theta: &mut [f64; N]) {
    let _ = K1207i::values_into(q, theta);
}

/// θ̂ and ∇θ̂ of every joint.
#[inline(never)]
pub fn k1207i_gradients(q: &[f64; N], theta: &mut [f64; N], grad: &mut [f64; N * N]) {
    let _ = K1207i::gradients_into(q, theta, grad);
}

/// θ̂, ∇θ̂ and the Hessian of every joint.
#[inline(never)]
pub fn k1207i_hessians(
    q: &[f64; N],
    theta: &mut [f64; N],
    grad: &mut [f64; N * N],
    hess: &mut [f64; N * N * N],
) {
    let _ = K1207i::hessians_into(q, theta, grad, hess);
}

/// θ̂_2 alone, by its flat entry point.
#[inline(never)]
pub fn k1207i_joint2_value(q: &[f64; N], theta: &mut [f64; 1]) {
    let _ = K1207i::value_joint_2_into(q, theta);
}

/// θ̂_2 and ∇θ̂_2.
#[inline(never)]
pub fn k1207i_joint2_gradient(q: &[f64; N], theta: &mut [f64; 1], grad: &mut [f64; N]) {
    let _ = K1207i::gradient_joint_2_into(q, theta, grad);
}

/// θ̂_2, ∇θ̂_2 and its Hessian.
#[inline(never)]
pub fn k1207i_joint2_hessian(
    q: &[f64; N],
    theta: &mut [f64; 1],
    grad: &mut [f64; N],
    hess: &mut [f64; N * N],
) {
    let _ = K1207i::hessian_joint_2_into(q, theta, grad, hess);
}

/// Row `row` of a flat array of rows `W` wide.
fn row<const W: usize>(values: &mut [f64], row: usize) -> Option<&mut [f64; W]> {
    values.get_mut(W * row..)?.first_chunk_mut::<W>()
}

fn generated_joint2_value(q: &[f64; N], out: &mut Outputs) {
    if let Some(theta) = row::<1>(&mut out.theta, 1) {
        k1207i_joint2_value(q, theta);
    }
}

fn generated_joint2_gradient(q: &[f64; N], out: &mut Outputs) {
    if let (Some(theta), Some(grad)) = (row::<1>(&mut out.theta, 1), row::<N>(&mut out.gradient, 1))
    {
        k1207i_joint2_gradient(q, theta, grad);
    }
}

fn generated_joint2_hessian(q: &[f64; N], out: &mut Outputs) {
    if let (Some(theta), Some(grad), Some(hess)) = (
        row::<1>(&mut out.theta, 1),
        row::<N>(&mut out.gradient, 1),
        row::<{ N * N }>(&mut out.hessian, 1),
    ) {
        k1207i_joint2_hessian(q, theta, grad, hess);
    }
}

fn generated_values(q: &[f64; N], out: &mut Outputs) {
    k1207i_values(q, &mut out.theta);
}

fn generated_gradients(q: &[f64; N], out: &mut Outputs) {
    k1207i_gradients(q, &mut out.theta, &mut out.gradient);
}

fn generated_hessians(q: &[f64; N], out: &mut Outputs) {
    k1207i_hessians(q, &mut out.theta, &mut out.gradient, &mut out.hessian);
}

/// The payload of the `parameterised/…` variants: 2 kg off joint 7's axis, so that every
/// joint's swing angle is computed.
pub const PAYLOAD: K1207iParams = K1207iParams {
    payload_mass: 2.0,
    payload_com: [0.05, 0.02, 0.1],
};

/// θ̂ of every joint with the run-time payload [`PAYLOAD`].
#[inline(never)]
pub fn k1207i_values_with(params: &K1207iParams, q: &[f64; N], theta: &mut [f64; N]) {
    let _ = K1207i::values_with_into(params, q, theta);
}

/// θ̂ and ∇θ̂ of every joint with a run-time payload.
#[inline(never)]
pub fn k1207i_gradients_with(
    params: &K1207iParams,
    q: &[f64; N],
    theta: &mut [f64; N],
    grad: &mut [f64; N * N],
) {
    let _ = K1207i::gradients_with_into(params, q, theta, grad);
}

/// θ̂, ∇θ̂ and the Hessian of every joint with a run-time payload.
#[inline(never)]
pub fn k1207i_hessians_with(
    params: &K1207iParams,
    q: &[f64; N],
    theta: &mut [f64; N],
    grad: &mut [f64; N * N],
    hess: &mut [f64; N * N * N],
) {
    let _ = K1207i::hessians_with_into(params, q, theta, grad, hess);
}

/// θ̂, ∇θ̂ and the Hessian of every joint of the K-1207i with [`PAYLOAD`] baked in.
#[inline(never)]
pub fn k1207i_held_hessians(
    q: &[f64; N],
    theta: &mut [f64; N],
    grad: &mut [f64; N * N],
    hess: &mut [f64; N * N * N],
) {
    let _ = held::K1207iHeld::hessians_into(q, theta, grad, hess);
}

fn baked_values(q: &[f64; N], out: &mut Outputs) {
    let _ = held::K1207iHeld::values_into(q, &mut out.theta);
}

fn baked_gradients(q: &[f64; N], out: &mut Outputs) {
    let _ = held::K1207iHeld::gradients_into(q, &mut out.theta, &mut out.gradient);
}

fn baked_hessians(q: &[f64; N], out: &mut Outputs) {
    k1207i_held_hessians(q, &mut out.theta, &mut out.gradient, &mut out.hessian);
}

fn parameterised_values(q: &[f64; N], out: &mut Outputs) {
    k1207i_values_with(&PAYLOAD, q, &mut out.theta);
}

fn parameterised_gradients(q: &[f64; N], out: &mut Outputs) {
    k1207i_gradients_with(&PAYLOAD, q, &mut out.theta, &mut out.gradient);
}

fn parameterised_hessians(q: &[f64; N], out: &mut Outputs) {
    k1207i_hessians_with(
        &PAYLOAD,
        q,
        &mut out.theta,
        &mut out.gradient,
        &mut out.hessian,
    );
}

/// One joint's swing angle into row `i` of the arrays (zeros where undefined).
fn store<D>(i: usize, swing: &Swing<D>, out: &mut Outputs, fill: impl FnOnce(&D, &mut Outputs)) {
    out.theta[i] = swing.angle();
    match swing.derivatives() {
        Some(d) => fill(d, out),
        None => {
            out.gradient[N * i..N * (i + 1)].fill(0.0);
            out.hessian[N * N * i..N * N * (i + 1)].fill(0.0);
        }
    }
}

fn store_gradient(i: usize, swing: &Swing<swingarm::Gradient<N>>, out: &mut Outputs) {
    store(i, swing, out, |g, out| {
        out.gradient[N * i..N * (i + 1)].copy_from_slice(g.as_slice());
    });
}

fn store_hessian(i: usize, swing: &Swing<swingarm::Derivatives<N>>, out: &mut Outputs) {
    store(i, swing, out, |d, out| {
        out.gradient[N * i..N * (i + 1)].copy_from_slice(d.gradient.as_slice());
        // Column-major storage of a symmetric matrix is its row-major storage.
        out.hessian[N * N * i..N * N * (i + 1)].copy_from_slice(d.hessian.as_slice());
    });
}

fn joint2() -> Joint<N> {
    Joint::<N>::new(2).unwrap_or_else(|| unreachable!("the K-1207i has seven joints"))
}

/// Joint 2 alone, through the `Swing` entry point.
#[inline(never)]
fn structured_joint2_value(q: &[f64; N], out: &mut Outputs) {
    out.theta[1] = K1207i.swing_angle(joint2(), &Config::from(*q)).angle();
}

#[inline(never)]
fn structured_joint2_gradient(q: &[f64; N], out: &mut Outputs) {
    store_gradient(1, &K1207i.swing_gradient(joint2(), &Config::from(*q)), out);
}

#[inline(never)]
fn structured_joint2_hessian(q: &[f64; N], out: &mut Outputs) {
    store_hessian(1, &K1207i.swing_hessian(joint2(), &Config::from(*q)), out);
}

#[inline(never)]
fn structured_values(q: &[f64; N], out: &mut Outputs) {
    for (i, s) in K1207i.swing_angles(&Config::from(*q)).iter().enumerate() {
        out.theta[i] = s.angle();
    }
}

#[inline(never)]
fn structured_gradients(q: &[f64; N], out: &mut Outputs) {
    for (i, s) in K1207i.swing_gradients(&Config::from(*q)).iter().enumerate() {
        store_gradient(i, s, out);
    }
}

#[inline(never)]
fn structured_hessians(q: &[f64; N], out: &mut Outputs) {
    for (i, s) in K1207i.swing_hessians(&Config::from(*q)).iter().enumerate() {
        store_hessian(i, s, out);
    }
}

/// The numeric reference of the K-1207i, built once.
static REFERENCE: LazyLock<Reference<N>> =
    LazyLock::new(|| Reference::new("K1207i", K1207i::CHAIN));

#[inline(never)]
fn reference_values(q: &[f64; N], out: &mut Outputs) {
    for (i, s) in REFERENCE.swing_angles(&Config::from(*q)).iter().enumerate() {
        out.theta[i] = s.angle();
    }
}

#[inline(never)]
fn reference_gradients(q: &[f64; N], out: &mut Outputs) {
    for (i, s) in REFERENCE
        .swing_gradients(&Config::from(*q))
        .iter()
        .enumerate()
    {
        store_gradient(i, s, out);
    }
}

#[inline(never)]
fn reference_hessians(q: &[f64; N], out: &mut Outputs) {
    for (i, s) in REFERENCE
        .swing_hessians(&Config::from(*q))
        .iter()
        .enumerate()
    {
        store_hessian(i, s, out);
    }
}

#[inline(never)]
fn reference_joint2_value(q: &[f64; N], out: &mut Outputs) {
    out.theta[1] = REFERENCE.swing_angle(joint2(), &Config::from(*q)).angle();
}

#[inline(never)]
fn reference_joint2_gradient(q: &[f64; N], out: &mut Outputs) {
    store_gradient(
        1,
        &REFERENCE.swing_gradient(joint2(), &Config::from(*q)),
        out,
    );
}

#[inline(never)]
fn reference_joint2_hessian(q: &[f64; N], out: &mut Outputs) {
    store_hessian(
        1,
        &REFERENCE.swing_hessian(joint2(), &Config::from(*q)),
        out,
    );
}

/// One evaluation of `variant`: the function `bench/instructions.sh` counts the
/// instructions of (callgrind's `--toggle-collect`), so only the evaluation and one
/// indirect call are counted, not the loop around it.
#[inline(never)]
pub fn evaluate(variant: &Variant, q: &[f64; N], out: &mut Outputs) {
    (variant.run)(q, out);
}
