//! The exceptions: `ridx.Error` (a `ValueError`), `DecodeError`,
//! `EncodeError`, `CaptureError`, `EvaluationError`. A decode or encode
//! error carries the attributes of the CLI's error object: `kind`, `field`,
//! `value`, `min`, `max`, `unknown`, `index` (None where the error has none)
//! and `message`.

use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use serde_json::Value;

create_exception!(ridx, Error, PyValueError, "Every error ridx raises for bad input.");
create_exception!(
    ridx,
    DecodeError,
    Error,
    "Bytes that are not a valid message or pack; `field`, `value`, `min`, `max` say what and where."
);
create_exception!(
    ridx,
    EncodeError,
    Error,
    "A message that cannot be encoded; `field`, `value`, `min`, `max` say which value and its range."
);
create_exception!(ridx, CaptureError, Error, "A capture that cannot be read (on, or at all).");
create_exception!(ridx, EvaluationError, Error, "Inputs the uNMAC evaluator or the study refuse.");

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("Error", py.get_type::<Error>())?;
    m.add("DecodeError", py.get_type::<DecodeError>())?;
    m.add("EncodeError", py.get_type::<EncodeError>())?;
    m.add("CaptureError", py.get_type::<CaptureError>())?;
    m.add("EvaluationError", py.get_type::<EvaluationError>())?;
    Ok(())
}

/// Which exception an error object becomes.
#[derive(Clone, Copy)]
pub enum Kind {
    Decode,
    Encode,
}

/// The exception for the CLI's `{"error": {...}}` object `error`, with its
/// keys as attributes.
pub fn from_error_object(py: Python<'_>, kind: Kind, error: &Value) -> PyErr {
    let message = error.get("message").and_then(Value::as_str).unwrap_or("invalid input").to_owned();
    let err = match kind {
        Kind::Decode => DecodeError::new_err(message.clone()),
        Kind::Encode => EncodeError::new_err(message.clone()),
    };
    let exception = err.value(py);
    for key in ["kind", "field", "value", "min", "max", "unknown", "index"] {
        let value = match error.get(key) {
            Some(v) => crate::json::to_python(py, v),
            None => Ok(py.None()),
        };
        if let Ok(value) = value {
            let _ = exception.setattr(key, value);
        }
    }
    let _ = exception.setattr("message", message);
    err
}
