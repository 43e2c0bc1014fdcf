//! The paper's flight study (feature `study`): trajectories, broadcasts over
//! the wire, every pair's verdicts for every profile and Δt, and the rates
//! per flight hour — `spec/study.md` states the model and every reading.
//!
//! What lives where (one file each, `pairs/` a folder by stage):
//!
//! - [`model`]: the trajectory model of NOTES.md §4 and its seeded streams.
//! - [`wire`]: each aircraft's Location and Candidate extension, encoded and
//!   decoded with the codec; the two error readings ([`ErrorModel`]).
//! - [`pairs`]: one CPA per pair, all verdicts from it, and the pre-filter.
//! - [`sweep`]: densities × batches on rayon, integer counts, shards and
//!   their merge, the results with Garwood intervals.
//! - [`stats`]: the exact Poisson interval.
//!
//! Nothing in the library depends on this module.

pub mod model;
pub mod pairs;
pub mod stats;
pub mod sweep;
pub mod wire;

pub use model::{FleetModel, Flight, Takeoff};
pub use pairs::{Fleet, PROFILES};
pub use sweep::{
    Counts, DensityCounts, DensityPlan, Pairs, RadiusDraws, RateResult, Shard, StudyConfig, StudyError, batch_counts,
    radius_samples, results, run,
};
pub use wire::ErrorModel;
#[cfg(test)]
mod tests;
