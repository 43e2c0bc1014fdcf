//! Measures the false-alarm rate of the trust checks on honest traffic
//! (`spec/trust.md` §7): `cargo run --release --example false_alarms
//! --features study,trust -- [AIRCRAFT_HOURS]` (default 100, at most
//! 100 000). Batches of 24 flights of the study model, taking off over 10
//! minutes, rendered as honest broadcasts on every transport
//! (`tests/common/honest_traffic.rs`), judged every 10 s.

#[path = "../tests/common/honest_traffic.rs"]
mod honest_traffic;

fn main() {
    let hours: f64 = std::env::args().nth(1).and_then(|a| a.parse::<f64>().ok()).unwrap_or(100.0).clamp(1.0, 100_000.0);
    let trust = ridx::trust::Trust::new();
    let mut m = honest_traffic::Measured::default();
    let mut batch = 0;
    while m.aircraft_hours < hours {
        honest_traffic::run_batch(2027, batch, 24, 600.0, &trust, &mut m);
        batch += 1;
    }
    println!(
        "{} aircraft, {:.1} aircraft-hours, {} frames, {} judgements: {} not plausible ({} aircraft), {} of {} scene judgements alarmed",
        m.aircraft,
        m.aircraft_hours,
        m.frames,
        m.judgements,
        m.not_plausible,
        m.aircraft_flagged,
        m.scene_alarms,
        m.scenes
    );
    println!("non-plausible aircraft per aircraft-hour: {:.2e}", m.aircraft_flagged as f64 / m.aircraft_hours);
    println!("reasons: {:?}", m.reasons);
}
