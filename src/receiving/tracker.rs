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
//! Pages are kept per aircraft, the newest of each page number.
//! [`Aircraft::authentication`] assembles them when page 0 and pages
//! 1..=last_page_index are all present with the same authentication type:
//! page 0's 17 bytes, then 23 bytes per page, cut to page 0's length. A page
//! 0 that differs from the previous one (a new signature) drops the pages
//! received before it.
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
//! receptions), one aircraft at most about 50 KB, the whole tracker at the
//! default cap at most about 50 MB.
//!
//! # Cost
//!
//! Receiving a frame does not allocate once its transmitter is known (a new
//! transmitter or aircraft allocates once); the interval estimate is computed
//! when asked, on fixed-size arrays. A small direct-mapped cache finds a
//! recently heard transmitter without a map lookup (the aircraft are kept in
//! a vector, by number).

use alloc::boxed::Box;
use alloc::collections::BTreeMap;
use alloc::vec::Vec;

use crate::auth::Authentication;
use crate::extension::Extension;
use crate::message::{Message, MessageType};
use crate::transport::{MAX_PACK_MESSAGES, MESSAGE_SIZE, RemoteIdFrame, Transport};
use crate::{AuthType, BasicId, Location, Since2019};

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

/// The receptions of one message type from one transmitter.
#[derive(Debug, Clone)]
struct Stream {
    times: [f64; WINDOW],
    counters: [u8; WINDOW],
    last_bytes: [u8; MESSAGE_SIZE],
    last_counter: u8,
    last_time: f64,
    receptions: u64,
    duplicates: u64,
    /// Receptions whose counter equals the previous one while the bytes differ.
    counter_stuck: u32,
    /// Receptions whose counter is behind the previous one (u8 step ≥ 128)
    /// within [`BACKSTEP_WINDOW_S`].
    counter_backsteps: u32,
}

impl Stream {
    const EMPTY: Stream = Stream {
        times: [0.0; WINDOW],
        counters: [0; WINDOW],
        last_bytes: [0; MESSAGE_SIZE],
        last_counter: 0,
        last_time: 0.0,
        receptions: 0,
        duplicates: 0,
        counter_stuck: 0,
        counter_backsteps: 0,
    };

    /// Files one reception; false when it is a duplicate.
    fn push(&mut self, time: f64, counter: u8, bytes: &[u8; MESSAGE_SIZE], window: f64) -> bool {
        if self.receptions > 0
            && counter == self.last_counter
            && (time - self.last_time).abs() <= window
            && *bytes == self.last_bytes
        {
            self.duplicates += 1;
            return false;
        }
        if self.receptions > 0 {
            let step = counter.wrapping_sub(self.last_counter);
            if step == 0 && *bytes != self.last_bytes {
                self.counter_stuck = self.counter_stuck.saturating_add(1);
            } else if step >= 128 && (time - self.last_time).abs() <= BACKSTEP_WINDOW_S {
                self.counter_backsteps = self.counter_backsteps.saturating_add(1);
            }
        }
        let head = self.head();
        if let (Some(t), Some(c)) = (self.times.get_mut(head), self.counters.get_mut(head)) {
            *t = time;
            *c = counter;
        }
        self.last_bytes = *bytes;
        self.last_counter = counter;
        self.last_time = time;
        self.receptions += 1;
        true
    }

    /// Where the next reception goes in the ring: every reception that is
    /// not a duplicate takes the next place, so it is `receptions` mod WINDOW.
    fn head(&self) -> usize {
        (self.receptions % WINDOW as u64) as usize
    }

    /// Receptions in the ring (≤ WINDOW).
    fn len(&self) -> usize {
        self.receptions.min(WINDOW as u64) as usize
    }

    /// The i-th kept reception, oldest first.
    fn at(&self, i: usize) -> (f64, u8) {
        let index = (self.head() + WINDOW - self.len() + i) % WINDOW;
        (self.times.get(index).copied().unwrap_or(0.0), self.counters.get(index).copied().unwrap_or(0))
    }

    /// The interval estimate of the module documentation, seconds.
    fn interval(&self, per_type_counter: bool) -> Option<f64> {
        let mut values = [0f64; WINDOW];
        let mut n = 0;
        for i in 1..self.len() {
            let ((t0, c0), (t1, c1)) = (self.at(i - 1), self.at(i));
            let gap = t1 - t0;
            if !(gap > 0.0 && gap.is_finite()) {
                continue;
            }
            let value = if per_type_counter {
                match c1.wrapping_sub(c0) {
                    0 => gap,
                    steps @ 1..=127 => gap / f64::from(steps),
                    _ => continue,
                }
            } else {
                gap
            };
            if let Some(slot) = values.get_mut(n) {
                *slot = value;
                n += 1;
            }
        }
        let values = values.get_mut(..n)?;
        if values.is_empty() {
            return None;
        }
        values.sort_unstable_by(f64::total_cmp);
        let base = *values.get((n - 1) / 4)?;
        for value in values.iter_mut() {
            // round(v / b) for a positive ratio; the cast saturates.
            let folds = ((*value / base + 0.5) as u64).max(1);
            *value /= folds as f64;
        }
        values.sort_unstable_by(f64::total_cmp);
        let upper = *values.get(n / 2)?;
        Some(if n % 2 == 1 { upper } else { (values.get(n / 2 - 1)? + upper) / 2.0 })
    }
}

/// One `(transport, address)` of an aircraft.
#[derive(Debug, Clone)]
pub struct Transmitter {
    transport: Transport,
    address: [u8; 6],
    first_seen: f64,
    last_seen: f64,
    streams: Box<[Stream; SLOTS]>,
}

impl Transmitter {
    fn new(transport: Transport, address: [u8; 6], time: f64) -> Self {
        Transmitter {
            transport,
            address,
            first_seen: time,
            last_seen: time,
            streams: Box::new([const { Stream::EMPTY }; SLOTS]),
        }
    }

    /// The transport.
    pub fn transport(&self) -> Transport {
        self.transport
    }

    /// The address, display order.
    pub fn address(&self) -> [u8; 6] {
        self.address
    }

    /// First and last receive time, seconds.
    pub fn seen(&self) -> (f64, f64) {
        (self.first_seen, self.last_seen)
    }

    /// Receptions of a message type, duplicates not counted.
    pub fn count(&self, message_type: MessageType) -> u64 {
        self.streams.get(slot_of_type(message_type)).map_or(0, |s| s.receptions)
    }

    /// Receptions of the uNMAC extension, duplicates not counted.
    pub fn extension_count(&self) -> u64 {
        self.streams.get(EXTENSION_SLOT).map_or(0, |s| s.receptions)
    }

    /// Duplicates of every message type.
    pub fn duplicates(&self) -> u64 {
        self.streams.iter().map(|s| s.duplicates).sum()
    }

    /// Counter anomalies over every message type: `(stuck, backsteps)`:
    /// receptions whose counter equals the previous one of that type while
    /// the bytes changed, and receptions whose counter went backwards within
    /// two seconds of the previous one (module docs).
    pub fn counter_anomalies(&self) -> (u32, u32) {
        self.streams.iter().fold((0u32, 0u32), |(stuck, back), s| {
            (stuck.saturating_add(s.counter_stuck), back.saturating_add(s.counter_backsteps))
        })
    }

    /// Whether the counter of `slot` is one per message type (module docs).
    fn per_type_counter(&self, slot: usize) -> bool {
        // BLE legacy sends one message per frame with ODID_msg_counter_t; an
        // extension carried as a Self-ID shares the Self-ID counter, which
        // then says nothing about either alone.
        let shared = matches!(slot, SELF_ID_SLOT | EXTENSION_SLOT)
            && self.streams.get(EXTENSION_SLOT).is_some_and(|s| s.receptions > 0);
        self.transport == Transport::BleLegacy && !shared
    }

    fn interval_of(&self, slot: usize) -> Option<f64> {
        self.streams.get(slot)?.interval(self.per_type_counter(slot))
    }

    /// The observed broadcast interval of a message type on this
    /// transmitter, seconds (module docs).
    pub fn observed_interval(&self, message_type: MessageType) -> Option<f64> {
        self.interval_of(slot_of_type(message_type))
    }

    /// The observed interval of the uNMAC extension, seconds.
    pub fn observed_extension_interval(&self) -> Option<f64> {
        self.interval_of(EXTENSION_SLOT)
    }
}

/// A complete authentication, assembled from its pages.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AssembledAuth {
    /// The authentication type.
    pub auth_type: AuthType,
    /// Page 0's timestamp.
    pub timestamp: Since2019,
    /// The data: page 0's 17 bytes and 23 per further page, cut to page 0's length.
    pub data: Vec<u8>,
}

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
    fn note(&mut self, extension: &Extension) {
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

    fn merge(&mut self, other: AirframeClaims) {
        if let Some(b) = other.smallest_upper_bound_m {
            self.smallest_upper_bound_m = Some(self.smallest_upper_bound_m.map_or(b, |a| a.min(b)));
        }
        if let Some(b) = other.largest_actual_m {
            self.largest_actual_m = Some(self.largest_actual_m.map_or(b, |a| a.max(b)));
        }
    }
}

/// The last [`HISTORY`] Locations of an aircraft, a ring.
#[derive(Debug, Clone)]
struct History {
    fixes: [Option<Fix>; HISTORY],
    /// Locations pushed since the ring was (re)built: the next goes to `total % HISTORY`.
    total: u64,
}

impl History {
    const EMPTY: History = History { fixes: [None; HISTORY], total: 0 };

    fn push(&mut self, fix: Fix) {
        if let Some(slot) = self.fixes.get_mut((self.total % HISTORY as u64) as usize) {
            *slot = Some(fix);
        }
        self.total += 1;
    }

    /// Oldest first.
    fn iter(&self) -> impl Iterator<Item = &Fix> {
        let start = (self.total % HISTORY as u64) as usize;
        let (newer, older) = self.fixes.split_at(start.min(HISTORY));
        older.iter().chain(newer).flatten()
    }

    /// Both rings' fixes, the newest [`HISTORY`] by receive time.
    fn merge(&mut self, other: &History) {
        let mut all: Vec<Fix> = self.iter().chain(other.iter()).copied().collect();
        all.sort_by(|a, b| a.time.total_cmp(&b.time));
        *self = History::EMPTY;
        for fix in all.iter().skip(all.len().saturating_sub(HISTORY)) {
            self.push(*fix);
        }
    }
}

/// The parts of an aircraft a message is filed into (its transmitters are
/// borrowed separately).
struct FilingParts<'a> {
    latest: &'a mut [Option<Received>; SLOTS],
    basic_ids: &'a mut [Option<Received>; BASIC_ID_SLOTS],
    auth_pages: &'a mut [Option<(f64, Authentication)>; AUTH_PAGES],
    history: &'a mut History,
    identity_changes: &'a mut u32,
    airframe_claims: &'a mut AirframeClaims,
}

/// Everything known about one aircraft.
#[derive(Debug, Clone)]
pub struct Aircraft {
    id: AircraftId,
    transmitters: Vec<Transmitter>,
    latest: [Option<Received>; SLOTS],
    basic_ids: [Option<Received>; BASIC_ID_SLOTS],
    auth_pages: [Option<(f64, Authentication)>; AUTH_PAGES],
    history: History,
    identity_changes: u32,
    airframe_claims: AirframeClaims,
    first_seen: f64,
    last_seen: f64,
}

impl Aircraft {
    fn new(id: AircraftId, transmitter: Transmitter) -> Self {
        let time = transmitter.first_seen;
        Aircraft {
            id,
            transmitters: alloc::vec![transmitter],
            latest: [None; SLOTS],
            basic_ids: [None; BASIC_ID_SLOTS],
            auth_pages: [None; AUTH_PAGES],
            history: History::EMPTY,
            identity_changes: 0,
            airframe_claims: AirframeClaims::default(),
            first_seen: time,
            last_seen: time,
        }
    }

    /// The last [`HISTORY`] Locations received, oldest first (by filing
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

    /// The authentication, when all its pages are there (module docs).
    pub fn authentication(&self) -> Option<AssembledAuth> {
        let (_, first) = self.auth_pages.first()?.as_ref()?;
        let header = first.page().header()?;
        let (last_page_index, length, timestamp) = (header.last_page_index, header.length, header.timestamp);
        let mut out = Vec::with_capacity(crate::auth::max_length(last_page_index) as usize);
        out.extend_from_slice(first.page().data());
        for page in 1..=usize::from(last_page_index) {
            let (_, auth) = self.auth_pages.get(page)?.as_ref()?;
            if auth.auth_type() != first.auth_type() {
                return None;
            }
            out.extend_from_slice(auth.page().data());
        }
        out.truncate(usize::from(length));
        Some(AssembledAuth { auth_type: first.auth_type(), timestamp, data: out })
    }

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

    /// Files one message that is not a duplicate. Returns the Basic ID key
    /// when it is new to this aircraft.
    ///
    /// It takes the aircraft's parts, not the aircraft, so that the caller
    /// can hold its transmitter at the same time. The message is written
    /// once, into its latest slot, and copied from there as a whole (a
    /// Basic ID also goes to its ID slot).
    fn file(parts: FilingParts<'_>, slot: usize, received: Received) -> Option<UasKey> {
        let entry = parts.latest.get_mut(slot)?;
        let received = entry.insert(received);
        match &received.message {
            Message::BasicId(basic_id) => {
                Self::file_basic_id(parts.basic_ids, parts.identity_changes, basic_id, *received)
            }
            Message::Authentication(auth) => {
                Self::file_auth_page(parts.auth_pages, auth, received.time);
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

    fn file_auth_page(auth_pages: &mut [Option<(f64, Authentication)>; AUTH_PAGES], auth: &Authentication, time: f64) {
        let page = usize::from(auth.page().number());
        if page == 0 {
            let changed = match auth_pages.first() {
                Some(Some((_, old))) => old.auth_type() != auth.auth_type() || old.page() != auth.page(),
                _ => true,
            };
            if changed {
                // A new signature: pages received before it belong to the old one.
                for entry in auth_pages.iter_mut().skip(1) {
                    if entry.is_some_and(|(t, _)| t < time) {
                        *entry = None;
                    }
                }
            }
        }
        if let Some(entry) = auth_pages.get_mut(page) {
            *entry = Some((time, *auth));
        }
    }

    /// Takes `other` in (module docs, "merged").
    fn absorb(&mut self, other: Aircraft) {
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
        for (mine, theirs) in self.auth_pages.iter_mut().zip(other.auth_pages) {
            if let Some(theirs) = theirs
                && mine.is_none_or(|(t, _)| t < theirs.0)
            {
                *mine = Some(theirs);
            }
        }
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
struct UasKey(u8, [u8; 20]);

impl UasKey {
    /// None for ID type None or an all-zero UAS ID: they identify nothing.
    fn of(basic_id: &BasicId) -> Option<Self> {
        let id_type = basic_id.id_type().code();
        (id_type != 0 && basic_id.uas_id().0 != [0; 20]).then_some(UasKey(id_type, basic_id.uas_id().0))
    }
}

/// `*seen = seen.max(time)`, as one compare in the usual case: like
/// `f64::max`, a NaN loses to a number.
fn raise(seen: &mut f64, time: f64) {
    if time > *seen || seen.is_nan() {
        *seen = time;
    }
}

/// `(transport, address)` packed in a u64 for the transmitter map.
fn transmitter_key(transport: Transport, address: [u8; 6]) -> u64 {
    let [a, b, c, d, e, f] = address;
    let index: u8 = match transport {
        Transport::BleLegacy => 0,
        Transport::BleExtended => 1,
        Transport::WifiBeacon => 2,
        Transport::WifiNan => 3,
    };
    // Two loads (4 + 2 address bytes), the index on top.
    u64::from(u32::from_le_bytes([a, b, c, d])) | u64::from(u16::from_le_bytes([e, f])) << 32 | u64::from(index) << 48
}

/// The other transport of the same radio.
fn sibling(transport: Transport) -> Transport {
    match transport {
        Transport::BleLegacy => Transport::BleExtended,
        Transport::BleExtended => Transport::BleLegacy,
        Transport::WifiBeacon => Transport::WifiNan,
        Transport::WifiNan => Transport::WifiBeacon,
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
        let (index, tx) = self.transmitter(frame.transport, frame.address, time);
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

    /// Drops the transmitters of aircraft `index` beyond [`MAX_TRANSMITTERS`],
    /// those heard least recently first (module docs).
    fn trim_transmitters(&mut self, index: usize) {
        let Some(aircraft) = self.aircraft.get_mut(index) else { return };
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
            self.transmitters.remove(&transmitter_key(gone.transport, gone.address));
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
    fn evict_oldest_aircraft(&mut self) {
        let oldest = self
            .aircraft
            .iter()
            .enumerate()
            .min_by(|(_, a), (_, b)| a.last_seen.total_cmp(&b.last_seen))
            .map(|(i, _)| i);
        let Some(index) = oldest else { return };
        let gone = self.aircraft.remove(index);
        self.transmitters.retain(|_, id| *id != gone.id);
        self.uas_ids.retain(|_, id| *id != gone.id);
        self.cache = [[CacheLine::EMPTY; 2]; CACHE_SETS];
        self.stats.evicted += 1;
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
        let Some(gone) = self.index_of(absorbed).map(|index| self.aircraft.remove(index)) else {
            return id;
        };
        // The removal moved the aircraft behind it.
        self.cache = [[CacheLine::EMPTY; 2]; CACHE_SETS];
        for transmitter in &gone.transmitters {
            self.transmitters.insert(transmitter_key(transmitter.transport, transmitter.address), survivor);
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

    /// Removes the aircraft not heard from for more than `max_age` seconds
    /// before `now`; returns how many.
    pub fn expire(&mut self, now: f64, max_age: f64) -> usize {
        let before = self.aircraft.len();
        self.aircraft.retain(|aircraft| now - aircraft.last_seen <= max_age);
        let removed = before - self.aircraft.len();
        if removed > 0 {
            let alive = |id: &AircraftId| self.aircraft.binary_search_by_key(id, |a| a.id).is_ok();
            self.transmitters.retain(|_, id| alive(id));
            self.uas_ids.retain(|_, id| alive(id));
            self.cache = [[CacheLine::EMPTY; 2]; CACHE_SETS];
            self.stats.expired += removed as u64;
        }
        removed
    }
}

#[cfg(test)]
mod tests {
    extern crate std;

    use super::*;
    use crate::AuthPage;
    use crate::extension::uas_id_check;
    use crate::extension::{Candidate, Carriage, ExtensionBody};
    use crate::{IdType, UaType, UasId};

    const BLE_A: [u8; 6] = [0xC0, 0, 0, 0, 0, 0xA1];
    const WIFI_A: [u8; 6] = [0x02, 0, 0, 0, 0, 0xA2];

    fn location(tenths: u16, lat: i32) -> Message {
        Location::default()
            .with_latitude(crate::Angle::from_raw(lat))
            .with_timestamp(crate::TenthsAfterHour::from_raw(tenths))
            .into()
    }

    fn basic_id(text: &[u8]) -> Message {
        BasicId::new(IdType::SERIAL_NUMBER, UaType::HELICOPTER_OR_MULTIROTOR, UasId::from_text(text).unwrap()).into()
    }

    fn frame<'a>(transport: Transport, address: [u8; 6], counter: u8, payload: &'a [u8]) -> RemoteIdFrame<'a> {
        RemoteIdFrame { transport, address, counter, payload, phy: None, crc_ok: None }
    }

    fn pack(messages: &[Message]) -> Vec<u8> {
        crate::MessagePack::new_lenient(messages).unwrap().encode().as_bytes().to_vec()
    }

    /// Sends Location every `interval` s on BLE legacy, counter +1 per
    /// transmission, and delivers the ones `keep` lets through.
    fn legacy_stream(tracker: &mut Tracker, n: u32, interval: f64, start_counter: u8, keep: impl Fn(u32) -> bool) {
        for i in 0..n {
            if keep(i) {
                let bytes = location((i % 36000) as u16, i as i32).encode();
                let counter = start_counter.wrapping_add(i as u8);
                tracker.receive_frame(f64::from(i) * interval, &frame(Transport::BleLegacy, BLE_A, counter, &bytes));
            }
        }
    }

    #[test]
    fn interval_without_loss() {
        let mut tracker = Tracker::new();
        legacy_stream(&mut tracker, 40, 0.25, 0, |_| true);
        let aircraft = tracker.aircraft().next().unwrap();
        let interval = aircraft.observed_interval(MessageType::Location).unwrap();
        assert!((interval - 0.25).abs() < 1e-9, "{interval}");
        assert_eq!(aircraft.count(MessageType::Location), 40);
        assert_eq!(aircraft.observed_interval(MessageType::BasicId), None);
    }

    #[test]
    fn interval_with_losses_and_counter_wraps() {
        // 60 % of the frames lost, in bursts, while the counter wraps twice:
        // the counter steps give the interval back.
        let mut tracker = Tracker::new();
        legacy_stream(&mut tracker, 600, 0.1, 250, |i| i % 5 == 0 || i % 7 == 3);
        let interval = tracker.aircraft().next().unwrap().observed_interval(MessageType::Location).unwrap();
        assert!((interval - 0.1).abs() < 1e-9, "{interval}");
    }

    #[test]
    fn pack_stream_losses_are_folded() {
        // Wi-Fi: the pack counter counts packs of any content; a Location in
        // every other pack; 0.4 s between packs; about a third of the frames
        // lost, with jitter of ±5 %.
        let mut tracker = Tracker::new();
        let mut counter = 0u8;
        for i in 0..200u32 {
            let jitter = (f64::from(i * 7919 % 11) - 5.0) / 100.0 * 0.4;
            let time = f64::from(i) * 0.4 + jitter;
            let message = if i % 2 == 0 { location(i as u16, 1) } else { basic_id(b"SN-1") };
            let payload = pack(&[message]);
            counter = counter.wrapping_add(1);
            if i % 3 != 1 {
                tracker.receive_frame(time, &frame(Transport::WifiBeacon, WIFI_A, counter, &payload));
            }
        }
        let aircraft = tracker.aircraft().next().unwrap();
        let interval = aircraft.observed_interval(MessageType::Location).unwrap();
        assert!((interval - 0.8).abs() < 0.04, "{interval}");
        let interval = aircraft.observed_interval(MessageType::BasicId).unwrap();
        assert!((interval - 0.8).abs() < 0.04, "{interval}");
    }

    #[test]
    fn duplicates_are_one_reception() {
        let mut tracker = Tracker::new();
        let bytes = location(10, 5).encode();
        let f = frame(Transport::BleLegacy, BLE_A, 7, &bytes);
        assert!(matches!(tracker.receive_frame(1.0, &f), FrameOutcome::Tracked { messages: 1, duplicates: 0, .. }));
        // Channels 38 and 39 of the same advertising event.
        assert!(matches!(tracker.receive_frame(1.002, &f), FrameOutcome::Tracked { messages: 0, duplicates: 1, .. }));
        assert!(matches!(tracker.receive_frame(1.004, &f), FrameOutcome::Tracked { messages: 0, duplicates: 1, .. }));
        // The same counter and bytes a second later: a repeat, not a duplicate.
        assert!(matches!(tracker.receive_frame(2.0, &f), FrameOutcome::Tracked { messages: 1, duplicates: 0, .. }));
        // The same counter with other bytes is not a duplicate either.
        let other = location(11, 5).encode();
        let g = frame(Transport::BleLegacy, BLE_A, 7, &other);
        assert!(matches!(tracker.receive_frame(2.001, &g), FrameOutcome::Tracked { messages: 1, .. }));
        let aircraft = tracker.aircraft().next().unwrap();
        assert_eq!(aircraft.count(MessageType::Location), 3);
        assert_eq!(aircraft.duplicates(), 2);
        assert_eq!(tracker.stats().duplicates, 2);
        // The duplicates did not enter the interval window: only the gaps
        // 1.0 → 2.0 (k = 0) and 2.0 → 2.001 (k = 0).
        let interval = aircraft.observed_interval(MessageType::Location).unwrap();
        assert!(interval > 0.0005, "{interval}");
    }

    #[test]
    fn bad_crc_frames_are_ignored() {
        let mut tracker = Tracker::new();
        let bytes = location(10, 5).encode();
        let mut f = frame(Transport::BleLegacy, BLE_A, 7, &bytes);
        f.crc_ok = Some(false);
        assert_eq!(tracker.receive_frame(1.0, &f), FrameOutcome::Ignored(Ignored::BadCrc));
        assert!(tracker.is_empty());
        assert_eq!(tracker.stats().bad_crc, 1);
        let junk = [0xF0, 0x19, 3, 0, 0];
        let f = frame(Transport::WifiNan, WIFI_A, 1, &junk);
        assert_eq!(tracker.receive_frame(1.0, &f), FrameOutcome::Ignored(Ignored::BadPayload));
        let f = frame(Transport::BleLegacy, WIFI_A, 1, &junk[..2]);
        assert_eq!(tracker.receive_frame(1.0, &f), FrameOutcome::Ignored(Ignored::BadPayload));
    }

    #[test]
    fn one_aircraft_on_two_transports() {
        let mut tracker = Tracker::new();
        let id = basic_id(b"1596F3A7C2D84E0B");
        let ble = id.encode();
        tracker.receive_frame(1.0, &frame(Transport::BleLegacy, BLE_A, 1, &ble));
        let wifi = pack(&[location(5, 77)]);
        tracker.receive_frame(1.5, &frame(Transport::WifiNan, WIFI_A, 1, &wifi));
        assert_eq!(tracker.len(), 2, "no Basic ID on Wi-Fi yet: two aircraft");
        // The Wi-Fi transmitter's beacon (same address, same radio) joins it.
        let beacon = pack(&[location(6, 78)]);
        tracker.receive_frame(1.6, &frame(Transport::WifiBeacon, WIFI_A, 2, &beacon));
        assert_eq!(tracker.len(), 2);
        let wifi = pack(&[id, location(7, 79)]);
        let outcome = tracker.receive_frame(2.0, &frame(Transport::WifiNan, WIFI_A, 3, &wifi));
        assert_eq!(tracker.len(), 1, "same UAS ID: merged");
        assert!(matches!(outcome, FrameOutcome::Tracked { aircraft: AircraftId(0), messages: 2, .. }));
        let aircraft = tracker.aircraft().next().unwrap();
        assert_eq!(aircraft.id(), AircraftId(0));
        assert_eq!(aircraft.transmitters().len(), 3);
        assert_eq!(aircraft.location().unwrap().0.latitude().raw(), 79);
        assert_eq!(aircraft.count(MessageType::Location), 3);
        assert_eq!(aircraft.count(MessageType::BasicId), 2);
        assert_eq!(tracker.stats().merges, 1);
        assert_eq!(tracker.by_transmitter(Transport::WifiBeacon, WIFI_A).unwrap().id(), AircraftId(0));
        let Message::BasicId(b) = id else { unreachable!() };
        assert_eq!(tracker.by_uas_id(&b).unwrap().id(), AircraftId(0));
        // Later frames from the absorbed transmitter go to the survivor.
        let more = pack(&[location(8, 80)]);
        let outcome = tracker.receive_frame(2.5, &frame(Transport::WifiNan, WIFI_A, 4, &more));
        assert!(matches!(outcome, FrameOutcome::Tracked { aircraft: AircraftId(0), .. }));
        assert_eq!(tracker.len(), 1);
    }

    #[test]
    fn many_interleaved_transmitters() {
        // More transmitters than cache lines, heard in turn, with a merge and
        // an expiry in between: every frame still lands on its own aircraft.
        let mut tracker = Tracker::new();
        let address = |i: u8| [0xC0, 0, 0, 0, 1, i];
        let bytes = location(1, 1).encode();
        for round in 0..3u8 {
            for i in 0..150u8 {
                let time = f64::from(round) + f64::from(i) * 1e-3;
                tracker.receive_frame(time, &frame(Transport::BleLegacy, address(i), round, &bytes));
            }
        }
        assert_eq!(tracker.len(), 150);
        assert!(tracker.aircraft().all(|a| a.count(MessageType::Location) == 3));
        // Transmitters 10 and 120 announce the same UAS ID: 10 absorbs 120.
        let id = basic_id(b"MERGED").encode();
        tracker.receive_frame(3.0, &frame(Transport::BleLegacy, address(120), 3, &id));
        tracker.receive_frame(3.1, &frame(Transport::BleLegacy, address(10), 3, &id));
        assert_eq!(tracker.len(), 149);
        for i in [10, 120, 121, 149] {
            tracker.receive_frame(4.0, &frame(Transport::BleLegacy, address(i), 4, &bytes));
        }
        let merged = tracker.by_transmitter(Transport::BleLegacy, address(120)).unwrap();
        assert_eq!(merged.id(), AircraftId(10));
        assert_eq!(merged.count(MessageType::Location), 8);
        assert_eq!(tracker.by_transmitter(Transport::BleLegacy, address(121)).unwrap().count(MessageType::Location), 4);
        // Everything but 10, 121 and 149 expires; they keep receiving.
        assert_eq!(tracker.expire(4.5, 1.0), 146);
        for i in [149, 121, 10] {
            tracker.receive_frame(5.0, &frame(Transport::BleLegacy, address(i), 5, &bytes));
        }
        let counts: Vec<_> = tracker.aircraft().map(|a| (a.id().0, a.count(MessageType::Location))).collect();
        assert_eq!(counts, [(10, 9), (121, 5), (149, 5)]);
        assert_eq!(tracker.get(AircraftId(121)).unwrap().transmitters()[0].address(), address(121));
    }

    #[test]
    fn expiry() {
        let mut tracker = Tracker::new();
        let a = location(1, 1).encode();
        tracker.receive_frame(1.0, &frame(Transport::BleLegacy, BLE_A, 1, &a));
        tracker.receive_frame(5.0, &frame(Transport::BleLegacy, [9; 6], 1, &a));
        assert_eq!(tracker.expire(6.0, 3.0), 1);
        assert_eq!(tracker.len(), 1);
        assert!(tracker.by_transmitter(Transport::BleLegacy, BLE_A).is_none());
        // It comes back as a new aircraft.
        tracker.receive_frame(7.0, &frame(Transport::BleLegacy, BLE_A, 2, &a));
        assert_eq!(tracker.by_transmitter(Transport::BleLegacy, BLE_A).unwrap().id(), AircraftId(2));
        assert_eq!(tracker.expire(100.0, 3.0), 2);
        assert!(tracker.is_empty());
    }

    fn auth(page: AuthPage) -> Message {
        Authentication::new(AuthType::UAS_ID_SIGNATURE, page).into()
    }

    #[test]
    fn authentication_assembly() {
        let data: Vec<u8> = (0..60).collect();
        let page0 = auth(AuthPage::first(2, 60, Since2019(1234), data[..17].try_into().unwrap()).unwrap());
        let page1 = auth(AuthPage::other(1, data[17..40].try_into().unwrap()).unwrap());
        let mut last = [0u8; 23];
        last[..20].copy_from_slice(&data[40..60]);
        let page2 = auth(AuthPage::other(2, last).unwrap());
        let mut tracker = Tracker::new();
        let send = |tracker: &mut Tracker, time: f64, counter: u8, m: &Message| {
            let bytes = m.encode();
            tracker.receive_frame(time, &frame(Transport::BleLegacy, BLE_A, counter, &bytes));
        };
        send(&mut tracker, 1.0, 1, &page0);
        send(&mut tracker, 1.1, 2, &page2);
        assert_eq!(tracker.aircraft().next().unwrap().authentication(), None, "page 1 missing");
        send(&mut tracker, 1.2, 3, &page1);
        let assembled = tracker.aircraft().next().unwrap().authentication().unwrap();
        assert_eq!(assembled.auth_type, AuthType::UAS_ID_SIGNATURE);
        assert_eq!(assembled.timestamp, Since2019(1234));
        assert_eq!(assembled.data, data);

        // A new page 0 (another timestamp) drops the old pages 1 and 2.
        let new0 = auth(AuthPage::first(1, 30, Since2019(9999), [7; 17]).unwrap());
        send(&mut tracker, 2.0, 4, &new0);
        assert_eq!(tracker.aircraft().next().unwrap().authentication(), None);
        // A page of another auth type does not complete it.
        let other_type: Message =
            Authentication::new(AuthType::OPERATOR_ID_SIGNATURE, AuthPage::other(1, [8; 23]).unwrap()).into();
        send(&mut tracker, 2.1, 5, &other_type);
        assert_eq!(tracker.aircraft().next().unwrap().authentication(), None);
        send(&mut tracker, 2.2, 6, &auth(AuthPage::other(1, [8; 23]).unwrap()));
        let assembled = tracker.aircraft().next().unwrap().authentication().unwrap();
        assert_eq!(assembled.data.len(), 30);
        assert_eq!(&assembled.data[..17], &[7; 17]);
        assert_eq!(&assembled.data[17..], &[8; 13]);

        // All pages in one pack: page 0 last still counts them.
        let mut tracker = Tracker::new();
        let payload = pack(&[page1, page2, page0]);
        tracker.receive_frame(1.0, &frame(Transport::BleExtended, BLE_A, 1, &payload));
        assert_eq!(tracker.aircraft().next().unwrap().authentication().unwrap().data, data);
    }

    fn extension(location_timestamp: u16, check: u16) -> Message {
        let mut body = ExtensionBody::new(Candidate::from_code(1).unwrap());
        body.location_timestamp = location_timestamp;
        body.uas_id_check = check;
        Extension::new(Carriage::SelfId, body).into()
    }

    #[test]
    fn extension_pairing_rules() {
        let id = basic_id(b"1596F3A7C2D84E0B");
        let Message::BasicId(b) = id else { unreachable!() };
        let check = uas_id_check(&b.uas_id().0);
        let run = |messages: &[Message]| {
            let mut tracker = Tracker::new();
            let payload = pack(messages);
            tracker.receive_frame(1.0, &frame(Transport::WifiNan, WIFI_A, 1, &payload));
            tracker.aircraft().next().unwrap().clone()
        };
        let paired = run(&[id, location(1834, 5), extension(1834, check)]);
        let pairing = paired.paired_extension().unwrap();
        assert_eq!(pairing.location.timestamp().raw(), 1834);
        assert_eq!(pairing.extension.body().uas_id_check, check);
        assert_eq!(paired.extension_count(), 1);
        assert_eq!(paired.count(MessageType::SelfId), 0, "the extension has its own slot");
        // Another Location timestamp, another UAS ID, no Location, no Basic ID.
        assert!(run(&[id, location(1835, 5), extension(1834, check)]).paired_extension().is_none());
        assert!(run(&[id, location(1834, 5), extension(1834, check ^ 1)]).paired_extension().is_none());
        assert!(run(&[id, extension(1834, check)]).paired_extension().is_none());
        assert!(run(&[location(1834, 5), extension(1834, check)]).paired_extension().is_none());
        // "Unknown" timestamps (0xFFFF) pair with each other.
        assert!(run(&[id, location(0xFFFF, 5), extension(0xFFFF, check)]).paired_extension().is_some());
        // The latest Location counts: a newer fix breaks the pairing.
        let mut tracker = Tracker::new();
        let payload = pack(&[id, location(1834, 5), extension(1834, check)]);
        tracker.receive_frame(1.0, &frame(Transport::WifiNan, WIFI_A, 1, &payload));
        let newer = pack(&[location(1844, 6)]);
        tracker.receive_frame(2.0, &frame(Transport::WifiNan, WIFI_A, 2, &newer));
        assert!(tracker.aircraft().next().unwrap().paired_extension().is_none());
    }

    #[test]
    fn two_basic_ids() {
        let mut tracker = Tracker::new();
        let serial = basic_id(b"SERIAL1");
        let caa: Message = BasicId::new(
            IdType::CAA_REGISTRATION_ID,
            UaType::AEROPLANE,
            UasId::from_text(b"FIN87astrdge12k8").unwrap(),
        )
        .into();
        let payload = pack(&[serial, caa]);
        tracker.receive_frame(1.0, &frame(Transport::WifiBeacon, WIFI_A, 1, &payload));
        let ids: Vec<_> = tracker.aircraft().next().unwrap().basic_ids().map(|(b, _)| b.id_type()).collect();
        assert_eq!(ids.len(), 2);
        // The CAA ID heard on BLE merges the BLE transmitter in.
        let bytes = caa.encode();
        tracker.receive_frame(2.0, &frame(Transport::BleLegacy, BLE_A, 1, &bytes));
        assert_eq!(tracker.len(), 1);
        assert_eq!(tracker.aircraft().next().unwrap().basic_ids().next().unwrap().1.time, 2.0);
    }

    #[test]
    fn caps_evict_the_least_recently_heard() {
        let mut tracker = Tracker::with_config(TrackerConfig { max_aircraft: 4, ..TrackerConfig::default() });
        let bytes = location(1, 1).encode();
        for i in 0..10u8 {
            tracker.receive_frame(f64::from(i), &frame(Transport::BleLegacy, [0xC0, 0, 0, 0, 2, i], i, &bytes));
        }
        assert_eq!(tracker.len(), 4);
        assert_eq!(tracker.stats().evicted, 6);
        let ids: Vec<_> = tracker.aircraft().map(|a| a.id().0).collect();
        assert_eq!(ids, [6, 7, 8, 9]);
        assert!(tracker.by_transmitter(Transport::BleLegacy, [0xC0, 0, 0, 0, 2, 0]).is_none());

        // One UAS ID from twelve addresses: one aircraft, at most eight transmitters.
        let mut tracker = Tracker::new();
        let id = basic_id(b"CLONED").encode();
        for i in 0..12u8 {
            tracker.receive_frame(f64::from(i), &frame(Transport::BleLegacy, [0xC0, 0, 0, 0, 3, i], i, &id));
        }
        assert_eq!(tracker.len(), 1);
        let aircraft = tracker.aircraft().next().unwrap();
        assert_eq!(aircraft.transmitters().len(), MAX_TRANSMITTERS);
        assert_eq!(aircraft.transmitters().last().unwrap().address()[5], 11);
        assert_eq!(tracker.stats().evicted, 4);
        assert!(tracker.by_transmitter(Transport::BleLegacy, [0xC0, 0, 0, 0, 3, 0]).is_none());
    }

    #[test]
    fn history_identity_and_counters() {
        let mut tracker = Tracker::new();
        for i in 0..40u16 {
            let bytes = location(i, i32::from(i)).encode();
            tracker.receive_frame(f64::from(i), &frame(Transport::BleLegacy, BLE_A, i as u8, &bytes));
        }
        let aircraft = tracker.aircraft().next().unwrap();
        let lats: Vec<i32> = aircraft.history().map(|f| f.location.latitude().raw()).collect();
        assert_eq!(lats, (24..40).collect::<Vec<_>>());
        assert_eq!(aircraft.transmitters()[0].counter_anomalies(), (0, 0));
        // The counter stands still while the Location changes, then goes back.
        let bytes = location(100, 100).encode();
        tracker.receive_frame(40.0, &frame(Transport::BleLegacy, BLE_A, 39, &bytes));
        let bytes = location(101, 101).encode();
        tracker.receive_frame(41.0, &frame(Transport::BleLegacy, BLE_A, 3, &bytes));
        assert_eq!(tracker.aircraft().next().unwrap().transmitters()[0].counter_anomalies(), (1, 1));
        // Three serial numbers in turn from one transmitter: two changes.
        for (i, serial) in [&b"SN-A"[..], b"SN-B", b"SN-C", b"SN-C"].iter().enumerate() {
            let bytes = basic_id(serial).encode();
            tracker.receive_frame(50.0 + i as f64, &frame(Transport::BleLegacy, BLE_A, i as u8, &bytes));
        }
        assert_eq!(tracker.aircraft().next().unwrap().identity_changes(), 2);
    }

    #[test]
    fn merged_history_is_the_newest_by_time() {
        // Two transmitters, Locations interleaved in time, then one UAS ID merges them.
        let mut tracker = Tracker::new();
        for i in 0..12u16 {
            let bytes = location(i, i32::from(i)).encode();
            let address = if i % 2 == 0 { BLE_A } else { [9; 6] };
            tracker.receive_frame(f64::from(i), &frame(Transport::BleLegacy, address, i as u8, &bytes));
        }
        let id = basic_id(b"SAME").encode();
        tracker.receive_frame(20.0, &frame(Transport::BleLegacy, BLE_A, 50, &id));
        tracker.receive_frame(20.1, &frame(Transport::BleLegacy, [9; 6], 50, &id));
        assert_eq!(tracker.len(), 1);
        let times: Vec<f64> = tracker.aircraft().next().unwrap().history().map(|f| f.time).collect();
        assert_eq!(times, (0..12).map(f64::from).collect::<Vec<_>>());
        // More than HISTORY after the merge: the oldest go first.
        for i in 12..30u16 {
            let bytes = location(i, i32::from(i)).encode();
            tracker.receive_frame(f64::from(i) + 10.0, &frame(Transport::BleLegacy, BLE_A, i as u8, &bytes));
        }
        let times: Vec<f64> = tracker.aircraft().next().unwrap().history().map(|f| f.time).collect();
        assert_eq!(times.len(), HISTORY);
        assert_eq!(times.first(), Some(&24.0));
        assert_eq!(times.last(), Some(&39.0));
    }
}
