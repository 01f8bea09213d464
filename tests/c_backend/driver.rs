//! The driver linked against one arm's generated C, and what the generated Rust answers
//! for the same input, in the same words: configurations come in as the bit patterns of
//! their `f64`s (16 hex digits), answers go out the same way, so nothing is lost to
//! printing. Each output array is filled with [`SENTINEL`] first, so an entry the code
//! does not write shows as such.

use swingarm::{Config, Joint, Kinematics, SwingAngles, SwingState};

/// What an output array holds before an entry point writes it.
pub const SENTINEL: f64 = -7777.25;

/// One word of the output: a swing state (its enum value) or a number.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Word {
    /// `swingarm_swing_state`, `SwingState` in the order both declare them.
    State(u8),
    /// A number.
    Number(f64),
}

/// The driver's C source for the arm `stem` of `n` joints.
pub fn source(stem: &str, n: usize) -> String {
    let mut calls = String::new();
    for j in 1..=n {
        calls.push_str(&format!(
            "        {{ swingarm_terms t = {stem}_terms_joint_{j}(q); num(t.u1); num(t.u2); num(t.scale); }}\n"
        ));
    }
    for j in 1..=n {
        calls.push_str(&format!(
            "        fill(theta, 1); state({stem}_value_joint_{j}_into(q, theta)); nums(theta, 1);\n\
             \x20       fill(theta, 1); fill(grad, N); state({stem}_gradient_joint_{j}_into(q, theta, grad)); nums(theta, 1); nums(grad, N);\n\
             \x20       fill(theta, 1); fill(grad, N); fill(hess, N * N); state({stem}_hessian_joint_{j}_into(q, theta, grad, hess)); nums(theta, 1); nums(grad, N); nums(hess, N * N);\n"
        ));
    }
    format!(
        r#"/* The test driver of {stem}: configurations in, every entry point's answers out. */
#include "{stem}.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define N {n}

static double sentinel(void)
{{
    return {SENTINEL:?};
}}

static void fill(double *values, int len)
{{
    int k;
    for (k = 0; k < len; ++k) {{
        values[k] = sentinel();
    }}
}}

static void num(double x)
{{
    uint64_t bits;
    memcpy(&bits, &x, sizeof bits);
    printf("%016llx ", (unsigned long long)bits);
}}

static void nums(const double *values, int len)
{{
    int k;
    for (k = 0; k < len; ++k) {{
        num(values[k]);
    }}
}}

static void state(swingarm_swing_state s)
{{
    printf("s%d ", (int)s);
}}

static void states_of(const swingarm_swing_state *s)
{{
    int k;
    for (k = 0; k < N; ++k) {{
        state(s[k]);
    }}
}}

int main(void)
{{
    char word[32];
    double q[N];
    double theta[N];
    double grad[N * N];
    double hess[N * N * N];
    double position[3];
    double rotation[9];
    double jacobian[6 * N];
    swingarm_swing_state s[N];
    for (;;) {{
        int k;
        for (k = 0; k < N; ++k) {{
            uint64_t bits;
            if (scanf("%31s", word) != 1) {{
                return 0;
            }}
            bits = (uint64_t)strtoull(word, NULL, 16);
            memcpy(&q[k], &bits, sizeof bits);
        }}
{calls}        fill(theta, N); {stem}_values_into(q, theta, s); states_of(s); nums(theta, N);
        fill(theta, N); fill(grad, N * N); {stem}_gradients_into(q, theta, grad, s); states_of(s); nums(theta, N); nums(grad, N * N);
        fill(theta, N); fill(grad, N * N); fill(hess, N * N * N); {stem}_hessians_into(q, theta, grad, hess, s); states_of(s); nums(theta, N); nums(grad, N * N); nums(hess, N * N * N);
        {stem}_hand_pose_of(q, position, rotation); nums(position, 3); nums(rotation, 9);
        {stem}_jacobian_of(q, jacobian); nums(jacobian, 6 * N);
        printf("\n");
    }}
}}
"#
    )
}

/// A configuration as the driver reads it.
pub fn input<const N: usize>(q: &[f64; N]) -> String {
    let words: Vec<String> = q.iter().map(|x| format!("{:016x}", x.to_bits())).collect();
    words.join(" ") + "\n"
}

/// One line of the driver's output.
pub fn parse(line: &str) -> Result<Vec<Word>, String> {
    line.split_whitespace()
        .map(|word| match word.strip_prefix('s') {
            Some(state) => state
                .parse()
                .map(Word::State)
                .map_err(|e| format!("{word}: {e}")),
            None => u64::from_str_radix(word, 16)
                .map(|bits| Word::Number(f64::from_bits(bits)))
                .map_err(|e| format!("{word}: {e}")),
        })
        .collect()
}

/// The enum value of a state, as both languages declare them.
fn state(s: SwingState) -> Word {
    Word::State(match s {
        SwingState::Regular => 0,
        SwingState::AxisAligned => 1,
        SwingState::Inverted => 2,
        SwingState::Invalid => 3,
    })
}

/// The flat entry points of a generated Rust arm, which are inherent functions.
pub trait Flat<const N: usize>: SwingAngles<N> + Kinematics<N> {
    /// `values_into`.
    fn values(q: &[f64; N], theta: &mut [f64; N]) -> [SwingState; N];
    /// `gradients_into`.
    fn gradients(q: &[f64; N], theta: &mut [f64; N], gradient: &mut [f64]) -> [SwingState; N];
    /// `hessians_into`.
    fn hessians(
        q: &[f64; N],
        theta: &mut [f64; N],
        gradient: &mut [f64],
        hessian: &mut [f64],
    ) -> [SwingState; N];
}

/// `Flat` for a generated type, whose arrays are `[f64; N²]` and `[f64; N³]`.
#[macro_export]
macro_rules! flat {
    ($arm:ty, $n:literal) => {
        impl driver::Flat<$n> for $arm {
            fn values(q: &[f64; $n], theta: &mut [f64; $n]) -> [swingarm::SwingState; $n] {
                <$arm>::values_into(q, theta)
            }
            fn gradients(
                q: &[f64; $n],
                theta: &mut [f64; $n],
                gradient: &mut [f64],
            ) -> [swingarm::SwingState; $n] {
                let mut g = [0.0; $n * $n];
                g.copy_from_slice(gradient);
                let states = <$arm>::gradients_into(q, theta, &mut g);
                gradient.copy_from_slice(&g);
                states
            }
            fn hessians(
                q: &[f64; $n],
                theta: &mut [f64; $n],
                gradient: &mut [f64],
                hessian: &mut [f64],
            ) -> [swingarm::SwingState; $n] {
                let (mut g, mut h) = ([0.0; $n * $n], [0.0; $n * $n * $n]);
                g.copy_from_slice(gradient);
                h.copy_from_slice(hessian);
                let states = <$arm>::hessians_into(q, theta, &mut g, &mut h);
                gradient.copy_from_slice(&g);
                hessian.copy_from_slice(&h);
                states
            }
        }
    };
}

/// What the generated Rust answers for `q`, in the driver's words. A single-joint
/// entry point's `Swing` is laid out as the C one writes it: the angle (0 where there is
/// none: `Invalid`), the gradient and the Hessian row-major, zeros where undefined.
pub fn expected<A: Flat<N>, const N: usize>(arm: &A, q: &[f64; N]) -> Vec<Word> {
    let mut out = Vec::new();
    let num = |out: &mut Vec<Word>, values: &[f64]| {
        out.extend(values.iter().map(|&x| Word::Number(x)));
    };
    let config = Config::<N>::from(*q);
    for joint in Joint::<N>::all() {
        let t = arm.swing_terms(joint, &config);
        num(&mut out, &[t.u1, t.u2, t.scale]);
    }
    let angle = |s: SwingState, a: f64| if s == SwingState::Invalid { 0.0 } else { a };
    for joint in Joint::<N>::all() {
        let v = arm.swing_angle(joint, &config);
        out.push(state(v.state()));
        num(&mut out, &[angle(v.state(), v.angle())]);
        let g = arm.swing_gradient(joint, &config);
        out.push(state(g.state()));
        num(&mut out, &[angle(g.state(), g.angle())]);
        match g.gradient() {
            Some(gradient) => num(&mut out, gradient.as_slice()),
            None => num(&mut out, &[0.0; N]),
        }
        let h = arm.swing_hessian(joint, &config);
        out.push(state(h.state()));
        num(&mut out, &[angle(h.state(), h.angle())]);
        match (h.gradient(), h.hessian()) {
            (Some(gradient), Some(hessian)) => {
                num(&mut out, gradient.as_slice());
                // Row-major; the Hessian is symmetric, so nalgebra's column-major is the same.
                num(&mut out, hessian.transpose().as_slice());
            }
            _ => {
                num(&mut out, &[0.0; N]);
                num(&mut out, &vec![0.0; N * N]);
            }
        }
    }
    let mut theta = [SENTINEL; N];
    let states = A::values(q, &mut theta);
    out.extend(states.map(state));
    num(&mut out, &theta);
    let (mut theta, mut gradient) = ([SENTINEL; N], vec![SENTINEL; N * N]);
    let states = A::gradients(q, &mut theta, &mut gradient);
    out.extend(states.map(state));
    num(&mut out, &theta);
    num(&mut out, &gradient);
    let (mut theta, mut gradient, mut hessian) = (
        [SENTINEL; N],
        vec![SENTINEL; N * N],
        vec![SENTINEL; N * N * N],
    );
    let states = A::hessians(q, &mut theta, &mut gradient, &mut hessian);
    out.extend(states.map(state));
    num(&mut out, &theta);
    num(&mut out, &gradient);
    num(&mut out, &hessian);
    let pose = arm.hand_pose(&config);
    num(&mut out, pose.position.as_slice());
    num(&mut out, pose.rotation.transpose().as_slice());
    num(&mut out, arm.jacobian(&config).as_slice());
    out
}
