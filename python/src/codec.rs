//! `decode`, `encode`, `encode_pack`, `sizes`: the CLI's `ridx decode`,
//! `ridx encode` and `ridx sizes --json`, one input at a time.

use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyByteArray, PyBytes, PyString};
use ridx::json::{ErrorJson, MessageJson, MessagePackJson};
use ridx::{MessagePack, PackMode, Payload};
use serde_json::Value;

use crate::errors::{self, Kind};
use crate::json;

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(decode, m)?)?;
    m.add_function(wrap_pyfunction!(encode, m)?)?;
    m.add_function(wrap_pyfunction!(encode_pack, m)?)?;
    m.add_function(wrap_pyfunction!(sizes, m)?)?;
    Ok(())
}

/// The bytes of a bytes-like object (bytes, bytearray, memoryview, or
/// anything `bytes()` accepts but an int or a str).
pub fn bytes_of(data: &Bound<'_, PyAny>) -> PyResult<Vec<u8>> {
    if let Ok(b) = data.downcast::<PyBytes>() {
        return Ok(b.as_bytes().to_vec());
    }
    if let Ok(b) = data.downcast::<PyByteArray>() {
        return Ok(b.to_vec());
    }
    if data.is_instance_of::<pyo3::types::PyInt>() || data.is_instance_of::<PyString>() {
        return Err(PyTypeError::new_err("expected bytes, bytearray or memoryview"));
    }
    let builtins = data.py().import("builtins")?;
    let bytes = builtins.getattr("bytes")?.call1((data,))?;
    Ok(bytes.downcast::<PyBytes>()?.as_bytes().to_vec())
}

/// Hex text of `data`: a str as it is (the CLI's hex: separators and `0x`
/// allowed), bytes-like objects as their bytes.
pub fn hex_of(data: &Bound<'_, PyAny>) -> PyResult<String> {
    if let Ok(s) = data.downcast::<PyString>() {
        return Ok(s.to_cow()?.into_owned());
    }
    Ok(ridx::json::hex(&bytes_of(data)?))
}

/// A CLI output line: the object, or the exception its `{"error": …}` is.
fn line_result(py: Python<'_>, line: &str, kind: Kind) -> PyResult<PyObject> {
    let value: Value = serde_json::from_str(line)
        .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(format!("ridx produced unreadable JSON: {e}")))?;
    if let Some(error) = value.get("error") {
        return Err(errors::from_error_object(py, kind, error));
    }
    json::to_python(py, &value)
}

/// Decodes one 25-byte message or a message pack into the dict `ridx decode`
/// prints (same keys, enum names; `null` is None).
///
/// `data`: bytes, bytearray, memoryview, or hex text as the CLI takes it.
/// `strict`: apply the reference decoder's pack rules exactly.
/// Raises `ridx.DecodeError` (with `field`, `value`, `min`, `max`).
///
/// >>> ridx.decode("0212534e31" + "00" * 20)["uas_id"]
/// 'SN1'
/// >>> ridx.decode(bytes(3))
/// Traceback (most recent call last):
/// ridx.DecodeError: expected 25 bytes, got 3
#[pyfunction]
#[pyo3(signature = (data, *, strict = false))]
fn decode(py: Python<'_>, data: &Bound<'_, PyAny>, strict: bool) -> PyResult<PyObject> {
    if let Ok(text) = data.downcast::<PyString>() {
        // Hex text as the CLI reads it (separators, `0x`, the column at fault).
        let (line, _) = ridx_cli::decode_line(&text.to_cow()?, strict);
        return line_result(py, &line, Kind::Decode);
    }
    // Bytes: what `ridx_cli::decode_line` does after its hex. The views go
    // through JSON text as the CLI's do: serde_json writes a binary32 field
    // as its shortest binary32 decimal (0.1), a Value would hold it widened
    // to binary64 (0.10000000149011612).
    let bytes = bytes_of(data)?;
    let mode = if strict { PackMode::Strict } else { PackMode::Lenient };
    let decoded = match bytes.first() {
        Some(b) if b >> 4 == 0xF => MessagePack::decode(&bytes, mode).map(Payload::Pack),
        _ => ridx::decode(&bytes),
    };
    let value = match decoded {
        Ok(Payload::Message(m)) => serde_json::to_string(&MessageJson::from(&m)),
        Ok(Payload::Pack(p)) => serde_json::to_string(&MessagePackJson::from(&p)),
        Err(e) => {
            let error = serde_json::to_value(ErrorJson::from(&e)).unwrap_or(Value::Null);
            return Err(errors::from_error_object(py, Kind::Decode, &error));
        }
    }
    .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
    json::text_to_python(py, &value)
}

/// The bytes of the JSON value `value` as `ridx encode` builds them.
pub fn encode_value(py: Python<'_>, value: &Value, strict: bool) -> PyResult<Vec<u8>> {
    let (line, ok) = ridx_cli::encode_line(&value.to_string(), strict);
    if !ok {
        let error: Value = serde_json::from_str(&line).unwrap_or(Value::Null);
        return Err(errors::from_error_object(py, Kind::Encode, error.get("error").unwrap_or(&Value::Null)));
    }
    ridx::json::parse_hex(&line).ok_or_else(|| pyo3::exceptions::PyRuntimeError::new_err("ridx produced bad hex"))
}

/// Encodes a message or a message pack given as the dict `decode` returns
/// (what `ridx encode` takes), to its bytes.
///
/// `strict`: refuse packs the reference encoder refuses.
/// Raises `ridx.EncodeError` naming the field, its value and its range.
///
/// >>> message = ridx.decode("0212534e31" + "00" * 20)
/// >>> ridx.encode({**message, "uas_id": "SN2"}).hex()[:10]
/// '0212534e32'
/// >>> ridx.encode({**message, "ua_type": 16})
/// Traceback (most recent call last):
/// ridx.EncodeError: ua_type = 16 is outside 0..=15
#[pyfunction]
#[pyo3(signature = (message, *, strict = false))]
fn encode<'py>(py: Python<'py>, message: &Bound<'py, PyAny>, strict: bool) -> PyResult<Bound<'py, PyBytes>> {
    let value = json::from_python(message)?;
    Ok(PyBytes::new(py, &encode_value(py, &value, strict)?))
}

/// Encodes the messages (dicts as `decode` returns them) as one message
/// pack, to its bytes.
#[pyfunction]
#[pyo3(signature = (messages, *, protocol_version = None, strict = false))]
fn encode_pack<'py>(
    py: Python<'py>,
    messages: &Bound<'py, PyAny>,
    protocol_version: Option<i64>,
    strict: bool,
) -> PyResult<Bound<'py, PyBytes>> {
    let mut pack = serde_json::Map::new();
    pack.insert("message_type".into(), "message_pack".into());
    if let Some(v) = protocol_version {
        pack.insert("protocol_version".into(), v.into());
    }
    pack.insert("messages".into(), json::from_python(messages)?);
    Ok(PyBytes::new(py, &encode_value(py, &Value::Object(pack), strict)?))
}

/// Bytes, frames and air time per transport for standard Remote ID and
/// Candidates 1-3 at each Location interval (seconds): `ridx sizes --json`.
#[pyfunction]
#[pyo3(signature = (intervals = vec![1.0, 0.1, 0.02]))]
fn sizes(py: Python<'_>, intervals: Vec<f64>) -> PyResult<PyObject> {
    let text = ridx_cli::sizes(&intervals, true).map_err(crate::errors::EvaluationError::new_err)?;
    json::text_to_python(py, &text)
}
