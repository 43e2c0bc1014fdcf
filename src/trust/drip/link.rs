//! DRIP Link (RFC 9575 §4.2, SAM Type 0x01): a Broadcast Endorsement, a
//! parent (the HDA of a UA, the RAA of an HDA, …) vouching for a child's
//! DET and Host Identity.
//!
//! | octets (after the SAM Type) | field |
//! |---|---|
//! | 0–3 | VNB by the parent, seconds since 2019 |
//! | 4–7 | VNA by the parent |
//! | 8–23 | DET of the child |
//! | 24–55 | HI of the child (Ed25519 public key) |
//! | 56–71 | DET of the parent |
//! | 72–135 | signature by the parent over octets 0–71 |
//!
//! The RFC's Appendix B example sends its Link with SAM Type 0x04 (DRIP
//! Frame) instead: the octets are those of a Frame whose evidence is the
//! child's DET and HI, signed by the parent. A Frame of exactly that shape
//! whose child DET is the ORCHID hash of the child HI (the Frame Type would
//! be 0x20, the DET's first octet, which no Frame Type is) is read as a Link.

use alloc::vec::Vec;

use ed25519_dalek::{Signature, Signer, SigningKey, VerifyingKey};

use super::det::{self, HI_LEN};
use super::{DET_LEN, DripError, SAM_DRIP_FRAME, SAM_DRIP_LINK, SIGNATURE_LEN};

/// Length of a Link's authentication data, the SAM Type included.
pub const LINK_LEN: usize = 1 + 8 + DET_LEN + HI_LEN + DET_LEN + SIGNATURE_LEN;

/// Octet offsets after the SAM Type.
mod field {
    use core::ops::Range;
    pub const VNB: Range<usize> = 0..4;
    pub const VNA: Range<usize> = 4..8;
    pub const CHILD_DET: Range<usize> = 8..24;
    pub const CHILD_HI: Range<usize> = 24..56;
    pub const PARENT_DET: Range<usize> = 56..72;
    pub const SIGNED: Range<usize> = 0..72;
    pub const SIGNATURE: Range<usize> = 72..136;
}

/// A parsed DRIP Link (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Link {
    /// The SAM Type it came with: 0x01, or 0x04 as in the RFC's example.
    pub sam: u8,
    /// Valid Not Before by the parent.
    pub valid_not_before: u32,
    /// Valid Not After by the parent.
    pub valid_not_after: u32,
    /// The child's DET.
    pub child_det: [u8; DET_LEN],
    /// The child's Host Identity.
    pub child_hi: [u8; HI_LEN],
    /// The parent's DET.
    pub parent_det: [u8; DET_LEN],
    /// The parent's signature.
    pub signature: [u8; SIGNATURE_LEN],
    signed: [u8; 72],
}

fn array<const N: usize>(body: &[u8], range: core::ops::Range<usize>) -> [u8; N] {
    let mut out = [0u8; N];
    if let Some(src) = body.get(range) {
        out.copy_from_slice(src);
    }
    out
}

impl Link {
    /// Parses assembled authentication data of SAM Type 0x01, or a Frame
    /// (0x04) of a Link's shape (module docs).
    pub fn parse(data: &[u8]) -> Result<Self, DripError> {
        let (&sam, body) = data.split_first().ok_or(DripError::BadLength { length: 0, expected: "137" })?;
        if sam != SAM_DRIP_LINK && sam != SAM_DRIP_FRAME {
            return Err(DripError::WrongSam { found: sam, expected: SAM_DRIP_LINK });
        }
        if data.len() != LINK_LEN {
            return Err(DripError::BadLength { length: data.len(), expected: "137" });
        }
        let link = Link {
            sam,
            valid_not_before: u32::from_le_bytes(array(body, field::VNB)),
            valid_not_after: u32::from_le_bytes(array(body, field::VNA)),
            child_det: array(body, field::CHILD_DET),
            child_hi: array(body, field::CHILD_HI),
            parent_det: array(body, field::PARENT_DET),
            signature: array(body, field::SIGNATURE),
            signed: array(body, field::SIGNED),
        };
        if sam == SAM_DRIP_FRAME && !link.child_binds() {
            return Err(DripError::WrongSam { found: sam, expected: SAM_DRIP_LINK });
        }
        Ok(link)
    }

    /// Whether the child's DET is the ORCHID hash of the child's HI (RFC 9374).
    pub fn child_binds(&self) -> bool {
        det::binds(&self.child_det, &self.child_hi)
    }

    /// The child's key, if the HI is a valid Ed25519 point.
    pub fn child_key(&self) -> Option<VerifyingKey> {
        VerifyingKey::from_bytes(&self.child_hi).ok()
    }

    /// Verifies the parent's signature with the parent's key.
    pub fn verify(&self, parent: &VerifyingKey) -> bool {
        parent.verify_strict(&self.signed, &Signature::from_bytes(&self.signature)).is_ok()
    }
}

/// A Broadcast Endorsement of `child_hi` (under `child_det`) by the parent
/// holding `parent_key`, SAM Type 0x01. For tests and test traffic.
pub fn sign_link(
    parent_key: &SigningKey,
    vnb: u32,
    vna: u32,
    child_det: &[u8; DET_LEN],
    child_hi: &[u8; HI_LEN],
    parent_det: &[u8; DET_LEN],
) -> Vec<u8> {
    let mut signed = Vec::with_capacity(72);
    signed.extend_from_slice(&vnb.to_le_bytes());
    signed.extend_from_slice(&vna.to_le_bytes());
    signed.extend_from_slice(child_det);
    signed.extend_from_slice(child_hi);
    signed.extend_from_slice(parent_det);
    let signature = parent_key.sign(&signed);
    let mut out = alloc::vec![SAM_DRIP_LINK];
    out.extend_from_slice(&signed);
    out.extend_from_slice(&signature.to_bytes());
    out
}
