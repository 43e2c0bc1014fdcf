//! DRIP Manifest (RFC 9575 §4.4, SAM Type 0x03): the UA signs 8-octet
//! hashes of messages it sent before. Its evidence ([`super::evidence`]):
//!
//! | octets | field |
//! |---|---|
//! | 0–7 | Previous Manifest Hash (a random nonce in the first Manifest) |
//! | 8–15 | Current Manifest Hash |
//! | 16 .. 16+8h | h = 1..=12 message hashes |
//!
//! A hash is `cSHAKE128(message, 64, "", "Remote ID Auth Hash")` (§4.4.3)
//! over a whole 25-octet message; over extended transports over the whole
//! Message Pack.
//!
//! Two places where the RFC's text and its Appendix B example disagree
//! (both readings are accepted, `spec/trust.md` §5):
//! - **Current Manifest Hash coverage.** The text computes it over
//!   `Previous ‖ 0⁸ ‖ message hashes` with a DRIP Link's hash left out; the
//!   example computes it over every hash after the Current one, the Link's
//!   included ([`CurrentHashCoverage`]). A valid signature covers every hash
//!   either way; this hash only chains Manifests.
//! - **Hash of a paged message (a Link).** The text hashes the concatenated
//!   pages of a paged message ([`paged_hash`]); the example hashes the
//!   Link's authentication data without its SAM Type octet ([`link_hash`]).

use alloc::vec::Vec;

use ed25519_dalek::{SigningKey, VerifyingKey};
use sha3::digest::{ExtendableOutput, Update, XofReader};
use sha3::{CShake128, CShake128Core};

use super::evidence::{self, SignedEvidence};
use super::{DET_LEN, DripError, SAM_DRIP_MANIFEST};

/// Length of a Manifest hash.
pub const HASH_LEN: usize = 8;
/// Most message hashes: (112 − 16) / 8.
pub const MAX_HASHES: usize = 12;
/// The cSHAKE128 customisation string of the Manifest hash (§4.4.3).
pub const HASH_CUSTOMIZATION: &[u8] = b"Remote ID Auth Hash";

/// Octet offsets in the Manifest's evidence.
mod field {
    use core::ops::Range;
    pub const PREVIOUS: Range<usize> = 0..8;
    pub const CURRENT: Range<usize> = 8..16;
    pub const HASHES_START: usize = 16;
}

/// `cSHAKE128(parts, 64, "", "Remote ID Auth Hash")`.
fn hash_parts(parts: &[&[u8]]) -> [u8; HASH_LEN] {
    let mut hasher = CShake128::from_core(CShake128Core::new(HASH_CUSTOMIZATION));
    for part in parts {
        hasher.update(part);
    }
    let mut out = [0u8; HASH_LEN];
    hasher.finalize_xof().read(&mut out);
    out
}

/// The Manifest hash of one message (25 octets) or one Message Pack.
pub fn message_hash(message: &[u8]) -> [u8; HASH_LEN] {
    hash_parts(&[message])
}

/// The text's hash of a paged message: its pages (25 octets each, as sent)
/// concatenated.
pub fn paged_hash(pages: &[[u8; 25]]) -> [u8; HASH_LEN] {
    let flat: Vec<u8> = pages.iter().flatten().copied().collect();
    hash_parts(&[&flat])
}

/// The example's hash of a DRIP Link: its authentication data (as
/// assembled, cut to page 0's Length) without the SAM Type octet.
pub fn link_hash(link_data: &[u8]) -> [u8; HASH_LEN] {
    hash_parts(&[link_data.get(1..).unwrap_or(&[])])
}

/// Which hashes the Current Manifest Hash covers (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CurrentHashCoverage {
    /// Every hash after the Current one (the RFC's Appendix B example).
    AllHashes,
    /// The message hashes after the first one, a leading Link hash left out
    /// (the RFC's text, §4.4.3 step 4, when a Link hash leads the list).
    WithoutLeadingLinkHash,
}

/// A parsed DRIP Manifest (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Manifest<'a> {
    /// The signed structure; its evidence is the hashes.
    pub signed: SignedEvidence<'a>,
}

impl<'a> Manifest<'a> {
    /// Parses assembled authentication data of SAM Type 0x03.
    pub fn parse(data: &'a [u8]) -> Result<Self, DripError> {
        let (&sam, body) = data.split_first().ok_or(DripError::BadLength { length: 0, expected: "105 + 8·h" })?;
        if sam != SAM_DRIP_MANIFEST {
            return Err(DripError::WrongSam { found: sam, expected: SAM_DRIP_MANIFEST });
        }
        let signed = SignedEvidence::parse(body)?;
        let length = signed.evidence.len();
        // §4.4.1: "if (manifestLength MOD hashLength) != 0 { return DECODE_FAILURE }".
        if length % HASH_LEN != 0 || length < field::HASHES_START + HASH_LEN {
            return Err(DripError::BadLength { length: data.len(), expected: "105 + 8·h, h = 1..=12" });
        }
        Ok(Manifest { signed })
    }

    /// The Previous Manifest Hash.
    pub fn previous(&self) -> &'a [u8] {
        &self.signed.evidence[field::PREVIOUS]
    }

    /// The Current Manifest Hash.
    pub fn current(&self) -> &'a [u8] {
        &self.signed.evidence[field::CURRENT]
    }

    /// The hashes after the Current Manifest Hash.
    pub fn hashes(&self) -> impl Iterator<Item = &'a [u8; HASH_LEN]> {
        self.signed.evidence[field::HASHES_START..].as_chunks::<HASH_LEN>().0.iter()
    }

    /// Whether `hash` is among the hashes.
    pub fn contains(&self, hash: &[u8; HASH_LEN]) -> bool {
        self.hashes().any(|h| h == hash)
    }

    /// Which reading the Current Manifest Hash follows, if either.
    pub fn current_hash_coverage(&self) -> Option<CurrentHashCoverage> {
        let evidence = self.signed.evidence;
        let zero = [0u8; HASH_LEN];
        let rest = &evidence[field::HASHES_START..];
        if hash_parts(&[self.previous(), &zero, rest]) == self.current() {
            return Some(CurrentHashCoverage::AllHashes);
        }
        let after_link = rest.get(HASH_LEN..).unwrap_or(&[]);
        (hash_parts(&[self.previous(), &zero, after_link]) == self.current())
            .then_some(CurrentHashCoverage::WithoutLeadingLinkHash)
    }

    /// Verifies the UA's signature.
    pub fn verify(&self, key: &VerifyingKey) -> bool {
        self.signed.verify(key)
    }
}

/// The authentication data of a DRIP Manifest over `hashes` (1..=12),
/// chained to `previous`, its Current Manifest Hash computed as `coverage`
/// says. A transmitter's operation, for tests and test traffic.
pub fn sign_manifest(
    key: &SigningKey,
    vnb: u32,
    vna: u32,
    previous: [u8; HASH_LEN],
    hashes: &[[u8; HASH_LEN]],
    coverage: CurrentHashCoverage,
    det: &[u8; DET_LEN],
) -> Vec<u8> {
    let flat: Vec<u8> = hashes.iter().flatten().copied().collect();
    let covered = match coverage {
        CurrentHashCoverage::AllHashes => &flat[..],
        CurrentHashCoverage::WithoutLeadingLinkHash => flat.get(HASH_LEN..).unwrap_or(&[]),
    };
    let current = hash_parts(&[&previous, &[0u8; HASH_LEN], covered]);
    let mut evidence = Vec::with_capacity(16 + flat.len());
    evidence.extend_from_slice(&previous);
    evidence.extend_from_slice(&current);
    evidence.extend_from_slice(&flat);
    evidence::sign(key, SAM_DRIP_MANIFEST, vnb, vna, &evidence, &evidence, det)
}
