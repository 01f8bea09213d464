//! The text form of a joint's formulas: Unicode symbols, long sums broken into lines.

use std::fmt::Write as _;

use super::number::Number;
use super::print;
use super::render::{joints, number};
use super::{Entry, Form, JointFormulas, MAX_DEFINED_TERMS, Style, WIDTH};
use crate::trig::TrigPoly;

impl JointFormulas {
    /// The section in text.
    pub(super) fn text(&self) -> String {
        let i = self.joint + 1;
        let mut out = format!("Joint {i}\n");
        if self.form == Form::Zero {
            let _ = writeln!(out, "  θ̂_{i} ≡ 0 (Eq. 7: {})", self.why_zero(Style::Text));
            let _ = writeln!(out, "  ∇θ̂_{i} ≡ 0 (θ̂_{i} is constant)");
            return out;
        }
        let _ = writeln!(out, "  θ̂_{i} = {}", self.swing(Style::Text));
        match self.form {
            Form::Expanded if self.factor != 1.0 => {
                let _ = writeln!(
                    out,
                    "    (u_{i},1 and u_{i},2 divided by {})",
                    Number::of(self.factor).text()
                );
            }
            Form::Named => {
                let scaled = if self.factor == 1.0 {
                    String::new()
                } else {
                    format!(", divided by {}", Number::of(self.factor).text())
                };
                text_definition(
                    &mut out,
                    &format!("u1 = u_{i},1{scaled} ="),
                    self.u1.as_ref(),
                );
                text_definition(
                    &mut out,
                    &format!("u2 = u_{i},2{scaled} ="),
                    self.u2.as_ref(),
                );
            }
            Form::Decomposed => self.text_decomposition(&mut out),
            _ => {}
        }
        self.text_gradient(&mut out);
        out
    }

    /// The gradient entry by entry and the reduced gradient, in text.
    pub(super) fn text_gradient(&self, out: &mut String) {
        let i = self.joint + 1;
        let _ = writeln!(out, "  ∇θ̂_{i}:");
        for j in 0..self.gradient.len() {
            let _ = writeln!(
                out,
                "    ∂θ̂_{i}/∂q{} = {}",
                j + 1,
                self.entry(j, Style::Text)
            );
        }
        let reduced: Vec<String> = self
            .reduced_gradient()
            .map(|(j, entry)| match entry {
                Entry::Constant(c) => number(*c, Style::Text),
                _ => format!("∂θ̂_{i}/∂q{}", j + 1),
            })
            .collect();
        let _ = writeln!(
            out,
            "  {}∇θ̂_{i} = [{}]  (∇θ̂_{i} without entry {i})",
            superscript(i),
            reduced.join(", ")
        );
    }

    /// Eqs. 4–5 and the components of `g` and `s*`, in text.
    fn text_decomposition(&self, out: &mut String) {
        let i = self.joint + 1;
        let (u1, u2) = self.eq4_eq5(Style::Text);
        let _ = writeln!(
            out,
            "    u1 = u_{i},1 = {u1}  (Eq. 4; {})",
            expanded_size(self.u1.as_ref())
        );
        let _ = writeln!(
            out,
            "    u2 = u_{i},2 = {u2}  (Eq. 5; {})",
            expanded_size(self.u2.as_ref())
        );
        let _ = writeln!(
            out,
            "    g, the upward gravity vector in frame {}:",
            self.joint
        );
        let [gx, gy, sx, sy] = self.pieces();
        for (name, _, piece) in [gx, gy] {
            text_definition(out, &format!("  {name} ="), piece);
        }
        let _ = writeln!(
            out,
            "    s* = s*_{}, the first moment of {} about the origin of frame {} (Eq. 3):",
            self.joint,
            links(i, self.gradient.len()),
            self.joint
        );
        for (name, _, piece) in [sx, sy] {
            text_definition(out, &format!("  {name} ="), piece);
        }
    }
}

/// `links 4 to 7`, `links 6 and 7`, `link 7`.
pub(super) fn links(first: usize, last: usize) -> String {
    match last.saturating_sub(first) {
        0 => format!("link {first}"),
        1 => format!("links {first} and {last}"),
        _ => format!("links {first} to {last}"),
    }
}

/// `    {lead} poly`, broken into lines, or a note of its size when it is too large.
pub(super) fn text_definition(out: &mut String, lead: &str, poly: Option<&TrigPoly>) {
    let name = lead.trim_end_matches(" =");
    let Some(poly) = poly else {
        let _ = writeln!(out, "    {name}: {}", expanded_size(None));
        return;
    };
    if poly.len() > MAX_DEFINED_TERMS {
        let _ = writeln!(
            out,
            "    {name}: {} terms in {}, not written out",
            poly.len(),
            joints(poly, Style::Text)
        );
        return;
    }
    written_lines(out, lead, &print::lines(poly, Style::Text, WIDTH));
}

/// `    {lead} first line`, the others under it.
pub(super) fn written_lines(out: &mut String, lead: &str, lines: &[String]) {
    let indent = " ".repeat(lead.chars().count() + 5);
    for (index, line) in lines.iter().enumerate() {
        if index == 0 {
            let _ = writeln!(out, "    {lead} {line}");
        } else {
            let _ = writeln!(out, "{indent}{line}");
        }
    }
}

/// `378 terms expanded`, or `more than 4096 terms, not expanded` for a polynomial the
/// canonical form does not expand.
pub(super) fn expanded_size(poly: Option<&TrigPoly>) -> String {
    match poly {
        Some(p) => format!("{} terms expanded", p.len()),
        None => format!(
            "more than {} terms, not expanded",
            crate::trig::MAX_EXPANDED_TERMS
        ),
    }
}

/// `i` in superscript digits (`¹`, `¹²`), for `ⁱ∇θ̂_i`.
fn superscript(i: usize) -> String {
    const DIGITS: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    i.to_string()
        .bytes()
        .map(|b| DIGITS[usize::from(b - b'0') % 10])
        .collect()
}
