//! uNMAC evaluator benchmarks: pair radius per profile, and the grid scan of
//! 10⁵ aircraft in a 10 km square (the paper's fleet model: airframe
//! U[0, 7.5] m, 3σ = 5.7 m, speed categories uniform, Δt = 1 s). `count` and
//! `collect` are sequential; `par_count` (feature `sim`) runs on every core.

use criterion::{BenchmarkId, Criterion, black_box, criterion_group, criterion_main};
use ridx::unmac::distributions::SpeedCategory;
use ridx::unmac::scan::{scan, scan_each};
use ridx::unmac::{AircraftState, AircraftTerms, Parameters, Profile, Source, combine, pair_radius};

struct Rng(u64);
impl Rng {
    fn uniform(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn normal(&mut self) -> f64 {
        let u = 1.0 - self.uniform();
        (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * self.uniform()).cos()
    }
}

fn fleet(n: usize, side_m: f64, seed: u64) -> Vec<AircraftState> {
    let mut rng = Rng(seed);
    (0..n)
        .map(|_| {
            let cat = SpeedCategory::PAPER[(rng.uniform() * 4.0) as usize % 4];
            let v = loop {
                let v = cat.cruise_mps + cat.sigma_mps() * rng.normal();
                if v >= 1.0 {
                    break v;
                }
            };
            let th = std::f64::consts::TAU * rng.uniform();
            AircraftState::at(side_m * rng.uniform(), side_m * rng.uniform(), Source::Truth)
                .with_airframe(7.5 * rng.uniform(), false, Source::Extension)
                .with_sigma_h(1.9, Source::Extension)
                .with_speed(v, Source::Location)
                .with_velocity(v * th.sin(), v * th.cos(), Source::Location)
                .with_interval(1.0, Source::Extension)
        })
        .collect()
}

fn bench_pair(c: &mut Criterion) {
    let states = fleet(1024, 500.0, 1);
    let p = Parameters::default();
    let mut g = c.benchmark_group("pair_radius");
    for profile in Profile::ALL {
        g.bench_function(profile.as_str(), |b| {
            let mut k = 0usize;
            b.iter(|| {
                k = (k + 1) & 1023;
                let r = pair_radius(profile, black_box(&states[k]), black_box(&states[(k * 7 + 3) & 1023]), &p);
                black_box(r.radius_m)
            })
        });
    }
    g.finish();
    // The per-pair work once each aircraft is resolved (O(N), `AircraftTerms::resolve`):
    // what the scan and a receiver evaluating many pairs do.
    let mut g = c.benchmark_group("pair_combine");
    for profile in Profile::ALL {
        let terms: Vec<AircraftTerms> = states.iter().map(|s| AircraftTerms::resolve(profile, s, &p)).collect();
        g.bench_function(profile.as_str(), |b| {
            let mut k = 0usize;
            b.iter(|| {
                k = (k + 1) & 1023;
                let r = combine(profile, black_box(&terms[k]), black_box(&terms[(k * 7 + 3) & 1023]));
                black_box(r.radius_m)
            })
        });
    }
    g.finish();
}

fn bench_scan(c: &mut Criterion) {
    let states = fleet(100_000, 10_000.0, 2);
    let p = Parameters::default();
    let mut g = c.benchmark_group("scan_1e5_10km");
    g.sample_size(10);
    for profile in Profile::ALL {
        let pairs = scan(profile, &states, &p).len();
        eprintln!("{}: {} conflicting pairs", profile.as_str(), pairs);
        g.bench_with_input(BenchmarkId::new("count", profile.as_str()), &profile, |b, &pr| {
            b.iter(|| {
                let mut n = 0usize;
                scan_each(pr, black_box(&states), &p, |_| n += 1);
                n
            })
        });
        g.bench_with_input(BenchmarkId::new("collect", profile.as_str()), &profile, |b, &pr| {
            b.iter(|| scan(pr, black_box(&states), &p).len())
        });
        // Feature `sim`: the same scan on every core (rayon).
        #[cfg(feature = "sim")]
        g.bench_with_input(BenchmarkId::new("par_count", profile.as_str()), &profile, |b, &pr| {
            b.iter(|| ridx::unmac::scan::par_count(pr, black_box(&states), &p))
        });
    }
    g.finish();
}

criterion_group!(benches, bench_pair, bench_scan);
criterion_main!(benches);
