//! Assembling an [`AircraftState`] from one aircraft's decoded messages.
//!
//! This is the only part of the evaluator that knows the codec, and it uses
//! its public types only. Each input names the message it came from; what is
//! missing is left missing, so the radius falls back to the profile's bound
//! (`spec/unmac.md`, "Inputs").

use crate::evaluation::projection::LocalFrame;
use crate::evaluation::state::{AircraftState, Source};
use crate::extension::{AirframeKind, Extension};
use crate::{BasicId, Location, Message, Status};

/// Why an extension was or was not used for an aircraft.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ExtensionUse {
    /// No extension among the messages.
    Absent,
    /// Paired with the Location and used.
    Paired,
    /// Not used: its `location_timestamp` is not the Location's timestamp
    /// (it qualifies another, older or newer, Location).
    StaleLocation,
    /// Not used: its `uas_id_check` does not match the Basic ID, or there is
    /// no Basic ID to check it against.
    OtherAircraft,
}

impl ExtensionUse {
    /// Stable name for reports.
    pub const fn as_str(self) -> &'static str {
        match self {
            ExtensionUse::Absent => "absent",
            ExtensionUse::Paired => "paired",
            ExtensionUse::StaleLocation => "stale_location",
            ExtensionUse::OtherAircraft => "other_aircraft",
        }
    }
}

/// An aircraft's state and how it was assembled.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Assembled {
    /// The evaluator's input.
    pub state: AircraftState,
    /// The Location it was built from.
    pub location: Location,
    /// What became of the extension.
    pub extension: ExtensionUse,
}

/// The rule of `spec/extension.md` §4: an extension qualifies a Location only
/// if it names that Location's timestamp and the aircraft's Basic ID.
pub fn pairs_with(extension: &Extension, location: &Location, basic_ids: &[BasicId]) -> ExtensionUse {
    if extension.body().location_timestamp != location.timestamp().raw() {
        return ExtensionUse::StaleLocation;
    }
    // spec/extension.md §3.3 rule 3: a match with any of the aircraft's Basic IDs
    // (the sender uses the first it sends; a receiver cannot tell which that was).
    if basic_ids.iter().any(|b| extension.qualifies(location, b)) {
        ExtensionUse::Paired
    } else {
        ExtensionUse::OtherAircraft
    }
}

/// Builds one aircraft's state from its messages (any order; the last
/// Location and the last extension count), in `frame`.
///
/// - position, speed and the horizontal accuracy class come from the Location;
///   an aircraft reporting `Status::GROUND` is not airborne;
/// - airframe size (and whether it is a bound), horizontal 1-σ and Δt come
///   from the extension, if it pairs with that Location (see [`pairs_with`]);
///   the velocity vector (direction) is used only when the extension is
///   Candidate 3, which declares the Location's direction to be the track;
/// - without an extension interval, `observed_interval_s` (a tracker's
///   measurement) is used, tagged `Source::Observed`.
///
/// `None` without a Location, or with a position the frame cannot project.
pub fn assemble(messages: &[Message], frame: &LocalFrame, observed_interval_s: Option<f64>) -> Option<Assembled> {
    let mut location = None;
    let mut extension = None;
    let mut basic_ids = [BasicId::default(); 2];
    let mut basic_id_count = 0;
    for m in messages {
        match m {
            Message::Location(l) => location = Some(*l),
            Message::Extension(e) => extension = Some(*e),
            Message::BasicId(b) if basic_id_count < basic_ids.len() => {
                basic_ids[basic_id_count] = *b;
                basic_id_count += 1;
            }
            _ => {}
        }
    }
    let location = location?;
    let [east, north] = frame.to_local(location.latitude().degrees(), location.longitude().degrees())?;
    let mut state = AircraftState::at(east, north, Source::Location);
    state.position.value.lat_lon_deg = Some((location.latitude().degrees(), location.longitude().degrees()));
    state.airborne = location.status() != Status::GROUND;
    let speed = location.speed_horizontal().metres_per_second().map(f64::from);
    if let Some(speed) = speed {
        state = state.with_speed(speed, Source::Location);
    }
    if let Some(bound) = location.horiz_accuracy().bound_metres() {
        state = state.with_accuracy_bound(bound as f64, Source::Location);
    }

    let mut used = ExtensionUse::Absent;
    if let Some(e) = extension {
        used = pairs_with(&e, &location, &basic_ids[..basic_id_count]);
        if used == ExtensionUse::Paired {
            let body = e.body();
            if let Some(size) = body.airframe_size {
                state = state.with_airframe(
                    size.metres(),
                    body.airframe_kind() == AirframeKind::UpperBound,
                    Source::Extension,
                );
            }
            if let Some(sigma) = body.horizontal_error {
                state = state.with_sigma_h(sigma.metres(), Source::Extension);
            }
            if let Some(interval) = body.interval {
                state = state.with_interval(interval.seconds(), Source::Extension);
            }
            let direction = location.direction().degrees().filter(|d| *d <= 360.0);
            if let (true, Some(speed), Some(direction)) = (body.candidate.declares_track(), speed, direction) {
                let v = crate::evaluation::Velocity::from_speed_direction(speed, direction as f64);
                state = state.with_velocity(v.east_mps, v.north_mps, Source::Location);
            }
        }
    }
    if let (None, Some(observed)) = (state.interval_s, observed_interval_s) {
        state = state.with_interval(observed, Source::Observed);
    }
    Some(Assembled { state, location, extension: used })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::evaluation::{Parameters, Profile, pair_radius};
    use crate::extension::{
        AirframeSize, BroadcastInterval, Candidate, Carriage, ExtensionBody, PositionError, uas_id_check,
    };
    use crate::*;

    fn aircraft(lat: f64, candidate: Option<Candidate>, timestamp_offset: u16) -> [Message; 3] {
        let basic_id = BasicId::new(IdType::SERIAL_NUMBER, UaType::AEROPLANE, UasId::from_text(b"SN-1").unwrap());
        let location = Location::default()
            .with_status(Status::AIRBORNE)
            .with_latitude(Angle::latitude("latitude", lat).unwrap())
            .with_longitude(Angle::longitude("longitude", 4.0).unwrap())
            .with_speed_horizontal(HorizontalSpeed::from_metres_per_second(10.0).unwrap())
            .with_direction(Direction::from_degrees(0.0).unwrap())
            .with_horiz_accuracy(HorizontalAccuracy::METER_3)
            .with_timestamp(TenthsAfterHour::from_raw(100));
        let body = ExtensionBody {
            airframe_size: Some(AirframeSize::from_metres(1.2).unwrap()),
            horizontal_error: Some(PositionError::from_metres(0.5).unwrap()),
            interval: Some(BroadcastInterval::from_seconds(0.1).unwrap()),
            location_timestamp: 100 + timestamp_offset,
            uas_id_check: uas_id_check(&basic_id.uas_id().0),
            ..ExtensionBody::new(candidate.unwrap_or(Candidate::Two))
        };
        let extension: Message = Extension::new(Carriage::SelfId, body).into();
        let third = if candidate.is_some() { extension } else { Message::from(SelfId::default()) };
        [basic_id.into(), location.into(), third]
    }

    #[test]
    fn extension_is_used_only_when_it_pairs() {
        let frame = LocalFrame::new(52.0, 4.0).unwrap();
        let paired = assemble(&aircraft(52.0, Some(Candidate::Three), 0), &frame, None).unwrap();
        assert_eq!(paired.extension, ExtensionUse::Paired);
        assert_eq!(paired.state.sigma_h_m.unwrap().value, 0.5);
        assert_eq!(paired.state.interval_s.unwrap().source, Source::Extension);
        assert!(paired.state.velocity.is_some(), "candidate 3 declares the track");
        let stale = assemble(&aircraft(52.0, Some(Candidate::Two), 1), &frame, Some(0.5)).unwrap();
        assert_eq!(stale.extension, ExtensionUse::StaleLocation);
        assert!(stale.state.sigma_h_m.is_none());
        assert_eq!(stale.state.interval_s.unwrap().source, Source::Observed);
        let mut other = aircraft(52.0, Some(Candidate::Two), 0);
        other[0] = BasicId::new(IdType::SERIAL_NUMBER, UaType::AEROPLANE, UasId::from_text(b"SN-2").unwrap()).into();
        assert_eq!(assemble(&other, &frame, None).unwrap().extension, ExtensionUse::OtherAircraft);
        // Two Basic IDs: the check may name either (spec/extension.md §3.3 rule 3).
        let mut two = aircraft(52.0, Some(Candidate::Two), 0).to_vec();
        two.insert(0, other[0]);
        assert_eq!(assemble(&two, &frame, None).unwrap().extension, ExtensionUse::Paired);
        let no_direction = assemble(&aircraft(52.0, Some(Candidate::Two), 0), &frame, None).unwrap();
        assert!(no_direction.state.velocity.is_none(), "candidate 2 does not declare the track");
    }

    #[test]
    fn extension_shrinks_the_radius() {
        let frame = LocalFrame::new(52.0, 4.0).unwrap();
        let params = Parameters::default();
        let a = assemble(&aircraft(52.0, Some(Candidate::Two), 0), &frame, None).unwrap().state;
        let b = assemble(&aircraft(52.001, Some(Candidate::Two), 0), &frame, None).unwrap().state;
        let plain_a = assemble(&aircraft(52.0, None, 0), &frame, None).unwrap().state;
        let plain_b = assemble(&aircraft(52.001, None, 0), &frame, None).unwrap().state;
        let with = pair_radius(Profile::Candidate2, &a, &b, &params);
        let without = pair_radius(Profile::Candidate2, &plain_a, &plain_b, &params);
        // 1.2 m airframes, 3 × 0.5 m each, 20 m/s × 0.1 s.
        assert!((with.radius_m - (1.2 + 3.0 + 2.0)).abs() < 1e-6, "{with:?}");
        // Without it: 7.5 m bound, 40 m each, 20 m/s × 1 s.
        assert!((without.radius_m - (7.5 + 80.0 + 20.0)).abs() < 1e-6, "{without:?}");
        let distance = crate::evaluation::distance_m(&a, &b);
        assert!((distance - 111.25).abs() < 0.5, "{distance}");
    }

    use proptest::prelude::*;

    fn decoded_aircraft() -> impl Strategy<Value = Vec<Message>> {
        (
            proptest::array::uniform25(any::<u8>()),
            any::<bool>(),
            1u8..=3,
            proptest::option::of(0u16..=0xFFFE),
            proptest::option::of(0u16..=0xFFFE),
            proptest::option::of(1u16..=0xFFFE),
        )
            .prop_map(|(mut location, with_extension, candidate, size, sigma, interval)| {
                location[0] = 0x12;
                let Ok(Message::Location(location)) = Message::decode(&location) else { unreachable!() };
                let basic_id = BasicId::new(IdType::SERIAL_NUMBER, UaType::AEROPLANE, UasId::from_text(b"X").unwrap());
                let mut messages = vec![Message::from(basic_id), Message::from(location)];
                if with_extension {
                    let body = ExtensionBody {
                        airframe_size: size.map(|cm| AirframeSize::from_cm(cm).unwrap()),
                        horizontal_error: sigma.map(|mm| PositionError::from_mm(mm).unwrap()),
                        interval: interval.map(|u| BroadcastInterval::from_units(u).unwrap()),
                        location_timestamp: location.timestamp().raw(),
                        uas_id_check: uas_id_check(&basic_id.uas_id().0),
                        ..ExtensionBody::new(Candidate::from_code(candidate).unwrap())
                    };
                    messages.push(Extension::new(Carriage::SelfId, body).into());
                }
                messages
            })
    }

    proptest! {
        /// Any decodable Location (unknown speed 255, unknown direction,
        /// out-of-range raw values) with or without an extension gives a
        /// finite, symmetric radius between r_MAC and the profile's bound.
        #[test]
        fn radius_from_any_decoded_messages(a in decoded_aircraft(), b in decoded_aircraft()) {
            let frame = LocalFrame::new(0.0, 0.0).unwrap();
            let params = Parameters::default();
            let (Some(sa), Some(sb)) = (assemble(&a, &frame, None), assemble(&b, &frame, None)) else {
                // Only a latitude/longitude outside the globe is refused.
                return Ok(());
            };
            let (sa, sb) = (sa.state, sb.state);
            let mac = pair_radius(Profile::Mac, &sa, &sb, &params).radius_m;
            for profile in Profile::ALL {
                let r = pair_radius(profile, &sa, &sb, &params);
                let swapped = pair_radius(profile, &sb, &sa, &params);
                prop_assert!(r.radius_m.is_finite(), "{profile:?} {r:?}");
                prop_assert_eq!(r.radius_m, swapped.radius_m);
                prop_assert!(mac <= r.radius_m + 1e-9, "{profile:?}: {} < r_MAC {mac}", r.radius_m);
            }
            // With every value inside the bounds, more information never costs.
            let within = |s: &AircraftState| {
                s.airframe.is_none_or(|a| a.value.size_m <= params.airframe_bound_m)
                    && s.sigma_h_m.is_none_or(|e| params.confidence_factor * e.value <= params.localization_bound_m)
                    && s.speed_mps.is_none_or(|v| v.value <= params.max_speed_mps)
            };
            if within(&sa) && within(&sb) {
                let r = |p| pair_radius(p, &sa, &sb, &params).radius_m;
                prop_assert!(r(Profile::Candidate3) <= r(Profile::Candidate2) + 1e-9);
                prop_assert!(r(Profile::Candidate2) <= r(Profile::Candidate1) + 1e-9);
                prop_assert!(r(Profile::Candidate1) <= r(Profile::RemoteId) + 1e-9);
            }
        }
    }
}
