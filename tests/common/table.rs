//! The spec tables as data, and a message read from them alone.
//!
//! `spec/fields.csv` and `spec/pack_fields.csv` are parsed with the `csv`
//! crate into [`Row`]s, and [`read`] reads a field straight from the bytes
//! with `bitvec`: the row's bit range `[8·byte + bit, 8·byte + bit + width)`
//! of the message seen as a `BitSlice<u8, Lsb0>` (byte 0 first, bit 0 least
//! significant, as `spec/README.md` §2 numbers them), loaded in the byte
//! order the row's `repr` states and sign-extended where it says `i…`. That
//! is a third model of the wire beside the codec and the deku oracle
//! (`tests/oracle.rs`): nothing here knows a message but through the table,
//! so a wrong row makes the models disagree.

#![allow(dead_code)] // tests/spec_table.rs and tests/oracle.rs each use a part

use bitvec::prelude::*;

use crate::common::raw;

pub const FIELDS_CSV: &str = include_str!("../../spec/fields.csv");
pub const PACK_FIELDS_CSV: &str = include_str!("../../spec/pack_fields.csv");
pub const HEADER: [&str; 11] =
    ["message", "field", "byte", "bit", "width", "repr", "scale", "offset", "unit", "invalid", "reserved"];

/// One row of `spec/fields.csv` or `spec/pack_fields.csv`.
#[derive(Debug, Clone, PartialEq, serde::Deserialize)]
pub struct Row {
    pub message: String,
    pub field: String,
    pub byte: usize,
    pub bit: u8,
    pub width: u16,
    pub repr: String,
    pub scale: String,
    pub offset: String,
    pub unit: String,
    /// Empty in the table: no sentinel.
    pub invalid: Option<u64>,
    pub reserved: bool,
}

impl Row {
    /// First bit of the field in the message, counting bit 0 of byte 0 as 0
    /// (LSB-first in each byte, bytes in wire order: a little-endian integer's
    /// bit j is then bit `start + j`).
    pub fn start(&self) -> usize {
        self.byte * 8 + self.bit as usize
    }

    pub fn bits(&self) -> std::ops::Range<usize> {
        self.start()..self.start() + self.width as usize
    }
}

/// The rows of a table, header checked, cells trimmed; a cell that does not
/// parse panics with its line.
pub fn parse(text: &str) -> Vec<Row> {
    let mut reader = csv::ReaderBuilder::new().trim(csv::Trim::All).from_reader(text.as_bytes());
    let header: Vec<String> = reader.headers().expect("header row").iter().map(String::from).collect();
    assert_eq!(header, HEADER, "header row");
    reader.deserialize().enumerate().map(|(i, row)| row.unwrap_or_else(|e| panic!("line {}: {e}", i + 2))).collect()
}

/// `spec/fields.csv`, parsed once.
fn all() -> &'static [Row] {
    static ROWS: std::sync::OnceLock<Vec<Row>> = std::sync::OnceLock::new();
    ROWS.get_or_init(|| parse(FIELDS_CSV))
}

pub fn rows() -> Vec<Row> {
    all().to_vec()
}

pub fn rows_of(message: &str) -> Vec<Row> {
    all().iter().filter(|r| r.message == message).cloned().collect()
}

fn rows_in(message: &str) -> impl Iterator<Item = &'static Row> + use<'_> {
    all().iter().filter(move |r| r.message == message)
}

fn row_in(message: &str, field: &str) -> &'static Row {
    rows_in(message).find(|r| r.field == field).unwrap_or_else(|| panic!("no row {message}.{field}"))
}

pub fn row_named<'a>(rows: &'a [Row], name: &str) -> &'a Row {
    rows.iter().find(|r| r.field == name).unwrap_or_else(|| panic!("no row {name}"))
}

/// A field's raw value as the table states it.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Unsigned(u64),
    Signed(i64),
    Bytes(Vec<u8>),
}

impl Value {
    /// As `common::fields_of` formats the typed value.
    pub fn text(&self) -> String {
        match self {
            Value::Unsigned(v) => raw(v),
            Value::Signed(v) => raw(v),
            Value::Bytes(v) => raw(v),
        }
    }

    pub fn integer(&self) -> i64 {
        match self {
            Value::Unsigned(v) => *v as i64,
            Value::Signed(v) => *v,
            Value::Bytes(_) => panic!("a byte string has no number"),
        }
    }
}

/// The field `row` of `bytes`, read with `bitvec` at the row's bit range as
/// its `repr` says: `bytes` copied a byte at a time; an integer loaded in the
/// stated byte order (`…le` little-endian, `…be` big-endian, one byte or less
/// either), and sign-extended from its width when the repr starts with `i`.
pub fn read(bytes: &[u8], row: &Row) -> Value {
    let bits = &bytes.view_bits::<Lsb0>()[row.bits()];
    let repr = row.repr.as_str();
    if repr == "bytes" {
        assert!(row.width.is_multiple_of(8), "{}.{}: bytes of {} bits", row.message, row.field, row.width);
        return Value::Bytes(bits.chunks(8).map(|byte| byte.load_le::<u8>()).collect());
    }
    let value: u64 = if repr.ends_with("be") { bits.load_be() } else { bits.load_le() };
    match repr.chars().next() {
        Some('i') => {
            let shift = 64 - u32::from(row.width);
            Value::Signed(((value << shift) as i64) >> shift)
        }
        Some('u' | 'f') => Value::Unsigned(value),
        _ => panic!("{}.{}: repr {repr:?}", row.message, row.field),
    }
}

/// `a|b` in a scale or offset cell: the value for flag 0, then for flag 1.
pub fn by_flag(cell: &str, flag: bool) -> f64 {
    let parts: Vec<&str> = cell.split('|').collect();
    let part = if flag { parts[parts.len() - 1] } else { parts[0] };
    part.parse().unwrap_or_else(|_| panic!("{cell:?} is not a number"))
}

/// The flag that picks a field's scale and offset where the table gives two.
pub fn companion(message: &str, field: &str) -> Option<&'static str> {
    match (message, field) {
        ("location", "direction") => Some("ew_direction"),
        ("location", "speed_horizontal") => Some("speed_mult"),
        _ => None,
    }
}

/// The table of a standard message, chosen by the table itself: the type
/// nibble as the `message_type` row places it, and for Authentication the
/// page nibble as the `data_page` row does. `None` for the reserved types
/// and a pack (0x6–0xF), which have no table.
pub fn table_of(bytes: &[u8]) -> Option<&'static str> {
    let type_row = all().iter().find(|r| r.field == "message_type").expect("a message_type row");
    Some(match read(bytes, type_row).integer() {
        0x0 => "basic_id",
        0x1 => "location",
        0x2 => {
            let page = read(bytes, row_in("authentication_page_0", "data_page")).integer();
            if page == 0 { "authentication_page_0" } else { "authentication_page_n" }
        }
        0x3 => "self_id",
        0x4 => "system",
        0x5 => "operator_id",
        _ => return None,
    })
}

/// A message read by the table alone: its table and every row's raw value,
/// named and formatted as `common::fields_of` gives the decoded message's.
pub fn fields(bytes: &[u8]) -> Option<(&'static str, Vec<(String, String)>)> {
    let table = table_of(bytes)?;
    Some((table, rows_in(table).map(|row| (row.field.clone(), read(bytes, row).text())).collect()))
}

/// The physical value of a row with a scale: raw · scale + offset, the scale
/// and offset picked by the companion flag where the row gives two.
pub fn physical(bytes: &[u8], row: &Row) -> f64 {
    let flag = companion(&row.message, &row.field).is_some_and(|c| read(bytes, row_in(&row.message, c)).integer() == 1);
    read(bytes, row).integer() as f64 * by_flag(&row.scale, flag) + by_flag(&row.offset, flag)
}

/// The 25-byte messages of the reference vectors (`tests/data/reference_dev.jsonl`).
pub fn reference_messages() -> Vec<[u8; 25]> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/reference_dev.jsonl");
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    text.lines()
        .filter_map(|line| {
            let case: serde_json::Value = serde_json::from_str(line).expect("a JSON line");
            let bytes = ridx::json::parse_hex(case["hex"].as_str()?).expect("hex");
            <[u8; 25]>::try_from(bytes).ok()
        })
        .collect()
}

/// `common::fields_of` with owned names, to compare with [`fields`].
pub fn owned(fields: (&'static str, Vec<(&'static str, String)>)) -> (&'static str, Vec<(String, String)>) {
    (fields.0, fields.1.into_iter().map(|(name, value)| (name.to_string(), value)).collect())
}
