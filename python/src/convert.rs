//! Between Python and the command line's types: a report serialised as the command line's
//! JSON becomes plain Python objects (arrays of numbers become numpy arrays), and Python
//! arguments become the command line's text, read by its own value parsers so that the
//! bounds and the messages are the command line's.

use ndarray::{ArrayD, IxDyn};
use numpy::PyArray;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyString};
use serde_json::Value;

use crate::errors::{Kind, argument, error};

/// `report` as the command line's `--json` gives it, as Python objects.
pub fn report<'py>(py: Python<'py>, report: &impl serde::Serialize) -> PyResult<Bound<'py, PyAny>> {
    let value = serde_json::to_value(report)
        .map_err(|e| error(Kind::Internal, format!("cannot serialise the report: {e}")))?;
    value_to_python(py, &value)
}

/// A JSON value as Python: `null` is `None`, objects are dicts (in the JSON's key order),
/// and an array of numbers, or a non-empty array of equal-shaped such arrays, is a float64
/// numpy array of that shape; every other array (an empty one too) is a list.
pub fn value_to_python<'py>(py: Python<'py>, value: &Value) -> PyResult<Bound<'py, PyAny>> {
    Ok(match value {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => b.into_pyobject(py)?.to_owned().into_any(),
        Value::Number(n) => match (n.as_i64(), n.as_f64()) {
            (Some(i), _) => i.into_pyobject(py)?.into_any(),
            (None, Some(x)) => x.into_pyobject(py)?.into_any(),
            (None, None) => return Err(error(Kind::Internal, format!("number {n}"))),
        },
        Value::String(s) => PyString::new(py, s).into_any(),
        Value::Array(items) => match shape(value) {
            Some(shape) if !items.is_empty() => {
                let mut flat = Vec::new();
                numbers(value, &mut flat);
                let array = ArrayD::from_shape_vec(IxDyn(&shape), flat)
                    .map_err(|e| error(Kind::Internal, e.to_string()))?;
                PyArray::from_owned_array(py, array).into_any()
            }
            _ => {
                let list = PyList::empty(py);
                for item in items {
                    list.append(value_to_python(py, item)?)?;
                }
                list.into_any()
            }
        },
        Value::Object(map) => {
            let dict = PyDict::new(py);
            for (key, item) in map {
                dict.set_item(key, value_to_python(py, item)?)?;
            }
            dict.into_any()
        }
    })
}

/// The shape of a rectangular array of numbers (`[]` for a number), `None` for anything
/// else (an empty array is rectangular only as a leaf's neighbour: `None` here).
fn shape(value: &Value) -> Option<Vec<usize>> {
    match value {
        Value::Number(_) => Some(Vec::new()),
        Value::Array(items) => {
            let first = shape(items.first()?)?;
            for item in &items[1..] {
                if shape(item)? != first {
                    return None;
                }
            }
            Some(std::iter::once(items.len()).chain(first).collect())
        }
        _ => None,
    }
}

/// The numbers of a rectangular array, in row-major order.
fn numbers(value: &Value, out: &mut Vec<f64>) {
    match value {
        Value::Number(n) => out.push(n.as_f64().unwrap_or(f64::NAN)),
        Value::Array(items) => items.iter().for_each(|item| numbers(item, out)),
        _ => {}
    }
}

/// One value as the command line would read it: a string as written (the angle syntax,
/// `"3pi/4"`), a number in a form that reads back exactly.
pub fn entry(value: &Bound<'_, PyAny>) -> PyResult<String> {
    if let Ok(text) = value.cast::<PyString>() {
        return Ok(text.to_str()?.to_owned());
    }
    if value.is_instance_of::<pyo3::types::PyBool>() {
        return Err(argument(format!(
            "{} is a truth value, not a number",
            value.repr()?
        )));
    }
    match value.extract::<f64>() {
        Ok(x) => Ok(number(x)),
        Err(_) => Err(argument(format!(
            "{} is not a number (give a float or, for angles, a string such as \"3pi/4\")",
            value.repr()?
        ))),
    }
}

/// `x` written so that Rust's parser reads it back exactly.
pub fn number(x: f64) -> String {
    if x != 0.0 && x.is_finite() && !(1e-4..1e15).contains(&x.abs()) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// A sequence of values as the command line's comma-separated list.
pub fn list(values: &Bound<'_, PyAny>, name: &str) -> PyResult<String> {
    if values.is_instance_of::<PyString>() {
        return values.extract::<String>();
    }
    let items = values.try_iter().map_err(|_| {
        argument(format!(
            "{name}: {} is not a sequence of values",
            values.repr().map(|r| r.to_string()).unwrap_or_default()
        ))
    })?;
    let mut text = Vec::new();
    for item in items {
        text.push(entry(&item?).map_err(|e| prefixed(name, e))?);
    }
    Ok(text.join(","))
}

/// A value parsed by the command line's parser for `--name`, its error as clap words it.
pub fn parsed<T, E: std::fmt::Display>(
    name: &str,
    text: &str,
    parse: impl FnOnce(&str) -> Result<T, E>,
) -> PyResult<T> {
    parse(text).map_err(|e| argument(format!("invalid value '{text}' for '{name}': {e}")))
}

/// `error` with `name: ` before its message, the same class.
fn prefixed(name: &str, error: PyErr) -> PyErr {
    Python::attach(|py| {
        let message = error
            .value(py)
            .str()
            .map(|s| s.to_string())
            .unwrap_or_default();
        argument(format!("{name}: {message}"))
    })
}

/// A whole number for `--name` (a joint, a count), refused with a message when it is not.
pub fn whole(value: &Bound<'_, PyAny>, name: &str) -> PyResult<usize> {
    if value.is_instance_of::<pyo3::types::PyBool>() {
        return Err(argument(format!(
            "{name}: give a whole number, not a truth value"
        )));
    }
    value.extract::<usize>().map_err(|_| {
        argument(format!(
            "invalid value {} for '{name}': give a whole number from 1",
            value.repr().map(|r| r.to_string()).unwrap_or_default()
        ))
    })
}
