//! The study's figures: which files `write_all` writes, that each is
//! well-formed SVG with its axis titles, that nothing is drawn outside the
//! canvas, and that bad inputs (NaN, ±∞, negative, zero on a log axis) are
//! left out without a panic and said to be left out.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

use proptest::prelude::*;
use ridx_cli::figures::{
    FIG3_COMPONENTS, FIG4_MOBILITY, FIG5A_RADIUS, FIG5B_RATES, FigureError, FigureInputs, RadiusSample, RateRow,
    components_svg, mobility_svg, radius_svg, rates_svg, write_all,
};

/// A fresh empty folder under the system's temp folder.
fn scratch(tag: &str) -> PathBuf {
    static N: AtomicUsize = AtomicUsize::new(0);
    let dir = std::env::temp_dir().join(format!(
        "ridx-figures-{tag}-{}-{}",
        std::process::id(),
        N.fetch_add(1, Ordering::Relaxed)
    ));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

fn names(paths: &[PathBuf]) -> Vec<String> {
    paths.iter().map(|p| p.file_name().unwrap().to_string_lossy().into_owned()).collect()
}

/// Every `<text>`'s content, in document order.
fn texts(svg: &str) -> Vec<String> {
    let doc = roxmltree::Document::parse(svg).expect("well-formed XML");
    doc.descendants().filter(|n| n.has_tag_name("text")).map(|n| n.text().unwrap_or("").trim().to_string()).collect()
}

/// Parses `svg`, checks the root is an `<svg>` of a positive size, and that
/// every coordinate of every element lies on the canvas (a 2 px tolerance for
/// stroke rounding); returns the texts.
fn check_svg(svg: &str) -> Vec<String> {
    let doc = roxmltree::Document::parse(svg).unwrap_or_else(|e| panic!("not well-formed: {e}"));
    let root = doc.root_element();
    assert_eq!(root.tag_name().name(), "svg");
    let w: f64 = root.attribute("width").expect("width").parse().expect("numeric width");
    let h: f64 = root.attribute("height").expect("height").parse().expect("numeric height");
    assert!(w > 0.0 && h > 0.0);
    let on_canvas = |x: f64, y: f64, what: &str| {
        assert!(x.is_finite() && y.is_finite(), "{what}: ({x}, {y})");
        assert!((-2.0..=w + 2.0).contains(&x) && (-2.0..=h + 2.0).contains(&y), "{what} off the canvas: ({x}, {y})");
    };
    for node in doc.descendants().filter(|n| n.is_element()) {
        let num = |a: &str| node.attribute(a).map(|v| v.parse::<f64>().unwrap_or(f64::NAN));
        let tag = node.tag_name().name();
        if let (Some(x), Some(y)) = (num("x"), num("y")) {
            on_canvas(x, y, tag);
        }
        if let (Some(x), Some(y)) = (num("cx"), num("cy")) {
            on_canvas(x, y, tag);
        }
        if let (Some(x1), Some(y1), Some(x2), Some(y2)) = (num("x1"), num("y1"), num("x2"), num("y2")) {
            on_canvas(x1, y1, tag);
            on_canvas(x2, y2, tag);
        }
        if let Some(points) = node.attribute("points") {
            for pair in points.split_whitespace() {
                let mut xy = pair.split(',').map(|v| v.parse::<f64>().unwrap_or(f64::NAN));
                on_canvas(xy.next().unwrap_or(f64::NAN), xy.next().unwrap_or(f64::NAN), tag);
            }
        }
        if tag == "rect" {
            let (x, y) = (num("x").unwrap_or(0.0), num("y").unwrap_or(0.0));
            on_canvas(x + num("width").unwrap_or(0.0), y + num("height").unwrap_or(0.0), "rect corner");
        }
    }
    texts(svg)
}

fn has(texts: &[String], needle: &str) -> bool {
    texts.iter().any(|t| t.contains(needle))
}

/// A small plausible study result: 2 Δt × 3 densities × every profile, with
/// some zero counts.
fn rows() -> Vec<RateRow> {
    let profiles = ["mac", "remote_id", "remote_id_accuracy", "candidate_1", "candidate_2", "candidate_3"];
    let mut out = Vec::new();
    for (i, &dt) in [1.0, 0.02].iter().enumerate() {
        for &density in &[1.0, 10.0, 100.0] {
            for (k, p) in profiles.iter().enumerate() {
                let events = if density == 1.0 && k == 0 { 0 } else { (density as u64) * (6 - k as u64 + i as u64) };
                let hours = 2000.0;
                let rate = events as f64 / hours;
                out.push(RateRow {
                    density_per_km2: density,
                    interval_s: dt,
                    profile: (*p).into(),
                    events,
                    per_flight_hour: rate,
                    ci95: [rate * 0.7, (events as f64 + 3.7) / hours],
                });
            }
        }
    }
    out
}

fn samples() -> Vec<RadiusSample> {
    let mut out = Vec::new();
    for &dt in &[1.0, 0.1] {
        for (k, p) in ["mac", "remote_id", "candidate_2", "candidate_3"].iter().enumerate() {
            let radii = (1..=400)
                .map(|i| (k as f64 + 1.0) * (1.0 + dt * 30.0) * (1.0 + (i as f64 / 97.0).sin().abs()))
                .collect();
            out.push(RadiusSample { profile: (*p).into(), interval_s: dt, radii_m: radii });
        }
    }
    out
}

#[test]
fn empty_inputs_write_only_the_analytic_figures() {
    let dir = scratch("empty");
    let written = write_all(&dir, &FigureInputs { rates: &[], radius_samples: &[] }).expect("written");
    assert_eq!(names(&written), [FIG3_COMPONENTS, FIG4_MOBILITY]);
    assert!(!dir.join(FIG5A_RADIUS).exists() && !dir.join(FIG5B_RATES).exists());
    for p in &written {
        check_svg(&std::fs::read_to_string(p).unwrap());
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn each_non_empty_input_adds_its_figure() {
    let (rates, radii) = (rows(), samples());
    let dir = scratch("some");
    let only_rates = write_all(&dir, &FigureInputs { rates: &rates, radius_samples: &[] }).unwrap();
    assert_eq!(names(&only_rates), [FIG3_COMPONENTS, FIG4_MOBILITY, FIG5B_RATES]);
    let dir2 = scratch("all");
    let all = write_all(&dir2, &FigureInputs { rates: &rates, radius_samples: &radii }).unwrap();
    assert_eq!(names(&all), [FIG3_COMPONENTS, FIG4_MOBILITY, FIG5A_RADIUS, FIG5B_RATES]);
    // The folder holds exactly what was reported.
    let mut on_disk: Vec<String> =
        std::fs::read_dir(&dir2).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    on_disk.sort();
    let mut reported = names(&all);
    reported.sort();
    assert_eq!(on_disk, reported);
    for d in [dir, dir2] {
        let _ = std::fs::remove_dir_all(d);
    }
}

#[test]
fn fig3_has_its_panels_bounds_and_the_papers_numbers() {
    let t = check_svg(&components_svg().unwrap());
    for needle in [
        "probability density (1/m)",
        "(dᵢ + dⱼ)/2 (m)",
        "εᵢ + εⱼ (m)",
        "(Vᵢ + Vⱼ)·Δt (m)",
        "Remote ID: 7.5 m",
        "Remote ID: 40 + 40 = 80 m",
        // NOTES §3: means 3.03 / 7.37 m, 99.9 % points 9.35 / 22.73 m, mobility mean 34.65·Δt.
        "mean 3.03 m · 99.9 %: 9.35 m",
        "mean 7.37 m · 99.9 %: 22.73 m",
        "mean 34.7 m · 99.9 %: 82.4 m",
    ] {
        assert!(has(&t, needle), "{needle:?} missing from {t:?}");
    }
}

#[test]
fn fig4_marks_every_technology_of_the_papers_table() {
    let t = check_svg(&mobility_svg().unwrap());
    for needle in [
        "update and broadcast interval Δt (log scale)",
        "mobility term (Vᵢ + Vⱼ)·Δt (m, log scale)",
        "Bluetooth LE, Bluetooth (10 ms)",
        "Wi-Fi SSID (16 ms)",
        "FLARM (3 s)",
        "LoRa (5 s)",
        "5G NR Sidelink (0.125–1 ms)",
        "0.1 ms",
        "10 s",
        // 99.9 % of the term at 10 ms: 82.4·0.01 m.
        "Bluetooth LE, Bluetooth: 0.82 m",
    ] {
        assert!(has(&t, needle), "{needle:?} missing from {t:?}");
    }
}

#[test]
fn fig5a_groups_by_interval_and_names_every_profile() {
    let t = check_svg(&radius_svg(&samples()).unwrap());
    for needle in [
        "uNMAC radius r (m, log scale)",
        "update and broadcast interval Δt",
        "Δt = 1 s",
        "Δt = 100 ms",
        "MAC (collision)",
        "Remote ID",
        "Candidate 2",
        "Candidate 3",
        "400 radii per violin",
    ] {
        assert!(has(&t, needle), "{needle:?} missing from {t:?}");
    }
    // Largest Δt first.
    let first = |s: &str| t.iter().position(|x| x == s).unwrap();
    assert!(first("Δt = 1 s") < first("Δt = 100 ms"));
    assert!(!has(&t, "not drawn"));
}

#[test]
fn fig5b_has_a_panel_per_interval_and_says_how_zero_counts_are_drawn() {
    let t = check_svg(&rates_svg(&rows()).unwrap());
    for needle in [
        "events per flight hour (log scale)",
        "density λ (aircraft per km²)",
        "Δt = 1 s",
        "Δt = 20 ms",
        "MAC (collision)",
        "Candidate 3",
        "0 events: hollow marker on",
        "error bars: 95 % interval",
    ] {
        assert!(has(&t, needle), "{needle:?} missing from {t:?}");
    }
    // Tick labels at the study's own densities.
    for d in ["1", "10", "100"] {
        assert!(t.iter().any(|x| x == d), "tick {d}");
    }
    // Without a zero count the legend does not mention them.
    let positive: Vec<RateRow> = rows().into_iter().filter(|r| r.events > 0).collect();
    assert!(!has(&check_svg(&rates_svg(&positive).unwrap()), "0 events"));
}

#[test]
fn bad_values_are_left_out_and_counted() {
    let mut rates = rows();
    let good = rates.len();
    let bad = |f: &dyn Fn(&mut RateRow)| {
        let mut r = rows()[3].clone();
        f(&mut r);
        r
    };
    rates.push(bad(&|r| r.per_flight_hour = f64::NAN));
    rates.push(bad(&|r| r.per_flight_hour = -1.0));
    rates.push(bad(&|r| r.density_per_km2 = f64::INFINITY));
    rates.push(bad(&|r| r.density_per_km2 = 0.0));
    rates.push(bad(&|r| r.interval_s = f64::NEG_INFINITY));
    // A bad interval is no reason to drop the point, only its error bar.
    rates.push(bad(&|r| r.ci95 = [f64::NAN, 3.0]));
    rates.push(bad(&|r| r.ci95 = [5.0, 1.0]));
    assert_eq!(rates.len(), good + 7);
    let t = check_svg(&rates_svg(&rates).unwrap());
    assert!(has(&t, "5 rows with a λ, Δt or rate"), "{t:?}");

    let mut radii = samples();
    radii[0].radii_m.extend([f64::NAN, f64::INFINITY, -3.0, 0.0, f64::NEG_INFINITY]);
    radii.push(RadiusSample { profile: "mac".into(), interval_s: f64::NAN, radii_m: vec![1.0, 2.0] });
    radii.push(RadiusSample { profile: "candidate_1".into(), interval_s: 1.0, radii_m: vec![f64::NAN] });
    let t = check_svg(&radius_svg(&radii).unwrap());
    assert!(has(&t, "6 radii not within 10⁻¹⁰⁰–10¹⁰⁰ m:"), "{t:?}");
    assert!(has(&t, "2 samples without a valid Δt"), "{t:?}");
}

#[test]
fn nothing_valid_still_gives_a_figure_that_says_so() {
    let rates = [RateRow {
        density_per_km2: f64::NAN,
        interval_s: 1.0,
        profile: "mac".into(),
        events: 0,
        per_flight_hour: 0.0,
        ci95: [0.0, 0.0],
    }];
    let radii = [RadiusSample { profile: "mac".into(), interval_s: 1.0, radii_m: vec![] }];
    let dir = scratch("invalid");
    let written = write_all(&dir, &FigureInputs { rates: &rates, radius_samples: &radii }).unwrap();
    assert_eq!(names(&written), [FIG3_COMPONENTS, FIG4_MOBILITY, FIG5A_RADIUS, FIG5B_RATES]);
    assert!(has(&check_svg(&std::fs::read_to_string(dir.join(FIG5A_RADIUS)).unwrap()), "no radius within"));
    assert!(has(&check_svg(&std::fs::read_to_string(dir.join(FIG5B_RATES)).unwrap()), "no row with a density"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn all_zero_rates_and_one_point_per_line_draw() {
    // Every count zero, a single density, an unknown profile, a duplicate row.
    let mut rates: Vec<RateRow> = ["mac", "candidate_2", "someone_elses_profile"]
        .iter()
        .map(|p| RateRow {
            density_per_km2: 7.0,
            interval_s: 0.1,
            profile: (*p).into(),
            events: 0,
            per_flight_hour: 0.0,
            ci95: [0.0, 3.7e-4],
        })
        .collect();
    rates.push(rates[0].clone());
    let t = check_svg(&rates_svg(&rates).unwrap());
    assert!(has(&t, "someone_elses_profile"));
    assert!(has(&t, "0 events: hollow marker on"));
    // Even the intervals are all zero: the axis falls back to a default range.
    for r in &mut rates {
        r.ci95 = [0.0, 0.0];
    }
    check_svg(&rates_svg(&rates).unwrap());
}

#[test]
fn an_unwritable_folder_is_an_error_naming_it() {
    let file = scratch("blocker");
    std::fs::write(&file, b"not a folder").unwrap();
    let err = write_all(&file.join("sub"), &FigureInputs { rates: &[], radius_samples: &[] }).unwrap_err();
    assert!(matches!(err, FigureError::CreateDir { .. }), "{err:?}");
    assert!(err.to_string().contains(&*file.to_string_lossy()), "{err}");
    let _ = std::fs::remove_file(&file);
}

fn any_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => 1e-6f64..1e4,
        1 => Just(0.0),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => -1e3f64..0.0,
        1 => Just(1e300),
        1 => Just(1e-300),
        1 => Just(1e100),
        1 => Just(1e-100),
        1 => Just(f64::MIN_POSITIVE),
        1 => Just(f64::MAX),
    ]
}

fn any_profile() -> impl Strategy<Value = String> {
    prop_oneof![
        Just("mac".to_string()),
        Just("remote_id".to_string()),
        Just("candidate_3".to_string()),
        "[a-z<>&\"]{0,6}",
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    /// Whatever the numbers, the figures draw, stay well-formed and on the canvas.
    #[test]
    fn any_rates_draw_on_the_canvas(rows in prop::collection::vec(
        (any_f64(), prop_oneof![Just(1.0), Just(0.1), any_f64()], any_profile(), 0u64..50, any_f64(), any_f64(), any_f64()),
        1..30,
    )) {
        let rows: Vec<RateRow> = rows
            .into_iter()
            .map(|(d, dt, p, events, rate, lo, hi)| RateRow {
                density_per_km2: d, interval_s: dt, profile: p, events, per_flight_hour: rate, ci95: [lo, hi],
            })
            .collect();
        check_svg(&rates_svg(&rows).unwrap());
    }

    #[test]
    fn any_radii_draw_on_the_canvas(samples in prop::collection::vec(
        (any_profile(), prop_oneof![Just(1.0), Just(0.02), any_f64()], prop::collection::vec(any_f64(), 0..60)),
        1..8,
    )) {
        let samples: Vec<RadiusSample> = samples
            .into_iter()
            .map(|(profile, interval_s, radii_m)| RadiusSample { profile, interval_s, radii_m })
            .collect();
        check_svg(&radius_svg(&samples).unwrap());
    }
}

#[test]
fn written_files_are_the_in_memory_figures() {
    let dir = scratch("same");
    let rates = rows();
    let written = write_all(&dir, &FigureInputs { rates: &rates, radius_samples: &[] }).unwrap();
    let read = |p: &Path| std::fs::read_to_string(p).unwrap();
    assert_eq!(read(&written[0]), components_svg().unwrap());
    assert_eq!(read(&written[2]), rates_svg(&rates).unwrap());
    let _ = std::fs::remove_dir_all(&dir);
}

fn svg_size(svg: &str) -> (f64, f64) {
    let doc = roxmltree::Document::parse(svg).unwrap();
    let r = doc.root_element();
    (r.attribute("width").unwrap().parse().unwrap(), r.attribute("height").unwrap().parse().unwrap())
}

#[test]
fn many_intervals_wrap_into_rows_of_four_panels() {
    let intervals = [5.0, 3.0, 1.0, 0.1, 0.02, 0.016, 0.01];
    let rows: Vec<RateRow> = intervals
        .iter()
        .flat_map(|&dt| {
            rows().into_iter().filter(|r| r.interval_s == 1.0).map(move |r| RateRow { interval_s: dt, ..r })
        })
        .collect();
    let svg = rates_svg(&rows).unwrap();
    let t = check_svg(&svg);
    for label in ["Δt = 5 s", "Δt = 3 s", "Δt = 16 ms", "Δt = 10 ms"] {
        assert!(t.iter().any(|x| x == label), "{label}");
    }
    let (w7, h7) = svg_size(&svg);
    let (w2, h2) = svg_size(&rates_svg(&self::rows()).unwrap());
    assert!(w7 > w2 && h7 > 1.8 * h2, "{w7}×{h7} vs {w2}×{h2}");
    // A long unknown profile name is shortened in the legend.
    let mut named = self::rows();
    named[0].profile = "a_profile_name_far_too_long_for_any_legend".into();
    let t = check_svg(&rates_svg(&named).unwrap());
    assert!(has(&t, "a_profile_name_far_too_long…"), "{t:?}");
}
