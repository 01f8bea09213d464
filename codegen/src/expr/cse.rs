//! Pairwise common-subexpression elimination over n-ary sums and products.
//!
//! The arena shares equal nodes, but it flattens as it builds: `c1·c2·x` and `c1·c2·y`
//! share no node although both compute `c1·c2`, and `a + b` inside `a + b + c` is computed
//! twice. Here the nodes an entry point needs are copied into a [`Program`] whose sums and
//! products can nest, and the pair of operands that the most sums (or products) have in
//! common is repeatedly made a node of its own, until no pair occurs twice — the greedy
//! pairing of symbolic code generators' CSE passes. Each round saves `count − 1`
//! operations, so the result never costs more than the arena's form.

use std::cmp::Reverse;
use std::collections::{BinaryHeap, HashMap};

use super::{Arena, Id, Node};

/// The kind of an n-ary operation.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub(super) enum Kind {
    Add,
    Mul,
}

/// One operation of a [`Program`].
#[derive(Clone, Debug)]
pub(super) enum Op {
    /// A leaf of the arena: a constant, a sine or a cosine.
    Leaf(Id),
    /// A sum or product of at least two earlier operations (by index, sorted).
    Nary(Kind, Vec<usize>),
}

/// Straight-line operations: arena nodes first (index = arena position among the nodes
/// copied), then the shared pairs, each after its operands.
pub(super) struct Program {
    pub(super) ops: Vec<Op>,
    /// The operation computing each copied arena node.
    pub(super) of_arena: HashMap<Id, usize>,
}

impl Program {
    /// The nodes `order` lists (reachable, in arena order), copied.
    pub(super) fn new(arena: &Arena, order: &[Id]) -> Self {
        let mut of_arena = HashMap::with_capacity(order.len());
        let mut ops = Vec::with_capacity(order.len());
        for &id in order {
            let op = match arena.node(id) {
                Node::Add(children) => Op::Nary(Kind::Add, operands(&of_arena, children)),
                Node::Mul(children) => Op::Nary(Kind::Mul, operands(&of_arena, children)),
                Node::Num(_) | Node::Cos(_) | Node::Sin(_) | Node::Param(_) => Op::Leaf(id),
            };
            of_arena.insert(id, ops.len());
            ops.push(op);
        }
        Program { ops, of_arena }
    }

    /// Extracts shared pairs until none occurs twice, sums and products alike.
    pub(super) fn share_pairs(&mut self) {
        let mut index = PairIndex::default();
        let mut existing: HashMap<(Kind, usize, usize), usize> = HashMap::new();
        for (n, op) in self.ops.iter().enumerate() {
            if let Op::Nary(kind, args) = op {
                index.add(n, *kind, args);
                if let [a, b] = args[..] {
                    existing.entry((*kind, a, b)).or_insert(n);
                }
            }
        }
        while let Some(key) = index.best() {
            let (kind, a, b) = key;
            let mut created = false;
            let pair = *existing.entry(key).or_insert_with(|| {
                created = true;
                self.ops.push(Op::Nary(kind, vec![a, b]));
                self.ops.len() - 1
            });
            for n in index.holders(key) {
                let Some(Op::Nary(k, args)) = self.ops.get(n) else {
                    continue;
                };
                if n == pair || *k != kind || args.len() < 3 {
                    continue;
                }
                let Some(rest) = without_pair(args, a, b) else {
                    continue;
                };
                let old = args.clone();
                index.remove(kind, &old);
                let mut new = rest;
                new.push(pair);
                new.sort_unstable();
                index.add(n, kind, &new);
                self.ops[n] = Op::Nary(kind, new);
            }
            if created {
                index.add(pair, kind, &[a, b]);
            }
        }
    }

    /// The operations `roots` need, operands before users, deterministically.
    pub(super) fn order(&self, roots: &[usize]) -> Vec<usize> {
        let mut state = vec![0u8; self.ops.len()];
        let mut out = Vec::new();
        let mut starts: Vec<usize> = roots.to_vec();
        starts.sort_unstable();
        for start in starts {
            let mut stack = vec![(start, false)];
            while let Some((n, expanded)) = stack.pop() {
                if expanded {
                    state[n] = 2;
                    out.push(n);
                    continue;
                }
                if state[n] != 0 {
                    continue;
                }
                state[n] = 1;
                stack.push((n, true));
                if let Op::Nary(_, args) = &self.ops[n] {
                    stack.extend(
                        args.iter()
                            .rev()
                            .filter(|&&c| state[c] == 0)
                            .map(|&c| (c, false)),
                    );
                }
            }
        }
        out
    }
}

/// Arena children as program indices, sorted.
fn operands(of_arena: &HashMap<Id, usize>, children: &[Id]) -> Vec<usize> {
    let mut args: Vec<usize> = children
        .iter()
        .filter_map(|c| of_arena.get(c).copied())
        .collect();
    args.sort_unstable();
    args
}

/// `args` with one `a` and one `b` removed, if it holds both.
fn without_pair(args: &[usize], a: usize, b: usize) -> Option<Vec<usize>> {
    let mut rest = args.to_vec();
    let i = rest.iter().position(|&x| x == a)?;
    rest.remove(i);
    let j = rest.iter().position(|&x| x == b)?;
    rest.remove(j);
    Some(rest)
}

/// The distinct unordered operand pairs of one operation.
fn pairs(args: &[usize]) -> Vec<(usize, usize)> {
    let mut out = Vec::with_capacity(args.len() * args.len() / 2);
    for (i, &a) in args.iter().enumerate() {
        for &b in &args[i + 1..] {
            out.push((a.min(b), a.max(b)));
        }
    }
    out.sort_unstable();
    out.dedup();
    out
}

type Key = (Kind, usize, usize);

/// How many operations hold each pair, which ones (lazily pruned), and a heap of the
/// most frequent.
#[derive(Default)]
struct PairIndex {
    counts: HashMap<Key, usize>,
    holders: HashMap<Key, Vec<usize>>,
    heap: BinaryHeap<(usize, Reverse<Key>)>,
}

impl PairIndex {
    fn add(&mut self, n: usize, kind: Kind, args: &[usize]) {
        for (a, b) in pairs(args) {
            let key = (kind, a, b);
            let count = self.counts.entry(key).or_insert(0);
            *count += 1;
            self.heap.push((*count, Reverse(key)));
            self.holders.entry(key).or_default().push(n);
        }
    }

    fn remove(&mut self, kind: Kind, args: &[usize]) {
        for (a, b) in pairs(args) {
            if let Some(count) = self.counts.get_mut(&(kind, a, b)) {
                *count = count.saturating_sub(1);
            }
        }
    }

    /// The pair most operations hold, if at least two do (ties: the smallest key).
    fn best(&mut self) -> Option<Key> {
        while let Some((count, Reverse(key))) = self.heap.pop() {
            if self.counts.get(&key) != Some(&count) {
                continue;
            }
            if count < 2 {
                return None;
            }
            return Some(key);
        }
        None
    }

    fn holders(&self, key: Key) -> Vec<usize> {
        let mut holders = self.holders.get(&key).cloned().unwrap_or_default();
        holders.sort_unstable();
        holders.dedup();
        holders
    }
}
