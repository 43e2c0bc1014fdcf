//! DRIP Entity Tags (RFC 9374): the DET of a Host Identity, and the check
//! that a DET is the ORCHID hash of the HI it is paired with.
//!
//! | bits | field |
//! |---|---|
//! | 0–27 | prefix `2001:30::/28` |
//! | 28–41 | RAA (Registered Assigning Authority, 14 bits) |
//! | 42–55 | HDA (HHIT Domain Authority, 14 bits) |
//! | 56–63 | HHIT Suite ID (OGA ID; 5 = Ed25519 with cSHAKE128) |
//! | 64–127 | ORCHID hash |
//!
//! RFC 9374 §3.5 (ORCHID, RFC 7343 with the HHIT context): the hash is
//! cSHAKE128 over `prefix ‖ HID ‖ OGA ID ‖ HI` with the HHIT Context ID as
//! customisation string, 64 bits out.

use sha3::digest::{ExtendableOutput, Update, XofReader};
use sha3::{CShake128, CShake128Core};

use super::DET_LEN;

/// HHIT Suite ID of Ed25519 keys hashed with cSHAKE128 (RFC 9374 §8.5).
pub const SUITE_ED25519_CSHAKE128: u8 = 5;
/// Length of an Ed25519 Host Identity (octets).
pub const HI_LEN: usize = 32;
/// The HHIT ORCHID Context ID (RFC 9374 §3.5).
pub const HHIT_CONTEXT_ID: [u8; 16] =
    [0x00, 0xB5, 0xA6, 0x9C, 0x79, 0x5D, 0xF5, 0xD5, 0xF0, 0x08, 0x7F, 0x56, 0x84, 0x3F, 0x2C, 0x40];
/// The 28-bit DET prefix, 2001:30::/28, as the top of a u32.
const PREFIX: u32 = 0x2001_0030;

/// Octet offsets of a DET.
mod field {
    use core::ops::Range;
    /// Prefix, HID and Suite ID: the part the hash covers besides the HI.
    pub const HEAD: Range<usize> = 0..8;
    /// The Suite ID octet.
    pub const SUITE: usize = 7;
    /// The ORCHID hash.
    pub const HASH: Range<usize> = 8..16;
}

/// The ORCHID hash of `hi` under the DET head (prefix, HID, suite).
fn orchid_hash(head: &[u8], hi: &[u8]) -> [u8; 8] {
    let mut hasher = CShake128::from_core(CShake128Core::new(&HHIT_CONTEXT_ID));
    hasher.update(head);
    hasher.update(hi);
    let mut out = [0u8; 8];
    hasher.finalize_xof().read(&mut out);
    out
}

/// Whether `det` is the DET of the Ed25519 Host Identity `hi`: its prefix is
/// 2001:30::/28, its suite is 5 (Ed25519, cSHAKE128) and its last 64 bits
/// are the ORCHID hash of `hi` (RFC 9374 §3.5).
pub fn binds(det: &[u8; DET_LEN], hi: &[u8; HI_LEN]) -> bool {
    let prefix = u32::from_be_bytes([det[0], det[1], det[2], det[3]]) & 0xFFFF_FFF0;
    prefix == PREFIX
        && det[field::SUITE] == SUITE_ED25519_CSHAKE128
        && det[field::HASH] == orchid_hash(&det[field::HEAD], hi)
}

/// The DET of `hi` registered under `raa` and `hda` (each 14 bits; larger
/// values are cut to 14 bits).
pub fn det_of(raa: u16, hda: u16, hi: &[u8; HI_LEN]) -> [u8; DET_LEN] {
    let hid = (u64::from(raa & 0x3FFF) << 14) | u64::from(hda & 0x3FFF);
    let head = (u64::from(PREFIX >> 4) << 36) | (hid << 8) | u64::from(SUITE_ED25519_CSHAKE128);
    let mut det = [0u8; DET_LEN];
    det[field::HEAD].copy_from_slice(&head.to_be_bytes());
    let hash = orchid_hash(&det[field::HEAD], hi);
    det[field::HASH].copy_from_slice(&hash);
    det
}

/// The RAA and HDA of a DET.
pub fn hierarchy(det: &[u8; DET_LEN]) -> (u16, u16) {
    let head = u64::from_be_bytes([det[0], det[1], det[2], det[3], det[4], det[5], det[6], det[7]]);
    let hid = (head >> 8) & 0x0FFF_FFFF;
    ((hid >> 14) as u16, (hid & 0x3FFF) as u16)
}
