//! Straight-line [`Code`] as Rust: the joints' sines and cosines, then `let`s, each
//! expression parenthesised only where Rust's precedence needs it.

use proc_macro2::{Ident, Literal, TokenStream};
use quote::{ToTokens as _, format_ident, quote};

use crate::expr::{Code, Expr, Let, Name};

/// Binding strength of a printed expression, to parenthesise only where needed.
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Strength {
    Sum,
    Product,
    Atom,
}

/// A float literal with its sign as an operator.
pub(super) fn float(value: f64) -> TokenStream {
    let lit = Literal::f64_unsuffixed(value.abs());
    if value < 0.0 {
        quote!(-#lit)
    } else {
        quote!(#lit)
    }
}

/// The identifier of `name`.
pub(super) fn ident(name: &Name) -> Ident {
    format_ident!("{}", name.as_str())
}

/// `e` as a Rust expression.
pub(super) fn expr(e: &Expr) -> TokenStream {
    printed(e).0
}

fn printed(e: &Expr) -> (TokenStream, Strength) {
    match e {
        Expr::Number(c) => {
            let strength = if *c < 0.0 {
                Strength::Sum
            } else {
                Strength::Atom
            };
            (float(*c), strength)
        }
        Expr::Cos(k) => (
            format_ident!("c{}", k + 1).into_token_stream(),
            Strength::Atom,
        ),
        Expr::Sin(k) => (
            format_ident!("s{}", k + 1).into_token_stream(),
            Strength::Atom,
        ),
        Expr::Var(name) => (ident(name).into_token_stream(), Strength::Atom),
        Expr::Product {
            coefficient,
            factors,
        } => product(*coefficient, factors),
        Expr::Sum(terms) => (sum(terms), Strength::Sum),
        Expr::Quotient(a, b) => {
            let a = operand(a, Strength::Product);
            let b = operand(b, Strength::Atom);
            (quote!(#a / #b), Strength::Product)
        }
    }
}

/// `e` parenthesised unless it binds at least as strongly as `needed`.
fn operand(e: &Expr, needed: Strength) -> TokenStream {
    let (tokens, strength) = printed(e);
    if strength < needed {
        quote!((#tokens))
    } else {
        tokens
    }
}

/// `c · a · b`: the magnitude of the coefficient first unless it is 1, the sign as a
/// leading minus.
fn product(coefficient: f64, factors: &[Expr]) -> (TokenStream, Strength) {
    let mut written: Vec<TokenStream> = Vec::new();
    if coefficient.abs() != 1.0 {
        written.push(float(coefficient.abs()));
    }
    written.extend(factors.iter().map(|f| operand(f, Strength::Product)));
    let mut out = TokenStream::new();
    for (k, factor) in written.iter().enumerate() {
        if k > 0 {
            out.extend(quote!(*));
        }
        out.extend(factor.clone());
    }
    if written.is_empty() {
        out = quote!(1.0);
    }
    if coefficient < 0.0 {
        (quote!(-#out), Strength::Sum)
    } else {
        (out, Strength::Product)
    }
}

/// `a + b - c`: terms without a leading minus first, then the others subtracted (all of
/// them negative: the first keeps its minus). A sum after the first term keeps its
/// parentheses, so the printed order of additions is the one derived.
fn sum(terms: &[Expr]) -> TokenStream {
    let (plus, minus): (Vec<&Expr>, Vec<&Expr>) = terms.iter().partition(|t| !t.is_negative());
    let mut out = TokenStream::new();
    let later = |t: &Expr| match t {
        Expr::Sum(_) => operand(t, Strength::Product),
        _ => expr(t),
    };
    for (k, t) in plus.iter().enumerate() {
        if k == 0 {
            out.extend(expr(t));
        } else {
            let t = later(t);
            out.extend(quote!(+ #t));
        }
    }
    for (k, t) in minus.iter().enumerate() {
        if plus.is_empty() && k == 0 {
            out.extend(expr(t));
        } else {
            let magnitude = operand(&t.magnitude(), Strength::Product);
            out.extend(quote!(- #magnitude));
        }
    }
    out
}

/// `let name = value;`.
pub(super) fn binding(l: &Let) -> TokenStream {
    let (name, value) = (ident(&l.name), expr(&l.value));
    quote!(let #name = #value;)
}

/// The `let`s of segment `k` of `code`.
pub(super) fn segment(code: &Code, k: usize) -> TokenStream {
    code.segments
        .get(k)
        .into_iter()
        .flatten()
        .map(binding)
        .collect()
}

/// The sines and cosines the code reads, naming only those: one `sin_cos_all` for all
/// joints up to the last read (batched in vector registers), or one `sin_cos` when the
/// code reads a single joint.
pub(super) fn trig(code: &Code) -> TokenStream {
    let name = |prefix: &str, joint: usize, used: bool| {
        if used {
            format_ident!("{prefix}{}", joint + 1).into_token_stream()
        } else {
            quote!(_)
        }
    };
    if let [t] = code.trig.as_slice() {
        let (s, c) = (name("s", t.joint, t.sin), name("c", t.joint, t.cos));
        let index = Literal::usize_unsuffixed(t.joint);
        return quote!(let (#s, #c) = ::swingarm::math::sin_cos(q[#index]););
    }
    let Some(last) = code.trig.iter().map(|t| t.joint).max() else {
        return TokenStream::new();
    };
    let read = |joint: usize| code.trig.iter().find(|t| t.joint == joint);
    let (sines, cosines): (Vec<_>, Vec<_>) = (0..=last)
        .map(|j| {
            let t = read(j);
            (
                name("s", j, t.is_some_and(|t| t.sin)),
                name("c", j, t.is_some_and(|t| t.cos)),
            )
        })
        .unzip();
    quote!(let ([#(#sines,)* ..], [#(#cosines,)* ..]) = ::swingarm::math::sin_cos_all(q);)
}

/// The trig lines and every segment, in order: a function body's straight-line part.
pub(super) fn statements(code: &Code) -> TokenStream {
    let mut out = trig(code);
    for k in 0..code.segments.len() {
        out.extend(segment(code, k));
    }
    out
}
