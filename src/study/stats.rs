//! The 95 % interval of a Poisson rate: Garwood's exact interval,
//! `[χ²(0.025; 2k)/2, χ²(0.975; 2k + 2)/2]`, i.e. the 2.5 % point of
//! Gamma(k) and the 97.5 % point of Gamma(k + 1), divided by the exposure.

/// Two-sided 95 %: the upper 2.5 % point of the standard normal.
const Z_975: f64 = 1.959_963_984_540_054;
/// Above this shape the quantile is Wilson–Hilferty's (relative error below
/// 1e-6 there, far below the interval's own width).
const WILSON_HILFERTY_FROM: f64 = 1.0e5;

/// Regularised lower incomplete gamma `P(a, x)`, `a > 0` (series below
/// `a + 1`, Lentz's continued fraction above).
pub fn gamma_p(a: f64, x: f64) -> f64 {
    if x <= 0.0 {
        return 0.0;
    }
    let ln_front = a * libm::log(x) - x - libm::lgamma(a);
    if x < a + 1.0 {
        let (mut term, mut sum, mut n) = (1.0 / a, 1.0 / a, a);
        for _ in 0..100_000 {
            n += 1.0;
            term *= x / n;
            sum += term;
            if term.abs() < sum.abs() * 1e-16 {
                break;
            }
        }
        (sum.ln() + ln_front).exp().min(1.0)
    } else {
        let tiny = 1e-300;
        let mut b = x + 1.0 - a;
        let mut c = 1.0 / tiny;
        let mut d = 1.0 / b;
        let mut h = d;
        for i in 1..100_000 {
            let an = -(i as f64) * (i as f64 - a);
            b += 2.0;
            d = an * d + b;
            if d.abs() < tiny {
                d = tiny;
            }
            c = b + an / c;
            if c.abs() < tiny {
                c = tiny;
            }
            d = 1.0 / d;
            let delta = d * c;
            h *= delta;
            if (delta - 1.0).abs() < 1e-16 {
                break;
            }
        }
        (1.0 - (ln_front.exp() * h)).max(0.0)
    }
}

/// The `p` quantile of Gamma(`a`, 1).
pub fn gamma_quantile(a: f64, p: f64) -> f64 {
    let z = if p > 0.5 { Z_975 } else { -Z_975 };
    if a >= WILSON_HILFERTY_FROM && (p - 0.975).abs().min((p - 0.025).abs()) < 1e-12 {
        let c = 1.0 / (9.0 * a);
        return a * libm::pow(1.0 - c + z * libm::sqrt(c), 3.0);
    }
    let (mut lo, mut hi) = (0.0, a + 20.0 * libm::sqrt(a) + 40.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if gamma_p(a, mid) < p {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo <= 1e-12 * hi {
            break;
        }
    }
    0.5 * (lo + hi)
}

/// Garwood's 95 % interval of the Poisson mean for `k` observed events.
pub fn poisson_ci95(k: u64) -> [f64; 2] {
    let k = k as f64;
    let lo = if k == 0.0 { 0.0 } else { gamma_quantile(k, 0.025) };
    [lo, gamma_quantile(k + 1.0, 0.975)]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn garwood_table_values() {
        // Published exact Poisson limits (Garwood 1936; e.g. Ulm 1990, Table 1).
        let close = |a: f64, b: f64| (a - b).abs() < 1e-4 * b.max(1.0);
        assert_eq!(poisson_ci95(0)[0], 0.0);
        assert!(close(poisson_ci95(0)[1], 3.6889));
        let [lo, hi] = poisson_ci95(1);
        assert!(close(lo, 0.0253) && close(hi, 5.5716), "{lo} {hi}");
        let [lo, hi] = poisson_ci95(10);
        assert!(close(lo, 4.7954) && close(hi, 18.3904), "{lo} {hi}");
        let [lo, hi] = poisson_ci95(100);
        assert!(close(lo, 81.3644) && close(hi, 121.6315), "{lo} {hi}");
    }

    #[test]
    fn large_counts_are_continuous_at_the_switch() {
        // Just below and at the Wilson–Hilferty switch the two agree.
        let a = WILSON_HILFERTY_FROM;
        let exact = {
            let (mut lo, mut hi) = (0.0, a + 20.0 * libm::sqrt(a) + 40.0);
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if gamma_p(a, mid) < 0.975 { lo = mid } else { hi = mid }
            }
            lo
        };
        let wh = gamma_quantile(a, 0.975);
        assert!((exact - wh).abs() < 1e-6 * a, "{exact} {wh}");
        let [lo, hi] = poisson_ci95(1_000_000_000);
        assert!(lo < 1e9 && hi > 1e9 && hi - lo < 2.0 * 1.97 * 31_623.0);
    }
}
