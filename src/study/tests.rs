//! The study's checks (issue 11, NOTES §4): the pre-filter loses nothing,
//! verdicts nest, counts scale with (N − 1)/S, shards merge exactly, threads
//! do not matter, and the analytic rate for straight tracks is reproduced.

use super::model::{FleetModel, Flight, Takeoff, batch_flights, uniform};
use super::pairs::{Fleet, PROFILES, verdict_bit};
use super::sweep::{Counts, Pairs, Shard, StudyConfig, batch_counts, run};
use super::wire::{ErrorModel, aircraft_state, exact, wire_interval_s};
use crate::evaluation::encounter;
use crate::evaluation::{AircraftState, Parameters, Profile, Source};

fn config(densities: &[f64], trajectories: u64) -> StudyConfig {
    StudyConfig { densities_per_km2: densities.to_vec(), trajectories, ..StudyConfig::default() }
}

/// A batch's fleet, built as the sweep builds it.
fn fleet_of(c: &StudyConfig, n: usize, batch: u64) -> (Vec<Flight>, Vec<AircraftState>, Fleet) {
    let mut flights = Vec::new();
    batch_flights(c.seed, n, batch, &FleetModel { takeoff: c.takeoff, sigma_m: c.sigma_m }, &mut flights);
    let states: Vec<_> =
        flights.iter().map(|f| aircraft_state(f, c.error, c.sigma_m, c.intervals_s[0], c.quantise).unwrap()).collect();
    let intervals: Vec<f64> = c.intervals_s.iter().map(|&d| wire_interval_s(d).unwrap()).collect();
    let mut fleet = Fleet::default();
    fleet.build(&flights, &states, &intervals, &Parameters::default()).unwrap();
    (flights, states, fleet)
}

fn events(fleet: &mut Fleet, exhaustive: bool) -> Vec<(usize, usize, u64)> {
    let mut out = Vec::new();
    if exhaustive {
        fleet.for_each_event_exhaustive(|i, j, v| out.push((i, j, v)));
    } else {
        fleet.for_each_event(|i, j, v| out.push((i, j, v)));
    }
    out
}

fn variants() -> Vec<StudyConfig> {
    let base = config(&[20.0], 1000);
    vec![
        base.clone(),
        StudyConfig { error: ErrorModel::Broadcast, ..base.clone() },
        StudyConfig { quantise: false, ..base.clone() },
        StudyConfig { takeoff: Takeoff::Window(300.0), intervals_s: vec![5.0, 0.5, 0.001], ..base.clone() },
        StudyConfig { seed: 99, intervals_s: vec![0.02], ..base },
    ]
}

#[test]
fn prefilter_equals_exhaustive() {
    let mut total = 0;
    for c in variants() {
        for batch in 0..4 {
            let (_, _, mut fleet) = fleet_of(&c, 200, batch);
            let fast = events(&mut fleet, false);
            let slow = events(&mut fleet, true);
            assert_eq!(fast, slow, "{c:?} batch {batch}");
            total += slow.len();
        }
        let plan = c.plan().unwrap()[0];
        assert_eq!(
            batch_counts(&c, &plan, 7, Pairs::Prefiltered).unwrap(),
            batch_counts(&c, &plan, 7, Pairs::Exhaustive).unwrap()
        );
    }
    assert!(total > 1000, "the runs must have events to compare: {total}");
}

/// The sweep evaluates a pair with either aircraft as the row's: the
/// verdicts are the same bit for bit.
#[test]
fn evaluation_is_symmetric() {
    let mut events = 0;
    for c in variants() {
        let (_, _, fleet) = fleet_of(&c, 150, 2);
        for i in 0..fleet.len() {
            for j in i + 1..fleet.len() {
                let v = fleet.evaluate(i, j);
                assert_eq!(v, fleet.evaluate(j, i), "{c:?} pair {i},{j}");
                events += usize::from(v != 0);
            }
        }
    }
    assert!(events > 100, "{events}");
}

#[test]
fn verdicts_nest() {
    // Per pair: MAC ⊂ every profile; Δt smaller ⊂ Δt larger; C3 ⊂ C2 ⊂ C1 ⊂ Remote ID.
    let idx = |p: Profile| PROFILES.iter().position(|&q| q == p).unwrap();
    let chain = [Profile::Mac, Profile::Candidate3, Profile::Candidate2, Profile::Candidate1, Profile::RemoteId];
    for c in variants() {
        let order = {
            let mut o: Vec<usize> = (0..c.intervals_s.len()).collect();
            o.sort_by(|&a, &b| c.intervals_s[a].total_cmp(&c.intervals_s[b]));
            o
        };
        for batch in 0..3 {
            let (_, _, mut fleet) = fleet_of(&c, 200, batch);
            for (_, _, v) in events(&mut fleet, false) {
                let bit = |k: usize, p: Profile| v & verdict_bit(k, idx(p)) != 0;
                for &k in &order {
                    for w in chain.windows(2) {
                        assert!(!bit(k, w[0]) || bit(k, w[1]), "{:?} ⊄ {:?} at {}", w[0], w[1], c.intervals_s[k]);
                    }
                    if bit(k, Profile::Mac) {
                        assert!(PROFILES.iter().all(|&p| bit(k, p)));
                    }
                }
                for w in order.windows(2) {
                    for p in PROFILES {
                        assert!(
                            !bit(w[0], p) || bit(w[1], p),
                            "{p:?}: Δt {} ⊄ {}",
                            c.intervals_s[w[0]],
                            c.intervals_s[w[1]]
                        );
                    }
                }
            }
        }
    }
    // And on counts, over a run.
    let c = config(&[10.0], 20_000);
    let counts = run(&c, Shard::WHOLE, &|_| {}).unwrap();
    for row in &counts.densities[0].events {
        let n = |p: Profile| row[idx(p)];
        assert!(n(Profile::Mac) <= n(Profile::Candidate3) && n(Profile::Candidate3) <= n(Profile::Candidate2));
        assert!(n(Profile::Candidate2) <= n(Profile::Candidate1) && n(Profile::Candidate1) <= n(Profile::RemoteId));
        assert!(n(Profile::Mac) > 0, "{row:?}");
    }
}

/// The fleet's verdicts are the library's: `encounter::evaluate` per
/// profile and Δt on the same tracks and decoded states (Candidate 3 only
/// without quantisation, where the decoded velocity is the track's).
#[test]
fn verdicts_equal_the_library_encounter() {
    let params = Parameters::default();
    let mut checked = 0;
    for c in [config(&[20.0], 1000), StudyConfig { quantise: false, ..config(&[20.0], 1000) }] {
        let (flights, states, fleet) = fleet_of(&c, 120, 3);
        for i in 0..flights.len() {
            for j in i + 1..flights.len() {
                let v = fleet.evaluate(i, j);
                for (k, &dt) in fleet.intervals().iter().enumerate() {
                    let (a, b) = (
                        states[i].with_interval(dt, Source::Extension),
                        states[j].with_interval(dt, Source::Extension),
                    );
                    for (p, &profile) in PROFILES.iter().enumerate() {
                        if profile == Profile::Candidate3 && c.quantise {
                            continue;
                        }
                        let lib =
                            encounter::evaluate(profile, &flights[i].track(), &flights[j].track(), &a, &b, &params)
                                .is_some_and(|e| e.violated);
                        assert_eq!(v & verdict_bit(k, p) != 0, lib, "{profile:?} Δt {dt} pair {i},{j}");
                        checked += u64::from(lib);
                    }
                }
            }
        }
    }
    assert!(checked > 100, "{checked}");
}

#[test]
fn bad_fleet_inputs_are_refused() {
    let (flights, states, mut fleet) = fleet_of(&config(&[2.0], 100), 20, 0);
    let p = Parameters::default();
    assert!(fleet.build(&flights, &states, &[], &p).is_err());
    assert!(fleet.build(&flights, &states, &[0.1; 11], &p).is_err());
    assert!(fleet.build(&flights, &states[1..], &[0.1], &p).is_err());
    assert!(fleet.build(&flights, &states, &[0.1; 10], &p).is_ok());
    let c = StudyConfig { intervals_s: vec![0.00001], ..config(&[2.0], 100) };
    assert!(c.plan().unwrap_err().to_string().contains("intervals = 0.00001"));
    assert!(config(&[0.1], 100).plan().unwrap_err().to_string().contains("densities = 0.1"));
    assert!(config(&[2.0], 0).plan().is_err());
    assert!(StudyConfig { takeoff: Takeoff::Window(f64::NAN), ..config(&[2.0], 10) }.plan().is_err());
}

#[test]
fn sharded_and_merged_equals_unsharded() {
    let c = config(&[1.0, 7.0], 3000);
    let whole = run(&c, Shard::WHOLE, &|_| {}).unwrap();
    let plan = c.plan().unwrap();
    for n in [2, 3, 7] {
        let shards: Vec<Counts> = (0..n).map(|i| run(&c, Shard::new(i, n).unwrap(), &|_| {}).unwrap()).collect();
        assert_eq!(Counts::merge(&plan, &shards).unwrap(), whole, "{n} shards");
        // In any order.
        let reversed: Vec<Counts> = shards.iter().rev().cloned().collect();
        assert_eq!(Counts::merge(&plan, &reversed).unwrap(), whole);
        assert!(Counts::merge(&plan, &shards[1..]).is_err(), "a missing shard must be refused");
    }
    assert_eq!(whole.densities[0].flights, 3000);
    assert_eq!(whole.densities[1].batches, (0, 3000u64.div_ceil(70)));
}

#[test]
fn same_seed_same_result_with_one_and_two_threads() {
    let c = StudyConfig { takeoff: Takeoff::Window(100.0), ..config(&[5.0, 20.0], 4000) };
    let on = |threads: usize| {
        rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap().install(|| run(&c, Shard::WHOLE, &|_| {}))
    };
    let one = on(1).unwrap();
    assert_eq!(one, on(2).unwrap());
    assert_ne!(one, run(&StudyConfig { seed: 2, ..c.clone() }, Shard::WHOLE, &|_| {}).unwrap());
}

#[test]
fn counts_scale_with_n_minus_one() {
    // Events per flight hour ∝ (N − 1)/S: each aircraft meets N − 1 others in
    // the same square. Remote ID at 1 s has ~10⁴ events here (±1 %).
    let c = config(&[5.0, 20.0], 20_000);
    let counts = run(&c, Shard::WHOLE, &|_| {}).unwrap();
    let rate = |d: usize, p: usize| {
        let x = &counts.densities[d];
        x.events[0][p] as f64 / (x.flight_ns as f64 / 3.6e12)
    };
    let expected = (200.0 - 1.0) / (50.0 - 1.0);
    for p in [1, 3] {
        let ratio = rate(1, p) / rate(0, p);
        assert!((ratio / expected - 1.0).abs() < 0.05, "{:?}: {ratio} vs {expected}", PROFILES[p]);
    }
}

/// NOTES §4: for straight tracks with isotropic headings in a uniform
/// density, a pair with relative speed `w` over time `T` conflicts with
/// probability `(2·r·w·T + π·r²)/S` (the area of the disc swept along the
/// relative track). Counted for the aircraft of the central part of a large
/// square, whose neighbourhood lies inside it, the study's evaluation
/// reproduces the sum of these probabilities.
#[test]
fn analytic_rate_for_straight_tracks() {
    // A 3 km square, 5 s flights: the central 1.7 km square's neighbourhood
    // (relative motion ≤ 600 m) lies inside it.
    let side = 3000.0;
    let duration = 5.0;
    let n = 3000;
    let mut rng = super::model::batch_rng(5, n, 0, super::model::Stream::Flights);
    let sigma = 1.9;
    let flights: Vec<Flight> = (0..n)
        .map(|_| {
            let mut f = super::model::flight(&mut rng, &FleetModel::default());
            let start = [uniform(&mut rng) * side, uniform(&mut rng) * side];
            let heading = uniform(&mut rng) * core::f64::consts::TAU;
            let v = [f.speed_mps * libm::cos(heading), f.speed_mps * libm::sin(heading)];
            f.start = start;
            f.velocity = v;
            f.end = [start[0] + v[0] * duration, start[1] + v[1] * duration];
            f.duration_s = duration;
            f
        })
        .collect();
    let states: Vec<_> = flights.iter().map(|f| exact(f, ErrorModel::Realised, sigma)).collect();
    let intervals = [1.0, 0.1];
    let mut fleet = Fleet::default();
    fleet.build(&flights, &states, &intervals, &Parameters::default()).unwrap();
    let central = |f: &Flight| f.start.iter().all(|&x| (650.0..2350.0).contains(&x));
    // (interval index, profile index): MAC, Candidate 2 at 0.1 s and 1 s, Remote ID at 1 s.
    let criteria = [(0, 0), (1, 4), (0, 4), (0, 1)];
    let mut observed = [0.0f64; 4];
    fleet.for_each_event(|i, j, v| {
        let weight = f64::from(u8::from(central(&flights[i])) + u8::from(central(&flights[j])));
        for (o, &(k, p)) in observed.iter_mut().zip(&criteria) {
            if v & verdict_bit(k, p) != 0 {
                *o += weight;
            }
        }
    });
    // The radii by their definition (NOTES §1) from the true inputs.
    let eps = |f: &Flight| f.error_draw_m.abs();
    let mut expected = [0.0f64; 4];
    for fi in flights.iter().filter(|f| central(f)) {
        for fj in &flights {
            if core::ptr::eq(fi, fj) {
                continue;
            }
            let w = libm::hypot(fi.velocity[0] - fj.velocity[0], fi.velocity[1] - fj.velocity[1]);
            let mac = (fi.airframe_m + fj.airframe_m) / 2.0;
            let speeds = fi.speed_mps + fj.speed_mps;
            let radii = [mac, mac + eps(fi) + eps(fj) + speeds * 0.1, mac + eps(fi) + eps(fj) + speeds, 87.5 + speeds];
            for (e, r) in expected.iter_mut().zip(radii) {
                *e += (2.0 * r * w * duration + core::f64::consts::PI * r * r) / (side * side);
            }
        }
    }
    // Expected counts ~400, ~1200, ~6000, ~30000: tolerances ≈ 3 standard errors.
    for ((o, e), tolerance) in observed.iter().zip(&expected).zip([0.15, 0.09, 0.04, 0.03]) {
        assert!((o / e - 1.0).abs() < tolerance, "observed {o} expected {e} ({observed:?} vs {expected:?})");
    }
}

/// The counts of small seeded runs, pinned as the code of main 9a754f5
/// computed them (before the speed work of issue 11's follow-up): any
/// change to the pipeline's speed must leave every count bit for bit.
#[test]
fn counts_are_pinned() {
    let runs = [
        config(&[1.0, 20.0, 100.0], 3000),
        StudyConfig { takeoff: Takeoff::Window(600.0), seed: 7, ..config(&[20.0], 4000) },
        StudyConfig { error: ErrorModel::Broadcast, intervals_s: vec![5.0, 0.5, 0.001], ..config(&[50.0], 2000) },
        StudyConfig { quantise: false, ..config(&[100.0], 2000) },
    ];
    let pinned: [&[&[[u64; 6]; 3]]; 4] = [
        &[
            &[[21, 719, 262, 245, 224, 92], [21, 525, 87, 70, 50, 41], [21, 506, 74, 62, 43, 38]],
            &[
                [468, 15875, 5974, 5573, 5071, 2205],
                [468, 11634, 2068, 1704, 1236, 875],
                [468, 11263, 1703, 1335, 899, 813],
            ],
            &[
                [2421, 84412, 31953, 29862, 27331, 11859],
                [2421, 61603, 11176, 9169, 6706, 4721],
                [2421, 59615, 9395, 7360, 4838, 4404],
            ],
        ],
        &[&[[150, 5871, 2108, 1952, 1766, 790], [150, 4403, 761, 610, 429, 309], [150, 4269, 640, 501, 314, 275]]],
        &[&[
            [798, 62107, 46693, 44564, 43611, 16706],
            [798, 22820, 9509, 7648, 6845, 4034],
            [798, 18858, 5769, 3945, 3140, 3134],
        ]],
        &[&[
            [1641, 56455, 21313, 19877, 18207, 7905],
            [1641, 41320, 7542, 6152, 4498, 3162],
            [1641, 39986, 6344, 4957, 3238, 2944],
        ]],
    ];
    for (c, want) in runs.iter().zip(pinned) {
        let counts = run(c, Shard::WHOLE, &|_| {}).unwrap();
        let got: Vec<&[[u64; 6]]> = counts.densities.iter().map(|d| &d.events[..]).collect();
        let want: Vec<&[[u64; 6]]> = want.iter().map(|w| &w[..]).collect();
        assert_eq!(got, want, "{c:?}");
    }
}
