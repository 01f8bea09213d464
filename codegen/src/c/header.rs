//! The header: include guard, `extern "C"` for C++, the shared types, the arm's
//! constants (its number of joints, name and structural facts) and one documented
//! prototype per entry point of the table.

use super::print::Lines;
use super::runtime::TYPES;
use super::{Arm, source};
use crate::derive::{Body, Kind, Order, Step};

/// The header of `arm`.
pub(super) fn header(arm: &Arm<'_>, banner: &str, source: &str) -> String {
    let guard = format!("SWINGARM_{}_H", arm.macro_prefix());
    let model = arm.derivation.model();
    let mut lines = Lines::default();
    lines.comment(&format!(
        "Kinematics of `{}`, compiled from `{source}`: its swing angles (Eq. 6) with \
         their gradients (Eq. 8) and Hessians, hand pose and Jacobian, in C99 that needs \
         the standard <math.h>, <stdint.h> and <string.h> only, allocates nothing and keeps no mutable state. Arrays are \
         row-major; joints are numbered from 1 in names and from 0 in indices.",
        model.name
    ));
    lines.line(&format!("#ifndef {guard}"));
    lines.line(&format!("#define {guard}"));
    lines.line("");
    lines.line("#ifdef __cplusplus");
    lines.line("extern \"C\" {");
    lines.line("#endif");
    lines.line("");
    let mut text = lines.finish();
    text.push_str(TYPES);
    let mut lines = Lines::default();
    lines.line("");
    constants(&mut lines, arm);
    for entry in &arm.derivation.entry_points {
        lines.line("");
        lines.comment(&describe(&entry.kind, &entry.body, arm.n));
        lines.statement(&format!("{};", source::prototype(arm, &entry.kind)));
    }
    lines.line("");
    lines.line("#ifdef __cplusplus");
    lines.line("}");
    lines.line("#endif");
    lines.line("");
    lines.line(&format!("#endif /* {guard} */"));
    format!("{banner}{text}{}", lines.finish())
}

/// The number of joints, the name and the structural facts.
fn constants(lines: &mut Lines, arm: &Arm<'_>) {
    let (upper, stem, n) = (arm.macro_prefix(), arm.stem, arm.n);
    let name = &arm.derivation.model().name;
    lines.line(&format!(
        "/* The number of joints. */\n#define {upper}_DOF {n}"
    ));
    lines.line(&format!(
        "/* The arm's name, as described. */\n#define {upper}_NAME \"{name}\""
    ));
    lines.line("");
    lines.comment(
        "Joints whose swing angle is not identically zero (1); 0 where Eq. 7 holds at \
         every configuration.",
    );
    lines.line(&format!("extern const int {stem}_swing_defined[{n}];"));
    lines.comment(
        "Joints i where entry i of the gradient of their swing angle is identically -1 \
         (Sec. 3.2), so row and column i of its Hessian vanish and are never computed.",
    );
    lines.line(&format!("extern const int {stem}_unit_self_slope[{n}];"));
    lines.comment(&format!(
        "Entry [{n}i+j] is known where the compiler proved the partial of joint \
         (i+1)'s swing angle by q_(j+1) constant, with that value; those partials are \
         never computed."
    ));
    lines.line(&format!(
        "extern const swingarm_known_entry {stem}_known_gradient[{}];",
        n * n
    ));
}

/// What an entry point computes, for its comment.
fn describe(kind: &Kind, body: &Body, n: usize) -> String {
    let (nn, layout) = (
        n * n,
        "Returns the state; where it is not regular the derivatives are 0 (undefined there) and the angle 0 (Eq. 7) or pi; a configuration that is not finite writes 0 everywhere and returns SWINGARM_INVALID.",
    );
    match kind {
        Kind::Terms { joint } => format!(
            "Joint {}'s terms of Eq. 6: u_i1, u_i2 and ||s*|| ||g|| (NaN for a \
             configuration that is not finite).",
            joint + 1
        ),
        Kind::Swing { joint, order } => {
            let zero = if !matches!(body, Body::Flat(steps) if steps.iter().any(Step::classifies)) {
                " Identically zero (Eq. 7): SWINGARM_AXIS_ALIGNED for every finite configuration."
            } else {
                ""
            };
            let outputs = match order {
                Order::Value => "into theta[0]".to_string(),
                Order::Gradient => {
                    "into theta[0], and gradient[j], its partial by q_(j+1)".to_string()
                }
                Order::Hessian => format!(
                    "into theta[0], gradient[j], its partial by q_(j+1), and \
                     hessian[{n}j+k], by q_(j+1) and q_(k+1) (both triangles)"
                ),
            };
            format!(
                "Joint {}'s swing angle ({}) {outputs}.{zero} {layout}",
                joint + 1,
                order.describe(),
            )
        }
        Kind::Flat { order } => format!(
            "Every joint's swing angle ({}) written into flat arrays, sharing all work: \
             theta[i] is joint (i+1)'s, gradient[{n}i+j] its partial by q_(j+1), \
             hessian[{nn}i+{n}j+k] by q_(j+1) and q_(k+1) (both triangles); every \
             entry is written once, and states[i] says which case joint i+1 is. {layout}",
            order.describe()
        ),
        Kind::HandPose => "The hand pose (Eq. 16): position[3] the origin of the last frame \
                           in the base frame, rotation[9] its axes, row-major."
            .to_string(),
        Kind::Jacobian => format!(
            "The geometric Jacobian (Eq. 17), column by column: jacobian[6j+r] is row r \
             (linear x, y, z, then angular x, y, z) of joint (j+1)'s column, {} entries.",
            6 * n
        ),
    }
}
