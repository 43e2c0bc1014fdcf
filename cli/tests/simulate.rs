//! `ridx simulate` and `ridx merge` end to end: the JSON shape, the files,
//! and shards merged into the unsharded result.

use std::process::Command;

fn ridx(args: &[&str]) -> (String, String, bool) {
    let out = Command::new(env!("CARGO_BIN_EXE_ridx")).args(args).output().expect("runs");
    (
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
        out.status.success(),
    )
}

#[test]
fn simulate_json_files_and_merge() {
    let dir = std::env::temp_dir().join(format!("ridx-simulate-test-{}", std::process::id()));
    let out = dir.join("whole");
    let common = ["simulate", "--densities", "2,5", "--trajectories", "300", "--intervals", "1,0.1"];
    let mut args = common.to_vec();
    args.extend(["--json", "--out", out.to_str().unwrap()]);
    let (stdout, stderr, ok) = ridx(&args);
    assert!(ok, "{stderr}");
    let v: serde_json::Value = serde_json::from_str(&stdout).expect("one JSON document");
    let results = v["results"].as_array().unwrap();
    assert_eq!(results.len(), 2 * 2 * 6);
    let keys =
        ["density", "interval_s", "profile", "events", "flight_hours", "per_flight_hour", "ci95", "ratio_to_mac"];
    for r in results {
        let obj = r.as_object().unwrap();
        assert_eq!(obj.len(), keys.len());
        assert!(keys.iter().all(|k| obj.contains_key(*k)), "{r}");
    }
    assert_eq!(v["config"]["densities"], serde_json::json!([2.0, 5.0]));
    let profiles: Vec<&str> = results[..6].iter().map(|r| r["profile"].as_str().unwrap()).collect();
    assert_eq!(profiles, ["mac", "remote_id", "remote_id_accuracy", "candidate_1", "candidate_2", "candidate_3"]);
    for f in ["results.json", "results.csv", "fig5b_rates.svg", "fig5a_radius.svg"] {
        assert!(out.join(f).is_file(), "{f} missing");
    }

    // Two shards, merged: the same results.
    let shards = dir.join("shards");
    for s in ["0/2", "1/2"] {
        let mut args = common.to_vec();
        args.extend(["--shard", s, "--out", shards.to_str().unwrap()]);
        let (_, stderr, ok) = ridx(&args);
        assert!(ok, "{stderr}");
    }
    let (merged, stderr, ok) =
        ridx(&["merge", shards.to_str().unwrap(), "--json", "--out", dir.join("merged").to_str().unwrap()]);
    assert!(ok, "{stderr}");
    let merged: serde_json::Value = serde_json::from_str(&merged).unwrap();
    assert_eq!(merged["results"], v["results"]);

    // Bad options are refused, naming the value.
    let (_, stderr, ok) = ridx(&["simulate", "--densities", "0.01", "--out", out.to_str().unwrap()]);
    assert!(!ok && stderr.contains("densities = 0.01"), "{stderr}");
    let (_, stderr, ok) = ridx(&["simulate", "--takeoff", "soon"]);
    assert!(!ok && stderr.contains("sync or window"), "{stderr}");
    std::fs::remove_dir_all(&dir).unwrap();
}
