//! uNMAC: pairwise separation radii for drones from Remote ID information.
//!
//! What lives where: the inputs (`state`, `params`, `messages` from decoded
//! messages, `overrides` from a receiver's policy), the radius of a pair
//! (`radius`), tracks over time (`encounter`), a whole fleet (`scan`), the
//! paper's densities (`distributions`) and the map projection (`projection`).
//!
//! Implements the uNMAC volume of Vinogradov & Pollin, "Reducing safe UAV
//! separation distances with U2U communication and new Remote ID formats",
//! with the readings fixed in `spec/unmac.md`:
//!
//! `r = airframe + localization + mobility`, per pair and per [`Profile`]:
//!
//! | profile | airframe | localization | mobility |
//! |---|---|---|---|
//! | `Mac` | (d_i+d_j)/2 | 0 | 0 |
//! | `RemoteId` | 7.5 | 40 + 40 | (V_i+V_j)·Δt |
//! | `RemoteIdAccuracy` | 7.5 | class bound_i + bound_j | (V_i+V_j)·Δt |
//! | `Candidate1` | 7.5 | k·σ_i + k·σ_j | (V_i+V_j)·Δt |
//! | `Candidate2` | (d_i+d_j)/2 | k·σ_i + k·σ_j | (V_i+V_j)·Δt |
//! | `Candidate3` | (d_i+d_j)/2 | k·σ_i + k·σ_j | Δt·max(0, closing speed) |
//!
//! The module works on plain physical inputs ([`AircraftState`]); nothing
//! here depends on the message codec. `no_std`; floating point through `libm`.
//!
//! - [`pair_radius`]: one pair, one instant, with its breakdown ([`Radius`]).
//! - [`encounter`]: straight constant-velocity tracks: CPA and violations in closed form.
//! - `scan` (feature `alloc`): every conflicting pair of a fleet, via a uniform grid.
//! - [`distributions`]: the paper's densities of the three terms.
//! - [`projection`]: latitude/longitude to local metres.
//! - [`overrides`]: a receiver policy decides which claimed inputs a radius may use.

pub mod distributions;
pub mod encounter;
pub mod messages;
pub mod overrides;
pub mod params;
pub mod projection;
pub mod radius;
#[cfg(feature = "alloc")]
#[cfg_attr(docsrs, doc(cfg(feature = "alloc")))]
pub mod scan;
pub mod state;

pub use overrides::{Judged, Policy, TrustLevel, TrustedRadius, apply_policy, trusted_pair_radius};
pub use params::Parameters;
pub use radius::{AircraftTerms, PairSources, Profile, Radius, combine, distance_m, pair_radius};
pub use state::{AircraftState, Airframe, Position, Source, Sourced, Velocity, horizontal_accuracy_bound_m};
