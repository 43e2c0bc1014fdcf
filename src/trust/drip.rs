//! DRIP authentication (IETF RFC 9575) verified with Ed25519 (feature `drip`).
//!
//! What is implemented, exactly: the **DRIP Wrapper** (RFC 9575 §4.3, SAM
//! Type 0x02) carried in an F3411 Authentication message of Authentication
//! Type 5, *Specific Authentication Method*, assembled from its pages by the
//! tracker ([`Aircraft::authentication`]). The assembled authentication data
//! (page 0's 17 octets, then 23 per page, cut to page 0's Length) is:
//!
//! | octets | field |
//! |---|---|
//! | 0 | SAM Type, 0x02 (DRIP Wrapper) |
//! | 1–4 | Valid Not Before, seconds since 2019-01-01T00:00:00Z, least significant octet first |
//! | 5–8 | Valid Not After, likewise |
//! | 9 .. 9+25n | n = 0..=4 wrapped F3411 messages, 25 octets each |
//! | +16 | DET of the UA (RFC 9374 HHIT, 16 octets) |
//! | +64 | Ed25519 signature by the UA's key |
//!
//! so its Length is `89 + 25·n`. The signature is over `Valid Not Before ‖
//! Valid Not After ‖ wrapped messages ‖ DET` (RFC 9575 §4.1's UA-signed
//! evidence, the SAM Type octet not included), Ed25519 per RFC 8032, verified
//! strictly (`verify_strict`: no small-order keys, canonical signatures).
//!
//! Not implemented: DRIP Link (0x01; a receiver learns the UA's key from
//! it, here from the trusted key file instead), Manifest (0x03), Frame
//! (0x04), the `n = 0` Wrapper of extended transports (its signature covers
//! the Message Pack it travels in, which the tracker does not keep), and
//! forward error correction pages.
//!
//! A receiver trusts a key per DET ([`TrustedKeys`]). The verdict:
//! - the Wrapper's DET has a trusted key and the signature verifies: valid;
//!   it **covers the claims** when the wrapped messages include the
//!   aircraft's latest Location, byte for byte, and its latest uNMAC
//!   extension if it has one; when the receive time is an absolute time
//!   (after 2019) within Valid Not Before ..= Valid Not After; and when the
//!   aircraft's Specific Session ID, if it sends a DRIP one (type 1), names
//!   the same DET;
//! - the DET has a trusted key and the signature does not verify: invalid
//!   (the aircraft is `spoofed`);
//! - no trusted key for the DET, another SAM type, or a malformed Wrapper:
//!   nothing is concluded.
//!
//! Key file ([`TrustedKeys::parse`]): one key per line, `DET-hex
//! public-key-hex` (32 and 64 hex digits), `#` starts a comment, blank lines
//! are ignored.

use alloc::vec::Vec;

use ed25519_dalek::{Signature, Signer};
/// The key types, for key files and for signing test traffic.
pub use ed25519_dalek::{SigningKey, VerifyingKey};

use crate::tracker::Aircraft;
use crate::{AuthType, IdType};

/// SAM Type of the DRIP Wrapper (RFC 9575 §4.3).
pub const SAM_DRIP_WRAPPER: u8 = 0x02;
/// Length of a DET (octets).
pub const DET_LEN: usize = 16;
/// Length of an Ed25519 signature (octets).
pub const SIGNATURE_LEN: usize = 64;
/// Most messages a Wrapper holds.
pub const MAX_WRAPPED: usize = 4;
/// Seconds from the Unix epoch to 2019-01-01T00:00:00Z, the F3411 epoch.
pub const EPOCH_2019_UNIX_S: f64 = 1_546_300_800.0;
/// Specific Session ID type of IETF DRIP (first UAS ID octet of ID type 4).
pub const SESSION_ID_TYPE_DRIP: u8 = 1;

/// Why a Wrapper or a key file did not parse.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum DripError {
    /// The SAM Type is not the Wrapper's.
    #[error("SAM type {0:#04x} is not a DRIP Wrapper (0x02)")]
    NotWrapper(u8),
    /// The data length is not `89 + 25·n` with `n` in 1..=4.
    #[error("DRIP Wrapper length {0} is not 89 + 25·n, n = 1..=4")]
    BadLength(usize),
    /// A key file line that is not `DET-hex key-hex`.
    #[error("key file line {line}: {problem}")]
    KeyLine {
        /// 1-based line number.
        line: usize,
        /// What is wrong.
        problem: &'static str,
    },
}

/// A parsed DRIP Wrapper (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Wrapper<'a> {
    /// Valid Not Before, seconds since 2019.
    pub valid_not_before: u32,
    /// Valid Not After, seconds since 2019.
    pub valid_not_after: u32,
    /// The wrapped messages, 25 octets each.
    pub messages: &'a [u8],
    /// The UA's DET.
    pub det: [u8; DET_LEN],
    /// The UA's signature.
    pub signature: [u8; SIGNATURE_LEN],
}

impl<'a> Wrapper<'a> {
    /// Parses assembled authentication data of SAM Type 0x02.
    pub fn parse(data: &'a [u8]) -> Result<Self, DripError> {
        let (&sam, rest) = data.split_first().ok_or(DripError::BadLength(0))?;
        if sam != SAM_DRIP_WRAPPER {
            return Err(DripError::NotWrapper(sam));
        }
        let wrapped =
            data.len().checked_sub(1 + 8 + DET_LEN + SIGNATURE_LEN).ok_or(DripError::BadLength(data.len()))?;
        if wrapped == 0 || wrapped % 25 != 0 || wrapped / 25 > MAX_WRAPPED {
            return Err(DripError::BadLength(data.len()));
        }
        let u32_at = |at: usize| -> Result<u32, DripError> {
            let bytes: [u8; 4] =
                rest.get(at..at + 4).and_then(|b| b.try_into().ok()).ok_or(DripError::BadLength(data.len()))?;
            Ok(u32::from_le_bytes(bytes))
        };
        let messages = rest.get(8..8 + wrapped).ok_or(DripError::BadLength(data.len()))?;
        let det = rest
            .get(8 + wrapped..8 + wrapped + DET_LEN)
            .and_then(|b| b.try_into().ok())
            .ok_or(DripError::BadLength(data.len()))?;
        let signature = rest
            .get(8 + wrapped + DET_LEN..)
            .and_then(|b| b.try_into().ok())
            .ok_or(DripError::BadLength(data.len()))?;
        Ok(Wrapper { valid_not_before: u32_at(0)?, valid_not_after: u32_at(4)?, messages, det, signature })
    }

    /// The bytes the signature covers: VNB ‖ VNA ‖ messages ‖ DET.
    pub fn signed_bytes(&self) -> Vec<u8> {
        signed_bytes(self.valid_not_before, self.valid_not_after, self.messages, &self.det)
    }

    /// The wrapped messages, 25 octets each.
    pub fn wrapped(&self) -> impl Iterator<Item = &'a [u8; 25]> {
        self.messages.as_chunks::<25>().0.iter()
    }
}

fn signed_bytes(vnb: u32, vna: u32, messages: &[u8], det: &[u8; DET_LEN]) -> Vec<u8> {
    let mut out = Vec::with_capacity(8 + messages.len() + DET_LEN);
    out.extend_from_slice(&vnb.to_le_bytes());
    out.extend_from_slice(&vna.to_le_bytes());
    out.extend_from_slice(messages);
    out.extend_from_slice(det);
    out
}

/// The authentication data of a DRIP Wrapper over `messages` (1..=4 of
/// them), signed with `key`: what an aircraft sends (for tests and the
/// spoof corpus; a receiver never signs).
pub fn sign_wrapper(key: &SigningKey, vnb: u32, vna: u32, messages: &[[u8; 25]], det: &[u8; DET_LEN]) -> Vec<u8> {
    let flat: Vec<u8> = messages.iter().flatten().copied().collect();
    let signature = key.sign(&signed_bytes(vnb, vna, &flat, det));
    let mut out = alloc::vec![SAM_DRIP_WRAPPER];
    out.extend_from_slice(&vnb.to_le_bytes());
    out.extend_from_slice(&vna.to_le_bytes());
    out.extend_from_slice(&flat);
    out.extend_from_slice(det);
    out.extend_from_slice(&signature.to_bytes());
    out
}

/// The public keys a receiver trusts, by DET.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct TrustedKeys {
    keys: Vec<([u8; DET_LEN], VerifyingKey)>,
}

fn hex_nibble(c: u8) -> Option<u8> {
    match c {
        b'0'..=b'9' => Some(c - b'0'),
        b'a'..=b'f' => Some(c - b'a' + 10),
        b'A'..=b'F' => Some(c - b'A' + 10),
        _ => None,
    }
}

fn hex_array<const N: usize>(text: &str) -> Option<[u8; N]> {
    let bytes = text.as_bytes();
    if bytes.len() != 2 * N {
        return None;
    }
    let mut out = [0u8; N];
    for (slot, pair) in out.iter_mut().zip(bytes.chunks_exact(2)) {
        let [high, low] = pair else { return None };
        *slot = hex_nibble(*high)? << 4 | hex_nibble(*low)?;
    }
    Some(out)
}

impl TrustedKeys {
    /// No keys.
    pub fn new() -> Self {
        Self::default()
    }

    /// Trusts `key` for `det` (replacing an earlier key for it).
    pub fn insert(&mut self, det: [u8; DET_LEN], key: VerifyingKey) {
        self.keys.retain(|(d, _)| *d != det);
        self.keys.push((det, key));
    }

    /// The key trusted for `det`.
    pub fn get(&self, det: &[u8; DET_LEN]) -> Option<&VerifyingKey> {
        self.keys.iter().find(|(d, _)| d == det).map(|(_, k)| k)
    }

    /// Number of keys.
    pub fn len(&self) -> usize {
        self.keys.len()
    }

    /// No keys.
    pub fn is_empty(&self) -> bool {
        self.keys.is_empty()
    }

    /// Parses a key file (module docs).
    pub fn parse(text: &str) -> Result<Self, DripError> {
        let mut keys = TrustedKeys::new();
        for (number, line) in text.lines().enumerate() {
            let line = line.split('#').next().unwrap_or("").trim();
            if line.is_empty() {
                continue;
            }
            let problem = |problem| DripError::KeyLine { line: number + 1, problem };
            let mut fields = line.split_whitespace();
            let (Some(det), Some(key), None) = (fields.next(), fields.next(), fields.next()) else {
                return Err(problem("expected two fields: DET (32 hex digits) and public key (64 hex digits)"));
            };
            let det = hex_array::<DET_LEN>(det).ok_or_else(|| problem("DET is not 32 hex digits"))?;
            let key = hex_array::<32>(key).ok_or_else(|| problem("public key is not 64 hex digits"))?;
            let key = VerifyingKey::from_bytes(&key).map_err(|_| problem("public key is not a valid Ed25519 point"))?;
            keys.insert(det, key);
        }
        Ok(keys)
    }
}

/// What the aircraft's authentication showed (module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AuthCheck {
    /// A trusted key's signature verifies.
    Valid {
        /// It covers the latest claims (module docs).
        covers_claims: bool,
        /// Receive time of the newest page.
        time: f64,
    },
    /// A trusted key's signature does not verify: forged.
    Invalid {
        /// Receive time of the newest page.
        time: f64,
    },
}

/// Verifies the aircraft's assembled authentication against `keys` (module docs).
pub fn check(aircraft: &Aircraft, keys: &TrustedKeys) -> Option<AuthCheck> {
    let auth = aircraft.authentication()?;
    if auth.auth_type != AuthType::SPECIFIC_AUTHENTICATION {
        return None;
    }
    let wrapper = Wrapper::parse(&auth.data).ok()?;
    let key = keys.get(&wrapper.det)?;
    let time = aircraft.latest(crate::MessageType::Authentication).map_or(0.0, |r| r.time);
    let signature = Signature::from_bytes(&wrapper.signature);
    if key.verify_strict(&wrapper.signed_bytes(), &signature).is_err() {
        return Some(AuthCheck::Invalid { time });
    }
    let wraps = |bytes: &[u8; 25]| wrapper.wrapped().any(|m| m == bytes);
    let location_covered = aircraft.location().is_some_and(|(l, _)| wraps(l.as_bytes()));
    let extension_covered = aircraft.latest_extension().is_none_or(|r| wraps(&r.message.encode()));
    let in_window = time.partial_cmp(&EPOCH_2019_UNIX_S) != Some(core::cmp::Ordering::Greater) || {
        let since_2019 = time - EPOCH_2019_UNIX_S;
        f64::from(wrapper.valid_not_before) <= since_2019 && since_2019 <= f64::from(wrapper.valid_not_after)
    };
    let session_id_matches = aircraft.basic_ids().all(|(b, _)| {
        let id = b.uas_id().0;
        b.id_type() != IdType::SPECIFIC_SESSION_ID
            || id.first() != Some(&SESSION_ID_TYPE_DRIP)
            || id.get(1..1 + DET_LEN) == Some(&wrapper.det[..])
    });
    Some(AuthCheck::Valid {
        covers_claims: location_covered && extension_covered && in_window && session_id_matches,
        time,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrapper_round_trip_and_key_file() {
        let key = SigningKey::from_bytes(&[7; 32]);
        let det = [0x20, 0x01, 0x00, 0x30, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12];
        let messages = [[0x12; 25], [0x02; 25]];
        let data = sign_wrapper(&key, 100, 200, &messages, &det);
        assert_eq!(data.len(), 89 + 50);
        let wrapper = Wrapper::parse(&data).unwrap();
        assert_eq!((wrapper.valid_not_before, wrapper.valid_not_after, wrapper.det), (100, 200, det));
        assert_eq!(wrapper.wrapped().count(), 2);
        let signature = Signature::from_bytes(&wrapper.signature);
        assert!(key.verifying_key().verify_strict(&wrapper.signed_bytes(), &signature).is_ok());
        let mut forged = data.clone();
        forged[10] ^= 1;
        let wrapper = Wrapper::parse(&forged).unwrap();
        let signature = Signature::from_bytes(&wrapper.signature);
        assert!(key.verifying_key().verify_strict(&wrapper.signed_bytes(), &signature).is_err());
        assert_eq!(Wrapper::parse(&data[..100]), Err(DripError::BadLength(100)));
        assert_eq!(Wrapper::parse(&[1]), Err(DripError::NotWrapper(1)));

        let hex = |b: &[u8]| b.iter().map(|x| alloc::format!("{x:02x}")).collect::<alloc::string::String>();
        let file = alloc::format!("# keys\n\n{} {}  # the test UA\n", hex(&det), hex(key.verifying_key().as_bytes()));
        let keys = TrustedKeys::parse(&file).unwrap();
        assert_eq!(keys.get(&det), Some(&key.verifying_key()));
        assert_eq!(
            TrustedKeys::parse("00 11"),
            Err(DripError::KeyLine { line: 1, problem: "DET is not 32 hex digits" })
        );
        assert!(matches!(TrustedKeys::parse("x"), Err(DripError::KeyLine { line: 1, .. })));
    }
}
