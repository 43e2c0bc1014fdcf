//! Transmitters: one `(transport, address)` each, with the receptions of
//! every message type (duplicates, counter anomalies, interval estimate).

use alloc::boxed::Box;

use super::{BACKSTEP_WINDOW_S, EXTENSION_SLOT, SELF_ID_SLOT, SLOTS, WINDOW, slot_of_type};
use crate::message::MessageType;
use crate::transport::{MESSAGE_SIZE, Transport};

/// The receptions of one message type from one transmitter.
#[derive(Debug, Clone)]
pub(super) struct Stream {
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
    /// Receptions in a row (duplicates not counted) with the latest counter, and when the run began.
    still_count: u64,
    still_start: f64,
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
        still_count: 0,
        still_start: 0.0,
    };

    /// Whether a reception would be a duplicate of the previous one.
    pub(super) fn is_duplicate(&self, time: f64, counter: u8, bytes: &[u8; MESSAGE_SIZE], window: f64) -> bool {
        self.receptions > 0
            && counter == self.last_counter
            && (time - self.last_time).abs() <= window
            && *bytes == self.last_bytes
    }

    /// Files one reception; false when it is a duplicate.
    pub(super) fn push(&mut self, time: f64, counter: u8, bytes: &[u8; MESSAGE_SIZE], window: f64) -> bool {
        if self.receptions > 0
            && counter == self.last_counter
            && (time - self.last_time).abs() <= window
            && *bytes == self.last_bytes
        {
            self.duplicates += 1;
            return false;
        }
        if self.receptions > 0 && counter == self.last_counter {
            self.still_count += 1;
        } else {
            self.still_count = 1;
            self.still_start = time;
        }
        if self.receptions > 0 {
            let step = counter.wrapping_sub(self.last_counter);
            // Several messages of one type in one frame (the pages of an
            // Authentication in a pack) share its counter: not stuck.
            if step == 0 && *bytes != self.last_bytes && time != self.last_time {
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
    pub(super) transport: Transport,
    pub(super) address: [u8; 6],
    pub(super) first_seen: f64,
    pub(super) last_seen: f64,
    pub(super) streams: Box<[Stream; SLOTS]>,
    /// UAS IDs this `(transport, address)` announced (0 or 1: one aircraft).
    pub(super) identities: u32,
}

impl Transmitter {
    pub(super) fn new(transport: Transport, address: [u8; 6], time: f64) -> Self {
        Transmitter {
            transport,
            address,
            first_seen: time,
            last_seen: time,
            streams: Box::new([const { Stream::EMPTY }; SLOTS]),
            identities: 0,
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

    /// How many UAS IDs this transmitter announced, when more than one: it
    /// then stands behind that many aircraft (module `identities`); 0 or 1
    /// otherwise.
    pub fn identities(&self) -> u32 {
        self.identities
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
        // The French and DJI beacons have no counter: the tracker is given 0.
        if !self.transport.has_counter() {
            return (0, 0);
        }
        self.streams.iter().fold((0u32, 0u32), |(stuck, back), s| {
            (stuck.saturating_add(s.counter_stuck), back.saturating_add(s.counter_backsteps))
        })
    }

    /// The Location receptions in a row that kept the latest counter:
    /// `(receptions, seconds from the first to the latest)`; `None` before any.
    pub fn frozen_location(&self) -> Option<(u64, f64)> {
        let s = self.streams.get(slot_of_type(MessageType::Location))?;
        (s.still_count > 0).then_some((s.still_count, s.last_time - s.still_start))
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

    pub(super) fn interval_of(&self, slot: usize) -> Option<f64> {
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

/// `(transport, address)` packed in a u64 for the transmitter map.
pub(super) fn transmitter_key(transport: Transport, address: [u8; 6]) -> u64 {
    let [a, b, c, d, e, f] = address;
    let index: u8 = match transport {
        Transport::BleLegacy => 0,
        Transport::BleExtended => 1,
        Transport::WifiBeacon => 2,
        Transport::WifiNan => 3,
        Transport::WifiFrench => 4,
        Transport::WifiDji => 5,
    };
    // Two loads (4 + 2 address bytes), the index on top.
    u64::from(u32::from_le_bytes([a, b, c, d])) | u64::from(u16::from_le_bytes([e, f])) << 32 | u64::from(index) << 48
}

/// The other transport of the same radio.
pub(super) fn sibling(transport: Transport) -> Transport {
    match transport {
        Transport::BleLegacy => Transport::BleExtended,
        Transport::BleExtended => Transport::BleLegacy,
        Transport::WifiBeacon => Transport::WifiNan,
        Transport::WifiNan => Transport::WifiBeacon,
        // The French and DJI beacons come from a Wi-Fi chip that may send the
        // F3411 beacon too, from the same address.
        Transport::WifiFrench | Transport::WifiDji => Transport::WifiBeacon,
    }
}
