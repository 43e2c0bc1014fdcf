//! Scene-level judgement (`spec/trust.md` §9): alarms over everything a
//! tracker heard, for attacks that no single aircraft shows on its own —
//! a flood of identities, one identity cloned across many transmitters,
//! identities made from one template, a swarm sharing one operator
//! position, many transmitters appearing at once — and the aircraft that
//! stay plausible among them.

use alloc::vec::Vec;

use super::{Check, Trust, TrustLevel};
use crate::IdType;
use crate::evaluation::projection::LocalFrame;
use crate::message::{Message, MessageType};
use crate::tracker::{Aircraft, AircraftId, Tracker};

/// A transmitter announcing at least this many UAS IDs is a flood.
pub const FLOOD_IDENTITIES: u32 = 3;
/// One UAS ID from more than this many transmitters heard at the same time
/// is a flood of clones (one UA has at most four: BLE legacy and extended,
/// Wi-Fi beacon and NAN).
pub const MAX_SIMULTANEOUS_TRANSMITTERS: usize = 4;
/// At least this many aircraft whose operator positions lie within
/// [`COLOCATED_RADIUS_M`] of one another are a co-located swarm.
pub const COLOCATED_AIRCRAFT: usize = 5;
/// Operator positions this close (m) are one position.
pub const COLOCATED_RADIUS_M: f64 = 2.0;
/// At least this many transmitters first heard within [`SPIKE_WINDOW_S`] are a count spike.
pub const SPIKE_TRANSMITTERS: usize = 16;
/// The sliding window of the count spike (s).
pub const SPIKE_WINDOW_S: f64 = 1.0;
/// At least this many UAS IDs of one template (§9) that also share a
/// transmitter or an operator position are templated.
pub const TEMPLATED_IDENTITIES: usize = 3;

/// What kind of scene alarm.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum AlarmKind {
    /// One transmitter announcing many UAS IDs, or one UAS ID from many transmitters at once.
    Flood,
    /// One UAS ID in places too far apart at the same time (the aircraft's `cloned_id`).
    ClonedIdentity,
    /// UAS IDs made from one template (a counted-up number) that share a transmitter or operator position.
    TemplatedIdentities,
    /// Many aircraft sharing one operator position.
    ColocatedSwarm,
    /// Many transmitters first heard within one second.
    CountSpike,
}

impl AlarmKind {
    /// Stable lower-case name.
    pub const fn as_str(self) -> &'static str {
        match self {
            AlarmKind::Flood => "flood",
            AlarmKind::ClonedIdentity => "cloned_identity",
            AlarmKind::TemplatedIdentities => "templated_identities",
            AlarmKind::ColocatedSwarm => "colocated_swarm",
            AlarmKind::CountSpike => "count_spike",
        }
    }
}

/// One scene alarm: its kind, how many (identities, transmitters or
/// aircraft, by kind), the aircraft it implicates and when.
#[derive(Debug, Clone, PartialEq)]
pub struct Alarm {
    /// The kind.
    pub kind: AlarmKind,
    /// The count that raised it (identities, transmitters or aircraft).
    pub count: u32,
    /// The aircraft it implicates (kept ones).
    pub aircraft: Vec<AircraftId>,
    /// Receive time it refers to (s): the window's start for a spike, else the latest reception.
    pub time: f64,
}

/// The judgement of a whole scene.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Scene {
    /// Every alarm, by kind.
    pub alarms: Vec<Alarm>,
    /// The aircraft judged `plausible` or `authenticated` that no alarm implicates.
    pub plausible: Vec<AircraftId>,
}

impl Scene {
    /// Whether any alarm was raised.
    pub fn alarmed(&self) -> bool {
        !self.alarms.is_empty()
    }
}

/// The operator position of an aircraft's latest System message, if known.
fn operator_position(aircraft: &Aircraft) -> Option<(f64, f64)> {
    let received = aircraft.latest(MessageType::System)?;
    let Message::System(system) = &received.message else { return None };
    let (lat, lon) = (system.operator_latitude().degrees(), system.operator_longitude().degrees());
    (lat != 0.0 || lon != 0.0).then_some((lat, lon))
}

/// A serial number's template: its text with every digit replaced by `#`,
/// and the number its last run of digits spells.
fn template(aircraft: &Aircraft) -> Option<(Vec<u8>, u64)> {
    let (basic_id, _) = aircraft.basic_ids().find(|(b, _)| b.id_type() == IdType::SERIAL_NUMBER)?;
    let text = basic_id.uas_id_text();
    let shape: Vec<u8> = text.iter().map(|c| if c.is_ascii_digit() { b'#' } else { *c }).collect();
    let end = text.iter().rposition(u8::is_ascii_digit)?;
    let start = text.get(..=end)?.iter().rposition(|c| !c.is_ascii_digit()).map_or(0, |i| i + 1);
    let digits = text.get(start..=end)?;
    let number = digits.iter().try_fold(0u64, |n, d| n.checked_mul(10)?.checked_add(u64::from(d - b'0')))?;
    Some((shape, number))
}

fn shares_transmitter(a: &Aircraft, b: &Aircraft) -> bool {
    a.transmitters()
        .iter()
        .any(|t| b.transmitters().iter().any(|u| u.transport() == t.transport() && u.address() == t.address()))
}

fn distance_m(a: (f64, f64), b: (f64, f64)) -> f64 {
    LocalFrame::new(a.0, a.1)
        .and_then(|frame| frame.to_local(b.0, b.1))
        .map_or(f64::INFINITY, |[e, n]| libm::hypot(e, n))
}

/// The largest number of an aircraft's transmitters heard over one common instant.
fn simultaneous_transmitters(aircraft: &Aircraft) -> usize {
    let spans: Vec<(f64, f64)> = aircraft.transmitters().iter().map(|t| t.seen()).collect();
    spans.iter().map(|(start, _)| spans.iter().filter(|(s, e)| s <= start && start <= e).count()).max().unwrap_or(0)
}

impl Trust {
    /// Judges the whole scene a tracker heard (module docs of `scene`).
    pub fn judge_scene(&self, tracker: &Tracker) -> Scene {
        let aircraft: Vec<&Aircraft> = tracker.aircraft().collect();
        let last = aircraft.iter().map(|a| a.seen().1).fold(0.0f64, f64::max);
        let mut alarms = Vec::new();
        // Floods: one transmitter, many identities.
        for shared in tracker.shared_transmitters() {
            if shared.announced >= FLOOD_IDENTITIES {
                alarms.push(Alarm {
                    kind: AlarmKind::Flood,
                    count: shared.announced,
                    aircraft: shared.aircraft,
                    time: last,
                });
            }
        }
        // Floods: one identity, many transmitters at once.
        for a in &aircraft {
            let n = simultaneous_transmitters(a);
            if n > MAX_SIMULTANEOUS_TRANSMITTERS {
                alarms.push(Alarm {
                    kind: AlarmKind::Flood,
                    count: n as u32,
                    aircraft: alloc::vec![a.id()],
                    time: a.seen().1,
                });
            }
        }
        // Cloned identities and the verdicts.
        let mut verdicts = Vec::with_capacity(aircraft.len());
        for a in &aircraft {
            let assessment = self.assess(a);
            if assessment.reasons().any(|f| f.check == Check::ClonedId) {
                alarms.push(Alarm {
                    kind: AlarmKind::ClonedIdentity,
                    count: 1,
                    aircraft: alloc::vec![a.id()],
                    time: a.seen().1,
                });
            }
            verdicts.push(assessment.verdict);
        }
        // Templated identities.
        let templates: Vec<Option<(Vec<u8>, u64)>> = aircraft.iter().map(|a| template(a)).collect();
        let positions: Vec<Option<(f64, f64)>> = aircraft.iter().map(|a| operator_position(a)).collect();
        let mut templated: Vec<usize> = Vec::new();
        for (i, t) in templates.iter().enumerate() {
            let Some((shape, number)) = t else { continue };
            let kin: Vec<usize> = templates
                .iter()
                .enumerate()
                .filter(|(j, u)| {
                    *j != i
                        && u.as_ref().is_some_and(|(s, n)| s == shape && n != number)
                        && aircraft.get(*j).zip(aircraft.get(i)).is_some_and(|(b, a)| {
                            shares_transmitter(a, b)
                                || positions
                                    .get(i)
                                    .copied()
                                    .flatten()
                                    .zip(positions.get(*j).copied().flatten())
                                    .is_some_and(|(p, q)| distance_m(p, q) <= COLOCATED_RADIUS_M)
                        })
                })
                .map(|(j, _)| j)
                .collect();
            if kin.len() + 1 >= TEMPLATED_IDENTITIES {
                templated.push(i);
            }
        }
        if !templated.is_empty() {
            alarms.push(Alarm {
                kind: AlarmKind::TemplatedIdentities,
                count: templated.len() as u32,
                aircraft: templated.iter().filter_map(|i| aircraft.get(*i).map(|a| a.id())).collect(),
                time: last,
            });
        }
        // Co-located swarms.
        let mut colocated: Vec<usize> = Vec::new();
        for (i, p) in positions.iter().enumerate() {
            let Some(p) = p else { continue };
            let near = positions.iter().flatten().filter(|q| distance_m(*p, **q) <= COLOCATED_RADIUS_M).count();
            if near >= COLOCATED_AIRCRAFT {
                colocated.push(i);
            }
        }
        if !colocated.is_empty() {
            alarms.push(Alarm {
                kind: AlarmKind::ColocatedSwarm,
                count: colocated.len() as u32,
                aircraft: colocated.iter().filter_map(|i| aircraft.get(*i).map(|a| a.id())).collect(),
                time: last,
            });
        }
        // Count spikes: a sliding window over the transmitters' first receptions.
        let mut onsets: Vec<(f64, AircraftId)> =
            aircraft.iter().flat_map(|a| a.transmitters().iter().map(|t| (t.seen().0, a.id()))).collect();
        onsets.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut start = 0;
        let mut best: Option<(usize, usize)> = None;
        for end in 0..onsets.len() {
            while onsets.get(start).zip(onsets.get(end)).is_some_and(|(s, e)| e.0 - s.0 > SPIKE_WINDOW_S) {
                start += 1;
            }
            if end + 1 - start >= SPIKE_TRANSMITTERS && best.is_none_or(|(s, e)| end + 1 - start > e - s) {
                best = Some((start, end + 1));
            }
        }
        if let Some((s, e)) = best {
            let mut ids: Vec<AircraftId> = onsets.get(s..e).unwrap_or(&[]).iter().map(|(_, id)| *id).collect();
            ids.sort();
            ids.dedup();
            alarms.push(Alarm {
                kind: AlarmKind::CountSpike,
                count: (e - s) as u32,
                aircraft: ids,
                time: onsets.get(s).map_or(0.0, |o| o.0),
            });
        }
        alarms.sort_by_key(|a| a.kind);
        let implicated = |id: AircraftId| alarms.iter().any(|alarm| alarm.aircraft.contains(&id));
        let plausible = aircraft
            .iter()
            .zip(&verdicts)
            .filter(|(a, v)| matches!(v, TrustLevel::Plausible | TrustLevel::Authenticated) && !implicated(a.id()))
            .map(|(a, _)| a.id())
            .collect();
        Scene { alarms, plausible }
    }
}
