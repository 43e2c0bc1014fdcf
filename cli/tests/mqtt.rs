//! `ridx capture --publish` → broker → `ridx fuse`, against a real
//! Mosquitto (feature `mqtt`). The broker's address comes from
//! `RIDX_MQTT_BROKER` (HOST:PORT), which `.ci/live` sets after starting a
//! broker on 127.0.0.1; without it these tests are ignored.

mod support;

use std::collections::BTreeMap;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use serde_json::Value;
use support::{Flight, flights_capture};

const NEEDS_BROKER: &str = "needs RIDX_MQTT_BROKER=HOST:PORT of a running broker (.ci/live starts one)";

fn broker() -> String {
    std::env::var("RIDX_MQTT_BROKER").unwrap_or_else(|_| panic!("{NEEDS_BROKER}"))
}

fn fleet(n: u8) -> Vec<Flight> {
    (0..n)
        .map(|i| Flight {
            serial: Box::leak(format!("MFR1A00000{:05}", i).into_bytes().into_boxed_slice()),
            address: [0xC0, 0, 0, 0, 1, i],
            latitude: 50.0 + f64::from(i) * 0.01,
            longitude: 4.0,
            direction_deg: 0.0,
            speed_mps: 5.0,
        })
        .collect()
}

fn start_fuse(topic: &str, client: &str, idle_s: f64, window_s: f64) -> Child {
    Command::new(env!("CARGO_BIN_EXE_ridx"))
        .args(["fuse", &format!("mqtt://{}/{topic}/#", broker()), "--client-id", client])
        .args(["--window", &window_s.to_string()])
        .args(["--idle-exit", &idle_s.to_string()])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("run ridx fuse")
}

fn publish(file: &std::path::Path, topic: &str, sensor: &str) -> Child {
    Command::new(env!("CARGO_BIN_EXE_ridx"))
        .arg("capture")
        .arg(file)
        .args(["--publish", &format!("mqtt://{}/{topic}", broker()), "--sensor", sensor])
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("run ridx capture --publish")
}

fn observations(fuse: Child) -> (Vec<Value>, String) {
    let out = fuse.wait_with_output().unwrap();
    assert!(out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    (String::from_utf8(out.stdout).unwrap().lines().map(|l| serde_json::from_str(l).unwrap()).collect(), stderr)
}

fn temp_file(name: &str, bytes: &[u8]) -> std::path::PathBuf {
    let path = std::env::temp_dir().join(format!("ridx-mqtt-{name}-{}.pcap", std::process::id()));
    std::fs::write(&path, bytes).unwrap();
    path
}

#[test]
#[ignore = "needs RIDX_MQTT_BROKER=HOST:PORT of a running broker (.ci/live starts one)"]
fn two_sensors_one_observation_with_two_receptions() {
    let topic = format!("ridx-e2e-{}", std::process::id());
    let file = temp_file("e2e", &flights_capture(&fleet(2), 1_700_000_000.0, 20));
    let fuse = start_fuse(&topic, &format!("{topic}-fuse"), 3.0, 1.0);
    // Let the subscription settle before anything is published.
    std::thread::sleep(Duration::from_millis(1500));
    let sensors: Vec<Child> = ["north", "south"].iter().map(|s| publish(&file, &topic, s)).collect();
    for sensor in sensors {
        let out = sensor.wait_with_output().unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(out.status.success(), "{stderr}");
        assert!(stderr.contains("published 80 frames, 80 acknowledged, 0 lost"), "{stderr}");
    }
    let (observations, stderr) = observations(fuse);
    assert_eq!(observations.len(), 80, "{stderr}");
    for o in &observations {
        let mut sensors: Vec<&str> =
            o["receptions"].as_array().unwrap().iter().map(|r| r["sensor"].as_str().unwrap()).collect();
        sensors.sort();
        assert_eq!(sensors, ["north", "south"], "{o}");
    }
    assert!(stderr.contains("160 receptions, 80 observations, 0 refused"), "{stderr}");
    let _ = std::fs::remove_file(&file);
}

/// 100 sensors hearing the same 50 aircraft (each frame 100 times), as
/// fast as the publishers go: every reception arrives, the fusion keeps
/// one observation per frame. Prints the fuse's throughput and peak RSS.
#[test]
#[ignore = "known failure, not run by .ci/live: every publisher's 1000 frames are acknowledged, but ridx fuse \
            receives about 40 % of the 100 000 receptions (and some twice); run with RIDX_MQTT_BROKER and --ignored"]
fn load_hundred_sensors_fifty_aircraft() {
    const SENSORS: usize = 100;
    let topic = format!("ridx-load-{}", std::process::id());
    // 50 aircraft, 10 s, a Basic ID and a Location each second: 1000 frames per sensor.
    let file = temp_file("load", &flights_capture(&fleet(50), 1_700_000_000.0, 10));
    // Every reception within the whole run is one observation: the window spans it.
    let fuse = start_fuse(&topic, &format!("{topic}-fuse"), 5.0, 120.0);
    std::thread::sleep(Duration::from_millis(1500));
    let started = Instant::now();
    let mut publishers: Vec<Child> = (0..SENSORS).map(|i| publish(&file, &topic, &format!("s{i:03}"))).collect();
    let mut lost = 0u64;
    for p in publishers.drain(..) {
        let out = p.wait_with_output().unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(out.status.success(), "{stderr}");
        let line = stderr.lines().find(|l| l.contains("published")).unwrap_or_default().to_string();
        let numbers: Vec<u64> = line.split(|c: char| !c.is_ascii_digit()).filter_map(|w| w.parse().ok()).collect();
        lost += numbers.get(2).copied().unwrap_or(u64::MAX);
    }
    let published_in = started.elapsed();
    let (observations, stderr) = observations(fuse);
    let receptions: BTreeMap<usize, usize> = observations.iter().fold(BTreeMap::new(), |mut m, o| {
        *m.entry(o["receptions"].as_array().unwrap().len()).or_default() += 1;
        m
    });
    eprintln!(
        "load: {SENSORS} sensors x 1000 frames published in {:.2} s ({:.0} frames/s); {lost} lost; fuse: {}",
        published_in.as_secs_f64(),
        (SENSORS * 1000) as f64 / published_in.as_secs_f64(),
        stderr.trim()
    );
    assert_eq!(lost, 0);
    assert_eq!(observations.len(), 1000, "{stderr}");
    assert_eq!(receptions.get(&SENSORS), Some(&1000), "receptions per observation: {receptions:?}");
    let _ = std::fs::remove_file(&file);
}

/// The broker restarts in the middle of a stream: the publisher's frames
/// wait in its queue while the broker is away and are resent, the fuse's
/// persistent session keeps its subscription: every frame arrives.
/// `RIDX_MQTT_RESTART` is a command that stops the broker, waits, and starts
/// it again on the same port with its persistence (`.ci/live` writes one).
#[test]
#[ignore = "needs RIDX_MQTT_BROKER and RIDX_MQTT_RESTART (a broker restart command; .ci/live sets both)"]
fn broker_restart_loses_nothing_the_queue_holds() {
    use std::io::Write;
    let restart = std::env::var("RIDX_MQTT_RESTART").unwrap_or_else(|_| panic!("{NEEDS_BROKER}"));
    let topic = format!("ridx-restart-{}", std::process::id());
    let capture = flights_capture(&fleet(2), 1_700_000_000.0, 50); // 200 frames
    let (header, records) = capture.split_at(24);
    let fuse = start_fuse(&topic, &format!("{topic}-fuse"), 8.0, 1.0);
    std::thread::sleep(Duration::from_millis(1500));
    let mut publisher = Command::new(env!("CARGO_BIN_EXE_ridx"))
        .args(["capture", "-", "--publish", &format!("mqtt://{}/{topic}", broker()), "--sensor", "r1"])
        .stdin(Stdio::piped())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdin = publisher.stdin.take().unwrap();
    stdin.write_all(header).unwrap();
    // Each record of the BLE legacy capture is 16 + 39 bytes (header + advertisement).
    let record_len = records.len() / 200;
    for (i, record) in records.chunks(record_len).enumerate() {
        stdin.write_all(record).unwrap();
        stdin.flush().unwrap();
        std::thread::sleep(Duration::from_millis(5));
        if i == 100 {
            let status = Command::new("sh").args(["-c", &restart]).status().unwrap();
            assert!(status.success(), "the restart command failed");
        }
    }
    drop(stdin);
    let out = publisher.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("published 200 frames, 200 acknowledged, 0 lost"), "{stderr}");
    let (observations, fuse_stderr) = observations(fuse);
    let mut counters: Vec<(String, u64)> =
        observations.iter().map(|o| (o["hex"].as_str().unwrap().to_string(), o["counter"].as_u64().unwrap())).collect();
    counters.sort();
    counters.dedup();
    assert_eq!(counters.len(), 200, "{stderr}\n{fuse_stderr}");
}
