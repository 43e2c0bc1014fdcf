//! DRIP authentication (IETF RFC 9575) verified with Ed25519 (feature `drip`).
//!
//! An F3411 Authentication message of type 5, *Specific Authentication
//! Method*, carries DRIP data: one SAM Type octet, then the SAM data. Every
//! DRIP SAM type is parsed and verified, one file each:
//!
//! | SAM Type | format | file | what a valid one shows |
//! |---|---|---|---|
//! | 0x01 | DRIP Link: a parent's Broadcast Endorsement of a child's DET and HI | [`link`] | the child key, if the parent is trusted |
//! | 0x02 | DRIP Wrapper: 1–4 whole messages (0 over extended transports) | [`wrapper`] | the wrapped messages |
//! | 0x03 | DRIP Manifest: hashes of messages sent before | [`manifest`] | the hashed messages |
//! | 0x04 | DRIP Frame: a Frame Type and data no registered type defines | [`frame`] | a live key only |
//!
//! Wrapper, Manifest and Frame share the UA-signed evidence structure
//! ([`evidence`]: VNB ‖ VNA ‖ evidence ‖ UA DET ‖ signature, the signature over
//! all but itself, the SAM Type octet unsigned). Pages are joined and a lost
//! page rebuilt by [`fec`]; DETs are checked against their Host Identity by
//! [`det`] (RFC 9374's ORCHID hash, cSHAKE128).
//!
//! # Keys
//!
//! A receiver trusts a key per DET ([`TrustedKeys`], from a key file whose
//! every entry must be the DET of its key, RFC 9374). A DRIP Link signed by a
//! trusted key, whose child DET is the ORCHID hash of the child HI, makes the
//! child's key usable for that aircraft too.
//!
//! # Verdict ([`check`])
//!
//! - a signature from a usable key verifies: valid; it **covers the claims**
//!   when the signed content includes the aircraft's latest Location (byte
//!   for byte in a Wrapper, its hash in a Manifest) and its latest uNMAC
//!   extension if it has one, when the validity window holds ([`window`]),
//!   and when the aircraft's DRIP Specific Session ID, if it sends one,
//!   names the signing DET (the DET is tied to the aircraft only so);
//! - a signature from a usable key does not verify over pages that provably
//!   belong together (one Message Pack, one contiguous burst, or a matching
//!   FEC parity page): invalid, the aircraft is `spoofed`;
//! - it does not verify over pages that may be mixed (from two messages, or
//!   one injected): a reception fault, a note, never a forgery;
//! - no usable key, or malformed data: nothing is concluded.

use alloc::vec::Vec;

/// The key types, for key files and for signing test traffic.
pub use ed25519_dalek::SigningKey;
use ed25519_dalek::VerifyingKey;

use crate::tracker::Aircraft;
use crate::{AuthType, IdType, MessageType};

pub mod det;
pub mod evidence;
pub mod fec;
pub mod frame;
pub mod link;
pub mod manifest;
pub mod wrapper;

pub use ed25519_dalek::VerifyingKey as PublicKey;
pub use frame::Frame;
pub use link::Link;
pub use manifest::Manifest;
pub use wrapper::{MAX_WRAPPED, Wrapper, sign_extended_wrapper, sign_wrapper};

/// SAM Type of the DRIP Link (RFC 9575 §4.2).
pub const SAM_DRIP_LINK: u8 = 0x01;
/// SAM Type of the DRIP Wrapper (RFC 9575 §4.3).
pub const SAM_DRIP_WRAPPER: u8 = 0x02;
/// SAM Type of the DRIP Manifest (RFC 9575 §4.4).
pub const SAM_DRIP_MANIFEST: u8 = 0x03;
/// SAM Type of the DRIP Frame (RFC 9575 §4.5).
pub const SAM_DRIP_FRAME: u8 = 0x04;
/// Length of a DET (octets).
pub const DET_LEN: usize = 16;
/// Length of an Ed25519 signature (octets).
pub const SIGNATURE_LEN: usize = 64;
/// Seconds from the Unix epoch to 2019-01-01T00:00:00Z, the F3411 epoch.
pub const EPOCH_2019_UNIX_S: f64 = 1_546_300_800.0;
/// Specific Session ID type of IETF DRIP (first UAS ID octet of ID type 4).
pub const SESSION_ID_TYPE_DRIP: u8 = 1;
/// Longest validity window (VNA − VNB, seconds) whose signature may cover
/// claims. RFC 9575's Security Considerations recommend VNA 3–5 minutes
/// after VNB ("shorter than any given flight duration … but long enough to
/// be received"); 15 minutes is three times the upper figure, so an honest
/// transmitter following the RFC fits with room, and a recorded message
/// replays for at most 15 minutes. A longer window still verifies, it just
/// never authenticates.
pub const MAX_VALIDITY_S: u32 = 900;
/// Clock difference tolerated between the aircraft and the receiver, and
/// between VNB and the Authentication's own F3411 timestamp (seconds).
pub const CLOCK_SKEW_S: f64 = 60.0;

/// Why DRIP data or a key file did not parse.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum DripError {
    /// The SAM Type is not the one this format has.
    #[error("SAM type {found:#04x} is not the expected {expected:#04x}")]
    WrongSam {
        /// The SAM Type found.
        found: u8,
        /// The SAM Type expected.
        expected: u8,
    },
    /// The data length does not fit the format.
    #[error("DRIP authentication data of {length} octets: expected {expected}")]
    BadLength {
        /// Octets, the SAM Type included.
        length: usize,
        /// The lengths the format allows.
        expected: &'static str,
    },
    /// The pages do not make one Authentication message.
    #[error("authentication pages: {problem}")]
    Pages {
        /// What is wrong.
        problem: &'static str,
    },
    /// A key file line that is not `DET-hex key-hex`.
    #[error("key file line {line}: {problem}")]
    KeyLine {
        /// 1-based line number.
        line: usize,
        /// What is wrong.
        problem: &'static str,
    },
}

/// How VNB and VNA count time. RFC 9575 §3.2.4.3's text: seconds since
/// 2019-01-01 (the F3411 epoch) — what ridx uses; its Appendix B example
/// counts from 1970.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Epoch {
    /// Seconds since 2019-01-01T00:00:00Z (the text).
    Since2019,
    /// Seconds since 1970-01-01T00:00:00Z (the example).
    Unix,
}

impl Epoch {
    /// A VNB or VNA in seconds since 2019.
    pub fn since_2019(self, value: u32) -> f64 {
        match self {
            Epoch::Since2019 => f64::from(value),
            Epoch::Unix => f64::from(value) - EPOCH_2019_UNIX_S,
        }
    }
}

/// Why a validity window does not hold.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WindowFault {
    /// VNA − VNB exceeds [`MAX_VALIDITY_S`] (or VNA is before VNB).
    TooLong,
    /// The reference time is before VNB.
    NotYetValid,
    /// The reference time is after VNA.
    Expired,
    /// The Authentication's own F3411 timestamp (page 0) lies outside VNB..=VNA.
    TimestampOutside,
}

/// The clocks a validity window is compared with.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Clocks {
    /// The receive time, seconds since 2019, when the receiver's clock is
    /// absolute; `None` for a relative clock (a capture without wall time).
    pub receive_since_2019: Option<f64>,
    /// The aircraft's own time now, seconds since 2019: its newest F3411
    /// timestamp (System message, Authentication page 0) moved on by the
    /// receive time elapsed since.
    pub aircraft_since_2019: Option<f64>,
    /// Page 0's timestamp of the Authentication message, moved on by the
    /// receive time elapsed since that message was first heard: a recorded
    /// message replayed later ages on the receive clock even when its own
    /// timestamp is replayed with it.
    pub message_age_since_2019: f64,
    /// Page 0's timestamp as sent.
    pub page_timestamp: u32,
}

/// Checks VNB..=VNA (read as `epoch`): the window is at most
/// [`MAX_VALIDITY_S`] long; the page 0 timestamp lies in it (± the skew);
/// and the reference time — the receive time when absolute, else the
/// later of the aircraft's own time and the message's age — lies in it.
/// Never skipped: without an absolute receive clock the aircraft's clock
/// and the receive clock's elapsed time stand in for it.
pub fn window(vnb: u32, vna: u32, epoch: Epoch, clocks: &Clocks) -> Result<(), WindowFault> {
    if vna < vnb || vna - vnb > MAX_VALIDITY_S {
        return Err(WindowFault::TooLong);
    }
    let (start, end) = (epoch.since_2019(vnb), epoch.since_2019(vna));
    let stamp = f64::from(clocks.page_timestamp);
    if stamp < start - CLOCK_SKEW_S || stamp > end + CLOCK_SKEW_S {
        return Err(WindowFault::TimestampOutside);
    }
    let reference = match clocks.receive_since_2019 {
        Some(receive) => receive,
        None => clocks.aircraft_since_2019.unwrap_or(f64::MIN).max(clocks.message_age_since_2019),
    };
    if reference < start - CLOCK_SKEW_S {
        return Err(WindowFault::NotYetValid);
    }
    if reference > end + CLOCK_SKEW_S {
        return Err(WindowFault::Expired);
    }
    Ok(())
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

    /// Parses a key file: one key per line, `DET-hex public-key-hex` (32 and
    /// 64 hex digits), `#` starts a comment, blank lines are ignored. Every
    /// DET must be the ORCHID hash of its key (RFC 9374), so a typo or a key
    /// filed under another aircraft's DET is refused, naming the line.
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
            // RFC 9374 §3.5: the DET is the ORCHID hash of its Host Identity.
            if !det::binds(&det, &key) {
                return Err(problem("DET is not the ORCHID hash of the public key (RFC 9374 §3.5)"));
            }
            let key = VerifyingKey::from_bytes(&key).map_err(|_| problem("public key is not a valid Ed25519 point"))?;
            keys.insert(det, key);
        }
        Ok(keys)
    }
}

/// One assembled Authentication message of type 5, as the tracker hands it
/// over for verification.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SignedMessage<'a> {
    /// The authentication data (page 0's `Length` octets), SAM Type first.
    pub data: &'a [u8],
    /// Page 0's timestamp, seconds since 2019.
    pub page_timestamp: u32,
    /// Receive time page 0 of this message was first heard (s).
    pub first_heard: f64,
    /// Receive time of its newest page (s).
    pub time: f64,
    /// Whether its pages provably belong together (one Message Pack, one
    /// contiguous burst, or a matching FEC parity page): only then is a
    /// failing signature a forgery.
    pub together: bool,
    /// The other messages of the Message Pack it came in (empty when its
    /// pages came one per frame): what an extended-transport Wrapper signs.
    pub pack: &'a [[u8; 25]],
}

/// What the aircraft claims and the clocks its messages are compared with.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Claims {
    /// The latest Location, as received.
    pub location: Option<[u8; 25]>,
    /// The latest uNMAC extension, as received.
    pub extension: Option<[u8; 25]>,
    /// The DETs the aircraft announces as DRIP Specific Session IDs.
    pub session_dets: Vec<[u8; DET_LEN]>,
    /// The receive time now (s): the aircraft's newest reception.
    pub now: f64,
    /// The receive time, seconds since 2019, if the receive clock is absolute.
    pub receive_since_2019: Option<f64>,
    /// The aircraft's own time now, seconds since 2019 (see [`Clocks`]).
    pub aircraft_since_2019: Option<f64>,
}

/// What one message showed.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Verification {
    /// A Wrapper, Manifest or Frame whose signature verifies.
    Valid {
        /// Its SAM Type.
        sam: u8,
        /// The signing DET.
        det: [u8; DET_LEN],
        /// The signed content includes the latest Location (and extension).
        covers_content: bool,
        /// The aircraft's DRIP Session IDs, if any, name the signing DET.
        session_matches: bool,
        /// The validity window.
        window: Result<(), WindowFault>,
    },
    /// A Link from a usable parent key whose child DET binds the child HI.
    Endorsed {
        /// The child's DET.
        child_det: [u8; DET_LEN],
        /// The child's key.
        child_key: VerifyingKey,
    },
    /// A usable key's signature does not verify.
    Invalid {
        /// Over pages that provably belong together ([`SignedMessage::together`]).
        together: bool,
    },
    /// No usable key for the signing DET.
    NoKey,
    /// Not DRIP data of a known SAM Type, or malformed.
    Malformed(DripError),
}

impl Verification {
    /// A valid signature that covers the claims: content, session, window.
    pub fn covers_claims(&self) -> bool {
        matches!(self, Verification::Valid { covers_content: true, session_matches: true, window: Ok(()), .. })
    }
}

fn key_for<'k>(
    det: &[u8; DET_LEN],
    keys: &'k TrustedKeys,
    endorsed: &'k [([u8; DET_LEN], VerifyingKey)],
) -> Option<&'k VerifyingKey> {
    keys.get(det).or_else(|| endorsed.iter().find(|(d, _)| d == det).map(|(_, k)| k))
}

/// Verifies one message against the trusted keys and the keys endorsed by
/// Links already verified (module docs).
pub fn verify(
    message: &SignedMessage<'_>,
    claims: &Claims,
    keys: &TrustedKeys,
    endorsed: &[([u8; DET_LEN], VerifyingKey)],
) -> Verification {
    let Some(&sam) = message.data.first() else {
        return Verification::Malformed(DripError::BadLength { length: 0, expected: "a SAM Type octet at least" });
    };
    let invalid = Verification::Invalid { together: message.together };
    if let Ok(link) = Link::parse(message.data) {
        let Some(parent) = key_for(&link.parent_det, keys, endorsed) else {
            return Verification::NoKey;
        };
        if !link.verify(parent) {
            return invalid;
        }
        return match (link.child_binds(), link.child_key()) {
            (true, Some(child_key)) => Verification::Endorsed { child_det: link.child_det, child_key },
            _ => Verification::Malformed(DripError::Pages { problem: "endorsed child DET is not the hash of its HI" }),
        };
    }
    let (signed, valid, covers_content) = match sam {
        SAM_DRIP_WRAPPER => match Wrapper::parse(message.data) {
            Ok(w) => {
                if w.is_extended() && message.pack.is_empty() {
                    // Its pack is no longer known (or it came page by page): nothing to verify it over.
                    return Verification::Malformed(DripError::Pages { problem: "extended Wrapper without its pack" });
                }
                let (valid, content): (bool, Vec<[u8; 25]>) = if w.is_extended() {
                    let key = key_for(&w.signed.det, keys, endorsed);
                    (key.is_some_and(|k| w.verify_over_pack(k, message.pack)), message.pack.to_vec())
                } else {
                    let key = key_for(&w.signed.det, keys, endorsed);
                    (key.is_some_and(|k| w.verify(k)), w.wrapped().copied().collect())
                };
                let covered = |m: &Option<[u8; 25]>| m.is_some_and(|m| content.contains(&m));
                let covers = covered(&claims.location) && (claims.extension.is_none() || covered(&claims.extension));
                (w.signed, valid, covers)
            }
            Err(e) => return Verification::Malformed(e),
        },
        SAM_DRIP_MANIFEST => match Manifest::parse(message.data) {
            Ok(m) => {
                let key = key_for(&m.signed.det, keys, endorsed);
                let hashed = |msg: &Option<[u8; 25]>| msg.is_some_and(|b| m.contains(&manifest::message_hash(&b)));
                let covers = hashed(&claims.location) && (claims.extension.is_none() || hashed(&claims.extension));
                (m.signed, key.is_some_and(|k| m.verify(k)), covers)
            }
            Err(e) => return Verification::Malformed(e),
        },
        SAM_DRIP_FRAME => match Frame::parse(message.data) {
            // A Frame's content is no registered type: it proves a live key, covers nothing.
            Ok(f) => (f.signed, key_for(&f.signed.det, keys, endorsed).is_some_and(|k| f.verify(k)), false),
            Err(e) => return Verification::Malformed(e),
        },
        other => return Verification::Malformed(DripError::WrongSam { found: other, expected: SAM_DRIP_WRAPPER }),
    };
    if key_for(&signed.det, keys, endorsed).is_none() {
        return Verification::NoKey;
    }
    if !valid {
        return invalid;
    }
    let clocks = Clocks {
        receive_since_2019: claims.receive_since_2019,
        aircraft_since_2019: claims.aircraft_since_2019,
        message_age_since_2019: f64::from(message.page_timestamp) + (claims.now - message.first_heard).max(0.0),
        page_timestamp: message.page_timestamp,
    };
    Verification::Valid {
        sam,
        det: signed.det,
        covers_content,
        session_matches: claims.session_dets.iter().all(|d| *d == signed.det),
        window: window(signed.valid_not_before, signed.valid_not_after, Epoch::Since2019, &clocks),
    }
}

/// Verifies a set of messages: Links first (a chain of them, parent before
/// child, as far as it reaches), then the rest with the keys they endorse.
pub fn verify_all(messages: &[SignedMessage<'_>], claims: &Claims, keys: &TrustedKeys) -> Vec<Verification> {
    let mut endorsed: Vec<([u8; DET_LEN], VerifyingKey)> = Vec::new();
    // Each pass can add one level of the hierarchy (Apex → RAA → HDA → UA).
    for _ in 0..messages.len().min(4) {
        let before = endorsed.len();
        for message in messages {
            if let Verification::Endorsed { child_det, child_key } = verify(message, claims, keys, &endorsed)
                && !endorsed.iter().any(|(d, _)| *d == child_det)
            {
                endorsed.push((child_det, child_key));
            }
        }
        if endorsed.len() == before {
            break;
        }
    }
    messages.iter().map(|m| verify(m, claims, keys, &endorsed)).collect()
}

/// What the aircraft's authentication showed (module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AuthCheck {
    /// A usable key's signature verifies.
    Valid {
        /// It covers the latest claims (module docs).
        covers_claims: bool,
        /// Receive time of the newest page.
        time: f64,
    },
    /// A usable key's signature does not verify over pages that provably
    /// belong together: forged.
    Invalid {
        /// Receive time of the newest page.
        time: f64,
    },
    /// A usable key's signature does not verify over pages that may be
    /// mixed (a lost page 0, an injected page): a reception fault.
    MixedPages {
        /// Receive time of the newest page.
        time: f64,
    },
}

impl AuthCheck {
    /// Receive time of the newest page.
    pub fn time(&self) -> f64 {
        match *self {
            AuthCheck::Valid { time, .. } | AuthCheck::Invalid { time } | AuthCheck::MixedPages { time } => time,
        }
    }
}

/// The aircraft's claims and clocks (see [`Claims`]).
pub fn claims_of(aircraft: &Aircraft) -> Claims {
    let now = aircraft.seen().1;
    let receive_since_2019 = (now > EPOCH_2019_UNIX_S).then_some(now - EPOCH_2019_UNIX_S);
    let system_time = aircraft.latest(MessageType::System).and_then(|r| match &r.message {
        crate::Message::System(s) if s.timestamp().0 != 0 => Some(f64::from(s.timestamp().0) + (now - r.time)),
        _ => None,
    });
    let session_dets = aircraft
        .basic_ids()
        .filter_map(|(b, _)| {
            let id = b.uas_id().0;
            (b.id_type() == IdType::SPECIFIC_SESSION_ID && id.first() == Some(&SESSION_ID_TYPE_DRIP))
                .then(|| id.get(1..1 + DET_LEN).and_then(|d| d.try_into().ok()))
                .flatten()
        })
        .collect();
    Claims {
        location: aircraft.location().map(|(l, _)| *l.as_bytes()),
        extension: aircraft.latest_extension().map(|r| r.message.encode()),
        session_dets,
        now,
        receive_since_2019,
        aircraft_since_2019: system_time,
    }
}

/// Verifies the aircraft's assembled authentications against `keys`
/// (module docs): every page set the tracker proposes
/// ([`Aircraft::authentications`]) is joined ([`fec::join`], a lost page
/// rebuilt) and verified. A failing set counts as forged only when its
/// pages are together and none of them belongs to a set that verifies.
pub fn check(aircraft: &Aircraft, keys: &TrustedKeys) -> Option<AuthCheck> {
    // A forgery outweighs a valid signature; a valid one outweighs mixed pages;
    // among valid ones, one that covers the claims wins.
    let rank = |c: &AuthCheck| match c {
        AuthCheck::Invalid { .. } => 3,
        AuthCheck::Valid { covers_claims: true, .. } => 2,
        AuthCheck::Valid { .. } => 1,
        AuthCheck::MixedPages { .. } => 0,
    };
    check_all(aircraft, keys).into_iter().max_by_key(rank)
}

/// Every page set's outcome (see [`check`]), most recently heard page 0 first.
pub fn check_all(aircraft: &Aircraft, keys: &TrustedKeys) -> Vec<AuthCheck> {
    let assembled: Vec<_> = aircraft
        .authentications()
        .into_iter()
        .filter(|a| a.auth_type == AuthType::SPECIFIC_AUTHENTICATION)
        .filter_map(|a| fec::join(&a.pages).ok().map(|joined| (a, joined)))
        .collect();
    let messages: Vec<SignedMessage<'_>> = assembled
        .iter()
        .map(|(a, joined)| SignedMessage {
            data: &joined.data,
            page_timestamp: joined.timestamp,
            first_heard: a.first_heard,
            time: a.time,
            together: a.together,
            pack: &a.pack,
        })
        .collect();
    let claims = claims_of(aircraft);
    let results = verify_all(&messages, &claims, keys);
    let valid_pages: Vec<&[Option<[u8; 25]>]> = results
        .iter()
        .zip(&assembled)
        .filter(|(r, _)| matches!(r, Verification::Valid { .. } | Verification::Endorsed { .. }))
        .map(|(_, (a, _))| a.pages.as_slice())
        .collect();
    // A page of a set that verifies belongs to that message: a failing set
    // that shares it mixes two messages.
    let shares_a_valid_page = |pages: &[Option<[u8; 25]>]| {
        valid_pages.iter().any(|valid| valid.iter().zip(pages).any(|(v, p)| v.is_some() && v == p))
    };
    let mut out = Vec::new();
    for (result, (assembled, _)) in results.iter().zip(&assembled) {
        let time = assembled.time;
        out.push(match result {
            Verification::Invalid { together: true } if !shares_a_valid_page(&assembled.pages) => {
                AuthCheck::Invalid { time }
            }
            Verification::Invalid { .. } => AuthCheck::MixedPages { time },
            Verification::Valid { .. } => AuthCheck::Valid { covers_claims: result.covers_claims(), time },
            _ => continue,
        });
    }
    out
}
