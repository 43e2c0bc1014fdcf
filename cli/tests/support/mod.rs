//! Captures built record by record for the streaming tests and benchmark:
//! pcap (link type 251, BLE link layer) of BLE legacy advertisements, each
//! carrying one Remote ID message.

#![allow(dead_code)] // each test uses its own part

use ridx::transport::ble;

/// The BLE link-layer link type (LINKTYPE_BLUETOOTH_LE_LL).
pub const LINKTYPE_BLE_LL: u32 = 251;

/// A pcap global header (µs timestamps, little-endian) for `link_type`.
pub fn pcap_header(link_type: u32) -> Vec<u8> {
    let mut out = Vec::new();
    out.extend(0xA1B2_C3D4u32.to_le_bytes());
    out.extend([2u16, 4].iter().flat_map(|v| v.to_le_bytes()));
    out.extend([0u32, 0, 65535, link_type].iter().flat_map(|v| v.to_le_bytes()));
    out
}

/// One pcap record holding `data`, stamped `time` seconds.
pub fn pcap_record(time: f64, data: &[u8]) -> Vec<u8> {
    let seconds = time.floor();
    let micros = ((time - seconds) * 1e6).round().min(999_999.0);
    let mut out = Vec::new();
    let n = data.len() as u32;
    out.extend([seconds as u32, micros as u32, n, n].iter().flat_map(|v| v.to_le_bytes()));
    out.extend_from_slice(data);
    out
}

/// A BLE legacy advertisement from `address` carrying `message`.
pub fn ble_legacy(address: [u8; 6], counter: u8, message: &[u8; 25]) -> Vec<u8> {
    let mut air = [0u8; 64];
    let n = ble::build_legacy(address, counter, message, &mut air).expect("a legacy advertisement");
    air[..n].to_vec()
}

/// The pcap record of a BLE legacy advertisement.
pub fn ble_record(time: f64, address: [u8; 6], counter: u8, message: &[u8; 25]) -> Vec<u8> {
    pcap_record(time, &ble_legacy(address, counter, message))
}

/// Reads `child`'s stdout lines on a thread; each arrives on the channel.
pub fn lines_of(stdout: std::process::ChildStdout) -> std::sync::mpsc::Receiver<String> {
    use std::io::BufRead;
    let (send, receive) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        for line in std::io::BufReader::new(stdout).lines() {
            let Ok(line) = line else { break };
            if send.send(line).is_err() {
                break;
            }
        }
    });
    receive
}
