//! Trig polynomials written out the way the paper writes them: `-10 - 15cos(q2) -
//! 6cos(q3) - 5cos(q2 + q3)`, or `-10 - 15 \cos(q_2) - …` in LaTeX.

use std::cmp::Ordering;

use super::Style;
use super::number::Number;
use crate::trig::{Term, TrigPoly};

/// One printed term: its sign and what follows the sign.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct Signed {
    /// Whether the term is subtracted.
    pub(crate) negative: bool,
    /// The term without its sign: `15cos(q2)`, `sin(q1 + q2)`, `10`.
    pub(crate) body: String,
}

/// The terms of `poly` in printing order: the constant, then by the sum of the
/// frequency's magnitudes (`q2` before `q2 + q3` before `q1 + q2 + q3`), then with the
/// earlier joints' larger entries first (`q2` before `q3`, `q2 + q3` before `q2 - q3`),
/// cosine before sine.
pub(crate) fn terms(poly: &TrigPoly, style: Style) -> Vec<Signed> {
    let mut terms: Vec<Term<'_>> = poly.terms().collect();
    terms.sort_by(|a, b| order(a, b));
    let mut printed = Vec::with_capacity(poly.len());
    for term in &terms {
        if term.frequency.is_empty() {
            printed.push(signed(term.cos, String::new(), style));
            continue;
        }
        let angle = argument(term.frequency, style);
        for (coefficient, function) in [(term.cos, "cos"), (term.sin, "sin")] {
            if coefficient != 0.0 {
                let function = match style {
                    Style::Text => format!("{function}({angle})"),
                    Style::Latex => format!("\\{function}({angle})"),
                };
                printed.push(signed(coefficient, function, style));
            }
        }
    }
    printed
}

/// The printing order of two frequencies (see [`terms`]).
fn order(a: &Term<'_>, b: &Term<'_>) -> Ordering {
    let weight = |t: &Term<'_>| {
        t.frequency
            .iter()
            .map(|e| i64::from(e.unsigned_abs()))
            .sum::<i64>()
    };
    let len = a.frequency.len().max(b.frequency.len());
    weight(a).cmp(&weight(b)).then_with(|| {
        (0..len)
            .map(|j| b.entry(j).cmp(&a.entry(j)))
            .find(|o| o.is_ne())
            .unwrap_or(Ordering::Equal)
    })
}

/// `coefficient · function` (just the number when `function` is empty), sign apart.
fn signed(coefficient: f64, function: String, style: Style) -> Signed {
    let number = Number::of(coefficient);
    let negative = match number {
        Number::Integer(p) | Number::Fraction(p, _) => p < 0,
        Number::Decimal(x) => x < 0.0,
    };
    let magnitude = number.abs();
    let body = if function.is_empty() {
        written(magnitude, style)
    } else if magnitude.is_unit() {
        function
    } else {
        let magnitude = written(magnitude, style);
        match style {
            Style::Text if magnitude.contains('/') => format!("({magnitude}){function}"),
            Style::Text => magnitude + &function,
            Style::Latex => format!("{magnitude} {function}"),
        }
    };
    Signed { negative, body }
}

/// A number in `style`.
fn written(number: Number, style: Style) -> String {
    match style {
        Style::Text => number.text(),
        Style::Latex => number.latex(),
    }
}

/// The angle `k·q`: `q1 + q2`, `q2 - q3`, `2q1 - q3`; in LaTeX `q_1 + q_2`, `2 q_1 - q_3`.
pub(crate) fn argument(frequency: &[i32], style: Style) -> String {
    let mut text = String::new();
    for (j, &k) in frequency.iter().enumerate() {
        if k == 0 {
            continue;
        }
        if !text.is_empty() {
            text.push_str(if k < 0 { " - " } else { " + " });
        } else if k < 0 {
            text.push('-');
        }
        let magnitude = k.unsigned_abs();
        let name = joint_variable(j, style);
        match (magnitude, style) {
            (1, _) => text.push_str(&name),
            (m, Style::Text) => text.push_str(&format!("{m}{name}")),
            (m, Style::Latex) => text.push_str(&format!("{m} {name}")),
        }
    }
    text
}

/// `q{j+1}`, or `q_{j+1}` in LaTeX (braced from `q_{10}` on).
pub(crate) fn joint_variable(joint: usize, style: Style) -> String {
    let number = joint + 1;
    match style {
        Style::Text => format!("q{number}"),
        Style::Latex if number < 10 => format!("q_{number}"),
        Style::Latex => format!("q_{{{number}}}"),
    }
}

/// Signed terms joined: `a - b + c`; `0` for none.
pub(crate) fn join(terms: &[Signed]) -> String {
    let mut text = String::new();
    for (index, term) in terms.iter().enumerate() {
        match (index, term.negative) {
            (0, true) => text.push('-'),
            (0, false) => {}
            (_, true) => text.push_str(" - "),
            (_, false) => text.push_str(" + "),
        }
        text.push_str(&term.body);
    }
    if text.is_empty() {
        text.push('0');
    }
    text
}

/// `poly` written out.
pub(crate) fn poly(poly: &TrigPoly, style: Style) -> String {
    join(&terms(poly, style))
}

/// `poly` as an argument of Atan2: a sum whose terms are all negative is written
/// `-(…)`, as in Eq. 47.
pub(crate) fn grouped(poly: &TrigPoly, style: Style) -> String {
    let mut terms = terms(poly, style);
    if terms.len() > 1 && terms.iter().all(|t| t.negative) {
        terms.iter_mut().for_each(|t| t.negative = false);
        format!("-({})", join(&terms))
    } else {
        join(&terms)
    }
}

/// `poly`, in parentheses when it has more than one term or a leading minus sign and
/// stands next to a `/` in text.
pub(crate) fn operand(poly: &TrigPoly, style: Style) -> String {
    let text = self::poly(poly, style);
    if poly.len() > 1 && style == Style::Text {
        format!("({text})")
    } else {
        text
    }
}

/// `numerator / denominator`, or `\frac{…}{…}`.
pub(crate) fn fraction(numerator: &TrigPoly, denominator: &TrigPoly, style: Style) -> String {
    match style {
        Style::Text => format!(
            "{} / {}",
            operand(numerator, style),
            operand(denominator, style)
        ),
        Style::Latex => format!(
            "\\frac{{{}}}{{{}}}",
            poly(numerator, style),
            poly(denominator, style)
        ),
    }
}

/// `poly` broken into lines of at most about `width` characters, each after the first
/// starting with its sign: for long definitions.
pub(crate) fn lines(poly: &TrigPoly, style: Style, width: usize) -> Vec<String> {
    let terms = terms(poly, style);
    let mut lines = Vec::new();
    let mut current = String::new();
    for (index, term) in terms.iter().enumerate() {
        let sign = match (index, term.negative) {
            (0, true) => "-",
            (0, false) => "",
            (_, true) => "- ",
            (_, false) => "+ ",
        };
        let piece = format!("{sign}{}", term.body);
        if !current.is_empty() && current.len() + 1 + piece.len() > width {
            lines.push(std::mem::take(&mut current));
        }
        if !current.is_empty() {
            current.push(' ');
        }
        current.push_str(&piece);
    }
    if !current.is_empty() || lines.is_empty() {
        lines.push(if current.is_empty() {
            "0".to_string()
        } else {
            current
        });
    }
    lines
}
