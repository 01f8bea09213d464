//! Straight-line Rust for a set of arena roots: one `sin_cos` per joint used, a `let`
//! per shared node (named by its arena index, so output is deterministic), and nodes used
//! once inlined into their single parent.

use proc_macro2::{Literal, TokenStream};
use quote::{ToTokens as _, format_ident, quote};

use super::{Arena, Id, Node};

/// The statements computing some roots, and how to name each root afterwards.
pub struct Emitted {
    /// `let` statements, sines and cosines first.
    pub statements: TokenStream,
    /// Whether the statements read the configuration `q`.
    pub reads_q: bool,
    names: Vec<Option<TokenStream>>,
}

impl Emitted {
    /// The expression standing for `id` (a root passed to [`emit_block`]).
    pub fn value(&self, id: Id) -> TokenStream {
        self.names
            .get(id.index())
            .cloned()
            .flatten()
            .unwrap_or_else(|| quote!(0.0))
    }
}

/// Binding strength of an emitted expression, to parenthesise only where needed.
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Strength {
    Sum,
    Product,
    Atom,
}

/// A non-negative float literal (signs are emitted as operators).
fn literal(value: f64) -> TokenStream {
    let lit = Literal::f64_unsuffixed(value.abs());
    if value < 0.0 {
        quote!(-#lit)
    } else {
        quote!(#lit)
    }
}

/// Emits the statements computing `roots` from `q: [f64; N]`.
pub fn emit_block(arena: &Arena, roots: &[Id]) -> Emitted {
    let order = arena.reachable(roots);
    let mut uses = vec![0usize; arena.len()];
    for &id in &order {
        if let Node::Add(children) | Node::Mul(children) = arena.node(id) {
            for c in children.iter() {
                uses[c.index()] += 1;
            }
        }
    }
    for root in roots {
        uses[root.index()] += 2;
    }
    let mut statements = TokenStream::new();
    // One sin_cos per joint, naming only what is used.
    let joints = order.iter().filter_map(|&id| match arena.node(id) {
        Node::Cos(k) | Node::Sin(k) => Some(*k),
        _ => None,
    });
    let mut joints: Vec<u16> = joints.collect();
    joints.sort_unstable();
    joints.dedup();
    let reads_q = !joints.is_empty();
    for k in joints {
        let has = |want_sin: bool| {
            order.iter().any(|&id| match arena.node(id) {
                Node::Sin(j) => want_sin && *j == k,
                Node::Cos(j) => !want_sin && *j == k,
                _ => false,
            })
        };
        let s = if has(true) {
            format_ident!("s{}", k + 1).into_token_stream()
        } else {
            quote!(_)
        };
        let c = if has(false) {
            format_ident!("c{}", k + 1).into_token_stream()
        } else {
            quote!(_)
        };
        let index = Literal::usize_unsuffixed(k as usize);
        statements.extend(quote!(let (#s, #c) = ::swingarm::math::sin_cos(q[#index]);));
    }
    let mut exprs: Vec<Option<(TokenStream, Strength)>> = vec![None; arena.len()];
    let mut names: Vec<Option<TokenStream>> = vec![None; arena.len()];
    for &id in &order {
        let (tokens, strength) = expression(arena, id, &exprs);
        let constant = matches!(arena.node(id), Node::Num(_));
        if uses[id.index()] > 1 && strength != Strength::Atom && !constant {
            let name = format_ident!("t{}", id.index());
            statements.extend(quote!(let #name = #tokens;));
            exprs[id.index()] = Some((quote!(#name), Strength::Atom));
        } else {
            exprs[id.index()] = Some((tokens, strength));
        }
        names[id.index()] = exprs[id.index()].as_ref().map(|(t, _)| t.clone());
    }
    Emitted {
        statements,
        reads_q,
        names,
    }
}

/// The expression of one node, its children already named or inlined.
fn expression(
    arena: &Arena,
    id: Id,
    exprs: &[Option<(TokenStream, Strength)>],
) -> (TokenStream, Strength) {
    let child = |c: &Id| {
        exprs[c.index()]
            .clone()
            .unwrap_or_else(|| (quote!(0.0), Strength::Atom))
    };
    match arena.node(id) {
        Node::Num(bits) => {
            let v = f64::from_bits(*bits);
            (
                literal(v),
                if v < 0.0 {
                    Strength::Sum
                } else {
                    Strength::Atom
                },
            )
        }
        Node::Cos(k) => (
            format_ident!("c{}", k + 1).into_token_stream(),
            Strength::Atom,
        ),
        Node::Sin(k) => (
            format_ident!("s{}", k + 1).into_token_stream(),
            Strength::Atom,
        ),
        Node::Mul(children) => {
            let (sign, magnitude, rest) = match arena.constant(children[0]) {
                Some(c) => (c < 0.0, Some(c.abs()), &children[1..]),
                None => (false, None, &children[..]),
            };
            let mut factors: Vec<TokenStream> = Vec::new();
            if let Some(m) = magnitude.filter(|&m| m != 1.0) {
                factors.push(literal(m));
            }
            for c in rest {
                let (t, s) = child(c);
                factors.push(if s < Strength::Product {
                    quote!((#t))
                } else {
                    t
                });
            }
            let product = join(&factors, quote!(*)).unwrap_or_else(|| quote!(1.0));
            if sign {
                (quote!(-#product), Strength::Sum)
            } else {
                (product, Strength::Product)
            }
        }
        Node::Add(children) => {
            let mut out = TokenStream::new();
            for (n, c) in children.iter().enumerate() {
                let (t, _) = child(c);
                match (n, strip_minus(&t)) {
                    (0, _) => out.extend(t),
                    // A term that starts with its own minus reads as `a - b`.
                    (_, Some(magnitude)) => out.extend(quote!(- #magnitude)),
                    (_, None) => out.extend(quote!(+ #t)),
                }
            }
            (out, Strength::Sum)
        }
    }
}

/// `a * b * …`.
fn join(items: &[TokenStream], separator: TokenStream) -> Option<TokenStream> {
    let (first, rest) = items.split_first()?;
    let mut out = first.clone();
    for item in rest {
        out.extend(separator.clone());
        out.extend(item.clone());
    }
    Some(out)
}

/// `t` without its leading `-`, if it has one.
fn strip_minus(t: &TokenStream) -> Option<TokenStream> {
    let mut tokens = t.clone().into_iter();
    match tokens.next() {
        Some(proc_macro2::TokenTree::Punct(p)) if p.as_char() == '-' => Some(tokens.collect()),
        _ => None,
    }
}
