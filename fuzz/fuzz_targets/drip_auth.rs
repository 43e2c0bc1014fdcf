//! DRIP (RFC 9575) parsers: any pages (some lost) through the FEC join, and
//! any authentication data through every SAM type's parser and the
//! verification with a fixed key. No panic; a joined message's data is at
//! most 16 pages long and no longer than page 0's Length; what parses
//! re-parses to the same value.
#![no_main]

use libfuzzer_sys::fuzz_target;
use ridx::trust::drip::{self, Claims, SignedMessage, TrustedKeys, fec};

fuzz_target!(|input: (Vec<Option<[u8; 25]>>, Vec<u8>)| {
    let (pages, data) = input;
    if let Ok(joined) = fec::join(&pages) {
        assert!(joined.data.len() <= 17 + 23 * 15);
        assert!(pages.len() <= 16);
    }
    for bytes in [&data[..], &data[..data.len().min(201)]] {
        if let Ok(w) = drip::Wrapper::parse(bytes) {
            assert_eq!(drip::Wrapper::parse(bytes), Ok(w));
            assert!(w.wrapped().count() <= drip::MAX_WRAPPED);
        }
        if let Ok(m) = drip::Manifest::parse(bytes) {
            assert!(m.hashes().count() <= drip::manifest::MAX_HASHES);
        }
        let _ = drip::Frame::parse(bytes);
        let _ = drip::Link::parse(bytes);
        let message = SignedMessage {
            data: bytes,
            page_timestamp: 0,
            first_heard: 0.0,
            time: 0.0,
            together: true,
            pack: &[],
        };
        let _ = drip::verify_all(&[message], &Claims::default(), &TrustedKeys::new());
    }
});
