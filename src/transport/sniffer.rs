//! Link-layer pseudo-headers of capture files: strip them and hand the frame
//! to [`ble`] or [`wifi`].
//!
//! | pcap link type | name | what precedes the frame |
//! |---|---|---|
//! | 272 | LINKTYPE_NORDIC_BLE (nRF Sniffer for Bluetooth LE) | board ID + UART header + event header, below |
//! | 256 | LINKTYPE_BLUETOOTH_LE_LL_WITH_PHDR | 10-byte pseudo-header, below |
//! | 251 | LINKTYPE_BLUETOOTH_LE_LL | nothing: the packet starts at the Access Address |
//! | 127 | LINKTYPE_IEEE802_11_RADIOTAP | radiotap header ([`radiotap`]) |
//! | 105 | LINKTYPE_IEEE802_11 | nothing (an FCS, if any, is not announced; none is assumed) |
//! | 201 | LINKTYPE_BLUETOOTH_HCI_H4_WITH_PHDR | direction (4), H4 packet type: an HCI event ([`hci`]) |
//! | 254 | LINKTYPE_BLUETOOTH_LINUX_MONITOR | adapter index (2), opcode (2): an HCI event ([`hci`]) |
//!
//! # nRF Sniffer for Bluetooth LE, protocol versions 1–3 (Wireshark `packet-nordic_ble.c`)
//!
//! | offset | bytes | field |
//! |---|---|---|
//! | 0 | 1 | board ID |
//! | 1 | 2 | v2/v3: payload length, LE (v1: header length 1, payload length 1) |
//! | 3 | 1 | protocol version |
//! | 4 | 2 | packet counter |
//! | 6 | 1 | packet ID: 0x06 EVENT_PACKET (v3: 0x02 ADV_PDU, 0x06 DATA_PDU) |
//! | 7 | 1 | event header length (10) |
//! | 8 | 1 | flags: 0x01 CRC OK, 0x02 direction, 0x04 encrypted, 0x08 MIC OK, bits 6..4 PHY (0 1M, 1 2M, 2 Coded), 0x80 RFU |
//! | 9 | 1 | channel index |
//! | 10 | 1 | RSSI, as −dBm |
//! | 11 | 2 | event counter |
//! | 13 | 4 | delta time (v3: timestamp), µs |
//! | 7 + event header length | … | the LE packet from the Access Address (on Coded PHY with the CI byte) |
//!
//! The payload length counts from offset 7 to the end of the record.
//! Version 0 (legacy `BE EF` marker) is not supported.
//!
//! # LINKTYPE_BLUETOOTH_LE_LL_WITH_PHDR (tcpdump.org link-type page; Wireshark `packet-btle_rf.c`)
//!
//! | offset | bytes | field |
//! |---|---|---|
//! | 0 | 1 | RF channel (0–39, RF numbering) |
//! | 1 | 1 | signal power, dBm (valid with flag 0x0002) |
//! | 2 | 1 | noise power, dBm (valid with flag 0x0004) |
//! | 3 | 1 | access address offenses (valid with 0x0020) |
//! | 4 | 4 | reference access address (valid with 0x0010) |
//! | 8 | 2 | flags: 0x0001 de-whitened, 0x0002 signal valid, 0x0004 noise valid, 0x0008 decrypted, 0x0010 ref. AA valid, 0x0020 AA offenses valid, 0x0040 channel aliased, 0x0380 PDU type, 0x0400 CRC checked, 0x0800 CRC valid, 0x1000 MIC checked, 0x2000 MIC valid, 0xC000 PHY (0 1M, 1 2M, 2 Coded) |
//! | 10 | … | the LE packet from the Access Address (no preamble) |

use super::{BlePhy, Reader, RemoteIdFrame, TransportError, ble, hci, radiotap, wifi};

/// The pcap link types this module reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum LinkType {
    /// 105: plain 802.11, no radio header.
    Ieee80211,
    /// 127: radiotap + 802.11.
    Ieee80211Radiotap,
    /// 251: BLE link layer from the Access Address, no pseudo-header.
    BluetoothLeLl,
    /// 256: BLE link layer behind a 10-byte pseudo-header.
    BluetoothLeLlWithPhdr,
    /// 272: nRF Sniffer for Bluetooth LE.
    NordicBle,
    /// 201: Bluetooth HCI H4 with a 4-byte direction header ([`hci`]).
    BluetoothHciH4WithPhdr,
    /// 254: Linux Bluetooth monitor, adapter index and opcode ([`hci`]).
    BluetoothLinuxMonitor,
}

impl LinkType {
    /// The link type of a pcap global header / pcapng interface block.
    pub const fn from_u32(value: u32) -> Option<Self> {
        match value {
            105 => Some(LinkType::Ieee80211),
            127 => Some(LinkType::Ieee80211Radiotap),
            251 => Some(LinkType::BluetoothLeLl),
            256 => Some(LinkType::BluetoothLeLlWithPhdr),
            272 => Some(LinkType::NordicBle),
            201 => Some(LinkType::BluetoothHciH4WithPhdr),
            254 => Some(LinkType::BluetoothLinuxMonitor),
            _ => None,
        }
    }

    /// The numeric link type.
    pub const fn as_u32(self) -> u32 {
        match self {
            LinkType::Ieee80211 => 105,
            LinkType::Ieee80211Radiotap => 127,
            LinkType::BluetoothLeLl => 251,
            LinkType::BluetoothLeLlWithPhdr => 256,
            LinkType::NordicBle => 272,
            LinkType::BluetoothHciH4WithPhdr => 201,
            LinkType::BluetoothLinuxMonitor => 254,
        }
    }
}

/// A BLE packet with its sniffer pseudo-header taken off.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BleCapture<'a> {
    /// The LE packet from the Access Address on (CI byte included on Coded PHY).
    pub link_layer: &'a [u8],
    /// What the sniffer says about the CRC (None when it does not say).
    pub crc_ok: Option<bool>,
    /// The PHY the sniffer reports (None when it does not say).
    pub phy: Option<BlePhy>,
    /// Channel: nRF Sniffer channel index, or LE_LL_WITH_PHDR RF channel.
    pub channel: Option<u8>,
    /// Received signal strength in dBm.
    pub rssi_dbm: Option<i8>,
    /// The packet has been de-whitened (always, except when LE_LL_WITH_PHDR says otherwise).
    pub dewhitened: bool,
}

mod nordic_field {
    pub const EVENT_HEADER_MIN_SIZE: usize = 10;
    pub const PACKET_ID_EVENT_PACKET: u8 = 0x06;
    pub const PACKET_ID_EVENT_PACKET_ADV_PDU: u8 = 0x02;
    pub const FLAG_CRC_OK: u8 = 0x01;
    pub const PHY_SHIFT: u8 = 4;
    pub const PHY_MASK: u8 = 0x07;
}

/// Strips the nRF Sniffer header (protocol versions 1, 2, 3).
// Inlined into `parse_remote_id`, which keeps only the packet, the PHY and
// the CRC flag: channel and RSSI are then never stored.
#[inline]
pub fn nordic(frame: &[u8]) -> Result<BleCapture<'_>, TransportError> {
    use nordic_field::*;
    // Protocol v2/v3 with a header that fits, in straight-line code (the
    // receive path's case); anything else is read field by field below,
    // which gives the same capture or says what is wrong.
    if let [_board, length_low, length_high, version @ (2 | 3), _, _, packet_id, rest @ ..] = frame
        && (*packet_id == PACKET_ID_EVENT_PACKET || (*version == 3 && *packet_id == PACKET_ID_EVENT_PACKET_ADV_PDU))
        && let Some(payload) = rest.get(..usize::from(u16::from_le_bytes([*length_low, *length_high])))
        && let [event_len, flags, channel, rssi_negated, ..] = *payload
        && usize::from(event_len) >= EVENT_HEADER_MIN_SIZE
        && let Some(link_layer) = payload.get(usize::from(event_len)..)
        && let Some(phy) = nordic_phy(flags)
    {
        return Ok(BleCapture {
            link_layer,
            crc_ok: Some(flags & FLAG_CRC_OK != 0),
            phy: Some(phy),
            channel: Some(channel),
            rssi_dbm: Some(i8::try_from(-i16::from(rssi_negated)).unwrap_or(i8::MIN)),
            dewhitened: true,
        });
    }
    nordic_field_by_field(frame)
}

/// The PHY of the nRF Sniffer flags byte; None for a reserved value.
const fn nordic_phy(flags: u8) -> Option<BlePhy> {
    use nordic_field::*;
    match (flags >> PHY_SHIFT) & PHY_MASK {
        0 => Some(BlePhy::Le1M),
        1 => Some(BlePhy::Le2M),
        2 => Some(BlePhy::Coded),
        _ => None,
    }
}

/// [`nordic`], one checked field at a time.
fn nordic_field_by_field(frame: &[u8]) -> Result<BleCapture<'_>, TransportError> {
    use nordic_field::*;
    let mut reader = Reader::new(frame);
    let _board = reader.u8("nRF Sniffer board ID")?;
    let [length_low, length_high] = reader.array::<2>("nRF Sniffer lengths")?;
    let version = reader.u8("nRF Sniffer protocol version")?;
    let payload_len = match version {
        // v1: header length (1), payload length (1).
        1 => usize::from(length_high),
        // v2, v3: payload length (2, LE).
        2 | 3 => usize::from(u16::from_le_bytes([length_low, length_high])),
        _ => {
            return Err(TransportError::UnsupportedVersion { what: "nRF Sniffer protocol", version });
        }
    };
    let _packet_counter = reader.u16_le("nRF Sniffer packet counter")?;
    let packet_id = reader.u8("nRF Sniffer packet ID")?;
    let is_packet =
        packet_id == PACKET_ID_EVENT_PACKET || (version == 3 && packet_id == PACKET_ID_EVENT_PACKET_ADV_PDU);
    if !is_packet {
        return Err(TransportError::UnsupportedValue { field: "nRF Sniffer packet ID", value: u32::from(packet_id) });
    }
    // The payload length covers everything after the 7-byte header.
    let payload = reader.take(payload_len, "nRF Sniffer payload")?;
    let mut event = Reader::new(payload);
    let event_len = usize::from(event.u8("nRF Sniffer event header length")?);
    if event_len < EVENT_HEADER_MIN_SIZE {
        return Err(TransportError::Truncated {
            what: "nRF Sniffer event header",
            needed: EVENT_HEADER_MIN_SIZE,
            have: event_len,
        });
    }
    let flags = event.u8("nRF Sniffer flags")?;
    let channel = event.u8("nRF Sniffer channel")?;
    let rssi_negated = event.u8("nRF Sniffer RSSI")?;
    // The rest of the event header (event counter, time) up to its length.
    let _rest_of_event_header = event.take(event_len - 4, "nRF Sniffer event header")?;
    let Some(phy) = nordic_phy(flags) else {
        let reserved = (flags >> PHY_SHIFT) & PHY_MASK;
        return Err(TransportError::UnsupportedValue { field: "nRF Sniffer PHY", value: u32::from(reserved) });
    };
    Ok(BleCapture {
        link_layer: event.rest(),
        crc_ok: Some(flags & FLAG_CRC_OK != 0),
        phy: Some(phy),
        channel: Some(channel),
        // Wireshark: "rssi = (-1) * (gint32) tvb_get_guint8(...)".
        rssi_dbm: Some(i8::try_from(-i16::from(rssi_negated)).unwrap_or(i8::MIN)),
        dewhitened: true,
    })
}

mod phdr_flag {
    pub const DEWHITENED: u16 = 0x0001;
    pub const SIGNAL_VALID: u16 = 0x0002;
    pub const CRC_CHECKED: u16 = 0x0400;
    pub const CRC_VALID: u16 = 0x0800;
    pub const PHY_SHIFT: u16 = 14;
}

/// Strips the LINKTYPE_BLUETOOTH_LE_LL_WITH_PHDR pseudo-header.
pub fn le_ll_phdr(frame: &[u8]) -> Result<BleCapture<'_>, TransportError> {
    use phdr_flag::*;
    let mut reader = Reader::new(frame);
    let rf_channel = reader.u8("LE_LL_WITH_PHDR RF channel")?;
    let signal = i8::from_le_bytes([reader.u8("LE_LL_WITH_PHDR signal power")?]);
    let _noise = reader.u8("LE_LL_WITH_PHDR noise power")?;
    let _offenses = reader.u8("LE_LL_WITH_PHDR access address offenses")?;
    let _reference_aa = reader.u32_le("LE_LL_WITH_PHDR reference access address")?;
    let flags = reader.u16_le("LE_LL_WITH_PHDR flags")?;
    // 0xC000: PHY, "0 = LE 1M, 1 = LE 2M, 2 = LE Coded, 3 = reserved".
    let phy = match flags >> PHY_SHIFT {
        0 => BlePhy::Le1M,
        1 => BlePhy::Le2M,
        2 => BlePhy::Coded,
        reserved => {
            return Err(TransportError::UnsupportedValue { field: "LE_LL_WITH_PHDR PHY", value: u32::from(reserved) });
        }
    };
    Ok(BleCapture {
        link_layer: reader.rest(),
        // "Fields with a corresponding Flags bit are only considered valid when the bit is set."
        crc_ok: (flags & CRC_CHECKED != 0).then_some(flags & CRC_VALID != 0),
        phy: Some(phy),
        channel: Some(rf_channel),
        rssi_dbm: (flags & SIGNAL_VALID != 0).then_some(signal),
        dewhitened: flags & DEWHITENED != 0,
    })
}

/// LINKTYPE_BLUETOOTH_LE_LL: no pseudo-header, nothing reported.
pub fn le_ll(frame: &[u8]) -> Result<BleCapture<'_>, TransportError> {
    Ok(BleCapture { link_layer: frame, crc_ok: None, phy: None, channel: None, rssi_dbm: None, dewhitened: true })
}

/// Strips whatever `link_type` puts in front of the frame and returns the
/// Remote ID frame it carries.
///
/// * BLE: the PHY comes from the pseudo-header; link type 251 reports none,
///   so the uncoded layout (no CI byte) is used and [`RemoteIdFrame::phy`] is
///   None. `crc_ok` is the CRC computed over the packet when its CRC bytes
///   are there, otherwise what the sniffer reported.
/// * Wi-Fi: radiotap is removed (with the FCS, which sets `crc_ok`); NAN
///   sync beacons and other frames give `Ok(None)`.
///
/// ```
/// use ridx::transport::sniffer::{self, LinkType};
/// use ridx::transport::{BlePhy, ble};
/// use ridx::{Location, Message};
///
/// // A legacy advertisement as LINKTYPE_BLUETOOTH_LE_LL_WITH_PHDR records it:
/// // RF channel 37, signal −60 dBm, flags de-whitened | signal valid | CRC checked and valid, LE 1M.
/// let message = Message::from(Location::default()).encode();
/// let mut air = [0u8; 64];
/// let n = ble::build_legacy([0xC0, 1, 2, 3, 4, 5], 0, &message, &mut air)?;
/// let mut record = vec![37, (-60i8) as u8, 0, 0, 0, 0, 0, 0];
/// record.extend(0x0C03u16.to_le_bytes());
/// record.extend_from_slice(&air[..n]);
/// let frame = sniffer::parse_remote_id(LinkType::BluetoothLeLlWithPhdr, &record)?.expect("Remote ID");
/// assert_eq!((frame.phy, frame.payload), (Some(BlePhy::Le1M), &message[..]));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn parse_remote_id(link_type: LinkType, frame: &[u8]) -> Result<Option<RemoteIdFrame<'_>>, TransportError> {
    let capture = match link_type {
        LinkType::Ieee80211 => return wifi::parse_remote_id(frame),
        LinkType::Ieee80211Radiotap => {
            let (info, ieee80211) = radiotap::parse(frame)?;
            // The result is amended where it lies rather than rebuilt field
            // by field, so it can be written straight into the caller's.
            let mut result = wifi::parse_remote_id(ieee80211);
            if let Ok(Some(remote_id)) = &mut result {
                remote_id.crc_ok = info.fcs_ok;
            }
            return result;
        }
        LinkType::BluetoothLeLl => le_ll(frame)?,
        LinkType::BluetoothLeLlWithPhdr => le_ll_phdr(frame)?,
        LinkType::NordicBle => nordic(frame)?,
        LinkType::BluetoothHciH4WithPhdr => return hci::parse_h4_with_phdr(frame).map(|f| f.map(|f| f.frame)),
        LinkType::BluetoothLinuxMonitor => return hci::parse_linux_monitor(frame).map(|f| f.map(|f| f.frame)),
    };
    if !capture.dewhitened {
        return Err(TransportError::UnsupportedValue { field: "LE_LL_WITH_PHDR de-whitened flag", value: 0 });
    }
    let layout_phy = capture.phy.unwrap_or(BlePhy::Le1M);
    let mut result = ble::parse_link_layer(capture.link_layer, layout_phy);
    if let Ok(Some(remote_id)) = &mut result {
        remote_id.phy = capture.phy;
        remote_id.crc_ok = remote_id.crc_ok.or(capture.crc_ok);
    }
    result
}

#[cfg(test)]
mod tests {
    extern crate std;

    use super::*;
    use crate::transport::Transport;
    use proptest::prelude::*;
    use std::vec::Vec;

    fn hex(s: &str) -> Vec<u8> {
        let s: std::string::String = s.chars().filter(|c| !c.is_whitespace()).collect();
        (0..s.len()).step_by(2).map(|i| u8::from_str_radix(&s[i..i + 2], 16).unwrap()).collect()
    }

    /// The synthetic nRF Sniffer v3 frame of TRANSPORTS.md (CRC faked as 000000).
    const SYNTHETIC: &str = "033800030100020a012540000039300000 d6be898e 4225 112233445566 \
        1e16faff0d5a 021e6a4d544c53703576587c77694a36000000000000000000 000000";

    #[test]
    fn nordic_v3_synthetic_frame() {
        let frame = hex(SYNTHETIC);
        let capture = nordic(&frame).unwrap();
        assert_eq!(capture.link_layer, &frame[17..]);
        assert_eq!(capture.crc_ok, Some(true), "the sniffer's flag says CRC OK");
        assert_eq!(capture.phy, Some(BlePhy::Le1M));
        assert_eq!(capture.channel, Some(37));
        assert_eq!(capture.rssi_dbm, Some(-64));
        let remote_id = parse_remote_id(LinkType::NordicBle, &frame).unwrap().unwrap();
        assert_eq!(remote_id.transport, Transport::BleLegacy);
        assert_eq!(remote_id.counter, 90);
        assert_eq!(&remote_id.payload[..2], &[0x02, 0x1e]);
        // The bytes' own CRC wins over the flag: 000000 is not the CRC.
        assert_eq!(remote_id.crc_ok, Some(false));
    }

    #[test]
    fn nordic_coded_phy_keeps_the_ci_byte() {
        let mut ll = [0u8; 300];
        let pack = [0xF0, 0x19, 0x00];
        let len = ble::build_extended(
            BlePhy::Coded,
            [1, 2, 3, 4, 5, 6],
            0x0001,
            &ble::ExtendedHeaderFields::default(),
            3,
            &pack,
            &mut ll,
        )
        .unwrap();
        let mut frame = hex("03 0000 03 0100 02 0a 21 25 40 0000 39300000");
        let payload_len = (10 + len) as u16;
        frame[1..3].copy_from_slice(&payload_len.to_le_bytes());
        frame.extend_from_slice(&ll[..len]);
        let capture = nordic(&frame).unwrap();
        assert_eq!(capture.phy, Some(BlePhy::Coded));
        let remote_id = parse_remote_id(LinkType::NordicBle, &frame).unwrap().unwrap();
        assert_eq!(remote_id.transport, Transport::BleExtended);
        assert_eq!(remote_id.phy, Some(BlePhy::Coded));
        assert_eq!(remote_id.payload, &pack[..]);
        assert_eq!(remote_id.crc_ok, Some(true));
    }

    #[test]
    fn nordic_rejects_what_it_cannot_read() {
        let mut frame = hex(SYNTHETIC);
        frame[3] = 4;
        assert_eq!(
            nordic(&frame),
            Err(TransportError::UnsupportedVersion { what: "nRF Sniffer protocol", version: 4 })
        );
        let mut frame = hex(SYNTHETIC);
        frame[6] = 0x0E; // PING_RESP
        assert!(matches!(nordic(&frame), Err(TransportError::UnsupportedValue { .. })));
        let mut frame = hex(SYNTHETIC);
        frame[1] = 0x60; // payload length past the end
        assert!(matches!(nordic(&frame), Err(TransportError::Truncated { .. })));
        let mut frame = hex(SYNTHETIC);
        frame[8] = 0x31; // PHY 3 is reserved
        assert!(matches!(nordic(&frame), Err(TransportError::UnsupportedValue { .. })));
    }

    #[test]
    fn le_ll_phdr_flags() {
        let ll = &hex(SYNTHETIC)[17..];
        let mut frame = hex("25 c0 a0 00 d6be898e 0300");
        frame.extend_from_slice(ll);
        let capture = le_ll_phdr(&frame).unwrap();
        assert_eq!(capture.crc_ok, None, "CRC not checked");
        assert_eq!(capture.rssi_dbm, Some(-64));
        assert_eq!(capture.phy, Some(BlePhy::Le1M));
        assert_eq!(capture.link_layer, ll);
        frame[8..10].copy_from_slice(&(0x0001u16 | 0x0400 | 0x0800 | 0x4000).to_le_bytes());
        let capture = le_ll_phdr(&frame).unwrap();
        assert_eq!(capture.crc_ok, Some(true));
        assert_eq!(capture.rssi_dbm, None);
        assert_eq!(capture.phy, Some(BlePhy::Le2M));
        frame[8..10].copy_from_slice(&0x0000u16.to_le_bytes());
        assert!(matches!(
            parse_remote_id(LinkType::BluetoothLeLlWithPhdr, &frame),
            Err(TransportError::UnsupportedValue { .. })
        ));
        frame[8..10].copy_from_slice(&0xC001u16.to_le_bytes());
        assert!(matches!(le_ll_phdr(&frame), Err(TransportError::UnsupportedValue { .. })));
    }

    #[test]
    fn le_ll_has_no_phy() {
        let ll = &hex(SYNTHETIC)[17..];
        let remote_id = parse_remote_id(LinkType::BluetoothLeLl, ll).unwrap().unwrap();
        assert_eq!(remote_id.phy, None);
        assert_eq!(remote_id.counter, 90);
    }

    #[test]
    fn link_type_numbers() {
        for link_type in [
            LinkType::Ieee80211,
            LinkType::Ieee80211Radiotap,
            LinkType::BluetoothLeLl,
            LinkType::BluetoothLeLlWithPhdr,
            LinkType::NordicBle,
        ] {
            assert_eq!(LinkType::from_u32(link_type.as_u32()), Some(link_type));
        }
        assert_eq!(LinkType::from_u32(1), None);
    }

    proptest! {
        #[test]
        fn arbitrary_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
            let _ = nordic(&bytes);
            let _ = le_ll_phdr(&bytes);
            let _ = le_ll(&bytes);
            for link_type in [105u32, 127, 251, 256, 272] {
                let _ = parse_remote_id(LinkType::from_u32(link_type).unwrap(), &bytes);
            }
            // Behind a valid nRF Sniffer v3 header, so the BLE parser is reached.
            let mut frame = hex("03 0000 03 0100 02 0a 01 25 40 0000 39300000");
            let payload_len = (10 + bytes.len()) as u16;
            frame[1..3].copy_from_slice(&payload_len.to_le_bytes());
            frame.extend_from_slice(&bytes);
            let _ = parse_remote_id(LinkType::NordicBle, &frame);
        }

        #[test]
        fn straight_line_nordic_agrees(bytes in proptest::collection::vec(any::<u8>(), 0..80), index in 0usize..63, value in any::<u8>()) {
            // The fast path gives what the field-by-field reader gives, errors
            // included: on random bytes, on the synthetic frame cut anywhere,
            // and with one byte of it changed.
            prop_assert_eq!(nordic(&bytes), nordic_field_by_field(&bytes));
            let frame = hex(SYNTHETIC);
            for cut in 0..=frame.len() {
                prop_assert_eq!(nordic(&frame[..cut]), nordic_field_by_field(&frame[..cut]));
            }
            for i in [0, 1, 2, 3, 6, 7, 8, 10, index] {
                let mut mutated = frame.clone();
                mutated[i] = value;
                prop_assert_eq!(nordic(&mutated), nordic_field_by_field(&mutated));
            }
        }

        #[test]
        fn mutated_synthetic_frames_never_panic(index in 0usize..63, value in any::<u8>()) {
            let frame = hex(SYNTHETIC);
            for cut in 0..=frame.len() {
                let _ = parse_remote_id(LinkType::NordicBle, &frame[..cut]);
            }
            // The payload length (1, 2), event header length (7), PDU length (22), AD length (29).
            for i in [1, 2, 7, 22, 29, index] {
                let mut mutated = frame.clone();
                mutated[i] = value;
                let _ = parse_remote_id(LinkType::NordicBle, &mutated);
            }
        }
    }
}
