//! Fig. 5a: radius distributions.

use std::collections::BTreeMap;

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};

use super::draw::{LegendEntry, Swatch, draw_legend, draw_note, empty_figure, render, title};
use super::style::palette::{GRID_BOLD, GRID_LIGHT, INK, WHITE};
use super::style::{
    decade_range, decimal_power_label, drawable, font, interval_label, log_axis, profile_key, profile_style, text_style,
};
use super::{FIG5A_RADIUS, FigureError, RadiusSample};
use ridx::evaluation::distributions::normal_pdf;

/// Linear-interpolation quantile of sorted, non-empty data.
pub(super) fn quantile_sorted(sorted: &[f64], p: f64) -> f64 {
    let n = sorted.len();
    let h = p.clamp(0.0, 1.0) * (n - 1) as f64;
    let i = (h.floor() as usize).min(n - 1);
    let f = h - i as f64;
    if i + 1 < n { sorted[i] + f * (sorted[i + 1] - sorted[i]) } else { sorted[i] }
}

/// One distribution of Fig. 5a, its draws sorted.
pub(super) struct Distribution {
    pub(super) profile: String,
    pub(super) sorted: Vec<f64>,
}

impl Distribution {
    fn q(&self, p: f64) -> f64 {
        quantile_sorted(&self.sorted, p)
    }

    /// The violin's outline in log10 space: (log10 r, relative width in [0, 1])
    /// over the 0.5–99.5 % range, by a binned Gaussian kernel density with
    /// Silverman's bandwidth.
    pub(super) fn violin(&self) -> Vec<(f64, f64)> {
        let logs: Vec<f64> = self.sorted.iter().map(|r| r.log10()).collect();
        let (lo, hi) = (quantile_sorted(&logs, 0.005), quantile_sorted(&logs, 0.995));
        // The draws are finite (drawable), so the comparison is total.
        if hi - lo <= 1e-9 {
            return vec![(lo, 1.0)];
        }
        let n = logs.len() as f64;
        let mean = logs.iter().sum::<f64>() / n;
        let sd = (logs.iter().map(|l| (l - mean) * (l - mean)).sum::<f64>() / n).sqrt();
        let iqr = quantile_sorted(&logs, 0.75) - quantile_sorted(&logs, 0.25);
        let spread = if iqr > 0.0 { sd.min(iqr / 1.34) } else { sd };
        let h = (0.9 * spread * n.powf(-0.2)).max((hi - lo) / 150.0);
        const BINS: usize = 400;
        let (b_lo, b_hi) = (lo - 3.0 * h, hi + 3.0 * h);
        let width = (b_hi - b_lo) / BINS as f64;
        let mut counts = vec![0u32; BINS];
        for &l in &logs {
            let k = ((l - b_lo) / width).floor();
            if k >= 0.0 && (k as usize) < BINS {
                counts[k as usize] += 1;
            }
        }
        const GRID: usize = 120;
        let dens: Vec<(f64, f64)> = (0..=GRID)
            .map(|g| {
                let y = lo + (hi - lo) * g as f64 / GRID as f64;
                let d: f64 = counts
                    .iter()
                    .enumerate()
                    .filter(|(_, c)| **c > 0)
                    .map(|(k, c)| {
                        let centre = b_lo + (k as f64 + 0.5) * width;
                        f64::from(*c) * normal_pdf((y - centre) / h)
                    })
                    .sum();
                (y, d)
            })
            .collect();
        let max = dens.iter().map(|d| d.1).fold(0.0, f64::max);
        dens.into_iter().map(|(y, d)| (y, if max > 0.0 { d / max } else { 0.0 })).collect()
    }
}

/// Paper Fig. 5a as SVG.
pub fn radius_svg(samples: &[RadiusSample]) -> Result<String, FigureError> {
    // Group by Δt (largest first) and profile; drop what cannot be drawn on a log axis.
    let mut dropped_values = 0usize;
    let mut dropped_samples = 0usize;
    let mut by_interval: BTreeMap<u64, BTreeMap<(usize, String), Vec<f64>>> = BTreeMap::new();
    for s in samples {
        if !drawable(s.interval_s) {
            dropped_samples += 1;
            continue;
        }
        let good: Vec<f64> = s.radii_m.iter().copied().filter(|r| drawable(*r)).collect();
        dropped_values += s.radii_m.len() - good.len();
        if good.is_empty() {
            dropped_samples += 1;
            continue;
        }
        by_interval.entry(s.interval_s.to_bits()).or_default().entry(profile_key(&s.profile)).or_default().extend(good);
    }
    let mut groups: Vec<(f64, Vec<Distribution>)> = by_interval
        .into_iter()
        .map(|(bits, profiles)| {
            let dists = profiles
                .into_iter()
                .map(|((_, profile), mut radii)| {
                    radii.sort_by(f64::total_cmp);
                    Distribution { profile, sorted: radii }
                })
                .collect();
            (f64::from_bits(bits), dists)
        })
        .collect();
    groups.sort_by(|a, b| b.0.total_cmp(&a.0));
    let mut profiles: Vec<(usize, String)> =
        groups.iter().flat_map(|(_, d)| d.iter().map(|d| profile_key(&d.profile))).collect();
    profiles.sort();
    profiles.dedup();
    let mut notes = Vec::new();
    if dropped_values > 0 {
        notes.push(format!("{dropped_values} radii not within 10⁻¹⁰⁰–10¹⁰⁰ m:"));
        notes.push("not drawn".into());
    }
    if dropped_samples > 0 {
        notes.push(format!("{dropped_samples} samples without a valid Δt"));
        notes.push("or radius: not drawn".into());
    }
    let heading = "Distribution of the uNMAC radius per profile and Δt";
    let width = (360 + 130 * groups.len() as u32 * profiles.len().max(1) as u32 / 2).clamp(1100, 2400);

    render(FIG5A_RADIUS, (width, 740), |root| {
        if groups.is_empty() {
            return empty_figure(root, heading, "no radius within 10⁻¹⁰⁰–10¹⁰⁰ m to draw");
        }
        title(root, heading)?;
        let (_, body) = root.split_vertically(52);
        let (plot_area, side) = body.split_horizontally(width - 320);
        let lo = groups.iter().flat_map(|(_, d)| d.iter().map(|d| d.q(0.005))).fold(f64::INFINITY, f64::min);
        let hi = groups.iter().flat_map(|(_, d)| d.iter().map(|d| d.q(0.995))).fold(0.0, f64::max);
        let (y_lo, y_hi) = decade_range(lo, hi);
        let g = groups.len();
        let mut chart = ChartBuilder::on(&plot_area)
            .margin(14)
            .margin_right(20)
            .x_label_area_size(76)
            .y_label_area_size(96)
            .build_cartesian_2d(-0.5..(g as f64 - 0.5), log_axis(y_lo, y_hi).log_scale())?;
        let y_fmt = |v: &f64| decimal_power_label(*v);
        let x_fmt = |_: &f64| String::new();
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_labels(0)
            .x_label_formatter(&x_fmt)
            .x_desc("update and broadcast interval Δt")
            .y_desc("uNMAC radius r (m, log scale)")
            .label_style(font(18.0))
            .axis_desc_style(font(20.0))
            .bold_line_style(GRID_BOLD)
            .light_line_style(GRID_LIGHT)
            .axis_style(INK.stroke_width(1))
            .y_labels(12)
            .y_label_formatter(&y_fmt)
            .draw()?;
        let p = profiles.len() as f64;
        let slot = 0.84 / p;
        let clamp = |v: f64| v.clamp(y_lo, y_hi);
        for (gi, (interval, dists)) in groups.iter().enumerate() {
            let centre = gi as f64;
            if gi > 0 {
                chart.draw_series(std::iter::once(PathElement::new(
                    vec![(centre - 0.5, y_lo), (centre - 0.5, y_hi)],
                    GRID_BOLD.stroke_width(1),
                )))?;
            }
            let (px, py) = chart.backend_coord(&(centre, y_lo));
            root.draw(&Text::new(
                format!("Δt = {}", interval_label(*interval)),
                (px, py + 12),
                text_style(20.0, INK, HPos::Center, VPos::Top),
            ))?;
            for d in dists {
                let style = profile_style(&d.profile);
                let k = profiles.iter().position(|q| q.1 == d.profile).unwrap_or(0) as f64;
                let x = centre - 0.42 + (k + 0.5) * slot;
                let half = slot * 0.46;
                let outline = d.violin();
                let pts: Vec<(f64, f64)> = outline
                    .iter()
                    .map(|(l, w)| (x + half * w, clamp(10f64.powf(*l))))
                    .chain(outline.iter().rev().map(|(l, w)| (x - half * w, clamp(10f64.powf(*l)))))
                    .collect();
                if pts.len() > 2 {
                    chart.draw_series(std::iter::once(Polygon::new(pts.clone(), style.color.mix(0.35).filled())))?;
                    let mut closed = pts;
                    closed.push(closed[0]);
                    chart.draw_series(std::iter::once(PathElement::new(closed, style.color.stroke_width(1))))?;
                } else {
                    let y = clamp(d.q(0.5));
                    chart.draw_series(std::iter::once(PathElement::new(
                        vec![(x - half, y), (x + half, y)],
                        style.color.stroke_width(3),
                    )))?;
                }
                let box_half = half * 0.22;
                chart.draw_series(std::iter::once(PathElement::new(
                    vec![(x, clamp(d.q(0.01))), (x, clamp(d.q(0.99)))],
                    INK.stroke_width(1),
                )))?;
                for w in [0.01, 0.99] {
                    let y = clamp(d.q(w));
                    chart.draw_series(std::iter::once(PathElement::new(
                        vec![(x - box_half, y), (x + box_half, y)],
                        INK.stroke_width(1),
                    )))?;
                }
                chart.draw_series(std::iter::once(Rectangle::new(
                    [(x - box_half, clamp(d.q(0.25))), (x + box_half, clamp(d.q(0.75)))],
                    INK.mix(0.85).filled(),
                )))?;
                let median = chart.backend_coord(&(x, clamp(d.q(0.5))));
                root.draw(&Circle::new(median, 4, WHITE.filled()))?;
                root.draw(&Circle::new(median, 4, INK.stroke_width(1)))?;
            }
        }
        let entries: Vec<LegendEntry> = profiles
            .iter()
            .map(|(_, name)| {
                let s = profile_style(name);
                LegendEntry::new(Swatch::Fill { color: s.color, alpha: 0.35 }, s.label)
            })
            .collect();
        let base = side.get_base_pixel();
        let (_, lh) = draw_legend(root, (base.0 + 6, base.1 + 22), &entries, false)?;
        let counts: Vec<usize> = groups.iter().flat_map(|(_, d)| d.iter().map(|d| d.sorted.len())).collect();
        let (cmin, cmax) = (counts.iter().min().copied().unwrap_or(0), counts.iter().max().copied().unwrap_or(0));
        let mut lines = vec![
            "violin: density of log r over".to_string(),
            "the 0.5–99.5 % range".into(),
            "dark box: quartiles".into(),
            "white dot: median".into(),
            "whiskers: 1 % and 99 %".into(),
            if cmin == cmax { format!("{cmin} radii per violin") } else { format!("{cmin}–{cmax} radii per violin") },
        ];
        lines.extend(notes.iter().cloned());
        draw_note(root, (base.0 + 16, base.1 + 22 + lh + 16), &lines, HPos::Left)?;
        Ok(())
    })
}
