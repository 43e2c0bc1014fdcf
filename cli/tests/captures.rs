//! `ridx capture` end to end.
//!
//! (a) Frames of every transport and PHY, built with the library's builders,
//!     wrapped in each link type's pseudo-header, written as pcap and as
//!     pcapng by `pcap-file`: every message comes back with its frame
//!     number, transport, address, counter, CRC verdict and bytes.
//! (b) Real captures against their truth files: the shared sample
//!     (`$RIDX_SHARED/captures`, else `../shared/captures` beside the
//!     repository) and every `*.pcap` / `*.pcapng` with a `*.truth.jsonl` in
//!     `$RIDX_CAPTURES`. They are not part of a clone, so these two tests are
//!     `#[ignore]`d with the reason (never a silent pass): run them with
//!     `cargo test -p ridx-cli --test captures -- --ignored`, which fails
//!     loudly when the files are absent. `.ci/run` runs them when
//!     `../shared` is there.

#[path = "../../tests/common/mod.rs"]
mod common;

use std::borrow::Cow;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

use common::c_fields::{c_fields, same_fields};
use pcap_file::pcap::{PcapHeader, PcapPacket, PcapWriter};
use pcap_file::pcapng::PcapNgWriter;
use pcap_file::pcapng::blocks::enhanced_packet::EnhancedPacketBlock;
use pcap_file::pcapng::blocks::interface_description::{InterfaceDescriptionBlock, InterfaceDescriptionOption};
use pcap_file::pcapng::blocks::simple_packet::SimplePacketBlock;
use pcap_file::{DataLink, Endianness, TsResolution};
use ridx::transport::ble::{self, ExtendedHeaderFields};
use ridx::transport::{BlePhy, radiotap, wifi};
use ridx::{Message, MessagePack};
use serde_json::Value;

// ---------------------------------------------------------------- helpers

fn hex(bytes: &[u8]) -> String {
    ridx::json::hex(bytes)
}

fn unhex(text: &str) -> Vec<u8> {
    ridx::json::parse_hex(text).expect("hex")
}

fn address_text(a: [u8; 6]) -> String {
    a.iter().map(|b| format!("{b:02x}")).collect::<Vec<_>>().join(":")
}

/// Runs `ridx capture [args] FILE`; returns the JSON lines, stderr and success.
fn ridx_capture(args: &[&str], file: &Path) -> (Vec<Value>, String, bool) {
    let out = Command::new(env!("CARGO_BIN_EXE_ridx")).arg("capture").args(args).arg(file).output().expect("run ridx");
    let stdout = String::from_utf8(out.stdout).unwrap();
    let lines = if args.contains(&"--aircraft") && !args.contains(&"--json") {
        vec![Value::String(stdout)]
    } else {
        let mut lines: Vec<Value> =
            stdout.lines().map(|l| serde_json::from_str(l).unwrap_or_else(|e| panic!("{e}: {l}"))).collect();
        if args.contains(&"--aircraft") && out.status.success() {
            // The scene's judgement ends the aircraft lines (cli/tests/trust.rs tests it).
            let scene = lines.pop().expect("the scene line");
            assert!(scene["scene"]["alarms"].is_array(), "{scene}");
        }
        lines
    };
    (lines, String::from_utf8(out.stderr).unwrap(), out.status.success())
}

fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("ridx-captures-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The library's example messages: Basic ID, Location, Auth page 0,
/// Self-ID, System, Operator ID.
fn messages() -> Vec<[u8; 25]> {
    ridx_cli::examples().into_iter().filter(|(_, b)| b.len() == 25).map(|(_, b)| b.try_into().unwrap()).collect()
}

fn pack_of(indices: &[usize]) -> Vec<u8> {
    let all = messages();
    let decoded: Vec<Message> = indices.iter().map(|&i| Message::decode(&all[i]).unwrap()).collect();
    MessagePack::new_lenient(&decoded).unwrap().encode().as_bytes().to_vec()
}

// --------------------------------------------------- link-layer wrappers

const LINKTYPE_IEEE802_11: u32 = 105;
const LINKTYPE_RADIOTAP: u32 = 127;
const LINKTYPE_BLE_LL: u32 = 251;
const LINKTYPE_BLE_LL_PHDR: u32 = 256;
const LINKTYPE_NORDIC_BLE: u32 = 272;
const LINKTYPE_ETHERNET: u32 = 1;

fn phy_code(phy: BlePhy) -> u8 {
    match phy {
        BlePhy::Le1M => 0,
        BlePhy::Le2M => 1,
        BlePhy::Coded => 2,
    }
}

/// nRF Sniffer for Bluetooth LE, protocol 3 (Wireshark `packet-nordic_ble.c`):
/// board, payload length (LE, from offset 7 on), version, packet counter,
/// packet ID 0x02 (ADV_PDU), event header of 10 bytes: length, flags (CRC
/// OK, PHY in bits 6..4), channel, RSSI, event counter, timestamp.
fn nordic(ll: &[u8], phy: BlePhy, channel: u8, counter: u16) -> Vec<u8> {
    let mut out = vec![0x03];
    out.extend_from_slice(&u16::try_from(10 + ll.len()).unwrap().to_le_bytes());
    out.push(3);
    out.extend_from_slice(&counter.to_le_bytes());
    out.push(0x02);
    out.push(10);
    out.push(0x01 | (phy_code(phy) << 4));
    out.extend_from_slice(&[channel, 60, 0, 0]);
    out.extend_from_slice(&12_345u32.to_le_bytes());
    out.extend_from_slice(ll);
    out
}

/// LINKTYPE_BLUETOOTH_LE_LL_WITH_PHDR: RF channel, signal, noise, AA
/// offenses, reference AA, flags (de-whitened, signal valid, CRC checked
/// and valid, PHY in bits 15..14).
fn le_ll_phdr(ll: &[u8], phy: BlePhy) -> Vec<u8> {
    let mut out = vec![12, (-55i8) as u8, 0x80, 0];
    out.extend_from_slice(&0x8E89_BED6u32.to_le_bytes());
    let flags: u16 = 0x0001 | 0x0002 | 0x0400 | 0x0800 | (u16::from(phy_code(phy)) << 14);
    out.extend_from_slice(&flags.to_le_bytes());
    out.extend_from_slice(ll);
    out
}

fn legacy(address: [u8; 6], counter: u8, message: &[u8; 25]) -> Vec<u8> {
    let mut out = [0u8; 64];
    let n = ble::build_legacy(address, counter, message, &mut out).unwrap();
    out[..n].to_vec()
}

fn extended(phy: BlePhy, address: [u8; 6], fields: &ExtendedHeaderFields<'_>, counter: u8, pack: &[u8]) -> Vec<u8> {
    let mut out = [0u8; 300];
    let n = ble::build_extended(phy, address, 0x1234, fields, counter, pack, &mut out).unwrap();
    out[..n].to_vec()
}

fn radiotap(ieee80211: &[u8], with_fcs: bool) -> Vec<u8> {
    let mut out = [0u8; 600];
    let n = radiotap::build(ieee80211, with_fcs, &mut out).unwrap();
    out[..n].to_vec()
}

fn beacon(mac: [u8; 6], counter: u8, pack: &[u8]) -> Vec<u8> {
    let mut out = [0u8; 600];
    let n = wifi::build_beacon(mac, b"RID-test", counter, pack, 0x0102_0304_0506, &mut out).unwrap();
    out[..n].to_vec()
}

fn nan(mac: [u8; 6], counter: u8, pack: &[u8]) -> Vec<u8> {
    let mut out = [0u8; 600];
    let n = wifi::build_nan_sdf(mac, wifi::DEFAULT_CLUSTER_ID, counter, pack, &mut out).unwrap();
    out[..n].to_vec()
}

// ------------------------------------------------------- the synthetic set

/// What `ridx capture` must print for a packet.
#[derive(Debug, Clone, PartialEq)]
struct Expect {
    transport: &'static str,
    address: String,
    counter: u8,
    crc_ok: Option<bool>,
    hex: String,
    /// Wi-Fi beacon mode: the management frame (`beacon`, `probe_response`, …).
    subtype: Option<&'static str>,
}

struct Packet {
    link_type: u32,
    data: Vec<u8>,
    /// None: a packet without Remote ID (it still takes a frame number).
    expect: Option<Expect>,
}

fn expect(
    transport: &'static str,
    address: [u8; 6],
    counter: u8,
    crc_ok: Option<bool>,
    payload: &[u8],
) -> Option<Expect> {
    let subtype = (transport == "wifi_beacon").then_some("beacon");
    Some(Expect { transport, address: address_text(address), counter, crc_ok, hex: hex(payload), subtype })
}

/// Every transport, PHY and link type, some with a bad CRC / FCS, with
/// packets that carry no Remote ID in between.
fn synthetic_packets() -> Vec<Packet> {
    let all = messages();
    let mut packets = Vec::new();
    let ble_a = [0xC1, 0x22, 0x33, 0x44, 0x55, 0x66];
    let ble_b = [0xD2, 0x01, 0x02, 0x03, 0x04, 0x05];
    let mac = [0x84, 0xCC, 0xA8, 0x60, 0x43, 0x24];

    // BLE legacy: one message per frame, under all three BLE link types.
    for (i, message) in all.iter().enumerate() {
        let counter = 250u8.wrapping_add(i as u8 * 3); // wraps
        let ll = legacy(ble_a, counter, message);
        let e = expect("ble_legacy", ble_a, counter, Some(true), message);
        let (link_type, data) = match i % 3 {
            0 => (LINKTYPE_NORDIC_BLE, nordic(&ll, BlePhy::Le1M, 37 + (i % 3) as u8, i as u16)),
            1 => (LINKTYPE_BLE_LL_PHDR, le_ll_phdr(&ll, BlePhy::Le1M)),
            _ => (LINKTYPE_BLE_LL, ll),
        };
        packets.push(Packet { link_type, data, expect: e });
    }

    // A legacy frame whose message was hit after the CRC was computed.
    let mut ll = legacy(ble_b, 7, &all[1]);
    ll[20] ^= 0x10;
    let mut hit = all[1];
    hit[2] ^= 0x10; // the message starts at offset 18 of the packet
    packets.push(Packet {
        link_type: LINKTYPE_NORDIC_BLE,
        data: nordic(&ll, BlePhy::Le1M, 38, 99),
        expect: expect("ble_legacy", ble_b, 7, Some(false), &hit),
    });

    // BLE extended on each PHY, with optional extended-header fields.
    let acad = [0x07, 0xFF, 0x01, 0x02, 0x03, 0x04, 0x05, 0x06];
    let headers = [
        ExtendedHeaderFields::default(),
        ExtendedHeaderFields { target_address: Some([1, 2, 3, 4, 5, 6]), tx_power: Some(-4), ..Default::default() },
        ExtendedHeaderFields { cte_info: Some(0x41), aux_ptr: Some([0x25, 0x10, 0x02]), ..Default::default() },
        ExtendedHeaderFields { sync_info: Some([0x5A; 18]), acad: &acad, ..Default::default() },
        ExtendedHeaderFields {
            target_address: Some([9, 8, 7, 6, 5, 4]),
            cte_info: Some(0x02),
            aux_ptr: Some([1, 2, 3]),
            sync_info: Some([0xA5; 18]),
            tx_power: Some(8),
            acad: &acad,
        },
    ];
    let packs: [&[usize]; 5] = [&[0, 1, 4, 5], &[1], &[0, 1, 2, 3, 4], &[1, 4], &[1, 2, 3]];
    let mut counter = 100u8;
    for phy in [BlePhy::Le1M, BlePhy::Le2M, BlePhy::Coded] {
        for (fields, indices) in headers.iter().zip(packs) {
            counter = counter.wrapping_add(1);
            let pack = pack_of(indices);
            let ll = extended(phy, ble_a, fields, counter, &pack);
            let e = expect("ble_extended", ble_a, counter, Some(true), &pack);
            packets.push(Packet { link_type: LINKTYPE_NORDIC_BLE, data: nordic(&ll, phy, 12, 0), expect: e.clone() });
            packets.push(Packet { link_type: LINKTYPE_BLE_LL_PHDR, data: le_ll_phdr(&ll, phy), expect: e.clone() });
            if !phy.is_coded() {
                // No pseudo-header: the uncoded layout is assumed.
                packets.push(Packet { link_type: LINKTYPE_BLE_LL, data: ll, expect: e });
            }
        }
    }
    // The capture's shape: 9 messages, no optional field.
    let nine = pack_of(&[0, 0, 1, 2, 2, 3, 4, 5, 2]);
    let ll = extended(BlePhy::Coded, ble_b, &ExtendedHeaderFields::default(), 0, &nine);
    packets.push(Packet {
        link_type: LINKTYPE_NORDIC_BLE,
        data: nordic(&ll, BlePhy::Coded, 3, 5),
        expect: expect("ble_extended", ble_b, 0, Some(true), &nine),
    });
    // Coded PHY with a corrupted CRC byte.
    let mut ll = extended(BlePhy::Coded, ble_b, &headers[1], 201, &pack_of(&[1]));
    let last = ll.len() - 1;
    ll[last] ^= 0xFF;
    packets.push(Packet {
        link_type: LINKTYPE_BLE_LL_PHDR,
        data: le_ll_phdr(&ll, BlePhy::Coded),
        expect: expect("ble_extended", ble_b, 201, Some(false), &pack_of(&[1])),
    });
    // A truncated BLE packet: malformed, no line.
    packets.push(Packet { link_type: LINKTYPE_BLE_LL, data: legacy(ble_a, 1, &all[0])[..20].to_vec(), expect: None });

    // Wi-Fi beacon and NAN, in radiotap with and without FCS, and bare 802.11.
    let mut sync = [0u8; 128];
    let n = wifi::build_nan_sync_beacon(mac, wifi::DEFAULT_CLUSTER_ID, 77, &mut sync).unwrap();
    packets.push(Packet { link_type: LINKTYPE_RADIOTAP, data: radiotap(&sync[..n], false), expect: None });
    let wifi_packs: [&[usize]; 4] = [&[5], &[1], &[0, 1, 2, 3, 4, 5], &[0, 1, 0, 1, 2, 2, 3, 4, 5]];
    for (i, indices) in wifi_packs.iter().enumerate() {
        let pack = pack_of(indices);
        let counter = 34 + i as u8;
        let frames = [("wifi_beacon", beacon(mac, counter, &pack)), ("wifi_nan", nan(mac, counter, &pack))];
        for (transport, frame) in frames {
            packets.push(Packet {
                link_type: LINKTYPE_RADIOTAP,
                data: radiotap(&frame, false),
                expect: expect(transport, mac, counter, None, &pack),
            });
            packets.push(Packet {
                link_type: LINKTYPE_RADIOTAP,
                data: radiotap(&frame, true),
                expect: expect(transport, mac, counter, Some(true), &pack),
            });
            packets.push(Packet {
                link_type: LINKTYPE_IEEE802_11,
                data: frame.clone(),
                expect: expect(transport, mac, counter, None, &pack),
            });
        }
    }
    // A beacon with a wrong FCS.
    let pack = pack_of(&[1, 4]);
    let mut bad = radiotap(&beacon(mac, 60, &pack), true);
    let last = bad.len() - 1;
    bad[last] ^= 0x01;
    packets.push(Packet {
        link_type: LINKTYPE_RADIOTAP,
        data: bad,
        expect: expect("wifi_beacon", mac, 60, Some(false), &pack),
    });
    // A probe response carrying the beacon's vendor IE (FC 0x50, DA the prober).
    let pack = pack_of(&[0, 1]);
    let mut probe_response = beacon(mac, 61, &pack);
    probe_response[0] = 0x50;
    probe_response[4..10].copy_from_slice(&[0x02, 0x11, 0x22, 0x33, 0x44, 0x55]);
    packets.push(Packet {
        link_type: LINKTYPE_RADIOTAP,
        data: radiotap(&probe_response, true),
        expect: expect("wifi_beacon", mac, 61, Some(true), &pack)
            .map(|e| Expect { subtype: Some("probe_response"), ..e }),
    });
    // A link type the reader does not know.
    packets.push(Packet { link_type: LINKTYPE_ETHERNET, data: vec![0xFF; 60], expect: None });
    packets
}

/// Checks `ridx capture` output against the packets, numbered from 1 in
/// file order, and each line's decoded message against its hex.
fn check_output(lines: &[Value], packets: &[&Packet], times: &[Option<f64>], what: &str) {
    let expected: Vec<(u64, &Expect)> =
        packets.iter().enumerate().filter_map(|(i, p)| p.expect.as_ref().map(|e| (i as u64 + 1, e))).collect();
    assert_eq!(lines.len(), expected.len(), "{what}: one line per Remote ID frame");
    for (line, (frame, e)) in lines.iter().zip(&expected) {
        let context = format!("{what} frame {frame}");
        let keys: Vec<&str> = line.as_object().unwrap().keys().map(String::as_str).collect();
        // The documented order (serde_json's preserve_order keeps it in `Value`).
        let mut documented = vec!["frame", "time", "transport", "address", "counter", "crc_ok", "hex", "message"];
        if let Some(subtype) = e.subtype {
            documented.insert(3, "subtype");
            assert_eq!(line["subtype"], subtype, "{context}");
        }
        assert_eq!(keys, documented, "{context}");
        assert_eq!(line["frame"], *frame, "{context}");
        assert_eq!(line["transport"], e.transport, "{context}");
        assert_eq!(line["address"], e.address, "{context}");
        assert_eq!(line["counter"], e.counter, "{context}");
        assert_eq!(line["crc_ok"].as_bool(), e.crc_ok, "{context}");
        assert_eq!(line["hex"], e.hex, "{context}");
        match times[*frame as usize - 1] {
            Some(t) => assert!((line["time"].as_f64().unwrap() - t).abs() < 1e-6, "{context}: {}", line["time"]),
            None => assert!(line["time"].is_null(), "{context}"),
        }
        // The message is the payload decoded as `ridx decode` does.
        let (decoded, _) = ridx_cli::decode_line(&e.hex, false);
        assert_eq!(line["message"], serde_json::from_str::<Value>(&decoded).unwrap(), "{context}");
        let bytes = unhex(&e.hex);
        if e.transport == "ble_legacy" {
            assert_ne!(line["message"]["message_type"], "message_pack", "{context}");
        } else {
            assert_eq!(line["message"]["messages"].as_array().unwrap().len(), usize::from(bytes[2]), "{context}");
        }
    }
}

fn ts(seconds: f64) -> Duration {
    Duration::from_secs_f64(seconds)
}

#[test]
fn synthetic_frames_through_pcap_files() {
    let packets = synthetic_packets();
    let dir = temp_dir("pcap");
    let mut link_types: Vec<u32> = packets.iter().map(|p| p.link_type).collect();
    link_types.sort_unstable();
    link_types.dedup();
    for (n, link_type) in link_types.iter().enumerate() {
        let ours: Vec<&Packet> = packets.iter().filter(|p| p.link_type == *link_type).collect();
        // Alternate byte order and timestamp resolution between files.
        let (endianness, ts_resolution) = if n % 2 == 0 {
            (Endianness::Little, TsResolution::MicroSecond)
        } else {
            (Endianness::Big, TsResolution::NanoSecond)
        };
        let header =
            PcapHeader { datalink: DataLink::from(*link_type), endianness, ts_resolution, ..Default::default() };
        let path = dir.join(format!("link{link_type}.pcap"));
        let mut writer = PcapWriter::with_header(std::fs::File::create(&path).unwrap(), header).unwrap();
        let mut times = Vec::new();
        for (i, p) in ours.iter().enumerate() {
            let t = 1_700_000_000.0 + i as f64 * 0.25 + 0.000_125;
            times.push(Some(t));
            writer.write_packet(&PcapPacket::new(ts(t), p.data.len() as u32, &p.data)).unwrap();
        }
        drop(writer);
        let (lines, stderr, ok) = ridx_capture(&[], &path);
        assert!(ok, "{stderr}");
        check_output(&lines, &ours, &times, &format!("link type {link_type} pcap"));
        assert!(stderr.contains(&format!("{} packets", ours.len())), "{stderr}");
        // `-` reads the same capture from standard input.
        let piped = Command::new(env!("CARGO_BIN_EXE_ridx"))
            .args(["capture", "-"])
            .stdin(std::fs::File::open(&path).unwrap())
            .output()
            .unwrap();
        assert!(piped.status.success(), "{}", String::from_utf8_lossy(&piped.stderr));
        let piped: Vec<Value> =
            String::from_utf8(piped.stdout).unwrap().lines().map(|l| serde_json::from_str(l).unwrap()).collect();
        assert_eq!(piped, lines, "link type {link_type}: `ridx capture -` < file");
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn synthetic_frames_through_one_pcapng_file() {
    let packets = synthetic_packets();
    let dir = temp_dir("pcapng");
    let path = dir.join("all.pcapng");
    let mut writer = PcapNgWriter::new(std::fs::File::create(&path).unwrap()).unwrap();
    // One interface per link type, each with another timestamp resolution:
    // the default (µs), 10^-9, 2^-20 and 10^-3.
    let mut link_types: Vec<u32> = packets.iter().map(|p| p.link_type).collect();
    link_types.sort_unstable();
    link_types.dedup();
    let resolutions: [Option<u8>; 4] = [None, Some(9), Some(0x80 | 20), Some(3)];
    let units = |r: Option<u8>| match r {
        None => 1e6,
        Some(code) if code & 0x80 != 0 => 2f64.powi(i32::from(code & 0x7F)),
        Some(code) => 10f64.powi(i32::from(code)),
    };
    for (n, link_type) in link_types.iter().enumerate() {
        let options = resolutions[n % 4].map(InterfaceDescriptionOption::IfTsResol).into_iter().collect();
        writer
            .write_pcapng_block(InterfaceDescriptionBlock { linktype: DataLink::from(*link_type), snaplen: 0, options })
            .unwrap();
    }
    let mut times = Vec::new();
    let mut order = Vec::new();
    for (i, p) in packets.iter().enumerate() {
        let interface = link_types.iter().position(|l| *l == p.link_type).unwrap();
        // Interface 0 (the lowest link type) gets a Simple Packet Block now and then: no time.
        if interface == 0 && i % 2 == 0 {
            writer
                .write_pcapng_block(SimplePacketBlock {
                    original_len: p.data.len() as u32,
                    data: Cow::Borrowed(&p.data),
                })
                .unwrap();
            times.push(None);
        } else {
            let per_second = units(resolutions[interface % 4]);
            let raw = (1_650_000_000.0 + i as f64 * 0.125) * per_second;
            let raw = raw as u64;
            times.push(Some(raw as f64 / per_second));
            writer
                .write_pcapng_block(EnhancedPacketBlock {
                    interface_id: interface as u32,
                    // pcap-file writes the Duration's nanoseconds as the raw count.
                    timestamp: Duration::from_nanos(raw),
                    original_len: p.data.len() as u32,
                    data: Cow::Borrowed(&p.data),
                    options: vec![],
                })
                .unwrap();
        }
        order.push(p);
    }
    drop(writer);
    let (lines, stderr, ok) = ridx_capture(&[], &path);
    assert!(ok, "{stderr}");
    check_output(&lines, &order, &times, "pcapng");
    assert!(stderr.contains(&format!("{} packets", packets.len())), "{stderr}");
    assert!(stderr.contains("unknown link types: 1 (1)"), "{stderr}");
    let bad_crc = packets.iter().filter(|p| p.expect.as_ref().is_some_and(|e| e.crc_ok == Some(false))).count();
    assert_eq!(bad_crc, 3);
    assert!(stderr.contains(&format!("{bad_crc} with a bad CRC")), "{stderr}");

    // The tracker view of the same file: bad-CRC frames never reach it.
    let (aircraft, stderr, ok) = ridx_capture(&["--aircraft", "--json"], &path);
    assert!(ok, "{stderr}");
    assert!(!aircraft.is_empty());
    assert!(stderr.contains(&format!("{bad_crc} bad-CRC frames ignored")), "{stderr}");
    // Keys in the order written, message views as spec/README.md §9 has
    // them (`message_type` and `protocol_version` first), not sorted.
    let keys = |v: &Value| v.as_object().unwrap().keys().cloned().collect::<Vec<_>>();
    let summary = keys(&aircraft[0]);
    assert_eq!(&summary[..3], ["aircraft", "basic_ids", "transmitters"], "{summary:?}");
    let basic_id = keys(&aircraft[0]["basic_ids"][0]);
    assert_eq!(basic_id, ["message_type", "protocol_version", "ua_type", "id_type", "uas_id"]);
    let (table, _, ok) = ridx_capture(&["--aircraft"], &path);
    assert!(ok);
    assert!(table[0].as_str().unwrap().contains("ble_extended c1:22:33:44:55:66"), "{}", table[0]);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn refused_and_broken_files() {
    let dir = temp_dir("broken");
    // Not a capture.
    let path = dir.join("text.pcap");
    std::fs::write(&path, b"this is not a capture").unwrap();
    let (_, stderr, ok) = ridx_capture(&[], &path);
    assert!(!ok);
    assert!(stderr.contains("not a pcap, pcapng or btsnoop file"), "{stderr}");

    // A good frame, then a record cut short: the good one is printed, the
    // end is reported and the exit status says so.
    let all = messages();
    let frame = legacy([1, 2, 3, 4, 5, 6], 9, &all[1]);
    let mut bytes = Vec::new();
    let header = PcapHeader { datalink: DataLink::from(LINKTYPE_BLE_LL), ..Default::default() };
    let mut writer = PcapWriter::with_header(&mut bytes, header).unwrap();
    writer.write_packet(&PcapPacket::new(ts(1.0), frame.len() as u32, &frame)).unwrap();
    writer.write_packet(&PcapPacket::new(ts(2.0), frame.len() as u32, &frame)).unwrap();
    let path = dir.join("cut.pcap");
    std::fs::write(&path, &bytes[..bytes.len() - 5]).unwrap();
    let (lines, stderr, ok) = ridx_capture(&[], &path);
    assert!(!ok);
    assert_eq!(lines.len(), 1);
    assert!(stderr.contains("ends inside a record"), "{stderr}");

    // A packet over 64 KiB between two good ones: refused, numbered, skipped.
    let mut bytes = Vec::new();
    let header = PcapHeader {
        datalink: DataLink::from(LINKTYPE_BLE_LL),
        snaplen: 1 << 20,
        endianness: Endianness::Little,
        ..Default::default()
    };
    let mut writer = PcapWriter::with_header(&mut bytes, header).unwrap();
    let big = vec![0u8; 65 * 1024];
    writer.write_packet(&PcapPacket::new(ts(1.0), frame.len() as u32, &frame)).unwrap();
    writer.write_packet(&PcapPacket::new(ts(2.0), big.len() as u32, &big)).unwrap();
    writer.write_packet(&PcapPacket::new(ts(3.0), frame.len() as u32, &frame)).unwrap();
    let path = dir.join("big.pcap");
    std::fs::write(&path, &bytes).unwrap();
    let (lines, stderr, ok) = ridx_capture(&[], &path);
    assert!(ok, "{stderr}");
    assert_eq!(lines.iter().map(|l| l["frame"].as_u64().unwrap()).collect::<Vec<_>>(), [1, 3]);
    assert!(stderr.contains("frame 2: a record of 66560 bytes is larger than the 65536-byte limit"), "{stderr}");

    // A record claiming 1 GiB (little-endian, as the header says): refused
    // without reading it in; reading stops.
    let mut bytes = Vec::new();
    let mut writer = PcapWriter::with_header(&mut bytes, header).unwrap();
    writer.write_packet(&PcapPacket::new(ts(1.0), frame.len() as u32, &frame)).unwrap();
    bytes.extend_from_slice(&[0, 0, 0, 0, 0, 0, 0, 0]);
    bytes.extend_from_slice(&(1u32 << 30).to_le_bytes());
    bytes.extend_from_slice(&(1u32 << 30).to_le_bytes());
    bytes.extend(std::iter::repeat_n(0u8, 200_000));
    let path = dir.join("huge.pcap");
    std::fs::write(&path, &bytes).unwrap();
    let (lines, stderr, ok) = ridx_capture(&[], &path);
    assert!(!ok, "{stderr} {}", path.display());
    assert_eq!(lines.len(), 1);
    assert!(stderr.contains("frame 2: a record of 1073741824 bytes"), "{stderr}");
    std::fs::remove_dir_all(&dir).ok();
}

// ---------------------------------------------------------- truth files

/// Where the shared folder is: `$RIDX_SHARED`, else `../shared` beside the crate.
fn shared_dir() -> PathBuf {
    match std::env::var_os("RIDX_SHARED") {
        Some(dir) => PathBuf::from(dir),
        None => Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared"),
    }
}

/// Checks every line of a truth file against `ridx capture` of its capture;
/// returns the number of lines checked.
fn check_truth(capture: &Path, truth: &Path) -> usize {
    let (lines, stderr, ok) = ridx_capture(&[], capture);
    assert!(ok, "{}: {stderr}", capture.display());
    let mut ours: BTreeMap<u64, &Value> = BTreeMap::new();
    for line in &lines {
        assert!(ours.insert(line["frame"].as_u64().unwrap(), line).is_none(), "one Remote ID frame per packet");
    }
    let truth = std::fs::read_to_string(truth).unwrap();
    let mut checked = 0;
    let mut truth_frames = std::collections::BTreeSet::new();
    for row in truth.lines().filter(|l| !l.trim().is_empty()) {
        let row: Value = serde_json::from_str(row).unwrap();
        let frame = row["frame"].as_u64().unwrap();
        let context = format!("{} frame {frame} pack_index {}", capture.display(), row["pack_index"]);
        truth_frames.insert(frame);
        let line = ours.get(&frame).unwrap_or_else(|| panic!("{context}: no Remote ID frame found"));
        assert_eq!(line["transport"], row["transport"], "{context}");
        assert_eq!(line["counter"], row["counter"], "{context}");
        if let Some(crc_ok) = row.get("crc_ok") {
            assert_eq!(line["crc_ok"], *crc_ok, "{context}");
        }
        let our_bytes = unhex(line["hex"].as_str().unwrap());
        let message_hex = match row["pack_index"].as_u64() {
            None => {
                // A truth file may keep a pack's zero padding (BLE long range
                // sends 9 slots whatever n is); ours is cut to 3 + 25 n.
                let theirs = row["hex"].as_str().unwrap();
                let ours = line["hex"].as_str().unwrap();
                assert!(theirs.starts_with(ours), "{context}: ours {ours}, truth {theirs}");
                assert!(theirs[ours.len()..].bytes().all(|c| c == b'0'), "{context}: ours {ours}, truth {theirs}");
                ours.to_string()
            }
            Some(index) => {
                let start = 3 + 25 * (index as usize - 1);
                let ours = our_bytes.get(start..start + 25).unwrap_or_else(|| panic!("{context}: not in our pack"));
                assert_eq!(hex(ours), row["hex"].as_str().unwrap(), "{context}");
                hex(ours)
            }
        };
        // A message line: our decoding against the reference decoder's fields.
        if let Some(fields) = row["reference_decoder"].get("fields") {
            let bytes: [u8; 25] = unhex(&message_hex).try_into().unwrap();
            let message = Message::decode(&bytes).unwrap_or_else(|e| panic!("{context}: {e}"));
            assert_eq!(message.message_type().code(), row["msg_type"].as_u64().unwrap() as u8, "{context}");
            same_fields(fields, &c_fields(&message), &context);
        }
        checked += 1;
    }
    let extra: Vec<_> = ours.keys().filter(|f| !truth_frames.contains(f)).collect();
    assert!(extra.is_empty(), "{}: Remote ID frames not in the truth file: {extra:?}", capture.display());
    checked
}

#[test]
#[ignore = "needs ../shared/captures beside the repository (or RIDX_SHARED); run with --ignored"]
fn shared_sample_capture_matches_its_truth_file() {
    let captures = shared_dir().join("captures");
    let (capture, truth) = (captures.join("odid_wifi_sample.pcap"), captures.join("odid_wifi_sample.truth.jsonl"));
    for file in [&capture, &truth] {
        assert!(file.exists(), "{} is absent (set RIDX_SHARED to the folder holding captures/)", file.display());
    }
    assert_eq!(check_truth(&capture, &truth), 84);

    // And the tracker's view of it: one aircraft on two transports, the
    // Location broadcast every 0.8 s.
    let (aircraft, stderr, ok) = ridx_capture(&["--aircraft", "--json"], &capture);
    assert!(ok, "{stderr}");
    assert_eq!(aircraft.len(), 1);
    let a = &aircraft[0];
    assert_eq!(a["transmitters"].as_array().unwrap().len(), 2);
    assert_eq!(a["counts"]["location"], 31);
    let interval = a["intervals_ms"]["location"].as_f64().unwrap();
    assert!((interval - 800.0).abs() < 10.0, "{interval}");
    assert!((a["position"]["latitude"].as_f64().unwrap() - 45.5448998).abs() < 1e-7);
}

/// Checks every capture of `dir` that has a truth file; returns how many.
fn check_captures_dir(dir: &Path) -> usize {
    let mut found = 0;
    let mut entries: Vec<PathBuf> = std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().path()).collect();
    entries.sort();
    for capture in entries {
        let Some(ext) = capture.extension().and_then(|e| e.to_str()) else { continue };
        if ext != "pcap" && ext != "pcapng" {
            continue;
        }
        let truth = capture.with_extension("truth.jsonl");
        if !truth.exists() {
            println!("note: {} has no truth file; skipped", capture.display());
            continue;
        }
        let lines = check_truth(&capture, &truth);
        println!("{}: {lines} truth lines match", capture.display());
        found += 1;
    }
    found
}

#[test]
#[ignore = "checks the captures of $RIDX_CAPTURES (a folder of *.pcap[ng] + *.truth.jsonl); run with --ignored"]
fn more_captures_from_ridx_captures() {
    let dir = std::env::var_os("RIDX_CAPTURES").expect("RIDX_CAPTURES names a folder of captures and truth files");
    assert!(check_captures_dir(Path::new(&dir)) > 0, "RIDX_CAPTURES={dir:?} holds no capture with a truth file");
}

/// The truth-file check itself, on a BLE capture made here with a truth file
/// in the shared schema (pack lines, sub-message lines, `crc_ok` true/false,
/// a padded pack, and a mismatch that must be caught).
#[test]
fn truth_file_checker_on_a_ble_capture() {
    let dir = temp_dir("truth");
    let all = messages();
    let address = [0xE0, 1, 2, 3, 4, 5];
    let legacy_ok = legacy(address, 40, &all[1]);
    let mut legacy_bad = legacy(address, 41, &all[1]);
    legacy_bad[44] ^= 1; // a CRC byte
    let pack = pack_of(&[0, 1]);
    let coded = extended(BlePhy::Coded, address, &ExtendedHeaderFields::default(), 3, &pack);
    let path = dir.join("ble.pcapng");
    let mut writer = PcapNgWriter::new(std::fs::File::create(&path).unwrap()).unwrap();
    writer
        .write_pcapng_block(InterfaceDescriptionBlock {
            linktype: DataLink::from(LINKTYPE_NORDIC_BLE),
            snaplen: 0,
            options: vec![],
        })
        .unwrap();
    for (i, (ll, phy)) in
        [(&legacy_ok, BlePhy::Le1M), (&legacy_bad, BlePhy::Le1M), (&coded, BlePhy::Coded)].iter().enumerate()
    {
        let data = nordic(ll, *phy, 37, i as u16);
        writer
            .write_pcapng_block(EnhancedPacketBlock {
                interface_id: 0,
                timestamp: Duration::from_nanos(1_000_000 * (i as u64 + 1)),
                original_len: data.len() as u32,
                data: Cow::Borrowed(&data),
                options: vec![],
            })
            .unwrap();
    }
    drop(writer);
    let location = Message::decode(&all[1]).unwrap();
    let basic_id = Message::decode(&all[0]).unwrap();
    let row = |frame: u64,
               counter: u8,
               crc_ok: bool,
               msg_type: u8,
               pack_index: Option<u64>,
               hex: String,
               m: Option<&Message>| {
        let mut reference = serde_json::json!({"function": "decodeOpenDroneID"});
        if let Some(m) = m {
            reference["fields"] = c_fields(m);
        }
        serde_json::json!({"file": "ble.pcapng", "frame": frame, "transport": if msg_type == 15 || pack_index.is_some() { "ble_extended" } else { "ble_legacy" },
            "crc_ok": crc_ok, "counter": counter, "msg_type": msg_type, "proto_version": 2, "pack_index": pack_index,
            "hex": hex, "reference_decoder": reference})
        .to_string()
    };
    let mut padded = pack.clone();
    padded.resize(228, 0);
    let mut bad_hit = all[1];
    bad_hit.copy_from_slice(&legacy_bad[18..43]);
    let lines = [
        row(1, 40, true, 1, None, hex(&all[1]), Some(&location)),
        row(2, 41, false, 1, None, hex(&bad_hit), Some(&location)),
        row(3, 3, true, 15, None, hex(&padded), None),
        row(3, 3, true, 0, Some(1), hex(&all[0]), Some(&basic_id)),
        row(3, 3, true, 1, Some(2), hex(&all[1]), Some(&location)),
    ];
    std::fs::write(dir.join("ble.truth.jsonl"), lines.join("\n") + "\n").unwrap();
    assert_eq!(check_captures_dir(&dir), 1);
    assert_eq!(check_truth(&path, &dir.join("ble.truth.jsonl")), 5);

    // A wrong crc_ok, a wrong field, a wrong sub-message and a frame that
    // is not there are each caught, the rest of the file being right.
    let truth = dir.join("bad.truth.jsonl");
    let broken = [
        (1, lines[1].replace("\"crc_ok\":false", "\"crc_ok\":true")),
        (4, lines[4].replace("\"Status\":2", "\"Status\":3")),
        (3, lines[3].replace("\"pack_index\":1", "\"pack_index\":2")),
        (0, lines[0].replace("\"frame\":1", "\"frame\":7")),
    ];
    for (index, line) in broken {
        assert_ne!(line, lines[index]);
        let mut file = lines.to_vec();
        file[index] = line;
        std::fs::write(&truth, file.join("\n") + "\n").unwrap();
        assert!(std::panic::catch_unwind(|| check_truth(&path, &truth)).is_err(), "line {index} not caught");
    }
    std::fs::remove_dir_all(&dir).ok();
}
