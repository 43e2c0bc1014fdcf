//! Any bytes through `ridx::decode`: no panic, and whatever decodes
//! re-encodes to the bytes it came from. A 25-byte input is also fed to
//! `Message::decode` and to every type-specific decoder, which must agree.
#![no_main]

use libfuzzer_sys::fuzz_target;
use ridx::extension::Extension;
use ridx::wire::Bytes;
use ridx::{
    Authentication, BasicId, DecodeError, Location, Message, MessagePack, OperatorId, PackMode, Payload, SelfId, System,
};

/// A type-specific decoder must accept exactly its own type nibble (and,
/// when it accepts, agree with `Message::decode`).
fn agrees<T: Into<Message> + Copy>(
    bytes: &Bytes,
    own_type: u8,
    decoded: Result<T, DecodeError>,
    any: &Result<Message, DecodeError>,
) {
    let nibble = bytes[0] >> 4;
    match decoded {
        Ok(m) => {
            assert_eq!(nibble, own_type);
            assert_eq!(Ok(m.into()), *any);
        }
        Err(DecodeError::WrongType { expected, actual }) => {
            assert_eq!((expected, actual), (own_type, nibble));
            assert_ne!(nibble, own_type);
        }
        Err(e) => {
            assert_eq!(nibble, own_type);
            assert_eq!(Err(e), *any);
        }
    }
}

fuzz_target!(|data: &[u8]| {
    match ridx::decode(data) {
        Ok(Payload::Message(m)) => {
            assert_eq!(data.len(), ridx::MESSAGE_SIZE);
            assert_eq!(&m.encode()[..], data);
            assert_eq!(m.message_type().code(), data[0] >> 4);
        }
        Ok(Payload::Pack(pack)) => {
            assert_eq!(Ok(&pack), MessagePack::decode(data, PackMode::Lenient).as_ref());
            // The messages held, as the input has them (none made up).
            let encoded = pack.encode();
            let encoded = encoded.as_bytes();
            assert!(encoded.len() <= data.len());
            assert_eq!((&encoded[..2], usize::from(encoded[2])), (&data[..2], pack.len()));
            assert_eq!(&encoded[3..], &data[3..encoded.len()]);
        }
        Err(_) => {}
    }
    let Ok(bytes) = <&Bytes>::try_from(data) else { return };
    let any = Message::decode(bytes);
    match &any {
        Ok(m) => assert_eq!(&m.encode(), bytes),
        // Only a pack and an Authentication page 0 with a bad length are refused.
        Err(DecodeError::UnknownType { message_type: 0xF }) => assert_eq!(bytes[0] >> 4, 0xF),
        Err(DecodeError::OutOfRange { .. }) => assert_eq!((bytes[0] >> 4, bytes[1] & 0x0F), (0x2, 0)),
        // …and a native uNMAC extension (type 0xE) whose body breaks a rule
        // (in a Self-ID, such a body is an ordinary Self-ID: spec/extension.md §5).
        Err(DecodeError::BadExtension { .. }) => {
            assert!(Extension::is_marked(bytes));
            assert_eq!(bytes[0] >> 4, ridx::extension::NATIVE_MESSAGE_TYPE);
        }
        Err(e) => panic!("unexpected {e:?}"),
    }
    match &any {
        // The extension shadows the Self-ID (type 3) and reserved (0xE) views.
        Ok(Message::Extension(_)) => return,
        Ok(Message::SelfId(s)) => assert!(!matches!(s.extension(), Some(Ok(_)))),
        _ => {}
    }
    agrees(bytes, 0x0, BasicId::decode(bytes), &any);
    agrees(bytes, 0x1, Location::decode(bytes), &any);
    agrees(bytes, 0x2, Authentication::decode(bytes), &any);
    agrees(bytes, 0x3, SelfId::decode(bytes), &any);
    agrees(bytes, 0x4, System::decode(bytes), &any);
    agrees(bytes, 0x5, OperatorId::decode(bytes), &any);
});
