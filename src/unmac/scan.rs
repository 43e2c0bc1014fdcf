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
//! all-pairs. `par_scan` and `par_count` (feature `sim`) split the rows
//! over rayon's threads and give the same pairs in the same order.

use alloc::vec;
use alloc::vec::Vec;

use super::params::Parameters;
use super::radius::{AircraftTerms, Profile, distance_m, pair_radius, with_profile};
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

/// Per-aircraft terms of the exact radius, in grid order (the pre-filter
/// reads only `xs`, `ys` and `hs`).
#[derive(Clone, Copy)]
struct Exact {
    airframe: f64,
    localization: f64,
    speed: f64,
    interval: f64,
    /// Velocity (Candidate 3 with a known velocity; else unused).
    vx: f64,
    vy: f64,
    /// Index into the input slice.
    orig: usize,
    /// Candidate 3 with a known velocity: the radius needs the closing speed.
    directional: bool,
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
pub fn par_scan(profile: Profile, states: &[AircraftState], params: &Parameters) -> Vec<Conflict> {
    with_profile!(profile, |pr| par_profile(pr, states, params, |g, rows, block| {
        let mut out = Vec::new();
        g.search_rows(pr, rows, block, &mut |c| out.push(c));
        out
    })
    .into_iter()
    .flatten()
    .collect())
}

/// The number of conflicting pairs, on every core (feature `sim`, rayon):
/// `scan(..).len()` without collecting.
#[cfg(feature = "sim")]
pub fn par_count(profile: Profile, states: &[AircraftState], params: &Parameters) -> usize {
    with_profile!(profile, |pr| par_profile(pr, states, params, |g, rows, block| {
        let mut n = 0usize;
        g.search_rows(pr, rows, block, &mut |_| n += 1);
        n
    })
    .into_iter()
    .sum())
}

/// Build the grid, then run `each` over chunks of rows in parallel; the
/// results in row order.
#[cfg(feature = "sim")]
#[inline(always)]
fn par_profile<T: Send>(
    profile: Profile,
    states: &[AircraftState],
    params: &Parameters,
    each: impl Fn(&Grid, core::ops::Range<usize>, &mut [u8; BLOCK]) -> T + Sync,
) -> Vec<T> {
    use rayon::prelude::*;
    let Some(g) = Grid::build(profile, states, params) else { return Vec::new() };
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
fn scan_profile(profile: Profile, states: &[AircraftState], params: &Parameters, mut f: impl FnMut(Conflict)) {
    if let Some(g) = Grid::build(profile, states, params) {
        let mut block = [0u8; BLOCK];
        g.search_rows(profile, 0..g.ny, &mut block, &mut f);
    }
}

/// The fleet of one profile sorted into cells, in struct-of-arrays form.
struct Grid {
    /// Position, reach (slacked) and search radius per aircraft, grid order.
    xs: Vec<f64>,
    ys: Vec<f64>,
    hs: Vec<f64>,
    rs: Vec<f64>,
    exact: Vec<Exact>,
    /// Cell start offsets, row-major, `nx·ny + 1` entries.
    start: Vec<usize>,
    nx: usize,
    ny: usize,
    x0: f64,
    y0: f64,
    w: f64,
    hgt: f64,
    /// Absolute slack for rounding in coordinates (m).
    slack: f64,
}

impl Grid {
    /// Resolve each eligible aircraft once and sort them into cells;
    /// `None` when fewer than two aircraft take part.
    #[inline(always)]
    fn build(profile: Profile, states: &[AircraftState], params: &Parameters) -> Option<Self> {
        let ids: Vec<usize> = (0..states.len()).filter(|&i| eligible(&states[i])).collect();
        let n = ids.len();
        if n < 2 {
            return None;
        }
        // Each aircraft resolved once, for this profile.
        let terms: Vec<AircraftTerms> =
            ids.iter().map(|&i| AircraftTerms::resolve_inline(profile, &states[i], params)).collect();

        // Per-aircraft reach `h = d/2 + ε + V̂·Δt_max` (V̂ = speed, or |v| when
        // larger): every pair radius is at most `h_i + h_j`.
        let dt_max = terms.iter().fold(0.0f64, |m, t| m.max(t.interval_s));
        let reach: Vec<f64> = terms
            .iter()
            .map(|t| (t.airframe_m * 0.5 + t.localization_m + t.speed_bound() * dt_max) * REACH_SLACK + REACH_FLOOR)
            .collect();
        let h_max = reach.iter().fold(0.0f64, |m, &h| m.max(h));
        let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
        for t in &terms {
            x0 = x0.min(t.position[0]);
            x1 = x1.max(t.position[0]);
            y0 = y0.min(t.position[1]);
            y1 = y1.max(t.position[1]);
        }
        let (ex, ey) = (x1 - x0, y1 - y0);
        let mag = x0.abs().max(x1.abs()).max(y0.abs()).max(y1.abs());
        // Slack for rounding in the coordinates and the cell index.
        let slack = mag * 1e-12 + 1e-9;
        // The largest search radius: every conflicting pair is closer.
        let size = 2.0 * h_max * (1.0 + 1e-12) + slack;
        let (mut w, mut hgt) = (size / KX as f64, size / KY as f64);
        let cap = (4 * n + 16) as f64;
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
        let col = |x: f64| (((x - x0) / w) as usize).min(nx - 1);
        let row = |y: f64| (((y - y0) / hgt) as usize).min(ny - 1);

        // Counting sort into cells, row-major: cell start offsets and the
        // permutation (no per-cell vectors).
        let cells = nx * ny;
        let mut start = vec![0usize; cells + 1];
        let keys: Vec<usize> = terms.iter().map(|t| row(t.position[1]) * nx + col(t.position[0])).collect();
        for &k in &keys {
            start[k + 1] += 1;
        }
        for c in 0..cells {
            start[c + 1] += start[c];
        }
        let mut fill = start.clone();
        let mut order = vec![0usize; n];
        for (t, &k) in keys.iter().enumerate() {
            order[fill[k]] = t;
            fill[k] += 1;
        }
        drop(fill);
        drop(keys);

        // One gather pass in grid order: `order` is a random permutation of
        // the fleet, so each aircraft's terms are read once (five separate
        // gathers cost five cache misses per aircraft).
        let directional = profile.uses_direction();
        let (mut xs, mut ys, mut hs, mut rs) =
            (Vec::with_capacity(n), Vec::with_capacity(n), Vec::with_capacity(n), Vec::with_capacity(n));
        let mut exact: Vec<Exact> = Vec::with_capacity(n);
        for &t in &order {
            let (term, h) = (&terms[t], reach[t]);
            xs.push(term.position[0]);
            ys.push(term.position[1]);
            hs.push(h);
            // Aircraft p only needs to look as far as `h_p + max h`.
            rs.push((h + h_max) * (1.0 + 1e-12) + slack);
            let v = if directional { term.velocity } else { None };
            let [vx, vy] = v.unwrap_or([0.0; 2]);
            exact.push(Exact {
                airframe: term.airframe_m,
                localization: term.localization_m,
                speed: term.speed_mps,
                interval: term.interval_s,
                vx,
                vy,
                orig: ids[t],
                directional: v.is_some(),
            });
        }
        Some(Grid { xs, ys, hs, rs, exact, start, nx, ny, x0, y0, w, hgt, slack })
    }

    /// Every conflicting pair whose lower-ordered aircraft lies in cell rows
    /// `rows`, in grid order.
    #[inline(always)]
    fn search_rows(
        &self,
        profile: Profile,
        rows: core::ops::Range<usize>,
        block: &mut [u8; BLOCK],
        f: &mut impl FnMut(Conflict),
    ) {
        let Grid { xs, ys, hs, rs, exact, start, nx, ny, x0, y0, w, hgt, slack } = self;
        let (nx, ny, x0, y0, w, hgt, slack) = (*nx, *ny, *x0, *y0, *w, *hgt, *slack);
        let col = |x: f64| (((x - x0) / w) as usize).min(nx - 1);
        let row = |y: f64| (((y - y0) / hgt) as usize).min(ny - 1);
        let directional = profile.uses_direction();

        // The exact test of one pair that passed the pre-filter.
        let mut test = |p: usize, q: usize| {
            // The same operations as `distance_m`: bit-identical distance.
            let dx = xs[q] - xs[p];
            let dy = ys[q] - ys[p];
            let d2 = dx * dx + dy * dy;
            let (ep, eq) = (&exact[p], &exact[q]);
            // Same operations, in the same order, as `combine`: bit-identical radius.
            let interval = if eq.interval > ep.interval { eq.interval } else { ep.interval };
            let static_m = (ep.airframe + eq.airframe) * 0.5 + (ep.localization + eq.localization);
            let r = if directional && ep.directional && eq.directional {
                // `closing_speed`: swapping the two aircraft negates both
                // differences, so every product, and the result, is the same.
                let dvx = eq.vx - ep.vx;
                let dvy = eq.vy - ep.vy;
                let dot = dx * dvx + dy * dvy;
                if d2 > 0.0 && (0.0..=f64::MAX).contains(&dot) {
                    // Receding or level: `s = -dot/|Δp|` is finite and ≤ 0,
                    // so the mobility term is exactly 0 (no root, no division).
                    static_m + 0.0
                } else {
                    let s = if d2 > 0.0 { -dot / libm::sqrt(d2) } else { libm::sqrt(dvx * dvx + dvy * dvy) };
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

        // The pre-filter `d² ≤ (h_p + h_q)²` over a run of candidates `lo..hi`,
        // branch-free into a block of indices; then the exact test for those.
        let mut run = |p: usize, lo: usize, hi: usize| {
            let (xp, yp, hp) = (xs[p], ys[p], hs[p]);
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
        };

        for iy in rows {
            for id in iy * nx..(iy + 1) * nx {
                for p in start[id]..start[id + 1] {
                    let (xp, yp, rp) = (xs[p], ys[p], rs[p]);
                    let (c_lo, c_hi) = (col(xp - rp), col(xp + rp));
                    // The rest of the own cell and the cells to its right: one run.
                    run(p, p + 1, start[iy * nx + c_hi + 1]);
                    // The rows above, each cut to the chord of the disc of
                    // radius `rp` at its lower edge: one run each.
                    for r in (iy + 1)..=row(yp + rp) {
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
                        run(p, start[r * nx + a], start[r * nx + b + 1]);
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::unmac::radius::tests::any_state;
    use crate::unmac::state::Source;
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
