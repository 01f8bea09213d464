//! `swingarm._native`, the compiled part of the Python package `swingarm`: arms (bundled,
//! on their generated code, or read from a description), their swing angles for batches
//! of configurations as numpy arrays, and the command line's analyses.

mod arm;
mod batch;
mod bundled;
mod convert;
mod errors;

use pyo3::prelude::*;

/// The module.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<arm::Arm>()?;
    m.add_class::<batch::Swings>()?;
    m.add_function(wrap_pyfunction!(arm::load, m)?)?;
    m.add_function(wrap_pyfunction!(arm::bundled, m)?)?;
    m.add_function(wrap_pyfunction!(arm::run_scenario, m)?)?;
    let names: Vec<&str> = bundled::BUNDLED.iter().map(|arm| arm.name).collect();
    m.add("BUNDLED", names)?;
    m.add("SCENARIOS", swingarm_cli::scenario::NAMES.to_vec())?;
    Ok(())
}
