//! Bluetooth HCI: Remote ID out of the LE advertising report events a
//! controller sends its host, as Android's HCI snoop log and BlueZ's
//! `btmon -w` record them (`receiving::btsnoop` reads those files).
//!
//! A host never sees the link-layer packet: the controller hands it the
//! advertiser's address, the AdvData and the RSSI in an HCI event. The
//! Remote ID service data is then found in the AdvData exactly as on the air
//! ([`ble::find_open_drone_id_service_data`]).
//!
//! # HCI event (Core 5.4 Vol 4 Part E 5.4.4)
//!
//! | offset | bytes | field |
//! |---|---|---|
//! | 0 | 1 | event code: 0x3E LE Meta |
//! | 1 | 1 | parameter total length |
//! | 2 | 1 | subevent code: 0x02 LE Advertising Report, 0x0D LE Extended Advertising Report |
//! | 3 | 1 | Num_Reports |
//! | 4 | … | the reports, one after the other |
//!
//! # LE Advertising Report, one report (Vol 4 Part E 7.7.65.2)
//!
//! | offset | bytes | field |
//! |---|---|---|
//! | 0 | 1 | Event_Type: 0 ADV_IND, 1 ADV_DIRECT_IND, 2 ADV_SCAN_IND, 3 ADV_NONCONN_IND, 4 SCAN_RSP |
//! | 1 | 1 | Address_Type |
//! | 2 | 6 | Address, least significant byte first |
//! | 8 | 1 | Data_Length (0–31) |
//! | 9 | n | Data (AdvData) |
//! | 9 + n | 1 | RSSI, dBm (127: not available) |
//!
//! # LE Extended Advertising Report, one report (Vol 4 Part E 7.7.65.13)
//!
//! | offset | bytes | field |
//! |---|---|---|
//! | 0 | 2 | Event_Type: bit 4 legacy PDU, bits 6..5 data status (0 complete, 1 incomplete, more to come, 2 truncated) |
//! | 2 | 1 | Address_Type |
//! | 3 | 6 | Address, least significant byte first |
//! | 9 | 1 | Primary_PHY: 1 LE 1M, 3 LE Coded |
//! | 10 | 1 | Secondary_PHY: 0 none, 1 LE 1M, 2 LE 2M, 3 LE Coded |
//! | 11 | 1 | Advertising_SID |
//! | 12 | 1 | TX_Power, dBm (127: not available) |
//! | 13 | 1 | RSSI, dBm (127: not available) |
//! | 14 | 2 | Periodic_Advertising_Interval |
//! | 16 | 1 | Direct_Address_Type |
//! | 17 | 6 | Direct_Address |
//! | 23 | 1 | Data_Length (0–229) |
//! | 24 | n | Data |
//!
//! The reports of an event are read one after the other, as BlueZ and
//! Wireshark read them (controllers send one report per event in practice).
//! The first report that carries Remote ID is returned.
//!
//! A legacy report (or an extended report with the legacy bit) carries one
//! 25-byte message ([`Transport::BleLegacy`]); an extended report carries a
//! message pack ([`Transport::BleExtended`]). An extended advertisement longer
//! than one event is split by the controller into reports marked "incomplete,
//! more to come": the first fragment holds the AD header, and its pack is
//! taken when its `3 + 25 × n` bytes are all in it (a pack of up to 8
//! messages always is); the following fragments have no AD header of their
//! own and carry no Remote ID this parser can see.
//!
//! # Pseudo-headers of the capture link types
//!
//! | pcap link type | header before the HCI packet |
//! |---|---|
//! | 201 LINKTYPE_BLUETOOTH_HCI_H4_WITH_PHDR | 4 bytes big-endian direction (0 sent, 1 received), then the H4 packet type (0x04 event) |
//! | 254 LINKTYPE_BLUETOOTH_LINUX_MONITOR | adapter index (2, big-endian), opcode (2, big-endian; 3 = event) |

use super::{
    BlePhy, Reader, RemoteIdFrame, Transport, TransportError, Writer, ble, reverse_address, trim_message_pack,
};
use crate::transport::MESSAGE_SIZE;

/// HCI event code of the LE Meta event.
pub const LE_META_EVENT: u8 = 0x3E;
/// LE Meta subevent: LE Advertising Report.
pub const LE_ADVERTISING_REPORT: u8 = 0x02;
/// LE Meta subevent: LE Extended Advertising Report.
pub const LE_EXTENDED_ADVERTISING_REPORT: u8 = 0x0D;
/// H4 packet type of an HCI event.
pub const H4_EVENT: u8 = 0x04;
/// Linux monitor opcode of an HCI event (BlueZ `BTSNOOP_OPCODE_EVENT_PKT`).
pub const MONITOR_EVENT: u16 = 0x0003;
/// The RSSI and TX power value that means "not available".
pub const RSSI_NOT_AVAILABLE: i8 = 127;

/// Extended report Event_Type bit 4: the report is of a legacy advertising PDU.
const EXTENDED_EVENT_LEGACY: u16 = 0x0010;
/// Extended report Event_Type bits 6..5: data status.
const EXTENDED_EVENT_DATA_STATUS_SHIFT: u16 = 5;
const EXTENDED_EVENT_DATA_STATUS_MASK: u16 = 0x3;
/// Legacy AdvData is at most 31 bytes (Vol 4 Part E 7.7.65.2: Data_Length 0x00 to 0x1F).
const LEGACY_MAX_DATA: usize = 31;
/// Extended report Data_Length is at most 229 (Vol 4 Part E 7.7.65.13: 0x00 to 0xE5).
pub const EXTENDED_MAX_DATA: usize = 229;

/// Sizes of one LE Extended Advertising Report.
mod extended_field {
    /// Event_Type … Data_Length: everything before the data.
    pub const FIXED_SIZE: usize = 24;
}

/// What an extended report's data status says (Event_Type bits 6..5).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum DataStatus {
    /// 0: the data is complete.
    Complete,
    /// 1: incomplete, more reports of this advertisement follow.
    Incomplete,
    /// 2: incomplete and truncated, no more follow.
    Truncated,
    /// 3: reserved.
    Reserved,
}

impl DataStatus {
    const fn from_event_type(event_type: u16) -> Self {
        match (event_type >> EXTENDED_EVENT_DATA_STATUS_SHIFT) & EXTENDED_EVENT_DATA_STATUS_MASK {
            0 => DataStatus::Complete,
            1 => DataStatus::Incomplete,
            2 => DataStatus::Truncated,
            _ => DataStatus::Reserved,
        }
    }
}

/// A Remote ID frame found in an HCI advertising report, with what the
/// controller measured.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct HciRemoteId<'a> {
    /// The frame: the address in display order, the counter and the payload.
    /// `crc_ok` is None (the controller drops packets whose CRC fails).
    pub frame: RemoteIdFrame<'a>,
    /// The RSSI the controller reported, dBm (None for 127, "not available").
    pub rssi_dbm: Option<i8>,
    /// Extended reports: the data status.
    pub data_status: Option<DataStatus>,
}

/// Parses an HCI event (from the event code on) and returns the first
/// Remote ID frame its advertising reports carry. Other events give `Ok(None)`.
///
/// ```
/// use ridx::transport::{Transport, hci};
/// use ridx::{Location, Message};
///
/// let message = Message::from(Location::default()).encode();
/// let mut event = [0u8; 64];
/// let n = hci::build_le_advertising_report([0xC0, 1, 2, 3, 4, 5], 7, &message, -58, &mut event)?;
/// let found = hci::parse_event(&event[..n])?.expect("a Remote ID report");
/// assert_eq!((found.frame.transport, found.frame.address), (Transport::BleLegacy, [0xC0, 1, 2, 3, 4, 5]));
/// assert_eq!((found.frame.counter, found.frame.payload, found.rssi_dbm), (7, &message[..], Some(-58)));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn parse_event(event: &[u8]) -> Result<Option<HciRemoteId<'_>>, TransportError> {
    let mut reader = Reader::new(event);
    let code = reader.u8("HCI event code")?;
    let length = usize::from(reader.u8("HCI event parameter length")?);
    if code != LE_META_EVENT {
        return Ok(None);
    }
    // Vol 4 Part E 5.4.4: Parameter_Total_Length counts the parameter bytes that follow.
    let parameters = reader.take(length, "HCI event parameters")?;
    let mut reader = Reader::new(parameters);
    let subevent = reader.u8("LE Meta subevent code")?;
    match subevent {
        LE_ADVERTISING_REPORT => legacy_reports(reader),
        LE_EXTENDED_ADVERTISING_REPORT => extended_reports(reader),
        _ => Ok(None),
    }
}

fn legacy_reports(mut reader: Reader<'_>) -> Result<Option<HciRemoteId<'_>>, TransportError> {
    let count = reader.u8("Num_Reports")?;
    for _ in 0..count {
        let _event_type = reader.u8("advertising report Event_Type")?;
        let _address_type = reader.u8("advertising report Address_Type")?;
        let address = reverse_address(reader.array::<6>("advertising report Address")?);
        let length = usize::from(reader.u8("advertising report Data_Length")?);
        // 7.7.65.2: Data_Length 0x00 to 0x1F.
        if length > LEGACY_MAX_DATA {
            return Err(TransportError::BadLength {
                field: "advertising report Data_Length",
                value: length,
                max: LEGACY_MAX_DATA,
            });
        }
        let data = reader.take(length, "advertising report Data")?;
        let rssi = reader.u8("advertising report RSSI")? as i8;
        if let Some(frame) = legacy_frame(address, data, BlePhy::Le1M)? {
            return Ok(Some(HciRemoteId { frame, rssi_dbm: rssi_of(rssi), data_status: None }));
        }
    }
    Ok(None)
}

fn extended_reports(mut reader: Reader<'_>) -> Result<Option<HciRemoteId<'_>>, TransportError> {
    let count = reader.u8("Num_Reports")?;
    for _ in 0..count {
        let fixed = reader.take(extended_field::FIXED_SIZE, "extended advertising report")?;
        let mut fields = Reader::new(fixed);
        let event_type = fields.u16_le("extended report Event_Type")?;
        let _address_type = fields.u8("extended report Address_Type")?;
        let address = reverse_address(fields.array::<6>("extended report Address")?);
        let primary_phy = fields.u8("extended report Primary_PHY")?;
        let secondary_phy = fields.u8("extended report Secondary_PHY")?;
        let _sid = fields.u8("extended report Advertising_SID")?;
        let _tx_power = fields.u8("extended report TX_Power")?;
        let rssi = fields.u8("extended report RSSI")? as i8;
        let _interval = fields.u16_le("extended report Periodic_Advertising_Interval")?;
        let _direct_type = fields.u8("extended report Direct_Address_Type")?;
        let _direct = fields.array::<6>("extended report Direct_Address")?;
        let length = usize::from(fields.u8("extended report Data_Length")?);
        // 7.7.65.13: Data_Length 0x00 to 0xE5.
        if length > EXTENDED_MAX_DATA {
            return Err(TransportError::BadLength {
                field: "extended report Data_Length",
                value: length,
                max: EXTENDED_MAX_DATA,
            });
        }
        let data = reader.take(length, "extended report Data")?;
        let status = DataStatus::from_event_type(event_type);
        let found = if event_type & EXTENDED_EVENT_LEGACY != 0 {
            legacy_frame(address, data, phy_of(primary_phy)?)?
        } else {
            // The AUX_ADV_IND is on the secondary PHY (0 = no secondary channel,
            // then the primary's).
            let phy = if secondary_phy == 0 { phy_of(primary_phy)? } else { phy_of(secondary_phy)? };
            extended_frame(address, data, phy, status)?
        };
        if let Some(frame) = found {
            return Ok(Some(HciRemoteId { frame, rssi_dbm: rssi_of(rssi), data_status: Some(status) }));
        }
    }
    Ok(None)
}

const fn rssi_of(raw: i8) -> Option<i8> {
    if raw == RSSI_NOT_AVAILABLE { None } else { Some(raw) }
}

fn phy_of(code: u8) -> Result<BlePhy, TransportError> {
    // 7.7.65.13: 0x01 LE 1M, 0x02 LE 2M, 0x03 LE Coded.
    match code {
        1 => Ok(BlePhy::Le1M),
        2 => Ok(BlePhy::Le2M),
        3 => Ok(BlePhy::Coded),
        other => Err(TransportError::UnsupportedValue { field: "extended report PHY", value: u32::from(other) }),
    }
}

fn legacy_frame(address: [u8; 6], data: &[u8], phy: BlePhy) -> Result<Option<RemoteIdFrame<'_>>, TransportError> {
    let Some(service_data) = ble::find_open_drone_id_service_data(data)? else {
        return Ok(None);
    };
    let mut reader = Reader::new(service_data);
    let counter = reader.u8("message counter")?;
    // TRANSPORTS.md, BLE legacy: one 25-byte message, never a pack.
    let message = reader.take(MESSAGE_SIZE, "Open Drone ID message")?;
    Ok(Some(RemoteIdFrame {
        transport: Transport::BleLegacy,
        address,
        counter,
        payload: message,
        phy: Some(phy),
        crc_ok: None,
    }))
}

fn extended_frame(
    address: [u8; 6],
    data: &[u8],
    phy: BlePhy,
    status: DataStatus,
) -> Result<Option<RemoteIdFrame<'_>>, TransportError> {
    let service_data = if status == DataStatus::Complete {
        ble::find_open_drone_id_service_data(data)?
    } else {
        first_fragment_service_data(data)?
    };
    let Some(service_data) = service_data else {
        return Ok(None);
    };
    let mut reader = Reader::new(service_data);
    let counter = reader.u8("message counter")?;
    // F3411-22a 5.4.6.3: BT5 extended advertising carries a message pack.
    let pack = trim_message_pack(reader.rest())?;
    Ok(Some(RemoteIdFrame {
        transport: Transport::BleExtended,
        address,
        counter,
        payload: pack,
        phy: Some(phy),
        crc_ok: None,
    }))
}

/// The service data of a fragment whose last AD structure runs past its end
/// (the rest is in the next report): what of it is here.
fn first_fragment_service_data(data: &[u8]) -> Result<Option<&[u8]>, TransportError> {
    let mut reader = Reader::new(data);
    while !reader.is_empty() {
        let length = usize::from(reader.u8("AD structure length")?);
        if length == 0 {
            break;
        }
        let structure = reader.take(length.min(reader.remaining()), "AD structure")?;
        if let [ble::AD_TYPE_SERVICE_DATA_16, 0xFA, 0xFF, ble::OPEN_DRONE_ID_APP_CODE, counter_and_payload @ ..] =
            structure
        {
            return Ok(Some(counter_and_payload));
        }
    }
    Ok(None)
}

/// Strips the LINKTYPE_BLUETOOTH_HCI_H4_WITH_PHDR header (4-byte direction,
/// then the H4 packet type) and parses an event; other packets give `Ok(None)`.
pub fn parse_h4_with_phdr(frame: &[u8]) -> Result<Option<HciRemoteId<'_>>, TransportError> {
    let mut reader = Reader::new(frame);
    let _direction = reader.array::<4>("H4 direction header")?;
    if reader.u8("H4 packet type")? != H4_EVENT {
        return Ok(None);
    }
    parse_event(reader.rest())
}

/// Strips the LINKTYPE_BLUETOOTH_LINUX_MONITOR header (adapter index, opcode,
/// both big-endian) and parses an event; other opcodes give `Ok(None)`.
pub fn parse_linux_monitor(frame: &[u8]) -> Result<Option<HciRemoteId<'_>>, TransportError> {
    let mut reader = Reader::new(frame);
    let _adapter = reader.array::<2>("monitor adapter index")?;
    let opcode = u16::from_be_bytes(reader.array::<2>("monitor opcode")?);
    if opcode != MONITOR_EVENT {
        return Ok(None);
    }
    parse_event(reader.rest())
}

/// The AdvData of one Remote ID advertisement: `len 16 FA FF 0D counter payload`.
fn put_service_data(writer: &mut Writer<'_>, counter: u8, payload: &[u8]) -> Result<(), TransportError> {
    let ad_len = 4 + 1 + payload.len();
    writer.u8(u8::try_from(ad_len).map_err(|_| TransportError::BadLength {
        field: "AD structure length",
        value: ad_len,
        max: 255,
    })?)?;
    writer.put(&[ble::AD_TYPE_SERVICE_DATA_16, 0xFA, 0xFF, ble::OPEN_DRONE_ID_APP_CODE, counter])?;
    writer.put(payload)
}

/// Builds an LE Meta event with one LE Advertising Report (ADV_NONCONN_IND,
/// random address) whose AdvData is the Remote ID service data with one
/// 25-byte message. `address` is in display order. Returns the length (42).
pub fn build_le_advertising_report(
    address: [u8; 6],
    counter: u8,
    message: &[u8; MESSAGE_SIZE],
    rssi_dbm: i8,
    out: &mut [u8],
) -> Result<usize, TransportError> {
    const DATA_LEN: usize = 5 + 1 + MESSAGE_SIZE;
    const PARAMETERS: usize = 1 + 1 + 1 + 1 + 6 + 1 + DATA_LEN + 1;
    let mut writer = Writer::new(out, 2 + PARAMETERS)?;
    writer.put(&[LE_META_EVENT, PARAMETERS as u8, LE_ADVERTISING_REPORT, 1])?;
    // Event_Type 3 ADV_NONCONN_IND, Address_Type 1 random.
    writer.put(&[0x03, 0x01])?;
    writer.put(&reverse_address(address))?;
    writer.u8(DATA_LEN as u8)?;
    put_service_data(&mut writer, counter, message)?;
    writer.u8(rssi_dbm as u8)?;
    Ok(writer.len())
}

/// Builds an LE Meta event with one LE Extended Advertising Report
/// (non-connectable, non-scannable, complete; primary LE 1M or Coded as
/// `phy` says, secondary `phy`) carrying a message pack (`3 + 25 × n`
/// bytes, n ≤ 8 so that it fits one report).
pub fn build_le_extended_advertising_report(
    address: [u8; 6],
    phy: BlePhy,
    counter: u8,
    pack: &[u8],
    rssi_dbm: i8,
    out: &mut [u8],
) -> Result<usize, TransportError> {
    super::check_pack_for_build(pack)?;
    let data_len = 5 + 1 + pack.len();
    if data_len > EXTENDED_MAX_DATA {
        return Err(TransportError::BadLength {
            field: "extended report Data_Length",
            value: data_len,
            max: EXTENDED_MAX_DATA,
        });
    }
    let parameters = 1 + 1 + extended_field::FIXED_SIZE + data_len;
    let mut writer = Writer::new(out, 2 + parameters)?;
    writer.put(&[LE_META_EVENT, parameters as u8, LE_EXTENDED_ADVERTISING_REPORT, 1])?;
    writer.u16_le(0x0000)?; // not connectable, not scannable, complete
    writer.u8(0x01)?; // random address
    writer.put(&reverse_address(address))?;
    let (primary, secondary) = match phy {
        BlePhy::Le1M => (1, 1),
        BlePhy::Le2M => (1, 2),
        BlePhy::Coded => (3, 3),
    };
    writer.put(&[primary, secondary, 0x00, RSSI_NOT_AVAILABLE as u8, rssi_dbm as u8])?;
    writer.u16_le(0)?; // no periodic advertising
    writer.put(&[0x00, 0, 0, 0, 0, 0, 0])?; // direct address type and address
    writer.u8(data_len as u8)?;
    put_service_data(&mut writer, counter, pack)?;
    Ok(writer.len())
}

#[cfg(test)]
mod tests {
    extern crate std;

    use super::*;
    use proptest::prelude::*;
    use std::vec::Vec;

    fn pack(n: usize) -> Vec<u8> {
        let mut pack = std::vec![0xF2, 0x19, n as u8];
        for i in 0..n {
            let mut message = [0u8; MESSAGE_SIZE];
            message[0] = 0x12;
            message[1] = i as u8;
            pack.extend_from_slice(&message);
        }
        pack
    }

    #[test]
    fn legacy_report_by_hand() {
        // An LE Advertising Report written from 7.7.65.2 field by field.
        let message = [0x02u8; MESSAGE_SIZE];
        let mut event = std::vec![0x3E, 0, 0x02, 0x01, 0x03, 0x01, 0x66, 0x55, 0x44, 0x33, 0x22, 0x11, 31];
        event.extend_from_slice(&[30, 0x16, 0xFA, 0xFF, 0x0D, 0x09]);
        event.extend_from_slice(&message);
        event.push(0xC4); // -60 dBm
        event[1] = (event.len() - 2) as u8;
        let found = parse_event(&event).unwrap().unwrap();
        assert_eq!(found.frame.address, [0x11, 0x22, 0x33, 0x44, 0x55, 0x66]);
        assert_eq!((found.frame.counter, found.frame.payload, found.rssi_dbm), (9, &message[..], Some(-60)));
        assert_eq!(found.frame.transport, Transport::BleLegacy);
        let mut out = [0u8; 64];
        let n = build_le_advertising_report([0x11, 0x22, 0x33, 0x44, 0x55, 0x66], 9, &message, -60, &mut out).unwrap();
        assert_eq!(&out[..n], &event[..], "the builder writes the hand-made event");
        // RSSI 127: not available.
        let last = event.len() - 1;
        event[last] = 0x7F;
        assert_eq!(parse_event(&event).unwrap().unwrap().rssi_dbm, None);
    }

    #[test]
    fn extended_reports() {
        for phy in [BlePhy::Le1M, BlePhy::Le2M, BlePhy::Coded] {
            let pack = pack(3);
            let mut out = [0u8; 300];
            let n = build_le_extended_advertising_report([1, 2, 3, 4, 5, 6], phy, 4, &pack, -71, &mut out).unwrap();
            let found = parse_event(&out[..n]).unwrap().unwrap();
            assert_eq!((found.frame.transport, found.frame.phy), (Transport::BleExtended, Some(phy)));
            assert_eq!((found.frame.counter, found.frame.payload), (4, &pack[..]));
            assert_eq!((found.rssi_dbm, found.data_status), (Some(-71), Some(DataStatus::Complete)));
        }
        // 9 messages do not fit one report.
        let mut out = [0u8; 300];
        assert!(build_le_extended_advertising_report([0; 6], BlePhy::Le1M, 0, &pack(9), 0, &mut out).is_err());
    }

    #[test]
    fn first_fragment_of_a_split_advertisement() {
        // A 9-slot pack area (228 bytes, 5 messages), as long-range modules send it:
        // AdvData 234 bytes, split by the controller at 229.
        let mut area = pack(5);
        area.resize(228, 0);
        let mut data = std::vec![0xE9, 0x16, 0xFA, 0xFF, 0x0D, 0x33];
        data.extend_from_slice(&area);
        let mut event = std::vec![0x3E, 0, 0x0D, 1];
        let event_type: u16 = 1 << 5; // incomplete, more to come
        event.extend_from_slice(&event_type.to_le_bytes());
        event.extend_from_slice(&[0x01, 6, 5, 4, 3, 2, 1, 3, 3, 0, 0x7F, 0xB0, 0, 0, 0, 0, 0, 0, 0, 0, 0]);
        event.push(229);
        event.extend_from_slice(&data[..229]);
        event[1] = (event.len() - 2) as u8;
        let found = parse_event(&event).unwrap().unwrap();
        assert_eq!(found.frame.payload, &pack(5)[..]);
        assert_eq!(
            (found.frame.phy, found.data_status, found.rssi_dbm),
            (Some(BlePhy::Coded), Some(DataStatus::Incomplete), Some(-80))
        );
        // The same fragment claiming to be complete: the AD length lies.
        event[4] = 0;
        assert!(matches!(parse_event(&event), Err(TransportError::BadLength { field: "AD structure length", .. })));
    }

    #[test]
    fn other_events_and_headers() {
        // Command Complete (0x0E): not an advertising report.
        assert_eq!(parse_event(&[0x0E, 0x04, 0x01, 0x0C, 0x20, 0x00]), Ok(None));
        // LE Connection Complete (subevent 0x01).
        assert_eq!(parse_event(&[0x3E, 0x02, 0x01, 0x00]), Ok(None));
        let message = [0u8; MESSAGE_SIZE];
        let mut event = [0u8; 64];
        let n = build_le_advertising_report([1; 6], 0, &message, -1, &mut event).unwrap();
        let mut h4 = std::vec![0, 0, 0, 1, H4_EVENT];
        h4.extend_from_slice(&event[..n]);
        assert!(parse_h4_with_phdr(&h4).unwrap().is_some());
        h4[4] = 0x02; // ACL data
        assert_eq!(parse_h4_with_phdr(&h4), Ok(None));
        let mut monitor = std::vec![0, 0, 0, 3];
        monitor.extend_from_slice(&event[..n]);
        assert!(parse_linux_monitor(&monitor).unwrap().is_some());
        monitor[3] = 2; // command
        assert_eq!(parse_linux_monitor(&monitor), Ok(None));
        // Lying lengths are typed errors.
        let mut short = event[..n].to_vec();
        short[1] = 200;
        assert!(matches!(parse_event(&short), Err(TransportError::Truncated { what: "HCI event parameters", .. })));
        let mut long = event[..n].to_vec();
        long[12] = 32;
        assert!(matches!(
            parse_event(&long),
            Err(TransportError::BadLength { field: "advertising report Data_Length", .. })
        ));
    }

    proptest! {
        #[test]
        fn arbitrary_events_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..300)) {
            let _ = parse_event(&bytes);
            let _ = parse_h4_with_phdr(&bytes);
            let _ = parse_linux_monitor(&bytes);
            for prefix in [&[0x3E, 0xFF, 0x02][..], &[0x3E, 0xFF, 0x0D][..]] {
                let mut event = prefix.to_vec();
                event.extend_from_slice(&bytes);
                let _ = parse_event(&event);
            }
        }

        #[test]
        fn legacy_report_round_trip(address in any::<[u8; 6]>(), counter in any::<u8>(), message in any::<[u8; MESSAGE_SIZE]>(), rssi in -127i8..=20) {
            let mut out = [0u8; 64];
            let n = build_le_advertising_report(address, counter, &message, rssi, &mut out).unwrap();
            let found = parse_event(&out[..n]).unwrap().unwrap();
            prop_assert_eq!((found.frame.address, found.frame.counter, found.frame.payload), (address, counter, &message[..]));
            prop_assert_eq!(found.rssi_dbm, Some(rssi));
        }

        #[test]
        fn extended_report_round_trip(address in any::<[u8; 6]>(), counter in any::<u8>(), n in 0usize..=8, rssi in -127i8..=20) {
            let pack = pack(n);
            let mut out = [0u8; 300];
            let len = build_le_extended_advertising_report(address, BlePhy::Coded, counter, &pack, rssi, &mut out).unwrap();
            let found = parse_event(&out[..len]).unwrap().unwrap();
            prop_assert_eq!((found.frame.address, found.frame.counter, found.frame.payload), (address, counter, &pack[..]));
            for cut in 0..len {
                let _ = parse_event(&out[..cut]);
            }
        }
    }
}
