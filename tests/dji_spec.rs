//! `spec/dji_fields.csv` made executable: a flight telemetry record of each
//! version with a distinct value written at every row's offset (and nothing
//! else) decodes to that value in that field, and the rows of a version tile
//! its record without gap or overlap.

use ridx::dji::{Carrier, FlightTelemetry, VersionFields};

const TABLE: &str = include_str!("../spec/dji_fields.csv");

struct Row<'a> {
    name: &'a str,
    offset: [Option<usize>; 2],
    size: usize,
}

fn rows() -> Vec<Row<'static>> {
    let mut lines = TABLE.lines();
    assert_eq!(lines.next(), Some("name,v1_offset,v2_offset,size,repr,unit,source"));
    lines
        .map(|line| {
            let cells: Vec<&str> = line.split(',').collect();
            Row {
                name: cells[0],
                offset: [cells[1].parse().ok(), cells[2].parse().ok()],
                size: cells[3].parse().unwrap(),
            }
        })
        .collect()
}

/// A distinct non-zero value per field: its row number, in every byte.
fn record(version: usize) -> Vec<u8> {
    let v1_uuid = 20;
    let mut record = vec![0u8; if version == 1 { 55 + v1_uuid } else { 87 }];
    for (i, row) in rows().iter().enumerate() {
        let Some(at) = row.offset[version - 1] else { continue };
        for byte in &mut record[at..at + row.size] {
            *byte = i as u8 + 1;
        }
    }
    record[0] = version as u8;
    if version == 1 {
        record[54] = v1_uuid as u8;
    }
    record
}

#[test]
fn rows_tile_each_version() {
    for version in [1, 2] {
        let mut covered = [false; 87];
        for row in rows() {
            let Some(at) = row.offset[version - 1] else { continue };
            for slot in &mut covered[at..at + row.size] {
                assert!(!*slot, "v{version}: {} overlaps", row.name);
                *slot = true;
            }
        }
        let end = if version == 1 { 75 } else { 87 };
        assert!(covered[..end].iter().all(|c| *c), "v{version}: a gap");
    }
}

#[test]
fn every_row_is_where_the_codec_reads() {
    for version in [1usize, 2] {
        let bytes = record(version);
        let t = FlightTelemetry::decode(&bytes, Carrier::WifiBeacon).unwrap();
        for (i, row) in rows().iter().enumerate() {
            let Some(_) = row.offset[version - 1] else { continue };
            let b = i as u8 + 1;
            let u16v = u16::from_le_bytes([b, b]);
            let i16v = u16v as i16;
            let i32v = i32::from_le_bytes([b; 4]);
            let got: i128 = match row.name {
                "version" => continue,
                "sequence" => t.sequence.into(),
                "state" => t.state.into(),
                "serial" => {
                    assert_eq!(t.serial, [b; 16]);
                    continue;
                }
                "longitude" => t.longitude.0.into(),
                "latitude" => t.latitude.0.into(),
                "altitude" => t.altitude_raw.into(),
                "height" => t.height_raw.into(),
                "v_north" => t.velocity_raw[0].into(),
                "v_east" => t.velocity_raw[1].into(),
                "v_up" => t.velocity_raw[2].into(),
                "home_longitude" => t.home_longitude.0.into(),
                "home_latitude" => t.home_latitude.0.into(),
                "product_type" => t.product_type.into(),
                "uuid_len" => {
                    if version == 2 {
                        assert_eq!(t.uuid_len, b);
                    }
                    continue;
                }
                "uuid" => {
                    assert_eq!(t.uuid_field, &[b; 20][..], "v{version}");
                    continue;
                }
                name => match (t.version_fields, name) {
                    (VersionFields::V1 { pitch, .. }, "pitch") => pitch.into(),
                    (VersionFields::V1 { roll, .. }, "roll") => roll.into(),
                    (VersionFields::V1 { yaw, .. }, "yaw") => yaw.into(),
                    (VersionFields::V2 { angle_raw, .. }, "angle") => angle_raw.into(),
                    (VersionFields::V2 { gps_time_ms, .. }, "gps_time") => {
                        assert_eq!(gps_time_ms, u64::from_le_bytes([b; 8]));
                        continue;
                    }
                    (VersionFields::V2 { app_latitude, .. }, "app_latitude") => app_latitude.0.into(),
                    (VersionFields::V2 { app_longitude, .. }, "app_longitude") => app_longitude.0.into(),
                    other => panic!("v{version}: no field {other:?}"),
                },
            };
            let expected: i128 = match row.size {
                1 => b.into(),
                2 if matches!(row.name, "sequence" | "state") => u16v.into(),
                2 => i16v.into(),
                _ => i32v.into(),
            };
            assert_eq!(got, expected, "v{version}: {}", row.name);
        }
    }
}
