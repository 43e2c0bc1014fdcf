//! `spec/extension_fields.csv` is executable: its rows tile all 200 bits of
//! each carriage exactly once, agree with the offsets in
//! `ridx::extension::field`, and "walking ones" through a body field
//! changes that field only.

use ridx::extension::{self, BODY_LEN, ExtensionBody, ExtensionError, field};
use std::collections::BTreeMap;

const CSV: &str = include_str!("../spec/extension_fields.csv");
const COLUMNS: [&str; 11] =
    ["message", "field", "byte", "bit", "width", "repr", "scale", "offset", "unit", "invalid", "reserved"];

#[derive(Debug)]
struct Row {
    message: String,
    field: String,
    byte: usize,
    bit: usize,
    width: usize,
    repr: String,
    reserved: bool,
}

/// A row as the `csv` crate reads it (cells trimmed; the columns this test
/// does not use are left out).
#[derive(serde::Deserialize)]
struct Record {
    message: String,
    field: String,
    byte: usize,
    bit: usize,
    width: usize,
    repr: String,
    reserved: String,
}

fn rows() -> Vec<Row> {
    let mut reader = csv::ReaderBuilder::new().trim(csv::Trim::All).from_reader(CSV.as_bytes());
    let header: Vec<String> = reader.headers().expect("header").iter().map(String::from).collect();
    assert_eq!(header, COLUMNS);
    reader
        .deserialize()
        .enumerate()
        .map(|(i, record)| {
            let r: Record = record.unwrap_or_else(|e| panic!("line {}: {e}", i + 2));
            Row {
                message: r.message,
                field: r.field,
                byte: r.byte,
                bit: r.bit,
                width: r.width,
                repr: r.repr,
                reserved: match r.reserved.as_str() {
                    "yes" => true,
                    "no" => false,
                    other => panic!("line {}: reserved must be yes/no, got {other:?}", i + 2),
                },
            }
        })
        .collect()
}

fn by_message() -> BTreeMap<String, Vec<Row>> {
    let mut m: BTreeMap<String, Vec<Row>> = BTreeMap::new();
    for r in rows() {
        m.entry(r.message.clone()).or_default().push(r);
    }
    m
}

#[test]
fn both_carriages_are_described() {
    let m = by_message();
    assert_eq!(m.keys().map(String::as_str).collect::<Vec<_>>(), ["unmac_native", "unmac_self_id"]);
}

#[test]
fn rows_cover_all_200_bits_exactly_once() {
    for (message, rows) in by_message() {
        let mut owner: [Option<&str>; 200] = [None; 200];
        for r in &rows {
            assert!(r.bit < 8, "{message}.{}: bit {} is not within a byte", r.field, r.bit);
            let first = r.byte * 8 + r.bit;
            assert!(first + r.width <= 200, "{message}.{} runs past byte 24", r.field);
            for (b, slot) in owner.iter_mut().enumerate().skip(first).take(r.width) {
                if let Some(prev) = slot {
                    panic!("{message}: bit {b} is in both {prev} and {}", r.field);
                }
                *slot = Some(&r.field);
            }
        }
        let missing: Vec<usize> = (0..200).filter(|&b| owner[b].is_none()).collect();
        assert!(missing.is_empty(), "{message}: bits not described: {missing:?}");
    }
}

/// (first byte, first bit, width in bits) of each field per the code.
fn code_layout(name: &str) -> (usize, usize, usize) {
    let bytes = |r: std::ops::Range<usize>| (r.start, 0, 8 * r.len());
    let bits = |shift: u8, width: u8| (field::VERSION_CANDIDATE, shift as usize, width as usize);
    match name {
        "protocol_version" => (field::HEADER, 0, 4),
        "message_type" => (field::HEADER, 4, 4),
        "desc_type" => (field::DESC_TYPE, 0, 8),
        "magic" => bytes(field::MAGIC),
        "format_version" => bits(field::VERSION_SHIFT, field::VERSION_BITS),
        "candidate" => bits(field::CANDIDATE_SHIFT, field::CANDIDATE_BITS),
        "airframe_kind" => bits(field::AIRFRAME_KIND_SHIFT, 1),
        "reserved_flag" => bits(field::RESERVED_FLAG_SHIFT, 1),
        "airframe_size" => bytes(field::AIRFRAME_SIZE),
        "horizontal_error" => bytes(field::HORIZONTAL_ERROR),
        "vertical_error" => bytes(field::VERTICAL_ERROR),
        "interval" => bytes(field::INTERVAL),
        "location_timestamp" => bytes(field::LOCATION_TIMESTAMP),
        "uas_id_check" => bytes(field::UAS_ID_CHECK),
        "reserved" => bytes(field::RESERVED),
        other => panic!("the CSV names a field the code does not have: {other}"),
    }
}

#[test]
fn rows_match_the_code_constants() {
    for r in rows() {
        assert_eq!((r.byte, r.bit, r.width), code_layout(&r.field), "{}.{}", r.message, r.field);
        let reserved = matches!(r.field.as_str(), "reserved" | "reserved_flag");
        assert_eq!(r.reserved, reserved, "{}.{} reserved column", r.message, r.field);
    }
    assert_eq!(field::BODY, 4..4 + BODY_LEN);
}

#[test]
fn constant_rows_match_the_code() {
    for r in rows() {
        match r.field.as_str() {
            "message_type" if r.message == "unmac_self_id" => {
                assert!(r.repr.starts_with(&format!("const 0x{:X}", extension::SELF_ID_MESSAGE_TYPE)))
            }
            "message_type" => assert!(r.repr.starts_with(&format!("const 0x{:X}", extension::NATIVE_MESSAGE_TYPE))),
            "desc_type" => assert!(r.repr.starts_with(&format!("const 0x{:X}", extension::MARKER[0]))),
            "magic" => {
                assert!(r.repr.starts_with(&format!("const 0x{:X} 0x{:X}", extension::MARKER[1], extension::MARKER[2])))
            }
            _ => {}
        }
    }
    assert_eq!(extension::SELF_ID_DESC_TYPE, 0xC9);
    assert_eq!(extension::MARKER, [0xC9, b'u', b'N']);
}

/// Every field of a decoded body as a raw number, keyed by its CSV name.
fn project(b: &ExtensionBody) -> BTreeMap<&'static str, u64> {
    let u = |o: Option<u16>| u64::from(o.unwrap_or(0xFFFF));
    BTreeMap::from([
        ("format_version", u64::from(extension::FORMAT_VERSION)),
        ("candidate", u64::from(b.candidate.code())),
        ("airframe_kind", b.airframe_kind() as u64),
        ("reserved_flag", u64::from(b.reserved_flag)),
        ("airframe_size", u(b.airframe_size.map(|v| v.cm()))),
        ("horizontal_error", u(b.horizontal_error.map(|v| v.mm()))),
        ("vertical_error", u(b.vertical_error.map(|v| v.mm()))),
        ("interval", u(b.interval.map(|v| v.units()))),
        ("location_timestamp", u64::from(b.location_timestamp)),
        ("uas_id_check", u64::from(b.uas_id_check)),
        ("reserved", u64::from_le_bytes(b.reserved)),
    ])
}

/// A body with every numeric field 0 (interval 1, its smallest code).
fn base(candidate_code: u8) -> [u8; BODY_LEN] {
    let c = extension::Candidate::from_code(candidate_code).unwrap();
    let mut b = [0u8; BODY_LEN];
    b[field::VERSION_CANDIDATE - 4] = extension::FORMAT_VERSION | (c.code() << 4) | ((c.airframe_kind() as u8) << 6);
    b[field::INTERVAL.start - 4] = 1;
    b
}

/// XOR `mask` bits of the row's field, starting at its first bit.
fn flip(bytes: &mut [u8; BODY_LEN], r: &Row, bit_in_field: usize) {
    let b = r.byte * 8 + r.bit + bit_in_field - 8 * field::BODY.start;
    bytes[b / 8] ^= 1 << (b % 8);
}

fn check_mutation(r: &Row, before: &ExtensionBody, mutated: &[u8; BODY_LEN]) {
    match ExtensionBody::decode(mutated) {
        Ok(after) => {
            let (p0, p1) = (project(before), project(&after));
            for (name, v0) in &p0 {
                if *name == r.field {
                    assert_ne!(p1[name], *v0, "{}: change not seen", r.field);
                } else {
                    assert_eq!(p1[name], *v0, "{}: walking it changed {name}", r.field);
                }
            }
            assert_eq!(&after.encode(), mutated, "{}: re-encode differs", r.field);
        }
        Err(e) => {
            // Only fields with invalid codes may fail, and the error names them.
            let named =
                e.field() == r.field || (matches!(e, ExtensionError::Inconsistent { .. }) && r.field == "candidate");
            assert!(named, "{}: error {e:?} names another field", r.field);
        }
    }
}

#[test]
fn walking_ones() {
    let body_rows: Vec<Row> =
        rows().into_iter().filter(|r| r.message == "unmac_self_id" && r.byte >= field::BODY.start).collect();
    assert_eq!(body_rows.len(), 11);
    for candidate in 1..=3 {
        let base_bytes = base(candidate);
        let before = ExtensionBody::decode(&base_bytes).expect("base decodes");
        assert_eq!(before.encode(), base_bytes);
        for r in &body_rows {
            // One bit at a time...
            for k in 0..r.width {
                let mut m = base_bytes;
                flip(&mut m, r, k);
                check_mutation(r, &before, &m);
            }
            // ...and all of the field's bits at once.
            let mut m = base_bytes;
            for k in 0..r.width {
                flip(&mut m, r, k);
            }
            check_mutation(r, &before, &m);
        }
    }
}

#[test]
fn errors_only_where_the_table_says_invalid() {
    // Fields whose `invalid` column is empty or only "unknown" never fail.
    let never_fail = [
        "airframe_size",
        "horizontal_error",
        "vertical_error",
        "location_timestamp",
        "uas_id_check",
        "reserved",
        "reserved_flag",
    ];
    for r in rows().iter().filter(|r| never_fail.contains(&r.field.as_str())) {
        let mut m = base(2);
        for k in 0..r.width {
            flip(&mut m, r, k);
        }
        assert!(ExtensionBody::decode(&m).is_ok(), "{}", r.field);
    }
}
