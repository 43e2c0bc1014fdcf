//! Any bytes through `MessagePack::decode` in both modes: no panic; a pack
//! the strict (reference) rules accept is accepted by the lenient decoder
//! with the same messages, and holds no failed slot but an Authentication
//! page 0 or a marked extension; every accepted pack re-encodes to the first
//! 3 + 25·n bytes of the input.
#![no_main]

use libfuzzer_sys::fuzz_target;
use ridx::extension::Extension;
use ridx::{DecodeError, MESSAGE_SIZE, MessagePack, PackMode};

/// The re-encoded pack equals the input's first 3 + 25·n bytes; slots past
/// the end of a truncated input are zero-filled.
fn re_encodes(pack: &MessagePack, data: &[u8]) {
    let encoded = pack.encode();
    let encoded = encoded.as_bytes();
    assert_eq!(encoded.len(), 3 + MESSAGE_SIZE * pack.len());
    let n = encoded.len().min(data.len());
    assert_eq!(&encoded[..n], &data[..n]);
    assert!(encoded[n..].iter().all(|&b| b == 0));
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
        // Inside a strict pack only an Authentication page 0 (its limits) and a
        // Self-ID marked as the extension whose body breaks a rule may fail on
        // their own: both are reported in their entry, the pack is accepted.
        for (index, error) in pack.errors() {
            let bytes = pack.entry(index).unwrap().bytes();
            match error {
                DecodeError::OutOfRange { .. } => assert_eq!(bytes[0] >> 4, 0x2, "{index}: {error:?}"),
                DecodeError::BadExtension { .. } => assert!(Extension::is_marked(&bytes), "{index}: {error:?}"),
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
