//! The trajectory model of the paper's flight study (NOTES.md §2, §4), and
//! its seeded, splittable random streams.
//!
//! One batch is `N = round(10·λ)` aircraft in a square of side √10 km. Each
//! aircraft, in this order of draws from its batch's stream: start point and
//! end point uniform in the square, speed category uniform over the four of
//! the paper's table, speed `N(V_c, σ_v²)` with `σ_v = (V_max − V_c)/3`
//! redrawn while below 1 m/s, airframe `d ~ U[0, 7.5]` m, localization draw
//! `X ~ N(0, σ²)` with `σ = 5.7/3` m, take-off time (0, or uniform in the
//! window). It flies the straight line from start to end at constant speed.

use rand_core::{Rng, SeedableRng};
use rand_distr::{Distribution, StandardNormal, StandardUniform};
use rand_xoshiro::Xoshiro256PlusPlus;

use crate::evaluation::distributions::SpeedCategory;

/// Area of the square (km²): the paper's 10 km².
pub const AREA_KM2: f64 = 10.0;
/// Side of the square (m): √10 km.
pub const SQUARE_SIDE_M: f64 = 3_162.277_660_168_379_5;
/// Speeds below this are redrawn (m/s), NOTES §2.7.
pub const MIN_SPEED_MPS: f64 = 1.0;
/// Largest airframe dimension (m): `d ~ U[0, 7.5]`, NOTES §2.3.
pub const AIRFRAME_MAX_M: f64 = 7.5;
/// The paper's GPS 3σ for the Candidates (m): Normal Operations at Zero AOD.
pub const GPS_THREE_SIGMA_M: f64 = 5.7;

/// When the aircraft of a batch take off.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Takeoff {
    /// All at t = 0 (NOTES §2.8: only then is N = λS a density).
    Sync,
    /// Uniform in `[0, window_s]`.
    Window(f64),
}

/// One simulated flight: the truth.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Flight {
    /// Start point `(east, north)` (m), inside the square.
    pub start: [f64; 2],
    /// End point (m).
    pub end: [f64; 2],
    /// Speed category index 0..=3 (the paper's categories 1–4).
    pub category: u8,
    /// Ground speed (m/s), at least 1.
    pub speed_mps: f64,
    /// Velocity `(east, north)` (m/s): `speed · (end − start)/|end − start|` (0 if they coincide).
    pub velocity: [f64; 2],
    /// Largest airframe dimension `d` (m).
    pub airframe_m: f64,
    /// The localization draw `X ~ N(0, σ²)` (m); the realised error is `|X|`.
    pub error_draw_m: f64,
    /// Take-off time (s).
    pub takeoff_s: f64,
    /// Flight time `|end − start| / speed` (s).
    pub duration_s: f64,
}

impl Flight {
    /// Landing time (s).
    pub fn landing_s(&self) -> f64 {
        self.takeoff_s + self.duration_s
    }

    /// The flight as the evaluator's straight track.
    pub fn track(&self) -> crate::evaluation::encounter::Track {
        crate::evaluation::encounter::Track {
            start: self.start,
            velocity: self.velocity,
            t_start_s: self.takeoff_s,
            t_end_s: self.landing_s(),
        }
    }
}

/// What the fleet generator needs to know.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FleetModel {
    /// Take-off rule.
    pub takeoff: Takeoff,
    /// σ of the localization draw (m).
    pub sigma_m: f64,
}

impl Default for FleetModel {
    fn default() -> Self {
        Self { takeoff: Takeoff::Sync, sigma_m: GPS_THREE_SIGMA_M / 3.0 }
    }
}

/// SplitMix64's output function: a bijective mixer of 64 bits.
const fn mix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// Which stream of a batch.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u64)]
pub enum Stream {
    /// The flights.
    Flights = 1,
    /// The instants at which radii are sampled for the figures.
    RadiusSamples = 2,
}

/// The random stream of one batch: xoshiro256++ seeded (through SplitMix64)
/// from the run's seed, the batch size and the batch index. Batches are
/// independent of each other, so any split over threads or shards draws
/// the same numbers.
pub fn batch_rng(seed: u64, aircraft_per_batch: usize, batch: u64, stream: Stream) -> Xoshiro256PlusPlus {
    let key = mix64(mix64(mix64(mix64(seed) ^ aircraft_per_batch as u64) ^ batch) ^ stream as u64);
    Xoshiro256PlusPlus::seed_from_u64(key)
}

/// Uniform in `[0, 1)` with 53 random bits.
#[inline]
pub fn uniform<R: Rng + ?Sized>(rng: &mut R) -> f64 {
    StandardUniform.sample(rng)
}

/// Standard normal (ziggurat).
#[inline]
pub fn normal<R: Rng + ?Sized>(rng: &mut R) -> f64 {
    StandardNormal.sample(rng)
}

/// A speed of `category`: `N(V_c, σ_v²)`, redrawn while below 1 m/s.
#[inline]
pub fn speed<R: Rng + ?Sized>(rng: &mut R, category: &SpeedCategory) -> f64 {
    let sigma = category.sigma_mps();
    loop {
        let v = category.cruise_mps + sigma * normal(rng);
        if v >= MIN_SPEED_MPS {
            return v;
        }
    }
}

/// One flight, drawn in the order of the module documentation.
pub fn flight<R: Rng + ?Sized>(rng: &mut R, model: &FleetModel) -> Flight {
    let start = [uniform(rng) * SQUARE_SIDE_M, uniform(rng) * SQUARE_SIDE_M];
    let end = [uniform(rng) * SQUARE_SIDE_M, uniform(rng) * SQUARE_SIDE_M];
    let category = (rng.next_u64() >> 62) as u8;
    let speed_mps = speed(rng, &SpeedCategory::PAPER[category as usize]);
    let airframe_m = uniform(rng) * AIRFRAME_MAX_M;
    let error_draw_m = model.sigma_m * normal(rng);
    let takeoff_s = match model.takeoff {
        Takeoff::Sync => 0.0,
        Takeoff::Window(w) => uniform(rng) * w,
    };
    let (dx, dy) = (end[0] - start[0], end[1] - start[1]);
    let length = libm::sqrt(dx * dx + dy * dy);
    let (velocity, duration_s) = if length > 0.0 {
        ([speed_mps * dx / length, speed_mps * dy / length], length / speed_mps)
    } else {
        ([0.0, 0.0], 0.0)
    };
    Flight { start, end, category, speed_mps, velocity, airframe_m, error_draw_m, takeoff_s, duration_s }
}

/// The `n` flights of batch `batch`, into `out` (cleared first).
pub fn batch_flights(seed: u64, n: usize, batch: u64, model: &FleetModel, out: &mut Vec<Flight>) {
    out.clear();
    let mut rng = batch_rng(seed, n, batch, Stream::Flights);
    out.extend((0..n).map(|_| flight(&mut rng, model)));
}

/// A flight time in whole nanoseconds (rounded to nearest): flight hours are
/// summed as integers so that any split of the sum gives the same total.
pub fn duration_ns(duration_s: f64) -> u64 {
    let ns = libm::round(duration_s * 1e9);
    if ns >= 0.0 && ns < u64::MAX as f64 { ns as u64 } else { 0 }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::evaluation::distributions::{AirframeHalfSum, HalfNormalSum, MobilityMixture};

    fn many(n: usize, model: &FleetModel) -> Vec<Flight> {
        let mut rng = batch_rng(7, n, 0, Stream::Flights);
        (0..n).map(|_| flight(&mut rng, model)).collect()
    }

    #[test]
    fn streams_are_reproducible_and_distinct() {
        let m = FleetModel::default();
        let (mut a, mut b, mut c) = (Vec::new(), Vec::new(), Vec::new());
        batch_flights(1, 10, 3, &m, &mut a);
        batch_flights(1, 10, 3, &m, &mut b);
        batch_flights(1, 10, 4, &m, &mut c);
        assert_eq!(a, b);
        assert_ne!(a, c);
        let mut d = Vec::new();
        batch_flights(2, 10, 3, &m, &mut d);
        assert_ne!(a, d);
    }

    /// NOTES §3 by Monte Carlo (4·10⁵ aircraft, 2·10⁵ pairs): the tolerances
    /// are about four standard errors.
    #[test]
    fn samplers_reproduce_the_papers_numbers() {
        let m = FleetModel::default();
        let f = many(400_000, &m);
        let pairs = f.chunks_exact(2);
        let n = pairs.len() as f64;
        let (mut eps, mut mac, mut mob, mut mob2) = (0.0, 0.0, 0.0, 0.0);
        let mut eps_sorted = Vec::with_capacity(pairs.len());
        for p in pairs {
            let e = p[0].error_draw_m.abs() + p[1].error_draw_m.abs();
            eps += e;
            eps_sorted.push(e);
            mac += (p[0].airframe_m + p[1].airframe_m) / 2.0;
            let v = p[0].speed_mps + p[1].speed_mps;
            mob += v;
            mob2 += v * v;
        }
        let (eps, mac, mob) = (eps / n, mac / n, mob / n);
        let mob_std = libm::sqrt(mob2 / n - mob * mob);
        // mean ε_i + ε_j = 2σ√(2/π) = 3.0320 m (σ_mean ≈ 0.003 m).
        assert!((eps - 3.0320).abs() < 0.012, "{eps}");
        assert!((eps - HalfNormalSum::from_three_sigma(5.7).unwrap().mean()).abs() < 0.012);
        eps_sorted.sort_by(f64::total_cmp);
        let q999 = eps_sorted[(0.999 * n) as usize];
        assert!((q999 - 9.3526).abs() < 0.15, "{q999}");
        assert!((mac - 3.75).abs() < 0.02, "{mac}");
        assert!((mac - AirframeHalfSum::PAPER.mean()).abs() < 0.02);
        // Mobility per second: mean 34.67, std 12.93 with the 1 m/s redraw.
        let (m_mean, m_std) = MobilityMixture { interval_s: 1.0 }.truncated_moments(MIN_SPEED_MPS);
        assert!((mob - 34.67).abs() < 0.15 && (mob - m_mean).abs() < 0.15, "{mob}");
        assert!((mob_std - 12.93).abs() < 0.1 && (mob_std - m_std).abs() < 0.1, "{mob_std}");
        // Mean chord 1648.8 m; every speed ≥ 1 m/s; categories uniform.
        let chord = f.iter().map(|x| x.duration_s * x.speed_mps).sum::<f64>() / f.len() as f64;
        assert!((chord - 1648.8).abs() < 5.0, "{chord}");
        assert!(f.iter().all(|x| x.speed_mps >= 1.0 && (0.0..7.5).contains(&x.airframe_m)));
        for c in 0..4u8 {
            let share = f.iter().filter(|x| x.category == c).count() as f64 / f.len() as f64;
            assert!((share - 0.25).abs() < 0.005, "category {c}: {share}");
        }
        // The velocity has the speed and points from start to end.
        let x = &f[0];
        let end = [x.start[0] + x.velocity[0] * x.duration_s, x.start[1] + x.velocity[1] * x.duration_s];
        assert!((end[0] - x.end[0]).abs() < 1e-9 && (end[1] - x.end[1]).abs() < 1e-9);
    }

    #[test]
    fn takeoff_window() {
        let m = FleetModel { takeoff: Takeoff::Window(600.0), ..FleetModel::default() };
        let f = many(20_000, &m);
        assert!(f.iter().all(|x| (0.0..600.0).contains(&x.takeoff_s)));
        let mean = f.iter().map(|x| x.takeoff_s).sum::<f64>() / f.len() as f64;
        assert!((mean - 300.0).abs() < 6.0, "{mean}");
        assert!(many(100, &FleetModel::default()).iter().all(|x| x.takeoff_s == 0.0));
    }

    #[test]
    fn nanoseconds() {
        assert_eq!(duration_ns(1.5), 1_500_000_000);
        assert_eq!(duration_ns(0.0), 0);
        assert_eq!(duration_ns(f64::NAN), 0);
    }
}
