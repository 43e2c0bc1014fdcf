//! Remote ID transports: how the ASTM F3411 / Open Drone ID payload is framed
//! on Bluetooth LE and Wi-Fi, and how capture files wrap those frames.
//!
//! This module deals in frames and byte slices only. It finds the **message
//! counter** and the **payload** (one 25-byte message, or a message pack) and
//! hands them on; decoding the 25-byte messages is the codec's job.
//!
//! The framing implemented here is written down in `design/TRANSPORTS.md`
//! (shared design folder). In short:
//!
//! | transport | where the payload sits | payload |
//! |---|---|---|
//! | BLE 4 legacy (ADV_NONCONN_IND 2, ADV_SCAN_IND 6, ADV_IND 0) | AD 0x16 Service Data, UUID 0xFFFA, app code 0x0D, counter | one 25-byte message |
//! | BLE 5 extended (AUX_ADV_IND, PDU type 7; 1M, 2M or Coded PHY) | same AD, inside AdvData after the extended header | message pack `F? 19 n` + n×25 |
//! | Wi-Fi beacon | vendor IE `DD len FA 0B BC 0D counter` (or OUI 90:3A:E6) | message pack |
//! | Wi-Fi NAN SDF | Service Descriptor Attribute, service ID `88 69 19 9D 92 09`, service info = counter + pack | message pack |
//!
//! A NAN synchronisation beacon (a beacon carrying the Wi-Fi Alliance NAN IE
//! `50:6F:9A` type 0x13) is reported as [`wifi::WifiFrame::NanSyncBeacon`],
//! never as Remote ID.
//!
//! Every payload that is a pack is trimmed to its real length
//! `3 + 25 × n` (n = byte 2 of the pack header), so zero padding that some
//! transmitters append (the BLE long-range capture always sends 9 slots) is
//! not handed on.
//!
//! # Files
//!
//! | file | what it parses | pcap link type |
//! |---|---|---|
//! | [`ble`] (a folder: packet, legacy, extended, CRC) | BLE link-layer packet from the Access Address; CRC-24; builders | — |
//! | [`wifi`] | 802.11 beacon / NAN SDF / NAN sync beacon; builders | 105 (plain 802.11) |
//! | [`radiotap`] | the radiotap header in front of an 802.11 frame | 127 |
//! | [`sniffer`] | BLE pseudo-headers: nRF Sniffer, LE_LL_WITH_PHDR, LE_LL | 272, 256, 251 |
//! | [`host`] | what a host stack hands a program: BLE advertising / service data, an 802.11 vendor element | — |
//! | [`hci`] | HCI LE (Extended) Advertising Report events, as a host logs them | 201 (H4 with direction), 254 (Linux monitor) |
//!
//! # No-panic contract
//!
//! Every parser in this module accepts arbitrary bytes. Each length is checked
//! before it is used and no slice is indexed directly (outside tests the
//! `clippy::indexing_slicing` lint denies it), so a parser returns `Ok` or
//! [`TransportError`] and never panics. Property tests in every file feed
//! random bytes and mutated valid frames through every parser.
//!
//! # Outcomes
//!
//! Each `parse…` function returns `Result<Option<RemoteIdFrame>, TransportError>`
//! (or a richer enum for Wi-Fi):
//! * `Ok(Some(frame))`: a Remote ID frame;
//! * `Ok(None)`: a well-formed frame that carries no Remote ID (another
//!   service UUID, another vendor IE, another frame type);
//! * `Err(_)`: the bytes are truncated, or a length field lies.

#![cfg_attr(not(test), deny(clippy::indexing_slicing, clippy::unwrap_used, clippy::expect_used, clippy::panic))]

pub mod ble;
pub mod hci;
pub mod host;
pub mod radiotap;
pub mod sizes;
pub mod sniffer;
pub mod wifi;

/// Size of one Open Drone ID message (F3411-22a 5.4.5: "each message is 25 bytes").
pub const MESSAGE_SIZE: usize = 25;
/// Size of the message pack header: message type/version, message size, count.
pub const MESSAGE_PACK_HEADER_SIZE: usize = 3;
/// A message pack holds at most 9 messages (F3411-22a Table 9, "No. of messages in pack: 1–9";
/// opendroneid.h `ODID_PACK_MAX_MESSAGES 9`).
pub const MAX_PACK_MESSAGES: usize = 9;
/// The largest message pack: 3 + 9 × 25 = 228 bytes.
pub const MAX_MESSAGE_PACK_SIZE: usize = MESSAGE_PACK_HEADER_SIZE + MAX_PACK_MESSAGES * MESSAGE_SIZE;
/// Message type of a message pack (high nibble of byte 0): 0xF.
pub const MESSAGE_PACK_TYPE: u8 = 0xF;
/// The "message size" byte of a pack header: every message is 25 = 0x19 bytes.
pub const MESSAGE_PACK_MESSAGE_SIZE_BYTE: u8 = 0x19;

/// The radio link a Remote ID frame arrived on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Transport {
    /// BLE 4 legacy advertising: one 25-byte message per advertisement.
    BleLegacy,
    /// BLE 5 extended advertising (AUX_ADV_IND): a message pack.
    BleExtended,
    /// Wi-Fi beacon with the ASD-STAN vendor-specific IE: a message pack.
    WifiBeacon,
    /// Wi-Fi Neighbor Awareness Networking Service Discovery Frame: a message pack.
    WifiNan,
    /// Wi-Fi beacon with the French electronic-signalling vendor IE (OUI
    /// 6A:5C:35): not F3411. A receiver turns its TLVs into F3411 messages
    /// (`crate::french`) to track it; there is no message counter.
    WifiFrench,
    /// Wi-Fi beacon with DJI's DroneID vendor IE (OUI 26:37:12): not F3411.
    /// A receiver turns its records into F3411 messages (`crate::dji`);
    /// the record's sequence number is not a message counter.
    WifiDji,
}

impl Transport {
    /// The name used in the truth files and on the command line.
    pub const fn as_str(self) -> &'static str {
        match self {
            Transport::BleLegacy => "ble_legacy",
            Transport::BleExtended => "ble_extended",
            Transport::WifiBeacon => "wifi_beacon",
            Transport::WifiNan => "wifi_nan",
            Transport::WifiFrench => "wifi_french",
            Transport::WifiDji => "wifi_dji",
        }
    }

    /// True when the payload is a message pack rather than one message.
    pub const fn carries_pack(self) -> bool {
        !matches!(self, Transport::BleLegacy)
    }

    /// True when the frame carries an F3411 message counter (every
    /// transport but the French and DJI beacons, which have none).
    pub const fn has_counter(self) -> bool {
        !matches!(self, Transport::WifiFrench | Transport::WifiDji)
    }
}

impl core::fmt::Display for Transport {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// The BLE physical layer a packet was sent on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum BlePhy {
    /// LE 1M (uncoded, 1 Msym/s). Legacy advertising always uses it.
    Le1M,
    /// LE 2M (uncoded, 2 Msym/s).
    Le2M,
    /// LE Coded (long range, S=2 or S=8). The packet carries a Coding Indicator
    /// byte between the Access Address and the PDU.
    Coded,
}

impl BlePhy {
    /// True for LE Coded, where a CI byte precedes the PDU header.
    pub const fn is_coded(self) -> bool {
        matches!(self, BlePhy::Coded)
    }
}

/// One Remote ID frame found on a transport: who sent it, the message counter
/// and the payload bytes (borrowed from the input).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RemoteIdFrame<'a> {
    /// The transport the frame was found on.
    pub transport: Transport,
    /// The transmitter address in display order (`aa:bb:cc:dd:ee:ff` as
    /// Wireshark shows it): for BLE the AdvA reversed from air order (all zero
    /// when an extended advertisement omits AdvA), for Wi-Fi the SA.
    pub address: [u8; 6],
    /// The message counter byte that precedes the payload
    /// (`ODID_msg_counter_t` for BLE, `send_counter` for Wi-Fi).
    pub counter: u8,
    /// BLE legacy: exactly one 25-byte message. Every other transport: the
    /// message pack trimmed to `3 + 25 × n` bytes.
    pub payload: &'a [u8],
    /// The BLE PHY, when known (None for Wi-Fi).
    pub phy: Option<BlePhy>,
    /// Whether the frame check (BLE CRC-24, 802.11 FCS) passed, when the frame
    /// came with one; None when no check value was present.
    pub crc_ok: Option<bool>,
}

/// Everything that can be wrong with a transport frame, or with a request to
/// build one.
#[non_exhaustive]
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum TransportError {
    /// The input ended before a field that must be there.
    #[error("truncated {what}: needs {needed} bytes, {have} available")]
    Truncated {
        /// The field or structure that did not fit.
        what: &'static str,
        /// Bytes it needs (counted from where it starts).
        needed: usize,
        /// Bytes there are.
        have: usize,
    },
    /// A length field claims more than its container holds or the spec allows.
    #[error("bad {field}: {value} exceeds the maximum {max}")]
    BadLength {
        /// The length field.
        field: &'static str,
        /// The value it holds (or the length asked for, when building).
        value: usize,
        /// The largest value possible here.
        max: usize,
    },
    /// The message pack header is not `F? 19 n` with n ≤ 9.
    #[error("bad message pack header: {field} is {value:#04x}")]
    BadPackHeader {
        /// "message type", "message size" or "message count".
        field: &'static str,
        /// The byte found.
        value: u8,
    },
    /// A header version this module does not know.
    #[error("unsupported {what} version {version}")]
    UnsupportedVersion {
        /// Which header.
        what: &'static str,
        /// The version found.
        version: u8,
    },
    /// A field holds a value this module cannot interpret (a reserved PHY,
    /// a packet that is not an LE packet, an unknown link type, …).
    #[error("unsupported {field} value {value}")]
    UnsupportedValue {
        /// The field.
        field: &'static str,
        /// The value found.
        value: u32,
    },
    /// The output buffer given to a builder is too small.
    #[error("output buffer too small: needs {needed} bytes, has {have}")]
    BufferTooSmall {
        /// Bytes the frame needs.
        needed: usize,
        /// Bytes the buffer has.
        have: usize,
    },
}

/// Checks a message pack header and returns the pack trimmed to `3 + 25 × n`.
///
/// `area` is everything from the pack header to the end of the enclosing
/// structure (AD structure, IE, service info); trailing zero padding is cut off.
pub fn trim_message_pack(area: &[u8]) -> Result<&[u8], TransportError> {
    let header = area.get(..MESSAGE_PACK_HEADER_SIZE).ok_or(TransportError::Truncated {
        what: "message pack header",
        needed: MESSAGE_PACK_HEADER_SIZE,
        have: area.len(),
    })?;
    let (type_version, message_size, count) = match *header {
        [a, b, c] => (a, b, c),
        _ => {
            return Err(TransportError::Truncated {
                what: "message pack header",
                needed: MESSAGE_PACK_HEADER_SIZE,
                have: area.len(),
            });
        }
    };
    // F3411-22a Table 9 (Message Pack): byte 0 bits 7..4 = message type 0xF.
    if type_version >> 4 != MESSAGE_PACK_TYPE {
        return Err(TransportError::BadPackHeader { field: "message type", value: type_version });
    }
    // Table 9: byte 1 "Single Message Size" = 0x19 (25).
    if message_size != MESSAGE_PACK_MESSAGE_SIZE_BYTE {
        return Err(TransportError::BadPackHeader { field: "message size", value: message_size });
    }
    // Table 9: byte 2 "No. of messages in pack", at most 9 (ODID_PACK_MAX_MESSAGES).
    if usize::from(count) > MAX_PACK_MESSAGES {
        return Err(TransportError::BadPackHeader { field: "message count", value: count });
    }
    let needed = MESSAGE_PACK_HEADER_SIZE + usize::from(count) * MESSAGE_SIZE;
    area.get(..needed).ok_or(TransportError::Truncated { what: "message pack messages", needed, have: area.len() })
}

/// Checks that a pack handed to a builder is exactly one valid message pack.
pub(crate) fn check_pack_for_build(pack: &[u8]) -> Result<(), TransportError> {
    let trimmed = trim_message_pack(pack)?;
    if trimmed.len() != pack.len() {
        return Err(TransportError::BadLength {
            field: "message pack length (3 + 25 × n)",
            value: pack.len(),
            max: trimmed.len(),
        });
    }
    Ok(())
}

// The reflected CRCs (BLE CRC-24, 802.11 FCS) in two forms. With the
// `fast-crc` feature (which `std` turns on): slicing-by-16, sixteen bytes per
// round from 16 KiB of tables per polynomial, for receivers that check every
// frame. Without it (firmware): four bits per step from a 16-entry table
// (64 bytes), so a microcontroller image does not carry 16 KiB of constants
// for frames under 255 bytes. Both are the same linear map; tests hold them
// equal to each other and to the bit-serial definitions.

/// The table set [`reflected_crc`] uses.
#[cfg(feature = "fast-crc")]
pub(crate) type CrcTables = SlicingTables;
/// The table set [`reflected_crc`] uses.
#[cfg(not(feature = "fast-crc"))]
pub(crate) type CrcTables = NibbleTable;

/// The tables of a reflected CRC with `reversed_polynomial`, for [`reflected_crc`].
pub(crate) const fn crc_tables(reversed_polynomial: u32) -> CrcTables {
    #[cfg(feature = "fast-crc")]
    let tables = slicing_tables(reversed_polynomial);
    #[cfg(not(feature = "fast-crc"))]
    let tables = nibble_table(reversed_polynomial);
    tables
}

/// Runs a reflected CRC register (shifting right, bit-reversed polynomial)
/// over `bytes` with the tables of [`crc_tables`].
#[inline]
pub(crate) fn reflected_crc(tables: &CrcTables, register: u32, bytes: &[u8]) -> u32 {
    #[cfg(feature = "fast-crc")]
    let register = reflected_crc_sliced(tables, register, bytes);
    #[cfg(not(feature = "fast-crc"))]
    let register = reflected_crc_nibbles(tables, register, bytes);
    register
}

/// The register after four zero bits, for each value of its low four bits.
pub(crate) type NibbleTable = [u32; 16];

/// `table[i]`: the register `i` shifted right four times through the
/// feedback (`reversed_polynomial` XORed in when the bit shifted out is 1).
// Indexing in a const fn: an index out of bounds stops the build, it cannot panic at run time.
#[allow(clippy::indexing_slicing)]
#[cfg_attr(feature = "fast-crc", allow(dead_code))]
pub(crate) const fn nibble_table(reversed_polynomial: u32) -> NibbleTable {
    let mut table = [0u32; 16];
    let mut i = 0;
    while i < 16 {
        let mut register = i as u32;
        let mut bit = 0;
        while bit < 4 {
            register = if register & 1 != 0 { (register >> 1) ^ reversed_polynomial } else { register >> 1 };
            bit += 1;
        }
        table[i] = register;
        i += 1;
    }
    table
}

/// A reflected CRC four bits at a time: each byte enters the low bits of
/// the register, then two table steps shift it out. The index is masked to
/// four bits, so the lookup cannot fail.
#[cfg_attr(feature = "fast-crc", allow(dead_code))]
pub(crate) fn reflected_crc_nibbles(table: &NibbleTable, mut register: u32, bytes: &[u8]) -> u32 {
    let step = |register: u32| (register >> 4) ^ table.get((register & 0xF) as usize).copied().unwrap_or(0);
    for &byte in bytes {
        register = step(step(register ^ u32::from(byte)));
    }
    register
}

/// Bytes a reflected CRC takes per round with [`slicing_tables`].
#[cfg(any(feature = "fast-crc", test))]
pub(crate) const SLICES: usize = 16;

/// The tables of [`slicing_tables`]: one per byte position of a round.
#[cfg(any(feature = "fast-crc", test))]
pub(crate) type SlicingTables = [[u32; 256]; SLICES];

/// Tables for a reflected CRC of width ≤ 32 computed sixteen bytes at a time
/// ("slicing-by-16"): `table[0]` is the usual byte table (eight bit steps of
/// the register, which shifts right with the bit-reversed polynomial) and
/// `table[k][i]` is `table[k - 1][i]` followed by one more zero byte. The
/// update is linear, so sixteen bytes are sixteen lookups XORed together. The
/// BLE CRC-24 and the 802.11 FCS use it; each table set is 16 KiB of constants.
// Indexing in a const fn: an index out of bounds stops the build, it cannot panic at run time.
#[cfg(any(feature = "fast-crc", test))]
#[allow(clippy::indexing_slicing)]
pub(crate) const fn slicing_tables(reversed_polynomial: u32) -> SlicingTables {
    let mut tables = [[0u32; 256]; SLICES];
    let mut i = 0;
    while i < 256 {
        let mut register = i as u32;
        let mut bit = 0;
        while bit < 8 {
            register = if register & 1 != 0 { (register >> 1) ^ reversed_polynomial } else { register >> 1 };
            bit += 1;
        }
        tables[0][i] = register;
        i += 1;
    }
    let mut k = 1;
    while k < SLICES {
        let mut i = 0;
        while i < 256 {
            let previous = tables[k - 1][i];
            tables[k][i] = (previous >> 8) ^ tables[0][(previous & 0xFF) as usize];
            i += 1;
        }
        k += 1;
    }
    tables
}

/// Runs a reflected CRC register over `bytes` with [`slicing_tables`]:
/// sixteen bytes per round, then one round of eight and one of four for
/// what is left, then byte by byte (at most three).
#[cfg(any(feature = "fast-crc", test))]
#[inline]
pub(crate) fn reflected_crc_sliced(tables: &SlicingTables, mut register: u32, bytes: &[u8]) -> u32 {
    let look =
        |table: usize, index: u32| tables.get(table).and_then(|t| t.get((index & 0xFF) as usize)).copied().unwrap_or(0);
    // The register XORed into the first four bytes of a round; after it,
    // byte j of a round of n bytes goes through table n - 1 - j.
    let first_four = |register: u32, a: u8, b: u8, c: u8, d: u8, last: usize| {
        let one = register ^ u32::from_le_bytes([a, b, c, d]);
        look(last, one) ^ look(last - 1, one >> 8) ^ look(last - 2, one >> 16) ^ look(last - 3, one >> 24)
    };
    let mut chunks = bytes.chunks_exact(SLICES);
    for chunk in &mut chunks {
        if let [a, b, c, d, e, f, g, h, i, j, k, l, m, n, o, p] = *chunk {
            register = first_four(register, a, b, c, d, 15)
                ^ look(11, e.into())
                ^ look(10, f.into())
                ^ look(9, g.into())
                ^ look(8, h.into())
                ^ look(7, i.into())
                ^ look(6, j.into())
                ^ look(5, k.into())
                ^ look(4, l.into())
                ^ look(3, m.into())
                ^ look(2, n.into())
                ^ look(1, o.into())
                ^ look(0, p.into());
        }
    }
    let mut rest = chunks.remainder();
    if let [a, b, c, d, e, f, g, h, tail @ ..] = rest {
        register = first_four(register, *a, *b, *c, *d, 7)
            ^ look(3, (*e).into())
            ^ look(2, (*f).into())
            ^ look(1, (*g).into())
            ^ look(0, (*h).into());
        rest = tail;
    }
    if let [a, b, c, d, tail @ ..] = rest {
        register = first_four(register, *a, *b, *c, *d, 3);
        rest = tail;
    }
    for &byte in rest {
        register = (register >> 8) ^ look(0, register ^ u32::from(byte));
    }
    register
}

/// A bounds-checked reader over a byte slice. Every accessor returns
/// [`TransportError::Truncated`] instead of panicking.
#[derive(Debug, Clone)]
pub(crate) struct Reader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    pub(crate) const fn new(bytes: &'a [u8]) -> Self {
        Reader { bytes, pos: 0 }
    }

    /// Bytes not read yet.
    pub(crate) fn rest(&self) -> &'a [u8] {
        self.bytes.get(self.pos..).unwrap_or(&[])
    }

    pub(crate) fn remaining(&self) -> usize {
        self.rest().len()
    }

    pub(crate) fn is_empty(&self) -> bool {
        self.remaining() == 0
    }

    /// Reads `n` bytes.
    pub(crate) fn take(&mut self, n: usize, what: &'static str) -> Result<&'a [u8], TransportError> {
        let rest = self.rest();
        let taken = rest.get(..n).ok_or(TransportError::Truncated { what, needed: n, have: rest.len() })?;
        self.pos += n;
        Ok(taken)
    }

    pub(crate) fn u8(&mut self, what: &'static str) -> Result<u8, TransportError> {
        let [b] = self.array::<1>(what)?;
        Ok(b)
    }

    pub(crate) fn u16_le(&mut self, what: &'static str) -> Result<u16, TransportError> {
        Ok(u16::from_le_bytes(self.array::<2>(what)?))
    }

    pub(crate) fn u32_le(&mut self, what: &'static str) -> Result<u32, TransportError> {
        Ok(u32::from_le_bytes(self.array::<4>(what)?))
    }

    pub(crate) fn u64_le(&mut self, what: &'static str) -> Result<u64, TransportError> {
        Ok(u64::from_le_bytes(self.array::<8>(what)?))
    }

    pub(crate) fn array<const N: usize>(&mut self, what: &'static str) -> Result<[u8; N], TransportError> {
        let bytes = self.take(N, what)?;
        let mut out = [0u8; N];
        out.copy_from_slice(bytes);
        Ok(out)
    }
}

/// A bounds-checked writer into a caller's buffer, for the builders. The
/// builders check the whole length first and report
/// [`TransportError::BufferTooSmall`]; the writer checks again on every write.
#[derive(Debug)]
pub(crate) struct Writer<'a> {
    out: &'a mut [u8],
    pos: usize,
}

impl<'a> Writer<'a> {
    /// Starts writing, after checking that `needed` bytes fit.
    pub(crate) fn new(out: &'a mut [u8], needed: usize) -> Result<Self, TransportError> {
        if out.len() < needed {
            return Err(TransportError::BufferTooSmall { needed, have: out.len() });
        }
        Ok(Writer { out, pos: 0 })
    }

    pub(crate) fn put(&mut self, bytes: &[u8]) -> Result<(), TransportError> {
        let have = self.out.len();
        let end = self.pos + bytes.len();
        let dst = self.out.get_mut(self.pos..end).ok_or(TransportError::BufferTooSmall { needed: end, have })?;
        dst.copy_from_slice(bytes);
        self.pos = end;
        Ok(())
    }

    pub(crate) fn u8(&mut self, value: u8) -> Result<(), TransportError> {
        self.put(&[value])
    }

    pub(crate) fn u16_le(&mut self, value: u16) -> Result<(), TransportError> {
        self.put(&value.to_le_bytes())
    }

    /// Bytes written so far.
    pub(crate) const fn len(&self) -> usize {
        self.pos
    }

    /// Everything written so far.
    pub(crate) fn written(&self) -> &[u8] {
        self.out.get(..self.pos).unwrap_or(&[])
    }
}

/// Reverses a 6-byte address: BLE sends the AdvA least significant byte first,
/// people write it most significant byte first.
pub(crate) const fn reverse_address(air: [u8; 6]) -> [u8; 6] {
    let [a, b, c, d, e, f] = air;
    [f, e, d, c, b, a]
}

#[cfg(test)]
mod tests {
    extern crate std;

    use super::*;
    use std::collections::BTreeSet;
    use std::string::{String, ToString};
    use std::vec::Vec;

    /// A reflected CRC one bit at a time, the definition both table forms compute.
    fn reflected_bit_serial(reversed_polynomial: u32, mut register: u32, bytes: &[u8]) -> u32 {
        for &byte in bytes {
            register ^= u32::from(byte);
            for _ in 0..8 {
                register = if register & 1 != 0 { (register >> 1) ^ reversed_polynomial } else { register >> 1 };
            }
        }
        register
    }

    proptest::proptest! {
        /// The firmware form (16-entry table) and the `fast-crc` form
        /// (slicing-by-16) are the bit-serial CRC, for the CRC-24 and the FCS.
        #[test]
        fn crc_table_forms_agree(
            register: u32,
            bytes in proptest::collection::vec(proptest::prelude::any::<u8>(), 0..300),
        ) {
            for polynomial in [0x00DA_6000u32, 0xEDB8_8320] {
                let register = if polynomial == 0x00DA_6000 { register & 0x00FF_FFFF } else { register };
                let serial = reflected_bit_serial(polynomial, register, &bytes);
                let nibbles = reflected_crc_nibbles(&nibble_table(polynomial), register, &bytes);
                let sliced = reflected_crc_sliced(&slicing_tables(polynomial), register, &bytes);
                proptest::prop_assert_eq!(nibbles, serial);
                proptest::prop_assert_eq!(sliced, serial);
            }
        }
    }

    /// The shared sample capture and its truth file: `$RIDX_SHARED/captures`,
    /// else `../shared/captures` beside the repository. Not part of a clone
    /// (a capture file is never copied into the repository).
    fn shared_capture(name: &str) -> std::path::PathBuf {
        let shared = match std::env::var_os("RIDX_SHARED") {
            Some(dir) => std::path::PathBuf::from(dir),
            None => std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared"),
        };
        shared.join("captures").join(name)
    }

    /// A classic pcap file: link type and records (24-byte global header,
    /// 16-byte record headers, little- or big-endian, µs or ns magic).
    fn read_classic_pcap(bytes: &[u8]) -> (u32, Vec<&[u8]>) {
        let magic = u32::from_le_bytes(bytes[0..4].try_into().unwrap());
        let little_endian = match magic {
            0xA1B2_C3D4 | 0xA1B2_3C4D => true,
            0xD4C3_B2A1 | 0x4D3C_B2A1 => false,
            other => panic!("not a classic pcap file (magic {other:#010x})"),
        };
        let word = |at: usize| {
            let raw: [u8; 4] = bytes[at..at + 4].try_into().unwrap();
            if little_endian { u32::from_le_bytes(raw) } else { u32::from_be_bytes(raw) }
        };
        let link_type = word(20);
        let mut records = Vec::new();
        let mut offset = 24;
        while offset + 16 <= bytes.len() {
            let captured = word(offset + 8) as usize;
            let start = offset + 16;
            records.push(&bytes[start..start + captured]);
            offset = start + captured;
        }
        assert_eq!(offset, bytes.len(), "trailing bytes after the last record");
        (link_type, records)
    }

    fn to_hex(bytes: &[u8]) -> String {
        bytes.iter().map(|b| std::format!("{b:02x}")).collect()
    }

    #[test]
    fn transport_names() {
        assert_eq!(Transport::BleLegacy.as_str(), "ble_legacy");
        assert_eq!(Transport::BleExtended.as_str(), "ble_extended");
        assert_eq!(Transport::WifiBeacon.as_str(), "wifi_beacon");
        assert_eq!(Transport::WifiNan.to_string(), "wifi_nan");
        assert!(!Transport::BleLegacy.carries_pack());
    }

    #[test]
    fn pack_trimming() {
        let mut area = [0u8; 228];
        area[..3].copy_from_slice(&[0xF2, 0x19, 2]);
        assert_eq!(trim_message_pack(&area).map(<[u8]>::len), Ok(53));
        area[2] = 0;
        assert_eq!(trim_message_pack(&area).map(<[u8]>::len), Ok(3));
        area[2] = 9;
        assert_eq!(trim_message_pack(&area).map(<[u8]>::len), Ok(228));
        assert_eq!(
            trim_message_pack(&area[..227]),
            Err(TransportError::Truncated { what: "message pack messages", needed: 228, have: 227 })
        );
        area[2] = 10;
        assert_eq!(trim_message_pack(&area), Err(TransportError::BadPackHeader { field: "message count", value: 10 }));
        area[1] = 0x18;
        assert_eq!(trim_message_pack(&area), Err(TransportError::BadPackHeader { field: "message size", value: 0x18 }));
        assert!(matches!(trim_message_pack(&[0xF0]), Err(TransportError::Truncated { .. })));
    }

    #[test]
    fn errors_display_what_was_wrong() {
        let error = TransportError::Truncated { what: "AdvA", needed: 6, have: 2 };
        assert_eq!(error.to_string(), "truncated AdvA: needs 6 bytes, 2 available");
    }

    /// Every pack line of the truth file (`pack_index == null`) comes out of
    /// radiotap::parse + wifi::parse_80211 with that transport, counter and
    /// pack; every other frame of the capture yields no Remote ID.
    #[test]
    #[ignore = "needs the shared sample capture: RIDX_SHARED=<dir holding captures/> cargo test -- --ignored"]
    fn sample_capture_matches_its_truth_file() {
        let (capture, truth) =
            (shared_capture("odid_wifi_sample.pcap"), shared_capture("odid_wifi_sample.truth.jsonl"));
        let read = |path: &std::path::Path| {
            std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e} (set RIDX_SHARED)", path.display()))
        };
        let (capture, truth) = (read(&capture), String::from_utf8(read(&truth)).unwrap());
        let (link_type, records) = read_classic_pcap(&capture);
        assert_eq!(link_type, 127, "radiotap + 802.11");

        let mut expected = std::collections::BTreeMap::new();
        for line in truth.lines().filter(|line| !line.trim().is_empty()) {
            let row: serde_json::Value = serde_json::from_str(line).unwrap();
            if !row["pack_index"].is_null() {
                continue;
            }
            let frame = row["frame"].as_u64().unwrap() as usize;
            let transport = String::from(row["transport"].as_str().unwrap());
            let counter = row["counter"].as_u64().unwrap() as u8;
            let pack = String::from(row["hex"].as_str().unwrap());
            assert!(expected.insert(frame, (transport, counter, pack)).is_none());
        }
        assert!(!expected.is_empty());

        let mut found = BTreeSet::new();
        let mut sync_beacons = 0;
        for (index, record) in records.iter().enumerate() {
            let number = index + 1; // frame numbers count from 1
            let (info, ieee80211) = radiotap::parse(record).unwrap();
            assert!(!info.has_fcs);
            let parsed = wifi::parse_80211(ieee80211).unwrap();
            match (expected.get(&number), parsed) {
                (Some((transport, counter, pack)), wifi::WifiFrame::RemoteId(frame)) => {
                    assert_eq!(frame.transport.as_str(), transport, "frame {number}");
                    assert_eq!(frame.counter, *counter, "frame {number}");
                    assert_eq!(to_hex(frame.payload), *pack, "frame {number}");
                    found.insert(number);
                }
                (Some(_), other) => panic!("frame {number}: expected Remote ID, got {other:?}"),
                (None, wifi::WifiFrame::RemoteId(frame)) => {
                    panic!("frame {number} is not in the truth file but gave {frame:?}")
                }
                (None, wifi::WifiFrame::NanSyncBeacon(_)) => sync_beacons += 1,
                (None, wifi::WifiFrame::Other) => {}
            }
        }
        assert_eq!(found.len(), expected.len(), "every truth frame was found");
        assert!(sync_beacons > 0, "the capture's NAN sync beacons are recognised");
    }
}
