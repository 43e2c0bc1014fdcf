//! Trust: a verdict per aircraft and per transmitter, from the tracker's
//! history, and the evaluator's inputs it justifies (feature `trust`).
//!
//! What lives where: the verdicts and their checks here, the identity checks
//! (`identity`), the physical-plausibility checks (`physics`) and the DRIP
//! signature check (`drip`, feature `drip`).
//!
//! Standard Remote ID is unauthenticated: a five-dollar board can broadcast
//! aircraft that are not there, and a faulty or hostile transmitter can
//! claim σ = 1 cm, a 10 cm airframe and Δt = 1 ms. [`Trust::assess`] judges
//! an aircraft from what the tracker kept ([`Aircraft::history`], counters,
//! identities, claims, the assembled Authentication) with the checks of
//! `spec/trust.md`, each a named [`Check`] with its [`Finding`]s (the
//! evidence: a value against its limit, how often, when). The verdict
//! ([`TrustLevel`]):
//!
//! - `spoofed` when a finding of severity [`Severity::Spoofed`] is present
//!   (e.g. a forged signature, a cloned UAS ID in two places at once,
//!   identities changing on one transmitter, repeated teleports);
//! - else `suspicious` when a finding of severity [`Severity::Suspicious`] is;
//! - else `authenticated` when a DRIP signature from a trusted key (feature
//!   `drip`) covers the aircraft's latest Location (and extension, if any);
//! - else `plausible`.
//!
//! [`Trust::judge`] turns the verdict and the contradicted claims'
//! corrections into the evaluator's [`Judged`] input; a receiver
//! [`Policy`] then decides which claims a radius may use
//! ([`crate::evaluation::overrides`]).
//!
//! Memory: an assessment allocates its findings (at most one per check and
//! transmitter) and the projected history (at most [`crate::tracker::HISTORY`] points).

use alloc::vec::Vec;

use crate::evaluation::messages::{Assembled, assemble};
use crate::evaluation::overrides::{Contradiction, Correction, Input};
pub use crate::evaluation::overrides::{Judged, Policy, TrustLevel};
use crate::evaluation::params::CONFIDENCE_FACTOR;
use crate::evaluation::projection::LocalFrame;
use crate::message::{Message, MessageType};
use crate::tracker::{Aircraft, Fix};
use crate::{HorizontalAccuracy, IdType, VerticalAccuracy};

#[cfg(feature = "drip")]
pub mod drip;
pub mod identity;
pub mod live;
mod physics;
pub mod scene;

pub use live::{Live, LiveConfig, LiveEvent};
pub use physics::{INNOVATION_THRESHOLD, TELEPORT_SPEED_MPS};

/// The verdict on an aircraft or a transmitter: the evaluator's trust level.
pub type Verdict = TrustLevel;

/// A named trust check (`spec/trust.md` documents each, with its false-alarm rate).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Check {
    /// A position step against reported velocity × elapsed time and the errors.
    PositionInnovation,
    /// A step whose implied speed exceeds 150 m/s beyond what the errors allow.
    Teleport,
    /// The reported velocities, integrated over the history, against the displacement.
    TrackVsVelocity,
    /// The reported vertical speeds, integrated, against the altitude change.
    VerticalRate,
    /// A Location timestamp older than another one received before it.
    TimestampBackwards,
    /// A Location whose timestamp lags the receive time far more than the freshest one's.
    StaleLocation,
    /// The message counter stands still while the content changes.
    CounterStuck,
    /// The message counter goes backwards within two seconds.
    CounterBackwards,
    /// One transmitter announced several UAS IDs of the same type.
    IdentityChange,
    /// One UAS ID from transmitters in places too far apart at the same time.
    ClonedId,
    /// A serial number that does not follow ANSI/CTA-2063-A.
    SerialNumberFormat,
    /// An operator ID that claims an EASA state but does not follow the EU format.
    OperatorIdFormat,
    /// The extension's σ fits a finer accuracy class than the Location declares.
    SigmaBelowAccuracyClass,
    /// `k·σ` exceeds the declared accuracy class bound.
    AccuracyClassBelowSigma,
    /// The extension's vertical σ fits a finer vertical class than declared.
    VerticalSigmaBelowAccuracyClass,
    /// The declared Δt is shorter than the observed broadcast interval.
    IntervalBelowObserved,
    /// A declared actual airframe exceeds an upper bound the aircraft declared.
    AirframeAboveDeclaredBound,
    /// A DRIP signature that does not verify against the trusted key of its DET.
    SignatureInvalid,
    /// A DRIP signature that verifies (severity note: the verdict says what it covers).
    SignatureValid,
    /// Compliance: no Basic ID heard from an aircraft heard for a while.
    BasicIdMissing,
    /// Compliance: no Location heard from an aircraft heard for a while.
    LocationMissing,
    /// The Location's counter and timestamp stand still while the frames keep coming.
    BroadcastFrozen,
    /// The Location timestamps sit far from the (absolute) receive time.
    TimestampFarFromReceiveTime,
    /// The System message's timestamp sits far from the (absolute) receive time.
    SystemTimestampFar,
    /// A DRIP signature that does not verify over pages that may belong to
    /// two messages (a lost page 0, an injected page): a reception fault, a note.
    SignatureOverMixedPages,
}

impl Check {
    /// Stable lower-case name.
    pub const fn as_str(self) -> &'static str {
        match self {
            Check::PositionInnovation => "position_innovation",
            Check::Teleport => "teleport",
            Check::TrackVsVelocity => "track_vs_velocity",
            Check::VerticalRate => "vertical_rate",
            Check::TimestampBackwards => "timestamp_backwards",
            Check::StaleLocation => "stale_location",
            Check::CounterStuck => "counter_stuck",
            Check::CounterBackwards => "counter_backwards",
            Check::IdentityChange => "identity_change",
            Check::ClonedId => "cloned_id",
            Check::SerialNumberFormat => "serial_number_format",
            Check::OperatorIdFormat => "operator_id_format",
            Check::SigmaBelowAccuracyClass => "sigma_below_accuracy_class",
            Check::AccuracyClassBelowSigma => "accuracy_class_below_sigma",
            Check::VerticalSigmaBelowAccuracyClass => "vertical_sigma_below_accuracy_class",
            Check::IntervalBelowObserved => "interval_below_observed",
            Check::AirframeAboveDeclaredBound => "airframe_above_declared_bound",
            Check::SignatureInvalid => "signature_invalid",
            Check::SignatureValid => "signature_valid",
            Check::BasicIdMissing => "basic_id_missing",
            Check::LocationMissing => "location_missing",
            Check::BroadcastFrozen => "broadcast_frozen",
            Check::TimestampFarFromReceiveTime => "timestamp_far_from_receive_time",
            Check::SystemTimestampFar => "system_timestamp_far",
            Check::SignatureOverMixedPages => "signature_over_mixed_pages",
        }
    }
}

/// How much a finding weighs in the verdict.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Severity {
    /// Reported (and any correction applied); no effect on the verdict.
    Note,
    /// Makes the verdict at most `suspicious`.
    Suspicious,
    /// Makes the verdict `spoofed`.
    Spoofed,
}

impl Severity {
    /// Stable lower-case name.
    pub const fn as_str(self) -> &'static str {
        match self {
            Severity::Note => "note",
            Severity::Suspicious => "suspicious",
            Severity::Spoofed => "spoofed",
        }
    }
}

/// What a check found: the evidence.
#[derive(Debug, Clone, PartialEq)]
pub struct Finding {
    /// The check.
    pub check: Check,
    /// Its weight.
    pub severity: Severity,
    /// The worst observed value (the check's unit: m, s, a count; see `spec/trust.md`).
    pub value: f64,
    /// The limit it was held against.
    pub limit: f64,
    /// How many times the check failed in the history.
    pub count: u32,
    /// Receive time of the latest failure (s).
    pub time: f64,
    /// The transmitter address it concerns, when one.
    pub address: Option<[u8; 6]>,
}

/// What [`Trust::assess`] concluded.
#[derive(Debug, Clone, PartialEq)]
pub struct Assessment {
    /// The verdict.
    pub verdict: Verdict,
    /// Every finding, notes included, in check order.
    pub findings: Vec<Finding>,
    /// Corrections of the contradicted claims, for [`Judged`].
    pub corrections: [Option<Correction>; 6],
    /// Compliance findings (`spec/trust.md` §4.5): what the standards
    /// require that this aircraft does not do. They are not evidence of a
    /// fake and never change the verdict; [`Trust::refusing_noncompliant`]
    /// makes [`Trust::judge`] refuse the claims of an aircraft that has any.
    pub compliance: Vec<Finding>,
    /// The claims are refused by the policy option (not the verdict).
    pub claims_refused: bool,
}

impl Assessment {
    /// The findings that weigh in the verdict (severity above note): the reasons.
    pub fn reasons(&self) -> impl Iterator<Item = &Finding> {
        self.findings.iter().filter(|f| f.severity > Severity::Note)
    }
}

/// Evaluates findings into counts and a severity by count thresholds.
struct Tally {
    check: Check,
    count: u32,
    worst: f64,
    limit: f64,
    time: f64,
}

impl Tally {
    fn new(check: Check) -> Self {
        Tally { check, count: 0, worst: 0.0, limit: 0.0, time: 0.0 }
    }

    fn fail(&mut self, value: f64, limit: f64, time: f64) {
        self.count += 1;
        if self.count == 1 || value / limit.max(f64::MIN_POSITIVE) > self.worst / self.limit.max(f64::MIN_POSITIVE) {
            self.worst = value;
            self.limit = limit;
        }
        if time > self.time || self.count == 1 {
            self.time = time;
        }
    }

    /// Severity `Note` for 1 ≤ count < `suspicious_at`, and so on; nothing for 0.
    fn finding(&self, suspicious_at: u32, spoofed_at: u32, address: Option<[u8; 6]>) -> Option<Finding> {
        (self.count > 0).then_some(Finding {
            check: self.check,
            severity: if self.count >= spoofed_at {
                Severity::Spoofed
            } else if self.count >= suspicious_at {
                Severity::Suspicious
            } else {
                Severity::Note
            },
            value: self.worst,
            limit: self.limit,
            count: self.count,
            time: self.time,
            address,
        })
    }
}

/// Never reached: a count threshold that disables a severity.
const NEVER: u32 = u32::MAX;

/// Innovation failures in the history that make a transmitter suspicious:
/// two (one is a note: at 1e-4 per step, two in 15 steps is about 1e-6).
pub const INNOVATION_FAILURES_SUSPICIOUS: u32 = 2;
/// A Location lagging the freshest by more than this (s) is stale.
pub const STALE_LAG_S: f64 = 5.0;
/// Counter anomalies (stuck or backwards) that make a transmitter suspicious.
pub const COUNTER_ANOMALIES_SUSPICIOUS: u32 = 3;
/// Declared Δt below this fraction of the observed interval is suspicious
/// (above it, below 1: a note, the observed interval still wins).
pub const INTERVAL_TOLERANCE: f64 = 0.75;
/// Location receptions needed before the declared Δt is compared with the observed interval.
pub const INTERVAL_MIN_RECEPTIONS: u64 = 4;
/// Fixes from two transmitters at most this far apart in time (s) are compared for a clone.
pub const CLONE_WINDOW_S: f64 = 1.0;

/// The trust checks, with the keys the receiver trusts.
#[derive(Debug, Clone, Default)]
pub struct Trust {
    #[cfg(feature = "drip")]
    keys: drip::TrustedKeys,
    refuse_noncompliant: bool,
}

/// The fixes of one aircraft projected in one frame, grouped by address.
struct Tracks {
    groups: Vec<([u8; 6], Vec<physics::Point>)>,
}

impl Tracks {
    fn of(aircraft: &Aircraft) -> Self {
        let fixes: Vec<Fix> = aircraft.history().copied().collect();
        let mut points = physics::points(&fixes);
        points.sort_by(|a, b| a.time.total_cmp(&b.time));
        let mut groups: Vec<([u8; 6], Vec<physics::Point>)> = Vec::new();
        for p in points {
            match groups.iter_mut().find(|(a, _)| *a == p.address) {
                Some((_, g)) => g.push(p),
                None => groups.push((p.address, alloc::vec![p])),
            }
        }
        Tracks { groups }
    }
}

impl Trust {
    /// The checks with no trusted keys (nothing can be `authenticated`).
    pub fn new() -> Self {
        Self::default()
    }

    /// The checks with these trusted keys.
    #[cfg(feature = "drip")]
    pub fn with_keys(keys: drip::TrustedKeys) -> Self {
        Trust { keys, refuse_noncompliant: false }
    }

    /// The same checks, whose [`Trust::judge`] refuses (treats as not
    /// trusted) the claims of an aircraft with compliance findings: a
    /// receiver policy, not a verdict.
    pub fn refusing_noncompliant(self, refuse: bool) -> Self {
        let mut trust = self;
        trust.refuse_noncompliant = refuse;
        trust
    }

    /// The trusted keys.
    #[cfg(feature = "drip")]
    pub fn keys(&self) -> &drip::TrustedKeys {
        &self.keys
    }

    /// Judges an aircraft (module docs).
    pub fn assess(&self, aircraft: &Aircraft) -> Assessment {
        let tracks = Tracks::of(aircraft);
        let mut findings = Vec::new();
        for (address, points) in &tracks.groups {
            physics_findings(points, Some(*address), &mut findings);
            timing_findings(points, Some(*address), &mut findings);
        }
        counter_findings(aircraft, None, &mut findings);
        frozen_findings(aircraft, None, &mut findings);
        system_time_findings(aircraft, &mut findings);
        identity_findings(aircraft, &tracks, &mut findings);
        let corrections = claim_findings(aircraft, &mut findings);
        let covered = self.authentication_findings(aircraft, &mut findings);
        findings.sort_by_key(|f| f.check);
        let compliance = compliance_findings(aircraft);
        let claims_refused = self.refuse_noncompliant && !compliance.is_empty();
        Assessment { verdict: verdict(&findings, covered), findings, corrections, compliance, claims_refused }
    }

    /// Judges one transmitter of an aircraft (index into
    /// [`Aircraft::transmitters`]): the track-physics, time and counter checks on its
    /// own receptions, and a cloned-ID finding when it is one of the places.
    /// Identity, claim and signature checks are the aircraft's.
    pub fn assess_transmitter(&self, aircraft: &Aircraft, index: usize) -> Option<Assessment> {
        let transmitter = aircraft.transmitters().get(index)?;
        let address = transmitter.address();
        let tracks = Tracks::of(aircraft);
        let mut findings = Vec::new();
        if let Some((_, points)) = tracks.groups.iter().find(|(a, _)| *a == address) {
            physics_findings(points, Some(address), &mut findings);
            timing_findings(points, Some(address), &mut findings);
        }
        counter_findings(aircraft, Some(index), &mut findings);
        frozen_findings(aircraft, Some(index), &mut findings);
        let shared = transmitter.identities().saturating_sub(1);
        if shared > 0 {
            let mut tally = Tally::new(Check::IdentityChange);
            tally.fail(f64::from(shared + 1), 1.0, transmitter.seen().1);
            tally.count = shared;
            findings.extend(tally.finding(1, 2, Some(address)));
        }
        let mut clones = Vec::new();
        clone_findings(&tracks, &mut clones);
        findings.extend(clones.into_iter().filter(|f| f.address == Some(address)));
        findings.sort_by_key(|f| f.check);
        Some(Assessment {
            verdict: verdict(&findings, false),
            findings,
            corrections: [None; 6],
            compliance: Vec::new(),
            claims_refused: false,
        })
    }

    /// The evaluator's input for an aircraft: its state assembled from its
    /// latest messages in `frame` (the observed Location interval as Δt when
    /// it declares none), with the verdict and corrections of `assessment`.
    /// `None` without a Location the frame can project.
    pub fn judge(aircraft: &Aircraft, frame: &LocalFrame, assessment: &Assessment) -> Option<(Judged, Assembled)> {
        let messages = latest_messages(aircraft);
        let assembled = assemble(&messages, frame, aircraft.observed_interval(MessageType::Location))?;
        // The policy option refuses a non-compliant aircraft's claims: they
        // are then judged as if not trusted (the verdict itself is unchanged).
        let level =
            if assessment.claims_refused { assessment.verdict.min(TrustLevel::Suspicious) } else { assessment.verdict };
        let mut judged = Judged::new(assembled.state, level);
        for correction in assessment.corrections.iter().flatten() {
            judged = judged.with_correction(*correction);
        }
        Some((judged, assembled))
    }

    #[cfg(feature = "drip")]
    fn authentication_findings(&self, aircraft: &Aircraft, findings: &mut Vec<Finding>) -> bool {
        let outcomes = drip::check_all(aircraft, &self.keys);
        let finding = |check, severity, value, count, time| Finding {
            check,
            severity,
            value,
            limit: 1.0,
            count,
            time,
            address: None,
        };
        // Page sets that may mix two messages: a reception fault, a note.
        let mixed: Vec<f64> = outcomes
            .iter()
            .filter_map(|o| matches!(o, drip::AuthCheck::MixedPages { .. }).then_some(o.time()))
            .collect();
        if let Some(&time) = mixed.iter().max_by(|a, b| a.total_cmp(b)) {
            findings.push(finding(Check::SignatureOverMixedPages, Severity::Note, 0.0, mixed.len() as u32, time));
        }
        match drip::check(aircraft, &self.keys) {
            Some(drip::AuthCheck::Valid { covers_claims, time }) => {
                findings.push(finding(
                    Check::SignatureValid,
                    Severity::Note,
                    f64::from(u8::from(covers_claims)),
                    1,
                    time,
                ));
                covers_claims
            }
            Some(drip::AuthCheck::Invalid { time }) => {
                findings.push(finding(Check::SignatureInvalid, Severity::Spoofed, 0.0, 1, time));
                false
            }
            Some(drip::AuthCheck::MixedPages { .. }) | None => false,
        }
    }

    #[cfg(not(feature = "drip"))]
    fn authentication_findings(&self, _aircraft: &Aircraft, _findings: &mut Vec<Finding>) -> bool {
        false
    }
}

/// The aircraft's latest messages: Basic IDs, Location, extension.
pub(crate) fn latest_messages(aircraft: &Aircraft) -> Vec<Message> {
    let mut messages: Vec<Message> = aircraft.basic_ids().map(|(b, _)| Message::BasicId(*b)).collect();
    if let Some((location, _)) = aircraft.location() {
        messages.push(Message::Location(*location));
    }
    if let Some(extension) = aircraft.latest_extension() {
        messages.push(extension.message);
    }
    messages
}

fn verdict(findings: &[Finding], authenticated: bool) -> Verdict {
    match findings.iter().map(|f| f.severity).max() {
        Some(Severity::Spoofed) => TrustLevel::Spoofed,
        Some(Severity::Suspicious) => TrustLevel::Suspicious,
        _ if authenticated => TrustLevel::Authenticated,
        _ => TrustLevel::Plausible,
    }
}

fn physics_findings(points: &[physics::Point], address: Option<[u8; 6]>, findings: &mut Vec<Finding>) {
    let mut innovation = Tally::new(Check::PositionInnovation);
    let mut teleport = Tally::new(Check::Teleport);
    for step in physics::steps(points) {
        if step.is_teleport() {
            teleport.fail(step.implied_speed_mps, TELEPORT_SPEED_MPS, step.time);
        } else if step.fails() {
            innovation.fail(step.innovation_m, step.limit_m, step.time);
        }
    }
    findings.extend(innovation.finding(INNOVATION_FAILURES_SUSPICIOUS, NEVER, address));
    findings.extend(teleport.finding(1, 2, address));
    let last_time = points.last().map_or(0.0, |p| p.time);
    if let Some((discrepancy, limit)) = physics::track(points)
        && discrepancy > limit
    {
        let mut track = Tally::new(Check::TrackVsVelocity);
        track.fail(discrepancy, limit, last_time);
        findings.extend(track.finding(1, NEVER, address));
    }
    if let Some((discrepancy, limit)) = physics::vertical(points)
        && discrepancy > limit
    {
        let mut vertical = Tally::new(Check::VerticalRate);
        vertical.fail(discrepancy, limit, last_time);
        findings.extend(vertical.finding(1, NEVER, address));
    }
}

/// The circular difference `a − b` of two times after the hour, in (−1800, 1800] s.
fn circular(a: f64, b: f64) -> f64 {
    let d = physics::after_hour(a - b);
    if d > 1800.0 { d - 3600.0 } else { d }
}

fn timing_findings(points: &[physics::Point], address: Option<[u8; 6]>, findings: &mut Vec<Finding>) {
    // Lag of each fix: receive time minus timestamp, relative to the newest fix's.
    let stamped: Vec<(f64, f64)> = points.iter().filter_map(|p| Some((p.time, p.timestamp?))).collect();
    let Some(&(t_ref, ts_ref)) = stamped.last() else { return };
    let lag = |&(t, ts): &(f64, f64)| circular(t - t_ref, ts - ts_ref);
    let freshest = stamped.iter().map(lag).fold(f64::INFINITY, f64::min);
    let mut stale = Tally::new(Check::StaleLocation);
    for fix in &stamped {
        let behind = lag(fix) - freshest;
        if behind > STALE_LAG_S {
            stale.fail(behind, STALE_LAG_S, fix.0);
        }
    }
    findings.extend(stale.finding(NEVER, NEVER, address));
    let mut backwards = Tally::new(Check::TimestampBackwards);
    for pair in stamped.windows(2) {
        let [(_, ts0), (t1, ts1)] = pair else { continue };
        let step = circular(*ts1, *ts0);
        if step < 0.0 {
            backwards.fail(-step, 0.0, *t1);
        }
    }
    findings.extend(backwards.finding(2, NEVER, address));
    // Against an absolute receive clock: the freshest fix's timestamp far
    // from the receive time's seconds after the hour.
    if t_ref >= ABSOLUTE_CLOCK_UNIX_S && stamped.len() >= 2 {
        let off =
            stamped.iter().map(|(t, ts)| circular(physics::after_hour(*t), *ts).abs()).fold(f64::INFINITY, f64::min);
        if off > TIMESTAMP_TOLERANCE_S {
            let mut far = Tally::new(Check::TimestampFarFromReceiveTime);
            far.fail(off, TIMESTAMP_TOLERANCE_S, t_ref);
            // A note: a receiver's clock is often minutes off (the real
            // sample capture's by 212 s), so this alone is no evidence.
            findings.extend(far.finding(NEVER, NEVER, address));
        }
    }
}

/// A Location timestamp further than this (s, after the hour) from an
/// absolute receive time, for every fix of the history, is far.
pub const TIMESTAMP_TOLERANCE_S: f64 = 60.0;

fn counter_findings(aircraft: &Aircraft, only: Option<usize>, findings: &mut Vec<Finding>) {
    for (index, transmitter) in aircraft.transmitters().iter().enumerate() {
        if only.is_some_and(|o| o != index) {
            continue;
        }
        let (stuck, backwards) = transmitter.counter_anomalies();
        let last = transmitter.seen().1;
        for (check, count) in [(Check::CounterStuck, stuck), (Check::CounterBackwards, backwards)] {
            let mut tally = Tally::new(check);
            if count > 0 {
                tally.fail(f64::from(count), f64::from(COUNTER_ANOMALIES_SUSPICIOUS), last);
                tally.count = count;
            }
            findings.extend(tally.finding(COUNTER_ANOMALIES_SUSPICIOUS, NEVER, Some(transmitter.address())));
        }
    }
}

fn clone_findings(tracks: &Tracks, findings: &mut Vec<Finding>) {
    for (i, (address_a, a)) in tracks.groups.iter().enumerate() {
        for (address_b, b) in tracks.groups.iter().skip(i + 1) {
            let conflicts = physics::conflicts(a, b, CLONE_WINDOW_S, TELEPORT_SPEED_MPS);
            let mut tally = Tally::new(Check::ClonedId);
            for (time, distance, limit) in conflicts {
                tally.fail(distance, limit, time);
            }
            for address in [address_a, address_b] {
                findings.extend(tally.finding(1, 2, Some(*address)));
            }
        }
    }
}

fn identity_findings(aircraft: &Aircraft, tracks: &Tracks, findings: &mut Vec<Finding>) {
    // Other UAS IDs announced by one of its transmitters (each is an
    // aircraft of its own: module `tracker`, "identities").
    let shared = aircraft.transmitters().iter().map(|t| t.identities().saturating_sub(1)).max().unwrap_or(0);
    let changes = aircraft.identity_changes().saturating_add(shared);
    if changes > 0 {
        let mut tally = Tally::new(Check::IdentityChange);
        tally.fail(f64::from(changes), 1.0, aircraft.seen().1);
        tally.count = changes;
        findings.extend(tally.finding(1, 2, None));
    }
    let mut clones = Vec::new();
    clone_findings(tracks, &mut clones);
    // One finding per aircraft: the worst pair's.
    if let Some(worst) = clones.into_iter().max_by_key(|f| (f.severity, f.count)) {
        findings.push(Finding { address: None, ..worst });
    }
}

/// An aircraft heard at least this long (s) without a required message has a compliance finding.
pub const REQUIRED_MESSAGE_AFTER_S: f64 = 3.0;

/// Compliance (`spec/trust.md` §4.5): format faults and required messages
/// never heard. Severity note: they are reported, never a verdict.
fn compliance_findings(aircraft: &Aircraft) -> Vec<Finding> {
    let mut out = Vec::new();
    let finding = |check, time| Finding {
        check,
        severity: Severity::Note,
        value: 1.0,
        limit: 0.0,
        count: 1,
        time,
        address: None,
    };
    for (basic_id, received) in aircraft.basic_ids() {
        if basic_id.id_type() == IdType::SERIAL_NUMBER
            && identity::serial_number_problem(basic_id.uas_id_text()).is_some()
        {
            out.push(finding(Check::SerialNumberFormat, received.time));
        }
    }
    if let Some(received) = aircraft.latest(MessageType::OperatorId)
        && let Message::OperatorId(operator) = &received.message
        && operator.operator_id_type().code() == 0
        && identity::operator_id_problem(operator.text()).is_some()
    {
        out.push(finding(Check::OperatorIdFormat, received.time));
    }
    let (first, last) = aircraft.seen();
    if last - first >= REQUIRED_MESSAGE_AFTER_S {
        if aircraft.count(MessageType::BasicId) == 0 {
            out.push(finding(Check::BasicIdMissing, last));
        }
        if aircraft.count(MessageType::Location) == 0 {
            out.push(finding(Check::LocationMissing, last));
        }
    }
    out
}

/// Location receptions (not duplicates) over at least this span (s) whose
/// counter and timestamp never move make a frozen broadcast.
pub const FROZEN_SPAN_S: f64 = 3.0;
/// Receptions needed for a frozen broadcast.
pub const FROZEN_RECEPTIONS: u64 = 3;

/// `broadcast_frozen`: a transmitter whose Location frames keep arriving
/// with one counter and one timestamp (a recorded frame resent by a
/// spoofer: `spec/trust.md` §4.2).
fn frozen_findings(aircraft: &Aircraft, only: Option<usize>, findings: &mut Vec<Finding>) {
    for (index, transmitter) in aircraft.transmitters().iter().enumerate() {
        if only.is_some_and(|o| o != index) {
            continue;
        }
        let Some((receptions, span)) = transmitter.frozen_location() else { continue };
        let address = transmitter.address();
        let stamps: Vec<u16> = aircraft
            .history()
            .filter(|f| f.address == address && f.transport == transmitter.transport())
            .map(|f| f.location.timestamp().raw())
            .collect();
        let timestamp_still = stamps.windows(2).all(|w| w.first() == w.get(1));
        if receptions >= FROZEN_RECEPTIONS && span >= FROZEN_SPAN_S && timestamp_still {
            let mut tally = Tally::new(Check::BroadcastFrozen);
            tally.fail(span, FROZEN_SPAN_S, transmitter.seen().1);
            findings.extend(tally.finding(1, NEVER, Some(address)));
        }
    }
}

/// Receive times after this (Unix s, 2019-01-01) are taken as absolute clock times.
pub const ABSOLUTE_CLOCK_UNIX_S: f64 = 1_546_300_800.0;
/// A System timestamp further than this (s) from the absolute receive time is far.
pub const SYSTEM_TIMESTAMP_TOLERANCE_S: f64 = 86_400.0;

/// `system_timestamp_far`: the System message's timestamp (seconds since
/// 2019) more than a day from an absolute receive time.
fn system_time_findings(aircraft: &Aircraft, findings: &mut Vec<Finding>) {
    let Some(received) = aircraft.latest(MessageType::System) else { return };
    let Message::System(system) = &received.message else { return };
    let stamp = system.timestamp().0;
    if received.time < ABSOLUTE_CLOCK_UNIX_S || stamp == 0 {
        return;
    }
    let claimed = ABSOLUTE_CLOCK_UNIX_S + f64::from(stamp);
    let off = (claimed - received.time).abs();
    if off > SYSTEM_TIMESTAMP_TOLERANCE_S {
        let mut tally = Tally::new(Check::SystemTimestampFar);
        tally.fail(off, SYSTEM_TIMESTAMP_TOLERANCE_S, received.time);
        findings.extend(tally.finding(1, NEVER, None));
    }
}

/// The class bound (m) of the next finer horizontal class, if any.
fn finer_horizontal_bound(class: HorizontalAccuracy) -> Option<f64> {
    let next = HorizontalAccuracy::new(class.code().checked_add(1)?).ok()?;
    next.bound_metres().filter(|_| class.bound_metres().is_some()).map(f64::from)
}

fn finer_vertical_bound(class: VerticalAccuracy) -> Option<f64> {
    let next = VerticalAccuracy::new(class.code().checked_add(1)?).ok()?;
    next.bound_metres().filter(|_| class.bound_metres().is_some()).map(f64::from)
}

fn claim_findings(aircraft: &Aircraft, findings: &mut Vec<Finding>) -> [Option<Correction>; 6] {
    let mut corrections: [Option<Correction>; 6] = [None; 6];
    let mut correct = |input: Input, value: f64, reason: Contradiction| {
        if let Some(slot) = Input::ALL.iter().position(|i| *i == input).and_then(|i| corrections.get_mut(i)) {
            *slot = Some(Correction { input, value, reason });
        }
    };
    let k = CONFIDENCE_FACTOR;
    let note =
        |check, severity, value, limit, time| Finding { check, severity, value, limit, count: 1, time, address: None };
    if let Some(paired) = aircraft.paired_extension() {
        let body = paired.extension.body();
        let location = paired.location;
        let time = paired.extension_time;
        if let Some(sigma) = body.horizontal_error.map(|e| e.metres()) {
            let class = location.horiz_accuracy();
            if let Some(bound) = class.bound_metres().map(f64::from) {
                if let Some(finer) = finer_horizontal_bound(class)
                    && k * sigma < finer
                {
                    findings.push(note(Check::SigmaBelowAccuracyClass, Severity::Suspicious, k * sigma, finer, time));
                    correct(Input::SigmaH, bound / k, Contradiction::SigmaBelowAccuracyClass);
                } else if k * sigma > bound {
                    findings.push(note(Check::AccuracyClassBelowSigma, Severity::Note, k * sigma, bound, time));
                    correct(Input::AccuracyBound, k * sigma, Contradiction::AccuracyClassBelowSigma);
                }
            }
        }
        if let Some(sigma_v) = body.vertical_error.map(|e| e.metres())
            && let Some(finer) = finer_vertical_bound(location.vert_accuracy())
            && k * sigma_v < finer
        {
            findings.push(note(Check::VerticalSigmaBelowAccuracyClass, Severity::Suspicious, k * sigma_v, finer, time));
        }
        if let Some(declared) = body.interval.map(|i| i.seconds())
            && aircraft.count(MessageType::Location) >= INTERVAL_MIN_RECEPTIONS
            && let Some(observed) = aircraft.observed_interval(MessageType::Location)
            && declared < observed
        {
            let severity = if declared < INTERVAL_TOLERANCE * observed { Severity::Suspicious } else { Severity::Note };
            findings.push(note(Check::IntervalBelowObserved, severity, declared, observed, time));
            correct(Input::Interval, observed, Contradiction::IntervalBelowObserved);
        }
        let claims = aircraft.airframe_claims();
        if let (Some(bound), Some(actual)) = (claims.smallest_upper_bound_m, claims.largest_actual_m)
            && actual > bound
        {
            findings.push(note(Check::AirframeAboveDeclaredBound, Severity::Suspicious, actual, bound, time));
            // The larger wins, whichever kind the latest extension declares.
            correct(Input::Airframe, actual, Contradiction::AirframeAboveDeclaredBound);
        }
    }
    corrections
}
