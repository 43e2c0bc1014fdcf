//! `decode_many`: n messages of 25 bytes into one buffer of fixed-size
//! records that numpy reads as a structured array (`ridx.decode_many` gives
//! it its dtype from [`RECORD_FIELDS`]): no Python object per message, and
//! the loop runs with the GIL released.
//!
//! Location rows go through `LocationValues::decode_into`, the library's
//! fastest Location path; Basic ID rows through `BasicId::decode`. Every
//! other row keeps its message type and protocol version and `decoded` 0.
//! An unknown reading (the JSON's `null`) is NaN.

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyByteArray, PyBytes, PyMemoryView};
use ridx::{BasicId, LocationValues, MESSAGE_SIZE};

/// Byte offsets of a record's fields (little-endian, as numpy's `<f8`, `<f4`).
mod field {
    pub const LATITUDE: usize = 0;
    pub const LONGITUDE: usize = 8;
    pub const DIRECTION: usize = 16;
    pub const SPEED_HORIZONTAL: usize = 20;
    pub const SPEED_VERTICAL: usize = 24;
    pub const ALTITUDE_BARO: usize = 28;
    pub const ALTITUDE_GEO: usize = 32;
    pub const HEIGHT: usize = 36;
    pub const TIMESTAMP: usize = 40;
    pub const MESSAGE_TYPE: usize = 44;
    pub const PROTOCOL_VERSION: usize = 45;
    pub const DECODED: usize = 46;
    pub const STATUS: usize = 47;
    pub const HEIGHT_TYPE: usize = 48;
    pub const HORIZ_ACCURACY: usize = 49;
    pub const VERT_ACCURACY: usize = 50;
    pub const BARO_ACCURACY: usize = 51;
    pub const SPEED_ACCURACY: usize = 52;
    pub const TS_ACCURACY: usize = 53;
    pub const UA_TYPE: usize = 54;
    pub const ID_TYPE: usize = 55;
    pub const UAS_ID: core::ops::Range<usize> = 56..76;
    /// Record size: a multiple of 8, so every f8 stays aligned.
    pub const SIZE: usize = 80;
}

/// (name, numpy format, offset) of every field of a record.
const RECORD_FIELDS: [(&str, &str, usize); 22] = [
    ("latitude", "<f8", field::LATITUDE),
    ("longitude", "<f8", field::LONGITUDE),
    ("direction", "<f4", field::DIRECTION),
    ("speed_horizontal", "<f4", field::SPEED_HORIZONTAL),
    ("speed_vertical", "<f4", field::SPEED_VERTICAL),
    ("altitude_baro", "<f4", field::ALTITUDE_BARO),
    ("altitude_geo", "<f4", field::ALTITUDE_GEO),
    ("height", "<f4", field::HEIGHT),
    ("timestamp", "<f4", field::TIMESTAMP),
    ("message_type", "u1", field::MESSAGE_TYPE),
    ("protocol_version", "u1", field::PROTOCOL_VERSION),
    ("decoded", "?", field::DECODED),
    ("status", "u1", field::STATUS),
    ("height_type", "u1", field::HEIGHT_TYPE),
    ("horiz_accuracy", "u1", field::HORIZ_ACCURACY),
    ("vert_accuracy", "u1", field::VERT_ACCURACY),
    ("baro_accuracy", "u1", field::BARO_ACCURACY),
    ("speed_accuracy", "u1", field::SPEED_ACCURACY),
    ("ts_accuracy", "u1", field::TS_ACCURACY),
    ("ua_type", "u1", field::UA_TYPE),
    ("id_type", "u1", field::ID_TYPE),
    ("uas_id", "S20", field::UAS_ID.start),
];

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("_RECORD_FIELDS", RECORD_FIELDS.to_vec())?;
    m.add("_RECORD_SIZE", field::SIZE)?;
    m.add_function(wrap_pyfunction!(_decode_many, m)?)?;
    m.add_function(wrap_pyfunction!(_decode_many_into, m)?)?;
    Ok(())
}

/// The records of the messages in `data` (n × 25 bytes) as one bytearray of
/// n × `_RECORD_SIZE` bytes.
#[pyfunction]
fn _decode_many<'py>(py: Python<'py>, data: &Bound<'py, PyBytes>) -> PyResult<Bound<'py, PyByteArray>> {
    let input = data.as_bytes();
    let size = records_size(input)?;
    let out = PyByteArray::new_with(py, size, |_| Ok(()))?;
    // SAFETY: `out` was created just above and no Python code has seen it:
    // nothing else can read, write or resize it until it is returned, so
    // this is the only reference to its buffer for as long as `records`
    // lives (to the end of this function). `input` borrows an immutable
    // bytes object that `data` keeps alive.
    let records: &mut [u8] = unsafe { out.as_bytes_mut() };
    py.allow_threads(|| fill(input, records));
    Ok(out)
}

/// The records of the messages in `data` written into `out`, a bytearray of
/// exactly n × `_RECORD_SIZE` bytes (an earlier result, reused: its pages
/// are already mapped, where a new one's are faulted in as they are written).
#[pyfunction]
fn _decode_many_into(py: Python<'_>, data: &Bound<'_, PyBytes>, out: &Bound<'_, PyByteArray>) -> PyResult<()> {
    let input = data.as_bytes();
    let size = records_size(input)?;
    if out.len() != size {
        return Err(PyValueError::new_err(format!(
            "out holds {} bytes; {} messages need {size}",
            out.len(),
            input.len() / MESSAGE_SIZE
        )));
    }
    // An export of `out` for as long as it is written: a bytearray with an
    // export refuses to be resized (BufferError), so its buffer stays where
    // it is while the GIL is released.
    let pin = PyMemoryView::from(out.as_any())?;
    // SAFETY: the buffer cannot move or shrink while `pin` lives (above),
    // and `size` is its length. Rust code holds no other reference to it. A
    // Python thread writing into the same array meanwhile races with this
    // loop, as it would with any numpy function given `out=`; the bytes are
    // then unspecified, nothing else.
    let records: &mut [u8] = unsafe { out.as_bytes_mut() };
    py.allow_threads(|| fill(input, records));
    drop(pin);
    Ok(())
}

/// n × `field::SIZE` for the n messages of `input`.
fn records_size(input: &[u8]) -> PyResult<usize> {
    if !input.len().is_multiple_of(MESSAGE_SIZE) {
        return Err(PyValueError::new_err(format!(
            "{} bytes is not a whole number of {MESSAGE_SIZE}-byte messages",
            input.len()
        )));
    }
    (input.len() / MESSAGE_SIZE).checked_mul(field::SIZE).ok_or_else(|| PyValueError::new_err("too many messages"))
}

fn put_f32(record: &mut [u8], at: usize, value: Option<f32>) {
    record[at..at + 4].copy_from_slice(&value.unwrap_or(f32::NAN).to_le_bytes());
}

/// Fills one record per message; `records` holds `field::SIZE` bytes per message.
fn fill(input: &[u8], records: &mut [u8]) {
    let mut values = LocationValues::default();
    for (message, record) in input.chunks_exact(MESSAGE_SIZE).zip(records.chunks_exact_mut(field::SIZE)) {
        let Ok(bytes) = <&[u8; MESSAGE_SIZE]>::try_from(message) else { continue };
        record[field::MESSAGE_TYPE] = bytes[0] >> 4;
        record[field::PROTOCOL_VERSION] = bytes[0] & 0x0F;
        let basic_id = if bytes[0] >> 4 == 0 { BasicId::decode(bytes).ok() } else { None };
        match (bytes[0] >> 4, basic_id) {
            (1, _) if values.decode_into(bytes).is_ok() => {
                let v = &values;
                record[field::LATITUDE..field::LATITUDE + 8].copy_from_slice(&v.latitude.to_le_bytes());
                record[field::LONGITUDE..field::LONGITUDE + 8].copy_from_slice(&v.longitude.to_le_bytes());
                put_f32(record, field::DIRECTION, v.direction.get());
                put_f32(record, field::SPEED_HORIZONTAL, v.speed_horizontal.get());
                put_f32(record, field::SPEED_VERTICAL, v.speed_vertical.get());
                put_f32(record, field::ALTITUDE_BARO, v.altitude_baro.get());
                put_f32(record, field::ALTITUDE_GEO, v.altitude_geo.get());
                put_f32(record, field::HEIGHT, v.height.get());
                put_f32(record, field::TIMESTAMP, v.timestamp.get());
                record[field::DECODED] = 1;
                record[field::STATUS] = v.status.code();
                record[field::HEIGHT_TYPE] = v.height_type.code();
                record[field::HORIZ_ACCURACY] = v.horiz_accuracy.code();
                record[field::VERT_ACCURACY] = v.vert_accuracy.code();
                record[field::BARO_ACCURACY] = v.baro_accuracy.code();
                record[field::SPEED_ACCURACY] = v.speed_accuracy.code();
                record[field::TS_ACCURACY] = v.ts_accuracy.code();
                record[field::UA_TYPE..].fill(0);
            }
            (_, Some(basic_id)) => {
                no_location(record);
                record[field::STATUS..field::TS_ACCURACY + 1].fill(0);
                record[field::DECODED] = 1;
                record[field::UA_TYPE] = basic_id.ua_type().code();
                record[field::ID_TYPE] = basic_id.id_type().code();
                record[field::UAS_ID].copy_from_slice(&basic_id.uas_id().0);
                record[field::UAS_ID.end..].fill(0);
            }
            _ => {
                no_location(record);
                record[field::DECODED..].fill(0);
            }
        }
    }
}

/// A row that is not a Location: its readings NaN.
fn no_location(record: &mut [u8]) {
    for at in [field::LATITUDE, field::LONGITUDE] {
        record[at..at + 8].copy_from_slice(&f64::NAN.to_le_bytes());
    }
    for at in (field::DIRECTION..=field::TIMESTAMP).step_by(4) {
        put_f32(record, at, None);
    }
}
