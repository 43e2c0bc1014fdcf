//! The exact pass: every verdict of a kept pair from one CPA, in f64.

use super::candidate3::{
    LOWER_BOUND_ABSOLUTE_SLACK, LOWER_BOUND_RELATIVE_SLACK, candidate3_lower_bound, candidate3_quickly_violated,
};
use super::{C3, Fleet, PROFILES, candidate3_min_margin, candidate3_violated, verdict_bit};

/// A kept pair's relative geometry; `need` (bit `k`): the intervals where
/// its Candidate 3 verdict needs the closed form. `survivor` is the pair's
/// `j` in pass 1, its index among the row's survivors after pass 2.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct PendingC3 {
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

impl Fleet {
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

    /// [`Fleet::evaluate`] of `(i, j)` for every `j` of `survivors`, into
    /// `verdicts`, with the same operations in the same order (so the same
    /// bits), reordered for speed: one pass without branches computes each
    /// pair's CPA, the constant-radius verdicts and which intervals still
    /// need Candidate 3's closed form; a second pass evaluates the closed
    /// form only for those (pair, Δt).
    pub(super) fn evaluate_row(
        &self,
        i: usize,
        survivors: &[u32],
        pending: &mut Vec<PendingC3>,
        verdicts: &mut Vec<u64>,
    ) {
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
}
