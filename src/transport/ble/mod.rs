//! Bluetooth LE link layer: legacy and extended advertising PDUs carrying
//! Open Drone ID, the CRC-24, and builders for both.
//!
//! What lives where: `packet.rs` splits a packet at the Access Address into
//! its parts; `legacy.rs` and `extended.rs` read and build the two kinds of
//! advertising PDU; `crc.rs` holds the CRC-24. This file keeps the named
//! sizes and constants they share, the walk over AD structures and
//! [`parse_link_layer`], the entry point; the unit tests are in `tests.rs`.
//!
//! All offsets count from the start of the Access Address (AA), the first
//! byte a sniffer hands over after its pseudo-header (the preamble is never
//! included). Multi-byte fields are little-endian; addresses are sent least
//! significant byte first and are returned here in display order.
//!
//! # Packet (Core 5.4 Vol 6 Part B 2.1, 2.2)
//!
//! | bytes | field | note |
//! |---|---|---|
//! | 4 | Access Address | 0x8E89BED6 (`D6 BE 89 8E`) on advertising channels |
//! | 1 | CI | **LE Coded only**: Coding Indicator (0 = S=8, 1 = S=2). The caller says the PHY; it is never guessed |
//! | 1 | PDU header byte 0 | bits 3..0 PDU type, bit 5 ChSel, bit 6 TxAdd, bit 7 RxAdd |
//! | 1 | PDU length | payload bytes that follow (legacy ≤ 37, extended ≤ 255) |
//! | n | payload | |
//! | 3 | CRC | over PDU header + payload (not AA, not CI); optional in the input |
//!
//! # Legacy ADV_IND (0) / ADV_NONCONN_IND (2) / ADV_SCAN_IND (6) payload (Vol 6 Part B 2.3.1)
//!
//! | bytes | field |
//! |---|---|
//! | 6 | AdvA |
//! | 0–31 | AdvData: AD structures `len type data…` |
//!
//! # AUX_ADV_IND (7) payload: Common Extended Advertising Payload Format (Vol 6 Part B 2.3.4)
//!
//! | bytes | field |
//! |---|---|
//! | 1 | bits 5..0 Extended Header Length, bits 7..6 AdvMode |
//! | 1 | Extended Header Flags (present when the length is ≥ 1) |
//! | 6 | AdvA (flag 0x01) |
//! | 6 | TargetA (flag 0x02) |
//! | 1 | CTEInfo (flag 0x04) |
//! | 2 | ADI (flag 0x08) |
//! | 3 | AuxPtr (flag 0x10) |
//! | 18 | SyncInfo (flag 0x20) |
//! | 1 | TxPower (flag 0x40); flag 0x80 is RFU |
//! | rest of the extended header | ACAD |
//! | rest of the payload | AdvData |
//!
//! # The Open Drone ID AD structure (ASTM F3411-22a 5.4.6.2, TRANSPORTS.md)
//!
//! | bytes | field |
//! |---|---|
//! | 1 | AD length (30 in legacy frames) |
//! | 1 | AD type 0x16, Service Data – 16-bit UUID |
//! | 2 | UUID `FA FF` = 0xFFFA (ASTM Remote ID) |
//! | 1 | application code 0x0D (Open Drone ID) |
//! | 1 | message counter |
//! | 25 or 3 + 25n | legacy: one message; extended: a message pack |
//!
//! The AD structures are walked by their lengths: the ODID structure need
//! not be the first one (extended advertisements often start with Flags).

use super::{
    BlePhy, CrcTables, MESSAGE_SIZE, Reader, RemoteIdFrame, TransportError, Writer, crc_tables, reflected_crc,
};

mod crc;
mod extended;
mod legacy;
mod packet;
#[cfg(test)]
mod tests;

pub use crc::{ADVERTISING_CRC_INIT, CRC_POLYNOMIAL, CRC_SIZE, crc24};
use extended::parse_extended_remote_id;
pub use extended::{ExtendedHeader, ExtendedHeaderFields, build_extended, extended_flag, parse_extended_payload};
pub use legacy::build_legacy;
use legacy::parse_legacy_payload;
pub use packet::{LinkLayerPacket, parse_packet};

/// The Access Address of every advertising-channel packet and of AUX_ADV_IND
/// (Core Vol 6 Part B 2.1.2: "The Access Address for all advertising physical
/// channel PDUs … shall be 0x8E89BED6").
pub const ADVERTISING_ACCESS_ADDRESS: u32 = 0x8E89_BED6;

const ACCESS_ADDRESS_SIZE: usize = 4;
const PDU_HEADER_SIZE: usize = 2;
const ADDRESS_SIZE: usize = 6;

/// Advertising PDU types (Vol 6 Part B 2.3, Table 2.3).
pub mod pdu_type {
    /// Connectable scannable undirected.
    pub const ADV_IND: u8 = 0x0;
    /// Non-connectable non-scannable undirected: what Remote ID beacons send.
    pub const ADV_NONCONN_IND: u8 = 0x2;
    /// Scannable undirected (the dissector accepts it too).
    pub const ADV_SCAN_IND: u8 = 0x6;
    /// ADV_EXT_IND on primary channels; AUX_ADV_IND / AUX_CHAIN_IND /
    /// AUX_SCAN_RSP / AUX_SYNC_IND on secondary channels.
    pub const AUX_ADV_IND: u8 = 0x7;
}

/// PDU header byte 0 bits (Vol 6 Part B 2.3, Figure 2.5).
mod header_bits {
    pub const PDU_TYPE_MASK: u8 = 0x0F;
    pub const TX_ADD: u8 = 0x40;
}

/// AD type "Service Data – 16-bit UUID" (Assigned Numbers 2.3).
pub const AD_TYPE_SERVICE_DATA_16: u8 = 0x16;
/// The ASTM Remote ID 16-bit service UUID 0xFFFA, as sent (`FA FF`).
pub const REMOTE_ID_UUID: u16 = 0xFFFA;
/// Application code of Open Drone ID inside the 0xFFFA service data.
pub const OPEN_DRONE_ID_APP_CODE: u8 = 0x0D;
/// AD type + UUID + app code + counter: the bytes before the payload in the AD data.
const ODID_SERVICE_DATA_PREFIX: usize = 1 + 2 + 1 + 1;
/// The AD length of a legacy ODID structure: 5 + 25 = 30 (TRANSPORTS.md, offset 12).
const LEGACY_ODID_AD_LENGTH: usize = ODID_SERVICE_DATA_PREFIX + MESSAGE_SIZE;

/// 0xFFFA sent little-endian: `FA` first (TRANSPORTS.md, BLE legacy offsets 14–15).
const UUID_LOW: u8 = REMOTE_ID_UUID.to_le_bytes()[0];
const UUID_HIGH: u8 = REMOTE_ID_UUID.to_le_bytes()[1];

/// Walks AD structures by their lengths and returns the bytes after the
/// Open Drone ID application code (counter + payload), if any structure is
/// the 0xFFFA / 0x0D service data.
pub fn find_open_drone_id_service_data(adv_data: &[u8]) -> Result<Option<&[u8]>, TransportError> {
    let mut reader = Reader::new(adv_data);
    while !reader.is_empty() {
        let length = usize::from(reader.u8("AD structure length")?);
        // Core Vol 3 Part C 11: "If the Length field is set to zero, then the
        // Data field has zero octets" and only padding (the non-significant
        // part) follows.
        if length == 0 {
            break;
        }
        if length > reader.remaining() {
            return Err(TransportError::BadLength {
                field: "AD structure length",
                value: length,
                max: reader.remaining(),
            });
        }
        let structure = reader.take(length, "AD structure")?;
        if let [AD_TYPE_SERVICE_DATA_16, UUID_LOW, UUID_HIGH, OPEN_DRONE_ID_APP_CODE, counter_and_payload @ ..] =
            structure
        {
            return Ok(Some(counter_and_payload));
        }
    }
    Ok(None)
}

/// Parses a BLE link-layer packet starting at the Access Address and returns
/// the Remote ID frame it carries.
///
/// * ADV_IND / ADV_NONCONN_IND / ADV_SCAN_IND: counter + one 25-byte message.
/// * PDU type 7 (AUX_ADV_IND): the extended header is skipped by its flags
///   (ACAD included), then counter + message pack from AdvData.
///
/// `phy` decides whether a CI byte follows the Access Address (LE Coded);
/// it is taken from the sniffer, never guessed. Packets on another Access
/// Address (data channels, periodic advertising) and other PDU types give
/// `Ok(None)`. When the three CRC bytes are present, [`RemoteIdFrame::crc_ok`]
/// tells whether they match; a bad CRC is reported, not rejected.
///
/// ```
/// use ridx::transport::{BlePhy, Transport, ble};
/// use ridx::{Location, Message};
///
/// let message = Message::from(Location::default()).encode();
/// let mut air = [0u8; 64];
/// let n = ble::build_legacy([0xC0, 1, 2, 3, 4, 5], 7, &message, &mut air)?;
/// let frame = ble::parse_link_layer(&air[..n], BlePhy::Le1M)?.expect("a Remote ID frame");
/// assert_eq!((frame.transport, frame.address, frame.counter), (Transport::BleLegacy, [0xC0, 1, 2, 3, 4, 5], 7));
/// assert_eq!((frame.payload, frame.crc_ok), (&message[..], Some(true)));
/// air[n - 1] ^= 1; // a bit error in the CRC is reported, not refused
/// assert_eq!(ble::parse_link_layer(&air[..n], BlePhy::Le1M)?.map(|f| f.crc_ok), Some(Some(false)));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn parse_link_layer(ll: &[u8], phy: BlePhy) -> Result<Option<RemoteIdFrame<'_>>, TransportError> {
    let packet = parse_packet(ll, phy)?;
    if packet.access_address != ADVERTISING_ACCESS_ADDRESS {
        return Ok(None);
    }
    let crc_ok = packet.advertising_crc_ok();
    match packet.pdu_type() {
        pdu_type::ADV_IND | pdu_type::ADV_NONCONN_IND | pdu_type::ADV_SCAN_IND => {
            parse_legacy_payload(packet.payload, phy, crc_ok)
        }
        pdu_type::AUX_ADV_IND => parse_extended_remote_id(packet.payload, phy, crc_ok),
        _ => Ok(None),
    }
}

/// Appends the CRC of everything written from `pdu_start` on.
fn append_crc(writer: &mut Writer<'_>, pdu_start: usize) -> Result<(), TransportError> {
    let pdu = writer.written().get(pdu_start..).unwrap_or(&[]);
    let crc = crc24(ADVERTISING_CRC_INIT, pdu);
    writer.put(&crc)
}

/// A length as the one byte that carries it.
fn u8_len(value: usize, field: &'static str) -> Result<u8, TransportError> {
    u8::try_from(value).map_err(|_| TransportError::BadLength { field, value, max: usize::from(u8::MAX) })
}
