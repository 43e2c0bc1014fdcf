//! Encounters of straight constant-velocity tracks: closest point of approach
//! and profile violations in closed form, over the common airborne interval.
//!
//! Candidate 3's radius changes along the encounter (`a + Δt·max(0, s(t))`,
//! `s` the line-of-sight closing speed), so "the distance drops below the
//! radius" is tested on the margin `d(t) − r(t)`. With `m` the perpendicular
//! miss distance, `w = |v_i − v_j|`, `k = w·Δt` and `u ≥ 0` the along-track
//! distance before the CPA, `d = √(m² + u²)`, `s = w·u/d` and the margin is
//! `g(u) − a` with `g(u) = d − k·u/d`. `g'(u) = (u³ + m²u − k·m²)/d³`, so `g`
//! falls then rises with its minimum at the one real root of
//! `u³ + m²u − k·m² = 0`:
//! `u* = (2m/√3)·sinh(asinh(3√3·k/(2m))/3)` (Cardano, `p = m² > 0`).
//! Clipping `u*` to the airborne, approaching part gives the minimum of `g`;
//! after the CPA `s ≤ 0` and the margin is `d − a ≥ d_min − a`. Hence the
//! minimum margin is `min(d_min, g_min) − a`.

use super::params::Parameters;
use super::radius::{AircraftTerms, Profile, Radius, combine};
use super::state::AircraftState;

/// A straight track at constant velocity, airborne over `[t_start_s, t_end_s]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Track {
    /// Position `(east, north)` at `t_start_s` (m).
    pub start: [f64; 2],
    /// Velocity `(east, north)` (m/s).
    pub velocity: [f64; 2],
    /// Take-off time (s).
    pub t_start_s: f64,
    /// Landing time (s).
    pub t_end_s: f64,
}

impl Track {
    /// Position at time `t_s` (extrapolated outside the airborne interval).
    #[inline]
    pub fn position_at(&self, t_s: f64) -> [f64; 2] {
        let dt = t_s - self.t_start_s;
        [self.start[0] + self.velocity[0] * dt, self.start[1] + self.velocity[1] * dt]
    }

    fn is_finite(&self) -> bool {
        self.start.iter().chain(&self.velocity).all(|v| v.is_finite())
            && self.t_start_s.is_finite()
            && self.t_end_s.is_finite()
    }
}

/// The closest point of approach over the common airborne interval.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cpa {
    /// Time of the minimum distance (s).
    pub time_s: f64,
    /// Minimum distance (m).
    pub distance_m: f64,
}

/// Result of [`evaluate`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Encounter {
    /// The closest point of approach.
    pub cpa: Cpa,
    /// Minimum over the common interval of `d(t) − r(t)` (m).
    pub min_margin_m: f64,
    /// When the minimum margin occurs (s).
    pub min_margin_time_s: f64,
    /// The radius at that instant (constant except for Candidate 3).
    pub radius: Radius,
    /// `min_margin_m < 0`: the distance dropped below the radius.
    pub violated: bool,
}

/// The common airborne interval `[max start, min end]`, if not empty.
pub fn common_interval(a: &Track, b: &Track) -> Option<(f64, f64)> {
    let t0 = if a.t_start_s > b.t_start_s { a.t_start_s } else { b.t_start_s };
    let t1 = if a.t_end_s < b.t_end_s { a.t_end_s } else { b.t_end_s };
    (t0 <= t1).then_some((t0, t1))
}

/// Relative geometry at the start of the common interval.
struct Relative {
    t0: f64,
    t1: f64,
    len: f64,
    p: [f64; 2],
    v: [f64; 2],
    w2: f64,
}

fn relative(a: &Track, b: &Track) -> Option<Relative> {
    if !a.is_finite() || !b.is_finite() {
        return None;
    }
    let (t0, t1) = common_interval(a, b)?;
    let pa = a.position_at(t0);
    let pb = b.position_at(t0);
    let p = [pb[0] - pa[0], pb[1] - pa[1]];
    let v = [b.velocity[0] - a.velocity[0], b.velocity[1] - a.velocity[1]];
    let w2 = v[0] * v[0] + v[1] * v[1];
    (p.iter().all(|x| x.is_finite()) && w2.is_finite()).then_some(Relative { t0, t1, len: t1 - t0, p, v, w2 })
}

impl Relative {
    /// Unclipped CPA time after `t0` (0 when the relative velocity is zero).
    fn tau(&self) -> f64 {
        if self.w2 > 0.0 { -(self.p[0] * self.v[0] + self.p[1] * self.v[1]) / self.w2 } else { 0.0 }
    }

    fn distance_after(&self, dt: f64) -> f64 {
        let x = self.p[0] + self.v[0] * dt;
        let y = self.p[1] + self.v[1] * dt;
        libm::sqrt(x * x + y * y)
    }

    fn cpa(&self) -> Cpa {
        let tc = self.tau().clamp(0.0, self.len);
        // t0 + (t1 − t0) can round past t1: keep the instant inside the interval.
        Cpa { time_s: (self.t0 + tc).clamp(self.t0, self.t1), distance_m: self.distance_after(tc) }
    }
}

/// Closest point of approach of two tracks over their common airborne
/// interval, in closed form. `None` if the interval is empty or an input is
/// not finite.
pub fn cpa(a: &Track, b: &Track) -> Option<Cpa> {
    relative(a, b).map(|r| r.cpa())
}

/// The minimiser `u*` of `g(u) = √(m²+u²) − k·u/√(m²+u²)` over `u ≥ 0`: the
/// real root of `u³ + m²u − k·m² = 0`.
///
/// With `u = m·s` and `κ = k/m` the root is that of `s³ + s − κ = 0`, by
/// Cardano without cancellation: `A = ∛(κ/2 + √(κ²/4 + 1/27))` and
/// `B = −1/(3A)` give `s = A + B`, computed as `s = κ / (A² + 1/3 + B²)`
/// (`A³ + B³ = κ`, `A·B = −1/3`), a quotient of positive terms — one square
/// root, one cube root and two divisions, where the trigonometric form
/// `2m/√3 · sinh(asinh(3√3·k/(2m))/3)` needs a logarithm and an exponential.
/// Over `κ = 10⁻¹²` to `10¹²` it is within 3.6 ulps of the exact root
/// (the trigonometric form: 7.4); a test holds the two forms together.
pub fn candidate3_root(m: f64, k: f64) -> f64 {
    if m <= 0.0 || k <= 0.0 {
        return 0.0;
    }
    let kappa = k / m;
    if kappa > 1e100 || !kappa.is_finite() {
        // s³ = κ − s: the linear term is below κ's rounding.
        return if kappa.is_finite() { m * libm::cbrt(kappa) } else { libm::cbrt(k * m * m) };
    }
    let a = libm::cbrt(kappa * 0.5 + libm::sqrt(kappa * kappa * 0.25 + 1.0 / 27.0));
    let a2 = a * a;
    m * (kappa / (a2 + 1.0 / 3.0 + 1.0 / (9.0 * a2)))
}

fn g(m: f64, k: f64, u: f64) -> f64 {
    let d = libm::sqrt(m * m + u * u);
    if d > 0.0 { d - k * u / d } else { -k }
}

/// Evaluate `profile` on an encounter: tracks give the geometry, states give
/// the other inputs (airframe, σ, speed, interval and whether the direction
/// is known). Candidate 3 with both directions known uses the tracks'
/// velocities and the closed form above; with either unknown, it is
/// Candidate 2's constant radius. MAC violation is `evaluate(Profile::Mac, …)`.
///
/// `None` if the common interval is empty or an input is not finite.
pub fn evaluate(
    profile: Profile,
    track_a: &Track,
    track_b: &Track,
    state_a: &AircraftState,
    state_b: &AircraftState,
    params: &Parameters,
) -> Option<Encounter> {
    let rel = relative(track_a, track_b)?;
    let cpa = rel.cpa();
    let mut ta = AircraftTerms::resolve(profile, state_a, params);
    let mut tb = AircraftTerms::resolve(profile, state_b, params);
    let directional = ta.velocity.is_some() && tb.velocity.is_some();
    let at = |ta: &mut AircraftTerms, tb: &mut AircraftTerms, t: f64| {
        ta.position = track_a.position_at(t);
        tb.position = track_b.position_at(t);
        if directional {
            ta.velocity = Some(track_a.velocity);
            tb.velocity = Some(track_b.velocity);
        }
        combine(profile, ta, tb)
    };

    let (min_margin_m, time_s, radius) = if directional && rel.w2 > 0.0 {
        let r_cpa = at(&mut ta, &mut tb, cpa.time_s);
        let a = r_cpa.airframe_m + r_cpa.localization_m;
        let w = libm::sqrt(rel.w2);
        let k = w * r_cpa.interval_s;
        let tau = rel.tau();
        // Perpendicular miss distance.
        let m = libm::fabs(rel.p[0] * rel.v[1] - rel.p[1] * rel.v[0]) / w;
        // Airborne, approaching part: u in [max(0, w(τ−L)), wτ].
        let u_hi = w * tau;
        let u_lo = {
            let v = w * (tau - rel.len);
            if v > 0.0 { v } else { 0.0 }
        };
        let mut best = (cpa.distance_m, cpa.time_s);
        if u_hi > 0.0 && u_lo <= u_hi && k > 0.0 {
            let u = candidate3_root(m, k).clamp(u_lo, u_hi);
            let gv = g(m, k, u);
            if gv < best.0 {
                best = (gv, rel.t0 + tau - u / w);
            }
        }
        let t = best.1.clamp(rel.t0, rel.t0 + rel.len);
        (best.0 - a, t, at(&mut ta, &mut tb, t))
    } else {
        // Constant radius (parallel tracks make Candidate 3's closing speed 0).
        let r = at(&mut ta, &mut tb, cpa.time_s);
        (cpa.distance_m - r.radius_m, cpa.time_s, r)
    };
    Some(Encounter { cpa, min_margin_m, min_margin_time_s: time_s, radius, violated: min_margin_m < 0.0 })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::evaluation::state::Source;
    use proptest::prelude::*;

    fn track(x: f64, y: f64, vx: f64, vy: f64, t0: f64, t1: f64) -> Track {
        Track { start: [x, y], velocity: [vx, vy], t_start_s: t0, t_end_s: t1 }
    }

    fn state(d: f64, sigma: f64, v: [f64; 2], dt: f64) -> AircraftState {
        AircraftState::at(0.0, 0.0, Source::Truth)
            .with_airframe(d, false, Source::Truth)
            .with_sigma_h(sigma, Source::Truth)
            .with_speed(libm::sqrt(v[0] * v[0] + v[1] * v[1]), Source::Truth)
            .with_velocity(v[0], v[1], Source::Truth)
            .with_interval(dt, Source::Truth)
    }

    #[test]
    fn cpa_cases() {
        // Crossing at right angles, miss 0 at t = 10.
        let a = track(-100.0, 0.0, 10.0, 0.0, 0.0, 100.0);
        let b = track(0.0, -100.0, 0.0, 10.0, 0.0, 100.0);
        let c = cpa(&a, &b).unwrap();
        assert!((c.time_s - 10.0).abs() < 1e-12 && c.distance_m.abs() < 1e-9);
        // The same but b takes off at t = 20: CPA clipped to t = 20.
        let b = track(0.0, 100.0, 0.0, 10.0, 20.0, 100.0);
        let c = cpa(&a, &b).unwrap();
        assert_eq!(c.time_s, 20.0);
        assert!((c.distance_m - 100.0 * core::f64::consts::SQRT_2).abs() < 1e-9);
        // Disjoint intervals.
        assert!(cpa(&a, &track(0.0, 0.0, 1.0, 0.0, 101.0, 200.0)).is_none());
        // Parallel, same velocity: constant distance.
        let c = cpa(&a, &track(-50.0, 30.0, 10.0, 0.0, 5.0, 50.0)).unwrap();
        assert_eq!((c.time_s, c.distance_m), (5.0, 30.0));
        // Non-finite input.
        assert!(cpa(&a, &track(f64::NAN, 0.0, 0.0, 0.0, 0.0, 1.0)).is_none());
    }

    #[test]
    fn root_solves_cubic() {
        for &(m, k) in &[(1.0, 1.0), (10.0, 0.01), (0.01, 50.0), (300.0, 100.0), (1e-200, 1.0)] {
            let u = candidate3_root(m, k);
            let f = u * u * u + m * m * u - k * m * m;
            let scale = k * m * m + u * u * u;
            assert!(f.abs() <= 1e-12 * scale.max(1e-300), "m={m} k={k} u={u} f={f}");
        }
        assert_eq!(candidate3_root(0.0, 1.0), 0.0);
        assert_eq!(candidate3_root(1.0, 0.0), 0.0);
        assert!(candidate3_root(f64::NAN, 1.0).is_nan());
        assert!(candidate3_root(1.0, f64::NAN).is_nan());
    }

    /// Cardano's form equals the trigonometric form it replaced within a few
    /// ulps over 24 decades of `k/m`, and solves the cubic to rounding.
    #[test]
    fn root_equals_the_trigonometric_form() {
        let trigonometric = |m: f64, k: f64| {
            let x = 3.0 * libm::sqrt(3.0) * k / (2.0 * m);
            2.0 * m / libm::sqrt(3.0) * libm::sinh(libm::asinh(x) / 3.0)
        };
        let mut worst = 0.0f64;
        for e in -1200..=1200 {
            let kappa = 10f64.powf(f64::from(e) / 100.0);
            for m in [1e-3, 0.7, 20.0, 4321.0] {
                let (new, old) = (candidate3_root(m, kappa * m), trigonometric(m, kappa * m));
                worst = worst.max((new - old).abs() / old);
                let s = new / m;
                let residual = s * s * s + s - kappa;
                assert!(
                    residual.abs() <= 8.0 * f64::EPSILON * (kappa + s * s * s + s),
                    "κ={kappa} m={m}: residual {residual}"
                );
            }
        }
        // Against a 200-bit reference (mpmath, same grid): Cardano's form
        // within 3.6 ulps, the trigonometric form within 7.4; so the two
        // differ by less than 11 ulps.
        assert!(worst <= 12.0 * f64::EPSILON, "worst relative difference {worst}");
    }

    #[test]
    fn violations() {
        // Head-on, miss distance 20 m, closing 20 m/s.
        let a = track(-500.0, 0.0, 10.0, 0.0, 0.0, 100.0);
        let b = track(500.0, 20.0, -10.0, 0.0, 0.0, 100.0);
        let sa = state(2.0, 1.0, a.velocity, 1.0);
        let sb = state(2.0, 1.0, b.velocity, 1.0);
        let p = Parameters::default();
        let e = |pr| evaluate(pr, &a, &b, &sa, &sb, &p).unwrap();
        assert!(!e(Profile::Mac).violated);
        assert!((e(Profile::Mac).min_margin_m - 18.0).abs() < 1e-9);
        // Candidate 2: 2 + 6 + 20 = 28 > 20.
        assert!(e(Profile::Candidate2).violated);
        // Candidate 3: a = 8; g_min < 8 with k = 20? u* solves u³+400u−8000=0.
        let c3 = e(Profile::Candidate3);
        let u = candidate3_root(20.0, 20.0);
        let gmin = g(20.0, 20.0, u);
        assert!((c3.min_margin_m - (gmin - 8.0)).abs() < 1e-9);
        assert!(c3.violated == (gmin < 8.0));
        // Candidate 3 without direction: Candidate 2's radius.
        let mut sa2 = sa;
        sa2.velocity = None;
        let c3u = evaluate(Profile::Candidate3, &a, &b, &sa2, &sb, &p).unwrap();
        assert_eq!(c3u.min_margin_m, e(Profile::Candidate2).min_margin_m);
        // Receding from the start: Candidate 3 reduces to d_min − a.
        let a = track(0.0, 0.0, -10.0, 0.0, 0.0, 10.0);
        let b = track(100.0, 0.0, 10.0, 0.0, 0.0, 10.0);
        let r = evaluate(Profile::Candidate3, &a, &b, &sa, &sb, &p).unwrap();
        assert!((r.min_margin_m - (100.0 - 8.0)).abs() < 1e-9);
    }

    /// Margin at time t from the instantaneous pair radius.
    fn margin_at(pr: Profile, a: &Track, b: &Track, sa: &AircraftState, sb: &AircraftState, t: f64) -> f64 {
        let p = Parameters::default();
        let pa = a.position_at(t);
        let pb = b.position_at(t);
        let mut sa = *sa;
        let mut sb = *sb;
        sa.position.value.east_m = pa[0];
        sa.position.value.north_m = pa[1];
        sb.position.value.east_m = pb[0];
        sb.position.value.north_m = pb[1];
        let d = crate::evaluation::distance_m(&sa, &sb);
        d - crate::evaluation::pair_radius(pr, &sa, &sb, &p).radius_m
    }

    /// Dense time stepping with zooming (the margin is unimodal in t).
    fn stepped_min(f: impl Fn(f64) -> f64, t0: f64, t1: f64) -> f64 {
        let (mut lo, mut hi) = (t0, t1);
        let mut best = f64::INFINITY;
        for _ in 0..12 {
            let n = 2000;
            let h = (hi - lo) / n as f64;
            let mut bi = 0;
            for i in 0..=n {
                let m = f(lo + h * i as f64);
                if m < best {
                    best = m;
                    bi = i;
                }
            }
            let c = lo + h * bi as f64;
            (lo, hi) = ((c - h).max(t0), (c + h).min(t1));
            if hi - lo <= 0.0 {
                break;
            }
        }
        best
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(400))]

        #[test]
        fn closed_form_equals_time_stepping(
            p0 in prop::array::uniform4(-1500.0..1500.0f64),
            sp in prop::array::uniform2(1.0..60.0f64),
            th in prop::array::uniform2(0.0..core::f64::consts::TAU),
            ts in prop::array::uniform2(0.0..60.0f64),
            dur in prop::array::uniform2(1.0..200.0f64),
            d in prop::array::uniform2(0.0..7.5f64),
            sig in prop::array::uniform2(0.0..5.0f64),
            dt in prop::array::uniform2(0.01..5.0f64),
            pr in prop::sample::select(Profile::ALL.to_vec()),
        ) {
            let va = [sp[0] * libm::cos(th[0]), sp[0] * libm::sin(th[0])];
            let vb = [sp[1] * libm::cos(th[1]), sp[1] * libm::sin(th[1])];
            let a = track(p0[0], p0[1], va[0], va[1], ts[0], ts[0] + dur[0]);
            let b = track(p0[2], p0[3], vb[0], vb[1], ts[1], ts[1] + dur[1]);
            let sa = state(d[0], sig[0], va, dt[0]);
            let sb = state(d[1], sig[1], vb, dt[1]);
            let e = evaluate(pr, &a, &b, &sa, &sb, &Parameters::default());
            match common_interval(&a, &b) {
                None => prop_assert!(e.is_none()),
                Some((t0, t1)) => {
                    let e = e.unwrap();
                    let stepped = stepped_min(|t| margin_at(pr, &a, &b, &sa, &sb, t), t0, t1);
                    prop_assert!((stepped - e.min_margin_m).abs() <= 1e-3,
                        "{:?}: closed {} stepped {}", pr, e.min_margin_m, stepped);
                    // The closed form is the minimum: stepping cannot go below it.
                    prop_assert!(stepped >= e.min_margin_m - 1e-6);
                    // Its reported instant really has that margin.
                    let at = margin_at(pr, &a, &b, &sa, &sb, e.min_margin_time_s);
                    prop_assert!((at - e.min_margin_m).abs() <= 1e-6, "at {} vs {}", at, e.min_margin_m);
                    let c = e.cpa;
                    let pa = a.position_at(c.time_s);
                    let pb = b.position_at(c.time_s);
                    prop_assert!((libm::hypot(pb[0]-pa[0], pb[1]-pa[1]) - c.distance_m).abs() < 1e-6);
                    prop_assert!(c.time_s >= t0 && c.time_s <= t1);
                }
            }
        }
    }
}
