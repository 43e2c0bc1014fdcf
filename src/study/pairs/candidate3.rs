//! Candidate 3's verdict: the closed form of its smallest margin, and the bounds that decide most pairs first.

use crate::evaluation::encounter::candidate3_root;

/// Candidate 3's lower bound decides a pair only when above this (m) plus
/// the relative slack times the magnitudes involved: far above the rounding
/// of the bound and of the closed form (a few ulps of those magnitudes).
pub(super) const LOWER_BOUND_ABSOLUTE_SLACK: f64 = 1e-6;
/// Relative slack of Candidate 3's lower bound.
pub(super) const LOWER_BOUND_RELATIVE_SLACK: f64 = 1e-9;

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
pub(super) fn candidate3_quickly_violated(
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
pub(super) fn approximate_root(kappa: f64) -> f64 {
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
pub(super) fn candidate3_lower_bound(line_miss: f64, w: f64, delta: f64, dt: f64, a: f64, d_min: f64) -> f64 {
    if w <= 0.0 {
        return d_min - a - dt * delta;
    }
    let k = dt * w;
    let m = line_miss;
    let g = if k <= m { m - 0.5 * k } else { 4.5 * k * m / (m + 2.0 * k) - k };
    g - a - dt * delta
}

/// Real roots of `u³ + P·u − Q = 0` for `P ≤ 0` (Cardano / Viète).
pub(super) fn depressed_cubic_roots(p: f64, q: f64, out: &mut [f64; 3]) {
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
