//! The uNMAC extension: pairing it with the Location it qualifies, and the
//! airframe sizes declared.

use super::Aircraft;
use crate::Location;
use crate::extension::Extension;
use crate::message::Message;

/// The latest extension with the Location it qualifies.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PairedExtension<'a> {
    /// The extension.
    pub extension: &'a Extension,
    /// When the extension was received.
    pub extension_time: f64,
    /// The Location it qualifies.
    pub location: &'a Location,
    /// When that Location was received.
    pub location_time: f64,
}

/// The airframe sizes an aircraft's extensions declared (m), over every
/// extension received.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AirframeClaims {
    /// The smallest upper bound declared (Candidate 1), if any.
    pub smallest_upper_bound_m: Option<f64>,
    /// The largest actual size declared (Candidates 2 and 3), if any.
    pub largest_actual_m: Option<f64>,
}

impl AirframeClaims {
    pub(super) fn note(&mut self, extension: &Extension) {
        let body = extension.body();
        let Some(size) = body.airframe_size else { return };
        let size = size.metres();
        let (slot, smaller) = match body.airframe_kind() {
            crate::extension::AirframeKind::UpperBound => (&mut self.smallest_upper_bound_m, true),
            crate::extension::AirframeKind::Actual => (&mut self.largest_actual_m, false),
        };
        let keep = match *slot {
            Some(old) if smaller => size < old,
            Some(old) => size > old,
            None => true,
        };
        if keep {
            *slot = Some(size);
        }
    }

    pub(super) fn merge(&mut self, other: AirframeClaims) {
        if let Some(b) = other.smallest_upper_bound_m {
            self.smallest_upper_bound_m = Some(self.smallest_upper_bound_m.map_or(b, |a| a.min(b)));
        }
        if let Some(b) = other.largest_actual_m {
            self.largest_actual_m = Some(self.largest_actual_m.map_or(b, |a| a.max(b)));
        }
    }
}

impl Aircraft {
    /// The latest extension and the latest Location, when the extension
    /// qualifies that Location of this aircraft (module docs).
    pub fn paired_extension(&self) -> Option<PairedExtension<'_>> {
        let extension_received = self.latest_extension()?;
        let Message::Extension(extension) = &extension_received.message else {
            return None;
        };
        let (location, location_received) = self.location()?;
        if !self.basic_ids().any(|(b, _)| extension.qualifies(location, b)) {
            return None;
        }
        Some(PairedExtension {
            extension,
            extension_time: extension_received.time,
            location,
            location_time: location_received.time,
        })
    }
}
