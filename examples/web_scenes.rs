//! The captures the web page's tests drop on the page (and the map figure
//! of docs/web.md is drawn from): written to the directory given.
//!
//! ```text
//! cargo run --example web_scenes --features capture -- target/web-scenes
//! ```
//!
//! - `two_aircraft.pcap`: the receiver example's scene, two aircraft 60 m
//!   apart sending Basic ID, Location and the uNMAC extension for 2 s.
//! - `conflict.pcap`: three aircraft for 20 s, each with its operator (System
//!   message). A (east-bound) and B (west-bound) close head-on on the same
//!   line from 540 m to 60 m apart; C flies 700 m north of them. At the end
//!   A–B is closer than the standard Remote ID radius (2 × 7.5 m / 2 +
//!   2 × 40 m + speeds × 1 s > 100 m), every pair with C is 500 m or more apart.

#[path = "support/capture_file.rs"]
mod capture_file;
#[path = "support/sample.rs"]
mod sample;

use ridx::transport::ble;
use ridx::transport::sniffer::LinkType;
use ridx::*;

/// Metres per degree of latitude (near enough for laying out a scene).
const M_PER_DEG_LAT: f64 = 111_320.0;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir = std::path::PathBuf::from(std::env::args().nth(1).ok_or("give the output directory")?);
    std::fs::create_dir_all(&dir)?;
    std::fs::write(dir.join("two_aircraft.pcap"), two_aircraft()?)?;
    std::fs::write(dir.join("conflict.pcap"), conflict()?)?;
    println!("wrote {0}/two_aircraft.pcap and {0}/conflict.pcap", dir.display());
    Ok(())
}

/// One BLE legacy advertisement per message, LE 1M.
fn legacy(
    records: &mut Vec<(f64, Vec<u8>)>,
    t: f64,
    address: [u8; 6],
    counter: u8,
    messages: &[Message],
) -> Result<(), Box<dyn std::error::Error>> {
    let mut air = [0u8; 300];
    for (i, message) in messages.iter().enumerate() {
        let n = ble::build_legacy(address, counter, &message.encode(), &mut air)?;
        records.push((t + 0.01 * i as f64, capture_file::le_ll_with_phdr(0, &air[..n])));
    }
    Ok(())
}

fn two_aircraft() -> Result<Vec<u8>, Box<dyn std::error::Error>> {
    let mut records = Vec::new();
    for step in 0..4u8 {
        let t = 1_700_000_000.0 + 0.5 * f64::from(step);
        let after_hour = 612.0 + 0.5 * f32::from(step);
        let fleet = [
            (
                [0xC0, 0, 0, 0, 0, 1],
                sample::Aircraft::new(b"1581F5FKD229400B", 52.0116, 4.3571, 90.0, 12.0, after_hour)?,
            ),
            ([0xC0, 0, 0, 0, 0, 2], sample::Aircraft::new(b"1596F3A7C2D84E0B", 52.0116, 4.3580, 0.0, 9.5, after_hour)?),
        ];
        for (address, aircraft) in &fleet {
            legacy(&mut records, t, *address, step, &aircraft.messages())?;
        }
    }
    Ok(capture_file::pcap(LinkType::BluetoothLeLlWithPhdr.as_u32(), &records))
}

fn operator(latitude: f64, longitude: f64) -> Result<Message, EncodeError> {
    Ok(System::default()
        .with_operator_location_type(OperatorLocationType::LIVE_GNSS)
        .with_classification_type(ClassificationType::EU)
        .with_operator_latitude(Angle::latitude("operator_latitude", latitude)?)
        .with_operator_longitude(Angle::longitude("operator_longitude", longitude)?)
        .with_area_count(1)
        .with_area_ceiling(Altitude::UNKNOWN)
        .with_area_floor(Altitude::UNKNOWN)
        .with_category_eu(CategoryEu::OPEN)
        .with_class_eu(ClassEu::CLASS_2)
        .with_timestamp(Since2019(250_000_000))
        .into())
}

/// One aircraft of the conflict scene: a straight east or west flight, and
/// where its operator stands (metres east and north of the scene's origin).
#[derive(Clone, Copy)]
struct Flight {
    address: [u8; 6],
    serial: &'static [u8],
    start: (f64, f64),
    direction: f32,
    speed: f32,
    operator: (f64, f64),
}

fn conflict() -> Result<Vec<u8>, Box<dyn std::error::Error>> {
    let (lat0, lon0): (f64, f64) = (50.8634, 4.6808);
    let m_per_deg_lon = M_PER_DEG_LAT * lat0.to_radians().cos();
    let east = |m: f64| lon0 + m / m_per_deg_lon;
    let north = |m: f64| lat0 + m / M_PER_DEG_LAT;
    let mut records = Vec::new();
    let fleet = [
        Flight {
            address: [0xC0, 0, 0, 0, 0, 0xA1],
            serial: b"1581B5FKD229401A",
            start: (-270.0, 0.0),
            direction: 90.0,
            speed: 12.0,
            operator: (-320.0, -80.0),
        },
        Flight {
            address: [0xC0, 0, 0, 0, 0, 0xB2],
            serial: b"1581B5FKD229402B",
            start: (270.0, 0.0),
            direction: 270.0,
            speed: 12.0,
            operator: (330.0, -90.0),
        },
        Flight {
            address: [0xC0, 0, 0, 0, 0, 0xC3],
            serial: b"1596B3A7C2D84E0C",
            start: (-200.0, 700.0),
            direction: 90.0,
            speed: 8.0,
            operator: (-260.0, 640.0),
        },
    ];
    for step in 0..=20u8 {
        let s = f64::from(step);
        let t = 1_700_000_000.0 + s;
        for Flight { address, serial, start: (e0, n0), direction, speed, operator: (oe, on) } in fleet {
            let along = f64::from(speed) * s;
            let e = if direction == 90.0 { e0 + along } else { e0 - along };
            let aircraft = sample::Aircraft::new(serial, north(n0), east(e), direction, speed, 900.0 + s as f32)?;
            let [basic_id, location, _] = aircraft.messages();
            // Standard Remote ID only (no extension): the radius the standard allows.
            legacy(&mut records, t, address, step, &[basic_id, location, operator(north(on), east(oe))?])?;
        }
    }
    records.sort_by(|a, b| a.0.total_cmp(&b.0));
    Ok(capture_file::pcap(LinkType::BluetoothLeLlWithPhdr.as_u32(), &records))
}
