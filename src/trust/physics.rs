//! Track physics: do the positions a transmitter reports move the way its
//! reported speed, direction and vertical rate say? (`spec/trust.md`, "Track physics".)
//!
//! Positions are projected to local metres about the first fix
//! ([`LocalFrame`]). The time between two fixes is the difference of their
//! Location timestamps (0.1 s after the hour) when both are known and agree
//! with the receive times within [`TIMESTAMP_AGREEMENT_S`], else the
//! receive-time difference; a fix repeated with the same timestamp and
//! position (a transmitter resending its latest fix) is not a step.
//!
//! Each fix's 1-σ horizontal error is its accuracy class bound taken as a
//! 1-σ figure (common transmitters fill the class from a 1-σ estimate such
//! as u-blox `hAcc`; for one that encodes the standard's 95 % bound this is
//! 2.45× looser, so the stated false-alarm rate is an upper bound); unknown
//! class: [`UNKNOWN_SIGMA_M`].

use alloc::vec::Vec;

use crate::evaluation::projection::LocalFrame;
use crate::tracker::Fix;

/// The horizontal innovation test's threshold on `d / σ_c` for a two-dimensional
/// normal error: `P(d > 4.292 σ) = exp(−4.292² / 2) = 1.0e-4` per step.
pub const INNOVATION_THRESHOLD: f64 = 4.292;
/// The vertical test's threshold for a one-dimensional normal: `P(|z| > 3.891) = 1.0e-4`.
pub const VERTICAL_THRESHOLD: f64 = 3.891;
/// Largest horizontal acceleration an honest UA is allowed (m/s², 2 g).
pub const MAX_ACCELERATION_MPS2: f64 = 19.6;
/// Largest vertical acceleration allowed (m/s², 1 g).
pub const MAX_VERTICAL_ACCELERATION_MPS2: f64 = 9.8;
/// A step whose implied speed exceeds this (m/s) and fails the innovation test is a teleport.
pub const TELEPORT_SPEED_MPS: f64 = 150.0;
/// σ used for a fix whose accuracy class is unknown (m): the 40 m bound.
pub const UNKNOWN_SIGMA_M: f64 = 40.0;
/// Speed error used when the speed accuracy class is unknown (m/s).
pub const UNKNOWN_SPEED_ERROR_MPS: f64 = 3.0;
/// Timestamps are used for Δt only when they agree with the receive times this well (s).
pub const TIMESTAMP_AGREEMENT_S: f64 = 3.0;
/// Timing error allowed per step (s): two timestamp quantisations of 0.05 s.
pub const TIMING_ERROR_S: f64 = 0.1;
/// Steps longer than this (s) are not tested (a track resumed after a gap).
pub const MAX_STEP_S: f64 = 30.0;

/// One fix, in local metres, with what the tests need.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Point {
    pub address: [u8; 6],
    pub time: f64,
    pub timestamp: Option<f64>,
    pub position: [f64; 2],
    pub sigma_m: f64,
    pub velocity: Option<[f64; 2]>,
    pub speed_error_mps: f64,
    pub altitude_m: Option<f64>,
    pub sigma_v_m: Option<f64>,
    pub vertical_speed_mps: Option<f64>,
}

/// Projects fixes about the first one; fixes whose position cannot be projected are left out.
pub(crate) fn points(fixes: &[Fix]) -> Vec<Point> {
    let Some(first) = fixes.first() else { return Vec::new() };
    let Some(frame) = LocalFrame::new(first.location.latitude().degrees(), first.location.longitude().degrees()) else {
        return Vec::new();
    };
    fixes
        .iter()
        .filter_map(|fix| {
            let l = &fix.location;
            let position = frame.to_local(l.latitude().degrees(), l.longitude().degrees())?;
            let sigma_m = l.horiz_accuracy().bound_metres().map_or(UNKNOWN_SIGMA_M, f64::from);
            let speed = l.speed_horizontal().metres_per_second().map(f64::from);
            let direction = l.direction().degrees().filter(|d| *d <= 360.0).map(f64::from);
            let velocity = match (speed, direction) {
                (Some(s), Some(d)) => {
                    let (sin, cos) = libm::sincos(d.to_radians());
                    Some([s * sin, s * cos])
                }
                _ => None,
            };
            let speed_error_mps =
                l.speed_accuracy().bound_metres_per_second().map_or(UNKNOWN_SPEED_ERROR_MPS, f64::from)
                    // Speed is sent in 0.25 m/s steps (0.75 m/s above 63.75 m/s), direction in 1°.
                    + 0.375
                    + speed.unwrap_or(0.0) * 0.5f64.to_radians();
            let altitude_m = l.altitude_geo().metres().or(l.altitude_baro().metres()).map(f64::from);
            let sigma_v_m = l.vert_accuracy().bound_metres().map(f64::from);
            Some(Point {
                address: fix.address,
                time: fix.time,
                timestamp: l.timestamp().seconds().filter(|s| *s <= 3600.0).map(f64::from),
                position,
                sigma_m,
                velocity,
                speed_error_mps,
                altitude_m,
                sigma_v_m,
                vertical_speed_mps: l.speed_vertical().metres_per_second().map(f64::from),
            })
        })
        .collect()
}

/// The time from `a` to `b` (s), module docs; `None` for a repeated fix.
pub(crate) fn elapsed(a: &Point, b: &Point) -> Option<f64> {
    let received = b.time - a.time;
    let dt = match (a.timestamp, b.timestamp) {
        (Some(ta), Some(tb)) => {
            let stamped = after_hour(tb - ta);
            if stamped == 0.0 && a.position == b.position {
                return None;
            }
            if (stamped - received).abs() <= TIMESTAMP_AGREEMENT_S { stamped } else { received }
        }
        _ => received,
    };
    (dt > 0.0 && dt <= MAX_STEP_S).then_some(dt)
}

/// `x` modulo one hour, in `[0, 3600)` s (`rem_euclid`, which `core` lacks).
pub(crate) fn after_hour(x: f64) -> f64 {
    let r = libm::fmod(x, 3600.0);
    if r < 0.0 { r + 3600.0 } else { r }
}

fn norm(v: [f64; 2]) -> f64 {
    libm::sqrt(v[0] * v[0] + v[1] * v[1])
}

/// One horizontal step's test.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Step {
    /// Receive time of the later fix.
    pub time: f64,
    /// Innovation: distance between the reported and the predicted position (m).
    pub innovation_m: f64,
    /// What the innovation may be (m).
    pub limit_m: f64,
    /// Displacement / elapsed time (m/s).
    pub implied_speed_mps: f64,
}

impl Step {
    pub fn fails(&self) -> bool {
        self.innovation_m > self.limit_m
    }

    pub fn is_teleport(&self) -> bool {
        self.fails() && self.implied_speed_mps > TELEPORT_SPEED_MPS
    }
}

/// The allowed innovation (m) over `dt` seconds for errors `sigma_a`, `sigma_b`.
fn allowance(a: &Point, b: &Point, dt: f64, prediction: bool) -> f64 {
    let sigma_c = libm::sqrt(a.sigma_m * a.sigma_m + b.sigma_m * b.sigma_m);
    let mut limit = INNOVATION_THRESHOLD * sigma_c;
    if prediction {
        // Trapezoid prediction: a bounded acceleration errs at most A·Δt²/4;
        // the reported speeds err by their accuracy; Δt by its quantisation.
        let speed = a.velocity.map_or(0.0, norm).max(b.velocity.map_or(0.0, norm));
        limit += MAX_ACCELERATION_MPS2 * dt * dt / 4.0
            + (a.speed_error_mps + b.speed_error_mps) / 2.0 * dt
            + speed * TIMING_ERROR_S;
    }
    limit
}

/// The innovation test of each step between consecutive points (module docs).
/// A step without both velocities is tested against a bound on speed only
/// (a teleport test: `TELEPORT_SPEED_MPS`).
pub(crate) fn steps(points: &[Point]) -> Vec<Step> {
    let mut out = Vec::new();
    for pair in points.windows(2) {
        let [a, b] = pair else { continue };
        let Some(dt) = elapsed(a, b) else { continue };
        let displacement = [b.position[0] - a.position[0], b.position[1] - a.position[1]];
        let distance = norm(displacement);
        let (innovation_m, limit_m) = match (a.velocity, b.velocity) {
            (Some(va), Some(vb)) => {
                let predicted = [(va[0] + vb[0]) / 2.0 * dt, (va[1] + vb[1]) / 2.0 * dt];
                let innovation = norm([displacement[0] - predicted[0], displacement[1] - predicted[1]]);
                (innovation, allowance(a, b, dt, true))
            }
            // No velocity: only a step beyond the teleport speed is tested.
            _ => (distance, allowance(a, b, dt, false) + TELEPORT_SPEED_MPS * dt),
        };
        out.push(Step { time: b.time, innovation_m, limit_m, implied_speed_mps: distance / dt });
    }
    out
}

/// The track over the whole window: reported velocities integrated (trapezoids)
/// against the displacement from the first to the last point; `(discrepancy, limit)` (m).
pub(crate) fn track(points: &[Point]) -> Option<(f64, f64)> {
    let (first, last) = (points.first()?, points.last()?);
    let mut predicted = [0.0, 0.0];
    let mut limit = 0.0;
    let mut steps = 0;
    for pair in points.windows(2) {
        let [a, b] = pair else { continue };
        let (Some(va), Some(vb)) = (a.velocity, b.velocity) else { return None };
        let Some(dt) = elapsed(a, b) else { continue };
        predicted[0] += (va[0] + vb[0]) / 2.0 * dt;
        predicted[1] += (va[1] + vb[1]) / 2.0 * dt;
        let speed = norm(va).max(norm(vb));
        limit += MAX_ACCELERATION_MPS2 * dt * dt / 4.0
            + (a.speed_error_mps + b.speed_error_mps) / 2.0 * dt
            + speed * TIMING_ERROR_S;
        steps += 1;
    }
    if steps < 3 {
        return None;
    }
    limit += allowance(first, last, 0.0, false);
    let displacement = [last.position[0] - first.position[0], last.position[1] - first.position[1]];
    Some((norm([displacement[0] - predicted[0], displacement[1] - predicted[1]]), limit))
}

/// Altitude steps against the reported vertical speeds, over the window:
/// `(discrepancy, limit)` (m). Needs known altitudes, vertical speeds and
/// vertical accuracy classes.
pub(crate) fn vertical(points: &[Point]) -> Option<(f64, f64)> {
    let (first, last) = (points.first()?, points.last()?);
    let mut predicted = 0.0;
    let mut limit = 0.0;
    let mut steps = 0;
    for pair in points.windows(2) {
        let [a, b] = pair else { continue };
        let (Some(va), Some(vb)) = (a.vertical_speed_mps, b.vertical_speed_mps) else { return None };
        let Some(dt) = elapsed(a, b) else { continue };
        predicted += (va + vb) / 2.0 * dt;
        // 0.5 m/s steps: ±0.25 m/s each.
        limit += MAX_VERTICAL_ACCELERATION_MPS2 * dt * dt / 4.0 + 0.25 * dt + va.abs().max(vb.abs()) * TIMING_ERROR_S;
        steps += 1;
    }
    if steps < 3 {
        return None;
    }
    let (Some(sa), Some(sb), Some(ha), Some(hb)) = (first.sigma_v_m, last.sigma_v_m, first.altitude_m, last.altitude_m)
    else {
        return None;
    };
    // Altitudes are sent in 0.5 m steps.
    limit += VERTICAL_THRESHOLD * libm::sqrt(sa * sa + sb * sb) + 0.5;
    Some(((hb - ha - predicted).abs(), limit))
}

/// Pairs of fixes from different transmitters at most `window_s` apart whose
/// distance exceeds what the noise and `max_speed_mps` allow: `(time, distance, limit)`.
pub(crate) fn conflicts(a: &[Point], b: &[Point], window_s: f64, max_speed_mps: f64) -> Vec<(f64, f64, f64)> {
    let mut out = Vec::new();
    for p in a {
        let nearest = b.iter().min_by(|x, y| (x.time - p.time).abs().total_cmp(&(y.time - p.time).abs()));
        let Some(q) = nearest else { continue };
        let dt = (q.time - p.time).abs();
        if dt > window_s {
            continue;
        }
        let distance = norm([q.position[0] - p.position[0], q.position[1] - p.position[1]]);
        let limit = allowance(p, q, 0.0, false) + max_speed_mps * dt;
        if distance > limit {
            out.push((p.time.max(q.time), distance, limit));
        }
    }
    out
}
