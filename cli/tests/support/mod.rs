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

/// One simulated aircraft flying straight at constant speed.
#[derive(Debug, Clone, Copy)]
pub struct Flight {
    pub serial: &'static [u8],
    pub address: [u8; 6],
    /// Position at t = 0 (degrees).
    pub latitude: f64,
    pub longitude: f64,
    /// Track (degrees from north) and speed (m/s).
    pub direction_deg: f32,
    pub speed_mps: f32,
}

/// Metres per degree of latitude (the spherical Earth of the simulation).
pub const METRES_PER_DEGREE: f64 = 111_195.0;

impl Flight {
    /// Basic ID and Location at `t` seconds (`base` the capture time of t = 0).
    pub fn messages(&self, base: f64, t: f64) -> [[u8; 25]; 2] {
        use ridx::*;
        let travelled = f64::from(self.speed_mps) * t;
        let (s, c) = f64::from(self.direction_deg).to_radians().sin_cos();
        let latitude = self.latitude + travelled * c / METRES_PER_DEGREE;
        let longitude = self.longitude + travelled * s / (METRES_PER_DEGREE * self.latitude.to_radians().cos());
        let basic_id = BasicId::new(
            IdType::SERIAL_NUMBER,
            UaType::HELICOPTER_OR_MULTIROTOR,
            UasId::from_text(self.serial).unwrap(),
        );
        let location = Location::default()
            .with_status(Status::AIRBORNE)
            .with_direction(Direction::from_degrees(self.direction_deg).unwrap())
            .with_speed_horizontal(HorizontalSpeed::from_metres_per_second(self.speed_mps).unwrap())
            .with_speed_vertical(VerticalSpeed::from_metres_per_second(0.0).unwrap())
            .with_latitude(Angle::latitude("latitude", latitude).unwrap())
            .with_longitude(Angle::longitude("longitude", longitude).unwrap())
            .with_altitude_geo(Altitude::from_metres("altitude_geo", 120.0).unwrap())
            .with_height_type(HeightType::OVER_TAKEOFF)
            .with_height(Altitude::from_metres("height", 100.0).unwrap())
            .with_horiz_accuracy(HorizontalAccuracy::from_metres(3.0))
            .with_vert_accuracy(VerticalAccuracy::from_metres(4.0))
            .with_speed_accuracy(SpeedAccuracy::MPS_0_3)
            .with_timestamp(TenthsAfterHour::from_seconds(((base + t) % 3600.0) as f32).unwrap())
            .with_ts_accuracy(TimestampAccuracy::from_seconds(0.1));
        [Message::from(basic_id).encode(), Message::from(location).encode()]
    }
}

/// A pcap of `flights` broadcasting a Basic ID and a Location each second
/// (BLE legacy, counters stepping by one) for `seconds`, from capture time `base`.
pub fn flights_capture(flights: &[Flight], base: f64, seconds: u32) -> Vec<u8> {
    let mut out = pcap_header(LINKTYPE_BLE_LL);
    for step in 0..seconds {
        let t = f64::from(step);
        for (i, flight) in flights.iter().enumerate() {
            let [basic_id, location] = flight.messages(base, t);
            let time = base + t + 0.01 * i as f64;
            out.extend(ble_record(time, flight.address, step as u8, &basic_id));
            out.extend(ble_record(time + 0.001, flight.address, step as u8, &location));
        }
    }
    out
}
