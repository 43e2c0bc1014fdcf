//! The C API from C: `tests/c/odid_test.c`, compiled with the system C
//! compiler (found by the `cc` crate) against `include/opendroneid.h` and
//! the `libridx_ffi.a` this test run built, then run.
//!
//! - `c_selftest`: the C program's own checks of every entry point (values,
//!   packs, Wi-Fi frames, NULL pointers, short buffers, bad counts).
//! - `reference_vectors_through_c`: every line of `tests/data/reference_dev.jsonl`
//!   goes through the C API (the C program's `vectors` mode) and must give what
//!   the vector says and what the Rust API (`ridx::Message::decode`,
//!   `ridx::MessagePack`) gives.
//!
//! `RIDX_FFI_SANITIZE=1` compiles the C program with
//! `-fsanitize=address,undefined` (gcc/clang; `.ci/ffi` does this), and
//! `RIDX_FFI_LIB=path/libridx_ffi.a` links another build of the library.

use ridx::pack::PackMode;
use ridx::{Message, MessagePack};
use ridx_ffi::types::*;
use serde_json::{Value, json};
use std::io::Write;
use std::mem::{offset_of, size_of};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::OnceLock;

#[path = "../../tests/common/c_fields.rs"]
mod c_fields;
use c_fields::{c_fields, same_fields};

fn sanitize() -> bool {
    std::env::var("RIDX_FFI_SANITIZE").is_ok_and(|v| v == "1")
}

/// target/<profile>/: where cargo put libridx_ffi.a for this test run.
fn profile_dir() -> PathBuf {
    let exe = std::env::current_exe().expect("test executable");
    // target/<profile>/deps/c_api-<hash>
    exe.parent().and_then(Path::parent).expect("target/<profile>").to_path_buf()
}

/// Compiles and links the C test program once per test process.
fn c_program() -> &'static Path {
    static PROGRAM: OnceLock<PathBuf> = OnceLock::new();
    PROGRAM.get_or_init(|| {
        let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
        // The staticlib of this very build: cargo compiles the library's crate
        // types together into deps/ (target/<profile>/libridx_ffi.a is only
        // refreshed by `cargo build`, and may be stale).
        // RIDX_FFI_LIB: another build of it (`.ci/ffi` passes one whose Rust
        // code is instrumented by AddressSanitizer too).
        let library = std::env::var_os("RIDX_FFI_LIB")
            .map_or_else(|| profile_dir().join("deps").join("libridx_ffi.a"), PathBuf::from);
        assert!(library.exists(), "{} missing: cargo builds it with the tests", library.display());
        let out_dir = profile_dir().join("ridx-ffi-c-test");
        std::fs::create_dir_all(&out_dir).unwrap();
        let program = out_dir.join(match (sanitize(), std::env::var_os("RIDX_FFI_LIB").is_some()) {
            (false, false) => "odid_test",
            (true, false) => "odid_test_sanitized",
            (false, true) => "odid_test_other_lib",
            (true, true) => "odid_test_sanitized_other_lib",
        });
        let compiler = cc::Build::new()
            .cargo_metadata(false)
            .target(env!("RIDX_FFI_TARGET"))
            .host(env!("RIDX_FFI_HOST"))
            .opt_level(1)
            .debug(true)
            .out_dir(&out_dir)
            .get_compiler();
        let mut command = compiler.to_command();
        command
            .args(["-std=c11", "-Wall", "-Wextra", "-Werror", "-pedantic"])
            .arg("-I")
            .arg(manifest.join("include"))
            .arg(manifest.join("tests/c/odid_test.c"))
            .arg("-o")
            .arg(&program);
        if sanitize() {
            command.args(["-fsanitize=address,undefined", "-fno-sanitize-recover=all", "-fno-omit-frame-pointer"]);
        }
        // The Rust standard library's own dependencies (std feature).
        command.arg(&library).args(["-lpthread", "-ldl", "-lm"]);
        let output = command.output().expect("C compiler runs");
        assert!(output.status.success(), "compiling the C test failed:\n{}", String::from_utf8_lossy(&output.stderr));
        program
    })
}

#[test]
fn c_selftest() {
    let output = Command::new(c_program()).arg("selftest").output().expect("C test runs");
    let stdout = String::from_utf8_lossy(&output.stdout);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(output.status.success(), "C selftest failed:\n{stdout}\n{stderr}");
    let summary = stdout.lines().last().unwrap_or_default();
    let passed: usize = summary
        .strip_prefix("selftest: ")
        .and_then(|s| s.split(' ').next())
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("no summary line in {stdout}"));
    assert!(summary.ends_with(" 0 failed") && passed > 300, "{summary}");
    eprintln!("C {summary}");
}

// ---------------------------------------------------------------------------
// C struct images, built field by field at the Rust layout's offsets
// ---------------------------------------------------------------------------

/// The bytes of a C struct, padding zero, fields written at their offsets.
struct Image(Vec<u8>);

impl Image {
    fn new<T>() -> Self {
        Image(vec![0; size_of::<T>()])
    }
    fn put(&mut self, offset: usize, bytes: &[u8]) {
        self.0[offset..offset + bytes.len()].copy_from_slice(bytes);
    }
    fn int(&mut self, offset: usize, v: &Value) {
        self.put(offset, &(v.as_i64().unwrap_or_else(|| panic!("int {v}")) as i32).to_ne_bytes());
    }
    fn f32(&mut self, offset: usize, v: &Value) {
        self.put(offset, &(v.as_f64().unwrap() as f32).to_ne_bytes());
    }
    fn f64(&mut self, offset: usize, v: &Value) {
        self.put(offset, &v.as_f64().unwrap().to_ne_bytes());
    }
    fn u8(&mut self, offset: usize, v: &Value) {
        self.put(offset, &[v.as_u64().unwrap() as u8]);
    }
    fn u16(&mut self, offset: usize, v: &Value) {
        self.put(offset, &(v.as_u64().unwrap() as u16).to_ne_bytes());
    }
    fn u32(&mut self, offset: usize, v: &Value) {
        self.put(offset, &(v.as_u64().unwrap() as u32).to_ne_bytes());
    }
    /// A C char array: `<key>_hex` (the whole array) when the vector has it,
    /// else the text of `<key>`.
    fn text(&mut self, offset: usize, input: &Value, key: &str, len: usize) {
        let bytes = match input.get(format!("{key}_hex")).and_then(Value::as_str) {
            Some(hex) => unhex(hex),
            None => ridx::json::from_latin1("text", input[key].as_str().unwrap()).unwrap(),
        };
        self.put(offset, &bytes[..bytes.len().min(len)]);
    }
}

fn unhex(s: &str) -> Vec<u8> {
    ridx::json::parse_hex(s).expect("hex")
}

/// The `ODID_*_data` image of a vector's `input` (C field names).
fn input_image(name: &str, input: &Value) -> (u8, Vec<u8>) {
    macro_rules! at {
        ($t:ty, $f:ident) => {
            offset_of!($t, $f)
        };
    }
    match name {
        "BasicID" => {
            let mut i = Image::new::<ODID_BasicID_data>();
            i.int(at!(ODID_BasicID_data, UAType), &input["UAType"]);
            i.int(at!(ODID_BasicID_data, IDType), &input["IDType"]);
            i.text(at!(ODID_BasicID_data, UASID), input, "UASID", 21);
            (0, i.0)
        }
        "Location" => {
            type L = ODID_Location_data;
            let mut i = Image::new::<L>();
            for (offset, key) in [
                (at!(L, Status), "Status"),
                (at!(L, HeightType), "HeightType"),
                (at!(L, HorizAccuracy), "HorizAccuracy"),
                (at!(L, VertAccuracy), "VertAccuracy"),
                (at!(L, BaroAccuracy), "BaroAccuracy"),
                (at!(L, SpeedAccuracy), "SpeedAccuracy"),
                (at!(L, TSAccuracy), "TSAccuracy"),
            ] {
                i.int(offset, &input[key]);
            }
            for (offset, key) in [
                (at!(L, Direction), "Direction"),
                (at!(L, SpeedHorizontal), "SpeedHorizontal"),
                (at!(L, SpeedVertical), "SpeedVertical"),
                (at!(L, AltitudeBaro), "AltitudeBaro"),
                (at!(L, AltitudeGeo), "AltitudeGeo"),
                (at!(L, Height), "Height"),
                (at!(L, TimeStamp), "TimeStamp"),
            ] {
                i.f32(offset, &input[key]);
            }
            i.f64(at!(L, Latitude), &input["Latitude"]);
            i.f64(at!(L, Longitude), &input["Longitude"]);
            (1, i.0)
        }
        "Auth" => {
            type A = ODID_Auth_data;
            let mut i = Image::new::<A>();
            i.u8(at!(A, DataPage), &input["DataPage"]);
            i.int(at!(A, AuthType), &input["AuthType"]);
            i.u8(at!(A, LastPageIndex), &input["LastPageIndex"]);
            i.u8(at!(A, Length), &input["Length"]);
            i.u32(at!(A, Timestamp), &input["Timestamp"]);
            i.put(at!(A, AuthData), &unhex(input["AuthData"].as_str().unwrap()));
            (2, i.0)
        }
        "SelfID" => {
            let mut i = Image::new::<ODID_SelfID_data>();
            i.int(at!(ODID_SelfID_data, DescType), &input["DescType"]);
            i.text(at!(ODID_SelfID_data, Desc), input, "Desc", 24);
            (3, i.0)
        }
        "System" => {
            type S = ODID_System_data;
            let mut i = Image::new::<S>();
            for (offset, key) in [
                (at!(S, OperatorLocationType), "OperatorLocationType"),
                (at!(S, ClassificationType), "ClassificationType"),
                (at!(S, CategoryEU), "CategoryEU"),
                (at!(S, ClassEU), "ClassEU"),
            ] {
                i.int(offset, &input[key]);
            }
            i.f64(at!(S, OperatorLatitude), &input["OperatorLatitude"]);
            i.f64(at!(S, OperatorLongitude), &input["OperatorLongitude"]);
            i.u16(at!(S, AreaCount), &input["AreaCount"]);
            i.u16(at!(S, AreaRadius), &input["AreaRadius"]);
            i.f32(at!(S, AreaCeiling), &input["AreaCeiling"]);
            i.f32(at!(S, AreaFloor), &input["AreaFloor"]);
            i.f32(at!(S, OperatorAltitudeGeo), &input["OperatorAltitudeGeo"]);
            i.u32(at!(S, Timestamp), &input["Timestamp"]);
            (4, i.0)
        }
        "OperatorID" => {
            let mut i = Image::new::<ODID_OperatorID_data>();
            i.int(at!(ODID_OperatorID_data, OperatorIdType), &input["OperatorIdType"]);
            i.text(at!(ODID_OperatorID_data, OperatorId), input, "OperatorId", 21);
            (5, i.0)
        }
        other => panic!("unknown message {other}"),
    }
}

/// A C struct from its image (every bit pattern is valid for these types).
fn from_image<T: Copy>(bytes: &[u8]) -> T {
    assert_eq!(bytes.len(), size_of::<T>(), "image size");
    // SAFETY: `bytes` holds size_of::<T>() initialised bytes (checked above),
    // read unaligned; T is a repr(C) struct of integers, floats and byte
    // arrays, for which every bit pattern is a valid value.
    unsafe { bytes.as_ptr().cast::<T>().read_unaligned() }
}

// ---------------------------------------------------------------------------
// C structs as JSON, with the vectors' field names
// ---------------------------------------------------------------------------

fn until_nul(bytes: &[u8]) -> &[u8] {
    ridx::wire::until_nul(bytes)
}

fn basic_json(d: &ODID_BasicID_data) -> Value {
    json!({"UAType": d.UAType, "IDType": d.IDType, "UASID": ridx::json::latin1(until_nul(&d.UASID)),
           "UASID_hex": ridx::json::hex(&d.UASID)})
}

fn location_json(d: &ODID_Location_data) -> Value {
    json!({"Status": d.Status, "Direction": d.Direction, "SpeedHorizontal": d.SpeedHorizontal,
           "SpeedVertical": d.SpeedVertical, "Latitude": d.Latitude, "Longitude": d.Longitude,
           "AltitudeBaro": d.AltitudeBaro, "AltitudeGeo": d.AltitudeGeo, "HeightType": d.HeightType,
           "Height": d.Height, "HorizAccuracy": d.HorizAccuracy, "VertAccuracy": d.VertAccuracy,
           "BaroAccuracy": d.BaroAccuracy, "SpeedAccuracy": d.SpeedAccuracy, "TSAccuracy": d.TSAccuracy,
           "TimeStamp": d.TimeStamp})
}

fn auth_json(d: &ODID_Auth_data) -> Value {
    json!({"DataPage": d.DataPage, "AuthType": d.AuthType, "LastPageIndex": d.LastPageIndex,
           "Length": d.Length, "Timestamp": d.Timestamp, "AuthData": ridx::json::hex(&d.AuthData)})
}

fn self_id_json(d: &ODID_SelfID_data) -> Value {
    json!({"DescType": d.DescType, "Desc": ridx::json::latin1(until_nul(&d.Desc)), "Desc_hex": ridx::json::hex(&d.Desc)})
}

fn system_json(d: &ODID_System_data) -> Value {
    json!({"OperatorLocationType": d.OperatorLocationType, "ClassificationType": d.ClassificationType,
           "OperatorLatitude": d.OperatorLatitude, "OperatorLongitude": d.OperatorLongitude,
           "AreaCount": d.AreaCount, "AreaRadius": d.AreaRadius, "AreaCeiling": d.AreaCeiling,
           "AreaFloor": d.AreaFloor, "CategoryEU": d.CategoryEU, "ClassEU": d.ClassEU,
           "OperatorAltitudeGeo": d.OperatorAltitudeGeo, "Timestamp": d.Timestamp})
}

fn operator_id_json(d: &ODID_OperatorID_data) -> Value {
    json!({"OperatorIdType": d.OperatorIdType, "OperatorId": ridx::json::latin1(until_nul(&d.OperatorId)),
           "OperatorId_hex": ridx::json::hex(&d.OperatorId)})
}

/// One decoded struct image of message type `t`, as JSON.
fn data_json(t: u8, image: &[u8]) -> Value {
    match t {
        0 => basic_json(&from_image(image)),
        1 => location_json(&from_image(image)),
        2 => auth_json(&from_image(image)),
        3 => self_id_json(&from_image(image)),
        4 => system_json(&from_image(image)),
        5 => operator_id_json(&from_image(image)),
        _ => Value::Null,
    }
}

fn valid(flag: u8, value: Value) -> Value {
    if flag != 0 { value } else { Value::Null }
}

/// `ODID_UAS_Data` as the vectors write it: a slot that is not valid is null.
fn uas_json(u: &ODID_UAS_Data) -> Value {
    json!({
        "BasicIDValid": u.BasicIDValid, "LocationValid": u.LocationValid, "AuthValid": u.AuthValid,
        "SelfIDValid": u.SelfIDValid, "SystemValid": u.SystemValid, "OperatorIDValid": u.OperatorIDValid,
        "BasicID": u.BasicID.iter().zip(u.BasicIDValid).map(|(b, v)| valid(v, basic_json(b))).collect::<Vec<_>>(),
        "Location": valid(u.LocationValid, location_json(&u.Location)),
        "Auth": u.Auth.iter().zip(u.AuthValid).map(|(a, v)| valid(v, auth_json(a))).collect::<Vec<_>>(),
        "SelfID": valid(u.SelfIDValid, self_id_json(&u.SelfID)),
        "System": valid(u.SystemValid, system_json(&u.System)),
        "OperatorID": valid(u.OperatorIDValid, operator_id_json(&u.OperatorID)),
    })
}

/// What the Rust API says `decodeMessagePack` leaves in `ODID_UAS_Data`: a
/// strictly decoded pack and the reference's slot rules (as tests/vectors.rs).
fn rust_uas(pack: &MessagePack) -> Value {
    let mut basic: [Option<(u8, Value)>; 2] = [None, None];
    let mut auth = vec![Value::Null; 16];
    let mut out = json!({"LocationValid": 0, "Location": null, "SelfIDValid": 0, "SelfID": null,
                         "SystemValid": 0, "System": null, "OperatorIDValid": 0, "OperatorID": null});
    for m in pack.messages() {
        let fields = c_fields(&m);
        match m {
            Message::BasicId(b) => {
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
            Message::Reserved(_) => panic!("strict mode refuses reserved types"),
        }
    }
    out["BasicIDValid"] = json!(basic.iter().map(|s| s.is_some() as u8).collect::<Vec<_>>());
    out["BasicID"] = json!(basic.into_iter().map(|s| s.map_or(Value::Null, |(_, v)| v)).collect::<Vec<_>>());
    out["AuthValid"] = json!(auth.iter().map(|v| !v.is_null() as u8).collect::<Vec<_>>());
    out["Auth"] = json!(auth);
    out
}

// ---------------------------------------------------------------------------
// The vectors, through the C program
// ---------------------------------------------------------------------------

/// One request to the C program and what to check in its answer.
enum Check {
    /// `E`: encode the input; Some(hex) expected, None: ODID_FAIL.
    Encode { expected: Option<String> },
    /// `D`: decode one message.
    Decode { hex: Vec<u8>, fields: Option<Value> },
    /// `M`: encodeMessagePack of the input's messages.
    PackEncode { expected: Option<String>, messages: Vec<Vec<u8>> },
    /// `P`: decodeMessagePack, odid_message_process_pack, decodeOpenDroneID.
    PackDecode { hex: Vec<u8>, fields: Option<Value> },
}

fn requests(line: &str, out: &mut Vec<(String, Check, String)>) {
    let v: Value = serde_json::from_str(line).expect("json line");
    let kind = v["kind"].as_str().unwrap();
    let name = v["name"].as_str().unwrap();
    let context = format!("{kind} {name} {}", v.get("hex").map_or(String::new(), |h| h.to_string()));
    let hex = v.get("hex").and_then(Value::as_str).map(unhex);
    let fields = (v.get("decode").and_then(Value::as_str) != Some("fail")).then(|| v["fields"].clone());
    if name == "MessagePack" {
        if kind != "decode_only" {
            let input = &v["input"];
            let messages: Vec<Vec<u8>> =
                input["Messages"].as_array().unwrap().iter().map(|h| unhex(h.as_str().unwrap())).collect();
            let mut image = Image::new::<ODID_MessagePack_data>();
            image.u8(offset_of!(ODID_MessagePack_data, SingleMessageSize), &input["SingleMessageSize"]);
            image.u8(offset_of!(ODID_MessagePack_data, MsgPackSize), &input["MsgPackSize"]);
            for (i, m) in messages.iter().enumerate().take(ODID_PACK_MAX_MESSAGES) {
                image.put(offset_of!(ODID_MessagePack_data, Messages) + 25 * i, m);
            }
            let expected = (kind == "roundtrip").then(|| v["hex"].as_str().unwrap().to_string());
            let request = format!("M {}", ridx::json::hex(&image.0));
            out.push((request, Check::PackEncode { expected, messages }, context.clone()));
        }
        if let Some(hex) = hex {
            let request = format!("P {}", ridx::json::hex(&hex));
            out.push((request, Check::PackDecode { hex, fields }, context));
        }
        return;
    }
    if kind != "decode_only" {
        let (t, image) = input_image(name, &v["input"]);
        let expected = (kind == "roundtrip").then(|| v["hex"].as_str().unwrap().to_string());
        out.push((format!("E {t} {}", ridx::json::hex(&image)), Check::Encode { expected }, context.clone()));
    }
    if let Some(hex) = hex {
        out.push((format!("D {}", ridx::json::hex(&hex)), Check::Decode { hex, fields }, context));
    }
}

#[derive(Default, Debug)]
struct Counts {
    encoded: usize,
    encode_refused: usize,
    decoded: usize,
    decode_refused: usize,
    packs_encoded: usize,
    packs_refused: usize,
    packs_decoded: usize,
    packs_decode_refused: usize,
}

fn check(answer: &str, check: &Check, context: &str, counts: &mut Counts) {
    let parts: Vec<&str> = answer.split(' ').collect();
    match check {
        Check::Encode { expected } => {
            let [rc, hex] = parts[..] else { panic!("{context}: answer {answer}") };
            match expected {
                Some(expected) => {
                    assert_eq!((rc, hex), ("0", expected.as_str()), "{context}: C encode");
                    // The Rust API reads the C bytes back to the same message.
                    let m = Message::decode_slice(&unhex(hex)).unwrap_or_else(|e| panic!("{context}: {e}"));
                    assert_eq!(ridx::json::hex(&m.encode()), hex, "{context}");
                    counts.encoded += 1;
                }
                None => {
                    assert_eq!((rc, hex), ("1", "-"), "{context}: C must refuse");
                    counts.encode_refused += 1;
                }
            }
        }
        Check::Decode { hex, fields } => {
            let [rc, image, odid_type, uas] = parts[..] else { panic!("{context}: answer {answer}") };
            let t = hex[0] >> 4;
            let rust = Message::decode_slice(hex).ok().filter(|m| !matches!(m, Message::Reserved(_)));
            match (fields, rust) {
                (Some(fields), Some(rust)) => {
                    assert_eq!(rc, "0", "{context}: C decode");
                    let c = data_json(t, &unhex(image));
                    same_fields(fields, &c, &format!("{context} (vector vs C)"));
                    same_fields(&c_fields(&rust), &c, &format!("{context} (Rust vs C)"));
                    // decodeOpenDroneID put the same values into a fresh ODID_UAS_Data.
                    assert_eq!(odid_type, t.to_string(), "{context}: decodeOpenDroneID");
                    let uas = uas_json(&from_image::<ODID_UAS_Data>(&unhex(uas)));
                    let slot = match t {
                        0 => &uas["BasicID"][0],
                        1 => &uas["Location"],
                        2 => &uas["Auth"][usize::from(hex[1] & 0x0F)],
                        3 => &uas["SelfID"],
                        4 => &uas["System"],
                        _ => &uas["OperatorID"],
                    };
                    same_fields(&c_fields(&rust), slot, &format!("{context} (Rust vs decodeOpenDroneID)"));
                    counts.decoded += 1;
                }
                (None, None) => {
                    assert_ne!(rc, "0", "{context}: C must refuse");
                    assert_eq!(odid_type, ODID_MESSAGETYPE_INVALID.to_string(), "{context}");
                    counts.decode_refused += 1;
                }
                (fields, rust) => panic!("{context}: vector {fields:?}, Rust API {rust:?}"),
            }
        }
        Check::PackEncode { expected, messages } => {
            let [rc, hex] = parts[..] else { panic!("{context}: answer {answer}") };
            match expected {
                Some(expected) => {
                    assert_eq!((rc, hex), ("0", expected.as_str()), "{context}: C encodeMessagePack");
                    let messages: Vec<Message> = messages.iter().map(|m| Message::decode_slice(m).unwrap()).collect();
                    let rust = MessagePack::new(&messages).unwrap_or_else(|e| panic!("{context}: {e}"));
                    assert_eq!(ridx::json::hex(rust.encode().as_bytes()), hex, "{context}: Rust vs C");
                    counts.packs_encoded += 1;
                }
                None => {
                    assert_eq!((rc, hex), ("1", "-"), "{context}: C must refuse");
                    counts.packs_refused += 1;
                }
            }
        }
        Check::PackDecode { hex, fields } => {
            let [rc, uas, processed, odid_type] = parts[..] else { panic!("{context}: answer {answer}") };
            let rust = MessagePack::decode(hex, PackMode::Strict);
            match (fields, rust) {
                (Some(fields), Ok(rust)) => {
                    assert_eq!(rc, "0", "{context}: C decodeMessagePack");
                    let c = uas_json(&from_image::<ODID_UAS_Data>(&unhex(uas)));
                    same_fields(fields, &c, &format!("{context} (vector vs C)"));
                    same_fields(&rust_uas(&rust), &c, &format!("{context} (Rust vs C)"));
                    assert_eq!(processed, hex.len().to_string(), "{context}: odid_message_process_pack");
                    assert_eq!(odid_type, ODID_MESSAGETYPE_PACKED.to_string(), "{context}: decodeOpenDroneID");
                    counts.packs_decoded += 1;
                }
                (None, Err(_)) => {
                    assert_eq!(rc, "1", "{context}: C must refuse");
                    let needed = 3 + 25 * usize::from(hex.get(2).copied().unwrap_or(0));
                    let expected = if hex.len() < 3 || hex.len() < needed { NEG_ENOMEM } else { -1 };
                    assert_eq!(processed, expected.to_string(), "{context}: odid_message_process_pack");
                    assert_eq!(odid_type, ODID_MESSAGETYPE_INVALID.to_string(), "{context}");
                    counts.packs_decode_refused += 1;
                }
                (fields, rust) => panic!("{context}: vector {fields:?}, Rust API {rust:?}"),
            }
        }
    }
}

#[test]
fn reference_vectors_through_c() {
    let file = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/data/reference_dev.jsonl");
    let text = std::fs::read_to_string(file).unwrap_or_else(|e| panic!("{file}: {e}"));
    let mut checks = Vec::new();
    let lines: Vec<&str> = text.lines().filter(|l| !l.trim().is_empty()).collect();
    for line in &lines {
        requests(line, &mut checks);
    }
    let mut child = Command::new(c_program())
        .arg("vectors")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("C test runs");
    let mut input = String::new();
    for (request, _, _) in &checks {
        input.push_str(request);
        input.push('\n');
    }
    let mut stdin = child.stdin.take().unwrap();
    let writer = std::thread::spawn(move || stdin.write_all(input.as_bytes()));
    let output = child.wait_with_output().expect("C test finishes");
    writer.join().unwrap().expect("requests written");
    assert!(output.status.success(), "C vectors mode failed: {}", String::from_utf8_lossy(&output.stderr));
    let stdout = String::from_utf8(output.stdout).unwrap();
    let answers: Vec<&str> = stdout.lines().collect();
    assert_eq!(answers.len(), checks.len(), "one answer per request");
    let mut counts = Counts::default();
    for ((_, expected, context), answer) in checks.iter().zip(&answers) {
        check(answer, expected, context, &mut counts);
    }
    eprintln!("{} vector lines, {} requests through C: {counts:?}", lines.len(), checks.len());
    // Every kind of case was met.
    assert!(counts.encoded > 0 && counts.encode_refused > 0 && counts.decoded > 0 && counts.decode_refused > 0);
    assert!(counts.packs_encoded > 0 && counts.packs_refused > 0 && counts.packs_decoded > 0);
    assert!(counts.packs_decode_refused > 0);
}

// ---------------------------------------------------------------------------
// Real NAN frames through the receiver
// ---------------------------------------------------------------------------

/// The shared sample capture (not part of the repository).
fn sample_capture() -> PathBuf {
    let shared = std::env::var_os("RIDX_SHARED")
        .map_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared"), PathBuf::from);
    shared.join("captures/odid_wifi_sample.pcap")
}

/// The 802.11 frames of a classic little-endian pcap with radiotap headers.
fn radiotap_frames(pcap: &[u8]) -> Vec<&[u8]> {
    assert_eq!(pcap[..4], [0xD4, 0xC3, 0xB2, 0xA1], "little-endian classic pcap");
    assert_eq!(u32::from_le_bytes(pcap[20..24].try_into().unwrap()), 127, "LINKTYPE_IEEE802_11_RADIOTAP");
    let mut frames = Vec::new();
    let mut rest = &pcap[24..];
    while rest.len() >= 16 {
        let captured = u32::from_le_bytes(rest[8..12].try_into().unwrap()) as usize;
        let packet = &rest[16..16 + captured];
        let radiotap_len = usize::from(u16::from_le_bytes([packet[2], packet[3]]));
        frames.push(&packet[radiotap_len..]);
        rest = &rest[16 + captured..];
    }
    frames
}

/// TRANSPORTS.md: all 21 NAN frames of the sample pass the reference's
/// `odid_wifi_receive_message_pack_nan_action_frame` (rc 0). They pass ours,
/// with the transmitter's MAC and the pack ridx's Wi-Fi parser finds.
#[test]
#[ignore = "needs $RIDX_SHARED/captures/odid_wifi_sample.pcap, which is not in the repository (.ci/ffi runs it)"]
fn capture_nan_frames_through_the_receiver() {
    let pcap = std::fs::read(sample_capture()).unwrap_or_else(|e| panic!("{}: {e}", sample_capture().display()));
    let mut nan_frames = 0;
    for frame in radiotap_frames(&pcap) {
        if frame[0] != 0xD0 {
            continue;
        }
        let mut uas = ODID_UAS_Data::default();
        let mut mac = [0 as std::ffi::c_char; 6];
        // SAFETY: `uas` and `mac` are live locals of the right sizes, `frame`
        // is a slice of exactly the length passed.
        let rc = unsafe {
            ridx_ffi::wifi::odid_wifi_receive_message_pack_nan_action_frame(
                &mut uas,
                mac.as_mut_ptr(),
                frame.as_ptr(),
                frame.len(),
            )
        };
        assert_eq!(rc, 0, "frame {}", ridx::json::hex(frame));
        assert_eq!(mac.map(|b| b as u8), frame[10..16], "transmitter address");
        let remote_id = ridx::transport::wifi::parse_remote_id(frame).unwrap().expect("a Remote ID frame");
        let pack = MessagePack::decode(remote_id.payload, PackMode::Strict).unwrap();
        same_fields(&rust_uas(&pack), &uas_json(&uas), "NAN frame (Rust vs C)");
        nan_frames += 1;
    }
    assert_eq!(nan_frames, 21, "TRANSPORTS.md counts 21 NAN frames in the sample");
}
