//! The evaluator's inputs: one aircraft's physical state, each value tagged
//! with where it came from.
//!
//! Nothing here depends on the message codec. Assembling an
//! [`AircraftState`] from decoded messages is a separate step: it maps each
//! decoded field to one `with_*` call and names the message in the
//! [`Source`] tag (see `spec/unmac.md` for the field each input is meant to
//! come from).

/// Where an input value (or the value a radius term used) came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Source {
    /// Ground truth (simulation, or a test).
    Truth,
    /// The standard Location/Vector message (speed, direction, accuracy class).
    Location,
    /// The Candidate extension (airframe size, 1-σ error, interval).
    Extension,
    /// Measured by the receiver (e.g. the tracker's observed interval).
    Observed,
    /// Basic ID message (UA type; informational only).
    BasicId,
    /// The profile uses its fixed bound by design (e.g. 40 m for Remote ID).
    Bound,
    /// The input was missing or invalid; the bound from `Parameters` was used.
    Fallback,
    /// The term is not part of this profile (e.g. MAC's localization term).
    Unused,
    /// The input was present but invalid (NaN, infinite, negative, a
    /// non-positive interval): taken as the largest value, so that it never
    /// gives a smaller radius than a large finite input.
    Invalid,
}

impl Source {
    /// Stable lower-case name, for reports.
    pub const fn as_str(self) -> &'static str {
        match self {
            Source::Truth => "truth",
            Source::Location => "location",
            Source::Extension => "extension",
            Source::Observed => "observed",
            Source::BasicId => "basic_id",
            Source::Bound => "bound",
            Source::Fallback => "fallback",
            Source::Unused => "unused",
            Source::Invalid => "invalid",
        }
    }
}

/// A value and where it came from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sourced<T> {
    /// The value.
    pub value: T,
    /// Its origin.
    pub source: Source,
}

impl<T> Sourced<T> {
    /// Tag `value` with `source`.
    pub const fn new(value: T, source: Source) -> Self {
        Self { value, source }
    }
}

/// Horizontal position in a local metric frame (see [`crate::evaluation::projection`]),
/// with the geodetic position it was projected from, when known.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Position {
    /// East of the frame's reference point (m).
    pub east_m: f64,
    /// North of the frame's reference point (m).
    pub north_m: f64,
    /// `(latitude, longitude)` in degrees, when the position came from one.
    pub lat_lon_deg: Option<(f64, f64)>,
}

impl Position {
    /// A local position without geodetic coordinates.
    pub const fn local(east_m: f64, north_m: f64) -> Self {
        Self { east_m, north_m, lat_lon_deg: None }
    }

    /// True when both local coordinates are finite.
    pub fn is_finite(&self) -> bool {
        self.east_m.is_finite() && self.north_m.is_finite()
    }
}

/// Airframe size as the Candidate extension carries it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Airframe {
    /// Largest dimension (m).
    pub size_m: f64,
    /// The sender states `size_m` as an upper bound of its largest dimension
    /// rather than a measured value. The radius uses `size_m` either way and
    /// never clips it to the 7.5 m bound; the flag is reported in the breakdown.
    pub is_upper_bound: bool,
}

/// Velocity over ground, east and north components (m/s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Velocity {
    /// East component (m/s).
    pub east_mps: f64,
    /// North component (m/s).
    pub north_mps: f64,
}

impl Velocity {
    /// From speed (m/s) and track direction (degrees clockwise from true
    /// north), as the Location message gives them. Uses trigonometry: call it
    /// when assembling a state, not per pair.
    pub fn from_speed_direction(speed_mps: f64, direction_deg: f64) -> Self {
        let (s, c) = libm::sincos(direction_deg.to_radians());
        Self { east_mps: speed_mps * s, north_mps: speed_mps * c }
    }

    /// True when both components are finite.
    pub fn is_finite(&self) -> bool {
        self.east_mps.is_finite() && self.north_mps.is_finite()
    }
}

/// One aircraft's state as the evaluator sees it. Every input is optional
/// except the position; each carries its [`Source`].
///
/// A missing value is replaced by the profile's bound; an invalid one
/// (non-finite, negative, a non-positive interval) by the largest value the
/// evaluator takes (`INPUT_SATURATION`, [`Source::Invalid`]). See `spec/unmac.md`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AircraftState {
    /// Horizontal position.
    pub position: Sourced<Position>,
    /// Ground speed (m/s).
    pub speed_mps: Option<Sourced<f64>>,
    /// Velocity vector (only when the direction is known).
    pub velocity: Option<Sourced<Velocity>>,
    /// Airframe size.
    pub airframe: Option<Sourced<Airframe>>,
    /// Horizontal 1-σ position error (m), as the Candidate extension carries it.
    pub sigma_h_m: Option<Sourced<f64>>,
    /// Horizontal position error already stated as a bound ε (m): used as the
    /// localization term of Candidates 1–3 as it is (no confidence factor), in
    /// preference to `sigma_h_m`. The study's `realised` reading: the aircraft
    /// knows its error |X| and sends it (`spec/unmac.md` §2).
    pub error_bound_m: Option<Sourced<f64>>,
    /// Horizontal accuracy bound (m) from the standard's accuracy class: the
    /// 95 % bound the class names (see [`horizontal_accuracy_bound_m`]).
    pub accuracy_bound_m: Option<Sourced<f64>>,
    /// Update/broadcast interval Δt (s).
    pub interval_s: Option<Sourced<f64>>,
    /// Airborne now. The conflict scan (`evaluation::scan`, feature `alloc`) skips aircraft on the ground.
    pub airborne: bool,
}

impl AircraftState {
    /// An airborne aircraft at a local position with every other input missing.
    pub const fn at(east_m: f64, north_m: f64, source: Source) -> Self {
        Self {
            position: Sourced::new(Position::local(east_m, north_m), source),
            speed_mps: None,
            velocity: None,
            airframe: None,
            sigma_h_m: None,
            error_bound_m: None,
            accuracy_bound_m: None,
            interval_s: None,
            airborne: true,
        }
    }

    /// Set the ground speed.
    pub const fn with_speed(mut self, speed_mps: f64, source: Source) -> Self {
        self.speed_mps = Some(Sourced::new(speed_mps, source));
        self
    }

    /// Set the velocity vector.
    pub const fn with_velocity(mut self, east_mps: f64, north_mps: f64, source: Source) -> Self {
        self.velocity = Some(Sourced::new(Velocity { east_mps, north_mps }, source));
        self
    }

    /// Set the airframe size.
    pub const fn with_airframe(mut self, size_m: f64, is_upper_bound: bool, source: Source) -> Self {
        self.airframe = Some(Sourced::new(Airframe { size_m, is_upper_bound }, source));
        self
    }

    /// Set the horizontal 1-σ error.
    pub const fn with_sigma_h(mut self, sigma_m: f64, source: Source) -> Self {
        self.sigma_h_m = Some(Sourced::new(sigma_m, source));
        self
    }

    /// Set the horizontal error bound ε (m), used as is by Candidates 1–3.
    pub const fn with_error_bound(mut self, bound_m: f64, source: Source) -> Self {
        self.error_bound_m = Some(Sourced::new(bound_m, source));
        self
    }

    /// Set the horizontal accuracy bound (m).
    pub const fn with_accuracy_bound(mut self, bound_m: f64, source: Source) -> Self {
        self.accuracy_bound_m = Some(Sourced::new(bound_m, source));
        self
    }

    /// Set the interval.
    pub const fn with_interval(mut self, interval_s: f64, source: Source) -> Self {
        self.interval_s = Some(Sourced::new(interval_s, source));
        self
    }

    /// Set the airborne flag.
    pub const fn with_airborne(mut self, airborne: bool) -> Self {
        self.airborne = airborne;
        self
    }
}

/// The bound (m) named by a horizontal accuracy class code of the standard
/// Location message (ASTM F3411 / EN 4709-002 `HorizAccuracy`, 95 %
/// containment): 1 → 10 NM … 12 → 1 m. `None` for 0 (unknown) and the
/// reserved codes 13–15, which the RemoteIdAccuracy profile replaces by the
/// 40 m bound.
pub const fn horizontal_accuracy_bound_m(class: u8) -> Option<f64> {
    // 1 NM = 1852 m, written out so each bound is the exact decimal.
    match class {
        1 => Some(18_520.0),
        2 => Some(7_408.0),
        3 => Some(3_704.0),
        4 => Some(1_852.0),
        5 => Some(926.0),
        6 => Some(555.6),
        7 => Some(185.2),
        8 => Some(92.6),
        9 => Some(30.0),
        10 => Some(10.0),
        11 => Some(3.0),
        12 => Some(1.0),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accuracy_classes() {
        assert_eq!(horizontal_accuracy_bound_m(0), None);
        assert_eq!(horizontal_accuracy_bound_m(1), Some(18_520.0));
        assert_eq!(horizontal_accuracy_bound_m(8), Some(92.6));
        assert_eq!(horizontal_accuracy_bound_m(9), Some(30.0));
        assert_eq!(horizontal_accuracy_bound_m(12), Some(1.0));
        assert_eq!(horizontal_accuracy_bound_m(13), None);
        // Strictly tighter with each class.
        for c in 1..12u8 {
            assert!(horizontal_accuracy_bound_m(c) > horizontal_accuracy_bound_m(c + 1));
        }
    }

    #[test]
    fn velocity_from_direction() {
        let v = Velocity::from_speed_direction(10.0, 90.0);
        assert!((v.east_mps - 10.0).abs() < 1e-12 && v.north_mps.abs() < 1e-12);
        let v = Velocity::from_speed_direction(10.0, 180.0);
        assert!((v.north_mps + 10.0).abs() < 1e-12 && v.east_mps.abs() < 1e-12);
    }

    #[test]
    fn builder_sets_fields() {
        let s = AircraftState::at(1.0, 2.0, Source::Truth)
            .with_speed(3.0, Source::Location)
            .with_interval(0.5, Source::Observed)
            .with_airborne(false);
        assert_eq!(s.speed_mps, Some(Sourced::new(3.0, Source::Location)));
        assert_eq!(s.interval_s.map(|i| i.source), Some(Source::Observed));
        assert!(!s.airborne);
        assert_eq!(s.position.value.east_m, 1.0);
    }
}
