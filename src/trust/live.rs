//! A live receiver: frames in, events out (feature `trust`).
//!
//! It composes the receiving layer (the tracker), the trust checks and the
//! evaluator, so it lives here, on top of all three.
//!
//! [`Live`] keeps a [`Tracker`], judges every aircraft with [`Trust`] and,
//! with [`ConflictConfig`], evaluates every pair of aircraft it holds under
//! a uNMAC [`Profile`] and a receiver [`Policy`]. Each frame given to
//! [`Live::receive`] may produce [`LiveEvent`]s:
//!
//! | event | when |
//! |---|---|
//! | `appeared` | the first frame of an aircraft |
//! | `changed` | its position, identities or transmitters changed; at most once per [`LiveConfig::change_interval_s`] |
//! | `verdict` | its trust verdict changed (assessed at most once per [`LiveConfig::assess_interval_s`]) |
//! | `expired` | not heard for [`LiveConfig::expire_after_s`], or merged into another aircraft |
//! | `conflict` | a pair's distance fell below its uNMAC radius; repeated (with `repeat: true`) at most once per [`ConflictConfig::repeat_interval_s`] while it lasts |
//! | `cleared` | the distance is back above the radius (by [`ConflictConfig::clear_margin`]), or an aircraft of the pair is gone |
//!
//! # Time model
//!
//! Every time here is **capture time**: the receive time the caller gives
//! with each frame (a pcap timestamp, a sensor's clock), in seconds. No wall
//! clock is read. Expiry, rate limits and the time to closest approach are
//! all measured in capture time, so a capture replayed from a file gives the
//! same events as it did live, at any speed. The clock is the latest capture
//! time seen ([`Live::now`]); a frame older than that (out of order, from a
//! slower sensor) is filed at its own time but does not move the clock back.
//! [`Live::advance`] moves the clock without a frame (to expire aircraft
//! when the radio goes quiet).
//!
//! # Conflicts
//!
//! When an aircraft's Location changes, its evaluator input is assembled
//! from its latest messages ([`Trust::judge`], its observed Location
//! interval as Δt when it declares none) and paired with every other
//! aircraft's latest input: the pair radius is
//! [`trusted_pair_radius`] (the radius `ridx unmac --policy` computes for
//! the same messages) and the distance is [`distance_m`] between the two
//! latest positions. Positions are projected to a local frame centred on
//! the first Location received ([`LocalFrame`]); aircraft within tens of
//! kilometres of it are placed to well under a metre.
//!
//! The time to closest approach extrapolates both latest positions along
//! their broadcast velocities (straight, constant speed), from the capture
//! time of the newer one.
//!
//! Memory: per aircraft one cached input and verdict; per pair in conflict
//! one [`Alert`]. The tracker's own caps ([`TrackerConfig::max_aircraft`])
//! bound the rest.

use alloc::collections::BTreeMap;
use alloc::string::String;
use alloc::vec::Vec;

use crate::evaluation::encounter::{Track, cpa};
use crate::evaluation::overrides::trusted_pair_radius;
use crate::evaluation::projection::LocalFrame;
use crate::evaluation::{Judged, Parameters, Policy, Profile, TrustLevel, distance_m};
use crate::tracker::{Aircraft, AircraftId, FrameOutcome, Tracker, TrackerConfig};
use crate::transport::RemoteIdFrame;
use crate::trust::Trust;

/// Settings of a [`Live`] receiver. Times are capture seconds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LiveConfig {
    /// The tracker's settings.
    pub tracker: TrackerConfig,
    /// An aircraft not heard from for this long expires (default 30 s).
    pub expire_after_s: f64,
    /// Least time between two `changed` events of one aircraft (default 1 s).
    pub change_interval_s: f64,
    /// Least time between two trust assessments of one aircraft (default 1 s).
    pub assess_interval_s: f64,
    /// Pair evaluation, off when `None` (the default).
    pub conflicts: Option<ConflictConfig>,
}

impl Default for LiveConfig {
    fn default() -> Self {
        LiveConfig {
            tracker: TrackerConfig::default(),
            expire_after_s: 30.0,
            change_interval_s: 1.0,
            assess_interval_s: 1.0,
            conflicts: None,
        }
    }
}

/// How pairs are evaluated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConflictConfig {
    /// The uNMAC profile of the radius.
    pub profile: Profile,
    /// Which claims may shrink the radius.
    pub policy: Policy,
    /// The evaluator's parameters.
    pub params: Parameters,
    /// While a conflict lasts, it is alerted again at most this often (default 5 s).
    pub repeat_interval_s: f64,
    /// A conflict clears once the distance is at least `radius × (1 + clear_margin)`
    /// (default 0.05), so a pair hovering at the radius does not flap.
    pub clear_margin: f64,
}

impl ConflictConfig {
    /// A profile and a policy, with the default parameters, repeat interval and margin.
    pub fn new(profile: Profile, policy: Policy) -> Self {
        ConflictConfig { profile, policy, params: Parameters::default(), repeat_interval_s: 5.0, clear_margin: 0.05 }
    }
}

/// What a live receiver reports (module docs). As JSON (feature `serde`):
/// an object with `"event"` naming the variant and the fields of its value.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(tag = "event", rename_all = "snake_case"))]
pub enum LiveEvent {
    /// The first frame of an aircraft.
    Appeared(AircraftView),
    /// The aircraft changed (rate-limited).
    Changed(AircraftView),
    /// Its trust verdict changed.
    Verdict(VerdictChange),
    /// It is gone: expired or merged into another.
    Expired(Expiry),
    /// A pair's distance is below its radius.
    Conflict(Alert),
    /// A pair's conflict is over.
    Cleared(Alert),
}

impl LiveEvent {
    /// The capture time of the event.
    pub fn time(&self) -> f64 {
        match self {
            LiveEvent::Appeared(a) | LiveEvent::Changed(a) => a.time,
            LiveEvent::Verdict(v) => v.time,
            LiveEvent::Expired(e) => e.time,
            LiveEvent::Conflict(a) | LiveEvent::Cleared(a) => a.time,
        }
    }
}

/// An aircraft as an event shows it.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct AircraftView {
    /// Capture time of the event (s).
    pub time: f64,
    /// The tracker's number ([`AircraftId`]).
    pub aircraft: u64,
    /// The first UAS ID announced (text, or hex for a binary ID).
    pub uas_id: Option<String>,
    /// Its transmitters.
    pub transmitters: Vec<TransmitterView>,
    /// Its latest Location, if any.
    pub position: Option<PositionView>,
    /// The trust verdict (`plausible`, `suspicious`, `spoofed`, `authenticated`).
    pub verdict: String,
}

/// One transmitter of an aircraft.
#[derive(Debug, Clone, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct TransmitterView {
    /// `ble_legacy`, `ble_extended`, `wifi_beacon` or `wifi_nan`.
    pub transport: String,
    /// The address, `aa:bb:cc:dd:ee:ff`.
    pub address: String,
}

/// An aircraft's latest Location.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct PositionView {
    /// Latitude (degrees).
    pub latitude: f64,
    /// Longitude (degrees).
    pub longitude: f64,
    /// Geodetic altitude (m), when known.
    pub altitude_geo_m: Option<f64>,
    /// Ground speed (m/s), when known.
    pub speed_mps: Option<f64>,
    /// Track direction (degrees from true north), when known.
    pub direction_deg: Option<f64>,
    /// When the Location was received (capture s).
    pub time: f64,
}

/// A trust verdict that changed.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct VerdictChange {
    /// Capture time (s).
    pub time: f64,
    /// The aircraft.
    pub aircraft: u64,
    /// The previous verdict.
    pub from: String,
    /// The new one.
    pub to: String,
    /// The checks behind it (findings above note).
    pub reasons: Vec<String>,
}

/// An aircraft that is gone.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Expiry {
    /// Capture time (s).
    pub time: f64,
    /// The aircraft.
    pub aircraft: u64,
    /// When it was last heard (capture s).
    pub last_seen: f64,
    /// `expired` (not heard) or `merged` (the tracker found it is another aircraft).
    pub reason: String,
}

/// A pair in conflict, or one whose conflict cleared.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Alert {
    /// Capture time (s) of the Location that decided it.
    pub time: f64,
    /// The two aircraft, smaller number first.
    pub aircraft: [u64; 2],
    /// Their UAS IDs.
    pub uas_ids: [Option<String>; 2],
    /// Distance between their latest positions (m).
    pub distance_m: f64,
    /// The pair's uNMAC radius (m): `airframe_m + localization_m + mobility_m`.
    pub radius_m: f64,
    /// Airframe term (m).
    pub airframe_m: f64,
    /// Localization term (m).
    pub localization_m: f64,
    /// Mobility term (m).
    pub mobility_m: f64,
    /// The profile (`remote_id`, `candidate_1`, …).
    pub profile: String,
    /// The policy (`conservative` or `cooperative`).
    pub policy: String,
    /// The two aircraft's trust levels.
    pub trust: [String; 2],
    /// Seconds from `time` to the closest approach along the broadcast
    /// velocities (0 when the pair is already separating); `None` without
    /// both velocities.
    pub time_to_closest_approach_s: Option<f64>,
    /// The distance at that closest approach (m).
    pub closest_approach_m: Option<f64>,
    /// A repeat of an alert still in force (rate-limited), not a new conflict.
    pub repeat: bool,
}

/// Horizon of the closest-approach extrapolation (s).
const CPA_HORIZON_S: f64 = 3600.0;

/// What the receiver keeps per aircraft besides the tracker's record.
#[derive(Debug, Clone)]
struct Known {
    verdict: TrustLevel,
    reasons: Vec<String>,
    assessed_at: f64,
    corrections: [Option<crate::evaluation::overrides::Correction>; 6],
    /// The policy refuses this aircraft's claims (non-compliant under `refusing_noncompliant`).
    claims_refused: bool,
    changed_at: f64,
    /// What `changed` compares: Location time, transmitters, Basic IDs.
    signature: (f64, usize, usize),
    /// The Location time the cached input was built from.
    input_location_time: f64,
    input: Option<Judged>,
    last_seen: f64,
}

#[derive(Debug, Clone)]
struct PairState {
    alert: Alert,
    alerted_at: f64,
}

/// A live receiver (module docs).
///
/// ```
/// use ridx::trust::live::{Live, LiveConfig, LiveEvent};
/// use ridx::transport::{BlePhy, ble};
/// use ridx::{Location, Message};
///
/// let mut live = Live::new(LiveConfig::default(), ridx::trust::Trust::new());
/// let mut air = [0u8; 64];
/// let n = ble::build_legacy([0xC0, 1, 2, 3, 4, 5], 0, &Message::from(Location::default()).encode(), &mut air)?;
/// let frame = ble::parse_link_layer(&air[..n], BlePhy::Le1M)?.expect("a Remote ID frame");
/// let mut events = Vec::new();
/// live.receive(10.0, &frame, &mut events);
/// assert!(matches!(&events[..], [LiveEvent::Appeared(a)] if a.aircraft == 0));
/// events.clear();
/// live.advance(100.0, &mut events);
/// assert!(matches!(&events[..], [LiveEvent::Expired(e)] if e.reason == "expired"));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug)]
pub struct Live {
    config: LiveConfig,
    trust: Trust,
    tracker: Tracker,
    known: BTreeMap<AircraftId, Known>,
    pairs: BTreeMap<(AircraftId, AircraftId), PairState>,
    frame: Option<LocalFrame>,
    now: f64,
    swept_at: f64,
}

impl Live {
    /// A receiver with these settings and trust checks.
    pub fn new(config: LiveConfig, trust: Trust) -> Self {
        Live {
            config,
            trust,
            tracker: Tracker::with_config(config.tracker),
            known: BTreeMap::new(),
            pairs: BTreeMap::new(),
            frame: None,
            now: f64::NEG_INFINITY,
            swept_at: f64::NEG_INFINITY,
        }
    }

    /// The tracker.
    pub fn tracker(&self) -> &Tracker {
        &self.tracker
    }

    /// The trust checks it judges with.
    pub fn trust(&self) -> &Trust {
        &self.trust
    }

    /// The settings.
    pub fn config(&self) -> &LiveConfig {
        &self.config
    }

    /// The latest capture time seen (s); −∞ before the first frame.
    pub fn now(&self) -> f64 {
        self.now
    }

    /// An aircraft's latest verdict.
    pub fn verdict(&self, aircraft: AircraftId) -> Option<TrustLevel> {
        self.known.get(&aircraft).map(|k| k.verdict)
    }

    /// The pairs in conflict now, with their latest alert.
    pub fn conflicts(&self) -> impl Iterator<Item = &Alert> {
        self.pairs.values().map(|p| &p.alert)
    }

    /// Files a frame received at capture time `time` (s) and appends what
    /// it caused to `events`. Frames with a non-finite time are refused
    /// (`Ignored(BadPayload)` is not used for them: nothing is filed and
    /// `None` is returned).
    pub fn receive(
        &mut self,
        time: f64,
        frame: &RemoteIdFrame<'_>,
        events: &mut Vec<LiveEvent>,
    ) -> Option<FrameOutcome> {
        if !time.is_finite() {
            return None;
        }
        let outcome = self.tracker.receive_frame(time, frame);
        self.advance(time, events);
        if let FrameOutcome::Tracked { aircraft, .. } = outcome {
            self.update(aircraft, events);
        }
        Some(outcome)
    }

    /// Moves the clock to `time` (never back) and, at most once per second
    /// of capture time, expires the aircraft not heard for
    /// [`LiveConfig::expire_after_s`] and reports the ones merged away.
    pub fn advance(&mut self, time: f64, events: &mut Vec<LiveEvent>) {
        if time.is_nan() || time <= self.now {
            return;
        }
        self.now = time;
        if time - self.swept_at < 1.0 {
            return;
        }
        self.swept_at = time;
        self.tracker.expire(time, self.config.expire_after_s);
        let gone: Vec<AircraftId> = self.known.keys().copied().filter(|id| self.tracker.get(*id).is_none()).collect();
        for id in gone {
            let Some(known) = self.known.remove(&id) else { continue };
            let reason = if time - known.last_seen > self.config.expire_after_s { "expired" } else { "merged" };
            self.forget_pairs(id, time, events);
            events.push(LiveEvent::Expired(Expiry {
                time,
                aircraft: id.0,
                last_seen: known.last_seen,
                reason: reason.into(),
            }));
        }
    }

    /// Clears every conflict of `id`.
    fn forget_pairs(&mut self, id: AircraftId, time: f64, events: &mut Vec<LiveEvent>) {
        let keys: Vec<_> = self.pairs.keys().copied().filter(|(a, b)| *a == id || *b == id).collect();
        for key in keys {
            if let Some(pair) = self.pairs.remove(&key) {
                events.push(LiveEvent::Cleared(Alert { time, repeat: false, ..pair.alert }));
            }
        }
    }

    fn update(&mut self, id: AircraftId, events: &mut Vec<LiveEvent>) {
        let Some(aircraft) = self.tracker.get(id) else { return };
        let time = aircraft.seen().1;
        let location_time = aircraft.location().map_or(f64::NAN, |(_, r)| r.time);
        let signature = (location_time, aircraft.transmitters().len(), aircraft.basic_ids().count());
        if self.frame.is_none()
            && let Some((location, _)) = aircraft.location()
        {
            self.frame = LocalFrame::new(location.latitude().degrees(), location.longitude().degrees());
        }
        let config = self.config;
        let is_new = !self.known.contains_key(&id);
        let known = self.known.entry(id).or_insert_with(|| Known {
            verdict: TrustLevel::Plausible,
            reasons: Vec::new(),
            assessed_at: f64::NEG_INFINITY,
            corrections: [None; 6],
            claims_refused: false,
            changed_at: f64::NEG_INFINITY,
            signature,
            input_location_time: f64::NAN,
            input: None,
            last_seen: time,
        });
        known.last_seen = time;
        // Trust, at most once per assess interval (and on the first frame).
        if time - known.assessed_at >= config.assess_interval_s {
            let assessment = self.trust.assess(aircraft);
            known.assessed_at = time;
            known.corrections = assessment.corrections;
            known.claims_refused = assessment.claims_refused;
            let reasons: Vec<String> = assessment.reasons().map(|f| String::from(f.check.as_str())).collect();
            if assessment.verdict != known.verdict && !is_new {
                events.push(LiveEvent::Verdict(VerdictChange {
                    time,
                    aircraft: id.0,
                    from: known.verdict.as_str().into(),
                    to: assessment.verdict.as_str().into(),
                    reasons: reasons.clone(),
                }));
            }
            if assessment.verdict != known.verdict {
                // A new verdict changes the input's trust level.
                known.input_location_time = f64::NAN;
            }
            known.verdict = assessment.verdict;
            known.reasons = reasons;
        }
        if is_new {
            events.push(LiveEvent::Appeared(view(aircraft, time, known.verdict)));
        } else if signature != known.signature && time - known.changed_at >= config.change_interval_s {
            known.changed_at = time;
            known.signature = signature;
            events.push(LiveEvent::Changed(view(aircraft, time, known.verdict)));
        }
        let Some(conflicts) = config.conflicts else { return };
        // The evaluator input, when the Location (or the verdict) changed.
        if known.input_location_time.to_bits() == location_time.to_bits() {
            return;
        }
        known.input_location_time = location_time;
        let Some(frame) = self.frame else { return };
        let assessment = crate::trust::Assessment {
            verdict: known.verdict,
            findings: Vec::new(),
            corrections: known.corrections,
            compliance: Vec::new(),
            claims_refused: known.claims_refused,
        };
        known.input = Trust::judge(aircraft, &frame, &assessment).map(|(judged, _)| judged);
        let Some(input) = known.input else { return };
        let others: Vec<(AircraftId, Judged, f64)> = self
            .known
            .iter()
            .filter(|(other, _)| **other != id)
            .filter_map(|(other, k)| Some((*other, k.input?, k.input_location_time)))
            .collect();
        for (other, other_input, other_time) in others {
            self.evaluate_pair(&conflicts, (id, input, location_time), (other, other_input, other_time), events);
        }
    }

    fn evaluate_pair(
        &mut self,
        config: &ConflictConfig,
        this: (AircraftId, Judged, f64),
        other: (AircraftId, Judged, f64),
        events: &mut Vec<LiveEvent>,
    ) {
        let (a, b) = if this.0 < other.0 { (this, other) } else { (other, this) };
        let time = this.2;
        let trusted = trusted_pair_radius(config.policy, config.profile, &a.1, &b.1, &config.params);
        let radius = trusted.radius;
        let distance = distance_m(&a.1.state, &b.1.state);
        let key = (a.0, b.0);
        let violated = radius.is_violated_by(distance);
        match self.pairs.get_mut(&key) {
            None if violated => {
                let alert = self.alert(config, (a, b), time, distance, &trusted, false);
                events.push(LiveEvent::Conflict(alert.clone()));
                self.pairs.insert(key, PairState { alert, alerted_at: time });
            }
            None => {}
            Some(_) if distance >= radius.radius_m * (1.0 + config.clear_margin) => {
                let alert = self.alert(config, (a, b), time, distance, &trusted, false);
                self.pairs.remove(&key);
                events.push(LiveEvent::Cleared(alert));
            }
            Some(pair) => {
                let due = time - pair.alerted_at >= config.repeat_interval_s;
                let alert = self.alert(config, (a, b), time, distance, &trusted, true);
                if let Some(pair) = self.pairs.get_mut(&key) {
                    if due && violated {
                        pair.alerted_at = time;
                        events.push(LiveEvent::Conflict(alert.clone()));
                    }
                    pair.alert = Alert { repeat: false, ..alert };
                }
            }
        }
    }

    fn alert(
        &self,
        config: &ConflictConfig,
        ((a, ja, ta), (b, jb, tb)): ((AircraftId, Judged, f64), (AircraftId, Judged, f64)),
        time: f64,
        distance_m: f64,
        trusted: &crate::evaluation::TrustedRadius,
        repeat: bool,
    ) -> Alert {
        let uas_id = |id: AircraftId| self.tracker.get(id).and_then(uas_id_of);
        // The broadcast velocity: the Location's speed and track direction.
        let track = |id: AircraftId, j: &Judged, t: f64| {
            let (location, _) = self.tracker.get(id)?.location()?;
            let speed = finite(location.speed_horizontal().metres_per_second())?;
            let direction = finite(location.direction().degrees())?;
            let v = crate::evaluation::Velocity::from_speed_direction(speed, direction);
            let p = j.state.position.value;
            Some(Track {
                start: [p.east_m, p.north_m],
                velocity: [v.east_mps, v.north_mps],
                t_start_s: t,
                t_end_s: t + CPA_HORIZON_S,
            })
        };
        // Both tracks from the newer Location's time (the older one extrapolated to it).
        let closest = match (track(a, &ja, ta), track(b, &jb, tb)) {
            (Some(x), Some(y)) => {
                let start = ta.max(tb);
                let at = |t: Track| Track { start: t.position_at(start), t_start_s: start, ..t };
                cpa(&at(x), &at(y)).map(|c| (c.time_s - start, c.distance_m))
            }
            _ => None,
        };
        let r = trusted.radius;
        Alert {
            time,
            aircraft: [a.0, b.0],
            uas_ids: [uas_id(a), uas_id(b)],
            distance_m,
            radius_m: r.radius_m,
            airframe_m: r.airframe_m,
            localization_m: r.localization_m,
            mobility_m: r.mobility_m,
            profile: config.profile.as_str().into(),
            policy: config.policy.as_str().into(),
            trust: [trusted.trust[0].as_str().into(), trusted.trust[1].as_str().into()],
            time_to_closest_approach_s: closest.map(|c| c.0),
            closest_approach_m: closest.map(|c| c.1),
            repeat,
        }
    }
}

/// An aircraft's first UAS ID: the text of a text ID, else hex.
fn uas_id_of(aircraft: &Aircraft) -> Option<String> {
    let (basic_id, _) = aircraft.basic_ids().next()?;
    Some(if basic_id.id_type().is_text() {
        basic_id.uas_id_text().iter().map(|&b| char::from(b)).collect()
    } else {
        hex(&basic_id.uas_id().0)
    })
}

fn hex(bytes: &[u8]) -> String {
    const DIGITS: &[u8; 16] = b"0123456789abcdef";
    let mut out = String::with_capacity(bytes.len() * 2);
    for b in bytes {
        out.push(char::from(DIGITS[usize::from(b >> 4)]));
        out.push(char::from(DIGITS[usize::from(b & 0xF)]));
    }
    out
}

fn address_text(address: &[u8; 6]) -> String {
    let mut out = String::with_capacity(17);
    for (i, b) in address.iter().enumerate() {
        if i > 0 {
            out.push(':');
        }
        out.push_str(&hex(&[*b]));
    }
    out
}

fn finite(v: Option<f32>) -> Option<f64> {
    v.map(f64::from).filter(|v| v.is_finite())
}

fn view(aircraft: &Aircraft, time: f64, verdict: TrustLevel) -> AircraftView {
    AircraftView {
        time,
        aircraft: aircraft.id().0,
        uas_id: uas_id_of(aircraft),
        transmitters: aircraft
            .transmitters()
            .iter()
            .map(|t| TransmitterView { transport: t.transport().as_str().into(), address: address_text(&t.address()) })
            .collect(),
        position: aircraft.location().map(|(l, received)| PositionView {
            latitude: l.latitude().degrees(),
            longitude: l.longitude().degrees(),
            altitude_geo_m: finite(l.altitude_geo().metres()),
            speed_mps: finite(l.speed_horizontal().metres_per_second()),
            direction_deg: finite(l.direction().degrees()),
            time: received.time,
        }),
        verdict: verdict.as_str().into(),
    }
}
