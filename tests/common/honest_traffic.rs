//! Honest traffic at scale, for the false-alarm measurement of
//! `spec/trust.md` §7: flights of the study's flight model
//! (`ridx::study::model`, straight tracks across the study square at the
//! paper's speed categories, take-offs spread over a window) rendered as the
//! broadcasts an honest transmitter sends, through ridx's frame builders and
//! parsers into a tracker, judged as a receiver would.
//!
//! What each aircraft draws (deterministically from the seed):
//! - its transports: BLE legacy alone, BLE legacy with BLE extended (one
//!   address), BLE legacy with Wi-Fi beacon (two addresses, merged by UAS ID)
//!   or Wi-Fi NAN alone; on BLE, an address rotated every 5 to 15 minutes;
//! - its Location interval Δt, log-uniform in [20 ms, 3 s];
//! - its GNSS error: a first-order Gauss–Markov process (τ = 30 s) of 1-σ
//!   0.3–3 m per axis plus white noise of a fifth of that, the Location's
//!   accuracy class the standard's 95 % class for the total 1-σ; vertical
//!   likewise; speed reported with 0.1 m/s noise;
//! - a packet loss rate of 0–30 % and a receive jitter of up to 5 ms.
//!
//! Each second it also sends Basic ID (a CTA-2063-A serial), System (the
//! operator at the take-off point, the GNSS time) and Operator ID.
#![allow(dead_code)]

use ridx::study::model::{FleetModel, Takeoff, batch_flights};
use ridx::tracker::Tracker;
use ridx::transport::sniffer::{LinkType, parse_remote_id};
use ridx::transport::{BlePhy, ble, wifi};
use ridx::trust::{Trust, TrustLevel};
use ridx::*;

/// Receive times count from this absolute time (Unix s, 2027-01-15).
pub const START_UNIX_S: f64 = 1_800_000_000.0;
/// Aircraft judged every this many seconds.
pub const JUDGE_EVERY_S: f64 = 10.0;

/// What a run measured.
#[derive(Debug, Default, Clone)]
pub struct Measured {
    /// Aircraft flown.
    pub aircraft: u64,
    /// Flight time, hours.
    pub aircraft_hours: f64,
    /// Judgements made (one per aircraft every [`JUDGE_EVERY_S`]).
    pub judgements: u64,
    /// Judgements not `plausible`.
    pub not_plausible: u64,
    /// Aircraft that were ever not `plausible`.
    pub aircraft_flagged: u64,
    /// Scene judgements made, and those with an alarm.
    pub scenes: u64,
    pub scene_alarms: u64,
    /// Frames received.
    pub frames: u64,
    /// The reasons seen, by check name.
    pub reasons: std::collections::BTreeMap<&'static str, u64>,
}

/// xorshift64*.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn uniform(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn normal(&mut self) -> f64 {
        let u = self.uniform().max(1e-300);
        (-2.0 * u.ln()).sqrt() * (core::f64::consts::TAU * self.uniform()).cos()
    }
}

#[derive(Clone, Copy, PartialEq)]
enum Links {
    BleLegacy,
    BleBoth,
    BleAndBeacon,
    Nan,
}

struct Plan {
    links: Links,
    interval_s: f64,
    sigma_m: f64,
    loss: f64,
    rotate_s: f64,
    serial: BasicId,
    index: u64,
}

fn serial(n: u64) -> BasicId {
    let text = format!("RDXAB{n:011}");
    BasicId::new(IdType::SERIAL_NUMBER, UaType::HELICOPTER_OR_MULTIROTOR, UasId::from_text(text.as_bytes()).unwrap())
}

fn class_for(sigma: f64) -> (HorizontalAccuracy, VerticalAccuracy) {
    (
        HorizontalAccuracy::from_metres((2.4477 * sigma) as f32),
        VerticalAccuracy::from_metres((1.96 * 1.5 * sigma) as f32),
    )
}

/// One batch: `n` flights of the study model taking off over `window_s`,
/// flown and judged in one tracker. Returns what it measured.
pub fn run_batch(seed: u64, batch: u64, n: usize, window_s: f64, trust: &Trust, out: &mut Measured) {
    let model = FleetModel { takeoff: Takeoff::Window(window_s), ..FleetModel::default() };
    let mut flights = Vec::new();
    batch_flights(seed, n, batch, &model, &mut flights);
    let mut rng = Rng(seed ^ batch.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1);
    // Flights shorter than a minute or longer than 20 minutes are cut to that range.
    let plans: Vec<Plan> = flights
        .iter()
        .enumerate()
        .map(|(i, _)| {
            let links = match rng.next() % 4 {
                0 => Links::BleLegacy,
                1 => Links::BleBoth,
                2 => Links::BleAndBeacon,
                _ => Links::Nan,
            };
            Plan {
                links,
                interval_s: (0.02f64.ln() + rng.uniform() * (3.0f64.ln() - 0.02f64.ln())).exp(),
                sigma_m: 0.3 + 2.7 * rng.uniform(),
                loss: 0.3 * rng.uniform(),
                rotate_s: 300.0 + 600.0 * rng.uniform(),
                serial: serial(batch * 1_000_000 + i as u64),
                index: batch * 1_000_000 + i as u64,
            }
        })
        .collect();
    let mut tracker = Tracker::new();
    // Events: (time, aircraft, kind 0 = Location, 1 = the 1 Hz messages).
    let mut events: Vec<(f64, usize, u8)> = Vec::new();
    for (i, (f, p)) in flights.iter().zip(&plans).enumerate() {
        let duration = f.duration_s.clamp(60.0, 1200.0);
        out.aircraft += 1;
        out.aircraft_hours += duration / 3600.0;
        let mut t = f.takeoff_s + p.interval_s * rng.uniform();
        while t < f.takeoff_s + duration {
            events.push((t, i, 0));
            t += p.interval_s;
        }
        let mut t = f.takeoff_s + rng.uniform();
        while t < f.takeoff_s + duration {
            events.push((t, i, 1));
            t += 1.0;
        }
    }
    events.sort_by(|a, b| a.0.total_cmp(&b.0));
    // Per aircraft: Gauss–Markov error state (e, n, up), counters, flagged.
    let mut error = vec![[0.0f64; 3]; flights.len()];
    let mut last_error_t = vec![f64::NAN; flights.len()];
    let mut counters = vec![[0u8; 17]; flights.len()];
    let mut flagged = vec![false; flights.len()];
    let mut next_judge = JUDGE_EVERY_S;
    let mut buffer = [0u8; 700];
    let frame_lat0 = 52.0;
    for (t, i, kind) in events {
        while t > next_judge {
            judge(&tracker, trust, next_judge, &flights, &plans, &mut flagged, out);
            next_judge += JUDGE_EVERY_S;
        }
        let (f, p) = (&flights[i], &plans[i]);
        let duration = f.duration_s.clamp(60.0, 1200.0);
        let along = ((t - f.takeoff_s) / duration).clamp(0.0, 1.0);
        let truth = [f.start[0] + along * (f.end[0] - f.start[0]), f.start[1] + along * (f.end[1] - f.start[1])];
        let speed = (f.end[0] - f.start[0]).hypot(f.end[1] - f.start[1]) / duration;
        let heading = (f.end[0] - f.start[0]).atan2(f.end[1] - f.start[1]).to_degrees().rem_euclid(360.0);
        // The error process, stepped to t.
        let dt = if last_error_t[i].is_nan() { 1e9 } else { t - last_error_t[i] };
        let rho = (-dt / 30.0).exp();
        for e in error[i].iter_mut() {
            *e = rho * *e + p.sigma_m * (1.0 - rho * rho).sqrt() * rng.normal();
        }
        last_error_t[i] = t;
        let white = p.sigma_m / 5.0;
        let east = truth[0] + error[i][0] + white * rng.normal();
        let north = truth[1] + error[i][1] + white * rng.normal();
        let altitude = 60.0 + 1.5 * error[i][2] + white * rng.normal();
        let lat = frame_lat0 + north / 111_320.0;
        let lon = 4.0 + east / (111_320.0 * frame_lat0.to_radians().cos());
        let absolute = START_UNIX_S + t;
        let messages: Vec<Message> = if kind == 0 {
            let (h, v) = class_for(p.sigma_m * 1.02);
            let seconds = (absolute.rem_euclid(3600.0) * 10.0).floor() / 10.0;
            vec![
                Location::default()
                    .with_status(Status::AIRBORNE)
                    .with_latitude(Angle::latitude("latitude", lat).unwrap())
                    .with_longitude(Angle::longitude("longitude", lon).unwrap())
                    .with_altitude_geo(Altitude::from_metres("altitude_geo", altitude as f32).unwrap())
                    .with_speed_horizontal(
                        HorizontalSpeed::from_metres_per_second((speed + 0.1 * rng.normal()).max(0.0) as f32).unwrap(),
                    )
                    .with_direction(Direction::from_degrees(heading as f32).unwrap())
                    .with_speed_vertical(VerticalSpeed::from_metres_per_second(0.0).unwrap())
                    .with_horiz_accuracy(h)
                    .with_vert_accuracy(v)
                    .with_speed_accuracy(SpeedAccuracy::MPS_1)
                    .with_timestamp(TenthsAfterHour::from_seconds(seconds as f32).unwrap())
                    .into(),
            ]
        } else {
            let olat = frame_lat0 + f.start[1] / 111_320.0;
            let olon = 4.0 + f.start[0] / (111_320.0 * frame_lat0.to_radians().cos());
            vec![
                Message::BasicId(p.serial),
                System::default()
                    .with_operator_latitude(Angle::latitude("operator_latitude", olat).unwrap())
                    .with_operator_longitude(Angle::longitude("operator_longitude", olon).unwrap())
                    .with_timestamp(Since2019((absolute - 1_546_300_800.0) as u32))
                    .into(),
                OperatorId::from_text(OperatorIdType::OPERATOR_ID, format!("OP{}", p.index).as_bytes()).unwrap().into(),
            ]
        };
        // The addresses: BLE rotated every rotate_s, Wi-Fi fixed.
        let epoch = ((t - f.takeoff_s) / p.rotate_s) as u64;
        let ble_address = {
            let b = (p.index * 64 + epoch).to_le_bytes();
            [0xC0 | (b[4] & 0x3F), b[3], b[2], b[1], b[0], 0x5A]
        };
        let wifi_address = {
            let b = p.index.to_le_bytes();
            [0x02, b[4], b[3], b[2], b[1], b[0]]
        };
        let links: &[u8] = match p.links {
            Links::BleLegacy => &[0],
            Links::BleBoth => &[0, 1],
            Links::BleAndBeacon => &[0, 2],
            Links::Nan => &[3],
        };
        for link in links {
            let c = &mut counters[i];
            let mut sent: Vec<(LinkType, Vec<u8>)> = Vec::new();
            match link {
                0 => {
                    for m in &messages {
                        let slot = usize::from(m.message_type().code() & 0xF);
                        c[slot] = c[slot].wrapping_add(1);
                        let n = ble::build_legacy(ble_address, c[slot], &m.encode(), &mut buffer).unwrap();
                        sent.push((LinkType::BluetoothLeLl, buffer[..n].to_vec()));
                    }
                }
                _ => {
                    let pack = MessagePack::new_lenient(&messages).unwrap().encode().as_bytes().to_vec();
                    c[16] = c[16].wrapping_add(1);
                    let n = match link {
                        1 => ble::build_extended(
                            BlePhy::Le1M,
                            ble_address,
                            0x0123,
                            &ble::ExtendedHeaderFields::default(),
                            c[16],
                            &pack,
                            &mut buffer,
                        ),
                        2 => wifi::build_beacon(wifi_address, b"RID", c[16], &pack, 0, &mut buffer),
                        _ => wifi::build_nan_sdf(wifi_address, wifi::DEFAULT_CLUSTER_ID, c[16], &pack, &mut buffer),
                    }
                    .unwrap();
                    let link_type = if *link == 1 { LinkType::BluetoothLeLl } else { LinkType::Ieee80211 };
                    sent.push((link_type, buffer[..n].to_vec()));
                }
            }
            for (link_type, bytes) in sent {
                if rng.uniform() < p.loss {
                    continue;
                }
                if let Ok(Some(frame)) = parse_remote_id(link_type, &bytes) {
                    out.frames += 1;
                    tracker.receive_frame(absolute + 0.005 * rng.uniform(), &frame);
                }
            }
        }
        tracker.expire(absolute, 30.0);
    }
    judge(&tracker, trust, next_judge, &flights, &plans, &mut flagged, out);
    out.aircraft_flagged += flagged.iter().filter(|f| **f).count() as u64;
}

fn judge(
    tracker: &Tracker,
    trust: &Trust,
    _time: f64,
    _flights: &[ridx::study::model::Flight],
    plans: &[Plan],
    flagged: &mut [bool],
    out: &mut Measured,
) {
    for aircraft in tracker.aircraft() {
        let assessment = trust.assess(aircraft);
        out.judgements += 1;
        if assessment.verdict != TrustLevel::Plausible {
            out.not_plausible += 1;
            for f in assessment.reasons() {
                *out.reasons.entry(f.check.as_str()).or_insert(0) += 1;
            }
            if let Some((id, _)) = aircraft.basic_ids().next()
                && let Some(i) = plans.iter().position(|p| p.serial == *id)
                && let Some(flag) = flagged.get_mut(i)
            {
                *flag = true;
            }
        }
    }
    out.scenes += 1;
    let scene = trust.judge_scene(tracker);
    if scene.alarmed() {
        out.scene_alarms += 1;
        for a in &scene.alarms {
            *out.reasons.entry(a.kind.as_str()).or_insert(0) += 1;
        }
    }
}
