//! `surveil._core`: the surveil core (no Rerun) as a Python extension.
//! [`scenario`] reads scenarios as the CLI does, [`simulation`] steps one
//! with the GIL released, [`batch`] flies sweeps on threads; the pure-Python
//! package beside it (`surveil/`) builds the environments on them.

mod batch;
mod errors;
mod scenario;
mod simulation;

use pyo3::prelude::*;

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("ScenarioError", py.get_type::<errors::ScenarioError>())?;
    m.add("SteerError", py.get_type::<errors::SteerError>())?;
    m.add("ActionLogError", py.get_type::<errors::ActionLogError>())?;
    m.add_class::<scenario::Scenario>()?;
    m.add_class::<simulation::Simulation>()?;
    m.add_function(wrap_pyfunction!(batch::sweep_json, m)?)?;
    m.add_function(wrap_pyfunction!(scenario::builtin_names, m)?)?;
    m.add_function(wrap_pyfunction!(simulation::replay_json, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    // The metrics' keys that measure the machine (the core's one list).
    m.add("TIMING_KEYS", surveil_core::metrics::TIMING_KEYS.to_vec())?;
    Ok(())
}
