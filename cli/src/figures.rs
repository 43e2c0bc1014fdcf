//! The study's figures as SVG: the paper's Figs. 3, 4, 5a and 5b, drawn with
//! plotters' SVG backend.
//!
//! [`write_all`] writes into a folder:
//! - `fig3_components.svg`: the densities of the three uNMAC terms (airframe
//!   half-sum, localization `ε_i + ε_j`, mobility `(V_i + V_j)·Δt`), from
//!   [`ridx::evaluation::distributions`]; always written.
//! - `fig4_mobility.svg`: the mobility term against Δt (mean, 99.9 % point,
//!   0.1–99.9 % band) with the paper's technologies
//!   ([`ridx::sizes::Technology`]) marked; always written.
//! - `fig5a_radius.svg`: the distribution of the radius per profile and Δt
//!   (violin, quartile box, whiskers at 1–99 %), from
//!   [`FigureInputs::radius_samples`]; skipped when that slice is empty.
//! - `fig5b_rates.svg`: events per flight hour against density, log y, one
//!   panel per Δt, one line per profile, 95 % error bars, from
//!   [`FigureInputs::rates`]; skipped when that slice is empty.
//!
//! Bad values never reach the drawing: a NaN, an infinity, a negative number,
//! or a zero where a log axis needs a positive one is left out, counted, and
//! the figure says how many were left out (so nothing disappears silently).
//! Zero event counts are drawn as hollow markers on the bottom edge of the
//! log axis with their 95 % upper bound, and the legend says so.
//!
//! Colours are Okabe & Ito's colour-blind-safe palette; every profile keeps
//! one colour and one marker shape in every figure. Text is SVG `<text>` in
//! the viewer's sans-serif font; plotters' SVG backend has no font metrics, so
//! legends are laid out here with a deliberately generous width estimate.

use std::collections::BTreeMap;
use std::error::Error as StdError;
use std::path::{Path, PathBuf};

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use ridx::evaluation::distributions::{
    AirframeHalfSum, HalfNormalSum, MobilityMixture, SpeedCategory, normal_pdf, pair_mobility,
};
use ridx::sizes::Technology;

/// File name of paper Fig. 3.
pub const FIG3_COMPONENTS: &str = "fig3_components.svg";
/// File name of paper Fig. 4.
pub const FIG4_MOBILITY: &str = "fig4_mobility.svg";
/// File name of paper Fig. 5a.
pub const FIG5A_RADIUS: &str = "fig5a_radius.svg";
/// File name of paper Fig. 5b.
pub const FIG5B_RATES: &str = "fig5b_rates.svg";

/// One row of the study's results (what Fig. 5b plots).
#[derive(Debug, Clone, PartialEq)]
pub struct RateRow {
    /// Density λ (aircraft per km²).
    pub density_per_km2: f64,
    /// Update and broadcast interval Δt (s).
    pub interval_s: f64,
    /// "mac", "remote_id", "remote_id_accuracy", "candidate_1", "candidate_2", "candidate_3"
    pub profile: String,
    /// Events counted.
    pub events: u64,
    /// Events per flight hour.
    pub per_flight_hour: f64,
    /// 95 % interval of per_flight_hour
    pub ci95: [f64; 2],
}

/// Radii (m) drawn from the study for one profile at one Δt (what Fig. 5a plots as violins/boxes).
#[derive(Debug, Clone, PartialEq)]
pub struct RadiusSample {
    /// Profile name, as in [`RateRow::profile`].
    pub profile: String,
    /// Δt (s).
    pub interval_s: f64,
    /// The radii (m).
    pub radii_m: Vec<f64>,
}

/// What the study hands to [`write_all`].
pub struct FigureInputs<'a> {
    /// Rows of Fig. 5b.
    pub rates: &'a [RateRow],
    /// Samples of Fig. 5a.
    pub radius_samples: &'a [RadiusSample],
}

/// Why a figure could not be written.
#[derive(Debug, thiserror::Error)]
pub enum FigureError {
    /// The output folder could not be created.
    #[error("cannot create the figure folder {path}: {source}")]
    CreateDir {
        /// The folder.
        path: PathBuf,
        /// The cause.
        #[source]
        source: std::io::Error,
    },
    /// A figure file could not be written.
    #[error("cannot write the figure {path}: {source}")]
    Write {
        /// The file.
        path: PathBuf,
        /// The cause.
        #[source]
        source: std::io::Error,
    },
    /// plotters failed while drawing a figure.
    #[error("cannot draw the figure {figure}: {message}")]
    Draw {
        /// The figure's file name.
        figure: &'static str,
        /// plotters' message.
        message: String,
    },
}

/// Writes into `dir` (created if missing) Figs. 3 and 4 always, Fig. 5a when
/// `inputs.radius_samples` is not empty and Fig. 5b when `inputs.rates` is not
/// empty; returns the paths written, in that order.
pub fn write_all(dir: &Path, inputs: &FigureInputs<'_>) -> Result<Vec<PathBuf>, FigureError> {
    std::fs::create_dir_all(dir).map_err(|source| FigureError::CreateDir { path: dir.to_path_buf(), source })?;
    let mut written = Vec::new();
    let mut save = |name: &str, svg: String| -> Result<(), FigureError> {
        let path = dir.join(name);
        std::fs::write(&path, svg).map_err(|source| FigureError::Write { path: path.clone(), source })?;
        written.push(path);
        Ok(())
    };
    save(FIG3_COMPONENTS, components_svg()?)?;
    save(FIG4_MOBILITY, mobility_svg()?)?;
    if !inputs.radius_samples.is_empty() {
        save(FIG5A_RADIUS, radius_svg(inputs.radius_samples)?)?;
    }
    if !inputs.rates.is_empty() {
        save(FIG5B_RATES, rates_svg(inputs.rates)?)?;
    }
    Ok(written)
}

// ---------------------------------------------------------------------------
// Palette, profiles, text

/// Okabe & Ito's colour-blind-safe palette.
mod palette {
    use plotters::style::RGBColor;
    pub const BLACK: RGBColor = RGBColor(0, 0, 0);
    pub const ORANGE: RGBColor = RGBColor(230, 159, 0);
    pub const SKY_BLUE: RGBColor = RGBColor(86, 180, 233);
    pub const BLUISH_GREEN: RGBColor = RGBColor(0, 158, 115);
    pub const BLUE: RGBColor = RGBColor(0, 114, 178);
    pub const VERMILLION: RGBColor = RGBColor(213, 94, 0);
    pub const REDDISH_PURPLE: RGBColor = RGBColor(204, 121, 167);
    /// Text and axes.
    pub const INK: RGBColor = RGBColor(34, 34, 34);
    /// Unknown profiles, reference lines.
    pub const GREY: RGBColor = RGBColor(120, 120, 120);
    pub const GRID_BOLD: RGBColor = RGBColor(215, 215, 215);
    pub const GRID_LIGHT: RGBColor = RGBColor(238, 238, 238);
    pub const WHITE: RGBColor = RGBColor(255, 255, 255);
}
use palette::{
    BLACK, BLUE, BLUISH_GREEN, GREY, GRID_BOLD, GRID_LIGHT, INK, ORANGE, REDDISH_PURPLE, SKY_BLUE, VERMILLION, WHITE,
};

/// Marker shapes (a second cue beside colour).
#[derive(Debug, Clone, Copy, PartialEq)]
enum Mark {
    Square,
    Circle,
    Diamond,
    TriangleUp,
    TriangleDown,
    Pentagon,
}

/// How one profile is drawn everywhere.
#[derive(Debug, Clone)]
struct ProfileStyle {
    /// Position in legends and groups.
    order: usize,
    label: String,
    color: RGBColor,
    mark: Mark,
    /// MAC (the truth) is drawn heavier.
    line_width: u32,
}

/// The contract's profile names, in the order the figures list them.
const PROFILES: [(&str, &str, RGBColor, Mark); 6] = [
    ("mac", "MAC (collision)", BLACK, Mark::Square),
    ("remote_id", "Remote ID", VERMILLION, Mark::Circle),
    ("remote_id_accuracy", "Remote ID + accuracy class", ORANGE, Mark::Diamond),
    ("candidate_1", "Candidate 1", REDDISH_PURPLE, Mark::TriangleUp),
    ("candidate_2", "Candidate 2", BLUE, Mark::TriangleDown),
    ("candidate_3", "Candidate 3", BLUISH_GREEN, Mark::Pentagon),
];

fn profile_style(name: &str) -> ProfileStyle {
    match PROFILES.iter().position(|(n, ..)| *n == name) {
        Some(i) => {
            let (_, label, color, mark) = PROFILES[i];
            ProfileStyle { order: i, label: label.into(), color, mark, line_width: if i == 0 { 4 } else { 2 } }
        }
        None => ProfileStyle {
            order: PROFILES.len(),
            // A legend line stays on the canvas.
            label: if name.chars().count() > 28 {
                name.chars().take(27).chain(std::iter::once('…')).collect()
            } else {
                name.into()
            },
            color: if name.is_empty() { GREY } else { SKY_BLUE },
            mark: Mark::Circle,
            line_width: 2,
        },
    }
}

/// Sort key of a profile name: contract order first, then by name.
fn profile_key(name: &str) -> (usize, String) {
    (profile_style(name).order, name.to_string())
}

fn text_style(size: f64, color: RGBColor, h: HPos, v: VPos) -> TextStyle<'static> {
    FontDesc::new(FontFamily::SansSerif, size, FontStyle::Normal).color(&color).pos(Pos::new(h, v))
}

fn font(size: f64) -> TextStyle<'static> {
    text_style(size, INK, HPos::Left, VPos::Top)
}

/// Generous width estimate of `text` in pixels at plotters font size `size`
/// (the SVG backend writes `font-size = size/1.24`; a sans-serif glyph is at
/// most about 0.58 em wide on average).
fn text_width(text: &str, size: f64) -> i32 {
    (text.chars().count() as f64 * 0.58 * size / 1.24).ceil() as i32
}

/// `v` with at most `decimals` decimals and no trailing zeros.
fn trim_number(v: f64, decimals: usize) -> String {
    let s = format!("{v:.decimals$}");
    let s = if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_string() } else { s };
    if s == "-0" { "0".into() } else { s }
}

/// The magnitudes a log axis takes: beyond them plotters' tick arithmetic
/// overflows (a span of 10³⁰⁰ makes its tick count infinite).
const MIN_MAGNITUDE: f64 = 1e-100;
const MAX_MAGNITUDE: f64 = 1e100;

/// A value a log axis can show.
fn drawable(v: f64) -> bool {
    (MIN_MAGNITUDE..=MAX_MAGNITUDE).contains(&v)
}

/// A number for a label: plain between 10⁻³ and 10⁶, else in e-notation.
fn short_number(v: f64) -> String {
    if v == 0.0 || (1e-3..1e6).contains(&v.abs()) { significant(v, 4) } else { format!("{v:.2e}") }
}

/// `v` rounded to `digits` significant digits, without trailing zeros.
fn significant(v: f64, digits: i32) -> String {
    if !(v.is_finite() && v != 0.0) {
        return trim_number(v, 0);
    }
    let decimals = (digits - 1 - v.abs().log10().floor() as i32).max(0) as usize;
    trim_number(v, decimals)
}

/// Δt as "1 s", "100 ms", "0.125 ms".
fn interval_label(s: f64) -> String {
    if s >= 1.0 { format!("{} s", short_number(s)) } else { format!("{} ms", short_number(s * 1000.0)) }
}

/// The exponent of `v` when it is a power of ten.
fn decade_of(v: f64) -> Option<i32> {
    if !(v.is_finite() && v > 0.0) {
        return None;
    }
    let l = v.log10();
    let e = l.round();
    ((l - e).abs() < 1e-6).then_some(e as i32)
}

/// "10⁻³" for powers of ten, "" otherwise.
fn power_label(v: f64) -> String {
    const SUP: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    match decade_of(v) {
        Some(0) => "1".into(),
        Some(1) => "10".into(),
        Some(e) => {
            let mut s = String::from("10");
            if e < 0 {
                s.push('⁻');
            }
            for d in e.unsigned_abs().to_string().bytes() {
                s.push(SUP[usize::from(d - b'0')]);
            }
            s
        }
        None => String::new(),
    }
}

/// "0.01", "1", "1000" for powers of ten from 10⁻⁴ to 10⁵, "10ⁿ" beyond, "" between.
fn decimal_power_label(v: f64) -> String {
    match decade_of(v) {
        Some(e) if (-4..=5).contains(&e) => trim_number(10f64.powi(e), 4),
        Some(_) => power_label(v),
        None => String::new(),
    }
}

/// The smallest range of whole decades holding `[lo, hi]` (both > 0), at least one decade wide.
fn decade_range(lo: f64, hi: f64) -> (f64, f64) {
    let a = lo.log10().floor();
    let mut b = hi.log10().ceil();
    if b <= a {
        b = a + 1.0;
    }
    (10f64.powf(a), 10f64.powf(b))
}

/// `(lo, hi)` widened by a hair: plotters puts a log axis label at a power of
/// ten only when it lies inside the range after rounding.
fn log_axis(lo: f64, hi: f64) -> std::ops::Range<f64> {
    lo * (1.0 - 1e-9)..hi * (1.0 + 1e-9)
}

// ---------------------------------------------------------------------------
// Drawing helpers (all pixel drawing is on the root area, in absolute pixels)

type Root<'a> = DrawingArea<SVGBackend<'a>, Shift>;
type DrawResult = Result<(), Box<dyn StdError>>;

/// Draws a figure into an SVG string.
fn render(
    figure: &'static str,
    size: (u32, u32),
    draw: impl FnOnce(&Root<'_>) -> DrawResult,
) -> Result<String, FigureError> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        let result = root
            .fill(&WHITE)
            .map_err(|e| -> Box<dyn StdError> { Box::new(e) })
            .and_then(|()| draw(&root))
            .and_then(|()| root.present().map_err(|e| -> Box<dyn StdError> { Box::new(e) }));
        result.map_err(|e| FigureError::Draw { figure, message: e.to_string() })?;
    }
    Ok(svg)
}

/// The points of a marker of radius `r` around `(x, y)`.
fn mark_polygon(mark: Mark, (x, y): (i32, i32), r: i32) -> Vec<(i32, i32)> {
    let regular = |n: usize, start: f64, scale: f64| -> Vec<(i32, i32)> {
        (0..n)
            .map(|k| {
                let a = start + k as f64 * std::f64::consts::TAU / n as f64;
                let rr = f64::from(r) * scale;
                (x + (rr * a.cos()).round() as i32, y - (rr * a.sin()).round() as i32)
            })
            .collect()
    };
    use std::f64::consts::FRAC_PI_2;
    match mark {
        Mark::Square => vec![(x - r, y - r), (x + r, y - r), (x + r, y + r), (x - r, y + r)],
        Mark::Circle => regular(16, 0.0, 1.0),
        Mark::Diamond => regular(4, FRAC_PI_2, 1.25),
        Mark::TriangleUp => regular(3, FRAC_PI_2, 1.3),
        Mark::TriangleDown => regular(3, -FRAC_PI_2, 1.3),
        Mark::Pentagon => regular(5, FRAC_PI_2, 1.15),
    }
}

/// A marker; hollow ones are white inside.
fn draw_mark(root: &Root<'_>, mark: Mark, at: (i32, i32), r: i32, color: RGBColor, filled: bool) -> DrawResult {
    let points = mark_polygon(mark, at, r);
    if mark == Mark::Circle {
        if filled {
            root.draw(&Circle::new(at, r, color.filled()))?;
        } else {
            root.draw(&Circle::new(at, r, WHITE.filled()))?;
            root.draw(&Circle::new(at, r, color.stroke_width(2)))?;
        }
        return Ok(());
    }
    root.draw(&Polygon::new(points.clone(), if filled { color.filled() } else { WHITE.filled() }))?;
    let mut closed = points;
    closed.push(closed[0]);
    root.draw(&PathElement::new(closed, color.stroke_width(if filled { 1 } else { 2 })))?;
    Ok(())
}

/// A legend entry's picture.
#[derive(Debug, Clone)]
enum Swatch {
    /// A line, maybe dashed, maybe with a marker.
    Line { color: RGBColor, width: u32, dashed: bool, mark: Option<Mark> },
    /// A filled box.
    Fill { color: RGBColor, alpha: f64 },
    /// A hollow marker with a bar above (a zero count's upper bound).
    HollowMark { color: RGBColor, mark: Mark },
}

#[derive(Debug, Clone)]
struct LegendEntry {
    swatch: Swatch,
    /// May hold '\n'; the lines after the first are drawn smaller and grey.
    label: String,
}

impl LegendEntry {
    fn new(swatch: Swatch, label: impl Into<String>) -> Self {
        Self { swatch, label: label.into() }
    }
}

const LEGEND_FONT: f64 = 19.0;
const LEGEND_SUB_FONT: f64 = 16.0;
const SWATCH_W: i32 = 40;

fn legend_line_height(size: f64) -> i32 {
    (size * 1.05).ceil() as i32
}

fn legend_size(entries: &[LegendEntry]) -> (i32, i32) {
    let mut w = 0;
    let mut h = 0;
    for e in entries {
        for (k, line) in e.label.split('\n').enumerate() {
            let size = if k == 0 { LEGEND_FONT } else { LEGEND_SUB_FONT };
            w = w.max(SWATCH_W + 10 + text_width(line, size));
            h += legend_line_height(size);
        }
        h += 6;
    }
    (w + 20, h + 14)
}

/// Draws a legend with its top-left corner at `at`; returns its size.
fn draw_legend(
    root: &Root<'_>,
    at: (i32, i32),
    entries: &[LegendEntry],
    framed: bool,
) -> Result<(i32, i32), Box<dyn StdError>> {
    let (w, h) = legend_size(entries);
    let (x0, y0) = at;
    if framed {
        root.draw(&Rectangle::new([(x0, y0), (x0 + w, y0 + h)], WHITE.mix(0.92).filled()))?;
        root.draw(&Rectangle::new([(x0, y0), (x0 + w, y0 + h)], GRID_BOLD.stroke_width(1)))?;
    }
    let mut y = y0 + 8;
    for e in entries {
        let line_h = legend_line_height(LEGEND_FONT);
        let cy = y + line_h / 2;
        let (sx0, sx1) = (x0 + 10, x0 + 10 + SWATCH_W);
        match &e.swatch {
            Swatch::Line { color, width, dashed, mark } => {
                let style = color.stroke_width(*width);
                if *dashed {
                    root.draw(&plotters::element::DashedPathElement::new(vec![(sx0, cy), (sx1, cy)], 8, 5, style))?;
                } else {
                    root.draw(&PathElement::new(vec![(sx0, cy), (sx1, cy)], style))?;
                }
                if let Some(m) = mark {
                    draw_mark(root, *m, ((sx0 + sx1) / 2, cy), 6, *color, true)?;
                }
            }
            Swatch::Fill { color, alpha } => {
                root.draw(&Rectangle::new([(sx0, cy - 8), (sx1, cy + 8)], color.mix(*alpha).filled()))?;
                root.draw(&Rectangle::new([(sx0, cy - 8), (sx1, cy + 8)], color.stroke_width(1)))?;
            }
            Swatch::HollowMark { color, mark } => {
                let mx = (sx0 + sx1) / 2;
                root.draw(&PathElement::new(vec![(mx, cy - 10), (mx, cy + 4)], color.stroke_width(2)))?;
                root.draw(&PathElement::new(vec![(mx - 5, cy - 10), (mx + 5, cy - 10)], color.stroke_width(2)))?;
                draw_mark(root, *mark, (mx, cy + 4), 6, *color, false)?;
            }
        }
        let tx = sx1 + 10;
        for (k, line) in e.label.split('\n').enumerate() {
            let (size, color) = if k == 0 { (LEGEND_FONT, INK) } else { (LEGEND_SUB_FONT, GREY) };
            let lh = legend_line_height(size);
            root.draw(&Text::new(
                line.to_string(),
                (tx, y + lh / 2),
                text_style(size, color, HPos::Left, VPos::Center),
            ))?;
            y += lh;
        }
        y += 6;
    }
    Ok((w, h))
}

/// Bottom-centre caption line(s) in grey.
fn draw_note(root: &Root<'_>, at: (i32, i32), lines: &[String], h: HPos) -> DrawResult {
    for (k, line) in lines.iter().enumerate() {
        root.draw(&Text::new(line.clone(), (at.0, at.1 + k as i32 * 22), text_style(16.0, GREY, h, VPos::Top)))?;
    }
    Ok(())
}

fn title(root: &Root<'_>, text: &str) -> DrawResult {
    let (w, _) = root.dim_in_pixel();
    root.draw(&Text::new(text.to_string(), (w as i32 / 2, 14), text_style(27.0, INK, HPos::Center, VPos::Top)))?;
    Ok(())
}

/// A plotter-drawn figure with nothing valid to show: the title and why.
fn empty_figure(root: &Root<'_>, heading: &str, reason: &str) -> DrawResult {
    title(root, heading)?;
    let (w, h) = root.dim_in_pixel();
    root.draw(&Text::new(
        reason.to_string(),
        (w as i32 / 2, h as i32 / 2),
        text_style(22.0, GREY, HPos::Center, VPos::Center),
    ))?;
    Ok(())
}

// ---------------------------------------------------------------------------
// Fig. 3: densities of the three terms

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
fn mobility_pdf(interval_s: f64, x: f64) -> f64 {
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

// ---------------------------------------------------------------------------
// Fig. 4: mobility term against Δt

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

// ---------------------------------------------------------------------------
// Fig. 5a: radius distributions

/// Linear-interpolation quantile of sorted, non-empty data.
fn quantile_sorted(sorted: &[f64], p: f64) -> f64 {
    let n = sorted.len();
    let h = p.clamp(0.0, 1.0) * (n - 1) as f64;
    let i = (h.floor() as usize).min(n - 1);
    let f = h - i as f64;
    if i + 1 < n { sorted[i] + f * (sorted[i + 1] - sorted[i]) } else { sorted[i] }
}

/// One distribution of Fig. 5a, its draws sorted.
struct Distribution {
    profile: String,
    sorted: Vec<f64>,
}

impl Distribution {
    fn q(&self, p: f64) -> f64 {
        quantile_sorted(&self.sorted, p)
    }

    /// The violin's outline in log10 space: (log10 r, relative width in [0, 1])
    /// over the 0.5–99.5 % range, by a binned Gaussian kernel density with
    /// Silverman's bandwidth.
    fn violin(&self) -> Vec<(f64, f64)> {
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

// ---------------------------------------------------------------------------
// Fig. 5b: events per flight hour against density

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
            for (name, pts) in lines {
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

#[cfg(test)]
mod tests {
    use super::*;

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
}
