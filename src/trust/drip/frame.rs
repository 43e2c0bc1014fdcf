//! DRIP Frame (RFC 9575 §4.5, SAM Type 0x04): UA-signed evidence
//! ([`super::evidence`]) whose first octet is a Frame Type and whose rest
//! another specification defines. The RFC registers none (0x00 reserved,
//! 0xC0–0xFF experimental), so a receiver can verify a Frame's signature but
//! not read its content: a valid Frame proves the key is live, it never
//! covers a claim.

use alloc::vec::Vec;

use ed25519_dalek::{SigningKey, VerifyingKey};

use super::evidence::{self, SignedEvidence};
use super::{DET_LEN, DripError, SAM_DRIP_FRAME};

/// A parsed DRIP Frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Frame<'a> {
    /// The Frame Type.
    pub frame_type: u8,
    /// The Frame Evidence Data after the Frame Type.
    pub data: &'a [u8],
    /// The signed structure.
    pub signed: SignedEvidence<'a>,
}

impl<'a> Frame<'a> {
    /// Parses assembled authentication data of SAM Type 0x04.
    pub fn parse(data: &'a [u8]) -> Result<Self, DripError> {
        let (&sam, body) = data.split_first().ok_or(DripError::BadLength { length: 0, expected: "90 + frame data" })?;
        if sam != SAM_DRIP_FRAME {
            return Err(DripError::WrongSam { found: sam, expected: SAM_DRIP_FRAME });
        }
        let signed = SignedEvidence::parse(body)?;
        let (&frame_type, rest) = signed.evidence.split_first().ok_or(DripError::BadLength {
            length: data.len(),
            expected: "90 + frame data (a Frame Type octet at least)",
        })?;
        Ok(Frame { frame_type, data: rest, signed })
    }

    /// Verifies the UA's signature.
    pub fn verify(&self, key: &VerifyingKey) -> bool {
        self.signed.verify(key)
    }
}

/// A DRIP Frame of `frame_type` over `data`. For tests and test traffic.
pub fn sign_frame(key: &SigningKey, vnb: u32, vna: u32, frame_type: u8, data: &[u8], det: &[u8; DET_LEN]) -> Vec<u8> {
    let mut evidence = alloc::vec![frame_type];
    evidence.extend_from_slice(data);
    evidence::sign(key, SAM_DRIP_FRAME, vnb, vna, &evidence, &evidence, det)
}
