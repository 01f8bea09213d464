//! The swing terms of an arm with run-time parameters split by the parameters they are
//! multiplied by: `s*` (Eq. 3), and so `u_i1`, `u_i2` (Eqs. 4–5), are linear in each
//! body's mass `m` and first moment `m·c`, so each is the fixed bodies' part plus one
//! canonical polynomial per symbol (`m_p`, `m_p·c_p,x`, `m_7`, `c_7,y`).
//!
//! What holds for every admissible value is the parameterised derivation's facts
//! ([`crate::derive::parametric`], the generated code's); what holds only for some values
//! is a [`RuntimeState`]: a fact of the defaults, with the symbols whose parts break it,
//! which the generated code classifies when it evaluates.

use super::Style;
use crate::derive::normalise::{Scales, normalised};
use crate::derive::parametric::parametric;
use crate::derive::{Canonical, DeriveError, canonical, physical};
use crate::kinematics::{self, SwingTerms};
use crate::model::{Body, Model};
use crate::trig::{BoundedRing, JointFacts, TrigPoly, joint_facts, swing_trains_with};

/// A coefficient the swing terms are linear in: a body's mass `m_b`, its first moment
/// `m_b·c_b,a`, or one coordinate `c_b,a` of a body whose mass is fixed (the mass then
/// in the polynomial).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Symbol {
    /// Whose numbers.
    pub body: Body,
    /// Whether the body's mass is a factor.
    pub mass: bool,
    /// The coordinate of the centre of mass that is a factor, if any (0 = x).
    pub axis: Option<usize>,
}

impl Symbol {
    /// `m_p·c_p,x`, `m_7`, `c_3,z` in text; `m_{p} c_{p,x}` in LaTeX.
    pub fn written(self, style: Style) -> String {
        let body = match self.body {
            Body::Payload => "p".to_string(),
            Body::Link(k) => (k + 1).to_string(),
        };
        let axis = self.axis.map(|a| ["x", "y", "z"][a]);
        let (mass, com, times) = match style {
            Style::Text => (
                format!("m_{body}"),
                axis.map(|a| format!("c_{body},{a}")),
                "·",
            ),
            Style::Latex => (
                format!("m_{{{body}}}"),
                axis.map(|a| format!("c_{{{body},{a}}}")),
                " ",
            ),
        };
        match (self.mass, com) {
            (true, Some(com)) => format!("{mass}{times}{com}"),
            (true, None) => mass,
            (false, Some(com)) => com,
            (false, None) => "1".to_string(),
        }
    }

    /// What a normalised part is divided by to give the physical one per unit of the
    /// symbol: the mass scale for a mass, the length scale for a coordinate.
    fn divisor(self, scales: &Scales) -> f64 {
        let mass = if self.mass { scales.mass } else { 1.0 };
        let length = if self.axis.is_some() {
            scales.length
        } else {
            1.0
        };
        mass * length
    }
}

/// A quantity linear in the symbols: the fixed bodies' part (symbol `None`) and one
/// part per symbol, zero parts left out; a part is `None` where too large to expand.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Linear {
    /// The parts, the fixed one first.
    pub parts: Vec<(Option<Symbol>, Option<TrigPoly>)>,
}

impl Linear {
    /// Whether every part vanishes.
    pub fn is_zero(&self) -> bool {
        self.parts.is_empty()
    }

    /// Every part divided by `factor`.
    fn scale(&self, factor: f64) -> Linear {
        Linear {
            parts: (self.parts.iter())
                .map(|(s, p)| (*s, p.as_ref().map(|p| p.scale(factor))))
                .collect(),
        }
    }

    /// The expanded parts' coefficients.
    fn coefficients(&self) -> impl Iterator<Item = f64> + '_ {
        (self.parts.iter()).flat_map(|(_, p)| p.iter().flat_map(TrigPoly::coefficients))
    }
}

/// A fact of the defaults that fails for other values of the parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct RuntimeState {
    /// `None` for `θ̂_i ≡ 0` (Eq. 7), `Some(j)` for the entry `∂θ̂_i/∂q_j` (zero-based).
    pub entry: Option<usize>,
    /// The value at the defaults (0 for Eq. 7).
    pub value: f64,
    /// The symbols whose parts break it: it holds while each is zero. `None` when the
    /// fixed bodies' part breaks it too, so that it holds at the defaults only as the
    /// parts cancel.
    pub while_zero: Option<Vec<Symbol>>,
}

/// One joint's parameterised terms.
#[derive(Clone, Debug, PartialEq)]
pub struct JointSymbols {
    /// `u_i1`, `u_i2` (Eqs. 4–5), their common positive factor divided out.
    pub u: [Linear; 2],
    /// The factor divided out of `u` (1 when none was found).
    pub factor: f64,
    /// `s*_x`, `s*_y` of `s*_{i−1}` (Eq. 3).
    pub s_star: [Linear; 2],
    /// `g_x`, `g_y` in frame `i − 1`, which no parameter changes.
    pub gravity: [Option<TrigPoly>; 2],
    /// The facts for every admissible value (the generated code's).
    pub facts: JointFacts,
    /// The facts of the defaults that are run-time states.
    pub states: Vec<RuntimeState>,
}

/// An arm's parameterised terms, joint by joint, and its fixed form at the defaults.
#[derive(Clone, Debug)]
pub struct Symbolic {
    /// The canonical form at the defaults ([`Model::at_defaults`]).
    pub defaults: Canonical,
    /// Every joint, base to hand.
    pub joints: Vec<JointSymbols>,
}

/// The parts of one linear component: its symbol and the normalised offsets of Eq. 3.
struct Component {
    symbol: Option<Symbol>,
    offsets: Vec<[f64; 3]>,
}

/// `model`'s terms split by its parameters; `None` when it declares none.
pub fn symbolic(model: &Model) -> Result<Option<Symbolic>, DeriveError> {
    let Some(derived) = parametric(model)? else {
        return Ok(None);
    };
    let defaults = canonical(&model.at_defaults())?;
    let (normalised, scales) = normalised(model)?;
    let n = model.dof();
    let components = components(model, &normalised);
    let mut terms = Vec::with_capacity(components.len());
    let mut facts = Vec::with_capacity(components.len());
    for component in &components {
        let divisor = component.symbol.map_or(1.0, |s| s.divisor(&scales));
        let offsets = &component.offsets;
        let expanded = kinematics::swing_terms_with(&normalised, &mut BoundedRing, &mut |_, k| {
            offsets[k].map(|x| Some(TrigPoly::constant(x)))
        });
        terms.push(
            (expanded.iter().enumerate())
                .map(|(i, t)| {
                    physical(t, &scales, divisor).ok_or_else(|| DeriveError::Overflow {
                        what: format!("the torques of joint {}", i + 1),
                    })
                })
                .collect::<Result<Vec<_>, _>>()?,
        );
        facts.push(
            (swing_trains_with(&normalised, offsets).iter().enumerate())
                .map(|(i, t)| joint_facts(i, n, t))
                .collect::<Vec<_>>(),
        );
    }
    let joints = (0..n)
        .map(|i| {
            let linear = |of: &dyn Fn(&SwingTerms<Option<TrigPoly>>) -> &Option<TrigPoly>| Linear {
                parts: (components.iter().zip(&terms))
                    .map(|(c, t)| (c.symbol, of(&t[i]).clone()))
                    .filter(|(_, p)| !p.as_ref().is_some_and(TrigPoly::is_zero))
                    .collect(),
            };
            let u = [linear(&|t| &t.u1), linear(&|t| &t.u2)];
            let factor = super::number::common_factor(u.iter().flat_map(Linear::coefficients));
            let [gx, gy, _] = terms[0][i].gravity.clone();
            let parts: Vec<(Option<Symbol>, &JointFacts)> = (components.iter().zip(&facts))
                .map(|(c, f)| (c.symbol, &f[i]))
                .collect();
            JointSymbols {
                u: u.map(|u| u.scale(1.0 / factor)),
                factor,
                s_star: [linear(&|t| &t.s_star[0]), linear(&|t| &t.s_star[1])],
                gravity: [gx, gy],
                facts: derived.facts[i].clone(),
                states: states(&defaults.facts[i], &derived.facts[i], &parts),
            }
        })
        .collect();
    Ok(Some(Symbolic { defaults, joints }))
}

/// The fixed bodies' offsets, then one component per symbol, in normalised units: a
/// body whose mass is a parameter gives `m_b` (and `m_b·c_b,a` when its centre of mass
/// is one too), a body of fixed mass whose centre is a parameter gives `c_b,a` times its
/// mass.
fn components(model: &Model, normalised: &Model) -> Vec<Component> {
    let n = model.dof();
    let unit = |l, mass, moment| kinematics::body_offsets(normalised, l, mass, moment);
    let parameters = &model.parameters;
    // The fixed bodies alone: every parameterised number zero (Eq. 3's offsets as the
    // fixed form computes them, so that its numbers print alike).
    let mut fixed = normalised.clone();
    let mut out = Vec::new();
    let mut bodies: Vec<(Body, usize, bool, bool)> = Vec::new();
    for (k, link) in fixed.links.iter_mut().enumerate() {
        let own = parameters.of_link(k);
        let (mass, com) = (own.is_some_and(|p| p.mass), own.is_some_and(|p| p.com));
        if mass || com {
            bodies.push((Body::Link(k), k, mass, com));
        }
        if mass {
            link.mass = 0.0;
        }
        if com {
            link.com = [0.0; 3];
        }
    }
    if parameters.payload.is_some() && n > 0 {
        bodies.push((Body::Payload, n - 1, true, true));
    }
    for (body, link, mass, com) in bodies {
        let (m, c) = match body {
            Body::Link(k) => (normalised.links[k].mass, normalised.links[k].com),
            Body::Payload => (0.0, [0.0; 3]),
        };
        let symbol = |mass: bool, axis: Option<usize>| Some(Symbol { body, mass, axis });
        let moments = |mass: f64| {
            (0..3).map(move |a| {
                let mut moment = [0.0; 3];
                moment[a] = mass;
                (a, moment)
            })
        };
        match (mass, com) {
            (false, _) => out.extend(moments(m).map(|(a, moment)| Component {
                symbol: symbol(false, Some(a)),
                offsets: unit(link, 0.0, moment),
            })),
            (true, false) => out.push(Component {
                symbol: symbol(true, None),
                offsets: unit(link, 1.0, c),
            }),
            (true, true) => {
                out.push(Component {
                    symbol: symbol(true, None),
                    offsets: unit(link, 1.0, [0.0; 3]),
                });
                out.extend(moments(1.0).map(|(a, moment)| Component {
                    symbol: symbol(true, Some(a)),
                    offsets: unit(link, 0.0, moment),
                }));
            }
        }
    }
    out.insert(
        0,
        Component {
            symbol: None,
            offsets: kinematics::mass_offsets(&fixed),
        },
    );
    out
}

/// The facts of the defaults (`defaults`) that the facts for every value (`all`) lack,
/// with the symbols whose parts (`parts`, the fixed one first) break each.
fn states(
    defaults: &JointFacts,
    all: &JointFacts,
    parts: &[(Option<Symbol>, &JointFacts)],
) -> Vec<RuntimeState> {
    // The symbols of the parts `breaks`; `None` when the fixed part breaks it too.
    let breaking = |breaks: &dyn Fn(&JointFacts) -> bool| -> Option<Vec<Symbol>> {
        let mut symbols = Vec::new();
        for (symbol, facts) in parts {
            if breaks(facts) {
                symbols.push((*symbol)?);
            }
        }
        Some(symbols)
    };
    let mut out = Vec::new();
    if defaults.is_degenerate() {
        if !all.is_degenerate() {
            out.push(RuntimeState {
                entry: None,
                value: 0.0,
                while_zero: breaking(&|f| !f.swing_identically_zero),
            });
        }
        return out;
    }
    for (j, (default, every)) in (defaults.gradient_constant.iter())
        .zip(&all.gradient_constant)
        .enumerate()
    {
        let (Some(value), None) = (default, every) else {
            continue;
        };
        let while_zero = if *value == 0.0 {
            breaking(&|f| f.u1_depends_on[j] || f.u2_depends_on[j])
        } else {
            None
        };
        out.push(RuntimeState {
            entry: Some(j),
            value: *value,
            while_zero,
        });
    }
    out
}
