// Why one file of ~810 lines: the radius of one pair under each profile is one formula read in one
// place; about 460 lines of code, the rest its unit tests and the strategies `scan.rs` reuses.
//! The pair radius of every profile, with its breakdown.
//!
//! `r = airframe + localization + mobility`, term by term as in the table of
//! `spec/unmac.md` (NOTES.md §1). Work per pair: a few comparisons, adds and
//! multiplies; Candidate 3 adds one square root and one division. No
//! allocation and no trigonometry.

use super::params::{INPUT_SATURATION, Parameters};
use super::state::{AircraftState, Source};

/// Evaluate `$body` with `$pr` bound to a constant copy of `$profile`, one
/// match arm per profile: with the `*_inline` functions each arm is compiled
/// for its own profile.
macro_rules! with_profile {
    ($profile:expr, |$pr:ident| $body:expr) => {
        match $profile {
            Profile::Mac => {
                let $pr = Profile::Mac;
                $body
            }
            Profile::RemoteId => {
                let $pr = Profile::RemoteId;
                $body
            }
            Profile::RemoteIdAccuracy => {
                let $pr = Profile::RemoteIdAccuracy;
                $body
            }
            Profile::Candidate1 => {
                let $pr = Profile::Candidate1;
                $body
            }
            Profile::Candidate2 => {
                let $pr = Profile::Candidate2;
                $body
            }
            Profile::Candidate3 => {
                let $pr = Profile::Candidate3;
                $body
            }
        }
    };
}
#[cfg(feature = "alloc")] // the scan's only other user
pub(crate) use with_profile;

/// Which information the radius may use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Profile {
    /// Mid-air collision: the true airframes only, `r_MAC = (d_i + d_j)/2`.
    Mac,
    /// Standard Remote ID, worst case: 7.5 m airframe, 40 m localization per
    /// aircraft, mobility `(V_i + V_j)·Δt`.
    RemoteId,
    /// Standard Remote ID with the Location message's horizontal accuracy
    /// class as each aircraft's localization bound (unknown class → 40 m).
    RemoteIdAccuracy,
    /// Airframe bound, broadcast `k·σ_h`, speed.
    Candidate1,
    /// Actual airframe, broadcast `k·σ_h`, speed.
    Candidate2,
    /// Actual airframe, broadcast `k·σ_h`, velocity: mobility uses the
    /// line-of-sight closing speed clipped at 0.
    Candidate3,
}

impl Profile {
    /// Every profile, from the smallest radius to the largest.
    pub const ALL: [Profile; 6] = [
        Profile::Mac,
        Profile::Candidate3,
        Profile::Candidate2,
        Profile::Candidate1,
        Profile::RemoteIdAccuracy,
        Profile::RemoteId,
    ];

    /// Every profile in the order reports list them: the truth, the standard
    /// message, then the Candidates (`ridx unmac`, the study's results).
    pub const REPORT_ORDER: [Profile; 6] = [
        Profile::Mac,
        Profile::RemoteId,
        Profile::RemoteIdAccuracy,
        Profile::Candidate1,
        Profile::Candidate2,
        Profile::Candidate3,
    ];

    /// Stable name, for reports and the command line.
    pub const fn as_str(self) -> &'static str {
        match self {
            Profile::Mac => "mac",
            Profile::RemoteId => "remote_id",
            Profile::RemoteIdAccuracy => "remote_id_accuracy",
            Profile::Candidate1 => "candidate_1",
            Profile::Candidate2 => "candidate_2",
            Profile::Candidate3 => "candidate_3",
        }
    }

    /// The inverse of [`Profile::as_str`].
    pub fn from_name(name: &str) -> Option<Self> {
        Profile::ALL.into_iter().find(|p| p.as_str() == name)
    }

    /// The profile uses the two velocity vectors (Candidate 3).
    pub const fn uses_direction(self) -> bool {
        matches!(self, Profile::Candidate3)
    }
}

/// Where each term of a pair radius came from: `[i, j]` per aircraft.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PairSources {
    /// Airframe size.
    pub airframe: [Source; 2],
    /// Localization error or bound.
    pub localization: [Source; 2],
    /// Speed, or velocity when Candidate 3 used the closing speed.
    pub mobility: [Source; 2],
    /// The interval Δt the pair used (the larger of the two).
    pub interval: Source,
}

/// A pair radius and its breakdown: `radius_m = airframe_m + localization_m + mobility_m`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Radius {
    /// The profile.
    pub profile: Profile,
    /// `r`: a conflict is a distance below it (m).
    pub radius_m: f64,
    /// Airframe term `(d_i + d_j)/2` (m).
    pub airframe_m: f64,
    /// Localization term `ε_i + ε_j` (m).
    pub localization_m: f64,
    /// Mobility term (m).
    pub mobility_m: f64,
    /// Δt used: the larger of the two aircraft's intervals (s); 0 for MAC.
    pub interval_s: f64,
    /// Candidate 3 only: the line-of-sight closing speed before clipping at 0
    /// (m/s), when both velocities were known.
    pub closing_speed_mps: Option<f64>,
    /// The airframe values were declared upper bounds (`[i, j]`).
    pub airframe_is_upper_bound: [bool; 2],
    /// Origin of each term.
    pub sources: PairSources,
}

impl Radius {
    /// A conflict: the distance is below the radius. NaN is never a conflict.
    #[inline]
    pub fn is_violated_by(&self, distance_m: f64) -> bool {
        distance_m < self.radius_m
    }
}

/// One aircraft's inputs resolved for one profile: every fallback applied,
/// every value finite. [`pair_radius`] is `combine(resolve(a), resolve(b))`;
/// the scan resolves each aircraft once and combines per pair.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AircraftTerms {
    /// Airframe size used, `d_i` (m).
    pub airframe_m: f64,
    /// Localization term used, `ε_i` (m).
    pub localization_m: f64,
    /// Speed used, `V_i` (m/s); 0 for MAC.
    pub speed_mps: f64,
    /// Interval used (s); 0 for MAC.
    pub interval_s: f64,
    /// Velocity `(east, north)` (m/s), Candidate 3 only, when valid.
    pub velocity: Option<[f64; 2]>,
    /// Position `(east, north)` (m), as given.
    pub position: [f64; 2],
    /// The airframe value was a declared upper bound.
    pub airframe_is_upper_bound: bool,
    /// Sources: airframe, localization, speed, velocity (or `Unused`), interval.
    pub sources: [Source; 5],
}

/// The bits of [`INPUT_SATURATION`]. A double with the sign bit clear orders
/// as its bits, so `v.to_bits() <= SATURATION_BITS` is exactly
/// `+0.0 <= v <= INPUT_SATURATION` (NaN, ∞ and negative values fail it).
const SATURATION_BITS: u64 = INPUT_SATURATION.to_bits();

/// A non-negative finite value, saturated at [`INPUT_SATURATION`]; `None` otherwise.
#[inline(always)]
fn valid(v: f64) -> Option<f64> {
    // The common case, `+0 <= v <= 1e100`, in one integer comparison; the
    // rest (-0.0, saturation, invalid) out of line.
    if v.to_bits() <= SATURATION_BITS { Some(v) } else { valid_rare(v) }
}

/// [`valid`] for the values outside `+0 ..= 1e100`: -0.0 is kept, larger
/// finite values are saturated, the rest is `None`.
#[cold]
#[inline(never)]
fn valid_rare(v: f64) -> Option<f64> {
    if (0.0..=f64::MAX).contains(&v) { Some(if v > INPUT_SATURATION { INPUT_SATURATION } else { v }) } else { None }
}

/// [`valid`] and positive (an interval).
#[inline(always)]
fn valid_positive(v: f64) -> Option<f64> {
    // `0 < v <= 1e100`: the bits lie in `1 ..= SATURATION_BITS`.
    if v.to_bits().wrapping_sub(1) < SATURATION_BITS { Some(v) } else { valid_rare(v).filter(|&v| v > 0.0) }
}

/// What a present input resolves to (`spec/unmac.md`, "Conservative at the
/// edges"): `Some((value, source))` for a valid one; for a present value that
/// `check` refuses (NaN, ±∞, negative, a non-positive interval: an absurd
/// claim) the largest value, [`INPUT_SATURATION`], tagged
/// [`Source::Invalid`], so that no such value ever gives a smaller radius
/// than a large finite one (before, +∞ fell back to the 7.5 m bound while
/// 1e300 m was kept); `None` when the input is absent.
#[inline(always)]
fn present(value: Option<(f64, Source)>, check: fn(f64) -> Option<f64>) -> Option<(f64, Source)> {
    let (v, source) = value?;
    Some(match check(v) {
        Some(v) => (v, source),
        None => (INPUT_SATURATION, Source::Invalid),
    })
}

/// A velocity with both components finite, each clamped to
/// `±INPUT_SATURATION`; `None` otherwise.
#[inline(always)]
fn valid_velocity(e: f64, n: f64) -> Option<[f64; 2]> {
    const MAGNITUDE: u64 = !(1 << 63);
    // `|e|, |n| <= 1e100` (the clamp changes nothing): two integer comparisons.
    if (e.to_bits() & MAGNITUDE) <= SATURATION_BITS && (n.to_bits() & MAGNITUDE) <= SATURATION_BITS {
        Some([e, n])
    } else {
        valid_velocity_rare(e, n)
    }
}

#[cold]
#[inline(never)]
fn valid_velocity_rare(e: f64, n: f64) -> Option<[f64; 2]> {
    if e.is_finite() && n.is_finite() { Some([clamp_component(e), clamp_component(n)]) } else { None }
}

#[inline]
fn clamp_component(v: f64) -> f64 {
    v.clamp(-INPUT_SATURATION, INPUT_SATURATION)
}

impl AircraftTerms {
    /// Resolve `state` for `profile`: validate each input and apply the
    /// fallbacks of `spec/unmac.md`.
    #[inline]
    pub fn resolve(profile: Profile, state: &AircraftState, params: &Parameters) -> Self {
        with_profile!(profile, |pr| Self::resolve_inline(pr, state, params))
    }

    /// [`Self::resolve`] forced inline, so that a caller passing a constant
    /// profile gets a body with every other profile's branches folded away.
    #[inline(always)]
    pub(crate) fn resolve_inline(profile: Profile, state: &AircraftState, params: &Parameters) -> Self {
        let bound_af = params.airframe_bound_m;
        let given_af = state.airframe.and_then(|a| {
            present(Some((a.value.size_m, a.source)), valid).map(|(s, source)| (s, source, a.value.is_upper_bound))
        });
        let (airframe_m, af_src, af_ub) = match profile {
            Profile::Mac | Profile::Candidate2 | Profile::Candidate3 => {
                given_af.unwrap_or((bound_af, Source::Fallback, true))
            }
            // The bound profiles assume 7.5 m, but never less than a known larger size.
            Profile::RemoteId | Profile::RemoteIdAccuracy | Profile::Candidate1 => match given_af {
                Some(g) if g.0 > bound_af => g,
                _ => (bound_af, Source::Bound, true),
            },
        };

        let bound_loc = params.localization_bound_m;
        let (localization_m, loc_src) = match profile {
            Profile::Mac => (0.0, Source::Unused),
            Profile::RemoteId => (bound_loc, Source::Bound),
            Profile::RemoteIdAccuracy => present(state.accuracy_bound_m.map(|a| (a.value, a.source)), valid)
                .unwrap_or((bound_loc, Source::Fallback)),
            // An explicit error bound is used as it is; else k·σ; else the bound.
            Profile::Candidate1 | Profile::Candidate2 | Profile::Candidate3 => {
                present(state.error_bound_m.map(|e| (e.value, e.source)), valid)
                    .or_else(|| {
                        present(state.sigma_h_m.map(|s| (s.value, s.source)), valid)
                            .map(|(v, source)| (params.confidence_factor * v, source))
                    })
                    .unwrap_or((bound_loc, Source::Fallback))
            }
        };

        let (speed_mps, speed_src, interval_s, interval_src) = if profile == Profile::Mac {
            (0.0, Source::Unused, 0.0, Source::Unused)
        } else {
            let (v, vs) = present(state.speed_mps.map(|s| (s.value, s.source)), valid)
                .unwrap_or((params.max_speed_mps, Source::Fallback));
            let (dt, ds) = present(state.interval_s.map(|i| (i.value, i.source)), valid_positive)
                .unwrap_or((params.default_interval_s, Source::Fallback));
            (v, vs, dt, ds)
        };

        let (velocity, vel_src) = match state.velocity {
            Some(v) if profile.uses_direction() => match valid_velocity(v.value.east_mps, v.value.north_mps) {
                Some(v2) => (Some(v2), v.source),
                None => (None, Source::Unused),
            },
            _ => (None, Source::Unused),
        };

        let p = state.position.value;
        Self {
            airframe_m,
            localization_m,
            speed_mps,
            interval_s,
            velocity,
            position: [p.east_m, p.north_m],
            airframe_is_upper_bound: af_ub,
            sources: [af_src, loc_src, speed_src, vel_src, interval_src],
        }
    }

    /// Upper bound of the speed this aircraft adds to any pair's mobility
    /// term: its speed, or `|v|` when larger (Candidate 3). For the scan's grid.
    pub fn speed_bound(&self) -> f64 {
        match self.velocity {
            // The clipped closing speed is at most |v_i - v_j| <= |v_i| + |v_j|.
            Some([e, n]) => {
                let m = libm::sqrt(e * e + n * n);
                if m > self.speed_mps { m } else { self.speed_mps }
            }
            None => self.speed_mps,
        }
    }
}

/// The closing speed along the line of sight from `a` to `b` (m/s):
/// `-d/dt |p_b - p_a|`. At zero distance, `|v_b - v_a|` (its supremum).
#[inline]
fn closing_speed(a: &AircraftTerms, b: &AircraftTerms, va: [f64; 2], vb: [f64; 2]) -> f64 {
    let dx = b.position[0] - a.position[0];
    let dy = b.position[1] - a.position[1];
    let dvx = vb[0] - va[0];
    let dvy = vb[1] - va[1];
    let d2 = dx * dx + dy * dy;
    if d2 > 0.0 { line_of_sight_speed(dx * dvx + dy * dvy, d2) } else { libm::sqrt(dvx * dvx + dvy * dvy) }
}

/// `-dot / √d2` for `d2 > 0`: the closing speed of a pair `d2 = |Δp|²` apart
/// whose `Δp · Δv` is `dot`. The scan uses it too: the same operations, so
/// the same bits.
#[inline(always)]
pub(crate) fn line_of_sight_speed(dot: f64, d2: f64) -> f64 {
    -dot / libm::sqrt(d2)
}

/// Combine two resolved aircraft into the pair radius. Symmetric: swapping
/// `a` and `b` gives bit-identical numbers (sources swap places).
#[inline]
pub fn combine(profile: Profile, a: &AircraftTerms, b: &AircraftTerms) -> Radius {
    with_profile!(profile, |pr| combine_inline(pr, a, b))
}

/// [`combine`] forced inline (see [`AircraftTerms::resolve_inline`]).
#[inline(always)]
pub(crate) fn combine_inline(profile: Profile, a: &AircraftTerms, b: &AircraftTerms) -> Radius {
    let airframe_m = (a.airframe_m + b.airframe_m) * 0.5;
    let localization_m = a.localization_m + b.localization_m;
    let (interval_s, interval_src) =
        if b.interval_s > a.interval_s { (b.interval_s, b.sources[4]) } else { (a.interval_s, a.sources[4]) };
    let speed_sum = a.speed_mps + b.speed_mps;
    let mut closing_speed_mps = None;
    let mut mobility_src = [a.sources[2], b.sources[2]];
    let mobility_m = match profile {
        Profile::Mac => 0.0,
        Profile::Candidate3 => match (a.velocity, b.velocity) {
            (Some(va), Some(vb)) => {
                let s = closing_speed(a, b, va, vb);
                // `s.is_finite()` as two comparisons (see `valid`).
                if (-f64::MAX..=f64::MAX).contains(&s) {
                    closing_speed_mps = Some(s);
                    mobility_src = [a.sources[3], b.sources[3]];
                    (if s > 0.0 { s } else { 0.0 }) * interval_s
                } else {
                    speed_sum * interval_s
                }
            }
            // Direction unknown for one of them: Candidate 2's mobility term.
            _ => speed_sum * interval_s,
        },
        _ => speed_sum * interval_s,
    };
    Radius {
        profile,
        radius_m: airframe_m + localization_m + mobility_m,
        airframe_m,
        localization_m,
        mobility_m,
        interval_s,
        closing_speed_mps,
        airframe_is_upper_bound: [a.airframe_is_upper_bound, b.airframe_is_upper_bound],
        sources: PairSources {
            airframe: [a.sources[0], b.sources[0]],
            localization: [a.sources[1], b.sources[1]],
            mobility: mobility_src,
            interval: interval_src,
        },
    }
}

/// The uNMAC radius of the pair `(a, b)` under `profile`.
///
/// Missing or invalid inputs take the profile's bound (never a value smaller
/// than the truth): σ → 40 m, airframe → 7.5 m (a larger known airframe is
/// kept), speed → 51.5 m/s, interval → 1 s; the pair's Δt is the larger of
/// the two intervals. Always finite when `params.is_valid()`.
///
/// ```
/// use ridx::evaluation::{AircraftState, Parameters, Profile, Source, distance_m, pair_radius};
///
/// // Two aircraft 100 m apart, as a Candidate 2 extension describes them.
/// let a = AircraftState::at(0.0, 0.0, Source::Location)
///     .with_speed(10.0, Source::Location)
///     .with_airframe(0.9, false, Source::Extension)
///     .with_sigma_h(1.2, Source::Extension)
///     .with_interval(0.5, Source::Extension);
/// let b = AircraftState::at(100.0, 0.0, Source::Location)
///     .with_speed(20.0, Source::Location)
///     .with_airframe(1.5, false, Source::Extension)
///     .with_sigma_h(2.0, Source::Extension)
///     .with_interval(0.25, Source::Extension);
/// let params = Parameters::default();
/// let radius = pair_radius(Profile::Candidate2, &a, &b, &params);
/// assert_eq!(radius.radius_m, radius.airframe_m + radius.localization_m + radius.mobility_m);
/// assert_eq!(radius.interval_s, 0.5); // the larger Δt of the pair
/// assert!((radius.mobility_m - (10.0 + 20.0) * 0.5).abs() < 1e-9);
/// assert!(!radius.is_violated_by(distance_m(&a, &b)));
/// // Without the extension's values the standard's worst cases apply.
/// assert!(pair_radius(Profile::RemoteId, &a, &b, &params).radius_m > radius.radius_m);
/// ```
#[inline]
pub fn pair_radius(profile: Profile, a: &AircraftState, b: &AircraftState, params: &Parameters) -> Radius {
    // One match, then a body specialised for the profile: no per-field
    // profile checks remain in the arm that runs.
    with_profile!(profile, |pr| combine_inline(
        pr,
        &AircraftTerms::resolve_inline(pr, a, params),
        &AircraftTerms::resolve_inline(pr, b, params),
    ))
}

/// Horizontal distance between two states (m); NaN if a position is not finite.
#[inline]
pub fn distance_m(a: &AircraftState, b: &AircraftState) -> f64 {
    let dx = b.position.value.east_m - a.position.value.east_m;
    let dy = b.position.value.north_m - a.position.value.north_m;
    libm::sqrt(dx * dx + dy * dy)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use proptest::prelude::*;

    const P: Parameters = Parameters {
        airframe_bound_m: 7.5,
        localization_bound_m: 40.0,
        confidence_factor: 3.0,
        default_interval_s: 1.0,
        max_speed_mps: 51.5,
    };

    fn full(x: f64, y: f64, d: f64, sigma: f64, v: [f64; 2], dt: f64) -> AircraftState {
        AircraftState::at(x, y, Source::Truth)
            .with_airframe(d, false, Source::Extension)
            .with_sigma_h(sigma, Source::Extension)
            .with_speed(libm::sqrt(v[0] * v[0] + v[1] * v[1]), Source::Location)
            .with_velocity(v[0], v[1], Source::Location)
            .with_interval(dt, Source::Extension)
    }

    #[test]
    fn table_values() {
        // Two aircraft 100 m apart, head-on at 10 and 20 m/s, d = 2 and 4 m, σ = 1 and 2 m, Δt 1 and 0.5 s.
        let a = full(0.0, 0.0, 2.0, 1.0, [10.0, 0.0], 1.0);
        let b = full(100.0, 0.0, 4.0, 2.0, [-20.0, 0.0], 0.5);
        let r = |p| pair_radius(p, &a, &b, &P);
        assert_eq!(r(Profile::Mac).radius_m, 3.0);
        assert_eq!(r(Profile::RemoteId).radius_m, 7.5 + 80.0 + 30.0);
        assert_eq!(r(Profile::RemoteIdAccuracy).radius_m, 7.5 + 80.0 + 30.0);
        assert_eq!(r(Profile::Candidate1).radius_m, 7.5 + 9.0 + 30.0);
        assert_eq!(r(Profile::Candidate2).radius_m, 3.0 + 9.0 + 30.0);
        // Head-on: closing speed 30 m/s, the full sum.
        assert_eq!(r(Profile::Candidate3).radius_m, 3.0 + 9.0 + 30.0);
        assert_eq!(r(Profile::Candidate3).closing_speed_mps, Some(30.0));
        assert_eq!(r(Profile::Candidate2).interval_s, 1.0);
        assert_eq!(r(Profile::Candidate2).sources.interval, Source::Extension);
        // Receding: Candidate 3 drops to a.
        let b2 = full(100.0, 0.0, 4.0, 2.0, [20.0, 0.0], 0.5);
        let r3 = pair_radius(Profile::Candidate3, &a, &b2, &P);
        assert_eq!(r3.radius_m, 12.0);
        assert_eq!(r3.mobility_m, 0.0);
        assert_eq!(r3.closing_speed_mps, Some(10.0 - 20.0));
        // Crossing at right angles, b north of a moving east: closing = 0 component along LOS.
        let c = full(0.0, 100.0, 4.0, 2.0, [15.0, 0.0], 1.0);
        let r3 = pair_radius(Profile::Candidate3, &a, &c, &P);
        assert_eq!(r3.mobility_m, 0.0);
    }

    #[test]
    fn fallbacks() {
        let bare = AircraftState::at(0.0, 0.0, Source::Location);
        let r = pair_radius(Profile::Candidate3, &bare, &bare, &P);
        // 7.5 + 80 + 103·1: direction unknown → Candidate 2's term, speeds → 51.5.
        assert_eq!(r.radius_m, 190.5);
        assert_eq!(r.sources.airframe, [Source::Fallback; 2]);
        assert_eq!(r.sources.localization, [Source::Fallback; 2]);
        assert_eq!(r.sources.mobility, [Source::Fallback; 2]);
        assert_eq!(r.sources.interval, Source::Fallback);
        assert_eq!(pair_radius(Profile::RemoteId, &bare, &bare, &P).radius_m, 190.5);
        assert_eq!(pair_radius(Profile::Mac, &bare, &bare, &P).radius_m, 7.5);
        // Invalid values are the largest values, never smaller than a huge
        // finite one (conservative at the edges).
        let bad = bare
            .with_speed(f64::NAN, Source::Location)
            .with_sigma_h(-1.0, Source::Extension)
            .with_airframe(f64::INFINITY, true, Source::Extension)
            .with_interval(0.0, Source::Extension)
            .with_accuracy_bound(f64::NAN, Source::Location);
        let huge_all = bare
            .with_speed(1e300, Source::Location)
            .with_sigma_h(1e300, Source::Extension)
            .with_airframe(1e300, true, Source::Extension)
            .with_interval(1e300, Source::Extension)
            .with_accuracy_bound(1e300, Source::Location);
        for p in Profile::ALL {
            let (r_bad, r_huge) = (pair_radius(p, &bad, &bad, &P), pair_radius(p, &huge_all, &huge_all, &P));
            assert_eq!(r_bad.radius_m, r_huge.radius_m, "{p:?}");
            assert!(r_bad.radius_m >= pair_radius(p, &bare, &bare, &P).radius_m, "{p:?}");
            assert!(r_bad.radius_m.is_finite());
        }
        let r = pair_radius(Profile::Candidate2, &bad, &bare, &P);
        assert_eq!(r.sources.airframe, [Source::Invalid, Source::Fallback]);
        assert_eq!(r.sources.localization, [Source::Invalid, Source::Fallback]);
        assert_eq!(r.sources.interval, Source::Invalid);
        // A larger airframe than the bound is kept by the bound profiles.
        let big = bare.with_airframe(12.0, true, Source::Extension);
        let r = pair_radius(Profile::Candidate1, &big, &bare, &P);
        assert_eq!(r.airframe_m, (12.0 + 7.5) / 2.0);
        assert_eq!(r.sources.airframe, [Source::Extension, Source::Bound]);
        assert_eq!(pair_radius(Profile::RemoteId, &big, &big, &P).airframe_m, 12.0);
        // The accuracy class is used by RemoteIdAccuracy only.
        let acc = bare.with_accuracy_bound(10.0, Source::Location);
        assert_eq!(pair_radius(Profile::RemoteIdAccuracy, &acc, &bare, &P).localization_m, 50.0);
        assert_eq!(pair_radius(Profile::RemoteId, &acc, &bare, &P).localization_m, 80.0);
        // Huge finite inputs saturate: still finite.
        let huge = bare
            .with_speed(f64::MAX, Source::Location)
            .with_interval(f64::MAX, Source::Extension)
            .with_sigma_h(f64::MAX, Source::Extension);
        for p in Profile::ALL {
            assert!(pair_radius(p, &huge, &huge, &P).radius_m.is_finite());
        }
    }

    #[test]
    fn error_bound_is_used_as_is() {
        let a = full(0.0, 0.0, 2.0, 1.0, [10.0, 0.0], 1.0);
        let b = full(100.0, 0.0, 4.0, 2.0, [-20.0, 0.0], 0.5);
        // ε_a = 0.7 m given as a bound: no factor k; b keeps 3 × 2 m.
        let ea = a.with_error_bound(0.7, Source::Extension);
        for p in [Profile::Candidate1, Profile::Candidate2, Profile::Candidate3] {
            let r = pair_radius(p, &ea, &b, &P);
            assert_eq!(r.localization_m, 0.7 + 6.0, "{p:?}");
            assert_eq!(r.sources.localization, [Source::Extension; 2]);
            assert_eq!(r.radius_m, pair_radius(p, &a, &b, &P).radius_m - 3.0 + 0.7);
        }
        // The bound profiles ignore it. An invalid bound is conservative like
        // every other present input: the largest value, never k·σ or 40 m.
        assert_eq!(pair_radius(Profile::RemoteId, &ea, &b, &P), pair_radius(Profile::RemoteId, &a, &b, &P));
        assert_eq!(pair_radius(Profile::Mac, &ea, &b, &P), pair_radius(Profile::Mac, &a, &b, &P));
        for invalid in [f64::NAN, -1.0, f64::INFINITY] {
            let bad = a.with_error_bound(invalid, Source::Extension);
            let r = pair_radius(Profile::Candidate2, &bad, &b, &P);
            assert_eq!(r.sources.localization[0], Source::Invalid);
            assert!(
                r.radius_m
                    >= pair_radius(Profile::Candidate2, &a.with_error_bound(1e300, Source::Extension), &b, &P).radius_m
            );
        }
        // Absent, the bound falls back to k·σ, then to 40 m.
        let bare = AircraftState::at(0.0, 0.0, Source::Location);
        assert_eq!(pair_radius(Profile::Candidate2, &bare, &bare, &P).localization_m, 80.0);
    }

    #[test]
    fn profile_names_round_trip() {
        let names: [&str; 6] = ["mac", "candidate_3", "candidate_2", "candidate_1", "remote_id_accuracy", "remote_id"];
        for (p, n) in Profile::ALL.iter().zip(names) {
            assert_eq!(p.as_str(), n);
            assert_eq!(Profile::from_name(n), Some(*p));
        }
        assert_eq!(Profile::from_name("nmac"), None);
    }

    /// Any f64, weighted towards the special values.
    pub(crate) fn any_f64() -> impl Strategy<Value = f64> {
        prop_oneof![
            4 => -10.0..200.0f64,
            1 => Just(f64::NAN),
            1 => Just(f64::INFINITY),
            1 => Just(f64::NEG_INFINITY),
            1 => Just(0.0),
            1 => Just(f64::MAX),
            1 => any::<f64>(),
        ]
    }

    fn src() -> impl Strategy<Value = Source> {
        prop_oneof![Just(Source::Truth), Just(Source::Location), Just(Source::Extension)]
    }

    /// Any state, valid or not.
    pub(crate) fn any_state() -> impl Strategy<Value = AircraftState> {
        (
            (-1000.0..1000.0f64, -1000.0..1000.0f64),
            proptest::option::of((any_f64(), src())),
            proptest::option::of((any_f64(), any_f64(), src())),
            proptest::option::of((any_f64(), any::<bool>(), src())),
            proptest::option::of((any_f64(), src())),
            proptest::option::of((any_f64(), src())),
            proptest::option::of((any_f64(), src())),
        )
            .prop_map(|((x, y), v, vel, af, sg, acc, dt)| {
                let mut s = AircraftState::at(x, y, Source::Truth);
                if let Some((v, src)) = v {
                    s = s.with_speed(v, src);
                }
                if let Some((e, n, src)) = vel {
                    s = s.with_velocity(e, n, src);
                }
                if let Some((d, ub, src)) = af {
                    s = s.with_airframe(d, ub, src);
                }
                if let Some((g, src)) = sg {
                    s = s.with_sigma_h(g, src);
                }
                if let Some((a, src)) = acc {
                    s = s.with_accuracy_bound(a, src);
                }
                if let Some((t, src)) = dt {
                    s = s.with_interval(t, src);
                }
                s
            })
    }

    /// A state whose values lie within the bounds: d ≤ 7.5, 3σ ≤ 40, V ≤ 51.5,
    /// |v| = V, any interval.
    pub(crate) fn bounded_state() -> impl Strategy<Value = AircraftState> {
        (
            (-300.0..300.0f64, -300.0..300.0f64),
            0.0..=7.5f64,
            0.0..=(40.0 / 3.0f64),
            0.0..=51.5f64,
            0.0..core::f64::consts::TAU,
            0.001..5.0f64,
        )
            .prop_map(|((x, y), d, sigma, v, th, dt)| {
                let (s, c) = libm::sincos(th);
                full(x, y, d, sigma, [v * c, v * s], dt)
            })
    }

    /// Values at and around the edges of the fast paths: ±0, subnormals,
    /// the saturation and its neighbours, ∞, NaN of either sign.
    fn edge_f64() -> impl Strategy<Value = f64> {
        let sat = INPUT_SATURATION;
        prop_oneof![
            Just(0.0),
            Just(-0.0),
            Just(f64::from_bits(1)),
            Just(-f64::from_bits(1)),
            Just(f64::MIN_POSITIVE),
            Just(sat),
            Just(f64::from_bits(sat.to_bits() + 1)),
            Just(f64::from_bits(sat.to_bits() - 1)),
            Just(-sat),
            Just(-f64::from_bits(sat.to_bits() + 1)),
            Just(f64::MAX),
            Just(f64::INFINITY),
            Just(f64::NEG_INFINITY),
            Just(f64::NAN),
            Just(-f64::NAN),
            any::<f64>(),
        ]
    }

    /// Validation as first written, before the integer fast paths: what
    /// `valid`, `valid_positive` and `valid_velocity` must equal bit for bit
    /// (they are all that changed in the resolution).
    fn valid_reference(v: f64) -> Option<f64> {
        if v.is_finite() && v >= 0.0 { Some(if v > INPUT_SATURATION { INPUT_SATURATION } else { v }) } else { None }
    }

    fn velocity_reference(e: f64, n: f64) -> Option<[f64; 2]> {
        (e.is_finite() && n.is_finite()).then(|| [clamp_component(e), clamp_component(n)])
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(2000))]

        #[test]
        fn validation_equals_reference(v in edge_f64(), w in edge_f64()) {
            let bits = |o: Option<f64>| o.map(f64::to_bits);
            prop_assert_eq!(bits(valid(v)), bits(valid_reference(v)));
            prop_assert_eq!(bits(valid_positive(v)), bits(valid_reference(v).filter(|&v| v > 0.0)));
            let bits2 = |o: Option<[f64; 2]>| o.map(|[e, n]| [e.to_bits(), n.to_bits()]);
            prop_assert_eq!(bits2(valid_velocity(v, w)), bits2(velocity_reference(v, w)));
        }

        #[test]
        fn finite_symmetric_and_above_mac(a in any_state(), b in any_state()) {
            let mac = pair_radius(Profile::Mac, &a, &b, &P).radius_m;
            for p in Profile::ALL {
                let r = pair_radius(p, &a, &b, &P);
                let rs = pair_radius(p, &b, &a, &P);
                prop_assert!(r.radius_m.is_finite(), "{:?} {:?}", p, r);
                prop_assert!(r.airframe_m.is_finite() && r.localization_m.is_finite() && r.mobility_m.is_finite());
                prop_assert_eq!(r.radius_m.to_bits(), rs.radius_m.to_bits());
                prop_assert_eq!(r.mobility_m.to_bits(), rs.mobility_m.to_bits());
                prop_assert!(r.radius_m >= mac, "{:?}: {} < r_MAC {}", p, r.radius_m, mac);
                prop_assert!(r.mobility_m >= 0.0 && r.localization_m >= 0.0 && r.airframe_m >= 0.0);
            }
        }

        /// Conservative at the edges: replacing any one input of `a` by a
        /// non-finite or otherwise invalid value never gives a smaller radius
        /// than replacing it by a huge finite one (1e300), nor than leaving it out.
        #[test]
        fn invalid_inputs_are_never_smaller(
            a in any_state(),
            b in any_state(),
            which in 0usize..5,
            bad in prop_oneof![Just(f64::NAN), Just(f64::INFINITY), Just(f64::NEG_INFINITY), Just(-1.0), Just(-f64::MAX)],
        ) {
            let set = |s: AircraftState, v: f64| match which {
                0 => s.with_airframe(v, false, Source::Extension),
                1 => s.with_sigma_h(v, Source::Extension),
                2 => s.with_accuracy_bound(v, Source::Location),
                3 => s.with_speed(v, Source::Location),
                _ => s.with_interval(v, Source::Extension),
            };
            let mut absent = a;
            match which {
                0 => absent.airframe = None,
                1 => absent.sigma_h_m = None,
                2 => absent.accuracy_bound_m = None,
                3 => absent.speed_mps = None,
                _ => absent.interval_s = None,
            }
            for p in Profile::ALL {
                let r_bad = pair_radius(p, &set(a, bad), &b, &P).radius_m;
                let r_huge = pair_radius(p, &set(a, 1e300), &b, &P).radius_m;
                let r_absent = pair_radius(p, &absent, &b, &P).radius_m;
                prop_assert!(r_bad >= r_huge, "{:?} input {}: {} < {}", p, which, r_bad, r_huge);
                prop_assert!(r_bad >= r_absent, "{:?} input {}: {} < {}", p, which, r_bad, r_absent);
            }
        }

        #[test]
        fn ordered_within_bounds(a in bounded_state(), b in bounded_state()) {
            let r = |p| pair_radius(p, &a, &b, &P).radius_m;
            // The Remote ID bound with every input missing but the intervals.
            let strip = |s: &AircraftState| AircraftState { interval_s: s.interval_s, ..AircraftState::at(0.0, 0.0, Source::Truth) };
            let bound = pair_radius(Profile::RemoteId, &strip(&a), &strip(&b), &P).radius_m;
            let mac = r(Profile::Mac);
            // |v| is computed from V by sin/cos: allow rounding in the closing speed.
            prop_assert!(r(Profile::Candidate3) <= r(Profile::Candidate2) + 1e-9);
            prop_assert!(mac <= r(Profile::Candidate3));
            prop_assert!(r(Profile::Candidate2) <= r(Profile::Candidate1));
            prop_assert!(r(Profile::Candidate1) <= r(Profile::RemoteId));
            prop_assert!(r(Profile::RemoteId) <= bound);
            prop_assert!(r(Profile::RemoteIdAccuracy) <= bound);
            // a <= r_C3 <= a + Δt(V_i + V_j): the paper's Results inequality.
            let c2 = pair_radius(Profile::Candidate2, &a, &b, &P);
            let c3 = pair_radius(Profile::Candidate3, &a, &b, &P);
            prop_assert!(c3.radius_m >= c2.airframe_m + c2.localization_m);
        }

        #[test]
        fn monotone(a in bounded_state(), b in bounded_state(), f in 1.0..4.0f64, which in 0usize..3) {
            // Scale one input of `a` up by f >= 1: no radius may shrink.
            let mut a2 = a;
            match which {
                0 => a2.interval_s = a.interval_s.map(|i| Sourced::new(i.value * f, i.source)),
                1 => a2.sigma_h_m = a.sigma_h_m.map(|i| Sourced::new(i.value * f, i.source)),
                _ => a2.airframe = a.airframe.map(|i| Sourced::new(Airframe { size_m: i.value.size_m * f, ..i.value }, i.source)),
            }
            for p in Profile::ALL {
                let r1 = pair_radius(p, &a, &b, &P).radius_m;
                let r2 = pair_radius(p, &a2, &b, &P).radius_m;
                prop_assert!(r2 >= r1, "{:?} input {}: {} -> {}", p, which, r1, r2);
            }
        }
    }
    use super::super::state::{Airframe, Sourced};
}
