//! The JSON shape: physical units, `null` for unknown.
use super::values::check_raw;
use super::*;

#[derive(serde::Serialize, serde::Deserialize)]
pub struct BodyRepr {
    version: u8,
    candidate: u8,
    airframe_kind: AirframeKind,
    airframe_size_m: Option<f64>,
    horizontal_error_m: Option<f64>,
    vertical_error_m: Option<f64>,
    interval_s: Option<f64>,
    location_timestamp: Option<u16>,
    uas_id_check: u16,
    reserved_flag: bool,
    reserved: [u8; 8],
}

impl From<ExtensionBody> for BodyRepr {
    fn from(b: ExtensionBody) -> Self {
        Self {
            version: FORMAT_VERSION,
            candidate: b.candidate.code(),
            airframe_kind: b.airframe_kind(),
            airframe_size_m: b.airframe_size.map(AirframeSize::metres),
            horizontal_error_m: b.horizontal_error.map(PositionError::metres),
            vertical_error_m: b.vertical_error.map(PositionError::metres),
            interval_s: b.interval.map(BroadcastInterval::seconds),
            location_timestamp: b.location_timestamp_tenths(),
            uas_id_check: b.uas_id_check,
            reserved_flag: b.reserved_flag,
            reserved: b.reserved,
        }
    }
}

impl TryFrom<BodyRepr> for ExtensionBody {
    type Error = ExtensionError;

    fn try_from(r: BodyRepr) -> Result<Self, ExtensionError> {
        if r.version != FORMAT_VERSION {
            return Err(ExtensionError::UnknownVersion { version: r.version });
        }
        let candidate = Candidate::from_code(r.candidate)?;
        let expected = candidate.airframe_kind();
        if r.airframe_kind != expected {
            return Err(ExtensionError::Inconsistent {
                candidate: r.candidate,
                airframe_kind: r.airframe_kind,
                expected,
            });
        }
        let location_timestamp = match r.location_timestamp {
            None => UNKNOWN_U16,
            Some(t) => check_raw("location_timestamp", t, 0, UNKNOWN_U16 - 1)?,
        };
        Ok(Self {
            candidate,
            airframe_size: r.airframe_size_m.map(AirframeSize::from_metres).transpose()?,
            horizontal_error: r.horizontal_error_m.map(PositionError::from_metres).transpose()?,
            vertical_error: r.vertical_error_m.map(PositionError::from_metres).transpose()?,
            interval: r.interval_s.map(BroadcastInterval::from_seconds).transpose()?,
            location_timestamp,
            uas_id_check: r.uas_id_check,
            reserved_flag: r.reserved_flag,
            reserved: r.reserved,
        })
    }
}
