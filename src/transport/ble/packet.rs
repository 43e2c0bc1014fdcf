//! The link-layer packet: Access Address, CI on LE Coded, PDU header, payload, CRC.

use super::{BlePhy, CRC_SIZE, PDU_HEADER_SIZE, Reader, TransportError, header_bits};
use crate::transport::ble::{ADVERTISING_CRC_INIT, crc24};

/// A BLE link-layer packet split into its parts (no meaning given to the payload yet).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LinkLayerPacket<'a> {
    /// The Access Address (little-endian on air).
    pub access_address: u32,
    /// The Coding Indicator byte (LE Coded only).
    pub coding_indicator: Option<u8>,
    /// The PDU: header (2 bytes) + payload. The CRC covers exactly these bytes.
    pub pdu: &'a [u8],
    /// The payload (after the 2-byte PDU header).
    pub payload: &'a [u8],
    /// PDU header byte 0.
    pub header: u8,
    /// The CRC bytes, when the input goes on that far.
    pub crc: Option<[u8; 3]>,
}

impl LinkLayerPacket<'_> {
    /// The 4-bit PDU type.
    pub const fn pdu_type(&self) -> u8 {
        self.header & header_bits::PDU_TYPE_MASK
    }

    /// TxAdd: the advertiser address is random.
    pub const fn tx_address_is_random(&self) -> bool {
        self.header & header_bits::TX_ADD != 0
    }

    /// Whether the CRC matches, computed with the advertising preset; None
    /// when the input stopped before the CRC.
    pub fn advertising_crc_ok(&self) -> Option<bool> {
        self.crc.map(|crc| crc == crc24(ADVERTISING_CRC_INIT, self.pdu))
    }
}

/// Splits a link-layer packet that starts at the Access Address.
///
/// On LE Coded a CI byte precedes the PDU header; `phy` says whether it is
/// there. Bytes after the 3 CRC bytes are ignored.
pub fn parse_packet(ll: &[u8], phy: BlePhy) -> Result<LinkLayerPacket<'_>, TransportError> {
    let mut reader = Reader::new(ll);
    let access_address = reader.u32_le("Access Address")?;
    // Vol 6 Part B 2.2: on LE Coded the CI follows the Access Address.
    let coding_indicator = if phy.is_coded() { Some(reader.u8("Coding Indicator")?) } else { None };
    let pdu_start = reader.clone();
    let header = reader.u8("PDU header")?;
    let length = usize::from(reader.u8("PDU length")?);
    let payload = reader.take(length, "PDU payload")?;
    let pdu = pdu_start.rest().get(..PDU_HEADER_SIZE + length).ok_or(TransportError::Truncated {
        what: "PDU",
        needed: PDU_HEADER_SIZE + length,
        have: pdu_start.remaining(),
    })?;
    let crc = reader.array::<CRC_SIZE>("CRC").ok();
    Ok(LinkLayerPacket { access_address, coding_indicator, pdu, payload, header, crc })
}
