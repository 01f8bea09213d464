//! The source file: the constants' definitions, the runtime ([`super::runtime`]) and one
//! function per entry point of the table, each printed from its code and body.

use super::Arm;
use super::print::{Lines, binding, expr, float, segment, statements, trig};
use super::runtime::RUNTIME;
use crate::derive::{Array, Body, EntryPoint, Kind, Order, Step, TermsOut};
use crate::expr::{Code, Expr};

/// The source file of `arm`.
pub(super) fn source(arm: &Arm<'_>, banner: &str) -> String {
    let mut lines = Lines::default();
    lines.line(&format!("#include \"{}.h\"", arm.stem));
    lines.line("");
    lines.line("#include <math.h>");
    lines.line("");
    let mut text = format!("{banner}{}{RUNTIME}", lines.finish());
    let mut lines = Lines::default();
    lines.line("");
    constants(&mut lines, arm);
    for entry in &arm.derivation.entry_points {
        lines.line("");
        function(&mut lines, arm, entry);
    }
    text.push_str(&lines.finish());
    text
}

/// The structural facts, one row of the known gradient per line.
fn constants(lines: &mut Lines, arm: &Arm<'_>) {
    let (stem, n) = (arm.stem, arm.n);
    let facts = arm.derivation.facts();
    let flags = |f: &dyn Fn(usize) -> bool| {
        (0..n)
            .map(|i| if f(i) { "1" } else { "0" })
            .collect::<Vec<_>>()
            .join(", ")
    };
    let defined = flags(&|i| facts.get(i).is_some_and(|f| !f.swing_identically_zero));
    let unit = flags(&|i| facts.get(i).is_some_and(|f| f.self_slope_is_minus_one));
    lines.line(&format!(
        "const int {stem}_swing_defined[{n}] = {{{defined}}};"
    ));
    lines.line(&format!(
        "const int {stem}_unit_self_slope[{n}] = {{{unit}}};"
    ));
    lines.open(&format!(
        "const swingarm_known_entry {stem}_known_gradient[{}] = {{",
        n * n
    ));
    for (i, f) in facts.iter().enumerate() {
        let row: Vec<String> = (f.gradient_constant.iter())
            .map(|known| match known {
                Some(c) => format!("{{1, {}}}", float(*c)),
                None => "{0, 0.0}".to_string(),
            })
            .collect();
        let comma = if i + 1 == facts.len() { "" } else { "," };
        lines.line(&format!("{}{comma}", row.join(", ")));
    }
    lines.close("};");
}

/// The output parameters of a swing-angle entry point of `order` (`theta` a pointer for a
/// single joint, an array for the flat ones).
fn outputs(order: Order, n: usize, flat: bool) -> String {
    let (n1, n2, n3) = if flat {
        (n, n * n, n * n * n)
    } else {
        (1, n, n * n)
    };
    let theta = if flat {
        format!("double theta[{n1}]")
    } else {
        "double *theta".to_string()
    };
    match order {
        Order::Value => theta,
        Order::Gradient => format!("{theta}, double gradient[{n2}]"),
        Order::Hessian => format!("{theta}, double gradient[{n2}], double hessian[{n3}]"),
    }
}

/// The signature of the entry point of `kind`.
pub(super) fn prototype(arm: &Arm<'_>, kind: &Kind) -> String {
    let (stem, n) = (arm.stem, arm.n);
    let name = format!("{stem}_{}", kind.name());
    let q = format!("const double q[{n}]");
    match kind {
        Kind::Terms { .. } => format!("swingarm_terms {name}({q})"),
        Kind::Swing { order, .. } => {
            format!(
                "swingarm_swing_state {name}({q}, {})",
                outputs(*order, n, false)
            )
        }
        Kind::Flat { order } => format!(
            "void {name}({q}, {}, swingarm_swing_state states[{n}])",
            outputs(*order, n, true)
        ),
        Kind::HandPose => format!("void {name}({q}, double position[3], double rotation[9])"),
        Kind::Jacobian => format!("void {name}({q}, double jacobian[{}])", 6 * n),
    }
}

/// One entry point as a function.
fn function(lines: &mut Lines, arm: &Arm<'_>, entry: &EntryPoint) {
    lines.line(&format!("/* {}. */", entry.kind.name()));
    lines.statement(&prototype(arm, &entry.kind));
    lines.open("{");
    match (&entry.kind, &entry.body) {
        (Kind::Terms { .. }, Body::Terms(terms)) => {
            read_q(lines, &entry.code);
            statements(lines, &entry.code);
            lines.statement(&format!("return {};", terms_of(terms)));
        }
        (Kind::Swing { order, .. }, body) => swing(lines, arm, entry, *order, body),
        (Kind::Flat { order }, Body::Flat(steps)) => flat(lines, arm, entry, *order, steps),
        (Kind::HandPose, Body::Pose { position, rotation }) => {
            read_q(lines, &entry.code);
            statements(lines, &entry.code);
            store_all(lines, "position", position);
            store_all(lines, "rotation", rotation);
        }
        (Kind::Jacobian, Body::Jacobian(columns)) => {
            read_q(lines, &entry.code);
            statements(lines, &entry.code);
            let entries: Vec<Expr> = columns.iter().flatten().cloned().collect();
            store_all(lines, "jacobian", &entries);
        }
        (kind, _) => lines.line(&format!(
            "#error \"the table gives {} a body it does not have\"",
            kind.name()
        )),
    }
    lines.close("}");
}

/// `(void)q;` when the code does not read the configuration.
fn read_q(lines: &mut Lines, code: &Code) {
    if !code.reads_q() {
        lines.line("(void)q;");
    }
}

/// `array[k] = value;` for each value.
fn store_all(lines: &mut Lines, array: &str, values: &[Expr]) {
    for (k, value) in values.iter().enumerate() {
        lines.statement(&format!("{array}[{k}] = {};", expr(value)));
    }
}

/// `swingarm_terms_of(u1, u2, sqrt(‖s*‖²))`, times the terms' scale unless it is 1.
fn terms_of(terms: &TermsOut) -> String {
    let (u1, u2, norm) = (expr(&terms.u1), expr(&terms.u2), expr(&terms.norm_squared));
    if terms.scale == 1.0 {
        format!("swingarm_terms_of({u1}, {u2}, sqrt({norm}))")
    } else {
        let g = float(terms.scale);
        format!("swingarm_terms_of({u1} * {g}, {u2} * {g}, sqrt({norm}) * {g})")
    }
}

/// The outputs of a single-joint entry point set for a state with no derivatives.
fn no_derivatives(lines: &mut Lines, order: Order, n: usize, angle: &str) {
    lines.line(&format!("*theta = {angle};"));
    if order >= Order::Gradient {
        lines.line(&format!("swingarm_clear(gradient, {n});"));
    }
    if order == Order::Hessian {
        lines.line(&format!("swingarm_clear(hessian, {});", n * n));
    }
}

/// `value_joint_i` and its kin: the runtime finishes what the code computed.
fn swing(lines: &mut Lines, arm: &Arm<'_>, entry: &EntryPoint, order: Order, body: &Body) {
    let n = arm.n;
    lines.open(&format!("if (!swingarm_finite(q, {n})) {{"));
    no_derivatives(lines, order, n, "0.0");
    lines.line("return SWINGARM_INVALID;");
    lines.close("}");
    let Body::Swing {
        joint,
        terms,
        first,
        second,
    } = body
    else {
        no_derivatives(lines, order, n, "0.0");
        lines.line("return SWINGARM_AXIS_ALIGNED;");
        return;
    };
    statements(lines, &entry.code);
    let terms = terms_of(terms);
    let known = format!("&{}_known_gradient[{}]", arm.stem, n * joint);
    let list = |values: &[Expr]| values.iter().map(expr).collect::<Vec<_>>().join(", ");
    let matrix = |rows: &[Vec<Expr>]| {
        let entries: Vec<Expr> = rows.iter().flatten().cloned().collect();
        list(&entries)
    };
    match (order, first, second) {
        (Order::Value, None, None) => {
            lines.statement(&format!("return swingarm_from_terms({terms}, theta);"));
        }
        (Order::Gradient, Some([a, b]), None) => {
            lines.open("{");
            lines.statement(&format!("const double first_u1[{n}] = {{{}}};", list(a)));
            lines.statement(&format!("const double first_u2[{n}] = {{{}}};", list(b)));
            lines.statement(&format!(
                "return swingarm_from_partials({n}, {terms}, first_u1, first_u2, {known}, \
                 theta, gradient);"
            ));
            lines.close("}");
        }
        (Order::Hessian, Some([a, b]), Some([c, e])) => {
            let nn = n * n;
            lines.open("{");
            lines.statement(&format!("const double first_u1[{n}] = {{{}}};", list(a)));
            lines.statement(&format!("const double first_u2[{n}] = {{{}}};", list(b)));
            lines.statement(&format!(
                "const double second_u1[{nn}] = {{{}}};",
                matrix(c)
            ));
            lines.statement(&format!(
                "const double second_u2[{nn}] = {{{}}};",
                matrix(e)
            ));
            lines.statement(&format!(
                "return swingarm_from_second_partials({n}, {terms}, first_u1, first_u2, \
                 second_u1, second_u2, {known}, theta, gradient, hessian);"
            ));
            lines.close("}");
        }
        _ => lines.line("#error \"the table's partials do not match the order\""),
    }
}

/// The flat entry point: the invalid answer, then its steps.
fn flat(lines: &mut Lines, arm: &Arm<'_>, entry: &EntryPoint, order: Order, steps: &[Step]) {
    let n = arm.n;
    lines.open(&format!("if (!swingarm_finite(q, {n})) {{"));
    for (array, size) in arrays(order, n) {
        lines.line(&format!("swingarm_clear({array}, {size});"));
    }
    lines.line(&format!("swingarm_fill(states, {n}, SWINGARM_INVALID);"));
    lines.line("return;");
    lines.close("}");
    // Joints whose swing angle is identically zero keep this state.
    lines.line(&format!(
        "swingarm_fill(states, {n}, SWINGARM_AXIS_ALIGNED);"
    ));
    let mut printer = Steps {
        lines,
        code: &entry.code,
        n,
        classified: None,
    };
    for s in steps {
        printer.step(s);
    }
}

/// The output arrays of a flat entry point of `order`, with their sizes.
fn arrays(order: Order, n: usize) -> Vec<(&'static str, usize)> {
    let all = [("theta", n), ("gradient", n * n), ("hessian", n * n * n)];
    let count = match order {
        Order::Value => 1,
        Order::Gradient => 2,
        Order::Hessian => 3,
    };
    all.into_iter().take(count).collect()
}

/// The printer of a flat entry point's steps: the joint classified last is the one a
/// [`Step::Regular`] tests.
struct Steps<'l, 'c> {
    lines: &'l mut Lines,
    code: &'c Code,
    n: usize,
    classified: Option<usize>,
}

impl Steps<'_, '_> {
    fn array(&self, a: Array) -> (&'static str, usize) {
        match a {
            Array::Theta => ("theta", self.n),
            Array::Gradient => ("gradient", self.n * self.n),
            Array::Hessian => ("hessian", self.n * self.n * self.n),
        }
    }

    fn step(&mut self, s: &Step) {
        match s {
            Step::Code(0) => {
                trig(self.lines, self.code);
                segment(self.lines, self.code, 0);
            }
            Step::Code(k) => segment(self.lines, self.code, *k),
            Step::Let(l) => binding(self.lines, l),
            Step::Store { array, slot, value } => {
                let (a, _) = self.array(*array);
                self.lines
                    .statement(&format!("{a}[{slot}] = {};", expr(value)));
            }
            Step::Clear { array, start, len } => {
                // As the Rust runtime's `clear`: entries past the end are not touched.
                let (a, size) = self.array(*array);
                let len = (*len).min(size.saturating_sub(*start));
                if len > 0 {
                    self.lines
                        .line(&format!("swingarm_clear(&{a}[{start}], {len});"));
                }
            }
            Step::Classify {
                joint,
                u1,
                u2,
                scale_squared,
            } => {
                self.classified = Some(*joint);
                self.lines.statement(&format!(
                    "states[{joint}] = swingarm_classify({}, {}, {}, &theta[{joint}]);",
                    expr(u1),
                    expr(u2),
                    expr(scale_squared)
                ));
            }
            Step::Regular { then, otherwise } => {
                let Some(joint) = self.classified else {
                    self.lines
                        .line("#error \"the table tests a state before it classifies one\"");
                    return;
                };
                self.lines
                    .open(&format!("if (states[{joint}] == SWINGARM_REGULAR) {{"));
                then.iter().for_each(|s| self.step(s));
                if otherwise.is_empty() {
                    self.lines.close("}");
                } else {
                    self.lines.close("} else {");
                    self.lines.depth_in();
                    otherwise.iter().for_each(|s| self.step(s));
                    self.lines.close("}");
                }
            }
            Step::Scope(steps) => {
                self.lines.open("{");
                steps.iter().for_each(|s| self.step(s));
                self.lines.close("}");
            }
        }
    }
}
