//! The `trust` object of `ridx capture --aircraft --json`: an aircraft's
//! verdict, reasons, findings, each transmitter's verdict and the claimed
//! inputs a policy overrides.

use serde_json::{Value, json};
use std::string::String;
use std::vec::Vec;

use super::address_text;
use crate::evaluation::overrides::{Overrides, apply_policy};
use crate::evaluation::projection::LocalFrame;
use crate::evaluation::{Parameters, Policy};
use crate::tracker::{Aircraft, Tracker};
use crate::trust::{Assessment, Finding, Trust};

fn number(v: f64) -> Value {
    if v.is_finite() { json!(v) } else { Value::Null }
}

/// One finding: check, severity, worst value, limit, count, time, address.
pub fn finding_json(f: &Finding) -> Value {
    json!({
        "check": f.check.as_str(), "severity": f.severity.as_str(), "value": number(f.value),
        "limit": number(f.limit), "count": f.count, "time": number(f.time),
        "address": f.address.map(|a| address_text(&a)),
    })
}

/// The inputs a policy overrode: input, claimed value, value used, reason.
pub fn overrides_json(overrides: &Overrides) -> Vec<Value> {
    overrides
        .iter()
        .map(|o| {
            json!({"input": o.input.as_str(), "claimed": number(o.claimed), "used": o.used.map(number),
                   "reason": o.reason.as_str()})
        })
        .collect()
}

/// The `trust` object of one aircraft: verdict, reasons (findings above
/// note), every finding, each transmitter's verdict, and under `policy` the
/// claimed inputs it overrides.
pub fn trust_json(aircraft: &Aircraft, trust: &Trust, policy: Policy) -> Value {
    let assessment = trust.assess(aircraft);
    let reasons: Vec<&str> = assessment.reasons().map(|f| f.check.as_str()).collect();
    let transmitters: Vec<Value> = (0..aircraft.transmitters().len())
        .filter_map(|i| {
            let t = aircraft.transmitters().get(i)?;
            let a = trust.assess_transmitter(aircraft, i)?;
            Some(json!({"transport": t.transport().as_str(), "address": address_text(&t.address()),
                        "verdict": a.verdict.as_str(), "identities": t.identities().max(1),
                        "reasons": a.reasons().map(|f| f.check.as_str()).collect::<Vec<_>>()}))
        })
        .collect();
    let overrides = judged_overrides(aircraft, &assessment, policy).map(|o| overrides_json(&o));
    json!({
        "verdict": assessment.verdict.as_str(), "reasons": reasons,
        "findings": assessment.findings.iter().map(finding_json).collect::<Vec<_>>(),
        "transmitters": transmitters, "policy": policy.as_str(), "overrides": overrides,
        "compliance": assessment.compliance.iter().map(|f| f.check.as_str()).collect::<Vec<_>>(),
        "claims_refused": assessment.claims_refused,
    })
}

fn judged_overrides(aircraft: &Aircraft, assessment: &Assessment, policy: Policy) -> Option<Overrides> {
    let (location, _) = aircraft.location()?;
    let frame = LocalFrame::new(location.latitude().degrees(), location.longitude().degrees())?;
    let (judged, _) = Trust::judge(aircraft, &frame, assessment)?;
    Some(apply_policy(policy, &judged, &Parameters::default()).1)
}

/// `ridx capture --aircraft --json`: [`super::aircraft_json`] with a `trust` object added.
pub fn aircraft_json_with_trust(aircraft: &Aircraft, trust: &Trust, policy: Policy) -> String {
    let line = super::aircraft_json(aircraft);
    match serde_json::from_str::<Value>(&line) {
        Ok(Value::Object(mut map)) => {
            map.insert("trust".into(), trust_json(aircraft, trust, policy));
            Value::Object(map).to_string()
        }
        _ => line,
    }
}

/// The scene's judgement as the JSON line that ends `ridx capture --aircraft --json`:
/// `{"scene": {"alarms": [...], "plausible": [...], "shared_transmitters": [...], "unattributed": n}}`.
pub fn scene_json(tracker: &Tracker, trust: &Trust) -> String {
    let scene = trust.judge_scene(tracker);
    let alarms: Vec<Value> = scene
        .alarms
        .iter()
        .map(|a| {
            json!({"alarm": a.kind.as_str(), "count": a.count, "time": number(a.time),
                   "aircraft": a.aircraft.iter().map(|id| id.0).collect::<Vec<_>>()})
        })
        .collect();
    let shared: Vec<Value> = tracker
        .shared_transmitters()
        .map(|s| {
            json!({"transport": s.transport.as_str(), "address": address_text(&s.address), "identities": s.announced,
                   "unattributed": s.unattributed, "aircraft": s.aircraft.iter().map(|id| id.0).collect::<Vec<_>>()})
        })
        .collect();
    json!({"scene": {
        "alarms": alarms, "plausible": scene.plausible.iter().map(|id| id.0).collect::<Vec<_>>(),
        "shared_transmitters": shared, "unattributed": tracker.stats().unattributed,
    }})
    .to_string()
}
