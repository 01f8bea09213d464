//! Straight-line [`Code`] and [`Expr`]essions as C99 text, parenthesised only where C's
//! precedence needs it (the same rules as the Rust printer: `+ − × ÷` bind alike in both
//! languages), and [`Lines`], the indented, wrapped lines of a C file.

use crate::expr::{Code, Expr, Let};

/// The widest line of C written; a longer statement breaks before a binary operator.
pub(super) const WIDTH: usize = 96;

/// Binding strength of a printed expression, to parenthesise only where needed.
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Strength {
    Sum,
    Product,
    Atom,
}

/// A `double` literal that reads back as exactly `value` (the shortest such, always with
/// a point or an exponent), its sign as an operator.
pub(super) fn float(value: f64) -> String {
    let magnitude = format!("{:?}", value.abs());
    if value < 0.0 {
        format!("-{magnitude}")
    } else {
        magnitude
    }
}

/// `e` as a C expression.
pub(super) fn expr(e: &Expr) -> String {
    printed(e).0
}

fn printed(e: &Expr) -> (String, Strength) {
    match e {
        Expr::Number(c) => {
            let strength = if *c < 0.0 {
                Strength::Sum
            } else {
                Strength::Atom
            };
            (float(*c), strength)
        }
        Expr::Cos(k) => (format!("c{}", k + 1), Strength::Atom),
        Expr::Sin(k) => (format!("s{}", k + 1), Strength::Atom),
        Expr::Var(name) => (name.as_str().to_string(), Strength::Atom),
        Expr::Product {
            coefficient,
            factors,
        } => product(*coefficient, factors),
        Expr::Sum(terms) => (sum(terms), Strength::Sum),
        Expr::Quotient(a, b) => {
            let (a, b) = (operand(a, Strength::Product), operand(b, Strength::Atom));
            (format!("{a} / {b}"), Strength::Product)
        }
    }
}

/// `e` parenthesised unless it binds at least as strongly as `needed`.
fn operand(e: &Expr, needed: Strength) -> String {
    let (text, strength) = printed(e);
    if strength < needed {
        format!("({text})")
    } else {
        text
    }
}

/// `c * a * b`: the magnitude of the coefficient first unless it is 1, the sign as a
/// leading minus.
fn product(coefficient: f64, factors: &[Expr]) -> (String, Strength) {
    let mut written: Vec<String> = Vec::new();
    if coefficient.abs() != 1.0 {
        written.push(float(coefficient.abs()));
    }
    written.extend(factors.iter().map(|f| operand(f, Strength::Product)));
    let mut out = written.join(" * ");
    if out.is_empty() {
        out = "1.0".to_string();
    }
    if coefficient < 0.0 {
        // `-a * b` is `(-a) * b` in C and `-(a * b)` in Rust: the same value, exactly.
        (format!("-{out}"), Strength::Sum)
    } else {
        (out, Strength::Product)
    }
}

/// `a + b - c`: terms without a leading minus first, then the others subtracted (all of
/// them negative: the first keeps its minus). A sum after the first term keeps its
/// parentheses, so the printed order of additions is the one derived.
fn sum(terms: &[Expr]) -> String {
    let (plus, minus): (Vec<&Expr>, Vec<&Expr>) = terms.iter().partition(|t| !t.is_negative());
    let mut out = String::new();
    let later = |t: &Expr| match t {
        Expr::Sum(_) => operand(t, Strength::Product),
        _ => expr(t),
    };
    for (k, t) in plus.iter().enumerate() {
        if k == 0 {
            out.push_str(&expr(t));
        } else {
            out.push_str(" + ");
            out.push_str(&later(t));
        }
    }
    for (k, t) in minus.iter().enumerate() {
        if plus.is_empty() && k == 0 {
            out.push_str(&expr(t));
        } else {
            out.push_str(" - ");
            out.push_str(&operand(&t.magnitude(), Strength::Product));
        }
    }
    out
}

/// The lines of a C file: indented by four spaces a level, statements wider than
/// [`WIDTH`] broken before a binary operator and continued eight spaces further in.
#[derive(Default)]
pub(super) struct Lines {
    text: String,
    depth: usize,
}

impl Lines {
    /// A line at the current depth (an empty one without indentation).
    pub(super) fn line(&mut self, line: &str) {
        if !line.is_empty() {
            self.text.push_str(&"    ".repeat(self.depth));
        }
        self.text.push_str(line);
        self.text.push('\n');
    }

    /// `line`, then one level deeper.
    pub(super) fn open(&mut self, line: &str) {
        self.line(line);
        self.depth += 1;
    }

    /// One level deeper.
    pub(super) fn depth_in(&mut self) {
        self.depth += 1;
    }

    /// One level shallower, then `line`.
    pub(super) fn close(&mut self, line: &str) {
        self.depth = self.depth.saturating_sub(1);
        self.line(line);
    }

    /// A statement, wrapped: its words (operands, operators) are separated by single
    /// spaces; a line breaks before a `+` or `-` or after a `,`, at the shallowest
    /// parenthesis depth that fits (the last such place), and before a `*` or `/` only
    /// where there is no other.
    pub(super) fn statement(&mut self, statement: &str) {
        let words: Vec<&str> = statement.split(' ').collect();
        let mut depths = Vec::with_capacity(words.len());
        let mut depth = 0_i64;
        for word in &words {
            depths.push(depth);
            depth += word.matches(['(', '{']).count() as i64;
            depth -= word.matches([')', '}']).count() as i64;
        }
        let strong = |i: usize| matches!(words[i], "+" | "-") || words[i - 1].ends_with(',');
        let weak = |i: usize| matches!(words[i], "*" | "/");
        let mut start = 0;
        let mut continued = false;
        while start < words.len() {
            let margin = 4 * self.depth + if continued { 8 } else { 0 };
            let mut width = margin;
            let mut end = start;
            while end < words.len() {
                let added = words[end].len() + usize::from(end > start);
                if end > start && width + added > WIDTH {
                    break;
                }
                width += added;
                end += 1;
            }
            let cut = if end == words.len() {
                end
            } else {
                let best = |good: &dyn Fn(usize) -> bool| {
                    (start + 1..=end)
                        .filter(|&i| i < words.len() && good(i))
                        .min_by_key(|&i| (depths[i], std::cmp::Reverse(i)))
                };
                best(&strong)
                    .or_else(|| best(&weak))
                    .or_else(|| (end + 1..words.len()).find(|&i| strong(i) || weak(i)))
                    .unwrap_or(words.len())
            };
            self.raw_line(margin, &words[start..cut].join(" "));
            start = cut;
            continued = true;
        }
    }

    fn raw_line(&mut self, margin: usize, line: &str) {
        self.text.push_str(&" ".repeat(margin));
        self.text.push_str(line);
        self.text.push('\n');
    }

    /// A comment, wrapped to the width, each line opening with ` * ` under a `/**`.
    pub(super) fn comment(&mut self, text: &str) {
        let width = WIDTH.saturating_sub(4 * self.depth + 3);
        self.line("/**");
        for line in crate::doc::wrap(text, width) {
            if line.is_empty() {
                self.line(" *");
            } else {
                self.line(&format!(" * {line}"));
            }
        }
        self.line(" */");
    }

    /// The text written.
    pub(super) fn finish(self) -> String {
        self.text
    }
}

/// `const double name = value;`.
pub(super) fn binding(lines: &mut Lines, l: &Let) {
    lines.statement(&format!("const double {} = {};", l.name, expr(&l.value)));
}

/// The `const double` bindings of segment `k` of `code`.
pub(super) fn segment(lines: &mut Lines, code: &Code, k: usize) {
    for l in code.segments.get(k).into_iter().flatten() {
        binding(lines, l);
    }
}

/// The sines and cosines the code reads, naming only those, as the Rust printer does:
/// `swingarm_sin_cos` for one joint, else one `swingarm_sin_cos_all` for the joints up to
/// the last one read.
pub(super) fn trig(lines: &mut Lines, code: &Code) {
    if let [t] = code.trig.as_slice() {
        let j = t.joint + 1;
        lines.line(&format!("double s{j}, c{j};"));
        lines.line(&format!("swingarm_sin_cos(q[{}], &s{j}, &c{j});", t.joint));
        return;
    }
    let Some(last) = code.trig.iter().map(|t| t.joint).max() else {
        return;
    };
    let count = last + 1;
    lines.line(&format!("double sines[{count}], cosines[{count}];"));
    lines.line(&format!(
        "swingarm_sin_cos_all(q, {count}, sines, cosines);"
    ));
    for t in &code.trig {
        let j = t.joint + 1;
        if t.sin {
            lines.line(&format!("const double s{j} = sines[{}];", t.joint));
        }
        if t.cos {
            lines.line(&format!("const double c{j} = cosines[{}];", t.joint));
        }
    }
}

/// The trig lines and every segment, in order: a function body's straight-line part.
pub(super) fn statements(lines: &mut Lines, code: &Code) {
    trig(lines, code);
    for k in 0..code.segments.len() {
        segment(lines, code, k);
    }
}

#[cfg(test)]
mod tests {
    use super::{Lines, WIDTH, expr, float};
    use crate::expr::{Expr, Name};

    fn var(name: &str) -> Expr {
        Expr::Var(Name::new(name))
    }

    #[test]
    fn literals_read_back_exactly_as_doubles() {
        for x in [
            0.3125,
            156.8,
            1e-7,
            2.0,
            1e20,
            0.1,
            -3.5,
            std::f64::consts::PI,
        ] {
            let text = float(x);
            assert!(text.contains(['.', 'e']), "{text} is a double literal");
            assert_eq!(text.parse::<f64>(), Ok(x), "{text}");
        }
    }

    #[test]
    fn parentheses_only_where_c_needs_them() {
        let (a, b, c) = (var("a"), var("b"), var("c"));
        let sum = Expr::Sum(vec![b.clone(), c.clone()]);
        let cases = [
            (
                Expr::Sum(vec![a.clone(), Expr::product(-1.0, vec![sum.clone()])]),
                "a - (b + c)",
            ),
            (
                Expr::product(2.0, vec![sum.clone(), a.clone()]),
                "2.0 * (b + c) * a",
            ),
            (
                Expr::Quotient(
                    Box::new(a.clone()),
                    Box::new(Expr::product(1.0, vec![b.clone(), c.clone()])),
                ),
                "a / (b * c)",
            ),
            (
                Expr::Quotient(Box::new(sum.clone()), Box::new(c.clone())),
                "(b + c) / c",
            ),
            (
                Expr::Sum(vec![
                    Expr::product(-1.0, vec![a.clone()]),
                    Expr::Number(-2.5),
                ]),
                "-a - 2.5",
            ),
            (
                Expr::Sum(vec![a.clone(), Expr::Cos(0), Expr::Sin(2)]),
                "a + c1 + s3",
            ),
        ];
        for (e, written) in cases {
            assert_eq!(expr(&e), written);
        }
    }

    #[test]
    fn long_statements_break_before_an_operator_within_the_width() {
        let terms: Vec<String> = (0..40)
            .map(|k| format!("t{k:06x} * s{}", k % 7 + 1))
            .collect();
        let statement = format!("const double x = {};", terms.join(" + "));
        let mut lines = Lines::default();
        lines.open("{");
        lines.statement(&statement);
        lines.close("}");
        let text = lines.finish();
        let body: Vec<&str> = text.lines().skip(1).take_while(|l| *l != "}").collect();
        assert!(body.len() > 1, "{text}");
        assert!(body.iter().all(|l| l.len() <= WIDTH), "{text}");
        assert!(
            body.iter().skip(1).all(|l| l.starts_with("            + ")),
            "{text}"
        );
        let joined: Vec<&str> = body.iter().map(|l| l.trim()).collect();
        assert_eq!(joined.join(" "), statement);
    }
}
