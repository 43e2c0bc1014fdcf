//! Fig. 3: densities of the three terms.

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};

use super::draw::{DrawResult, LegendEntry, Root, Swatch, draw_legend, draw_note, legend_size, render, title};
use super::style::palette::{BLUE, BLUISH_GREEN, GRID_BOLD, GRID_LIGHT, INK, ORANGE, REDDISH_PURPLE, VERMILLION};
use super::style::{font, text_style, trim_number};
use super::{FIG3_COMPONENTS, FigureError};
use ridx::evaluation::distributions::{
    AirframeHalfSum, HalfNormalSum, MobilityMixture, SpeedCategory, normal_pdf, pair_mobility,
};

/// A density to draw.
struct Curve {
    legend: String,
    color: RGBColor,
    dashed: bool,
    points: Vec<(f64, f64)>,
}

/// A vertical reference line with a label beside it.
struct Bound {
    x: f64,
    label: String,
}

fn sample_curve(f: impl Fn(f64) -> f64, x_max: f64, n: usize) -> Vec<(f64, f64)> {
    (0..=n)
        .map(|k| {
            let x = x_max * k as f64 / n as f64;
            let y = f(x);
            (x, if y.is_finite() && y > 0.0 { y } else { 0.0 })
        })
        .collect()
}

/// The density of the mobility mixture `(V_i + V_j)·Δt` (16 equally likely category pairs).
pub(super) fn mobility_pdf(interval_s: f64, x: f64) -> f64 {
    let c = &SpeedCategory::PAPER;
    let mut sum = 0.0;
    for a in c {
        for b in c {
            let (m, s) = pair_mobility(a, b, interval_s);
            if s > 0.0 {
                sum += normal_pdf((x - m) / s) / s;
            }
        }
    }
    sum / (c.len() * c.len()) as f64
}

#[allow(clippy::too_many_arguments)]
fn density_panel(
    root: &Root<'_>,
    area: &Root<'_>,
    caption: &str,
    x_desc: &str,
    x_max: f64,
    curves: &[Curve],
    bounds: &[Bound],
    legend_right_of_bound: bool,
) -> DrawResult {
    let peak = curves.iter().flat_map(|c| c.points.iter().map(|p| p.1)).fold(0.0, f64::max);
    let y_max = if peak > 0.0 { peak * 1.55 } else { 1.0 };
    let mut chart = ChartBuilder::on(area)
        .caption(caption, font(22.0))
        .margin(12)
        .margin_right(26)
        .x_label_area_size(58)
        .y_label_area_size(80)
        .build_cartesian_2d(0.0..x_max, 0.0..y_max)?;
    let x_fmt = |v: &f64| trim_number(*v, 2);
    let y_fmt = |v: &f64| trim_number(*v, 4);
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc("probability density (1/m)")
        .label_style(font(18.0))
        .axis_desc_style(font(20.0))
        .bold_line_style(GRID_BOLD)
        .light_line_style(GRID_LIGHT)
        .axis_style(INK.stroke_width(1))
        .max_light_lines(1)
        .x_labels(8)
        .y_labels(7)
        .x_label_formatter(&x_fmt)
        .y_label_formatter(&y_fmt)
        .draw()?;
    for c in curves {
        chart.draw_series(AreaSeries::new(c.points.clone(), 0.0, c.color.mix(0.10)))?;
        if c.dashed {
            chart.draw_series(DashedLineSeries::new(c.points.clone(), 10, 6, c.color.stroke_width(3)))?;
        } else {
            chart.draw_series(LineSeries::new(c.points.clone(), c.color.stroke_width(3)))?;
        }
    }
    for b in bounds {
        chart.draw_series(DashedLineSeries::new(vec![(b.x, 0.0), (b.x, y_max)], 9, 6, VERMILLION.stroke_width(2)))?;
        let (px, py) = chart.backend_coord(&(b.x, y_max));
        // Rotated a quarter turn, reading upwards, just right of the line.
        root.draw(&Text::new(
            b.label.clone(),
            (px + 8, py + 10),
            text_style(17.0, VERMILLION, HPos::Right, VPos::Top).transform(FontTransform::Rotate270),
        ))?;
    }
    let entries: Vec<LegendEntry> = curves
        .iter()
        .map(|c| LegendEntry::new(Swatch::Line { color: c.color, width: 3, dashed: c.dashed, mark: None }, &c.legend))
        .collect();
    let (lw, _) = legend_size(&entries);
    let (right, top) = {
        let (px, py) = chart.backend_coord(&(x_max, y_max));
        match bounds.first() {
            Some(b) if !legend_right_of_bound => (chart.backend_coord(&(b.x, y_max)).0 - 14, py + 10),
            _ => (px - 10, py + 10),
        }
    };
    draw_legend(root, (right - lw, top), &entries, true)?;
    Ok(())
}

/// Paper Fig. 3 as SVG.
pub fn components_svg() -> Result<String, FigureError> {
    render(FIG3_COMPONENTS, (1740, 600), |root| {
        title(root, "Terms of the uNMAC radius r = (dᵢ + dⱼ)/2 + εᵢ + εⱼ + (Vᵢ + Vⱼ)·Δt: probability densities")?;
        let (_, body) = root.split_vertically(56);
        let (body, foot) = body.split_vertically(510);
        let panels = body.split_evenly((1, 3));

        let airframe = AirframeHalfSum::PAPER;
        let q = |p: f64| airframe.quantile(p).unwrap_or(f64::NAN);
        density_panel(
            root,
            &panels[0],
            "(a) airframe",
            "(dᵢ + dⱼ)/2 (m)",
            8.5,
            &[Curve {
                legend: format!(
                    "dᵢ, dⱼ ~ U[0, {} m]\nmean {:.2} m · 99.9 %: {:.2} m",
                    trim_number(airframe.max_m, 2),
                    airframe.mean(),
                    q(0.999)
                ),
                color: BLUE,
                dashed: false,
                points: sample_curve(|x| airframe.pdf(x), 8.5, 340),
            }],
            &[Bound { x: 7.5, label: "Remote ID: 7.5 m".into() }],
            false,
        )?;

        let mut curves = Vec::new();
        for (three_sigma, aod, color, dashed) in
            [(5.7, "zero AOD", BLUISH_GREEN, false), (13.85, "any AOD", ORANGE, true)]
        {
            if let Some(h) = HalfNormalSum::from_three_sigma(three_sigma) {
                curves.push(Curve {
                    legend: format!(
                        "GPS 3σ = {} m ({aod})\nmean {:.2} m · 99.9 %: {:.2} m",
                        trim_number(three_sigma, 2),
                        h.mean(),
                        h.quantile(0.999).unwrap_or(f64::NAN)
                    ),
                    color,
                    dashed,
                    points: sample_curve(|x| h.pdf(x), 90.0, 900),
                });
            }
        }
        density_panel(
            root,
            &panels[1],
            "(b) localization",
            "εᵢ + εⱼ (m)",
            90.0,
            &curves,
            &[Bound { x: 80.0, label: "Remote ID: 40 + 40 = 80 m".into() }],
            false,
        )?;

        let dt = 1.0;
        let mobility = MobilityMixture { interval_s: dt };
        density_panel(
            root,
            &panels[2],
            "(c) mobility, Δt = 1 s",
            "(Vᵢ + Vⱼ)·Δt (m)",
            140.0,
            &[Curve {
                legend: format!(
                    "4 speed categories, uniform\nmean {:.1} m · 99.9 %: {:.1} m",
                    mobility.mean(),
                    mobility.quantile(0.999).unwrap_or(f64::NAN)
                ),
                color: REDDISH_PURPLE,
                dashed: false,
                points: sample_curve(|x| mobility_pdf(dt, x), 140.0, 700),
            }],
            &[],
            true,
        )?;
        let (w, _) = foot.dim_in_pixel();
        let base = foot.get_base_pixel();
        draw_note(
            root,
            (base.0 + w as i32 / 2, base.1 + 2),
            &["ε = |X|, X ~ N(0, σ²) per aircraft; V ~ N(V_c, σ_v²), σ_v = (V_max − V_c)/3, category drawn \
               uniformly from the paper's four; dashed vermillion: the standard Remote ID bounds"
                .into()],
            HPos::Center,
        )?;
        Ok(())
    })
}
