//! The Endorsement Structure for UA Signed Evidence (RFC 9575 §4.1), shared
//! by the Wrapper, the Manifest and the Frame: the SAM data after the SAM
//! Type octet.
//!
//! | octets | field |
//! |---|---|
//! | 0–3 | Valid Not Before (VNB), seconds since 2019-01-01T00:00:00Z, least significant octet first |
//! | 4–7 | Valid Not After (VNA), likewise |
//! | 8 .. 8+e | Evidence, e = 0..=112 octets (its meaning is the SAM type's) |
//! | +16 | DET of the UA (RFC 9374) |
//! | +64 | Ed25519 signature by the UA's key over every octet before it |
//!
//! "UA Signature: The UA private key MUST be used over all preceding fields
//! to generate the signature" — the SAM Type octet is not one of them.

use alloc::vec::Vec;

use ed25519_dalek::{Signature, Signer, SigningKey, VerifyingKey};

use super::{DET_LEN, DripError, SIGNATURE_LEN};

/// Octet offsets in the SAM data.
mod field {
    use core::ops::Range;
    pub const VNB: Range<usize> = 0..4;
    pub const VNA: Range<usize> = 4..8;
    pub const EVIDENCE_START: usize = 8;
}

/// Octets of the structure besides the evidence: VNB, VNA, DET, signature.
pub const FIXED_LEN: usize = 8 + DET_LEN + SIGNATURE_LEN;
/// Most evidence octets: the SAM data is at most 200 octets (RFC 9575 §3.2.3,
/// "`Length` ... MUST NOT exceed the value of 201", the SAM Type included).
pub const MAX_EVIDENCE: usize = 200 - FIXED_LEN;

/// A parsed UA-signed evidence structure (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SignedEvidence<'a> {
    /// Valid Not Before, seconds since 2019 (the text's reading; the RFC's
    /// own example counts from 1970, see [`super::Epoch`]).
    pub valid_not_before: u32,
    /// Valid Not After, likewise.
    pub valid_not_after: u32,
    /// The evidence octets.
    pub evidence: &'a [u8],
    /// The UA's DET.
    pub det: [u8; DET_LEN],
    /// The UA's signature.
    pub signature: [u8; SIGNATURE_LEN],
}

fn u32_at(body: &[u8], range: core::ops::Range<usize>) -> Option<u32> {
    Some(u32::from_le_bytes(body.get(range)?.try_into().ok()?))
}

impl<'a> SignedEvidence<'a> {
    /// Parses the SAM data after the SAM Type octet.
    pub fn parse(body: &'a [u8]) -> Result<Self, DripError> {
        let bad = || DripError::BadLength { length: body.len() + 1, expected: "89 + evidence, evidence at most 112" };
        let evidence_len = body.len().checked_sub(FIXED_LEN).ok_or_else(bad)?;
        if evidence_len > MAX_EVIDENCE {
            return Err(bad());
        }
        let det_at = field::EVIDENCE_START + evidence_len;
        let sig_at = det_at + DET_LEN;
        Ok(SignedEvidence {
            valid_not_before: u32_at(body, field::VNB).ok_or_else(bad)?,
            valid_not_after: u32_at(body, field::VNA).ok_or_else(bad)?,
            evidence: body.get(field::EVIDENCE_START..det_at).ok_or_else(bad)?,
            det: body.get(det_at..sig_at).and_then(|b| b.try_into().ok()).ok_or_else(bad)?,
            signature: body.get(sig_at..).and_then(|b| b.try_into().ok()).ok_or_else(bad)?,
        })
    }

    /// The signed octets: VNB ‖ VNA ‖ evidence ‖ DET.
    pub fn signed_bytes(&self) -> Vec<u8> {
        self.signed_bytes_with(self.evidence)
    }

    /// The signed octets with `evidence` in place of the carried evidence
    /// (the extended-transport Wrapper signs evidence it does not carry).
    pub fn signed_bytes_with(&self, evidence: &[u8]) -> Vec<u8> {
        signed_bytes(self.valid_not_before, self.valid_not_after, evidence, &self.det)
    }

    /// Whether the signature verifies under `key` (RFC 8032, strict: no
    /// small-order keys, canonical signatures only).
    pub fn verify(&self, key: &VerifyingKey) -> bool {
        self.verify_with(key, self.evidence)
    }

    /// Whether the signature over `evidence` in place of the carried one verifies.
    pub fn verify_with(&self, key: &VerifyingKey, evidence: &[u8]) -> bool {
        key.verify_strict(&self.signed_bytes_with(evidence), &Signature::from_bytes(&self.signature)).is_ok()
    }
}

pub(crate) fn signed_bytes(vnb: u32, vna: u32, evidence: &[u8], det: &[u8; DET_LEN]) -> Vec<u8> {
    let mut out = Vec::with_capacity(8 + evidence.len() + DET_LEN);
    out.extend_from_slice(&vnb.to_le_bytes());
    out.extend_from_slice(&vna.to_le_bytes());
    out.extend_from_slice(evidence);
    out.extend_from_slice(det);
    out
}

/// Authentication data of SAM type `sam`: the SAM Type octet, then the
/// structure over `signed_evidence`, carrying `carried` as its evidence
/// (the same octets, except for the extended-transport Wrapper, which
/// carries none). A transmitter's operation, for tests and test traffic.
pub(crate) fn sign(
    key: &SigningKey,
    sam: u8,
    vnb: u32,
    vna: u32,
    signed_evidence: &[u8],
    carried: &[u8],
    det: &[u8; DET_LEN],
) -> Vec<u8> {
    let signature = key.sign(&signed_bytes(vnb, vna, signed_evidence, det));
    let mut out = alloc::vec![sam];
    out.extend_from_slice(&vnb.to_le_bytes());
    out.extend_from_slice(&vna.to_le_bytes());
    out.extend_from_slice(carried);
    out.extend_from_slice(det);
    out.extend_from_slice(&signature.to_bytes());
    out
}
