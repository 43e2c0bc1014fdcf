//! The caps on memory and the expiry of aircraft (module docs, "History and caps").

use super::{CACHE_SETS, CacheLine, MAX_TRANSMITTERS, Tracker, transmitter_key};

impl Tracker {
    /// Drops the transmitters of aircraft `index` beyond [`MAX_TRANSMITTERS`],
    /// those heard least recently first (module docs).
    pub(super) fn trim_transmitters(&mut self, index: usize) {
        let Some(aircraft) = self.aircraft.get_mut(index) else { return };
        let id = aircraft.id;
        let mut trimmed = false;
        while aircraft.transmitters.len() > MAX_TRANSMITTERS {
            // The newest entry (the one just added) is never the one evicted.
            let candidates = aircraft.transmitters.len() - 1;
            let oldest = aircraft
                .transmitters
                .iter()
                .take(candidates)
                .enumerate()
                .min_by(|(_, a), (_, b)| a.last_seen.total_cmp(&b.last_seen))
                .map(|(i, _)| i);
            let Some(oldest) = oldest else { break };
            let gone = aircraft.transmitters.remove(oldest);
            let key = transmitter_key(gone.transport, gone.address);
            if self.transmitters.get(&key) == Some(&id) {
                self.transmitters.remove(&key);
            }
            self.stats.evicted += 1;
            trimmed = true;
        }
        if trimmed {
            // Transmitter indices moved.
            self.cache = [[CacheLine::EMPTY; 2]; CACHE_SETS];
        }
    }

    /// Removes the aircraft heard least recently (module docs, caps).
    #[cold]
    pub(super) fn evict_oldest_aircraft(&mut self) {
        let oldest = self
            .aircraft
            .iter()
            .enumerate()
            .min_by(|(_, a), (_, b)| a.last_seen.total_cmp(&b.last_seen))
            .map(|(i, _)| i);
        if let Some(index) = oldest {
            self.remove_aircraft(index);
        }
    }

    /// Removes aircraft `index` (a cap evicts it) and what names it.
    #[cold]
    pub(super) fn remove_aircraft(&mut self, index: usize) {
        if index < self.aircraft.len() {
            self.aircraft.remove(index);
            self.reindex();
            self.stats.evicted += 1;
        }
    }

    /// Removes the aircraft not heard from for more than `max_age` seconds
    /// before `now`; returns how many.
    pub fn expire(&mut self, now: f64, max_age: f64) -> usize {
        let before = self.aircraft.len();
        self.aircraft.retain(|aircraft| now - aircraft.last_seen <= max_age);
        let removed = before - self.aircraft.len();
        if removed > 0 {
            self.reindex();
            self.stats.expired += removed as u64;
        }
        removed
    }
}
