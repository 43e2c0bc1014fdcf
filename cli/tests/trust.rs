//! `ridx capture --aircraft [--json]` gives every case of the spoof corpus
//! (`tests/data/spoof/`) its verdict; the shared real sample comes out
//! `plausible`; `ridx unmac --policy` reports trust and overrides.

use std::path::{Path, PathBuf};
use std::process::Command;

use ridx::extension::{
    AirframeSize, BroadcastInterval, Candidate, Carriage, Extension, ExtensionBody, PositionError, uas_id_check,
};
use ridx::*;
use serde_json::Value;

fn corpus() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/data/spoof")
}

fn run(args: &[&str]) -> (String, String, bool) {
    let out = Command::new(env!("CARGO_BIN_EXE_ridx")).args(args).output().unwrap();
    (String::from_utf8(out.stdout).unwrap(), String::from_utf8(out.stderr).unwrap(), out.status.success())
}

/// The corpus manifest: (file, aircraft, verdict, reasons).
fn manifest() -> Vec<(String, usize, String, Vec<String>)> {
    let text = std::fs::read_to_string(corpus().join("MANIFEST.tsv")).unwrap();
    text.lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| {
            let f: Vec<&str> = l.split('\t').collect();
            let reasons = f[3].split(',').filter(|r| !r.is_empty()).map(String::from).collect();
            (f[0].into(), f[1].parse().unwrap(), f[2].into(), reasons)
        })
        .collect()
}

/// `ridx capture --aircraft --json FILE [args]`: the aircraft lines and the closing scene line.
fn capture_json(file: &Path, args: &[&str]) -> (Vec<Value>, Value) {
    let mut all = vec!["capture", "--aircraft", "--json"];
    all.extend_from_slice(args);
    all.push(file.to_str().unwrap());
    let (stdout, stderr, ok) = run(&all);
    assert!(ok, "{}: {stderr}", file.display());
    let mut lines: Vec<Value> = stdout.lines().map(|l| serde_json::from_str(l).unwrap()).collect();
    let scene = lines.pop().unwrap();
    assert!(scene["scene"].is_object(), "{scene}");
    (lines, scene["scene"].clone())
}

#[test]
fn capture_aircraft_json_gives_every_corpus_case_its_verdict() {
    let keys = corpus().join("trusted_keys.txt");
    let cases = manifest();
    assert_eq!(cases.len(), 16);
    for (file, count, verdict, reasons) in cases {
        let path = corpus().join(&file);
        let (lines, _) = capture_json(&path, &["--trusted-keys", keys.to_str().unwrap()]);
        assert_eq!(lines.len(), count, "{file}");
        for line in &lines {
            let trust = &line["trust"];
            assert_eq!(trust["verdict"], verdict.as_str(), "{file}: {trust}");
            let found: Vec<&str> = trust["reasons"].as_array().unwrap().iter().map(|r| r.as_str().unwrap()).collect();
            for reason in &reasons {
                assert!(found.contains(&reason.as_str()), "{file}: {reason} not in {found:?}");
            }
            // Every reason carries its evidence.
            let findings = trust["findings"].as_array().unwrap();
            for reason in &found {
                let f = findings.iter().find(|f| f["check"] == *reason).unwrap();
                assert!(f["count"].as_u64().unwrap() >= 1 && f["severity"] != "note", "{file}: {f}");
            }
            assert!(!trust["transmitters"].as_array().unwrap().is_empty());
            assert_eq!(trust["policy"], "conservative");
        }
    }
}

#[test]
fn capture_aircraft_table_shows_verdicts() {
    let keys = corpus().join("trusted_keys.txt");
    for (file, count, verdict, _) in manifest() {
        let path = corpus().join(&file);
        let (stdout, stderr, ok) =
            run(&["capture", "--aircraft", "--trusted-keys", keys.to_str().unwrap(), path.to_str().unwrap()]);
        assert!(ok, "{stderr}");
        let rows = verdict_rows(&stdout);
        assert_eq!(rows.len(), count, "{file}: {stdout}");
        for row in rows {
            assert_eq!(row.split_whitespace().nth(1), Some(verdict.as_str()), "{file}: {row}");
        }
        assert!(stdout.contains("scene"), "{stdout}");
    }
    // Without the key file the valid signature proves nothing.
    let (stdout, _, _) = run(&["capture", "--aircraft", corpus().join("valid_signature.pcap").to_str().unwrap()]);
    assert_eq!(verdict_rows(&stdout)[0].split_whitespace().nth(1), Some("plausible"));
    let (_, stderr, ok) = run(&["capture", "--aircraft", "--policy", "trusting", "x.pcap"]);
    assert!(!ok && stderr.contains("--policy"), "{stderr}");
    let (_, stderr, ok) = run(&["capture", "--aircraft", "--trusted-keys", "/nonexistent/keys", "x.pcap"]);
    assert!(!ok && stderr.contains("/nonexistent/keys"), "{stderr}");
}

/// The rows of the verdict table (after its header, before the scene lines).
fn verdict_rows(stdout: &str) -> Vec<&str> {
    let start = stdout.lines().position(|l| l.starts_with("#    verdict")).unwrap() + 1;
    stdout.lines().skip(start).take_while(|l| !l.starts_with("scene")).collect()
}

/// Several UAS IDs behind one address, on each transport: each its own
/// aircraft, each with its own Locations, each judged; the scene names the
/// shared transmitter.
#[test]
fn several_identities_behind_one_address_on_every_transport() {
    for (file, transport) in [
        ("identities_ble_legacy.pcap", "ble_legacy"),
        ("identities_ble_extended.pcap", "ble_extended"),
        ("identities_wifi_beacon.pcap", "wifi_beacon"),
        ("identities_wifi_nan.pcap", "wifi_nan"),
    ] {
        let path = corpus().join("identities").join(file);
        let (lines, scene) = capture_json(&path, &[]);
        assert_eq!(lines.len(), 3, "{file}");
        let mut ids: Vec<String> =
            lines.iter().map(|l| l["basic_ids"][0]["uas_id"].as_str().unwrap().to_string()).collect();
        ids.sort();
        assert_eq!(ids, ["RDXA3SN1", "RDXA3SN2", "RDXA3SN3"], "{file}");
        for line in &lines {
            // Each keeps its own track: its position lies on its own lane.
            let lat = line["position"]["latitude"].as_f64().unwrap();
            let lane: i64 = line["basic_ids"][0]["uas_id"].as_str().unwrap()[7..].parse().unwrap();
            assert!((lat - (52.0 + 0.01 * lane as f64)).abs() < 0.005, "{file}: {lat} for lane {lane}");
            assert_eq!(line["transmitters"][0]["transport"], transport);
            assert_eq!(line["trust"]["verdict"], "spoofed", "{file}: {}", line["trust"]);
            assert_eq!(line["trust"]["transmitters"][0]["identities"], 3);
        }
        let shared = &scene["shared_transmitters"][0];
        assert_eq!(
            (shared["identities"].as_u64(), shared["transport"].as_str()),
            (Some(3), Some(transport)),
            "{scene}"
        );
        assert!(scene["alarms"].as_array().unwrap().iter().any(|a| a["alarm"] == "flood"), "{scene}");
        // The text table shows the same.
        let (stdout, _, ok) = run(&["capture", "--aircraft", path.to_str().unwrap()]);
        assert!(ok && verdict_rows(&stdout).len() == 3 && stdout.contains("3 UAS IDs"), "{stdout}");
    }
}

/// Where the shared folder is: `$RIDX_SHARED`, else `../shared` beside the crate.
fn shared_dir() -> PathBuf {
    match std::env::var_os("RIDX_SHARED") {
        Some(dir) => PathBuf::from(dir),
        None => Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared"),
    }
}

/// The real sample capture (an honest transmitter) is plausible: it sends no
/// Basic ID, a compliance finding that is not evidence, and raises no scene alarm.
#[test]
#[ignore = "needs ../shared/captures beside the repository (or RIDX_SHARED); run with --ignored"]
fn shared_sample_capture_is_plausible() {
    let capture = shared_dir().join("captures/odid_wifi_sample.pcap");
    assert!(capture.is_file(), "{} is absent (set RIDX_SHARED to the folder holding captures/)", capture.display());
    let (lines, scene) = capture_json(&capture, &[]);
    assert!(!lines.is_empty());
    for line in lines {
        assert_eq!(line["trust"]["verdict"], "plausible", "{}", line["trust"]);
        assert_eq!(line["trust"]["compliance"], serde_json::json!(["basic_id_missing"]), "{}", line["trust"]);
    }
    assert!(scene["alarms"].as_array().unwrap().is_empty(), "{scene}");
}

fn pack_hex(messages: &[Message]) -> String {
    ridx::json::hex(MessagePack::new_lenient(messages).unwrap().encode().as_bytes())
}

fn aircraft(lat: f64, sigma_m: f64) -> String {
    let id = BasicId::new(IdType::SERIAL_NUMBER, UaType::AEROPLANE, UasId::from_text(b"RDXABSN000000001").unwrap());
    let location = Location::default()
        .with_status(Status::AIRBORNE)
        .with_latitude(Angle::latitude("latitude", lat).unwrap())
        .with_longitude(Angle::longitude("longitude", 4.0).unwrap())
        .with_speed_horizontal(HorizontalSpeed::from_metres_per_second(10.0).unwrap())
        .with_horiz_accuracy(HorizontalAccuracy::METER_10)
        .with_timestamp(TenthsAfterHour::from_raw(100));
    let body = ExtensionBody {
        airframe_size: Some(AirframeSize::from_metres(1.0).unwrap()),
        horizontal_error: Some(PositionError::from_metres(sigma_m).unwrap()),
        interval: Some(BroadcastInterval::from_seconds(0.5).unwrap()),
        location_timestamp: 100,
        uas_id_check: uas_id_check(&id.uas_id().0),
        ..ExtensionBody::new(Candidate::Two)
    };
    pack_hex(&[id.into(), location.into(), Extension::new(Carriage::SelfId, body).into()])
}

#[test]
fn unmac_reports_trust_and_overrides() {
    // A claims σ = 1 cm with the 10 m class: suspicious. B is consistent: plausible.
    let (a, b) = (aircraft(52.0, 0.01), aircraft(52.001, 2.0));
    let (stdout, stderr, ok) = run(&["unmac", &a, &b, "--policy", "cooperative", "--json"]);
    assert!(ok, "{stderr}");
    let v: Value = serde_json::from_str(&stdout).unwrap();
    assert_eq!(v["policy"], "cooperative");
    assert_eq!(v["trust"]["a"]["verdict"], "suspicious");
    assert_eq!(v["trust"]["b"]["verdict"], "plausible");
    assert!(v["trust"]["a"]["reasons"].as_array().unwrap().iter().any(|r| r == "sigma_below_accuracy_class"));
    let c2 = &v["profiles"]["candidate_2"];
    let overridden_a: Vec<&str> =
        c2["overridden"]["a"].as_array().unwrap().iter().map(|o| o["input"].as_str().unwrap()).collect();
    assert!(overridden_a.contains(&"sigma_h") && overridden_a.contains(&"airframe"), "{overridden_a:?}");
    assert!(c2["overridden"]["b"].as_array().unwrap().is_empty(), "cooperative keeps B's plausible claims");
    // A at the bounds: 40 m; B: 3 × 2 m.
    assert!((c2["localization_m"].as_f64().unwrap() - 46.0).abs() < 1e-6, "{c2}");
    assert_eq!(c2["trust"]["a"], "suspicious");
    // Conservative: B's claims are overridden too.
    let (stdout, _, ok) = run(&["unmac", &a, &b, "--policy", "conservative", "--json"]);
    assert!(ok);
    let v: Value = serde_json::from_str(&stdout).unwrap();
    let c2 = &v["profiles"]["candidate_2"];
    assert!((c2["localization_m"].as_f64().unwrap() - 80.0).abs() < 1e-6, "{c2}");
    assert_eq!(c2["overridden"]["b"][0]["reason"], "not_trusted");
    // The table names the verdicts.
    let (stdout, _, ok) = run(&["unmac", &a, &b, "--policy", "conservative"]);
    assert!(ok && stdout.contains("trust A: suspicious") && stdout.contains("trust B: plausible"), "{stdout}");
    let (_, stderr, ok) = run(&["unmac", &a, &b, "--policy", "gullible"]);
    assert!(!ok && stderr.contains("--policy"), "{stderr}");
}
