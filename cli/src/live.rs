//! The live outputs of `ridx capture --aircraft --follow`, `--interface`
//! and `ridx fuse`: the events of [`ridx::trust::Live`] as JSON lines,
//! or, on a terminal, a table of the aircraft redrawn as they change.

use std::collections::VecDeque;
use std::io::{self, Write};
use std::time::{Duration, Instant};

use ridx::evaluation::{Policy, Profile};
use ridx::trust::live::{ConflictConfig, Live, LiveConfig, LiveEvent};

/// `--profile NAME` for `--conflicts`.
pub fn profile_from_name(name: &str) -> Result<Profile, String> {
    Profile::from_name(name).ok_or_else(|| {
        let names: Vec<&str> = Profile::REPORT_ORDER.iter().map(|p| p.as_str()).collect();
        format!("--profile {name:?}: expected one of {}", names.join(", "))
    })
}

/// The receiver's settings: conflicts under `profile` and `policy` when `conflicts`.
pub fn live_config(conflicts: bool, profile: Profile, policy: Policy) -> LiveConfig {
    LiveConfig { conflicts: conflicts.then(|| ConflictConfig::new(profile, policy)), ..LiveConfig::default() }
}

/// Least wall time between two redraws of the terminal table.
const REDRAW: Duration = Duration::from_millis(250);

/// Alerts the terminal table keeps below the aircraft.
const RECENT_ALERTS: usize = 8;

/// Where events go: JSON lines (flushed per batch unless `flush` is off),
/// or a terminal table.
#[derive(Debug)]
pub struct EventOutput {
    table: bool,
    flush: bool,
    drawn: Option<Instant>,
    recent: VecDeque<String>,
}

impl EventOutput {
    /// JSON lines (`table` false) or the terminal table; `flush` after each batch of lines.
    pub fn new(table: bool, flush: bool) -> Self {
        EventOutput { table, flush, drawn: None, recent: VecDeque::new() }
    }

    /// Writes a batch of events (one frame's).
    pub fn write(&mut self, out: &mut impl Write, live: &Live, events: &[LiveEvent]) -> io::Result<()> {
        if self.table {
            for event in events {
                if let LiveEvent::Conflict(a) | LiveEvent::Cleared(a) = event {
                    let kind = if matches!(event, LiveEvent::Conflict(_)) { "CONFLICT" } else { "cleared " };
                    self.recent.push_back(format!(
                        "{kind} t={:.1} #{} #{}: {:.1} m, radius {:.1} m ({}, {}){}",
                        a.time,
                        a.aircraft[0],
                        a.aircraft[1],
                        a.distance_m,
                        a.radius_m,
                        a.profile,
                        a.policy,
                        a.time_to_closest_approach_s.map(|t| format!(", closest in {t:.1} s")).unwrap_or_default()
                    ));
                    if self.recent.len() > RECENT_ALERTS {
                        self.recent.pop_front();
                    }
                }
            }
            if !events.is_empty() && self.drawn.is_none_or(|d| d.elapsed() >= REDRAW) {
                self.draw(out, live)?;
            }
            return Ok(());
        }
        if events.is_empty() {
            return Ok(());
        }
        for event in events {
            serde_json::to_writer(&mut *out, event).map_err(io::Error::other)?;
            out.write_all(b"\n")?;
        }
        if self.flush { out.flush() } else { Ok(()) }
    }

    /// The last table (at the end of the input).
    pub fn finish(&mut self, out: &mut impl Write, live: &Live) -> io::Result<()> {
        if self.table {
            self.draw(out, live)?;
        }
        out.flush()
    }

    fn draw(&mut self, out: &mut impl Write, live: &Live) -> io::Result<()> {
        self.drawn = Some(Instant::now());
        let mut text = String::from("\x1b[H\x1b[2J");
        text += &format!(
            "{:<4} {:<22} {:<13} {:>11} {:>12} {:>7} {:>7}\n",
            "#", "UAS ID", "verdict", "latitude", "longitude", "m/s", "age s"
        );
        for a in live.tracker().aircraft() {
            let id = a.basic_ids().next().map(|(b, _)| String::from_utf8_lossy(b.uas_id_text()).into_owned());
            let verdict = live.verdict(a.id()).map_or("-", |v| v.as_str());
            let (lat, lon, speed) = a.location().map_or((f64::NAN, f64::NAN, f64::NAN), |(l, _)| {
                (
                    l.latitude().degrees(),
                    l.longitude().degrees(),
                    l.speed_horizontal().metres_per_second().map_or(f64::NAN, f64::from),
                )
            });
            text += &format!(
                "{:<4} {:<22} {:<13} {:>11.6} {:>12.6} {:>7.1} {:>7.1}\n",
                a.id().0,
                id.unwrap_or_else(|| "-".into()),
                verdict,
                lat,
                lon,
                speed,
                live.now() - a.seen().1
            );
        }
        let conflicts: Vec<_> = live.conflicts().collect();
        if !conflicts.is_empty() {
            text += &format!("\n{} pair(s) in conflict\n", conflicts.len());
        }
        if !self.recent.is_empty() {
            text += "\n";
            for line in &self.recent {
                text += line;
                text += "\n";
            }
        }
        out.write_all(text.as_bytes())?;
        out.flush()
    }
}
