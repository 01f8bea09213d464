//! The MathML form of a joint's formulas, beside the text and LaTeX forms: the same
//! shapes ([`Form`], [`Entry`]) and polynomials, printed as presentation MathML that a
//! browser renders natively — `θ̂_i = Atan2[…]` (Eq. 6), the gradient as a column
//! (Eq. 8), long sums broken over the rows of a table, fractions as fractions.

use std::cmp::Ordering;

use super::number::Number;
use super::print::joint_variable;
use super::{Entry, Form, JointFormulas, MAX_DEFINED_TERMS, Style};
use crate::trig::{Term, TrigPoly};

/// The most terms on one row of a long sum.
const TERMS_PER_ROW: usize = 5;

impl JointFormulas {
    /// The joint's formulas as MathML: one `<math display="block">` element per
    /// equation, in the order the text form prints them — the swing angle, the
    /// definitions it names, the gradient and the reduced gradient.
    pub fn mathml(&self) -> Vec<String> {
        let i = self.joint + 1;
        let theta = theta_hat(i);
        if self.form == Form::Zero {
            let why = format!("(Eq. 7: {})", self.why_zero(Style::Text));
            return vec![
                math(&[theta.clone(), mo("≡"), mn("0"), mspace(), mtext(&why)].concat()),
                math(&[nabla(&theta), mo("≡"), mn("0")].concat()),
            ];
        }
        let mut out = vec![math(
            &[theta.clone(), mo("="), self.swing_mathml()].concat(),
        )];
        match self.form {
            Form::Named => {
                out.push(definition(&u(i, 1), self.u1.as_ref()));
                out.push(definition(&u(i, 2), self.u2.as_ref()));
            }
            Form::Decomposed => {
                out.extend(self.eq4_eq5_mathml());
                out.extend(
                    self.pieces_mathml()
                        .into_iter()
                        .map(|(name, poly)| definition(&name, poly)),
                );
            }
            Form::Zero | Form::Expanded => {}
        }
        let all: Vec<String> = (0..self.gradient.len())
            .map(|j| self.entry_mathml(j))
            .collect();
        out.push(math(&[nabla(&theta), mo("="), column(&all)].concat()));
        let reduced: Vec<String> = self
            .reduced_gradient()
            .map(|(j, _)| self.entry_mathml(j))
            .collect();
        let reduced_name = row(&[msup(&mrow(""), &mn(&i.to_string())), nabla(&theta)].concat());
        out.push(math(&[reduced_name, mo("="), column(&reduced)].concat()));
        out
    }

    /// `Atan2[u1, u2]`, written out when expanded.
    fn swing_mathml(&self) -> String {
        let (first, second) = match self.form {
            Form::Expanded => (
                grouped(self.u1.as_ref().unwrap_or(&TrigPoly::zero())),
                grouped(self.u2.as_ref().unwrap_or(&TrigPoly::zero())),
            ),
            _ => (u(self.joint + 1, 1), u(self.joint + 1, 2)),
        };
        row(&[mi("Atan2"), mo("["), first, mo(","), second, mo("]")].concat())
    }

    /// The right-hand side of `∂θ̂_i/∂q_{j+1} = …` (`j` zero-based).
    fn entry_mathml(&self, j: usize) -> String {
        match self.gradient.get(j) {
            None => mn("0"),
            Some(Entry::Constant(c)) => number(*c),
            Some(Entry::Ratio {
                numerator,
                denominator,
            }) => match denominator.is_constant() {
                Some(d) => poly(&numerator.scale(1.0 / d)),
                None => frac(&poly(numerator), &poly(denominator)),
            },
            Some(Entry::Quotient {
                u1_constant,
                u2_constant,
            }) => self.quotient_mathml(j, *u1_constant, *u2_constant),
        }
    }

    /// Eq. 8 in terms of the named `u1`, `u2`, products with a zero derivative left out.
    fn quotient_mathml(&self, j: usize, u1_constant: bool, u2_constant: bool) -> String {
        let i = self.joint + 1;
        let (u1, u2) = (u(i, 1), u(i, 2));
        let q = variable(j);
        let partial = |of: &str| {
            frac(
                &[mo("∂"), of.to_owned()].concat(),
                &[mo("∂"), q.clone()].concat(),
            )
        };
        let first = [partial(&u1), u2.clone()].concat();
        let second = [partial(&u2), u1.clone()].concat();
        let top = match (u1_constant, u2_constant) {
            (false, false) => [first, mo("−"), second].concat(),
            (false, true) => first,
            (true, _) => [mo("−"), second].concat(),
        };
        let bottom = [msup(&u1, &mn("2")), mo("+"), msup(&u2, &mn("2"))].concat();
        frac(&row(&top), &row(&bottom))
    }

    /// `u1 = g_x s*_y − g_y s*_x` and `u2 = −(g_x s*_x + g_y s*_y)` (Eqs. 4–5), products of
    /// an identically zero component left out.
    fn eq4_eq5_mathml(&self) -> Vec<String> {
        let [gx, gy, sx, sy] = self
            .pieces_mathml()
            .map(|(name, p)| (name, p.is_some_and(TrigPoly::is_zero)));
        let product = |a: &(String, bool), b: &(String, bool)| {
            (!a.1 && !b.1).then(|| [a.0.clone(), b.0.clone()].concat())
        };
        let u1 = match (product(&gx, &sy), product(&gy, &sx)) {
            (Some(a), Some(b)) => [a, mo("−"), b].concat(),
            (Some(a), None) => a,
            (None, Some(b)) => [mo("−"), b].concat(),
            (None, None) => mn("0"),
        };
        let u2 = match (product(&gx, &sx), product(&gy, &sy)) {
            (Some(a), Some(b)) => [mo("−"), mo("("), a, mo("+"), b, mo(")")].concat(),
            (Some(a), None) | (None, Some(a)) => [mo("−"), a].concat(),
            (None, None) => mn("0"),
        };
        let i = self.joint + 1;
        [(1, u1, "(Eq. 4)"), (2, u2, "(Eq. 5)")]
            .into_iter()
            .map(|(k, rhs, eq)| math(&[u(i, k), mo("="), row(&rhs), mspace(), mtext(eq)].concat()))
            .collect()
    }

    /// The components Eqs. 4–5 combine, named: `g_x`, `g_y`, `s*_x`, `s*_y`.
    fn pieces_mathml(&self) -> [(String, Option<&TrigPoly>); 4] {
        let g = |axis: &str| msub(&mi("g"), &mi(axis));
        let s = |axis: &str| msubsup(&mi("s"), &mi(axis), &mo("*"));
        [
            (g("x"), self.gravity[0].as_ref()),
            (g("y"), self.gravity[1].as_ref()),
            (s("x"), self.s_star[0].as_ref()),
            (s("y"), self.s_star[1].as_ref()),
        ]
    }
}

/// `name = poly`, a long sum broken over the rows of a table; one too large to write out
/// described by its size.
fn definition(name: &str, poly: Option<&TrigPoly>) -> String {
    let Some(poly) = poly else {
        let note = super::text::expanded_size(None);
        return math(&[name.to_owned(), mo(":"), mspace(), mtext(&note)].concat());
    };
    if poly.len() > MAX_DEFINED_TERMS {
        let joints: Vec<String> = poly
            .joints()
            .into_iter()
            .map(|j| joint_variable(j, Style::Text))
            .collect();
        let note = format!(
            "{} terms in {}, not written out",
            poly.len(),
            joints.join(", ")
        );
        return math(&[name.to_owned(), mo(":"), mspace(), mtext(&note)].concat());
    }
    let rows = rows(poly);
    if rows.len() == 1 {
        return math(&[name.to_owned(), mo("="), rows.concat()].concat());
    }
    let table: String = rows
        .iter()
        .enumerate()
        .map(|(k, terms)| {
            let lead = if k == 0 {
                [name.to_owned(), mo("=")].concat()
            } else {
                String::new()
            };
            format!("<mtr><mtd>{lead}</mtd><mtd>{terms}</mtd></mtr>")
        })
        .collect();
    math(&format!(
        "<mtable columnalign=\"right left\">{table}</mtable>"
    ))
}

/// The terms of `poly` in the text printer's order, as MathML rows of at most
/// [`TERMS_PER_ROW`] terms, each row after the first starting with its sign.
fn rows(poly: &TrigPoly) -> Vec<String> {
    let terms = signed_terms(poly);
    if terms.is_empty() {
        return vec![mn("0")];
    }
    terms
        .chunks(TERMS_PER_ROW)
        .enumerate()
        .map(|(k, chunk)| {
            let mut out = String::new();
            for (m, (negative, body)) in chunk.iter().enumerate() {
                let first = k == 0 && m == 0;
                match (first, negative) {
                    (true, false) => {}
                    (_, true) => out.push_str(&mo("−")),
                    (false, false) => out.push_str(&mo("+")),
                }
                out.push_str(body);
            }
            row(&out)
        })
        .collect()
}

/// `poly` written out on one line.
fn poly(poly: &TrigPoly) -> String {
    let rows = rows(poly);
    row(&rows.concat())
}

/// `poly` as an argument of Atan2: a sum whose terms are all negative is written
/// `−(…)`, as in Eq. 47.
fn grouped(poly: &TrigPoly) -> String {
    let terms = signed_terms(poly);
    if terms.len() > 1 && terms.iter().all(|(negative, _)| *negative) {
        let positive: Vec<String> = terms.iter().map(|(_, body)| body.clone()).collect();
        let inner = positive.join(&mo("+"));
        row(&[mo("−"), mo("("), inner, mo(")")].concat())
    } else {
        self::poly(poly)
    }
}

/// Each term of `poly` in printing order: whether it is subtracted, and its body.
fn signed_terms(poly: &TrigPoly) -> Vec<(bool, String)> {
    let mut terms: Vec<Term<'_>> = poly.terms().collect();
    terms.sort_by(order);
    let mut out = Vec::with_capacity(poly.len());
    for term in &terms {
        if term.frequency.is_empty() {
            out.push(signed(term.cos, None));
            continue;
        }
        let angle = argument(term.frequency);
        for (coefficient, function) in [(term.cos, "cos"), (term.sin, "sin")] {
            if coefficient != 0.0 {
                let applied = [
                    mi(function),
                    mo("\u{2061}"),
                    mo("("),
                    angle.clone(),
                    mo(")"),
                ]
                .concat();
                out.push(signed(coefficient, Some(row(&applied))));
            }
        }
    }
    out
}

/// The printing order of two frequencies: the text printer's (by the sum of the
/// frequency's magnitudes, then with the earlier joints' larger entries first).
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

/// `coefficient · function` (the number alone without a function), sign apart.
fn signed(coefficient: f64, function: Option<String>) -> (bool, String) {
    let number = Number::of(coefficient);
    let negative = match number {
        Number::Integer(p) | Number::Fraction(p, _) => p < 0,
        Number::Decimal(x) => x < 0.0,
    };
    let magnitude = number.abs();
    let body = match function {
        None => written(magnitude),
        Some(function) if magnitude.is_unit() => function,
        Some(function) => [written(magnitude), mo("\u{2062}"), function].concat(),
    };
    (negative, body)
}

/// A constant, signed.
fn number(c: f64) -> String {
    let (negative, body) = signed(c, None);
    if negative {
        row(&[mo("−"), body].concat())
    } else {
        body
    }
}

/// A non-negative number: `5`, `9.8`, `5/6` as a fraction, `1.5 × 10⁻⁷`.
fn written(number: Number) -> String {
    match number {
        Number::Fraction(p, q) => match number.text() {
            decimal if !decimal.contains('/') => mn(&decimal),
            _ => frac(&mn(&p.to_string()), &mn(&q.to_string())),
        },
        Number::Integer(_) => mn(&number.text()),
        Number::Decimal(_) => match number.text().split_once('e') {
            Some((mantissa, exponent)) => {
                let exponent = exponent.replace('-', "−");
                [mn(mantissa), mo("×"), msup(&mn("10"), &mn(&exponent))].concat()
            }
            None => mn(&number.text()),
        },
    }
}

/// The angle `k·q`: `q1 + q2`, `2q1 − q3`.
fn argument(frequency: &[i32]) -> String {
    let mut out = String::new();
    for (j, &k) in frequency.iter().enumerate() {
        if k == 0 {
            continue;
        }
        if !out.is_empty() {
            out.push_str(&mo(if k < 0 { "−" } else { "+" }));
        } else if k < 0 {
            out.push_str(&mo("−"));
        }
        if k.unsigned_abs() != 1 {
            out.push_str(&mn(&k.unsigned_abs().to_string()));
            out.push_str(&mo("\u{2062}"));
        }
        out.push_str(&variable(j));
    }
    row(&out)
}

/// `q_{j+1}`.
fn variable(joint: usize) -> String {
    msub(&mi("q"), &mn(&(joint + 1).to_string()))
}

/// `u_{i,which}`.
fn u(i: usize, which: usize) -> String {
    msub(
        &mi("u"),
        &row(&[mn(&i.to_string()), mo(","), mn(&which.to_string())].concat()),
    )
}

/// `θ̂_i`.
fn theta_hat(i: usize) -> String {
    msub(
        "<mover accent=\"true\"><mi>θ</mi><mo>^</mo></mover>",
        &mn(&i.to_string()),
    )
}

/// `∇x`.
fn nabla(x: &str) -> String {
    row(&[mo("∇"), x.to_owned()].concat())
}

/// Entries stacked in brackets: a column vector.
fn column(entries: &[String]) -> String {
    let rows: String = entries
        .iter()
        .map(|e| format!("<mtr><mtd>{e}</mtd></mtr>"))
        .collect();
    row(&[mo("["), format!("<mtable>{rows}</mtable>"), mo("]")].concat())
}

/// A display equation.
fn math(body: &str) -> String {
    format!("<math display=\"block\"><mrow>{body}</mrow></math>")
}

fn row(body: &str) -> String {
    mrow(body)
}

fn mrow(body: &str) -> String {
    format!("<mrow>{body}</mrow>")
}

fn mi(name: &str) -> String {
    format!("<mi>{}</mi>", escape(name))
}

fn mn(number: &str) -> String {
    format!("<mn>{}</mn>", escape(number))
}

fn mo(operator: &str) -> String {
    format!("<mo>{}</mo>", escape(operator))
}

fn mtext(text: &str) -> String {
    format!("<mtext>{}</mtext>", escape(text))
}

fn mspace() -> String {
    "<mspace width=\"1em\"></mspace>".to_owned()
}

fn msub(base: &str, index: &str) -> String {
    format!("<msub>{base}{index}</msub>")
}

fn msup(base: &str, power: &str) -> String {
    format!("<msup>{base}{power}</msup>")
}

fn msubsup(base: &str, index: &str, power: &str) -> String {
    format!("<msubsup>{base}{index}{power}</msubsup>")
}

fn frac(top: &str, bottom: &str) -> String {
    format!("<mfrac>{}{}</mfrac>", row(top), row(bottom))
}

/// Text safe inside an element.
fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

#[cfg(test)]
mod tests {
    use std::path::Path;

    use super::*;
    use crate::formulas::{formulas, joint_formulas};

    fn robot(file: &str) -> crate::Model {
        let path = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../robots")
            .join(file);
        match crate::load(&path) {
            Ok(described) => described.model,
            Err(errors) => panic!("{file}: {errors}"),
        }
    }

    /// The characters of an element's text, markup and spacing left out, the minus
    /// sign and the invisible operators as the text form writes them.
    fn text_of(node: roxmltree::Node<'_, '_>) -> String {
        node.descendants()
            .filter(|n| n.is_text())
            .filter_map(|n| n.text())
            .collect::<String>()
            .replace('−', "-")
            .replace(['\u{2061}', '\u{2062}', ' '], "")
    }

    /// The formulas of every joint of `model`.
    fn derived(model: &crate::Model) -> Vec<JointFormulas> {
        joint_formulas(model).unwrap_or_else(|why| panic!("{why}"))
    }

    #[test]
    fn every_equation_is_well_formed_mathml() {
        for file in ["planar3r.toml", "k1207i.toml", "panda.toml"] {
            for joint in derived(&robot(file)) {
                for equation in joint.mathml() {
                    let document = roxmltree::Document::parse(&equation)
                        .unwrap_or_else(|why| panic!("{file}: {why}: {equation}"));
                    let root = document.root_element();
                    assert_eq!(root.tag_name().name(), "math");
                    assert_eq!(root.attribute("display"), Some("block"));
                }
            }
        }
    }

    /// Eq. 47 as the text form prints it, term for term: the MathML says the same.
    #[test]
    fn mathml_says_what_the_text_form_says() {
        let model = robot("planar3r.toml");
        let joint = &derived(&model)[0];
        let swing = &joint.mathml()[0];
        let document = roxmltree::Document::parse(swing).unwrap_or_else(|why| panic!("{why}"));
        let printed = format!("θ^1={}", joint.swing(Style::Text)).replace(' ', "");
        assert_eq!(text_of(document.root_element()), printed);
        assert!(
            formulas(&model, Some(0), Style::Text)
                .unwrap_or_else(|why| panic!("{why}"))
                .contains(&joint.swing(Style::Text))
        );
    }

    #[test]
    fn a_zero_swing_angle_says_why() {
        let joints = derived(&robot("k1207i.toml"));
        let seventh = joints[6].mathml();
        assert_eq!(seventh.len(), 2, "{seventh:?}");
        assert!(
            seventh[0].contains("≡") && seventh[0].contains("Eq. 7"),
            "{}",
            seventh[0]
        );
    }

    #[test]
    fn long_sums_are_broken_over_rows_and_fractions_stay_fractions() {
        let joints = derived(&robot("k1207i.toml"));
        let all: String = joints.iter().flat_map(JointFormulas::mathml).collect();
        assert!(all.contains("<mtable columnalign=\"right left\">"));
        assert!(all.contains("<mfrac>"));
        assert_eq!(
            written(Number::of(-5.0 / 6.0).abs()),
            "<mfrac><mrow><mn>5</mn></mrow><mrow><mn>6</mn></mrow></mfrac>"
        );
        assert_eq!(
            written(Number::of(1.5e-7)),
            "<mn>1.5</mn><mo>×</mo><msup><mn>10</mn><mn>−7</mn></msup>"
        );
    }
}
