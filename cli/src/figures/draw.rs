//! Drawing helpers (all pixel drawing is on the root area, in absolute pixels).

use std::error::Error as StdError;

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};

use super::FigureError;
use super::style::palette::{GREY, GRID_BOLD, INK, WHITE};
use super::style::{Mark, text_style, text_width};

pub(super) type Root<'a> = DrawingArea<SVGBackend<'a>, Shift>;
pub(super) type DrawResult = Result<(), Box<dyn StdError>>;

/// Draws a figure into an SVG string.
pub(super) fn render(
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
pub(super) fn draw_mark(
    root: &Root<'_>,
    mark: Mark,
    at: (i32, i32),
    r: i32,
    color: RGBColor,
    filled: bool,
) -> DrawResult {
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
pub(super) enum Swatch {
    /// A line, maybe dashed, maybe with a marker.
    Line { color: RGBColor, width: u32, dashed: bool, mark: Option<Mark> },
    /// A filled box.
    Fill { color: RGBColor, alpha: f64 },
    /// A hollow marker with a bar above (a zero count's upper bound).
    HollowMark { color: RGBColor, mark: Mark },
}

#[derive(Debug, Clone)]
pub(super) struct LegendEntry {
    swatch: Swatch,
    /// May hold '\n'; the lines after the first are drawn smaller and grey.
    label: String,
}

impl LegendEntry {
    pub(super) fn new(swatch: Swatch, label: impl Into<String>) -> Self {
        Self { swatch, label: label.into() }
    }
}

const LEGEND_FONT: f64 = 19.0;
const LEGEND_SUB_FONT: f64 = 16.0;
const SWATCH_W: i32 = 40;

fn legend_line_height(size: f64) -> i32 {
    (size * 1.05).ceil() as i32
}

pub(super) fn legend_size(entries: &[LegendEntry]) -> (i32, i32) {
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
pub(super) fn draw_legend(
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
pub(super) fn draw_note(root: &Root<'_>, at: (i32, i32), lines: &[String], h: HPos) -> DrawResult {
    for (k, line) in lines.iter().enumerate() {
        root.draw(&Text::new(line.clone(), (at.0, at.1 + k as i32 * 22), text_style(16.0, GREY, h, VPos::Top)))?;
    }
    Ok(())
}

pub(super) fn title(root: &Root<'_>, text: &str) -> DrawResult {
    let (w, _) = root.dim_in_pixel();
    root.draw(&Text::new(text.to_string(), (w as i32 / 2, 14), text_style(27.0, INK, HPos::Center, VPos::Top)))?;
    Ok(())
}

/// A plotter-drawn figure with nothing valid to show: the title and why.
pub(super) fn empty_figure(root: &Root<'_>, heading: &str, reason: &str) -> DrawResult {
    title(root, heading)?;
    let (w, h) = root.dim_in_pixel();
    root.draw(&Text::new(
        reason.to_string(),
        (w as i32 / 2, h as i32 / 2),
        text_style(22.0, GREY, HPos::Center, VPos::Center),
    ))?;
    Ok(())
}
