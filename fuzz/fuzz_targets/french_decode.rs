//! French TLVs on arbitrary bytes: never panics; whatever decodes encodes to
//! bytes that decode to the same fields, and to its encoded length.
#![no_main]

use libfuzzer_sys::fuzz_target;
use ridx::french::{FrenchRemoteId, UnknownTlvs};

fuzz_target!(|data: &[u8]| {
    let Ok(decoded) = FrenchRemoteId::decode(data) else { return };
    let mut out = vec![0u8; decoded.encoded_len()];
    let n = decoded.encode(&mut out).expect("a decoded beacon encodes");
    assert_eq!(n, out.len());
    let again = FrenchRemoteId::decode(&out).expect("what ridx writes decodes");
    assert_eq!(FrenchRemoteId { unknown: UnknownTlvs::NONE, ..again }, FrenchRemoteId { unknown: UnknownTlvs::NONE, ..decoded });
    let _ = decoded.as_f3411().messages().count();
});
