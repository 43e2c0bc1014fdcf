//! `spec/french_fields.csv` made executable: every row is a TLV the codec
//! defines with that type, name and length, and its range is the codec's —
//! the bounds decode and encode back, one past them is refused naming the
//! field, the value and the range.

use ridx::french::{FrenchError, FrenchRemoteId, tlv};

const TABLE: &str = include_str!("../spec/french_fields.csv");

struct Row<'a> {
    kind: u8,
    name: &'a str,
    length: &'a str,
    repr: &'a str,
    min: Option<i64>,
    max: Option<i64>,
}

fn rows() -> Vec<Row<'static>> {
    let mut lines = TABLE.lines();
    assert_eq!(
        lines.next(),
        Some("type,name,length,repr,scale,unit,min,max,reference_omits_when,wireshark_name"),
        "the documented columns"
    );
    lines
        .map(|line| {
            let cells: Vec<&str> = line.split(',').collect();
            assert_eq!(cells.len(), 10, "{line}");
            Row {
                kind: cells[0].parse().unwrap(),
                name: cells[1],
                length: cells[2],
                repr: cells[3],
                min: cells[6].parse().ok(),
                max: cells[7].parse().ok(),
            }
        })
        .collect()
}

/// The value bytes of `value` in the row's representation.
fn value_bytes(repr: &str, value: i64) -> Vec<u8> {
    match repr {
        "u8" => vec![u8::try_from(value).unwrap()],
        "i16 big-endian" => i16::try_from(value).unwrap().to_be_bytes().to_vec(),
        "u16 big-endian" => u16::try_from(value).unwrap().to_be_bytes().to_vec(),
        "i32 big-endian" => i32::try_from(value).unwrap().to_be_bytes().to_vec(),
        other => panic!("no numeric repr {other}"),
    }
}

fn tlv_of(kind: u8, value: &[u8]) -> Vec<u8> {
    let mut out = vec![kind, value.len() as u8];
    out.extend_from_slice(value);
    out
}

#[test]
fn every_defined_type_is_a_row_and_every_row_is_the_codec() {
    let rows = rows();
    let types: Vec<u8> = rows.iter().map(|r| r.kind).collect();
    assert_eq!(types, (1..=11).collect::<Vec<u8>>(), "types 1 to 11, in order, once each");
    for kind in 0..=255u8 {
        assert_eq!(tlv::name(kind).is_some(), types.contains(&kind), "type {kind}");
    }
    for row in &rows {
        assert_eq!(tlv::name(row.kind), Some(row.name), "type {}", row.kind);
        match row.length.parse::<usize>() {
            Ok(length) => assert_eq!(tlv::fixed_length(row.kind), Some(length), "{}", row.name),
            Err(_) => {
                assert_eq!(row.length, "0-255", "{}", row.name);
                assert_eq!(tlv::fixed_length(row.kind), None, "{}", row.name);
            }
        }
    }
}

#[test]
fn ranges_are_the_codecs() {
    for row in rows() {
        let (Some(min), Some(max)) = (row.min, row.max) else { continue };
        for value in [min, max] {
            let tlvs = tlv_of(row.kind, &value_bytes(row.repr, value));
            let decoded = FrenchRemoteId::decode(&tlvs).unwrap_or_else(|e| panic!("{} = {value}: {e}", row.name));
            let mut out = [0u8; 16];
            let n = decoded.encode(&mut out).unwrap();
            assert_eq!(&out[..n], &tlvs[..], "{} = {value} encodes back", row.name);
        }
        // One past each bound, where the representation holds it.
        for value in [min - 1, max + 1] {
            let representable = match row.repr {
                "u8" => (0..=255).contains(&value),
                "i16 big-endian" => i16::try_from(value).is_ok(),
                "u16 big-endian" => u16::try_from(value).is_ok(),
                _ => i32::try_from(value).is_ok(),
            };
            if !representable {
                continue;
            }
            let tlvs = tlv_of(row.kind, &value_bytes(row.repr, value));
            let expected = if row.name == "version" {
                FrenchError::UnsupportedVersion { version: value as u8 }
            } else {
                FrenchError::OutOfRange { field: row.name, value, min, max }
            };
            assert_eq!(FrenchRemoteId::decode(&tlvs), Err(expected), "{} = {value}", row.name);
        }
    }
}

#[test]
fn fixed_lengths_are_enforced() {
    for row in rows() {
        let Ok(length) = row.length.parse::<usize>() else { continue };
        for wrong in [length - 1, length + 1] {
            let tlvs = tlv_of(row.kind, &vec![0; wrong]);
            assert_eq!(
                FrenchRemoteId::decode(&tlvs),
                Err(FrenchError::BadLength {
                    field: row.name,
                    kind: row.kind,
                    length: wrong as u8,
                    expected: length as u8
                }),
                "{}",
                row.name
            );
        }
    }
}
