use super::components::mobility_pdf;
use super::radius::{Distribution, quantile_sorted};
use super::style::palette::BLACK;
use super::style::{
    Mark, PROFILES, decade_range, decimal_power_label, drawable, interval_label, power_label, profile_key,
    profile_style, short_number, significant, trim_number,
};
use plotters::prelude::*;
use ridx::evaluation::distributions::MobilityMixture;

#[test]
fn labels() {
    assert_eq!(interval_label(1.0), "1 s");
    assert_eq!(interval_label(0.02), "20 ms");
    assert_eq!(interval_label(0.000125), "0.125 ms");
    assert_eq!(power_label(1e-3), "10⁻³");
    assert_eq!(power_label(1e12), "10¹²");
    assert_eq!(power_label(3.0), "");
    assert_eq!(decimal_power_label(0.01), "0.01");
    assert_eq!(decimal_power_label(1000.0), "1000");
    assert_eq!(decade_range(0.3, 250.0), (0.1, 1000.0));
    assert_eq!(decade_range(1.0, 1.0), (1.0, 10.0));
    assert_eq!(trim_number(-0.0001, 2), "0");
    assert_eq!(short_number(1e300), "1.00e300");
    assert_eq!(short_number(0.0125), "0.0125");
    assert_eq!(interval_label(1e30), "1.00e30 s");
    assert_eq!(significant(1.3187, 2), "1.3");
    assert_eq!(significant(246.9, 2), "247");
    assert!(drawable(1e100) && !drawable(1e101) && !drawable(f64::NAN) && !drawable(0.0));
}

#[test]
fn quantiles_interpolate() {
    let v = [1.0, 2.0, 3.0, 4.0, 5.0];
    assert_eq!(quantile_sorted(&v, 0.0), 1.0);
    assert_eq!(quantile_sorted(&v, 0.5), 3.0);
    assert_eq!(quantile_sorted(&v, 0.125), 1.5);
    assert_eq!(quantile_sorted(&v, 1.0), 5.0);
    assert_eq!(quantile_sorted(&[7.0], 0.3), 7.0);
}

#[test]
fn mobility_density_integrates_to_one_and_matches_mean() {
    let dt = 0.5;
    let n = 20_000;
    let hi = 200.0 * dt;
    let h = hi / n as f64;
    let (mut total, mut first) = (0.0, 0.0);
    for k in 0..n {
        let x = (k as f64 + 0.5) * h;
        total += mobility_pdf(dt, x) * h;
        first += x * mobility_pdf(dt, x) * h;
    }
    assert!((total - 1.0).abs() < 1e-6, "{total}");
    let mean = MobilityMixture { interval_s: dt }.mean();
    assert!((first - mean).abs() < 1e-3, "{first} vs {mean}");
}

#[test]
fn violin_peaks_at_the_mode() {
    // log10 r symmetric around 1 (r = 10 m): the widest point is near 1.
    let mut sorted: Vec<f64> = (0..2001).map(|k| 10f64.powf(1.0 + (k as f64 - 1000.0) / 4000.0)).collect();
    sorted.extend(std::iter::repeat_n(10.0, 500));
    sorted.sort_by(f64::total_cmp);
    let d = Distribution { profile: "mac".into(), sorted };
    let outline = d.violin();
    let widest = outline.iter().copied().fold((0.0, 0.0), |a, b| if b.1 > a.1 { b } else { a });
    assert!((widest.0 - 1.0).abs() < 0.02, "{widest:?}");
    assert_eq!(widest.1, 1.0);
    assert!(outline.iter().all(|(_, w)| (0.0..=1.0).contains(w)));
    // All equal: one point, drawn as a bar.
    let flat = Distribution { profile: "mac".into(), sorted: vec![5.0; 10] };
    assert_eq!(flat.violin().len(), 1);
}

#[test]
fn profiles_keep_one_style() {
    assert_eq!(profile_style("mac").color, BLACK);
    assert_eq!(profile_style("candidate_2").mark, Mark::TriangleDown);
    assert!(profile_key("candidate_3") < profile_key("zzz_unknown"));
    assert!(profile_key("mac") < profile_key("remote_id"));
    let colours: Vec<RGBColor> = PROFILES.iter().map(|p| p.2).collect();
    for (i, a) in colours.iter().enumerate() {
        for b in &colours[i + 1..] {
            assert_ne!(a, b);
        }
    }
}
