//! The LaTeX form of a joint's formulas: display math the paper's way, `bmatrix`
//! gradients, long sums in `aligned` blocks.

use std::fmt::Write as _;

use super::number::Number;
use super::print;
use super::render::joints;
use super::{Form, JointFormulas, MAX_DEFINED_TERMS, Style, WIDTH};
use crate::trig::TrigPoly;

impl JointFormulas {
    /// The section in LaTeX.
    pub(super) fn latex(&self) -> String {
        let i = self.joint + 1;
        let theta = format!("\\hat{{\\theta}}_{{{i}}}");
        let mut out = format!("% Joint {i}\n");
        if self.form == Form::Zero {
            let _ = writeln!(
                out,
                "\\[\n{theta} \\equiv 0 \\quad \\text{{(Eq. 7: {})}}\n\\]",
                self.why_zero(Style::Latex)
            );
            let _ = writeln!(out, "\\[\n\\nabla{theta} \\equiv \\mathbf{{0}}\n\\]");
            return out;
        }
        if self.factor != 1.0 {
            let _ = writeln!(
                out,
                "% u_{{{i},1}} and u_{{{i},2}} divided by {}",
                Number::of(self.factor).text()
            );
        }
        let _ = writeln!(out, "\\[\n{theta} = {}\n\\]", self.swing(Style::Latex));
        match self.form {
            Form::Named => {
                let (u1, u2) = (self.u(1, Style::Latex), self.u(2, Style::Latex));
                latex_definitions(
                    &mut out,
                    &[
                        (u1.as_str(), self.u1.as_ref()),
                        (u2.as_str(), self.u2.as_ref()),
                    ],
                );
            }
            Form::Decomposed => {
                self.latex_eq4_eq5(&mut out);
                let pieces: Vec<(&str, Option<&TrigPoly>)> = self
                    .pieces()
                    .iter()
                    .map(|&(_, latex, p)| (latex, p))
                    .collect();
                latex_definitions(&mut out, &pieces);
            }
            _ => {}
        }
        self.latex_gradient(&mut out);
        out
    }

    /// Eqs. 4–5 as display math, for [`Form::Decomposed`].
    pub(super) fn latex_eq4_eq5(&self, out: &mut String) {
        let (u1, u2) = self.eq4_eq5(Style::Latex);
        let _ = writeln!(
            out,
            "\\[\n{} = {u1}, \\quad {} = {u2}\n\\]",
            self.u(1, Style::Latex),
            self.u(2, Style::Latex)
        );
    }

    /// The gradient and the reduced gradient as `bmatrix` columns.
    pub(super) fn latex_gradient(&self, out: &mut String) {
        let i = self.joint + 1;
        let theta = format!("\\hat{{\\theta}}_{{{i}}}");
        let all: Vec<String> = (0..self.gradient.len())
            .map(|j| self.entry(j, Style::Latex))
            .collect();
        let _ = writeln!(out, "\\[\n\\nabla{theta} = {}\n\\]", bmatrix(&all));
        let _ = writeln!(
            out,
            "\\[\n{{}}^{{{i}}}\\nabla{theta} = {}\n\\]",
            bmatrix(&self.reduced_entries(Style::Latex))
        );
    }
}

/// `\begin{bmatrix} a \\ b \end{bmatrix}`.
fn bmatrix(entries: &[String]) -> String {
    if entries.is_empty() {
        return "[\\,]".to_string();
    }
    format!(
        "\\begin{{bmatrix}} {} \\end{{bmatrix}}",
        entries.join(" \\\\ ")
    )
}

/// Definitions `name = poly` in an `aligned` block, long ones broken; too large ones as a
/// comment with their size.
pub(super) fn latex_definitions(out: &mut String, definitions: &[(&str, Option<&TrigPoly>)]) {
    let mut rows = Vec::new();
    for &(name, poly) in definitions {
        let Some(poly) = poly else {
            let size = super::text::expanded_size(None);
            let _ = writeln!(out, "% {name}: {size}");
            continue;
        };
        if poly.len() > MAX_DEFINED_TERMS {
            let _ = writeln!(
                out,
                "% {name}: {} terms in {}, not written out",
                poly.len(),
                joints(poly, Style::Text)
            );
            continue;
        }
        let lines = print::lines(poly, Style::Latex, WIDTH);
        rows.push(format!("{name} &= {}", lines.join(" \\\\\n  &\\quad ")));
    }
    if !rows.is_empty() {
        let _ = writeln!(
            out,
            "\\[\n\\begin{{aligned}}\n{}\n\\end{{aligned}}\n\\]",
            rows.join(" \\\\\n")
        );
    }
}
