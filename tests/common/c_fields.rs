//! The reference C decoder's view of a message: its `ODID_*_data` struct
//! fields by their C names, and the comparison rules used against the
//! reference's output (shared by `tests/vectors.rs` and `tests/captures.rs`).

use ridx::*;
use serde_json::{Value, json};

/// What the reference `decode*Message` fills in, with its C field names.
pub fn c_fields(m: &Message) -> Value {
    match m {
        Message::BasicId(m) => {
            let mut c_array = [0u8; 21];
            if m.id_type().is_text() {
                let text = m.uas_id_text();
                c_array[..text.len()].copy_from_slice(text);
            } else {
                // decodeBasicIDMessage memcpy's 21 bytes: UASID[20] is wire byte 22.
                c_array[..20].copy_from_slice(&m.uas_id().0);
                c_array[20] = m.reserved()[0];
            }
            json!({
                "UAType": m.ua_type().code(), "IDType": m.id_type().code(),
                "UASID": ridx::json::latin1(ridx::wire::until_nul(&c_array)),
                "UASID_hex": ridx::json::hex(&c_array),
            })
        }
        Message::Location(m) => json!({
            "Status": m.status().code(), "Direction": m.direction().wire_degrees(),
            "SpeedHorizontal": m.speed_horizontal().wire_metres_per_second(),
            "SpeedVertical": m.speed_vertical().wire_metres_per_second(),
            "Latitude": m.latitude().degrees(), "Longitude": m.longitude().degrees(),
            "AltitudeBaro": m.altitude_baro().wire_metres(), "AltitudeGeo": m.altitude_geo().wire_metres(),
            "HeightType": m.height_type().code(), "Height": m.height().wire_metres(),
            "HorizAccuracy": m.horiz_accuracy().code(), "VertAccuracy": m.vert_accuracy().code(),
            "BaroAccuracy": m.baro_accuracy().code(), "SpeedAccuracy": m.speed_accuracy().code(),
            "TSAccuracy": m.ts_accuracy().code(),
            "TimeStamp": m.timestamp().seconds().unwrap_or(65535.0),
        }),
        Message::Authentication(m) => {
            let mut data = [0u8; 24];
            data[..m.page().data().len()].copy_from_slice(m.page().data());
            let mut v = json!({
                "DataPage": m.page().number(), "AuthType": m.auth_type().code(), "AuthData": ridx::json::hex(&data),
            });
            if let Some(h) = m.page().header() {
                v["LastPageIndex"] = json!(h.last_page_index);
                v["Length"] = json!(h.length);
                v["Timestamp"] = json!(h.timestamp.0);
            }
            v
        }
        Message::SelfId(m) => {
            let mut c_array = [0u8; 24];
            c_array[..m.text().len()].copy_from_slice(m.text());
            json!({"DescType": m.desc_type().code(), "Desc": ridx::json::latin1(m.text()), "Desc_hex": ridx::json::hex(&c_array)})
        }
        Message::System(m) => json!({
            "OperatorLocationType": m.operator_location_type().code(),
            "ClassificationType": m.classification_type().code(),
            "OperatorLatitude": m.operator_latitude().degrees(), "OperatorLongitude": m.operator_longitude().degrees(),
            "AreaCount": m.area_count(), "AreaRadius": m.area_radius().metres(),
            "AreaCeiling": m.area_ceiling().wire_metres(), "AreaFloor": m.area_floor().wire_metres(),
            "CategoryEU": m.category_eu().code(), "ClassEU": m.class_eu().code(),
            "OperatorAltitudeGeo": m.operator_altitude_geo().wire_metres(), "Timestamp": m.timestamp().0,
        }),
        Message::OperatorId(m) => {
            let mut c_array = [0u8; 21];
            c_array[..m.text().len()].copy_from_slice(m.text());
            json!({
                "OperatorIdType": m.operator_id_type().code(),
                "OperatorId": ridx::json::latin1(m.text()), "OperatorId_hex": ridx::json::hex(&c_array),
            })
        }
        // What a legacy decoder sees: a Self-ID of description type 201.
        Message::Extension(e) => c_fields(&Message::SelfId(SelfId::decode(&e.encode()).expect("self-id carriage"))),
        Message::Reserved(_) => Value::Null,
    }
}

/// Compares the reference's fields with ours: every key of `expected` must be
/// present and equal; floats are compared as binary32 (or binary64 for lat/lon).
pub fn same_fields(expected: &Value, actual: &Value, context: &str) {
    match (expected, actual) {
        (Value::Object(e), Value::Object(a)) => {
            for (k, ev) in e {
                let av = a.get(k).unwrap_or_else(|| panic!("{context}: field {k} missing in ours {actual}"));
                same_fields(ev, av, &format!("{context}.{k}"));
            }
        }
        (Value::Array(e), Value::Array(a)) => {
            assert_eq!(e.len(), a.len(), "{context}");
            for (i, (ev, av)) in e.iter().zip(a).enumerate() {
                same_fields(ev, av, &format!("{context}[{i}]"));
            }
        }
        (Value::Number(e), Value::Number(a)) => {
            let (e, a) = (e.as_f64().unwrap(), a.as_f64().unwrap());
            let lat_lon = ["Latitude", "Longitude"].iter().any(|k| context.ends_with(k));
            if lat_lon {
                assert_eq!(e, a, "{context}");
            } else {
                assert_eq!(e as f32, a as f32, "{context}");
            }
        }
        _ => assert_eq!(expected, actual, "{context}"),
    }
}
