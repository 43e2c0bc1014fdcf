//! A receiver: a capture file → the tracker → the uNMAC separation radius of
//! every pair of aircraft, under each profile.
//!
//! ```text
//! cargo run --example receiver --features capture,unmac -- capture.pcap
//! cargo run --example receiver --features capture,unmac   # a capture built in memory
//! ```
//!
//! Without an argument it builds a small capture in memory with the crate's
//! own frame builders (two aircraft sending a Basic ID, a Location and the
//! uNMAC extension, as BLE legacy and BLE 5 extended advertisements), so it
//! runs on a fresh clone.

#[path = "support/capture_file.rs"]
mod capture_file;
#[path = "support/sample.rs"]
mod sample;

use ridx::capture::CaptureReader;
use ridx::evaluation::messages::assemble;
use ridx::evaluation::projection::LocalFrame;
use ridx::evaluation::{Parameters, Profile, distance_m, pair_radius};
use ridx::tracker::Tracker;
use ridx::transport::ble::{self, ExtendedHeaderFields};
use ridx::transport::sniffer::LinkType;
use ridx::{Message, MessageType};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let tracker = match std::env::args_os().nth(1) {
        // Streamed from the file, one record at a time.
        Some(path) => track(CaptureReader::open(&path).map_err(|e| format!("{}: {e}", path.to_string_lossy()))?)?,
        None => {
            println!("(no capture given: a capture of two sample aircraft, built in memory)");
            track(CaptureReader::from_reader(&sample_capture()?[..])?)?
        }
    };

    // Each aircraft's latest messages, assembled into the evaluator's state.
    let aircraft: Vec<_> = tracker.aircraft().collect();
    let Some((reference, _)) = aircraft.iter().find_map(|a| a.location()) else {
        println!("no Location message: no radius to compute");
        return Ok(());
    };
    let local = LocalFrame::new(reference.latitude().degrees(), reference.longitude().degrees())
        .ok_or("the first Location is not a valid position")?;
    let mut states = Vec::new();
    for a in &aircraft {
        let mut messages: Vec<Message> = a.basic_ids().map(|(id, _)| Message::BasicId(*id)).collect();
        messages.extend(a.location().map(|(l, _)| Message::Location(*l)));
        messages.extend(a.latest_extension().map(|r| r.message));
        let name = a.basic_ids().next().map(|(id, _)| String::from_utf8_lossy(id.uas_id_text()).into_owned());
        let name = name.unwrap_or_else(|| format!("{:02x?}", a.transmitters()[0].address()));
        match assemble(&messages, &local, a.observed_interval(MessageType::Location)) {
            Some(assembled) => {
                println!("  {name}: extension {}", assembled.extension.as_str());
                states.push((name, assembled.state));
            }
            None => println!("  {name}: no usable Location"),
        }
    }

    // The radius of each pair, per profile.
    let params = Parameters::default();
    for (i, (name_a, a)) in states.iter().enumerate() {
        for (name_b, b) in &states[i + 1..] {
            let distance = distance_m(a, b);
            println!("\n{name_a} – {name_b}: {distance:.1} m apart");
            println!(
                "  {:<20} {:>9} {:>9} {:>9} {:>9}  violated",
                "profile", "radius", "airframe", "position", "mobility"
            );
            for profile in Profile::ALL {
                let r = pair_radius(profile, a, b, &params);
                println!(
                    "  {:<20} {:>7.2} m {:>7.2} m {:>7.2} m {:>7.2} m  {}",
                    profile.as_str(),
                    r.radius_m,
                    r.airframe_m,
                    r.localization_m,
                    r.mobility_m,
                    r.is_violated_by(distance)
                );
            }
        }
    }
    Ok(())
}

/// Every frame a sniffer captured, through the tracker.
fn track<R: std::io::Read>(reader: CaptureReader<R>) -> Result<Tracker, Box<dyn std::error::Error>> {
    let mut tracker = Tracker::new();
    let (mut frames, mut remote_id) = (0, 0);
    for frame in reader {
        let frame = match frame {
            Ok(frame) => frame,
            Err(e) if e.is_fatal() => return Err(e.into()),
            Err(_) => continue, // a refused record: the reader goes on
        };
        frames += 1;
        if let Some(rid) = frame.remote_id() {
            remote_id += 1;
            tracker.receive_frame(frame.time.unwrap_or(0.0), &rid);
        }
    }
    println!("{frames} frames, {remote_id} Remote ID, {} aircraft", tracker.len());
    Ok(tracker)
}

/// Two aircraft 60 m apart for two seconds: each sends its Basic ID,
/// Location and extension every half second, as three BLE legacy
/// advertisements (LE 1M) and one BLE 5 extended advertisement of the pack
/// (LE Coded), captured as LINKTYPE_BLUETOOTH_LE_LL_WITH_PHDR.
fn sample_capture() -> Result<Vec<u8>, Box<dyn std::error::Error>> {
    let mut records = Vec::new();
    let mut air = [0u8; 300];
    for step in 0..4u8 {
        let t = 0.5 * f64::from(step);
        let after_hour = 612.0 + 0.5 * f32::from(step);
        let fleet = [
            (
                [0xC0, 0, 0, 0, 0, 1],
                sample::Aircraft::new(b"1581F5FKD229400B", 52.0116, 4.3571, 90.0, 12.0, after_hour)?,
            ),
            ([0xC0, 0, 0, 0, 0, 2], sample::Aircraft::new(b"1596F3A7C2D84E0B", 52.0116, 4.3580, 0.0, 9.5, after_hour)?),
        ];
        for (address, aircraft) in &fleet {
            for (i, message) in aircraft.messages().iter().enumerate() {
                let n = ble::build_legacy(*address, step, &message.encode(), &mut air)?;
                records.push((1_700_000_000.0 + t + 0.01 * i as f64, capture_file::le_ll_with_phdr(0, &air[..n])));
            }
            let pack = aircraft.pack()?.encode();
            let fields = ExtendedHeaderFields::default();
            let n = ble::build_extended(
                ridx::transport::BlePhy::Coded,
                *address,
                1,
                &fields,
                step,
                pack.as_bytes(),
                &mut air,
            )?;
            records.push((1_700_000_000.0 + t + 0.04, capture_file::le_ll_with_phdr(2, &air[..n])));
        }
    }
    Ok(capture_file::pcap(LinkType::BluetoothLeLlWithPhdr.as_u32(), &records))
}
