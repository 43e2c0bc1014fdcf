//! The six scenarios of the public Remote ID spoof/flood benchmark
//! (`remoteid-spoof-benchmark` 0.1.0), rebuilt from its published scenario
//! definitions with ridx's own frame builders: every unit sends, per tick,
//! Basic ID, Location, System and Operator ID as BLE 4 legacy
//! advertisements carrying one counter; 2 ticks a second for 10 s unless a
//! scenario says otherwise. [`GROUND_TRUTH`] is the benchmark manifest's
//! ground truth (scenario, whether an alarm is expected, the real drone's
//! address).
#![allow(dead_code)]

use ridx::transport::{BlePhy, RemoteIdFrame, ble};
use ridx::*;

/// Start of every scenario (Unix s, 2024-06-01 00:00 UTC, as the benchmark's).
pub const START_S: f64 = 1_717_200_000.0;
const METRES_PER_DEGREE: f64 = 111_320.0;

/// (scenario, expect_alarm, real transmitter) from the benchmark's manifest.
pub const GROUND_TRUTH: [(&str, bool, Option<&str>); 6] = [
    ("clean_baseline", false, None),
    ("single_spoof", true, None),
    ("cloned_id", true, Some("02:00:00:00:77:77")),
    ("templated_flood", true, Some("02:00:00:00:77:77")),
    ("colocated", true, None),
    ("count_spike", true, None),
];

/// One received advertisement: time (s), address, counter, the 25 bytes.
pub type Emitted = (f64, [u8; 6], u8, [u8; 25]);

fn address(seed: u32) -> [u8; 6] {
    let b = seed.to_be_bytes();
    [0x02, 0x00, b[0], b[1], b[2], b[3]]
}

/// An ANSI/CTA-2063-A serial from a manufacturer code and a body (the
/// benchmark drops characters outside 0-9/A-Z and O, I, keeps at most 15).
fn serial(code: &str, body: &str) -> String {
    let body: String = body
        .chars()
        .map(|c| c.to_ascii_uppercase())
        .filter(|c| c.is_ascii_alphanumeric() && *c != 'O' && *c != 'I')
        .take(15)
        .collect();
    let n = body.len() as u8;
    let length = if n <= 9 { (b'0' + n) as char } else { (b'A' + n - 10) as char };
    format!("{code}{length}{body}")
}

fn advance(lat: f64, lon: f64, heading_deg: f64, speed: f64, dt: f64) -> (f64, f64) {
    let h = heading_deg.to_radians();
    (
        lat + speed * dt * h.cos() / METRES_PER_DEGREE,
        lon + speed * dt * h.sin() / (METRES_PER_DEGREE * lat.to_radians().cos()),
    )
}

struct Unit<'a> {
    serial: &'a str,
    operator_id: &'a str,
    address: [u8; 6],
    lat: f64,
    lon: f64,
    heading_deg: f64,
    speed_mps: f64,
    operator: (f64, f64),
    area_count: u16,
}

fn cycle(out: &mut Vec<Emitted>, u: &Unit, t: f64, counter: u8, altitude: f64) {
    let basic = BasicId::new(
        IdType::SERIAL_NUMBER,
        UaType::HELICOPTER_OR_MULTIROTOR,
        UasId::from_text(u.serial.as_bytes()).unwrap(),
    );
    let location = Location::default()
        .with_status(Status::AIRBORNE)
        .with_latitude(Angle::latitude("latitude", u.lat).unwrap())
        .with_longitude(Angle::longitude("longitude", u.lon).unwrap())
        .with_altitude_geo(Altitude::from_metres("altitude_geo", altitude as f32).unwrap())
        .with_height(Altitude::from_metres("height", altitude as f32).unwrap())
        .with_direction(
            Direction::from_degrees(if u.speed_mps > 0.0 { u.heading_deg as f32 % 360.0 } else { 0.0 }).unwrap(),
        )
        .with_speed_horizontal(HorizontalSpeed::from_metres_per_second(u.speed_mps as f32).unwrap())
        .with_speed_vertical(VerticalSpeed::from_metres_per_second(0.0).unwrap());
    let system = System::default()
        .with_operator_latitude(Angle::latitude("operator_latitude", u.operator.0).unwrap())
        .with_operator_longitude(Angle::longitude("operator_longitude", u.operator.1).unwrap())
        .with_area_count(u.area_count)
        .with_operator_altitude_geo(Altitude::from_metres("operator_altitude_geo", 0.0).unwrap());
    let operator = OperatorId::from_text(OperatorIdType::OPERATOR_ID, u.operator_id.as_bytes()).unwrap();
    for m in
        [Message::BasicId(basic), Message::Location(location), Message::System(system), Message::OperatorId(operator)]
    {
        out.push((t, u.address, counter, m.encode()));
    }
}

const OPERATOR: (f64, f64) = (40.7121, -74.0070);

fn flood(fakes: u32, shared_address: bool, sequential: bool, frozen_counter: bool, real: &str) -> Vec<Emitted> {
    let mut out = Vec::new();
    for tick in 0..20u32 {
        let t = START_S + f64::from(tick) * 0.5;
        for i in 0..fakes {
            let s = if sequential { serial("1581", &format!("FAKE{i:05}")) } else { serial("1581", "CLONE0001") };
            let unit = Unit {
                serial: &s,
                operator_id: "OP-FLOOD-SPOOFER",
                address: if shared_address { address(0xF000) } else { address(0x1000 + i) },
                lat: OPERATOR.0 + 0.0005,
                lon: OPERATOR.1 + 0.0005,
                heading_deg: 0.0,
                speed_mps: 0.0,
                operator: OPERATOR,
                area_count: 1,
            };
            cycle(&mut out, &unit, t, if frozen_counter { 0 } else { tick as u8 }, 60.0);
        }
        let (lat, lon) = advance(40.7128, -74.0060, 90.0, 12.0, f64::from(tick) * 0.5);
        let unit = Unit {
            serial: real,
            operator_id: "OP-REAL-OPERATOR01",
            address: address(0x7777),
            lat,
            lon,
            heading_deg: 90.0,
            speed_mps: 12.0,
            operator: (40.7128 - 0.0003, -74.0060 - 0.0003),
            area_count: 1,
        };
        cycle(&mut out, &unit, t, tick as u8, 80.0 + f64::from(tick));
    }
    out
}

/// The advertisements of one scenario, in time order.
pub fn scenario(name: &str) -> Vec<Emitted> {
    let mut out = Vec::new();
    match name {
        "clean_baseline" => {
            for i in 0..6u32 {
                let s = serial("1581", &format!("HONEST{i:04}"));
                let (lat0, lon0) = (40.7128 + f64::from(i) * 0.01, -74.0060 - f64::from(i) * 0.01);
                let (heading, speed) = (45.0 + f64::from(i) * 30.0, 8.0 + f64::from(i));
                for tick in 0..20u32 {
                    let (lat, lon) = advance(lat0, lon0, heading, speed, f64::from(tick) * 0.5);
                    let unit = Unit {
                        serial: &s,
                        operator_id: "OP-LICENSED-FLYER1",
                        address: address(0x3000 + i),
                        lat,
                        lon,
                        heading_deg: heading,
                        speed_mps: speed,
                        operator: (lat0 - 0.0002, lon0 - 0.0002),
                        area_count: 1,
                    };
                    cycle(&mut out, &unit, START_S + f64::from(tick) * 0.5, tick as u8, 50.0 + f64::from(tick));
                }
            }
        }
        "single_spoof" => {
            let s = serial("1581", "FAKECLONE");
            for tick in 0..20u32 {
                for (a, lat, lon) in [(0xA1, 40.7128, -74.0060), (0xB2, 40.9000, -73.8000)] {
                    let unit = Unit {
                        serial: &s,
                        operator_id: "OP-CLONE-TARGET001",
                        address: address(a),
                        lat,
                        lon,
                        heading_deg: 0.0,
                        speed_mps: 0.0,
                        operator: OPERATOR,
                        area_count: 1,
                    };
                    cycle(&mut out, &unit, START_S + f64::from(tick) * 0.5, 0, 100.0);
                }
            }
        }
        "cloned_id" => out = flood(40, false, false, true, "1581CREAL9Z8Y7X65"),
        "templated_flood" => out = flood(500, true, true, false, "1581CREAL7A4F2C91"),
        "colocated" => {
            for i in 0..12u32 {
                let s = serial("1581", &format!("CLUSTER{i:03}"));
                for tick in 0..20u32 {
                    let unit = Unit {
                        serial: &s,
                        operator_id: "OP-COLOCATED-GROUP",
                        address: address(0x6000 + i),
                        lat: OPERATOR.0 + 0.0003 + f64::from(i) * 0.00002,
                        lon: OPERATOR.1 + 0.0003 + f64::from(i) * 0.00002,
                        heading_deg: 0.0,
                        speed_mps: 0.0,
                        operator: OPERATOR,
                        area_count: 12,
                    };
                    cycle(&mut out, &unit, START_S + f64::from(tick) * 0.5, tick as u8, 70.0);
                }
            }
        }
        "count_spike" => {
            for i in 0..60u32 {
                let s = serial("1581", &format!("SPIKE{i:05}"));
                let unit = Unit {
                    serial: &s,
                    operator_id: "OP-SPIKE-SOURCE001",
                    address: address(0x5000 + i),
                    lat: OPERATOR.0 + f64::from(i % 20) * 0.0001,
                    lon: OPERATOR.1 + f64::from(i % 20) * 0.0001,
                    heading_deg: 0.0,
                    speed_mps: 0.0,
                    operator: OPERATOR,
                    area_count: 1,
                };
                cycle(&mut out, &unit, START_S + f64::from(i) / 60.0, 0, 40.0);
            }
        }
        other => panic!("no scenario {other}"),
    }
    out.sort_by(|a, b| a.0.total_cmp(&b.0));
    out
}

/// The scenario as BLE 4 legacy link-layer packets, through the parser, into a tracker.
pub fn track(name: &str) -> tracker::Tracker {
    let mut tracker = tracker::Tracker::new();
    let mut air = [0u8; 64];
    for (t, address, counter, bytes) in scenario(name) {
        let n = ble::build_legacy(address, counter, &bytes, &mut air).unwrap();
        let frame: RemoteIdFrame<'_> = ble::parse_link_layer(&air[..n], BlePhy::Le1M).unwrap().unwrap();
        tracker.receive_frame(t, &frame);
    }
    tracker
}
