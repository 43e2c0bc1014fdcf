//! The command-line tool's logic, as functions the binary and the tests share
//! (feature `cli`).

pub mod figures;
pub mod hex;
pub mod input;
#[cfg(feature = "pcap")]
pub mod interface;
pub mod json_input;
pub mod live;
pub mod study;

use serde_json::{Value, json};
use std::string::{String, ToString};
use std::vec::Vec;

use ridx::json::{self as j, ErrorJson, MessageJson, MessagePackJson};
use ridx::pack::{MessagePack, PackMode};
use ridx::{EncodeError, Message, Payload, wire::until_nul};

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

/// `{"error": {...}}`, the error's keys in the documented order.
pub fn error_line(error: ErrorJson) -> String {
    #[derive(serde::Serialize)]
    struct ErrorLine {
        error: ErrorJson,
    }
    serde_json::to_string(&ErrorLine { error })
        .unwrap_or_else(|_| r#"{"error":{"kind":"json","message":"unprintable error"}}"#.into())
}

/// The JSON of a decoded payload, fields in wire order.
pub fn payload_json(payload: &Payload) -> String {
    match payload {
        Payload::Message(m) => serde_json::to_string(&MessageJson::from(m)),
        Payload::Pack(p) => serde_json::to_string(&MessagePackJson::from(p)),
    }
    .unwrap_or_else(|e| error_line(ErrorJson::other("json", e.to_string())))
}

/// Decodes one hex input; returns the output line and whether it succeeded.
pub fn decode_line(line: &str, strict: bool) -> (String, bool) {
    let bytes = match hex::parse(line) {
        Ok(bytes) => bytes,
        Err(e) => return (error_line(ErrorJson::other("hex", e.message)), false),
    };
    let mode = if strict { PackMode::Strict } else { PackMode::Lenient };
    match decode_payload(&bytes, mode) {
        Ok(payload) => (payload_json(&payload), true),
        Err(e) => (error_line(ErrorJson::from(&e)), false),
    }
}

/// A message, or a pack decoded in `mode`.
fn decode_payload(bytes: &[u8], mode: PackMode) -> Result<Payload, ridx::DecodeError> {
    match bytes.first() {
        Some(b) if b >> 4 == 0xF => MessagePack::decode(bytes, mode).map(Payload::Pack),
        _ => ridx::decode(bytes),
    }
}

/// Why an encode input failed.
enum Failure {
    Json(String),
    View(json_input::ViewError),
    Encode(EncodeError),
    Decode(ridx::DecodeError),
}

impl From<EncodeError> for Failure {
    fn from(e: EncodeError) -> Self {
        Failure::Encode(e)
    }
}

fn failure_json(f: &Failure) -> ErrorJson {
    match f {
        Failure::Json(message) => ErrorJson::other("json", message.clone()),
        Failure::View(e) => {
            let mut j = ErrorJson::other("json", e.to_string());
            j.field = e.field;
            j
        }
        Failure::Encode(e) => ErrorJson::from(e),
        Failure::Decode(e) => ErrorJson::from(e),
    }
}

fn view<T: serde::de::DeserializeOwned>(v: &Value) -> Result<T, Failure> {
    json_input::view(v).map_err(Failure::View)
}

/// A single message from its JSON.
pub fn message_from_json(v: &Value) -> Result<Message, EncodeErrorOrJson> {
    single(v).map_err(EncodeErrorOrJson)
}

/// The error of [`message_from_json`].
pub struct EncodeErrorOrJson(Failure);

impl EncodeErrorOrJson {
    /// As JSON.
    pub fn to_json(&self) -> ErrorJson {
        failure_json(&self.0)
    }
}

fn single(v: &Value) -> Result<Message, Failure> {
    let tag = v.get("message_type").ok_or_else(|| Failure::Json("missing field `message_type`".into()))?;
    Ok(match tag {
        Value::String(name) => match name.as_str() {
            "basic_id" => Message::BasicId((&view::<j::BasicIdJson>(v)?).try_into()?),
            "location" => Message::Location((&view::<j::LocationJson>(v)?).try_into()?),
            "authentication" => Message::Authentication((&view::<j::AuthenticationJson>(v)?).try_into()?),
            "self_id" => Message::SelfId((&view::<j::SelfIdJson>(v)?).try_into()?),
            "system" => Message::System((&view::<j::SystemJson>(v)?).try_into()?),
            "operator_id" => Message::OperatorId((&view::<j::OperatorIdJson>(v)?).try_into()?),
            "unmac_extension" => {
                // The body is flattened into the view, where serde loses the
                // path: read it on its own first so that its errors name the field.
                view::<ridx::extension::ExtensionBody>(v)?;
                Message::Extension((&view::<j::ExtensionJson>(v)?).try_into()?)
            }
            "message_pack" => return Err(Failure::Json("a message pack cannot be nested".into())),
            other => return Err(Failure::Json(std::format!("unknown message_type {other:?}"))),
        },
        Value::Number(_) => Message::Reserved((&view::<j::ReservedJson>(v)?).try_into()?),
        _ => return Err(Failure::Json("message_type must be a name or an integer".into())),
    })
}

fn encode_value(v: &Value, strict: bool) -> Result<Vec<u8>, Failure> {
    if v.get("message_type").and_then(Value::as_str) != Some("message_pack") {
        return Ok(single(v)?.encode().to_vec());
    }
    let entries =
        v.get("messages").and_then(Value::as_array).ok_or_else(|| Failure::Json("missing field `messages`".into()))?;
    let version = match v.get("protocol_version") {
        None => ridx::ProtocolVersion::default(),
        Some(p) => ridx::ProtocolVersion::try_from_i64(p.as_i64().unwrap_or(-1))?,
    };
    let mut bytes = std::vec![0xF0 | version.code(), ridx::MESSAGE_SIZE as u8, entries.len().min(255) as u8];
    for (index, entry) in entries.iter().enumerate() {
        // An entry that did not decode is given back by its bytes.
        if let (Some(_), Some(hex)) = (entry.get("error"), entry.get("hex").and_then(Value::as_str)) {
            let raw: [u8; 25] = j::from_hex("hex", hex)?;
            bytes.extend_from_slice(&raw);
        } else {
            let message = single(entry).map_err(|f| match f {
                Failure::View(e) => Failure::View(e.within(&std::format!("messages[{index}]"))),
                Failure::Json(e) => Failure::Json(std::format!("messages[{index}]: {e}")),
                other => other,
            })?;
            bytes.extend_from_slice(&message.encode());
        }
    }
    // The same rules a decoder applies: strict ones if asked, else 1–9 messages.
    let mode = if strict { PackMode::Strict } else { PackMode::Lenient };
    if entries.is_empty() {
        return Err(Failure::Encode(EncodeError::BadPack {
            index: None,
            reason: ridx::PackError::MessageCount { count: 0 },
        }));
    }
    MessagePack::decode(&bytes, mode).map_err(Failure::Decode)?;
    Ok(bytes)
}

/// Encodes one JSON input; returns the output line and whether it succeeded.
pub fn encode_line(line: &str, strict: bool) -> (String, bool) {
    let result =
        json_input::parse(line).map_err(|e| Failure::Json(e.to_string())).and_then(|v| encode_value(&v, strict));
    match result {
        Ok(bytes) => (j::hex(&bytes), true),
        Err(f) => (error_line(failure_json(&f)), false),
    }
}

/// Text of a NUL-padded field, for tables.
pub fn text(bytes: &[u8]) -> String {
    j::latin1(until_nul(bytes))
}

/// `ridx sizes`: the payload and air-time budget of every transport and
/// format at each Δt, as a text table or JSON.
pub fn sizes(intervals_s: &[f64], as_json: bool) -> Result<String, String> {
    use ridx::sizes::{Format, Technology, Transport, budget, sustains};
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
    let mut budgets = Vec::new();
    for &dt in intervals_s {
        for transport in Transport::ALL {
            for format in Format::ALL {
                budgets.push(budget(transport, format, dt).map_err(|e| e.to_string())?);
            }
        }
    }
    let technologies: Vec<Value> = Technology::ALL
        .iter()
        .map(|&t| {
            let per_interval: Vec<Value> = intervals_s
                .iter()
                .map(|&dt| {
                    let mut row = serde_json::Map::new();
                    row.insert("interval_s".into(), json!(dt));
                    for f in Format::ALL {
                        row.insert(f.name().into(), json!(sustains(t, f, dt)));
                    }
                    Value::Object(row)
                })
                .collect();
            json!({"technology": t, "name": t.name(), "range_m": t.range_m(),
                   "min_interval_s": t.min_interval_s(), "sustains": per_interval})
        })
        .collect();
    Ok(json!({"budgets": budgets, "technologies": technologies}).to_string())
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

/// The messages of JSON text from `source`: an array, one object per line,
/// or a pack object, each encoded and decoded again.
fn messages_of_json(source: &str, text: &str) -> Result<Vec<Message>, String> {
    let values: Vec<Value> = match json_input::parse(text) {
        Ok(Value::Array(items)) => items,
        Ok(v) => std::vec![v],
        Err(_) => text
            .lines()
            .filter(|l| !l.trim().is_empty())
            .map(json_input::parse)
            .collect::<Result<_, _>>()
            .map_err(|e| std::format!("{source}: {e}"))?,
    };
    let mut messages = Vec::new();
    for v in values {
        let bytes = encode_value(&v, false).map_err(|f| std::format!("{source}: {}", failure_json(&f).message))?;
        messages.extend(messages_of(&bytes).map_err(|e| std::format!("{source}: {e}"))?);
    }
    Ok(messages)
}

/// The messages of hex separated by commas or line breaks, from `source`
/// (standard input), or from an argument that is not a file.
fn messages_of_hex(source: Option<&str>, text: &str) -> Result<Vec<Message>, String> {
    let mut messages = Vec::new();
    for part in text.split([',', '\n']).map(str::trim).filter(|p| !p.is_empty()) {
        let bytes = hex::parse(part).map_err(|e| match source {
            Some(source) => std::format!("{source}: {part:?} is not hex ({e})"),
            None => std::format!("{part:?} is neither a file nor hex ({e})"),
        })?;
        messages.extend(messages_of(&bytes).map_err(|e| std::format!("{part}: {e}"))?);
    }
    Ok(messages)
}

fn messages_of(bytes: &[u8]) -> Result<Vec<Message>, ridx::DecodeError> {
    Ok(match ridx::decode(bytes)? {
        Payload::Message(m) => std::vec![m],
        Payload::Pack(p) => p.messages().collect(),
    })
}

/// `ridx unmac A B`: the radius per profile for two aircraft, with its
/// breakdown and whether their current positions violate it.
pub fn unmac(a: &str, b: &str, interval_s: Option<f64>, as_json: bool) -> Result<String, String> {
    use ridx::evaluation::messages::assemble;
    use ridx::evaluation::projection::LocalFrame;
    use ridx::evaluation::{Parameters, Profile, distance_m, pair_radius};
    let mut params = Parameters::default();
    if let Some(dt) = interval_s {
        if !dt.is_finite() || dt <= 0.0 {
            return Err(std::format!("--interval {dt}: must be a positive number of seconds"));
        }
        params.default_interval_s = dt;
    }
    let (ma, mb) = pair_messages(a, b)?;
    let first_location = ma.iter().find_map(|m| match m {
        Message::Location(l) => Some(*l),
        _ => None,
    });
    let reference = first_location.ok_or("aircraft A has no Location message")?;
    let frame = LocalFrame::new(reference.latitude().degrees(), reference.longitude().degrees())
        .ok_or("aircraft A's Location is not a valid latitude/longitude")?;
    let sa = assemble(&ma, &frame, None).ok_or("aircraft A has no usable Location message")?;
    let sb = assemble(&mb, &frame, None).ok_or("aircraft B has no usable Location message")?;
    let distance = distance_m(&sa.state, &sb.state);
    let order = Profile::REPORT_ORDER;
    let radii: Vec<_> = order.iter().map(|&p| pair_radius(p, &sa.state, &sb.state, &params)).collect();
    if as_json {
        let mut profiles = serde_json::Map::new();
        for r in &radii {
            profiles.insert(
                r.profile.as_str().into(),
                json!({"radius_m": r.radius_m, "airframe_m": r.airframe_m, "localization_m": r.localization_m,
                       "mobility_m": r.mobility_m, "violated": r.is_violated_by(distance)}),
            );
        }
        return Ok(json!({
            "distance_m": distance,
            "extension": {"a": sa.extension.as_str(), "b": sb.extension.as_str()},
            "profiles": profiles,
        })
        .to_string());
    }
    use core::fmt::Write as _;
    let mut out = String::new();
    let _ =
        writeln!(out, "distance {distance:.2} m; extension A: {}, B: {}", sa.extension.as_str(), sb.extension.as_str());
    radius_table(&mut out, &radii, distance);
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

/// Decodes a received payload as `ridx decode` does (a pack in lenient
/// mode): the JSON of the message or pack, or `{"error": …}`.
pub fn payload_value_json(payload: &[u8]) -> String {
    match decode_payload(payload, PackMode::Lenient) {
        Ok(payload) => payload_json(&payload),
        Err(e) => error_line(ErrorJson::from(&e)),
    }
}

/// `aa:bb:cc:dd:ee:ff`.
pub fn address_text(address: &[u8; 6]) -> String {
    let [a, b, c, d, e, f] = address;
    std::format!("{a:02x}:{b:02x}:{c:02x}:{d:02x}:{e:02x}:{f:02x}")
}

fn json_number(value: Option<f64>) -> String {
    value.filter(|v| v.is_finite()).and_then(|v| serde_json::to_string(&v).ok()).unwrap_or_else(|| "null".into())
}

/// One line of `ridx capture`: `frame`, `time`, `transport`, `address`,
/// `counter`, `crc_ok`, `hex`, `message`, in that order. None when the
/// packet carries no Remote ID.
pub fn capture_line(packet: &ridx::capture::CapturedFrame) -> Option<String> {
    let frame = packet.remote_id()?;
    let crc_ok = match frame.crc_ok {
        Some(true) => "true",
        Some(false) => "false",
        None => "null",
    };
    // Wi-Fi beacon mode: which management frame carried the vendor IE.
    let (subtype, rssi) = match packet.outcome {
        ridx::capture::Outcome::RemoteId(info) => (
            info.wifi_subtype.map(|s| std::format!(r#","subtype":"{s}""#)).unwrap_or_default(),
            // HCI logs (btsnoop): the RSSI the controller reported.
            info.rssi_dbm.map(|r| std::format!(r#","rssi_dbm":{r}"#)).unwrap_or_default(),
        ),
        _ => (String::new(), String::new()),
    };
    Some(std::format!(
        r#"{{"frame":{},"time":{},"transport":"{}"{},"address":"{}","counter":{},"crc_ok":{}{},"hex":"{}","message":{}}}"#,
        packet.frame,
        json_number(packet.time),
        frame.transport,
        subtype,
        address_text(&frame.address),
        frame.counter,
        crc_ok,
        rssi,
        j::hex(frame.payload),
        payload_value_json(frame.payload),
    ))
}

/// The message types of the summary, with short names for the table.
const SUMMARY_TYPES: [(ridx::MessageType, &str, &str); 6] = [
    (ridx::MessageType::BasicId, "basic_id", "B"),
    (ridx::MessageType::Location, "location", "L"),
    (ridx::MessageType::Authentication, "authentication", "A"),
    (ridx::MessageType::SelfId, "self_id", "S"),
    (ridx::MessageType::System, "system", "Y"),
    (ridx::MessageType::OperatorId, "operator_id", "O"),
];

fn uas_id_text(basic_id: &ridx::BasicId) -> String {
    if basic_id.id_type().is_text() { j::latin1(basic_id.uas_id_text()) } else { j::hex(&basic_id.uas_id().0) }
}

/// `ridx capture --aircraft --json`: one JSON object per aircraft.
pub fn aircraft_json(aircraft: &ridx::tracker::Aircraft) -> String {
    use ridx::tracker::Received;
    let basic_ids: Vec<Value> =
        aircraft.basic_ids().map(|(b, _)| json!(MessageJson::from(&Message::BasicId(*b)))).collect();
    let transmitters: Vec<Value> = aircraft
        .transmitters()
        .iter()
        .map(|t| {
            json!({"transport": t.transport().as_str(), "address": address_text(&t.address()),
                   "first_seen": t.seen().0, "last_seen": t.seen().1, "duplicates": t.duplicates()})
        })
        .collect();
    let position = aircraft.location().map(|(l, received)| {
        json!({"latitude": l.latitude().degrees(), "longitude": l.longitude().degrees(),
               "altitude_geo": l.altitude_geo().metres(), "altitude_baro": l.altitude_baro().metres(),
               "height": l.height().metres(), "time": received.time})
    });
    let mut counts = serde_json::Map::new();
    let mut intervals = serde_json::Map::new();
    for (message_type, name, _) in SUMMARY_TYPES {
        counts.insert(name.into(), json!(aircraft.count(message_type)));
        intervals.insert(name.into(), json!(aircraft.observed_interval(message_type).map(|s| s * 1000.0)));
    }
    counts.insert("unmac_extension".into(), json!(aircraft.extension_count()));
    intervals.insert("unmac_extension".into(), json!(aircraft.observed_extension_interval().map(|s| s * 1000.0)));
    let extension = aircraft.latest_extension().map(|Received { message, time, .. }| {
        json!({"message": MessageJson::from(message), "time": time, "paired": aircraft.paired_extension().is_some()})
    });
    let authentication = aircraft
        .authentication()
        .map(|a| json!({"auth_type": a.auth_type.code(), "timestamp": a.timestamp.0, "hex": j::hex(&a.data)}));
    json!({
        "aircraft": aircraft.id().0, "basic_ids": basic_ids, "transmitters": transmitters,
        "first_seen": aircraft.seen().0, "last_seen": aircraft.seen().1, "position": position,
        "counts": counts, "duplicates": aircraft.duplicates(), "intervals_ms": intervals,
        "extension": extension, "authentication": authentication,
    })
    .to_string()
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
