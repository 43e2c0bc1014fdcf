//! Shared by `tests/spec_table.rs` and `tests/oracle.rs`: a decoded message's
//! fields as (name, raw value) pairs, named as in `spec/fields.csv`; and, in
//! [`c_fields`], the reference C decoder's view used by `tests/vectors.rs`
//! and `tests/captures.rs`.
#![allow(dead_code)] // each test crate uses a part

pub mod c_fields;

use ridx::Message;
use std::fmt::Debug;

/// A raw value as compared: integers in decimal (signed where the wire field
/// is signed), flags as 0/1, byte fields as a list of bytes.
pub fn raw<T: Debug>(value: T) -> String {
    format!("{value:?}")
}

/// The table a decoded message belongs to (the `message` column of
/// `spec/fields.csv`), and its fields, in the order of the code's `FIELDS`
/// table, read back through the typed value's accessors (never from bytes).
pub fn fields_of(m: &Message) -> (&'static str, Vec<(&'static str, String)>) {
    let mut out =
        vec![("message_type", raw(m.message_type().code())), ("protocol_version", raw(m.protocol_version().code()))];
    let table = match m {
        Message::BasicId(b) => {
            out.extend([
                ("ua_type", raw(b.ua_type().code())),
                ("id_type", raw(b.id_type().code())),
                ("uas_id", raw(b.uas_id().0)),
                ("reserved", raw(b.reserved())),
            ]);
            "basic_id"
        }
        Message::Location(l) => {
            out.extend([
                ("speed_mult", raw(l.speed_horizontal().multiplier() as u8)),
                ("ew_direction", raw(l.direction().west() as u8)),
                ("height_type", raw(l.height_type().code())),
                ("reserved_1", raw(l.reserved().flag() as u8)),
                ("status", raw(l.status().code())),
                ("direction", raw(l.direction().raw())),
                ("speed_horizontal", raw(l.speed_horizontal().raw())),
                ("speed_vertical", raw(l.speed_vertical().raw())),
                ("latitude", raw(l.latitude().raw())),
                ("longitude", raw(l.longitude().raw())),
                ("altitude_baro", raw(l.altitude_baro().raw())),
                ("altitude_geo", raw(l.altitude_geo().raw())),
                ("height", raw(l.height().raw())),
                ("horiz_accuracy", raw(l.horiz_accuracy().code())),
                ("vert_accuracy", raw(l.vert_accuracy().code())),
                ("speed_accuracy", raw(l.speed_accuracy().code())),
                ("baro_accuracy", raw(l.baro_accuracy().code())),
                ("timestamp", raw(l.timestamp().raw())),
                ("ts_accuracy", raw(l.ts_accuracy().code())),
                ("reserved_23", raw(l.reserved().nibble())),
                ("reserved_24", raw(l.reserved().byte())),
            ]);
            "location"
        }
        Message::Authentication(a) => {
            out.extend([("data_page", raw(a.page().number())), ("auth_type", raw(a.auth_type().code()))]);
            match a.page().header() {
                Some(h) => {
                    let data: [u8; 17] = a.page().data().try_into().unwrap();
                    out.extend([
                        ("last_page_index", raw(h.last_page_index)),
                        ("length", raw(h.length)),
                        ("timestamp", raw(h.timestamp.0)),
                        ("auth_data", raw(data)),
                    ]);
                    "authentication_page_0"
                }
                None => {
                    let data: [u8; 23] = a.page().data().try_into().unwrap();
                    out.push(("auth_data", raw(data)));
                    "authentication_page_n"
                }
            }
        }
        Message::SelfId(s) => {
            out.extend([("desc_type", raw(s.desc_type().code())), ("desc", raw(s.desc()))]);
            "self_id"
        }
        Message::System(s) => {
            out.extend([
                ("operator_location_type", raw(s.operator_location_type().code())),
                ("classification_type", raw(s.classification_type().code())),
                ("reserved_1", raw(s.reserved().bits())),
                ("operator_latitude", raw(s.operator_latitude().raw())),
                ("operator_longitude", raw(s.operator_longitude().raw())),
                ("area_count", raw(s.area_count())),
                ("area_radius", raw(s.area_radius().raw())),
                ("area_ceiling", raw(s.area_ceiling().raw())),
                ("area_floor", raw(s.area_floor().raw())),
                ("class_eu", raw(s.class_eu().code())),
                ("category_eu", raw(s.category_eu().code())),
                ("operator_altitude_geo", raw(s.operator_altitude_geo().raw())),
                ("timestamp", raw(s.timestamp().0)),
                ("reserved_24", raw(s.reserved().byte())),
            ]);
            "system"
        }
        Message::OperatorId(o) => {
            out.extend([
                ("operator_id_type", raw(o.operator_id_type().code())),
                ("operator_id", raw(o.operator_id())),
                ("reserved", raw(o.reserved())),
            ]);
            "operator_id"
        }
        Message::Reserved(r) => {
            out.push(("payload", raw(r.payload())));
            "reserved_message"
        }
        // The extension (spec/extension.md has its own table and tests) is
        // compared here as the bytes a legacy decoder sees: a Self-ID, or a
        // reserved message for the native carriage.
        Message::Extension(e) => {
            let bytes = e.encode();
            out.push(("desc_type", raw(bytes[1])));
            let mut rest = [0u8; 23];
            rest.copy_from_slice(&bytes[2..]);
            out.push(("desc", raw(rest)));
            "unmac_extension"
        }
    };
    (table, out)
}
