//! The formulas of an arm with run-time parameters, in text or LaTeX: the parameters as
//! symbols where they enter `s*` and `u` (`m_p·c_p,x·(…)`), their names and defaults in
//! the header, Eq. 8 in terms of `u1`, `u2`, and the facts of the defaults that other
//! values break written as run-time states, with the symbols that must vanish for each.

use std::fmt::Write as _;

use super::latex::latex_definitions;
use super::render::{comment, header, joints, no_joint, number};
use super::symbols::{JointSymbols, Linear, RuntimeState, Symbol, Symbolic, symbolic};
use super::text::{links, text_definition, written_lines};
use super::{Form, JointFormulas, MAX_DEFINED_TERMS, Style, WIDTH, print};
use crate::derive::DeriveError;
use crate::model::{Body, Model};
use crate::trig::TrigPoly;

/// The formulas of `model` as [`super::formulas`] prints them, but with its run-time
/// parameters as symbols where it declares any (then joint `joint`, zero-based, or every
/// joint for `None`); an arm without parameters prints as [`super::formulas`] does.
pub fn parameterised(
    model: &Model,
    joint: Option<usize>,
    style: Style,
) -> Result<String, DeriveError> {
    match symbolic(model)? {
        None => super::formulas(model, joint, style),
        Some(symbolic) => Ok(document(model, &symbolic, joint, style)),
    }
}

/// The whole document: the header, the parameters, then each joint.
fn document(model: &Model, symbolic: &Symbolic, joint: Option<usize>, style: Style) -> String {
    let mut out = header(model, style);
    out.push_str(&parameters(model, style));
    if let Some(line) = no_joint(model, joint, style) {
        out.push_str(&line);
        return out;
    }
    for (i, symbols) in symbolic.joints.iter().enumerate() {
        if joint.is_none_or(|j| j == i) {
            out.push('\n');
            out.push_str(&Section::new(model, i, symbols).render(style));
        }
    }
    out
}

/// The symbol of one scalar parameter: `m_p` for a mass, `c_p,x` for a coordinate.
fn scalar_symbol(scalar: crate::model::Scalar) -> Symbol {
    Symbol {
        body: scalar.body,
        mass: scalar.axis.is_none(),
        axis: scalar.axis,
    }
}

/// The header's lines on the parameters: each symbol with its name and default.
fn parameters(model: &Model, style: Style) -> String {
    let c = comment(style);
    let mut out = format!(
        "{c}Run-time parameters, the fields of the generated {}Params, written as symbols (defaults from the description):\n",
        model.name
    );
    for scalar in model.parameters.scalars() {
        let unit = if scalar.axis.is_none() { "kg" } else { "m" };
        let frame = match (scalar.axis, scalar.body) {
            (None, _) => String::new(),
            (Some(_), Body::Payload) => format!(", in frame {}", model.dof()),
            (Some(_), Body::Link(k)) => format!(", in frame {}", k + 1),
        };
        let _ = writeln!(
            out,
            "{c}  {} = {} (default {} {unit}{frame})",
            scalar_symbol(scalar).written(style),
            scalar.name(),
            model.default_of(scalar)
        );
    }
    let _ = writeln!(
        out,
        "{c}s*, u_i1 and u_i2 are linear in each body's mass m and first moment m·c (Eq. 3): each is the fixed bodies' part plus one part per symbol it is multiplied by, in SI units."
    );
    let _ = writeln!(
        out,
        "{c}A fact of the defaults that other values break is a run-time state: the generated code classifies it as it evaluates (the degenerate case of Eq. 7 included). `swingarm formulas --fixed` prints the formulas at the defaults."
    );
    out
}

/// One joint's section: the shared printer's view of it and its parameterised parts.
struct Section<'a> {
    formulas: JointFormulas,
    symbols: &'a JointSymbols,
    /// `link 7 and the payload`: the bodies whose first moment `s*_{i−1}` is.
    bodies: String,
}

impl<'a> Section<'a> {
    /// Joint `i` (zero-based) of `model`, its form chosen as the fixed printer chooses
    /// (`Named` where every part of `u` can be written out, else `Decomposed`).
    fn new(model: &Model, i: usize, symbols: &'a JointSymbols) -> Section<'a> {
        let printable = |l: &Linear| {
            (l.parts.iter()).all(|(_, p)| p.as_ref().is_some_and(|p| p.len() <= MAX_DEFINED_TERMS))
        };
        let form = if symbols.facts.is_degenerate() {
            Form::Zero
        } else if symbols.u.iter().all(printable) {
            Form::Named
        } else {
            Form::Decomposed
        };
        // `eq4_eq5` leaves out a product with a component known to be zero.
        let known = |l: &Linear| l.is_zero().then(TrigPoly::zero);
        let mut formulas = JointFormulas {
            joint: i,
            facts: symbols.facts.clone(),
            form,
            u1: None,
            u2: None,
            factor: symbols.factor,
            gravity: symbols.gravity.clone(),
            s_star: [known(&symbols.s_star[0]), known(&symbols.s_star[1])],
            gradient: Vec::new(),
        };
        if form != Form::Zero {
            formulas.gradient = super::quotients(&formulas);
        }
        let payload = if model.parameters.payload.is_some() {
            " and the payload"
        } else {
            ""
        };
        Section {
            formulas,
            symbols,
            bodies: format!("{}{payload}", links(i + 1, model.dof())),
        }
    }

    /// The section in `style`; a joint zero for every value as the fixed printer has it.
    fn render(&self, style: Style) -> String {
        let f = &self.formulas;
        if f.form == Form::Zero {
            return f.render(style);
        }
        let i = f.joint + 1;
        let mut out = match style {
            Style::Text => format!("Joint {i}\n"),
            Style::Latex => format!("% Joint {i}\n"),
        };
        match style {
            Style::Text => self.text(&mut out),
            Style::Latex => self.latex(&mut out),
        }
        out
    }

    /// The section in text, after its first line.
    fn text(&self, out: &mut String) {
        let f = &self.formulas;
        let i = f.joint + 1;
        let _ = writeln!(out, "  θ̂_{i} = {}", f.swing(Style::Text));
        let scaled = if f.factor == 1.0 {
            String::new()
        } else {
            format!(", divided by {}", number(f.factor, Style::Text))
        };
        if f.form == Form::Named {
            for (k, u) in self.symbols.u.iter().enumerate() {
                text_linear(out, &format!("u{} = u_{i},{}{scaled} =", k + 1, k + 1), u);
            }
        } else {
            let (u1, u2) = f.eq4_eq5(Style::Text);
            let [s1, s2] = self.symbols.u.each_ref().map(size);
            let _ = writeln!(out, "    u1 = u_{i},1 = {u1}  (Eq. 4; {s1})");
            let _ = writeln!(out, "    u2 = u_{i},2 = {u2}  (Eq. 5; {s2})");
            let _ = writeln!(
                out,
                "    g, the upward gravity vector in frame {}:",
                f.joint
            );
            for (name, g) in ["g_x", "g_y"].iter().zip(&self.symbols.gravity) {
                text_definition(out, &format!("  {name} ="), g.as_ref());
            }
            let _ = writeln!(
                out,
                "    s* = s*_{}, the first moment of {} about the origin of frame {} (Eq. 3):",
                f.joint, self.bodies, f.joint
            );
            for (name, s) in ["s*_x", "s*_y"].iter().zip(&self.symbols.s_star) {
                text_linear(out, &format!("  {name} ="), s);
            }
        }
        if !self.symbols.states.is_empty() {
            let _ = writeln!(
                out,
                "  run-time states (facts of the defaults that other values break):"
            );
            for state in &self.symbols.states {
                let _ = writeln!(out, "    {}", self.state(state, Style::Text));
            }
        }
        f.text_gradient(out);
    }

    /// The section in LaTeX, after its first line.
    fn latex(&self, out: &mut String) {
        let f = &self.formulas;
        let i = f.joint + 1;
        let theta = format!("\\hat{{\\theta}}_{{{i}}}");
        if f.form == Form::Named && f.factor != 1.0 {
            let _ = writeln!(
                out,
                "% u_{{{i},1}} and u_{{{i},2}} divided by {}",
                number(f.factor, Style::Text)
            );
        }
        let _ = writeln!(out, "\\[\n{theta} = {}\n\\]", f.swing(Style::Latex));
        let mut rows = Vec::new();
        if f.form == Form::Named {
            for (k, u) in self.symbols.u.iter().enumerate() {
                latex_linear(out, &mut rows, &f.u(k + 1, Style::Latex), u);
            }
        } else {
            f.latex_eq4_eq5(out);
            let [gx, gy] = &self.symbols.gravity;
            latex_definitions(out, &[("g_x", gx.as_ref()), ("g_y", gy.as_ref())]);
            for (name, s) in ["s^*_x", "s^*_y"].iter().zip(&self.symbols.s_star) {
                latex_linear(out, &mut rows, name, s);
            }
        }
        if !rows.is_empty() {
            let _ = writeln!(
                out,
                "\\[\n\\begin{{aligned}}\n{}\n\\end{{aligned}}\n\\]",
                rows.join(" \\\\\n")
            );
        }
        for state in &self.symbols.states {
            let _ = writeln!(out, "% run-time state: {}", self.state(state, Style::Text));
            let _ = writeln!(out, "\\[\n{}\n\\]", self.state(state, Style::Latex));
        }
        f.latex_gradient(out);
    }

    /// A run-time state as a sentence (text) or display math with its words (LaTeX).
    fn state(&self, state: &RuntimeState, style: Style) -> String {
        let f = &self.formulas;
        let (i, k) = (f.joint + 1, f.joint);
        let fact = match (state.entry, style) {
            (None, Style::Text) => format!("θ̂_{i} ≡ 0 (Eq. 7)"),
            (None, Style::Latex) => format!("\\hat{{\\theta}}_{{{i}}} \\equiv 0"),
            (Some(j), Style::Text) => {
                format!("∂θ̂_{i}/∂q{} ≡ {}", j + 1, number(state.value, Style::Text))
            }
            (Some(j), Style::Latex) => format!(
                "\\partial \\hat{{\\theta}}_{{{i}}} / \\partial {} \\equiv {}",
                print::joint_variable(j, style),
                number(state.value, Style::Latex)
            ),
        };
        let words = |text: &str| match style {
            Style::Text => text.to_string(),
            Style::Latex => format!(" \\quad \\text{{{text}}}"),
        };
        let Some(symbols) = &state.while_zero else {
            return format!(
                "{fact}{}",
                words(" at the defaults only: classified at run time for other values")
            );
        };
        if symbols.is_empty() {
            return format!(
                "{fact}{}",
                words(" at the defaults and, by its parts, for every value; computed at run time")
            );
        }
        let written: Vec<String> = symbols.iter().map(|s| s.written(style)).collect();
        let condition = format!("{} = 0", written.join(" = "));
        let axis = format!("the centre of mass of {} on joint {i}'s axis", self.bodies);
        match (style, state.entry) {
            (Style::Text, None) => format!(
                "{fact} while {condition}, as at the defaults: s*_{k} is then parallel to z_{k}, {axis}"
            ),
            (Style::Text, Some(_)) => format!("{fact} while {condition}, as at the defaults"),
            (Style::Latex, None) => format!(
                "{fact} \\quad \\text{{while }} {condition}\\text{{, as at the defaults: }} \\vec{{s}}^*_{{{k}}} \\parallel \\hat{{z}}_{{{k}}}\\text{{, {axis}}}"
            ),
            (Style::Latex, Some(_)) => {
                format!("{fact} \\quad \\text{{while }} {condition}\\text{{, as at the defaults}}")
            }
        }
    }
}

/// `378 terms expanded in 5 parts`, or `more than 4096 terms, not expanded`.
fn size(linear: &Linear) -> String {
    let mut total = 0;
    for (_, part) in &linear.parts {
        match part {
            Some(p) => total += p.len(),
            None => return super::text::expanded_size(None),
        }
    }
    match linear.parts.len() {
        1 => format!("{total} terms expanded"),
        parts => format!("{total} terms expanded in {parts} parts"),
    }
}

/// `linear` broken into lines, each symbol's part after it (in parentheses unless it is
/// one term of unit coefficient), short parts sharing a line; `Err` with a description
/// of its size when a part is too large to write out.
fn lines(linear: &Linear, style: Style) -> Result<Vec<String>, String> {
    let (open, close, times) = match style {
        Style::Text => ("(", ")", "·"),
        Style::Latex => ("\\bigl(", "\\bigr)", " "),
    };
    let mut out: Vec<String> = Vec::new();
    for (symbol, part) in &linear.parts {
        let poly = match part {
            Some(p) if p.len() <= MAX_DEFINED_TERMS => p,
            _ => return Err(too_large(linear)),
        };
        let terms = print::terms(poly, style);
        let (negative, mut piece) = match (symbol, terms.as_slice()) {
            (Some(symbol), [term]) => (term.negative, vec![single(*symbol, &term.body, style)]),
            (Some(symbol), _) => {
                let mut piece = print::lines(poly, style, WIDTH);
                if let Some(first) = piece.first_mut() {
                    *first = format!("{}{times}{open}{first}", symbol.written(style));
                }
                if let Some(last) = piece.last_mut() {
                    last.push_str(close);
                }
                (false, piece)
            }
            (None, _) => {
                let mut piece = print::lines(poly, style, WIDTH);
                let negative = piece.first().is_some_and(|l| l.starts_with('-'));
                if let (true, Some(first)) = (negative, piece.first_mut()) {
                    first.remove(0);
                }
                (negative, piece)
            }
        };
        let sign = match (out.is_empty(), negative) {
            (true, false) => "",
            (true, true) => "-",
            (false, false) => "+ ",
            (false, true) => "- ",
        };
        if let Some(first) = piece.first_mut() {
            first.insert_str(0, sign);
        }
        // A one-line part joins the line before it when both fit.
        match (out.last_mut(), piece.as_slice()) {
            (Some(last), [only]) if last.len() + 1 + only.len() <= WIDTH => {
                last.push(' ');
                last.push_str(only);
            }
            _ => out.extend(piece),
        }
    }
    if out.is_empty() {
        out.push("0".to_string());
    }
    Ok(out)
}

/// One term `body` (sign apart) times `symbol`: `m_p·cos(q7)`, `20·c_2,x·cos(q1 + q2)`,
/// `20 c_{2,x} \cos(q_1 + q_2)`.
fn single(symbol: Symbol, body: &str, style: Style) -> String {
    let at = body.find(['c', 's', '\\']).unwrap_or(body.len());
    let (magnitude, function) = (body[..at].trim_end(), &body[at..]);
    let times = if style == Style::Text { "·" } else { " " };
    [magnitude, &symbol.written(style), function]
        .iter()
        .filter(|piece| !piece.is_empty())
        .copied()
        .collect::<Vec<_>>()
        .join(times)
}

/// `264 terms in q1, …, q6, m_p·(…) 138 terms, …`: a quantity too large to write out.
fn too_large(linear: &Linear) -> String {
    let parts: Vec<String> = (linear.parts.iter())
        .map(|(symbol, part)| {
            let size = match part {
                Some(p) => format!("{} terms in {}", p.len(), joints(p, Style::Text)),
                None => super::text::expanded_size(None),
            };
            match symbol {
                None => format!("the fixed bodies' part {size}"),
                Some(s) => format!("{}·(…) {size}", s.written(Style::Text)),
            }
        })
        .collect();
    format!("{}, not written out", parts.join("; "))
}

/// `    {lead} …` in text, broken into lines, or a note of its size.
fn text_linear(out: &mut String, lead: &str, linear: &Linear) {
    match lines(linear, Style::Text) {
        Ok(lines) => written_lines(out, lead, &lines),
        Err(size) => {
            let _ = writeln!(out, "    {}: {size}", lead.trim_end_matches(" ="));
        }
    }
}

/// A row `name &= …` of an `aligned` block, or a comment with its size.
fn latex_linear(out: &mut String, rows: &mut Vec<String>, name: &str, linear: &Linear) {
    match lines(linear, Style::Latex) {
        Ok(lines) => rows.push(format!("{name} &= {}", lines.join(" \\\\\n  &\\quad "))),
        Err(size) => {
            let _ = writeln!(out, "% {name}: {size}");
        }
    }
}
