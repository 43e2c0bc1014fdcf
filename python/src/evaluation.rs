//! `unmac` (the uNMAC radius of two aircraft per profile, as `ridx unmac
//! --json`), `simulate` and `study_config` (the flight study, as `ridx
//! simulate --json`).

use std::sync::Mutex;
use std::sync::atomic::{AtomicU64, Ordering};

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyList, PyString};
use ridx::study::{Shard, StudyConfig};
use serde_json::Value;

use crate::codec::{encode_value, hex_of};
use crate::errors::EvaluationError;
use crate::json;

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(unmac, m)?)?;
    m.add_function(wrap_pyfunction!(simulate, m)?)?;
    m.add_function(wrap_pyfunction!(study_config, m)?)?;
    Ok(())
}

/// One aircraft as the CLI's argument: a str as it is (hex of a pack,
/// hex messages separated by commas, or a JSON file's path), bytes as hex,
/// a list of messages (bytes, hex or dicts as `decode` returns) as hex
/// separated by commas, a dict (a message or a pack) as its hex.
fn aircraft_argument(py: Python<'_>, aircraft: &Bound<'_, PyAny>) -> PyResult<String> {
    if aircraft.is_instance_of::<PyString>() {
        return hex_of(aircraft);
    }
    let one = |item: &Bound<'_, PyAny>| -> PyResult<String> {
        if item.downcast::<pyo3::types::PyDict>().is_ok() {
            Ok(ridx::json::hex(&encode_value(py, &json::from_python(item)?, false)?))
        } else {
            hex_of(item)
        }
    };
    if let Ok(list) = aircraft.downcast::<PyList>() {
        return Ok(list.iter().map(|item| one(&item)).collect::<PyResult<Vec<_>>>()?.join(","));
    }
    if let Ok(tuple) = aircraft.downcast::<pyo3::types::PyTuple>() {
        return Ok(tuple.iter().map(|item| one(&item)).collect::<PyResult<Vec<_>>>()?.join(","));
    }
    one(aircraft)
}

/// The uNMAC radius of aircraft `a` and `b` per profile, with its terms
/// (`airframe_m`, `localization_m`, `mobility_m`) and whether their current
/// distance violates it: the dict of `ridx unmac A B --json`.
///
/// `a`, `b`: an aircraft's messages: a pack's bytes or hex, a list of
/// messages (bytes, hex, or dicts as `decode` returns them), or a str as
/// the CLI takes it. `profile`: keep that profile only (`"remote_id"`,
/// `"candidate_1"`, …). `policy`: `"conservative"` or `"cooperative"`, which
/// adds each aircraft's trust verdict and the inputs the policy overrides
/// (`ridx unmac --policy`). `interval`: Δt (s) for an aircraft that
/// broadcasts none. `trusted_keys`: a DRIP key file (implies a policy).
#[pyfunction]
#[pyo3(signature = (a, b, *, profile = None, policy = None, interval = None, trusted_keys = None))]
fn unmac(
    py: Python<'_>,
    a: &Bound<'_, PyAny>,
    b: &Bound<'_, PyAny>,
    profile: Option<&str>,
    policy: Option<&str>,
    interval: Option<f64>,
    trusted_keys: Option<std::path::PathBuf>,
) -> PyResult<PyObject> {
    let (a, b) = (aircraft_argument(py, a)?, aircraft_argument(py, b)?);
    let text = if policy.is_some() || trusted_keys.is_some() {
        ridx_cli::trust::policy_from_name(policy.unwrap_or("conservative")).and_then(|policy| {
            let trust = ridx_cli::trust::trust_from_key_file(trusted_keys.as_deref())?;
            ridx_cli::trust::unmac_with_policy(&a, &b, interval, policy, &trust, true)
        })
    } else {
        ridx_cli::unmac(&a, &b, interval, true)
    }
    .map_err(EvaluationError::new_err)?;
    let mut value: Value = serde_json::from_str(&text).map_err(|e| EvaluationError::new_err(e.to_string()))?;
    if let Some(name) = profile {
        let profiles = value.get_mut("profiles").and_then(Value::as_object_mut);
        let chosen = profiles.as_ref().and_then(|p| p.get(name)).cloned().ok_or_else(|| {
            let names = ridx::evaluation::Profile::REPORT_ORDER.map(|p| p.as_str()).join(", ");
            PyValueError::new_err(format!("profile {name:?}: expected one of {names}"))
        })?;
        if let Some(profiles) = profiles {
            profiles.clear();
            profiles.insert(name.into(), chosen);
        }
    }
    json::to_python(py, &value)
}

/// The study's configuration from `simulate`'s options (the CLI's defaults).
#[allow(clippy::too_many_arguments)]
fn config(
    trajectories: Option<u64>,
    densities: Vec<f64>,
    intervals: Vec<f64>,
    error: &str,
    takeoff: &str,
    seed: u64,
    paper: bool,
    quantise: bool,
) -> PyResult<StudyConfig> {
    Ok(StudyConfig {
        densities_per_km2: densities,
        trajectories: trajectories.unwrap_or(if paper { 10_000_000 } else { 1_000_000 }),
        intervals_s: intervals,
        error: ridx_cli::study::parse_error(error).map_err(PyValueError::new_err)?,
        takeoff: ridx_cli::study::parse_takeoff(takeoff).map_err(PyValueError::new_err)?,
        seed,
        quantise,
        ..StudyConfig::default()
    })
}

/// The `config` object of `ridx simulate --json` for these options.
#[pyfunction]
#[pyo3(signature = (*, trajectories = None, densities = vec![1.0, 5.0, 10.0, 20.0, 50.0, 100.0],
    intervals = vec![1.0, 0.1, 0.02], error = "realised", takeoff = "sync", seed = 1, paper = false, quantise = true))]
#[allow(clippy::too_many_arguments)]
fn study_config(
    py: Python<'_>,
    trajectories: Option<u64>,
    densities: Vec<f64>,
    intervals: Vec<f64>,
    error: &str,
    takeoff: &str,
    seed: u64,
    paper: bool,
    quantise: bool,
) -> PyResult<PyObject> {
    let c = config(trajectories, densities, intervals, error, takeoff, seed, paper, quantise)?;
    json::to_python(py, &ridx_cli::study::config_json(&c))
}

/// The paper's flight study: conflicts and collisions per flight hour per
/// profile, density and Δt, as the `results` of `ridx simulate --json`
/// (one dict per density × Δt × profile). The options are the CLI's; the
/// same seed gives the same result bit for bit, whatever `threads`.
///
/// Runs with the GIL released. `progress(done, total)`, if given, is
/// called with the trajectories simulated so far, about every 1 %.
///
/// >>> rows = ridx.simulate(trajectories=10_000, densities=[10.0], seed=7)
/// >>> {r["profile"] for r in rows} >= {"mac", "remote_id"}
/// True
#[pyfunction]
#[pyo3(signature = (*, trajectories = None, densities = vec![1.0, 5.0, 10.0, 20.0, 50.0, 100.0],
    intervals = vec![1.0, 0.1, 0.02], error = "realised", takeoff = "sync", seed = 1, paper = false,
    quantise = true, threads = None, progress = None))]
#[allow(clippy::too_many_arguments)]
fn simulate(
    py: Python<'_>,
    trajectories: Option<u64>,
    densities: Vec<f64>,
    intervals: Vec<f64>,
    error: &str,
    takeoff: &str,
    seed: u64,
    paper: bool,
    quantise: bool,
    threads: Option<usize>,
    progress: Option<PyObject>,
) -> PyResult<PyObject> {
    let c = config(trajectories, densities, intervals, error, takeoff, seed, paper, quantise)?;
    let plan = c.plan().map_err(|e| EvaluationError::new_err(e.to_string()))?;
    let total: u64 = plan.iter().map(|p| p.batches * p.aircraft_per_batch as u64).sum();
    let mut pool = rayon::ThreadPoolBuilder::new();
    if let Some(n) = threads {
        pool = pool.num_threads(n);
    }
    let pool = pool.build().map_err(|e| EvaluationError::new_err(format!("threads = {threads:?}: {e}")))?;
    let done = AtomicU64::new(0);
    let reported = AtomicU64::new(0);
    let last_called = Mutex::new(0u64);
    let callback_error: Mutex<Option<PyErr>> = Mutex::new(None);
    let report = |n: u64| {
        let Some(callback) = &progress else { return };
        let now = done.fetch_add(n, Ordering::Relaxed) + n;
        let percent = now * 100 / total.max(1);
        if reported.fetch_max(percent, Ordering::Relaxed) < percent {
            // Two workers can pass the percent test in one order and reach the
            // GIL in the other: the last count called, under its lock, keeps the
            // calls in order (the lock is always taken before the GIL).
            let mut last = last_called.lock().unwrap_or_else(|p| p.into_inner());
            if now <= *last {
                return;
            }
            *last = now;
            Python::with_gil(|py| {
                if let Err(e) = callback.call1(py, (now, total)) {
                    let mut slot = callback_error.lock().unwrap_or_else(|p| p.into_inner());
                    slot.get_or_insert(e);
                }
            });
        }
    };
    let counts = py
        .allow_threads(|| pool.install(|| ridx::study::run(&c, Shard::WHOLE, &report)))
        .map_err(|e| EvaluationError::new_err(e.to_string()))?;
    if let Some(e) = callback_error.into_inner().unwrap_or_else(|p| p.into_inner()) {
        return Err(e);
    }
    let rows = ridx::study::results(&c, &counts);
    let value = ridx_cli::study::results_json(&c, &rows);
    json::to_python(py, value.get("results").unwrap_or(&Value::Null))
}
