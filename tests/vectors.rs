//! Every line of the reference vectors (made by opendroneid-core-c; schema in
//! `tests/data/README.md`) against the codec.
//!
//! Set `RIDX_VECTORS=path.jsonl` to run another file made the same way.

use ridx::pack::PackMode;
use ridx::*;
use serde_json::{Map, Value, json};

mod common;

use common::c_fields::{c_fields, same_fields};

fn vector_files() -> Vec<String> {
    let mut files = vec![concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/reference_dev.jsonl").to_string()];
    if let Ok(extra) = std::env::var("RIDX_VECTORS") {
        files.extend(extra.split(':').map(String::from));
    }
    files
}

fn unhex(s: &str) -> Vec<u8> {
    ridx::json::parse_hex(s).expect("hex")
}

fn f32_of(v: &Value) -> f32 {
    v.as_f64().expect("number") as f32
}

fn int_of(v: &Value) -> i64 {
    v.as_i64().unwrap_or_else(|| panic!("integer expected: {v}"))
}

fn code<T>(input: &Map<String, Value>, key: &str, make: fn(i64) -> Result<T, EncodeError>) -> Result<T, EncodeError> {
    make(int_of(&input[key]))
}

/// Builds a message from a vector's `input` (C field names) with the
/// physical constructors, as the reference `encode*Message` does.
fn build(name: &str, input: &Map<String, Value>) -> Result<Message, EncodeError> {
    Ok(match name {
        "BasicID" => {
            let id_type = code(input, "IDType", IdType::try_from_i64)?;
            let ua_type = code(input, "UAType", UaType::try_from_i64)?;
            let uas_id = if id_type.is_text() {
                let text = ridx::json::from_latin1("uas_id", input["UASID"].as_str().unwrap())?;
                UasId::from_text(&text)?
            } else {
                let raw = unhex(input["UASID_hex"].as_str().unwrap());
                UasId(raw[..20].try_into().unwrap())
            };
            BasicId::new(id_type, ua_type, uas_id).into()
        }
        "Location" => {
            let f = |k: &str| f32_of(&input[k]);
            Location::default()
                .with_protocol_version(ProtocolVersion::default())
                .with_status(code(input, "Status", Status::try_from_i64)?)
                .with_height_type(code(input, "HeightType", HeightType::try_from_i64)?)
                .with_direction(Direction::from_degrees(f("Direction"))?)
                .with_speed_horizontal(HorizontalSpeed::from_metres_per_second(f("SpeedHorizontal"))?)
                .with_speed_vertical(VerticalSpeed::from_metres_per_second(f("SpeedVertical"))?)
                .with_latitude(Angle::latitude("latitude", input["Latitude"].as_f64().unwrap())?)
                .with_longitude(Angle::longitude("longitude", input["Longitude"].as_f64().unwrap())?)
                .with_altitude_baro(Altitude::from_metres("altitude_baro", f("AltitudeBaro"))?)
                .with_altitude_geo(Altitude::from_metres("altitude_geo", f("AltitudeGeo"))?)
                .with_height(Altitude::from_metres("height", f("Height"))?)
                .with_horiz_accuracy(code(input, "HorizAccuracy", HorizontalAccuracy::try_from_i64)?)
                .with_vert_accuracy(code(input, "VertAccuracy", VerticalAccuracy::try_from_i64)?)
                .with_baro_accuracy(VerticalAccuracy::try_from_i64(int_of(&input["BaroAccuracy"])).map_err(|_| {
                    EncodeError::OutOfRange { field: "baro_accuracy", value: 0.0, min: 0.0, max: 15.0, unknown: None }
                })?)
                .with_speed_accuracy(code(input, "SpeedAccuracy", SpeedAccuracy::try_from_i64)?)
                .with_timestamp(TenthsAfterHour::from_seconds(f("TimeStamp"))?)
                .with_ts_accuracy(code(input, "TSAccuracy", TimestampAccuracy::try_from_i64)?)
                .with_reserved(Default::default())
                .into()
        }
        "Auth" => {
            let auth_type = code(input, "AuthType", AuthType::try_from_i64)?;
            let data = unhex(input["AuthData"].as_str().unwrap());
            let page_number = int_of(&input["DataPage"]);
            let page = if page_number == 0 {
                let last = int_of(&input["LastPageIndex"]);
                let length = int_of(&input["Length"]);
                AuthPage::first(
                    u8::try_from(last).map_err(|_| bad("last_page_index"))?,
                    u8::try_from(length).map_err(|_| bad("length"))?,
                    Since2019(int_of(&input["Timestamp"]) as u32),
                    data[..17].try_into().unwrap(),
                )?
            } else {
                AuthPage::other(
                    u8::try_from(page_number).map_err(|_| bad("data_page"))?,
                    data[..23].try_into().unwrap(),
                )?
            };
            Authentication::new(auth_type, page).into()
        }
        "SelfID" => {
            let desc_type = code(input, "DescType", DescType::try_from_i64)?;
            let text = ridx::json::from_latin1("desc", input["Desc"].as_str().unwrap())?;
            SelfId::from_text(desc_type, &text)?.into()
        }
        "System" => {
            let f = |k: &str| f32_of(&input[k]);
            System::default()
                .with_protocol_version(ProtocolVersion::default())
                .with_operator_location_type(code(input, "OperatorLocationType", OperatorLocationType::try_from_i64)?)
                .with_classification_type(code(input, "ClassificationType", ClassificationType::try_from_i64)?)
                .with_operator_latitude(Angle::latitude(
                    "operator_latitude",
                    input["OperatorLatitude"].as_f64().unwrap(),
                )?)
                .with_operator_longitude(Angle::longitude(
                    "operator_longitude",
                    input["OperatorLongitude"].as_f64().unwrap(),
                )?)
                .with_area_count(int_of(&input["AreaCount"]) as u16)
                .with_area_radius(AreaRadius::from_metres(
                    u32::try_from(int_of(&input["AreaRadius"])).map_err(|_| bad("area_radius"))?,
                )?)
                .with_area_ceiling(Altitude::from_metres("area_ceiling", f("AreaCeiling"))?)
                .with_area_floor(Altitude::from_metres("area_floor", f("AreaFloor"))?)
                .with_category_eu(code(input, "CategoryEU", CategoryEu::try_from_i64)?)
                .with_class_eu(code(input, "ClassEU", ClassEu::try_from_i64)?)
                .with_operator_altitude_geo(Altitude::from_metres("operator_altitude_geo", f("OperatorAltitudeGeo"))?)
                .with_timestamp(Since2019(int_of(&input["Timestamp"]) as u32))
                .into()
        }
        "OperatorID" => {
            let id_type = code(input, "OperatorIdType", OperatorIdType::try_from_i64)?;
            let text = ridx::json::from_latin1("operator_id", input["OperatorId"].as_str().unwrap())?;
            OperatorId::from_text(id_type, &text)?.into()
        }
        other => panic!("unknown message name {other}"),
    })
}

fn bad(field: &'static str) -> EncodeError {
    EncodeError::OutOfRange { field, value: -1.0, min: 0.0, max: 255.0, unknown: None }
}

/// Our field name for the field a failure `reason` names.
fn failing_field(name: &str, reason: &str) -> &'static str {
    let table: &[(&str, &str)] = &[
        ("UAType", "ua_type"),
        ("IDType", "id_type"),
        ("Status", "status"),
        ("HeightType", "height_type"),
        ("HorizAccuracy", "horiz_accuracy"),
        ("VertAccuracy", "vert_accuracy"),
        ("BaroAccuracy", "baro_accuracy"),
        ("SpeedAccuracy", "speed_accuracy"),
        ("TSAccuracy", "ts_accuracy"),
        ("Direction", "direction"),
        ("SpeedHorizontal", "speed_horizontal"),
        ("SpeedVertical", "speed_vertical"),
        ("Latitude", "latitude"),
        ("Longitude", "longitude"),
        ("AltitudeBaro", "altitude_baro"),
        ("AltitudeGeo", "altitude_geo"),
        ("Height", "height"),
        ("TimeStamp", "timestamp"),
        ("AuthType", "auth_type"),
        ("DataPage", "data_page"),
        ("LastPageIndex", "last_page_index"),
        ("Length", "length"),
        ("DescType", "desc_type"),
        ("OperatorIdType", "operator_id_type"),
        ("OperatorLocationType", "operator_location_type"),
        ("ClassificationType", "classification_type"),
        ("CategoryEU", "category_eu"),
        ("ClassEU", "class_eu"),
        ("OperatorLatitude", "operator_latitude"),
        ("OperatorLongitude", "operator_longitude"),
        ("AreaRadius", "area_radius"),
        ("AreaCeiling", "area_ceiling"),
        ("AreaFloor", "area_floor"),
        ("OperatorAltitudeGeo", "operator_altitude_geo"),
    ];
    let reason = reason.strip_prefix(&format!("{name} ")).unwrap_or(reason);
    let reason = reason.trim_start_matches("page 0: ");
    let first = reason.split(|c: char| !c.is_ascii_alphanumeric()).next().unwrap();
    // "LastPageIndex 0 and Length > 17" is about the length.
    let first = if reason.starts_with("LastPageIndex 0 and Length") { "Length" } else { first };
    table.iter().find(|(c, _)| *c == first).unwrap_or_else(|| panic!("no field in reason {reason:?}")).1
}

/// What `decodeMessagePack` leaves in `ODID_UAS_Data`, from a strictly
/// decoded pack and the reference's slot rules.
fn uas_data(pack: &MessagePack) -> Value {
    let mut basic: [Option<(u8, Value)>; 2] = [None, None];
    let mut auth = vec![Value::Null; 16];
    let mut out = json!({
        "LocationValid": 0, "Location": null, "SelfIDValid": 0, "SelfID": null,
        "SystemValid": 0, "System": null, "OperatorIDValid": 0, "OperatorID": null,
    });
    for m in pack.messages() {
        let fields = c_fields(&m);
        match m {
            Message::BasicId(b) => {
                // A Basic ID goes to the first slot whose stored IDType is NONE or its own.
                let id = b.id_type().code();
                let slot = basic.iter().position(|s| s.as_ref().is_none_or(|(t, _)| *t == 0 || *t == id));
                if let Some(slot) = slot {
                    basic[slot] = Some((id, fields));
                }
            }
            Message::Location(_) => (out["LocationValid"], out["Location"]) = (json!(1), fields),
            Message::Authentication(a) => auth[a.page().number() as usize] = fields,
            Message::SelfId(_) | Message::Extension(_) => (out["SelfIDValid"], out["SelfID"]) = (json!(1), fields),
            Message::System(_) => (out["SystemValid"], out["System"]) = (json!(1), fields),
            Message::OperatorId(_) => (out["OperatorIDValid"], out["OperatorID"]) = (json!(1), fields),
            Message::Reserved(_) => unreachable!("strict mode refuses reserved types"),
        }
    }
    out["BasicIDValid"] = json!(basic.iter().map(|s| s.is_some() as u8).collect::<Vec<_>>());
    out["BasicID"] = json!(basic.into_iter().map(|s| s.map_or(Value::Null, |(_, v)| v)).collect::<Vec<_>>());
    out["AuthValid"] = json!(auth.iter().map(|v| !v.is_null() as u8).collect::<Vec<_>>());
    out["Auth"] = json!(auth);
    out
}

#[derive(Default, Debug)]
struct Counts {
    roundtrip: usize,
    encode_fail: usize,
    decode_ok: usize,
    decode_fail: usize,
}

fn run_line(line: &str, counts: &mut Counts) {
    let v: Value = serde_json::from_str(line).expect("json line");
    let kind = v["kind"].as_str().unwrap();
    let name = v["name"].as_str().unwrap();
    let context = format!("{kind} {name} {}", v.get("hex").map_or(String::new(), |h| h.to_string()));
    if name == "MessagePack" {
        return run_pack(&v, kind, &context, counts);
    }
    match kind {
        "roundtrip" => {
            let m = build(name, v["input"].as_object().unwrap()).unwrap_or_else(|e| panic!("{context}: {e}"));
            let hex = unhex(v["hex"].as_str().unwrap());
            assert_eq!(ridx::json::hex(&m.encode()), v["hex"].as_str().unwrap(), "{context}");
            let decoded = Message::decode(hex.as_slice().try_into().unwrap()).unwrap();
            assert_eq!(decoded, m, "{context}");
            same_fields(&v["fields"], &c_fields(&decoded), &context);
            counts.roundtrip += 1;
        }
        "encode_fail" => {
            let reason = v["reason"].as_str().unwrap();
            let e = build(name, v["input"].as_object().unwrap()).expect_err(&context);
            assert_eq!(e.field(), Some(failing_field(name, reason)), "{context}: {reason} / {e}");
            counts.encode_fail += 1;
        }
        "decode_only" => {
            let hex = unhex(v["hex"].as_str().unwrap());
            let result = Message::decode(hex.as_slice().try_into().unwrap());
            if v.get("decode").and_then(Value::as_str) == Some("fail") {
                assert!(result.is_err(), "{context}: reference refuses, we decoded {result:?}");
                counts.decode_fail += 1;
            } else {
                let m = result.unwrap_or_else(|e| panic!("{context}: {e}"));
                same_fields(&v["fields"], &c_fields(&m), &context);
                assert_eq!(m.encode().as_slice(), hex.as_slice(), "{context}: re-encoding is lossless");
                counts.decode_ok += 1;
            }
        }
        other => panic!("unknown kind {other}"),
    }
}

fn run_pack(v: &Value, kind: &str, context: &str, counts: &mut Counts) {
    match kind {
        "roundtrip" => {
            let messages: Vec<Message> = v["input"]["Messages"]
                .as_array()
                .unwrap()
                .iter()
                .map(|h| Message::decode_slice(&unhex(h.as_str().unwrap())).unwrap())
                .collect();
            let pack = MessagePack::new(&messages).unwrap_or_else(|e| panic!("{context}: {e}"));
            assert_eq!(ridx::json::hex(pack.encode().as_bytes()), v["hex"].as_str().unwrap(), "{context}");
            let decoded = MessagePack::decode(&unhex(v["hex"].as_str().unwrap()), PackMode::Strict).unwrap();
            same_fields(&v["fields"], &uas_data(&decoded), context);
            counts.roundtrip += 1;
        }
        "encode_fail" => {
            let input = &v["input"];
            let raw: Vec<Vec<u8>> =
                input["Messages"].as_array().unwrap().iter().map(|h| unhex(h.as_str().unwrap())).collect();
            let size = int_of(&input["SingleMessageSize"]);
            let count = int_of(&input["MsgPackSize"]);
            // The same header and messages on the wire are refused by a strict decoder…
            let mut bytes = vec![0xF2, size as u8, count as u8];
            raw.iter().for_each(|m| bytes.extend_from_slice(m));
            assert!(MessagePack::decode(&bytes, PackMode::Strict).is_err(), "{context}");
            // …and, where our types can express the input at all (the builder
            // always writes size 25 and the true count, and a Message cannot be
            // a pack), the builder refuses it.
            let messages: Result<Vec<Message>, _> = raw.iter().map(|m| Message::decode_slice(m)).collect();
            match messages {
                Ok(messages) if size == 25 && count as usize == messages.len() => {
                    assert!(MessagePack::new(&messages).is_err(), "{context}")
                }
                Ok(_) => {}
                Err(e) => assert_eq!(e, DecodeError::UnknownType { message_type: 0xF }, "{context}"),
            }
            counts.encode_fail += 1;
        }
        "decode_only" => {
            let bytes = unhex(v["hex"].as_str().unwrap());
            let result = MessagePack::decode(&bytes, PackMode::Strict);
            if v.get("decode").and_then(Value::as_str) == Some("fail") {
                assert!(result.is_err(), "{context}");
                counts.decode_fail += 1;
            } else {
                let pack = result.unwrap_or_else(|e| panic!("{context}: {e}"));
                same_fields(&v["fields"], &uas_data(&pack), context);
                counts.decode_ok += 1;
            }
        }
        other => panic!("unknown kind {other}"),
    }
}

#[test]
fn reference_vectors() {
    for file in vector_files() {
        let text = std::fs::read_to_string(&file).unwrap_or_else(|e| panic!("{file}: {e}"));
        let mut counts = Counts::default();
        for line in text.lines().filter(|l| !l.trim().is_empty()) {
            run_line(line, &mut counts);
        }
        let total = counts.roundtrip + counts.encode_fail + counts.decode_ok + counts.decode_fail;
        eprintln!("{file}: {counts:?}");
        assert_eq!(total, text.lines().filter(|l| !l.trim().is_empty()).count());
        assert!(counts.roundtrip > 0 && counts.encode_fail > 0 && counts.decode_ok > 0 && counts.decode_fail > 0);
    }
}
