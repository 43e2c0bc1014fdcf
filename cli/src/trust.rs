//! The trust verdicts on the command line: `ridx capture --aircraft` shows
//! each aircraft's verdict, reasons and evidence; `ridx unmac --policy`
//! computes the radii under a receiver policy and reports each aircraft's
//! trust level and overridden inputs.

use ridx::Message;
use ridx::evaluation::overrides::{Overrides, apply_policy, trusted_pair_radius};
use ridx::evaluation::projection::LocalFrame;
use ridx::evaluation::{Parameters, Policy, Profile, distance_m};
use ridx::tracker::{Aircraft, Tracker};
use ridx::transport::{RemoteIdFrame, Transport};
use ridx::trust::drip::TrustedKeys;
use ridx::trust::{Assessment, Finding, Trust};
use serde_json::{Value, json};

use crate::address_text;

/// The checks with the keys of `path` (a key file, `ridx::trust::drip`), or none.
pub fn trust_from_key_file(path: Option<&std::path::Path>) -> Result<Trust, String> {
    let Some(path) = path else { return Ok(Trust::new()) };
    let text = std::fs::read_to_string(path).map_err(|e| std::format!("{}: {e}", path.display()))?;
    let keys = TrustedKeys::parse(&text).map_err(|e| std::format!("{}: {e}", path.display()))?;
    Ok(Trust::with_keys(keys))
}

/// `--policy NAME`.
pub fn policy_from_name(name: &str) -> Result<Policy, String> {
    Policy::from_name(name).ok_or_else(|| std::format!("--policy {name:?}: expected conservative or cooperative"))
}

fn number(v: f64) -> Value {
    if v.is_finite() { json!(v) } else { Value::Null }
}

fn finding_json(f: &Finding) -> Value {
    json!({
        "check": f.check.as_str(), "severity": f.severity.as_str(), "value": number(f.value),
        "limit": number(f.limit), "count": f.count, "time": number(f.time),
        "address": f.address.map(|a| address_text(&a)),
    })
}

fn overrides_json(overrides: &Overrides) -> Vec<Value> {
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

/// `ridx capture --aircraft --json`: [`crate::aircraft_json`] with a `trust` object added.
pub fn aircraft_json_with_trust(aircraft: &Aircraft, trust: &Trust, policy: Policy) -> String {
    let line = crate::aircraft_json(aircraft);
    match serde_json::from_str::<Value>(&line) {
        Ok(Value::Object(mut map)) => {
            map.insert("trust".into(), trust_json(aircraft, trust, policy));
            Value::Object(map).to_string()
        }
        _ => line,
    }
}

/// `ridx capture --aircraft`: the verdict table that follows the aircraft table.
pub fn trust_table<'a>(aircraft: impl Iterator<Item = &'a Aircraft>, trust: &Trust) -> String {
    use core::fmt::Write;
    let mut out = String::new();
    let _ =
        writeln!(out, "{:<4} {:<14} {:<40} reasons (check ×count: worst value / limit)", "#", "verdict", "compliance");
    for a in aircraft {
        let assessment = trust.assess(a);
        let reasons: Vec<String> = assessment
            .reasons()
            .map(|f| std::format!("{} ×{}: {:.3} / {:.3}", f.check.as_str(), f.count, f.value, f.limit))
            .collect();
        let reasons = if reasons.is_empty() { "-".into() } else { reasons.join("; ") };
        let compliance: Vec<&str> = assessment.compliance.iter().map(|f| f.check.as_str()).collect();
        let compliance = if compliance.is_empty() { "-".into() } else { compliance.join(",") };
        let _ = writeln!(out, "{:<4} {:<14} {:<40} {}", a.id().0, assessment.verdict.as_str(), compliance, reasons);
    }
    out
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

/// The scene's judgement as the lines that end `ridx capture --aircraft`.
pub fn scene_table(tracker: &Tracker, trust: &Trust) -> String {
    use core::fmt::Write;
    let scene = trust.judge_scene(tracker);
    let mut out = String::new();
    let ids = |v: &[ridx::tracker::AircraftId]| v.iter().map(|id| id.0.to_string()).collect::<Vec<_>>().join(",");
    if scene.alarms.is_empty() {
        out.push_str("scene: no alarm\n");
    }
    for a in &scene.alarms {
        let _ = writeln!(out, "scene alarm {} ×{}: aircraft {}", a.kind.as_str(), a.count, ids(&a.aircraft));
    }
    let _ = writeln!(
        out,
        "scene plausible: {}",
        if scene.plausible.is_empty() { "-".into() } else { ids(&scene.plausible) }
    );
    for s in tracker.shared_transmitters() {
        let _ = writeln!(
            out,
            "transmitter {} {}: {} UAS IDs, aircraft {}, {} messages unattributed",
            s.transport,
            address_text(&s.address),
            s.announced,
            ids(&s.aircraft),
            s.unattributed
        );
    }
    out
}

/// One aircraft's messages filed into a tracker of their own (one BLE
/// legacy frame each, counters 0, 1, …, at time 0), so the trust checks
/// can judge a message set.
fn tracked(messages: &[Message], address: [u8; 6]) -> Tracker {
    let mut tracker = Tracker::new();
    for (i, m) in messages.iter().enumerate() {
        let bytes = m.encode();
        let frame = RemoteIdFrame {
            transport: Transport::BleLegacy,
            address,
            counter: i as u8,
            payload: &bytes,
            phy: None,
            crc_ok: None,
        };
        tracker.receive_frame(0.0, &frame);
    }
    tracker
}

/// `ridx unmac A B --policy P`: every profile's radius under the policy,
/// each aircraft's verdict, reasons and overridden inputs.
pub fn unmac_with_policy(
    a: &str,
    b: &str,
    interval_s: Option<f64>,
    policy: Policy,
    trust: &Trust,
    as_json: bool,
) -> Result<String, String> {
    let mut params = Parameters::default();
    if let Some(dt) = interval_s {
        if !dt.is_finite() || dt <= 0.0 {
            return Err(std::format!("--interval {dt}: must be a positive number of seconds"));
        }
        params.default_interval_s = dt;
    }
    let (ma, mb) = crate::pair_messages(a, b)?;
    let (ta, tb) = (tracked(&ma, [0x02, 0, 0, 0, 0, 0x0A]), tracked(&mb, [0x02, 0, 0, 0, 0, 0x0B]));
    let (Some(aa), Some(ab)) = (ta.aircraft().next(), tb.aircraft().next()) else {
        return Err("an aircraft has no decodable message".into());
    };
    let (location, _) = aa.location().ok_or("aircraft A has no Location message")?;
    let frame = LocalFrame::new(location.latitude().degrees(), location.longitude().degrees())
        .ok_or("aircraft A's Location is not a valid latitude/longitude")?;
    let (xa, xb) = (trust.assess(aa), trust.assess(ab));
    let (ja, sa) = Trust::judge(aa, &frame, &xa).ok_or("aircraft A has no usable Location message")?;
    let (jb, sb) = Trust::judge(ab, &frame, &xb).ok_or("aircraft B has no usable Location message")?;
    let distance = distance_m(&ja.state, &jb.state);
    let order = Profile::REPORT_ORDER;
    let radii: Vec<_> = order.iter().map(|&p| trusted_pair_radius(policy, p, &ja, &jb, &params)).collect();
    let overrides = [apply_policy(policy, &ja, &params).1, apply_policy(policy, &jb, &params).1];
    let reasons = |x: &Assessment| x.reasons().map(|f| f.check.as_str()).collect::<Vec<_>>();
    if as_json {
        let mut profiles = serde_json::Map::new();
        for t in &radii {
            let r = &t.radius;
            profiles.insert(
                r.profile.as_str().into(),
                json!({"radius_m": r.radius_m, "airframe_m": r.airframe_m, "localization_m": r.localization_m,
                       "mobility_m": r.mobility_m, "violated": r.is_violated_by(distance),
                       "trust": {"a": t.trust[0].as_str(), "b": t.trust[1].as_str()},
                       "overridden": {"a": overrides_json(&t.overrides[0]), "b": overrides_json(&t.overrides[1])}}),
            );
        }
        return Ok(json!({
            "distance_m": distance,
            "extension": {"a": sa.extension.as_str(), "b": sb.extension.as_str()},
            "policy": policy.as_str(),
            "trust": {
                "a": {"verdict": xa.verdict.as_str(), "reasons": reasons(&xa), "overridden": overrides_json(&overrides[0])},
                "b": {"verdict": xb.verdict.as_str(), "reasons": reasons(&xb), "overridden": overrides_json(&overrides[1])},
            },
            "profiles": profiles,
        })
        .to_string());
    }
    use core::fmt::Write as _;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "distance {distance:.2} m; extension A: {}, B: {}; policy {}",
        sa.extension.as_str(),
        sb.extension.as_str(),
        policy.as_str()
    );
    for (name, x, o) in [("A", &xa, &overrides[0]), ("B", &xb, &overrides[1])] {
        let rs = reasons(x);
        let overridden: Vec<String> =
            o.iter().map(|o| std::format!("{} ({})", o.input.as_str(), o.reason.as_str())).collect();
        let _ = writeln!(
            out,
            "trust {name}: {}; reasons: {}; overridden: {}",
            x.verdict.as_str(),
            if rs.is_empty() { "-".into() } else { rs.join(", ") },
            if overridden.is_empty() { "-".into() } else { overridden.join(", ") }
        );
    }
    crate::radius_table(&mut out, radii.iter().map(|t| &t.radius), distance);
    Ok(out)
}
