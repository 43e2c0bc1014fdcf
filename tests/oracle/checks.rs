//! The random inputs (proptest strategies), the properties that hold the codec to the
//! model, and the tests on known bytes.

use super::table;
use super::*;
use proptest::prelude::*;
use ridx::pack::{MessagePack, PackEntry, PackMode, PackNotice};

/// 25 random bytes with the type nibble `message_type`; for Authentication,
/// often a page 0 whose `last_page_index` and `length` sit around the limits.
fn message_bytes(message_type: u8) -> impl Strategy<Value = [u8; 25]> {
    (proptest::array::uniform25(any::<u8>()), any::<bool>(), 0u8..20).prop_map(
        move |(mut b, near_limit, last_page_index)| {
            b[0] = (message_type << 4) | (b[0] & 0x0F);
            if message_type == 0x2 && near_limit {
                b[1] &= 0xF0;
                b[2] = last_page_index;
                let max = 17 + 23 * last_page_index as i32;
                b[3] = (max + (b[3] as i32 % 7) - 3).clamp(0, 255) as u8;
            }
            b
        },
    )
}

fn any_message_bytes() -> impl Strategy<Value = [u8; 25]> {
    (0u8..16).prop_flat_map(message_bytes)
}

/// 25 random bytes bearing the extension's marker, in either carriage:
/// mostly format version 1, so that each of spec §5's rules is broken, and
/// kept, often (candidate 0 one time in four, the kind bit wrong one time in
/// two, Δt code 0 one time in four).
fn marked_bytes() -> impl Strategy<Value = [u8; 25]> {
    let carriage = prop_oneof![Just(0x3u8), Just(0xE)];
    let version = prop_oneof![6 => Just(1u8), 1 => 0u8..16];
    (proptest::array::uniform25(any::<u8>()), carriage, version, 0u8..4).prop_map(
        |(mut b, message_type, version, interval)| {
            b[0] = (message_type << 4) | (b[0] & 0x0F);
            b[1..4].copy_from_slice(&extension::MARKER);
            b[4] = (b[4] & 0xF0) | version;
            if interval == 0 {
                b[11..13].fill(0);
            }
            b
        },
    )
}

/// Any message bytes, one time in eight marked as the extension.
fn any_slot_bytes() -> impl Strategy<Value = [u8; 25]> {
    prop_oneof![7 => any_message_bytes(), 1 => marked_bytes()]
}

fn pack_bytes() -> impl Strategy<Value = Vec<u8>> {
    let header = (
        prop_oneof![9 => (0u8..16).prop_map(|v| 0xF0 | v), 1 => any::<u8>()],
        prop_oneof![9 => Just(25u8), 1 => any::<u8>()],
        prop_oneof![9 => 0u8..=9, 1 => any::<u8>()],
    );
    let messages = proptest::collection::vec(any_slot_bytes(), 10);
    // None: the pack as announced, then 0–30 bytes of padding; Some(cut): cut short.
    let ending = prop_oneof![3 => (0usize..30).prop_map(Err), 1 => any::<prop::sample::Index>().prop_map(Ok)];
    (header, messages, ending).prop_map(|((b0, size, count), messages, ending)| {
        let mut bytes = vec![b0, size, count];
        for m in messages.iter().take(count as usize) {
            bytes.extend_from_slice(m);
        }
        match ending {
            Err(padding) => bytes.extend(std::iter::repeat_n(0, padding)),
            Ok(cut) => bytes.truncate(cut.index(bytes.len() + 1)),
        }
        bytes
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    /// (a) On random bytes of every type, the model and the codec agree on
    /// success or failure and, on success, field by field.
    #[test]
    fn decode_agrees_with_the_model(bytes in any_message_bytes()) {
        let ours = Message::decode(&bytes);
        let model = Wire::read(&bytes);
        match (&ours, &model) {
            (Ok(m), Ok(w)) => {
                prop_assert_eq!(fields_of(m), w.fields());
                // The third model: spec/fields.csv read with bitvec.
                if let Some(read) = table::fields(&bytes) {
                    prop_assert_eq!(read, table::owned(w.fields()));
                }
                prop_assert_eq!(w.to_bytes().unwrap(), bytes.to_vec(), "the model writes what it read");
            }
            (Err(DecodeError::OutOfRange { field, .. }), Err(DekuError::Assertion(_))) => {
                prop_assert_eq!(bytes[0] >> 4, 0x2);
                prop_assert_eq!(bytes[1] & 0x0F, 0, "only page 0 is refused");
                prop_assert!(*field == "last_page_index" || *field == "length");
            }
            (Err(DecodeError::UnknownType { message_type: 0xF }), Err(DekuError::Parse(_))) => {
                prop_assert_eq!(bytes[0] >> 4, 0xF)
            }
            _ => prop_assert!(false, "codec {:?} vs model {:?}", ours, model),
        }
    }

    /// (b) A typed value built from random raw fields encodes to the bytes
    /// deku writes for the same fields.
    #[test]
    fn encode_agrees_with_the_model(mut bytes in any_message_bytes(), version in 0u8..=2) {
        bytes[0] = (bytes[0] & 0xF0) | version;
        // Fields deku can read: any type but a pack, page 0 within its limits.
        let Ok(model) = Wire::read(&bytes) else {
            prop_assert!(bytes[0] >> 4 == 0xF || (bytes[0] >> 4 == 0x2 && bytes[1] & 0x0F == 0));
            return Ok(());
        };
        let typed = model.to_ridx();
        prop_assert_eq!(typed.encode().to_vec(), model.to_bytes().unwrap());
    }

    /// (d) On random bytes bearing the extension's marker, in both
    /// carriages, the model and the codec agree: a body that keeps the rules
    /// is the extension, field by field; a broken one is an ordinary Self-ID
    /// (Self-ID carriage) with the rule as its note, or refused naming the
    /// field (native carriage), or, with an unknown version, not marked.
    #[test]
    fn extension_decode_agrees_with_the_model(bytes in marked_bytes()) {
        let model = ExtensionWire::read(&bytes).expect("the marker is forced");
        prop_assert_eq!(model.to_bytes().unwrap(), bytes.to_vec(), "the model writes what it read");
        let ours = Message::decode(&bytes);
        match (model.broken_rule(), model.message_type, &ours) {
            (None, _, Ok(Message::Extension(e))) => prop_assert_eq!(extension_fields(e), model.fields()),
            (Some(rule), 0x3, Ok(Message::SelfId(self_id))) => {
                prop_assert_eq!(self_id.extension(), Some(Err(rule)));
                prop_assert_eq!(fields_of(&ours.unwrap()), Wire::read(&bytes).unwrap().fields());
            }
            (Some(ExtensionError::UnknownVersion { .. }), 0xE, Ok(Message::Reserved(_))) => {}
            (Some(rule), 0xE, Err(DecodeError::BadExtension { field, .. })) => prop_assert_eq!(*field, rule.field()),
            (rule, _, _) => prop_assert!(false, "codec {:?} vs model {:?} ({:?})", ours, model, rule),
        }
        match Model::read(&bytes) {
            Ok(m) => prop_assert_eq!(codec_fields(ours.as_ref().unwrap()), m.fields()),
            Err(_) => prop_assert!(ours.is_err()),
        }
    }

    /// (e) An extension built from random raw fields that keep the rules
    /// encodes to the bytes deku writes for the same fields.
    #[test]
    fn extension_encode_agrees_with_the_model(mut bytes in marked_bytes(), version in 0u8..=2) {
        bytes[0] = (bytes[0] & 0xF0) | version;
        let model = ExtensionWire::read(&bytes).expect("the marker is forced");
        match model.to_ridx() {
            Some(typed) => prop_assert_eq!(typed.encode().to_vec(), model.to_bytes().unwrap()),
            None => prop_assert!(model.broken_rule().is_some()),
        }
    }

    /// (c) A lenient pack decode agrees with the model of the header and its
    /// messages: the same version; the pack holds the whole messages the
    /// input holds, up to the declared count, and no more; each slot the model
    /// decodes is the same message, each it cannot is reported with its
    /// bytes; a count the input does not hold, and bytes after the pack, are
    /// reported as the model counts them; and encoding the pack gives the
    /// model's bytes for the messages held.
    #[test]
    fn lenient_pack_agrees_with_the_model(bytes in pack_bytes()) {
        let ours = MessagePack::decode(&bytes, PackMode::Lenient);
        if bytes.len() < 3 {
            prop_assert_eq!(ours, Err(DecodeError::Length { expected: 3, actual: bytes.len() }));
            return Ok(());
        }
        let header = PackHeader::from_bytes((&bytes, 0)).map(|(_, h)| h);
        let (pack, header) = match (ours, header) {
            (Ok(pack), Ok(header)) => (pack, header),
            (Err(DecodeError::WrongType { .. } | DecodeError::BadPack { .. }), Err(DekuError::Assertion(_))) => {
                return Ok(());
            }
            (ours, model) => return Err(TestCaseError::fail(format!("codec {ours:?} vs model {model:?}"))),
        };
        let declared = usize::from(header.msg_pack_size);
        let rest = &bytes[3..];
        let held: Vec<[u8; 25]> = rest.chunks_exact(25).take(declared).map(|c| c.try_into().unwrap()).collect();
        prop_assert_eq!(pack.protocol_version.code(), header.protocol_version);
        prop_assert_eq!((pack.len(), pack.declared_len()), (held.len(), declared));
        let expected_notice = if held.len() < declared {
            let partial_bytes = (rest.len() - 25 * held.len()) as u8;
            Some(PackNotice::Truncated { declared: declared as u8, held: held.len() as u8, partial_bytes })
        } else if rest.len() > 25 * declared {
            Some(PackNotice::Trailing { bytes: rest.len() - 25 * declared })
        } else {
            None
        };
        prop_assert_eq!(pack.notice(), expected_notice);
        for (i, (entry, slot)) in pack.entries().zip(&held).enumerate() {
            match (entry, Model::read(slot)) {
                (PackEntry::Message(m), Ok(w)) => prop_assert_eq!(codec_fields(&m), w.fields()),
                (PackEntry::Undecodable { bytes: kept, present: 25 }, Err(_)) => {
                    prop_assert_eq!(&kept, slot);
                    let error = entry.error().expect("an undecodable entry has an error");
                    let expected = matches!(
                        error,
                        DecodeError::OutOfRange { .. } | DecodeError::UnknownType { .. } | DecodeError::BadExtension { .. }
                    );
                    prop_assert!(expected, "slot {}: {:?}", i, error);
                }
                (entry, w) => prop_assert!(false, "slot {}: codec {:?} vs model {:?}", i, entry, w),
            }
        }
        let as_held = PackWire {
            protocol_version: header.protocol_version,
            message_type: header.message_type,
            single_message_size: header.single_message_size,
            msg_pack_size: held.len() as u8,
            messages: held,
        };
        prop_assert_eq!(pack.encode().as_bytes().to_vec(), as_held.to_bytes().unwrap());
    }
}

/// On every reference vector the three models of the wire read the same
/// fields: the codec, deku, and `spec/fields.csv` read with bitvec.
#[test]
fn codec_deku_and_table_agree_on_every_reference_vector() {
    let vectors = table::reference_messages();
    assert_eq!(vectors.len(), 1080);
    let mut refused = 0;
    for bytes in &vectors {
        let context = ridx::json::hex(bytes);
        let (codec, deku) = match (Message::decode(bytes), Wire::read(bytes)) {
            (Ok(m), Ok(w)) => (fields_of(&m), w.fields()),
            // Page 0 beyond its limits: both refuse it.
            (Err(DecodeError::OutOfRange { .. }), Err(DekuError::Assertion(_))) => {
                refused += 1;
                continue;
            }
            (codec, deku) => panic!("{context}: codec {codec:?}, deku {deku:?}"),
        };
        assert_eq!(codec, deku, "{context}: codec and deku");
        let read = table::fields(bytes).unwrap_or_else(|| panic!("{context}: no table"));
        assert_eq!(read, table::owned(deku), "{context}: the table and deku");
    }
    assert!(refused < 100, "{refused} refused: most vectors are valid messages");
}

#[test]
fn model_reads_known_bytes() {
    // A Location with every byte-1 flag distinguishable: 0x35 = status 3,
    // reserved 0, height type 1, E/W 0, multiplier 1; latitude bytes
    // 01 02 03 84 = 0x84030201 as i32.
    let mut b = [0u8; 25];
    b[0] = 0x12;
    b[1] = 0x35;
    b[5..9].copy_from_slice(&[0x01, 0x02, 0x03, 0x84]);
    let w = Wire::read(&b).unwrap();
    let Body::Location { speed_mult, ew_direction, height_type, reserved_1, status, latitude, .. } = w.body else {
        panic!("{w:?}")
    };
    assert_eq!((speed_mult, ew_direction, height_type, reserved_1, status), (1, 0, 1, 0, 3));
    assert_eq!(latitude, 0x8403_0201_u32 as i32);
    assert_eq!((w.message_type, w.protocol_version), (1, 2));
    // The model refuses what the codec refuses.
    let mut auth = [0u8; 25];
    auth[0] = 0x22;
    auth[2] = 1;
    auth[3] = 41;
    assert!(matches!(Wire::read(&auth), Err(DekuError::Assertion(_))));
    auth[3] = 40;
    assert!(Wire::read(&auth).is_ok());
    assert!(Wire::read(&[0xF2; 25]).is_err());
}

#[test]
fn production_code_does_not_use_deku() {
    let root = env!("CARGO_MANIFEST_DIR");
    let manifest = std::fs::read_to_string(format!("{root}/Cargo.toml")).unwrap();
    // Every dependency section but the dev ones, in either manifest form:
    // `[dependencies]` here, `[dependencies.thiserror]` in a published package.
    let mut production = false;
    let mut sections = 0;
    for line in manifest.lines().map(str::trim) {
        if line.starts_with('[') {
            production = line.contains("dependencies") && !line.contains("dev-dependencies");
            sections += usize::from(production);
        }
        assert!(!(production && line.contains("deku")), "deku is a dev-dependency only: {line}");
    }
    assert!(sections > 0, "the manifest's dependency sections were found");
    let mut dirs = vec![std::path::PathBuf::from(format!("{root}/src"))];
    let mut files = 0;
    while let Some(dir) = dirs.pop() {
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                dirs.push(path);
            } else if path.extension().is_some_and(|e| e == "rs") {
                assert!(!std::fs::read_to_string(&path).unwrap().contains("deku"), "{}", path.display());
                files += 1;
            }
        }
    }
    assert!(files > 10);
}
