//! DRIP Wrapper (RFC 9575 §4.3, SAM Type 0x02): the UA signs whole F3411
//! messages. Its evidence ([`super::evidence`]) is 1 to 4 messages of 25
//! octets, "in Message Type order", none an Authentication (0x2) or a
//! Message Pack (0xF); so its length is `89 + 25·n`.
//!
//! Over extended transports (§4.3.2) the evidence is left out: the Wrapper
//! travels in the Message Pack with the messages it signs, "the receiver
//! must concatenate all the messages in the Message Pack (excluding
//! Authentication Message found in the same Message Pack) in Message Type
//! order" to rebuild it. Its length is then 89 ([`Wrapper::is_extended`]).

use alloc::vec::Vec;

use ed25519_dalek::{SigningKey, VerifyingKey};

use super::evidence::{self, SignedEvidence};
use super::{DET_LEN, DripError, SAM_DRIP_WRAPPER};
use crate::MESSAGE_SIZE;

/// Most messages a Wrapper holds.
pub const MAX_WRAPPED: usize = 4;

/// A parsed DRIP Wrapper (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Wrapper<'a> {
    /// The signed structure; its evidence is the wrapped messages.
    pub signed: SignedEvidence<'a>,
}

impl<'a> Wrapper<'a> {
    /// Parses assembled authentication data of SAM Type 0x02.
    pub fn parse(data: &'a [u8]) -> Result<Self, DripError> {
        let (&sam, body) = data.split_first().ok_or(DripError::BadLength { length: 0, expected: "89 + 25·n" })?;
        if sam != SAM_DRIP_WRAPPER {
            return Err(DripError::WrongSam { found: sam, expected: SAM_DRIP_WRAPPER });
        }
        let signed = SignedEvidence::parse(body)?;
        let bad = DripError::BadLength { length: data.len(), expected: "89 + 25·n, n = 0..=4" };
        // §4.3.1: "if (wrapperLength MOD 25) != 0 { return DECODE_FAILURE }".
        if signed.evidence.len() % MESSAGE_SIZE != 0 || signed.evidence.len() / MESSAGE_SIZE > MAX_WRAPPED {
            return Err(bad);
        }
        Ok(Wrapper { signed })
    }

    /// Whether this is the extended-transport form (no wrapped messages).
    pub fn is_extended(&self) -> bool {
        self.signed.evidence.is_empty()
    }

    /// The wrapped messages, 25 octets each.
    pub fn wrapped(&self) -> impl Iterator<Item = &'a [u8; MESSAGE_SIZE]> {
        self.signed.evidence.as_chunks::<MESSAGE_SIZE>().0.iter()
    }

    /// Verifies a Wrapper that carries its messages.
    pub fn verify(&self, key: &VerifyingKey) -> bool {
        !self.is_extended() && self.signed.verify(key)
    }

    /// Verifies the extended-transport form against the messages of the
    /// Message Pack it came in (any order; Authentication pages are left
    /// out, the rest concatenated in Message Type order).
    pub fn verify_over_pack(&self, key: &VerifyingKey, pack: &[[u8; MESSAGE_SIZE]]) -> bool {
        self.is_extended() && self.signed.verify_with(key, &pack_evidence(pack))
    }
}

/// The messages of a pack as the extended Wrapper signs them: without
/// Authentication messages, in Message Type order (stable: two Basic IDs
/// keep their order in the pack).
pub fn pack_evidence(pack: &[[u8; MESSAGE_SIZE]]) -> Vec<u8> {
    let mut messages: Vec<&[u8; MESSAGE_SIZE]> = pack.iter().filter(|m| m[0] >> 4 != 0x2).collect();
    messages.sort_by_key(|m| m[0] >> 4);
    messages.into_iter().flatten().copied().collect()
}

/// The authentication data of a DRIP Wrapper over `messages` (1..=4),
/// signed with `key`: what an aircraft sends (for tests and test traffic; a
/// receiver never signs).
pub fn sign_wrapper(
    key: &SigningKey,
    vnb: u32,
    vna: u32,
    messages: &[[u8; MESSAGE_SIZE]],
    det: &[u8; DET_LEN],
) -> Vec<u8> {
    let flat: Vec<u8> = messages.iter().flatten().copied().collect();
    evidence::sign(key, SAM_DRIP_WRAPPER, vnb, vna, &flat, &flat, det)
}

/// The extended-transport Wrapper over the other messages of its pack.
pub fn sign_extended_wrapper(
    key: &SigningKey,
    vnb: u32,
    vna: u32,
    pack: &[[u8; MESSAGE_SIZE]],
    det: &[u8; DET_LEN],
) -> Vec<u8> {
    evidence::sign(key, SAM_DRIP_WRAPPER, vnb, vna, &pack_evidence(pack), &[], det)
}
