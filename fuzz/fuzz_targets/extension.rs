//! The uNMAC extension: any 25 bytes with the marker forced, in both
//! carriages. No panic; what decodes re-encodes to the same bytes and is a
//! `Message::Extension`; a broken body is an ordinary Self-ID with the reason
//! as its note (Self-ID carriage) or a typed `BadExtension` (native), or the
//! message is not marked, when the version nibble is not 1. Any 21-byte body
//! decodes and re-encodes the same way.
#![no_main]

use libfuzzer_sys::fuzz_target;
use ridx::extension::{BODY_LEN, Carriage, Extension, ExtensionBody, ExtensionError, MARKER, NATIVE_MESSAGE_TYPE};
use ridx::{DecodeError, Message};

fuzz_target!(|data: [u8; 25]| {
    for carriage_type in [0x3u8, NATIVE_MESSAGE_TYPE] {
        let mut bytes = data;
        bytes[0] = (carriage_type << 4) | (bytes[0] & 0x0F);
        bytes[1..4].copy_from_slice(&MARKER);
        match Message::decode(&bytes) {
            Ok(Message::Extension(e)) => {
                assert!(Extension::is_marked(&bytes));
                let expected = if carriage_type == 0x3 { Carriage::SelfId } else { Carriage::Native };
                assert_eq!(e.carriage(), expected);
                assert_eq!(e.encode(), bytes);
            }
            Ok(Message::SelfId(self_id)) => {
                // A body that breaks a rule (or has an unknown version) in the
                // Self-ID carriage: an ordinary Self-ID, the reason beside it.
                assert_eq!(carriage_type, 0x3);
                let Some(Err(reason)) = self_id.extension() else { panic!("{self_id:?}") };
                assert_eq!(Extension::is_marked(&bytes), !matches!(reason, ExtensionError::UnknownVersion { .. }));
                assert_eq!(self_id.encode(), bytes);
            }
            Ok(other) => {
                // Native carriage, unknown format version: reserved content.
                assert!(!Extension::is_marked(&bytes));
                assert!(matches!(other, Message::Reserved(_)));
                assert_eq!(other.encode(), bytes);
            }
            Err(DecodeError::BadExtension { field, .. }) => {
                assert!(Extension::is_marked(&bytes));
                assert_eq!(carriage_type, NATIVE_MESSAGE_TYPE);
                assert!(!field.is_empty());
            }
            Err(e) => panic!("unexpected {e:?}"),
        }
    }
    let mut body = [0u8; BODY_LEN];
    body.copy_from_slice(&data[4..]);
    if let Ok(decoded) = ExtensionBody::decode(&body) {
        assert_eq!(decoded.encode(), body);
    }
});
