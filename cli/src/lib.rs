//! The command-line tool's logic, as functions the binary and the tests share
//! (feature `cli`).

pub mod dji;
pub mod figures;
pub mod input;
#[cfg(feature = "pcap")]
pub mod interface;
pub mod live;
#[cfg(feature = "mqtt")]
pub mod mqtt;
#[cfg(feature = "serve")]
pub mod serve;
pub mod study;
pub mod vendor;

use std::string::{String, ToString};
use std::vec::Vec;

use ridx::Message;
// The JSON lines themselves live in the library (ridx::json_lines), shared
// with the web page; their names stay reachable here.
pub use ridx::json_lines::{
    self, EncodeErrorOrJson, address_text, aircraft_json, capture_line, decode_line, encode_line, error_line, hex,
    input as json_input, message_from_json, payload_json, payload_value_json, text,
};
use ridx::json_lines::{SUMMARY_TYPES, messages_of_hex, messages_of_json, uas_id_text};

pub mod trust;

/// Example messages the demo decodes: one of each type and a pack, as
/// (description, bytes), built with the library's constructors.
pub fn examples() -> Vec<(&'static str, Vec<u8>)> {
    use ridx::*;
    let basic_id: Message = BasicId::new(
        IdType::SERIAL_NUMBER,
        UaType::HELICOPTER_OR_MULTIROTOR,
        UasId::from_text(b"1596F3A7C2D84E0B").expect("16 bytes fit"),
    )
    .into();
    let location = Location::default()
        .with_status(Status::AIRBORNE)
        .with_direction(Direction::from_degrees(87.0).expect("in range"))
        .with_speed_horizontal(HorizontalSpeed::from_metres_per_second(12.5).expect("in range"))
        .with_speed_vertical(VerticalSpeed::from_metres_per_second(-0.5).expect("in range"))
        .with_latitude(Angle::latitude("latitude", 50.8634286).expect("in range"))
        .with_longitude(Angle::longitude("longitude", 4.6808012).expect("in range"))
        .with_altitude_baro(Altitude::from_metres("altitude_baro", 112.5).expect("in range"))
        .with_altitude_geo(Altitude::from_metres("altitude_geo", 158.0).expect("in range"))
        .with_height_type(HeightType::OVER_TAKEOFF)
        .with_height(Altitude::from_metres("height", 95.5).expect("in range"))
        .with_horiz_accuracy(HorizontalAccuracy::from_metres(2.4))
        .with_vert_accuracy(VerticalAccuracy::from_metres(4.0))
        .with_baro_accuracy(VerticalAccuracy::METER_3)
        .with_speed_accuracy(SpeedAccuracy::MPS_0_3)
        .with_timestamp(TenthsAfterHour::from_seconds(1834.2).expect("in range"))
        .with_ts_accuracy(TimestampAccuracy::from_seconds(0.1))
        .into();
    let auth: Message = Authentication::new(
        AuthType::UAS_ID_SIGNATURE,
        AuthPage::first(1, 40, Since2019(250_000_000), *b"signature, part 1").expect("valid page 0"),
    )
    .into();
    let self_id: Message = SelfId::from_text(DescType::TEXT, b"Power line survey").expect("fits").into();
    let system: Message = System::default()
        .with_operator_location_type(OperatorLocationType::LIVE_GNSS)
        .with_classification_type(ClassificationType::EU)
        .with_operator_latitude(Angle::latitude("operator_latitude", 50.8629).expect("in range"))
        .with_operator_longitude(Angle::longitude("operator_longitude", 4.6790).expect("in range"))
        .with_area_count(1)
        .with_area_radius(AreaRadius::from_metres(0).expect("in range"))
        .with_area_ceiling(Altitude::UNKNOWN)
        .with_area_floor(Altitude::UNKNOWN)
        .with_category_eu(CategoryEu::OPEN)
        .with_class_eu(ClassEu::CLASS_2)
        .with_operator_altitude_geo(Altitude::from_metres("operator_altitude_geo", 62.0).expect("in range"))
        .with_timestamp(Since2019(250_000_123))
        .into();
    let operator_id: Message =
        OperatorId::from_text(OperatorIdType::OPERATOR_ID, b"BEL-OP-0042XYZ").expect("fits").into();
    let pack = MessagePack::new(&[basic_id, location, system, operator_id]).expect("a valid pack");
    std::vec![
        ("Basic ID", basic_id.encode().to_vec()),
        ("Location", location.encode().to_vec()),
        ("Authentication page 0", auth.encode().to_vec()),
        ("Self-ID", self_id.encode().to_vec()),
        ("System", system.encode().to_vec()),
        ("Operator ID", operator_id.encode().to_vec()),
        ("Message Pack", pack.encode().as_bytes().to_vec()),
    ]
}

/// `ridx sizes`: the payload and air-time budget of every transport and
/// format at each Δt, as a text table or JSON.
pub fn sizes(intervals_s: &[f64], as_json: bool) -> Result<String, String> {
    use ridx::sizes::Format;
    for &dt in intervals_s {
        if !dt.is_finite() || dt <= 0.0 {
            return Err(std::format!("--interval {dt}: must be a positive number of seconds"));
        }
    }
    if !as_json {
        let mut out = ridx::sizes::sizes_table(intervals_s);
        out.push('\n');
        out.push_str("Which of the paper's technologies sustain each interval (Candidate 1-3 message set):\n");
        out.push_str(&ridx::sizes::technologies_table(Format::Candidate2, intervals_s));
        return Ok(out);
    }
    json_lines::sizes_json(intervals_s)
}

/// One aircraft's messages from a command-line argument: hex of a pack, hex
/// of single messages separated by commas, the path of a JSON file of
/// decoded messages (an array, one object per line, or a pack object), or
/// `-` for standard input holding either (what `ridx decode` prints, or hex
/// separated by commas or lines).
pub fn aircraft_messages(argument: &str) -> Result<Vec<Message>, String> {
    if argument == "-" {
        let text = read_standard_input(STDIN_LIMIT_BYTES)?;
        let name = "standard input";
        let looks_like_json = matches!(text.trim_start().as_bytes().first(), Some(b'[' | b'{'));
        return if looks_like_json { messages_of_json(name, &text) } else { messages_of_hex(Some(name), &text) };
    }
    let path = std::path::Path::new(argument);
    if path.is_file() {
        let text = std::fs::read_to_string(path).map_err(|e| std::format!("{argument}: {e}"))?;
        return messages_of_json(argument, &text);
    }
    messages_of_hex(None, argument)
}

/// Both aircraft of `ridx unmac A B`; at most one of them can be `-`
/// (standard input is read once).
pub fn pair_messages(a: &str, b: &str) -> Result<(Vec<Message>, Vec<Message>), String> {
    if a == "-" && b == "-" {
        return Err("A and B are both `-`: standard input holds one aircraft; give the other as hex or a file".into());
    }
    Ok((aircraft_messages(a)?, aircraft_messages(b)?))
}

/// The most `ridx unmac -` reads from standard input: 1 MiB, some 20,000
/// messages as hex lines (51 bytes each) or 2,400 Locations as the JSON
/// lines `ridx decode` prints (429 bytes each), far more than one aircraft
/// sends.
pub const STDIN_LIMIT_BYTES: u64 = 1 << 20;

/// Standard input as UTF-8 text, refused past `limit` bytes (never buffered
/// beyond it).
fn read_standard_input(limit: u64) -> Result<String, String> {
    use std::io::Read as _;
    let mut bytes = Vec::new();
    std::io::stdin().lock().take(limit + 1).read_to_end(&mut bytes).map_err(|e| std::format!("standard input: {e}"))?;
    if bytes.len() as u64 > limit {
        return Err(std::format!("standard input: more than {limit} bytes (the limit for one aircraft's messages)"));
    }
    String::from_utf8(bytes).map_err(|e| {
        std::format!(
            "standard input: not UTF-8 text (byte {} at offset {})",
            e.as_bytes()[e.utf8_error().valid_up_to()],
            e.utf8_error().valid_up_to()
        )
    })
}

/// `ridx unmac A B`: the radius per profile for two aircraft, with its
/// breakdown and whether their current positions violate it.
pub fn unmac(a: &str, b: &str, interval_s: Option<f64>, as_json: bool) -> Result<String, String> {
    let (ma, mb) = pair_messages(a, b)?;
    let pair = json_lines::pair_radii(&ma, &mb, interval_s)?;
    if as_json {
        return Ok(json_lines::pair_radii_json(&pair));
    }
    use core::fmt::Write as _;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "distance {:.2} m; extension A: {}, B: {}",
        pair.distance_m, pair.extension[0], pair.extension[1]
    );
    radius_table(&mut out, &pair.radii, pair.distance_m);
    Ok(out)
}

/// The per-profile table of `ridx unmac`: each radius, its terms, and whether
/// `distance_m` violates it.
pub fn radius_table<'a>(
    out: &mut String,
    radii: impl IntoIterator<Item = &'a ridx::evaluation::Radius>,
    distance_m: f64,
) {
    use std::fmt::Write;
    let _ = writeln!(
        out,
        "{:<20} {:>10} {:>10} {:>14} {:>10} {:>9}",
        "profile", "radius_m", "airframe_m", "localization_m", "mobility_m", "violated"
    );
    for r in radii {
        let _ = writeln!(
            out,
            "{:<20} {:>10.2} {:>10.2} {:>14.2} {:>10.2} {:>9}",
            r.profile.as_str(),
            r.radius_m,
            r.airframe_m,
            r.localization_m,
            r.mobility_m,
            if r.is_violated_by(distance_m) { "yes" } else { "no" }
        );
    }
}

/// `ridx capture --aircraft`: a text table, one row per aircraft.
pub fn aircraft_table<'a>(aircraft: impl Iterator<Item = &'a ridx::tracker::Aircraft>) -> String {
    use core::fmt::Write;
    let mut out = String::new();
    out.push_str("B basic_id, L location, A authentication, S self_id, Y system, O operator_id, X unmac_extension\n");
    let _ = writeln!(
        out,
        "{:<4} {:<22} {:>12} {:>13} {:>8} {:<24} {:<34} {:<60} transmitters",
        "#",
        "uas_id",
        "latitude",
        "longitude",
        "alt_m",
        "count B/L/A/S/Y/O/X",
        "interval_ms B/L/A/S/Y/O/X",
        "extension"
    );
    for a in aircraft {
        let ids: Vec<String> = a.basic_ids().map(|(b, _)| uas_id_text(b)).collect();
        let ids = if ids.is_empty() { "-".into() } else { ids.join(",") };
        let transmitters: Vec<String> =
            a.transmitters().iter().map(|t| std::format!("{} {}", t.transport(), address_text(&t.address()))).collect();
        let (lat, lon, alt) = match a.location() {
            Some((l, _)) => (
                std::format!("{:.7}", l.latitude().degrees()),
                std::format!("{:.7}", l.longitude().degrees()),
                l.altitude_geo().metres().map_or("-".into(), |m| std::format!("{m:.1}")),
            ),
            None => ("-".into(), "-".into(), "-".into()),
        };
        let mut counts: Vec<String> = SUMMARY_TYPES.iter().map(|(t, _, _)| a.count(*t).to_string()).collect();
        counts.push(a.extension_count().to_string());
        let ms = |s: Option<f64>| s.map_or("-".into(), |s| std::format!("{:.0}", s * 1000.0));
        let mut intervals: Vec<String> = SUMMARY_TYPES.iter().map(|(t, _, _)| ms(a.observed_interval(*t))).collect();
        intervals.push(ms(a.observed_extension_interval()));
        let extension = match a.latest_extension().map(|r| &r.message) {
            Some(Message::Extension(e)) => {
                let b = &e.body();
                let m = |v: Option<f64>| v.map_or("?".into(), |v| std::format!("{v}"));
                std::format!(
                    "candidate {} size {} m, σh {} m, σv {} m, Δt {} s, {}",
                    b.candidate.code(),
                    m(b.airframe_size.map(|s| s.metres())),
                    m(b.horizontal_error.map(|e| e.metres())),
                    m(b.vertical_error.map(|e| e.metres())),
                    m(b.interval.map(|i| i.seconds())),
                    if a.paired_extension().is_some() { "paired" } else { "unpaired" }
                )
            }
            _ => "-".into(),
        };
        let _ = writeln!(
            out,
            "{:<4} {:<22} {:>12} {:>13} {:>8} {:<24} {:<34} {:<60} {}",
            a.id().0,
            ids,
            lat,
            lon,
            alt,
            counts.join("/"),
            intervals.join("/"),
            extension,
            transmitters.join(", ")
        );
    }
    out
}
