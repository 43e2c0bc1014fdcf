//! The 21-byte body: decode and encode.

#[cfg(feature = "serde")]
use super::serde_repr;
use super::{
    AirframeKind, AirframeSize, BODY_LEN, BroadcastInterval, Candidate, ExtensionError, FORMAT_VERSION, PositionError,
    UNKNOWN_U16, at, field, get_u16, put_u16,
};

/// The 21-byte extension body, format version 1.
///
/// `None` stands for the "unknown" code 0xFFFF of a field.
///
/// ```
/// use ridx::extension::{BroadcastInterval, Candidate, ExtensionBody, ExtensionError};
///
/// let body = ExtensionBody { interval: Some(BroadcastInterval::from_seconds(0.02)?), ..ExtensionBody::new(Candidate::One) };
/// let bytes = body.encode(); // message bytes 4–24
/// assert_eq!(bytes[0], 0x11); // version 1, candidate 1, upper bound
/// assert_eq!(ExtensionBody::decode(&bytes), Ok(body));
/// let mut reserved = bytes;
/// reserved[0] = 0x01; // candidate 0
/// assert_eq!(ExtensionBody::decode(&reserved), Err(ExtensionError::ReservedCandidate));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(try_from = "serde_repr::BodyRepr", into = "serde_repr::BodyRepr"))]
pub struct ExtensionBody {
    /// Which candidate; it also fixes the airframe kind bit.
    pub candidate: Candidate,
    /// Airframe size: an upper bound (Candidate 1) or actual (2, 3).
    pub airframe_size: Option<AirframeSize>,
    /// Horizontal position error, 1-σ.
    pub horizontal_error: Option<PositionError>,
    /// Vertical position error, 1-σ.
    pub vertical_error: Option<PositionError>,
    /// Location update / broadcast interval Δt.
    pub interval: Option<BroadcastInterval>,
    /// Raw TimeStamp (1/10 s after the hour) of the Location message this
    /// body qualifies, 0xFFFF when that Location has none. Compared, never
    /// interpreted, so any value is kept.
    pub location_timestamp: u16,
    /// [`uas_id_check`](super::uas_id_check) of the aircraft's Basic ID.
    pub uas_id_check: u16,
    /// Bit 7 of byte 4: reserved, sent as 0, kept when received.
    pub reserved_flag: bool,
    /// Bytes 17–24: reserved, sent as zeros, kept when received.
    pub reserved: [u8; 8],
}

impl ExtensionBody {
    /// A body for `candidate` with every value unknown, no Location
    /// timestamp and a zero UAS ID check.
    pub const fn new(candidate: Candidate) -> Self {
        Self {
            candidate,
            airframe_size: None,
            horizontal_error: None,
            vertical_error: None,
            interval: None,
            location_timestamp: UNKNOWN_U16,
            uas_id_check: 0,
            reserved_flag: false,
            reserved: [0; 8],
        }
    }

    /// The airframe kind sent, fixed by the candidate.
    pub const fn airframe_kind(&self) -> AirframeKind {
        self.candidate.airframe_kind()
    }

    /// The Location timestamp in tenths of a second after the hour, or
    /// `None` for 0xFFFF.
    pub const fn location_timestamp_tenths(&self) -> Option<u16> {
        if self.location_timestamp == UNKNOWN_U16 { None } else { Some(self.location_timestamp) }
    }

    /// Write the body to message bytes 4–24.
    pub fn encode_into(&self, out: &mut [u8; BODY_LEN]) {
        let b4 = (FORMAT_VERSION << field::VERSION_SHIFT)
            | (self.candidate.code() << field::CANDIDATE_SHIFT)
            | ((self.airframe_kind() as u8) << field::AIRFRAME_KIND_SHIFT)
            | (u8::from(self.reserved_flag) << field::RESERVED_FLAG_SHIFT);
        out[at(field::VERSION_CANDIDATE)] = b4;
        let size = self.airframe_size.map_or(UNKNOWN_U16, AirframeSize::cm);
        put_u16(out, field::AIRFRAME_SIZE, size);
        let h = self.horizontal_error.map_or(UNKNOWN_U16, PositionError::mm);
        put_u16(out, field::HORIZONTAL_ERROR, h);
        let v = self.vertical_error.map_or(UNKNOWN_U16, PositionError::mm);
        put_u16(out, field::VERTICAL_ERROR, v);
        let dt = self.interval.map_or(UNKNOWN_U16, BroadcastInterval::units);
        put_u16(out, field::INTERVAL, dt);
        put_u16(out, field::LOCATION_TIMESTAMP, self.location_timestamp);
        put_u16(out, field::UAS_ID_CHECK, self.uas_id_check);
        out[at(field::RESERVED.start)..at(field::RESERVED.end)].copy_from_slice(&self.reserved);
    }

    /// The body as 21 bytes.
    pub fn encode(&self) -> [u8; BODY_LEN] {
        let mut out = [0; BODY_LEN];
        self.encode_into(&mut out);
        out
    }

    /// Read message bytes 4–24.
    ///
    /// Checks, in this order: format version, candidate, airframe kind
    /// against the candidate, interval code 0. Everything else decodes.
    pub fn decode(body: &[u8; BODY_LEN]) -> Result<Self, ExtensionError> {
        let b4 = body[at(field::VERSION_CANDIDATE)];
        let bits = |shift: u8, width: u8| (b4 >> shift) & ((1u8 << width) - 1);

        // Spec: "bits 0–3 format version (this is version 1; 0 and 2–15
        // reserved → decode error UnknownVersion)".
        let version = bits(field::VERSION_SHIFT, field::VERSION_BITS);
        if version != FORMAT_VERSION {
            return Err(ExtensionError::UnknownVersion { version });
        }
        // Spec: "bits 4–5 candidate (1, 2, 3; 0 reserved → error)".
        let code = bits(field::CANDIDATE_SHIFT, field::CANDIDATE_BITS);
        let candidate = Candidate::from_code(code)?;
        // Spec: "Candidate 1 airframe is an upper bound (airframe kind must
        // be 0), 2 and 3 the actual size (kind 1)".
        let airframe_kind =
            if bits(field::AIRFRAME_KIND_SHIFT, 1) == 0 { AirframeKind::UpperBound } else { AirframeKind::Actual };
        let expected = candidate.airframe_kind();
        if airframe_kind != expected {
            return Err(ExtensionError::Inconsistent { candidate: code, airframe_kind, expected });
        }
        // Spec: "bit 7 reserved (0)" — ignored but kept, like bytes 17–24.
        let reserved_flag = bits(field::RESERVED_FLAG_SHIFT, 1) != 0;

        let known = |raw: u16| (raw != UNKNOWN_U16).then_some(raw);
        // 0..=65534 are all valid sizes and errors; 0xFFFF = unknown.
        let airframe_size = known(get_u16(body, field::AIRFRAME_SIZE)).map(AirframeSize);
        let horizontal_error = known(get_u16(body, field::HORIZONTAL_ERROR)).map(PositionError);
        let vertical_error = known(get_u16(body, field::VERTICAL_ERROR)).map(PositionError);
        // Spec: "0 reserved (invalid → decode error); 0xFFFF = unknown".
        let interval = match get_u16(body, field::INTERVAL) {
            0 => return Err(ExtensionError::ReservedInterval),
            raw => known(raw).map(BroadcastInterval),
        };
        let mut reserved = [0; 8];
        reserved.copy_from_slice(&body[at(field::RESERVED.start)..at(field::RESERVED.end)]);
        Ok(Self {
            candidate,
            airframe_size,
            horizontal_error,
            vertical_error,
            interval,
            location_timestamp: get_u16(body, field::LOCATION_TIMESTAMP),
            uas_id_check: get_u16(body, field::UAS_ID_CHECK),
            reserved_flag,
            reserved,
        })
    }
}
