//! A sample aircraft for the examples, built with the crate's constructors
//! from physical values: its Basic ID, Location and the uNMAC extension that
//! qualifies that Location (Self-ID carriage).
#![allow(dead_code)] // each example uses a part

use ridx::extension::{
    AirframeSize, BroadcastInterval, Candidate, Carriage, Extension, ExtensionBody, PositionError, uas_id_check,
};
use ridx::*;

/// One aircraft's message set at time `seconds_after_hour`.
pub struct Aircraft {
    /// The Basic ID (serial number).
    pub basic_id: BasicId,
    /// The Location.
    pub location: Location,
    /// The extension (Candidate 3) qualifying `location`.
    pub extension: Extension,
}

impl Aircraft {
    /// An airborne multirotor at (`latitude`, `longitude`), 120 m, flying
    /// `direction_deg` at `speed_mps`, 0.9 m across, 1.2 m / 2.0 m 1-σ error,
    /// Location every 0.5 s.
    pub fn new(
        serial: &[u8],
        latitude: f64,
        longitude: f64,
        direction_deg: f32,
        speed_mps: f32,
        seconds_after_hour: f32,
    ) -> Result<Self, EncodeError> {
        let basic_id = BasicId::new(IdType::SERIAL_NUMBER, UaType::HELICOPTER_OR_MULTIROTOR, UasId::from_text(serial)?);
        let location = Location::default()
            .with_status(Status::AIRBORNE)
            .with_direction(Direction::from_degrees(direction_deg)?)
            .with_speed_horizontal(HorizontalSpeed::from_metres_per_second(speed_mps)?)
            .with_speed_vertical(VerticalSpeed::from_metres_per_second(0.0)?)
            .with_latitude(Angle::latitude("latitude", latitude)?)
            .with_longitude(Angle::longitude("longitude", longitude)?)
            .with_altitude_geo(Altitude::from_metres("altitude_geo", 120.0)?)
            .with_height_type(HeightType::OVER_TAKEOFF)
            .with_height(Altitude::from_metres("height", 100.0)?)
            .with_horiz_accuracy(HorizontalAccuracy::from_metres(3.0))
            .with_vert_accuracy(VerticalAccuracy::from_metres(4.0))
            .with_speed_accuracy(SpeedAccuracy::MPS_0_3)
            .with_timestamp(TenthsAfterHour::from_seconds(seconds_after_hour)?)
            .with_ts_accuracy(TimestampAccuracy::from_seconds(0.1));
        let body = ExtensionBody {
            airframe_size: Some(AirframeSize::from_metres(0.9).map_err(extension_error)?),
            horizontal_error: Some(PositionError::from_metres(1.2).map_err(extension_error)?),
            vertical_error: Some(PositionError::from_metres(2.0).map_err(extension_error)?),
            interval: Some(BroadcastInterval::from_seconds(0.5).map_err(extension_error)?),
            location_timestamp: location.timestamp().raw(),
            uas_id_check: uas_id_check(&basic_id.uas_id().0),
            ..ExtensionBody::new(Candidate::Three)
        };
        Ok(Self { basic_id, location, extension: Extension::new(Carriage::SelfId, body) })
    }

    /// The three messages, Basic ID first.
    pub fn messages(&self) -> [Message; 3] {
        [self.basic_id.into(), self.location.into(), self.extension.into()]
    }

    /// The three messages as a message pack (the reference's rules hold:
    /// the extension is a Self-ID).
    pub fn pack(&self) -> Result<MessagePack, EncodeError> {
        MessagePack::new(&self.messages())
    }
}

/// The sample values are in range; an extension error would be a bug here.
fn extension_error(e: ridx::extension::ExtensionError) -> EncodeError {
    EncodeError::Invalid { field: e.field(), reason: "extension value out of range" }
}
