//! `ridx capture` on the Wi-Fi broadcasts that are not F3411: a French
//! beacon beside an F3411 beacon of the same aircraft, and DJI DroneID
//! beacons (one published capture); `ridx dji` on OcuSync payloads. The
//! French frame is also checked against tshark's decoder (skipped with the
//! reason without tshark).

use std::path::{Path, PathBuf};
use std::process::Command;

use ridx::transport::{radiotap, wifi};
use ridx::*;
use serde_json::Value;

const MAC: [u8; 6] = [0x12, 0x34, 0x56, 0x21, 0x43, 0x65];
const DJI_MAC: [u8; 6] = [0x60, 0x60, 0x1F, 0x97, 0xF0, 0x85];

fn unhex(s: &str) -> Vec<u8> {
    ridx::json::parse_hex(&s.split_whitespace().collect::<String>()).unwrap()
}

/// `C_API.md` French vector A: the reference builder's TLVs.
fn vector_a_tlvs() -> Vec<u8> {
    let mut tlvs = unhex("010101 021E");
    tlvs.extend_from_slice(&b"XXXFR1234567890ABCDEFGHIJKLMNOP"[..30]);
    tlvs.extend_from_slice(&unhex("030E"));
    tlvs.extend_from_slice(b"1596F3Q4R7ABCD");
    tlvs.extend_from_slice(&unhex(
        "0404004A8D4D 050400038048 06020078 0702002D 0804004A8D4C 090400038048 0A010C 0B02010E",
    ));
    tlvs
}

fn pcap(records: &[(u32, Vec<u8>)]) -> Vec<u8> {
    let mut file = Vec::new();
    file.extend(0xA1B2_C3D4u32.to_le_bytes());
    file.extend(2u16.to_le_bytes());
    file.extend(4u16.to_le_bytes());
    for word in [0u32, 0, 65535, 127] {
        file.extend(word.to_le_bytes());
    }
    for (second, frame) in records {
        let mut with_radiotap = [0u8; 600];
        let n = radiotap::build(frame, true, &mut with_radiotap).unwrap();
        for word in [1_700_000_000 + second, 0, n as u32, n as u32] {
            file.extend(word.to_le_bytes());
        }
        file.extend_from_slice(&with_radiotap[..n]);
    }
    file
}

fn write(name: &str, bytes: &[u8]) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("ridx-vendor-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, bytes).unwrap();
    path
}

/// Runs ridx; its JSON lines (with --aircraft, only the aircraft lines, not the scene line after them).
fn ridx(args: &[&str], file: &Path) -> (Vec<Value>, bool, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_ridx")).args(args).arg(file).output().unwrap();
    let lines = String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str::<Value>(l).unwrap())
        .filter(|l| !args.contains(&"--aircraft") || l.get("transmitters").is_some())
        .collect();
    (lines, out.status.success(), String::from_utf8_lossy(&out.stderr).into_owned())
}

fn french_beacon() -> Vec<u8> {
    let mut out = [0u8; 300];
    let n = wifi::build_french_beacon(MAC, b"FRDID", 100, 0, &vector_a_tlvs(), &mut out).unwrap();
    out[..n].to_vec()
}

/// The same aircraft's F3411 beacon: its ANSI serial as the Basic ID, another position.
fn astm_beacon() -> Vec<u8> {
    let basic: Message = BasicId::new(
        IdType::SERIAL_NUMBER,
        UaType::HELICOPTER_OR_MULTIROTOR,
        UasId::from_text(b"1596F3Q4R7ABCD").unwrap(),
    )
    .into();
    let location: Message = Location::default()
        .with_latitude(Angle::latitude("latitude", 48.8584).unwrap())
        .with_longitude(Angle::longitude("longitude", 2.2945).unwrap())
        .into();
    let pack = MessagePack::new(&[basic, location]).unwrap().encode();
    let mut out = [0u8; 300];
    let n = wifi::build_beacon([0x02, 0xAA, 0xBB, 0xCC, 0xDD, 0xEE], b"RID", 1, pack.as_bytes(), 0, &mut out).unwrap();
    out[..n].to_vec()
}

#[test]
fn a_french_beacon_is_an_aircraft_beside_its_f3411_broadcast() {
    let path = write("french.pcap", &pcap(&[(0, french_beacon()), (1, astm_beacon())]));
    let (lines, ok, stderr) = ridx(&["capture"], &path);
    assert!(ok, "{stderr}");
    assert_eq!(lines.len(), 2);
    let french = &lines[0];
    assert_eq!((french["transport"].as_str(), french["subtype"].as_str()), (Some("wifi_french"), Some("beacon")));
    assert_eq!(french["address"], "12:34:56:21:43:65");
    assert_eq!(french["crc_ok"], true);
    let f = &french["french"];
    assert_eq!(f["french_id"], "XXXFR1234567890ABCDEFGHIJKLMNO");
    assert_eq!((f["manufacturer"].as_str(), f["model"].as_str()), (Some("XXX"), Some("FR1")));
    assert_eq!(f["ansi_cta2063_id"], "1596F3Q4R7ABCD");
    assert_eq!((f["latitude"].as_f64(), f["longitude"].as_f64()), (Some(48.85837), Some(2.29448)));
    assert_eq!((f["takeoff_latitude"].as_f64(), f["takeoff_longitude"].as_f64()), (Some(48.85836), Some(2.29448)));
    assert_eq!((f["altitude_msl_m"].as_i64(), f["height_over_takeoff_m"].as_i64()), (Some(120), Some(45)));
    assert_eq!((f["speed_m_s"].as_i64(), f["true_course_deg"].as_i64()), (Some(12), Some(270)));
    assert_eq!(lines[1]["transport"], "wifi_beacon");

    // One aircraft: the French beacon's ANSI serial is the F3411 Basic ID.
    let (aircraft, ok, stderr) = ridx(&["capture", "--aircraft", "--json"], &path);
    assert!(ok, "{stderr}");
    assert_eq!(aircraft.len(), 1, "{aircraft:?}");
    let a = &aircraft[0];
    assert_eq!(a["french_id"], "XXXFR1234567890ABCDEFGHIJKLMNO", "{a}");
    assert_eq!(a["basic_ids"][0]["uas_id"], "1596F3Q4R7ABCD");
    let transports: Vec<&str> =
        a["transmitters"].as_array().unwrap().iter().map(|t| t["transport"].as_str().unwrap()).collect();
    assert_eq!(transports, ["wifi_french", "wifi_beacon"]);
    // The newer position is the F3411 beacon's (received a second later).
    assert_eq!(a["position"]["latitude"], 48.8584);

    // The French beacon alone: its position, take-off point (System), speed, course.
    let path = write("french-only.pcap", &pcap(&[(0, french_beacon())]));
    let (aircraft, ok, _) = ridx(&["capture", "--aircraft", "--json"], &path);
    assert!(ok);
    assert_eq!(aircraft.len(), 1);
    assert_eq!(
        (aircraft[0]["position"]["latitude"].as_f64(), aircraft[0]["position"]["height"].as_f64()),
        (Some(48.85837), Some(45.0))
    );
}

#[test]
fn tshark_decodes_the_french_beacon_as_we_do() {
    if Command::new("tshark").arg("--version").output().map(|o| !o.status.success()).unwrap_or(true) {
        eprintln!("SKIPPED tshark_decodes_the_french_beacon_as_we_do: tshark is not installed (Debian package tshark)");
        return;
    }
    let path = write("french-tshark.pcap", &pcap(&[(0, french_beacon())]));
    let fields = [
        "wlan.vs.sgdsn.tag.manufacturer",
        "wlan.vs.sgdsn.tag.model",
        "wlan.vs.sgdsn.tag.gpscoord",
        "wlan.vs.sgdsn.tag.altitude",
        "wlan.vs.sgdsn.tag.speed",
        "wlan.vs.sgdsn.tag.heading",
        "wlan.vs.sgdsn.type",
    ];
    let mut command = Command::new("tshark");
    command.arg("-r").arg(&path).args([
        "-T",
        "fields",
        "-E",
        "separator=|",
        "-E",
        "occurrence=a",
        "-E",
        "aggregator=,",
    ]);
    for field in fields {
        command.args(["-e", field]);
    }
    let out = command.output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8(out.stdout).unwrap();
    let row: Vec<&str> = text.trim().split('|').collect();
    let (lines, _, _) = ridx(&["capture"], &path);
    let f = &lines[0]["french"];
    assert_eq!(row[0], f["manufacturer"]);
    assert_eq!(row[1], f["model"]);
    // Latitude, longitude, take-off latitude, take-off longitude, in 10⁻⁵ degree.
    let coordinates: Vec<i64> = row[2].split(',').map(|v| v.parse().unwrap()).collect();
    let ours: Vec<i64> = ["latitude", "longitude", "takeoff_latitude", "takeoff_longitude"]
        .iter()
        .map(|k| (f[*k].as_f64().unwrap() * 1e5).round() as i64)
        .collect();
    assert_eq!(coordinates, ours);
    assert_eq!(row[3], format!("{},{}", f["altitude_msl_m"], f["height_over_takeoff_m"]));
    assert_eq!(row[4], f["speed_m_s"].to_string());
    assert_eq!(row[5], f["true_course_deg"].to_string());
    assert_eq!(row[6], "1,2,3,4,5,6,7,8,9,10,11");
}

/// The published DJI Mavic telemetry IE (tests/data/README.md), and the same
/// record with a position (flags GPS and height valid, built from the layout).
fn dji_beacon(body: &[u8]) -> Vec<u8> {
    let mut frame = unhex("80000000 ffffffffffff");
    frame.extend_from_slice(&DJI_MAC);
    frame.extend_from_slice(&DJI_MAC);
    frame.extend_from_slice(&unhex("0000 0000000000000000 6600 3104 0010"));
    frame.extend_from_slice(b"MAVIC-AIR-FAKE11");
    frame.extend_from_slice(&unhex("0108 82848b960c121824"));
    frame.push(0xDD);
    frame.push((3 + body.len()) as u8);
    frame.extend_from_slice(&wifi::DJI_OUI);
    frame.extend_from_slice(body);
    frame
}

const MAVIC_TELEMETRY: &[u8] = b"Xb\x13\x10\x02M\x063\x1f0K1CG6G3AH8V2M\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\xef\xff\x0c\x00\x00\x00\x00\x00\x00\x00\xb0C\x85\xb3\xa0(v\x01\x00\x00E\x89|\x00\xcc=\x14\x00\x00\x00\x00\x00\x00\x00\x00\x00\x18\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00";

fn with_position(latitude_raw: i32, longitude_raw: i32) -> Vec<u8> {
    let mut body = MAVIC_TELEMETRY.to_vec();
    let state = 0x1F33u16 | 0x0040 | 0x0100; // GPS valid, height valid
    body[4 + 3..4 + 5].copy_from_slice(&state.to_le_bytes());
    body[4 + 21..4 + 25].copy_from_slice(&longitude_raw.to_le_bytes());
    body[4 + 25..4 + 29].copy_from_slice(&latitude_raw.to_le_bytes());
    body
}

#[test]
fn dji_beacons_are_aircraft() {
    // 46.8° N, 7.6° E in the sources' scale (raw = degrees × 174533).
    let (lat_raw, lon_raw) = ((46.8 * 174_533.0) as i32, (7.6 * 174_533.0) as i32);
    let path = write(
        "dji.pcap",
        &pcap(&[(0, dji_beacon(MAVIC_TELEMETRY)), (1, dji_beacon(&with_position(lat_raw, lon_raw)))]),
    );
    let (lines, ok, stderr) = ridx(&["capture"], &path);
    assert!(ok, "{stderr}");
    assert_eq!(lines.len(), 2);
    let d = &lines[0]["dji"];
    assert_eq!(lines[0]["transport"], "wifi_dji");
    assert_eq!((d["record"].as_str(), d["version"].as_i64()), (Some("flight_telemetry"), Some(2)));
    assert_eq!(d["serial_number"], "0K1CG6G3AH8V2M");
    assert_eq!((d["product_type"].as_i64(), d["gps_time_ms"].as_i64()), (Some(24), Some(1_606_999_389_061)));
    assert_eq!(d["undocumented_hex"], "6213");
    let (aircraft, ok, stderr) = ridx(&["capture", "--aircraft", "--json"], &path);
    assert!(ok, "{stderr}");
    assert_eq!(aircraft.len(), 1, "{aircraft:?}");
    let a = &aircraft[0];
    assert_eq!(
        (a["dji_serial"].as_str(), a["basic_ids"][0]["uas_id"].as_str()),
        (Some("0K1CG6G3AH8V2M"), Some("0K1CG6G3AH8V2M"))
    );
    assert!((a["position"]["latitude"].as_f64().unwrap() - 46.8).abs() < 1e-5, "{a}");
    assert!((a["position"]["longitude"].as_f64().unwrap() - 7.6).abs() < 1e-5, "{a}");
}

#[test]
fn ridx_dji_checks_the_crc() {
    let record = &MAVIC_TELEMETRY[4..];
    let mut payload = vec![0x58, 0x10];
    payload.extend_from_slice(record);
    let crc = ridx::dji::ocusync_crc(&payload);
    payload.extend_from_slice(&crc.to_le_bytes());
    let mut bad = payload.clone();
    bad[40] ^= 0x80;
    let text = format!("# two payloads\n{}\n{}\n", ridx::json::hex(&payload), ridx::json::hex(&bad));
    let path = write("ocusync.hex", text.as_bytes());
    let (lines, ok, _) = ridx(&["dji"], &path);
    assert!(!ok, "a bad CRC fails the run");
    assert_eq!(lines.len(), 2);
    assert_eq!(lines[0]["crc_ok"], true);
    assert_eq!(lines[0]["telemetry"]["serial_number"], "0K1CG6G3AH8V2M");
    assert_eq!(lines[1]["crc_ok"], false);
    assert!(lines[1].get("telemetry").is_none(), "a bad CRC's record is not given");
    let path = write("ocusync-good.hex", format!("{}\n", ridx::json::hex(&payload)).as_bytes());
    assert!(ridx(&["dji"], &path).1);
    // The hex itself as the argument.
    let (lines, ok, _) = ridx(&["dji"], Path::new(&ridx::json::hex(&payload)));
    assert!(ok);
    assert_eq!(lines[0]["telemetry"]["product_type"], 24);
}
