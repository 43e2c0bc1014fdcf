//! Writes the four study figures from SYNTHETIC inputs, to look at the
//! figures before (or without) a study run:
//!
//! ```text
//! cargo run -p ridx-cli --example figures_demo -- /tmp/figures-demo
//! ```
//!
//! The radii are drawn from the paper's distributions with a crude
//! closing-speed model for Candidate 3, and the rates are a made-up
//! "rate ∝ λ · mean radius" with Poisson noise. Neither is a study result:
//! never commit these figures as results (`ridx simulate` writes the real ones).

use std::path::PathBuf;

use ridx::evaluation::distributions::SpeedCategory;
use ridx_cli::figures::{FigureInputs, RadiusSample, RateRow, write_all};

/// SplitMix64: small, seeded, good enough for a picture.
struct Rng(u64);

impl Rng {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Standard normal (Box–Muller).
    fn normal(&mut self) -> f64 {
        let u = 1.0 - self.uniform();
        let v = self.uniform();
        (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
    }
    fn poisson(&mut self, mean: f64) -> u64 {
        if mean > 50.0 {
            return (mean + mean.sqrt() * self.normal()).round().max(0.0) as u64;
        }
        let (limit, mut k, mut p) = ((-mean).exp(), 0u64, 1.0);
        loop {
            p *= self.uniform();
            if p <= limit {
                return k;
            }
            k += 1;
        }
    }
    fn speed(&mut self) -> f64 {
        let c = SpeedCategory::PAPER[(self.next_u64() % 4) as usize];
        loop {
            let v = c.cruise_mps + c.sigma_mps() * self.normal();
            if v >= 1.0 {
                return v;
            }
        }
    }
}

const PROFILES: [&str; 6] = ["mac", "remote_id", "remote_id_accuracy", "candidate_1", "candidate_2", "candidate_3"];

fn main() {
    let dir = PathBuf::from(std::env::args().nth(1).unwrap_or_else(|| "/tmp/figures-demo".into()));
    let mut rng = Rng(2024);
    let intervals = [1.0, 0.1, 0.02];
    let sigma = 5.7 / 3.0;
    let mut samples = Vec::new();
    let mut mean_radius = std::collections::HashMap::new();
    for &dt in &intervals {
        let mut radii: Vec<Vec<f64>> = vec![Vec::new(); PROFILES.len()];
        for _ in 0..20_000 {
            let (di, dj) = (7.5 * rng.uniform(), 7.5 * rng.uniform());
            let r_mac = (di + dj) / 2.0;
            let eps = (sigma * rng.normal()).abs() + (sigma * rng.normal()).abs();
            let (vi, vj) = (rng.speed(), rng.speed());
            let mobility = (vi + vj) * dt;
            // Closing speed: the relative velocity's component along a random line of sight.
            let heading = std::f64::consts::TAU * rng.uniform();
            let w = (vi * vi + vj * vj - 2.0 * vi * vj * heading.cos()).sqrt();
            let closing = (w * (std::f64::consts::TAU * rng.uniform()).cos()).max(0.0);
            // Accuracy class above 3σ = 5.7 m: the 10 m class.
            let values = [
                r_mac,
                7.5 + 80.0 + mobility,
                7.5 + 20.0 + mobility,
                7.5 + eps + mobility,
                r_mac + eps + mobility,
                r_mac + eps + closing * dt,
            ];
            for (k, v) in values.into_iter().enumerate() {
                radii[k].push(v);
            }
        }
        for (k, r) in radii.into_iter().enumerate() {
            mean_radius.insert((k, dt.to_bits()), r.iter().sum::<f64>() / r.len() as f64);
            samples.push(RadiusSample { profile: PROFILES[k].into(), interval_s: dt, radii_m: r });
        }
    }
    let mut rates = Vec::new();
    let flight_hours = 1e6 * 120.0 / 3600.0;
    for &dt in &intervals {
        for &lambda in &[1.0, 5.0, 10.0, 20.0, 50.0, 100.0] {
            for (k, name) in PROFILES.iter().enumerate() {
                let r = mean_radius[&(k, dt.to_bits())];
                let expected = 2.5e-6 * lambda * r * flight_hours;
                let events = rng.poisson(expected);
                let e = events as f64;
                let lo = if events == 0 { 0.0 } else { (e.sqrt() - 0.98).max(0.0).powi(2) };
                let hi = ((e + 1.0).sqrt() + 0.98).powi(2);
                rates.push(RateRow {
                    density_per_km2: lambda,
                    interval_s: dt,
                    profile: (*name).into(),
                    events,
                    per_flight_hour: e / flight_hours,
                    ci95: [lo / flight_hours, hi / flight_hours],
                });
            }
        }
    }
    match write_all(&dir, &FigureInputs { rates: &rates, radius_samples: &samples }) {
        Ok(paths) => {
            for p in paths {
                println!("{}", p.display());
            }
        }
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(1);
        }
    }
}
