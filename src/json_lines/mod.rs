//! The JSON lines `ridx` prints and reads, as functions every front end
//! shares (the CLI, the web page): a decoded message or pack, an encode from
//! JSON, a captured frame, an aircraft's summary with its trust verdict, the
//! sizes budgets and the uNMAC radii of two aircraft (feature `json-lines`).
//!
//! The objects' keys come in the order the CLI documents (serde_json's
//! `preserve_order`), and floats are read back exactly (`float_roundtrip`).

pub mod hex;
pub mod input;
#[cfg(feature = "trust")]
#[cfg_attr(docsrs, doc(cfg(feature = "trust")))]
pub mod map;
#[cfg(feature = "trust")]
#[cfg_attr(docsrs, doc(cfg(feature = "trust")))]
pub mod trust;

use serde_json::{Value, json};
use std::string::{String, ToString};
use std::vec::Vec;

use crate::json::{self as j, ErrorJson, MessageJson, MessagePackJson};
use crate::pack::{MessagePack, PackMode};
use crate::{EncodeError, Message, Payload, wire::until_nul};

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

/// Decodes one hex input (any separators, see [`hex`]); returns the output
/// line `ridx decode` prints and whether it succeeded.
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

/// A message, or a pack (first nibble 0xF) decoded in `mode`.
pub fn decode_payload(bytes: &[u8], mode: PackMode) -> Result<Payload, crate::DecodeError> {
    match bytes.first() {
        Some(b) if b >> 4 == 0xF => MessagePack::decode(bytes, mode).map(Payload::Pack),
        _ => crate::decode(bytes),
    }
}

/// Why an encode input failed.
enum Failure {
    Json(String),
    View(input::ViewError),
    Encode(EncodeError),
    Decode(crate::DecodeError),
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
    input::view(v).map_err(Failure::View)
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
                view::<crate::extension::ExtensionBody>(v)?;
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
        None => crate::ProtocolVersion::default(),
        Some(p) => crate::ProtocolVersion::try_from_i64(p.as_i64().unwrap_or(-1))?,
    };
    let mut bytes = std::vec![0xF0 | version.code(), crate::MESSAGE_SIZE as u8, entries.len().min(255) as u8];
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
            reason: crate::PackError::MessageCount { count: 0 },
        }));
    }
    MessagePack::decode(&bytes, mode).map_err(Failure::Decode)?;
    Ok(bytes)
}

/// Encodes one JSON input; returns the output line `ridx encode` prints
/// (hex, or `{"error": …}`) and whether it succeeded.
pub fn encode_line(line: &str, strict: bool) -> (String, bool) {
    let result = input::parse(line).map_err(|e| Failure::Json(e.to_string())).and_then(|v| encode_value(&v, strict));
    match result {
        Ok(bytes) => (j::hex(&bytes), true),
        Err(f) => (error_line(failure_json(&f)), false),
    }
}

/// Text of a NUL-padded field, for tables.
pub fn text(bytes: &[u8]) -> String {
    j::latin1(until_nul(bytes))
}

/// `ridx sizes --json`: the payload and air-time budget of every transport
/// and format at each Δt, and which technologies sustain each interval.
pub fn sizes_json(intervals_s: &[f64]) -> Result<String, String> {
    use crate::sizes::{Format, Technology, Transport, budget, sustains};
    for &dt in intervals_s {
        if !dt.is_finite() || dt <= 0.0 {
            return Err(std::format!("--interval {dt}: must be a positive number of seconds"));
        }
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

/// The messages of JSON text from `source` (named in errors): an array, one
/// object per line, or a pack object, each encoded and decoded again.
pub fn messages_of_json(source: &str, text: &str) -> Result<Vec<Message>, String> {
    let values: Vec<Value> = match input::parse(text) {
        Ok(Value::Array(items)) => items,
        Ok(v) => std::vec![v],
        Err(_) => text
            .lines()
            .filter(|l| !l.trim().is_empty())
            .map(input::parse)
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
/// (named in errors), or from an argument that is not a file (`None`).
pub fn messages_of_hex(source: Option<&str>, text: &str) -> Result<Vec<Message>, String> {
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

fn messages_of(bytes: &[u8]) -> Result<Vec<Message>, crate::DecodeError> {
    Ok(match crate::decode(bytes)? {
        Payload::Message(m) => std::vec![m],
        Payload::Pack(p) => p.messages().collect(),
    })
}

/// The radii of `ridx unmac A B`: the distance of the two aircraft, their
/// extension use, and every profile's radius ([`Profile::REPORT_ORDER`](crate::evaluation::Profile::REPORT_ORDER)).
#[cfg(feature = "unmac")]
#[cfg_attr(docsrs, doc(cfg(feature = "unmac")))]
pub struct PairRadii {
    /// Horizontal distance of the two aircraft's positions, m.
    pub distance_m: f64,
    /// How each aircraft's inputs were found (`as_str` of the assembly).
    pub extension: [&'static str; 2],
    /// One radius per profile, in report order.
    pub radii: Vec<crate::evaluation::Radius>,
}

/// Every profile's radius for aircraft A and B from their messages, in
/// A's local frame, with `interval_s` for an aircraft that broadcasts none.
#[cfg(feature = "unmac")]
#[cfg_attr(docsrs, doc(cfg(feature = "unmac")))]
pub fn pair_radii(a: &[Message], b: &[Message], interval_s: Option<f64>) -> Result<PairRadii, String> {
    use crate::evaluation::messages::assemble;
    use crate::evaluation::projection::LocalFrame;
    use crate::evaluation::{Parameters, Profile, distance_m, pair_radius};
    let mut params = Parameters::default();
    if let Some(dt) = interval_s {
        if !dt.is_finite() || dt <= 0.0 {
            return Err(std::format!("--interval {dt}: must be a positive number of seconds"));
        }
        params.default_interval_s = dt;
    }
    let first_location = a.iter().find_map(|m| match m {
        Message::Location(l) => Some(*l),
        _ => None,
    });
    let reference = first_location.ok_or("aircraft A has no Location message")?;
    let frame = LocalFrame::new(reference.latitude().degrees(), reference.longitude().degrees())
        .ok_or("aircraft A's Location is not a valid latitude/longitude")?;
    let sa = assemble(a, &frame, None).ok_or("aircraft A has no usable Location message")?;
    let sb = assemble(b, &frame, None).ok_or("aircraft B has no usable Location message")?;
    let distance = distance_m(&sa.state, &sb.state);
    let radii = Profile::REPORT_ORDER.iter().map(|&p| pair_radius(p, &sa.state, &sb.state, &params)).collect();
    Ok(PairRadii { distance_m: distance, extension: [sa.extension.as_str(), sb.extension.as_str()], radii })
}

/// `ridx unmac A B --json`.
#[cfg(feature = "unmac")]
#[cfg_attr(docsrs, doc(cfg(feature = "unmac")))]
pub fn pair_radii_json(pair: &PairRadii) -> String {
    let mut profiles = serde_json::Map::new();
    for r in &pair.radii {
        profiles.insert(
            r.profile.as_str().into(),
            json!({"radius_m": r.radius_m, "airframe_m": r.airframe_m, "localization_m": r.localization_m,
                   "mobility_m": r.mobility_m, "violated": r.is_violated_by(pair.distance_m)}),
        );
    }
    json!({
        "distance_m": pair.distance_m,
        "extension": {"a": pair.extension[0], "b": pair.extension[1]},
        "profiles": profiles,
    })
    .to_string()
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

#[cfg(feature = "capture")]
fn json_number(value: Option<f64>) -> String {
    value.filter(|v| v.is_finite()).and_then(|v| serde_json::to_string(&v).ok()).unwrap_or_else(|| "null".into())
}

/// One line of `ridx capture`: `frame`, `time`, `transport`, `address`,
/// `counter`, `crc_ok`, `hex`, `message`, in that order. None when the
/// packet carries no Remote ID.
#[cfg(feature = "capture")]
#[cfg_attr(docsrs, doc(cfg(feature = "capture")))]
pub fn capture_line(packet: &crate::capture::CapturedFrame) -> Option<String> {
    let frame = packet.remote_id()?;
    let crc_ok = match frame.crc_ok {
        Some(true) => "true",
        Some(false) => "false",
        None => "null",
    };
    // Wi-Fi beacon mode: which management frame carried the vendor IE.
    let (subtype, rssi) = match packet.outcome {
        crate::capture::Outcome::RemoteId(info) => (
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

/// The message types of an aircraft's summary: (type, JSON name, the
/// one-letter name of the CLI's table).
pub const SUMMARY_TYPES: [(crate::MessageType, &str, &str); 6] = [
    (crate::MessageType::BasicId, "basic_id", "B"),
    (crate::MessageType::Location, "location", "L"),
    (crate::MessageType::Authentication, "authentication", "A"),
    (crate::MessageType::SelfId, "self_id", "S"),
    (crate::MessageType::System, "system", "Y"),
    (crate::MessageType::OperatorId, "operator_id", "O"),
];

/// A Basic ID's UAS ID as text when its type is text, else as hex.
pub fn uas_id_text(basic_id: &crate::BasicId) -> String {
    if basic_id.id_type().is_text() { j::latin1(basic_id.uas_id_text()) } else { j::hex(&basic_id.uas_id().0) }
}

/// `ridx capture --aircraft --json` without its `trust` object: one JSON
/// object per aircraft.
pub fn aircraft_json(aircraft: &crate::tracker::Aircraft) -> String {
    use crate::tracker::Received;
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
