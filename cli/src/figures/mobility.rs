//! Fig. 4: mobility term against Δt.

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};

use super::draw::{LegendEntry, Swatch, draw_legend, draw_mark, draw_note, render, title};
use super::style::palette::{GREY, GRID_BOLD, GRID_LIGHT, INK, REDDISH_PURPLE};
use super::style::{
    Mark, decade_of, decimal_power_label, font, interval_label, log_axis, significant, text_style, trim_number,
};
use super::{FIG4_MOBILITY, FigureError};
use ridx::evaluation::distributions::MobilityMixture;
use ridx::sizes::Technology;

/// The upper end of 5G NR sidelink's Δt in the paper's Table (0.125–1 ms);
/// [`Technology::min_interval_s`] gives the lower end.
const NR_SIDELINK_MAX_INTERVAL_S: f64 = 0.001;

/// Paper Fig. 4 as SVG.
pub fn mobility_svg() -> Result<String, FigureError> {
    render(FIG4_MOBILITY, (1400, 760), |root| {
        title(root, "Mobility term (Vᵢ + Vⱼ)·Δt against the update interval Δt")?;
        let (_, body) = root.split_vertically(52);
        let (plot_area, side) = body.split_horizontally(1060);
        let (x_lo, x_hi, y_lo, y_hi) = (1e-4, 10.0, 1e-3, 1e3);
        let mut chart = ChartBuilder::on(&plot_area)
            .margin(14)
            .margin_right(20)
            .x_label_area_size(62)
            .y_label_area_size(96)
            .build_cartesian_2d(log_axis(x_lo, x_hi).log_scale(), log_axis(y_lo, y_hi).log_scale())?;
        let x_fmt = |v: &f64| if decade_of(*v).is_some() { interval_label(*v) } else { String::new() };
        let y_fmt = |v: &f64| decimal_power_label(*v);
        chart
            .configure_mesh()
            .x_desc("update and broadcast interval Δt (log scale)")
            .y_desc("mobility term (Vᵢ + Vⱼ)·Δt (m, log scale)")
            .label_style(font(18.0))
            .axis_desc_style(font(20.0))
            .bold_line_style(GRID_BOLD)
            .light_line_style(GRID_LIGHT)
            .axis_style(INK.stroke_width(1))
            .x_labels(12)
            .y_labels(12)
            .x_label_formatter(&x_fmt)
            .y_label_formatter(&y_fmt)
            .draw()?;

        let nr_lo = Technology::NrSidelink.min_interval_s();
        chart.draw_series(std::iter::once(Rectangle::new(
            [(nr_lo, y_lo), (NR_SIDELINK_MAX_INTERVAL_S, y_hi)],
            GREY.mix(0.12).filled(),
        )))?;

        let n = 240;
        let dts: Vec<f64> = (0..=n).map(|k| x_lo * (x_hi / x_lo).powf(k as f64 / n as f64)).collect();
        let quantile = |dt: f64, p: f64| MobilityMixture { interval_s: dt }.quantile(p).unwrap_or(f64::NAN);
        let clamp = |y: f64| if y.is_finite() { y.clamp(y_lo, y_hi) } else { y_lo };
        let upper: Vec<(f64, f64)> = dts.iter().map(|&dt| (dt, clamp(quantile(dt, 0.999)))).collect();
        let lower: Vec<(f64, f64)> = dts.iter().map(|&dt| (dt, clamp(quantile(dt, 0.001)))).collect();
        let mean: Vec<(f64, f64)> =
            dts.iter().map(|&dt| (dt, clamp(MobilityMixture { interval_s: dt }.mean()))).collect();
        let band: Vec<(f64, f64)> = upper.iter().copied().chain(lower.iter().rev().copied()).collect();
        chart.draw_series(std::iter::once(Polygon::new(band, REDDISH_PURPLE.mix(0.16).filled())))?;
        chart.draw_series(DashedLineSeries::new(vec![(x_lo, 1.0), (x_hi, 1.0)], 6, 5, GREY.stroke_width(2)))?;
        {
            let (px, py) = chart.backend_coord(&(x_lo, 1.0));
            root.draw(&Text::new("1 m", (px + 8, py - 4), text_style(17.0, GREY, HPos::Left, VPos::Bottom)))?;
        }
        chart.draw_series(LineSeries::new(mean, REDDISH_PURPLE.stroke_width(3)))?;
        chart.draw_series(DashedLineSeries::new(upper, 10, 6, REDDISH_PURPLE.stroke_width(3)))?;

        // The technologies, grouped by Δt (Bluetooth LE and Bluetooth share 10 ms).
        let mut groups: Vec<(f64, Vec<&'static str>)> = Vec::new();
        for t in Technology::ALL {
            let dt = t.min_interval_s();
            match groups.iter_mut().find(|(g, _)| *g == dt) {
                Some((_, names)) => names.push(t.name()),
                None => groups.push((dt, vec![t.name()])),
            }
        }
        groups.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut table = Vec::new();
        for (dt, names) in &groups {
            let is_nr = names.contains(&Technology::NrSidelink.name());
            let spots: Vec<f64> = if is_nr { vec![*dt, NR_SIDELINK_MAX_INTERVAL_S] } else { vec![*dt] };
            for &x in &spots {
                chart.draw_series(DashedLineSeries::new(vec![(x, y_lo), (x, y_hi)], 3, 4, GREY.stroke_width(2)))?;
                for y in [MobilityMixture { interval_s: x }.mean(), quantile(x, 0.999)] {
                    if y.is_finite() && y > y_lo && y < y_hi {
                        draw_mark(root, Mark::Circle, chart.backend_coord(&(x, y)), 5, INK, true)?;
                    }
                }
            }
            let span = if is_nr {
                format!("{}–{}", trim_number(dt * 1000.0, 3), interval_label(NR_SIDELINK_MAX_INTERVAL_S))
            } else {
                interval_label(*dt)
            };
            let label = format!("{} ({span})", names.join(", "));
            let centre = if is_nr { (dt * NR_SIDELINK_MAX_INTERVAL_S).sqrt() } else { *dt };
            // Left of 0.1 s the curves run low: label from the top down; right of it, from the bottom up.
            if centre < 0.1 {
                let (px, py) = chart.backend_coord(&(centre, y_hi));
                root.draw(&Text::new(
                    label,
                    (px - 5, py + 10),
                    text_style(17.0, INK, HPos::Right, VPos::Bottom).transform(FontTransform::Rotate270),
                ))?;
            } else {
                let (px, py) = chart.backend_coord(&(centre, y_lo));
                root.draw(&Text::new(
                    label,
                    (px - 5, py - 10),
                    text_style(17.0, INK, HPos::Left, VPos::Bottom).transform(FontTransform::Rotate270),
                ))?;
            }
            let q_lo = quantile(*dt, 0.999);
            let q_hi = quantile(*spots.last().unwrap_or(dt), 0.999);
            let value = |v: f64| format!("{} m", significant(v, 2));
            let value = if is_nr { format!("{}–{}", value(q_lo), value(q_hi)) } else { value(q_lo) };
            table.push(format!("{}: {value}", names.join(", ")));
        }

        let legend = [
            LegendEntry::new(Swatch::Line { color: REDDISH_PURPLE, width: 3, dashed: false, mark: None }, "mean"),
            LegendEntry::new(
                Swatch::Line { color: REDDISH_PURPLE, width: 3, dashed: true, mark: None },
                "99.9 % quantile",
            ),
            LegendEntry::new(Swatch::Fill { color: REDDISH_PURPLE, alpha: 0.16 }, "0.1 % to 99.9 % of pairs"),
            LegendEntry::new(
                Swatch::Line { color: GREY, width: 2, dashed: true, mark: Some(Mark::Circle) },
                "technology Δt\n(paper's Table of technologies)",
            ),
            LegendEntry::new(Swatch::Fill { color: GREY, alpha: 0.12 }, "5G NR Sidelink range"),
        ];
        let base = side.get_base_pixel();
        let (_, lh) = draw_legend(root, (base.0 + 6, base.1 + 22), &legend, false)?;
        let mut notes = vec!["99.9 % of the term at each Δt:".to_string()];
        notes.extend(table.iter().map(|t| format!("  {t}")));
        notes.push(String::new());
        notes.push("V ~ N(V_c, σ_v²) per aircraft,".into());
        notes.push("σ_v = (V_max − V_c)/3, category".into());
        notes.push("uniform over the paper's four".into());
        draw_note(root, (base.0 + 16, base.1 + 22 + lh + 16), &notes, HPos::Left)?;
        Ok(())
    })
}
