//! Bluetooth LE link layer: legacy and extended advertising PDUs carrying
//! Open Drone ID, the CRC-24, and builders for both.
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
    BlePhy, MESSAGE_SIZE, Reader, RemoteIdFrame, Transport, TransportError, Writer, check_pack_for_build,
    reverse_address, trim_message_pack,
};

/// The Access Address of every advertising-channel packet and of AUX_ADV_IND
/// (Core Vol 6 Part B 2.1.2: "The Access Address for all advertising physical
/// channel PDUs … shall be 0x8E89BED6").
pub const ADVERTISING_ACCESS_ADDRESS: u32 = 0x8E89_BED6;
/// The CRC preset for advertising physical channel PDUs (Vol 6 Part B 3.1.1:
/// "the shift register shall be preset with 0x555555").
pub const ADVERTISING_CRC_INIT: u32 = 0x55_5555;
/// CRC polynomial x^24 + x^10 + x^9 + x^6 + x^4 + x^3 + x + 1 (Vol 6 Part B
/// 3.1.1), without the x^24 term.
pub const CRC_POLYNOMIAL: u32 = 0x00_065B;
/// Bytes of CRC after the PDU.
pub const CRC_SIZE: usize = 3;

const ACCESS_ADDRESS_SIZE: usize = 4;
const PDU_HEADER_SIZE: usize = 2;
const ADDRESS_SIZE: usize = 6;
/// Legacy advertising payload: "The Length field … shall be 6 to 37" (Vol 6 Part B 2.3).
const LEGACY_MAX_PAYLOAD: usize = 37;
/// Extended Header Length is 6 bits (Vol 6 Part B 2.3.4: "0 to 63 octets").
const EXTENDED_HEADER_MAX_LEN: usize = 63;
/// The PDU length byte: extended payloads are up to 255 octets (Vol 6 Part B 2.3).
const EXTENDED_MAX_PAYLOAD: usize = 255;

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

/// Extended Header Flags bits (Vol 6 Part B 2.3.4.1, Figure 2.11).
pub mod extended_flag {
    /// AdvA present (6 bytes).
    pub const ADV_A: u8 = 0x01;
    /// TargetA present (6 bytes).
    pub const TARGET_A: u8 = 0x02;
    /// CTEInfo present (1 byte).
    pub const CTE_INFO: u8 = 0x04;
    /// ADI present (2 bytes).
    pub const ADI: u8 = 0x08;
    /// AuxPtr present (3 bytes).
    pub const AUX_PTR: u8 = 0x10;
    /// SyncInfo present (18 bytes).
    pub const SYNC_INFO: u8 = 0x20;
    /// TxPower present (1 byte).
    pub const TX_POWER: u8 = 0x40;
}

const TARGET_ADDRESS_SIZE: usize = 6;
const CTE_INFO_SIZE: usize = 1;
const ADI_SIZE: usize = 2;
const AUX_PTR_SIZE: usize = 3;
const SYNC_INFO_SIZE: usize = 18;
const TX_POWER_SIZE: usize = 1;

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

/// Computes the BLE CRC-24 of `pdu` (PDU header + payload) and returns the
/// three CRC bytes as they appear in the packet, right after the PDU.
///
/// Core Vol 6 Part B 3.1.1: a 24-bit LFSR with polynomial 0x00065B, preset
/// with `init` ("position 0 shall be set as the least significant bit of
/// the initialization value"); the PDU enters least significant bit of each
/// byte first; the CRC "shall be transmitted most significant bit first",
/// i.e. from position 23 down to 0. Bytes in a packet are sent LSB first, so
/// the returned byte 0 holds positions 23..16 bit-reversed.
pub fn crc24(init: u32, pdu: &[u8]) -> [u8; 3] {
    // The LFSR above, several bits at a time: keep the register bit-reversed
    // (position 0 in bit 23), so each input bit meets the feedback in bit 0
    // and the register shifts right with the reversed polynomial
    // (`super::crc_tables`: sixteen bytes per round with `fast-crc`, four
    // bits per step on firmware). The reversed register
    // is then already in transmission order. Tests check it against the
    // bit-serial LFSR and a second reflected implementation.
    let register = super::reflected_crc(&CRC24_TABLES, reverse24(init), pdu);
    let [first, second, third, _] = register.to_le_bytes();
    [first, second, third]
}

/// The low 24 bits of `value`, bit-reversed.
const fn reverse24(value: u32) -> u32 {
    (value & 0x00FF_FFFF).reverse_bits() >> 8
}

/// Tables of the reversed CRC-24 register.
static CRC24_TABLES: super::CrcTables = super::crc_tables(reverse24(CRC_POLYNOMIAL));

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

/// The parsed extended header of an AUX_ADV_IND (or any PDU that uses the
/// Common Extended Advertising Payload Format).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct ExtendedHeader<'a> {
    /// AdvMode (0 = non-connectable non-scannable, 1 connectable, 2 scannable).
    pub adv_mode: u8,
    /// The Extended Header Flags byte (0 when the extended header is empty).
    pub flags: u8,
    /// AdvA in display order.
    pub adv_address: Option<[u8; 6]>,
    /// TargetA in display order.
    pub target_address: Option<[u8; 6]>,
    /// CTEInfo byte.
    pub cte_info: Option<u8>,
    /// ADI (DID in bits 11..0, SID in bits 15..12).
    pub adi: Option<u16>,
    /// AuxPtr, 3 bytes as sent.
    pub aux_ptr: Option<[u8; 3]>,
    /// SyncInfo, 18 bytes as sent.
    pub sync_info: Option<[u8; 18]>,
    /// TxPower in dBm.
    pub tx_power: Option<i8>,
    /// Additional Controller Advertising Data: what is left of the extended header.
    pub acad: &'a [u8],
}

/// Parses the Common Extended Advertising Payload Format and returns the
/// extended header and the AdvData that follows it.
pub fn parse_extended_payload(payload: &[u8]) -> Result<(ExtendedHeader<'_>, &[u8]), TransportError> {
    let mut reader = Reader::new(payload);
    let length_and_mode = reader.u8("extended header length / AdvMode")?;
    // Vol 6 Part B 2.3.4: Extended Header Length is bits 5..0, AdvMode bits 7..6.
    let extended_length = usize::from(length_and_mode & 0x3F);
    let adv_mode = length_and_mode >> 6;
    if extended_length > reader.remaining() {
        return Err(TransportError::BadLength {
            field: "extended header length",
            value: extended_length,
            max: reader.remaining(),
        });
    }
    let extended = reader.take(extended_length, "extended header")?;
    let adv_data = reader.rest();

    let mut header = ExtendedHeader { adv_mode, ..ExtendedHeader::default() };
    let mut fields = Reader::new(extended);
    // Vol 6 Part B 2.3.4.1: the flags byte is present only when the length is not 0.
    if fields.is_empty() {
        return Ok((header, adv_data));
    }
    let flags = fields.u8("extended header flags")?;
    header.flags = flags;
    // Vol 6 Part B 2.3.4: the fields follow the flags in this order, each
    // present only when its flag is set.
    if flags & extended_flag::ADV_A != 0 {
        header.adv_address = Some(reverse_address(fields.array::<ADDRESS_SIZE>("AdvA")?));
    }
    if flags & extended_flag::TARGET_A != 0 {
        header.target_address = Some(reverse_address(fields.array::<TARGET_ADDRESS_SIZE>("TargetA")?));
    }
    if flags & extended_flag::CTE_INFO != 0 {
        header.cte_info = Some(fields.u8("CTEInfo")?);
    }
    if flags & extended_flag::ADI != 0 {
        header.adi = Some(fields.u16_le("ADI")?);
    }
    if flags & extended_flag::AUX_PTR != 0 {
        header.aux_ptr = Some(fields.array::<AUX_PTR_SIZE>("AuxPtr")?);
    }
    if flags & extended_flag::SYNC_INFO != 0 {
        header.sync_info = Some(fields.array::<SYNC_INFO_SIZE>("SyncInfo")?);
    }
    if flags & extended_flag::TX_POWER != 0 {
        header.tx_power = Some(i8::from_le_bytes([fields.u8("TxPower")?]));
    }
    // Vol 6 Part B 2.3.4.8: ACAD fills the rest of the extended header.
    header.acad = fields.rest();
    Ok((header, adv_data))
}

/// What [`parse_extended_payload`] gives when only AdvA and AdvData are
/// wanted (the Remote ID path), without filling in the other fields: the
/// same checks, and when a field does not fit, the same error (the full
/// parser is asked for it).
fn extended_adv_address_and_data(payload: &[u8]) -> Result<(Option<[u8; 6]>, &[u8]), TransportError> {
    let Some((&length_and_mode, rest)) = payload.split_first() else {
        return parse_extended_payload(payload).map(|(header, adv_data)| (header.adv_address, adv_data));
    };
    let extended_length = usize::from(length_and_mode & 0x3F);
    let (Some(extended), Some(adv_data)) = (rest.get(..extended_length), rest.get(extended_length..)) else {
        return parse_extended_payload(payload).map(|(header, adv_data)| (header.adv_address, adv_data));
    };
    let Some((&flags, fields)) = extended.split_first() else {
        return Ok((None, adv_data));
    };
    let size = |flag: u8, size: usize| if flags & flag != 0 { size } else { 0 };
    let needed = size(extended_flag::ADV_A, ADDRESS_SIZE)
        + size(extended_flag::TARGET_A, TARGET_ADDRESS_SIZE)
        + size(extended_flag::CTE_INFO, CTE_INFO_SIZE)
        + size(extended_flag::ADI, ADI_SIZE)
        + size(extended_flag::AUX_PTR, AUX_PTR_SIZE)
        + size(extended_flag::SYNC_INFO, SYNC_INFO_SIZE)
        + size(extended_flag::TX_POWER, TX_POWER_SIZE);
    if needed > fields.len() {
        return parse_extended_payload(payload).map(|(header, adv_data)| (header.adv_address, adv_data));
    }
    let adv_address = match fields {
        [a, b, c, d, e, f, ..] if flags & extended_flag::ADV_A != 0 => Some(reverse_address([*a, *b, *c, *d, *e, *f])),
        _ => None,
    };
    Ok((adv_address, adv_data))
}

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

fn parse_legacy_payload(
    payload: &[u8],
    phy: BlePhy,
    crc_ok: Option<bool>,
) -> Result<Option<RemoteIdFrame<'_>>, TransportError> {
    // Vol 6 Part B 2.3.1: legacy payloads are AdvA (6) + AdvData (0–31).
    if payload.len() > LEGACY_MAX_PAYLOAD {
        return Err(TransportError::BadLength {
            field: "legacy advertising PDU length",
            value: payload.len(),
            max: LEGACY_MAX_PAYLOAD,
        });
    }
    let mut reader = Reader::new(payload);
    let adv_address = reverse_address(reader.array::<ADDRESS_SIZE>("AdvA")?);
    let Some(service_data) = find_open_drone_id_service_data(reader.rest())? else {
        return Ok(None);
    };
    let mut data = Reader::new(service_data);
    let counter = data.u8("message counter")?;
    // TRANSPORTS.md, BLE legacy offsets 18–42: "one 25-byte ODID message, never a pack".
    let message = data.take(MESSAGE_SIZE, "Open Drone ID message")?;
    Ok(Some(RemoteIdFrame {
        transport: Transport::BleLegacy,
        address: adv_address,
        counter,
        payload: message,
        phy: Some(phy),
        crc_ok,
    }))
}

fn parse_extended_remote_id(
    payload: &[u8],
    phy: BlePhy,
    crc_ok: Option<bool>,
) -> Result<Option<RemoteIdFrame<'_>>, TransportError> {
    let (adv_address, adv_data) = extended_adv_address_and_data(payload)?;
    let Some(service_data) = find_open_drone_id_service_data(adv_data)? else {
        return Ok(None);
    };
    let mut data = Reader::new(service_data);
    let counter = data.u8("message counter")?;
    // F3411-22a 5.4.6.3: BT5 extended advertising carries a message pack.
    let pack = trim_message_pack(data.rest())?;
    Ok(Some(RemoteIdFrame {
        transport: Transport::BleExtended,
        address: adv_address.unwrap_or([0; 6]),
        counter,
        payload: pack,
        phy: Some(phy),
        crc_ok,
    }))
}

/// Builds an ADV_NONCONN_IND on LE 1M carrying one message, with a random
/// advertiser address (TxAdd = 1), starting at the Access Address and ending
/// with the CRC. `adv_address` is in display order. Returns the length (46).
///
/// ```
/// use ridx::transport::{BlePhy, ble};
/// use ridx::{BasicId, IdType, Message, UaType, UasId};
///
/// let basic_id = BasicId::new(IdType::SERIAL_NUMBER, UaType::AEROPLANE, UasId::from_text(b"SN1")?);
/// let mut air = [0u8; 64];
/// let n = ble::build_legacy([0xC0, 1, 2, 3, 4, 5], 0, &basic_id.encode(), &mut air)?;
/// assert_eq!(n, 46);
/// let frame = ble::parse_link_layer(&air[..n], BlePhy::Le1M)?.expect("a Remote ID frame");
/// assert_eq!(Message::decode_slice(frame.payload)?, Message::BasicId(basic_id));
/// assert!(ble::build_legacy([0; 6], 0, &basic_id.encode(), &mut air[..45]).is_err()); // too small
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn build_legacy(
    adv_address: [u8; 6],
    counter: u8,
    message: &[u8; MESSAGE_SIZE],
    out: &mut [u8],
) -> Result<usize, TransportError> {
    let payload_len = ADDRESS_SIZE + 1 + LEGACY_ODID_AD_LENGTH;
    let needed = ACCESS_ADDRESS_SIZE + PDU_HEADER_SIZE + payload_len + CRC_SIZE;
    let mut writer = Writer::new(out, needed)?;
    writer.put(&ADVERTISING_ACCESS_ADDRESS.to_le_bytes())?;
    writer.u8(pdu_type::ADV_NONCONN_IND | header_bits::TX_ADD)?;
    writer.u8(u8_len(payload_len, "legacy advertising PDU length")?)?;
    writer.put(&reverse_address(adv_address))?;
    writer.u8(u8_len(LEGACY_ODID_AD_LENGTH, "AD structure length")?)?;
    writer.put(&[AD_TYPE_SERVICE_DATA_16, UUID_LOW, UUID_HIGH, OPEN_DRONE_ID_APP_CODE, counter])?;
    writer.put(message)?;
    append_crc(&mut writer, ACCESS_ADDRESS_SIZE)?;
    Ok(writer.len())
}

/// The optional extended-header fields an AUX_ADV_IND may carry besides
/// AdvA and ADI, for [`build_extended`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct ExtendedHeaderFields<'a> {
    /// TargetA, display order.
    pub target_address: Option<[u8; 6]>,
    /// CTEInfo byte.
    pub cte_info: Option<u8>,
    /// AuxPtr, as sent.
    pub aux_ptr: Option<[u8; 3]>,
    /// SyncInfo, as sent.
    pub sync_info: Option<[u8; 18]>,
    /// TxPower in dBm.
    pub tx_power: Option<i8>,
    /// ACAD bytes, written after the other fields.
    pub acad: &'a [u8],
}

impl ExtendedHeaderFields<'_> {
    fn encoded_len(&self) -> usize {
        let optional = |present: bool, size: usize| if present { size } else { 0 };
        optional(self.target_address.is_some(), TARGET_ADDRESS_SIZE)
            + optional(self.cte_info.is_some(), CTE_INFO_SIZE)
            + optional(self.aux_ptr.is_some(), AUX_PTR_SIZE)
            + optional(self.sync_info.is_some(), SYNC_INFO_SIZE)
            + optional(self.tx_power.is_some(), TX_POWER_SIZE)
            + self.acad.len()
    }
}

/// Builds an AUX_ADV_IND (AdvMode 0, random AdvA, ADI always present) carrying
/// a message pack, starting at the Access Address (with a CI byte 0x00 = S=8
/// on LE Coded) and ending with the CRC. `pack` must be exactly `3 + 25 × n`
/// bytes with a valid header. Returns the length written.
///
/// ```
/// use ridx::transport::ble::{self, ExtendedHeaderFields};
/// use ridx::transport::{BlePhy, Transport};
/// use ridx::{Location, MessagePack, PackMode};
///
/// let pack = MessagePack::new(&[Location::default().into()])?.encode();
/// let mut air = [0u8; 300];
/// let fields = ExtendedHeaderFields { tx_power: Some(8), ..ExtendedHeaderFields::default() };
/// let n = ble::build_extended(BlePhy::Coded, [0xC0, 1, 2, 3, 4, 5], 0x0123, &fields, 9, pack.as_bytes(), &mut air)?;
/// let frame = ble::parse_link_layer(&air[..n], BlePhy::Coded)?.expect("a Remote ID frame");
/// assert_eq!((frame.transport, frame.phy, frame.crc_ok), (Transport::BleExtended, Some(BlePhy::Coded), Some(true)));
/// assert_eq!(MessagePack::decode(frame.payload, PackMode::Strict)?.len(), 1);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn build_extended(
    phy: BlePhy,
    adv_address: [u8; 6],
    adi: u16,
    fields: &ExtendedHeaderFields<'_>,
    counter: u8,
    pack: &[u8],
    out: &mut [u8],
) -> Result<usize, TransportError> {
    check_pack_for_build(pack)?;
    // flags + AdvA + ADI + the optional fields + ACAD.
    let extended_length = 1 + ADDRESS_SIZE + ADI_SIZE + fields.encoded_len();
    if extended_length > EXTENDED_HEADER_MAX_LEN {
        return Err(TransportError::BadLength {
            field: "extended header length",
            value: extended_length,
            max: EXTENDED_HEADER_MAX_LEN,
        });
    }
    let ad_length = ODID_SERVICE_DATA_PREFIX + pack.len();
    let payload_len = 1 + extended_length + 1 + ad_length;
    if payload_len > EXTENDED_MAX_PAYLOAD {
        return Err(TransportError::BadLength {
            field: "AUX_ADV_IND PDU length",
            value: payload_len,
            max: EXTENDED_MAX_PAYLOAD,
        });
    }
    let coding_indicator_len = usize::from(phy.is_coded());
    let needed = ACCESS_ADDRESS_SIZE + coding_indicator_len + PDU_HEADER_SIZE + payload_len + CRC_SIZE;
    let mut writer = Writer::new(out, needed)?;
    writer.put(&ADVERTISING_ACCESS_ADDRESS.to_le_bytes())?;
    if phy.is_coded() {
        // Vol 6 Part B 2.2: CI 0b00 = FEC block 2 coded with S=8.
        writer.u8(0x00)?;
    }
    let pdu_start = writer.len();
    writer.u8(pdu_type::AUX_ADV_IND | header_bits::TX_ADD)?;
    writer.u8(u8_len(payload_len, "AUX_ADV_IND PDU length")?)?;
    // AdvMode 0 (non-connectable, non-scannable) in bits 7..6.
    writer.u8(u8_len(extended_length, "extended header length")?)?;
    let mut flags = extended_flag::ADV_A | extended_flag::ADI;
    let mut set_if = |present: bool, flag: u8| {
        if present {
            flags |= flag;
        }
    };
    set_if(fields.target_address.is_some(), extended_flag::TARGET_A);
    set_if(fields.cte_info.is_some(), extended_flag::CTE_INFO);
    set_if(fields.aux_ptr.is_some(), extended_flag::AUX_PTR);
    set_if(fields.sync_info.is_some(), extended_flag::SYNC_INFO);
    set_if(fields.tx_power.is_some(), extended_flag::TX_POWER);
    writer.u8(flags)?;
    // Vol 6 Part B 2.3.4: field order AdvA, TargetA, CTEInfo, ADI, AuxPtr,
    // SyncInfo, TxPower, ACAD.
    writer.put(&reverse_address(adv_address))?;
    if let Some(target) = fields.target_address {
        writer.put(&reverse_address(target))?;
    }
    if let Some(cte_info) = fields.cte_info {
        writer.u8(cte_info)?;
    }
    writer.u16_le(adi)?;
    if let Some(aux_ptr) = fields.aux_ptr {
        writer.put(&aux_ptr)?;
    }
    if let Some(sync_info) = fields.sync_info {
        writer.put(&sync_info)?;
    }
    if let Some(tx_power) = fields.tx_power {
        writer.put(&tx_power.to_le_bytes())?;
    }
    writer.put(fields.acad)?;
    writer.u8(u8_len(ad_length, "AD structure length")?)?;
    writer.put(&[AD_TYPE_SERVICE_DATA_16, UUID_LOW, UUID_HIGH, OPEN_DRONE_ID_APP_CODE, counter])?;
    writer.put(pack)?;
    append_crc(&mut writer, pdu_start)?;
    Ok(writer.len())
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

#[cfg(test)]
mod tests {
    extern crate std;

    use super::*;
    use proptest::prelude::*;
    use std::vec;
    use std::vec::Vec;

    fn hex(s: &str) -> Vec<u8> {
        let s: std::string::String = s.chars().filter(|c| !c.is_whitespace()).collect();
        (0..s.len()).step_by(2).map(|i| u8::from_str_radix(&s[i..i + 2], 16).unwrap()).collect()
    }

    /// The bit-serial LFSR of Core Vol 6 Part B 3.1.1, as written there.
    fn crc24_lfsr(init: u32, pdu: &[u8]) -> [u8; 3] {
        const MASK: u32 = 0x00FF_FFFF;
        let mut register = init & MASK;
        for &byte in pdu {
            for bit in 0..8 {
                let input = u32::from((byte >> bit) & 1);
                let feedback = ((register >> 23) & 1) ^ input;
                register = (register << 1) & MASK;
                if feedback == 1 {
                    register ^= CRC_POLYNOMIAL;
                }
            }
        }
        // Position 23 goes out first, so it lands in bit 0 of the first CRC byte.
        let on_air = register.reverse_bits() >> 8;
        let [first, second, third, _] = on_air.to_le_bytes();
        [first, second, third]
    }

    /// A second, independent CRC-24: the "reflected" form that sniffers use
    /// (register kept bit-reversed, polynomial bit-reversed to 0xDA6000).
    fn crc24_reflected(init: u32, pdu: &[u8]) -> [u8; 3] {
        let mut reflected_init = 0u32;
        for bit in 0..24 {
            if init & (1 << bit) != 0 {
                reflected_init |= 1 << (23 - bit);
            }
        }
        let mut crc = reflected_init;
        for &byte in pdu {
            let mut b = byte;
            for _ in 0..8 {
                let mix = (crc ^ u32::from(b)) & 1;
                crc >>= 1;
                if mix != 0 {
                    crc ^= 0xDA_6000;
                }
                b >>= 1;
            }
        }
        [crc as u8, (crc >> 8) as u8, (crc >> 16) as u8]
    }

    fn sample_pack(n: usize, seed: u8) -> Vec<u8> {
        let mut pack = vec![0xF0, 0x19, n as u8];
        for i in 0..n * MESSAGE_SIZE {
            pack.push(seed.wrapping_add(i as u8));
        }
        pack
    }

    #[test]
    fn crc_of_a_real_advertisement() {
        // A real ADV_IND from an Apple device (scapy documentation, "Inspecting
        // a raw BTLE advertisement frame"); scapy reports crc = 0xb8f7d4.
        let frame = hex("d6be898e4024320cfb574d5a02011a1aff4c000c0e009c6b8f40440f1583ec895148b410050318c0b525b8f7d4");
        let packet = parse_packet(&frame, BlePhy::Le1M).unwrap();
        assert_eq!(packet.crc, Some([0xb8, 0xf7, 0xd4]));
        assert_eq!(crc24(ADVERTISING_CRC_INIT, packet.pdu), [0xb8, 0xf7, 0xd4]);
        assert_eq!(packet.advertising_crc_ok(), Some(true));
        // An ADV_NONCONN_IND captured by a USB sniffer (bleps README).
        let frame = hex("D6BE898E4019C98AD1AE346C02011A020A070CFF4C001007231FADE53AE238C9CB92");
        let packet = parse_packet(&frame, BlePhy::Le1M).unwrap();
        assert_eq!(packet.advertising_crc_ok(), Some(true));
    }

    #[test]
    fn crc_residue_is_zero() {
        // Running the LFSR over the PDU followed by its CRC (sent MSB first)
        // shifts the register back to zero.
        let pdu = hex("4225112233445566");
        let mut with_crc = pdu.clone();
        with_crc.extend_from_slice(&crc24(ADVERTISING_CRC_INIT, &pdu));
        assert_eq!(crc24(ADVERTISING_CRC_INIT, &with_crc), [0, 0, 0]);
    }

    #[test]
    fn synthetic_legacy_frame_from_the_design_notes_has_a_fake_crc() {
        // TRANSPORTS.md: AA onwards of the synthetic nRF-Sniffer frame; its CRC is 000000.
        let ll = hex("d6be898e 4225 112233445566 1e16faff0d5a \
             021e6a4d544c53703576587c77694a36000000000000000000 000000");
        let frame = parse_link_layer(&ll, BlePhy::Le1M).unwrap().unwrap();
        assert_eq!(frame.transport, Transport::BleLegacy);
        assert_eq!(frame.counter, 90);
        assert_eq!(frame.address, [0x66, 0x55, 0x44, 0x33, 0x22, 0x11]);
        assert_eq!(frame.payload, &ll[18..43]);
        assert_eq!(frame.phy, Some(BlePhy::Le1M));
        assert_eq!(frame.crc_ok, Some(false), "000000 is not the CRC of this PDU");
        // The real CRC, from the spec's definition and the second implementation.
        let real = crc24(ADVERTISING_CRC_INIT, &ll[4..43]);
        assert_eq!(real, crc24_reflected(ADVERTISING_CRC_INIT, &ll[4..43]));
        assert_eq!(real, [0x86, 0x65, 0x6f]);
        let mut fixed = ll.clone();
        fixed[43..46].copy_from_slice(&real);
        let frame = parse_link_layer(&fixed, BlePhy::Le1M).unwrap().unwrap();
        assert_eq!(frame.crc_ok, Some(true));
        // Without the CRC bytes the frame still parses; nothing to check.
        let frame = parse_link_layer(&ll[..43], BlePhy::Le1M).unwrap().unwrap();
        assert_eq!(frame.crc_ok, None);
    }

    #[test]
    fn legacy_builder_matches_the_synthetic_frame() {
        let ll = hex("d6be898e 4225 112233445566 1e16faff0d5a \
             021e6a4d544c53703576587c77694a36000000000000000000 86656f");
        let message: [u8; 25] = ll[18..43].try_into().unwrap();
        let mut out = [0u8; 64];
        let len = build_legacy([0x66, 0x55, 0x44, 0x33, 0x22, 0x11], 90, &message, &mut out).unwrap();
        assert_eq!(&out[..len], &ll[..]);
        assert_eq!(
            build_legacy([0; 6], 0, &message, &mut out[..45]),
            Err(TransportError::BufferTooSmall { needed: 46, have: 45 })
        );
    }

    #[test]
    fn other_service_data_is_not_remote_id() {
        let mut ll = hex("d6be898e 4225 112233445566 1e16aaff0d5a \
             021e6a4d544c53703576587c77694a36000000000000000000");
        let crc = crc24(ADVERTISING_CRC_INIT, &ll[4..]);
        ll.extend_from_slice(&crc);
        assert_eq!(parse_link_layer(&ll, BlePhy::Le1M), Ok(None));
        // A scan request (type 3) is not advertising data.
        let scan_req = hex("d6be898e 030c 112233445566 aabbccddeeff");
        assert_eq!(parse_link_layer(&scan_req, BlePhy::Le1M), Ok(None));
        // Another Access Address (a data channel) is not looked at.
        let data = hex("11223344 0200");
        assert_eq!(parse_link_layer(&data, BlePhy::Le1M), Ok(None));
    }

    #[test]
    fn ad_structures_are_walked_by_length() {
        // Flags, then a 16-bit UUID list, then the ODID service data.
        let adv_data = hex("020106 03031a18 08 16faff0d 07 f01900");
        assert_eq!(find_open_drone_id_service_data(&adv_data), Ok(Some(&[0x07, 0xf0, 0x19, 0x00][..])));
        // Zero length ends the significant part.
        assert_eq!(find_open_drone_id_service_data(&hex("020106 00 0816faff0d07f01900")), Ok(None));
        // A length that runs past the end lies.
        assert_eq!(
            find_open_drone_id_service_data(&hex("020106 09 16faff0d")),
            Err(TransportError::BadLength { field: "AD structure length", value: 9, max: 4 })
        );
    }

    /// A Coded-PHY AUX_ADV_IND laid out like the real long-range capture
    /// (TRANSPORTS.md): CI 0, flags AdvA+ADI, AD length 0xE9 with 9 slots.
    fn long_range_like_frame(n: u8) -> Vec<u8> {
        let mut pdu = vec![0x47, 244, 0x09, 0x09];
        pdu.extend_from_slice(&[0x66, 0x55, 0x44, 0x33, 0x22, 0x11]); // AdvA, air order
        pdu.extend_from_slice(&[0x34, 0x12]); // ADI
        pdu.extend_from_slice(&[0xE9, 0x16, 0xFA, 0xFF, 0x0D, 0x07]);
        let mut area = vec![0u8; 228];
        area[..3].copy_from_slice(&[0xF0, 0x19, n]);
        for (i, b) in area[3..3 + 25 * usize::from(n)].iter_mut().enumerate() {
            *b = i as u8 | 1;
        }
        pdu.extend_from_slice(&area);
        assert_eq!(pdu.len(), 2 + 244);
        let mut ll = vec![0xd6, 0xbe, 0x89, 0x8e, 0x00];
        ll.extend_from_slice(&pdu);
        ll.extend_from_slice(&crc24(ADVERTISING_CRC_INIT, &pdu));
        ll
    }

    #[test]
    fn coded_phy_aux_adv_ind_is_trimmed_to_the_pack() {
        for n in [0u8, 1, 5, 9] {
            let ll = long_range_like_frame(n);
            let frame = parse_link_layer(&ll, BlePhy::Coded).unwrap().unwrap();
            assert_eq!(frame.transport, Transport::BleExtended);
            assert_eq!(frame.counter, 7);
            assert_eq!(frame.address, [0x11, 0x22, 0x33, 0x44, 0x55, 0x66]);
            assert_eq!(frame.payload.len(), 3 + 25 * usize::from(n));
            assert_eq!(&frame.payload[..3], &[0xF0, 0x19, n]);
            assert_eq!(frame.crc_ok, Some(true));
            assert_eq!(frame.phy, Some(BlePhy::Coded));
        }
    }

    #[test]
    fn a_pack_that_claims_too_much_is_an_error() {
        let mut ll = long_range_like_frame(5);
        ll[5 + 2 + 1 + 1 + 8 + 6 + 2] = 10; // count byte
        assert_eq!(
            parse_link_layer(&ll, BlePhy::Coded),
            Err(TransportError::BadPackHeader { field: "message count", value: 10 })
        );
        let mut ll = long_range_like_frame(5);
        ll[5 + 2 + 1 + 1 + 8 + 6] = 0xF3; // type byte: still a pack (high nibble F)
        assert!(parse_link_layer(&ll, BlePhy::Coded).unwrap().is_some());
        ll[5 + 2 + 1 + 1 + 8 + 6] = 0x10; // a Location message, not a pack
        assert_eq!(
            parse_link_layer(&ll, BlePhy::Coded),
            Err(TransportError::BadPackHeader { field: "message type", value: 0x10 })
        );
    }

    #[test]
    fn extended_header_fields_and_acad_are_skipped() {
        let pack = sample_pack(2, 3);
        let fields = ExtendedHeaderFields {
            target_address: Some([1, 2, 3, 4, 5, 6]),
            cte_info: Some(0x21),
            aux_ptr: Some([7, 8, 9]),
            sync_info: Some([0xAB; 18]),
            tx_power: Some(-20),
            acad: &[0x03, 0xFF, 0x01, 0x02],
        };
        for phy in [BlePhy::Le1M, BlePhy::Le2M, BlePhy::Coded] {
            let mut out = [0u8; 300];
            let len = build_extended(phy, [9, 8, 7, 6, 5, 4], 0x5123, &fields, 42, &pack, &mut out).unwrap();
            let frame = parse_link_layer(&out[..len], phy).unwrap().unwrap();
            assert_eq!(frame.payload, &pack[..]);
            assert_eq!(frame.counter, 42);
            assert_eq!(frame.address, [9, 8, 7, 6, 5, 4]);
            assert_eq!(frame.crc_ok, Some(true));
            let packet = parse_packet(&out[..len], phy).unwrap();
            let (header, _) = parse_extended_payload(packet.payload).unwrap();
            assert_eq!(header.target_address, fields.target_address);
            assert_eq!(header.cte_info, fields.cte_info);
            assert_eq!(header.adi, Some(0x5123));
            assert_eq!(header.aux_ptr, fields.aux_ptr);
            assert_eq!(header.sync_info, fields.sync_info);
            assert_eq!(header.tx_power, fields.tx_power);
            assert_eq!(header.acad, fields.acad);
        }
    }

    #[test]
    fn the_caller_says_the_phy() {
        // The same bytes read as 1M put the CI byte in the PDU header: the
        // PDU type becomes 0 (ADV_IND) and the frame does not parse as ODID.
        let ll = long_range_like_frame(1);
        assert_ne!(
            parse_link_layer(&ll, BlePhy::Le1M).ok().flatten().map(|f| f.transport),
            Some(Transport::BleExtended)
        );
    }

    #[test]
    fn builders_refuse_what_does_not_fit() {
        let mut out = [0u8; 400];
        let big_acad = [0u8; 60];
        let fields = ExtendedHeaderFields { acad: &big_acad, ..Default::default() };
        assert_eq!(
            build_extended(BlePhy::Le1M, [0; 6], 0, &fields, 0, &sample_pack(1, 0), &mut out),
            Err(TransportError::BadLength { field: "extended header length", value: 69, max: 63 })
        );
        let fields = ExtendedHeaderFields { sync_info: Some([0; 18]), ..Default::default() };
        assert!(matches!(
            build_extended(BlePhy::Le1M, [0; 6], 0, &fields, 0, &sample_pack(9, 0), &mut out),
            Err(TransportError::BadLength { field: "AUX_ADV_IND PDU length", .. })
        ));
        let mut bad = sample_pack(2, 0);
        bad.push(0);
        assert!(matches!(
            build_extended(BlePhy::Le1M, [0; 6], 0, &ExtendedHeaderFields::default(), 0, &bad, &mut out),
            Err(TransportError::BadLength { .. })
        ));
    }

    /// TargetA, CTEInfo, AuxPtr, SyncInfo, TxPower, ACAD.
    type OptionalFields = (Option<[u8; 6]>, Option<u8>, Option<[u8; 3]>, Option<[u8; 18]>, Option<i8>, Vec<u8>);

    fn arb_fields() -> impl Strategy<Value = OptionalFields> {
        (
            proptest::option::of(any::<[u8; 6]>()),
            proptest::option::of(any::<u8>()),
            proptest::option::of(any::<[u8; 3]>()),
            proptest::option::of(any::<[u8; 18]>()),
            proptest::option::of(any::<i8>()),
            proptest::collection::vec(any::<u8>(), 0..30),
        )
    }

    fn arb_pack() -> impl Strategy<Value = Vec<u8>> {
        (1usize..=9, any::<u8>()).prop_flat_map(|(n, version)| {
            proptest::collection::vec(any::<u8>(), n * MESSAGE_SIZE).prop_map(move |messages| {
                let mut pack = vec![0xF0 | (version & 0x0F), 0x19, n as u8];
                pack.extend_from_slice(&messages);
                pack
            })
        })
    }

    fn arb_phy() -> impl Strategy<Value = BlePhy> {
        prop_oneof![Just(BlePhy::Le1M), Just(BlePhy::Le2M), Just(BlePhy::Coded)]
    }

    proptest! {
        #[test]
        fn lean_extended_header_agrees(
            head in any::<u8>(),
            flags in any::<u8>(),
            rest in proptest::collection::vec(any::<u8>(), 0..80),
        ) {
            // The Remote ID path's reading of the extended header gives what
            // the full parser gives, errors included.
            for cut in [0, 1, 2, rest.len() + 2] {
                let mut payload = vec![head, flags];
                payload.extend_from_slice(&rest);
                payload.truncate(cut);
                prop_assert_eq!(
                    extended_adv_address_and_data(&payload),
                    parse_extended_payload(&payload).map(|(header, adv_data)| (header.adv_address, adv_data))
                );
            }
        }

        #[test]
        fn crc_implementations_agree(init in 0u32..0x100_0000, data in proptest::collection::vec(any::<u8>(), 0..300)) {
            prop_assert_eq!(crc24(init, &data), crc24_reflected(init, &data));
            prop_assert_eq!(crc24(init, &data), crc24_lfsr(init, &data));
        }

        #[test]
        fn arbitrary_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..400), phy in arb_phy()) {
            let _ = parse_link_layer(&bytes, phy);
            let _ = parse_packet(&bytes, phy);
            let _ = parse_extended_payload(&bytes);
            let _ = find_open_drone_id_service_data(&bytes);
            // Also behind a real header, so the deep paths run.
            for header in [[0xd6, 0xbe, 0x89, 0x8e, 0x42], [0xd6, 0xbe, 0x89, 0x8e, 0x07]] {
                let mut ll = header.to_vec();
                ll.extend_from_slice(&bytes);
                let _ = parse_link_layer(&ll, BlePhy::Le1M);
            }
        }

        #[test]
        fn legacy_round_trip(address in any::<[u8; 6]>(), counter in any::<u8>(), message in any::<[u8; 25]>()) {
            let mut out = [0u8; 46];
            let len = build_legacy(address, counter, &message, &mut out).unwrap();
            let frame = parse_link_layer(&out[..len], BlePhy::Le1M).unwrap().unwrap();
            prop_assert_eq!(frame.transport, Transport::BleLegacy);
            prop_assert_eq!(frame.address, address);
            prop_assert_eq!(frame.counter, counter);
            prop_assert_eq!(frame.payload, &message[..]);
            prop_assert_eq!(frame.crc_ok, Some(true));
        }

        #[test]
        fn extended_round_trip(
            phy in arb_phy(),
            address in any::<[u8; 6]>(),
            adi in any::<u16>(),
            (target_address, cte_info, aux_ptr, sync_info, tx_power, acad) in arb_fields(),
            counter in any::<u8>(),
            pack in arb_pack(),
        ) {
            let fields = ExtendedHeaderFields { target_address, cte_info, aux_ptr, sync_info, tx_power, acad: &acad };
            let mut out = [0u8; 300];
            match build_extended(phy, address, adi, &fields, counter, &pack, &mut out) {
                Ok(len) => {
                    let frame = parse_link_layer(&out[..len], phy).unwrap().unwrap();
                    prop_assert_eq!(frame.transport, Transport::BleExtended);
                    prop_assert_eq!(frame.address, address);
                    prop_assert_eq!(frame.counter, counter);
                    prop_assert_eq!(frame.payload, &pack[..]);
                    prop_assert_eq!(frame.crc_ok, Some(true));
                    let packet = parse_packet(&out[..len], phy).unwrap();
                    let (header, _) = parse_extended_payload(packet.payload).unwrap();
                    prop_assert_eq!(header.adi, Some(adi));
                    prop_assert_eq!(header.target_address, target_address);
                    prop_assert_eq!(header.cte_info, cte_info);
                    prop_assert_eq!(header.aux_ptr, aux_ptr);
                    prop_assert_eq!(header.sync_info, sync_info);
                    prop_assert_eq!(header.tx_power, tx_power);
                    prop_assert_eq!(header.acad, &acad[..]);
                }
                // Too many optional bytes for a 63-byte header or a 255-byte PDU.
                Err(TransportError::BadLength { .. }) => {}
                Err(other) => prop_assert!(false, "unexpected {:?}", other),
            }
        }

        #[test]
        fn mutated_frames_never_panic(phy in arb_phy(), pack in arb_pack(), position in any::<prop::sample::Index>(), value in any::<u8>()) {
            let mut out = [0u8; 300];
            let len = build_extended(phy, [1, 2, 3, 4, 5, 6], 7, &ExtendedHeaderFields::default(), 8, &pack, &mut out).unwrap();
            let frame = &out[..len];
            for cut in 0..=len {
                let _ = parse_link_layer(&frame[..cut], phy);
            }
            // Flip the PDU length, the extended header length, the AD length,
            // the pack count, and one random byte.
            let ci = usize::from(phy.is_coded());
            let ad_length = 6 + ci + 1 + 9;
            let length_bytes = [5 + ci, 6 + ci, ad_length, ad_length + 8];
            for index in length_bytes.into_iter().chain([position.index(len)]) {
                let mut mutated = frame.to_vec();
                mutated[index] = value;
                let _ = parse_link_layer(&mutated, phy);
                let _ = parse_link_layer(&mutated, BlePhy::Le1M);
            }
        }
    }
}
