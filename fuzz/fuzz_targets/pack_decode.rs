//! Any bytes through `MessagePack::decode` in both modes: no panic; a pack
//! the strict (reference) rules accept is accepted by the lenient decoder
//! with the same messages, and holds no failed slot but an Authentication
//! page 0; every accepted pack re-encodes to the input's bytes for the
//! messages it holds, and reports the rest (truncation, trailing bytes).
#![no_main]

use libfuzzer_sys::fuzz_target;
use ridx::{DecodeError, MESSAGE_SIZE, MessagePack, PackMode, PackNotice};

/// The re-encoded pack is the input's header with the count of messages
/// held, then the input's bytes: no byte is made up. Every input byte is
/// held or reported by the notice.
fn re_encodes(pack: &MessagePack, data: &[u8]) {
    let encoded = pack.encode();
    let encoded = encoded.as_bytes();
    assert_eq!(encoded.len(), 3 + MESSAGE_SIZE * pack.len());
    assert!(encoded.len() <= data.len());
    assert_eq!(&encoded[..2], &data[..2]);
    assert_eq!(usize::from(encoded[2]), pack.len());
    assert_eq!(&encoded[3..], &data[3..encoded.len()]);
    let reported = match pack.notice() {
        None => 0,
        Some(PackNotice::Trailing { bytes }) => bytes,
        Some(PackNotice::Truncated { declared, held, partial_bytes }) => {
            assert_eq!((usize::from(declared), usize::from(held)), (pack.declared_len(), pack.len()));
            usize::from(partial_bytes)
        }
    };
    assert_eq!(encoded.len() + reported, data.len());
}

fuzz_target!(|data: &[u8]| {
    let strict = MessagePack::decode(data, PackMode::Strict);
    let lenient = MessagePack::decode(data, PackMode::Lenient);
    if let Ok(pack) = &strict {
        let Ok(lenient) = &lenient else { panic!("strict accepted, lenient refused: {lenient:?}") };
        assert_eq!(pack, lenient);
        assert!(pack.messages().eq(lenient.messages()));
        assert!((1..=9).contains(&pack.len()));
        assert!(data.len() >= 3 + MESSAGE_SIZE * pack.len());
        assert!(!matches!(pack.notice(), Some(PackNotice::Truncated { .. })));
        // Inside a strict pack only an Authentication page 0 (its limits) may
        // fail on its own: it is reported in its entry, the pack is accepted.
        // (A Self-ID marked as the extension whose body breaks a rule is an
        // ordinary Self-ID, spec/extension.md §5.)
        for (index, error) in pack.errors() {
            let bytes = pack.entry(index).unwrap().bytes();
            match error {
                DecodeError::OutOfRange { .. } => assert_eq!(bytes[0] >> 4, 0x2, "{index}: {error:?}"),
                _ => panic!("{index}: {error:?}"),
            }
        }
        re_encodes(pack, data);
    }
    if let Ok(pack) = &lenient {
        assert!(pack.len() <= 9);
        assert_eq!(pack.messages().count() + pack.errors().count(), pack.len());
        re_encodes(pack, data);
        // The lenient pack is what a receiver gets from `ridx::decode`.
        assert!(matches!(ridx::decode(data), Ok(ridx::Payload::Pack(p)) if p == *pack));
    }
});
