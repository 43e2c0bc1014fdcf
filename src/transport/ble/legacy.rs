//! Legacy advertising (ADV_IND / ADV_NONCONN_IND / ADV_SCAN_IND): parser and builder.

use super::{
    ACCESS_ADDRESS_SIZE, AD_TYPE_SERVICE_DATA_16, ADDRESS_SIZE, ADVERTISING_ACCESS_ADDRESS, BlePhy, CRC_SIZE,
    LEGACY_ODID_AD_LENGTH, MESSAGE_SIZE, OPEN_DRONE_ID_APP_CODE, PDU_HEADER_SIZE, Reader, RemoteIdFrame,
    TransportError, UUID_HIGH, UUID_LOW, Writer, append_crc, find_open_drone_id_service_data, header_bits, pdu_type,
    u8_len,
};
use crate::transport::{Transport, reverse_address};

/// Legacy advertising payload: "The Length field … shall be 6 to 37" (Vol 6 Part B 2.3).
const LEGACY_MAX_PAYLOAD: usize = 37;
pub(super) fn parse_legacy_payload(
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
