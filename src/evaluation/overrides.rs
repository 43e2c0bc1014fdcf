//! Trust in the evaluator: which claimed inputs a radius may use.
//!
//! The extension makes radii smaller by letting each aircraft *claim* its
//! airframe, 1-σ error and interval; the standard Location message claims
//! speed, direction and an accuracy class. None of it is authenticated
//! unless a signature covers it. This module takes an aircraft's state
//! together with how far the receiver trusts it ([`Judged`]: a
//! [`TrustLevel`] and the [`Correction`]s the trust checks found) and a
//! receiver [`Policy`], and gives the state the radius may use, with every
//! input it overrode and why ([`Override`]). [`trusted_pair_radius`] does it
//! for a pair and reports the trust level and overrides beside the radius.
//!
//! The rules (`spec/trust.md`, "Policy"):
//!
//! 1. **Contradicted claims** (both policies): a correction replaces a claim
//!    by the value the evidence supports when that is larger — the larger
//!    error, the longer interval, the larger airframe wins.
//! 2. **Untrusted claims**: when the policy does not trust the aircraft's
//!    level (`conservative`: anything but `authenticated`; `cooperative`:
//!    `suspicious` and `spoofed`), every claimed input is replaced by the
//!    profile's bound unless the claim is larger than the bound (a claim that
//!    makes the radius larger is kept): airframe → 7.5 m, σ → the 40 m bound
//!    (`k·σ`), accuracy class → 40 m, speed → 51.5 m/s, interval → 1 s (an
//!    observed interval below 1 s too: the updates it measures carry
//!    unverified content), the velocity (Candidate 3's direction) is dropped.
//!
//! Ground-truth inputs ([`Source::Truth`]) are never overridden. The
//! position is used as broadcast: nothing can replace it.
//!
//! So under `conservative` an aircraft that is not authenticated gets a
//! radius at least that of the bounds alone, and under either policy a
//! radius at least that with its contradicted claims replaced (the property
//! tests in `tests/trust.rs`).

use super::params::Parameters;
use super::radius::{Profile, Radius, pair_radius};
use super::state::{AircraftState, Airframe, Source, Sourced};

/// How far the receiver trusts an aircraft's claims, from least to most.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum TrustLevel {
    /// The evidence shows the broadcasts are not an honest aircraft's.
    Spoofed,
    /// Some evidence contradicts the broadcasts.
    Suspicious,
    /// Nothing contradicts the broadcasts; nothing authenticates them.
    Plausible,
    /// A valid signature from a trusted key covers the claims.
    Authenticated,
}

impl TrustLevel {
    /// Stable lower-case name.
    pub const fn as_str(self) -> &'static str {
        match self {
            TrustLevel::Spoofed => "spoofed",
            TrustLevel::Suspicious => "suspicious",
            TrustLevel::Plausible => "plausible",
            TrustLevel::Authenticated => "authenticated",
        }
    }
}

/// Which claims the receiver lets shrink a radius.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Policy {
    /// Only authenticated claims.
    #[default]
    Conservative,
    /// Authenticated and plausible claims.
    Cooperative,
}

impl Policy {
    /// Both policies.
    pub const ALL: [Policy; 2] = [Policy::Conservative, Policy::Cooperative];

    /// Stable lower-case name (also the command line's).
    pub const fn as_str(self) -> &'static str {
        match self {
            Policy::Conservative => "conservative",
            Policy::Cooperative => "cooperative",
        }
    }

    /// The inverse of [`Policy::as_str`].
    pub fn from_name(name: &str) -> Option<Self> {
        Policy::ALL.into_iter().find(|p| p.as_str() == name)
    }

    /// The policy lets claims of this level shrink a radius.
    pub const fn trusts(self, level: TrustLevel) -> bool {
        match self {
            Policy::Conservative => matches!(level, TrustLevel::Authenticated),
            Policy::Cooperative => matches!(level, TrustLevel::Authenticated | TrustLevel::Plausible),
        }
    }
}

/// An input of [`AircraftState`] a claim can set.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Input {
    /// Airframe size.
    Airframe,
    /// Horizontal 1-σ error.
    SigmaH,
    /// Horizontal accuracy class bound.
    AccuracyBound,
    /// Ground speed.
    Speed,
    /// Velocity vector (direction).
    Velocity,
    /// Interval Δt.
    Interval,
}

impl Input {
    /// Every input, in report order.
    pub const ALL: [Input; 6] =
        [Input::Airframe, Input::SigmaH, Input::AccuracyBound, Input::Speed, Input::Velocity, Input::Interval];

    /// Stable lower-case name.
    pub const fn as_str(self) -> &'static str {
        match self {
            Input::Airframe => "airframe",
            Input::SigmaH => "sigma_h",
            Input::AccuracyBound => "accuracy_bound",
            Input::Speed => "speed",
            Input::Velocity => "velocity",
            Input::Interval => "interval",
        }
    }

    const fn index(self) -> usize {
        match self {
            Input::Airframe => 0,
            Input::SigmaH => 1,
            Input::AccuracyBound => 2,
            Input::Speed => 3,
            Input::Velocity => 4,
            Input::Interval => 5,
        }
    }
}

/// A claim the evidence contradicts (`spec/trust.md`, "Claims").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Contradiction {
    /// The extension's σ would fit a finer accuracy class than the one the
    /// same Location declares: σ is replaced by the class bound / k.
    SigmaBelowAccuracyClass,
    /// `k·σ` exceeds the declared class bound: the class bound is replaced by `k·σ`.
    AccuracyClassBelowSigma,
    /// The declared Δt is shorter than the observed broadcast interval: the
    /// observed interval is used.
    IntervalBelowObserved,
    /// The declared actual airframe exceeds an upper bound the same
    /// aircraft declared (Candidate 1): the larger is used.
    AirframeAboveDeclaredBound,
}

impl Contradiction {
    /// Stable lower-case name.
    pub const fn as_str(self) -> &'static str {
        match self {
            Contradiction::SigmaBelowAccuracyClass => "sigma_below_accuracy_class",
            Contradiction::AccuracyClassBelowSigma => "accuracy_class_below_sigma",
            Contradiction::IntervalBelowObserved => "interval_below_observed",
            Contradiction::AirframeAboveDeclaredBound => "airframe_above_declared_bound",
        }
    }
}

/// A replacement the trust checks found for one contradicted claim: the
/// claim is raised to `value` (in the input's unit) when `value` is larger.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Correction {
    /// The input.
    pub input: Input,
    /// The value the evidence supports (m, m/s or s).
    pub value: f64,
    /// Why.
    pub reason: Contradiction,
}

/// An aircraft's state as judged: the inputs, its trust level and the
/// corrections of its contradicted claims (at most one per input).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Judged {
    /// The inputs as assembled from its messages.
    pub state: AircraftState,
    /// Its trust level.
    pub trust: TrustLevel,
    /// Corrections, by [`Input`] order.
    pub corrections: [Option<Correction>; 6],
}

impl Judged {
    /// A state with a trust level and no corrections.
    pub const fn new(state: AircraftState, trust: TrustLevel) -> Self {
        Judged { state, trust, corrections: [None; 6] }
    }

    /// Adds a correction (a second one for the same input keeps the larger value).
    pub fn with_correction(mut self, correction: Correction) -> Self {
        if let Some(slot) = self.corrections.get_mut(correction.input.index()) {
            match slot {
                Some(old) if old.value >= correction.value => {}
                _ => *slot = Some(correction),
            }
        }
        self
    }
}

/// Why an input was overridden.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum OverrideReason {
    /// The evidence contradicts the claim (rule 1).
    Contradicted(Contradiction),
    /// The policy does not trust claims of the aircraft's level (rule 2).
    NotTrusted(Policy, TrustLevel),
}

impl OverrideReason {
    /// Stable lower-case name: the contradiction's, or `not_trusted`.
    pub const fn as_str(self) -> &'static str {
        match self {
            OverrideReason::Contradicted(c) => c.as_str(),
            OverrideReason::NotTrusted(..) => "not_trusted",
        }
    }
}

/// One overridden input: what was claimed, what the radius used, why.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Override {
    /// The input.
    pub input: Input,
    /// The claimed value (m, m/s or s; for the velocity, its magnitude).
    pub claimed: f64,
    /// The value used, `None` when the input was dropped so that the profile's bound applies.
    pub used: Option<f64>,
    /// Why.
    pub reason: OverrideReason,
}

/// The overrides of one aircraft (at most one per input: the last rule that changed it).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Overrides {
    items: [Option<Override>; 6],
}

impl Overrides {
    /// The overrides, in [`Input`] order.
    pub fn iter(&self) -> impl Iterator<Item = &Override> {
        self.items.iter().flatten()
    }

    /// The override of one input.
    pub fn get(&self, input: Input) -> Option<&Override> {
        self.items.get(input.index())?.as_ref()
    }

    /// No input was overridden.
    pub fn is_empty(&self) -> bool {
        self.items.iter().all(Option::is_none)
    }

    fn set(&mut self, item: Override) {
        if let Some(slot) = self.items.get_mut(item.input.index()) {
            // Keep the first claimed value: what the aircraft sent.
            let claimed = slot.map_or(item.claimed, |old| old.claimed);
            *slot = Some(Override { claimed, ..item });
        }
    }
}

/// A claim's value, for the input (velocity: its magnitude).
fn claimed_value(state: &AircraftState, input: Input) -> Option<(f64, Source)> {
    match input {
        Input::Airframe => state.airframe.map(|a| (a.value.size_m, a.source)),
        Input::SigmaH => state.sigma_h_m.map(|s| (s.value, s.source)),
        Input::AccuracyBound => state.accuracy_bound_m.map(|s| (s.value, s.source)),
        Input::Speed => state.speed_mps.map(|s| (s.value, s.source)),
        Input::Velocity => state.velocity.map(|v| {
            (libm::sqrt(v.value.east_mps * v.value.east_mps + v.value.north_mps * v.value.north_mps), v.source)
        }),
        Input::Interval => state.interval_s.map(|s| (s.value, s.source)),
    }
}

/// Sets a scalar input (not the velocity); `None` removes it.
fn set_value(state: &mut AircraftState, input: Input, value: Option<f64>, source: Source) {
    match input {
        Input::Airframe => {
            let upper = state.airframe.is_none_or(|a| a.value.is_upper_bound);
            state.airframe = value.map(|v| Sourced::new(Airframe { size_m: v, is_upper_bound: upper }, source));
        }
        Input::SigmaH => state.sigma_h_m = value.map(|v| Sourced::new(v, source)),
        Input::AccuracyBound => state.accuracy_bound_m = value.map(|v| Sourced::new(v, source)),
        Input::Speed => state.speed_mps = value.map(|v| Sourced::new(v, source)),
        Input::Velocity => {
            if value.is_none() {
                state.velocity = None;
            }
        }
        Input::Interval => state.interval_s = value.map(|v| Sourced::new(v, source)),
    }
}

/// The value the radius takes for the input when it is missing (the profile's
/// bound), in the input's unit: σ as `bound / k`.
fn bound_of(input: Input, params: &Parameters) -> f64 {
    match input {
        Input::Airframe => params.airframe_bound_m,
        Input::SigmaH if params.confidence_factor > 0.0 => params.localization_bound_m / params.confidence_factor,
        Input::SigmaH => f64::INFINITY,
        Input::AccuracyBound => params.localization_bound_m,
        Input::Speed => params.max_speed_mps,
        Input::Velocity => f64::INFINITY,
        Input::Interval => params.default_interval_s,
    }
}

/// `value` is a valid value of `input` (finite, ≥ 0; an interval > 0) below `limit`.
fn is_valid_below(input: Input, value: f64, limit: f64) -> bool {
    let valid = value.is_finite() && if input == Input::Interval { value > 0.0 } else { value >= 0.0 };
    valid && value < limit
}

/// The state the radius may use under `policy`, and what was overridden (module docs).
pub fn apply_policy(policy: Policy, judged: &Judged, params: &Parameters) -> (AircraftState, Overrides) {
    let mut state = judged.state;
    let mut overrides = Overrides::default();
    // Rule 1: contradicted claims, the larger value wins.
    for correction in judged.corrections.iter().flatten() {
        let input = correction.input;
        let Some((claimed, source)) = claimed_value(&state, input) else { continue };
        if source == Source::Truth || input == Input::Velocity {
            continue;
        }
        // Only a valid claim below the supported value: an invalid one
        // (NaN, ∞, negative) already resolves to the largest value.
        if is_valid_below(input, claimed, correction.value) {
            set_value(&mut state, input, Some(correction.value), Source::Observed);
            overrides.set(Override {
                input,
                claimed,
                used: Some(correction.value),
                reason: OverrideReason::Contradicted(correction.reason),
            });
        }
    }
    // Rule 2: claims the policy does not trust fall back to the bounds.
    if !policy.trusts(judged.trust) {
        for input in Input::ALL {
            let Some((value, source)) = claimed_value(&state, input) else { continue };
            if source == Source::Truth {
                continue;
            }
            // Keep a value at or above the bound (it only enlarges the radius)
            // and an invalid one (it resolves to the largest value).
            if input != Input::Velocity && !is_valid_below(input, value, bound_of(input, params)) {
                continue;
            }
            let claimed = claimed_value(&judged.state, input).map_or(value, |(v, _)| v);
            set_value(&mut state, input, None, source);
            overrides.set(Override {
                input,
                claimed,
                used: None,
                reason: OverrideReason::NotTrusted(policy, judged.trust),
            });
        }
    }
    (state, overrides)
}

/// A pair radius under a policy, with each aircraft's trust level and overrides.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrustedRadius {
    /// The radius from the inputs the policy let through.
    pub radius: Radius,
    /// The policy.
    pub policy: Policy,
    /// Trust level of `[a, b]`.
    pub trust: [TrustLevel; 2],
    /// Overridden inputs of `[a, b]`.
    pub overrides: [Overrides; 2],
}

/// The radius of the pair under `profile` and `policy` (module docs).
pub fn trusted_pair_radius(
    policy: Policy,
    profile: Profile,
    a: &Judged,
    b: &Judged,
    params: &Parameters,
) -> TrustedRadius {
    let (sa, oa) = apply_policy(policy, a, params);
    let (sb, ob) = apply_policy(policy, b, params);
    TrustedRadius {
        radius: pair_radius(profile, &sa, &sb, params),
        policy,
        trust: [a.trust, b.trust],
        overrides: [oa, ob],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn claimed() -> AircraftState {
        AircraftState::at(0.0, 0.0, Source::Location)
            .with_airframe(0.1, false, Source::Extension)
            .with_sigma_h(0.01, Source::Extension)
            .with_accuracy_bound(10.0, Source::Location)
            .with_speed(5.0, Source::Location)
            .with_velocity(5.0, 0.0, Source::Location)
            .with_interval(0.001, Source::Extension)
    }

    #[test]
    fn conservative_uses_only_authenticated_claims() {
        let params = Parameters::default();
        let far = AircraftState::at(500.0, 0.0, Source::Location);
        let bounds = pair_radius(Profile::Candidate3, &AircraftState::at(0.0, 0.0, Source::Location), &far, &params);
        for level in [TrustLevel::Spoofed, TrustLevel::Suspicious, TrustLevel::Plausible] {
            let r = trusted_pair_radius(
                Policy::Conservative,
                Profile::Candidate3,
                &Judged::new(claimed(), level),
                &Judged::new(far, TrustLevel::Plausible),
                &params,
            );
            assert_eq!(r.radius.radius_m, bounds.radius_m, "{level:?}");
            let names: Vec<_> = r.overrides[0].iter().map(|o| o.input).collect();
            assert_eq!(names, Input::ALL, "every claim overridden");
            assert_eq!(r.overrides[0].get(Input::SigmaH).unwrap().claimed, 0.01);
        }
        let r = trusted_pair_radius(
            Policy::Conservative,
            Profile::Candidate3,
            &Judged::new(claimed(), TrustLevel::Authenticated),
            &Judged::new(far, TrustLevel::Plausible),
            &params,
        );
        assert!(r.overrides[0].is_empty());
        assert!(r.radius.radius_m < bounds.radius_m);
    }

    #[test]
    fn cooperative_uses_plausible_claims_and_corrections() {
        let params = Parameters::default();
        let other = Judged::new(AircraftState::at(100.0, 0.0, Source::Truth), TrustLevel::Plausible);
        let judged = Judged::new(claimed(), TrustLevel::Plausible)
            .with_correction(Correction {
                input: Input::Interval,
                value: 0.5,
                reason: Contradiction::IntervalBelowObserved,
            })
            .with_correction(Correction {
                input: Input::SigmaH,
                value: 10.0 / 3.0,
                reason: Contradiction::SigmaBelowAccuracyClass,
            });
        let (state, overrides) = apply_policy(Policy::Cooperative, &judged, &params);
        assert_eq!(state.interval_s.unwrap().value, 0.5);
        assert_eq!(state.sigma_h_m.unwrap().value, 10.0 / 3.0);
        assert_eq!(state.airframe.unwrap().value.size_m, 0.1, "uncontradicted plausible claim kept");
        let o = overrides.get(Input::Interval).unwrap();
        assert_eq!((o.claimed, o.used), (0.001, Some(0.5)));
        assert_eq!(o.reason.as_str(), "interval_below_observed");
        // Suspicious: every claim back to the bounds, the claimed values reported.
        let suspicious = Judged { trust: TrustLevel::Suspicious, ..judged };
        let r = trusted_pair_radius(Policy::Cooperative, Profile::Candidate2, &suspicious, &other, &params);
        assert_eq!(r.radius.localization_m, 40.0 + 40.0);
        let o = r.overrides[0].get(Input::Interval).unwrap();
        assert_eq!((o.claimed, o.used, o.reason.as_str()), (0.001, None, "not_trusted"));
    }

    #[test]
    fn larger_claims_survive_distrust() {
        let params = Parameters::default();
        let big = AircraftState::at(0.0, 0.0, Source::Location)
            .with_airframe(30.0, false, Source::Extension)
            .with_speed(80.0, Source::Location)
            .with_interval(3.0, Source::Extension);
        let (state, overrides) = apply_policy(Policy::Conservative, &Judged::new(big, TrustLevel::Spoofed), &params);
        assert_eq!(state, big);
        assert!(overrides.is_empty());
        // An invalid claim is kept: the radius takes it as the largest value,
        // more than the bound would give.
        let nan = big.with_speed(f64::NAN, Source::Location).with_airframe(f64::INFINITY, false, Source::Extension);
        let (state, overrides) = apply_policy(Policy::Conservative, &Judged::new(nan, TrustLevel::Plausible), &params);
        assert!(overrides.is_empty());
        let r = pair_radius(Profile::RemoteId, &state, &state, &params);
        assert_eq!(r.sources.mobility, [Source::Invalid; 2]);
        assert_eq!(r.sources.airframe, [Source::Invalid; 2]);
    }

    #[test]
    fn names() {
        for p in Policy::ALL {
            assert_eq!(Policy::from_name(p.as_str()), Some(p));
        }
        assert_eq!(Policy::from_name("trusting"), None);
        assert!(TrustLevel::Spoofed < TrustLevel::Suspicious && TrustLevel::Plausible < TrustLevel::Authenticated);
    }
}
