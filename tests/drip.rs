//! DRIP (RFC 9575, RFC 9374) against the RFC's own Appendix B example and
//! messages of our own: every SAM type, the FEC page, the DET/HI binding,
//! validity windows, both readings where the RFC's text and example
//! disagree, every bit flip refused, and page assembly through the tracker.

#[path = "common/spoof_corpus.rs"]
mod spoof_corpus;

use proptest::prelude::*;
use ridx::Message;
use ridx::evaluation::TrustLevel;
use ridx::tracker::{Aircraft, Provenance, Tracker};
use ridx::transport::{RemoteIdFrame, Transport};
use ridx::trust::drip::det;
use ridx::trust::drip::fec;
use ridx::trust::drip::link::{self, Link};
use ridx::trust::drip::manifest::{self, CurrentHashCoverage, Manifest};
use ridx::trust::drip::{
    self, Clocks, DripError, Epoch, Frame, PublicKey, SigningKey, TrustedKeys, WindowFault, Wrapper, frame, window,
};
use ridx::trust::{Severity, Trust};
use std::collections::BTreeMap;

/// The sections of `tests/data/drip/rfc9575_appendix_b.txt`.
fn rfc() -> BTreeMap<String, Vec<Vec<u8>>> {
    let text = include_str!("data/drip/rfc9575_appendix_b.txt");
    let mut out: BTreeMap<String, Vec<Vec<u8>>> = BTreeMap::new();
    let mut section = String::new();
    for line in text.lines().map(str::trim).filter(|l| !l.is_empty() && !l.starts_with('#')) {
        if let Some(name) = line.strip_prefix('[').and_then(|l| l.strip_suffix(']')) {
            section = name.to_string();
            continue;
        }
        let bytes = (0..line.len()).step_by(2).map(|i| u8::from_str_radix(&line[i..i + 2], 16).unwrap()).collect();
        out.entry(section.clone()).or_default().push(bytes);
    }
    out
}

fn pages(name: &str) -> Vec<[u8; 25]> {
    rfc()[name].iter().map(|p| p.as_slice().try_into().unwrap()).collect()
}

fn joined(name: &str) -> fec::Joined {
    fec::join(&pages(name).into_iter().map(Some).collect::<Vec<_>>()).unwrap()
}

fn rfc_det() -> [u8; 16] {
    rfc()["det"][0].as_slice().try_into().unwrap()
}

fn rfc_hi() -> [u8; 32] {
    rfc()["hi"][0].as_slice().try_into().unwrap()
}

fn rfc_key() -> PublicKey {
    PublicKey::from_bytes(&rfc_hi()).unwrap()
}

fn message(i: usize) -> [u8; 25] {
    rfc()["messages"][i].as_slice().try_into().unwrap()
}

fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

#[test]
fn rfc_det_is_the_orchid_hash_of_its_hi() {
    let (det, hi) = (rfc_det(), rfc_hi());
    assert!(det::binds(&det, &hi));
    assert_eq!(det::hierarchy(&det), (16376, 1));
    assert_eq!(det::det_of(16376, 1, &hi), det);
    let mut other = hi;
    other[31] ^= 0x80;
    assert!(!det::binds(&det, &other));
    let mut wrong_suite = det;
    wrong_suite[7] = 4;
    assert!(!det::binds(&wrong_suite, &hi));
    // The Basic ID of the example announces it as a DRIP Specific Session ID.
    assert_eq!(&message(0)[2..4], &[drip::SESSION_ID_TYPE_DRIP, 0x20]);
    assert_eq!(&message(0)[3..19], &det);
}

#[test]
fn key_file_entries_must_bind_their_key() {
    let line = format!("{} {}\n", hex(&rfc_det()), hex(&rfc_hi()));
    let keys = TrustedKeys::parse(&line).unwrap();
    assert_eq!(keys.get(&rfc_det()), Some(&rfc_key()));
    let mut det = rfc_det();
    det[15] ^= 1;
    let refused = TrustedKeys::parse(&format!("# one key\n{} {}\n", hex(&det), hex(&rfc_hi())));
    assert_eq!(
        refused,
        Err(DripError::KeyLine { line: 2, problem: "DET is not the ORCHID hash of the public key (RFC 9374 §3.5)" })
    );
}

#[test]
fn rfc_pages_join_and_any_one_lost_page_is_rebuilt() {
    for (name, length) in [("link", 137), ("wrapper", 139), ("manifest", 177)] {
        let whole = joined(name);
        assert_eq!((whole.data.len(), whole.fec, whole.rebuilt, whole.auth_type), (length, true, None, 5), "{name}");
        let sent = pages(name);
        for lost in 0..sent.len() {
            let mut received: Vec<Option<[u8; 25]>> = sent.iter().copied().map(Some).collect();
            received[lost] = None;
            let rebuilt = fec::join(&received).unwrap();
            assert_eq!((rebuilt.data.as_slice(), rebuilt.rebuilt), (whole.data.as_slice(), Some(lost as u8)));
        }
        let mut two_lost: Vec<Option<[u8; 25]>> = sent.iter().copied().map(Some).collect();
        (two_lost[1], two_lost[2]) = (None, None);
        assert!(fec::join(&two_lost).is_err());
        // Our pagination of the same data is the RFC's, octet for octet.
        assert_eq!(fec::paginate(5, whole.timestamp, &whole.data, true).unwrap(), sent, "{name}");
    }
}

#[test]
fn rfc_wrapper_verifies() {
    let data = joined("wrapper").data;
    let wrapper = Wrapper::parse(&data).unwrap();
    assert_eq!(wrapper.signed.det, rfc_det());
    assert_eq!(wrapper.wrapped().copied().collect::<Vec<_>>(), vec![message(1), message(3)]);
    assert!(wrapper.verify(&rfc_key()));
}

#[test]
fn rfc_manifest_verifies_and_hashes_what_was_sent() {
    let data = joined("manifest").data;
    let manifest = Manifest::parse(&data).unwrap();
    assert!(manifest.verify(&rfc_key()));
    assert_eq!(manifest.signed.det, rfc_det());
    for i in 0..8 {
        assert!(manifest.contains(&manifest::message_hash(&message(i))), "message {i}");
    }
    // The example's readings: the Current Manifest Hash covers every hash
    // after it (the Link's too), and the Link's hash is over its data
    // without the SAM Type octet.
    assert_eq!(manifest.current_hash_coverage(), Some(CurrentHashCoverage::AllHashes));
    let link = joined("link").data;
    assert!(manifest.contains(&manifest::link_hash(&link)));
    // The text's reading of a paged message's hash (its pages concatenated)
    // is not what the example's Manifest carries.
    assert!(!manifest.contains(&manifest::paged_hash(&pages("link"))));
}

#[test]
fn both_readings_of_the_manifest_hashes_verify_when_signed_so() {
    let key = SigningKey::from_bytes(&[3; 32]);
    let det = det::det_of(16376, 1, key.verifying_key().as_bytes());
    let link_pages = pages("link");
    let hashes = [manifest::paged_hash(&link_pages), manifest::message_hash(&message(1))];
    for coverage in [CurrentHashCoverage::AllHashes, CurrentHashCoverage::WithoutLeadingLinkHash] {
        let data = manifest::sign_manifest(&key, 10, 20, [9; 8], &hashes, coverage, &det);
        let parsed = Manifest::parse(&data).unwrap();
        assert!(parsed.verify(&key.verifying_key()));
        assert_eq!(parsed.current_hash_coverage(), Some(coverage));
        assert!(parsed.contains(&manifest::paged_hash(&link_pages)));
    }
}

#[test]
fn rfc_link_parses_and_a_link_of_our_own_verifies_against_its_parent() {
    // The example sends its Link as SAM 0x04; its shape and binding make it a Link.
    let data = joined("link").data;
    assert_eq!(data[0], drip::SAM_DRIP_FRAME);
    let link = Link::parse(&data).unwrap();
    assert_eq!((link.sam, link.child_det, link.child_hi), (drip::SAM_DRIP_FRAME, rfc_det(), rfc_hi()));
    assert!(link.child_binds());
    assert_eq!(det::hierarchy(&link.parent_det), (16376, 1));
    // Read as a Frame, its Frame Type would be the DET's first octet.
    assert_eq!(Frame::parse(&data).unwrap().frame_type, 0x20);

    let parent = SigningKey::from_bytes(&[0x11; 32]);
    let parent_det = det::det_of(16376, 0, parent.verifying_key().as_bytes());
    let child = SigningKey::from_bytes(&[0x22; 32]);
    let child_hi = *child.verifying_key().as_bytes();
    let child_det = det::det_of(16376, 1, &child_hi);
    let ours = link::sign_link(&parent, 100, 100 + 86_400, &child_det, &child_hi, &parent_det);
    let parsed = Link::parse(&ours).unwrap();
    assert_eq!((parsed.sam, parsed.child_det, parsed.parent_det), (drip::SAM_DRIP_LINK, child_det, parent_det));
    assert!(parsed.verify(&parent.verifying_key()));
    assert!(!parsed.verify(&child.verifying_key()));
    assert_eq!(parsed.child_key(), Some(child.verifying_key()));
    // The text's SAM 0x01 and the example's 0x04: the same octets verify.
    let mut as_frame = ours.clone();
    as_frame[0] = drip::SAM_DRIP_FRAME;
    assert!(Link::parse(&as_frame).unwrap().verify(&parent.verifying_key()));
    // A Frame of the Link's length whose "child" does not bind is no Link.
    let mut unbound = as_frame;
    unbound[30] ^= 1;
    assert!(Link::parse(&unbound).is_err());
}

#[test]
fn frame_verifies_and_covers_nothing() {
    let key = SigningKey::from_bytes(&[5; 32]);
    let det = det::det_of(1, 2, key.verifying_key().as_bytes());
    let data = frame::sign_frame(&key, 0, 100, 0xC0, b"experimental", &det);
    let parsed = Frame::parse(&data).unwrap();
    assert_eq!((parsed.frame_type, parsed.data), (0xC0, &b"experimental"[..]));
    assert!(parsed.verify(&key.verifying_key()));
    assert!(!parsed.verify(&SigningKey::from_bytes(&[6; 32]).verifying_key()));
}

#[test]
fn extended_transport_wrapper_signs_its_pack() {
    let key = SigningKey::from_bytes(&[8; 32]);
    let det = det::det_of(7, 9, key.verifying_key().as_bytes());
    let pack = [message(0), message(1), message(3)];
    let data = drip::sign_extended_wrapper(&key, 0, 100, &pack, &det);
    assert_eq!(data.len(), 89);
    let wrapper = Wrapper::parse(&data).unwrap();
    assert!(wrapper.is_extended());
    // Any order in the pack, its Authentication pages left out.
    let mut received = vec![message(3)];
    received.extend(fec::paginate(5, 0, &data, false).unwrap());
    received.extend([message(1), message(0)]);
    assert!(wrapper.verify_over_pack(&key.verifying_key(), &received));
    let mut moved = pack;
    moved[1][6] ^= 1;
    assert!(!wrapper.verify_over_pack(&key.verifying_key(), &moved));
    assert!(!wrapper.verify(&key.verifying_key()), "it carries no messages of its own");
}

fn clocks(receive: Option<f64>, aircraft: Option<f64>, age: f64, page: u32) -> Clocks {
    Clocks {
        receive_since_2019: receive,
        aircraft_since_2019: aircraft,
        message_age_since_2019: age,
        page_timestamp: page,
    }
}

#[test]
fn validity_window_is_bounded_and_never_skipped() {
    let (vnb, vna) = (250_000_000, 250_000_120);
    let fresh = clocks(None, None, 250_000_010.0, 250_000_010);
    assert_eq!(window(vnb, vna, Epoch::Since2019, &fresh), Ok(()));
    // A relative receive clock: the message ages on it; a recording replayed
    // 10 minutes after it was first heard has expired.
    let replayed = clocks(None, None, 250_000_010.0 + 600.0, 250_000_010);
    assert_eq!(window(vnb, vna, Epoch::Since2019, &replayed), Err(WindowFault::Expired));
    // The aircraft's own clock (its System timestamps) past VNA.
    let aircraft_later = clocks(None, Some(250_001_000.0), 250_000_010.0, 250_000_010);
    assert_eq!(window(vnb, vna, Epoch::Since2019, &aircraft_later), Err(WindowFault::Expired));
    // An absolute receive clock wins.
    let absolute = clocks(Some(249_000_000.0), None, 250_000_010.0, 250_000_010);
    assert_eq!(window(vnb, vna, Epoch::Since2019, &absolute), Err(WindowFault::NotYetValid));
    // The Authentication's own timestamp must lie in the window.
    let stamp_outside = clocks(None, None, 250_000_010.0, 240_000_000);
    assert_eq!(window(vnb, vna, Epoch::Since2019, &stamp_outside), Err(WindowFault::TimestampOutside));
    // VNA − VNB is bounded.
    assert_eq!(window(vnb, vnb + drip::MAX_VALIDITY_S, Epoch::Since2019, &fresh), Ok(()));
    assert_eq!(window(vnb, vnb + drip::MAX_VALIDITY_S + 1, Epoch::Since2019, &fresh), Err(WindowFault::TooLong));
    assert_eq!(window(vna, vnb, Epoch::Since2019, &fresh), Err(WindowFault::TooLong));
}

#[test]
fn rfc_example_timestamps_in_both_readings() {
    let data = joined("wrapper").data;
    let w = Wrapper::parse(&data).unwrap().signed;
    let page = joined("wrapper").timestamp;
    // VNA − VNB is 365 days: beyond the bound in either reading.
    assert_eq!(w.valid_not_after - w.valid_not_before, 365 * 86_400);
    let at_page = clocks(None, None, f64::from(page), page);
    assert_eq!(window(w.valid_not_before, w.valid_not_after, Epoch::Since2019, &at_page), Err(WindowFault::TooLong));
    // Read from 1970 (the example), VNB is 2023-12-15T23:14:40Z and page 0's
    // F3411 timestamp five hours before it (a time-zone offset): outside.
    assert_eq!(Epoch::Unix.since_2019(w.valid_not_before) + drip::EPOCH_2019_UNIX_S, 1_702_682_080.0);
    assert_eq!(Epoch::Unix.since_2019(w.valid_not_before) - f64::from(page), 5.0 * 3600.0);
    // Read from 2019 (the text), the same VNB is in 2072.
    assert!(Epoch::Since2019.since_2019(w.valid_not_before) > 53.0 * 365.0 * 86_400.0);
    // A 2-minute window signed in each reading passes only in its own.
    let since_2019 = 260_000_000u32;
    let unix = since_2019 + drip::EPOCH_2019_UNIX_S as u32;
    let now = clocks(None, None, f64::from(since_2019 + 5), since_2019 + 5);
    assert_eq!(window(since_2019, since_2019 + 120, Epoch::Since2019, &now), Ok(()));
    assert_eq!(window(unix, unix + 120, Epoch::Unix, &now), Ok(()));
    assert!(window(unix, unix + 120, Epoch::Since2019, &now).is_err());
}

/// Every single-bit flip of the signed data, SAM Type octet included, is
/// refused: the data no longer parses, no longer verifies, or (the SAM
/// Type octet is unsigned) parses to the same signed content.
#[test]
fn every_bit_flip_of_the_rfc_messages_is_refused() {
    let key = rfc_key();
    for name in ["wrapper", "manifest"] {
        let data = joined(name).data;
        for bit in 0..data.len() * 8 {
            let mut flipped = data.clone();
            flipped[bit / 8] ^= 1 << (bit % 8);
            let verifies = match flipped[0] {
                drip::SAM_DRIP_WRAPPER => Wrapper::parse(&flipped).is_ok_and(|w| w.verify(&key)),
                drip::SAM_DRIP_MANIFEST => Manifest::parse(&flipped).is_ok_and(|m| m.verify(&key)),
                drip::SAM_DRIP_FRAME => Frame::parse(&flipped).is_ok_and(|f| f.verify(&key)),
                _ => false,
            };
            assert!(!verifies, "{name}: bit {bit} flipped still verifies");
        }
    }
    let parent = SigningKey::from_bytes(&[0x11; 32]);
    let child = SigningKey::from_bytes(&[0x22; 32]);
    let child_hi = *child.verifying_key().as_bytes();
    let data = link::sign_link(&parent, 1, 2, &det::det_of(1, 1, &child_hi), &child_hi, &[0x20; 16]);
    let original = Link::parse(&data).unwrap();
    for bit in 0..data.len() * 8 {
        let mut flipped = data.clone();
        flipped[bit / 8] ^= 1 << (bit % 8);
        if let Ok(link) = Link::parse(&flipped)
            && link.verify(&parent.verifying_key())
        {
            assert_eq!((bit / 8, link.child_det, link.child_hi), (0, original.child_det, original.child_hi));
        }
    }
}

proptest! {
    /// Any page of the RFC's messages flipped in any bit, any other page
    /// lost or not: the pages do not join to data that verifies yet differs.
    #[test]
    fn flipped_pages_never_join_to_other_verifying_data(
        which in 0usize..2, page in 0usize..9, bit in 0usize..200, lost in proptest::option::of(0usize..9)
    ) {
        let name = ["wrapper", "manifest"][which];
        let sent = pages(name);
        let original = joined(name).data;
        let page = page % sent.len();
        let mut received: Vec<Option<[u8; 25]>> = sent.iter().copied().map(Some).collect();
        if let Some(p) = received[page].as_mut() {
            p[bit / 8] ^= 1 << (bit % 8);
        }
        if let Some(lost) = lost.map(|l| l % sent.len()).filter(|&l| l != page) {
            received[lost] = None;
        }
        if let Ok(j) = fec::join(&received) {
            let key = rfc_key();
            let verifies = Wrapper::parse(&j.data).is_ok_and(|w| w.verify(&key))
                || Manifest::parse(&j.data).is_ok_and(|m| m.verify(&key));
            prop_assert!(!verifies || j.data == original);
        }
    }
}

/// Sends 25-octet messages one per BLE 4 advertisement from one address,
/// each type with its own counter (`ODID_msg_counter_t`), 20 ms apart.
struct Legacy {
    tracker: Tracker,
    counters: [u8; 16],
    address: [u8; 6],
    time: f64,
}

impl Legacy {
    fn new(start: f64) -> Self {
        Legacy { tracker: Tracker::new(), counters: [0; 16], address: [0xC5, 1, 2, 3, 4, 5], time: start }
    }

    fn send(&mut self, message: &[u8; 25]) {
        let slot = usize::from(message[0] >> 4);
        self.counters[slot] = self.counters[slot].wrapping_add(1);
        self.send_with_counter(message, self.counters[slot]);
    }

    fn send_with_counter(&mut self, message: &[u8; 25], counter: u8) {
        let frame = RemoteIdFrame {
            transport: Transport::BleLegacy,
            address: self.address,
            counter,
            payload: message,
            phy: None,
            crc_ok: None,
        };
        self.tracker.receive_frame(self.time, &frame);
        self.time += 0.02;
    }

    fn aircraft(&self) -> &Aircraft {
        self.tracker.aircraft().next().unwrap()
    }
}

fn rfc_trust() -> Trust {
    Trust::with_keys(TrustedKeys::parse(&format!("{} {}", hex(&rfc_det()), hex(&rfc_hi()))).unwrap())
}

fn reasons(trust: &Trust, aircraft: &Aircraft) -> Vec<&'static str> {
    trust.assess(aircraft).findings.iter().map(|f| f.check.as_str()).collect()
}

/// RFC 9575 Appendix B's schedule over Bluetooth 4: every second the ASTM
/// messages, the whole Manifest as a burst, and one page of the Link (the
/// first 8 seconds) or of the Wrapper (the next 8). Every message
/// assembles; none is ever called forged.
#[test]
fn rfc_schedule_wrapper_and_manifest_interleaved_both_assemble() {
    let trust = rfc_trust();
    let mut air = Legacy::new(1000.0);
    let (manifest, link, wrapper) = (pages("manifest"), pages("link"), pages("wrapper"));
    for second in 0..16u32 {
        air.time = 1000.0 + f64::from(second);
        for i in 0..8 {
            air.send(&message(i));
        }
        for page in &manifest {
            air.send(page);
        }
        let slow = if second < 8 { link[second as usize] } else { wrapper[second as usize - 8] };
        air.send(&slow);
        let assessment = trust.assess(air.aircraft());
        assert_ne!(assessment.verdict, TrustLevel::Spoofed, "second {second}: {:?}", assessment.findings);
        assert!(!reasons(&trust, air.aircraft()).contains(&"signature_invalid"));
    }
    let joined: Vec<Vec<u8>> =
        air.aircraft().authentications().iter().filter_map(|a| fec::join(&a.pages).ok()).map(|j| j.data).collect();
    for name in ["link", "wrapper", "manifest"] {
        assert!(joined.contains(&self::joined(name).data), "{name} assembled");
    }
    // Both signatures verify; the example's 365-day window keeps it from
    // authenticating (and its VNB is not read as the text requires).
    assert!(matches!(
        drip::check(air.aircraft(), trust.keys()),
        Some(drip::AuthCheck::Valid { covers_claims: false, .. })
    ));
    assert!(reasons(&trust, air.aircraft()).contains(&"signature_valid"));
}

#[test]
fn rfc_wrapper_with_a_page_lost_is_rebuilt_and_verifies() {
    let trust = rfc_trust();
    for lost in 0..8 {
        let mut air = Legacy::new(1000.0);
        for (n, page) in pages("wrapper").iter().enumerate() {
            if n != lost {
                air.send(page);
            }
        }
        if lost == 0 {
            // Without page 0 nothing says where a message starts.
            assert_eq!(drip::check(air.aircraft(), trust.keys()), None);
        } else {
            assert!(matches!(drip::check(air.aircraft(), trust.keys()), Some(drip::AuthCheck::Valid { .. })), "{lost}");
        }
    }
}

/// The RFC's Wrapper with its signature changed and its FEC page made to
/// match: a forgery, even with its pages heard seconds apart among others.
#[test]
fn a_complete_consistent_forgery_is_spoofed() {
    let trust = rfc_trust();
    let mut data = joined("wrapper").data;
    *data.last_mut().unwrap() ^= 1;
    let forged = fec::paginate(5, joined("wrapper").timestamp, &data, true).unwrap();
    let mut air = Legacy::new(1000.0);
    for (second, page) in forged.iter().enumerate() {
        air.time = 1000.0 + second as f64;
        air.send(&message(1));
        air.send(page);
    }
    let all = air.aircraft().authentications();
    assert!(all.iter().any(|a| a.provenance == Provenance::Parity && a.together));
    assert_eq!(trust.assess(air.aircraft()).verdict, TrustLevel::Spoofed);
    // The same pages in one burst: spoofed too.
    let mut air = Legacy::new(1000.0);
    for page in &forged {
        air.send(page);
    }
    assert_eq!(trust.assess(air.aircraft()).verdict, TrustLevel::Spoofed);
}

/// An honest signer (the spoof corpus's key, a Wrapper over Location and
/// extension every second as one burst of pages, no FEC) heard with one
/// page lost, with page 0 lost (its pages would splice onto the previous
/// Wrapper's page 0), and with a page injected by someone else from its
/// address: never `spoofed`, and `authenticated` again once a whole
/// Wrapper is heard.
#[test]
fn an_honest_signer_with_lost_or_injected_pages_is_never_spoofed() {
    use spoof_corpus::{HONEST, START_UNIX_S, basic_id, drip_pages, honest_track, second, serial, trusted_keys};
    let trust = Trust::with_keys(TrustedKeys::parse(&trusted_keys()).unwrap());
    let id = basic_id(&serial(9));
    let mut air = Legacy::new(START_UNIX_S);
    let mut seen_mixed = false;
    for report in honest_track(20, 8.0, 0.5, 9, 0.0) {
        air.time = START_UNIX_S + report.t;
        let messages = second(&report, &id, &HONEST);
        let covered: Vec<[u8; 25]> = messages[1..].iter().map(Message::encode).collect();
        for m in &messages {
            air.send(&m.encode());
        }
        let pages: Vec<[u8; 25]> = drip_pages(&covered, report.t, false).iter().map(Message::encode).collect();
        let second_index = report.t.round() as u32;
        for (n, page) in pages.iter().enumerate() {
            match (second_index, n) {
                (4, 2) | (7, 0) => {
                    // Lost: the counter still counts it.
                    air.counters[2] = air.counters[2].wrapping_add(1);
                }
                (10, 2) => {
                    // Someone else's page 2 from this address, then the real one.
                    let mut injected = *page;
                    injected[10] ^= 0xFF;
                    air.send(&injected);
                    air.send(page);
                }
                _ => air.send(page),
            }
        }
        let assessment = trust.assess(air.aircraft());
        assert_ne!(assessment.verdict, TrustLevel::Spoofed, "t = {}: {:?}", report.t, assessment.findings);
        seen_mixed |= assessment.findings.iter().any(|f| f.check.as_str() == "signature_over_mixed_pages");
        if [4, 7].contains(&second_index) {
            // The latest Wrapper is incomplete: the latest Location is not covered.
            assert_eq!(assessment.verdict, TrustLevel::Plausible, "t = {}", report.t);
        }
        if second_index == 19 {
            assert_eq!(assessment.verdict, TrustLevel::Authenticated, "{:?}", assessment.findings);
        }
    }
    assert!(seen_mixed, "a failing mixed set is reported as a note");
    let note = trust.assess(air.aircraft());
    assert!(
        note.findings.iter().all(|f| f.check.as_str() != "signature_over_mixed_pages" || f.severity == Severity::Note)
    );
}

/// Over an extended transport the Wrapper carries no messages: it signs the
/// other messages of its pack, and authenticates the aircraft.
#[test]
fn extended_wrapper_in_its_pack_authenticates() {
    use spoof_corpus::{HONEST, START_UNIX_S, basic_id, det, honest_track, second, serial, trusted_keys};
    let trust = Trust::with_keys(TrustedKeys::parse(&trusted_keys()).unwrap());
    let key = SigningKey::from_bytes(&spoof_corpus::SIGNING_SEED);
    let id = basic_id(&serial(4));
    let mut tracker = Tracker::new();
    for (i, report) in honest_track(5, 8.0, 0.5, 4, 0.0).iter().enumerate() {
        let messages: Vec<[u8; 25]> = second(report, &id, &HONEST).iter().map(Message::encode).collect();
        let since_2019 = (START_UNIX_S + report.t - drip::EPOCH_2019_UNIX_S) as u32;
        let data = drip::sign_extended_wrapper(&key, since_2019 - 10, since_2019 + 120, &messages, &det());
        let auth = fec::paginate(5, since_2019, &data, false).unwrap();
        let mut payload = vec![0xF2, 25, (messages.len() + auth.len()) as u8];
        for m in messages.iter().chain(&auth) {
            payload.extend_from_slice(m);
        }
        let frame = RemoteIdFrame {
            transport: Transport::BleExtended,
            address: [0xC5, 9, 9, 9, 9, 9],
            counter: i as u8,
            payload: &payload,
            phy: None,
            crc_ok: None,
        };
        tracker.receive_frame(START_UNIX_S + report.t, &frame);
    }
    let aircraft = tracker.aircraft().next().unwrap();
    assert!(aircraft.authentications().iter().any(|a| a.provenance == Provenance::OneFrame && !a.pack.is_empty()));
    assert_eq!(trust.assess(aircraft).verdict, TrustLevel::Authenticated, "{:?}", trust.assess(aircraft).findings);
}

/// A Link from a trusted registry key makes the UA's key usable: the UA's
/// Wrapper then verifies although the key file holds only the registry's.
#[test]
fn a_link_from_a_trusted_parent_endorses_the_ua_key() {
    let hda = SigningKey::from_bytes(&[0x31; 32]);
    let hda_det = det::det_of(16376, 7, hda.verifying_key().as_bytes());
    let ua = SigningKey::from_bytes(&[0x32; 32]);
    let ua_hi = *ua.verifying_key().as_bytes();
    let ua_det = det::det_of(16376, 7, &ua_hi);
    let keys = TrustedKeys::parse(&format!("{} {}", hex(&hda_det), hex(hda.verifying_key().as_bytes()))).unwrap();
    let link = link::sign_link(&hda, 0, u32::MAX, &ua_det, &ua_hi, &hda_det);
    let location = message(1);
    let wrapper = drip::sign_wrapper(&ua, 1000, 1100, &[location], &ua_det);
    let signed = |data| drip::SignedMessage {
        data,
        page_timestamp: 1010,
        first_heard: 0.0,
        time: 0.0,
        together: true,
        pack: &[],
    };
    let claims = drip::Claims { location: Some(location), session_dets: vec![ua_det], ..drip::Claims::default() };
    let alone = drip::verify_all(&[signed(&wrapper)], &claims, &keys);
    assert_eq!(alone, vec![drip::Verification::NoKey], "without the Link the UA key is unknown");
    let both = drip::verify_all(&[signed(&wrapper), signed(&link)], &claims, &keys);
    assert!(both[0].covers_claims(), "{:?}", both[0]);
    assert!(matches!(both[1], drip::Verification::Endorsed { child_det, .. } if child_det == ua_det));
    // A Link signed by an untrusted key endorses nothing.
    let rogue = SigningKey::from_bytes(&[0x33; 32]);
    let forged_link = link::sign_link(&rogue, 0, u32::MAX, &ua_det, &ua_hi, &hda_det);
    let results = drip::verify_all(&[signed(&wrapper), signed(&forged_link)], &claims, &keys);
    assert_eq!(results, vec![drip::Verification::NoKey, drip::Verification::Invalid { together: true }]);
}
