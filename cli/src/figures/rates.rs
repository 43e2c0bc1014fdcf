//! Fig. 5b: events per flight hour against density.

use std::collections::BTreeMap;

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};

use super::draw::{LegendEntry, Swatch, draw_legend, draw_mark, draw_note, empty_figure, render, title};
use super::style::palette::{GRID_BOLD, GRID_LIGHT, INK};
use super::style::{
    Mark, decade_range, drawable, font, interval_label, log_axis, power_label, profile_key, profile_style,
    short_number, text_style, text_width,
};
use super::{FIG5B_RATES, FigureError, RateRow};

/// A drawable row of Fig. 5b.
#[derive(Debug, Clone)]
struct RatePoint {
    density: f64,
    rate: f64,
    /// The 95 % interval when it is usable.
    ci: Option<(f64, f64)>,
}

/// The lines of one Δt panel: (profile name, points by density).
type ProfileLines = Vec<(String, Vec<RatePoint>)>;

/// Paper Fig. 5b as SVG.
pub fn rates_svg(rows: &[RateRow]) -> Result<String, FigureError> {
    let mut dropped = 0usize;
    // Δt → profile → points.
    let mut by_interval: BTreeMap<u64, BTreeMap<(usize, String), Vec<RatePoint>>> = BTreeMap::new();
    for r in rows {
        let ok = drawable(r.density_per_km2)
            && drawable(r.interval_s)
            && (r.per_flight_hour == 0.0 || drawable(r.per_flight_hour));
        if !ok {
            dropped += 1;
            continue;
        }
        let [a, b] = r.ci95;
        // A lower end at or near 0 runs to the axis floor.
        let ci = (a.is_finite() && a >= 0.0 && drawable(b) && a <= b).then_some((a, b));
        by_interval
            .entry(r.interval_s.to_bits())
            .or_default()
            .entry(profile_key(&r.profile))
            .or_default()
            .push(RatePoint { density: r.density_per_km2, rate: r.per_flight_hour, ci });
    }
    let mut groups: Vec<(f64, ProfileLines)> = by_interval
        .into_iter()
        .map(|(bits, profiles)| {
            let lines = profiles
                .into_iter()
                .map(|((_, name), mut pts)| {
                    pts.sort_by(|a, b| a.density.total_cmp(&b.density));
                    (name, pts)
                })
                .collect();
            (f64::from_bits(bits), lines)
        })
        .collect();
    groups.sort_by(|a, b| b.0.total_cmp(&a.0));
    let all = || groups.iter().flat_map(|(_, l)| l.iter().flat_map(|(_, p)| p.iter()));
    // The axis spans the positive rates and the upper ends of the intervals;
    // a lower end far below every rate (a count of 1 or 2) runs off the floor.
    let positive: Vec<f64> =
        all().flat_map(|p| [Some(p.rate), p.ci.map(|c| c.1)]).flatten().filter(|v| *v > 0.0).collect();
    let any_zero = all().any(|p| p.rate == 0.0);
    let mut densities: Vec<f64> = all().map(|p| p.density).collect();
    densities.sort_by(f64::total_cmp);
    densities.dedup();
    let mut profiles: Vec<(usize, String)> =
        groups.iter().flat_map(|(_, l)| l.iter().map(|(n, _)| profile_key(n))).collect();
    profiles.sort();
    profiles.dedup();
    let heading = "Events per flight hour against traffic density";
    // One panel per Δt, at most four to a row.
    let cols = groups.len().clamp(1, 4);
    let rows_of_panels = groups.len().div_ceil(cols).max(1);
    let width = 330 + 470 * cols as u32;
    let height = 52 + 648 * rows_of_panels as u32;

    render(FIG5B_RATES, (width, height), |root| {
        if groups.is_empty() {
            return empty_figure(root, heading, "no row with a density, Δt and rate to draw");
        }
        title(root, heading)?;
        let (_, body) = root.split_vertically(52);
        let (plots, side) = body.split_horizontally(width - 330);
        let panels = plots.split_evenly((rows_of_panels, cols));
        let (y_lo, y_hi) = match (
            positive.iter().copied().fold(f64::INFINITY, f64::min),
            positive.iter().copied().fold(0.0, f64::max),
        ) {
            (lo, hi) if lo.is_finite() && hi > 0.0 => decade_range(lo / 3.0, hi),
            _ => (1e-3, 1.0),
        };
        let (d_lo, d_hi) = (densities[0], densities[densities.len() - 1]);
        let (x_lo, x_hi) = (d_lo / 1.45, d_hi * 1.45);
        let p = profiles.len() as f64;
        for (gi, ((interval, lines), panel)) in groups.iter().zip(&panels).enumerate() {
            let mut chart = ChartBuilder::on(panel)
                .caption(format!("Δt = {}", interval_label(*interval)), font(22.0))
                .margin(12)
                .margin_right(18)
                .x_label_area_size(62)
                .y_label_area_size(if gi % cols == 0 { 92 } else { 58 })
                .build_cartesian_2d(log_axis(x_lo, x_hi).log_scale(), log_axis(y_lo, y_hi).log_scale())?;
            let y_fmt = |v: &f64| power_label(*v);
            let x_fmt = |_: &f64| String::new();
            chart
                .configure_mesh()
                .disable_x_mesh()
                .x_labels(0)
                .x_label_formatter(&x_fmt)
                .x_desc("density λ (aircraft per km²)")
                .y_desc(if gi % cols == 0 { "events per flight hour (log scale)" } else { "" })
                .label_style(font(18.0))
                .axis_desc_style(font(20.0))
                .bold_line_style(GRID_BOLD)
                .light_line_style(GRID_LIGHT)
                .axis_style(INK.stroke_width(1))
                .y_labels(14)
                .y_label_formatter(&y_fmt)
                .draw()?;
            // Ticks and grid at the study's own densities.
            let mut last_label: Option<i32> = None;
            for &d in &densities {
                chart.draw_series(std::iter::once(PathElement::new(
                    vec![(d, y_lo), (d, y_hi)],
                    GRID_BOLD.stroke_width(1),
                )))?;
                let (px, py) = chart.backend_coord(&(d, y_lo));
                root.draw(&PathElement::new(vec![(px, py), (px, py + 6)], INK.stroke_width(1)))?;
                let label = short_number(d);
                let half = text_width(&label, 18.0) / 2 + 4;
                if last_label.is_none_or(|l| px - half > l) {
                    root.draw(&Text::new(label, (px, py + 9), text_style(18.0, INK, HPos::Center, VPos::Top)))?;
                    last_label = Some(px + half);
                }
            }
            // MAC (first in order) is drawn last, on top of every conflict line.
            for (name, pts) in lines.iter().rev() {
                let style = profile_style(name);
                let k = profiles.iter().position(|q| &q.1 == name).unwrap_or(0) as f64;
                // A small dodge so error bars of neighbouring profiles do not overlap.
                let dodge = 10f64.powf(0.014 * (k - (p - 1.0) / 2.0));
                let xs = |d: f64| (d * dodge).clamp(x_lo, x_hi);
                // Lines join consecutive drawable (positive) rates only.
                let mut run: Vec<(f64, f64)> = Vec::new();
                let mut runs = Vec::new();
                for pt in pts {
                    if pt.rate > 0.0 {
                        run.push((xs(pt.density), pt.rate.clamp(y_lo, y_hi)));
                    } else if !run.is_empty() {
                        runs.push(std::mem::take(&mut run));
                    }
                }
                runs.push(run);
                for r in runs.into_iter().filter(|r| r.len() > 1) {
                    chart.draw_series(LineSeries::new(r, style.color.stroke_width(style.line_width)))?;
                }
                for pt in pts {
                    let x = xs(pt.density);
                    let floor_px = chart.backend_coord(&(x, y_lo));
                    if let Some((a, b)) = pt.ci.filter(|c| c.1 > y_lo) {
                        let top = chart.backend_coord(&(x, b.clamp(y_lo, y_hi)));
                        let bottom = if a > y_lo { chart.backend_coord(&(x, a.min(y_hi))) } else { floor_px };
                        // An upper bound alone (0 events) is drawn lighter than a real interval.
                        let bar = if pt.rate > 0.0 {
                            style.color.stroke_width(2)
                        } else {
                            style.color.mix(0.45).stroke_width(2)
                        };
                        root.draw(&PathElement::new(vec![top, bottom], bar))?;
                        root.draw(&PathElement::new(vec![(top.0 - 5, top.1), (top.0 + 5, top.1)], bar))?;
                        if a > y_lo {
                            root.draw(&PathElement::new(
                                vec![(bottom.0 - 5, bottom.1), (bottom.0 + 5, bottom.1)],
                                bar,
                            ))?;
                        }
                    }
                    if pt.rate > 0.0 {
                        let at = chart.backend_coord(&(x, pt.rate.clamp(y_lo, y_hi)));
                        draw_mark(root, style.mark, at, if style.order == 0 { 7 } else { 6 }, style.color, true)?;
                    } else {
                        draw_mark(root, style.mark, (floor_px.0, floor_px.1 - 8), 6, style.color, false)?;
                    }
                }
            }
        }
        let mut entries: Vec<LegendEntry> = profiles
            .iter()
            .map(|(_, name)| {
                let s = profile_style(name);
                LegendEntry::new(
                    Swatch::Line { color: s.color, width: s.line_width, dashed: false, mark: Some(s.mark) },
                    s.label,
                )
            })
            .collect();
        if any_zero {
            entries.push(LegendEntry::new(
                Swatch::HollowMark { color: INK, mark: Mark::Circle },
                "0 events: hollow marker on\nthe bottom edge, bar to the\nupper end of the 95 % interval",
            ));
        }
        let base = side.get_base_pixel();
        let (_, lh) = draw_legend(root, (base.0 + 6, base.1 + 40), &entries, false)?;
        let mut lines = vec![
            "error bars: 95 % interval".to_string(),
            "MAC: collisions; the other".into(),
            "profiles: uNMAC conflicts".into(),
        ];
        if dropped > 0 {
            lines.push(format!("{dropped} rows with a λ, Δt or rate"));
            lines.push("not 0 or within 10⁻¹⁰⁰–10¹⁰⁰:".into());
            lines.push("not drawn".into());
        }
        draw_note(root, (base.0 + 16, base.1 + 40 + lh + 16), &lines, HPos::Left)?;
        Ok(())
    })
}
