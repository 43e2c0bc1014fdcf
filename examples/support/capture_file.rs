//! Capture files written by hand, for the examples: a classic pcap and a
//! pcapng of one interface, both little-endian, microsecond timestamps. The
//! library only reads captures; these are the few lines a test bench needs.
#![allow(dead_code)] // each example uses a part

/// A pcap file (magic 0xA1B2C3D4, version 2.4) of `link_type` holding
/// `frames` as (seconds, bytes).
pub fn pcap(link_type: u32, frames: &[(f64, Vec<u8>)]) -> Vec<u8> {
    let mut out = Vec::new();
    out.extend_from_slice(&0xA1B2_C3D4u32.to_le_bytes());
    out.extend_from_slice(&2u16.to_le_bytes());
    out.extend_from_slice(&4u16.to_le_bytes());
    out.extend_from_slice(&0i32.to_le_bytes()); // this zone
    out.extend_from_slice(&0u32.to_le_bytes()); // sigfigs
    out.extend_from_slice(&65535u32.to_le_bytes()); // snaplen
    out.extend_from_slice(&link_type.to_le_bytes());
    for (seconds, data) in frames {
        let micros = (seconds * 1e6).round() as u64;
        out.extend_from_slice(&((micros / 1_000_000) as u32).to_le_bytes());
        out.extend_from_slice(&((micros % 1_000_000) as u32).to_le_bytes());
        out.extend_from_slice(&(data.len() as u32).to_le_bytes());
        out.extend_from_slice(&(data.len() as u32).to_le_bytes());
        out.extend_from_slice(data);
    }
    out
}

/// A pcapng file: a section header, one interface of `link_type`, and an
/// enhanced packet block per frame.
pub fn pcapng(link_type: u16, frames: &[(f64, Vec<u8>)]) -> Vec<u8> {
    fn block(out: &mut Vec<u8>, block_type: u32, body: &[u8]) {
        let padded = body.len().next_multiple_of(4);
        let total = (12 + padded) as u32;
        out.extend_from_slice(&block_type.to_le_bytes());
        out.extend_from_slice(&total.to_le_bytes());
        out.extend_from_slice(body);
        out.resize(out.len() + padded - body.len(), 0);
        out.extend_from_slice(&total.to_le_bytes());
    }
    let mut out = Vec::new();
    let mut section = Vec::new();
    section.extend_from_slice(&0x1A2B_3C4Du32.to_le_bytes()); // byte-order magic
    section.extend_from_slice(&1u16.to_le_bytes());
    section.extend_from_slice(&0u16.to_le_bytes());
    section.extend_from_slice(&(-1i64).to_le_bytes()); // section length: not given
    block(&mut out, 0x0A0D_0D0A, &section);
    let mut interface = Vec::new();
    interface.extend_from_slice(&link_type.to_le_bytes());
    interface.extend_from_slice(&0u16.to_le_bytes());
    interface.extend_from_slice(&65535u32.to_le_bytes());
    block(&mut out, 1, &interface);
    for (seconds, data) in frames {
        let micros = (seconds * 1e6).round() as u64;
        let mut packet = Vec::new();
        packet.extend_from_slice(&0u32.to_le_bytes()); // interface 0
        packet.extend_from_slice(&((micros >> 32) as u32).to_le_bytes());
        packet.extend_from_slice(&(micros as u32).to_le_bytes());
        packet.extend_from_slice(&(data.len() as u32).to_le_bytes());
        packet.extend_from_slice(&(data.len() as u32).to_le_bytes());
        packet.extend_from_slice(data);
        block(&mut out, 6, &packet);
    }
    out
}

/// The 10-byte LINKTYPE_BLUETOOTH_LE_LL_WITH_PHDR pseudo-header in front of
/// `link_layer`: RF channel 37, signal −60 dBm (valid), de-whitened, CRC
/// checked and valid, `phy` (0 1M, 1 2M, 2 Coded).
pub fn le_ll_with_phdr(phy: u16, link_layer: &[u8]) -> Vec<u8> {
    let flags: u16 = 0x0001 | 0x0002 | 0x0400 | 0x0800 | (phy << 14);
    let mut out = vec![37, (-60i8) as u8, 0, 0, 0, 0, 0, 0];
    out.extend_from_slice(&flags.to_le_bytes());
    out.extend_from_slice(link_layer);
    out
}

/// An nRF Sniffer (protocol version 3, EVENT_PACKET) record around
/// `link_layer`: board 0, channel 37, RSSI −60 dBm, CRC OK, `phy` (0 1M,
/// 1 2M, 2 Coded).
pub fn nordic_ble(phy: u8, link_layer: &[u8]) -> Vec<u8> {
    let event_header = [10u8, 0x01 | (phy << 4), 37, 60, 0, 0, 0, 0, 0, 0];
    let payload_len = (event_header.len() + link_layer.len()) as u16;
    let mut out = vec![0];
    out.extend_from_slice(&payload_len.to_le_bytes());
    out.extend_from_slice(&[3, 0, 0, 0x06]);
    out.extend_from_slice(&event_header);
    out.extend_from_slice(link_layer);
    out
}
