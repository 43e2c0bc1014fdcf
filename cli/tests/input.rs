//! `ridx decode` / `ridx encode` input handling end to end: every input line
//! gets its output line, unreadable input is said, hex as people paste it,
//! JSON errors that name the field, quiet broken pipes, `-` for standard input.

use std::io::{Read, Write};
use std::process::{Command, Stdio};

use serde_json::Value;

/// Runs `ridx args` with `stdin`; (stdout, stderr, exit code).
fn ridx(args: &[&str], stdin: &[u8]) -> (String, String, i32) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_ridx"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("run ridx");
    let mut pipe = child.stdin.take().unwrap();
    let input = stdin.to_vec();
    let writer = std::thread::spawn(move || pipe.write_all(&input));
    let out = child.wait_with_output().unwrap();
    writer.join().unwrap().unwrap();
    (String::from_utf8(out.stdout).unwrap(), String::from_utf8(out.stderr).unwrap(), out.status.code().unwrap())
}

fn json_lines(out: &str) -> Vec<Value> {
    out.lines().map(|l| serde_json::from_str(l).unwrap_or_else(|e| panic!("{l}: {e}"))).collect()
}

const BASIC_ID: &str = "02124d46534552313233343536373839414243440000000000";

#[test]
fn a_line_that_is_not_utf8_gets_an_error_line_and_the_rest_go_on() {
    let input = [BASIC_ID.as_bytes(), b"\n\xff\xfe\n", BASIC_ID.as_bytes(), b"\n"].concat();
    let (out, _, code) = ridx(&["decode"], &input);
    let lines = json_lines(&out);
    assert_eq!(lines.len(), 3, "{out}");
    assert_eq!(lines[0]["message_type"], "basic_id");
    assert_eq!(lines[1]["error"]["kind"], "input");
    assert_eq!(lines[1]["error"]["message"], "line 2: not UTF-8 text: byte 0xff at column 1");
    assert_eq!(lines[2]["message_type"], "basic_id");
    assert_eq!(code, 1);

    let (out, _, code) =
        ridx(&["encode"], b"{\"message_type\":\"self_id\",\"desc_type\":\"text\",\"desc\":\"\xe9\"}\n");
    assert_eq!(json_lines(&out)[0]["error"]["kind"], "input");
    assert_eq!(code, 1);
}

#[test]
fn a_directory_on_standard_input_fails() {
    let dir = std::fs::File::open(env!("CARGO_MANIFEST_DIR")).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_ridx")).arg("decode").stdin(dir).output().unwrap();
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert!(stderr.contains("input line 1:"), "{stderr}");
}

#[test]
fn an_over_long_line_is_refused_by_name_and_the_next_line_still_decodes() {
    let long = vec![b'0'; 10 << 20];
    let input = [&long[..], b"\n", BASIC_ID.as_bytes(), b"\n"].concat();
    let (out, _, code) = ridx(&["decode"], &input);
    let lines = json_lines(&out);
    assert_eq!(lines.len(), 2);
    let error = &lines[0]["error"];
    assert_eq!(error["kind"], "input");
    assert_eq!(error["field"], "length");
    assert_eq!(error["value"], 10 << 20);
    assert_eq!(error["max"], ridx_cli::input::MAX_LINE_BYTES);
    assert!(error["message"].as_str().unwrap().contains("65536-byte limit"), "{error}");
    assert_eq!(lines[1]["message_type"], "basic_id");
    assert_eq!(code, 1);
}

/// The limit's reason holds: the longest valid JSON input — a 9-message pack
/// of the longest views, every text byte written as `\u00XX` — is far below it.
#[test]
fn the_longest_valid_input_is_far_below_the_line_limit() {
    let text = "\\u00ff".repeat(23);
    let self_id = format!(r#"{{"message_type":"self_id","protocol_version":2,"desc_type":"text","desc":"{text}"}}"#);
    let location = r#"{"message_type":"location","protocol_version":2,"status":"airborne","direction":359.99997,"speed_horizontal":254.24998,"speed_vertical":-61.999996,"latitude":-89.9999999,"longitude":-179.9999999,"altitude_baro":-999.99994,"altitude_geo":-999.99994,"height_type":"over_takeoff","height":-999.99994,"horiz_accuracy":"less_than_1_meter","vert_accuracy":"less_than_1_meter","baro_accuracy":"less_than_1_meter","speed_accuracy":"less_than_0.3_meters_per_second","ts_accuracy":1.5,"timestamp":3599.9}"#;
    let entries: Vec<String> =
        (0..9).map(|i| if i % 2 == 0 { location.to_string() } else { self_id.clone() }).collect();
    let pack = format!(r#"{{"message_type":"message_pack","protocol_version":2,"messages":[{}]}}"#, entries.join(","));
    assert!(pack.len() < 8 * 1024, "{}", pack.len());
    assert!(pack.len() * 8 < ridx_cli::input::MAX_LINE_BYTES);
}

#[test]
fn hex_takes_prefixes_and_separators_and_says_where_it_is_not_hex() {
    let spaced: String =
        BASIC_ID.as_bytes().chunks(2).map(|p| std::str::from_utf8(p).unwrap()).collect::<Vec<_>>().join(" ");
    let colons = spaced.replace(' ', ":");
    let dashes = spaced.replace(' ', "-");
    let prefixed = format!("0x{BASIC_ID}");
    let each_prefixed = spaced.split(' ').map(|b| format!("0x{b}")).collect::<Vec<_>>().join(" ");
    let (reference, _, _) = ridx(&["decode", BASIC_ID], b"");
    for input in [&spaced, &colons, &dashes, &prefixed, &each_prefixed, &BASIC_ID.to_uppercase()] {
        let (out, _, code) = ridx(&["decode", input], b"");
        assert_eq!((out.as_str(), code), (reference.as_str(), 0), "{input}");
    }
    // Spaced hex on standard input too (the line is not split into arguments).
    let (out, _, code) = ridx(&["decode"], format!("{spaced}\n").as_bytes());
    assert_eq!((out.as_str(), code), (reference.as_str(), 0));

    let (out, _, code) = ridx(&["decode", "0212 4d46 53g5"], b"");
    let error = &json_lines(&out)[0]["error"];
    assert_eq!(error["kind"], "hex");
    assert_eq!(error["message"], "column 13: 'g' is not a hex digit");
    assert_eq!(code, 1);
}

fn location_json(direction: &str) -> String {
    format!(
        r#"{{"message_type":"location","status":"airborne","direction":{direction},"speed_horizontal":1,"speed_vertical":0,"latitude":1,"longitude":2,"altitude_baro":null,"altitude_geo":null,"height_type":"over_takeoff","height":null,"horiz_accuracy":"3_meter","vert_accuracy":"unknown","baro_accuracy":"unknown","speed_accuracy":"unknown","ts_accuracy":"unknown","timestamp":null}}"#
    )
}

#[test]
fn json_type_errors_name_the_field() {
    let (out, _, code) = ridx(&["encode", &location_json("\"east\"")], b"");
    let error = &json_lines(&out)[0]["error"];
    assert_eq!(error["kind"], "json");
    assert_eq!(error["field"], "direction");
    assert_eq!(error["message"], "direction: invalid type: string \"east\", expected f32");
    assert_eq!(code, 1);

    // In a pack, the entry is named too.
    let pack =
        format!(r#"{{"message_type":"message_pack","messages":[{},{}]}}"#, location_json("1"), location_json("[]"));
    let (out, _, _) = ridx(&["encode", &pack], b"");
    let error = &json_lines(&out)[0]["error"];
    assert_eq!(error["message"], "messages[1].direction: invalid type: sequence, expected f32");
}

/// The extension's body is flattened into its view, where serde loses the
/// path; its fields are named all the same.
#[test]
fn json_type_errors_name_the_extension_body_field() {
    let extension = r#"{"message_type":"unmac_extension","carriage":"self_id","version":1,"candidate":2,"airframe_kind":"actual","airframe_size_m":"big","horizontal_error_m":1.9,"vertical_error_m":null,"interval_s":0.1,"location_timestamp":6123,"uas_id_check":4660,"reserved_flag":false,"reserved":[0,0,0,0,0,0,0,0]}"#;
    let (out, _, code) = ridx(&["encode", extension], b"");
    let error = &json_lines(&out)[0]["error"];
    assert_eq!(error["field"], "airframe_size_m", "{error}");
    assert_eq!(error["message"], "airframe_size_m: invalid type: string \"big\", expected f64");
    assert_eq!(code, 1);
    let (_, _, code) = ridx(&["encode", &extension.replace("\"big\"", "0.92")], b"");
    assert_eq!(code, 0);
}

#[test]
fn json_duplicate_keys_are_refused() {
    let doubled = location_json("90").replacen('{', r#"{"direction":400,"#, 1);
    let (out, _, code) = ridx(&["encode", &doubled], b"");
    let error = &json_lines(&out)[0]["error"];
    assert_eq!(error["kind"], "json");
    assert!(error["message"].as_str().unwrap().starts_with("duplicate key `direction`"), "{error}");
    assert_eq!(code, 1);
}

/// Error objects: keys in the documented order (`kind`, `field`, `value`,
/// `min`, `max`, `unknown`, `index`, `message`) and integral numbers written
/// as integers, at the top level and inside a pack alike.
#[test]
fn error_objects_keep_one_key_order_and_one_number_form() {
    const ORDER: [&str; 8] = ["kind", "field", "value", "min", "max", "unknown", "index", "message"];
    // A pack whose one slot is an Authentication page 0 with last page index 255.
    let pack_with_a_bad_slot = format!("f21901 2200{}", "ff".repeat(23));
    let (out, _, _) = ridx(&["decode", "0212", "f21a01", &pack_with_a_bad_slot], b"");
    let (enc, _, _) = ridx(&["encode", &location_json("400")], b"");
    let mut objects: Vec<String> = Vec::new();
    for line in out.lines().chain(enc.lines()) {
        // Every `"error":{...}` object in the line, as written.
        for (at, _) in line.match_indices("\"error\":{") {
            let start = at + "\"error\":".len();
            let end = start + line[start..].find('}').unwrap() + 1;
            objects.push(line[start..end].to_string());
        }
    }
    assert!(objects.len() >= 4, "{objects:?}");
    for object in &objects {
        let keys = serde_json::from_str::<serde_json::Map<String, Value>>(object).unwrap();
        assert!(keys.keys().all(|k| ORDER.contains(&k.as_str())), "unexpected keys in {object}");
        // Where each present key is written: in ORDER's order.
        let positions: Vec<usize> = ORDER.iter().filter_map(|k| object.find(&format!("\"{k}\":"))).collect();
        assert_eq!(positions.len(), keys.len(), "{object}");
        assert!(positions.windows(2).all(|w| w[0] < w[1]), "key order in {object}");
        assert!(!object.contains(".0,") && !object.contains(".0}"), "integral numbers as integers: {object}");
    }
    assert!(
        objects[0].starts_with(r#"{"kind":"decode","field":"length","value":2,"min":25,"max":25,"#),
        "{}",
        objects[0]
    );
    let location_error = objects.last().unwrap();
    assert!(location_error.contains(r#""value":400,"min":0,"max":360,"unknown":361"#), "{location_error}");
}

#[test]
fn a_closed_pipe_ends_quietly_with_status_0() {
    let mut child = Command::new(env!("CARGO_BIN_EXE_ridx"))
        .arg("decode")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdout = child.stdout.take().unwrap();
    let mut first = [0u8; 10];
    let mut stdin = child.stdin.take().unwrap();
    let writer = std::thread::spawn(move || {
        let line = format!("{BASIC_ID}\n");
        // Far more output than a pipe holds; stop when ridx is gone.
        for _ in 0..200_000 {
            if stdin.write_all(line.as_bytes()).is_err() {
                break;
            }
        }
    });
    stdout.read_exact(&mut first).unwrap();
    drop(stdout);
    let mut stderr = String::new();
    child.stderr.take().unwrap().read_to_string(&mut stderr).unwrap();
    let status = child.wait().unwrap();
    writer.join().unwrap();
    assert_eq!(status.code(), Some(0), "{stderr}");
    assert_eq!(stderr, "");
}

#[test]
fn dash_reads_standard_input() {
    let (out, _, code) = ridx(&["decode", "0212", "-", BASIC_ID], format!("{BASIC_ID}\n{BASIC_ID}\n").as_bytes());
    let lines = json_lines(&out);
    assert_eq!(lines.len(), 4);
    assert_eq!(lines[0]["error"]["field"], "length");
    for line in &lines[1..] {
        assert_eq!(line["message_type"], "basic_id");
    }
    assert_eq!(code, 1);
}
