//! The spoof corpus: pcap files written with ridx's own frame builders, one
//! case each, with the verdict its aircraft must get (`tests/data/spoof/MANIFEST.tsv`).
//!
//! Shared by `examples/make_spoof_corpus.rs` (writes the files) and
//! `tests/trust.rs` (checks that the committed files are what this produces,
//! and that every case gets its verdict). Everything is deterministic: a
//! fixed-seed generator for the GNSS noise and the random identities, and
//! Ed25519 signatures (deterministic by construction) from a fixed key.
#![allow(dead_code)]

use ridx::extension::{
    AirframeSize, BroadcastInterval, Candidate, Carriage, Extension, ExtensionBody, PositionError, uas_id_check,
};
use ridx::transport::{BlePhy, ble, wifi};
use ridx::trust::drip;
use ridx::*;

/// pcap link types.
pub const LINKTYPE_IEEE802_11: u32 = 105;
pub const LINKTYPE_BLE_LL: u32 = 251;

/// Capture start (Unix seconds, 2027-01-15): an absolute time, so a DRIP
/// Wrapper's validity window is checked.
pub const START_UNIX_S: f64 = 1_800_000_000.0;

/// The corpus's signing key (seed) and DET; `trusted_keys.txt` trusts it.
pub const SIGNING_SEED: [u8; 32] = *b"ridx spoof corpus test key seed.";
/// The DET is the ORCHID hash of the key's HI (RFC 9374) under RAA 16376, HDA 1025.
pub fn det() -> [u8; 16] {
    drip::det::det_of(16376, 1025, drip::SigningKey::from_bytes(&SIGNING_SEED).verifying_key().as_bytes())
}

/// A CTA-2063-A serial number: manufacturer `RDXA`, length `B` (11), `SN0000000NN`.
pub fn serial(n: u8) -> Vec<u8> {
    format!("RDXABSN00000000{}", n % 10).into_bytes()
}

/// xorshift64*: deterministic noise.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Rng(seed.max(1))
    }
    pub fn next_u64(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    /// Uniform in [0, 1).
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Standard normal (Box–Muller).
    pub fn normal(&mut self) -> f64 {
        let u = self.uniform().max(1e-300);
        let v = self.uniform();
        (-2.0 * u.ln()).sqrt() * (core::f64::consts::TAU * v).cos()
    }
}

/// Which transport a flight is sent on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Link {
    BleLegacy,
    BleExtended,
    WifiBeacon,
    WifiNan,
}

impl Link {
    pub fn link_type(self) -> u32 {
        match self {
            Link::BleLegacy | Link::BleExtended => LINKTYPE_BLE_LL,
            Link::WifiBeacon | Link::WifiNan => LINKTYPE_IEEE802_11,
        }
    }
}

/// One reported state of a flight.
#[derive(Debug, Clone, Copy)]
pub struct Report {
    /// Seconds from the start.
    pub t: f64,
    pub east_m: f64,
    pub north_m: f64,
    pub altitude_m: f64,
    pub speed_mps: f64,
    pub direction_deg: f64,
    pub vertical_mps: f64,
}

/// What a flight claims in its extension and Location.
#[derive(Debug, Clone, Copy)]
pub struct Claims {
    pub sigma_m: f64,
    pub class: HorizontalAccuracy,
    pub interval_s: f64,
    pub airframe_m: f64,
}

pub const HONEST: Claims =
    Claims { sigma_m: 0.5, class: HorizontalAccuracy::METER_3, interval_s: 1.0, airframe_m: 0.9 };

/// Reference point of the corpus (52.0° N, 4.0° E).
pub const LAT0: f64 = 52.0;
pub const LON0: f64 = 4.0;

fn lat_lon(east_m: f64, north_m: f64) -> (f64, f64) {
    let lat = LAT0 + north_m / 111_320.0;
    let lon = LON0 + east_m / (111_320.0 * LAT0.to_radians().cos());
    (lat, lon)
}

pub fn location(r: &Report) -> Location {
    let (lat, lon) = lat_lon(r.east_m, r.north_m);
    let seconds = ((START_UNIX_S + r.t).rem_euclid(3600.0) * 10.0).round() / 10.0;
    Location::default()
        .with_status(Status::AIRBORNE)
        .with_latitude(Angle::latitude("latitude", lat).unwrap())
        .with_longitude(Angle::longitude("longitude", lon).unwrap())
        .with_altitude_geo(Altitude::from_metres("altitude_geo", r.altitude_m as f32).unwrap())
        .with_speed_horizontal(HorizontalSpeed::from_metres_per_second(r.speed_mps as f32).unwrap())
        .with_direction(Direction::from_degrees(r.direction_deg.rem_euclid(360.0) as f32).unwrap())
        .with_speed_vertical(VerticalSpeed::from_metres_per_second(r.vertical_mps as f32).unwrap())
        .with_horiz_accuracy(HorizontalAccuracy::METER_3)
        .with_vert_accuracy(VerticalAccuracy::METER_3)
        .with_speed_accuracy(SpeedAccuracy::MPS_1)
        .with_timestamp(TenthsAfterHour::from_seconds(seconds as f32).unwrap())
}

pub fn basic_id(text: &[u8]) -> BasicId {
    BasicId::new(IdType::SERIAL_NUMBER, UaType::HELICOPTER_OR_MULTIROTOR, UasId::from_text(text).unwrap())
}

pub fn extension(location: &Location, id: &BasicId, claims: &Claims) -> Message {
    let body = ExtensionBody {
        airframe_size: Some(AirframeSize::from_metres(claims.airframe_m).unwrap()),
        horizontal_error: Some(PositionError::from_metres(claims.sigma_m).unwrap()),
        vertical_error: Some(PositionError::from_metres(claims.sigma_m).unwrap()),
        interval: Some(BroadcastInterval::from_seconds(claims.interval_s).unwrap()),
        location_timestamp: location.timestamp().raw(),
        uas_id_check: uas_id_check(&id.uas_id().0),
        ..ExtensionBody::new(Candidate::Two)
    };
    Extension::new(Carriage::SelfId, body).into()
}

/// Authentication pages of a DRIP Wrapper over `messages`, signed (or, with
/// `forge`, with one signature bit flipped).
pub fn drip_pages(messages: &[[u8; 25]], t: f64, forge: bool) -> Vec<Message> {
    let key = drip::SigningKey::from_bytes(&SIGNING_SEED);
    let since_2019 = (START_UNIX_S + t - drip::EPOCH_2019_UNIX_S) as u32;
    let mut data = drip::sign_wrapper(&key, since_2019 - 60, since_2019 + 600, messages, &det());
    if forge && let Some(last) = data.last_mut() {
        *last ^= 0x01;
    }
    let length = data.len();
    let last_page = (length - 17).div_ceil(23) as u8;
    data.resize(17 + 23 * usize::from(last_page), 0);
    let mut pages = Vec::new();
    let first: [u8; 17] = data[..17].try_into().unwrap();
    let page = AuthPage::first(last_page, length as u8, Since2019(since_2019), first).unwrap();
    pages.push(Authentication::new(AuthType::SPECIFIC_AUTHENTICATION, page).into());
    for p in 1..=last_page {
        let at = 17 + 23 * usize::from(p - 1);
        let chunk: [u8; 23] = data[at..at + 23].try_into().unwrap();
        pages.push(Authentication::new(AuthType::SPECIFIC_AUTHENTICATION, AuthPage::other(p, chunk).unwrap()).into());
    }
    pages
}

/// A packet: time from the start (s), link type, bytes.
pub type Packet = (f64, u32, Vec<u8>);

/// Frames carrying `messages` at time `t` on `link` from `address`, with
/// the per-type (BLE legacy) or per-pack counters in `counters`.
pub fn frames(link: Link, address: [u8; 6], t: f64, messages: &[Message], counters: &mut [u8; 17]) -> Vec<Packet> {
    let mut out = Vec::new();
    let mut buffer = [0u8; 700];
    match link {
        Link::BleLegacy => {
            for (i, m) in messages.iter().enumerate() {
                let slot = match m {
                    Message::Extension(_) => 16,
                    other => usize::from(other.message_type().code() & 0xF),
                };
                counters[slot] = counters[slot].wrapping_add(1);
                let n = ble::build_legacy(address, counters[slot], &m.encode(), &mut buffer).unwrap();
                out.push((t + i as f64 * 0.002, LINKTYPE_BLE_LL, buffer[..n].to_vec()));
            }
        }
        _ => {
            for (i, chunk) in messages.chunks(9).enumerate() {
                let pack = MessagePack::new_lenient(chunk).unwrap().encode().as_bytes().to_vec();
                counters[0] = counters[0].wrapping_add(1);
                let n = match link {
                    Link::BleExtended => ble::build_extended(
                        BlePhy::Le1M,
                        address,
                        0x0123,
                        &ble::ExtendedHeaderFields::default(),
                        counters[0],
                        &pack,
                        &mut buffer,
                    ),
                    Link::WifiBeacon => wifi::build_beacon(address, b"RID-corpus", counters[0], &pack, 0, &mut buffer),
                    _ => wifi::build_nan_sdf(address, wifi::DEFAULT_CLUSTER_ID, counters[0], &pack, &mut buffer),
                }
                .unwrap();
                out.push((t + i as f64 * 0.005, link.link_type(), buffer[..n].to_vec()));
            }
        }
    }
    out
}

/// An honest straight-and-turning flight: `seconds` reports at 1 Hz, GNSS
/// noise of `sigma_m` (1-σ per axis) on the reported position.
pub fn honest_track(seconds: u32, speed_mps: f64, sigma_m: f64, seed: u64, offset_east_m: f64) -> Vec<Report> {
    let mut rng = Rng::new(seed);
    let (mut east, mut north, mut heading) = (offset_east_m, 0.0f64, 30.0f64);
    let mut out = Vec::new();
    for i in 0..seconds {
        let t = f64::from(i);
        // A gentle turn: 3°/s from second 5 on.
        let turn = if i >= 5 { 3.0 } else { 0.0 };
        out.push(Report {
            t,
            east_m: east + sigma_m * rng.normal(),
            north_m: north + sigma_m * rng.normal(),
            altitude_m: 60.0 + 0.5 * t,
            speed_mps,
            direction_deg: heading,
            vertical_mps: 0.5,
        });
        // Move with the mean heading over the next second.
        let mean = (heading + turn / 2.0).to_radians();
        east += speed_mps * mean.sin();
        north += speed_mps * mean.cos();
        heading += turn;
    }
    out
}

/// The messages of one second: Basic ID, Location, extension.
pub fn second(report: &Report, id: &BasicId, claims: &Claims) -> Vec<Message> {
    let loc = location(report);
    let ext = extension(&loc, id, claims);
    vec![Message::BasicId(*id), Message::Location(loc), ext]
}

/// One case of the corpus.
pub struct Case {
    pub name: &'static str,
    pub verdict: &'static str,
    /// Checks that must be among the reasons.
    pub reasons: &'static [&'static str],
    pub description: &'static str,
    /// How many aircraft the tracker must report (each gets `verdict`).
    pub aircraft: usize,
    pub link_type: u32,
    pub packets: Vec<Packet>,
}

fn flight(link: Link, address: [u8; 6], id: &BasicId, reports: &[Report], claims: &Claims) -> Vec<Packet> {
    let mut counters = [0u8; 17];
    reports.iter().flat_map(|r| frames(link, address, r.t, &second(r, id, claims), &mut counters)).collect()
}

const BLE_A: [u8; 6] = [0xC5, 0x01, 0x02, 0x03, 0x04, 0x05];
const BLE_B: [u8; 6] = [0xC5, 0x0B, 0x0B, 0x0B, 0x0B, 0x0B];
const WIFI_A: [u8; 6] = [0x02, 0x11, 0x22, 0x33, 0x44, 0x55];

fn signed_flight(forge: bool) -> Vec<Packet> {
    let id = basic_id(&serial(9));
    let mut counters = [0u8; 17];
    let mut out = Vec::new();
    for r in honest_track(20, 8.0, 0.5, 9, 0.0) {
        let mut messages = second(&r, &id, &HONEST);
        let covered: Vec<[u8; 25]> = messages[1..].iter().map(Message::encode).collect();
        messages.extend(drip_pages(&covered, r.t, forge));
        out.extend(frames(Link::BleLegacy, BLE_A, r.t, &messages, &mut counters));
    }
    out
}

/// Every case, in manifest order.
pub fn cases() -> Vec<Case> {
    let mut cases = Vec::new();
    for (name, link, address, seed) in [
        ("honest_ble_legacy", Link::BleLegacy, BLE_A, 1),
        ("honest_ble_extended", Link::BleExtended, BLE_A, 2),
        ("honest_wifi_beacon", Link::WifiBeacon, WIFI_A, 3),
        ("honest_wifi_nan", Link::WifiNan, WIFI_A, 4),
    ] {
        let id = basic_id(&serial(seed as u8));
        cases.push(Case {
            name,
            verdict: "plausible",
            reasons: &[],
            description: "an honest aircraft at 12 m/s turning 3°/s, 0.5 m GNSS noise, claims that match",
            aircraft: 1,
            link_type: link.link_type(),
            packets: flight(link, address, &id, &honest_track(20, 12.0, 0.5, seed, 0.0), &HONEST),
        });
    }

    // Many aircraft from one transmitter: a new random identity and place every second.
    let mut rng = Rng::new(5);
    let mut counters = [0u8; 17];
    let mut packets = Vec::new();
    for i in 0..20u32 {
        let text: Vec<u8> =
            (0..16).map(|_| b"0123456789ABCDEFGHJKLMNPQRSTUVWXYZ"[(rng.next_u64() % 34) as usize]).collect();
        let r = Report {
            t: f64::from(i),
            east_m: 4000.0 * (rng.uniform() - 0.5),
            north_m: 4000.0 * (rng.uniform() - 0.5),
            altitude_m: 100.0,
            speed_mps: 5.0,
            direction_deg: 360.0 * rng.uniform(),
            vertical_mps: 0.0,
        };
        packets.extend(frames(Link::BleLegacy, BLE_A, r.t, &second(&r, &basic_id(&text), &HONEST), &mut counters));
    }
    cases.push(Case {
        name: "many_ids_one_transmitter",
        verdict: "spoofed",
        reasons: &["identity_change"],
        description: "one BLE address announcing a new random UAS ID at a random place every second",
        aircraft: 16,
        link_type: LINKTYPE_BLE_LL,
        packets,
    });

    // Teleporting positions.
    let mut reports = honest_track(20, 10.0, 0.5, 6, 0.0);
    for i in [7, 13] {
        reports[i].east_m += 5000.0;
    }
    cases.push(Case {
        name: "teleport",
        verdict: "spoofed",
        reasons: &["teleport"],
        description: "an honest track whose positions jump 5 km away and back, twice",
        aircraft: 1,
        link_type: LINKTYPE_BLE_LL,
        packets: flight(Link::BleLegacy, BLE_A, &basic_id(&serial(6)), &reports, &HONEST),
    });

    // Speed disagreeing with displacement: moves at 15 m/s, reports 2 m/s.
    let mut reports = honest_track(20, 15.0, 0.5, 7, 0.0);
    for r in &mut reports {
        r.speed_mps = 2.0;
    }
    cases.push(Case {
        name: "speed_vs_displacement",
        verdict: "suspicious",
        reasons: &["track_vs_velocity"],
        description: "moves at 15 m/s while reporting 2 m/s",
        aircraft: 1,
        link_type: LINKTYPE_BLE_LL,
        packets: flight(Link::BleLegacy, BLE_A, &basic_id(&serial(7)), &reports, &HONEST),
    });

    // σ far below the accuracy class.
    let claims = Claims { sigma_m: 0.01, ..HONEST };
    cases.push(Case {
        name: "sigma_below_class",
        verdict: "suspicious",
        reasons: &["sigma_below_accuracy_class"],
        description: "claims σ = 1 cm while its Location declares the 3 m class",
        aircraft: 1,
        link_type: LINKTYPE_BLE_LL,
        packets: flight(Link::BleLegacy, BLE_A, &basic_id(&serial(8)), &honest_track(20, 12.0, 0.5, 8, 0.0), &claims),
    });

    // Δt below the observed interval.
    let claims = Claims { interval_s: 0.05, ..HONEST };
    cases.push(Case {
        name: "interval_below_observed",
        verdict: "suspicious",
        reasons: &["interval_below_observed"],
        description: "claims Δt = 50 ms while its Location arrives once a second",
        aircraft: 1,
        link_type: LINKTYPE_BLE_LL,
        packets: flight(Link::BleLegacy, BLE_A, &basic_id(&serial(1)), &honest_track(20, 12.0, 0.5, 10, 0.0), &claims),
    });

    // Replayed packets: every frame of seconds 0..10 sent again 10 s later, half a second after the live ones.
    let live = flight(Link::BleLegacy, BLE_A, &basic_id(&serial(2)), &honest_track(20, 5.0, 0.5, 11, 0.0), &HONEST);
    let mut packets = live.clone();
    packets.extend(live.iter().filter(|p| p.0 < 10.0).map(|(t, l, b)| (t + 10.5, *l, b.clone())));
    packets.sort_by(|a, b| a.0.total_cmp(&b.0));
    cases.push(Case {
        name: "replayed",
        verdict: "suspicious",
        reasons: &["timestamp_backwards"],
        description: "an honest aircraft's frames recorded and sent again 10.5 s later from its address",
        aircraft: 1,
        link_type: LINKTYPE_BLE_LL,
        packets,
    });

    // One UAS ID in two places at once.
    let id = basic_id(&serial(3));
    let mut packets = flight(Link::BleLegacy, BLE_A, &id, &honest_track(20, 10.0, 0.5, 12, 0.0), &HONEST);
    let clone = flight(Link::BleLegacy, BLE_B, &id, &honest_track(20, 10.0, 0.5, 13, 3000.0), &HONEST);
    packets.extend(clone.into_iter().map(|(t, l, b)| (t + 0.1, l, b)));
    packets.sort_by(|a, b| a.0.total_cmp(&b.0));
    cases.push(Case {
        name: "cloned_id",
        verdict: "spoofed",
        reasons: &["cloned_id"],
        description: "the same serial number from two BLE addresses 3 km apart, at the same times",
        aircraft: 1,
        link_type: LINKTYPE_BLE_LL,
        packets,
    });

    cases.extend(spoofer_cases());

    cases.push(Case {
        name: "forged_signature",
        verdict: "spoofed",
        reasons: &["signature_invalid"],
        description: "a DRIP Wrapper over Location and extension whose signature does not verify with the trusted key",
        aircraft: 1,
        link_type: LINKTYPE_BLE_LL,
        packets: signed_flight(true),
    });
    cases.push(Case {
        name: "valid_signature",
        verdict: "authenticated",
        reasons: &[],
        description: "a DRIP Wrapper over Location and extension signed by the trusted key, every second",
        aircraft: 1,
        link_type: LINKTYPE_BLE_LL,
        packets: signed_flight(false),
    });
    cases
}

/// A pcap file (microsecond timestamps, little-endian) of the packets.
pub fn pcap(link_type: u32, packets: &[Packet]) -> Vec<u8> {
    let mut out = Vec::new();
    out.extend_from_slice(&0xA1B2_C3D4u32.to_le_bytes());
    out.extend_from_slice(&2u16.to_le_bytes());
    out.extend_from_slice(&4u16.to_le_bytes());
    out.extend_from_slice(&0i32.to_le_bytes());
    out.extend_from_slice(&0u32.to_le_bytes());
    out.extend_from_slice(&65_535u32.to_le_bytes());
    out.extend_from_slice(&link_type.to_le_bytes());
    for (t, _, bytes) in packets {
        let micros = ((START_UNIX_S + t) * 1e6).round() as u64;
        out.extend_from_slice(&((micros / 1_000_000) as u32).to_le_bytes());
        out.extend_from_slice(&((micros % 1_000_000) as u32).to_le_bytes());
        out.extend_from_slice(&(bytes.len() as u32).to_le_bytes());
        out.extend_from_slice(&(bytes.len() as u32).to_le_bytes());
        out.extend_from_slice(bytes);
    }
    out
}

/// The manifest: one line per case, `file`, `aircraft` (how many), `verdict` (of each),
/// `reasons` (comma-separated, of each), `description`.
pub fn manifest(cases: &[Case]) -> String {
    let mut out = String::from("# file\taircraft\tverdict\treasons that must be present\tdescription\n");
    for c in cases {
        out.push_str(&format!(
            "{}.pcap\t{}\t{}\t{}\t{}\n",
            c.name,
            c.aircraft,
            c.verdict,
            c.reasons.join(","),
            c.description
        ));
    }
    out
}

/// The trusted-key file of the corpus.
pub fn trusted_keys() -> String {
    let key = drip::SigningKey::from_bytes(&SIGNING_SEED).verifying_key();
    let hex = |b: &[u8]| b.iter().map(|x| format!("{x:02x}")).collect::<String>();
    format!("# DET (RFC 9374 HHIT)          Ed25519 public key\n{} {}\n", hex(&det()), hex(key.as_bytes()))
}

/// Every file of `tests/data/spoof/`, as (name, bytes).
pub fn files() -> Vec<(String, Vec<u8>)> {
    let cases = cases();
    let mut out: Vec<(String, Vec<u8>)> =
        cases.iter().map(|c| (format!("{}.pcap", c.name), pcap(c.link_type, &c.packets))).collect();
    out.push(("MANIFEST.tsv".into(), manifest(&cases).into_bytes()));
    for (name, link) in [
        ("ble_legacy", Link::BleLegacy),
        ("ble_extended", Link::BleExtended),
        ("wifi_beacon", Link::WifiBeacon),
        ("wifi_nan", Link::WifiNan),
    ] {
        out.push((format!("identities/identities_{name}.pcap"), pcap(link.link_type(), &identities(link))));
    }
    out.push(("trusted_keys.txt".into(), trusted_keys().into_bytes()));
    out
}

/// A System message with the operator at `(east_m, north_m)` and a timestamp
/// (s since 2019; 0: none).
pub fn system(east_m: f64, north_m: f64, since_2019: u32) -> Message {
    let (lat, lon) = lat_lon(east_m, north_m);
    System::default()
        .with_operator_latitude(Angle::latitude("operator_latitude", lat).unwrap())
        .with_operator_longitude(Angle::longitude("operator_longitude", lon).unwrap())
        .with_timestamp(Since2019(since_2019))
        .into()
}

/// A Wi-Fi beacon carrying `messages` as one pack with `counter`.
fn beacon(address: [u8; 6], ssid: &[u8], counter: u8, messages: &[Message]) -> Vec<u8> {
    let mut buffer = [0u8; 700];
    let pack = MessagePack::new_lenient(messages).unwrap().encode().as_bytes().to_vec();
    let n = wifi::build_beacon(address, ssid, counter, &pack, 0, &mut buffer).unwrap();
    buffer[..n].to_vec()
}

/// Cases that reproduce what public spoofing tools put on the air
/// (`spec/trust.md` §8, "What the spoofers give away").
fn spoofer_cases() -> Vec<Case> {
    let mut cases = Vec::new();
    let mut rng = Rng::new(77);
    // A scapy Wi-Fi beacon spoofer in its "random" mode: several drones
    // from one fixed source address, each with a machine-made serial
    // ("Spoofed_Serial_" and a number), a static position at speed 0 and
    // an operator position nearby; the frames are built once and resent
    // every 3 s unchanged: one pack counter for ever, a Location timestamp
    // that never advances.
    let address = [0x90, 0x3A, 0xE6, 0x5B, 0xC8, 0xA8];
    let drones: Vec<(BasicId, Report, f64, f64)> = (0..5)
        .map(|_| {
            let text = format!("Spoofed_Serial_{}", 1 + rng.next_u64() % 99_999);
            let r = Report {
                t: 0.0,
                east_m: 1000.0 * (rng.uniform() - 0.5),
                north_m: 1000.0 * (rng.uniform() - 0.5),
                altitude_m: 0.0,
                speed_mps: 0.0,
                direction_deg: 0.0,
                vertical_mps: 0.0,
            };
            (basic_id(text.as_bytes()), r, 100.0 * (rng.uniform() - 0.5), 100.0 * (rng.uniform() - 0.5))
        })
        .collect();
    let mut packets = Vec::new();
    for round in 0..10u32 {
        for (i, (id, r, oe, on)) in drones.iter().enumerate() {
            let messages =
                [Message::BasicId(*id), Message::Location(location(r)), system(r.east_m + oe, r.north_m + on, 0)];
            let t = 3.0 * f64::from(round) + 0.01 * i as f64;
            packets.push((t, LINKTYPE_IEEE802_11, beacon(address, b"AnafiThermal-Spoofed", 0x5D, &messages)));
        }
    }
    cases.push(Case {
        name: "scapy_beacon_swarm",
        verdict: "spoofed",
        reasons: &["identity_change", "broadcast_frozen"],
        description: "a scapy beacon spoofer: 5 machine-made serials from one address, frames built once and resent every 3 s (counter and timestamp never move)",
        aircraft: 5,
        link_type: LINKTYPE_IEEE802_11,
        packets,
    });

    // The same tool's manual mode: one drone stepped ~11 m per key press,
    // the frame rebuilt each time (so the timestamp advances), the pack
    // counter still fixed and the speed 0.
    let id = basic_id(b"Spoofed_Serial_4242");
    let mut packets = Vec::new();
    for round in 0..10u32 {
        let r = Report {
            t: 3.0 * f64::from(round),
            east_m: 0.0,
            north_m: 11.1 * f64::from(round),
            altitude_m: 0.0,
            speed_mps: 0.0,
            direction_deg: 0.0,
            vertical_mps: 0.0,
        };
        let messages = [Message::BasicId(id), Message::Location(location(&r)), system(30.0, -40.0, 0)];
        packets.push((r.t, LINKTYPE_IEEE802_11, beacon(address, b"AnafiThermal-Spoofed", 0x5D, &messages)));
    }
    cases.push(Case {
        name: "scapy_beacon_manual",
        verdict: "suspicious",
        reasons: &["counter_stuck"],
        description: "a scapy beacon spoofer's manual mode: the frame changes every 3 s, its pack counter never does",
        aircraft: 1,
        link_type: LINKTYPE_IEEE802_11,
        packets,
    });

    // A cheap-board spoofer (ESP8266/ESP32/nRF52 sketches on an
    // open-source transmitter library): the board's clock is set to a fixed
    // date at boot (years before the receive time), so the System
    // timestamp and the Location's seconds after the hour come from that
    // clock; the ID is 16 random characters; updates every 200 ms with a
    // random heading and climb.
    let text: Vec<u8> = (0..16)
        .map(|_| b"0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"[(rng.next_u64() % 62) as usize])
        .collect();
    let id = basic_id(&text);
    let board_epoch = 1_671_184_800.0; // the fixed boot date, Unix s
    let mut counters = [0u8; 17];
    let mut packets = Vec::new();
    let (mut east, mut north, mut heading, mut z) = (0.0f64, 0.0f64, 0.0f64, 50.0f64);
    for step in 0..60u32 {
        let t = 0.2 * f64::from(step);
        let speed = 5.0;
        heading = (heading + 40.0 * (rng.uniform() - 0.5)).rem_euclid(360.0);
        east += speed * 0.2 * heading.to_radians().sin();
        north += speed * 0.2 * heading.to_radians().cos();
        z = (z + 20.0 * (rng.uniform() - 0.5)).clamp(10.0, 300.0);
        // The capture starts 17 min 23 s after the board booted.
        let board_clock = board_epoch + 1043.0 + t;
        let r = Report {
            t,
            east_m: east,
            north_m: north,
            altitude_m: z,
            speed_mps: speed,
            direction_deg: heading,
            vertical_mps: 0.0,
        };
        let seconds = (board_clock.rem_euclid(3600.0) * 10.0).round() / 10.0;
        let loc = location(&r).with_timestamp(TenthsAfterHour::from_seconds(seconds as f32).unwrap());
        let since_2019 = (board_clock - drip::EPOCH_2019_UNIX_S) as u32;
        let messages = [Message::BasicId(id), Message::Location(loc), system(10.0, 10.0, since_2019)];
        packets.extend(frames(Link::BleLegacy, [0xE4, 0x5F, 0x01, 0x23, 0x45, 0x67], t, &messages, &mut counters));
    }
    cases.push(Case {
        name: "esp_board_clock",
        verdict: "suspicious",
        reasons: &["system_timestamp_far"],
        description: "a cheap-board spoofer whose clock starts at a fixed date years before the receive time, random 16-character ID",
        aircraft: 1,
        link_type: LINKTYPE_BLE_LL,
        packets,
    });
    cases
}

/// Three UAS IDs behind one address on `link`, each flying its own lane
/// (latitude 52.01, 52.02, 52.03): per second, each identity's Basic ID and
/// Location in turn (one pack each on the pack transports).
pub fn identities(link: Link) -> Vec<Packet> {
    let address = [0xC6, 0x1D, 0x1D, 0x1D, 0x1D, 0x01];
    let mut counters = [0u8; 17];
    let mut out = Vec::new();
    for second in 0..10u32 {
        for lane in 1..=3u32 {
            let id = basic_id(format!("RDXA3SN{lane}").as_bytes());
            let r = Report {
                t: f64::from(second) + 0.1 * f64::from(lane),
                east_m: 8.0 * f64::from(second),
                north_m: 1113.2 * f64::from(lane),
                altitude_m: 50.0,
                speed_mps: 8.0,
                direction_deg: 90.0,
                vertical_mps: 0.0,
            };
            out.extend(frames(
                link,
                address,
                r.t,
                &[Message::BasicId(id), Message::Location(location(&r))],
                &mut counters,
            ));
        }
    }
    out
}
