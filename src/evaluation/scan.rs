//! Every conflicting pair of a fleet at one instant, via a uniform grid.
//!
//! A pair conflicts when `distance_m(i, j) < pair_radius(profile, i, j).radius_m`
//! — exactly the predicate of [`brute_force`], evaluated with the same
//! floating-point operations, so both list the same pairs bit for bit.
//! Aircraft on the ground or with a non-finite position take part in no pair.
//!
//! Each aircraft is resolved once ([`AircraftTerms`]) and given a reach
//! `h = d/2 + ε + V̂·Δt_max` (`V̂` its speed, or `|v|` when larger; `Δt_max`
//! the fleet's largest interval), so that every pair radius is at most
//! `h_i + h_j`: aircraft `p` need only look as far as `R_p = h_p + max h`
//! (with slack for rounding). Cells are an eighth of `2·max h` wide and half
//! of it high, counting-sorted row-major (start offsets and a permutation);
//! each aircraft meets the rest of its own row up to `x_p + R_p` (one
//! contiguous run) and, in each row above within `R_p`, the columns of the
//! chord of its disc of radius `R_p` at that row's lower edge (one run each):
//! half the neighbourhood, so each pair once. A pre-filter
//! `d² ≤ (h_i + h_j)²` over each run picks the candidates; only those get the
//! exact radius and the square root. Per-aircraft values (positions, reaches,
//! the terms of the exact radius, Candidate 3's velocity) are stored in grid
//! order, so a run reads memory in sequence. For Candidate 3 a receding pair
//! (`Δp·Δv ≥ 0`) has a mobility term of exactly 0, found without the root and
//! the division. When the fleet spreads so far that the grid would exceed
//! `4N + 16` cells, cells grow; in the extreme a single cell is plain
//! all-pairs. `par_scan` and `par_count` (feature `sim`) also resolve the
//! aircraft and gather them into grid order on rayon's threads, split the
//! rows over the threads and give the same pairs in the same order.

use alloc::vec;
use alloc::vec::Vec;

use super::params::Parameters;
use super::radius::{AircraftTerms, Profile, distance_m, line_of_sight_speed, pair_radius, with_profile};
use super::state::AircraftState;

/// One conflicting pair, `i < j` (indices into the input slice).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Conflict {
    /// Lower index.
    pub i: usize,
    /// Higher index.
    pub j: usize,
    /// Horizontal distance (m).
    pub distance_m: f64,
    /// The pair's radius (m); [`pair_radius`] gives its breakdown.
    pub radius_m: f64,
}

fn eligible(s: &AircraftState) -> bool {
    s.airborne && s.position.value.is_finite()
}

/// Reference: every pair tested, O(N²). Ordered by `(i, j)`.
pub fn brute_force(profile: Profile, states: &[AircraftState], params: &Parameters) -> Vec<Conflict> {
    let mut out = Vec::new();
    for (i, a) in states.iter().enumerate() {
        if !eligible(a) {
            continue;
        }
        for (j, b) in states.iter().enumerate().skip(i + 1) {
            if !eligible(b) {
                continue;
            }
            let d = distance_m(a, b);
            let r = pair_radius(profile, a, b, params).radius_m;
            if d < r {
                out.push(Conflict { i, j, distance_m: d, radius_m: r });
            }
        }
    }
    out
}

/// Every conflicting pair, in grid order (sort by `(i, j)` if needed).
pub fn scan(profile: Profile, states: &[AircraftState], params: &Parameters) -> Vec<Conflict> {
    let mut out = Vec::new();
    scan_each(profile, states, params, |c| out.push(c));
    out
}

/// Per-aircraft terms of the exact radius (the pre-filter reads only `xs`,
/// `ys` and `hs`).
#[derive(Clone, Copy)]
struct Exact<V> {
    airframe: f64,
    localization: f64,
    speed: f64,
    interval: f64,
    /// Index into the input slice.
    orig: usize,
    /// Candidate 3's velocity ([`VelSlot`]).
    vel: V,
}

/// What the grid geometry needs of one aircraft, in input order.
#[derive(Clone, Copy)]
struct Geo {
    /// Position; `x` is NaN for an aircraft that takes part in no pair.
    x: f64,
    y: f64,
    /// `d/2 + ε`: the reach without its mobility part.
    base: f64,
    /// `V̂`: the speed, or `|v|` when larger (Candidate 3).
    speed_bound: f64,
    /// Interval used (s).
    interval: f64,
}

/// Candidate 3's velocity, `[NaN, NaN]` when unknown (a valid velocity is finite).
type Vel = [f64; 2];
const NO_VEL: Vel = [f64::NAN; 2];

/// The velocity slot of [`Exact`]: a [`Vel`] for Candidate 3, nothing (no
/// bytes) for the other profiles.
trait VelSlot: Copy + Send + Sync {
    /// The profile uses the closing speed.
    const DIRECTIONAL: bool;
    fn new(v: Option<Vel>) -> Self;
    /// The velocity, [`NO_VEL`] when unknown.
    fn get(self) -> Vel;
}

impl VelSlot for () {
    const DIRECTIONAL: bool = false;
    #[inline(always)]
    fn new(_: Option<Vel>) -> Self {}
    #[inline(always)]
    fn get(self) -> Vel {
        NO_VEL
    }
}

impl VelSlot for Vel {
    const DIRECTIONAL: bool = true;
    #[inline(always)]
    fn new(v: Option<Vel>) -> Self {
        v.unwrap_or(NO_VEL)
    }
    #[inline(always)]
    fn get(self) -> Vel {
        self
    }
}

/// Resolve one aircraft for the grid: its geometry, the terms of the exact
/// radius and (Candidate 3) its velocity.
#[inline(always)]
fn resolve_one<V: VelSlot>(profile: Profile, i: usize, state: &AircraftState, params: &Parameters) -> (Geo, Exact<V>) {
    let t = AircraftTerms::resolve_inline(profile, state, params);
    let x = if eligible(state) { t.position[0] } else { f64::NAN };
    let geo = Geo {
        x,
        y: t.position[1],
        base: t.airframe_m * 0.5 + t.localization_m,
        speed_bound: t.speed_bound(),
        interval: t.interval_s,
    };
    let exact = Exact {
        airframe: t.airframe_m,
        localization: t.localization_m,
        speed: t.speed_mps,
        interval: t.interval_s,
        orig: i,
        vel: V::new(t.velocity),
    };
    (geo, exact)
}

/// Cells per size unit across: a cell is `size/KX` wide.
const KX: usize = 8;
/// Cells per size unit up: a cell is `size/KY` high.
const KY: usize = 2;
/// Relative slack of each aircraft's reach in the pre-filter: covers
/// rounding in the reaches and in Candidate 3's closing speed.
const REACH_SLACK: f64 = 1.0 + 1e-9;
/// Absolute slack of each reach: `(h_p + h_q)²` is then at least 4e-300, a
/// normal number, so the relative slack also holds for tiny radii.
const REACH_FLOOR: f64 = 1e-150;
/// Candidates the pre-filter collects before the exact tests run.
const BLOCK: usize = 256;

/// Call `f` once per conflicting pair, in grid order, without collecting.
pub fn scan_each(profile: Profile, states: &[AircraftState], params: &Parameters, f: impl FnMut(Conflict)) {
    with_profile!(profile, |pr| scan_profile(pr, states, params, f))
}

/// [`scan`] on every core (feature `sim`, rayon): the same pairs in the same
/// order. The grid is built once; its rows are split into chunks, each
/// searched as [`scan_each`] does and collected in row order.
#[cfg(feature = "sim")]
#[cfg_attr(docsrs, doc(cfg(feature = "sim")))]
pub fn par_scan(profile: Profile, states: &[AircraftState], params: &Parameters) -> Vec<Conflict> {
    fn each<V: VelSlot>(profile: Profile, states: &[AircraftState], params: &Parameters) -> Vec<Conflict> {
        par_profile::<V, _>(profile, states, params, |g, rows, block| {
            let mut out = Vec::new();
            g.search_rows(rows, block, &mut |c| out.push(c));
            out
        })
        .into_iter()
        .flatten()
        .collect()
    }
    with_profile!(profile, |pr| if pr.uses_direction() {
        each::<Vel>(pr, states, params)
    } else {
        each::<()>(pr, states, params)
    })
}

/// The number of conflicting pairs, on every core (feature `sim`, rayon):
/// `scan(..).len()` without collecting.
#[cfg(feature = "sim")]
#[cfg_attr(docsrs, doc(cfg(feature = "sim")))]
pub fn par_count(profile: Profile, states: &[AircraftState], params: &Parameters) -> usize {
    fn each<V: VelSlot>(profile: Profile, states: &[AircraftState], params: &Parameters) -> usize {
        par_profile::<V, _>(profile, states, params, |g, rows, block| {
            let mut n = 0usize;
            g.search_rows(rows, block, &mut |_| n += 1);
            n
        })
        .into_iter()
        .sum()
    }
    with_profile!(profile, |pr| if pr.uses_direction() {
        each::<Vel>(pr, states, params)
    } else {
        each::<()>(pr, states, params)
    })
}

/// Build the grid, then run `each` over chunks of rows in parallel; the
/// results in row order.
#[cfg(feature = "sim")]
#[inline(always)]
fn par_profile<V: VelSlot, T: Send>(
    profile: Profile,
    states: &[AircraftState],
    params: &Parameters,
    each: impl Fn(&Grid<V>, core::ops::Range<usize>, &mut [u8; BLOCK]) -> T + Sync,
) -> Vec<T> {
    use rayon::prelude::*;
    let Some(g) = Grid::<V>::build(profile, states, params, Exec::Parallel) else { return Vec::new() };
    // A few chunks per thread, so that work stealing evens out dense rows.
    let chunks = (4 * rayon::current_num_threads()).clamp(1, g.ny);
    (0..chunks)
        .into_par_iter()
        .map(|c| {
            let rows = (c * g.ny / chunks)..((c + 1) * g.ny / chunks);
            let mut block = [0u8; BLOCK];
            each(&g, rows, &mut block)
        })
        .collect()
}

/// [`scan_each`] for one profile; forced inline so that each arm of the
/// dispatch is compiled for a constant profile.
#[inline(always)]
fn scan_profile(profile: Profile, states: &[AircraftState], params: &Parameters, f: impl FnMut(Conflict)) {
    if profile.uses_direction() {
        scan_with::<Vel>(profile, states, params, f)
    } else {
        scan_with::<()>(profile, states, params, f)
    }
}

/// [`scan_profile`] with Candidate 3's velocity slot `V`.
#[inline(always)]
fn scan_with<V: VelSlot>(profile: Profile, states: &[AircraftState], params: &Parameters, mut f: impl FnMut(Conflict)) {
    if let Some(g) = Grid::<V>::build(profile, states, params, Exec::Sequential) {
        let mut block = [0u8; BLOCK];
        g.search_rows(0..g.ny, &mut block, &mut f);
    }
}

/// The fleet of one profile sorted into cells, in struct-of-arrays form.
struct Grid<V> {
    /// Position and reach (slacked) per aircraft, grid order.
    xs: Vec<f64>,
    ys: Vec<f64>,
    hs: Vec<f64>,
    exact: Vec<Exact<V>>,
    /// Cell start offsets, row-major, `nx·ny + 1` entries.
    start: Vec<usize>,
    nx: usize,
    ny: usize,
    x0: f64,
    y0: f64,
    w: f64,
    hgt: f64,
    /// The largest reach.
    h_max: f64,
    /// Absolute slack for rounding in coordinates (m).
    slack: f64,
}

/// How the build runs its two per-aircraft passes (resolve, gather).
#[derive(Clone, Copy, PartialEq)]
enum Exec {
    Sequential,
    /// On rayon's threads (feature `sim`).
    #[cfg(feature = "sim")]
    Parallel,
}

impl<V: VelSlot> Grid<V> {
    /// Resolve each aircraft once and sort the eligible ones into cells;
    /// `None` when fewer than two take part.
    #[inline(always)]
    fn build(profile: Profile, states: &[AircraftState], params: &Parameters, exec: Exec) -> Option<Self> {
        // Pass 1, in input order: each aircraft resolved once, for this profile.
        let (mut geo, exact_in): (Vec<Geo>, Vec<Exact<V>>) = match exec {
            Exec::Sequential => {
                let (mut geo, mut exact) = (Vec::with_capacity(states.len()), Vec::with_capacity(states.len()));
                for (i, s) in states.iter().enumerate() {
                    let (g, e) = resolve_one(profile, i, s, params);
                    geo.push(g);
                    exact.push(e);
                }
                (geo, exact)
            }
            #[cfg(feature = "sim")]
            Exec::Parallel => {
                use rayon::prelude::*;
                // The closure is compiled once for every profile: dispatch inside.
                states
                    .par_iter()
                    .enumerate()
                    .map(|(i, s)| with_profile!(profile, |pr| resolve_one(pr, i, s, params)))
                    .unzip()
            }
        };

        // The fleet's largest interval and bounding box, over the eligible
        // (maxima and minima: the same in any order, so also in parallel).
        type Extent = (usize, f64, f64, f64, f64, f64);
        const NONE: Extent = (0, 0.0, f64::MAX, f64::MIN, f64::MAX, f64::MIN);
        let add = |(m, dt, x0, x1, y0, y1): Extent, g: &Geo| {
            (m + 1, dt.max(g.interval), x0.min(g.x), x1.max(g.x), y0.min(g.y), y1.max(g.y))
        };
        let (m, dt_max, x0, x1, y0, y1) = match exec {
            Exec::Sequential => geo.iter().filter(|g| !g.x.is_nan()).fold(NONE, add),
            #[cfg(feature = "sim")]
            Exec::Parallel => {
                use rayon::prelude::*;
                let merge = |a: Extent, b: Extent| {
                    (a.0 + b.0, a.1.max(b.1), a.2.min(b.2), a.3.max(b.3), a.4.min(b.4), a.5.max(b.5))
                };
                geo.par_iter().filter(|g| !g.x.is_nan()).fold(|| NONE, add).reduce(|| NONE, merge)
            }
        };
        if m < 2 {
            return None;
        }
        // Per-aircraft reach `h = d/2 + ε + V̂·Δt_max` (V̂ = speed, or |v| when
        // larger): every pair radius is at most `h_i + h_j`. Stored in `base`.
        let reach = |g: &mut Geo| {
            g.base = (g.base + g.speed_bound * dt_max) * REACH_SLACK + REACH_FLOOR;
            g.base
        };
        let h_max = match exec {
            Exec::Sequential => geo.iter_mut().filter(|g| !g.x.is_nan()).map(reach).fold(0.0f64, f64::max),
            #[cfg(feature = "sim")]
            Exec::Parallel => {
                use rayon::prelude::*;
                geo.par_iter_mut().filter(|g| !g.x.is_nan()).map(reach).reduce(|| 0.0f64, f64::max)
            }
        };
        let (ex, ey) = (x1 - x0, y1 - y0);
        let mag = x0.abs().max(x1.abs()).max(y0.abs()).max(y1.abs());
        // Slack for rounding in the coordinates and the cell index.
        let slack = mag * 1e-12 + 1e-9;
        // The largest search radius: every conflicting pair is closer.
        let size = 2.0 * h_max * (1.0 + 1e-12) + slack;
        let (mut w, mut hgt) = (size / KX as f64, size / KY as f64);
        let cap = (4 * m + 16) as f64;
        let (nx, ny) = if !(ex.is_finite() && ey.is_finite() && w.is_finite() && hgt.is_finite() && w > 0.0) {
            (1, 1)
        } else {
            loop {
                let fx = libm::floor(ex / w) + 1.0;
                let fy = libm::floor(ey / hgt) + 1.0;
                if fx * fy <= cap {
                    break (fx as usize, fy as usize);
                }
                let grow = libm::sqrt(fx * fy / cap) * 1.01;
                w *= grow;
                hgt *= grow;
            }
        };
        let key = |g: &Geo| (((g.y - y0) / hgt) as usize).min(ny - 1) * nx + (((g.x - x0) / w) as usize).min(nx - 1);

        // Counting sort into cells, row-major: cell start offsets and the
        // permutation (no per-cell vectors). `start[k]` counts up to the end
        // of cell k; placing the aircraft from the last down moves it back
        // to the start, keeping input order within a cell.
        let cells = nx * ny;
        let mut start = vec![0usize; cells + 1];
        for g in geo.iter().filter(|g| !g.x.is_nan()) {
            start[key(g)] += 1;
        }
        for c in 1..cells {
            start[c] += start[c - 1];
        }
        start[cells] = m;
        let mut order = vec![0usize; m];
        for (t, g) in geo.iter().enumerate().rev().filter(|(_, g)| !g.x.is_nan()) {
            let k = key(g);
            start[k] -= 1;
            order[start[k]] = t;
        }

        // The gather, in grid order: `order` is a random permutation of the
        // fleet, so each aircraft's values are read once.
        let gather = |t: usize| {
            let g = &geo[t];
            (g.x, g.y, g.base, exact_in[t])
        };
        let (xs, ys, hs, exact) = match exec {
            Exec::Sequential => {
                let (mut xs, mut ys, mut hs) = (Vec::with_capacity(m), Vec::with_capacity(m), Vec::with_capacity(m));
                let mut exact = Vec::with_capacity(m);
                for &t in &order {
                    let (x, y, h, e) = gather(t);
                    xs.push(x);
                    ys.push(y);
                    hs.push(h);
                    exact.push(e);
                }
                (xs, ys, hs, exact)
            }
            #[cfg(feature = "sim")]
            Exec::Parallel => {
                use rayon::prelude::*;
                let (xs, (ys, (hs, exact))) = order
                    .par_iter()
                    .map(|&t| {
                        let (x, y, h, e) = gather(t);
                        (x, (y, (h, e)))
                    })
                    .unzip();
                (xs, ys, hs, exact)
            }
        };
        Some(Grid { xs, ys, hs, exact, start, nx, ny, x0, y0, w, hgt, h_max, slack })
    }

    /// Every conflicting pair whose lower-ordered aircraft lies in cell rows
    /// `rows`, in grid order.
    #[inline(always)]
    fn search_rows(&self, rows: core::ops::Range<usize>, block: &mut [u8; BLOCK], f: &mut impl FnMut(Conflict)) {
        let Grid { xs, ys, hs, exact, start, nx, ny, x0, y0, w, hgt, h_max, slack } = self;
        let (nx, ny, x0, y0, w, hgt, h_max, slack) = (*nx, *ny, *x0, *y0, *w, *hgt, *h_max, *slack);
        // Slices by value in the closures below (`move`): their lengths stay
        // in registers instead of being reloaded after each call of `f`.
        // All cut to one length, so that one bounds check covers them all.
        let n = xs.len();
        let (xs, ys, hs): (&[f64], &[f64], &[f64]) = (xs, &ys[..n], &hs[..n]);
        let exact: &[Exact<V>] = &exact[..n];
        let col = |x: f64| (((x - x0) / w) as usize).min(nx - 1);
        let row = |y: f64| (((y - y0) / hgt) as usize).min(ny - 1);

        // The exact test of one pair that passed the pre-filter.
        let mut test = move |p: usize, q: usize| {
            // The same operations as `distance_m`: bit-identical distance.
            let dx = xs[q] - xs[p];
            let dy = ys[q] - ys[p];
            let d2 = dx * dx + dy * dy;
            let (ep, eq) = (&exact[p], &exact[q]);
            // Same operations, in the same order, as `combine`: bit-identical radius.
            let interval = if eq.interval > ep.interval { eq.interval } else { ep.interval };
            let static_m = (ep.airframe + eq.airframe) * 0.5 + (ep.localization + eq.localization);
            // Candidate 3 with both velocities known (a known one is not NaN).
            // A constant of the type, not a captured flag: the closures are
            // compiled once per slot type, each without the other's branch.
            let (vp, vq) = (ep.vel.get(), eq.vel.get());
            let r = if V::DIRECTIONAL && !vp[0].is_nan() && !vq[0].is_nan() {
                // `closing_speed`: swapping the two aircraft negates both
                // differences, so every product, and the result, is the same.
                let dvx = vq[0] - vp[0];
                let dvy = vq[1] - vp[1];
                let dot = dx * dvx + dy * dvy;
                if d2 > 0.0 && (0.0..=f64::MAX).contains(&dot) {
                    // Receding or level: `s = -dot/|Δp|` is finite and ≤ 0,
                    // so the mobility term is exactly 0 (no root, no division).
                    static_m + 0.0
                } else {
                    let s = if d2 > 0.0 { line_of_sight_speed(dot, d2) } else { libm::sqrt(dvx * dvx + dvy * dvy) };
                    if (-f64::MAX..=f64::MAX).contains(&s) {
                        static_m + (if s > 0.0 { s } else { 0.0 }) * interval
                    } else {
                        static_m + (ep.speed + eq.speed) * interval
                    }
                }
            } else {
                static_m + (ep.speed + eq.speed) * interval
            };
            if d2 > r * r * (1.0 + 1e-9) {
                return;
            }
            let d = libm::sqrt(d2);
            if d < r {
                let (i, j) = if ep.orig < eq.orig { (ep.orig, eq.orig) } else { (eq.orig, ep.orig) };
                f(Conflict { i, j, distance_m: d, radius_m: r });
            }
        };

        for iy in rows {
            for id in iy * nx..(iy + 1) * nx {
                for p in start[id]..start[id + 1] {
                    // Aircraft p only needs to look as far as `h_p + max h`.
                    let (xp, yp, rp) = (xs[p], ys[p], (hs[p] + h_max) * (1.0 + 1e-12) + slack);
                    let (c_lo, c_hi) = (col(xp - rp), col(xp + rp));
                    // Row `iy`: the rest of the own cell and the cells to its
                    // right, one run. The rows above, each cut to the chord of
                    // the disc of radius `rp` at its lower edge: one run each.
                    // One loop for both, so the run's code is written (and
                    // compiled) once, in line.
                    for r in iy..=row(yp + rp).max(iy) {
                        let (lo, hi) = if r == iy {
                            (p + 1, start[iy * nx + c_hi + 1])
                        } else {
                            let gap = (y0 + r as f64 * hgt) - yp - slack;
                            let (a, b) = if gap > 0.0 {
                                if gap >= rp {
                                    break;
                                }
                                // (r - g)(r + g): no overflow to ∞ - ∞; an infinite chord is every column.
                                let e = libm::sqrt((rp - gap) * (rp + gap)) * (1.0 + 1e-12) + slack;
                                (col(xp - e), col(xp + e))
                            } else {
                                (c_lo, c_hi)
                            };
                            (start[r * nx + a], start[r * nx + b + 1])
                        };
                        // The pre-filter `d² ≤ (h_p + h_q)²` over the run
                        // `lo..hi`, branch-free into a block of indices; then
                        // the exact test for those.
                        let hp = hs[p];
                        let mut lo = lo;
                        while lo < hi {
                            let end = hi.min(lo + BLOCK);
                            let mut k = 0usize;
                            let (xr, yr, hr) = (&xs[lo..end], &ys[lo..end], &hs[lo..end]);
                            let (xc, yc, hc) = (xr.chunks_exact(4), yr.chunks_exact(4), hr.chunks_exact(4));
                            let (xt, yt, ht) = (xc.remainder(), yc.remainder(), hc.remainder());
                            // Offsets from `lo` are below BLOCK = 256: one byte each.
                            let mut base = 0u8;
                            for ((xc, yc), hc) in xc.zip(yc).zip(hc) {
                                let mut m = [false; 4];
                                for l in 0..4 {
                                    let dx = xc[l] - xp;
                                    let dy = yc[l] - yp;
                                    let s = hp + hc[l];
                                    m[l] = dx * dx + dy * dy <= s * s;
                                }
                                // Most chunks hold no candidate: skip the four stores.
                                if m != [false; 4] {
                                    for (l, &b) in m.iter().enumerate() {
                                        block[k % BLOCK] = base.wrapping_add(l as u8);
                                        k += usize::from(b);
                                    }
                                }
                                base = base.wrapping_add(4);
                            }
                            for (l, ((&x, &y), &h)) in xt.iter().zip(yt).zip(ht).enumerate() {
                                let dx = x - xp;
                                let dy = y - yp;
                                let s = hp + h;
                                block[k % BLOCK] = base.wrapping_add(l as u8);
                                k += usize::from(dx * dx + dy * dy <= s * s);
                            }
                            for &off in &block[..k] {
                                test(p, lo + usize::from(off));
                            }
                            lo = end;
                        }
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::evaluation::radius::tests::any_state;
    use crate::evaluation::state::Source;
    use proptest::prelude::*;

    fn sorted(mut v: Vec<Conflict>) -> Vec<(usize, usize, u64, u64)> {
        v.sort_by_key(|c| (c.i, c.j));
        v.iter().map(|c| (c.i, c.j, c.distance_m.to_bits(), c.radius_m.to_bits())).collect()
    }

    fn fleet_strategy() -> impl Strategy<Value = (Vec<AircraftState>, f64)> {
        (prop::collection::vec((any_state(), 0.0..1.0f64, 0.0..1.0f64, 0u8..20), 0..150), 1.0..3000.0f64).prop_map(
            |(v, side)| {
                let states = v
                    .into_iter()
                    .map(|(mut s, x, y, tag)| {
                        s.position.value.east_m = x * side;
                        s.position.value.north_m = y * side;
                        match tag {
                            0 => s.airborne = false,
                            1 => s.position.value.east_m = f64::NAN,
                            2 => s.position.value.north_m = f64::INFINITY,
                            // Duplicates on a cell boundary and exact same points.
                            3 => s.position.value.east_m = 0.0,
                            _ => {}
                        }
                        s
                    })
                    .collect();
                (states, side)
            },
        )
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(300))]

        #[test]
        fn grid_equals_brute_force((states, _side) in fleet_strategy(),
                                   pr in prop::sample::select(Profile::ALL.to_vec())) {
            let p = Parameters::default();
            let g = sorted(scan(pr, &states, &p));
            let b = sorted(brute_force(pr, &states, &p));
            prop_assert_eq!(g, b);
        }
    }

    #[cfg(feature = "sim")]
    proptest! {
        #![proptest_config(ProptestConfig::with_cases(100))]

        #[test]
        fn parallel_equals_sequential((states, _side) in fleet_strategy(),
                                      pr in prop::sample::select(Profile::ALL.to_vec())) {
            let p = Parameters::default();
            let bits = |v: Vec<Conflict>| -> Vec<(usize, usize, u64, u64)> {
                v.iter().map(|c| (c.i, c.j, c.distance_m.to_bits(), c.radius_m.to_bits())).collect()
            };
            let s = scan(pr, &states, &p);
            prop_assert_eq!(par_count(pr, &states, &p), s.len());
            // Same pairs, same order.
            prop_assert_eq!(bits(par_scan(pr, &states, &p)), bits(s));
        }
    }

    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> f64 {
            self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
            ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    #[test]
    fn dense_fleet_equals_brute_force() {
        let mut rng = Rng(42);
        let states: Vec<AircraftState> = (0..1500)
            .map(|_| {
                let v = 5.0 + 40.0 * rng.next();
                let th = core::f64::consts::TAU * rng.next();
                AircraftState::at(2000.0 * rng.next(), 2000.0 * rng.next(), Source::Truth)
                    .with_airframe(7.5 * rng.next(), false, Source::Truth)
                    .with_sigma_h(1.9, Source::Truth)
                    .with_speed(v, Source::Truth)
                    .with_velocity(v * libm::cos(th), v * libm::sin(th), Source::Truth)
                    .with_interval(1.0, Source::Truth)
            })
            .collect();
        let p = Parameters::default();
        for pr in Profile::ALL {
            let b = brute_force(pr, &states, &p);
            assert!(!b.is_empty(), "{pr:?}: the test needs conflicts");
            assert_eq!(sorted(scan(pr, &states, &p)), sorted(b), "{pr:?}");
            #[cfg(feature = "sim")]
            {
                assert_eq!(par_scan(pr, &states, &p), scan(pr, &states, &p), "{pr:?}");
                assert_eq!(par_count(pr, &states, &p), scan(pr, &states, &p).len(), "{pr:?}");
            }
        }
    }

    #[test]
    fn extreme_spreads() {
        let p = Parameters::default();
        let s = |x: f64, y: f64| AircraftState::at(x, y, Source::Truth);
        // Huge coordinates: grid degenerates to few cells, still exact.
        let states = [s(-1e300, 0.0), s(1e300, 0.0), s(0.0, 0.0), s(1.0, 0.0), s(0.0, 1e-300)];
        for pr in Profile::ALL {
            assert_eq!(sorted(scan(pr, &states, &p)), sorted(brute_force(pr, &states, &p)));
        }
        // A long line: the cell cap bounds memory.
        let line: Vec<AircraftState> = (0..1000).map(|i| s(i as f64 * 1e5, 0.0)).collect();
        assert!(scan(Profile::Mac, &line, &p).is_empty());
        assert!(scan(Profile::Mac, &[], &p).is_empty());
        assert!(scan(Profile::Mac, &[s(0.0, 0.0)], &p).is_empty());
        let two = [s(0.0, 0.0), s(1.0, 0.0)];
        assert_eq!(scan(Profile::Mac, &two, &p).len(), 1);
    }
}
