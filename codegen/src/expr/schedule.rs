//! Scheduling: arena roots to straight-line [`Code`] — pairwise common-subexpression
//! elimination ([`Program::share_pairs`]), each node placed in the segment of its first
//! reader, bound to a name where it is read more than once, is a root or is a quantity
//! the paper names, and inlined into its one reader otherwise.
//!
//! Names are stable: a named quantity keeps its name (`u1_j2`), and an anonymous node is
//! numbered by a hash of what it computes (`t3fa2b1`: its operation and, recursively, its
//! operands), so the same subexpression has the same name in every entry point and an
//! edit of the description renames only the nodes whose values it changes.

use std::collections::{BTreeMap, HashMap};

use super::code::{Code, Expr, Let, Name, Trig};
use super::cse::{Kind, Op, Program};
use super::{Arena, Id, Node};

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

impl Segment {
    /// Roots read at the top level.
    pub fn outside(roots: Vec<Id>) -> Segment {
        Segment {
            roots,
            scope: Scope::Outside,
        }
    }
}

/// The names of the quantities the paper names, by node.
pub type Names = HashMap<Id, Name>;

/// Schedules the nodes `segments` read: each as late as it can be, in the first segment
/// that reads it if only segments of that one block read it, else in the `Outside`
/// segment before the first block that does (or the first segment). Values live
/// briefly, so few spill to the stack. The caller places `segments[k]` before the code
/// reading segment `k`'s roots.
pub fn schedule(arena: &Arena, segments: &[Segment], names: &Names) -> Code {
    let all_roots: Vec<Id> = segments
        .iter()
        .flat_map(|s| s.roots.iter().copied())
        .collect();
    let mut program = Program::new(arena, &arena.reachable(&all_roots));
    program.share_pairs();
    let op = |id: &Id| program.of_arena.get(id).copied();
    let root_ops: Vec<usize> = all_roots.iter().filter_map(op).collect();
    let order = program.order(&root_ops);
    let placed = placement(&program, &order, segments, &op);
    let mut arena_of: Vec<Option<Id>> = vec![None; program.ops.len()];
    for (&id, &n) in &program.of_arena {
        arena_of[n] = Some(id);
    }
    // An operation is bound to a name when the caller reads it (a root: it may read it
    // more than once, in other scopes), when several operations read it, or when it is a
    // named quantity; otherwise it is written inline where it is read.
    let mut readers = vec![0usize; program.ops.len()];
    for &n in &order {
        if let Op::Nary(_, args) = &program.ops[n] {
            for &c in args {
                readers[c] += 1;
            }
        }
    }
    let mut bound = vec![false; program.ops.len()];
    for &n in &order {
        let named = arena_of[n].is_some_and(|id| names.contains_key(&id));
        bound[n] = matches!(program.ops[n], Op::Nary(..)) && (readers[n] > 1 || named);
    }
    for &n in &root_ops {
        bound[n] = matches!(program.ops[n], Op::Nary(..));
    }
    let hashes = Hashes::new(arena, &program, &arena_of, &order);
    let bound_ops: Vec<usize> = order.iter().copied().filter(|&n| bound[n]).collect();
    let given = |n: usize| arena_of[n].and_then(|id| names.get(&id)).cloned();
    let op_names = anonymous_names(&bound_ops, &hashes, &given);
    let mut out: Vec<Vec<Let>> = vec![Vec::new(); segments.len().max(1)];
    // Filled in `order`, operands before their readers; every root is in `order`.
    let mut exprs: HashMap<usize, Expr> = HashMap::with_capacity(order.len());
    for &n in &order {
        let expr = expression(arena, &program, n, &exprs);
        let expr = match op_names.get(&n) {
            Some(name) => {
                out[placed[n]].push(Let::new(name.clone(), expr));
                Expr::var(name)
            }
            None => expr,
        };
        exprs.insert(n, expr);
    }
    let roots = segments
        .iter()
        .map(|s| {
            (s.roots.iter())
                .map(|id| exprs[&program.of_arena[id]].clone())
                .collect()
        })
        .collect();
    Code {
        trig: trig_used(arena, &program, &order),
        segments: out,
        roots,
    }
}

/// The segment each operation is emitted in: its first reader's, if all its readers are
/// in one block; else the last `Outside` segment up to its first reader.
fn placement(
    program: &Program,
    order: &[usize],
    segments: &[Segment],
    op: &dyn Fn(&Id) -> Option<usize>,
) -> Vec<usize> {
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
    (0..program.ops.len())
        .map(|n| match (first[n], block[n]) {
            (Some(f), Some(Scope::Inside(_))) => f,
            (Some(f), _) => (0..=f)
                .rev()
                .find(|&j| segments.get(j).is_some_and(|s| s.scope == Scope::Outside))
                .unwrap_or(0),
            _ => 0,
        })
        .collect()
}

/// The sines and cosines `order` reads, by joint.
fn trig_used(arena: &Arena, program: &Program, order: &[usize]) -> Vec<Trig> {
    let mut used: BTreeMap<usize, Trig> = BTreeMap::new();
    for &n in order {
        let Some(Op::Leaf(id)) = program.ops.get(n) else {
            continue;
        };
        let (joint, sin) = match arena.node(*id) {
            Node::Cos(k) => (usize::from(*k), false),
            Node::Sin(k) => (usize::from(*k), true),
            _ => continue,
        };
        let entry = used.entry(joint).or_insert(Trig {
            joint,
            sin: false,
            cos: false,
        });
        if sin {
            entry.sin = true;
        } else {
            entry.cos = true;
        }
    }
    used.into_values().collect()
}

/// The expression of one operation, its operands already named or inlined.
fn expression(arena: &Arena, program: &Program, n: usize, exprs: &HashMap<usize, Expr>) -> Expr {
    let child = |c: usize| exprs[&c].clone();
    let constant = |c: usize| match program.ops.get(c) {
        Some(Op::Leaf(id)) => arena.constant(*id),
        _ => None,
    };
    match &program.ops[n] {
        Op::Leaf(id) => match arena.node(*id) {
            Node::Num(bits) => Expr::Number(f64::from_bits(*bits)),
            Node::Cos(k) => Expr::Cos(usize::from(*k)),
            Node::Sin(k) => Expr::Sin(usize::from(*k)),
            // A parameter is an input the entry point binds by its name.
            Node::Param(p) => Expr::Var(Name::new(arena.parameter_name(usize::from(*p)))),
            Node::Add(_) | Node::Mul(_) => unreachable!("a leaf is a constant, a sine or a cosine"),
        },
        Op::Nary(Kind::Mul, args) => {
            let coefficient = args.iter().find_map(|&c| constant(c).map(|v| (c, v)));
            let factors = (args.iter())
                .filter(|&&c| coefficient.is_none_or(|(k, _)| k != c))
                .map(|&c| child(c))
                .collect();
            Expr::product(coefficient.map_or(1.0, |(_, v)| v), factors)
        }
        Op::Nary(Kind::Add, args) => Expr::Sum(args.iter().map(|&c| child(c)).collect()),
    }
}

/// Structural hashes of a program's operations: of the arena node an operation computes
/// (its children's hashes, unordered), or for a shared pair of the operands it adds or
/// multiplies once flattened, so that equal values hash equally in every entry point.
struct Hashes {
    of_op: Vec<u64>,
}

impl Hashes {
    fn new(arena: &Arena, program: &Program, arena_of: &[Option<Id>], order: &[usize]) -> Self {
        let mut of_node: HashMap<Id, u64> = HashMap::new();
        let mut node_hash = |id: Id| node_hash(arena, id, &mut of_node);
        let mut of_op = vec![0u64; program.ops.len()];
        // Operands come before their readers in `order`.
        for &n in order {
            of_op[n] = match (arena_of[n], &program.ops[n]) {
                (Some(id), _) => node_hash(id),
                (None, Op::Leaf(id)) => node_hash(*id),
                (None, Op::Nary(kind, args)) => {
                    let mut terms = Vec::new();
                    for &c in args {
                        flattened(program, *kind, c, arena_of, &mut terms);
                    }
                    let hashes = terms.iter().map(|&t| of_op[t]).collect();
                    combine(kind_tag(*kind), hashes)
                }
            };
        }
        Hashes { of_op }
    }
}

/// The operands of `c` as one n-ary operation of `kind`: itself, or, for a shared pair
/// of the same kind, its operands in turn.
fn flattened(
    program: &Program,
    kind: Kind,
    c: usize,
    arena_of: &[Option<Id>],
    out: &mut Vec<usize>,
) {
    match &program.ops[c] {
        Op::Nary(k, args) if *k == kind && arena_of[c].is_none() => {
            for &a in args {
                flattened(program, kind, a, arena_of, out);
            }
        }
        _ => out.push(c),
    }
}

fn kind_tag(kind: Kind) -> u64 {
    match kind {
        Kind::Add => 4,
        Kind::Mul => 5,
    }
}

/// The hash of arena node `id`, memoised.
fn node_hash(arena: &Arena, id: Id, memo: &mut HashMap<Id, u64>) -> u64 {
    if let Some(&h) = memo.get(&id) {
        return h;
    }
    let h = match arena.node(id) {
        Node::Num(bits) => combine(1, vec![*bits]),
        Node::Cos(k) => combine(2, vec![u64::from(*k)]),
        Node::Sin(k) => combine(3, vec![u64::from(*k)]),
        Node::Param(p) => combine(6, vec![u64::from(*p)]),
        Node::Add(children) | Node::Mul(children) => {
            let tag = if matches!(arena.node(id), Node::Add(_)) {
                4
            } else {
                5
            };
            let hashes = children
                .iter()
                .map(|&c| node_hash(arena, c, memo))
                .collect();
            combine(tag, hashes)
        }
    };
    memo.insert(id, h);
    h
}

/// FNV-1a over a tag and a multiset of words (sorted, so operand order does not matter).
fn combine(tag: u64, mut words: Vec<u64>) -> u64 {
    const OFFSET: u64 = 0xcbf2_9ce4_8422_2325;
    const PRIME: u64 = 0x0000_0100_0000_01b3;
    words.sort_unstable();
    let mut h = OFFSET;
    for word in std::iter::once(tag).chain(words) {
        for byte in word.to_le_bytes() {
            h ^= u64::from(byte);
            h = h.wrapping_mul(PRIME);
        }
    }
    h
}

/// The name of every bound operation: its quantity's name, or `t` and the leading hex
/// digits of its hash — six, or more where two anonymous operations of this code share
/// six; equal hashes (one value computed twice) are told apart by a suffix in order.
fn anonymous_names(
    bound: &[usize],
    hashes: &Hashes,
    given: &dyn Fn(usize) -> Option<Name>,
) -> HashMap<usize, Name> {
    let mut out = HashMap::with_capacity(bound.len());
    let mut anonymous: BTreeMap<u64, Vec<usize>> = BTreeMap::new();
    for &n in bound {
        match given(n) {
            Some(name) => {
                out.insert(n, name);
            }
            None => anonymous.entry(hashes.of_op[n]).or_default().push(n),
        }
    }
    let prefix = |h: u64, digits: u32| h >> (64 - 4 * digits);
    const WIDTHS: [u32; 3] = [6, 10, 16];
    let counts: Vec<HashMap<u64, usize>> = WIDTHS
        .iter()
        .map(|&d| {
            let mut count = HashMap::new();
            for &h in anonymous.keys() {
                *count.entry(prefix(h, d)).or_insert(0) += 1;
            }
            count
        })
        .collect();
    let width = |h: u64| {
        (WIDTHS.iter().zip(&counts))
            .find(|(d, count)| count.get(&prefix(h, **d)) == Some(&1))
            .map_or(16, |(d, _)| *d)
    };
    for (&h, ops) in &anonymous {
        let digits = width(h) as usize;
        let base = format!("t{:0digits$x}", prefix(h, digits as u32));
        for (k, &n) in ops.iter().enumerate() {
            let text = if k == 0 {
                base.clone()
            } else {
                format!("{base}_{}", k + 1)
            };
            out.insert(n, Name::new(text));
        }
    }
    out
}
