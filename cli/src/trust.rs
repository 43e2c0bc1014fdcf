//! The trust verdicts on the command line: `ridx capture --aircraft` shows
//! each aircraft's verdict, reasons and evidence; `ridx unmac --policy`
//! computes the radii under a receiver policy and reports each aircraft's
//! trust level and overridden inputs.

use ridx::Message;
use ridx::evaluation::overrides::{apply_policy, trusted_pair_radius};
use ridx::evaluation::projection::LocalFrame;
use ridx::evaluation::{Parameters, Policy, Profile, distance_m};
use ridx::tracker::{Aircraft, Tracker};
use ridx::transport::{RemoteIdFrame, Transport};
use ridx::trust::drip::TrustedKeys;
use ridx::trust::{Assessment, Trust};
use serde_json::json;

use crate::address_text;

// The `trust` object lives in the library (ridx::json_lines::trust), shared
// with the web page; its names stay reachable here.
pub use ridx::json_lines::trust::{aircraft_json_with_trust, finding_json, overrides_json, scene_json, trust_json};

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
