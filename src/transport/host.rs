//! Remote ID frames from what a host's radio stack hands a program, rather
//! than from the air: BLE advertising data or the Open Drone ID service data
//! alone (what BlueZ, bleak or Android's scan callback report), and an
//! 802.11 vendor-specific element (what scapy's `Dot11Elt` holds).
//!
//! | input | bytes | payload |
//! |---|---|---|
//! | [`ble_advertising_data`] | AD structures (`len 16 FA FF 0D counter payload`, …) | one message, or a pack |
//! | [`ble_service_data`] | the service data of UUID 0xFFFA: `0D counter payload` | one message, or a pack |
//! | [`wifi_vendor_element`] | `DD len FA 0B BC 0D counter pack`, or the body after `DD len` | a pack |
//!
//! A host stack has already checked the CRC or FCS and does not say which
//! advertising PDU carried the data, so [`RemoteIdFrame::crc_ok`] and
//! [`RemoteIdFrame::phy`] are `None`; the transport is told by the payload:
//! a pack (type 0xF) is BLE 5 extended advertising, a single message BLE 4
//! legacy advertising.

use super::ble::{OPEN_DRONE_ID_APP_CODE, find_open_drone_id_service_data};
use super::wifi::{ASD_STAN_OUI, ODID_OUI_TYPE, PARROT_OUI, VENDOR_SPECIFIC_IE};
use super::{MESSAGE_PACK_TYPE, MESSAGE_SIZE, Reader, RemoteIdFrame, Transport, TransportError, trim_message_pack};

/// The Remote ID frame in BLE advertising data (AD structures, as a host's
/// advertising report or a scan record holds them), from the transmitter
/// at `address` (display order). `Ok(None)`: no Open Drone ID service data.
///
/// ```
/// use ridx::transport::{Transport, host};
/// use ridx::{Location, Message};
///
/// let message = Message::from(Location::default()).encode();
/// let mut adv_data = vec![30, 0x16, 0xFA, 0xFF, 0x0D, 7]; // length, service data, UUID 0xFFFA, app code, counter
/// adv_data.extend_from_slice(&message);
/// let frame = host::ble_advertising_data([0xC0, 1, 2, 3, 4, 5], &adv_data)?.expect("Remote ID");
/// assert_eq!((frame.transport, frame.counter, frame.payload), (Transport::BleLegacy, 7, &message[..]));
/// # Ok::<(), ridx::transport::TransportError>(())
/// ```
pub fn ble_advertising_data(address: [u8; 6], adv_data: &[u8]) -> Result<Option<RemoteIdFrame<'_>>, TransportError> {
    match find_open_drone_id_service_data(adv_data)? {
        Some(counter_and_payload) => counter_and_payload_frame(address, counter_and_payload).map(Some),
        None => Ok(None),
    }
}

/// The Remote ID frame in the service data of UUID 0xFFFA (the bytes after
/// the UUID: application code 0x0D, counter, payload), as bleak's
/// `AdvertisementData.service_data` gives it. `Ok(None)`: another
/// application code.
pub fn ble_service_data(address: [u8; 6], service_data: &[u8]) -> Result<Option<RemoteIdFrame<'_>>, TransportError> {
    match service_data {
        // F3411-22a 5.4.6.1 (Table 4): the service data starts with the Open
        // Drone ID application code 0x0D, then the message counter.
        [OPEN_DRONE_ID_APP_CODE, counter_and_payload @ ..] => {
            counter_and_payload_frame(address, counter_and_payload).map(Some)
        }
        [] => Err(TransportError::Truncated { what: "service data application code", needed: 1, have: 0 }),
        _ => Ok(None),
    }
}

/// The Remote ID frame in an 802.11 vendor-specific element: the whole
/// element (`DD len OUI type counter pack`) or its body after the length
/// (scapy's `Dot11Elt(ID=221).info`), from the transmitter at `address`.
/// `Ok(None)`: another OUI or OUI type.
///
/// ```
/// use ridx::transport::{Transport, host};
/// use ridx::{Location, Message, MessagePack};
///
/// let pack = MessagePack::new(&[Message::from(Location::default())])?.encode();
/// let mut body = vec![0xFA, 0x0B, 0xBC, 0x0D, 3]; // ASD-STAN OUI, type 0x0D, counter
/// body.extend_from_slice(pack.as_bytes());
/// let frame = host::wifi_vendor_element([2, 0, 0, 0, 0, 1], &body)?.expect("Remote ID");
/// assert_eq!((frame.transport, frame.counter, frame.payload), (Transport::WifiBeacon, 3, pack.as_bytes()));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn wifi_vendor_element(address: [u8; 6], element: &[u8]) -> Result<Option<RemoteIdFrame<'_>>, TransportError> {
    // The whole element: ID 221 and a length that covers the rest exactly.
    // A body cannot start so: its first byte is an OUI's, and neither Remote
    // ID OUI starts with 0xDD.
    let body = match element {
        [VENDOR_SPECIFIC_IE, length, body @ ..] if usize::from(*length) == body.len() => body,
        [VENDOR_SPECIFIC_IE, length, body @ ..] => {
            return Err(TransportError::BadLength {
                field: "element length",
                value: usize::from(*length),
                max: body.len(),
            });
        }
        body => body,
    };
    match body {
        // TRANSPORTS.md: `DD len FA 0B BC 0D counter pack…` (or OUI 90:3A:E6).
        [a, b, c, ODID_OUI_TYPE, counter_and_pack @ ..]
            if [*a, *b, *c] == ASD_STAN_OUI || [*a, *b, *c] == PARROT_OUI =>
        {
            let mut data = Reader::new(counter_and_pack);
            let counter = data.u8("message counter")?;
            let pack = trim_message_pack(data.rest())?;
            Ok(Some(RemoteIdFrame {
                transport: Transport::WifiBeacon,
                address,
                counter,
                payload: pack,
                phy: None,
                crc_ok: None,
            }))
        }
        _ => Ok(None),
    }
}

/// Counter and payload: a pack (BLE 5 extended) trimmed to its length, or
/// one 25-byte message (BLE 4 legacy).
fn counter_and_payload_frame(
    address: [u8; 6],
    counter_and_payload: &[u8],
) -> Result<RemoteIdFrame<'_>, TransportError> {
    let mut data = Reader::new(counter_and_payload);
    let counter = data.u8("message counter")?;
    let rest = data.rest();
    let is_pack = rest.first().is_some_and(|b| b >> 4 == MESSAGE_PACK_TYPE);
    let (transport, payload) = if is_pack {
        // F3411-22a 5.4.6.3: BT5 extended advertising carries a message pack.
        (Transport::BleExtended, trim_message_pack(rest)?)
    } else {
        // TRANSPORTS.md, BLE legacy: "one 25-byte ODID message, never a pack".
        (Transport::BleLegacy, Reader::new(rest).take(MESSAGE_SIZE, "Open Drone ID message")?)
    };
    Ok(RemoteIdFrame { transport, address, counter, payload, phy: None, crc_ok: None })
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// A Location of zeros (type 1, version 2), as bytes: the transport layer builds no messages.
    const LOCATION: [u8; MESSAGE_SIZE] = {
        let mut m = [0u8; MESSAGE_SIZE];
        m[0] = 0x12;
        m
    };

    /// A pack of that one Location: header `F2 19 01`, then the message.
    fn pack() -> std::vec::Vec<u8> {
        let mut p = std::vec![0xF2, 0x19, 1];
        p.extend_from_slice(&LOCATION);
        p
    }

    #[test]
    fn service_data_and_advertising_data_give_the_same_frame() {
        let mut service = std::vec![OPEN_DRONE_ID_APP_CODE, 9];
        service.extend_from_slice(&LOCATION);
        let from_service = ble_service_data([1; 6], &service).unwrap().unwrap();
        let mut adv = std::vec![(service.len() + 3) as u8, 0x16, 0xFA, 0xFF];
        adv.extend_from_slice(&service);
        assert_eq!(ble_advertising_data([1; 6], &adv).unwrap(), Some(from_service));
        assert_eq!((from_service.transport, from_service.counter), (Transport::BleLegacy, 9));
        assert_eq!(from_service.payload, &LOCATION[..]);
        // A message cut short is an error, another application code is no frame.
        assert!(ble_service_data([1; 6], &service[..20]).is_err());
        assert_eq!(ble_service_data([1; 6], &[0x0E, 1, 2]).unwrap(), None);
    }

    #[test]
    fn a_pack_in_service_data_is_extended_advertising_trimmed() {
        let mut service = std::vec![OPEN_DRONE_ID_APP_CODE, 1];
        service.extend_from_slice(&pack());
        service.extend_from_slice(&[0; 25]); // padding a transmitter appended
        let frame = ble_service_data([2; 6], &service).unwrap().unwrap();
        assert_eq!((frame.transport, frame.payload), (Transport::BleExtended, &pack()[..]));
    }

    #[test]
    fn a_vendor_element_reads_whole_or_as_its_body() {
        let mut body = std::vec![0xFA, 0x0B, 0xBC, 0x0D, 4];
        body.extend_from_slice(&pack());
        let mut whole = std::vec![VENDOR_SPECIFIC_IE, body.len() as u8];
        whole.extend_from_slice(&body);
        let frame = wifi_vendor_element([3; 6], &body).unwrap().unwrap();
        assert_eq!(wifi_vendor_element([3; 6], &whole).unwrap(), Some(frame));
        assert_eq!((frame.counter, frame.payload), (4, &pack()[..]));
        // A length that lies is refused; another vendor's element is no frame.
        whole[1] += 1;
        assert!(wifi_vendor_element([3; 6], &whole).is_err());
        assert_eq!(wifi_vendor_element([3; 6], &[0x50, 0x6F, 0x9A, 0x13, 0]).unwrap(), None);
    }

    proptest! {
        /// Arbitrary bytes never panic.
        #[test]
        fn arbitrary_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..300)) {
            let _ = ble_advertising_data([0; 6], &bytes);
            let _ = ble_service_data([0; 6], &bytes);
            let _ = wifi_vendor_element([0; 6], &bytes);
        }
    }
}
