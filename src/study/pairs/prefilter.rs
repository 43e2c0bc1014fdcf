//! The pre-filter: the sweep order, the f32 columns and each row's kept pairs.

use super::{Fleet, REACH_ABSOLUTE_SLACK};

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

impl Fleet {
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
    pub(super) fn build_sweep(&mut self) {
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
    pub(super) fn build_f32_columns(&mut self) {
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
    pub(super) fn prefilter_row(&self, i: usize, flags: &mut [u8]) {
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
