//! The study's figures as SVG: the paper's Figs. 3, 4, 5a and 5b, drawn with
//! plotters' SVG backend.
//!
//! What lives where: one figure per file (`components.rs` Fig. 3,
//! `mobility.rs` Fig. 4, `radius.rs` Fig. 5a, `rates.rs` Fig. 5b);
//! `style.rs` the palette, each profile's colour and mark, number and axis
//! labels; `draw.rs` the pixel-level helpers (legends, notes, marks); this
//! file the inputs, the errors and [`write_all`]; the unit tests are in
//! `tests.rs`.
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

use std::path::{Path, PathBuf};

mod components;
mod draw;
mod mobility;
mod radius;
mod rates;
mod style;
#[cfg(test)]
mod tests;

pub use components::components_svg;
pub use mobility::mobility_svg;
pub use radius::radius_svg;
pub use rates::rates_svg;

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
