//! DJI DroneID as JSON, for `ridx capture` (the Wi-Fi beacon vendor IE) and
//! `ridx dji` (a file of hex OcuSync payloads, one per line, as the NDSS 2023
//! receiver writes them out).

use ridx::dji::{FlightTelemetry, OcuSyncPayload, UserEntered, VersionFields, WifiDroneId, WifiRecord};
use serde_json::{Value, json};

use ridx::json as j;

fn telemetry_json(t: &FlightTelemetry<'_>) -> Value {
    let mut value = json!({
        "record": "flight_telemetry",
        "version": t.version,
        "sequence": t.sequence,
        "state": t.state,
        "serial_number": j::latin1(t.serial_number()),
        "latitude": t.latitude.degrees(),
        "longitude": t.longitude.degrees(),
        "altitude_raw": t.altitude_raw,
        "altitude_m": t.altitude_m(),
        "height_raw": t.height_raw,
        "height_m": t.height_m(),
        "velocity_raw": t.velocity_raw,
        "home_latitude": t.home_latitude.degrees(),
        "home_longitude": t.home_longitude.degrees(),
        "product_type": t.product_type,
        "uuid_len": t.uuid_len,
        "uuid": j::latin1(t.uuid()),
        "uuid_field_hex": j::hex(t.uuid_field),
    });
    match t.version_fields {
        VersionFields::V1 { pitch, roll, yaw } => {
            value["pitch_cdeg"] = json!(pitch);
            value["roll_cdeg"] = json!(roll);
            value["yaw_cdeg"] = json!(yaw);
        }
        VersionFields::V2 { angle_raw, gps_time_ms, app_latitude, app_longitude } => {
            value["angle_raw"] = json!(angle_raw);
            value["gps_time_ms"] = json!(gps_time_ms);
            value["app_latitude"] = json!(app_latitude.degrees());
            value["app_longitude"] = json!(app_longitude.degrees());
        }
    }
    if !t.trailing.is_empty() {
        value["trailing_hex"] = json!(j::hex(t.trailing));
    }
    value
}

fn user_entered_json(u: &UserEntered<'_>) -> Value {
    json!({
        "record": "user_entered",
        "serial_number": j::latin1(u.serial_number()),
        "drone_id_len": u.drone_id_len,
        "drone_id": j::latin1(u.drone_id()),
        "purpose_len": u.purpose_len,
        "purpose": j::latin1(u.purpose()),
    })
}

/// The JSON of a Wi-Fi DroneID vendor IE.
pub fn wifi_json(ie: &WifiDroneId<'_>) -> Value {
    let mut value = match &ie.record {
        WifiRecord::FlightTelemetry(t) => telemetry_json(t),
        WifiRecord::UserEntered(u) => user_entered_json(u),
    };
    value["vendor_type"] = json!(ie.vendor_type);
    value["undocumented_hex"] = json!(j::hex(&ie.undocumented));
    value
}

/// `ridx dji`: one line of hex, an OcuSync payload, to a JSON line. A bad
/// CRC is reported (`"crc_ok": false`) and the record left out: never trusted.
pub fn ocusync_line(line: &str) -> Value {
    let Some(bytes) = j::parse_hex(line.trim()) else {
        return json!({"error": "not hex"});
    };
    match OcuSyncPayload::decode(&bytes) {
        Ok(payload) if payload.crc_ok() => json!({
            "crc_ok": true,
            "packet_len": payload.packet_len,
            "undocumented": payload.undocumented,
            "crc": std::format!("{:04x}", payload.crc_received),
            "telemetry": telemetry_json(&payload.telemetry),
        }),
        Ok(payload) => json!({
            "crc_ok": false,
            "crc": std::format!("{:04x}", payload.crc_received),
            "crc_computed": std::format!("{:04x}", payload.crc_computed),
            "error": ridx::dji::DjiError::BadCrc { received: payload.crc_received, computed: payload.crc_computed }.to_string(),
        }),
        Err(e) => json!({"error": e.to_string()}),
    }
}
