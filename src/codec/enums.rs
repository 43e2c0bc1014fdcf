//! The spec's enumerations, as bounded codes.
//!
//! Names follow the reference constants (`ODID_UATYPE_AEROPLANE` →
//! [`UaType::AEROPLANE`], name `"aeroplane"`); the full table is
//! `spec/enums.json`. An unassigned code of the right width is a valid value:
//! it decodes, is kept and re-encodes unchanged.

code_enum! {
    /// Type of unmanned aircraft (Basic ID byte 1, bits 0–3).
    pub struct UaType: 4 bits, field "ua_type" {
        0 => NONE = "none",
        1 => AEROPLANE = "aeroplane",
        2 => HELICOPTER_OR_MULTIROTOR = "helicopter_or_multirotor",
        3 => GYROPLANE = "gyroplane",
        4 => HYBRID_LIFT = "hybrid_lift",
        5 => ORNITHOPTER = "ornithopter",
        6 => GLIDER = "glider",
        7 => KITE = "kite",
        8 => FREE_BALLOON = "free_balloon",
        9 => CAPTIVE_BALLOON = "captive_balloon",
        10 => AIRSHIP = "airship",
        11 => FREE_FALL_PARACHUTE = "free_fall_parachute",
        12 => ROCKET = "rocket",
        13 => TETHERED_POWERED_AIRCRAFT = "tethered_powered_aircraft",
        14 => GROUND_OBSTACLE = "ground_obstacle",
        15 => OTHER = "other",
    }
}

code_enum! {
    /// Kind of UAS ID (Basic ID byte 1, bits 4–7).
    pub struct IdType: 4 bits, field "id_type" {
        0 => NONE = "none",
        1 => SERIAL_NUMBER = "serial_number",
        2 => CAA_REGISTRATION_ID = "caa_registration_id",
        3 => UTM_ASSIGNED_UUID = "utm_assigned_uuid",
        4 => SPECIFIC_SESSION_ID = "specific_session_id",
    }
}

impl IdType {
    /// Serial numbers and CAA registration IDs are text; every other ID type
    /// is 20 binary bytes.
    pub const fn is_text(self) -> bool {
        matches!(self.0, 1 | 2)
    }
}

code_enum! {
    /// Operational status (Location byte 1, bits 4–7).
    pub struct Status: 4 bits, field "status" {
        0 => UNDECLARED = "undeclared",
        1 => GROUND = "ground",
        2 => AIRBORNE = "airborne",
        3 => EMERGENCY = "emergency",
        4 => REMOTE_ID_SYSTEM_FAILURE = "remote_id_system_failure",
    }
}

code_enum! {
    /// Reference of the Height field (Location byte 1, bit 2).
    pub struct HeightType: 1 bits, field "height_type" {
        0 => OVER_TAKEOFF = "over_takeoff",
        1 => OVER_GROUND = "over_ground",
    }
}

code_enum! {
    /// Horizontal accuracy class, a 95 % bound (Location byte 19, bits 0–3).
    pub struct HorizontalAccuracy: 4 bits, field "horiz_accuracy" {
        0 => UNKNOWN = "unknown",
        1 => NM_10 = "10nm",
        2 => NM_4 = "4nm",
        3 => NM_2 = "2nm",
        4 => NM_1 = "1nm",
        5 => NM_0_5 = "0_5nm",
        6 => NM_0_3 = "0_3nm",
        7 => NM_0_1 = "0_1nm",
        8 => NM_0_05 = "0_05nm",
        9 => METER_30 = "30_meter",
        10 => METER_10 = "10_meter",
        11 => METER_3 = "3_meter",
        12 => METER_1 = "1_meter",
    }
}

/// Upper bounds of the horizontal classes 1..=12, in metres (the class means
/// "< bound"). The reference's `decodeHorizontalAccuracy` returns 7808 for
/// 4 NM; 4 NM is 7408 m and that is what ridx returns.
const HORIZONTAL_BOUNDS: [f32; 12] = [18520.0, 7408.0, 3704.0, 1852.0, 926.0, 555.6, 185.2, 92.6, 30.0, 10.0, 3.0, 1.0];

impl HorizontalAccuracy {
    /// The class for an accuracy of `metres` (95 %), as `createEnumHorizontalAccuracy`.
    pub fn from_metres(metres: f32) -> Self {
        // The smallest class whose bound exceeds the accuracy; ≥ 18520 m or
        // ≤ 0 (or NaN) is unknown.
        if metres.is_nan() || metres <= 0.0 {
            return Self::UNKNOWN;
        }
        let mut class = 0u8;
        for (i, bound) in HORIZONTAL_BOUNDS.iter().enumerate() {
            if metres < *bound {
                class = i as u8 + 1;
            }
        }
        Self(class)
    }

    /// The class's bound in metres, or `None` for unknown and unassigned codes.
    pub fn bound_metres(self) -> Option<f32> {
        match self.0 {
            1..=12 => Some(HORIZONTAL_BOUNDS[self.0 as usize - 1]),
            _ => None,
        }
    }
}

code_enum! {
    /// Vertical accuracy class, a 95 % bound (Location byte 19 bits 4–7 for
    /// geodetic altitude, byte 20 bits 4–7 for barometric altitude).
    pub struct VerticalAccuracy: 4 bits, field "vert_accuracy" {
        0 => UNKNOWN = "unknown",
        1 => METER_150 = "150_meter",
        2 => METER_45 = "45_meter",
        3 => METER_25 = "25_meter",
        4 => METER_10 = "10_meter",
        5 => METER_3 = "3_meter",
        6 => METER_1 = "1_meter",
    }
}

const VERTICAL_BOUNDS: [f32; 6] = [150.0, 45.0, 25.0, 10.0, 3.0, 1.0];

impl VerticalAccuracy {
    /// The class for an accuracy of `metres`, as `createEnumVerticalAccuracy`.
    pub fn from_metres(metres: f32) -> Self {
        Self(class_below(metres, &VERTICAL_BOUNDS))
    }

    /// The class's bound in metres, or `None` for unknown and unassigned codes.
    pub fn bound_metres(self) -> Option<f32> {
        match self.0 {
            1..=6 => Some(VERTICAL_BOUNDS[self.0 as usize - 1]),
            _ => None,
        }
    }
}

code_enum! {
    /// Speed accuracy class, a 95 % bound (Location byte 20, bits 0–3).
    pub struct SpeedAccuracy: 4 bits, field "speed_accuracy" {
        0 => UNKNOWN = "unknown",
        1 => MPS_10 = "10_meters_per_second",
        2 => MPS_3 = "3_meters_per_second",
        3 => MPS_1 = "1_meters_per_second",
        4 => MPS_0_3 = "0_3_meters_per_second",
    }
}

const SPEED_BOUNDS: [f32; 4] = [10.0, 3.0, 1.0, 0.3];

impl SpeedAccuracy {
    /// The class for an accuracy of `metres_per_second`, as `createEnumSpeedAccuracy`.
    pub fn from_metres_per_second(metres_per_second: f32) -> Self {
        Self(class_below(metres_per_second, &SPEED_BOUNDS))
    }

    /// The class's bound in m/s, or `None` for unknown and unassigned codes.
    pub fn bound_metres_per_second(self) -> Option<f32> {
        match self.0 {
            1..=4 => Some(SPEED_BOUNDS[self.0 as usize - 1]),
            _ => None,
        }
    }
}

/// Index (1-based) of the last bound the value is below; 0 if it is not
/// below the first bound, or not positive.
fn class_below(value: f32, bounds: &[f32]) -> u8 {
    if value.is_nan() || value <= 0.0 {
        return 0;
    }
    let mut class = 0u8;
    for (i, bound) in bounds.iter().enumerate() {
        if value < *bound {
            class = i as u8 + 1;
        }
    }
    class
}

code_enum! {
    /// Accuracy of the Location timestamp, in tenths of a second (Location
    /// byte 23, bits 0–3): code n means ≤ n·0.1 s.
    pub struct TimestampAccuracy: 4 bits, field "ts_accuracy" {
        0 => UNKNOWN = "unknown",
        1 => S_0_1 = "0_1_second",
        2 => S_0_2 = "0_2_second",
        3 => S_0_3 = "0_3_second",
        4 => S_0_4 = "0_4_second",
        5 => S_0_5 = "0_5_second",
        6 => S_0_6 = "0_6_second",
        7 => S_0_7 = "0_7_second",
        8 => S_0_8 = "0_8_second",
        9 => S_0_9 = "0_9_second",
        10 => S_1_0 = "1_0_second",
        11 => S_1_1 = "1_1_second",
        12 => S_1_2 = "1_2_second",
        13 => S_1_3 = "1_3_second",
        14 => S_1_4 = "1_4_second",
        15 => S_1_5 = "1_5_second",
    }
}

/// The reference's thresholds, as the C `float` literals 0.1f … 1.5f.
const TIMESTAMP_BOUNDS: [f32; 15] = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.3, 1.4, 1.5];

impl TimestampAccuracy {
    /// The class for an accuracy of `seconds`, as `createEnumTimestampAccuracy`:
    /// the first n with seconds ≤ n·0.1; above 1.5 s (or NaN) it is unknown.
    pub fn from_seconds(seconds: f32) -> Self {
        for (i, bound) in TIMESTAMP_BOUNDS.iter().enumerate() {
            if seconds <= *bound {
                return Self(i as u8 + 1);
            }
        }
        Self::UNKNOWN
    }

    /// The class's bound in seconds, or `None` for unknown.
    pub fn bound_seconds(self) -> Option<f32> {
        match self.0 {
            1..=15 => Some(TIMESTAMP_BOUNDS[self.0 as usize - 1]),
            _ => None,
        }
    }
}

code_enum! {
    /// Authentication type (Authentication byte 1, bits 4–7).
    pub struct AuthType: 4 bits, field "auth_type" {
        0 => NONE = "none",
        1 => UAS_ID_SIGNATURE = "uas_id_signature",
        2 => OPERATOR_ID_SIGNATURE = "operator_id_signature",
        3 => MESSAGE_SET_SIGNATURE = "message_set_signature",
        4 => NETWORK_REMOTE_ID = "network_remote_id",
        5 => SPECIFIC_AUTHENTICATION = "specific_authentication",
    }
}

code_enum! {
    /// Self-ID description type (Self-ID byte 1). 201–255 are private use.
    pub struct DescType: 8 bits, field "desc_type" {
        0 => TEXT = "text",
        1 => EMERGENCY = "emergency",
        2 => EXTENDED_STATUS = "extended_status",
    }
}

code_enum! {
    /// Operator ID type (Operator ID byte 1). 201–255 are private use.
    pub struct OperatorIdType: 8 bits, field "operator_id_type" {
        0 => OPERATOR_ID = "operator_id",
    }
}

code_enum! {
    /// Where the operator location comes from (System byte 1, bits 0–1).
    pub struct OperatorLocationType: 2 bits, field "operator_location_type" {
        0 => TAKEOFF = "takeoff",
        1 => LIVE_GNSS = "live_gnss",
        2 => FIXED = "fixed",
    }
}

code_enum! {
    /// Which region's classification applies (System byte 1, bits 2–4).
    pub struct ClassificationType: 3 bits, field "classification_type" {
        0 => UNDECLARED = "undeclared",
        1 => EU = "eu",
    }
}

code_enum! {
    /// EU category (System byte 17, bits 4–7).
    pub struct CategoryEu: 4 bits, field "category_eu" {
        0 => UNDECLARED = "undeclared",
        1 => OPEN = "open",
        2 => SPECIFIC = "specific",
        3 => CERTIFIED = "certified",
    }
}

code_enum! {
    /// EU class (System byte 17, bits 0–3).
    pub struct ClassEu: 4 bits, field "class_eu" {
        0 => UNDECLARED = "undeclared",
        1 => CLASS_0 = "class_0",
        2 => CLASS_1 = "class_1",
        3 => CLASS_2 = "class_2",
        4 => CLASS_3 = "class_3",
        5 => CLASS_4 = "class_4",
        6 => CLASS_5 = "class_5",
        7 => CLASS_6 = "class_6",
    }
}

/// Protocol version nibble of byte 0.
///
/// Decoding accepts every nibble (the reference never checks it, and real
/// transmitters still send 0) and keeps it; encoders write
/// [`ProtocolVersion::F3411_22`] unless told otherwise.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ProtocolVersion(u8);

impl ProtocolVersion {
    /// ASTM F3411-19 (version 0), still sent by most transmitters.
    pub const F3411_19: Self = Self(0);
    /// ASTM F3411-20 (version 1).
    pub const F3411_20: Self = Self(1);
    /// ASTM F3411-22a (version 2), the default for encoding.
    pub const F3411_22: Self = Self(2);

    /// A version an encoder may write: 0, 1 or 2.
    pub fn new(version: u8) -> Result<Self, crate::EncodeError> {
        Self::try_from_i64(version as i64)
    }

    /// As [`ProtocolVersion::new`], from any integer.
    pub fn try_from_i64(version: i64) -> Result<Self, crate::EncodeError> {
        if !(0..=2).contains(&version) {
            return Err(crate::EncodeError::OutOfRange {
                field: "protocol_version",
                value: version as f64,
                min: 0.0,
                max: 2.0,
                unknown: None,
            });
        }
        Ok(Self(version as u8))
    }

    #[inline(always)]
    pub(crate) const fn from_wire(byte0: u8) -> Self {
        Self(byte0 & 0x0F)
    }

    /// The nibble.
    pub const fn code(self) -> u8 {
        self.0
    }
}

impl Default for ProtocolVersion {
    fn default() -> Self {
        Self::F3411_22
    }
}
