//! Trajectories per second of the flight study's pipeline: flights drawn,
//! broadcasts encoded and decoded, every pair pre-filtered and evaluated for
//! every profile at Δt = 1, 0.1, 0.02 s, one batch of 10·λ aircraft per
//! iteration (single thread).

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use ridx::study::{Pairs, StudyConfig, batch_counts};

fn study(c: &mut Criterion) {
    let mut group = c.benchmark_group("study_batch_all_profiles_3_intervals");
    for density in [1.0, 10.0, 100.0] {
        let config = StudyConfig { densities_per_km2: vec![density], ..StudyConfig::default() };
        let plan = config.plan().expect("valid")[0];
        group.throughput(Throughput::Elements(plan.aircraft_per_batch as u64));
        let mut batch = 0u64;
        group.bench_function(format!("trajectories_at_lambda_{density}"), |b| {
            b.iter(|| {
                batch += 1;
                batch_counts(&config, &plan, batch, Pairs::Prefiltered).expect("valid")
            })
        });
    }
    group.finish();
}

criterion_group!(benches, study);
criterion_main!(benches);
