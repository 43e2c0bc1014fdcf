//! What the web page's map shows of a tracker: each aircraft's summary
//! with its `trust` object, its tracks (one per transmitter), its operator's
//! position, its share of a pair radius per profile, and every pair's radii
//! under a policy with whether their distance violates them. The same view
//! for a capture read in the browser and for `ridx serve`'s live stream.

use serde_json::{Map, Value, json};
use std::collections::BTreeMap;
use std::string::{String, ToString};
use std::vec::Vec;

use super::address_text;
use super::trust::{aircraft_json_with_trust, scene_json};
use crate::evaluation::projection::LocalFrame;
use crate::evaluation::{AircraftTerms, Parameters, Policy, Profile, apply_policy, distance_m, trusted_pair_radius};
use crate::tracker::{FrameOutcome, Tracker};
use crate::trust::Trust;
use crate::{Message, MessageType};

/// Points kept per track; a longer track keeps every second point, then every fourth, …
pub const MAX_TRACK_POINTS: usize = 2_000;
/// Aircraft whose pairs are evaluated (the first ones heard): 200 aircraft are 19,900 pairs.
pub const MAX_PAIRED_AIRCRAFT: usize = 200;
/// Tracks kept (aircraft × transmitter); past it new ones are not started.
pub const MAX_TRACKS: usize = 4_096;

/// One transmitter's track of one aircraft, thinned to at most [`MAX_TRACK_POINTS`].
#[derive(Debug, Default, Clone)]
struct Track {
    points: Vec<[f64; 3]>,
    stride: u64,
    seen: u64,
}

impl Track {
    fn push(&mut self, point: [f64; 3]) {
        let stride = self.stride.max(1);
        if self.seen.is_multiple_of(stride) {
            if self.points.len() >= MAX_TRACK_POINTS {
                let mut i = 0;
                self.points.retain(|_| {
                    i += 1;
                    i % 2 == 1
                });
                self.stride = stride * 2;
            }
            if self.seen.is_multiple_of(self.stride.max(1)) {
                self.points.push(point);
            }
        }
        self.seen += 1;
    }
}

/// The Locations of every aircraft as they were filed, per transmitter: a
/// cloned ID heard from two places is two tracks, not one zigzag.
#[derive(Debug, Default, Clone)]
pub struct TrackLog {
    tracks: BTreeMap<(u64, [u8; 6]), Track>,
}

impl TrackLog {
    /// An empty log.
    pub fn new() -> Self {
        Self::default()
    }

    /// Notes the Location a frame filed at `time` (what `tracker.receive_frame`
    /// returned as `outcome`), if it filed one.
    pub fn record(&mut self, tracker: &Tracker, outcome: &FrameOutcome, time: f64) {
        let FrameOutcome::Tracked { aircraft, .. } = outcome else { return };
        let Some((location, received)) = tracker.get(*aircraft).and_then(|a| a.location()) else { return };
        let (lat, lon) = (location.latitude().degrees(), location.longitude().degrees());
        if received.time != time || lat.abs() > 90.0 || lon.abs() > 180.0 {
            return;
        }
        let key = (aircraft.0, received.address);
        if self.tracks.len() >= MAX_TRACKS && !self.tracks.contains_key(&key) {
            return;
        }
        self.tracks.entry(key).or_default().push([lat, lon, time]);
    }
}

/// The map's view of `tracker` under `policy` (module docs): `aircraft`,
/// `scene`, `tracks`, `operators`, `shares`, `pairs`, `policy`.
pub fn map_view(tracker: &Tracker, trust: &Trust, policy: Policy, tracks: &TrackLog) -> Map<String, Value> {
    let aircraft: Vec<Value> = tracker
        .aircraft()
        .map(|a| serde_json::from_str(&aircraft_json_with_trust(a, trust, policy)).unwrap_or(Value::Null))
        .collect();
    let mut track_json = Map::new();
    let mut operators = Map::new();
    for a in tracker.aircraft() {
        let id = a.id().0;
        let of_id: Vec<Value> = tracks
            .tracks
            .range((id, [0; 6])..=(id, [0xFF; 6]))
            .map(|((_, address), t)| json!({"address": address_text(address), "points": t.points}))
            .collect();
        track_json.insert(id.to_string(), Value::Array(of_id));
        if let Some(Message::System(s)) = a.latest(MessageType::System).map(|r| r.message) {
            let (lat, lon) = (s.operator_latitude().degrees(), s.operator_longitude().degrees());
            // 0, 0 is the System message's "unknown".
            if lat != 0.0 || lon != 0.0 {
                operators.insert(id.to_string(), json!([lat, lon]));
            }
        }
    }
    let (shares, pairs) = radii(tracker, trust, policy);
    let scene: Value = serde_json::from_str(&scene_json(tracker, trust)).unwrap_or(Value::Null);
    let mut view = Map::new();
    view.insert("aircraft".into(), Value::Array(aircraft));
    view.insert("scene".into(), scene.get("scene").cloned().unwrap_or(Value::Null));
    view.insert("tracks".into(), Value::Object(track_json));
    view.insert("operators".into(), Value::Object(operators));
    view.insert("shares".into(), Value::Object(shares));
    view.insert("pairs".into(), Value::Array(pairs));
    view.insert("policy".into(), Value::String(policy.as_str().into()));
    view
}

/// Each aircraft's share of a pair radius per profile (half its airframe,
/// its localization, its speed times its interval: two shares' circles
/// overlap where the pair radius exceeds the distance, Candidate 3's
/// closing-speed term aside), and each pair's radii under `policy`, both
/// aircraft in the first one's local frame as `ridx unmac` does.
fn radii(tracker: &Tracker, trust: &Trust, policy: Policy) -> (Map<String, Value>, Vec<Value>) {
    let params = Parameters::default();
    let judged: Vec<_> = tracker
        .aircraft()
        .take(MAX_PAIRED_AIRCRAFT)
        .filter_map(|a| {
            let (location, _) = a.location()?;
            let frame = LocalFrame::new(location.latitude().degrees(), location.longitude().degrees())?;
            Some((a, frame, trust.assess(a)))
        })
        .collect();
    let mut shares = Map::new();
    let mut pairs = Vec::new();
    for (i, (a, frame, xa)) in judged.iter().enumerate() {
        let Some((ja, _)) = Trust::judge(a, frame, xa) else { continue };
        let (state, _) = apply_policy(policy, &ja, &params);
        let mut per_profile = Map::new();
        for p in Profile::REPORT_ORDER {
            let t = AircraftTerms::resolve(p, &state, &params);
            per_profile
                .insert(p.as_str().into(), json!(t.airframe_m / 2.0 + t.localization_m + t.speed_mps * t.interval_s));
        }
        shares.insert(a.id().0.to_string(), Value::Object(per_profile));
        for (b, _, xb) in judged.iter().skip(i + 1) {
            let Some((jb, _)) = Trust::judge(b, frame, xb) else { continue };
            let distance = distance_m(&ja.state, &jb.state);
            let mut profiles = Map::new();
            for p in Profile::REPORT_ORDER {
                let r = trusted_pair_radius(policy, p, &ja, &jb, &params).radius;
                profiles.insert(
                    p.as_str().into(),
                    json!({"radius_m": r.radius_m, "airframe_m": r.airframe_m, "localization_m": r.localization_m,
                           "mobility_m": r.mobility_m, "violated": r.is_violated_by(distance)}),
                );
            }
            pairs.push(json!({"a": a.id().0, "b": b.id().0, "distance_m": distance, "profiles": profiles}));
        }
    }
    (shares, pairs)
}
