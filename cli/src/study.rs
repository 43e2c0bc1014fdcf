//! `ridx simulate` and `ridx merge`: the flight study's options, its table,
//! its JSON and CSV, and the shard files.

use serde_json::{Value, json};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use ridx::evaluation::Profile;
use ridx::study::{Counts, DensityCounts, ErrorModel, PROFILES, RateResult, Shard, StudyConfig, Takeoff, results};

/// Format tag of a shard file.
pub const SHARD_FORMAT: &str = "ridx-study-shard/1";

/// `sync` or `window:SECONDS`.
pub fn parse_takeoff(s: &str) -> Result<Takeoff, String> {
    if s == "sync" {
        return Ok(Takeoff::Sync);
    }
    let seconds =
        s.strip_prefix("window:").ok_or_else(|| format!("takeoff = {s:?}: allowed sync or window:SECONDS"))?;
    let w: f64 = seconds.parse().map_err(|_| format!("takeoff = {s:?}: SECONDS must be a number"))?;
    Ok(Takeoff::Window(w))
}

/// `realised` or `broadcast`.
pub fn parse_error(s: &str) -> Result<ErrorModel, String> {
    match s {
        "realised" | "realized" => Ok(ErrorModel::Realised),
        "broadcast" => Ok(ErrorModel::Broadcast),
        _ => Err(format!("error = {s:?}: allowed realised or broadcast")),
    }
}

/// `I/N` with `0 <= I < N`.
pub fn parse_shard(s: &str) -> Result<Shard, String> {
    let (i, n) = s.split_once('/').ok_or_else(|| format!("shard = {s:?}: allowed I/N, e.g. 0/4"))?;
    let i: u32 = i.trim().parse().map_err(|_| format!("shard = {s:?}: I must be an integer"))?;
    let n: u32 = n.trim().parse().map_err(|_| format!("shard = {s:?}: N must be an integer"))?;
    Shard::new(i, n).map_err(|e| e.to_string())
}

fn takeoff_str(t: Takeoff) -> String {
    match t {
        Takeoff::Sync => "sync".into(),
        Takeoff::Window(w) => format!("window:{w}"),
    }
}

/// The `config` object of the JSON output.
pub fn config_json(c: &StudyConfig) -> Value {
    json!({
        "densities": c.densities_per_km2,
        "trajectories": c.trajectories,
        "intervals_s": c.intervals_s,
        "error": c.error.as_str(),
        "takeoff": takeoff_str(c.takeoff),
        "seed": c.seed,
        "quantise": c.quantise,
        "sigma_m": c.sigma_m,
        "area_km2": ridx::study::model::AREA_KM2,
        "ci95": "Garwood exact Poisson interval",
    })
}

/// The config back from its JSON (for `merge`).
pub fn config_from_json(v: &Value) -> Result<StudyConfig, String> {
    let f64s = |key: &str| -> Result<Vec<f64>, String> {
        v[key]
            .as_array()
            .ok_or(format!("config.{key} missing"))?
            .iter()
            .map(|x| x.as_f64().ok_or(format!("config.{key}: not a number")))
            .collect()
    };
    Ok(StudyConfig {
        densities_per_km2: f64s("densities")?,
        trajectories: v["trajectories"].as_u64().ok_or("config.trajectories missing")?,
        intervals_s: f64s("intervals_s")?,
        error: parse_error(v["error"].as_str().ok_or("config.error missing")?)?,
        takeoff: parse_takeoff(v["takeoff"].as_str().ok_or("config.takeoff missing")?)?,
        seed: v["seed"].as_u64().ok_or("config.seed missing")?,
        quantise: v["quantise"].as_bool().ok_or("config.quantise missing")?,
        sigma_m: v["sigma_m"].as_f64().ok_or("config.sigma_m missing")?,
    })
}

fn finite_or_null(x: f64) -> Value {
    if x.is_finite() { json!(x) } else { Value::Null }
}

/// `{"config": {…}, "results": [{"density", "interval_s", "profile", "events",
/// "flight_hours", "per_flight_hour", "ci95": [lo, hi], "ratio_to_mac"}, …]}`.
pub fn results_json(config: &StudyConfig, rows: &[RateResult]) -> Value {
    let results: Vec<Value> = rows
        .iter()
        .map(|r| {
            json!({
                "density": r.density_per_km2,
                "interval_s": r.interval_s,
                "profile": r.profile.as_str(),
                "events": r.events,
                "flight_hours": r.flight_hours,
                "per_flight_hour": finite_or_null(r.per_flight_hour),
                "ci95": [finite_or_null(r.ci95[0]), finite_or_null(r.ci95[1])],
                "ratio_to_mac": r.ratio_to_mac.map_or(Value::Null, finite_or_null),
            })
        })
        .collect();
    json!({ "config": config_json(config), "results": results })
}

/// The results as CSV, one row per density × Δt × profile.
pub fn results_csv(rows: &[RateResult]) -> String {
    let mut s =
        String::from("density,interval_s,profile,events,flight_hours,per_flight_hour,ci95_lo,ci95_hi,ratio_to_mac\n");
    for r in rows {
        let ratio = r.ratio_to_mac.map_or(String::new(), |x| x.to_string());
        let _ = writeln!(
            s,
            "{},{},{},{},{},{},{},{},{}",
            r.density_per_km2,
            r.interval_s,
            r.profile.as_str(),
            r.events,
            r.flight_hours,
            r.per_flight_hour,
            r.ci95[0],
            r.ci95[1],
            ratio
        );
    }
    s
}

/// `v` to `digits` significant digits in plain notation (808.4, 0.2077,
/// 12345), trailing zeros kept so that a column reads evenly; "-" when not
/// finite. (The figures' labels trim trailing zeros; a table does not.)
fn plain(v: f64, digits: i32) -> String {
    if !v.is_finite() {
        return "-".to_string();
    }
    if v == 0.0 {
        return "0".to_string();
    }
    let decimals = (digits - 1 - v.abs().log10().floor() as i32).max(0) as usize;
    format!("{v:.decimals$}")
}

/// A rate and its 95 % interval as the table shows it: `808.4 ±0.7%` (the
/// larger side of the interval, relative to the rate, two significant
/// digits), or `0 (<3.3)` when no event was counted.
fn rate_cell(r: &RateResult) -> String {
    let v = r.per_flight_hour;
    if !v.is_finite() {
        return "-".to_string();
    }
    if v == 0.0 {
        return format!("0 (<{})", plain(r.ci95[1], 2));
    }
    let half_width = (r.ci95[1] - v).max(v - r.ci95[0]) / v * 100.0;
    format!("{} ±{}%", plain(v, 4), plain(half_width, 2))
}

/// Δt as "1 s", "100 ms", "20 ms".
fn interval_label(s: f64) -> String {
    if s >= 1.0 { format!("{s} s") } else { format!("{} ms", (s * 1e6).round() / 1e3) }
}

/// What the paper says at one Δt, where it says anything (its claims are
/// qualitative; `spec/study.md` §6 lists which the model cannot produce), and
/// what this run gives beside it: `ratio(profile)` is × MAC at the largest density.
fn paper_claims(interval_s: f64, ratio: &dyn Fn(Profile) -> Option<f64>) -> Vec<(String, String)> {
    let x = |p: Profile| ratio(p).map_or("-".to_string(), |r| format!("{}×", plain(r, 3)));
    let mut claims = vec![(
        "Remote ID detects ~2.5× more conflicts than collisions".to_string(),
        format!("{} MAC", x(Profile::RemoteId)),
    )];
    if interval_s >= 1.0 {
        let best_other = [Profile::Candidate1, Profile::Candidate2]
            .into_iter()
            .filter_map(|p| ratio(p).map(|r| (r, p)))
            .min_by(|a, b| a.0.total_cmp(&b.0));
        let here = match (ratio(Profile::Candidate3), best_other) {
            (Some(c3), Some((other, p))) => format!(
                "{}: {} MAC against {} for {}",
                if c3 < other { "yes" } else { "no" },
                x(Profile::Candidate3),
                x(p),
                p.as_str()
            ),
            _ => "-".to_string(),
        };
        claims.push(("Candidate 3 is the best".to_string(), here));
    }
    if (interval_s - 0.1).abs() < 1e-12 {
        claims.push((
            "Candidates 2 and 3 perform equally".to_string(),
            format!("{} against {} MAC", x(Profile::Candidate2), x(Profile::Candidate3)),
        ));
    }
    if interval_s <= 0.02 {
        claims.push((
            "Candidate 2 gives a minimal increase over MAC".to_string(),
            format!("{} MAC", x(Profile::Candidate2)),
        ));
    }
    claims
}

/// The terminal table: one block per Δt, a row per profile, a column per
/// density (the rate per flight hour ± its 95 % interval), × MAC at the
/// largest density, then the paper's claims at that Δt beside what the run
/// gives. `--json` and the CSV keep full precision.
pub fn results_table(config: &StudyConfig, rows: &[RateResult]) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "ridx simulate: {} trajectories per density; error {}, take-off {}, seed {}, {}",
        config.trajectories,
        config.error.as_str(),
        takeoff_str(config.takeoff),
        config.seed,
        if config.quantise { "over the wire" } else { "no quantisation" }
    );
    let Some(&top) = config.densities_per_km2.iter().max_by(|a, b| a.total_cmp(b)) else { return s };
    let _ = writeln!(
        s,
        "events per flight hour ± its 95 % interval (Garwood exact) at each density λ (aircraft per km²); × MAC at λ = {top}"
    );
    let find = |density: f64, interval: f64, profile: Profile| {
        rows.iter().find(|r| r.density_per_km2 == density && r.interval_s == interval && r.profile == profile)
    };
    let profile_width = PROFILES.iter().map(|p| p.as_str().len()).max().unwrap_or(0);
    for &interval in &config.intervals_s {
        let cells: Vec<Vec<String>> = PROFILES
            .iter()
            .map(|&p| {
                config
                    .densities_per_km2
                    .iter()
                    .map(|&d| find(d, interval, p).map_or("-".to_string(), rate_cell))
                    .collect()
            })
            .collect();
        let headers: Vec<String> = config.densities_per_km2.iter().map(|d| format!("λ = {d}")).collect();
        let widths: Vec<usize> = (0..headers.len())
            .map(|i| {
                cells.iter().map(|row| row[i].chars().count()).chain([headers[i].chars().count()]).max().unwrap_or(0)
            })
            .collect();
        let _ = write!(s, "\nΔt = {}\n{:<profile_width$}", interval_label(interval), "profile");
        for (h, w) in headers.iter().zip(&widths) {
            let _ = write!(s, "  {h:>w$}");
        }
        let _ = writeln!(s, "  {:>6}", "× MAC");
        let ratio = |p: Profile| find(top, interval, p).and_then(|r| r.ratio_to_mac);
        for (&p, row) in PROFILES.iter().zip(&cells) {
            let _ = write!(s, "{:<profile_width$}", p.as_str());
            for (cell, w) in row.iter().zip(&widths) {
                let _ = write!(s, "  {cell:>w$}");
            }
            let _ = writeln!(s, "  {:>6}", ratio(p).map_or("-".to_string(), |r| plain(r, 3)));
        }
        for (claim, here) in paper_claims(interval, &ratio) {
            let _ = writeln!(s, "  the paper: {claim}; here: {here}");
        }
    }
    s
}

/// A shard's partial counts as JSON (flight time as a decimal string: u128).
pub fn shard_json(config: &StudyConfig, shard: Shard, counts: &Counts) -> Value {
    let densities: Vec<Value> = config
        .densities_per_km2
        .iter()
        .zip(&counts.densities)
        .map(|(d, c)| {
            json!({
                "density": d,
                "batches": [c.batches.0, c.batches.1],
                "flights": c.flights,
                "flight_ns": c.flight_ns.to_string(),
                "events": c.events,
            })
        })
        .collect();
    json!({
        "format": SHARD_FORMAT,
        "config": config_json(config),
        "shard": [shard.index, shard.count],
        "counts": densities,
    })
}

/// A shard file back: its config and counts.
pub fn shard_from_json(v: &Value) -> Result<(StudyConfig, Counts), String> {
    if v["format"].as_str() != Some(SHARD_FORMAT) {
        return Err(format!("format is not {SHARD_FORMAT}"));
    }
    let config = config_from_json(&v["config"])?;
    let mut densities = Vec::new();
    for c in v["counts"].as_array().ok_or("counts missing")? {
        let b = c["batches"].as_array().ok_or("counts.batches missing")?;
        let batch = |i: usize| b.get(i).and_then(Value::as_u64).ok_or("counts.batches: two integers");
        let events = c["events"]
            .as_array()
            .ok_or("counts.events missing")?
            .iter()
            .map(|row| {
                let row = row.as_array().filter(|r| r.len() == 6).ok_or("counts.events: rows of 6")?;
                let mut out = [0u64; 6];
                for (o, x) in out.iter_mut().zip(row) {
                    *o = x.as_u64().ok_or("counts.events: integers")?;
                }
                Ok(out)
            })
            .collect::<Result<Vec<_>, &str>>()?;
        densities.push(DensityCounts {
            batches: (batch(0)?, batch(1)?),
            flights: c["flights"].as_u64().ok_or("counts.flights missing")?,
            flight_ns: c["flight_ns"]
                .as_str()
                .and_then(|s| s.parse().ok())
                .ok_or("counts.flight_ns: a decimal string")?,
            events,
        });
    }
    Ok((config, Counts { densities }))
}

/// Merges shard files into the whole run's config and counts.
pub fn merge_files(paths: &[PathBuf]) -> Result<(StudyConfig, Counts), String> {
    let mut config: Option<StudyConfig> = None;
    let mut shards = Vec::new();
    for p in paths {
        let files: Vec<PathBuf> = if p.is_dir() {
            let mut v: Vec<PathBuf> = std::fs::read_dir(p)
                .map_err(|e| format!("{}: {e}", p.display()))?
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|f| {
                    f.file_name()
                        .and_then(|n| n.to_str())
                        .is_some_and(|n| n.starts_with("shard-") && n.ends_with(".json"))
                })
                .collect();
            v.sort();
            v
        } else {
            vec![p.clone()]
        };
        for f in files {
            let text = std::fs::read_to_string(&f).map_err(|e| format!("{}: {e}", f.display()))?;
            let v: Value = serde_json::from_str(&text).map_err(|e| format!("{}: {e}", f.display()))?;
            let (c, counts) = shard_from_json(&v).map_err(|e| format!("{}: {e}", f.display()))?;
            match &config {
                Some(c0) if *c0 != c => return Err(format!("{}: another run's shard (config differs)", f.display())),
                _ => config = Some(c),
            }
            shards.push(counts);
        }
    }
    let config = config.ok_or("no shard files (shard-*.json) found")?;
    let plan = config.plan().map_err(|e| e.to_string())?;
    let counts = Counts::merge(&plan, &shards).map_err(|e| e.to_string())?;
    Ok((config, counts))
}

/// Writes `results.json` and `results.csv` into `dir`.
pub fn write_results(dir: &Path, config: &StudyConfig, counts: &Counts) -> Result<Vec<PathBuf>, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let rows = results(config, counts);
    let json_path = dir.join("results.json");
    let text = serde_json::to_string_pretty(&results_json(config, &rows)).map_err(|e| e.to_string())?;
    std::fs::write(&json_path, text + "\n").map_err(|e| format!("{}: {e}", json_path.display()))?;
    let csv_path = dir.join("results.csv");
    std::fs::write(&csv_path, results_csv(&rows)).map_err(|e| format!("{}: {e}", csv_path.display()))?;
    Ok(vec![json_path, csv_path])
}

/// Radii drawn per profile × Δt for Fig. 5a.
pub const RADIUS_SAMPLES: usize = 4000;

/// The figures of a run into `dir` (`ridx_cli::figures::write_all`): rates
/// from `rows`, radii drawn from the study with `run` (absent for a merge,
/// which has no trajectories; Fig. 5a is then skipped).
pub fn write_figures(
    dir: &Path,
    config: &StudyConfig,
    rows: &[RateResult],
    run: Option<&StudyConfig>,
) -> Result<Vec<PathBuf>, String> {
    use crate::figures::{FigureInputs, RadiusSample, RateRow, write_all};
    let _ = config;
    let rates: Vec<RateRow> = rows
        .iter()
        .map(|r| RateRow {
            density_per_km2: r.density_per_km2,
            interval_s: r.interval_s,
            profile: r.profile.as_str().to_string(),
            events: r.events,
            per_flight_hour: r.per_flight_hour,
            ci95: r.ci95,
        })
        .collect();
    let radius_samples: Vec<RadiusSample> = match run {
        Some(c) => ridx::study::radius_samples(c, RADIUS_SAMPLES)
            .map_err(|e| e.to_string())?
            .into_iter()
            .map(|d| RadiusSample {
                profile: d.profile.as_str().to_string(),
                interval_s: d.interval_s,
                radii_m: d.radii_m,
            })
            .collect(),
        None => Vec::new(),
    };
    write_all(dir, &FigureInputs { rates: &rates, radius_samples: &radius_samples }).map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn options_parse_and_refuse() {
        assert_eq!(parse_takeoff("sync"), Ok(Takeoff::Sync));
        assert_eq!(parse_takeoff("window:600"), Ok(Takeoff::Window(600.0)));
        assert!(parse_takeoff("window:x").unwrap_err().contains("SECONDS"));
        assert!(parse_takeoff("later").is_err());
        assert_eq!(parse_shard("1/4").unwrap(), Shard::new(1, 4).unwrap());
        assert!(parse_shard("4/4").unwrap_err().contains("shard"));
        assert!(parse_error("gaussian").unwrap_err().contains("realised"));
    }

    #[test]
    fn shard_files_round_trip_and_merge() {
        let config = StudyConfig { densities_per_km2: vec![2.0, 5.0], trajectories: 400, ..StudyConfig::default() };
        let whole = ridx::study::run(&config, Shard::WHOLE, &|_| {}).unwrap();
        let dir = std::env::temp_dir().join(format!("ridx-merge-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        for i in 0..3 {
            let shard = Shard::new(i, 3).unwrap();
            let counts = ridx::study::run(&config, shard, &|_| {}).unwrap();
            let v = shard_json(&config, shard, &counts);
            assert_eq!(shard_from_json(&v).unwrap(), (config.clone(), counts));
            std::fs::write(dir.join(format!("shard-{i}-of-3.json")), v.to_string()).unwrap();
        }
        let (c, merged) = merge_files(std::slice::from_ref(&dir)).unwrap();
        assert_eq!(c, config);
        assert_eq!(merged, whole);
        // A missing shard is refused, naming the gap.
        std::fs::remove_file(dir.join("shard-1-of-3.json")).unwrap();
        assert!(merge_files(std::slice::from_ref(&dir)).unwrap_err().contains("do not follow"));
        std::fs::remove_dir_all(&dir).unwrap();
        let rows = results(&config, &whole);
        let v = results_json(&config, &rows);
        assert_eq!(v["results"].as_array().unwrap().len(), 2 * 3 * 6);
        assert_eq!(v["results"][0]["profile"], "mac");
        assert!(results_table(&config, &rows).contains("remote_id"));
        assert_eq!(results_csv(&rows).lines().count(), 1 + 36);
    }
}
