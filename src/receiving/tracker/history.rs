//! The Locations an aircraft keeps for the trust checks (a ring of [`HISTORY`]).

use alloc::vec::Vec;

use super::HISTORY;
use crate::Location;
use crate::transport::Transport;

/// One received Location, as the history keeps it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fix {
    /// The Location.
    pub location: Location,
    /// Receive time, seconds.
    pub time: f64,
    /// The counter of the frame that carried it.
    pub counter: u8,
    /// The transport it came on.
    pub transport: Transport,
    /// The transmitter address.
    pub address: [u8; 6],
}

/// The last [`HISTORY`] Locations of an aircraft, a ring.
#[derive(Debug, Clone)]
pub(super) struct History {
    fixes: [Option<Fix>; HISTORY],
    /// Locations pushed since the ring was (re)built: the next goes to `total % HISTORY`.
    total: u64,
}

impl History {
    pub(super) const EMPTY: History = History { fixes: [None; HISTORY], total: 0 };

    pub(super) fn push(&mut self, fix: Fix) {
        if let Some(slot) = self.fixes.get_mut((self.total % HISTORY as u64) as usize) {
            *slot = Some(fix);
        }
        self.total += 1;
    }

    /// Oldest first.
    pub(super) fn iter(&self) -> impl Iterator<Item = &Fix> {
        let start = (self.total % HISTORY as u64) as usize;
        let (newer, older) = self.fixes.split_at(start.min(HISTORY));
        older.iter().chain(newer).flatten()
    }

    /// Both rings' fixes, the newest [`HISTORY`] by receive time.
    pub(super) fn merge(&mut self, other: &History) {
        let mut all: Vec<Fix> = self.iter().chain(other.iter()).copied().collect();
        all.sort_by(|a, b| a.time.total_cmp(&b.time));
        *self = History::EMPTY;
        for fix in all.iter().skip(all.len().saturating_sub(HISTORY)) {
            self.push(*fix);
        }
    }
}
