//! Straight-line code, independent of the language it is printed in: named `let`s of
//! expressions over the joints' sines and cosines, grouped in the segments an entry point
//! reads them in. [`super::schedule`] makes it from arena roots; a printer (Rust in
//! [`crate::emit`]) only writes it out.

use std::fmt;

/// The name of a value: a quantity the paper names (`u1_j2`, `s_star_1_x`), or an
/// anonymous node numbered by what it computes (`t3fa2b1`).
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Name(String);

impl Name {
    /// The name `text`, which must be an identifier in every language printed (ASCII
    /// letters, digits and `_`, not starting with a digit).
    pub fn new(text: impl Into<String>) -> Name {
        let text = text.into();
        debug_assert!(
            text.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
                && !text.starts_with(|c: char| c.is_ascii_digit()),
            "{text} is an identifier"
        );
        Name(text)
    }

    /// The name as written.
    pub fn as_str(&self) -> &str {
        &self.0
    }
}

impl fmt::Display for Name {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

/// An expression of straight-line code.
#[derive(Clone, Debug, PartialEq)]
pub enum Expr {
    /// A finite constant.
    Number(f64),
    /// `cos q_{k+1}` (the printer binds it once per entry point).
    Cos(usize),
    /// `sin q_{k+1}`.
    Sin(usize),
    /// A named value bound earlier.
    Var(Name),
    /// `a + b + …`, at least two terms; terms that are [negative](Expr::is_negative) are
    /// subtracted.
    Sum(Vec<Expr>),
    /// `coefficient · a · b · …`, at least one factor; the coefficient is neither 0 nor
    /// (with a single factor) 1, and only its sign is written when it is ±1.
    Product {
        /// The constant factor.
        coefficient: f64,
        /// The other factors.
        factors: Vec<Expr>,
    },
    /// `numerator / denominator`.
    Quotient(Box<Expr>, Box<Expr>),
}

impl Expr {
    /// A variable.
    pub fn var(name: &Name) -> Expr {
        Expr::Var(name.clone())
    }

    /// `factors` multiplied, with `coefficient`.
    pub fn product(coefficient: f64, factors: Vec<Expr>) -> Expr {
        Expr::Product {
            coefficient,
            factors,
        }
    }

    /// Whether the expression is written with a leading minus: a negative constant or a
    /// product with a negative coefficient.
    pub fn is_negative(&self) -> bool {
        match self {
            Expr::Number(c) => *c < 0.0,
            Expr::Product { coefficient, .. } => *coefficient < 0.0,
            _ => false,
        }
    }

    /// The expression with its sign flipped, for a product or constant that
    /// [`is_negative`](Expr::is_negative); anything else unchanged.
    pub fn magnitude(&self) -> Expr {
        match self {
            Expr::Number(c) if *c < 0.0 => Expr::Number(-c),
            Expr::Product {
                coefficient,
                factors,
            } if *coefficient < 0.0 => Expr::product(-coefficient, factors.clone()),
            other => other.clone(),
        }
    }

    /// The binary operations (`+ − × ÷`) the expression performs as written; a negation
    /// is free, a coefficient of ±1 is not multiplied.
    pub fn operations(&self) -> usize {
        match self {
            Expr::Number(_) | Expr::Cos(_) | Expr::Sin(_) | Expr::Var(_) => 0,
            Expr::Sum(terms) => {
                let inner: usize = terms.iter().map(Expr::operations).sum();
                inner + terms.len().saturating_sub(1)
            }
            Expr::Product {
                coefficient,
                factors,
            } => {
                let inner: usize = factors.iter().map(Expr::operations).sum();
                let written = factors.len() + usize::from(coefficient.abs() != 1.0);
                inner + written.saturating_sub(1)
            }
            Expr::Quotient(a, b) => a.operations() + b.operations() + 1,
        }
    }
}

/// `let name = value;`.
#[derive(Clone, Debug, PartialEq)]
pub struct Let {
    /// The value's name.
    pub name: Name,
    /// What it is.
    pub value: Expr,
}

impl Let {
    /// `let name = value;`.
    pub fn new(name: Name, value: Expr) -> Let {
        Let { name, value }
    }
}

/// Which of a joint's sine and cosine some code reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Trig {
    /// The joint, zero-based.
    pub joint: usize,
    /// Whether `sin q_{joint+1}` is read.
    pub sin: bool,
    /// Whether `cos q_{joint+1}` is read.
    pub cos: bool,
}

/// The straight-line code of one entry point: the sines and cosines it reads (computed
/// first, one `sin_cos` per joint), then the `let`s of each segment, each placed just
/// before the code that reads it.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Code {
    /// The joints whose sine or cosine is read, in joint order.
    pub trig: Vec<Trig>,
    /// The `let`s of each segment, in the order of the segments asked for.
    pub segments: Vec<Vec<Let>>,
    /// The value of each root of each segment, as asked for: a bound name or an atom
    /// (constant, sine, cosine).
    pub roots: Vec<Vec<Expr>>,
}

impl Code {
    /// Whether the code reads the configuration (some sine or cosine).
    pub fn reads_q(&self) -> bool {
        !self.trig.is_empty()
    }

    /// The binary operations of every `let`.
    pub fn operations(&self) -> usize {
        self.segments
            .iter()
            .flatten()
            .map(|l| l.value.operations())
            .sum()
    }

    /// Every `let`, segment after segment.
    pub fn lets(&self) -> impl Iterator<Item = &Let> {
        self.segments.iter().flatten()
    }
}
