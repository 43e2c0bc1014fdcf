//! Evaluator parameters: the bounds that replace a missing input.

/// Largest airframe dimension assumed when none is known (m): the largest
/// wingspan in the database the paper follows (its `d_AF,max`).
pub const AIRFRAME_BOUND_M: f64 = 7.5;
/// Localization error bound per aircraft (m): the BUBBLES GNSS bound.
pub const LOCALIZATION_BOUND_M: f64 = 40.0;
/// Confidence factor applied to a broadcast 1-σ horizontal error (the paper's 3σ).
pub const CONFIDENCE_FACTOR: f64 = 3.0;
/// Interval assumed when none is known (s): the standard's 1 Hz Location rate.
pub const DEFAULT_INTERVAL_S: f64 = 1.0;
/// Speed assumed when none is known (m/s): `V_max` of the paper's Category 4.
pub const MAX_SPEED_MPS: f64 = 51.5;

/// Largest magnitude any input is taken at (m, m/s or s). A finite input
/// above it is saturated to it (never lowered below a physical value), which
/// keeps every sum and product of the radius finite.
pub const INPUT_SATURATION: f64 = 1.0e100;

/// The bounds the evaluator substitutes for missing or invalid inputs, and the
/// confidence factor of the Candidate profiles.
///
/// `Default` gives the paper's values. The fields are trusted configuration:
/// [`Parameters::is_valid`] says whether they are finite and in range; the
/// radius functions use them as they are.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Parameters {
    /// Largest airframe dimension assumed for an aircraft (m). Default 7.5.
    pub airframe_bound_m: f64,
    /// Localization error bound per aircraft (m). Default 40.
    pub localization_bound_m: f64,
    /// `k`: the localization term of Candidates 1–3 is `k·σ_h` per aircraft. Default 3.
    pub confidence_factor: f64,
    /// Interval used when an aircraft's is missing or invalid (s). Default 1.
    pub default_interval_s: f64,
    /// Speed used when an aircraft's is missing or invalid (m/s). Default 51.5.
    pub max_speed_mps: f64,
}

impl Default for Parameters {
    fn default() -> Self {
        Self {
            airframe_bound_m: AIRFRAME_BOUND_M,
            localization_bound_m: LOCALIZATION_BOUND_M,
            confidence_factor: CONFIDENCE_FACTOR,
            default_interval_s: DEFAULT_INTERVAL_S,
            max_speed_mps: MAX_SPEED_MPS,
        }
    }
}

impl Parameters {
    /// True when every field is finite, non-negative and at most
    /// [`INPUT_SATURATION`], and the default interval is positive. Only then
    /// is every radius guaranteed finite.
    pub fn is_valid(&self) -> bool {
        let ok = |v: f64| v.is_finite() && (0.0..=INPUT_SATURATION).contains(&v);
        ok(self.airframe_bound_m)
            && ok(self.localization_bound_m)
            && ok(self.confidence_factor)
            && ok(self.default_interval_s)
            && self.default_interval_s > 0.0
            && ok(self.max_speed_mps)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_the_papers() {
        let p = Parameters::default();
        assert_eq!(p.airframe_bound_m, 7.5);
        assert_eq!(p.localization_bound_m, 40.0);
        assert_eq!(p.confidence_factor, 3.0);
        assert_eq!(p.default_interval_s, 1.0);
        assert_eq!(p.max_speed_mps, 51.5);
        assert!(p.is_valid());
        // The paper's pre-filter: d_AF,max + 2(ε_max + V_max·Δt) = 190.5 m at Δt = 1 s.
        let pre = p.airframe_bound_m + 2.0 * (p.localization_bound_m + p.max_speed_mps * p.default_interval_s);
        assert_eq!(pre, 190.5);
    }

    #[test]
    fn invalid_parameters_are_reported() {
        let d = Parameters::default();
        assert!(!Parameters { confidence_factor: f64::NAN, ..d }.is_valid());
        assert!(!Parameters { default_interval_s: 0.0, ..d }.is_valid());
        assert!(!Parameters { max_speed_mps: -1.0, ..d }.is_valid());
        assert!(!Parameters { localization_bound_m: f64::INFINITY, ..d }.is_valid());
    }
}
