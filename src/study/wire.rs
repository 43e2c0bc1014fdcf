//! Each aircraft's broadcast, over the wire: the simulator builds the
//! Location message and the Candidate extension with the codec, encodes
//! both to their 25 bytes, decodes them, and the evaluator's inputs are
//! what was decoded (`spec/study.md` §3). The true flight decides distances.
//!
//! What each field carries:
//!
//! | input | message, field | quantisation |
//! |---|---|---|
//! | speed `V` | Location speed (horizontal) | 0.25 m/s (0.75 m/s above 63.75) |
//! | direction (Candidate 3 velocity) | Location direction | 1° |
//! | accuracy class (`remote_id_accuracy`) | Location horizontal accuracy | class bound |
//! | airframe `d` | extension airframe size (actual, Candidate 3 format) | 1 cm |
//! | `ε` (`realised`) or `σ` (`broadcast`) | extension horizontal error | 1 mm |
//! | Δt | extension interval | 125 µs |
//!
//! One extension (Candidate 3's format, which carries every field) serves
//! every profile: each profile uses the inputs its definition names and
//! ignores the rest (`remote_id` uses none of the extension). The interval
//! is a property of the link, the same for every aircraft: its wire value
//! is computed once per Δt through the codec ([`wire_interval_s`]). The
//! Location's position is the take-off point, mapped to latitude/longitude
//! about a fixed reference (informational: distances come from the truth).

use super::model::Flight;
use crate::evaluation::AircraftState;
use crate::evaluation::state::{Source, Velocity};
use crate::extension::{
    AirframeKind, AirframeSize, BroadcastInterval, Candidate, Carriage, Extension, ExtensionBody, PositionError,
};
use crate::{
    Angle, Direction, EncodeError, HorizontalAccuracy, HorizontalSpeed, Location, Message, Status, TenthsAfterHour,
};

/// The study's reading of the localization error (NOTES §2.5).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ErrorModel {
    /// `ε = |X|`: the aircraft knows its realised error and sends it; the
    /// receiver uses it as the bound (the paper's reading, the default).
    Realised,
    /// The aircraft sends its 1-σ; the receiver uses `k·σ` (k = 3).
    Broadcast,
}

impl ErrorModel {
    /// Stable name (`realised`, `broadcast`).
    pub const fn as_str(self) -> &'static str {
        match self {
            ErrorModel::Realised => "realised",
            ErrorModel::Broadcast => "broadcast",
        }
    }
}

/// Why a broadcast could not be built: a value the codec refuses.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum WireError {
    /// A standard message field.
    #[error(transparent)]
    Encode(#[from] EncodeError),
    /// An extension field.
    #[error(transparent)]
    Extension(#[from] crate::extension::ExtensionError),
    /// The decoded bytes are not the message sent (cannot happen with a correct codec).
    #[error("the {0} message did not decode to its own kind")]
    RoundTrip(&'static str),
}

/// Reference point of the latitude/longitude in the Location (degrees).
const REFERENCE_LAT_LON_DEG: (f64, f64) = (50.86, 4.68);
/// Metres per degree of latitude used for the informational position.
const METRES_PER_DEGREE: f64 = 111_320.0;
/// Metres per degree of longitude at the reference latitude:
/// `METRES_PER_DEGREE · cos(50.86°)` as libm computes it (a test holds the
/// literal to that bit for bit), so that no aircraft pays for a cosine.
const METRES_PER_DEGREE_LONGITUDE: f64 = 70267.12500818979;

/// The value the aircraft sends as its error (m): `|X|` or σ.
pub fn sent_error_m(flight: &Flight, model: ErrorModel, sigma_m: f64) -> f64 {
    match model {
        ErrorModel::Realised => libm::fabs(flight.error_draw_m),
        ErrorModel::Broadcast => sigma_m,
    }
}

/// The 95 % horizontal bound the aircraft states in the Location's accuracy
/// class (m): its known error `|X|` (`realised`) or `1.96·σ` (`broadcast`,
/// two-sided 95 % of `N(0, σ²)`). Never below 1 mm (class 0 is "unknown").
pub fn stated_accuracy_m(flight: &Flight, model: ErrorModel, sigma_m: f64) -> f64 {
    let v = match model {
        ErrorModel::Realised => libm::fabs(flight.error_draw_m),
        ErrorModel::Broadcast => 1.959_963_984_540_054 * sigma_m,
    };
    if v > 1e-3 { v } else { 1e-3 }
}

/// Track direction of a flight, degrees clockwise from north in `[0, 360)`.
pub fn direction_deg(flight: &Flight) -> f64 {
    let d = libm::atan2(flight.velocity[0], flight.velocity[1]).to_degrees();
    if d < 0.0 { d + 360.0 } else { d }
}

/// The Location message and the Candidate 3 extension the aircraft sends
/// (interval `interval_s`).
#[inline]
pub fn broadcast(
    flight: &Flight,
    model: ErrorModel,
    sigma_m: f64,
    interval_s: f64,
) -> Result<(Location, Extension), WireError> {
    let (lat0, lon0) = REFERENCE_LAT_LON_DEG;
    let lat = lat0 + flight.start[1] / METRES_PER_DEGREE;
    let lon = lon0 + flight.start[0] / METRES_PER_DEGREE_LONGITUDE;
    let location = Location::default()
        .with_status(Status::AIRBORNE)
        .with_latitude(Angle::latitude("latitude", lat)?)
        .with_longitude(Angle::longitude("longitude", lon)?)
        .with_speed_horizontal(HorizontalSpeed::from_metres_per_second(flight.speed_mps as f32)?)
        .with_direction(Direction::from_degrees(direction_deg(flight) as f32)?)
        .with_horiz_accuracy(HorizontalAccuracy::from_metres(stated_accuracy_m(flight, model, sigma_m) as f32))
        .with_timestamp(TenthsAfterHour::from_raw(0));
    let body = ExtensionBody {
        airframe_size: Some(AirframeSize::from_metres(flight.airframe_m)?),
        horizontal_error: Some(PositionError::from_metres(sent_error_m(flight, model, sigma_m))?),
        interval: Some(BroadcastInterval::from_seconds(interval_s)?),
        location_timestamp: location.timestamp().raw(),
        ..ExtensionBody::new(Candidate::Three)
    };
    Ok((location, Extension::new(Carriage::SelfId, body)))
}

/// Encodes both messages to their 25 bytes and decodes them again.
#[inline]
pub fn over_the_air(location: &Location, extension: &Extension) -> Result<(Location, Extension), WireError> {
    let location = match Message::decode(&Message::Location(*location).encode()) {
        Ok(Message::Location(l)) => l,
        _ => return Err(WireError::RoundTrip("location")),
    };
    let extension = match Message::decode(&Message::Extension(*extension).encode()) {
        Ok(Message::Extension(e)) => e,
        _ => return Err(WireError::RoundTrip("extension")),
    };
    Ok((location, extension))
}

/// The evaluator's input from decoded messages (the study's pairing is by
/// construction: the extension names the Location's timestamp). Position is
/// left at the origin: the study takes positions from the true track. The
/// interval is set by the caller per Δt.
/// `sin` and `cos` of every whole degree 0–360, as
/// [`Velocity::from_speed_direction`] computes them: the Location carries
/// whole degrees, so a sweep computes the 361 pairs once instead of one
/// `sincos` per aircraft.
#[derive(Debug, Clone)]
struct DirectionTable([(f64, f64); 361]);

impl DirectionTable {
    fn new() -> Self {
        Self(core::array::from_fn(|d| libm::sincos((d as f64).to_radians())))
    }

    /// The velocity of `speed_mps` along `direction_deg`, bit for bit
    /// `Velocity::from_speed_direction`: from the table for a whole degree,
    /// computed otherwise.
    #[inline]
    fn velocity(&self, speed_mps: f64, direction_deg: f64) -> Velocity {
        let whole = direction_deg as usize;
        match self.0.get(whole) {
            Some(&(s, c)) if whole as f64 == direction_deg => {
                Velocity { east_mps: speed_mps * s, north_mps: speed_mps * c }
            }
            _ => Velocity::from_speed_direction(speed_mps, direction_deg),
        }
    }
}

/// The process's one [`DirectionTable`], computed on first use.
fn direction_table() -> &'static DirectionTable {
    static TABLE: std::sync::OnceLock<DirectionTable> = std::sync::OnceLock::new();
    TABLE.get_or_init(DirectionTable::new)
}

/// The evaluator's input from decoded messages (the study's pairing is by
/// construction: the extension names the Location's timestamp). Position is
/// left at the origin: the study takes positions from the true track. The
/// interval is set by the caller per Δt. The velocity from the decoded speed
/// and whole-degree direction is `Velocity::from_speed_direction`'s, from
/// the process's table of the 361 degrees.
#[inline]
pub fn receive(location: &Location, extension: &Extension, model: ErrorModel) -> AircraftState {
    let mut state = AircraftState::at(0.0, 0.0, Source::Truth);
    let speed = location.speed_horizontal().metres_per_second().map(f64::from);
    if let Some(v) = speed {
        state = state.with_speed(v, Source::Location);
    }
    if let Some(bound) = location.horiz_accuracy().bound_metres() {
        state = state.with_accuracy_bound(f64::from(bound), Source::Location);
    }
    let body = extension.body();
    if let Some(size) = body.airframe_size {
        state = state.with_airframe(size.metres(), body.airframe_kind() == AirframeKind::UpperBound, Source::Extension);
    }
    if let Some(e) = body.horizontal_error {
        state = match model {
            ErrorModel::Realised => state.with_error_bound(e.metres(), Source::Extension),
            ErrorModel::Broadcast => state.with_sigma_h(e.metres(), Source::Extension),
        };
    }
    let direction = location.direction().degrees().filter(|d| *d <= 360.0);
    if let (true, Some(v), Some(d)) = (body.candidate.declares_track(), speed, direction) {
        let v = direction_table().velocity(v, f64::from(d));
        state = state.with_velocity(v.east_mps, v.north_mps, Source::Location);
    }
    state
}

/// The same inputs without the wire (`--no-quantise`): the true speed,
/// velocity, airframe and error, the accuracy class of the stated accuracy.
pub fn exact(flight: &Flight, model: ErrorModel, sigma_m: f64) -> AircraftState {
    let mut state = AircraftState::at(0.0, 0.0, Source::Truth)
        .with_speed(flight.speed_mps, Source::Truth)
        .with_velocity(flight.velocity[0], flight.velocity[1], Source::Truth)
        .with_airframe(flight.airframe_m, false, Source::Truth);
    let class = HorizontalAccuracy::from_metres(stated_accuracy_m(flight, model, sigma_m) as f32);
    if let Some(bound) = class.bound_metres() {
        state = state.with_accuracy_bound(f64::from(bound), Source::Truth);
    }
    let e = sent_error_m(flight, model, sigma_m);
    match model {
        ErrorModel::Realised => state.with_error_bound(e, Source::Truth),
        ErrorModel::Broadcast => state.with_sigma_h(e, Source::Truth),
    }
}

/// The interval a receiver decodes for Δt = `interval_s` (s): the value of
/// its 125 µs code.
pub fn wire_interval_s(interval_s: f64) -> Result<f64, WireError> {
    Ok(BroadcastInterval::from_seconds(interval_s)?.seconds())
}

/// One aircraft's evaluator input: over the wire (`quantise`) or exact.
#[inline]
pub fn aircraft_state(
    flight: &Flight,
    model: ErrorModel,
    sigma_m: f64,
    interval_s: f64,
    quantise: bool,
) -> Result<AircraftState, WireError> {
    if quantise {
        let (location, extension) = broadcast(flight, model, sigma_m, interval_s)?;
        let (location, extension) = over_the_air(&location, &extension)?;
        Ok(receive(&location, &extension, model))
    } else {
        Ok(exact(flight, model, sigma_m))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::study::model::{FleetModel, batch_flights};

    /// The table's velocities are `Velocity::from_speed_direction`'s, bit for
    /// bit, for every whole degree and in between; and a received state's
    /// velocity is `from_speed_direction` of the decoded speed and direction.
    #[test]
    fn direction_table_is_from_speed_direction() {
        let table = DirectionTable::new();
        for tenth in 0..=3700 {
            let d = f64::from(tenth) / 10.0;
            for v in [0.0, 0.25, 12.75, 63.75, 255.0] {
                assert_eq!(table.velocity(v, d), Velocity::from_speed_direction(v, d), "{v} m/s at {d}°");
            }
        }
        let mut f = Vec::new();
        batch_flights(5, 500, 1, &FleetModel::default(), &mut f);
        for x in &f {
            for model in [ErrorModel::Realised, ErrorModel::Broadcast] {
                let (location, extension) = broadcast(x, model, 1.9, 0.1).unwrap();
                let (location, _) = over_the_air(&location, &extension).unwrap();
                let speed = f64::from(location.speed_horizontal().metres_per_second().unwrap());
                let direction = f64::from(location.direction().degrees().unwrap());
                let received = aircraft_state(x, model, 1.9, 0.1, true).unwrap().velocity.unwrap().value;
                assert_eq!(received, Velocity::from_speed_direction(speed, direction));
            }
        }
    }

    #[test]
    fn longitude_scale_is_the_cosine_of_the_reference_latitude() {
        let computed = METRES_PER_DEGREE * libm::cos(REFERENCE_LAT_LON_DEG.0.to_radians());
        assert_eq!(METRES_PER_DEGREE_LONGITUDE.to_bits(), computed.to_bits(), "{computed:?}");
    }

    #[test]
    fn decoded_values_are_the_sent_ones_quantised() {
        let mut f = Vec::new();
        batch_flights(3, 200, 0, &FleetModel::default(), &mut f);
        let sigma = 1.9;
        for x in &f {
            for model in [ErrorModel::Realised, ErrorModel::Broadcast] {
                let s = aircraft_state(x, model, sigma, 0.1, true).unwrap();
                let v = s.speed_mps.unwrap().value;
                assert!((v - x.speed_mps).abs() <= 0.125 + 1e-6, "{v} {}", x.speed_mps);
                let d = s.airframe.unwrap().value;
                assert!((d.size_m - x.airframe_m).abs() <= 0.005 + 1e-9 && !d.is_upper_bound);
                let vel = s.velocity.unwrap().value;
                let heading = libm::atan2(vel.east_mps, vel.north_mps);
                let truth = libm::atan2(x.velocity[0], x.velocity[1]);
                let diff = libm::remainder(heading - truth, core::f64::consts::TAU);
                assert!(diff.abs() <= 0.5f64.to_radians() + 1e-6, "{diff}");
                match model {
                    ErrorModel::Realised => {
                        assert!((s.error_bound_m.unwrap().value - x.error_draw_m.abs()).abs() <= 0.0005 + 1e-9);
                        assert!(s.sigma_h_m.is_none());
                    }
                    ErrorModel::Broadcast => {
                        assert_eq!(s.sigma_h_m.unwrap().value, 1.9);
                        assert!(s.error_bound_m.is_none());
                        // 1.96 σ = 3.72 m: the "< 10 m" class.
                        assert_eq!(s.accuracy_bound_m.unwrap().value, 10.0);
                    }
                }
                assert!(s.accuracy_bound_m.unwrap().value >= stated_accuracy_m(x, model, sigma));
                let e = exact(x, model, sigma);
                assert_eq!(e.speed_mps.unwrap().value, x.speed_mps);
                assert_eq!(e.accuracy_bound_m, s.accuracy_bound_m.map(|a| Sourced { source: Source::Truth, ..a }));
            }
        }
        assert_eq!(wire_interval_s(0.02).unwrap(), 0.02);
        assert_eq!(wire_interval_s(1.0).unwrap(), 1.0);
        assert!(wire_interval_s(0.0).is_err());
    }
    use crate::evaluation::Sourced;
}
