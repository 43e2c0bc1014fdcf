//! Extended advertising (AUX_ADV_IND, Common Extended Advertising Payload Format): parser and builder.

use super::{
    ACCESS_ADDRESS_SIZE, AD_TYPE_SERVICE_DATA_16, ADDRESS_SIZE, ADVERTISING_ACCESS_ADDRESS, BlePhy, CRC_SIZE,
    ODID_SERVICE_DATA_PREFIX, OPEN_DRONE_ID_APP_CODE, PDU_HEADER_SIZE, Reader, RemoteIdFrame, TransportError,
    UUID_HIGH, UUID_LOW, Writer, append_crc, find_open_drone_id_service_data, header_bits, pdu_type, u8_len,
};
use crate::transport::{Transport, check_pack_for_build, reverse_address, trim_message_pack};

/// Extended Header Length is 6 bits (Vol 6 Part B 2.3.4: "0 to 63 octets").
const EXTENDED_HEADER_MAX_LEN: usize = 63;
/// The PDU length byte: extended payloads are up to 255 octets (Vol 6 Part B 2.3).
const EXTENDED_MAX_PAYLOAD: usize = 255;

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
pub(super) fn extended_adv_address_and_data(payload: &[u8]) -> Result<(Option<[u8; 6]>, &[u8]), TransportError> {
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

pub(super) fn parse_extended_remote_id(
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
