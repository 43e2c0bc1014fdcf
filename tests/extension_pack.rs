//! The extension inside a message pack: what a reference (strict) decoder and
//! a lenient receiver make of each carriage.

use ridx::extension::{
    AirframeKind, AirframeSize, BroadcastInterval, Candidate, Carriage, Extension, ExtensionBody, ExtensionError,
    PositionError, uas_id_check,
};
use ridx::pack::{PackEntry, PackMode};
use ridx::*;

fn standard_messages() -> Vec<Message> {
    let basic_id = BasicId::new(IdType::SERIAL_NUMBER, UaType::AEROPLANE, UasId::from_text(b"1581F4XFC2345").unwrap());
    let location = Location::default()
        .with_status(Status::AIRBORNE)
        .with_direction(Direction::from_degrees(271.0).unwrap())
        .with_speed_horizontal(HorizontalSpeed::from_metres_per_second(17.25).unwrap())
        .with_latitude(Angle::latitude("latitude", 52.0116).unwrap())
        .with_longitude(Angle::longitude("longitude", 4.3571).unwrap())
        .with_altitude_geo(Altitude::from_metres("altitude_geo", 120.0).unwrap())
        .with_horiz_accuracy(HorizontalAccuracy::METER_3)
        .with_timestamp(TenthsAfterHour::from_seconds(612.3).unwrap());
    let system = System::default().with_area_count(1).with_timestamp(Since2019(251_000_000));
    let operator_id = OperatorId::from_text(OperatorIdType::OPERATOR_ID, b"NLD-OP-77AB").unwrap();
    vec![basic_id.into(), location.into(), system.into(), operator_id.into()]
}

fn extension(carriage: Carriage, messages: &[Message]) -> Message {
    let (Message::BasicId(basic_id), Message::Location(location)) = (&messages[0], &messages[1]) else {
        panic!("Basic ID and Location first")
    };
    let body = ExtensionBody {
        airframe_size: Some(AirframeSize::from_metres(0.92).unwrap()),
        horizontal_error: Some(PositionError::from_metres(1.9).unwrap()),
        vertical_error: Some(PositionError::from_metres(3.1).unwrap()),
        interval: Some(BroadcastInterval::from_seconds(0.1).unwrap()),
        location_timestamp: location.timestamp().raw(),
        uas_id_check: uas_id_check(&basic_id.uas_id().0),
        ..ExtensionBody::new(Candidate::Two)
    };
    Extension::new(carriage, body).into()
}

#[test]
fn compatible_carriage_passes_the_reference_rules() {
    let mut messages = standard_messages();
    messages.push(extension(Carriage::SelfId, &messages));
    // The reference encoder's rules accept it…
    let pack = MessagePack::new(&messages).expect("strict encoder rules");
    let bytes = pack.encode();
    // …and so do the reference decoder's.
    let strict = MessagePack::decode(bytes.as_bytes(), PackMode::Strict).expect("strict decoder rules");
    assert_eq!(strict.errors().count(), 0);
    let decoded: Vec<Message> = strict.messages().collect();
    // Every standard message comes back unchanged, and the extension too.
    assert_eq!(decoded, messages);
    // A legacy decoder that knows nothing of the extension sees a Self-ID of
    // description type 201 whose text starts with "uN".
    let raw = strict.entry(4).unwrap().bytes();
    let legacy = SelfId::decode(&raw).unwrap();
    assert_eq!(legacy.desc_type().code(), 201);
    assert_eq!(&legacy.desc()[..2], b"uN");
}

#[test]
fn native_carriage_is_refused_by_strict_and_kept_by_lenient() {
    let mut messages = standard_messages();
    messages.push(extension(Carriage::Native, &messages));
    assert!(MessagePack::new(&messages).is_err(), "the reference encoder refuses type 0xE");
    let pack = MessagePack::new_lenient(&messages).unwrap();
    let bytes = pack.encode();
    assert_eq!(
        MessagePack::decode(bytes.as_bytes(), PackMode::Strict),
        Err(DecodeError::BadPack { index: Some(4), reason: PackError::ReservedType { message_type: 0xE } })
    );
    let lenient = MessagePack::decode(bytes.as_bytes(), PackMode::Lenient).unwrap();
    assert!(lenient.entries().all(|e| matches!(e, PackEntry::Message(_))));
    assert_eq!(lenient.messages().collect::<Vec<_>>(), messages);
}

#[test]
fn unmarked_content_stays_ordinary() {
    // Description type 201 without the magic: ordinary private-use Self-ID.
    let plain = SelfId::from_text(DescType::try_from_i64(201).unwrap(), b"uX private text").unwrap();
    assert_eq!(Message::decode(&plain.encode()).unwrap(), Message::SelfId(plain));
    // Marker present but an unknown format version: ordinary Self-ID, shown as text.
    let mut b = extension(Carriage::SelfId, &standard_messages()).encode();
    b[4] = (b[4] & 0xF0) | 2;
    assert!(matches!(Message::decode(&b).unwrap(), Message::SelfId(_)));
    // Type 0xE without the marker: a reserved message, kept whole.
    let mut native = extension(Carriage::Native, &standard_messages()).encode();
    native[2] = b'X';
    assert!(matches!(Message::decode(&native).unwrap(), Message::Reserved(_)));
    // Marked as a native extension, but candidate 0: not a message this
    // receiver understands, a typed error naming the field (spec §5).
    let mut bad = extension(Carriage::Native, &standard_messages()).encode();
    bad[4] &= !0x30;
    assert!(matches!(Message::decode(&bad), Err(DecodeError::BadExtension { field: "candidate", .. })));
}

/// Spec §5: in the compatible carriage, a marked body that breaks a rule
/// means "ordinary Self-ID", which is what the reference decodes it as, alone
/// and in a strict pack. The broken extension is reported beside it.
#[test]
fn a_broken_extension_in_a_self_id_is_an_ordinary_self_id() {
    let messages = standard_messages();
    let good = extension(Carriage::SelfId, &messages).encode();
    type Breakage = (fn(&mut [u8; 25]), ExtensionError);
    let breakages: [Breakage; 4] = [
        (|b| b[4] &= !0x30, ExtensionError::ReservedCandidate),
        (|b| b[11..13].fill(0), ExtensionError::ReservedInterval),
        (
            |b| b[4] &= !0x40,
            ExtensionError::Inconsistent {
                candidate: 2,
                airframe_kind: AirframeKind::UpperBound,
                expected: AirframeKind::Actual,
            },
        ),
        (|b| b[4] = (b[4] & 0xF0) | 2, ExtensionError::UnknownVersion { version: 2 }),
    ];
    for (break_body, reason) in breakages {
        let mut bytes = good;
        break_body(&mut bytes);
        let Ok(Message::SelfId(self_id)) = Message::decode(&bytes) else {
            panic!("{reason:?}: {:?}", Message::decode(&bytes))
        };
        assert_eq!(self_id.encode(), bytes);
        assert_eq!(self_id.extension(), Some(Err(reason)));
        // As a pack slot, strict (the reference rules) and lenient alike.
        let mut pack = vec![0xF2, 25, 2];
        pack.extend_from_slice(&messages[0].encode());
        pack.extend_from_slice(&bytes);
        for mode in [PackMode::Strict, PackMode::Lenient] {
            let decoded = MessagePack::decode(&pack, mode).unwrap();
            assert_eq!(decoded.errors().count(), 0, "{mode:?} {reason:?}");
            assert_eq!(decoded.messages().nth(1), Some(Message::SelfId(self_id)));
            assert_eq!(decoded.encode().as_bytes(), &pack[..]);
        }
    }
    // The intact extension is read from a Self-ID too; plain text has none.
    let Message::SelfId(as_self_id) = Message::SelfId(SelfId::decode(&good).unwrap()) else { unreachable!() };
    assert_eq!(as_self_id.extension(), Some(Ok(Extension::decode(&good).unwrap())));
    assert_eq!(SelfId::from_text(DescType::TEXT, b"uN survey").unwrap().extension(), None);
}
