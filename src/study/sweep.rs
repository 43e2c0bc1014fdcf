//! The sweep: densities × batches, in parallel, with exact counts.
//!
//! Every accumulated quantity is an integer — events per density × Δt ×
//! profile (`u64`), flight time in nanoseconds (`u128`, each flight rounded
//! once) — so sums are associative: any split over threads, shards or
//! machines gives the same totals bit for bit. Each batch draws from its own
//! stream ([`batch_rng`]), so the split does not
//! change what is drawn either.

use rayon::prelude::*;

use super::model::{AREA_KM2, FleetModel, Flight, Stream, Takeoff, batch_flights, batch_rng, duration_ns, uniform};
use super::pairs::{Fleet, MAX_INTERVALS, PROFILES, verdict_bit};
use super::stats::poisson_ci95;
use super::wire::{ErrorModel, WireError, aircraft_state, wire_interval_s};
use crate::evaluation::{AircraftState, Parameters, Profile, Source, pair_radius};

/// Largest number of aircraft in one batch (λ = 10 000 per km²): bounds the
/// memory of a batch (its pairs are evaluated row by row).
pub const MAX_AIRCRAFT_PER_BATCH: usize = 100_000;
/// Largest number of trajectories per density.
pub const MAX_TRAJECTORIES: u64 = 1_000_000_000_000;
/// Largest take-off window (s): one day.
pub const MAX_WINDOW_S: f64 = 86_400.0;
/// Nanoseconds per hour.
const NS_PER_HOUR: f64 = 3.6e12;

/// A study to run.
#[derive(Debug, Clone, PartialEq)]
pub struct StudyConfig {
    /// Densities λ (aircraft per km²); a batch has `round(10·λ)` aircraft.
    pub densities_per_km2: Vec<f64>,
    /// Trajectories per density (rounded up to whole batches).
    pub trajectories: u64,
    /// Broadcast intervals Δt (s), at most [`MAX_INTERVALS`].
    pub intervals_s: Vec<f64>,
    /// Error reading.
    pub error: ErrorModel,
    /// Take-off rule.
    pub takeoff: Takeoff,
    /// Seed of every stream.
    pub seed: u64,
    /// Send every aircraft's inputs over the wire (default), or use the exact values.
    pub quantise: bool,
    /// σ of the localization error (m): the paper's 5.7/3.
    pub sigma_m: f64,
}

impl Default for StudyConfig {
    /// The built-in run of `ridx simulate`.
    fn default() -> Self {
        Self {
            densities_per_km2: vec![1.0, 5.0, 10.0, 20.0, 50.0, 100.0],
            trajectories: 1_000_000,
            intervals_s: vec![1.0, 0.1, 0.02],
            error: ErrorModel::Realised,
            takeoff: Takeoff::Sync,
            seed: 1,
            quantise: true,
            sigma_m: super::model::GPS_THREE_SIGMA_M / 3.0,
        }
    }
}

impl StudyConfig {
    /// The paper's scale: 10⁷ trajectories at each density.
    pub fn paper() -> Self {
        Self { trajectories: 10_000_000, ..Self::default() }
    }
}

/// A configuration the study refuses: the field, the value and what is allowed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StudyError {
    /// A value outside its range.
    #[error("{field} = {value}: allowed {allowed}")]
    OutOfRange {
        /// The option.
        field: &'static str,
        /// The value given.
        value: String,
        /// The allowed range.
        allowed: &'static str,
    },
    /// A broadcast the codec refused (not expected within the model).
    #[error("batch {batch}, aircraft {aircraft}: {error}")]
    Wire {
        /// Batch index.
        batch: u64,
        /// Aircraft index in the batch.
        aircraft: usize,
        /// The codec's error.
        error: WireError,
    },
    /// Shards that do not make up one run.
    #[error("cannot merge: {0}")]
    Merge(String),
}

fn out_of_range(field: &'static str, value: impl ToString, allowed: &'static str) -> StudyError {
    StudyError::OutOfRange { field, value: value.to_string(), allowed }
}

/// One density's plan.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DensityPlan {
    /// λ (per km²).
    pub density_per_km2: f64,
    /// Aircraft per batch, `round(10·λ)`.
    pub aircraft_per_batch: usize,
    /// Batches, `⌈trajectories / aircraft_per_batch⌉`.
    pub batches: u64,
}

/// A slice of the sweep: shard `index` of `count` runs, for every density,
/// the batches `[B·index/count, B·(index+1)/count)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// 0-based.
    pub index: u32,
    /// At least 1.
    pub count: u32,
}

impl Shard {
    /// The whole sweep.
    pub const WHOLE: Shard = Shard { index: 0, count: 1 };

    /// Checked: `index < count`, `count ≥ 1`.
    pub fn new(index: u32, count: u32) -> Result<Self, StudyError> {
        if count == 0 || index >= count {
            return Err(out_of_range("shard", format!("{index}/{count}"), "I/N with 0 <= I < N"));
        }
        Ok(Self { index, count })
    }

    /// This shard's batch range out of `batches`.
    pub fn range(&self, batches: u64) -> (u64, u64) {
        let cut = |i: u32| (u128::from(batches) * u128::from(i) / u128::from(self.count)) as u64;
        (cut(self.index), cut(self.index + 1))
    }
}

impl StudyConfig {
    /// Checks every value and returns the plan per density.
    pub fn plan(&self) -> Result<Vec<DensityPlan>, StudyError> {
        if self.densities_per_km2.is_empty() {
            return Err(out_of_range("densities", "(none)", "at least one density"));
        }
        if self.intervals_s.is_empty() || self.intervals_s.len() > MAX_INTERVALS {
            return Err(out_of_range("intervals", self.intervals_s.len(), "1 to 10 intervals"));
        }
        for &dt in &self.intervals_s {
            if wire_interval_s(dt).is_err() {
                return Err(out_of_range("intervals", dt, "0.000125 to 8.19175 s (the extension's 125 µs codes)"));
            }
        }
        if !(self.sigma_m.is_finite() && (0.0..=20.0).contains(&self.sigma_m)) {
            return Err(out_of_range("sigma_m", self.sigma_m, "0 to 20 m"));
        }
        if let Takeoff::Window(w) = self.takeoff
            && !(w.is_finite() && (0.0..=MAX_WINDOW_S).contains(&w))
        {
            return Err(out_of_range("takeoff", w, "window:SECONDS with 0 <= SECONDS <= 86400"));
        }
        if self.trajectories == 0 || self.trajectories > MAX_TRAJECTORIES {
            return Err(out_of_range("trajectories", self.trajectories, "1 to 10^12"));
        }
        self.densities_per_km2
            .iter()
            .map(|&d| {
                let n = libm::round(d * AREA_KM2);
                if !(n >= 2.0 && n <= MAX_AIRCRAFT_PER_BATCH as f64) {
                    return Err(out_of_range("densities", d, "0.15 to 10000 per km² (2 to 100000 aircraft per batch)"));
                }
                let n = n as usize;
                Ok(DensityPlan {
                    density_per_km2: d,
                    aircraft_per_batch: n,
                    batches: self.trajectories.div_ceil(n as u64),
                })
            })
            .collect()
    }

    fn fleet_model(&self) -> FleetModel {
        FleetModel { takeoff: self.takeoff, sigma_m: self.sigma_m }
    }

    fn decoded_intervals(&self) -> Vec<f64> {
        self.intervals_s.iter().map(|&dt| wire_interval_s(dt).unwrap_or(dt)).collect()
    }
}

/// Counts of one density.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DensityCounts {
    /// Batches counted, `[start, end)`.
    pub batches: (u64, u64),
    /// Flights counted.
    pub flights: u64,
    /// Total flight time (ns).
    pub flight_ns: u128,
    /// Events per interval, per profile (order of [`PROFILES`]).
    pub events: Vec<[u64; 6]>,
}

impl DensityCounts {
    fn zero(intervals: usize, batches: (u64, u64)) -> Self {
        Self { batches, flights: 0, flight_ns: 0, events: vec![[0; 6]; intervals] }
    }

    fn add(&mut self, other: &Self) {
        self.flights += other.flights;
        self.flight_ns += other.flight_ns;
        for (a, b) in self.events.iter_mut().zip(&other.events) {
            for (x, y) in a.iter_mut().zip(b) {
                *x += y;
            }
        }
    }
}

/// The counts of a run or a shard: one entry per density of the config.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Counts {
    /// Per density, in the config's order.
    pub densities: Vec<DensityCounts>,
}

impl Counts {
    /// Combines shards of one run into the whole run's counts: per density
    /// the batch ranges must tile `[0, batches)` exactly. Sums are integers,
    /// so the result equals the unsharded run bit for bit.
    pub fn merge(plan: &[DensityPlan], shards: &[Counts]) -> Result<Counts, StudyError> {
        let mut out = Vec::with_capacity(plan.len());
        for (d, p) in plan.iter().enumerate() {
            let mut parts: Vec<&DensityCounts> = Vec::with_capacity(shards.len());
            for s in shards {
                let c = s.densities.get(d).ok_or_else(|| StudyError::Merge("a shard lacks a density".into()))?;
                if c.batches.0 < c.batches.1 {
                    parts.push(c);
                }
            }
            parts.sort_by_key(|c| c.batches);
            let intervals = shards.first().map_or(0, |s| s.densities[d].events.len());
            let mut total = DensityCounts::zero(intervals, (0, p.batches));
            let mut next = 0;
            for c in parts {
                if c.batches.0 != next || c.events.len() != intervals {
                    return Err(StudyError::Merge(format!(
                        "density {}: batches {}..{} do not follow {next}",
                        p.density_per_km2, c.batches.0, c.batches.1
                    )));
                }
                next = c.batches.1;
                total.add(c);
            }
            if next != p.batches {
                return Err(StudyError::Merge(format!(
                    "density {}: batches {next}..{} missing",
                    p.density_per_km2, p.batches
                )));
            }
            out.push(total);
        }
        Ok(Counts { densities: out })
    }
}

/// Per-thread buffers of one batch.
#[derive(Default)]
struct Scratch {
    flights: Vec<Flight>,
    states: Vec<AircraftState>,
    fleet: Fleet,
}

/// The flights and decoded states of one batch, into `scratch`.
fn prepare(config: &StudyConfig, n: usize, batch: u64, scratch: &mut Scratch) -> Result<(), StudyError> {
    let model = config.fleet_model();
    batch_flights(config.seed, n, batch, &model, &mut scratch.flights);
    scratch.states.clear();
    let dt0 = config.intervals_s[0];
    for (i, f) in scratch.flights.iter().enumerate() {
        let s = aircraft_state(f, config.error, config.sigma_m, dt0, config.quantise)
            .map_err(|error| StudyError::Wire { batch, aircraft: i, error })?;
        scratch.states.push(s);
    }
    Ok(())
}

/// Which pair enumeration a batch uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Pairs {
    /// The pre-filtered pipeline.
    Prefiltered,
    /// Every pair evaluated (the reference).
    Exhaustive,
}

/// Counts of one batch.
pub fn batch_counts(
    config: &StudyConfig,
    plan: &DensityPlan,
    batch: u64,
    pairs: Pairs,
) -> Result<DensityCounts, StudyError> {
    let mut scratch = Scratch::default();
    let intervals = config.decoded_intervals();
    batch_counts_in(config, plan, batch, pairs, &intervals, &mut scratch)
}

fn batch_counts_in(
    config: &StudyConfig,
    plan: &DensityPlan,
    batch: u64,
    pairs: Pairs,
    intervals: &[f64],
    scratch: &mut Scratch,
) -> Result<DensityCounts, StudyError> {
    prepare(config, plan.aircraft_per_batch, batch, scratch)?;
    scratch.fleet.build(&scratch.flights, &scratch.states, intervals, &Parameters::default())?;
    let mut counts = DensityCounts::zero(intervals.len(), (batch, batch + 1));
    counts.flights = scratch.flights.len() as u64;
    counts.flight_ns = scratch.flights.iter().map(|f| u128::from(duration_ns(f.duration_s))).sum();
    // One counter per verdict bit; each set bit of a pair adds one.
    let mut flat = [0u64; 64];
    match pairs {
        Pairs::Prefiltered => scratch.fleet.count_events(&mut flat),
        Pairs::Exhaustive => scratch.fleet.for_each_event_exhaustive(|_, _, mut v| {
            while v != 0 {
                flat[v.trailing_zeros() as usize] += 1;
                v &= v - 1;
            }
        }),
    }
    for (k, row) in counts.events.iter_mut().enumerate() {
        for (p, e) in row.iter_mut().enumerate() {
            *e = flat[verdict_bit(k, p).trailing_zeros() as usize];
        }
    }
    Ok(counts)
}

/// Runs `shard` of the sweep on rayon's pool; `progress(trajectories)` is
/// called after each batch.
pub fn run(config: &StudyConfig, shard: Shard, progress: &(dyn Fn(u64) + Sync)) -> Result<Counts, StudyError> {
    let plan = config.plan()?;
    let intervals = config.decoded_intervals();
    let mut densities = Vec::with_capacity(plan.len());
    for p in &plan {
        let range = shard.range(p.batches);
        let total = (range.0..range.1)
            .into_par_iter()
            .map_init(Scratch::default, |scratch, b| {
                let c = batch_counts_in(config, p, b, Pairs::Prefiltered, &intervals, scratch);
                progress(p.aircraft_per_batch as u64);
                c
            })
            .try_reduce(
                || DensityCounts::zero(intervals.len(), range),
                |mut a, b| {
                    a.add(&b);
                    Ok(a)
                },
            )?;
        densities.push(DensityCounts { batches: range, ..total });
    }
    Ok(Counts { densities })
}

/// One row of the results.
#[derive(Debug, Clone, PartialEq)]
pub struct RateResult {
    /// λ (per km²).
    pub density_per_km2: f64,
    /// Δt (s), as configured.
    pub interval_s: f64,
    /// The profile.
    pub profile: Profile,
    /// Pairs with a violation (each pair once).
    pub events: u64,
    /// Flight hours of all generated aircraft.
    pub flight_hours: f64,
    /// `events / flight_hours`.
    pub per_flight_hour: f64,
    /// Garwood's exact 95 % interval of `per_flight_hour`.
    pub ci95: [f64; 2],
    /// `events / MAC events` (`None` when MAC has none).
    pub ratio_to_mac: Option<f64>,
}

/// The results table: density × Δt × profile (profiles in [`PROFILES`] order).
pub fn results(config: &StudyConfig, counts: &Counts) -> Vec<RateResult> {
    let mut out = Vec::new();
    for (d, c) in config.densities_per_km2.iter().zip(&counts.densities) {
        let hours = c.flight_ns as f64 / NS_PER_HOUR;
        for (k, row) in c.events.iter().enumerate() {
            let mac = row[0];
            for (p, &events) in row.iter().enumerate() {
                let [lo, hi] = poisson_ci95(events);
                let rate = |x: f64| if hours > 0.0 { x / hours } else { f64::NAN };
                out.push(RateResult {
                    density_per_km2: *d,
                    interval_s: config.intervals_s[k],
                    profile: PROFILES[p],
                    events,
                    flight_hours: hours,
                    per_flight_hour: rate(events as f64),
                    ci95: [rate(lo), rate(hi)],
                    ratio_to_mac: (mac > 0).then(|| events as f64 / mac as f64),
                });
            }
        }
    }
    out
}

/// Radii drawn from the study for one profile at one Δt.
#[derive(Debug, Clone, PartialEq)]
pub struct RadiusDraws {
    /// The profile.
    pub profile: Profile,
    /// Δt (s), as configured.
    pub interval_s: f64,
    /// Radii (m).
    pub radii_m: Vec<f64>,
}

/// `count` radii per profile × Δt, as the library's [`pair_radius`] gives
/// them: the pairs `(0, 1), (2, 3), …` of the first density's batches
/// `0, 1, …` that share airborne time, each at an instant uniform in their
/// common interval (its own stream), from the decoded states. Candidate 3's
/// radius at the CPA would be just `a`; a random instant shows its spread.
pub fn radius_samples(config: &StudyConfig, count: usize) -> Result<Vec<RadiusDraws>, StudyError> {
    let plan = config.plan()?;
    let p = plan[0];
    let intervals = config.decoded_intervals();
    let mut out: Vec<RadiusDraws> = intervals
        .iter()
        .enumerate()
        .flat_map(|(k, _)| {
            PROFILES.iter().map(move |&profile| RadiusDraws {
                profile,
                interval_s: config.intervals_s[k],
                radii_m: Vec::with_capacity(count),
            })
        })
        .collect();
    let mut scratch = Scratch::default();
    let params = Parameters::default();
    let mut drawn = 0;
    let mut batch = 0;
    while drawn < count && batch < p.batches.max(1) * 4 + 1000 {
        prepare(config, p.aircraft_per_batch, batch, &mut scratch)?;
        let mut rng = batch_rng(config.seed, p.aircraft_per_batch, batch, Stream::RadiusSamples);
        for pair in scratch.flights.chunks_exact(2).zip(scratch.states.chunks_exact(2)) {
            let ([fa, fb], [sa, sb]) = (pair.0, pair.1) else { continue };
            let t0 = fa.takeoff_s.max(fb.takeoff_s);
            let t1 = fa.landing_s().min(fb.landing_s());
            if drawn >= count || t0.partial_cmp(&t1).is_none_or(|o| o.is_gt()) {
                continue;
            }
            let t = t0 + uniform(&mut rng) * (t1 - t0);
            let (pa, pb) = (fa.track().position_at(t), fb.track().position_at(t));
            for (k, &dt) in intervals.iter().enumerate() {
                let a = AircraftState { position: AircraftState::at(pa[0], pa[1], Source::Truth).position, ..*sa }
                    .with_interval(dt, Source::Extension);
                let b = AircraftState { position: AircraftState::at(pb[0], pb[1], Source::Truth).position, ..*sb }
                    .with_interval(dt, Source::Extension);
                for (pi, &profile) in PROFILES.iter().enumerate() {
                    out[k * PROFILES.len() + pi].radii_m.push(pair_radius(profile, &a, &b, &params).radius_m);
                }
            }
            drawn += 1;
        }
        batch += 1;
    }
    Ok(out)
}
