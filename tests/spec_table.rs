//! `spec/fields.csv` and `spec/pack_fields.csv` made executable.
//!
//! - every message's rows cover its 200 bits exactly once;
//! - every row equals the `FieldSpec` of the same name in the code's table
//!   (same order, byte, bit, width, reserved flag), and every `FieldSpec` has a row;
//! - walking ones: writing one field's bits (all of them, then each bit alone)
//!   into a valid base message changes that field, and only that field, of
//!   the decoded value, and re-encoding gives the same bytes;
//! - the `scale`, `offset` and `invalid` columns agree with the typed
//!   accessors and the JSON view;
//! - the table read as a model of the wire (`common::table`: each field
//!   straight from the bytes with `bitvec`, its physical value from `scale`
//!   and `offset`) gives what the codec decodes, on every reference vector
//!   and on random messages (`tests/oracle.rs` holds it to deku as well).

mod common;
// The spec tables read with csv and bitvec (only these two tests use them).
#[path = "common/table.rs"]
mod table;

use bitvec::prelude::*;
use common::{fields_of, raw};
use proptest::prelude::*;
use ridx::wire::FieldSpec;
use ridx::{DecodeError, Message, MessageType};
use table::{PACK_FIELDS_CSV, Row, by_flag, companion, parse, row_named, rows, rows_of};

const MESSAGES: [&str; 7] =
    ["basic_id", "location", "authentication_page_0", "authentication_page_n", "self_id", "system", "operator_id"];

fn code_table(message: &str) -> &'static [FieldSpec] {
    match message {
        "basic_id" => ridx::basic_id::field::FIELDS,
        "location" => ridx::location::field::FIELDS,
        "authentication_page_0" => ridx::auth::field::FIELDS_PAGE_0,
        "authentication_page_n" => ridx::auth::field::FIELDS_PAGE_N,
        "self_id" => ridx::self_id::field::FIELDS,
        "system" => ridx::system::field::FIELDS,
        "operator_id" => ridx::operator_id::field::FIELDS,
        other => panic!("no table for {other}"),
    }
}

fn type_code(message: &str) -> u8 {
    match message {
        "basic_id" => 0x0,
        "location" => 0x1,
        "authentication_page_0" | "authentication_page_n" => 0x2,
        "self_id" => 0x3,
        "system" => 0x4,
        "operator_id" => 0x5,
        other => panic!("no type for {other}"),
    }
}

/// Writes `value` (bit j → bit `start + j`) into the field, overwriting it.
fn write(b: &mut [u8; 25], row: &Row, value: impl Fn(usize) -> bool) {
    for (j, mut bit) in b.view_bits_mut::<Lsb0>()[row.bits()].iter_mut().enumerate() {
        *bit = value(j);
    }
}

fn write_int(b: &mut [u8; 25], row: &Row, value: u64) {
    write(b, row, |j| value >> j & 1 == 1);
}

/// The field's raw value read from the bytes by the table alone, formatted
/// as `fields_of` formats the typed value: the independent expectation.
fn expected(b: &[u8; 25], row: &Row) -> String {
    table::read(b, row).text()
}

/// A valid base message for `message`: zero bytes with the type nibble set,
/// except where zero bytes are not of that table:
/// - `authentication_page_0`: `last_page_index` 11, so that every `length`
///   (up to 255 ≤ 17 + 23·11 = 270) passes the page-0 check; 11 and not 15 so
///   that writing 15 into `last_page_index` changes it;
/// - `authentication_page_n`: `data_page` 3, a page other than 0 that differs
///   from each value the walks write into `data_page` (15, 1, 2, 4, 8).
fn base(message: &str) -> [u8; 25] {
    let mut b = [0u8; 25];
    b[0] = type_code(message) << 4;
    let rows = rows_of(message);
    match message {
        "authentication_page_0" => write_int(&mut b, row_named(&rows, "last_page_index"), 11),
        "authentication_page_n" => write_int(&mut b, row_named(&rows, "data_page"), 3),
        _ => {}
    }
    b
}

/// Fields whose value selects the layout, so writing them changes which
/// table applies: they are checked in `layout_selectors` instead.
fn selects_layout(message: &str, field: &str) -> bool {
    field == "message_type" || (message == "authentication_page_0" && field == "data_page")
}

/// The error a field's value may cause: only `last_page_index` ≥ 16 on page 0
/// (the reference's `LastPageIndex < ODID_AUTH_MAX_PAGES`). With the base's
/// `length` 0 the length check never fails.
fn refusal(message: &str, field: &str, b: &[u8; 25]) -> Option<DecodeError> {
    (message == "authentication_page_0" && field == "last_page_index" && b[2] >= 16)
        .then_some(DecodeError::OutOfRange { field: "last_page_index", value: b[2] as u32, max: 15 })
}

fn decode(b: &[u8; 25]) -> Result<Message, DecodeError> {
    Message::decode(b)
}

/// One walk: `bytes` is the base with one field written. Only that field may
/// differ in the decoded value, it must hold what the table says, and
/// re-encoding must give the bytes back.
fn check_walk(message: &str, row: &Row, base_fields: &[(&str, String)], bytes: &[u8; 25], what: &str) {
    let context = format!("{message}.{} {what}: {}", row.field, ridx::json::hex(bytes));
    if let Some(error) = refusal(message, &row.field, bytes) {
        assert_eq!(decode(bytes), Err(error), "{context}");
        return;
    }
    let m = decode(bytes).unwrap_or_else(|e| panic!("{context}: {e}"));
    let (table, fields) = fields_of(&m);
    assert_eq!(table, message, "{context}");
    assert_eq!(fields.len(), base_fields.len(), "{context}");
    for ((name, value), (base_name, base_value)) in fields.iter().zip(base_fields) {
        assert_eq!(name, base_name, "{context}");
        if *name == row.field {
            assert_eq!(*value, expected(bytes, row), "{context}: the field holds the written bits");
            assert_ne!(value, base_value, "{context}: the field changed");
        } else {
            assert_eq!(value, base_value, "{context}: field {name} must not change");
        }
    }
    assert_eq!(m.encode(), *bytes, "{context}: re-encoding");
}

#[test]
fn header_and_messages() {
    let rows = rows();
    for row in &rows {
        assert!(MESSAGES.contains(&row.message.as_str()), "unknown message {:?}", row.message);
    }
    for message in MESSAGES {
        assert!(rows.iter().any(|r| r.message == message), "no rows for {message}");
    }
}

#[test]
fn rows_cover_all_200_bits_exactly_once() {
    for message in MESSAGES {
        let mut count = [0u8; 200];
        for row in rows_of(message) {
            assert!(row.width > 0, "{message}.{}: empty", row.field);
            assert!(row.start() + row.width as usize <= 200, "{message}.{}: past byte 24", row.field);
            for i in row.bits() {
                count[i] += 1;
            }
        }
        for (i, c) in count.iter().enumerate() {
            assert_eq!(*c, 1, "{message}: byte {} bit {} is covered {c} times", i / 8, i % 8);
        }
    }
}

#[test]
fn repr_agrees_with_width_and_alignment() {
    for row in rows() {
        let context = format!("{}.{}", row.message, row.field);
        let width = match row.repr.as_str() {
            "flag" => 1,
            "bytes" => {
                assert!(row.bit == 0 && row.width.is_multiple_of(8) && row.width > 8, "{context}");
                row.width
            }
            r => {
                let digits = r.trim_start_matches(['u', 'i']).trim_end_matches("le");
                let width: u16 = digits.parse().unwrap_or_else(|_| panic!("{context}: repr {r}"));
                // Multi-byte integers are little-endian and say so; single bytes do not.
                assert_eq!(r.ends_with("le"), width > 8, "{context}: repr {r}");
                width
            }
        };
        assert_eq!(width, row.width, "{context}: repr {} vs width", row.repr);
        // A field is either inside one byte or whole bytes.
        assert!(row.bit as u16 + row.width <= 8 || (row.bit == 0 && row.width.is_multiple_of(8)), "{context}");
        // Physical columns come together.
        assert_eq!(row.scale.is_empty(), row.unit.is_empty(), "{context}: scale and unit");
        assert_eq!(row.scale.is_empty(), row.offset.is_empty(), "{context}: scale and offset");
        assert!(!(row.reserved && (row.invalid.is_some() || !row.scale.is_empty())), "{context}");
    }
}

#[test]
fn rows_equal_the_code_tables() {
    for message in MESSAGES {
        let rows = rows_of(message);
        let table = code_table(message);
        let names: Vec<&str> = rows.iter().map(|r| r.field.as_str()).collect();
        let code_names: Vec<&str> = table.iter().map(|f| f.name).collect();
        assert_eq!(names, code_names, "{message}: the same fields in the same order");
        for (row, spec) in rows.iter().zip(table) {
            let from_row =
                FieldSpec { name: spec.name, byte: row.byte, bit: row.bit, width: row.width, reserved: row.reserved };
            assert_eq!(from_row, *spec, "{message}.{}", row.field);
        }
    }
}

#[test]
fn decoded_fields_are_named_as_in_the_table() {
    for message in MESSAGES {
        let m = decode(&base(message)).unwrap();
        let (table, fields) = fields_of(&m);
        assert_eq!(table, message);
        let names: Vec<&str> = fields.iter().map(|(n, _)| *n).collect();
        let rows: Vec<String> = rows_of(message).into_iter().map(|r| r.field).collect();
        assert_eq!(names, rows, "{message}");
    }
}

#[test]
fn walking_ones() {
    let mut walks = 0;
    for message in MESSAGES {
        let base_bytes = base(message);
        let base_message = decode(&base_bytes).unwrap_or_else(|e| panic!("{message}: base: {e}"));
        assert_eq!(base_message.encode(), base_bytes);
        let (_, base_fields) = fields_of(&base_message);
        for row in rows_of(message) {
            if selects_layout(message, &row.field) {
                continue;
            }
            // All ones.
            let mut bytes = base_bytes;
            write(&mut bytes, &row, |_| true);
            if refusal(message, &row.field, &bytes).is_some() {
                // last_page_index = 255 is refused (checked here); the largest
                // decodable value, 15, is walked instead.
                assert_eq!(decode(&bytes).map(|_| ()), Err(refusal(message, &row.field, &bytes).unwrap()));
                write_int(&mut bytes, &row, 15);
            }
            check_walk(message, &row, &base_fields, &bytes, "all ones");
            walks += 1;
            // Each bit alone (bits 4–7 of last_page_index are refused, and checked so).
            for j in 0..row.width as usize {
                let mut bytes = base_bytes;
                write(&mut bytes, &row, |k| k == j);
                check_walk(message, &row, &base_fields, &bytes, &format!("bit {j}"));
                walks += 1;
            }
        }
    }
    // 7 tables, 1400 bits: one walk per bit plus one per field (minus the selectors).
    assert!(walks > 1400, "{walks}");
}

#[test]
fn layout_selectors() {
    // The type nibble chooses the decoder: every value is either a table's
    // message, a reserved message kept whole, or (0xF) a pack, which
    // Message::decode refuses.
    for nibble in 0u8..16 {
        let mut b = [0u8; 25];
        b[0] = nibble << 4;
        b[1..].iter_mut().enumerate().for_each(|(i, x)| *x = 0x10 + i as u8);
        b[1] &= 0xF0; // authentication: page 0
        b[2] = 1; // last_page_index 1, length 0x13 = 19 ≤ 40
        match decode(&b) {
            Ok(m) => {
                assert_eq!(m.message_type().code(), nibble);
                assert_eq!(matches!(m.message_type(), MessageType::Reserved(_)), (6..=14).contains(&nibble));
                assert_eq!(m.encode(), b);
            }
            Err(e) => assert_eq!((nibble, e), (0xF, DecodeError::UnknownType { message_type: 0xF })),
        }
    }
    // The page nibble chooses the authentication layout.
    let rows0 = rows_of("authentication_page_0");
    for page in 0u8..16 {
        let mut b = base("authentication_page_0");
        write_int(&mut b, row_named(&rows0, "data_page"), page as u64);
        let m = decode(&b).unwrap();
        let (table, fields) = fields_of(&m);
        assert_eq!(table, if page == 0 { "authentication_page_0" } else { "authentication_page_n" });
        assert_eq!(fields[2], ("data_page", raw(page)));
        assert_eq!(m.encode(), b);
    }
}

/// The physical value of a field as the typed accessors give it (the
/// sentinel included where the reference includes it), or `None` where ridx
/// has no value (a sentinel, an unassigned class).
fn physical(field: &str, m: &Message) -> Option<f64> {
    Some(match (m, field) {
        (Message::Location(l), "direction") => l.direction().wire_degrees() as f64,
        (Message::Location(l), "speed_horizontal") => l.speed_horizontal().wire_metres_per_second() as f64,
        (Message::Location(l), "speed_vertical") => l.speed_vertical().wire_metres_per_second() as f64,
        (Message::Location(l), "latitude") => l.latitude().degrees(),
        (Message::Location(l), "longitude") => l.longitude().degrees(),
        (Message::Location(l), "altitude_baro") => l.altitude_baro().wire_metres() as f64,
        (Message::Location(l), "altitude_geo") => l.altitude_geo().wire_metres() as f64,
        (Message::Location(l), "height") => l.height().wire_metres() as f64,
        (Message::Location(l), "timestamp") => l.timestamp().seconds()? as f64,
        (Message::Location(l), "ts_accuracy") => l.ts_accuracy().bound_seconds()? as f64,
        (Message::Authentication(a), "length") => a.page().header()?.length as f64,
        (Message::Authentication(a), "timestamp") => a.page().header()?.timestamp.0 as f64,
        (Message::System(s), "operator_latitude") => s.operator_latitude().degrees(),
        (Message::System(s), "operator_longitude") => s.operator_longitude().degrees(),
        (Message::System(s), "area_radius") => s.area_radius().metres() as f64,
        (Message::System(s), "area_ceiling") => s.area_ceiling().wire_metres() as f64,
        (Message::System(s), "area_floor") => s.area_floor().wire_metres() as f64,
        (Message::System(s), "operator_altitude_geo") => s.operator_altitude_geo().wire_metres() as f64,
        (Message::System(s), "timestamp") => s.timestamp().0 as f64,
        _ => panic!("no physical accessor for {field} in {m:?}"),
    })
}

#[test]
fn scale_and_offset() {
    let mut checked = 0;
    for row in rows().into_iter().filter(|r| !r.scale.is_empty()) {
        let rows = rows_of(&row.message);
        let ones = (1u64 << row.width) - 1;
        let signed = row.repr.starts_with('i');
        for flag in [false, true] {
            let companion = companion(&row.message, &row.field);
            if flag && companion.is_none() {
                continue;
            }
            for value in [0, 1, 2, 100 & ones, 0x5A5A_5A5A & ones, 1 << (row.width - 1), ones - 1, ones] {
                let mut b = base(&row.message);
                write_int(&mut b, &row, value);
                if let Some(c) = companion {
                    write_int(&mut b, row_named(&rows, c), flag as u64);
                }
                let m = decode(&b).unwrap();
                let Some(actual) = physical(&row.field, &m) else {
                    assert_eq!(
                        Some(value),
                        row.invalid,
                        "{}.{}: only the sentinel has no value",
                        row.message,
                        row.field
                    );
                    continue;
                };
                let raw_value =
                    if signed { (value << (64 - row.width)) as i64 >> (64 - row.width) } else { value as i64 };
                let expected = raw_value as f64 * by_flag(&row.scale, flag) + by_flag(&row.offset, flag);
                let tolerance = if row.unit == "deg" && row.scale == "1e-7" { 1e-12 } else { 1e-6 };
                assert!(
                    (actual - expected).abs() <= tolerance * expected.abs().max(1.0),
                    "{}.{} raw {value} flag {flag}: {actual} vs {expected}",
                    row.message,
                    row.field
                );
                checked += 1;
            }
        }
    }
    assert!(checked > 100, "{checked}");
}

/// True when the typed value calls the field unknown.
fn is_unknown(field: &str, m: &Message) -> bool {
    match (m, field) {
        (Message::Location(l), "direction") => l.direction().degrees().is_none(),
        (Message::Location(l), "speed_horizontal") => l.speed_horizontal().metres_per_second().is_none(),
        (Message::Location(l), "speed_vertical") => l.speed_vertical().metres_per_second().is_none(),
        (Message::Location(l), "altitude_baro") => l.altitude_baro().metres().is_none(),
        (Message::Location(l), "altitude_geo") => l.altitude_geo().metres().is_none(),
        (Message::Location(l), "height") => l.height().metres().is_none(),
        (Message::Location(l), "timestamp") => l.timestamp().seconds().is_none(),
        (Message::Location(l), "horiz_accuracy") => l.horiz_accuracy().name() == Some("unknown"),
        (Message::Location(l), "vert_accuracy") => l.vert_accuracy().name() == Some("unknown"),
        (Message::Location(l), "baro_accuracy") => l.baro_accuracy().name() == Some("unknown"),
        (Message::Location(l), "speed_accuracy") => l.speed_accuracy().name() == Some("unknown"),
        (Message::Location(l), "ts_accuracy") => l.ts_accuracy().name() == Some("unknown"),
        (Message::System(s), "area_ceiling") => s.area_ceiling().metres().is_none(),
        (Message::System(s), "area_floor") => s.area_floor().metres().is_none(),
        (Message::System(s), "operator_altitude_geo") => s.operator_altitude_geo().metres().is_none(),
        _ => panic!("no unknown accessor for {field} in {m:?}"),
    }
}

fn json_of(m: &Message) -> serde_json::Value {
    serde_json::to_value(ridx::json::MessageJson::from(m)).unwrap()
}

#[test]
fn invalid_sentinels_are_typed_unknown() {
    let mut checked = 0;
    for row in rows() {
        let Some(invalid) = row.invalid else { continue };
        let rows = rows_of(&row.message);
        let context = format!("{}.{} = {invalid}", row.message, row.field);
        let make = |value: u64, flag: bool| {
            let mut b = base(&row.message);
            write_int(&mut b, &row, value);
            if let Some(c) = companion(&row.message, &row.field) {
                write_int(&mut b, row_named(&rows, c), flag as u64);
            }
            decode(&b).unwrap()
        };
        let json_unknown = |m: &Message| {
            let v = &json_of(m)[row.field.as_str()];
            v.is_null() || v == "unknown"
        };
        // The sentinel (with its companion flag set): unknown, null or "unknown" in JSON.
        let m = make(invalid, true);
        assert!(is_unknown(&row.field, &m), "{context}");
        assert!(json_unknown(&m), "{context}: JSON {}", json_of(&m));
        // Its neighbour is a value.
        let m = make(invalid ^ 1, true);
        assert!(!is_unknown(&row.field, &m), "{context} ^ 1");
        assert!(!json_unknown(&m), "{context} ^ 1: JSON {}", json_of(&m));
        // Without its companion flag the raw value is an ordinary value (181°, 63.75 m/s).
        if companion(&row.message, &row.field).is_some() {
            assert!(!is_unknown(&row.field, &make(invalid, false)), "{context} without its flag");
        }
        checked += 1;
    }
    assert_eq!(checked, 15);
}

#[test]
fn unknown_constants_match_the_table() {
    let location = rows_of("location");
    let invalid = |name: &str| row_named(&location, name).invalid.unwrap();
    assert_eq!(ridx::Direction::UNKNOWN, ridx::Direction::from_raw(invalid("direction") as u8, true));
    assert_eq!(ridx::Direction::UNKNOWN.wire_degrees(), 361.0);
    assert_eq!(
        ridx::HorizontalSpeed::UNKNOWN,
        ridx::HorizontalSpeed::from_raw(invalid("speed_horizontal") as u8, true)
    );
    assert_eq!(ridx::HorizontalSpeed::UNKNOWN.wire_metres_per_second(), 255.0);
    assert_eq!(ridx::VerticalSpeed::UNKNOWN.raw() as u64, invalid("speed_vertical"));
    assert_eq!(ridx::VerticalSpeed::UNKNOWN.wire_metres_per_second(), 63.0);
    assert_eq!(ridx::Altitude::UNKNOWN.raw() as u64, invalid("altitude_geo"));
    assert_eq!(ridx::Altitude::UNKNOWN.wire_metres(), -1000.0);
    assert_eq!(ridx::TenthsAfterHour::UNKNOWN.raw() as u64, invalid("timestamp"));
}

#[test]
fn pack_header_table() {
    let rows = parse(PACK_FIELDS_CSV);
    assert!(rows.iter().all(|r| r.message == "message_pack"));
    let mut count = [0u8; 24];
    for row in &rows {
        row.bits().for_each(|i| count[i] += 1);
    }
    assert_eq!(count, [1; 24], "the header rows cover bytes 0–2 exactly once");
    let spec = |name| {
        let r = row_named(&rows, name);
        (r.byte, r.bit, r.width)
    };
    let nibble = |f: FieldSpec| (f.byte, f.bit, f.width);
    assert_eq!(spec("message_type"), nibble(ridx::wire::MESSAGE_TYPE));
    assert_eq!(spec("protocol_version"), nibble(ridx::wire::PROTOCOL_VERSION));
    assert_eq!(spec("single_message_size"), (ridx::pack::field::SINGLE_MESSAGE_SIZE, 0, 8));
    assert_eq!(spec("msg_pack_size"), (ridx::pack::field::MSG_PACK_SIZE, 0, 8));
    assert_eq!(ridx::pack::field::HEADER, 0);
    assert_eq!(ridx::pack::field::MESSAGES, 3, "the messages follow the header");
}

/// The table's reading of `bytes` against the codec's: the same table, the
/// same raw value in every field, and every physical value the table defines
/// (raw · scale + offset) equal to the typed accessor's, or the row's sentinel
/// where the accessor has no value. `Err` says where they differ.
fn table_agrees_with_codec(bytes: &[u8; 25]) -> Result<usize, String> {
    let context = ridx::json::hex(bytes);
    let m = match decode(bytes) {
        Ok(m) => m,
        // The only refusal of a standard message: page 0's limits (checked by
        // the walks and by tests/oracle.rs against deku).
        Err(DecodeError::OutOfRange { field: "last_page_index" | "length", .. }) => return Ok(0),
        Err(e) => return Err(format!("{context}: {e}")),
    };
    let Some(read) = table::fields(bytes) else {
        return match m {
            Message::Reserved(_) => Ok(0),
            other => Err(format!("{context}: the table has no row for {other:?}")),
        };
    };
    if matches!(m, Message::Extension(_)) {
        return Ok(0); // spec/extension_fields.csv, tests/extension_spec.rs
    }
    let decoded = table::owned(fields_of(&m));
    if read != decoded {
        return Err(format!("{context}: table {read:?}\n codec {decoded:?}"));
    }
    let mut checked = 0;
    for row in rows_of(read.0).iter().filter(|r| !r.scale.is_empty()) {
        match physical(&row.field, &m) {
            Some(actual) => {
                let expected = table::physical(bytes, row);
                let tolerance = if row.unit == "deg" && row.scale == "1e-7" { 1e-12 } else { 1e-6 };
                if (actual - expected).abs() > tolerance * expected.abs().max(1.0) {
                    return Err(format!("{context}: {}: codec {actual}, table {expected}", row.field));
                }
            }
            None => {
                let raw = table::read(bytes, row).integer() as u64;
                if Some(raw) != row.invalid {
                    return Err(format!("{context}: {}: no value, but raw {raw} is not the sentinel", row.field));
                }
            }
        }
        checked += 1;
    }
    Ok(checked)
}

#[test]
fn the_table_reads_every_reference_vector_as_the_codec_does() {
    let vectors = table::reference_messages();
    assert_eq!(vectors.len(), 1080, "180 vectors of each of the six types");
    let mut physical_values = 0;
    for bytes in &vectors {
        physical_values += table_agrees_with_codec(bytes).unwrap_or_else(|e| panic!("{e}"));
    }
    assert!(physical_values > 2000, "{physical_values}");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn the_table_reads_random_messages_as_the_codec_does(
        mut bytes in proptest::array::uniform25(any::<u8>()),
        message_type in 0u8..6,
    ) {
        bytes[0] = (message_type << 4) | (bytes[0] & 0x0F);
        if let Err(e) = table_agrees_with_codec(&bytes) {
            prop_assert!(false, "{}", e);
        }
    }
}
