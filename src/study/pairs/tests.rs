use super::candidate3::{approximate_root, candidate3_lower_bound, candidate3_quickly_violated, depressed_cubic_roots};
use super::pipeline::{SET_COUNTS, SET_POSITIONS, flag_mask};
use super::*;
use crate::evaluation::encounter::{self, Track};
use crate::evaluation::{Source, pair_radius};
use proptest::prelude::*;

/// Pairs placed at exactly the sum of their reaches (in f64), with the
/// largest magnitudes the sweep allows (a day's take-off window, so
/// positions at t = 0 of 10⁶ m and more, speeds from 1 to 100 m/s):
/// the f32 pre-filter keeps every one.
#[test]
fn f32_prefilter_keeps_every_pair_at_the_reach() {
    use crate::study::model::{FleetModel, Takeoff, batch_flights};
    use crate::study::wire::{ErrorModel, exact};
    let mut kept = 0;
    for (seed, window) in [(1, 0.0), (2, 600.0), (3, 86_400.0)] {
        let model = FleetModel { takeoff: Takeoff::Window(window), ..FleetModel::default() };
        let mut flights = Vec::new();
        batch_flights(seed, 2000, 0, &model, &mut flights);
        for (m, f) in flights.iter_mut().enumerate() {
            // Some very fast and very slow aircraft.
            let scale = [1.0, 0.05, 4.0][m % 3];
            f.velocity = [f.velocity[0] * scale, f.velocity[1] * scale];
        }
        let states: Vec<_> = flights.iter().map(|f| exact(f, ErrorModel::Realised, 1.9)).collect();
        let mut fleet = Fleet::default();
        fleet.build(&flights, &states, &[1.0, 0.1], &Parameters::default()).unwrap();
        for m in (0..flights.len()).step_by(2) {
            let (i, j) = (m, m + 1);
            // The exact CPA in f64 (the f64 pre-filter's formula).
            let p = [fleet.x0[j] - fleet.x0[i], fleet.y0[j] - fleet.y0[i]];
            let (vi, vj) = (fleet.exact[i].velocity, fleet.exact[j].velocity);
            let w = [vj[0] - vi[0], vj[1] - vi[1]];
            let t0 = fleet.exact[i].t_start.max(fleet.exact[j].t_start);
            let t1 = fleet.exact[i].t_end.min(fleet.exact[j].t_end);
            if t0 > t1 {
                // Make them share time: j takes off with i.
                fleet.exact[j].t_start = fleet.exact[i].t_start;
                fleet.exact[j].t_end = fleet.exact[i].t_end;
            }
            let (t0, t1) =
                (fleet.exact[i].t_start.max(fleet.exact[j].t_start), fleet.exact[i].t_end.min(fleet.exact[j].t_end));
            let w2 = w[0] * w[0] + w[1] * w[1];
            let t = if w2 > 0.0 { (-(p[0] * w[0] + p[1] * w[1]) / w2).clamp(t0, t1) } else { t0 };
            let q = [p[0] + w[0] * t, p[1] + w[1] * t];
            let d = libm::hypot(q[0], q[1]).max(1e-300);
            // Move j so that the distance at that instant is the reach sum.
            let h = fleet.reach[i] + fleet.reach[j];
            let shift = (h - d) / d;
            fleet.x0[j] += q[0] * shift;
            fleet.y0[j] += q[1] * shift;
        }
        // The f32 columns in the aircraft's own order, so that pair
        // (m, m + 1) is row m's first flag.
        fleet.order = (0..flights.len() as u32).collect();
        fleet.build_f32_columns();
        let mut flags = vec![0u8; flights.len()];
        for m in (0..flights.len()).step_by(2) {
            fleet.prefilter_row(m, &mut flags[m + 1..]);
            assert_eq!(flags[m + 1], 1, "window {window}, pair {m}: rejected at the reach");
            kept += 1;
        }
    }
    assert_eq!(kept, 3000);
}

/// `resolve_every_profile` is `AircraftTerms::resolve` of each of
/// [`PROFILES`], in that order, on the states the sweep produces.
#[test]
fn resolve_every_profile_follows_profiles() {
    use crate::study::model::{FleetModel, Takeoff, batch_flights};
    use crate::study::wire::{ErrorModel, aircraft_state};
    let model = FleetModel { takeoff: Takeoff::Window(600.0), ..FleetModel::default() };
    let mut flights = Vec::new();
    batch_flights(7, 300, 3, &model, &mut flights);
    let params = Parameters::default();
    for error in [ErrorModel::Realised, ErrorModel::Broadcast] {
        for quantise in [true, false] {
            for f in &flights {
                let s = aircraft_state(f, error, 1.9, 0.1, quantise).unwrap();
                let every = resolve_every_profile(&s, &params);
                for (p, profile) in PROFILES.iter().enumerate() {
                    assert_eq!(every[p], AircraftTerms::resolve(*profile, &s, &params), "{profile:?}");
                }
            }
        }
    }
}

/// `flag_mask` and `SET_POSITIONS` give every word of 0/1 bytes' set
/// offsets, in order.
#[test]
fn flag_mask_and_positions_for_every_mask() {
    for m in 0u32..256 {
        let bytes: [u8; 8] = core::array::from_fn(|l| ((m >> l) & 1) as u8);
        let mask = flag_mask(u64::from_le_bytes(bytes));
        assert_eq!(u32::from(mask), m);
        let expected: Vec<u32> = (0..8).filter(|&l| (m >> l) & 1 == 1).collect();
        let positions = SET_POSITIONS[m as usize];
        assert_eq!(&positions[..expected.len()], &expected[..], "mask {m:08b}");
        assert_eq!(usize::from(SET_COUNTS[m as usize]), expected.len());
    }
}

#[test]
fn cubic_roots() {
    for &(p, q) in &[(-3.0, 0.5), (-3.0, -1.0), (-1.0, 5.0), (0.0, 8.0), (-12.0, 16.0), (-0.5, 0.0)] {
        let mut r = [f64::NAN; 3];
        depressed_cubic_roots(p, q, &mut r);
        let mut found = 0;
        for u in r.into_iter().filter(|u| u.is_finite()) {
            let f = u * u * u + p * u - q;
            assert!(f.abs() < 1e-9 * (1.0 + q.abs()), "p={p} q={q} u={u} f={f}");
            found += 1;
        }
        assert!(found >= 1);
    }
}

/// The margin by dense time stepping of the library's instantaneous
/// radius: positions from the true relative track, the closing speed from
/// the decoded velocities.
fn stepped(p: [f64; 2], v: [f64; 2], va: [f64; 2], vb: [f64; 2], len: f64, dt: f64, a: f64) -> f64 {
    let params = Parameters::default();
    let at =
        |t: f64| {
            let q = [p[0] + v[0] * t, p[1] + v[1] * t];
            let sa = AircraftState::at(0.0, 0.0, Source::Truth)
                .with_airframe(a, false, Source::Truth)
                .with_error_bound(0.0, Source::Truth)
                .with_speed(0.0, Source::Truth)
                .with_velocity(va[0], va[1], Source::Truth)
                .with_interval(dt, Source::Truth);
            let sb = AircraftState { position: AircraftState::at(q[0], q[1], Source::Truth).position, ..sa }
                .with_velocity(vb[0], vb[1], Source::Truth);
            let r = pair_radius(Profile::Candidate3, &sa, &sb, &params).radius_m;
            libm::sqrt(q[0] * q[0] + q[1] * q[1]) - r
        };
    let (mut lo, mut hi) = (0.0, len);
    let mut best = f64::INFINITY;
    for _ in 0..10 {
        let n = 2000;
        let h = (hi - lo) / n as f64;
        let mut bi = 0;
        for i in 0..=n {
            let m = at(lo + h * i as f64);
            if m < best {
                best = m;
                bi = i;
            }
        }
        let c = lo + h * bi as f64;
        (lo, hi) = ((c - h).max(0.0), (c + h).min(len));
    }
    best
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// The closed form with decoded velocities (1° and 0.25 m/s off the
    /// truth, or far off) equals dense time stepping of the library's
    /// radius. The margin can have two local minima when Δv̂ ≠ Δv, so the
    /// stepping zooms on the best of a fine grid; the closed form must
    /// never be above it and within 1 mm of it.
    #[test]
    fn closed_form_equals_time_stepping(
        p in prop::array::uniform2(-800.0..800.0f64),
        v in prop::array::uniform2(-60.0..60.0f64),
        err in prop::array::uniform2(-1.0..1.0f64),
        scale in prop_oneof![Just(0.0), Just(0.3), Just(30.0)],
        len in 1.0..200.0f64,
        dt in 0.01..5.0f64,
        a in 0.0..20.0f64,
    ) {
        let va = [3.0, -2.0];
        let vb = [va[0] + v[0] + scale * err[0], va[1] + v[1] + scale * err[1]];
        let vhat = [vb[0] - va[0], vb[1] - va[1]];
        let w2 = v[0] * v[0] + v[1] * v[1];
        let tau = if w2 > 0.0 { -(p[0] * v[0] + p[1] * v[1]) / w2 } else { 0.0 };
        let tc = tau.clamp(0.0, len);
        let d_min = libm::hypot(p[0] + v[0] * tc, p[1] + v[1] * tc);
        // The library's radius: airframe a (half-sum of a and a), no error, no speed.
        let closed = candidate3_min_margin(p, v, vhat, len, dt, a, d_min);
        let step = stepped(p, v, va, vb, len, dt, a);
        prop_assert!(closed <= step + 1e-9, "closed {} stepped {}", closed, step);
        prop_assert!(step - closed <= 1e-3, "closed {} stepped {}", closed, step);
    }

    /// The lower bound is never above the closed form's margin, and the
    /// early-stopping verdict is the margin's sign.
    #[test]
    fn lower_bound_and_early_verdict(
        p in prop::array::uniform2(-800.0..800.0f64),
        v in prop::array::uniform2(-60.0..60.0f64),
        err in prop::array::uniform2(-1.0..1.0f64),
        scale in prop_oneof![Just(0.0), Just(0.3), Just(30.0)],
        still in prop::bool::weighted(0.05),
        len in 1.0..200.0f64,
        dt in 0.01..5.0f64,
        a in 0.0..20.0f64,
    ) {
        let v = if still { [0.0, 0.0] } else { v };
        let vhat = [v[0] + scale * err[0], v[1] + scale * err[1]];
        let w2 = v[0] * v[0] + v[1] * v[1];
        let tau = if w2 > 0.0 { -(p[0] * v[0] + p[1] * v[1]) / w2 } else { 0.0 };
        let tc = tau.clamp(0.0, len);
        let d_min = libm::hypot(p[0] + v[0] * tc, p[1] + v[1] * tc);
        let margin = candidate3_min_margin(p, v, vhat, len, dt, a, d_min);
        prop_assert_eq!(candidate3_violated(p, v, vhat, len, dt, a, d_min), margin < 0.0);
        let w = w2.sqrt();
        let line_miss = if w > 0.0 { (p[0] * v[1] - p[1] * v[0]).abs() / w } else { d_min };
        let delta = libm::hypot(vhat[0] - v[0], vhat[1] - v[1]);
        let bound = candidate3_lower_bound(line_miss, w, delta, dt, a, d_min);
        prop_assert!(bound <= margin + 1e-9 * (1.0 + margin.abs()), "bound {} margin {}", bound, margin);
    }

    /// The quick test never claims a violation the closed form does not
    /// find; and the approximate root solves the cubic closely.
    #[test]
    fn quick_violation_implies_the_closed_form(
        p in prop::array::uniform2(-800.0..800.0f64),
        v in prop::array::uniform2(-60.0..60.0f64),
        err in prop::array::uniform2(-1.0..1.0f64),
        scale in prop_oneof![Just(0.0), Just(0.3), Just(30.0)],
        len in 1.0..200.0f64,
        dt in 0.01..5.0f64,
        a in 0.0..20.0f64,
    ) {
        let vhat = [v[0] + scale * err[0], v[1] + scale * err[1]];
        let w2 = v[0] * v[0] + v[1] * v[1];
        let w = w2.sqrt();
        let tau = if w2 > 0.0 { -(p[0] * v[0] + p[1] * v[1]) / w2 } else { 0.0 };
        let tc = tau.clamp(0.0, len);
        let d_min = libm::hypot(p[0] + v[0] * tc, p[1] + v[1] * tc);
        let m = if w > 0.0 { (p[0] * v[1] - p[1] * v[0]).abs() / w } else { d_min };
        if candidate3_quickly_violated(p, v, vhat, len, dt, a, [w, m, tau], 1e-6) {
            prop_assert!(candidate3_min_margin(p, v, vhat, len, dt, a, d_min) < 0.0);
        }
        let kappa = if m > 0.0 { dt * w / m } else { 0.0 };
        let s = approximate_root(kappa);
        prop_assert!((s * s * s + s - kappa).abs() <= 1e-6 * (1.0 + kappa), "κ {} s {}", kappa, s);
    }

    /// Without quantisation (Δv̂ = Δv) the closed form is the library's
    /// `encounter::evaluate` margin.
    #[test]
    fn equals_the_library_encounter(
        s in prop::array::uniform4(0.0..3000.0f64),
        vel in prop::array::uniform4(-50.0..50.0f64),
        ts in prop::array::uniform2(0.0..50.0f64),
        dur in prop::array::uniform2(1.0..200.0f64),
        dt in 0.01..2.0f64,
        af in prop::array::uniform2(0.0..7.5f64),
    ) {
        let ta = Track { start: [s[0], s[1]], velocity: [vel[0], vel[1]], t_start_s: ts[0], t_end_s: ts[0] + dur[0] };
        let tb = Track { start: [s[2], s[3]], velocity: [vel[2], vel[3]], t_start_s: ts[1], t_end_s: ts[1] + dur[1] };
        let st = |t: &Track, d: f64| AircraftState::at(0.0, 0.0, Source::Truth)
            .with_airframe(d, false, Source::Truth)
            .with_error_bound(1.0, Source::Truth)
            .with_speed(libm::hypot(t.velocity[0], t.velocity[1]), Source::Truth)
            .with_velocity(t.velocity[0], t.velocity[1], Source::Truth)
            .with_interval(dt, Source::Truth);
        let (sa, sb) = (st(&ta, af[0]), st(&tb, af[1]));
        let params = Parameters::default();
        let Some(lib) = encounter::evaluate(Profile::Candidate3, &ta, &tb, &sa, &sb, &params) else {
            return Ok(());
        };
        let (t0, t1) = encounter::common_interval(&ta, &tb).unwrap();
        let pa = ta.position_at(t0);
        let pb = tb.position_at(t0);
        let p = [pb[0] - pa[0], pb[1] - pa[1]];
        let v = [tb.velocity[0] - ta.velocity[0], tb.velocity[1] - ta.velocity[1]];
        let a = (af[0] + af[1]) * 0.5 + 2.0;
        let ours = candidate3_min_margin(p, v, v, t1 - t0, dt, a, lib.cpa.distance_m);
        prop_assert!((ours - lib.min_margin_m).abs() < 1e-7, "ours {} library {}", ours, lib.min_margin_m);
    }
}
