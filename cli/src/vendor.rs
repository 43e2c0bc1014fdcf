//! `ridx capture` on the broadcasts that are not F3411 but ride in Wi-Fi
//! vendor IEs: the French electronic-signalling beacon and DJI DroneID. One
//! JSON line per frame, and their aircraft in the tracker beside the F3411
//! ones (as the F3411 messages they say, under their own transport).

use std::collections::HashMap;
use std::string::String;

use ridx::capture::CapturedFrame;
use ridx::french::FrenchRemoteId;
use ridx::transport::wifi::{VendorBroadcast, VendorFormat};
use ridx::transport::{RemoteIdFrame, Transport};
use ridx::{Message, MessagePack};
use serde_json::{Value, json};

use crate::address_text;
use ridx::json as j;

fn text(bytes: &[u8]) -> String {
    j::latin1(bytes)
}

/// The JSON of a French beacon's TLVs (every field it has; undefined TLVs as hex).
pub fn french_json(beacon: &FrenchRemoteId<'_>) -> Value {
    let mut out = serde_json::Map::new();
    let mut put = |key: &str, value: Value| {
        out.insert(key.into(), value);
    };
    if let Some(v) = beacon.version {
        put("version", json!(v));
    }
    if let Some(id) = &beacon.french_id {
        put("french_id", json!(text(id.text())));
        put("manufacturer", json!(text(id.manufacturer())));
        put("model", json!(text(id.model())));
        put("serial", json!(text(ridx::wire::until_nul(id.serial()))));
    }
    if let Some(id) = beacon.ansi_cta2063_id {
        put("ansi_cta2063_id", json!(text(id)));
    }
    if let Some(v) = beacon.latitude {
        put("latitude", json!(v.degrees()));
    }
    if let Some(v) = beacon.longitude {
        put("longitude", json!(v.degrees()));
    }
    if let Some(v) = beacon.altitude_m {
        put("altitude_msl_m", json!(v));
    }
    if let Some(v) = beacon.height_m {
        put("height_over_takeoff_m", json!(v));
    }
    if let Some(v) = beacon.takeoff_latitude {
        put("takeoff_latitude", json!(v.degrees()));
    }
    if let Some(v) = beacon.takeoff_longitude {
        put("takeoff_longitude", json!(v.degrees()));
    }
    if let Some(v) = beacon.speed_m_s {
        put("speed_m_s", json!(v));
    }
    if let Some(v) = beacon.course {
        put("true_course_deg", json!(v.degrees()));
    }
    let unknown: Vec<Value> =
        beacon.unknown.iter().map(|(kind, value)| json!({"type": kind, "hex": j::hex(value)})).collect();
    if !unknown.is_empty() {
        put("unknown_tlvs", Value::Array(unknown));
    }
    Value::Object(out)
}

/// What a vendor IE decodes to: its JSON (or the error), the identity to
/// show and the F3411 messages it says.
struct Decoded {
    json: Result<Value, String>,
    identity: Option<String>,
    messages: Vec<Message>,
}

fn decode(broadcast: &VendorBroadcast<'_>) -> Decoded {
    match broadcast.format {
        VendorFormat::FrenchRemoteId => match FrenchRemoteId::decode(broadcast.body) {
            Ok(beacon) => Decoded {
                json: Ok(french_json(&beacon)),
                identity: beacon.french_id.map(|id| text(id.text())),
                messages: beacon.as_f3411().messages().collect(),
            },
            Err(e) => Decoded { json: Err(e.to_string()), identity: None, messages: Vec::new() },
        },
        VendorFormat::DjiDroneId => match ridx::dji::WifiDroneId::decode(broadcast.body) {
            Ok(record) => Decoded {
                json: Ok(crate::dji::wifi_json(&record)),
                identity: record.serial_number().map(text),
                messages: record.as_f3411().messages().collect(),
            },
            Err(e) => Decoded { json: Err(e.to_string()), identity: None, messages: Vec::new() },
        },
    }
}

const fn key(format: VendorFormat) -> &'static str {
    match format {
        VendorFormat::FrenchRemoteId => "french",
        VendorFormat::DjiDroneId => "dji",
    }
}

/// `ridx capture`: the line of a frame's French or DJI vendor IE.
pub fn capture_line(packet: &CapturedFrame) -> Option<String> {
    let broadcast = packet.vendor_broadcast()?;
    let crc_ok = packet.vendor.and_then(|v| v.crc_ok);
    let decoded = decode(&broadcast);
    let mut line = json!({
        "frame": packet.frame,
        "time": packet.time,
        "transport": broadcast.format.transport().as_str(),
        "subtype": broadcast.subtype.as_str(),
        "address": address_text(&broadcast.address),
        "crc_ok": crc_ok,
        "hex": j::hex(broadcast.body),
    });
    match decoded.json {
        Ok(value) => line[key(broadcast.format)] = value,
        Err(e) => line["error"] = json!(e),
    }
    Some(line.to_string())
}

/// Identities the vendor broadcasts announced, by transmitter, for the
/// aircraft view (the French identifier does not fit an F3411 UAS ID).
#[derive(Debug, Default)]
pub struct VendorIdentities(HashMap<(Transport, [u8; 6]), String>);

impl VendorIdentities {
    /// Files a frame's French or DJI broadcast into the tracker as the F3411
    /// messages it says; keeps its identity. A frame whose FCS failed, or
    /// that does not decode, is not filed.
    pub fn track(&mut self, tracker: &mut ridx::tracker::Tracker, time: f64, packet: &CapturedFrame) {
        let Some(broadcast) = packet.vendor_broadcast() else { return };
        if packet.vendor.and_then(|v| v.crc_ok) == Some(false) {
            return;
        }
        let decoded = decode(&broadcast);
        let transport = broadcast.format.transport();
        if let Some(identity) = decoded.identity {
            self.0.insert((transport, broadcast.address), identity);
        }
        let Ok(pack) = MessagePack::new_lenient(&decoded.messages) else { return };
        if decoded.messages.is_empty() {
            return;
        }
        let encoded = pack.encode();
        let frame = RemoteIdFrame {
            transport,
            address: broadcast.address,
            // No counter in these formats (Transport::has_counter).
            counter: 0,
            payload: encoded.as_bytes(),
            phy: None,
            crc_ok: None,
        };
        tracker.receive_frame(time, &frame);
    }

    /// The aircraft JSON with `"french_id"` / `"dji_serial"` added from its transmitters.
    pub fn annotate(&self, aircraft: &ridx::tracker::Aircraft, json_line: String) -> String {
        let mut extra = Vec::new();
        for t in aircraft.transmitters() {
            if let Some(identity) = self.0.get(&(t.transport(), t.address())) {
                let name = if t.transport() == Transport::WifiFrench { "french_id" } else { "dji_serial" };
                extra.push((name, identity.clone()));
            }
        }
        if extra.is_empty() {
            return json_line;
        }
        let Ok(mut value) = serde_json::from_str::<Value>(&json_line) else { return json_line };
        for (name, identity) in extra {
            value[name] = json!(identity);
        }
        value.to_string()
    }
}
