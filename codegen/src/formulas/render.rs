//! Whole documents: a header naming the robot, then each joint's swing angle, gradient
//! and reduced gradient, in text or LaTeX.

use std::fmt::Write as _;

use super::number::Number;
use super::print::{self, fraction, grouped, joint_variable};
use super::{Entry, Form, JointFormulas, Style, selected_formulas};
use crate::derive::{Canonical, DeriveError, canonical};
use crate::model::Model;
use crate::trig::TrigPoly;

/// The formulas of `model`: a header naming the robot, then joint `joint` (zero-based)
/// or, for `None`, every joint, numbered from 1. A joint that does not exist gets a line
/// saying which do. An error where the model's numbers cannot be carried through `f64`
/// (see [`crate::derive::normalise`]): a formula never shows an infinity or NaN.
pub fn formulas(model: &Model, joint: Option<usize>, style: Style) -> Result<String, DeriveError> {
    Ok(render(&canonical(model)?, joint, style))
}

/// [`formulas`] from a canonical form already derived (as the emitter has one).
pub fn render(canonical: &Canonical, joint: Option<usize>, style: Style) -> String {
    let model = &canonical.model;
    let mut out = header(model, style);
    if let Some(line) = no_joint(model, joint, style) {
        out.push_str(&line);
        return out;
    }
    for formulas in selected_formulas(canonical, joint) {
        out.push('\n');
        out.push_str(&formulas.render(style));
    }
    out
}

/// The line saying which joints there are, when `joint` (zero-based) is not one.
pub(super) fn no_joint(model: &Model, joint: Option<usize>, style: Style) -> Option<String> {
    let j = joint.filter(|&j| j >= model.dof())?;
    Some(format!(
        "\n{}no joint {}: the joints are numbered 1 to {}\n",
        comment(style),
        j + 1,
        model.dof()
    ))
}

/// `% ` in LaTeX, nothing in text.
pub(super) fn comment(style: Style) -> &'static str {
    match style {
        Style::Text => "",
        Style::Latex => "% ",
    }
}

/// The robot's name and summary, its joints and gravity, and the conventions.
pub(super) fn header(model: &Model, style: Style) -> String {
    let c = comment(style);
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{c}{}: swing angles (Eq. 6) and their gradients (Eq. 8)",
        model.name
    );
    if let Some(summary) = &model.summary {
        let _ = writeln!(out, "{c}{summary}");
    }
    let g: Vec<String> = model.gravity_up.iter().map(|x| x.to_string()).collect();
    let joints = match model.dof() {
        1 => "1 joint q1".to_string(),
        n => format!("{n} joints q1 to q{n}"),
    };
    let _ = writeln!(
        out,
        "{c}{joints} (rad); upward gravity g = ({}) in the base frame.",
        g.join(", ")
    );
    let _ = writeln!(
        out,
        "{c}Where u_i1 and u_i2 have a common positive factor it is divided out, as noted; that changes neither the swing angle nor its gradient."
    );
    let _ = writeln!(
        out,
        "{c}Gradients hold where the swing angle is not pi (Sec. 2.1). Coefficients that are not small rationals show 6 digits."
    );
    if style == Style::Latex {
        let _ = writeln!(
            out,
            "% \\partial_{{q_j}} u stands for the partial derivative of u with respect to q_j."
        );
    }
    out
}

impl JointFormulas {
    /// The right-hand side of `θ̂_i = …`: `Atan2[…, …]`, or `0` for [`Form::Zero`].
    pub fn swing(&self, style: Style) -> String {
        let (open, close) = match style {
            Style::Text => ("Atan2[", "]"),
            Style::Latex => ("\\operatorname{Atan2}[", "]"),
        };
        match self.form {
            Form::Zero => "0".to_string(),
            Form::Expanded => format!(
                "{open}{}, {}{close}",
                grouped(self.u1.as_ref().unwrap_or(&TrigPoly::zero()), style),
                grouped(self.u2.as_ref().unwrap_or(&TrigPoly::zero()), style)
            ),
            Form::Named | Form::Decomposed => {
                format!("{open}{}, {}{close}", self.u(1, style), self.u(2, style))
            }
        }
    }

    /// The right-hand side of `∂θ̂_i/∂q_{j+1} = …` (`j` zero-based); `0` beyond the arm.
    pub fn entry(&self, j: usize, style: Style) -> String {
        let Some(entry) = self.gradient.get(j) else {
            return "0".to_string();
        };
        match entry {
            Entry::Constant(c) => number(*c, style),
            Entry::Ratio {
                numerator,
                denominator,
            } => match denominator.is_constant() {
                Some(d) => print::poly(&numerator.scale(1.0 / d), style),
                None => fraction(numerator, denominator, style),
            },
            Entry::Quotient {
                u1_constant,
                u2_constant,
            } => self.quotient(j, *u1_constant, *u2_constant, style),
        }
    }

    /// The reduced gradient `ⁱ∇θ̂_i` entry by entry, each as [`JointFormulas::entry`].
    pub fn reduced_entries(&self, style: Style) -> Vec<String> {
        self.reduced_gradient()
            .map(|(j, _)| self.entry(j, style))
            .collect()
    }

    /// The joint's section of the document.
    pub fn render(&self, style: Style) -> String {
        match style {
            Style::Text => self.text(),
            Style::Latex => self.latex(),
        }
    }

    /// `u1` / `u2` in text, `u_{i,1}` / `u_{i,2}` in LaTeX.
    pub(super) fn u(&self, which: usize, style: Style) -> String {
        match style {
            Style::Text => format!("u{which}"),
            Style::Latex => format!("u_{{{},{which}}}", self.joint + 1),
        }
    }

    /// Eq. 8 in terms of the named `u1`, `u2`, products with a zero derivative left out.
    pub(super) fn quotient(
        &self,
        j: usize,
        u1_constant: bool,
        u2_constant: bool,
        style: Style,
    ) -> String {
        let (u1, u2) = (self.u(1, style), self.u(2, style));
        let q = joint_variable(j, style);
        let (first, second, over) = match style {
            Style::Text => (
                format!("∂{u1}/∂{q}·{u2}"),
                format!("∂{u2}/∂{q}·{u1}"),
                format!("{u1}² + {u2}²"),
            ),
            Style::Latex => (
                format!("\\partial_{{{q}}} {u1}\\, {u2}"),
                format!("\\partial_{{{q}}} {u2}\\, {u1}"),
                format!("{u1}^2 + {u2}^2"),
            ),
        };
        let top = match (u1_constant, u2_constant) {
            (false, false) => format!("{first} - {second}"),
            (false, true) => first,
            (true, _) => format!("-{second}"),
        };
        match style {
            Style::Text if u1_constant || u2_constant => format!("{top} / ({over})"),
            Style::Text => format!("({top}) / ({over})"),
            Style::Latex => format!("\\frac{{{top}}}{{{over}}}"),
        }
    }

    /// Why Eq. 7 holds everywhere (LaTeX: for `\text{…}`, symbols in `$…$`).
    pub(super) fn why_zero(&self, style: Style) -> String {
        let k = self.joint;
        let (s, g, z) = match style {
            Style::Text => (format!("s*_{k}"), "g".to_string(), format!("z_{k}")),
            Style::Latex => (
                format!("$\\vec{{s}}^*_{{{k}}}$"),
                "$\\vec{g}$".to_string(),
                format!("$\\hat{{z}}_{{{k}}}$"),
            ),
        };
        if let Some(bound) = self.facts.within_precision {
            return format!(
                "degenerate to within the description's precision: {s} or {g} is parallel \
                 to {z} up to the rounding of its quarter turns (conditioning {:.1e}, below \
                 the bound {bound:.1e})",
                self.facts.conditioning
            );
        }
        match (self.facts.s_star_along_axis, self.facts.gravity_along_axis) {
            _ if self.facts.s_star_zero => format!("{s} = 0 everywhere"),
            (true, true) => format!("{s} and {g} are parallel to {z} everywhere"),
            (true, false) => format!("{s} is parallel to {z} everywhere"),
            (false, true) => format!("{g} is parallel to {z} everywhere"),
            (false, false) => format!("u_{0},1 and u_{0},2 vanish everywhere", k + 1),
        }
    }

    /// The pieces Eqs. 4–5 combine, for [`Form::Decomposed`]: `(text name, LaTeX name,
    /// polynomial)`.
    pub(super) fn pieces(&self) -> [(&'static str, &'static str, Option<&TrigPoly>); 4] {
        [
            ("g_x", "g_x", self.gravity[0].as_ref()),
            ("g_y", "g_y", self.gravity[1].as_ref()),
            ("s*_x", "s^*_x", self.s_star[0].as_ref()),
            ("s*_y", "s^*_y", self.s_star[1].as_ref()),
        ]
    }

    /// `u1 = g_x·s*_y - g_y·s*_x` and `u2 = -(g_x·s*_x + g_y·s*_y)` (Eqs. 4–5) with
    /// products of an identically zero component left out.
    pub(super) fn eq4_eq5(&self, style: Style) -> (String, String) {
        let [gx, gy, sx, sy] = self.pieces().map(|(text, latex, p)| {
            let name = match style {
                Style::Text => text,
                Style::Latex => latex,
            };
            // A piece too large to expand is not zero: it has that many terms.
            (name, p.is_some_and(TrigPoly::is_zero))
        });
        let times = if style == Style::Text { "·" } else { " " };
        let product = |a: (&str, bool), b: (&str, bool)| {
            (!a.1 && !b.1).then(|| format!("{}{times}{}", a.0, b.0))
        };
        let u1 = match (product(gx, sy), product(gy, sx)) {
            (Some(a), Some(b)) => format!("{a} - {b}"),
            (Some(a), None) => a,
            (None, Some(b)) => format!("-{b}"),
            (None, None) => "0".to_string(),
        };
        let u2 = match (product(gx, sx), product(gy, sy)) {
            (Some(a), Some(b)) => format!("-({a} + {b})"),
            (Some(a), None) | (None, Some(a)) => format!("-{a}"),
            (None, None) => "0".to_string(),
        };
        (u1, u2)
    }
}

/// A constant as printed.
pub(super) fn number(c: f64, style: Style) -> String {
    match style {
        Style::Text => Number::of(c).text(),
        Style::Latex => Number::of(c).latex(),
    }
}

/// The joints a polynomial depends on: `q2, q3, q4`.
pub(super) fn joints(poly: &TrigPoly, style: Style) -> String {
    let names: Vec<String> = poly
        .joints()
        .into_iter()
        .map(|j| joint_variable(j, style))
        .collect();
    if names.is_empty() {
        "no joint".to_string()
    } else {
        names.join(", ")
    }
}
