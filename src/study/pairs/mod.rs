//! Every pair of a batch, every profile and every Δt, from one evaluation.
//!
//! Each aircraft is resolved once per profile ([`AircraftTerms::resolve`] on
//! its decoded state); a pair's CPA is computed once over the common airborne
//! interval, and all verdicts come from it: the constant-radius profiles by
//! comparing `d_min` with `r = A + L + (V_i + V_j)·Δt` (the same operations as
//! [`crate::evaluation::combine`]), Candidate 3 by the closed form of
//! [`candidate3_min_margin`].
//!
//! What lives where: this file holds the [`Fleet`] and its build (each
//! aircraft resolved once); `prefilter.rs` the sweep order, the f32 columns
//! and a row's pre-filter; `exact.rs` the exact pass (a pair's CPA and every
//! verdict, one pair or a row's kept pairs); `pipeline.rs` what runs them
//! over a batch (the kept pairs gathered, the verdicts counted);
//! `candidate3.rs` Candidate 3's closed form and bounds; the unit tests are
//! in `tests.rs`.
//!
//! The pre-filter ([`Fleet::for_each_event`]) keeps a pair only if its
//! distance at the CPA is within the sum of the two aircraft's **reaches**
//! `h = max over profiles of (A/2 + L) + Δt_max·max(V, |v̂|)`, which bound every
//! radius of every profile at every requested Δt from above (with slack for
//! rounding). A row visits only the aircraft whose swept x-interval, widened
//! by the reaches, can overlap its own (`Fleet::build_sweep`: the batch sorted
//! by west end). The pre-filter runs over structure-of-arrays f32 columns
//! (four lanes under SSE2, with a rounding slack proven conservative at
//! `Fleet::prefilter_row`) in a loop without branches that the compiler
//! vectorises; the kept pairs of a row are gathered into a list and
//! evaluated exactly in f64 ([`Fleet::count_events`]). Candidate 3 is decided
//! by its bounds where they can (`d_min < a`; `d_min − a ≥ Δt·|Δv̂|`; the
//! lower bound `candidate3_lower_bound`; one margin at the ideal problem's
//! minimiser), and by the closed form where they cannot.
//! [`Fleet::for_each_event_exhaustive`] evaluates every pair; tests hold both
//! equal.

use crate::evaluation::{AircraftState, AircraftTerms, Parameters, Profile};
use crate::study::model::Flight;

mod candidate3;
mod exact;
mod pipeline;
mod prefilter;
#[cfg(test)]
mod tests;

pub use candidate3::{candidate3_min_margin, candidate3_violated};
use exact::PendingC3;

/// The study's profiles, in the order of the results: the order every
/// report uses.
pub const PROFILES: [Profile; 6] = Profile::REPORT_ORDER;
/// Index of Candidate 3 in [`PROFILES`].
const C3: usize = 5;
/// Most intervals one evaluation handles: a pair's verdicts are one `u64`
/// of `PROFILES.len()` bits per interval.
pub const MAX_INTERVALS: usize = 10;

/// Bit of profile `p` (index into [`PROFILES`]) at interval `k`.
#[inline]
pub const fn verdict_bit(k: usize, p: usize) -> u64 {
    1 << (k * PROFILES.len() + p)
}

/// Relative slack of a reach (covers rounding between the pre-filter's and
/// the exact evaluation's arithmetic).
const REACH_RELATIVE_SLACK: f64 = 1e-9;
/// Absolute slack of a reach (m).
const REACH_ABSOLUTE_SLACK: f64 = 1e-3;

/// One resolved aircraft term set per profile.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
struct Terms {
    airframe: f64,
    localization: f64,
    speed: f64,
}

/// What the exact evaluation reads of one aircraft, in one record: the
/// track (the first 64-byte line, all that pass 1 reads) and the terms of
/// every profile. A row's kept pairs are scattered, so one record per
/// aircraft touches four adjacent lines where seven columns touched seven
/// or more scattered ones.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
#[repr(C, align(64))]
struct ExactTrack {
    start: [f64; 2],
    velocity: [f64; 2],
    t_start: f64,
    t_end: f64,
    /// Candidate 3's decoded velocity, NaN when unknown.
    c3_velocity: [f64; 2],
    terms: [Terms; 6],
}

/// A batch's aircraft, resolved once, as columns.
#[derive(Debug, Default, Clone)]
pub struct Fleet {
    // Pre-filter columns: position extrapolated to t = 0, and the reach
    // (velocity and airborne interval are the exact record's).
    x0: Vec<f64>,
    y0: Vec<f64>,
    reach: Vec<f64>,
    // The same columns in f32 for the pre-filter (four lanes under SSE2),
    // the reach widened by the rounding bound of [`Fleet::prefilter_row`].
    x0_f32: Vec<f32>,
    y0_f32: Vec<f32>,
    vx_f32: Vec<f32>,
    vy_f32: Vec<f32>,
    t_start_f32: Vec<f32>,
    t_end_f32: Vec<f32>,
    reach_f32: Vec<f32>,
    /// Sweep order: the aircraft sorted by the west end of their swept
    /// x-interval (dilated by the reach); the f32 columns are in this order
    /// and `order[a]` is the aircraft at sorted position `a`.
    order: Vec<u32>,
    /// Per sorted position `a`: the first sorted position whose west end is
    /// east of `a`'s east end; pairs from there on cannot meet.
    sweep_end: Vec<u32>,
    /// [`Fleet::build_sweep`]'s scratch: west and east ends per aircraft, west ends sorted.
    sweep_scratch: [Vec<f64>; 3],
    /// The kept `j` of the current row.
    survivors: Vec<u32>,
    /// The current row's pairs that need Candidate 3's closed form.
    pending: Vec<PendingC3>,
    /// The current row's verdicts, one per survivor.
    verdicts: Vec<u64>,
    /// Exact evaluation: the track as the evaluator's `Track` has it, and
    /// the terms.
    exact: Vec<ExactTrack>,
    intervals: Vec<f64>,
    /// Index of the largest interval.
    k_max: usize,
    /// MAC's bit at every interval.
    every_interval: u64,
    flags: Vec<u8>,
}

impl Fleet {
    /// Number of aircraft.
    pub fn len(&self) -> usize {
        self.x0.len()
    }

    /// No aircraft.
    pub fn is_empty(&self) -> bool {
        self.x0.is_empty()
    }

    /// The intervals Δt (s) the verdicts use, as decoded.
    pub fn intervals(&self) -> &[f64] {
        &self.intervals
    }

    /// Fill from flights and their decoded states; `intervals` are the
    /// decoded Δt values (at most [`MAX_INTERVALS`], the same for every
    /// aircraft).
    ///
    /// Refused (nothing built): no interval or more than [`MAX_INTERVALS`],
    /// or not one state per flight.
    pub fn build(
        &mut self,
        flights: &[Flight],
        states: &[AircraftState],
        intervals: &[f64],
        params: &Parameters,
    ) -> Result<(), super::sweep::StudyError> {
        if intervals.is_empty() || intervals.len() > MAX_INTERVALS {
            return Err(super::sweep::StudyError::OutOfRange {
                field: "intervals",
                value: intervals.len().to_string(),
                allowed: "1 to 10 intervals",
            });
        }
        if flights.len() != states.len() {
            return Err(super::sweep::StudyError::OutOfRange {
                field: "states",
                value: states.len().to_string(),
                allowed: "one state per flight",
            });
        }
        self.clear();
        self.intervals.extend_from_slice(intervals);
        self.every_interval = (0..intervals.len()).map(|k| verdict_bit(k, 0)).sum();
        self.k_max = (0..intervals.len()).fold(0, |m, k| if intervals[k] > intervals[m] { k } else { m });
        let dt_max = intervals.iter().copied().fold(0.0, f64::max);
        for (f, s) in flights.iter().zip(states) {
            let s = s.with_interval(intervals.first().copied().unwrap_or(1.0), crate::evaluation::Source::Extension);
            let mut terms = [Terms::default(); 6];
            let mut velocity = [f64::NAN; 2];
            let mut base = 0.0f64;
            let mut speed = 0.0f64;
            let resolved = resolve_every_profile(&s, params);
            for (p, t) in resolved.iter().enumerate() {
                terms[p] = Terms { airframe: t.airframe_m, localization: t.localization_m, speed: t.speed_mps };
                base = base.max(t.airframe_m * 0.5 + t.localization_m);
                speed = speed.max(t.speed_mps);
                if let (C3, Some(v)) = (p, t.velocity) {
                    velocity = v;
                }
            }
            let c3_speed = if velocity[0].is_nan() {
                0.0
            } else {
                libm::sqrt(velocity[0] * velocity[0] + velocity[1] * velocity[1])
            };
            let reach = (base + dt_max * speed.max(c3_speed)) * (1.0 + REACH_RELATIVE_SLACK) + REACH_ABSOLUTE_SLACK;
            self.x0.push(f.start[0] - f.velocity[0] * f.takeoff_s);
            self.y0.push(f.start[1] - f.velocity[1] * f.takeoff_s);
            self.reach.push(reach);
            self.exact.push(ExactTrack {
                start: f.start,
                velocity: f.velocity,
                t_start: f.takeoff_s,
                t_end: f.landing_s(),
                c3_velocity: velocity,
                terms,
            });
        }
        self.flags.resize(flights.len(), 0);
        self.build_sweep();
        self.build_f32_columns();
        Ok(())
    }

    fn clear(&mut self) {
        for v in [&mut self.x0, &mut self.y0] {
            v.clear();
        }
        self.reach.clear();
        for v in [
            &mut self.x0_f32,
            &mut self.y0_f32,
            &mut self.vx_f32,
            &mut self.vy_f32,
            &mut self.t_start_f32,
            &mut self.t_end_f32,
            &mut self.reach_f32,
        ] {
            v.clear();
        }
        self.exact.clear();
        self.order.clear();
        self.sweep_end.clear();
        self.intervals.clear();
        self.flags.clear();
    }
}

/// [`AircraftTerms::resolve`] of each of [`PROFILES`], in that order, by
/// `resolve_inline` with each profile a constant: the same function, so the
/// same values, with every other profile's branches folded away.
#[inline(always)]
fn resolve_every_profile(s: &AircraftState, params: &Parameters) -> [AircraftTerms; 6] {
    [
        AircraftTerms::resolve_inline(Profile::Mac, s, params),
        AircraftTerms::resolve_inline(Profile::RemoteId, s, params),
        AircraftTerms::resolve_inline(Profile::RemoteIdAccuracy, s, params),
        AircraftTerms::resolve_inline(Profile::Candidate1, s, params),
        AircraftTerms::resolve_inline(Profile::Candidate2, s, params),
        AircraftTerms::resolve_inline(Profile::Candidate3, s, params),
    ]
}
