//! Several UAS IDs behind one transmitter (module docs, "Transmitters and
//! aircraft"): an aircraft is a transmitter **and** a UAS ID. A transmitter
//! that announces a second UAS ID of an ID type it already announced gets a
//! second aircraft, with its own transmitter record, history and verdict;
//! each message is attributed to one of them:
//!
//! * a frame that carries a Basic ID (a pack, or a BLE legacy Basic ID)
//!   belongs to that Basic ID's identity, with every message in it;
//! * a frame without one, from a transmitter with several identities,
//!   belongs to the identity whose Basic ID that transmitter sent last, if
//!   it came at most [`ATTRIBUTION_WINDOW_S`] before and no message of the
//!   same type was attributed to it since (a spoofer cycles Basic ID,
//!   Location, … per fake aircraft). Otherwise it cannot be attributed: it
//!   is counted ([`TrackerStats::unattributed`], [`SharedTransmitter::unattributed`])
//!   and filed nowhere.
//!
//! At most [`MAX_IDENTITIES_PER_TRANSMITTER`] identities are kept per
//! transmitter: a new one beyond it evicts that transmitter's identity heard
//! least recently, so one radio announcing thousands of UAS IDs cannot
//! evict the other aircraft in range.

use alloc::vec::Vec;

use super::{
    Aircraft, AircraftId, BASIC_ID_SLOTS, CACHE_SETS, CacheLine, MAX_TRANSMITTERS, Tracker, Transmitter, UasKey,
    cache_set, slot_of,
};
use crate::message::Message;
use crate::transport::{MESSAGE_SIZE, Transport};

/// A message without a Basic ID in its frame is attributed to the
/// transmitter's latest identity only this long after that identity's Basic ID (s).
pub const ATTRIBUTION_WINDOW_S: f64 = 1.0;

/// Identities kept per transmitter; one more evicts the one heard least recently.
pub const MAX_IDENTITIES_PER_TRANSMITTER: usize = 16;

/// What the tracker keeps of a transmitter that announced several UAS IDs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Speaker {
    transport: Transport,
    address: [u8; 6],
    /// Distinct UAS IDs announced, evicted ones included.
    announced: u32,
    unattributed: u64,
    /// When the latest identity's Basic ID was heard.
    window_start: f64,
    /// Message slots attributed to the latest identity since its Basic ID.
    filed: u32,
}

/// A transmitter that announced several UAS IDs ([`Tracker::shared_transmitters`]).
#[derive(Debug, Clone, PartialEq)]
pub struct SharedTransmitter {
    /// Its transport.
    pub transport: Transport,
    /// Its address.
    pub address: [u8; 6],
    /// Distinct UAS IDs it announced (including identities evicted by the cap).
    pub announced: u32,
    /// Messages from it that could not be attributed to one identity.
    pub unattributed: u64,
    /// The aircraft (identities) kept for it.
    pub aircraft: Vec<AircraftId>,
}

/// The first Basic ID of a frame's messages whose UAS ID identifies something.
fn first_key(all: &[u8]) -> Option<UasKey> {
    all.chunks_exact(MESSAGE_SIZE).find_map(|chunk| {
        if chunk.first().is_none_or(|b| b >> 4 != 0) {
            return None;
        }
        match chunk.try_into().map(Message::decode) {
            Ok(Ok(Message::BasicId(basic_id))) => UasKey::of(&basic_id),
            _ => None,
        }
    })
}

/// Whether `aircraft` holds a Basic ID of `key`'s ID type with another UAS ID.
fn conflicts(aircraft: &Aircraft, key: UasKey) -> bool {
    aircraft.basic_ids.iter().flatten().any(|r| match &r.message {
        Message::BasicId(b) => UasKey::of(b).is_some_and(|k| k.0 == key.0 && k != key),
        _ => false,
    })
}

fn keys_of(aircraft: &Aircraft) -> [Option<UasKey>; BASIC_ID_SLOTS] {
    aircraft.basic_ids.map(|r| match r.map(|r| r.message) {
        Some(Message::BasicId(b)) => UasKey::of(&b),
        _ => None,
    })
}

/// The slots of a frame's messages, as a mask.
fn slots_mask(all: &[u8]) -> u32 {
    all.chunks_exact(MESSAGE_SIZE)
        .filter_map(|chunk| chunk.try_into().ok().and_then(|c| Message::decode(c).ok()))
        .fold(0u32, |mask, m| mask | 1 << slot_of(&m))
}

impl Tracker {
    /// Which aircraft a frame from `(transport, address)` belongs to, given
    /// the current one at `(index, tx)`: returns the aircraft and
    /// transmitter indices and the mask of message slots that cannot be
    /// attributed (module docs of `identities`).
    pub(super) fn attribute(
        &mut self,
        all: &[u8],
        transport: Transport,
        address: [u8; 6],
        time: f64,
        (index, tx): (usize, usize),
    ) -> (usize, usize, u32) {
        let Some(aircraft) = self.aircraft.get(index) else { return (index, tx, 0) };
        let shared = aircraft.transmitters.get(tx).is_some_and(|t| t.identities > 1);
        match first_key(all) {
            None if !shared => (index, tx, 0),
            None => (index, tx, self.unattributed_slots(all, transport, address, time)),
            Some(key) if !shared && !conflicts(aircraft, key) => (index, tx, 0),
            Some(key) => {
                let (index, tx) = self.switch_identity(key, all, transport, address, time, index);
                (index, tx, 0)
            }
        }
    }

    /// The slots of a frame without a Basic ID that its shared transmitter's
    /// latest identity cannot take.
    #[cold]
    fn unattributed_slots(&mut self, all: &[u8], transport: Transport, address: [u8; 6], time: f64) -> u32 {
        let key = super::transmitter_key(transport, address);
        let Some(speaker) = self.speakers.get_mut(&key) else { return 0 };
        let fresh = time - speaker.window_start <= ATTRIBUTION_WINDOW_S && time >= speaker.window_start;
        let mut dropped = 0;
        for chunk in all.chunks_exact(MESSAGE_SIZE) {
            let Some(message) = chunk.try_into().ok().and_then(|c| Message::decode(c).ok()) else { continue };
            let bit = 1u32 << slot_of(&message);
            if fresh && speaker.filed & bit == 0 {
                speaker.filed |= bit;
            } else {
                dropped |= bit;
            }
        }
        dropped
    }

    /// Counts `n` messages of a shared transmitter that could not be attributed.
    pub(super) fn count_unattributed(&mut self, transport: Transport, address: [u8; 6], n: u64) {
        self.stats.unattributed += n;
        if let Some(speaker) = self.speakers.get_mut(&super::transmitter_key(transport, address)) {
            speaker.unattributed += n;
        }
    }

    /// Makes the identity of `key` the current aircraft of the transmitter,
    /// creating it when new; returns its aircraft and transmitter indices.
    #[cold]
    #[inline(never)]
    fn switch_identity(
        &mut self,
        key: UasKey,
        all: &[u8],
        transport: Transport,
        address: [u8; 6],
        time: f64,
        index: usize,
    ) -> (usize, usize) {
        let tx_key = super::transmitter_key(transport, address);
        let Some(current) = self.aircraft.get(index) else { return (index, 0) };
        let current_id = current.id;
        for own in keys_of(current).into_iter().flatten() {
            self.identities.entry((tx_key, own)).or_insert(current_id);
        }
        let known = self.identities.get(&(tx_key, key)).copied().filter(|id| self.index_of(*id).is_some());
        let target = match known {
            Some(id) => id,
            None if !conflicts(current, key) => {
                self.identities.insert((tx_key, key), current_id);
                current_id
            }
            None => self.new_identity(tx_key, key, transport, address, time),
        };
        let count = self.identities.range((tx_key, UasKey::MIN)..=(tx_key, UasKey::MAX)).count();
        if count > 1 {
            let speaker = self.speakers.entry(tx_key).or_insert(Speaker {
                transport,
                address,
                announced: 1,
                unattributed: 0,
                window_start: time,
                filed: 0,
            });
            if known.is_none() && target != current_id {
                speaker.announced = speaker.announced.saturating_add(1);
            }
            speaker.window_start = time;
            speaker.filed = slots_mask(all);
            let announced = speaker.announced;
            self.mark_shared(tx_key, announced);
        }
        self.ensure_record(target, transport, address, time);
        self.transmitters.insert(tx_key, target);
        self.uncache(tx_key);
        self.locate(target, transport, address).unwrap_or((index, 0))
    }

    /// A new aircraft for a new identity of a transmitter (evicting that
    /// transmitter's least recently heard identity beyond the cap).
    fn new_identity(
        &mut self,
        tx_key: u64,
        key: UasKey,
        transport: Transport,
        address: [u8; 6],
        time: f64,
    ) -> AircraftId {
        let kept: Vec<AircraftId> =
            self.identities.range((tx_key, UasKey::MIN)..=(tx_key, UasKey::MAX)).map(|(_, id)| *id).collect();
        if kept.len() >= MAX_IDENTITIES_PER_TRANSMITTER {
            let oldest = kept.iter().filter_map(|id| self.index_of(*id)).min_by(|a, b| {
                let seen = |i: &usize| self.aircraft.get(*i).map_or(f64::MIN, |a| a.last_seen);
                seen(a).total_cmp(&seen(b))
            });
            if let Some(oldest) = oldest {
                self.remove_aircraft(oldest);
            }
        }
        if self.aircraft.len() >= self.config.max_aircraft.max(1) {
            self.evict_oldest_aircraft();
        }
        let id = AircraftId(self.next_id);
        self.next_id += 1;
        self.aircraft.push(Aircraft::new(id, Transmitter::new(transport, address, time)));
        self.identities.insert((tx_key, key), id);
        id
    }

    /// Sets the identity count on every record of a transmitter.
    fn mark_shared(&mut self, tx_key: u64, announced: u32) {
        let ids: Vec<AircraftId> =
            self.identities.range((tx_key, UasKey::MIN)..=(tx_key, UasKey::MAX)).map(|(_, id)| *id).collect();
        for id in ids {
            let Some(index) = self.index_of(id) else { continue };
            let Some(aircraft) = self.aircraft.get_mut(index) else { continue };
            for t in aircraft.transmitters.iter_mut() {
                if super::transmitter_key(t.transport, t.address) == tx_key {
                    t.identities = announced;
                }
            }
        }
    }

    /// Gives aircraft `id` a record of the transmitter when it has none (a
    /// record the transmitter cap evicted).
    fn ensure_record(&mut self, id: AircraftId, transport: Transport, address: [u8; 6], time: f64) {
        let Some(index) = self.index_of(id) else { return };
        let Some(aircraft) = self.aircraft.get_mut(index) else { return };
        if aircraft.transmitters.iter().any(|t| t.transport == transport && t.address == address) {
            return;
        }
        aircraft.transmitters.push(Transmitter::new(transport, address, time));
        if aircraft.transmitters.len() > MAX_TRANSMITTERS {
            self.trim_transmitters(index);
        }
    }

    fn locate(&self, id: AircraftId, transport: Transport, address: [u8; 6]) -> Option<(usize, usize)> {
        let index = self.index_of(id)?;
        let tx = self
            .aircraft
            .get(index)?
            .transmitters
            .iter()
            .position(|t| t.transport == transport && t.address == address)?;
        Some((index, tx))
    }

    /// Drops a transmitter key from the cache.
    fn uncache(&mut self, tx_key: u64) {
        if let Some(lines) = self.cache.get_mut(cache_set(tx_key)) {
            for line in lines.iter_mut().filter(|l| l.key == tx_key) {
                *line = CacheLine::EMPTY;
            }
        }
        let _ = CACHE_SETS;
    }

    /// Every transmitter that announced several UAS IDs.
    pub fn shared_transmitters(&self) -> impl Iterator<Item = SharedTransmitter> + '_ {
        self.speakers.iter().map(move |(key, s)| SharedTransmitter {
            transport: s.transport,
            address: s.address,
            announced: s.announced,
            unattributed: s.unattributed,
            aircraft: self
                .identities
                .range((*key, UasKey::MIN)..=(*key, UasKey::MAX))
                .map(|(_, id)| *id)
                .filter(|id| self.index_of(*id).is_some())
                .collect(),
        })
    }

    /// After aircraft were removed: points each transmitter at a kept
    /// identity (or forgets it) and drops what named the removed ones.
    pub(super) fn reindex(&mut self) {
        let alive = |tracker: &Tracker, id: &AircraftId| tracker.index_of(*id).is_some();
        let identities: Vec<((u64, UasKey), AircraftId)> =
            self.identities.iter().filter(|(_, id)| alive(self, id)).map(|(k, v)| (*k, *v)).collect();
        self.identities = identities.into_iter().collect();
        let dead: Vec<u64> = self.transmitters.iter().filter(|(_, id)| !alive(self, id)).map(|(k, _)| *k).collect();
        for tx_key in dead {
            let other = self.identities.range((tx_key, UasKey::MIN)..=(tx_key, UasKey::MAX)).map(|(_, id)| *id).next();
            match other {
                Some(id) => self.transmitters.insert(tx_key, id),
                None => self.transmitters.remove(&tx_key),
            };
        }
        let uas_ids: Vec<(UasKey, AircraftId)> =
            self.uas_ids.iter().filter(|(_, id)| alive(self, id)).map(|(k, v)| (*k, *v)).collect();
        self.uas_ids = uas_ids.into_iter().collect();
        let transmitters = &self.transmitters;
        self.speakers.retain(|key, _| transmitters.contains_key(key));
        self.cache = [[CacheLine::EMPTY; 2]; CACHE_SETS];
    }
}
