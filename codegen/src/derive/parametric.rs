//! The derivation with run-time inertial parameters as symbols: a payload held in the
//! hand and any link's mass and centre of mass ([`crate::model::Parameters`]).
//!
//! `s*` (Eq. 3) is linear in each body's mass `m` and first moment `m·c`, and so are
//! `u_i1`, `u_i2` (Eqs. 4–5): the offsets of Eq. 3 become arena expressions in the
//! parameters (`payload_mass`, `payload_com_x`, …, read by the generated code as
//! inputs), and the recursions run unchanged over them. The joints' partials treat the
//! parameters as constants; the partials by the parameters are arena derivatives too.
//!
//! Structural facts must hold for every admissible value. With the terms
//! `u = F + Σ_b π_b · B_b` (`F` the fixed bodies' part, `π_b` ranging over an open set
//! that reaches 0 — a mass may be zero), a linear identity (`u ≡ 0`, `∂u/∂q_j ≡ 0`,
//! `∂u_i1/∂q_i ≡ −u_i2`) holds for all values exactly when it holds for `F` and for each
//! `B_b` alone: [`components`] lists them and the facts are decided on each one's trains.
//! A constant gradient entry on the gravity side (`j < i`) is `Im(∂G/∂q_j / G)`, which no
//! mass changes, so it is taken where every component that moves agrees on it; a
//! constant on the mass side other than the joint's own −1 and a 0 proven linearly is not
//! used. A fact that fails for some value is no fact: θ̂_7 ≡ 0 of the K-1207i holds only
//! while the payload's centre lies on joint 7's axis, so with a payload joint 7 is
//! classified at run time (Eq. 7's degenerate case), not proven.

use super::forms::{Side, SwingForms};
use super::normalise::{Scales, normalised};
use super::regressor::{Regressor, regressor};
use super::table::{Angle, Array, Body, EntryPoint, Kind, Operations, Order, Step};
use super::{DeriveError, flat, names, single};
use crate::expr::{Arena, Code, Expr, Id, Let, Name, Names, Scope, Segment, schedule};
use crate::kinematics::{self, Vec3, link_offset};
use crate::model::{Body as Owner, Model, Scalar};
use crate::trig::{JointFacts, classify, joint_facts, swing_trains_with};

/// Everything derived for an arm with run-time parameters.
pub struct Parametric {
    /// The model with its parameters (defaults in place; the payload not merged).
    pub model: Model,
    /// The scalar parameters, in the order of the parameter type's fields; parameter `p`
    /// of the arena is `scalars[p]`.
    pub scalars: Vec<Scalar>,
    /// The normalisation: a parameter in physical units times [`Parametric::factor`]
    /// is what the terms are derived from.
    pub scales: Scales,
    /// The facts, decided for every admissible value of the parameters.
    pub facts: Vec<JointFacts>,
    /// The arena holding every expression.
    pub arena: Arena,
    /// One entry per joint, base to hand.
    pub joints: Vec<SwingForms>,
    /// The entry points, as [`super::Derivation::entry_points`] orders the same kinds
    /// (terms, then per joint the three orders, then the all-joint ones), then the
    /// parameters' gradient ([`Kind::Flat`] of [`Order::Gradient`] by the parameters,
    /// last).
    pub entry_points: Vec<EntryPoint>,
    /// The gravity torque's regressor `Y(q)` (§4 of issue 19), linear in every link's
    /// mass and first moment.
    pub regressor: Regressor,
}

impl Parametric {
    /// The entry point `∂θ̂_i/∂π_p` of every joint: the last of the table.
    pub fn parameter_gradient(&self) -> Option<&EntryPoint> {
        self.entry_points.last()
    }

    /// The entry points that mirror the fixed-value ones (all but the last).
    pub fn mirrored(&self) -> &[EntryPoint] {
        &self.entry_points[..self.entry_points.len().saturating_sub(1)]
    }

    /// The identifier of parameter `p` in generated code (`payload_com_x`).
    pub fn ident(&self, p: usize) -> String {
        self.scalars[p].ident()
    }
}

/// A body's number in the normalised derivation: a constant, or parameter `p` times a
/// power of two.
#[derive(Clone, Copy, Debug)]
enum Number {
    Constant(f64),
    Symbol(usize, f64),
}

/// One body of the chain: a link or the payload, fixed to link `link` (zero-based).
#[derive(Clone, Debug)]
struct Mass {
    link: usize,
    mass: Number,
    com: [Number; 3],
}

/// Derives `model` with its parameters as symbols; `None` when it has none.
pub fn parametric(model: &Model) -> Result<Option<Parametric>, DeriveError> {
    if model.parameters.is_empty() || model.dof() == 0 {
        return Ok(None);
    }
    let (normalised, scales) = normalised(model)?;
    let n = model.dof();
    let scalars = model.parameters.scalars();
    let bodies = bodies(model, &normalised, &scalars, &scales);
    let facts = facts(&normalised, &bodies);
    let mut arena = Arena::new();
    for scalar in &scalars {
        arena.parameter(&scalar.ident());
    }
    let terms = kinematics::swing_terms_with(&normalised, &mut arena, &mut |arena, k| {
        offset(arena, &normalised, &bodies, k)
    });
    let joints: Vec<SwingForms> = (terms.iter().zip(&facts).enumerate())
        .map(|(i, (t, facts))| SwingForms::new(&mut arena, t, facts.clone(), i, n))
        .collect();
    let partials: Vec<Vec<[Id; 2]>> = (joints.iter())
        .map(|joint| {
            (0..scalars.len())
                .map(|p| {
                    let v = Arena::parameter_variable(p);
                    [
                        arena.derivative(joint.s_star[0], v),
                        arena.derivative(joint.s_star[1], v),
                    ]
                })
                .collect()
        })
        .collect();
    if arena.overflowed() {
        return Err(DeriveError::Overflow {
            what: "the closed forms with the parameters".to_string(),
        });
    }
    let names = names::names(&joints, &[], &[]);
    let scale = scales.terms();
    let mut entry_points = Vec::new();
    for (i, joint) in joints.iter().enumerate() {
        entry_points.push(single::terms(&arena, &names, joint, i, scale));
        for order in Order::ALL {
            entry_points.push(flat::joint(&arena, &names, &joints, i, order));
        }
    }
    for order in Order::ALL {
        entry_points.push(flat::flat(&arena, &names, &joints, order));
    }
    entry_points.push(parameter_gradient(&arena, &names, &joints, &partials));
    Ok(Some(Parametric {
        model: model.clone(),
        scalars,
        scales,
        facts,
        arena,
        joints,
        entry_points,
        regressor: regressor(model),
    }))
}

impl Parametric {
    /// What a parameter in physical units is multiplied by in the derivation: `1/M` for
    /// a mass, `1/L` for a coordinate (powers of two, exact).
    pub fn factor(&self, p: usize) -> f64 {
        match self.scalars[p].axis {
            None => 1.0 / self.scales.mass,
            Some(_) => 1.0 / self.scales.length,
        }
    }
}

/// Every body with a mass: the links (their numbers or their parameters) and the
/// payload, in normalised units.
fn bodies(model: &Model, normalised: &Model, scalars: &[Scalar], scales: &Scales) -> Vec<Mass> {
    let symbol = |body: Owner, axis: Option<usize>| {
        let p = scalars
            .iter()
            .position(|s| s.body == body && s.axis == axis)?;
        let factor = match axis {
            None => 1.0 / scales.mass,
            Some(_) => 1.0 / scales.length,
        };
        Some(Number::Symbol(p, factor))
    };
    let mut out: Vec<Mass> = (normalised.links.iter().enumerate())
        .map(|(k, link)| {
            let owner = Owner::Link(k);
            Mass {
                link: k,
                mass: symbol(owner, None).unwrap_or(Number::Constant(link.mass)),
                com: core::array::from_fn(|a| {
                    symbol(owner, Some(a)).unwrap_or(Number::Constant(link.com[a]))
                }),
            }
        })
        .collect();
    if model.parameters.payload.is_some() {
        let n = model.dof();
        out.push(Mass {
            link: n - 1,
            mass: symbol(Owner::Payload, None).unwrap_or(Number::Constant(0.0)),
            com: core::array::from_fn(|a| {
                symbol(Owner::Payload, Some(a)).unwrap_or(Number::Constant(0.0))
            }),
        });
    }
    out
}

/// `c` as an arena node.
fn node(arena: &mut Arena, c: Number) -> Id {
    match c {
        Number::Constant(x) => arena.number(x),
        Number::Symbol(p, factor) => {
            let name = arena.parameter_name(p).to_string();
            let symbol = arena.parameter(&name);
            let factor = arena.number(factor);
            arena.product(&[symbol, factor])
        }
    }
}

/// Link `k`'s offset of Eq. 3 as expressions: each body at or beyond it adds its mass
/// times `p_{k→k+1}`, each body on it its first moment.
fn offset(arena: &mut Arena, model: &Model, bodies: &[Mass], k: usize) -> Vec3<Id> {
    let p = link_offset(model, k);
    core::array::from_fn(|r| {
        let mut terms = Vec::new();
        for body in bodies.iter().filter(|b| b.link >= k) {
            let mass = node(arena, body.mass);
            let lever = arena.number(p[r]);
            terms.push(arena.product(&[mass, lever]));
            if body.link == k {
                let com = node(arena, body.com[r]);
                terms.push(arena.product(&[mass, com]));
            }
        }
        arena.sum(&terms)
    })
}

/// The linear components of the offsets (see the module's documentation): the fixed
/// bodies' part, then for each body with a parameter the directions its mass and first
/// moment move the offsets in.
fn components(model: &Model, bodies: &[Mass]) -> Vec<Vec<[f64; 3]>> {
    let mut fixed = vec![[0.0; 3]; model.dof()];
    let mut out = Vec::new();
    let unit = |l, mass, moment| kinematics::body_offsets(model, l, mass, moment);
    let axes = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    for body in bodies {
        let com: Option<[f64; 3]> = match body.com {
            [
                Number::Constant(x),
                Number::Constant(y),
                Number::Constant(z),
            ] => Some([x, y, z]),
            _ => None,
        };
        match (body.mass, com) {
            (Number::Constant(m), Some(c)) => {
                add(&mut fixed, &unit(body.link, m, c.map(|x| m * x)));
            }
            (Number::Constant(m), None) => {
                add(&mut fixed, &unit(body.link, m, [0.0; 3]));
                if m != 0.0 {
                    out.extend(axes.iter().map(|&e| unit(body.link, 0.0, e)));
                }
            }
            (Number::Symbol(..), Some(c)) => out.push(unit(body.link, 1.0, c)),
            (Number::Symbol(..), None) => {
                out.push(unit(body.link, 1.0, [0.0; 3]));
                out.extend(axes.iter().map(|&e| unit(body.link, 0.0, e)));
            }
        }
    }
    out.insert(0, fixed);
    out
}

/// `into += term`, offset by offset.
fn add(into: &mut [[f64; 3]], term: &[[f64; 3]]) {
    for (a, b) in into.iter_mut().zip(term) {
        for r in 0..3 {
            a[r] += b[r];
        }
    }
}

/// The facts of every joint, true for every admissible value of the parameters.
fn facts(model: &Model, bodies: &[Mass]) -> Vec<JointFacts> {
    let n = model.dof();
    let per_component: Vec<Vec<JointFacts>> = (components(model, bodies).iter())
        .map(|offsets| {
            (swing_trains_with(model, offsets).iter().enumerate())
                .map(|(joint, terms)| joint_facts(joint, n, terms))
                .collect()
        })
        .collect();
    let mut facts: Vec<JointFacts> = (0..n)
        .map(|i| combined(i, n, per_component.iter().map(|c| &c[i]).collect()))
        .collect();
    classify(&mut facts, model.precision);
    facts
}

/// Joint `i`'s facts from those of each component: a linear identity where every
/// component has it, a gravity-side constant where every component that moves agrees.
fn combined(i: usize, n: usize, parts: Vec<&JointFacts>) -> JointFacts {
    let moving: Vec<&JointFacts> = (parts.iter().copied())
        .filter(|f| !f.swing_identically_zero)
        .collect();
    let swing_identically_zero = moving.is_empty();
    let any = |of: &dyn Fn(&JointFacts) -> bool| parts.iter().any(|f| of(f));
    let u1_depends_on: Vec<bool> = (0..n).map(|j| any(&|f| f.u1_depends_on[j])).collect();
    let u2_depends_on: Vec<bool> = (0..n).map(|j| any(&|f| f.u2_depends_on[j])).collect();
    let self_slope_is_minus_one =
        !swing_identically_zero && moving.iter().all(|f| f.self_slope_is_minus_one);
    let gradient_constant = if swing_identically_zero {
        vec![None; n]
    } else {
        (0..n)
            .map(|j| {
                if j == i {
                    return self_slope_is_minus_one.then_some(-1.0);
                }
                if !(u1_depends_on[j] || u2_depends_on[j]) {
                    return Some(0.0);
                }
                if Side::of(j, i) == Side::Mass {
                    return None;
                }
                let first = moving.first().and_then(|f| f.gradient_constant[j])?;
                (moving.iter())
                    .all(|f| f.gradient_constant[j] == Some(first))
                    .then_some(first)
            })
            .collect()
    };
    JointFacts {
        joint: i,
        swing_identically_zero,
        s_star_along_axis: parts.iter().all(|f| f.s_star_along_axis),
        s_star_zero: parts.iter().all(|f| f.s_star_zero),
        gravity_along_axis: parts.iter().any(|f| f.gravity_along_axis),
        self_slope_is_minus_one,
        u1_depends_on,
        u2_depends_on,
        gradient_constant,
        // The largest of the components': a joint that some parameter value conditions
        // well is not degenerate for every value, whatever the rounding of the file.
        conditioning: parts.iter().map(|f| f.conditioning).fold(0.0, f64::max),
        within_precision: None,
    }
}

/// The entry point writing every joint's `θ̂_i` and `∂θ̂_i/∂π_p` (`gradient[P i + p]`):
/// `θ̂_i = arg G − arg S + π` and `G` does not depend on the parameters, so
/// `∂θ̂_i/∂π_p = −Im(∂S/∂π_p / S)`, written as the flat entry points write a joint of
/// the mass side.
fn parameter_gradient(
    arena: &Arena,
    names: &Names,
    joints: &[SwingForms],
    partials: &[Vec<[Id; 2]>],
) -> EntryPoint {
    let count = partials.first().map_or(0, Vec::len);
    let mut segments = vec![Segment::outside(Vec::new())];
    let mut starts = Vec::new();
    for (i, joint) in joints.iter().enumerate() {
        starts.push(segments.len());
        if joint.is_zero() {
            continue;
        }
        segments.push(Segment::outside(vec![
            joint.u1,
            joint.u2,
            joint.norm_squared,
        ]));
        let inside = |roots: Vec<Id>| Segment {
            roots,
            scope: Scope::Inside(i),
        };
        segments.push(inside(vec![joint.s_star[0], joint.s_star[1]]));
        for partial in &partials[i] {
            segments.push(inside(partial.to_vec()));
        }
    }
    let code = schedule(arena, &segments, names);
    let mut steps = vec![Step::Code(0)];
    let mut angles = Vec::new();
    for (i, joint) in joints.iter().enumerate() {
        let clear = Step::Clear {
            array: Array::Gradient,
            start: count * i,
            len: count,
        };
        if joint.is_zero() {
            steps.push(Step::Store {
                array: Array::Theta,
                slot: i,
                value: Expr::Number(0.0),
            });
            steps.push(clear);
            continue;
        }
        let at = starts[i];
        let terms = &code.roots[at];
        angles.push(Angle {
            joint: i,
            u1: terms[0].clone(),
            u2: terms[1].clone(),
        });
        let regular = regular(&code, i, at + 1, count);
        steps.push(Step::Code(at));
        steps.push(Step::Scope(vec![
            Step::Classify {
                joint: i,
                u1: terms[0].clone(),
                u2: terms[1].clone(),
                scale_squared: terms[2].clone(),
            },
            Step::Regular {
                then: regular,
                otherwise: vec![clear],
            },
        ]));
    }
    if !angles.is_empty() {
        steps.push(Step::Angles(angles));
    }
    let roots: Vec<Id> = (segments.iter())
        .flat_map(|s| s.roots.iter().copied())
        .collect();
    let quotient: usize = steps.iter().map(step_operations).sum();
    EntryPoint {
        kind: Kind::Flat {
            order: Order::Gradient,
        },
        operations: Operations {
            tree: None,
            shared: arena.operation_count(&roots) + quotient,
            emitted: code.operations() + quotient,
        },
        code,
        body: Body::Flat(steps),
    }
}

/// The steps of joint `i` (zero-based) where it is regular: `conj(S)/|S|²` from segment
/// `at`, then each parameter's entry from the segments after it.
fn regular(code: &Code, i: usize, at: usize, count: usize) -> Vec<Step> {
    let s = &code.roots[at];
    let (xn, yn, inverse) = (
        Name::new(format!("s_star_{i}_xn")),
        Name::new(format!("s_star_{i}_yn")),
        Name::new(format!("s_star_{i}_inverse")),
    );
    let square = |e: &Expr| Expr::product(1.0, vec![e.clone(), e.clone()]);
    let norm = Expr::Sum(vec![square(&s[0]), square(&s[1])]);
    let mut steps = vec![
        Step::Code(at),
        Step::Let(Let::new(
            inverse.clone(),
            Expr::Quotient(Box::new(Expr::Number(1.0)), Box::new(norm)),
        )),
        Step::Let(Let::new(
            xn.clone(),
            Expr::product(1.0, vec![s[0].clone(), Expr::var(&inverse)]),
        )),
        Step::Let(Let::new(
            yn.clone(),
            Expr::product(1.0, vec![s[1].clone(), Expr::var(&inverse)]),
        )),
    ];
    for p in 0..count {
        let segment = at + 1 + p;
        let d = &code.roots[segment];
        steps.push(Step::Code(segment));
        steps.push(Step::Store {
            array: Array::Gradient,
            slot: count * i + p,
            value: difference(&d[0], &yn, &d[1], &xn),
        });
    }
    steps
}

/// `x·yn − y·xn`, zeros dropped.
fn difference(x: &Expr, yn: &Name, y: &Expr, xn: &Name) -> Expr {
    let term = |value: &Expr, factor: &Name, sign: f64| match value {
        Expr::Number(c) if *c == 0.0 => None,
        Expr::Number(c) => Some(Expr::product(sign * c, vec![Expr::var(factor)])),
        v => Some(Expr::product(sign, vec![Expr::var(factor), v.clone()])),
    };
    match (term(x, yn, 1.0), term(y, xn, -1.0)) {
        (Some(a), Some(b)) => Expr::Sum(vec![a, b]),
        (Some(a), None) | (None, Some(a)) => a,
        (None, None) => Expr::Number(0.0),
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
