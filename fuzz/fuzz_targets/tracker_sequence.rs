//! Broadcast sequences into the tracker and the trust checks: never panics,
//! memory stays within the caps (aircraft, transmitters per aircraft,
//! history), every verdict and radius is produced, and under `conservative`
//! no radius of an unauthenticated aircraft is below the bounds alone.
//!
//! Input: records of `[time step, who, counter, kind, 25·n bytes]`: `who`
//! picks one of 16 addresses and one of the four transports; `kind` picks a
//! single message (BLE legacy) or a pack of 1–3 messages; a time step of 255
//! takes the next 8 bytes as a raw f64 time (NaN, ∞, going backwards).
#![no_main]

use libfuzzer_sys::fuzz_target;
use ridx::evaluation::overrides::trusted_pair_radius;
use ridx::evaluation::projection::LocalFrame;
use ridx::evaluation::{AircraftState, Parameters, Policy, Profile, Source, TrustLevel, pair_radius};
use ridx::tracker::{HISTORY, MAX_TRANSMITTERS, Tracker, TrackerConfig};
use ridx::transport::{RemoteIdFrame, Transport};
use ridx::trust::Trust;
use ridx::trust::drip::{SigningKey, TrustedKeys};

const MAX_AIRCRAFT: usize = 16;

/// The checks with one trusted key, so that the DRIP path runs (built once: deriving a key is slow).
fn trust() -> &'static Trust {
    static TRUST: std::sync::OnceLock<Trust> = std::sync::OnceLock::new();
    TRUST.get_or_init(|| {
        let mut keys = TrustedKeys::new();
        keys.insert([0x20; 16], SigningKey::from_bytes(&[1; 32]).verifying_key());
        Trust::with_keys(keys)
    })
}

fuzz_target!(|data: &[u8]| {
    let mut tracker = Tracker::with_config(TrackerConfig { max_aircraft: MAX_AIRCRAFT, ..TrackerConfig::default() });
    let trust = trust();
    let mut time = 0.0f64;
    let mut rest = data;
    let mut frames = 0;
    while let [step, who, counter, kind, tail @ ..] = rest {
        if *step == 255 {
            let Some((raw, after)) = tail.split_first_chunk::<8>() else { break };
            time = f64::from_le_bytes(*raw);
            rest = after;
        } else {
            time += f64::from(*step) * 0.01;
            rest = tail;
        }
        let transport = match who >> 6 {
            0 => Transport::BleLegacy,
            1 => Transport::BleExtended,
            2 => Transport::WifiBeacon,
            _ => Transport::WifiNan,
        };
        let address = [0xC0, 0, 0, 0, 0, who & 0x0F];
        let count = usize::from(kind % 4);
        let mut payload = Vec::new();
        let body_len = if count == 0 { 25 } else { 25 * count };
        let Some((body, after)) = rest.split_at_checked(body_len) else { break };
        rest = after;
        if count > 0 {
            payload.extend_from_slice(&[0xF2, 25, count as u8]);
        }
        payload.extend_from_slice(body);
        let frame = RemoteIdFrame { transport, address, counter: *counter, payload: &payload, phy: None, crc_ok: None };
        tracker.receive_frame(time, &frame);
        frames += 1;
        if frames > 512 {
            break;
        }
    }
    assert!(tracker.len() <= MAX_AIRCRAFT);
    for shared in tracker.shared_transmitters() {
        assert!(shared.aircraft.len() <= ridx::tracker::MAX_IDENTITIES_PER_TRANSMITTER);
    }
    let scene = trust.judge_scene(&tracker);
    assert!(scene.plausible.iter().all(|id| tracker.get(*id).is_some()));
    let params = Parameters::default();
    let frame = LocalFrame::new(0.0, 0.0).unwrap();
    let mut judged = Vec::new();
    for aircraft in tracker.aircraft() {
        assert!(aircraft.transmitters().len() <= MAX_TRANSMITTERS);
        assert!(aircraft.history().count() <= HISTORY);
        let assessment = trust.assess(aircraft);
        for index in 0..aircraft.transmitters().len() {
            assert!(trust.assess_transmitter(aircraft, index).is_some());
        }
        if let Some((j, _)) = Trust::judge(aircraft, &frame, &assessment) {
            judged.push(j);
        }
    }
    for pair in judged.windows(2) {
        let [a, b] = pair else { continue };
        let bounds = |s: &AircraftState| AircraftState::at(s.position.value.east_m, s.position.value.north_m, Source::Location);
        for profile in [Profile::RemoteId, Profile::Candidate1, Profile::Candidate3] {
            let r = trusted_pair_radius(Policy::Conservative, profile, a, b, &params).radius.radius_m;
            assert!(r.is_finite());
            if a.trust != TrustLevel::Authenticated && b.trust != TrustLevel::Authenticated {
                assert!(r >= pair_radius(profile, &bounds(&a.state), &bounds(&b.state), &params).radius_m);
            }
        }
    }
});
