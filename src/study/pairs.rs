//! Every pair of a batch, every profile and every Δt, from one evaluation.
//!
//! Each aircraft is resolved once per profile ([`AircraftTerms::resolve`] on
//! its decoded state); a pair's CPA is computed once over the common airborne
//! interval, and all verdicts come from it: the constant-radius profiles by
//! comparing `d_min` with `r = A + L + (V_i + V_j)·Δt` (the same operations as
//! [`crate::evaluation::combine`]), Candidate 3 by the closed form of
//! [`candidate3_min_margin`].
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

use crate::evaluation::encounter::candidate3_root;
use crate::evaluation::{AircraftState, AircraftTerms, Parameters, Profile};

use super::model::Flight;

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

/// Candidate 3's lower bound decides a pair only when above this (m) plus
/// the relative slack times the magnitudes involved: far above the rounding
/// of the bound and of the closed form (a few ulps of those magnitudes).
const LOWER_BOUND_ABSOLUTE_SLACK: f64 = 1e-6;
/// Relative slack of Candidate 3's lower bound.
const LOWER_BOUND_RELATIVE_SLACK: f64 = 1e-9;

/// Relative slack of the sweep's x-intervals (covers the rounding of an
/// aircraft's x at take-off and landing in either evaluation).
const SWEEP_RELATIVE_SLACK: f64 = 1e-9;

/// `u = 2⁻²⁴`, the unit roundoff of f32.
const F32_UNIT_ROUNDOFF: f64 = 1.0 / 16_777_216.0;
/// The f32 pre-filter's absolute slack in units of `u·(X + K)`: the bound
/// derived at [`Fleet::prefilter_row`] is below 40 per aircraft pair, i.e.
/// 20 per aircraft; 64 per aircraft is three times that.
const PREFILTER_F32_SLACK_ULPS: f64 = 64.0;
/// The f32 pre-filter's relative slack on the reach: covers the rounding of
/// the reach to f32, its sum and the squares (below `6u ≈ 3.6·10⁻⁷`).
const PREFILTER_F32_RELATIVE_SLACK: f64 = 1e-6;

/// `SPREAD[b]` has byte `l` equal to bit `l` of `b`: eight verdict bits
/// become eight byte counters, added with one instruction.
const SPREAD: [u64; 256] = {
    let mut t = [0u64; 256];
    let mut b = 0;
    while b < 256 {
        let mut l = 0;
        while l < 8 {
            t[b] |= (((b >> l) & 1) as u64) << (8 * l);
            l += 1;
        }
        b += 1;
    }
    t
};

/// Bit `l` of the result is byte `l` of `word`, for bytes that are 0 or 1:
/// the product's top byte collects byte `l` times `2^l` with no carry into it
/// (every lower byte of the product sums to below 256).
#[inline(always)]
const fn flag_mask(word: u64) -> u8 {
    (word.wrapping_mul(0x0102_0408_1020_4080) >> 56) as u8
}

/// `SET_POSITIONS[m][r]`: the position of the `r`-th set bit of `m` (then
/// zeros): a mask's kept offsets in order (8 KiB).
static SET_POSITIONS: [[u32; 8]; 256] = {
    let mut t = [[0u32; 8]; 256];
    let mut m = 0;
    while m < 256 {
        let (mut l, mut r) = (0, 0);
        while l < 8 {
            if (m >> l) & 1 == 1 {
                t[m][r] = l as u32;
                r += 1;
            }
            l += 1;
        }
        m += 1;
    }
    t
};

/// `SET_COUNTS[m]`: the number of set bits of `m`.
const SET_COUNTS: [u8; 256] = {
    let mut t = [0u8; 256];
    let mut m = 0;
    while m < 256 {
        t[m] = (m as u32).count_ones() as u8;
        m += 1;
    }
    t
};

/// Per-bit event counters of [`Fleet::count_events`]: byte counters, emptied
/// into `u64`s before any byte can overflow.
struct Tally<'a> {
    bytes: [u64; 8],
    /// Additions since the last flush (at most 255).
    pending: u32,
    /// Bytes of the verdict word in use (`⌈6·intervals/8⌉`).
    words: usize,
    out: &'a mut [u64; 64],
}

impl Tally<'_> {
    #[inline]
    fn add(&mut self, v: u64) {
        for (c, acc) in self.bytes.iter_mut().enumerate().take(self.words) {
            *acc += SPREAD[((v >> (8 * c)) & 0xFF) as usize];
        }
        self.pending += 1;
        if self.pending == 255 {
            self.flush();
        }
    }

    fn flush(&mut self) {
        for (c, acc) in self.bytes.iter_mut().enumerate().take(self.words) {
            for l in 0..8 {
                self.out[8 * c + l] += (*acc >> (8 * l)) & 0xFF;
            }
            *acc = 0;
        }
        self.pending = 0;
    }
}

/// A kept pair's relative geometry; `need` (bit `k`): the intervals where
/// its Candidate 3 verdict needs the closed form. `survivor` is the pair's
/// `j` in pass 1, its index among the row's survivors after pass 2.
#[derive(Debug, Clone, Copy, Default)]
struct PendingC3 {
    survivor: u32,
    need: u32,
    p: [f64; 2],
    v: [f64; 2],
    vhat: [f64; 2],
    closing_max: f64,
    len: f64,
    a_term: f64,
    d_min: f64,
}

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

    /// The sweep order and each sorted row's end ([`Fleet::order`]).
    ///
    /// **Why no pair is lost.** A pair has a verdict bit only if its
    /// distance at some common instant is below the sum of the reaches;
    /// the x-distance is at most the distance, and each aircraft's x at
    /// any of its airborne instants lies in `[min, max]` of its x at
    /// take-off and landing (a straight track), widened here by its reach
    /// and a rounding slack. So the two widened intervals overlap; sorted
    /// by west end, the pair `(a, b)`, `a < b`, has `b` before `a`'s row
    /// end. An aircraft with a NaN bound gets the whole line.
    fn build_sweep(&mut self) {
        let n = self.len();
        let [mut west, mut east, mut sorted_west] = core::mem::take(&mut self.sweep_scratch);
        west.clear();
        east.clear();
        for i in 0..n {
            let e = &self.exact[i];
            let x_start = self.x0[i] + e.velocity[0] * e.t_start;
            let x_end = self.x0[i] + e.velocity[0] * e.t_end;
            let slack = SWEEP_RELATIVE_SLACK
                * (libm::fabs(self.x0[i]) + libm::fabs(e.velocity[0]) * libm::fabs(e.t_start).max(libm::fabs(e.t_end)))
                + REACH_ABSOLUTE_SLACK;
            let widen = self.reach[i] + slack;
            let (lo, hi) = (x_start.min(x_end) - widen, x_start.max(x_end) + widen);
            if lo.is_nan() || hi.is_nan() || x_start.is_nan() || x_end.is_nan() {
                west.push(f64::NEG_INFINITY);
                east.push(f64::INFINITY);
            } else {
                west.push(lo);
                east.push(hi);
            }
        }
        self.order.clear();
        self.order.extend(0..n as u32);
        self.order.sort_unstable_by(|&a, &b| west[a as usize].total_cmp(&west[b as usize]));
        sorted_west.clear();
        sorted_west.extend(self.order.iter().map(|&a| west[a as usize]));
        self.sweep_end.clear();
        self.sweep_end.extend(self.order.iter().enumerate().map(|(a, &i)| {
            let hi = east[i as usize];
            // West ends are sorted: the first one east of `hi`, never before a + 1.
            let end = sorted_west.partition_point(|&w| w <= hi);
            end.max(a + 1) as u32
        }));
        self.sweep_scratch = [west, east, sorted_west];
    }

    /// The f32 pre-filter columns (in sweep order), each reach widened by
    /// `δ = 64·u·(X + K)` and then by the factor `1 + 10⁻⁶` (see
    /// [`Fleet::prefilter_row`] for why that bounds every rounding).
    fn build_f32_columns(&mut self) {
        let n = self.len();
        // X: largest |coordinate| at t = 0; K: largest (|v_x| + |v_y|)·|t|
        // over an aircraft's own times.
        let mut x_max = 0.0f64;
        let mut k_max = 0.0f64;
        for i in 0..n {
            x_max = x_max.max(libm::fabs(self.x0[i])).max(libm::fabs(self.y0[i]));
            let e = &self.exact[i];
            let t = libm::fabs(e.t_start).max(libm::fabs(e.t_end));
            k_max = k_max.max((libm::fabs(e.velocity[0]) + libm::fabs(e.velocity[1])) * t);
        }
        let delta = PREFILTER_F32_SLACK_ULPS * F32_UNIT_ROUNDOFF * (x_max + k_max) + REACH_ABSOLUTE_SLACK;
        fn f32_of(order: &[u32], column: impl Fn(usize) -> f64, out: &mut Vec<f32>) {
            out.clear();
            out.extend(order.iter().map(|&i| column(i as usize) as f32));
        }
        let (order, exact) = (&self.order, &self.exact);
        f32_of(order, |i| self.x0[i], &mut self.x0_f32);
        f32_of(order, |i| self.y0[i], &mut self.y0_f32);
        f32_of(order, |i| exact[i].velocity[0], &mut self.vx_f32);
        f32_of(order, |i| exact[i].velocity[1], &mut self.vy_f32);
        f32_of(order, |i| exact[i].t_start, &mut self.t_start_f32);
        f32_of(order, |i| exact[i].t_end, &mut self.t_end_f32);
        self.reach_f32.clear();
        // A reach that is NaN or too large for f32 becomes +∞ (or NaN): `≤`
        // with NaN rejects, so a NaN reach is made +∞ to keep the pair.
        self.reach_f32.extend(self.order.iter().map(|&i| {
            let h = self.reach[i as usize];
            let widened = ((h + delta) * (1.0 + PREFILTER_F32_RELATIVE_SLACK)) as f32;
            if widened.is_nan() { f32::INFINITY } else { widened }
        }));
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

    /// Every verdict of the pair `(i, j)`: bit [`verdict_bit`]`(k, p)` is set
    /// when profile `p` is violated at interval `k`. 0 when the two are never
    /// airborne together.
    pub fn evaluate(&self, i: usize, j: usize) -> u64 {
        let (ei, ej) = (&self.exact[i], &self.exact[j]);
        let t0 = ei.t_start.max(ej.t_start);
        let t1 = ei.t_end.min(ej.t_end);
        // Never airborne together (or a NaN time).
        if t0.partial_cmp(&t1).is_none_or(|o| o.is_gt()) {
            return 0;
        }
        // The relative geometry exactly as `encounter::cpa` computes it.
        let (si, sj) = (ei.start, ej.start);
        let (vi, vj) = (ei.velocity, ej.velocity);
        let (di, dj) = (t0 - ei.t_start, t0 - ej.t_start);
        let pa = [si[0] + vi[0] * di, si[1] + vi[1] * di];
        let pb = [sj[0] + vj[0] * dj, sj[1] + vj[1] * dj];
        let p = [pb[0] - pa[0], pb[1] - pa[1]];
        let v = [vj[0] - vi[0], vj[1] - vi[1]];
        let w2 = v[0] * v[0] + v[1] * v[1];
        let len = t1 - t0;
        let tau = if w2 > 0.0 { -(p[0] * v[0] + p[1] * v[1]) / w2 } else { 0.0 };
        let tc = tau.clamp(0.0, len);
        let (x, y) = (p[0] + v[0] * tc, p[1] + v[1] * tc);
        let d_min = libm::sqrt(x * x + y * y);

        let (ti, tj) = (&ei.terms, &ej.terms);
        let intervals = &self.intervals[..];
        let mut out = 0u64;
        // MAC: mobility term 0, the same verdict at every Δt.
        let mac = d_min < (ti[0].airframe + tj[0].airframe) * 0.5 + (ti[0].localization + tj[0].localization) + 0.0;
        out |= u64::from(mac) * self.every_interval;
        // The constant-radius profiles, without branches: r = A + L + (V_i + V_j)·Δt
        // with the operations of `combine`.
        for pi in 1..C3 {
            let (a, b) = (&ti[pi], &tj[pi]);
            let airframe = (a.airframe + b.airframe) * 0.5;
            let localization = a.localization + b.localization;
            let speed_sum = a.speed + b.speed;
            for (k, &dt) in intervals.iter().enumerate() {
                out |= u64::from(d_min < airframe + localization + speed_sum * dt) * verdict_bit(k, pi);
            }
        }
        let (a, b) = (&ti[C3], &tj[C3]);
        let airframe = (a.airframe + b.airframe) * 0.5;
        let localization = a.localization + b.localization;
        let (vi_hat, vj_hat) = (ei.c3_velocity, ej.c3_velocity);
        if vi_hat[0].is_nan() || vj_hat[0].is_nan() {
            // Direction unknown: Candidate 2's radius.
            let speed_sum = a.speed + b.speed;
            for (k, &dt) in intervals.iter().enumerate() {
                out |= u64::from(d_min < airframe + localization + speed_sum * dt) * verdict_bit(k, C3);
            }
            return out;
        }
        let a_term = airframe + localization;
        if d_min < a_term {
            return out | (self.every_interval << C3);
        }
        let vhat = [vj_hat[0] - vi_hat[0], vj_hat[1] - vi_hat[1]];
        // margin ≥ d_min − a − Δt·|Δv̂|: the closed form only where that is negative.
        let closing_max = libm::sqrt(vhat[0] * vhat[0] + vhat[1] * vhat[1]) * (1.0 + 1e-9) + 1e-9;
        if d_min - a_term >= intervals[self.k_max] * closing_max {
            return out;
        }
        for (k, &dt) in intervals.iter().enumerate() {
            if d_min - a_term < dt * closing_max && candidate3_min_margin(p, v, vhat, len, dt, a_term, d_min) < 0.0 {
                out |= verdict_bit(k, C3);
            }
        }
        out
    }

    /// Calls `f(i, j, verdicts)` for every pair with at least one violation,
    /// `i < j`, in order of `i` then `j`: the pre-filtered pipeline.
    pub fn for_each_event(&mut self, mut f: impl FnMut(usize, usize, u64)) {
        let n = self.len();
        let mut flags = core::mem::take(&mut self.flags);
        flags.resize(n, 0);
        let mut events = Vec::new();
        for a in 0..n {
            let end = self.sweep_end[a] as usize;
            self.prefilter_row(a, &mut flags[a + 1..end]);
            for (off, &keep) in flags[a + 1..end].iter().enumerate() {
                if keep != 0 {
                    let (i, j) = (self.order[a] as usize, self.order[a + 1 + off] as usize);
                    let (i, j) = (i.min(j), i.max(j));
                    let v = self.evaluate(i, j);
                    if v != 0 {
                        events.push((i, j, v));
                    }
                }
            }
        }
        self.flags = flags;
        events.sort_unstable_by_key(|&(i, j, _)| (i, j));
        for (i, j, v) in events {
            f(i, j, v);
        }
    }

    /// Calls `f(i, j, verdicts)` for every pair with at least one violation,
    /// evaluating every pair (the reference for the pre-filter).
    pub fn for_each_event_exhaustive(&self, mut f: impl FnMut(usize, usize, u64)) {
        for i in 0..self.len() {
            for j in i + 1..self.len() {
                let v = self.evaluate(i, j);
                if v != 0 {
                    f(i, j, v);
                }
            }
        }
    }

    /// Adds one to `counts[b]` for every set verdict bit `b` of every pair:
    /// the sweep's pipeline. Row by row, the pre-filter flags the kept
    /// pairs, they are gathered into a list, and only those are evaluated
    /// exactly ([`Fleet::evaluate`]); the verdicts are counted eight bits
    /// at a time.
    pub fn count_events(&mut self, counts: &mut [u64; 64]) {
        let n = self.len();
        let mut flags = core::mem::take(&mut self.flags);
        let mut survivors = core::mem::take(&mut self.survivors);
        let mut pending = core::mem::take(&mut self.pending);
        let mut verdicts = core::mem::take(&mut self.verdicts);
        flags.resize(n, 0);
        // Room for a whole row and the eight candidates a chunk writes past
        // the kept ones: sized once per batch, never zeroed per row.
        survivors.resize(n + 8, 0);
        let mut tally = Tally {
            bytes: [0; 8],
            pending: 0,
            words: (self.intervals.len() * PROFILES.len()).div_ceil(8),
            out: counts,
        };
        for a in 0..n {
            let end = self.sweep_end[a] as usize;
            let row = &mut flags[a + 1..end];
            self.prefilter_row(a, row);
            // Eight flags at a time and without branches (a row's kept pairs
            // are too scattered for a branch per flag or per word to be
            // predicted): the eight 0/1 bytes become an 8-bit mask, the
            // mask's set positions come from a table, all eight candidates
            // are written and the length advances by the mask's popcount.
            let mut kept = 0usize;
            let (chunks, remainder) = row.as_chunks::<8>();
            let mut base = (a + 1) as u32;
            for chunk in chunks {
                let word = u64::from_le_bytes(*chunk);
                let mask = flag_mask(word);
                // Whole u32 lanes from the table, so that the eight additions
                // and stores vectorise.
                let p = &SET_POSITIONS[mask as usize];
                let candidates = [
                    base + p[0],
                    base + p[1],
                    base + p[2],
                    base + p[3],
                    base + p[4],
                    base + p[5],
                    base + p[6],
                    base + p[7],
                ];
                if let Some(slot) = survivors.get_mut(kept..kept + 8) {
                    slot.copy_from_slice(&candidates);
                }
                // A table, not `count_ones`: x86-64's baseline has no POPCNT.
                kept += usize::from(SET_COUNTS[mask as usize]);
                base += 8;
            }
            for (o, &keep) in remainder.iter().enumerate() {
                if let Some(s) = survivors.get_mut(kept) {
                    *s = base + o as u32;
                }
                kept += usize::from(keep);
            }
            let row_survivors = survivors.get_mut(..kept).unwrap_or_default();
            // Sorted positions to aircraft.
            for s in row_survivors.iter_mut() {
                *s = self.order.get(*s as usize).copied().unwrap_or(0);
            }
            let i = self.order[a] as usize;
            self.evaluate_row(i, row_survivors, &mut pending, &mut verdicts);
            for &v in &verdicts {
                tally.add(v);
            }
        }
        tally.flush();
        self.flags = flags;
        self.survivors = survivors;
        self.pending = pending;
        self.verdicts = verdicts;
    }

    /// [`Fleet::evaluate`] of `(i, j)` for every `j` of `survivors`, into
    /// `verdicts`, with the same operations in the same order (so the same
    /// bits), reordered for speed: one pass without branches computes each
    /// pair's CPA, the constant-radius verdicts and which intervals still
    /// need Candidate 3's closed form; a second pass evaluates the closed
    /// form only for those (pair, Δt).
    fn evaluate_row(&self, i: usize, survivors: &[u32], pending: &mut Vec<PendingC3>, verdicts: &mut Vec<u64>) {
        verdicts.clear();
        pending.clear();
        let intervals = &self.intervals[..];
        let ei = &self.exact[i];
        let ti = &ei.terms;
        let (tsi, tei, si, vi) = (ei.t_start, ei.t_end, ei.start, ei.velocity);
        let vi_hat = ei.c3_velocity;
        // Pass 1, short bodies so that the out-of-order core overlaps the
        // division and square roots of several pairs: the CPA of each pair
        // (NaN when never airborne together) and Candidate 3's closing bound.
        pending.extend(survivors.iter().map(|&j| {
            let j = j as usize;
            let ej = &self.exact[j];
            let t0 = tsi.max(ej.t_start);
            let t1 = tei.min(ej.t_end);
            let (sj, vj) = (ej.start, ej.velocity);
            let (di, dj) = (t0 - tsi, t0 - ej.t_start);
            let pa = [si[0] + vi[0] * di, si[1] + vi[1] * di];
            let pb = [sj[0] + vj[0] * dj, sj[1] + vj[1] * dj];
            let p = [pb[0] - pa[0], pb[1] - pa[1]];
            let v = [vj[0] - vi[0], vj[1] - vi[1]];
            let w2 = v[0] * v[0] + v[1] * v[1];
            let len = t1 - t0;
            let tau = if w2 > 0.0 { -(p[0] * v[0] + p[1] * v[1]) / w2 } else { 0.0 };
            // `tau.clamp(0.0, len)` without its assertion (len < 0 is masked below).
            let tc = if tau < 0.0 { 0.0 } else { tau };
            let tc = if tc > len { len } else { tc };
            let (x, y) = (p[0] + v[0] * tc, p[1] + v[1] * tc);
            // IEEE square root, as libm's. Never airborne together (or a
            // NaN time): NaN, which no comparison below accepts.
            let d_min = if t0 <= t1 { f64::sqrt(x * x + y * y) } else { f64::NAN };
            PendingC3 { survivor: j as u32, need: 0, p, v, vhat: [0.0; 2], closing_max: 0.0, len, a_term: 0.0, d_min }
        }));
        if !vi_hat[0].is_nan() {
            for c in pending.iter_mut() {
                let vj_hat = self.exact[c.survivor as usize].c3_velocity;
                c.vhat = [vj_hat[0] - vi_hat[0], vj_hat[1] - vi_hat[1]];
                c.closing_max = f64::sqrt(c.vhat[0] * c.vhat[0] + c.vhat[1] * c.vhat[1]) * (1.0 + 1e-9) + 1e-9;
            }
        }
        // Pass 2: every verdict but Candidate 3's closed form.
        for (s, c) in pending.iter_mut().enumerate() {
            let j = c.survivor as usize;
            let d_min = c.d_min;
            let ej = &self.exact[j];
            let tj = &ej.terms;
            let mut out = 0u64;
            let mac = d_min < (ti[0].airframe + tj[0].airframe) * 0.5 + (ti[0].localization + tj[0].localization) + 0.0;
            out |= u64::from(mac) * self.every_interval;
            // Profiles 1..=5 as constant radii `base + speed_sum·Δt` (the
            // operations of `combine`: `(A + L) + S·Δt`), interval by
            // interval with the profile loop of fixed length; Candidate 3's
            // bits are kept only when a direction is unknown.
            let mut base = [0.0f64; 5];
            let mut speed_sum = [0.0f64; 5];
            for q in 0..5 {
                let (a, b) = (&ti[q + 1], &tj[q + 1]);
                base[q] = (a.airframe + b.airframe) * 0.5 + (a.localization + b.localization);
                speed_sum[q] = a.speed + b.speed;
            }
            for (k, &dt) in intervals.iter().enumerate() {
                let mut group = 0u64;
                for q in 0..5 {
                    group |= u64::from(d_min < base[q] + speed_sum[q] * dt) << (q + 1);
                }
                out |= group << (k * PROFILES.len());
            }
            let mut need = 0u32;
            if !(vi_hat[0].is_nan() || ej.c3_velocity[0].is_nan()) {
                // Direction known: Candidate 3 by its bounds, then the closed form.
                out &= !(self.every_interval << C3);
                let a_term = base[C3 - 1];
                c.a_term = a_term;
                let inside = d_min < a_term;
                out |= u64::from(inside) * (self.every_interval << C3);
                for (k, &dt) in intervals.iter().enumerate() {
                    need |= u32::from(!inside & (d_min - a_term < dt * c.closing_max)) << k;
                }
            }
            c.need = need;
            c.survivor = s as u32;
            verdicts.push(out);
        }
        // Pass 3: the closed form where neither bound decides.
        // A pair whose lower bound ([`candidate3_lower_bound`]) is above zero
        // by more than every rounding of the two computations is decided
        // without the cubic.
        for c in pending.iter().filter(|c| c.need != 0) {
            let w2 = c.v[0] * c.v[0] + c.v[1] * c.v[1];
            let w = f64::sqrt(w2);
            let cross = c.p[0] * c.v[1] - c.p[1] * c.v[0];
            let line_miss = if w > 0.0 { cross.abs() / w } else { c.d_min };
            let err = [c.vhat[0] - c.v[0], c.vhat[1] - c.v[1]];
            let delta = f64::sqrt(err[0] * err[0] + err[1] * err[1]);
            // The unclipped CPA time, for the quick violation test.
            let tau = -(c.p[0] * c.v[0] + c.p[1] * c.v[1]) / w2;
            let mut need = c.need;
            while need != 0 {
                let k = need.trailing_zeros() as usize;
                let dt = intervals[k];
                let bound = candidate3_lower_bound(line_miss, w, delta, dt, c.a_term, c.d_min);
                let slack =
                    LOWER_BOUND_ABSOLUTE_SLACK + LOWER_BOUND_RELATIVE_SLACK * (c.d_min + c.a_term + dt * (w + delta));
                // False for a NaN bound: then the closed form decides.
                let bound_decides = bound > slack;
                if !bound_decides
                    && (candidate3_quickly_violated(c.p, c.v, c.vhat, c.len, dt, c.a_term, [w, line_miss, tau], slack)
                        || candidate3_violated(c.p, c.v, c.vhat, c.len, dt, c.a_term, c.d_min))
                {
                    verdicts[c.survivor as usize] |= verdict_bit(k, C3);
                }
                need &= need - 1;
            }
        }
    }

    /// `flags[o] = 1` when pair `(i, i + 1 + o)` may come within the sum of
    /// the reaches while both are airborne (0 or 1, nothing else). No
    /// branches: vectorised, four lanes of f32.
    ///
    /// **Why f32 loses no pair.** Let `D` be the exact minimum distance over
    /// the common interval computed from the f64 columns (which the f64
    /// reach already covers, with its own slack, against the exact
    /// evaluation), `u = 2⁻²⁴`, `X` the largest |coordinate| at t = 0 and
    /// `K` the largest `(|v_x| + |v_y|)·|t|` of an aircraft over its own
    /// times, both over the fleet. Then, with the f32 inputs rounded
    /// (relative error `u` each) and `p̃, w̃` the computed differences:
    /// 1. `|p̃ − p| ≤ 5uX` and `|w̃·t − w·t| ≤ 5uK` per component for `t` in
    ///    the common interval, so the distance on the rounded inputs
    ///    differs from the exact one by at most `√2·(5uX + 5uK)` at every
    ///    instant;
    /// 2. the computed `t* = −(p̃·w̃)/|w̃|²` is off the exact minimiser of
    ///    the rounded problem by `|Δt| ≤ 6u·|p̃|/|w̃|` (dot product and
    ///    square: γ₂ each, the division: u), and the distance moves at most
    ///    `|w̃|·|Δt| ≤ 6u·|p̃| ≤ 17uX` (clamping is 1-Lipschitz);
    /// 3. the interval's ends are rounded by `u·t`: the clamped instant
    ///    moves by at most that, the distance by `|w̃|·u·t ≤ 3uK`;
    /// 4. `q = p̃ + w̃·t` is computed with error `u·(|w̃·t| + |q|)` per
    ///    component: at most `√2·(4uX + 6uK)`.
    ///
    /// Sum: the computed distance is at most `D + 37uX + 26uK`, below
    /// `D + 2δ` with the per-aircraft `δ = 64u·(X + K)` (plus 1 mm for
    /// underflow of tiny products); the squares and the reach's own
    /// rounding stay within the factor `1 + 10⁻⁶ > (1 + u)⁶`. So every
    /// pair with `D ≤ reach_i + reach_j` is kept. With `w̃ = 0` the quotient
    /// is NaN or ±∞ and clamps to an end of the interval, where the
    /// distance is the constant one. The test
    /// `f32_prefilter_keeps_every_pair_at_the_reach` places pairs exactly at
    /// the reach with the largest magnitudes the sweep allows.
    #[inline(never)]
    fn prefilter_row(&self, i: usize, flags: &mut [u8]) {
        let lo = i + 1;
        let n = lo + flags.len();
        let (xi, yi, vxi, vyi) = (self.x0_f32[i], self.y0_f32[i], self.vx_f32[i], self.vy_f32[i]);
        let (tsi, tei, hi) = (self.t_start_f32[i], self.t_end_f32[i], self.reach_f32[i]);
        let cols = self.x0_f32[lo..n]
            .iter()
            .zip(&self.y0_f32[lo..n])
            .zip(&self.vx_f32[lo..n])
            .zip(&self.vy_f32[lo..n])
            .zip(&self.t_start_f32[lo..n])
            .zip(&self.t_end_f32[lo..n])
            .zip(&self.reach_f32[lo..n]);
        for (flag, ((((((&x, &y), &vx), &vy), &tsj), &tej), &hj)) in flags.iter_mut().zip(cols) {
            let px = x - xi;
            let py = y - yi;
            let wx = vx - vxi;
            let wy = vy - vyi;
            // Plain comparisons (not f64::max's NaN rules): one instruction each.
            let t0 = if tsj > tsi { tsj } else { tsi };
            let t1 = if tej < tei { tej } else { tei };
            let w2 = wx * wx + wy * wy;
            let pw = px * wx + py * wy;
            // w2 = 0 gives NaN or ±∞: NaN fails `>` and becomes t0.
            let t = -pw / w2;
            let t = if t > t0 { t } else { t0 };
            let t = if t < t1 { t } else { t1 };
            let qx = px + wx * t;
            let qy = py + wy * t;
            let h = hj + hi;
            *flag = ((qx * qx + qy * qy <= h * h) & (t0 <= t1)) as u8;
        }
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

/// The smallest margin `d(t) − a − Δt·max(0, s(t))` over the common interval,
/// with the receiver's closing speed `s = −(q·Δv̂)/|q|` from the **decoded**
/// relative velocity `Δv̂` while `q(t) = p + v·t` follows the true one.
///
/// With `w = |v|`, `v⊥ = (−v_y, v_x)`, `c = p·v⊥`, `m = |c|/w`, write
/// `Δv̂ = α·v + β·v⊥` and `u = w·(τ − t)` (the along-track distance before the
/// CPA): `d = √(u² + m²)` and `s = (α·w·u − β·c)/d`. Where `s > 0` the margin
/// is `g(u) − a`, `g = d − Δt(αwu − βc)/d`, and `g' = 0` is the depressed cubic
/// `u³ + (m² − Δt·β·c)·u − Δt·α·w·m² = 0` — for `Δv̂ = v` (`α = 1, β = 0`) the
/// paper's `u³ + m²u − k·m² = 0`, solved by
/// [`candidate3_root`]. Where `s ≤ 0` the margin is `d − a`, smallest at the
/// CPA. So the minimum is among: the interval's ends, the CPA, the point where
/// `s` changes sign, and the cubic's real roots; each is evaluated at its
/// instant (clipped into the interval). `d_min` is the CPA distance already
/// computed.
pub fn candidate3_min_margin(p: [f64; 2], v: [f64; 2], vhat: [f64; 2], len: f64, dt: f64, a: f64, d_min: f64) -> f64 {
    let mut best = f64::INFINITY;
    candidate3_margins(p, v, vhat, len, dt, a, d_min, |m| {
        best = best.min(m);
        false
    });
    best
}

/// `candidate3_min_margin(…) < 0`, stopping at the first candidate margin
/// below zero (the cubic's root is tried first, where a violation usually
/// is): the same candidates with the same operations, so the same verdict.
pub fn candidate3_violated(p: [f64; 2], v: [f64; 2], vhat: [f64; 2], len: f64, dt: f64, a: f64, d_min: f64) -> bool {
    let mut violated = false;
    candidate3_margins(p, v, vhat, len, dt, a, d_min, |m| {
        violated = m < 0.0;
        violated
    });
    violated
}

/// Calls `visit` with the margin at every candidate instant of
/// [`candidate3_min_margin`] (`d_min − a` first, then the cubic's roots, the
/// point where the closing speed changes sign and the interval's ends) until
/// it returns true.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn candidate3_margins(
    p: [f64; 2],
    v: [f64; 2],
    vhat: [f64; 2],
    len: f64,
    dt: f64,
    a: f64,
    d_min: f64,
    mut visit: impl FnMut(f64) -> bool,
) {
    let margin_at = |t: f64| candidate3_margin_at(p, v, vhat, len, dt, a, t);
    if visit(d_min - a) {
        return;
    }
    let w2 = v[0] * v[0] + v[1] * v[1];
    if w2.partial_cmp(&0.0) == Some(core::cmp::Ordering::Greater) {
        let w = libm::sqrt(w2);
        let tau = -(p[0] * v[0] + p[1] * v[1]) / w2;
        let c = p[0] * -v[1] + p[1] * v[0];
        let m2 = c * c / w2;
        let alpha = (vhat[0] * v[0] + vhat[1] * v[1]) / w2;
        let beta = (vhat[0] * -v[1] + vhat[1] * v[0]) / w2;
        let time_of = |u: f64| tau - u / w;
        let big_p = m2 - dt * beta * c;
        let big_q = dt * alpha * w * m2;
        let mut roots = [f64::NAN; 3];
        if big_p > 0.0 {
            // One real root; odd in Q, so solve for |Q| with the paper's form.
            let r = candidate3_root(libm::sqrt(big_p), libm::fabs(big_q) / big_p);
            roots[0] = if big_q < 0.0 { -r } else { r };
        } else {
            depressed_cubic_roots(big_p, big_q, &mut roots);
        }
        for u in roots {
            if u.is_finite() && visit(margin_at(time_of(u))) {
                return;
            }
        }
        // Where s changes sign: α·w·u = β·c.
        if alpha != 0.0 && visit(margin_at(time_of(beta * c / (alpha * w)))) {
            return;
        }
    }
    // The ends (with constant geometry, every instant).
    if visit(margin_at(0.0)) {
        return;
    }
    visit(margin_at(len));
}

/// Candidate 3's margin `d(t) − a − Δt·max(0, s(t))` at instant `t`
/// (clipped into `[0, len]`), as [`candidate3_min_margin`] evaluates it.
#[inline(always)]
fn candidate3_margin_at(p: [f64; 2], v: [f64; 2], vhat: [f64; 2], len: f64, dt: f64, a: f64, t: f64) -> f64 {
    let t = t.clamp(0.0, len);
    let q = [p[0] + v[0] * t, p[1] + v[1] * t];
    let d2 = q[0] * q[0] + q[1] * q[1];
    let s = if d2 > 0.0 {
        -(q[0] * vhat[0] + q[1] * vhat[1]) / libm::sqrt(d2)
    } else {
        libm::sqrt(vhat[0] * vhat[0] + vhat[1] * vhat[1])
    };
    libm::sqrt(d2) - (a + (if s > 0.0 { s } else { 0.0 }) * dt)
}

/// True when the margin at one instant, the minimiser of the ideal problem
/// (`Δv̂ = v`: the paper's `u³ + m²u − k·m² = 0`, solved approximately), is
/// below `−slack`. The minimum is at most any instant's margin, and the
/// closed form finds the minimum (its test: never above dense time
/// stepping), so then [`candidate3_violated`] is true as well; this decides
/// most violations with one margin evaluation instead of the cubic's
/// candidates. `track` is `[|v|, m, τ]` (speed, line miss distance, unclipped
/// CPA time). False (undecided) otherwise.
#[allow(clippy::too_many_arguments)]
#[inline]
fn candidate3_quickly_violated(
    p: [f64; 2],
    v: [f64; 2],
    vhat: [f64; 2],
    len: f64,
    dt: f64,
    a: f64,
    track: [f64; 3],
    slack: f64,
) -> bool {
    let [w, m, tau] = track;
    if !(w > 0.0 && m > 0.0) {
        return false;
    }
    let u = m * approximate_root(dt * w / m);
    candidate3_margin_at(p, v, vhat, len, dt, a, tau - u / w) < -slack
}

/// `s` with `s³ + s ≈ κ` (to about 10⁻⁶ relative): four Newton steps from
/// `κ/(1 + κ²)` (below 1) or `∛κ − 1/(3∛κ)` with a bit-level cube root (above). Only ever used to pick an
/// instant; any error only makes that instant's margin larger.
#[inline]
fn approximate_root(kappa: f64) -> f64 {
    if !(kappa > 0.0 && kappa < 1e100) {
        return 0.0;
    }
    let mut s = if kappa < 1.0 {
        kappa / (1.0 + kappa * kappa)
    } else {
        // The exponent divided by three: within about 5 % of ∛κ; then the
        // root's expansion for large κ, `∛κ − 1/(3∛κ)`.
        let hi = (kappa.to_bits() >> 32) as u32;
        let c = f64::from_bits(u64::from(hi / 3 + 715_094_163) << 32);
        c - 1.0 / (3.0 * c)
    };
    for _ in 0..4 {
        s -= (s * s * s + s - kappa) / (3.0 * s * s + 1.0);
    }
    s
}

/// A lower bound of [`candidate3_min_margin`] without the cubic, from the
/// relative track's line miss distance `m = |p × v|/|v|`, `k = Δt·|v|` and
/// the decoding error `δ = |Δv̂ − v|` of the relative velocity.
///
/// The receiver's closing speed is at most the true one plus `δ`, and the
/// true one is `|v|·u/d` before the CPA (`u` the along-track distance to
/// it, `d = √(m² + u²)`) and negative after it; so every instant's margin is
/// at least `d − k·√(1 − m²/d²) − a − Δt·δ`. With `√(1 − x) ≤ 1 − x/2`
/// that is at least `φ(d) = d − k + k·m²/(2d²) − a − Δt·δ`, whose minimum
/// over `d ≥ m` is `m − k/2 − …` for `k ≤ m` and `1.5·∛(k·m²) − k − …`
/// otherwise, where `∛(k·m·m)` is at least the harmonic mean
/// `3km/(m + 2k)`. After the CPA the margin is at least `m − a − Δt·δ`,
/// above both. Constant geometry (`v = 0`): the distance is `d_min` and the
/// closing speed at most `δ`.
#[inline]
fn candidate3_lower_bound(line_miss: f64, w: f64, delta: f64, dt: f64, a: f64, d_min: f64) -> f64 {
    if w <= 0.0 {
        return d_min - a - dt * delta;
    }
    let k = dt * w;
    let m = line_miss;
    let g = if k <= m { m - 0.5 * k } else { 4.5 * k * m / (m + 2.0 * k) - k };
    g - a - dt * delta
}

/// Real roots of `u³ + P·u − Q = 0` for `P ≤ 0` (Cardano / Viète).
fn depressed_cubic_roots(p: f64, q: f64, out: &mut [f64; 3]) {
    let disc = (q / 2.0) * (q / 2.0) + (p / 3.0) * (p / 3.0) * (p / 3.0);
    if disc > 0.0 || p == 0.0 {
        let s = libm::sqrt(disc.max(0.0));
        out[0] = libm::cbrt(q / 2.0 + s) + libm::cbrt(q / 2.0 - s);
    } else {
        let r = 2.0 * libm::sqrt(-p / 3.0);
        // u = r·cos(θ): cos 3θ = 4·Q/(r³)·… ; for u³ + pu − q: cos 3θ = (3q/(2p))·√(−3/p)·(−1).
        let arg = ((-3.0 * q / (2.0 * p)) * libm::sqrt(-3.0 / p)).clamp(-1.0, 1.0);
        let phi = libm::acos(arg) / 3.0;
        for (k, o) in out.iter_mut().enumerate() {
            *o = r * libm::cos(phi - 2.0 * core::f64::consts::PI * k as f64 / 3.0);
        }
    }
}

#[cfg(test)]
mod tests {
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
                let (t0, t1) = (
                    fleet.exact[i].t_start.max(fleet.exact[j].t_start),
                    fleet.exact[i].t_end.min(fleet.exact[j].t_end),
                );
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
        let at = |t: f64| {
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
}
