//! The source file: the constants' definitions, the runtime ([`super::runtime`]) and one
//! function per entry point of the table, each printed from its code and body.

use super::Arm;
use super::print::{Lines, binding, expr, float, segment, statements, trig};
use super::runtime::RUNTIME;
use super::trig::TRIG;
use crate::derive::{Angle, Array, Body, EntryPoint, Kind, Order, Step, TermsOut};
use crate::expr::{Code, Expr};

/// The source file of `arm`.
pub(super) fn source(arm: &Arm<'_>, banner: &str) -> String {
    let mut lines = Lines::default();
    lines.line(&format!("#include \"{}.h\"", arm.stem));
    lines.line("");
    lines.line("#include <math.h>");
    lines.line("#include <stdint.h>");
    lines.line("#include <string.h>");
    lines.line("");
    let runtime =
        format!("#ifndef SWINGARM_RUNTIME\n#define SWINGARM_RUNTIME\n{RUNTIME}{TRIG}#endif\n");
    let mut text = format!("{banner}{}{runtime}", lines.finish());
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
    let defined = flags(&|i| facts.get(i).is_some_and(|f| !f.is_degenerate()));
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

/// The output parameters of a swing-angle entry point of `order`: every joint's arrays,
/// or one joint's (`theta[1]`, `gradient[n]`, `hessian[n n]`).
fn outputs(order: Order, n: usize, flat: bool) -> String {
    let (n1, n2, n3) = if flat {
        (n, n * n, n * n * n)
    } else {
        (1, n, n * n)
    };
    let theta = format!("double theta[{n1}]");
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
        (Kind::Swing { order, .. }, Body::Flat(steps)) => {
            flat(lines, arm, entry, *order, steps, true);
        }
        (Kind::Flat { order }, Body::Flat(steps)) => {
            flat(lines, arm, entry, *order, steps, false);
        }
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

/// A flat entry point, of every joint or of one (`single`): the invalid answer, then its
/// steps; a single joint's state is `states[0]` of a local array, returned.
fn flat(
    lines: &mut Lines,
    arm: &Arm<'_>,
    entry: &EntryPoint,
    order: Order,
    steps: &[Step],
    single: bool,
) {
    let n = arm.n;
    let joints = if single { 1 } else { n };
    lines.open(&format!("if (!swingarm_finite(q, {n})) {{"));
    for (array, size) in arrays(order, n, single) {
        lines.line(&format!("swingarm_clear({array}, {size});"));
    }
    if single {
        lines.line("return SWINGARM_INVALID;");
    } else {
        lines.line(&format!("swingarm_fill(states, {n}, SWINGARM_INVALID);"));
        lines.line("return;");
    }
    lines.close("}");
    // Joints whose swing angle is identically zero keep this state.
    if single {
        lines.line("swingarm_swing_state states[1];");
    }
    lines.line(&format!(
        "swingarm_fill(states, {joints}, SWINGARM_AXIS_ALIGNED);"
    ));
    let mut printer = Steps {
        lines,
        code: &entry.code,
        n,
        single,
        classified: None,
    };
    for s in steps {
        printer.step(s);
    }
    if single {
        lines.line("return states[0];");
    }
}

/// The output arrays of a flat entry point of `order` (of one joint when `single`), with
/// their sizes.
fn arrays(order: Order, n: usize, single: bool) -> Vec<(&'static str, usize)> {
    let all = if single {
        [("theta", 1), ("gradient", n), ("hessian", n * n)]
    } else {
        [("theta", n), ("gradient", n * n), ("hessian", n * n * n)]
    };
    let count = match order {
        Order::Value => 1,
        Order::Gradient => 2,
        Order::Hessian => 3,
    };
    all.into_iter().take(count).collect()
}

/// The printer of a flat entry point's steps: the joint classified last is the one a
/// [`Step::Regular`] tests; a single joint's entries are at 0 of `theta` and `states`.
struct Steps<'l, 'c> {
    lines: &'l mut Lines,
    code: &'c Code,
    n: usize,
    single: bool,
    classified: Option<usize>,
}

impl Steps<'_, '_> {
    fn array(&self, a: Array) -> (&'static str, usize) {
        let n = self.n;
        let sizes = if self.single {
            [1, n, n * n]
        } else {
            [n, n * n, n * n * n]
        };
        match a {
            Array::Theta => ("theta", sizes[0]),
            Array::Gradient => ("gradient", sizes[1]),
            Array::Hessian => ("hessian", sizes[2]),
        }
    }

    /// The index of `joint`'s entry of `theta` and `states`.
    fn index(&self, joint: usize) -> usize {
        if self.single { 0 } else { joint }
    }

    /// The arctangents of `angles`, batched as the Rust's `atan2_all` where there are
    /// several, each finished by its joint's state.
    fn angles(&mut self, angles: &[Angle]) {
        if let [a] = angles {
            let i = self.index(a.joint);
            self.lines.statement(&format!(
                "theta[{i}] = swingarm_angle(states[{i}], swingarm_atan2({}, {}));",
                expr(&a.u1),
                expr(&a.u2)
            ));
            return;
        }
        let list = |part: fn(&Angle) -> &Expr| {
            let items: Vec<String> = angles.iter().map(|a| expr(part(a))).collect();
            items.join(", ")
        };
        let k = angles.len();
        self.lines.open("{");
        self.lines
            .statement(&format!("const double u1s[{k}] = {{{}}};", list(|a| &a.u1)));
        self.lines
            .statement(&format!("const double u2s[{k}] = {{{}}};", list(|a| &a.u2)));
        self.lines.line(&format!("double angles[{k}];"));
        self.lines
            .line(&format!("swingarm_atan2_all(u1s, u2s, {k}, angles);"));
        for (slot, a) in angles.iter().enumerate() {
            let i = self.index(a.joint);
            self.lines.statement(&format!(
                "theta[{i}] = swingarm_angle(states[{i}], angles[{slot}]);"
            ));
        }
        self.lines.close("}");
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
                let i = self.index(*joint);
                self.classified = Some(i);
                self.lines.statement(&format!(
                    "states[{i}] = swingarm_state_of({}, {}, {});",
                    expr(u1),
                    expr(u2),
                    expr(scale_squared)
                ));
            }
            Step::Angles(angles) => self.angles(angles),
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
