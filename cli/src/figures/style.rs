//! Palette, profiles, text.

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// Okabe & Ito's colour-blind-safe palette.
pub(super) mod palette {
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
use palette::{BLACK, BLUE, BLUISH_GREEN, GREY, INK, ORANGE, REDDISH_PURPLE, SKY_BLUE, VERMILLION};

/// Marker shapes (a second cue beside colour).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Mark {
    Square,
    Circle,
    Diamond,
    TriangleUp,
    TriangleDown,
    Pentagon,
}

/// How one profile is drawn everywhere.
#[derive(Debug, Clone)]
pub(super) struct ProfileStyle {
    /// Position in legends and groups.
    pub(super) order: usize,
    pub(super) label: String,
    pub(super) color: RGBColor,
    pub(super) mark: Mark,
    /// MAC (the truth) is drawn heavier.
    pub(super) line_width: u32,
}

/// The contract's profile names, in the order the figures list them.
pub(super) const PROFILES: [(&str, &str, RGBColor, Mark); 6] = [
    ("mac", "MAC (collision)", BLACK, Mark::Square),
    ("remote_id", "Remote ID", VERMILLION, Mark::Circle),
    ("remote_id_accuracy", "Remote ID + accuracy class", ORANGE, Mark::Diamond),
    ("candidate_1", "Candidate 1", REDDISH_PURPLE, Mark::TriangleUp),
    ("candidate_2", "Candidate 2", BLUE, Mark::TriangleDown),
    ("candidate_3", "Candidate 3", BLUISH_GREEN, Mark::Pentagon),
];

pub(super) fn profile_style(name: &str) -> ProfileStyle {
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
pub(super) fn profile_key(name: &str) -> (usize, String) {
    (profile_style(name).order, name.to_string())
}

pub(super) fn text_style(size: f64, color: RGBColor, h: HPos, v: VPos) -> TextStyle<'static> {
    FontDesc::new(FontFamily::SansSerif, size, FontStyle::Normal).color(&color).pos(Pos::new(h, v))
}

pub(super) fn font(size: f64) -> TextStyle<'static> {
    text_style(size, INK, HPos::Left, VPos::Top)
}

/// Generous width estimate of `text` in pixels at plotters font size `size`
/// (the SVG backend writes `font-size = size/1.24`; a sans-serif glyph is at
/// most about 0.58 em wide on average).
pub(super) fn text_width(text: &str, size: f64) -> i32 {
    (text.chars().count() as f64 * 0.58 * size / 1.24).ceil() as i32
}

/// `v` with at most `decimals` decimals and no trailing zeros.
pub(super) fn trim_number(v: f64, decimals: usize) -> String {
    let s = format!("{v:.decimals$}");
    let s = if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_string() } else { s };
    if s == "-0" { "0".into() } else { s }
}

/// The magnitudes a log axis takes: beyond them plotters' tick arithmetic
/// overflows (a span of 10³⁰⁰ makes its tick count infinite).
const MIN_MAGNITUDE: f64 = 1e-100;
const MAX_MAGNITUDE: f64 = 1e100;

/// A value a log axis can show.
pub(super) fn drawable(v: f64) -> bool {
    (MIN_MAGNITUDE..=MAX_MAGNITUDE).contains(&v)
}

/// A number for a label: plain between 10⁻³ and 10⁶, else in e-notation.
pub(super) fn short_number(v: f64) -> String {
    if v == 0.0 || (1e-3..1e6).contains(&v.abs()) { significant(v, 4) } else { format!("{v:.2e}") }
}

/// `v` rounded to `digits` significant digits, without trailing zeros.
pub(super) fn significant(v: f64, digits: i32) -> String {
    if !(v.is_finite() && v != 0.0) {
        return trim_number(v, 0);
    }
    let decimals = (digits - 1 - v.abs().log10().floor() as i32).max(0) as usize;
    trim_number(v, decimals)
}

/// Δt as "1 s", "100 ms", "0.125 ms".
pub(super) fn interval_label(s: f64) -> String {
    if s >= 1.0 { format!("{} s", short_number(s)) } else { format!("{} ms", short_number(s * 1000.0)) }
}

/// The exponent of `v` when it is a power of ten.
pub(super) fn decade_of(v: f64) -> Option<i32> {
    if !(v.is_finite() && v > 0.0) {
        return None;
    }
    let l = v.log10();
    let e = l.round();
    ((l - e).abs() < 1e-6).then_some(e as i32)
}

/// "10⁻³" for powers of ten, "" otherwise.
pub(super) fn power_label(v: f64) -> String {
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
pub(super) fn decimal_power_label(v: f64) -> String {
    match decade_of(v) {
        Some(e) if (-4..=5).contains(&e) => trim_number(10f64.powi(e), 4),
        Some(_) => power_label(v),
        None => String::new(),
    }
}

/// The smallest range of whole decades holding `[lo, hi]` (both > 0), at least one decade wide.
pub(super) fn decade_range(lo: f64, hi: f64) -> (f64, f64) {
    let a = lo.log10().floor();
    let mut b = hi.log10().ceil();
    if b <= a {
        b = a + 1.0;
    }
    (10f64.powf(a), 10f64.powf(b))
}

/// `(lo, hi)` widened by a hair: plotters puts a log axis label at a power of
/// ten only when it lies inside the range after rounding.
pub(super) fn log_axis(lo: f64, hi: f64) -> std::ops::Range<f64> {
    lo * (1.0 - 1e-9)..hi * (1.0 + 1e-9)
}
