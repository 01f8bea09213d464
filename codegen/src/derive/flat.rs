//! The flat entry points (`values_into`, `gradients_into`, `hessians_into`: every
//! joint; `value_joint_i_into` and its kin: one joint): swing angles, gradients and
//! Hessians written into plain row-major arrays, the form a controller or a C caller
//! wants.
//!
//! The swing angle is classified from `u_i1`, `u_i2` (Eqs. 4–7) as everywhere; its
//! derivatives use the structure of Eq. 6. With `G = g_x + i g_y` the upward gravity
//! direction and `S = s*_x + i s*_y` the first moment, both in frame `i − 1`,
//! `u_i2 + i u_i1 = −G·conj(S)`, so
//!
//! ```text
//! θ̂_i = arg G − arg S + π,   G depends on q_1 … q_{i−1},   S on q_i … q_n
//! ∂θ̂/∂q_j      =  Im y_j            (j < i),   y_j = ∂G/∂q_j / G
//!              = −Im y_j            (j ≥ i),   y_j = ∂S/∂q_j / S
//! ∂²θ̂/∂q_j∂q_k = ±Im(∂²V/∂q_j∂q_k / V) − (Re y_j ∂θ̂/∂q_k + ∂θ̂/∂q_j Re y_k)
//!                                   (both on one side, V = G with +, V = S with −)
//!              = 0                  (j < i ≤ k)
//! ```
//!
//! The Hessian of every swing angle is block-diagonal — the gravity block and the mass
//! block never mix — and no partial of `u` itself is needed: only those of the two
//! projected vectors. Entries the compiler proved constant are written as constants,
//! their rows and columns as zeros; each symmetric entry is computed once and stored in
//! both triangles; every entry of the arrays is written exactly once. Each partial is
//! computed just before the entry that reads it (a segment of its own), inside the branch
//! of a regular angle where only that joint reads it, so few values live long.
//!
//! The values of the quotient rule are named after what they are: `s_star_1_inverse` is
//! `1/|S|²` for the `S` of frame 1, `s_star_1_xn` and `s_star_1_yn` are `S_x/|S|²` and
//! `S_y/|S|²` (`conj(S)/|S|²`), `dtheta_j2_q3` is `∂θ̂_2/∂q3` and `dln_s_star_1_q3` is
//! `Re y_3 = ∂ln|S|/∂q3`.

use std::collections::BTreeSet;

use super::forms::{Side, SwingForms};
use super::table::{Angle, Array, Body, EntryPoint, Kind, Operations, Order, Step};
use crate::expr::{Arena, Code, Expr, Id, Let, Name, Names, Scope, Segment, schedule};

/// The flat entry point of `order`: every joint.
pub(super) fn flat(
    arena: &Arena,
    names: &Names,
    joints: &[SwingForms],
    order: Order,
) -> EntryPoint {
    let n = joints.len();
    let plans: Vec<Plan> = (joints.iter().enumerate())
        .map(|(i, forms)| Plan {
            forms,
            i,
            row: i,
            n,
            order,
        })
        .collect();
    entry_point(arena, names, &plans, Kind::Flat { order }, None)
}

/// The flat entry point of joint `i` (zero-based) and `order` (`hessian_joint_2_into`
/// and its kin): the same steps as [`flat`]'s for that joint, into arrays of one row
/// (`theta[0]`, `gradient[j]`, `hessian[n j + k]`).
pub(super) fn joint(
    arena: &Arena,
    names: &Names,
    joints: &[SwingForms],
    i: usize,
    order: Order,
) -> EntryPoint {
    let plan = Plan {
        forms: &joints[i],
        i,
        row: 0,
        n: joints.len(),
        order,
    };
    let tree = Some(arena.tree_operation_count(&plan.roots()));
    entry_point(arena, names, &[plan], Kind::Swing { joint: i, order }, tree)
}

/// The entry point of `kind` writing the rows of `plans`.
fn entry_point(
    arena: &Arena,
    names: &Names,
    plans: &[Plan],
    kind: Kind,
    tree: Option<u64>,
) -> EntryPoint {
    let mut segments = vec![Segment::outside(Vec::new())];
    let mut first_segment = Vec::with_capacity(plans.len());
    for plan in plans {
        first_segment.push(segments.len());
        segments.extend(plan.segments());
    }
    let code = schedule(arena, &segments, names);
    let mut steps = vec![Step::Code(0)];
    let mut angles = Vec::new();
    for (plan, &at) in plans.iter().zip(&first_segment) {
        steps.extend(plan.steps(&code, at));
        if !plan.forms.is_zero() {
            let terms = &code.roots[at];
            angles.push(Angle {
                joint: plan.i,
                u1: terms[0].clone(),
                u2: terms[1].clone(),
            });
        }
    }
    if !angles.is_empty() {
        steps.push(Step::Angles(angles));
    }
    let roots: Vec<Id> = segments
        .iter()
        .flat_map(|s| s.roots.iter().copied())
        .collect();
    let quotient_rule: usize = steps.iter().map(step_operations).sum();
    EntryPoint {
        kind,
        operations: Operations {
            tree,
            shared: arena.operation_count(&roots) + quotient_rule,
            emitted: code.operations() + quotient_rule,
        },
        code,
        body: Body::Flat(steps),
    }
}

/// The binary operations a step writes beside its code's `let`s.
fn step_operations(step: &Step) -> usize {
    match step {
        Step::Let(l) => l.value.operations(),
        Step::Store { value, .. } => value.operations(),
        Step::Regular { then, otherwise } => {
            then.iter().chain(otherwise).map(step_operations).sum()
        }
        Step::Scope(steps) => steps.iter().map(step_operations).sum(),
        Step::Code(_) | Step::Clear { .. } | Step::Classify { .. } | Step::Angles(_) => 0,
    }
}

/// One joint's part of a flat entry point.
struct Plan<'a> {
    forms: &'a SwingForms,
    /// The joint, zero-based.
    i: usize,
    /// Its row of the output arrays: `i` in the all-joint arrays, 0 in its own.
    row: usize,
    n: usize,
    order: Order,
}

/// The name prefix of the vector `side` of frame `frame`: `g_1` or `s_star_1`.
fn vector_name(side: Side, frame: usize) -> String {
    match side {
        Side::Gravity => format!("g_{frame}"),
        Side::Mass => format!("s_star_{frame}"),
    }
}

impl Plan<'_> {
    /// The joints whose gradient entry is computed.
    fn computed(&self) -> Vec<usize> {
        (0..self.n).filter(|&j| self.forms.computed(j)).collect()
    }

    fn side(&self, j: usize) -> Side {
        Side::of(j, self.i)
    }

    /// The Hessian entries computed: `j ≤ k`, both computed, on one side.
    fn pairs(&self) -> Vec<(usize, usize)> {
        let computed = self.computed();
        let mut out = Vec::new();
        for (a, &j) in computed.iter().enumerate() {
            for &k in &computed[a..] {
                if self.side(j) == self.side(k) {
                    out.push((j, k));
                }
            }
        }
        out
    }

    /// The sides some computed entry moves.
    fn used_sides(&self) -> Vec<Side> {
        let computed = self.computed();
        [Side::Gravity, Side::Mass]
            .into_iter()
            .filter(|&side| computed.iter().any(|&j| self.side(j) == side))
            .collect()
    }

    fn vector(&self, side: Side) -> [Id; 2] {
        let f = self.forms;
        match side {
            Side::Gravity => [f.gravity[0], f.gravity[1]],
            Side::Mass => [f.s_star[0], f.s_star[1]],
        }
    }

    /// What this joint reads, in the order its steps read it: the terms (outside the
    /// branch), then inside it the projected vectors, each gradient entry's partials and
    /// each Hessian entry's.
    fn segments(&self) -> Vec<Segment> {
        if self.forms.is_zero() {
            return Vec::new();
        }
        let f = self.forms;
        let mut out = vec![Segment::outside(vec![f.u1, f.u2, f.norm_squared])];
        if self.order == Order::Value {
            return out;
        }
        let inside = |roots: &[Id]| Segment {
            roots: roots.to_vec(),
            scope: Scope::Inside(self.i),
        };
        for side in self.used_sides() {
            out.push(inside(&self.vector(side)));
        }
        for j in self.computed() {
            out.push(inside(&f.side_first[j]));
        }
        if self.order == Order::Hessian {
            for (j, k) in self.pairs() {
                out.push(inside(&f.side_second[j][k]));
            }
        }
        out
    }

    /// Every root of this joint's segments.
    fn roots(&self) -> Vec<Id> {
        (self.segments().iter())
            .flat_map(|s| s.roots.iter().copied())
            .collect()
    }

    /// The clears of a joint whose derivatives are undefined.
    fn undefined(&self) -> Vec<Step> {
        let (n, row) = (self.n, self.row);
        let clear = |array, width: usize| Step::Clear {
            array,
            start: width * row,
            len: width,
        };
        match self.order {
            Order::Value => Vec::new(),
            Order::Gradient => vec![clear(Array::Gradient, n)],
            Order::Hessian => vec![clear(Array::Gradient, n), clear(Array::Hessian, n * n)],
        }
    }

    /// This joint's steps, its segments starting at `at` of `code`.
    fn steps(&self, code: &Code, at: usize) -> Vec<Step> {
        if self.forms.is_zero() {
            let mut steps = vec![Step::Store {
                array: Array::Theta,
                slot: self.row,
                value: Expr::Number(0.0),
            }];
            steps.extend(self.undefined());
            return steps;
        }
        let terms = &code.roots[at];
        let mut block = vec![Step::Classify {
            joint: self.i,
            u1: terms[0].clone(),
            u2: terms[1].clone(),
            scale_squared: terms[2].clone(),
        }];
        if self.order != Order::Value {
            let mut quotient = Quotient {
                plan: self,
                code,
                next: at + 1,
                used: BTreeSet::new(),
            };
            block.push(Step::Regular {
                then: quotient.derivatives(),
                otherwise: self.undefined(),
            });
        }
        vec![Step::Code(at), Step::Scope(block)]
    }
}

/// The quotient rule of one regular joint, written from its segments in order.
struct Quotient<'a> {
    plan: &'a Plan<'a>,
    code: &'a Code,
    /// The next segment to place.
    next: usize,
    /// The normalisations (`…_xn`, `…_yn`) the entries read.
    used: BTreeSet<Name>,
}

impl Quotient<'_> {
    /// The next segment: its step and its roots' values.
    fn segment(&mut self) -> (Step, Vec<Expr>) {
        let k = self.next;
        self.next += 1;
        (Step::Code(k), self.code.roots[k].clone())
    }

    fn frame(&self) -> usize {
        self.plan.i
    }

    /// `conj(V)/|V|²`'s names for `side`: `(xn, yn, inverse)`.
    fn normalisation(&self, side: Side) -> (Name, Name, Name) {
        let v = vector_name(side, self.frame());
        (
            Name::new(format!("{v}_xn")),
            Name::new(format!("{v}_yn")),
            Name::new(format!("{v}_inverse")),
        )
    }

    /// `name` read (and so bound).
    fn read(&mut self, name: &Name) -> Expr {
        self.used.insert(name.clone());
        Expr::var(name)
    }

    /// `a · x ± b · y` for values `a`, `b` and named factors `x`, `y`, zeros dropped.
    fn combination(&mut self, a: (&Expr, &Name), b: (&Expr, &Name), minus: bool) -> Expr {
        let mut term = |(value, factor): (&Expr, &Name)| match value {
            Expr::Number(c) if *c == 0.0 => None,
            Expr::Number(c) => Some(Expr::product(*c, vec![self.read(factor)])),
            v => Some(Expr::product(1.0, vec![self.read(factor), v.clone()])),
        };
        let (x, y) = (term(a), term(b));
        let negate = |e: Expr| match e {
            Expr::Product {
                coefficient,
                factors,
            } => Expr::product(-coefficient, factors),
            other => Expr::product(-1.0, vec![other]),
        };
        match (x, y) {
            (Some(x), Some(y)) if minus => Expr::Sum(vec![x, negate(y)]),
            (Some(x), Some(y)) => Expr::Sum(vec![x, y]),
            (Some(x), None) => x,
            (None, Some(y)) if minus => negate(y),
            (None, Some(y)) => y,
            (None, None) => Expr::Number(0.0),
        }
    }

    /// `±Im(V' · conj(V)/|V|²)` for a partial `V' = (x, y)`: `y·xn − x·yn` on the gravity
    /// side, `x·yn − y·xn` on the mass side — the sign `θ̂` takes, so no negation is
    /// written.
    fn imaginary(&mut self, v: &[Expr], side: Side) -> Expr {
        let (xn, yn, _) = self.normalisation(side);
        match side {
            Side::Gravity => self.combination((&v[1], &xn), (&v[0], &yn), true),
            Side::Mass => self.combination((&v[0], &yn), (&v[1], &xn), true),
        }
    }

    /// `Re(V' · conj(V)/|V|²)`.
    fn real(&mut self, v: &[Expr], side: Side) -> Expr {
        let (xn, yn, _) = self.normalisation(side);
        self.combination((&v[0], &xn), (&v[1], &yn), false)
    }

    /// `∂θ̂_i/∂q_{j+1}` and `Re y_j`'s names.
    fn entry_names(&self, j: usize) -> (Name, Name) {
        let (i, side) = (self.plan.i, self.plan.side(j));
        (
            Name::new(format!("dtheta_j{}_q{}", i + 1, j + 1)),
            Name::new(format!(
                "dln_{}_q{}",
                vector_name(side, self.frame()),
                j + 1
            )),
        )
    }

    /// The steps of a regular angle: the normalisations, the gradient, the Hessian.
    fn derivatives(&mut self) -> Vec<Step> {
        let plan = self.plan;
        let (n, row) = (plan.n, plan.row);
        let vectors: Vec<(Side, Step, Vec<Expr>)> = (plan.used_sides().into_iter())
            .map(|side| {
                let (step, values) = self.segment();
                (side, step, values)
            })
            .collect();
        let mut entries = Vec::new();
        let mut gradient = Vec::with_capacity(n);
        for j in 0..n {
            let slot = n * row + j;
            if !plan.forms.computed(j) {
                gradient.push((slot, plan.forms.known(j).filter(|&c| c != 0.0)));
                continue;
            }
            let (step, v) = self.segment();
            let side = plan.side(j);
            let (dtheta, dln) = self.entry_names(j);
            let value = self.imaginary(&v, side);
            entries.push(step);
            entries.push(Step::Let(Let::new(dtheta.clone(), value)));
            entries.push(Step::Store {
                array: Array::Gradient,
                slot,
                value: Expr::var(&dtheta),
            });
            if plan.order == Order::Hessian {
                let value = self.real(&v, side);
                entries.push(Step::Let(Let::new(dln, value)));
            }
        }
        entries.extend(stores(Array::Gradient, gradient));
        if plan.order == Order::Hessian {
            entries.extend(self.hessian());
        }
        let mut steps = Vec::new();
        for (side, step, values) in vectors {
            steps.push(step);
            steps.extend(self.normalise(side, &values));
        }
        steps.extend(entries);
        steps
    }

    /// `1/|V|²` and the parts of `conj(V)/|V|²` the entries read.
    fn normalise(&self, side: Side, v: &[Expr]) -> Vec<Step> {
        let (xn, yn, inverse) = self.normalisation(side);
        let square = |e: &Expr| Expr::product(1.0, vec![e.clone(), e.clone()]);
        let norm = Expr::Sum(vec![square(&v[0]), square(&v[1])]);
        let mut steps = vec![Step::Let(Let::new(
            inverse.clone(),
            Expr::Quotient(Box::new(Expr::Number(1.0)), Box::new(norm)),
        ))];
        for (name, part) in [(xn, &v[0]), (yn, &v[1])] {
            if self.used.contains(&name) {
                let value = Expr::product(1.0, vec![part.clone(), Expr::var(&inverse)]);
                steps.push(Step::Let(Let::new(name, value)));
            }
        }
        steps
    }

    /// The Hessian entries, each stored in both triangles as soon as it is computed, and
    /// the block's zeros (the rows and columns of known entries, and the mixed block).
    fn hessian(&mut self) -> Vec<Step> {
        let plan = self.plan;
        let n = plan.n;
        let base = n * n * plan.row;
        let mut steps = Vec::new();
        let mut written = BTreeSet::new();
        for (j, k) in plan.pairs() {
            let (step, v) = self.segment();
            let side = plan.side(j);
            let ((ij, rj), (ik, rk)) = (self.entry_names(j), self.entry_names(k));
            let var = Expr::var;
            let product = if j == k {
                Expr::product(-2.0, vec![var(&rj), var(&ij)])
            } else {
                let sum = Expr::Sum(vec![
                    Expr::product(1.0, vec![var(&rj), var(&ik)]),
                    Expr::product(1.0, vec![var(&ij), var(&rk)]),
                ]);
                Expr::product(-1.0, vec![sum])
            };
            let value = Expr::Sum(vec![self.imaginary(&v, side), product]);
            let (upper, lower) = (base + n * j + k, base + n * k + j);
            steps.push(step);
            let store = |slot, value| Step::Store {
                array: Array::Hessian,
                slot,
                value,
            };
            if j == k {
                steps.push(store(upper, value));
            } else {
                let h = Name::new(format!("d2theta_j{}_q{}_q{}", plan.i + 1, j + 1, k + 1));
                steps.push(Step::Let(Let::new(h.clone(), value)));
                steps.push(store(upper, var(&h)));
                steps.push(store(lower, var(&h)));
            }
            written.extend([upper, lower]);
        }
        let zeros = (base..base + n * n)
            .filter(|s| !written.contains(s))
            .map(|s| (s, None));
        steps.extend(stores(Array::Hessian, zeros.collect()));
        steps
    }
}

/// Stores into one array, `(slot, value)` with `None` for 0, in slot order; a run of
/// zeros is one [`Step::Clear`].
fn stores(array: Array, mut slots: Vec<(usize, Option<f64>)>) -> Vec<Step> {
    slots.sort_by_key(|(slot, _)| *slot);
    let mut out = Vec::new();
    let mut k = 0;
    while let Some(&(slot, value)) = slots.get(k) {
        if let Some(c) = value {
            out.push(Step::Store {
                array,
                slot,
                value: Expr::Number(c),
            });
            k += 1;
            continue;
        }
        let run = (slots[k..].iter().zip(slot..))
            .take_while(|((s, v), expected)| v.is_none() && s == expected)
            .count();
        out.push(if run == 1 {
            Step::Store {
                array,
                slot,
                value: Expr::Number(0.0),
            }
        } else {
            Step::Clear {
                array,
                start: slot,
                len: run,
            }
        });
        k += run;
    }
    out
}
