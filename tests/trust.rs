//! Trust: the spoof corpus gets its verdicts, the committed corpus is what
//! the generator writes, honest simulated traffic stays plausible (the
//! false-alarm rates of `spec/trust.md`), and no broadcast sequence makes a
//! radius smaller than the evidence supports (property tests).

#[path = "common/benchmark.rs"]
mod benchmark;
#[path = "common/spoof_corpus.rs"]
mod spoof_corpus;

use proptest::prelude::*;
use ridx::capture::CaptureReader;
use ridx::evaluation::overrides::{Input, apply_policy, trusted_pair_radius};
use ridx::evaluation::projection::LocalFrame;
use ridx::evaluation::{AircraftState, Parameters, Policy, Profile, Source, TrustLevel, pair_radius};
use ridx::tracker::Tracker;
use ridx::transport::{RemoteIdFrame, Transport};
use ridx::trust::drip::TrustedKeys;
use ridx::trust::{Severity, Trust};
use spoof_corpus::*;
use std::path::Path;

fn corpus_dir() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/spoof")
}

fn corpus_trust() -> Trust {
    Trust::with_keys(TrustedKeys::parse(&trusted_keys()).unwrap())
}

fn track_file(path: &Path) -> Tracker {
    let reader = CaptureReader::open(path).unwrap();
    let mut tracker = Tracker::new();
    for packet in reader {
        let packet = packet.unwrap();
        if let Some(frame) = packet.remote_id() {
            tracker.receive_frame(packet.time.unwrap(), &frame);
        }
    }
    tracker
}

#[test]
fn committed_corpus_is_what_the_generator_writes() {
    for (name, bytes) in files() {
        let path = corpus_dir().join(&name);
        let committed = std::fs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert!(
            committed == bytes,
            "{name} differs: run `cargo run --example make_spoof_corpus --features drip,capture`"
        );
    }
}

#[test]
fn every_corpus_case_gets_its_verdict() {
    let manifest = std::fs::read_to_string(corpus_dir().join("MANIFEST.tsv")).unwrap();
    let trust = corpus_trust();
    let mut cases = 0;
    for line in manifest.lines().filter(|l| !l.starts_with('#')) {
        let fields: Vec<&str> = line.split('\t').collect();
        let [file, count, verdict, reasons, _] = fields[..] else { panic!("{line}") };
        let tracker = track_file(&corpus_dir().join(file));
        assert_eq!(
            tracker.len(),
            count.parse::<usize>().unwrap(),
            "{file}: aircraft: {:?}",
            tracker.aircraft().map(|a| a.transmitters().len()).collect::<Vec<_>>()
        );
        for aircraft in tracker.aircraft() {
            let assessment = trust.assess(aircraft);
            assert_eq!(assessment.verdict.as_str(), verdict, "{file}: {:#?}", assessment.findings);
            let found: Vec<&str> = assessment.reasons().map(|f| f.check.as_str()).collect();
            for reason in reasons.split(',').filter(|r| !r.is_empty()) {
                assert!(found.contains(&reason), "{file}: {reason} not among {found:?}");
            }
            if verdict == "plausible" || verdict == "authenticated" {
                assert!(found.is_empty(), "{file}: {found:?}");
            }
        }
        cases += 1;
    }
    assert_eq!(cases, 16);
}

#[test]
fn without_the_key_a_signature_proves_nothing() {
    let tracker = track_file(&corpus_dir().join("valid_signature.pcap"));
    let assessment = Trust::new().assess(tracker.aircraft().next().unwrap());
    assert_eq!(assessment.verdict, TrustLevel::Plausible);
    let tracker = track_file(&corpus_dir().join("forged_signature.pcap"));
    assert_eq!(Trust::new().assess(tracker.aircraft().next().unwrap()).verdict, TrustLevel::Plausible);
}

#[test]
fn authenticated_claims_shrink_the_radius_only_under_a_trusting_policy() {
    let trust = corpus_trust();
    let signed = track_file(&corpus_dir().join("valid_signature.pcap"));
    let honest = track_file(&corpus_dir().join("honest_ble_legacy.pcap"));
    let (sa, ha) = (signed.aircraft().next().unwrap(), honest.aircraft().next().unwrap());
    let frame = LocalFrame::new(LAT0, LON0).unwrap();
    let (js, _) = Trust::judge(sa, &frame, &trust.assess(sa)).unwrap();
    let (jh, _) = Trust::judge(ha, &frame, &trust.assess(ha)).unwrap();
    assert_eq!((js.trust, jh.trust), (TrustLevel::Authenticated, TrustLevel::Plausible));
    let params = Parameters::default();
    let r = |policy| trusted_pair_radius(policy, Profile::Candidate2, &js, &jh, &params);
    let (conservative, cooperative) = (r(Policy::Conservative), r(Policy::Cooperative));
    assert!(conservative.overrides[0].is_empty(), "the signed aircraft's claims are used");
    assert!(conservative.overrides[1].get(Input::SigmaH).is_some(), "the plausible one's are not");
    assert!(cooperative.overrides[1].is_empty());
    assert!(cooperative.radius.radius_m < conservative.radius.radius_m);
    assert_eq!(conservative.trust, [TrustLevel::Authenticated, TrustLevel::Plausible]);
}

/// Honest simulated traffic: `flights` aircraft, each 60 s at 1 Hz on BLE
/// legacy, random speed (0–30 m/s), turn rate (±6 °/s), GNSS noise (0.2–1.2 m
/// 1-σ, the Location's class the standard's 95 % class for it), through the
/// tracker; returns (non-plausible verdicts, findings per check name, steps).
fn honest_simulation(flights: u64) -> (u64, std::collections::BTreeMap<&'static str, u64>, u64) {
    let mut bad = 0;
    let mut notes = std::collections::BTreeMap::new();
    let mut steps = 0;
    let trust = Trust::new();
    for seed in 0..flights {
        let mut rng = spoof_corpus::Rng::new(seed * 7919 + 1);
        let speed = 30.0 * rng.uniform();
        let turn = 12.0 * (rng.uniform() - 0.5);
        let sigma = 0.2 + rng.uniform();
        let class = ridx::HorizontalAccuracy::from_metres((2.4477 * sigma) as f32);
        // The extension's vertical σ is σ too: its 95 % class, 1.96 σ.
        let vclass = ridx::VerticalAccuracy::from_metres((1.96 * sigma) as f32);
        let (mut east, mut north, mut heading) = (0.0f64, 0.0f64, 360.0 * rng.uniform());
        let mut tracker = Tracker::new();
        let id = basic_id(&serial((seed % 10) as u8));
        let mut counters = [0u8; 17];
        for i in 0..60u32 {
            let t = f64::from(i);
            let report = Report {
                t,
                east_m: east + sigma * rng.normal(),
                north_m: north + sigma * rng.normal(),
                altitude_m: 50.0,
                speed_mps: speed,
                direction_deg: heading,
                vertical_mps: 0.0,
            };
            let mut messages = second(&report, &id, &Claims { sigma_m: sigma, class, ..HONEST });
            if let ridx::Message::Location(l) = &mut messages[1] {
                *l = l.with_horiz_accuracy(class).with_vert_accuracy(vclass);
            }
            // Receive jitter of a few ms, one frame in ten lost.
            for (time, _, bytes) in frames(Link::BleLegacy, [0xC6, 0, 0, 0, 0, 1], t, &messages, &mut counters) {
                if rng.uniform() < 0.1 {
                    continue;
                }
                let frame = ridx::transport::sniffer::parse_remote_id(
                    ridx::transport::sniffer::LinkType::BluetoothLeLl,
                    &bytes,
                )
                .unwrap()
                .unwrap();
                tracker.receive_frame(START_UNIX_S + time + 0.003 * rng.uniform(), &frame);
            }
            let mean = (heading + turn / 2.0).to_radians();
            east += speed * mean.sin();
            north += speed * mean.cos();
            heading += turn;
            steps += 1;
            // Judge after every second, as a receiver would.
            if i >= 2 {
                let assessment = trust.assess(tracker.aircraft().next().unwrap());
                if assessment.verdict != TrustLevel::Plausible {
                    bad += 1;
                }
                for f in &assessment.findings {
                    let name = if f.severity > Severity::Note { f.check.as_str() } else { note_name(f.check.as_str()) };
                    *notes.entry(name).or_insert(0) += 1;
                }
            }
        }
    }
    (bad, notes, steps)
}

/// `check (note)`, for the simulation's tally of notes.
fn note_name(check: &'static str) -> &'static str {
    match check {
        "position_innovation" => "position_innovation (note)",
        "stale_location" => "stale_location (note)",
        "timestamp_backwards" => "timestamp_backwards (note)",
        "counter_stuck" => "counter_stuck (note)",
        "counter_backwards" => "counter_backwards (note)",
        "interval_below_observed" => "interval_below_observed (note)",
        "accuracy_class_below_sigma" => "accuracy_class_below_sigma (note)",
        other => other,
    }
}

#[test]
fn honest_traffic_stays_plausible() {
    // 200 flights × 58 judgements: the measurement of spec/trust.md ("False alarms").
    let (bad, notes, steps) = honest_simulation(200);
    println!("honest simulation: {steps} steps, {bad} non-plausible judgements, findings per judgement: {notes:?}");
    assert_eq!(bad, 0, "{notes:?}");
    assert!(notes.keys().all(|k| k.ends_with("(note)")), "{notes:?}");
}

/// The public spoof/flood benchmark's six scenarios, scored by its rules:
/// every attack alarmed (flood detection 100 %), the one real drone named
/// exactly where there is one (real-drone accuracy 100 %), no alarm on the
/// clean baseline (false positives 0 %).
#[test]
fn spoof_benchmark_passes_all_six_scenarios() {
    let trust = Trust::new();
    let (mut alarms_hit, mut alarms_total, mut real_hit, mut real_total, mut false_alarms) = (0, 0, 0, 0, 0);
    for (name, expect_alarm, real) in benchmark::GROUND_TRUTH {
        let tracker = benchmark::track(name);
        let scene = trust.judge_scene(&tracker);
        // The submission: an alarm, and the one plausible aircraft left named by its address.
        let named: Vec<String> = scene
            .plausible
            .iter()
            .filter_map(|id| tracker.get(*id))
            .flat_map(|a| a.transmitters().iter().map(|t| address_text(t.address())))
            .collect();
        let named_real = (scene.alarmed() && named.len() == 1).then(|| named[0].clone());
        println!(
            "{name}: alarms {:?}, plausible {named:?}",
            scene.alarms.iter().map(|a| (a.kind.as_str(), a.count)).collect::<Vec<_>>()
        );
        if expect_alarm {
            alarms_total += 1;
            alarms_hit += usize::from(scene.alarmed());
        } else {
            false_alarms += usize::from(scene.alarmed());
            assert!(
                tracker.aircraft().all(|a| trust.assess(a).verdict == TrustLevel::Plausible),
                "{name}: every honest drone plausible"
            );
        }
        if let Some(real) = real {
            real_total += 1;
            real_hit += usize::from(named_real.as_deref() == Some(real));
        }
    }
    println!(
        "flood detection {alarms_hit}/{alarms_total}, real drone {real_hit}/{real_total}, false positives {false_alarms}/1"
    );
    assert_eq!((alarms_hit, real_hit, false_alarms), (5, 2, 0));
}

fn address_text(a: [u8; 6]) -> String {
    a.iter().map(|b| format!("{b:02x}")).collect::<Vec<_>>().join(":")
}

// ---------------------------------------------------------------- properties

/// Any frame an adversary can send: a valid-typed 25-byte message or a pack of
/// them, random content, from one of four addresses, at a random time step.
fn adversarial_message() -> impl Strategy<Value = Vec<u8>> {
    (0u8..=5, proptest::array::uniform24(any::<u8>())).prop_map(|(kind, rest)| {
        let mut m = vec![kind << 4 | 2];
        m.extend_from_slice(&rest);
        m
    })
}

type AdversarialFrame = (f64, u8, u8, Vec<Vec<u8>>);

fn adversarial_frames() -> impl Strategy<Value = Vec<AdversarialFrame>> {
    proptest::collection::vec(
        (0.0..2.0f64, 0u8..4, any::<u8>(), proptest::collection::vec(adversarial_message(), 1..4)),
        1..40,
    )
}

fn adversarial_tracker(frames: &[AdversarialFrame]) -> Tracker {
    let mut tracker = Tracker::new();
    let mut time = 0.0;
    for (step, who, counter, messages) in frames {
        time += step;
        let address = [0xC7, 0, 0, 0, 0, *who];
        if messages.len() == 1 {
            let frame = RemoteIdFrame {
                transport: Transport::BleLegacy,
                address,
                counter: *counter,
                payload: &messages[0],
                phy: None,
                crc_ok: None,
            };
            tracker.receive_frame(time, &frame);
        } else {
            let mut payload = vec![0xF2, 25, messages.len() as u8];
            for m in messages {
                payload.extend_from_slice(m);
            }
            let frame = RemoteIdFrame {
                transport: Transport::WifiBeacon,
                address,
                counter: *counter,
                payload: &payload,
                phy: None,
                crc_ok: None,
            };
            tracker.receive_frame(time, &frame);
        }
    }
    tracker
}

/// The inputs at their largest of claim and bound: an upper bound on any
/// radius a policy can give (the "profile's bound from the same inputs").
fn upper(state: &AircraftState, params: &Parameters) -> AircraftState {
    let mut s = AircraftState::at(state.position.value.east_m, state.position.value.north_m, Source::Truth);
    let max = |v: Option<f64>, b: f64| v.map_or(b, |v| if v.is_finite() && v >= 0.0 { v.max(b) } else { 1e100 });
    s = s.with_airframe(max(state.airframe.map(|a| a.value.size_m), params.airframe_bound_m), true, Source::Bound);
    let sigma_bound = params.localization_bound_m / params.confidence_factor;
    s = s.with_sigma_h(max(state.sigma_h_m.map(|v| v.value), sigma_bound), Source::Bound);
    s = s.with_accuracy_bound(max(state.accuracy_bound_m.map(|v| v.value), params.localization_bound_m), Source::Bound);
    s = s.with_speed(max(state.speed_mps.map(|v| v.value), params.max_speed_mps), Source::Bound);
    let interval = state.interval_s.map(|v| v.value).filter(|v| *v > 0.0 || !v.is_finite());
    s.with_interval(max(interval, params.default_interval_s), Source::Bound)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// No sequence of broadcasts without a valid signature makes a radius
    /// under `conservative` smaller than the bounds alone; under
    /// `cooperative` none is smaller than with its contradicted claims
    /// replaced; and every radius lies between r_MAC and the profile's bound
    /// from the same inputs.
    #[test]
    fn no_broadcast_shrinks_a_radius_beyond_the_evidence(frames in adversarial_frames()) {
        let tracker = adversarial_tracker(&frames);
        let trust = Trust::new();
        let params = Parameters::default();
        let frame = LocalFrame::new(0.0, 0.0).unwrap();
        let judged: Vec<_> = tracker
            .aircraft()
            .filter_map(|a| Trust::judge(a, &frame, &trust.assess(a)).map(|(j, _)| j))
            .collect();
        for a in &judged {
            prop_assert!(a.trust != TrustLevel::Authenticated, "no key, no authentication");
            for b in &judged {
                let bounds = |j: &ridx::evaluation::Judged| {
                    AircraftState { interval_s: None, ..AircraftState::at(j.state.position.value.east_m, j.state.position.value.north_m, Source::Location) }
                };
                for profile in Profile::ALL {
                    let conservative = trusted_pair_radius(Policy::Conservative, profile, a, b, &params).radius.radius_m;
                    let alone = pair_radius(profile, &bounds(a), &bounds(b), &params).radius_m;
                    if profile != Profile::Mac {
                        prop_assert!(conservative >= alone, "{:?}: {} < bounds alone {}", profile, conservative, alone);
                    }
                    // Cooperative: at least the radius with only the contradicted claims replaced.
                    let corrected = |j: &ridx::evaluation::Judged| {
                        let only = ridx::evaluation::Judged { trust: TrustLevel::Authenticated, ..*j };
                        apply_policy(Policy::Conservative, &only, &params).0
                    };
                    let cooperative = trusted_pair_radius(Policy::Cooperative, profile, a, b, &params).radius.radius_m;
                    let replaced = pair_radius(profile, &corrected(a), &corrected(b), &params).radius_m;
                    prop_assert!(cooperative >= replaced, "{:?}: {} < {}", profile, cooperative, replaced);
                    // Between r_MAC and the profile's bound from the same inputs.
                    for policy in Policy::ALL {
                        let r = trusted_pair_radius(policy, profile, a, b, &params).radius.radius_m;
                        let mac = pair_radius(Profile::Mac, &a.state, &b.state, &params).radius_m;
                        let bound = pair_radius(profile, &upper(&a.state, &params), &upper(&b.state, &params), &params).radius_m;
                        prop_assert!(r.is_finite());
                        prop_assert!(r + 1e-9 >= mac.min(bound), "{:?} {:?}: {} < r_MAC {}", policy, profile, r, mac);
                        prop_assert!(r <= bound * (1.0 + 1e-12) + 1e-9, "{:?} {:?}: {} > bound {}", policy, profile, r, bound);
                    }
                }
            }
        }
    }
}
