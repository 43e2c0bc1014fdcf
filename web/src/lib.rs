//! The web page's WebAssembly module: thin bindings over ridx's public API.
//!
//! Every function takes text or bytes and returns a JSON text, so the page
//! sees exactly what the CLI prints (`ridx::json_lines`), wrapped in an
//! object that says what was asked. Nothing here panics on bad input: every
//! failure is an `{"error": …}` object the page shows.

#![forbid(unsafe_code)]

use serde_json::{Value, json};
use wasm_bindgen::prelude::wasm_bindgen;

use ridx::Message;
use ridx::capture::CaptureReader;
use ridx::evaluation::{Policy, Profile};
use ridx::json_lines::{
    self,
    map::{TrackLog, map_view},
};
use ridx::tracker::Tracker;
use ridx::trust::Trust;

/// Frames listed in a capture's answer; the rest are counted.
pub const MAX_FRAMES_LISTED: usize = 5_000;
/// Lines of one decode or encode request.
pub const MAX_LINES: usize = 1_000;

fn parse_or_string(text: &str) -> Value {
    serde_json::from_str(text).unwrap_or_else(|_| Value::String(text.into()))
}

fn error(message: impl Into<String>) -> String {
    json!({"error": {"kind": "input", "message": message.into()}}).to_string()
}

/// The module's version (the ridx crate's).
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").into()
}

/// Exactly the line `ridx decode [--strict] HEX` prints for one hex input.
#[wasm_bindgen]
pub fn decode_line(hex: &str, strict: bool) -> String {
    json_lines::decode_line(hex, strict).0
}

/// Exactly the line `ridx encode [--strict] JSON` prints for one JSON input.
#[wasm_bindgen]
pub fn encode_line(json: &str, strict: bool) -> String {
    json_lines::encode_line(json, strict).0
}

/// The JSON values of `text`: one value, the items of an array, or one per line.
fn json_values(text: &str) -> Result<Vec<String>, String> {
    match json_lines::input::parse(text) {
        Ok(Value::Array(items)) => Ok(items.iter().map(Value::to_string).collect()),
        Ok(v) => Ok(vec![v.to_string()]),
        Err(whole) => {
            let lines: Vec<String> = text.lines().filter(|l| !l.trim().is_empty()).map(str::to_string).collect();
            if lines.len() > 1 { Ok(lines) } else { Err(whole.to_string()) }
        }
    }
}

fn looks_like_json(text: &str) -> bool {
    matches!(text.trim_start().as_bytes().first(), Some(b'{' | b'['))
}

/// Decodes pasted text: hex (any separators, one message or pack a line)
/// or JSON (a message, a pack, an array of them, or one a line), which is
/// encoded first. An array of `{"input", "hex", "ok", "decoded"}`, where
/// `decoded` is the line `ridx decode` prints for that hex.
#[wasm_bindgen]
pub fn decode(text: &str, strict: bool) -> String {
    let mut out = Vec::new();
    if looks_like_json(text) {
        let values = match json_values(text) {
            Ok(values) => values,
            Err(e) => {
                return json!([{"input": text, "hex": null, "ok": false,
                                      "decoded": {"error": {"kind": "json", "message": e}}}])
                .to_string();
            }
        };
        for input in values.into_iter().take(MAX_LINES) {
            let (hex, ok) = json_lines::encode_line(&input, strict);
            if !ok {
                out.push(json!({"input": input, "hex": null, "ok": false, "decoded": parse_or_string(&hex)}));
                continue;
            }
            let (line, ok) = json_lines::decode_line(&hex, strict);
            out.push(json!({"input": input, "hex": hex, "ok": ok, "decoded": parse_or_string(&line)}));
        }
    } else {
        for input in text.lines().map(str::trim).filter(|l| !l.is_empty()).take(MAX_LINES) {
            let (line, ok) = json_lines::decode_line(input, strict);
            let hex = json_lines::hex::parse(input).ok().map(|b| ridx::json::hex(&b));
            out.push(json!({"input": input, "hex": hex, "ok": ok, "decoded": parse_or_string(&line)}));
        }
    }
    Value::Array(out).to_string()
}

/// Encodes JSON (a message, a pack, an array of them, or one a line) as
/// `ridx encode` does: an array of `{"input", "ok", "hex"}` or `{"input",
/// "ok", "error"}`.
#[wasm_bindgen]
pub fn encode(text: &str, strict: bool) -> String {
    let values = match json_values(text) {
        Ok(values) => values,
        Err(e) => return json!([{"input": text, "ok": false, "error": {"kind": "json", "message": e}}]).to_string(),
    };
    let out: Vec<Value> = values
        .into_iter()
        .take(MAX_LINES)
        .map(|input| {
            let (line, ok) = json_lines::encode_line(&input, strict);
            if ok {
                json!({"input": input, "ok": true, "hex": line})
            } else {
                let mut v = parse_or_string(&line);
                let e = v.get_mut("error").map(Value::take).unwrap_or(v);
                json!({"input": input, "ok": false, "error": e})
            }
        })
        .collect();
    Value::Array(out).to_string()
}

/// `ridx sizes --json` at the intervals given (seconds, separated by
/// commas or spaces), with the CLI's text tables beside it.
#[wasm_bindgen]
pub fn sizes(intervals: &str) -> String {
    let mut values = Vec::new();
    for part in intervals.split([',', ' ']).filter(|p| !p.trim().is_empty()).take(10) {
        match part.trim().parse::<f64>() {
            Ok(v) => values.push(v),
            Err(_) => return error(format!("interval {part:?}: not a number of seconds")),
        }
    }
    if values.is_empty() {
        return error("give at least one interval in seconds");
    }
    match json_lines::sizes_json(&values) {
        Ok(text) => {
            let mut v = parse_or_string(&text);
            if let Value::Object(map) = &mut v {
                map.insert("table".into(), Value::String(ridx::sizes::sizes_table(&values)));
            }
            v.to_string()
        }
        Err(e) => error(e),
    }
}

fn aircraft_messages(name: &str, text: &str) -> Result<Vec<Message>, String> {
    if looks_like_json(text) {
        json_lines::messages_of_json(name, text)
    } else {
        json_lines::messages_of_hex(Some(name), text)
    }
}

/// `ridx unmac A B --json`: every profile's radius and its terms for two
/// aircraft given as hex (packs or messages, separated by commas or lines)
/// or as the JSON `ridx decode` prints; `interval_s` ≤ 0 means the default.
#[wasm_bindgen]
pub fn unmac(a: &str, b: &str, interval_s: f64) -> String {
    let interval = (interval_s > 0.0).then_some(interval_s);
    let result = aircraft_messages("aircraft A", a)
        .and_then(|ma| Ok((ma, aircraft_messages("aircraft B", b)?)))
        .and_then(|(ma, mb)| json_lines::pair_radii(&ma, &mb, interval));
    match result {
        Ok(pair) => json_lines::pair_radii_json(&pair),
        Err(e) => error(e),
    }
}

/// The profile names, in the CLI's report order.
#[wasm_bindgen]
pub fn profiles() -> String {
    Value::Array(Profile::REPORT_ORDER.iter().map(|p| Value::String(p.as_str().into())).collect()).to_string()
}

/// Reads a capture (everything `ridx capture` reads) and answers with what
/// the page shows: the frames (`ridx capture` lines, the first
/// [`MAX_FRAMES_LISTED`]), the aircraft (`ridx capture --aircraft --json`
/// lines under `policy`), each one's tracks (one per transmitter) and
/// operator position, each
/// aircraft's share of a pair radius per profile, and every pair's radii
/// with whether its distance violates them.
#[wasm_bindgen]
pub fn read_capture(bytes: &[u8], policy: &str) -> String {
    let Some(policy) = Policy::from_name(policy) else {
        return error(format!("policy {policy:?}: expected conservative or cooperative"));
    };
    let mut reader = match CaptureReader::from_reader(bytes) {
        Ok(reader) => reader,
        Err(e) => return error(e.to_string()),
    };
    let mut tracker = Tracker::new();
    let mut frames = Vec::new();
    let mut frame_count = 0u64;
    let mut errors = Vec::new();
    let mut tracks = TrackLog::new();
    let mut last_time = 0.0;
    for packet in reader.by_ref() {
        let packet = match packet {
            Ok(packet) => packet,
            Err(e) => {
                if errors.len() < 20 {
                    errors.push(Value::String(e.to_string()));
                }
                if e.is_fatal() {
                    break;
                }
                continue;
            }
        };
        let Some(frame) = packet.remote_id() else { continue };
        frame_count += 1;
        if frames.len() < MAX_FRAMES_LISTED
            && let Some(line) = json_lines::capture_line(&packet)
        {
            frames.push(parse_or_string(&line));
        }
        last_time = packet.time.unwrap_or(last_time);
        let outcome = tracker.receive_frame(last_time, &frame);
        tracks.record(&tracker, &outcome, last_time);
    }
    let mut view = map_view(&tracker, &Trust::new(), policy, &tracks);
    view.insert("format".into(), json!(reader.format()));
    view.insert("stats".into(), json!(reader.stats().to_string()));
    view.insert("errors".into(), Value::Array(errors));
    view.insert("frame_count".into(), json!(frame_count));
    view.insert("frames".into(), Value::Array(frames));
    Value::Object(view).to_string()
}
