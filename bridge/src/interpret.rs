//! The compiler's table of entry points run as numbers: a [`Derivation`]'s single-joint
//! flat entry point (`gradient_joint_i_into`) executed step by step at a configuration —
//! its code's `let`s, the classification (`SwingState::of`), the arctangents, the
//! stores and clears, the branch on a regular angle — as the emitted Rust runs it. This
//! holds what `compile` would emit to the reference for an arm read at run time (a
//! vendor's URDF from an installed package) without building a crate for it.

use std::collections::BTreeMap;

use swingarm::{Gradient, Swing, SwingState};
use swingarm_codegen::derive::{Array, Body, Derivation, Kind, Order, Step};
use swingarm_codegen::expr::{Code, Expr, Name};

/// What went wrong running the code (a bug in the compiler, never the arm's fault).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum InterpretError {
    /// The derivation has no entry point of this kind.
    #[error("the derivation has no entry point {0}")]
    Missing(String),
    /// A value read before it was bound.
    #[error("{entry}: {name} is read before it is bound")]
    Unbound {
        /// The entry point.
        entry: String,
        /// The value.
        name: String,
    },
    /// The entry point's body is not what its kind computes.
    #[error("{0}: its body is not a swing angle's")]
    Body(String),
    /// `q` does not have the arm's joint count.
    #[error("{given} joint values for {dof} joints")]
    Dof {
        /// The values given.
        given: usize,
        /// The arm's joints.
        dof: usize,
    },
}

/// `expr` at `q` with the bound `values`.
fn eval(
    expr: &Expr,
    q: &[f64],
    values: &BTreeMap<Name, f64>,
    entry: &str,
) -> Result<f64, InterpretError> {
    Ok(match expr {
        Expr::Number(x) => *x,
        Expr::Cos(k) => libm::cos(q[*k]),
        Expr::Sin(k) => libm::sin(q[*k]),
        Expr::Var(name) => *values.get(name).ok_or_else(|| InterpretError::Unbound {
            entry: entry.to_owned(),
            name: name.to_string(),
        })?,
        Expr::Sum(terms) => {
            let mut sum = 0.0;
            for term in terms {
                sum += eval(term, q, values, entry)?;
            }
            sum
        }
        Expr::Product {
            coefficient,
            factors,
        } => {
            let mut product = *coefficient;
            for factor in factors {
                product *= eval(factor, q, values, entry)?;
            }
            product
        }
        Expr::Quotient(a, b) => eval(a, q, values, entry)? / eval(b, q, values, entry)?,
    })
}

/// Joint `joint`'s (zero-based) swing angle and gradient at `q` as the emitted
/// `gradient_joint_i_into` computes them (and `gradient_joint_i` returns them).
pub fn swing_gradient<const N: usize>(
    derivation: &Derivation,
    joint: usize,
    q: &[f64; N],
) -> Result<Swing<Gradient<N>>, InterpretError> {
    let dof = derivation.model().dof();
    if dof != N {
        return Err(InterpretError::Dof { given: N, dof });
    }
    let kind = Kind::Swing {
        joint,
        order: Order::Gradient,
    };
    let entry = derivation
        .entry_point(kind)
        .ok_or_else(|| InterpretError::Missing(kind.name()))?;
    let name = kind.name();
    if q.iter().any(|x| !x.is_finite()) {
        return Ok(Swing::Invalid);
    }
    let Body::Flat(steps) = &entry.body else {
        return Err(InterpretError::Body(name));
    };
    let mut machine = Machine {
        q,
        code: &entry.code,
        entry: &name,
        values: BTreeMap::new(),
        theta: [0.0],
        gradient: [0.0; N],
        // A joint whose swing angle is identically zero is never classified.
        state: SwingState::AxisAligned,
    };
    for step in steps {
        machine.step(step)?;
    }
    let Machine {
        theta,
        gradient,
        state,
        ..
    } = machine;
    Ok(Swing::<Gradient<N>>::from_flat(state, theta, &gradient))
}

/// A single-joint gradient entry point being run: the values bound so far and what it
/// has written.
struct Machine<'a, const N: usize> {
    q: &'a [f64; N],
    code: &'a Code,
    entry: &'a str,
    values: BTreeMap<Name, f64>,
    theta: [f64; 1],
    gradient: [f64; N],
    state: SwingState,
}

impl<const N: usize> Machine<'_, N> {
    fn eval(&self, expr: &Expr) -> Result<f64, InterpretError> {
        eval(expr, self.q, &self.values, self.entry)
    }

    /// `array[slot]`, for the arrays a gradient entry point writes.
    fn entry(&mut self, array: Array, slot: usize) -> Result<&mut f64, InterpretError> {
        let place = match array {
            Array::Theta => self.theta.get_mut(slot),
            Array::Gradient => self.gradient.get_mut(slot),
            Array::Hessian => None,
        };
        place.ok_or_else(|| InterpretError::Body(self.entry.to_owned()))
    }

    fn step(&mut self, step: &Step) -> Result<(), InterpretError> {
        match step {
            Step::Code(k) => {
                let code = self.code;
                for binding in code.segments.get(*k).into_iter().flatten() {
                    let value = self.eval(&binding.value)?;
                    self.values.insert(binding.name.clone(), value);
                }
            }
            Step::Let(binding) => {
                let value = self.eval(&binding.value)?;
                self.values.insert(binding.name.clone(), value);
            }
            Step::Store { array, slot, value } => {
                let value = self.eval(value)?;
                *self.entry(*array, *slot)? = value;
            }
            Step::Clear { array, start, len } => {
                // As the runtime's `math::clear`: entries past the end are not touched.
                for slot in *start..start + len {
                    if let Ok(entry) = self.entry(*array, slot) {
                        *entry = 0.0;
                    }
                }
            }
            Step::Classify {
                u1,
                u2,
                scale_squared,
                ..
            } => {
                let (u1, u2, s) = (self.eval(u1)?, self.eval(u2)?, self.eval(scale_squared)?);
                self.state = SwingState::of(u1, u2, s);
            }
            Step::Angles(angles) => {
                for angle in angles {
                    let (u1, u2) = (self.eval(&angle.u1)?, self.eval(&angle.u2)?);
                    self.theta[0] = self.state.angle(libm::atan2(u1, u2));
                }
            }
            Step::Regular { then, otherwise } => {
                let steps = if self.state == SwingState::Regular {
                    then
                } else {
                    otherwise
                };
                for step in steps {
                    self.step(step)?;
                }
            }
            Step::Scope(steps) => {
                for step in steps {
                    self.step(step)?;
                }
            }
        }
        Ok(())
    }
}
