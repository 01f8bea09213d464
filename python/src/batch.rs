//! Swing angles of many configurations at once: the rows of `q` through an arm's
//! evaluator (the generated code's flat entry points for a bundled arm; for a description
//! read at run time, the batch entry points of [`BatchReference`], several configurations
//! in vector lanes), outside the GIL, into arrays that become numpy's without a copy.

use ndarray::{ArrayD, IxDyn};
use numpy::{PyArray, PyReadonlyArrayDyn};
use pyo3::prelude::*;
use swingarm::batch::BatchReference;
use swingarm::{Config, Joint, ParameterError, Swing, SwingAngles, SwingState};

use crate::errors::{Kind, argument, error};

/// What a batch evaluates beside the angles.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Order {
    /// `θ̂` alone.
    Value,
    /// `θ̂` and `∇θ̂`.
    Gradient,
    /// `θ̂`, `∇θ̂` and `H(θ̂)`.
    Hessian,
}

/// What a batch is asked for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Asked {
    /// The derivatives.
    pub order: Order,
    /// Whether the conditioning too.
    pub conditioning: bool,
}

/// The arrays of a batch of `rows` configurations of an `n`-joint arm, row-major: `theta`
/// `rows × n`, `gradient` `rows × n × n` and `hessian` `rows × n × n × n` (empty when not
/// asked for), `state` `rows × n` ([`state_code`]), `conditioning` `rows × n` (empty when
/// not asked for).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Outputs {
    /// The swing angles (0 where undefined by Eq. 7 or for an invalid configuration).
    pub theta: Vec<f64>,
    /// The gradients, 0 where undefined.
    pub gradient: Vec<f64>,
    /// The Hessians, 0 where undefined.
    pub hessian: Vec<f64>,
    /// Each swing angle's case.
    pub state: Vec<u8>,
    /// `|(u_i1, u_i2)| / (‖s*_{i−1}‖ ‖g‖)`.
    pub conditioning: Vec<f64>,
}

impl Outputs {
    /// Zeroed arrays for `rows` configurations of `n` joints.
    fn new(rows: usize, n: usize, order: Order, conditioning: bool) -> Outputs {
        let per = |k: usize| rows * n.pow(k as u32);
        Outputs {
            theta: vec![0.0; per(1)],
            gradient: vec![0.0; if order == Order::Value { 0 } else { per(2) }],
            hessian: vec![0.0; if order == Order::Hessian { per(3) } else { 0 }],
            state: vec![0; per(1)],
            conditioning: vec![0.0; if conditioning { per(1) } else { 0 }],
        }
    }
}

/// The code of a state in the `state` array: 0 regular, 1 axis-aligned (Eq. 7), 2
/// inverted (`θ̂ = π`), 3 invalid (a configuration that is not finite).
pub fn state_code(state: SwingState) -> u8 {
    match state {
        SwingState::Regular => 0,
        SwingState::AxisAligned => 1,
        SwingState::Inverted => 2,
        SwingState::Invalid => 3,
    }
}

/// An arm's swing angles for rows of configurations, safe to run outside the GIL.
pub trait Evaluator: Send + Sync {
    /// The joint count.
    fn dof(&self) -> usize;

    /// Fills `out` (as [`Outputs::new`] made it) for the rows of `q`, `dof` values each.
    fn evaluate(&self, q: &[f64], order: Order, out: &mut Outputs);

    /// Fills `out` with the conditioning of each joint at each row of `q`.
    fn conditioning(&self, q: &[f64], out: &mut [f64]);
}

/// Evaluates every row of `q` (`dof` values each): the one place a batch is computed.
pub fn evaluate(arm: &dyn Evaluator, q: &[f64], asked: Asked) -> Outputs {
    let n = arm.dof();
    let rows = q.len() / n.max(1);
    let mut out = Outputs::new(rows, n, asked.order, asked.conditioning);
    arm.evaluate(q, asked.order, &mut out);
    if asked.conditioning {
        arm.conditioning(q, &mut out.conditioning);
    }
    out
}

/// `|(u_i1, u_i2)| / (‖s*_{i−1}‖ ‖g‖)` for every joint of every row: the product of the
/// sines of the angles that `s*_{i−1}` and `g` make with the joint's axis, 1 at best, 0 at
/// Eq. 7 (and for a configuration that is not finite, or no mass beyond the joint). The
/// gradient of Eq. 8 grows as its inverse.
pub fn conditioning_of<A: SwingAngles<N>, const N: usize>(arm: &A, q: &[f64], out: &mut [f64]) {
    for (row, out) in q.chunks_exact(N).zip(out.chunks_exact_mut(N)) {
        let config = Config::<N>::from_row_slice(row);
        for (joint, out) in Joint::<N>::all().zip(out) {
            let terms = arm.swing_terms(joint, &config);
            let ratio = terms.u1.hypot(terms.u2) / terms.scale;
            *out = if ratio.is_finite() { ratio } else { 0.0 };
        }
    }
}

/// A description read at run time: joint by joint, every row in one call of the batch
/// entry points (`swing_*_batch`), then each answer written to its row.
impl<const N: usize> Evaluator for BatchReference<N> {
    fn dof(&self) -> usize {
        N
    }

    fn evaluate(&self, q: &[f64], order: Order, out: &mut Outputs) {
        let configs: Vec<Config<N>> = q.chunks_exact(N).map(Config::<N>::from_row_slice).collect();
        for joint in Joint::<N>::all() {
            let i = joint.index();
            match order {
                Order::Value => {
                    let swings = answers(&configs, |q, out| self.swing_angles_batch(joint, q, out));
                    for (r, swing) in swings.iter().enumerate() {
                        write(swing, r * N + i, out);
                    }
                }
                Order::Gradient => {
                    let swings =
                        answers(&configs, |q, out| self.swing_gradients_batch(joint, q, out));
                    for (r, swing) in swings.iter().enumerate() {
                        write(swing, r * N + i, out);
                        if let Some(g) = swing.gradient() {
                            let row = (r * N + i) * N;
                            out.gradient[row..row + N].copy_from_slice(g.as_slice());
                        }
                    }
                }
                Order::Hessian => {
                    let swings =
                        answers(&configs, |q, out| self.swing_hessians_batch(joint, q, out));
                    for (r, swing) in swings.iter().enumerate() {
                        write(swing, r * N + i, out);
                        if let Some(d) = swing.derivatives() {
                            let row = (r * N + i) * N;
                            out.gradient[row..row + N].copy_from_slice(d.gradient.as_slice());
                            // nalgebra is column-major; the Hessian is symmetric, but
                            // write it row by row all the same.
                            let block = &mut out.hessian[row * N..(row + N) * N];
                            for (j, h_row) in block.chunks_exact_mut(N).enumerate() {
                                for (k, entry) in h_row.iter_mut().enumerate() {
                                    *entry = d.hessian[(j, k)];
                                }
                            }
                        }
                    }
                }
            }
        }
    }

    fn conditioning(&self, q: &[f64], out: &mut [f64]) {
        conditioning_of(self, q, out);
    }
}

/// One joint's answers for every configuration, from a batch entry point.
fn answers<D: Clone, const N: usize>(
    configs: &[Config<N>],
    batch: impl FnOnce(&[Config<N>], &mut [Swing<D>]) -> Result<(), ParameterError>,
) -> Vec<Swing<D>> {
    let mut out = vec![Swing::Invalid; configs.len()];
    // A batch entry point's one error is a length mismatch, and `out` has the input's
    // length; were it otherwise, every answer would read as invalid, never as a stale one.
    if batch(configs, &mut out).is_err() {
        out.fill(Swing::Invalid);
    }
    out
}

/// One answer's angle and state at `index` of the `theta` and `state` arrays, as the
/// flat entry points write them (0 where the angle is undefined).
fn write<D>(swing: &Swing<D>, index: usize, out: &mut Outputs) {
    out.theta[index] = swing.defined_angle().unwrap_or(0.0);
    out.state[index] = state_code(swing.state());
}

/// The rows of `q` for an arm of `dof` joints: any array-like of real numbers of shape
/// `(dof,)` or `(N, dof)`, converted to contiguous float64 (a copy when it is not
/// already), or an `ArgumentError` saying what is wrong.
pub fn rows(
    py: Python<'_>,
    q: &Bound<'_, PyAny>,
    robot: &str,
    dof: usize,
) -> PyResult<(Vec<f64>, usize)> {
    let numpy = py.import("numpy")?;
    let array = numpy
        .call_method1("asarray", (q,))
        .map_err(|e| argument(format!("q cannot be read as an array of joint values: {e}")))?;
    let dtype = array.getattr("dtype")?;
    let kind: String = dtype.getattr("kind")?.extract()?;
    if !matches!(kind.as_str(), "f" | "i" | "u") {
        return Err(argument(format!(
            "q has dtype {}; give real joint values in radians (an array of floats or integers)",
            dtype.str()?
        )));
    }
    let shape: Vec<usize> = array.getattr("shape")?.extract()?;
    let count = match shape.as_slice() {
        [n] if *n == dof => 1,
        [count, n] if *n == dof => *count,
        _ => {
            let shape = array.getattr("shape")?.repr()?.to_string();
            return Err(argument(format!(
                "q has shape {shape} but {robot} has {dof} joints: give an array of shape ({dof},) or (N, {dof})"
            )));
        }
    };
    let array = numpy.call_method1("ascontiguousarray", (array, "float64"))?;
    let array: PyReadonlyArrayDyn<'_, f64> = array
        .extract()
        .map_err(|e| error(Kind::Internal, format!("q as float64: {e}")))?;
    let values = array
        .as_slice()
        .map_err(|e| error(Kind::Internal, format!("q not contiguous: {e}")))?
        .to_vec();
    Ok((values, count))
}

/// What [`evaluate`] computed, as numpy arrays.
#[pyclass(module = "swingarm", frozen)]
pub struct Swings {
    /// `θ̂`, shape `(N, n)`, float64.
    #[pyo3(get)]
    theta: Py<PyAny>,
    /// `∇θ̂`, shape `(N, n, n)` (`gradient[r, i, j] = ∂θ̂_{i+1}/∂q_{j+1}`), or `None`.
    #[pyo3(get)]
    gradient: Py<PyAny>,
    /// `H(θ̂)`, shape `(N, n, n, n)`, or `None`.
    #[pyo3(get)]
    hessian: Py<PyAny>,
    /// Each swing angle's case, shape `(N, n)`, uint8 (see `swingarm.State`).
    #[pyo3(get)]
    state: Py<PyAny>,
    /// `|(u_i1, u_i2)| / (‖s*_{i−1}‖ ‖g‖)`, shape `(N, n)`, float64, or `None`.
    #[pyo3(get)]
    conditioning: Py<PyAny>,
}

#[pymethods]
impl Swings {
    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        let shape = self.theta.bind(py).getattr("shape")?.repr()?.to_string();
        let mut asked = vec!["theta"];
        for (name, value) in [
            ("gradient", &self.gradient),
            ("hessian", &self.hessian),
            ("conditioning", &self.conditioning),
        ] {
            if !value.is_none(py) {
                asked.push(name);
            }
        }
        Ok(format!(
            "Swings(shape={shape}, arrays={})",
            asked.join(", ")
        ))
    }
}

impl Swings {
    /// The arrays of `out` for `rows` configurations of `n` joints.
    pub fn new(
        py: Python<'_>,
        out: Outputs,
        asked: Asked,
        rows: usize,
        n: usize,
    ) -> PyResult<Swings> {
        let array = |data: Vec<f64>, k: u32, asked: bool| -> PyResult<Py<PyAny>> {
            if !asked {
                return Ok(py.None());
            }
            let shape: Vec<usize> = std::iter::once(rows).chain((0..k).map(|_| n)).collect();
            shaped(py, data, &shape)
        };
        let state = ArrayD::from_shape_vec(IxDyn(&[rows, n]), out.state)
            .map_err(|e| error(Kind::Internal, e.to_string()))?;
        Ok(Swings {
            theta: array(out.theta, 1, true)?,
            gradient: array(out.gradient, 2, asked.order != Order::Value)?,
            hessian: array(out.hessian, 3, asked.order == Order::Hessian)?,
            state: PyArray::from_owned_array(py, state).into_any().unbind(),
            conditioning: array(out.conditioning, 1, asked.conditioning)?,
        })
    }
}

/// `data` as a numpy array of `shape`, without a copy.
fn shaped(py: Python<'_>, data: Vec<f64>, shape: &[usize]) -> PyResult<Py<PyAny>> {
    let array = ArrayD::from_shape_vec(IxDyn(shape), data)
        .map_err(|e| error(Kind::Internal, e.to_string()))?;
    Ok(PyArray::from_owned_array(py, array).into_any().unbind())
}
