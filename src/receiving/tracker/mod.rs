//! Aircraft from a stream of received Remote ID frames (feature `alloc`).
//!
//! [`Tracker::receive_frame`] takes what a transport parser found
//! ([`RemoteIdFrame`]) and the time it was received, decodes the message or
//! the pack (leniently: an undecodable slot is counted and skipped) and files
//! every message under its aircraft.
//!
//! # Transmitters and aircraft
//!
//! A **transmitter** is one `(transport, address)` pair: the BLE AdvA or the
//! Wi-Fi SA on one of the four transports. Its message counter is only
//! meaningful within it, so duplicate suppression and the interval estimate
//! work per transmitter and message type.
//!
//! An **aircraft** is a set of transmitters that are the same UA:
//! * a new transmitter whose non-zero address is already known on the other
//!   transport of the same radio (BLE legacy ↔ BLE extended, Wi-Fi beacon ↔
//!   Wi-Fi NAN) joins that aircraft: one chip, one address;
//! * when a Basic ID arrives whose `(id_type, uas_id)` (id_type not None,
//!   UAS ID not all zero) another aircraft already announced, the two are
//!   **merged**: the aircraft seen first survives (the smaller
//!   [`AircraftId`]); it takes over the other's transmitters, keeps for each
//!   message type whichever latest message is newer, the union of the Basic
//!   IDs (newer wins per ID type) and, page by page, the newer Authentication
//!   pages. This is how an aircraft that broadcasts on BLE and on Wi-Fi
//!   (different addresses) becomes one aircraft.
//!
//! A transmitter that sends BLE extended advertisements without AdvA has the
//! all-zero address: every such transmitter in range is one transmitter
//! until their Basic IDs tell them apart (they then merge with nothing and
//! stay one; a receiver that needs better should take the address from the
//! primary channel's ADV_EXT_IND).
//!
//! # Duplicates
//!
//! A reception with the same counter and the same 25 bytes as the previous
//! reception of that message type from that transmitter, within
//! [`TrackerConfig::duplicate_window_s`] (50 ms by default: the three
//! advertising channels of one BLE advertising event, or one frame captured
//! twice), is one reception: it is counted as a duplicate and changes
//! nothing else. A repeat after the window is a new reception (a transmitter
//! that only steps its counter when the content changes resends it so).
//!
//! # Observed broadcast interval
//!
//! [`Aircraft::observed_interval`] estimates how often a message type is
//! sent, from the last [`WINDOW`] (32) receptions of each transmitter, duplicates left out,
//! in a way that lost frames do not bias:
//!
//! 1. each gap `g` between two consecutive receptions is first divided by
//!    the number of counter steps `k` (u8, wrapping) when the counter is
//!    one per message type (BLE legacy, `ODID_msg_counter_t`) and `1 ≤ k <
//!    128`; `k = 0` (a repeat) keeps `g`; `k ≥ 128` is a counter reset or a
//!    reordering and the gap is dropped. On the pack transports the counter
//!    counts packs of every content, so it says nothing about one type: `g`
//!    is kept as it is;
//! 2. the lower quartile `b` of those values is taken as the base interval,
//!    and each value `v` is folded to `v / max(1, round(v / b))`: a gap
//!    that spans lost frames is a near-integer multiple of the interval;
//! 3. the estimate is the median of the folded values.
//!
//! This is exact when no frame is lost, and stays right as long as at least
//! a quarter of the gaps have no loss in them and the jitter is below about a
//! quarter of the interval. The aircraft's figure is the smallest of its
//! transmitters' figures: how often the aircraft refreshes that message on
//! its best link ([`Transmitter::observed_interval`] gives each one).
//!
//! # Authentication
//!
//! Pages are kept per aircraft and page number, up to
//! [`CANDIDATES`] distinct pages each, with when and how they were heard.
//! Several messages can be in flight at once, so nothing is dropped when a
//! page 0 arrives: [`Aircraft::authentications`] proposes page sets per page
//! 0 heard, each with its [`Provenance`] (one frame, one burst, a matching
//! FEC parity page, or scattered), and [`Aircraft::authentication`] gives the
//! most recent one whose pages are together (else the most recent complete
//! one): page 0's 17 bytes, then 23 bytes per page, cut to page 0's length
//! (`authentication.rs` has the rules).
//!
//! # uNMAC extension
//!
//! [`Aircraft::paired_extension`] gives the latest extension together with the
//! latest Location only when the extension's `location_timestamp` is that
//! Location's raw timestamp and its `uas_id_check` is the
//! [`uas_id_check`](crate::extension::uas_id_check) of one of the aircraft's Basic IDs (`spec/extension.md`):
//! the accuracy figures are not to be applied to another fix or another UA.
//!
//! # History and caps (for the trust checks)
//!
//! Each aircraft keeps the last [`HISTORY`] (16) Locations it received, each
//! with its receive time, counter and transmitter ([`Aircraft::history`]),
//! how often a Basic ID replaced another UAS ID of the same ID type
//! ([`Aircraft::identity_changes`]), the airframe sizes its extensions
//! declared ([`Aircraft::airframe_claims`]) and, per transmitter and message
//! type, how often the counter stood still while the bytes changed or went
//! backwards within two seconds ([`Transmitter::counter_anomalies`]).
//!
//! Memory is bounded whatever is received: at most
//! [`TrackerConfig::max_aircraft`] aircraft (default [`DEFAULT_MAX_AIRCRAFT`],
//! 1024): a new one beyond it evicts the aircraft heard least recently
//! (counted in [`TrackerStats::evicted`]); at most [`MAX_TRANSMITTERS`] (8)
//! transmitters per aircraft: a new one, or one a merge brings, beyond it
//! evicts the transmitter heard least recently. Everything else per aircraft
//! is a fixed-size array. One transmitter is about 6 KB (17 streams of 32
//! receptions), one aircraft at most about 56 KB (its authentication pages
//! 6.4 KB), the whole tracker at the default cap at most about 57 MB.
//!
//! # Cost
//!
//! Receiving a frame does not allocate once its transmitter is known (a new
//! transmitter or aircraft allocates once); the interval estimate is computed
//! when asked, on fixed-size arrays. A small direct-mapped cache finds a
//! recently heard transmitter without a map lookup (the aircraft are kept in
//! a vector, by number).

mod aircraft;
mod authentication;
mod caps;
mod extension;
mod history;
mod identities;
#[cfg(test)]
mod tests;
mod transmitter;

use alloc::collections::BTreeMap;
use alloc::vec::Vec;

use crate::BasicId;
use crate::message::{Message, MessageType};
use crate::transport::{MAX_PACK_MESSAGES, MESSAGE_SIZE, RemoteIdFrame, Transport};

pub use aircraft::Aircraft;
use aircraft::{FilingParts, UasKey};
pub use authentication::{AssembledAuth, BURST_SPAN_S, CANDIDATES, PARITY_SEARCH_LEAVES, Provenance};
pub use extension::{AirframeClaims, PairedExtension};
pub use history::Fix;
use identities::Speaker;
pub use identities::{ATTRIBUTION_WINDOW_S, MAX_IDENTITIES_PER_TRANSMITTER, SharedTransmitter};
pub use transmitter::Transmitter;
use transmitter::{sibling, transmitter_key};

/// Receptions kept per transmitter and message type for the interval estimate.
pub const WINDOW: usize = 32;

/// Default duplicate window, seconds.
pub const DEFAULT_DUPLICATE_WINDOW_S: f64 = 0.05;

/// Locations kept per aircraft ([`Aircraft::history`]).
pub const HISTORY: usize = 16;

/// Transmitters kept per aircraft; one more evicts the one heard least recently.
pub const MAX_TRANSMITTERS: usize = 8;

/// Default cap on the number of aircraft ([`TrackerConfig::max_aircraft`]).
pub const DEFAULT_MAX_AIRCRAFT: usize = 1024;

/// A counter going backwards counts as an anomaly only when the previous
/// reception of that type is at most this recent (s): after a longer gap it
/// is a restart or a wrap past lost frames.
const BACKSTEP_WINDOW_S: f64 = 2.0;

/// Message slots: the 16 type nibbles (0xF, the pack, stays empty) and the extension.
const SLOTS: usize = 17;
const EXTENSION_SLOT: usize = 16;
const SELF_ID_SLOT: usize = 3;
const BASIC_ID_SLOTS: usize = 2;
const AUTH_PAGES: usize = crate::auth::MAX_PAGES as usize;
/// Where a Basic ID's UAS ID sits in its wire image.
const UAS_ID: core::ops::Range<usize> =
    crate::basic_id::field::UAS_ID.byte..crate::basic_id::field::UAS_ID.byte + crate::basic_id::field::UAS_ID.len();

fn slot_of(message: &Message) -> usize {
    match message {
        Message::Extension(_) => EXTENSION_SLOT,
        other => usize::from(other.message_type().code() & 0xF),
    }
}

fn slot_of_type(message_type: MessageType) -> usize {
    usize::from(message_type.code() & 0xF)
}

/// Settings of a [`Tracker`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackerConfig {
    /// Two receptions of the same message type from the same transmitter with
    /// the same counter and bytes at most this far apart (seconds) are one.
    pub duplicate_window_s: f64,
    /// Most aircraft kept at once; a new aircraft beyond it evicts the one
    /// heard least recently (at least 1 is kept).
    pub max_aircraft: usize,
}

impl Default for TrackerConfig {
    fn default() -> Self {
        TrackerConfig { duplicate_window_s: DEFAULT_DUPLICATE_WINDOW_S, max_aircraft: DEFAULT_MAX_AIRCRAFT }
    }
}

/// An aircraft's number, in order of first reception (never reused).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct AircraftId(pub u64);

/// A message as last received.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Received {
    /// The message.
    pub message: Message,
    /// Receive time, seconds.
    pub time: f64,
    /// The message counter of the frame that carried it.
    pub counter: u8,
    /// The transport it came on.
    pub transport: Transport,
    /// The transmitter address.
    pub address: [u8; 6],
}

/// `*seen = seen.max(time)`, as one compare in the usual case: like
/// `f64::max`, a NaN loses to a number.
fn raise(seen: &mut f64, time: f64) {
    if time > *seen || seen.is_nan() {
        *seen = time;
    }
}

/// Why a frame was not tracked.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ignored {
    /// Its CRC / FCS failed: its bytes cannot be trusted.
    BadCrc,
    /// The payload is neither one 25-byte message nor a valid pack header
    /// with its messages.
    BadPayload,
}

/// What [`Tracker::receive_frame`] did with a frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FrameOutcome {
    /// The frame was not used.
    Ignored(Ignored),
    /// Its messages were filed.
    Tracked {
        /// The aircraft they were filed under (after any merge).
        aircraft: AircraftId,
        /// New receptions.
        messages: u8,
        /// Duplicates.
        duplicates: u8,
        /// Slots that did not decode.
        undecodable: u8,
    },
}

/// Counts over everything received.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct TrackerStats {
    /// Frames given to [`Tracker::receive_frame`].
    pub frames: u64,
    /// Frames ignored for a failed CRC.
    pub bad_crc: u64,
    /// Frames ignored for a bad payload.
    pub bad_payload: u64,
    /// Messages filed (not duplicates).
    pub messages: u64,
    /// Duplicate messages.
    pub duplicates: u64,
    /// Pack slots that did not decode.
    pub undecodable: u64,
    /// Aircraft merged into another.
    pub merges: u64,
    /// Aircraft removed by [`Tracker::expire`].
    pub expired: u64,
    /// Aircraft and transmitters evicted by the caps (module docs).
    pub evicted: u64,
    /// Messages from a transmitter with several UAS IDs that could not be
    /// attributed to one of them (module `identities`), filed nowhere.
    pub unattributed: u64,
}

/// Sets of the transmitter cache (a power of two), of two lines each.
const CACHE_SETS: usize = 128;

/// One line of the transmitter cache: a transmitter key and where that
/// transmitter is (index of its aircraft in [`Tracker::aircraft`], index in
/// the aircraft's transmitters).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct CacheLine {
    key: u64,
    aircraft: u32,
    transmitter: u32,
}

impl CacheLine {
    /// No transmitter key is all ones (the top byte of a key is 0).
    const EMPTY: CacheLine = CacheLine { key: u64::MAX, aircraft: 0, transmitter: 0 };
}

/// The cache set of a transmitter key: the top bits of a Fibonacci hash.
fn cache_set(key: u64) -> usize {
    (key.wrapping_mul(0x9E37_79B9_7F4A_7C15) >> (64 - CACHE_SETS.trailing_zeros())) as usize
}

/// Aircraft, from received frames.
///
/// ```
/// use ridx::tracker::Tracker;
/// use ridx::transport::{BlePhy, ble};
/// use ridx::{BasicId, IdType, Location, MessageType, UaType, UasId};
///
/// let basic_id = BasicId::new(IdType::SERIAL_NUMBER, UaType::AEROPLANE, UasId::from_text(b"SN1")?);
/// let address = [0xC0, 0x01, 0x02, 0x03, 0x04, 0x05];
/// let mut tracker = Tracker::new();
/// let mut air = [0u8; 64];
/// for (time, message) in [(0.0, basic_id.encode()), (0.1, Location::default().encode())] {
///     let n = ble::build_legacy(address, 0, &message, &mut air)?;
///     let frame = ble::parse_link_layer(&air[..n], BlePhy::Le1M)?.expect("a Remote ID frame");
///     tracker.receive_frame(time, &frame);
/// }
/// assert_eq!(tracker.len(), 1);
/// let aircraft = tracker.aircraft().next().expect("one aircraft");
/// assert_eq!(aircraft.basic_ids().next().map(|(id, _)| *id), Some(basic_id));
/// assert_eq!(aircraft.count(MessageType::Location), 1);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone)]
pub struct Tracker {
    config: TrackerConfig,
    /// Every aircraft, by number: numbers only grow, so a new one is pushed
    /// at the end and the order holds.
    aircraft: Vec<Aircraft>,
    transmitters: BTreeMap<u64, AircraftId>,
    uas_ids: BTreeMap<UasKey, AircraftId>,
    /// Which aircraft each (transmitter, UAS ID) is (module `identities`).
    identities: BTreeMap<(u64, UasKey), AircraftId>,
    /// The transmitters that announced several UAS IDs.
    speakers: BTreeMap<u64, Speaker>,
    next_id: u64,
    /// Where recently heard transmitters are (two-way set-associative by
    /// key, the last one filled first), so a frame from a known transmitter needs
    /// no map lookup. Indices into `aircraft` stay valid while no aircraft is
    /// removed (a merge or [`Tracker::expire`] clears the cache).
    cache: [[CacheLine; 2]; CACHE_SETS],
    stats: TrackerStats,
}

impl Default for Tracker {
    fn default() -> Self {
        Tracker {
            config: TrackerConfig::default(),
            aircraft: Vec::new(),
            transmitters: BTreeMap::new(),
            uas_ids: BTreeMap::new(),
            identities: BTreeMap::new(),
            speakers: BTreeMap::new(),
            next_id: 0,
            cache: [[CacheLine::EMPTY; 2]; CACHE_SETS],
            stats: TrackerStats::default(),
        }
    }
}

impl Tracker {
    /// An empty tracker with the default settings.
    pub fn new() -> Self {
        Self::default()
    }

    /// An empty tracker.
    pub fn with_config(config: TrackerConfig) -> Self {
        Tracker { config, ..Self::default() }
    }

    /// The counts so far.
    pub fn stats(&self) -> &TrackerStats {
        &self.stats
    }

    /// Number of aircraft.
    pub fn len(&self) -> usize {
        self.aircraft.len()
    }

    /// No aircraft.
    pub fn is_empty(&self) -> bool {
        self.aircraft.is_empty()
    }

    /// Every aircraft, by number.
    pub fn aircraft(&self) -> impl Iterator<Item = &Aircraft> {
        self.aircraft.iter()
    }

    /// Where aircraft `id` is in `self.aircraft`.
    fn index_of(&self, id: AircraftId) -> Option<usize> {
        self.aircraft.binary_search_by_key(&id, |a| a.id).ok()
    }

    /// One aircraft.
    pub fn get(&self, id: AircraftId) -> Option<&Aircraft> {
        self.aircraft.get(self.index_of(id)?)
    }

    /// The aircraft a transmitter belongs to.
    pub fn by_transmitter(&self, transport: Transport, address: [u8; 6]) -> Option<&Aircraft> {
        self.get(*self.transmitters.get(&transmitter_key(transport, address))?)
    }

    /// The aircraft that announced this UAS ID (ID type code and 20 bytes).
    pub fn by_uas_id(&self, basic_id: &BasicId) -> Option<&Aircraft> {
        self.get(*self.uas_ids.get(&UasKey::of(basic_id)?)?)
    }

    /// Files a received frame: decodes its message or pack and files each
    /// message. Frames whose CRC failed are ignored.
    pub fn receive_frame(&mut self, time: f64, frame: &RemoteIdFrame<'_>) -> FrameOutcome {
        self.stats.frames += 1;
        if frame.crc_ok == Some(false) {
            self.stats.bad_crc += 1;
            return FrameOutcome::Ignored(Ignored::BadCrc);
        }
        // The 25-byte messages: the payload itself, or the pack's messages.
        let all: &[u8] = match frame.payload {
            [first, _, count, rest @ ..] if first >> 4 == 0xF => {
                let count = usize::from(*count);
                if frame.payload.get(1) != Some(&(MESSAGE_SIZE as u8))
                    || count > MAX_PACK_MESSAGES
                    || rest.len() < count * MESSAGE_SIZE
                {
                    self.stats.bad_payload += 1;
                    return FrameOutcome::Ignored(Ignored::BadPayload);
                }
                rest.get(..count * MESSAGE_SIZE).unwrap_or(&[])
            }
            payload if payload.len() == MESSAGE_SIZE => payload,
            _ => {
                self.stats.bad_payload += 1;
                return FrameOutcome::Ignored(Ignored::BadPayload);
            }
        };
        let current = self.transmitter(frame.transport, frame.address, time);
        let (index, tx, unattributed) = self.attribute(all, frame.transport, frame.address, time, current);
        let mut dropped = 0u64;
        let window = self.config.duplicate_window_s;
        let (mut messages, mut duplicates, mut undecodable) = (0u8, 0u8, 0u8);
        // Bit i: message i announced a UAS ID new to this aircraft (a rare
        // event; the key is taken again from the bytes below).
        let mut new_keys = 0u16;
        let Some(aircraft) = self.aircraft.get_mut(index) else {
            return FrameOutcome::Ignored(Ignored::BadPayload);
        };
        let id = aircraft.id;
        raise(&mut aircraft.last_seen, time);
        let Aircraft {
            transmitters, latest, basic_ids, auth_pages, history, identity_changes, airframe_claims, ..
        } = aircraft;
        let Some(transmitter) = transmitters.get_mut(tx) else {
            return FrameOutcome::Ignored(Ignored::BadPayload);
        };
        let (all_messages, _) = all.as_chunks::<MESSAGE_SIZE>();
        for (position, bytes) in all_messages.iter().enumerate() {
            let Ok(message) = Message::decode(bytes) else {
                undecodable += 1;
                continue;
            };
            let slot = slot_of(&message);
            let Some(stream) = transmitter.streams.get_mut(slot) else {
                continue;
            };
            if unattributed & (1 << slot) != 0 && !stream.is_duplicate(time, frame.counter, bytes, window) {
                dropped += 1;
                continue;
            }
            if !stream.push(time, frame.counter, bytes, window) {
                duplicates += 1;
                continue;
            }
            let received =
                Received { message, time, counter: frame.counter, transport: frame.transport, address: frame.address };
            let parts = FilingParts {
                latest: &mut *latest,
                basic_ids: &mut *basic_ids,
                auth_pages: &mut *auth_pages,
                history: &mut *history,
                identity_changes: &mut *identity_changes,
                airframe_claims: &mut *airframe_claims,
            };
            if Aircraft::file(parts, slot, received).is_some() {
                new_keys |= 1 << position;
            }
            messages += 1;
        }
        // Every message that is not undecodable decoded.
        if usize::from(undecodable) < all_messages.len() {
            raise(&mut transmitter.last_seen, time);
        }
        self.stats.messages += u64::from(messages);
        self.stats.duplicates += u64::from(duplicates);
        self.stats.undecodable += u64::from(undecodable);
        if dropped > 0 {
            self.count_unattributed(frame.transport, frame.address, dropped);
        }
        let id = if new_keys != 0 { self.claim_new_keys(all, new_keys, id) } else { id };
        FrameOutcome::Tracked { aircraft: id, messages, duplicates, undecodable }
    }

    /// Claims the UAS IDs of the messages of `all` marked in `new_keys`
    /// (bit i: message i); returns the surviving aircraft. Kept out of line:
    /// it is rare, and a merge moves whole aircraft around.
    #[cold]
    #[inline(never)]
    fn claim_new_keys(&mut self, all: &[u8], new_keys: u16, mut id: AircraftId) -> AircraftId {
        for (position, chunk) in all.chunks_exact(MESSAGE_SIZE).enumerate() {
            if new_keys & (1 << position) == 0 {
                continue;
            }
            let key = match chunk.try_into().map(Message::decode) {
                Ok(Ok(Message::BasicId(basic_id))) => UasKey::of(&basic_id),
                _ => None,
            };
            if let Some(key) = key {
                id = self.claim(key, id);
            }
        }
        id
    }

    /// The aircraft index and transmitter index for `(transport, address)`,
    /// creating them when new.
    fn transmitter(&mut self, transport: Transport, address: [u8; 6], time: f64) -> (usize, usize) {
        let key = transmitter_key(transport, address);
        let set = cache_set(key);
        if let Some(lines) = self.cache.get(set)
            && let Some(cached) = lines.iter().find(|line| line.key == key)
        {
            return (cached.aircraft as usize, cached.transmitter as usize);
        }
        let found = self.transmitters.get(&key).and_then(|id| {
            let index = self.index_of(*id)?;
            let aircraft = self.aircraft.get(index)?;
            let tx = aircraft.transmitters.iter().position(|t| t.transport == transport && t.address == address)?;
            Some((index, tx))
        });
        let (index, tx) = found.unwrap_or_else(|| self.new_transmitter(transport, address, time, key));
        // An index that does not fit a u32 is not cached (it cannot happen
        // before memory runs out).
        if let (Some([first, second]), Ok(aircraft), Ok(transmitter)) =
            (self.cache.get_mut(set), u32::try_from(index), u32::try_from(tx))
        {
            *second = *first;
            *first = CacheLine { key, aircraft, transmitter };
        }
        (index, tx)
    }

    fn new_transmitter(&mut self, transport: Transport, address: [u8; 6], time: f64, key: u64) -> (usize, usize) {
        let transmitter = Transmitter::new(transport, address, time);
        let sibling_index = (address != [0; 6])
            .then(|| self.transmitters.get(&transmitter_key(sibling(transport), address)).copied())
            .flatten()
            .and_then(|id| self.index_of(id));
        if let Some(index) = sibling_index
            && let Some(aircraft) = self.aircraft.get_mut(index)
        {
            aircraft.transmitters.push(transmitter);
            let id = aircraft.id;
            self.transmitters.insert(key, id);
            self.trim_transmitters(index);
            let aircraft = self.aircraft.get(index);
            let tx = aircraft
                .and_then(|a| a.transmitters.iter().position(|t| t.transport == transport && t.address == address));
            return (index, tx.unwrap_or(0));
        }
        if self.aircraft.len() >= self.config.max_aircraft.max(1) {
            self.evict_oldest_aircraft();
        }
        let id = AircraftId(self.next_id);
        self.next_id += 1;
        self.aircraft.push(Aircraft::new(id, transmitter));
        self.transmitters.insert(key, id);
        (self.aircraft.len() - 1, 0)
    }

    /// Records that aircraft `id` announced `key`; merges it with the
    /// aircraft that announced it before. Returns the surviving aircraft.
    fn claim(&mut self, key: UasKey, id: AircraftId) -> AircraftId {
        let owner = match self.uas_ids.get(&key) {
            Some(owner) if *owner != id && self.index_of(*owner).is_some() => *owner,
            _ => {
                self.uas_ids.insert(key, id);
                return id;
            }
        };
        let (survivor, absorbed) = if owner < id { (owner, id) } else { (id, owner) };
        // Two identities of one transmitter are two aircraft (module
        // `identities`): a UAS ID of another type they share does not make
        // them one.
        let shares_transmitter = match (self.get(survivor), self.get(absorbed)) {
            (Some(a), Some(b)) => a
                .transmitters
                .iter()
                .any(|t| b.transmitters.iter().any(|u| u.transport == t.transport && u.address == t.address)),
            _ => false,
        };
        if shares_transmitter {
            return id;
        }
        let Some(gone) = self.index_of(absorbed).map(|index| self.aircraft.remove(index)) else {
            return id;
        };
        // The removal moved the aircraft behind it.
        self.cache = [[CacheLine::EMPTY; 2]; CACHE_SETS];
        for transmitter in &gone.transmitters {
            let key = transmitter_key(transmitter.transport, transmitter.address);
            if self.transmitters.get(&key).is_none_or(|current| *current == absorbed) {
                self.transmitters.insert(key, survivor);
            }
        }
        for owner in self.identities.values_mut() {
            if *owner == absorbed {
                *owner = survivor;
            }
        }
        for owner in self.uas_ids.values_mut() {
            if *owner == absorbed {
                *owner = survivor;
            }
        }
        if let Some(index) = self.index_of(survivor)
            && let Some(aircraft) = self.aircraft.get_mut(index)
        {
            aircraft.absorb(gone);
            self.trim_transmitters(index);
        }
        self.uas_ids.insert(key, survivor);
        self.stats.merges += 1;
        survivor
    }
}
