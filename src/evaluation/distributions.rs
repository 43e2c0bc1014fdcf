//! The paper's densities of the three radius terms (its Section IV), for the
//! simulator and for checking the evaluator against the paper's figures.
//!
//! - [`AirframeHalfSum`]: `(d_i + d_j)/2` with `d ~ U[0, AF_max]`: the
//!   triangle density of eq. (AF).
//! - [`HalfNormalSum`]: `ε_i + ε_j` with `ε = |X|`, `X ~ N(0, σ²)`: the erf
//!   density of eq. (loc); cdf by Simpson integration, quantile by bisection.
//! - [`SpeedCategory`] / [`MobilityMixture`]: `(V_i + V_j)·Δt` with
//!   `V ~ N(V_c, σ_v²)`, `σ_v = (V_max − V_c)/3`, categories uniform.

use core::f64::consts::{FRAC_2_SQRT_PI, SQRT_2};

/// `√(2/π)`.
const SQRT_2_OVER_PI: f64 = FRAC_2_SQRT_PI / SQRT_2;

/// Composite Simpson's rule over `[a, b]` with `n` (even) panels.
fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let n = n + n % 2;
    let h = (b - a) / n as f64;
    let mut s = f(a) + f(b);
    for k in 1..n {
        s += f(a + h * k as f64) * if k % 2 == 1 { 4.0 } else { 2.0 };
    }
    s * h / 3.0
}

/// Smallest `x` in `[lo, hi]` with `cdf(x) >= p`, by bisection (to 1e-12 relative).
fn bisect(cdf: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64, p: f64) -> f64 {
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi || hi - lo <= 1e-12 * hi {
            break;
        }
        if cdf(mid) < p { lo = mid } else { hi = mid }
    }
    0.5 * (lo + hi)
}

/// Standard normal cdf.
pub fn normal_cdf(z: f64) -> f64 {
    0.5 * libm::erfc(-z / SQRT_2)
}

/// Standard normal density.
pub fn normal_pdf(z: f64) -> f64 {
    libm::exp(-0.5 * z * z) / libm::sqrt(2.0 * core::f64::consts::PI)
}

/// A probability, or `None`.
fn probability(p: f64) -> Option<f64> {
    (p.is_finite() && (0.0..=1.0).contains(&p)).then_some(p)
}

/// `(d_i + d_j)/2` for `d_i, d_j ~ U[0, AF_max]`: the triangle density of eq. (AF).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AirframeHalfSum {
    /// `AF_max` (m).
    pub max_m: f64,
}

impl AirframeHalfSum {
    /// The paper's: `AF_max = 7.5 m`.
    pub const PAPER: Self = Self { max_m: 7.5 };

    /// Density at `x` (m): `x/(AF²/4)` on `(0, AF/2)`, `(AF − x)/(AF²/4)` on `[AF/2, AF)`.
    pub fn pdf(&self, x: f64) -> f64 {
        let a = self.max_m;
        let q = a * a / 4.0;
        if x > 0.0 && x < a / 2.0 {
            x / q
        } else if x >= a / 2.0 && x < a {
            (a - x) / q
        } else {
            0.0
        }
    }

    /// Distribution function.
    pub fn cdf(&self, x: f64) -> f64 {
        let m = self.max_m / 2.0;
        if x <= 0.0 {
            0.0
        } else if x <= m {
            x * x / (2.0 * m * m)
        } else if x < 2.0 * m {
            let r = 2.0 * m - x;
            1.0 - r * r / (2.0 * m * m)
        } else {
            1.0
        }
    }

    /// Mean, `AF_max/2`.
    pub fn mean(&self) -> f64 {
        self.max_m / 2.0
    }

    /// Quantile; `None` unless `0 ≤ p ≤ 1`.
    pub fn quantile(&self, p: f64) -> Option<f64> {
        let p = probability(p)?;
        let m = self.max_m / 2.0;
        Some(if p <= 0.5 { m * libm::sqrt(2.0 * p) } else { 2.0 * m - m * libm::sqrt(2.0 * (1.0 - p)) })
    }
}

/// `ε_i + ε_j` with `ε = |X|`, `X ~ N(0, σ²)` independent: eq. (loc).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HalfNormalSum {
    sigma_i: f64,
    sigma_j: f64,
}

impl HalfNormalSum {
    /// `None` unless both σ are finite and non-negative.
    pub fn new(sigma_i: f64, sigma_j: f64) -> Option<Self> {
        let ok = |s: f64| s.is_finite() && s >= 0.0;
        (ok(sigma_i) && ok(sigma_j)).then_some(Self { sigma_i, sigma_j })
    }

    /// Both aircraft at `3σ = three_sigma_m` (the paper's GPS table).
    pub fn from_three_sigma(three_sigma_m: f64) -> Option<Self> {
        Self::new(three_sigma_m / 3.0, three_sigma_m / 3.0)
    }

    /// `√(σ_i² + σ_j²)`.
    fn s(&self) -> f64 {
        libm::sqrt(self.sigma_i * self.sigma_i + self.sigma_j * self.sigma_j)
    }

    /// Density at `x` (m), eq. (loc):
    /// `√(2/π)/s · exp(−x²/2s²) · [erf(σ_i x/(√2 σ_j s)) + erf(σ_j x/(√2 σ_i s))]`.
    /// With one σ zero it is the other's half-normal; with both zero the
    /// distribution is a point mass at 0 and the density is reported as 0.
    pub fn pdf(&self, x: f64) -> f64 {
        if x.is_nan() || x < 0.0 {
            return 0.0;
        }
        let (si, sj) = (self.sigma_i, self.sigma_j);
        if si == 0.0 && sj == 0.0 {
            return 0.0;
        }
        let s = self.s();
        let base = SQRT_2_OVER_PI / s * libm::exp(-x * x / (2.0 * s * s));
        if si == 0.0 || sj == 0.0 {
            return base;
        }
        base * (libm::erf(si * x / (SQRT_2 * sj * s)) + libm::erf(sj * x / (SQRT_2 * si * s)))
    }

    /// Distribution function, by Simpson integration of [`Self::pdf`] (4000 panels).
    pub fn cdf(&self, x: f64) -> f64 {
        if x.is_nan() || x <= 0.0 {
            return if x == 0.0 && self.sigma_i == 0.0 && self.sigma_j == 0.0 { 1.0 } else { 0.0 };
        }
        if self.sigma_i == 0.0 && self.sigma_j == 0.0 {
            return 1.0;
        }
        let hi = x.min(14.0 * self.s()); // beyond 14·s the density is below e^-98
        simpson(|t| self.pdf(t), 0.0, hi, 4000).min(1.0)
    }

    /// Mean, `(σ_i + σ_j)·√(2/π)`.
    pub fn mean(&self) -> f64 {
        (self.sigma_i + self.sigma_j) * SQRT_2_OVER_PI
    }

    /// Mean by integrating `x·pdf(x)` (a check on the density).
    pub fn mean_numeric(&self) -> f64 {
        simpson(|t| t * self.pdf(t), 0.0, 14.0 * self.s(), 8000)
    }

    /// Quantile by bisection on [`Self::cdf`]; `None` unless `0 ≤ p < 1`.
    pub fn quantile(&self, p: f64) -> Option<f64> {
        let p = probability(p).filter(|&p| p < 1.0)?;
        if self.s() == 0.0 {
            return Some(0.0);
        }
        Some(bisect(|x| self.cdf(x), 0.0, 14.0 * self.s(), p))
    }
}

/// A speed category of the paper's Table (from MIT LL's representative UAVs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpeedCategory {
    /// Mean cruise speed `V_c` (m/s).
    pub cruise_mps: f64,
    /// Max airspeed `V_max` (m/s).
    pub max_mps: f64,
}

impl SpeedCategory {
    /// Categories 1–4.
    pub const PAPER: [SpeedCategory; 4] = [
        SpeedCategory { cruise_mps: 12.9, max_mps: 20.6 },
        SpeedCategory { cruise_mps: 10.3, max_mps: 15.4 },
        SpeedCategory { cruise_mps: 15.4, max_mps: 30.7 },
        SpeedCategory { cruise_mps: 30.7, max_mps: 51.5 },
    ];

    /// `σ_v = (V_max − V_c)/3`.
    pub fn sigma_mps(&self) -> f64 {
        (self.max_mps - self.cruise_mps) / 3.0
    }

    /// Mean and standard deviation of the speed when every draw below
    /// `floor` is redrawn (a normal truncated below at `floor`).
    pub fn truncated_moments(&self, floor_mps: f64) -> (f64, f64) {
        let (mu, s) = (self.cruise_mps, self.sigma_mps());
        let a = (floor_mps - mu) / s;
        let z = 1.0 - normal_cdf(a);
        let lam = normal_pdf(a) / z;
        (mu + s * lam, s * libm::sqrt(1.0 + a * lam - lam * lam))
    }
}

/// The Gaussian `N((V_c,a + V_c,b)·Δt, (σ_a² + σ_b²)·Δt²)` of the mobility
/// term for one pair of categories: `(mean, std)`.
pub fn pair_mobility(a: &SpeedCategory, b: &SpeedCategory, interval_s: f64) -> (f64, f64) {
    let (sa, sb) = (a.sigma_mps(), b.sigma_mps());
    ((a.cruise_mps + b.cruise_mps) * interval_s, libm::sqrt(sa * sa + sb * sb) * interval_s)
}

/// `(V_i + V_j)·Δt` with each aircraft's category drawn uniformly from the
/// four: an equal mixture of the 16 pair Gaussians.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MobilityMixture {
    /// Δt (s).
    pub interval_s: f64,
}

impl MobilityMixture {
    fn components(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        let c = &SpeedCategory::PAPER;
        (0..16).map(move |k| pair_mobility(&c[k / 4], &c[k % 4], self.interval_s))
    }

    /// Mean (m): `2·mean(V_c)·Δt`.
    pub fn mean(&self) -> f64 {
        self.components().map(|(m, _)| m).sum::<f64>() / 16.0
    }

    /// Standard deviation (m).
    pub fn std(&self) -> f64 {
        let mean = self.mean();
        let v = self.components().map(|(m, s)| s * s + (m - mean) * (m - mean)).sum::<f64>() / 16.0;
        libm::sqrt(v)
    }

    /// Mean and standard deviation when speeds below `floor_mps` are redrawn
    /// (NOTES §2.7 uses 1 m/s).
    pub fn truncated_moments(&self, floor_mps: f64) -> (f64, f64) {
        let (mut m1, mut m2) = (0.0, 0.0);
        for c in &SpeedCategory::PAPER {
            let (m, s) = c.truncated_moments(floor_mps);
            m1 += m / 4.0;
            m2 += (s * s + m * m) / 4.0;
        }
        // Sum of two independent draws of the single-aircraft mixture.
        let var1 = m2 - m1 * m1;
        (2.0 * m1 * self.interval_s, libm::sqrt(2.0 * var1) * self.interval_s)
    }

    /// Distribution function (m).
    pub fn cdf(&self, x: f64) -> f64 {
        self.components()
            .map(|(m, s)| {
                if s > 0.0 {
                    normal_cdf((x - m) / s)
                } else if x >= m {
                    1.0
                } else {
                    0.0
                }
            })
            .sum::<f64>()
            / 16.0
    }

    /// Quantile by bisection; `None` unless `0 < p < 1` and Δt is finite and positive.
    pub fn quantile(&self, p: f64) -> Option<f64> {
        let p = probability(p).filter(|&p| p > 0.0 && p < 1.0)?;
        let dt = self.interval_s;
        (dt.is_finite() && dt > 0.0).then(|| bisect(|x| self.cdf(x), -100.0 * dt, 300.0 * dt, p))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol
    }

    #[test]
    fn airframe_triangle() {
        let t = AirframeHalfSum::PAPER;
        // NOTES §3: mean r_MAC 3.75, max 7.5.
        assert_eq!(t.mean(), 3.75);
        assert_eq!(t.quantile(1.0), Some(7.5));
        assert_eq!(t.quantile(0.5), Some(3.75));
        assert!(close(simpson(|x| t.pdf(x), 0.0, 7.5, 3000), 1.0, 1e-6));
        assert!(close(simpson(|x| x * t.pdf(x), 0.0, 7.5, 3000), 3.75, 1e-6));
        for p in [0.01, 0.2, 0.7, 0.999] {
            assert!(close(t.cdf(t.quantile(p).unwrap()), p, 1e-12));
        }
        assert_eq!(t.quantile(1.5), None);
        assert_eq!(t.quantile(f64::NAN), None);
        // The half-sum of two uniforms is this triangle: its cdf at 2 m.
        // P((U1+U2)/2 <= x) for x <= AF/2 is 2x²/AF².
        assert!(close(t.cdf(2.0), 2.0 * 4.0 / 56.25, 1e-12));
    }

    #[test]
    fn localization_paper_numbers() {
        // NOTES §3, analytic values ±0.002 m.
        let zero_aod = HalfNormalSum::from_three_sigma(5.7).unwrap();
        let any_aod = HalfNormalSum::from_three_sigma(13.85).unwrap();
        assert!(close(zero_aod.mean(), 3.0320, 0.002), "{}", zero_aod.mean());
        assert!(close(any_aod.mean(), 7.3671, 0.002), "{}", any_aod.mean());
        assert!(close(zero_aod.mean_numeric(), zero_aod.mean(), 1e-6));
        assert!(close(any_aod.mean_numeric(), any_aod.mean(), 1e-6));
        let q1 = zero_aod.quantile(0.999).unwrap();
        let q2 = any_aod.quantile(0.999).unwrap();
        assert!(close(q1, 9.3526, 0.002), "{q1}");
        assert!(close(q2, 22.7253, 0.002), "{q2}");
        assert_eq!(zero_aod.quantile(1.0), None);
    }

    #[test]
    fn localization_density_integrates_to_one() {
        for &(si, sj) in &[(1.9, 1.9), (0.5, 4.0), (3.0, 0.2), (10.0, 1.0), (0.0, 2.0), (2.0, 0.0)] {
            let h = HalfNormalSum::new(si, sj).unwrap();
            let total = simpson(|x| h.pdf(x), 0.0, 14.0 * h.s(), 8000);
            assert!(close(total, 1.0, 1e-9), "σ = ({si}, {sj}): {total}");
            assert!(close(h.cdf(1e9), 1.0, 1e-9));
            assert!(close(h.mean_numeric(), h.mean(), 1e-6), "σ = ({si}, {sj})");
        }
        // The density is symmetric in (σ_i, σ_j).
        let (a, b) = (HalfNormalSum::new(0.7, 3.1).unwrap(), HalfNormalSum::new(3.1, 0.7).unwrap());
        for x in [0.1, 1.0, 5.0] {
            assert!(close(a.pdf(x), b.pdf(x), 1e-15));
        }
        // Monte-Carlo-free check of the convolution at one point: the density
        // equals ∫ f_i(t) f_j(x − t) dt.
        let hn = |s: f64, t: f64| SQRT_2_OVER_PI / s * libm::exp(-t * t / (2.0 * s * s));
        let x = 2.5;
        let conv = simpson(|t| hn(0.7, t) * hn(3.1, x - t), 0.0, x, 4000);
        assert!(close(a.pdf(x), conv, 1e-9), "{} vs {}", a.pdf(x), conv);
        assert!(HalfNormalSum::new(-1.0, 1.0).is_none());
        let zero = HalfNormalSum::new(0.0, 0.0).unwrap();
        assert_eq!((zero.cdf(0.0), zero.quantile(0.5)), (1.0, Some(0.0)));
    }

    #[test]
    fn mobility_paper_numbers() {
        // NOTES §3; tolerance ±0.01·Δt on analytic moments, ±0.05·Δt on the
        // 99.9 % point (NOTES gives it to 0.1·Δt).
        for dt in [1.0, 0.1, 0.02] {
            let m = MobilityMixture { interval_s: dt };
            assert!(close(m.mean(), 34.65 * dt, 0.01 * dt), "{}", m.mean());
            // Without the redraw the std is 12.944·Δt; NOTES' 12.93 includes it.
            assert!(close(m.std(), 12.944 * dt, 0.01 * dt), "{}", m.std());
            let (tm, ts) = m.truncated_moments(1.0);
            assert!(close(tm, 34.67 * dt, 0.01 * dt), "{tm}");
            assert!(close(ts, 12.93 * dt, 0.01 * dt), "{ts}");
            let q = m.quantile(0.999).unwrap();
            assert!(close(q, 82.4 * dt, 0.05 * dt), "{q}");
            assert!(close(m.cdf(q), 0.999, 1e-9));
        }
        let c4 = SpeedCategory::PAPER[3];
        assert!(close(c4.sigma_mps(), 20.8 / 3.0, 1e-12));
        assert_eq!(pair_mobility(&c4, &c4, 2.0).0, 122.8);
        assert_eq!(MobilityMixture { interval_s: 1.0 }.quantile(1.0), None);
        assert_eq!(MobilityMixture { interval_s: f64::NAN }.quantile(0.5), None);
    }
}
