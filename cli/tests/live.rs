//! `ridx capture --aircraft --conflicts` on a generated capture: A and B fly
//! head-on along one parallel (closest approach 0 m at t = 50 s), C flies
//! 2 km north of them. The conflict alert for A–B must come before the
//! closest approach, with the radius `ridx unmac --policy` gives for the
//! same messages; it must clear after they pass; C is never in conflict.

mod support;

use std::process::Command;

use serde_json::Value;
use support::{Flight, METRES_PER_DEGREE, flights_capture};

const BASE: f64 = 1_700_000_000.0;
const LATITUDE: f64 = 50.0;
const LONGITUDE: f64 = 4.0;

fn flights() -> [Flight; 3] {
    // 1000 m apart east–west, closing at 20 m/s.
    let half = 500.0 / (METRES_PER_DEGREE * LATITUDE.to_radians().cos());
    let a = Flight {
        serial: b"MFR1A000000000A",
        address: [0xC0, 0, 0, 0, 0, 0xA],
        latitude: LATITUDE,
        longitude: LONGITUDE - half,
        direction_deg: 90.0,
        speed_mps: 10.0,
    };
    let b = Flight {
        serial: b"MFR1A000000000B",
        address: [0xC0, 0, 0, 0, 0, 0xB],
        longitude: LONGITUDE + half,
        direction_deg: 270.0,
        ..a
    };
    let c = Flight {
        serial: b"MFR1A000000000C",
        address: [0xC0, 0, 0, 0, 0, 0xC],
        latitude: LATITUDE + 2000.0 / METRES_PER_DEGREE,
        ..a
    };
    [a, b, c]
}

fn run(args: &[&str], file: &std::path::Path) -> Vec<Value> {
    let out = Command::new(env!("CARGO_BIN_EXE_ridx")).arg("capture").arg(file).args(args).output().expect("run ridx");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).unwrap().lines().map(|l| serde_json::from_str(l).expect(l)).collect()
}

fn unmac_radius(a: &[[u8; 25]; 2], b: &[[u8; 25]; 2], profile: &str, policy: &str) -> f64 {
    let hex = |m: &[[u8; 25]; 2]| m.iter().map(|m| ridx::json::hex(m)).collect::<Vec<_>>().join(",");
    let out = Command::new(env!("CARGO_BIN_EXE_ridx"))
        .args(["unmac", &hex(a), &hex(b), "--json", "--policy", policy])
        .output()
        .expect("run ridx unmac");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    v["profiles"][profile]["radius_m"].as_f64().unwrap()
}

fn check(profile: &str, policy: &str) {
    let dir = std::env::temp_dir().join(format!("ridx-live-{profile}-{policy}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("collision.pcap");
    let fleet = flights();
    std::fs::write(&path, flights_capture(&fleet, BASE, 80)).unwrap();
    let events = run(&["--aircraft", "--conflicts", "--profile", profile, "--policy", policy], &path);
    let appeared = events.iter().filter(|e| e["event"] == "appeared").count();
    assert_eq!(appeared, 3, "{events:?}");
    let alerts: Vec<&Value> = events.iter().filter(|e| e["event"] == "conflict" || e["event"] == "cleared").collect();
    let first = alerts.first().unwrap_or_else(|| panic!("no alert: {events:?}"));
    assert_eq!(first["event"], "conflict");
    assert_eq!(first["aircraft"], serde_json::json!([0, 1]), "{first}");
    assert_eq!(first["uas_ids"], serde_json::json!(["MFR1A000000000A", "MFR1A000000000B"]));
    assert_eq!((first["profile"].as_str(), first["policy"].as_str()), (Some(profile), Some(policy)));
    assert_eq!(first["repeat"], false);
    // Before the closest approach (t = 50 s), and predicted about then.
    let t = first["time"].as_f64().unwrap() - BASE;
    assert!(t < 50.0, "alert at t = {t}");
    let tcpa = first["time_to_closest_approach_s"].as_f64().unwrap();
    assert!((t + tcpa - 50.0).abs() < 1.5, "closest approach predicted at {}", t + tcpa);
    assert!(first["closest_approach_m"].as_f64().unwrap() < 5.0);
    // The radius is `ridx unmac`'s for the two aircraft's latest messages.
    let radius = first["radius_m"].as_f64().unwrap();
    let distance = first["distance_m"].as_f64().unwrap();
    assert!(distance < radius, "{first}");
    let step = t.floor();
    let expected = unmac_radius(&fleet[0].messages(BASE, step), &fleet[1].messages(BASE, step), profile, policy);
    assert!((radius - expected).abs() < 1e-9, "radius {radius}, ridx unmac {expected}");
    // The distance then is the geometry's: 1000 m − 20 m/s · t (B's newer fix; A's is the same step).
    assert!((distance - (1000.0 - 20.0 * step)).abs() < 2.0, "distance {distance} at step {step}");
    // It clears once they have passed; nothing for C.
    let cleared = alerts.iter().find(|e| e["event"] == "cleared").expect("the conflict clears");
    assert!(cleared["time"].as_f64().unwrap() - BASE > 50.0);
    assert!(cleared["distance_m"].as_f64().unwrap() >= cleared["radius_m"].as_f64().unwrap());
    assert!(alerts.iter().all(|e| e["aircraft"] == serde_json::json!([0, 1])), "{alerts:?}");
    // Deduplicated and rate-limited: one new alert, repeats at least 5 s apart.
    let conflicts: Vec<f64> =
        alerts.iter().filter(|e| e["event"] == "conflict").map(|e| e["time"].as_f64().unwrap()).collect();
    assert_eq!(alerts.iter().filter(|e| e["event"] == "conflict" && e["repeat"] == false).count(), 1);
    assert!(conflicts.windows(2).all(|w| w[1] - w[0] >= 5.0), "{conflicts:?}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn collision_course_alert_before_closest_approach_with_the_unmac_radius() {
    check("remote_id", "conservative");
}

#[test]
fn collision_course_under_the_accuracy_profile_and_cooperative_policy() {
    check("remote_id_accuracy", "cooperative");
}

#[test]
fn follow_prints_events_of_a_plain_capture() {
    let dir = std::env::temp_dir().join(format!("ridx-live-events-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("one.pcap");
    std::fs::write(&path, flights_capture(&flights()[..1], BASE, 5)).unwrap();
    // A FIFO-free check of the event stream (no --follow: it would wait at the end).
    let events = run(&["--aircraft", "--conflicts"], &path);
    let kinds: Vec<&str> = events.iter().map(|e| e["event"].as_str().unwrap()).collect();
    assert_eq!(kinds.first(), Some(&"appeared"));
    // One change a second at most: the Location changes every second.
    assert!(kinds.iter().filter(|k| **k == "changed").count() <= 5, "{kinds:?}");
    assert!(kinds.iter().filter(|k| **k == "changed").count() >= 3, "{kinds:?}");
    assert_eq!(events[0]["verdict"], "plausible");
    assert_eq!(events[0]["uas_id"], "MFR1A000000000A");
    let _ = std::fs::remove_dir_all(&dir);
}
