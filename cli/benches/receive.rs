//! The receiver path on an in-memory capture: strip the link-layer header,
//! parse the transport frame, decode the message or pack, file it in the
//! tracker. File I/O is left out: the frames are built once, up front.
//!
//! `cargo bench --bench receive`

use criterion::{Criterion, Throughput, black_box, criterion_group, criterion_main};
use ridx::tracker::Tracker;
use ridx::transport::ble::{self, ExtendedHeaderFields};
use ridx::transport::sniffer::{self, LinkType};
use ridx::transport::{BlePhy, radiotap, wifi};
use ridx::{Message, MessagePack};

/// nRF Sniffer v3 header (see tests/captures.rs).
fn nordic(ll: &[u8], phy_code: u8) -> Vec<u8> {
    let mut out = vec![0x03];
    out.extend_from_slice(&u16::try_from(10 + ll.len()).unwrap().to_le_bytes());
    out.extend_from_slice(&[3, 0, 0, 0x02, 10, 0x01 | (phy_code << 4), 37, 60, 0, 0, 0, 0, 0, 0]);
    out.extend_from_slice(ll);
    out
}

/// A mixed capture: `aircraft` UAs (each its own UAS ID), each sending BLE
/// legacy (one message per frame, rotating types), BLE 5 Coded packs, Wi-Fi
/// beacon and NAN packs (radiotap, one in four with FCS), every 100 ms.
fn frames(aircraft: u8, rounds: u16) -> Vec<(LinkType, f64, Vec<u8>)> {
    let examples: Vec<[u8; 25]> =
        ridx_cli::examples().into_iter().filter(|(_, b)| b.len() == 25).map(|(_, b)| b.try_into().unwrap()).collect();
    let mut out = Vec::new();
    let mut buffer = [0u8; 600];
    let mut wrapped = [0u8; 700];
    let per_aircraft: Vec<(Vec<[u8; 25]>, Vec<u8>)> = (0..aircraft)
        .map(|a| {
            let mut examples = examples.clone();
            examples[0][2 + 15] = b'A' + a; // the last character of the serial number
            let decoded: Vec<Message> = examples.iter().map(|b| Message::decode(b).unwrap()).collect();
            let pack = MessagePack::new_lenient(&[decoded[0], decoded[1], decoded[4], decoded[5]]).unwrap();
            (examples, pack.encode().as_bytes().to_vec())
        })
        .collect();
    for round in 0..rounds {
        for a in 0..aircraft {
            let (examples, pack) = &per_aircraft[usize::from(a)];
            let time = f64::from(round) * 0.1 + f64::from(a) * 0.001;
            let counter = round as u8;
            let ble_address = [0xC0, 0, 0, 0, 1, a];
            let mac = [0x02, 0, 0, 0, 2, a];
            let message = &examples[usize::from(round) % examples.len()];
            let n = ble::build_legacy(ble_address, counter, message, &mut buffer).unwrap();
            out.push((LinkType::NordicBle, time, nordic(&buffer[..n], 0)));
            let n = ble::build_extended(
                BlePhy::Coded,
                ble_address,
                7,
                &ExtendedHeaderFields::default(),
                counter,
                pack,
                &mut buffer,
            )
            .unwrap();
            out.push((LinkType::NordicBle, time + 0.0002, nordic(&buffer[..n], 2)));
            let n = wifi::build_beacon(mac, b"RID", counter, pack, 0, &mut buffer).unwrap();
            let m = radiotap::build(&buffer[..n], round % 4 == 0, &mut wrapped).unwrap();
            out.push((LinkType::Ieee80211Radiotap, time + 0.0004, wrapped[..m].to_vec()));
            let n = wifi::build_nan_sdf(mac, wifi::DEFAULT_CLUSTER_ID, counter, pack, &mut buffer).unwrap();
            let m = radiotap::build(&buffer[..n], round % 4 == 1, &mut wrapped).unwrap();
            out.push((LinkType::Ieee80211Radiotap, time + 0.0006, wrapped[..m].to_vec()));
        }
    }
    out
}

fn receive(c: &mut Criterion) {
    let capture = frames(8, 250);
    let mut group = c.benchmark_group("receive");
    group.throughput(Throughput::Elements(capture.len() as u64));
    group.bench_function("parse_decode_track", |b| {
        let mut tracker = Tracker::new();
        // Warm: every transmitter known, as in a receiver that has run a while.
        for (link_type, time, data) in &capture {
            if let Ok(Some(frame)) = sniffer::parse_remote_id(*link_type, data) {
                tracker.receive_frame(*time, &frame);
            }
        }
        assert_eq!(tracker.len(), 8, "one aircraft per UAS ID");
        b.iter(|| {
            let mut tracked = 0u32;
            for (link_type, time, data) in &capture {
                if let Ok(Some(frame)) = sniffer::parse_remote_id(*link_type, data) {
                    let outcome = tracker.receive_frame(*time, &frame);
                    tracked += u32::from(matches!(outcome, ridx::tracker::FrameOutcome::Tracked { .. }));
                }
            }
            black_box(tracked)
        })
    });
    group.bench_function("track_only", |b| {
        // The frames parsed once, up front: only decode + track is timed.
        let parsed: Vec<_> = capture
            .iter()
            .filter_map(|(link_type, time, data)| Some((*time, sniffer::parse_remote_id(*link_type, data).ok()??)))
            .collect();
        let mut tracker = Tracker::new();
        for (time, frame) in &parsed {
            tracker.receive_frame(*time, frame);
        }
        b.iter(|| {
            let mut tracked = 0u32;
            for (time, frame) in &parsed {
                let outcome = tracker.receive_frame(*time, black_box(frame));
                tracked += u32::from(matches!(outcome, ridx::tracker::FrameOutcome::Tracked { .. }));
            }
            black_box(tracked)
        })
    });
    group.bench_function("parse_only", |b| {
        b.iter(|| {
            let mut found = 0u32;
            for (link_type, _, data) in &capture {
                found += u32::from(matches!(sniffer::parse_remote_id(*link_type, black_box(data)), Ok(Some(_))));
            }
            black_box(found)
        })
    });
    group.finish();
}

criterion_group!(benches, receive);
criterion_main!(benches);
