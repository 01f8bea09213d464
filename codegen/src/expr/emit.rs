//! Straight-line Rust for a set of arena roots: one `sin_cos` per joint used, a `let`
//! per shared node (named by its arena index, so output is deterministic), and nodes used
//! once inlined into their single parent.

use proc_macro2::{Literal, TokenStream};
use quote::{ToTokens as _, format_ident, quote};

use super::cse::{Kind, Op, Program};
use super::{Arena, Id, Node};

/// The statements computing some roots, and how to name each root afterwards.
pub struct Emitted {
    /// The statements of each segment ([`emit_segments`]; one for [`emit_block`]),
    /// sines and cosines in the first.
    pub segments: Vec<TokenStream>,
    /// Whether the statements read the configuration `q`.
    pub reads_q: bool,
    names: Vec<Option<TokenStream>>,
    /// Arithmetic operations the statements perform (an n-ary sum or product costs
    /// n − 1; sines and cosines not counted), after sharing pairs.
    pub operations: usize,
}

impl Emitted {
    /// Every `let` statement, sines and cosines first: the segments in order.
    pub fn statements(&self) -> TokenStream {
        self.segments.iter().cloned().collect()
    }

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

/// Where a segment's statements go: at the top level of the function, or inside a block
/// (a branch) of their own, where only later segments of the same block see them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scope {
    /// Visible to every later segment.
    Outside,
    /// Inside block `k`: visible to later segments of block `k` only.
    Inside(usize),
}

/// Roots the caller's code reads at one point of an entry point, and where that code is.
#[derive(Clone, Debug)]
pub struct Segment {
    /// The nodes read.
    pub roots: Vec<Id>,
    /// Where.
    pub scope: Scope,
}

/// Emits the statements computing `roots` from `q: [f64; N]`, after pairwise
/// common-subexpression elimination ([`Program::share_pairs`]).
pub fn emit_block(arena: &Arena, roots: &[Id]) -> Emitted {
    emit_segments(
        arena,
        &[Segment {
            roots: roots.to_vec(),
            scope: Scope::Outside,
        }],
    )
}

/// Emits the statements computing each segment's roots, each node as late as it can be:
/// in the first segment that reads it if only segments of that one block read it, else
/// in the `Outside` segment before the first block that does (or the first segment).
/// Values live briefly, so few spill to the stack. The caller places
/// `segments[k]` before the code reading segment `k`'s roots.
pub fn emit_segments(arena: &Arena, segments: &[Segment]) -> Emitted {
    let all_roots: Vec<Id> = segments
        .iter()
        .flat_map(|s| s.roots.iter().copied())
        .collect();
    let mut program = Program::new(arena, &arena.reachable(&all_roots));
    program.share_pairs();
    let op = |id: &Id| program.of_arena.get(id).copied();
    let root_ops: Vec<usize> = all_roots.iter().filter_map(op).collect();
    let order = program.order(&root_ops);
    // Per operation: the first segment reading it, and the block all its readers are in.
    let mut first: Vec<Option<usize>> = vec![None; program.ops.len()];
    let mut block: Vec<Option<Scope>> = vec![None; program.ops.len()];
    let meet = |n: usize,
                segment: usize,
                scope: Scope,
                first: &mut [Option<usize>],
                block: &mut [Option<Scope>]| {
        first[n] = Some(first[n].map_or(segment, |f| f.min(segment)));
        block[n] = Some(match block[n] {
            None => scope,
            Some(b) if b == scope => b,
            Some(_) => Scope::Outside,
        });
    };
    for (k, segment) in segments.iter().enumerate() {
        for n in segment.roots.iter().filter_map(op) {
            meet(n, k, segment.scope, &mut first, &mut block);
        }
    }
    for &n in order.iter().rev() {
        if let (Some(f), Some(scope), Op::Nary(_, args)) = (first[n], block[n], &program.ops[n]) {
            for &c in args {
                meet(c, f, scope, &mut first, &mut block);
            }
        }
    }
    // The segment each operation is emitted in: its first reader's, if all its readers
    // are in one block; else the last `Outside` segment up to its first reader.
    let placed = |n: usize| match (first[n], block[n]) {
        (Some(f), Some(Scope::Inside(_))) => f,
        (Some(f), _) => (0..=f)
            .rev()
            .find(|&j| segments.get(j).is_some_and(|s| s.scope == Scope::Outside))
            .unwrap_or(0),
        _ => 0,
    };
    let mut uses = vec![0usize; program.ops.len()];
    let mut operations = 0;
    for &n in &order {
        if let Op::Nary(_, args) = &program.ops[n] {
            operations += args.len() - 1;
            for &c in args {
                uses[c] += 1;
            }
        }
    }
    for &root in &root_ops {
        uses[root] += 2;
    }
    let leaf = |n: usize| match program.ops.get(n) {
        Some(Op::Leaf(id)) => Some(arena.node(*id)),
        _ => None,
    };
    let mut out: Vec<TokenStream> = vec![TokenStream::new(); segments.len().max(1)];
    // One sin_cos per joint, naming only what is used, at the top.
    let trig: Vec<(u16, bool)> = order
        .iter()
        .filter_map(|&n| match leaf(n) {
            Some(Node::Cos(k)) => Some((*k, false)),
            Some(Node::Sin(k)) => Some((*k, true)),
            _ => None,
        })
        .collect();
    let mut joints: Vec<u16> = trig.iter().map(|&(k, _)| k).collect();
    joints.sort_unstable();
    joints.dedup();
    let reads_q = !joints.is_empty();
    for k in joints {
        let has = |want_sin: bool| trig.contains(&(k, want_sin));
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
        out[0].extend(quote!(let (#s, #c) = ::swingarm::math::sin_cos(q[#index]);));
    }
    let mut exprs: Vec<Option<(TokenStream, Strength)>> = vec![None; program.ops.len()];
    for &n in &order {
        let (tokens, strength) = expression(arena, &program, n, &exprs);
        let constant = matches!(leaf(n), Some(Node::Num(_)));
        if uses[n] > 1 && strength != Strength::Atom && !constant {
            let name = format_ident!("t{}", n);
            if let Some(segment) = out.get_mut(placed(n)) {
                segment.extend(quote!(let #name = #tokens;));
            }
            exprs[n] = Some((quote!(#name), Strength::Atom));
        } else {
            exprs[n] = Some((tokens, strength));
        }
    }
    let mut names: Vec<Option<TokenStream>> = vec![None; arena.len()];
    for (id, &n) in &program.of_arena {
        names[id.index()] = exprs[n].as_ref().map(|(t, _)| t.clone());
    }
    Emitted {
        segments: out,
        reads_q,
        names,
        operations,
    }
}

/// The expression of one operation, its operands already named or inlined.
fn expression(
    arena: &Arena,
    program: &Program,
    n: usize,
    exprs: &[Option<(TokenStream, Strength)>],
) -> (TokenStream, Strength) {
    let child = |c: usize| {
        exprs[c]
            .clone()
            .unwrap_or_else(|| (quote!(0.0), Strength::Atom))
    };
    let constant = |c: usize| match program.ops.get(c) {
        Some(Op::Leaf(id)) => arena.constant(*id),
        _ => None,
    };
    match &program.ops[n] {
        Op::Leaf(id) => match arena.node(*id) {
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
            Node::Add(_) | Node::Mul(_) => (quote!(0.0), Strength::Atom),
        },
        Op::Nary(Kind::Mul, args) => {
            let coefficient = args.iter().find_map(|&c| constant(c).map(|v| (c, v)));
            let (sign, magnitude) = match coefficient {
                Some((_, c)) => (c < 0.0, Some(c.abs())),
                None => (false, None),
            };
            let mut factors: Vec<TokenStream> = Vec::new();
            if let Some(m) = magnitude.filter(|&m| m != 1.0) {
                factors.push(literal(m));
            }
            for &c in args {
                if coefficient.is_some_and(|(k, _)| k == c) {
                    continue;
                }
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
        Op::Nary(Kind::Add, args) => {
            let mut out = TokenStream::new();
            // Terms without a leading minus first, so a sum reads `a + b - c`.
            let (plus, minus): (Vec<TokenStream>, Vec<TokenStream>) = {
                let terms: Vec<TokenStream> = args.iter().map(|&c| child(c).0).collect();
                let (p, m): (Vec<_>, Vec<_>) =
                    terms.into_iter().partition(|t| strip_minus(t).is_none());
                (p, m)
            };
            for (i, t) in plus.iter().enumerate() {
                if i == 0 {
                    out.extend(t.clone());
                } else {
                    out.extend(quote!(+ #t));
                }
            }
            for (i, t) in minus.iter().enumerate() {
                match strip_minus(t) {
                    Some(magnitude) if !(plus.is_empty() && i == 0) => {
                        out.extend(quote!(- #magnitude));
                    }
                    _ => out.extend(t.clone()),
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
