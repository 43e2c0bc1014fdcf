//! False alarms on honest traffic (`spec/trust.md` §7), a small run: the
//! study's flights rendered as honest broadcasts on every transport
//! (`tests/common/honest_traffic.rs`). The large run is
//! `cargo run --release --example false_alarms --features study,trust -- HOURS`.

#[path = "common/honest_traffic.rs"]
mod honest_traffic;

use ridx::trust::Trust;

#[test]
fn honest_traffic_at_scale_raises_no_alarm() {
    let trust = Trust::new();
    let mut measured = honest_traffic::Measured::default();
    for batch in 0..2 {
        honest_traffic::run_batch(7, batch, 12, 600.0, &trust, &mut measured);
    }
    println!("{measured:#?}");
    assert!(measured.aircraft_hours > 0.5, "{measured:?}");
    assert_eq!(measured.not_plausible, 0, "{:?}", measured.reasons);
    assert_eq!(measured.scene_alarms, 0, "{:?}", measured.reasons);
}
