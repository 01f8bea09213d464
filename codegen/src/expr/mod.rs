//! The expression arena: hash-consed, flat, children always before parents.
//!
//! An [`Id`] names a node of one [`Arena`]. Construction simplifies as it goes —
//! constants fold, sums and products flatten, like terms collect, exact zeros and ones
//! vanish — and a memo map returns the existing node for a structurally equal one, so
//! common subexpressions are shared by construction and topological order is the arena
//! order. Differentiation is exact and memoised. [`schedule`] turns the nodes an entry
//! point reads into straight-line [`Code`].

mod code;
mod cse;
mod schedule;

pub use code::{Code, Expr, Let, Name, Trig};
pub use schedule::{Names, Scope, Segment, schedule};

use std::collections::{BTreeMap, HashMap};

use crate::ring::Ring;

/// A node of an [`Arena`]; ordered by creation, so children compare below parents.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Id(u32);

impl Id {
    /// Position in the arena.
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// One node. Sums and products hold at least two children, sorted; a product's constant
/// factor, if any, comes first and is neither 0 nor 1.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Node {
    /// A finite constant, by its bits (`-0.0` is stored as `0.0`).
    Num(u64),
    /// `cos q_{k+1}`.
    Cos(u16),
    /// `sin q_{k+1}`.
    Sin(u16),
    /// Run-time parameter `p` ([`Arena::parameter`]): an input of the code, constant in
    /// every joint angle.
    Param(u16),
    /// A sum.
    Add(Box<[Id]>),
    /// A product.
    Mul(Box<[Id]>),
}

/// The arena of one derivation.
#[derive(Clone, Default)]
pub struct Arena {
    nodes: Vec<Node>,
    /// Per node, a bit per joint it depends on.
    deps: Vec<u64>,
    memo: HashMap<Node, Id>,
    derivatives: HashMap<(Id, u16), Id>,
    /// Whether some constant came out infinite or NaN (an overflow of the description's
    /// numbers); it is stored as 0 and [`Arena::overflowed`] says so.
    overflowed: bool,
    /// The names of the run-time parameters, by index: identifiers the code reads them
    /// by (`payload_mass`, `payload_com_x`).
    parameters: Vec<String>,
}

/// The variable a derivative is taken by: joint `k` is variable `k`, parameter `p`
/// variable `PARAMETER_BASE + p`, each one bit of a node's dependencies.
pub const PARAMETER_BASE: usize = crate::describe::MAX_JOINTS;

/// The most run-time parameters an arena holds (the bits left beside the joints'): a
/// payload and every link of the longest arm, four numbers each.
pub const MAX_PARAMETERS: usize = 64 - PARAMETER_BASE;

impl Arena {
    /// An empty arena.
    pub fn new() -> Self {
        Arena::default()
    }

    /// The node `id` names.
    pub fn node(&self, id: Id) -> &Node {
        &self.nodes[id.index()]
    }

    /// Whether a constant overflowed to infinity or NaN while the arena was built (see
    /// [`Arena::number`]); a derivation refuses such an arena.
    pub fn overflowed(&self) -> bool {
        self.overflowed
    }

    /// The number of nodes.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Whether the arena is empty.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// The constant `id` is, if it is one.
    pub fn constant(&self, id: Id) -> Option<f64> {
        match self.node(id) {
            Node::Num(bits) => Some(f64::from_bits(*bits)),
            _ => None,
        }
    }

    /// Whether `id` depends on joint `k` (zero-based).
    pub fn depends_on(&self, id: Id, k: usize) -> bool {
        self.deps[id.index()] & (1 << k) != 0
    }

    fn intern(&mut self, node: Node) -> Id {
        if let Some(&id) = self.memo.get(&node) {
            return id;
        }
        let id = Id(self.nodes.len() as u32);
        let deps = match &node {
            Node::Num(_) => 0,
            Node::Cos(k) | Node::Sin(k) => 1 << k,
            Node::Param(p) => 1 << (PARAMETER_BASE + usize::from(*p)),
            Node::Add(children) | Node::Mul(children) => {
                debug_assert!(
                    children.iter().all(|c| *c < id),
                    "children come before parents"
                );
                children
                    .iter()
                    .fold(0, |deps, c| deps | self.deps[c.index()])
            }
        };
        self.nodes.push(node.clone());
        self.deps.push(deps);
        self.memo.insert(node, id);
        id
    }

    /// Run-time parameter `name` (an identifier), the same node for the same name; the
    /// variable of its derivatives is [`Arena::parameter_variable`].
    pub fn parameter(&mut self, name: &str) -> Id {
        let p = match self.parameters.iter().position(|n| n == name) {
            Some(p) => p,
            None => {
                self.parameters.push(name.to_string());
                self.parameters.len() - 1
            }
        };
        assert!(p < MAX_PARAMETERS, "at most {MAX_PARAMETERS} parameters");
        self.intern(Node::Param(p as u16))
    }

    /// The name of parameter `p`.
    pub fn parameter_name(&self, p: usize) -> &str {
        &self.parameters[p]
    }

    /// The number of parameters.
    pub fn parameter_count(&self) -> usize {
        self.parameters.len()
    }

    /// The variable `∂/∂(parameter p)` is taken by in [`Arena::derivative`].
    pub fn parameter_variable(p: usize) -> usize {
        PARAMETER_BASE + p
    }

    /// The constant `value`. A value that is not finite (numbers too large for `f64`
    /// multiplied or added) is recorded, for [`Arena::overflowed`], and stands as 0: the
    /// arena is then not to be emitted.
    pub fn number(&mut self, value: f64) -> Id {
        if !value.is_finite() {
            self.overflowed = true;
        }
        let value = if value == 0.0 || !value.is_finite() {
            0.0
        } else {
            value
        };
        self.intern(Node::Num(value.to_bits()))
    }

    /// A product's constant factor and the rest (`None` for a bare constant).
    fn split_coefficient(&mut self, id: Id) -> (f64, Option<Id>) {
        match self.node(id).clone() {
            Node::Num(bits) => (f64::from_bits(bits), None),
            Node::Mul(children) => match self.constant(children[0]) {
                Some(c) => (c, Some(self.product_of(children[1..].to_vec()))),
                None => (1.0, Some(id)),
            },
            _ => (1.0, Some(id)),
        }
    }

    /// A product of non-constant, flattened factors (no coefficient).
    fn product_of(&mut self, mut factors: Vec<Id>) -> Id {
        factors.sort_unstable();
        match factors.len() {
            0 => self.number(1.0),
            1 => factors[0],
            _ => self.intern(Node::Mul(factors.into())),
        }
    }

    /// `Σ terms`, flattened, with like terms collected.
    pub fn sum(&mut self, terms: &[Id]) -> Id {
        let mut flat = Vec::with_capacity(terms.len());
        for &t in terms {
            match self.node(t) {
                Node::Add(children) => flat.extend_from_slice(children),
                _ => flat.push(t),
            }
        }
        let mut collected: BTreeMap<Option<Id>, f64> = BTreeMap::new();
        for t in flat {
            let (c, base) = self.split_coefficient(t);
            *collected.entry(base).or_insert(0.0) += c;
        }
        let mut out: Vec<Id> = Vec::with_capacity(collected.len());
        for (base, c) in collected {
            if c == 0.0 {
                continue;
            }
            out.push(match base {
                None => self.number(c),
                Some(base) => self.scaled(c, base),
            });
        }
        out.sort_unstable();
        match out.len() {
            0 => self.number(0.0),
            1 => out[0],
            _ => self.intern(Node::Add(out.into())),
        }
    }

    /// `c · base` for a `base` without a coefficient.
    fn scaled(&mut self, c: f64, base: Id) -> Id {
        if c == 1.0 {
            return base;
        }
        let coefficient = self.number(c);
        let mut children = vec![coefficient];
        match self.node(base) {
            Node::Mul(factors) => children.extend_from_slice(factors),
            _ => children.push(base),
        }
        self.intern(Node::Mul(children.into()))
    }

    /// `Π factors`, flattened, constants folded; a zero factor gives 0.
    pub fn product(&mut self, factors: &[Id]) -> Id {
        let mut c = 1.0;
        let mut rest = Vec::with_capacity(factors.len());
        for &f in factors {
            match self.node(f) {
                Node::Num(bits) => c *= f64::from_bits(*bits),
                Node::Mul(children) => {
                    for &child in children.iter() {
                        match self.constant(child) {
                            Some(k) => c *= k,
                            None => rest.push(child),
                        }
                    }
                }
                _ => rest.push(f),
            }
        }
        if c == 0.0 {
            return self.number(0.0);
        }
        let base = self.product_of(rest);
        if self.constant(base).is_some() {
            self.number(c)
        } else {
            self.scaled(c, base)
        }
    }

    /// `∂id/∂q_{k+1}`, exact and memoised; for `k` from [`PARAMETER_BASE`] on, the
    /// partial by parameter `k − PARAMETER_BASE`.
    pub fn derivative(&mut self, id: Id, k: usize) -> Id {
        if !self.depends_on(id, k) {
            return self.number(0.0);
        }
        if let Some(&d) = self.derivatives.get(&(id, k as u16)) {
            return d;
        }
        let d = match self.node(id).clone() {
            Node::Num(_) => self.number(0.0),
            Node::Cos(j) => {
                let s = self.intern(Node::Sin(j));
                self.scaled(-1.0, s)
            }
            Node::Sin(j) => self.intern(Node::Cos(j)),
            // It depends on variable `k`, so it is that parameter.
            Node::Param(_) => self.number(1.0),
            Node::Add(children) => {
                let terms: Vec<Id> = children.iter().map(|&c| self.derivative(c, k)).collect();
                self.sum(&terms)
            }
            Node::Mul(children) => {
                let mut terms = Vec::new();
                for (i, &child) in children.iter().enumerate() {
                    if !self.depends_on(child, k) {
                        continue;
                    }
                    let mut factors: Vec<Id> = children
                        .iter()
                        .enumerate()
                        .filter(|&(l, _)| l != i)
                        .map(|(_, &f)| f)
                        .collect();
                    factors.push(self.derivative(child, k));
                    terms.push(self.product(&factors));
                }
                self.sum(&terms)
            }
        };
        self.derivatives.insert((id, k as u16), d);
        d
    }

    /// The value of every node at `q` (zero-based joints), in arena order; every
    /// parameter 0.
    pub fn evaluate(&self, q: &[f64]) -> Vec<f64> {
        self.evaluate_with(q, &[])
    }

    /// The value of every node at `q` with parameter `p` at `parameters[p]` (0 beyond
    /// the slice), in arena order.
    pub fn evaluate_with(&self, q: &[f64], parameters: &[f64]) -> Vec<f64> {
        let mut values = Vec::with_capacity(self.nodes.len());
        for node in &self.nodes {
            let v = match node {
                Node::Num(bits) => f64::from_bits(*bits),
                Node::Cos(k) => q[*k as usize].cos(),
                Node::Sin(k) => q[*k as usize].sin(),
                Node::Param(p) => parameters.get(usize::from(*p)).copied().unwrap_or(0.0),
                Node::Add(children) => children.iter().map(|c| values[c.index()]).sum(),
                Node::Mul(children) => children.iter().map(|c| values[c.index()]).product(),
            };
            values.push(v);
        }
        values
    }

    /// The arithmetic operations needed to compute `roots` once, sharing every node: the
    /// binary operations as written (an n-ary sum costs n − 1, a product one fewer than
    /// its factors and its coefficient unless that is ±1; a negation is free), as
    /// [`Expr::operations`] counts them. Sines and cosines are not counted.
    pub fn operation_count(&self, roots: &[Id]) -> usize {
        self.reachable(roots)
            .iter()
            .map(|&id| self.own_operations(id))
            .sum()
    }

    /// The binary operations node `id` itself performs as written.
    fn own_operations(&self, id: Id) -> usize {
        match self.node(id) {
            Node::Add(children) => children.len() - 1,
            Node::Mul(children) => {
                let unit = self.constant(children[0]).is_some_and(|c| c.abs() == 1.0);
                children.len() - 1 - usize::from(unit)
            }
            _ => 0,
        }
    }

    /// The operations `roots` would cost written out as trees, nothing shared: the size
    /// before common-subexpression elimination.
    pub fn tree_operation_count(&self, roots: &[Id]) -> u64 {
        let mut cost = vec![0u64; self.nodes.len()];
        for (i, node) in self.nodes.iter().enumerate() {
            if let Node::Add(children) | Node::Mul(children) = node {
                let own = self.own_operations(Id(i as u32)) as u64;
                cost[i] = children
                    .iter()
                    .fold(own, |sum, c| sum.saturating_add(cost[c.index()]));
            }
        }
        roots
            .iter()
            .fold(0u64, |sum, r| sum.saturating_add(cost[r.index()]))
    }

    /// The nodes `roots` reach, in arena (topological) order.
    pub fn reachable(&self, roots: &[Id]) -> Vec<Id> {
        let mut seen = vec![false; self.nodes.len()];
        let mut stack: Vec<Id> = roots.to_vec();
        while let Some(id) = stack.pop() {
            if std::mem::replace(&mut seen[id.index()], true) {
                continue;
            }
            if let Node::Add(children) | Node::Mul(children) = self.node(id) {
                stack.extend(children.iter().copied());
            }
        }
        (0..self.nodes.len())
            .filter(|&i| seen[i])
            .map(|i| Id(i as u32))
            .collect()
    }
}

impl Ring for Arena {
    type Expr = Id;

    fn num(&mut self, value: f64) -> Id {
        self.number(value)
    }

    fn cos(&mut self, joint: usize) -> Id {
        self.intern(Node::Cos(joint as u16))
    }

    fn sin(&mut self, joint: usize) -> Id {
        self.intern(Node::Sin(joint as u16))
    }

    fn add(&mut self, a: &Id, b: &Id) -> Id {
        self.sum(&[*a, *b])
    }

    /// `a − b`, exactly zero for the same node (a sum minus itself is not collected term
    /// by term: the negated sum is one term; a tip frame at the last joint's origin
    /// subtracts an origin from itself in the Jacobian).
    fn sub(&mut self, a: &Id, b: &Id) -> Id {
        if a == b {
            return self.number(0.0);
        }
        let minus_b = self.neg(b);
        self.add(a, &minus_b)
    }

    fn mul(&mut self, a: &Id, b: &Id) -> Id {
        self.product(&[*a, *b])
    }

    fn diff(&mut self, a: &Id, joint: usize) -> Id {
        self.derivative(*a, joint)
    }
}
