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

/// A number printed to `digits` significant digits is within half a unit of
/// its last digit of the full-precision value.
fn rounds_to(printed: f64, exact: f64, digits: i32) -> bool {
    let unit = 10f64.powi(exact.abs().log10().floor() as i32 - (digits - 1));
    (printed - exact).abs() <= 0.5 * unit * (1.0 + 1e-9)
}

/// The terminal table read back: every rate, its interval and × MAC agree
/// with `--json` of the same seeded run, in plain notation, one block per Δt,
/// with the paper's claims at that Δt and, last, where the files went.
#[test]
fn simulate_table_reads_as_the_json_says() {
    let dir = std::env::temp_dir().join(format!("ridx-simulate-table-{}", std::process::id()));
    let out = dir.to_str().unwrap();
    let common =
        ["simulate", "--densities", "5,40", "--trajectories", "400", "--intervals", "1,0.1,0.02", "--seed", "3"];
    let (json, stderr, ok) = ridx(&[&common[..], &["--json", "--out", out]].concat());
    assert!(ok, "{stderr}");
    let json: serde_json::Value = serde_json::from_str(&json).unwrap();
    let rows = json["results"].as_array().unwrap();
    let (table, stderr, ok) = ridx(&[&common[..], &["--out", out]].concat());
    assert!(ok, "{stderr}");
    // No scientific notation: no digit followed by `e` and an exponent.
    let exponent = table
        .as_bytes()
        .windows(3)
        .any(|w| w[0].is_ascii_digit() && w[1] == b'e' && (w[2].is_ascii_digit() || w[2] == b'-' || w[2] == b'+'));
    assert!(!exponent, "no exponents:\n{table}");

    let lines: Vec<&str> = table.lines().collect();
    assert!(lines[0].starts_with("ridx simulate: 400 trajectories per density; error realised"), "{table}");
    let columns = |line: &str| -> Vec<String> {
        line.split("  ").map(str::trim).filter(|c| !c.is_empty()).map(str::to_string).collect()
    };
    let mut checked = 0;
    let mut blocks = Vec::new();
    let mut i = 0;
    while i < lines.len() {
        let Some(label) = lines[i].strip_prefix("Δt = ") else {
            i += 1;
            continue;
        };
        let interval = match label.split_once(' ') {
            Some((n, "s")) => n.parse::<f64>().unwrap(),
            Some((n, "ms")) => n.parse::<f64>().unwrap() / 1000.0,
            _ => panic!("Δt label {label:?}"),
        };
        blocks.push(interval);
        assert_eq!(columns(lines[i + 1]), ["profile", "λ = 5", "λ = 40", "× MAC"], "{table}");
        for (k, profile) in
            ["mac", "remote_id", "remote_id_accuracy", "candidate_1", "candidate_2", "candidate_3"].iter().enumerate()
        {
            let cells = columns(lines[i + 2 + k]);
            assert_eq!(cells.len(), 4, "{}", lines[i + 2 + k]);
            assert_eq!(cells[0], *profile);
            for (density, cell) in [(5.0, &cells[1]), (40.0, &cells[2])] {
                let row = rows
                    .iter()
                    .find(|r| {
                        r["density"] == density
                            && (r["interval_s"].as_f64().unwrap() - interval).abs() < 1e-12
                            && r["profile"] == *profile
                    })
                    .unwrap_or_else(|| panic!("{profile} at λ {density}, Δt {interval} in the JSON"));
                let rate = row["per_flight_hour"].as_f64().unwrap();
                let [lo, hi] = [row["ci95"][0].as_f64().unwrap(), row["ci95"][1].as_f64().unwrap()];
                if row["events"] == 0 {
                    let bound = cell.strip_prefix("0 (<").and_then(|c| c.strip_suffix(')')).expect(cell);
                    assert!(rounds_to(bound.parse().unwrap(), hi, 2), "{cell} against {row}");
                } else {
                    let (value, percent) = cell.split_once(" ±").expect(cell);
                    assert!(rounds_to(value.parse().unwrap(), rate, 4), "{cell} against {row}");
                    let half_width = (hi - rate).max(rate - lo) / rate * 100.0;
                    let percent: f64 = percent.strip_suffix('%').expect(cell).parse().unwrap();
                    assert!(rounds_to(percent, half_width, 2), "{cell} against {row}");
                }
                checked += 1;
            }
            let ratio = rows
                .iter()
                .find(|r| {
                    r["density"] == 40.0
                        && (r["interval_s"].as_f64().unwrap() - interval).abs() < 1e-12
                        && r["profile"] == *profile
                })
                .unwrap()["ratio_to_mac"]
                .as_f64();
            match ratio {
                Some(ratio) => assert!(rounds_to(cells[3].parse().unwrap(), ratio, 3), "{} against {ratio}", cells[3]),
                None => assert_eq!(cells[3], "-"),
            }
        }
        // The paper's claims at this Δt, beside what the run gives.
        let claims: Vec<&str> = lines[i + 8..].iter().take_while(|l| l.starts_with("  the paper: ")).copied().collect();
        assert!(claims[0].contains("~2.5× more conflicts") && claims[0].contains("× MAC"), "{claims:?}");
        let expected = if interval >= 1.0 {
            "Candidate 3 is the best"
        } else if interval > 0.05 {
            "Candidates 2 and 3 perform equally"
        } else {
            "Candidate 2 gives a minimal increase over MAC"
        };
        assert!(claims.len() == 2 && claims[1].contains(expected), "Δt {interval}: {claims:?}");
        i += 8 + claims.len();
    }
    assert_eq!(blocks, [1.0, 0.1, 0.02], "{table}");
    assert_eq!(checked, 3 * 6 * 2);
    // Last, where the files went; they hold the full precision.
    let written = lines.last().unwrap().strip_prefix("written: ").expect("the files, last");
    let results_json = written.split(", ").find(|f| f.ends_with("results.json")).expect(written);
    let file: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(results_json).unwrap()).unwrap();
    assert_eq!(file["results"], json["results"]);
    std::fs::remove_dir_all(&dir).ok();
}
