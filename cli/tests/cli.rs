//! The `ridx` binary, end to end.

use std::io::Write;
use std::process::{Command, Stdio};

fn ridx(args: &[&str], stdin: &str) -> (String, bool) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_ridx"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("run ridx");
    // Feed stdin from another thread: a large input would otherwise fill the
    // child's stdout pipe while we are still writing.
    let mut pipe = child.stdin.take().unwrap();
    let input = stdin.to_string();
    let writer = std::thread::spawn(move || pipe.write_all(input.as_bytes()));
    let out = child.wait_with_output().unwrap();
    writer.join().unwrap().unwrap();
    (String::from_utf8(out.stdout).unwrap(), out.status.success())
}

/// Every round-trip vector's hex (messages and packs) goes through
/// `ridx decode | ridx encode` unchanged.
#[test]
fn decode_then_encode_gives_back_the_bytes() {
    let vectors =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/data/reference_dev.jsonl")).unwrap();
    let hexes: Vec<String> = vectors
        .lines()
        .filter_map(|l| serde_json::from_str::<serde_json::Value>(l).ok())
        .filter(|v| v["kind"] == "roundtrip")
        .map(|v| v["hex"].as_str().unwrap().to_string())
        .collect();
    let input = hexes.join("\n") + "\n";
    let (json, ok) = ridx(&["decode"], &input);
    assert!(ok);
    assert_eq!(json.lines().count(), hexes.len(), "one line per input");
    let (back, ok) = ridx(&["encode"], &json);
    assert!(ok, "{back}");
    let mut other_form = 0;
    for (line, hex) in back.lines().zip(&hexes) {
        // The one documented change (spec/README.md §3): a speed sent as
        // multiplier 1 / raw 0 is 63.75 m/s in JSON, and comes back as
        // multiplier 0 / raw 255.
        let expected = speed_63_75_in_its_other_form(hex);
        other_form += usize::from(expected != *hex);
        assert_eq!(line, expected);
    }
    assert!(other_form > 0, "the vectors hold speeds in (63.75, 64.125) m/s");
}

/// `hex` with every Location (alone or in a pack) whose speed is
/// multiplier 1 / raw 0 rewritten as multiplier 0 / raw 255.
fn speed_63_75_in_its_other_form(hex: &str) -> String {
    let mut bytes: Vec<u8> =
        (0..hex.len()).step_by(2).map(|i| u8::from_str_radix(&hex[i..i + 2], 16).unwrap()).collect();
    let starts: Vec<usize> = if bytes[0] >> 4 == 0xF { (3..bytes.len()).step_by(25).collect() } else { vec![0] };
    for start in starts {
        let m = &mut bytes[start..start + 25];
        if m[0] >> 4 == 0x1 && m[1] & 1 == 1 && m[3] == 0 {
            m[1] &= !1;
            m[3] = 255;
        }
    }
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

#[test]
fn failures_get_an_error_line_and_status_1() {
    let (out, ok) = ridx(&["decode", "0212", "zz", "f21a01"], "");
    assert!(!ok);
    let lines: Vec<serde_json::Value> = out.lines().map(|l| serde_json::from_str(l).unwrap()).collect();
    assert_eq!(lines.len(), 3);
    assert_eq!(lines[0]["error"]["field"], "length");
    assert_eq!(lines[1]["error"]["kind"], "hex");
    assert_eq!(lines[2]["error"]["field"], "single_message_size");

    let location = r#"{"message_type":"location","status":"airborne","direction":400,"speed_horizontal":1,"speed_vertical":0,"latitude":1,"longitude":2,"altitude_baro":null,"altitude_geo":null,"height_type":"over_takeoff","height":null,"horiz_accuracy":"3_meter","vert_accuracy":"unknown","baro_accuracy":"unknown","speed_accuracy":"unknown","ts_accuracy":"unknown","timestamp":null}"#;
    let good = location.replace("400", "90");
    let (out, ok) = ridx(&["encode"], &format!("{location}\n{good}\n"));
    assert!(!ok);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.len(), 2, "the rest go on");
    let error: serde_json::Value = serde_json::from_str(lines[0]).unwrap();
    assert_eq!(error["error"]["field"], "direction");
    assert_eq!(error["error"]["value"], 400.0);
    assert_eq!(error["error"]["max"], 360.0);
    assert_eq!(error["error"]["unknown"], 361.0);
    assert_eq!(lines[1].len(), 50, "the valid line encodes to 25 bytes of hex");
}

#[test]
fn extension_round_trips_through_json() {
    let json = r#"{"message_type":"unmac_extension","carriage":"self_id","version":1,"candidate":2,"airframe_kind":"actual","airframe_size_m":0.92,"horizontal_error_m":1.9,"vertical_error_m":null,"interval_s":0.1,"location_timestamp":6123,"uas_id_check":4660,"reserved_flag":false,"reserved":[0,0,0,0,0,0,0,0]}"#;
    let (hex, ok) = ridx(&["encode"], json);
    assert!(ok, "{hex}");
    assert!(hex.starts_with("32c9754e"), "Self-ID, desc type 201, \"uN\": {hex}");
    let (decoded, ok) = ridx(&["decode", hex.trim()], "");
    assert!(ok);
    let v: serde_json::Value = serde_json::from_str(&decoded).unwrap();
    assert_eq!(v["message_type"], "unmac_extension");
    assert_eq!(v["carriage"], "self_id");
    assert_eq!(v["airframe_size_m"], 0.92);
    assert_eq!(v["interval_s"], 0.1);
    let (again, _) = ridx(&["encode"], &decoded);
    assert_eq!(again, hex);
}

#[test]
fn demo_decodes_every_example() {
    let (out, ok) = ridx(&[], "");
    assert!(ok);
    let types: Vec<String> = out
        .lines()
        .map(|l| serde_json::from_str::<serde_json::Value>(l).unwrap()["message_type"].as_str().unwrap().to_string())
        .collect();
    assert_eq!(types, ["basic_id", "location", "authentication", "self_id", "system", "operator_id", "message_pack"]);
}

#[test]
fn sizes_json_names_transports_and_formats() {
    let (out, ok) = ridx(&["sizes", "--json", "--interval", "0.1"], "");
    assert!(ok);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let budgets = v["budgets"].as_array().unwrap();
    for t in ["ble_legacy", "ble_extended", "wifi_beacon", "wifi_nan"] {
        assert!(budgets.iter().any(|b| b["transport"] == t), "{t}");
    }
    for f in ["remote_id", "candidate_1", "candidate_2", "candidate_3"] {
        assert!(budgets.iter().any(|b| b["format"] == f), "{f}");
    }
    assert_eq!(v["technologies"].as_array().unwrap().len(), 6);
}

#[test]
fn unmac_prints_every_profile() {
    // The demo's pack (Basic ID, Location, System, Operator ID) as aircraft A,
    // and the same aircraft 0.0006° further north as B.
    let (demo, _) = ridx(&[], "");
    let pack_json = demo.lines().last().unwrap().to_string();
    let (a, ok) = ridx(&["encode"], &pack_json);
    assert!(ok);
    let (b, ok) = ridx(&["encode"], &pack_json.replace("50.8634286", "50.8640286"));
    assert!(ok);
    let (out, ok) = ridx(&["unmac", a.trim(), b.trim(), "--json"], "");
    assert!(ok, "{out}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let distance = v["distance_m"].as_f64().unwrap();
    assert!((distance - 66.8).abs() < 0.5, "0.0006° of latitude ≈ 66.8 m: {distance}");
    for p in ["mac", "remote_id", "remote_id_accuracy", "candidate_1", "candidate_2", "candidate_3"] {
        let r = &v["profiles"][p];
        let sum = r["airframe_m"].as_f64().unwrap()
            + r["localization_m"].as_f64().unwrap()
            + r["mobility_m"].as_f64().unwrap();
        assert!((r["radius_m"].as_f64().unwrap() - sum).abs() < 1e-9, "{p}");
        assert_eq!(r["violated"].as_bool().unwrap(), distance < r["radius_m"].as_f64().unwrap(), "{p}");
    }
    // No interval broadcast: Δt = 1 s, both at 12.5 m/s.
    assert_eq!(v["profiles"]["remote_id"]["mobility_m"], 25.0);
    let (out, _) = ridx(&["unmac", a.trim(), b.trim(), "--json", "--interval", "0.1"], "");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["profiles"]["remote_id"]["mobility_m"], 2.5);
}

/// `-` reads one aircraft from standard input, as the JSON lines `ridx
/// decode` prints or as hex lines, with the same result as the hex argument;
/// both `-`, text that is not hex and a valid aircraft padded past 1 MiB are
/// refused, the same padded to exactly 1 MiB is not.
#[test]
fn unmac_reads_one_aircraft_from_standard_input() {
    let (demo, _) = ridx(&[], "");
    let pack_json = demo.lines().last().unwrap().to_string();
    let (a, _) = ridx(&["encode"], &pack_json);
    let (b, _) = ridx(&["encode"], &pack_json.replace("50.8634286", "50.8640286"));
    let (a, b) = (a.trim(), b.trim());
    let (by_argument, ok) = ridx(&["unmac", a, b, "--json"], "");
    assert!(ok, "{by_argument}");
    let (json_on_stdin, ok) = ridx(&["unmac", "-", b, "--json"], &(pack_json.clone() + "\n"));
    assert!(ok, "{json_on_stdin}");
    assert_eq!(json_on_stdin, by_argument);
    let (hex_on_stdin, ok) = ridx(&["unmac", a, "-", "--json"], &format!("\n{b}\n"));
    assert!(ok, "{hex_on_stdin}");
    assert_eq!(hex_on_stdin, by_argument);
    // The demo's messages one per line (all but its last line, the pack): the same aircraft.
    let lines: Vec<&str> = demo.lines().collect();
    let (lines_on_stdin, ok) = ridx(&["unmac", "-", b, "--json"], &(lines[..lines.len() - 1].join("\n") + "\n"));
    assert!(ok, "{lines_on_stdin}");
    assert_eq!(lines_on_stdin, by_argument);

    assert!(!ridx(&["unmac", "-", "-"], &pack_json).1, "stdin holds one aircraft");
    assert!(!ridx(&["unmac", "-", b], "zz\n").1, "not hex");
    let limit = ridx_cli::STDIN_LIMIT_BYTES as usize;
    // Valid input either way: only the length decides.
    assert!(!ridx(&["unmac", "-", b], &(" ".repeat(limit - a.len()) + a + "\n")).1, "one byte over the limit");
    assert!(ridx(&["unmac", "-", b], &(" ".repeat(limit - a.len() - 1) + a + "\n")).1, "at the limit");
}

/// A lenient pack that declares more messages than it holds is reported as
/// truncated with what it held, and `encode` gives back only those bytes:
/// no zero slot is made up (issue 10).
#[test]
fn a_truncated_pack_is_reported_and_encode_invents_no_bytes() {
    let message = format!("42{}", "00".repeat(24)); // one whole System message
    let cut = format!("f21903{message}0212");
    let (json, ok) = ridx(&["decode"], &format!("{cut}\n"));
    assert!(ok, "{json}");
    let view: serde_json::Value = serde_json::from_str(json.trim()).unwrap();
    assert_eq!(view["truncated"], serde_json::json!({"declared": 3, "held": 1, "partial_bytes": 2}));
    assert_eq!(view["messages"].as_array().unwrap().len(), 1);
    let (back, ok) = ridx(&["encode"], &json);
    assert!(ok, "{back}");
    assert_eq!(back.trim(), format!("f21901{message}"));
}
