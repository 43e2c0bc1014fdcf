//! `ridx capture` on btsnoop logs (Android's HCI snoop log, `btmon -w`),
//! generated from the format's definition: the aircraft come out with their
//! identity and position, each frame with its receive time and RSSI; and the
//! same file as tshark decodes it (skipped, with the reason, without tshark).

use std::path::{Path, PathBuf};
use std::process::Command;

use ridx::btsnoop::{self, Datalink};
use ridx::transport::{BlePhy, hci};
use ridx::*;
use serde_json::Value;

const SERIAL: &[u8] = b"1596F3Q4R7ABCD";
const LATITUDE: f64 = 48.858_37;
const LONGITUDE: f64 = 2.294_481;
const LEGACY_ADDRESS: [u8; 6] = [0xC1, 0x22, 0x33, 0x44, 0x55, 0x66];
const EXTENDED_ADDRESS: [u8; 6] = [0xD1, 0x02, 0x03, 0x04, 0x05, 0x06];
const T0_US: i64 = 1_700_000_000_000_000;

fn basic_id(serial: &[u8]) -> Message {
    BasicId::new(IdType::SERIAL_NUMBER, UaType::HELICOPTER_OR_MULTIROTOR, UasId::from_text(serial).unwrap()).into()
}

fn location(latitude: f64, longitude: f64) -> Message {
    Location::default()
        .with_status(Status::AIRBORNE)
        .with_latitude(Angle::latitude("latitude", latitude).unwrap())
        .with_longitude(Angle::longitude("longitude", longitude).unwrap())
        .with_altitude_geo(Altitude::from_metres("altitude_geo", 150.0).unwrap())
        .into()
}

/// One record per event: (flags, µs after T0, H4 packet or monitor payload).
struct Event {
    flags: u32,
    after_us: i64,
    packet: Vec<u8>,
}

/// A legacy aircraft (Basic ID, Location; RSSI −60, −61) and a BLE 5 Coded
/// one (a pack with Basic ID and Location; RSSI −80), with an HCI command
/// and a Command Complete event between them that carry no Remote ID.
fn events(h4: bool) -> Vec<Event> {
    let h4_event = |event: &[u8]| {
        let mut packet = if h4 { vec![hci::H4_EVENT] } else { Vec::new() };
        packet.extend_from_slice(event);
        packet
    };
    // H4: flags bit 0 received, bit 1 event; monitor: adapter 0, opcode 3 (event).
    let received_event = if h4 { 3 } else { u32::from(hci::MONITOR_EVENT) };
    let mut out = Vec::new();
    let mut buffer = [0u8; 300];
    for (i, message) in [basic_id(SERIAL), location(LATITUDE, LONGITUDE)].iter().enumerate() {
        let n =
            hci::build_le_advertising_report(LEGACY_ADDRESS, i as u8, &message.encode(), -60 - i as i8, &mut buffer)
                .unwrap();
        out.push(Event { flags: received_event, after_us: 100_000 * i as i64, packet: h4_event(&buffer[..n]) });
    }
    // LE Set Scan Enable (a command, sent) and its Command Complete (an event without reports).
    let command = if h4 { vec![0x01, 0x0C, 0x20, 0x02, 0x01, 0x00] } else { vec![0x0C, 0x20, 0x02, 0x01, 0x00] };
    // H4 flags 2: a command, sent; monitor opcode 2: a command.
    out.push(Event { flags: 2, after_us: 150_000, packet: command });
    out.push(Event {
        flags: received_event,
        after_us: 160_000,
        packet: h4_event(&[0x0E, 0x04, 0x01, 0x0C, 0x20, 0x00]),
    });
    let pack = MessagePack::new(&[basic_id(b"EXT-SERIAL-0001"), location(-33.868_82, 151.209_296)]).unwrap().encode();
    let n = hci::build_le_extended_advertising_report(
        EXTENDED_ADDRESS,
        BlePhy::Coded,
        9,
        pack.as_bytes(),
        -80,
        &mut buffer,
    )
    .unwrap();
    out.push(Event { flags: received_event, after_us: 250_000, packet: h4_event(&buffer[..n]) });
    out
}

fn write_log(name: &str, datalink: Datalink, events: &[Event]) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("ridx-btsnoop-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut file = Vec::new();
    btsnoop::write_header(datalink, &mut file);
    for event in events {
        btsnoop::write_record(event.flags, T0_US + event.after_us, &event.packet, &mut file);
    }
    let path = dir.join(name);
    std::fs::write(&path, file).unwrap();
    path
}

fn ridx_capture(args: &[&str], file: &Path) -> Vec<Value> {
    let out = Command::new(env!("CARGO_BIN_EXE_ridx")).arg("capture").args(args).arg(file).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).unwrap().lines().map(|l| serde_json::from_str(l).unwrap()).collect()
}

fn address(a: [u8; 6]) -> String {
    a.iter().map(|b| format!("{b:02x}")).collect::<Vec<_>>().join(":")
}

#[test]
fn btsnoop_logs_give_the_aircraft_with_time_and_rssi() {
    for (name, datalink, h4) in
        [("android.btsnoop", Datalink::H4, true), ("btmon.btsnoop", Datalink::LinuxMonitor, false)]
    {
        let path = write_log(name, datalink, &events(h4));
        let lines = ridx_capture(&[], &path);
        assert_eq!(lines.len(), 3, "{name}: three Remote ID reports, the command and its reply skipped");
        let expected = [
            (1, 1_700_000_000.0, "ble_legacy", LEGACY_ADDRESS, -60),
            (2, 1_700_000_000.1, "ble_legacy", LEGACY_ADDRESS, -61),
            (5, 1_700_000_000.25, "ble_extended", EXTENDED_ADDRESS, -80),
        ];
        for (line, (frame, time, transport, from, rssi)) in lines.iter().zip(expected) {
            assert_eq!(line["frame"], frame, "{name}");
            assert!((line["time"].as_f64().unwrap() - time).abs() < 1e-6, "{name}: {}", line["time"]);
            assert_eq!(
                (line["transport"].as_str(), line["rssi_dbm"].as_i64()),
                (Some(transport), Some(rssi)),
                "{name}"
            );
            assert_eq!(line["address"], address(from), "{name}");
        }

        // One line per aircraft (the scene line after them has no transmitters).
        let aircraft: Vec<Value> = ridx_capture(&["--aircraft", "--json"], &path)
            .into_iter()
            .filter(|line| line.get("transmitters").is_some())
            .collect();
        assert_eq!(aircraft.len(), 2, "{name}");
        let legacy = &aircraft[0];
        assert_eq!(legacy["basic_ids"][0]["uas_id"], std::str::from_utf8(SERIAL).unwrap(), "{name}: {legacy}");
        assert!((legacy["position"]["latitude"].as_f64().unwrap() - LATITUDE).abs() < 1e-7, "{name}");
        assert!((legacy["position"]["longitude"].as_f64().unwrap() - LONGITUDE).abs() < 1e-7, "{name}");
        let extended = &aircraft[1];
        assert_eq!(extended["basic_ids"][0]["uas_id"], "EXT-SERIAL-0001", "{name}: {extended}");
        assert!((extended["position"]["latitude"].as_f64().unwrap() + 33.868_82).abs() < 1e-7, "{name}");
    }
}

#[test]
fn broken_logs_are_reported_not_buffered() {
    let path = write_log("cut.btsnoop", Datalink::H4, &events(true));
    let mut bytes = std::fs::read(&path).unwrap();
    // A record claiming 4 GiB: refused at its header, nothing read past it.
    let mut lying = bytes.clone();
    lying[16 + 4..16 + 8].copy_from_slice(&u32::MAX.to_be_bytes());
    std::fs::write(&path, &lying).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_ridx")).arg("capture").arg(&path).output().unwrap();
    assert!(!out.status.success());
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("btsnoop included length"),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // Cut inside the last record: the records before it, then the error.
    bytes.truncate(bytes.len() - 10);
    std::fs::write(&path, &bytes).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_ridx")).arg("capture").arg(&path).output().unwrap();
    assert!(!out.status.success());
    assert_eq!(String::from_utf8_lossy(&out.stdout).lines().count(), 2);
    assert!(String::from_utf8_lossy(&out.stderr).contains("ends inside a record"));
}

/// tshark reads btsnoop: its time, address, RSSI and Remote ID service data
/// for every report equal ours.
#[test]
fn tshark_decodes_the_same_reports() {
    let tshark = Command::new("tshark").arg("--version").output();
    if tshark.map(|o| !o.status.success()).unwrap_or(true) {
        eprintln!("SKIPPED tshark_decodes_the_same_reports: tshark is not installed (Debian package tshark)");
        return;
    }
    for (name, datalink, h4) in
        [("ts-h4.btsnoop", Datalink::H4, true), ("ts-mon.btsnoop", Datalink::LinuxMonitor, false)]
    {
        let path = write_log(name, datalink, &events(h4));
        let out = Command::new("tshark")
            .args(["-r"])
            .arg(&path)
            .args(["-Y", "btcommon.eir_ad.entry.uuid_16 == 0xfffa", "-T", "fields", "-E", "separator=|"])
            .args(["-e", "frame.number", "-e", "frame.time_epoch", "-e", "bthci_evt.bd_addr"])
            .args(["-e", "bthci_evt.rssi", "-e", "btcommon.eir_ad.entry.service_data"])
            .output()
            .unwrap();
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let theirs: Vec<Vec<String>> =
            String::from_utf8(out.stdout).unwrap().lines().map(|l| l.split('|').map(String::from).collect()).collect();
        let ours = ridx_capture(&[], &path);
        assert_eq!(theirs.len(), ours.len(), "{name}: {theirs:?}");
        for (row, line) in theirs.iter().zip(&ours) {
            assert_eq!(row[0].parse::<u64>().unwrap(), line["frame"].as_u64().unwrap(), "{name}");
            assert!((row[1].parse::<f64>().unwrap() - line["time"].as_f64().unwrap()).abs() < 1e-6, "{name}");
            assert_eq!(row[2], line["address"].as_str().unwrap(), "{name}");
            assert_eq!(row[3].parse::<i64>().unwrap(), line["rssi_dbm"].as_i64().unwrap(), "{name}");
            // tshark's service data: app code 0x0D, the counter, then our payload.
            let counter = line["counter"].as_u64().unwrap();
            let expected = format!("0d{counter:02x}{}", line["hex"].as_str().unwrap());
            assert_eq!(row[4], expected, "{name}");
        }
    }
}
