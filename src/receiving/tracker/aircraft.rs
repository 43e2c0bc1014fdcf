//! Aircraft: what is known of one UA, over its transmitters.

use alloc::vec::Vec;

use super::authentication::AuthPages;
use super::history::History;
use super::{AircraftId, BASIC_ID_SLOTS, EXTENSION_SLOT, Received, SLOTS, UAS_ID, slot_of_type};
use super::{AirframeClaims, Fix, Transmitter};
use crate::message::{Message, MessageType};
use crate::{BasicId, Location};

/// The parts of an aircraft a message is filed into (its transmitters are
/// borrowed separately).
pub(super) struct FilingParts<'a> {
    pub(super) latest: &'a mut [Option<Received>; SLOTS],
    pub(super) basic_ids: &'a mut [Option<Received>; BASIC_ID_SLOTS],
    pub(super) auth_pages: &'a mut AuthPages,
    pub(super) history: &'a mut History,
    pub(super) identity_changes: &'a mut u32,
    pub(super) airframe_claims: &'a mut AirframeClaims,
}

/// Everything known about one aircraft.
#[derive(Debug, Clone)]
pub struct Aircraft {
    pub(super) id: AircraftId,
    pub(super) transmitters: Vec<Transmitter>,
    pub(super) latest: [Option<Received>; SLOTS],
    pub(super) basic_ids: [Option<Received>; BASIC_ID_SLOTS],
    pub(super) auth_pages: AuthPages,
    pub(super) history: History,
    pub(super) identity_changes: u32,
    pub(super) airframe_claims: AirframeClaims,
    pub(super) first_seen: f64,
    pub(super) last_seen: f64,
}

impl Aircraft {
    pub(super) fn new(id: AircraftId, transmitter: Transmitter) -> Self {
        let time = transmitter.first_seen;
        Aircraft {
            id,
            transmitters: alloc::vec![transmitter],
            latest: [None; SLOTS],
            basic_ids: [None; BASIC_ID_SLOTS],
            auth_pages: AuthPages::EMPTY,
            history: History::EMPTY,
            identity_changes: 0,
            airframe_claims: AirframeClaims::default(),
            first_seen: time,
            last_seen: time,
        }
    }

    /// The last [`HISTORY`](super::HISTORY) Locations received, oldest first (by filing
    /// order; after a merge, by receive time).
    pub fn history(&self) -> impl Iterator<Item = &Fix> {
        self.history.iter()
    }

    /// How often a Basic ID replaced another UAS ID of the same ID type on
    /// this aircraft (an honest aircraft: 0).
    pub fn identity_changes(&self) -> u32 {
        self.identity_changes
    }

    /// The airframe sizes its extensions declared.
    pub fn airframe_claims(&self) -> AirframeClaims {
        self.airframe_claims
    }

    /// The aircraft's number.
    pub fn id(&self) -> AircraftId {
        self.id
    }

    /// Its transmitters, in order of first reception.
    pub fn transmitters(&self) -> &[Transmitter] {
        &self.transmitters
    }

    /// First and last receive time, seconds.
    pub fn seen(&self) -> (f64, f64) {
        (self.first_seen, self.last_seen)
    }

    /// Its Basic IDs (at most two, of different ID types), latest first.
    pub fn basic_ids(&self) -> impl Iterator<Item = (&BasicId, &Received)> {
        let mut ids: [Option<&Received>; BASIC_ID_SLOTS] = [None; BASIC_ID_SLOTS];
        for (slot, id) in ids.iter_mut().zip(&self.basic_ids) {
            *slot = id.as_ref();
        }
        ids.sort_by(|a, b| b.map(|r| r.time).unwrap_or(f64::MIN).total_cmp(&a.map(|r| r.time).unwrap_or(f64::MIN)));
        ids.into_iter().flatten().filter_map(|r| match &r.message {
            Message::BasicId(b) => Some((b, r)),
            _ => None,
        })
    }

    /// The latest message of a type (for Basic ID: the latest of either).
    pub fn latest(&self, message_type: MessageType) -> Option<&Received> {
        self.latest.get(slot_of_type(message_type))?.as_ref()
    }

    /// The latest uNMAC extension.
    pub fn latest_extension(&self) -> Option<&Received> {
        self.latest.get(EXTENSION_SLOT)?.as_ref()
    }

    /// The latest Location.
    pub fn location(&self) -> Option<(&Location, &Received)> {
        let received = self.latest(MessageType::Location)?;
        match &received.message {
            Message::Location(l) => Some((l, received)),
            _ => None,
        }
    }

    /// Receptions of a message type over all transmitters, duplicates not counted.
    pub fn count(&self, message_type: MessageType) -> u64 {
        self.transmitters.iter().map(|t| t.count(message_type)).sum()
    }

    /// Receptions of the extension over all transmitters.
    pub fn extension_count(&self) -> u64 {
        self.transmitters.iter().map(Transmitter::extension_count).sum()
    }

    /// Duplicates over all transmitters and types.
    pub fn duplicates(&self) -> u64 {
        self.transmitters.iter().map(Transmitter::duplicates).sum()
    }

    fn best_interval(&self, slot: usize) -> Option<f64> {
        self.transmitters.iter().filter_map(|t| t.interval_of(slot)).min_by(f64::total_cmp)
    }

    /// The observed broadcast interval of a message type, seconds: the
    /// smallest of its transmitters' estimates (module docs).
    pub fn observed_interval(&self, message_type: MessageType) -> Option<f64> {
        self.best_interval(slot_of_type(message_type))
    }

    /// The observed broadcast interval of the uNMAC extension, seconds.
    pub fn observed_extension_interval(&self) -> Option<f64> {
        self.best_interval(EXTENSION_SLOT)
    }

    /// Files one message that is not a duplicate. Returns the Basic ID key
    /// when it is new to this aircraft.
    ///
    /// It takes the aircraft's parts, not the aircraft, so that the caller
    /// can hold its transmitter at the same time. The message is written
    /// once, into its latest slot, and copied from there as a whole (a
    /// Basic ID also goes to its ID slot).
    pub(super) fn file(parts: FilingParts<'_>, slot: usize, received: Received) -> Option<UasKey> {
        let entry = parts.latest.get_mut(slot)?;
        let received = entry.insert(received);
        parts.auth_pages.note_frame_message(received);
        match &received.message {
            Message::BasicId(basic_id) => {
                Self::file_basic_id(parts.basic_ids, parts.identity_changes, basic_id, *received)
            }
            Message::Authentication(auth) => {
                parts.auth_pages.file(auth, received);
                None
            }
            Message::Location(location) => {
                parts.history.push(Fix {
                    location: *location,
                    time: received.time,
                    counter: received.counter,
                    transport: received.transport,
                    address: received.address,
                });
                None
            }
            Message::Extension(extension) => {
                parts.airframe_claims.note(extension);
                None
            }
            _ => None,
        }
    }

    fn file_basic_id(
        basic_ids: &mut [Option<Received>; BASIC_ID_SLOTS],
        identity_changes: &mut u32,
        basic_id: &BasicId,
        received: Received,
    ) -> Option<UasKey> {
        let id_type = basic_id.id_type().code();
        let same_type = |r: &Option<Received>| matches!(r, Some(Received { message: Message::BasicId(b), .. }) if b.id_type().code() == id_type);
        let index =
            basic_ids.iter().position(same_type).or_else(|| basic_ids.iter().position(Option::is_none)).unwrap_or_else(
                || {
                    // Both slots hold other ID types: replace the older.
                    let times = basic_ids.each_ref().map(|r| r.map_or(f64::MIN, |r| r.time));
                    usize::from(times[1] < times[0])
                },
            );
        let entry = basic_ids.get_mut(index)?;
        let previous_key = match entry {
            // The same ID type and UAS ID as the one it replaces (an aircraft
            // repeating its ID, the usual case): nothing new, and no key to
            // build and compare.
            Some(Received { message: Message::BasicId(b), .. })
                if b.id_type().code() == id_type && b.as_bytes().get(UAS_ID) == basic_id.as_bytes().get(UAS_ID) =>
            {
                *entry = Some(received);
                return None;
            }
            Some(Received { message: Message::BasicId(b), .. }) => {
                if b.id_type().code() == id_type {
                    *identity_changes = identity_changes.saturating_add(1);
                }
                UasKey::of(b)
            }
            _ => None,
        };
        *entry = Some(received);
        let key = UasKey::of(basic_id)?;
        (previous_key != Some(key)).then_some(key)
    }

    /// Takes `other` in (module docs, "merged").
    pub(super) fn absorb(&mut self, other: Aircraft) {
        let newer = |mine: &mut Option<Received>, theirs: Option<Received>| {
            if let Some(theirs) = theirs
                && mine.is_none_or(|m| m.time < theirs.time)
            {
                *mine = Some(theirs);
            }
        };
        for (mine, theirs) in self.latest.iter_mut().zip(other.latest) {
            newer(mine, theirs);
        }
        for theirs in other.basic_ids.into_iter().flatten() {
            if let Message::BasicId(b) = theirs.message {
                let time = theirs.time;
                let existing = self.basic_ids.iter().position(
                    |r| matches!(r, Some(Received { message: Message::BasicId(m), .. }) if m.id_type() == b.id_type()),
                );
                match existing {
                    Some(index) => {
                        if let Some(slot) = self.basic_ids.get_mut(index) {
                            newer(slot, Some(theirs));
                        }
                    }
                    None => {
                        if let Some(slot) = self.basic_ids.iter_mut().find(|r| r.is_none()) {
                            *slot = Some(theirs);
                        } else if let Some(oldest) = self
                            .basic_ids
                            .iter_mut()
                            .min_by(|a, b| a.map_or(f64::MIN, |r| r.time).total_cmp(&b.map_or(f64::MIN, |r| r.time)))
                            && oldest.is_some_and(|r| r.time < time)
                        {
                            *oldest = Some(theirs);
                        }
                    }
                }
            }
        }
        self.auth_pages.absorb(other.auth_pages);
        self.history.merge(&other.history);
        self.identity_changes = self.identity_changes.saturating_add(other.identity_changes);
        self.airframe_claims.merge(other.airframe_claims);
        self.transmitters.extend(other.transmitters);
        self.first_seen = self.first_seen.min(other.first_seen);
        self.last_seen = self.last_seen.max(other.last_seen);
    }
}

/// A Basic ID's identity: ID type and the 20 UAS ID bytes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub(super) struct UasKey(pub(super) u8, pub(super) [u8; 20]);

impl UasKey {
    pub(super) const MIN: UasKey = UasKey(0, [0; 20]);
    pub(super) const MAX: UasKey = UasKey(u8::MAX, [u8::MAX; 20]);

    /// None for ID type None or an all-zero UAS ID: they identify nothing.
    pub(super) fn of(basic_id: &BasicId) -> Option<Self> {
        let id_type = basic_id.id_type().code();
        (id_type != 0 && basic_id.uas_id().0 != [0; 20]).then_some(UasKey(id_type, basic_id.uas_id().0))
    }
}
