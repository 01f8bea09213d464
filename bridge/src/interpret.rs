//! The compiler's straight-line code run as numbers: the [`Derivation`]'s single-joint
//! entry points evaluated at a configuration, finished by the runtime exactly as the
//! emitted Rust finishes them (`Swing::from_partials` with the proven-constant entries).
//! This holds what `compile` would emit to the reference for an arm read at run time (a
//! vendor's URDF from an installed package) without building a crate for it.

use std::collections::BTreeMap;

use swingarm::{FirstPartials, Gradient, KnownEntries, Swing, Terms};
use swingarm_codegen::derive::{Body, Derivation, Kind, Order};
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

/// The values of `code`'s `let`s at `q`, every segment in order.
fn run(code: &Code, q: &[f64], entry: &str) -> Result<BTreeMap<Name, f64>, InterpretError> {
    let mut values = BTreeMap::new();
    for binding in code.lets() {
        let value = eval(&binding.value, q, &values, entry)?;
        values.insert(binding.name.clone(), value);
    }
    Ok(values)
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
/// `gradient_joint_i` computes them.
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
    let (terms, first) = match &entry.body {
        Body::AxisAligned => return Ok(Swing::AxisAligned),
        Body::Swing {
            terms,
            first: Some(first),
            ..
        } => (terms, first),
        _ => return Err(InterpretError::Body(name)),
    };
    let values = run(&entry.code, q, &name)?;
    let at = |e: &Expr| eval(e, q, &values, &name);
    let scale = terms.scale;
    let terms = Terms {
        u1: at(&terms.u1)? * scale,
        u2: at(&terms.u2)? * scale,
        scale: at(&terms.norm_squared)?.sqrt() * scale,
    };
    let mut partials = FirstPartials {
        u1: [0.0; N],
        u2: [0.0; N],
    };
    for j in 0..N {
        partials.u1[j] = at(&first[0][j])?;
        partials.u2[j] = at(&first[1][j])?;
    }
    let mut known: KnownEntries<N> = [None; N];
    let facts = &derivation.facts()[joint];
    for (j, entry) in known.iter_mut().enumerate() {
        *entry = facts.gradient_constant.get(j).copied().flatten();
    }
    Ok(Swing::from_partials(terms, &partials, &known))
}
