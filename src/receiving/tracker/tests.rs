extern crate std;

use super::*;
use crate::AuthPage;
use crate::auth::Authentication;
use crate::extension::uas_id_check;
use crate::extension::{Candidate, Carriage, Extension, ExtensionBody};
use crate::{AuthType, IdType, Location, Since2019, UaType, UasId};

const BLE_A: [u8; 6] = [0xC0, 0, 0, 0, 0, 0xA1];
const WIFI_A: [u8; 6] = [0x02, 0, 0, 0, 0, 0xA2];

fn location(tenths: u16, lat: i32) -> Message {
    Location::default()
        .with_latitude(crate::Angle::from_raw(lat))
        .with_timestamp(crate::TenthsAfterHour::from_raw(tenths))
        .into()
}

fn basic_id(text: &[u8]) -> Message {
    BasicId::new(IdType::SERIAL_NUMBER, UaType::HELICOPTER_OR_MULTIROTOR, UasId::from_text(text).unwrap()).into()
}

fn frame<'a>(transport: Transport, address: [u8; 6], counter: u8, payload: &'a [u8]) -> RemoteIdFrame<'a> {
    RemoteIdFrame { transport, address, counter, payload, phy: None, crc_ok: None }
}

fn pack(messages: &[Message]) -> Vec<u8> {
    crate::MessagePack::new_lenient(messages).unwrap().encode().as_bytes().to_vec()
}

/// Sends Location every `interval` s on BLE legacy, counter +1 per
/// transmission, and delivers the ones `keep` lets through.
fn legacy_stream(tracker: &mut Tracker, n: u32, interval: f64, start_counter: u8, keep: impl Fn(u32) -> bool) {
    for i in 0..n {
        if keep(i) {
            let bytes = location((i % 36000) as u16, i as i32).encode();
            let counter = start_counter.wrapping_add(i as u8);
            tracker.receive_frame(f64::from(i) * interval, &frame(Transport::BleLegacy, BLE_A, counter, &bytes));
        }
    }
}

#[test]
fn interval_without_loss() {
    let mut tracker = Tracker::new();
    legacy_stream(&mut tracker, 40, 0.25, 0, |_| true);
    let aircraft = tracker.aircraft().next().unwrap();
    let interval = aircraft.observed_interval(MessageType::Location).unwrap();
    assert!((interval - 0.25).abs() < 1e-9, "{interval}");
    assert_eq!(aircraft.count(MessageType::Location), 40);
    assert_eq!(aircraft.observed_interval(MessageType::BasicId), None);
}

#[test]
fn interval_with_losses_and_counter_wraps() {
    // 60 % of the frames lost, in bursts, while the counter wraps twice:
    // the counter steps give the interval back.
    let mut tracker = Tracker::new();
    legacy_stream(&mut tracker, 600, 0.1, 250, |i| i % 5 == 0 || i % 7 == 3);
    let interval = tracker.aircraft().next().unwrap().observed_interval(MessageType::Location).unwrap();
    assert!((interval - 0.1).abs() < 1e-9, "{interval}");
}

#[test]
fn pack_stream_losses_are_folded() {
    // Wi-Fi: the pack counter counts packs of any content; a Location in
    // every other pack; 0.4 s between packs; about a third of the frames
    // lost, with jitter of ±5 %.
    let mut tracker = Tracker::new();
    let mut counter = 0u8;
    for i in 0..200u32 {
        let jitter = (f64::from(i * 7919 % 11) - 5.0) / 100.0 * 0.4;
        let time = f64::from(i) * 0.4 + jitter;
        let message = if i % 2 == 0 { location(i as u16, 1) } else { basic_id(b"SN-1") };
        let payload = pack(&[message]);
        counter = counter.wrapping_add(1);
        if i % 3 != 1 {
            tracker.receive_frame(time, &frame(Transport::WifiBeacon, WIFI_A, counter, &payload));
        }
    }
    let aircraft = tracker.aircraft().next().unwrap();
    let interval = aircraft.observed_interval(MessageType::Location).unwrap();
    assert!((interval - 0.8).abs() < 0.04, "{interval}");
    let interval = aircraft.observed_interval(MessageType::BasicId).unwrap();
    assert!((interval - 0.8).abs() < 0.04, "{interval}");
}

#[test]
fn duplicates_are_one_reception() {
    let mut tracker = Tracker::new();
    let bytes = location(10, 5).encode();
    let f = frame(Transport::BleLegacy, BLE_A, 7, &bytes);
    assert!(matches!(tracker.receive_frame(1.0, &f), FrameOutcome::Tracked { messages: 1, duplicates: 0, .. }));
    // Channels 38 and 39 of the same advertising event.
    assert!(matches!(tracker.receive_frame(1.002, &f), FrameOutcome::Tracked { messages: 0, duplicates: 1, .. }));
    assert!(matches!(tracker.receive_frame(1.004, &f), FrameOutcome::Tracked { messages: 0, duplicates: 1, .. }));
    // The same counter and bytes a second later: a repeat, not a duplicate.
    assert!(matches!(tracker.receive_frame(2.0, &f), FrameOutcome::Tracked { messages: 1, duplicates: 0, .. }));
    // The same counter with other bytes is not a duplicate either.
    let other = location(11, 5).encode();
    let g = frame(Transport::BleLegacy, BLE_A, 7, &other);
    assert!(matches!(tracker.receive_frame(2.001, &g), FrameOutcome::Tracked { messages: 1, .. }));
    let aircraft = tracker.aircraft().next().unwrap();
    assert_eq!(aircraft.count(MessageType::Location), 3);
    assert_eq!(aircraft.duplicates(), 2);
    assert_eq!(tracker.stats().duplicates, 2);
    // The duplicates did not enter the interval window: only the gaps
    // 1.0 → 2.0 (k = 0) and 2.0 → 2.001 (k = 0).
    let interval = aircraft.observed_interval(MessageType::Location).unwrap();
    assert!(interval > 0.0005, "{interval}");
}

#[test]
fn bad_crc_frames_are_ignored() {
    let mut tracker = Tracker::new();
    let bytes = location(10, 5).encode();
    let mut f = frame(Transport::BleLegacy, BLE_A, 7, &bytes);
    f.crc_ok = Some(false);
    assert_eq!(tracker.receive_frame(1.0, &f), FrameOutcome::Ignored(Ignored::BadCrc));
    assert!(tracker.is_empty());
    assert_eq!(tracker.stats().bad_crc, 1);
    let junk = [0xF0, 0x19, 3, 0, 0];
    let f = frame(Transport::WifiNan, WIFI_A, 1, &junk);
    assert_eq!(tracker.receive_frame(1.0, &f), FrameOutcome::Ignored(Ignored::BadPayload));
    let f = frame(Transport::BleLegacy, WIFI_A, 1, &junk[..2]);
    assert_eq!(tracker.receive_frame(1.0, &f), FrameOutcome::Ignored(Ignored::BadPayload));
}

#[test]
fn one_aircraft_on_two_transports() {
    let mut tracker = Tracker::new();
    let id = basic_id(b"1596F3A7C2D84E0B");
    let ble = id.encode();
    tracker.receive_frame(1.0, &frame(Transport::BleLegacy, BLE_A, 1, &ble));
    let wifi = pack(&[location(5, 77)]);
    tracker.receive_frame(1.5, &frame(Transport::WifiNan, WIFI_A, 1, &wifi));
    assert_eq!(tracker.len(), 2, "no Basic ID on Wi-Fi yet: two aircraft");
    // The Wi-Fi transmitter's beacon (same address, same radio) joins it.
    let beacon = pack(&[location(6, 78)]);
    tracker.receive_frame(1.6, &frame(Transport::WifiBeacon, WIFI_A, 2, &beacon));
    assert_eq!(tracker.len(), 2);
    let wifi = pack(&[id, location(7, 79)]);
    let outcome = tracker.receive_frame(2.0, &frame(Transport::WifiNan, WIFI_A, 3, &wifi));
    assert_eq!(tracker.len(), 1, "same UAS ID: merged");
    assert!(matches!(outcome, FrameOutcome::Tracked { aircraft: AircraftId(0), messages: 2, .. }));
    let aircraft = tracker.aircraft().next().unwrap();
    assert_eq!(aircraft.id(), AircraftId(0));
    assert_eq!(aircraft.transmitters().len(), 3);
    assert_eq!(aircraft.location().unwrap().0.latitude().raw(), 79);
    assert_eq!(aircraft.count(MessageType::Location), 3);
    assert_eq!(aircraft.count(MessageType::BasicId), 2);
    assert_eq!(tracker.stats().merges, 1);
    assert_eq!(tracker.by_transmitter(Transport::WifiBeacon, WIFI_A).unwrap().id(), AircraftId(0));
    let Message::BasicId(b) = id else { unreachable!() };
    assert_eq!(tracker.by_uas_id(&b).unwrap().id(), AircraftId(0));
    // Later frames from the absorbed transmitter go to the survivor.
    let more = pack(&[location(8, 80)]);
    let outcome = tracker.receive_frame(2.5, &frame(Transport::WifiNan, WIFI_A, 4, &more));
    assert!(matches!(outcome, FrameOutcome::Tracked { aircraft: AircraftId(0), .. }));
    assert_eq!(tracker.len(), 1);
}

#[test]
fn many_interleaved_transmitters() {
    // More transmitters than cache lines, heard in turn, with a merge and
    // an expiry in between: every frame still lands on its own aircraft.
    let mut tracker = Tracker::new();
    let address = |i: u8| [0xC0, 0, 0, 0, 1, i];
    let bytes = location(1, 1).encode();
    for round in 0..3u8 {
        for i in 0..150u8 {
            let time = f64::from(round) + f64::from(i) * 1e-3;
            tracker.receive_frame(time, &frame(Transport::BleLegacy, address(i), round, &bytes));
        }
    }
    assert_eq!(tracker.len(), 150);
    assert!(tracker.aircraft().all(|a| a.count(MessageType::Location) == 3));
    // Transmitters 10 and 120 announce the same UAS ID: 10 absorbs 120.
    let id = basic_id(b"MERGED").encode();
    tracker.receive_frame(3.0, &frame(Transport::BleLegacy, address(120), 3, &id));
    tracker.receive_frame(3.1, &frame(Transport::BleLegacy, address(10), 3, &id));
    assert_eq!(tracker.len(), 149);
    for i in [10, 120, 121, 149] {
        tracker.receive_frame(4.0, &frame(Transport::BleLegacy, address(i), 4, &bytes));
    }
    let merged = tracker.by_transmitter(Transport::BleLegacy, address(120)).unwrap();
    assert_eq!(merged.id(), AircraftId(10));
    assert_eq!(merged.count(MessageType::Location), 8);
    assert_eq!(tracker.by_transmitter(Transport::BleLegacy, address(121)).unwrap().count(MessageType::Location), 4);
    // Everything but 10, 121 and 149 expires; they keep receiving.
    assert_eq!(tracker.expire(4.5, 1.0), 146);
    for i in [149, 121, 10] {
        tracker.receive_frame(5.0, &frame(Transport::BleLegacy, address(i), 5, &bytes));
    }
    let counts: Vec<_> = tracker.aircraft().map(|a| (a.id().0, a.count(MessageType::Location))).collect();
    assert_eq!(counts, [(10, 9), (121, 5), (149, 5)]);
    assert_eq!(tracker.get(AircraftId(121)).unwrap().transmitters()[0].address(), address(121));
}

#[test]
fn expiry() {
    let mut tracker = Tracker::new();
    let a = location(1, 1).encode();
    tracker.receive_frame(1.0, &frame(Transport::BleLegacy, BLE_A, 1, &a));
    tracker.receive_frame(5.0, &frame(Transport::BleLegacy, [9; 6], 1, &a));
    assert_eq!(tracker.expire(6.0, 3.0), 1);
    assert_eq!(tracker.len(), 1);
    assert!(tracker.by_transmitter(Transport::BleLegacy, BLE_A).is_none());
    // It comes back as a new aircraft.
    tracker.receive_frame(7.0, &frame(Transport::BleLegacy, BLE_A, 2, &a));
    assert_eq!(tracker.by_transmitter(Transport::BleLegacy, BLE_A).unwrap().id(), AircraftId(2));
    assert_eq!(tracker.expire(100.0, 3.0), 2);
    assert!(tracker.is_empty());
}

fn auth(page: AuthPage) -> Message {
    Authentication::new(AuthType::UAS_ID_SIGNATURE, page).into()
}

#[test]
fn authentication_assembly() {
    let data: Vec<u8> = (0..60).collect();
    let page0 = auth(AuthPage::first(2, 60, Since2019(1234), data[..17].try_into().unwrap()).unwrap());
    let page1 = auth(AuthPage::other(1, data[17..40].try_into().unwrap()).unwrap());
    let mut last = [0u8; 23];
    last[..20].copy_from_slice(&data[40..60]);
    let page2 = auth(AuthPage::other(2, last).unwrap());
    let mut tracker = Tracker::new();
    let send = |tracker: &mut Tracker, time: f64, counter: u8, m: &Message| {
        let bytes = m.encode();
        tracker.receive_frame(time, &frame(Transport::BleLegacy, BLE_A, counter, &bytes));
    };
    send(&mut tracker, 1.0, 1, &page0);
    send(&mut tracker, 1.1, 2, &page2);
    assert_eq!(tracker.aircraft().next().unwrap().authentication(), None, "page 1 missing");
    send(&mut tracker, 1.2, 3, &page1);
    let assembled = tracker.aircraft().next().unwrap().authentication().unwrap();
    assert_eq!(assembled.auth_type, AuthType::UAS_ID_SIGNATURE);
    assert_eq!(assembled.timestamp, Since2019(1234));
    assert_eq!(assembled.data, data);

    // Pages out of page order are no burst: they may be two messages.
    assert_eq!((assembled.provenance, assembled.together), (Provenance::Scattered, false));

    // A new page 0 (another message) keeps the old pages: with page 1 of the
    // first message it makes a set, but not one whose pages are together.
    let new0 = auth(AuthPage::first(1, 30, Since2019(9999), [7; 17]).unwrap());
    send(&mut tracker, 2.0, 4, &new0);
    let mixed = tracker.aircraft().next().unwrap().authentication().unwrap();
    assert_eq!((mixed.provenance, mixed.together, mixed.timestamp), (Provenance::Scattered, false, Since2019(9999)));
    // A page of another auth type is no page of it.
    let other_type: Message =
        Authentication::new(AuthType::OPERATOR_ID_SIGNATURE, AuthPage::other(1, [8; 23]).unwrap()).into();
    send(&mut tracker, 2.1, 5, &other_type);
    assert_eq!(tracker.aircraft().next().unwrap().authentication().unwrap().pages, mixed.pages);
    send(&mut tracker, 2.2, 6, &auth(AuthPage::other(1, [8; 23]).unwrap()));
    let assembled = tracker.aircraft().next().unwrap().authentication().unwrap();
    assert_eq!(assembled.data.len(), 30);
    assert_eq!(&assembled.data[..17], &[7; 17]);
    assert_eq!(&assembled.data[17..], &[8; 13]);
    // The other type's page came between: not one burst.
    assert_eq!(assembled.provenance, Provenance::Scattered);
    // Every page 0 heard is proposed, the newest first.
    let all = tracker.aircraft().next().unwrap().authentications();
    assert_eq!(all.first().map(|a| a.timestamp), Some(Since2019(9999)));
    assert!(all.iter().any(|a| a.timestamp == Since2019(1234) && a.data == data));

    // All pages in one pack: page 0 last still counts them.
    let mut tracker = Tracker::new();
    let payload = pack(&[page1, page2, page0]);
    tracker.receive_frame(1.0, &frame(Transport::BleExtended, BLE_A, 1, &payload));
    let assembled = tracker.aircraft().next().unwrap().authentication().unwrap();
    assert_eq!((assembled.data, assembled.provenance, assembled.together), (data, Provenance::OneFrame, true));
}

fn extension(location_timestamp: u16, check: u16) -> Message {
    let mut body = ExtensionBody::new(Candidate::from_code(1).unwrap());
    body.location_timestamp = location_timestamp;
    body.uas_id_check = check;
    Extension::new(Carriage::SelfId, body).into()
}

#[test]
fn extension_pairing_rules() {
    let id = basic_id(b"1596F3A7C2D84E0B");
    let Message::BasicId(b) = id else { unreachable!() };
    let check = uas_id_check(&b.uas_id().0);
    let run = |messages: &[Message]| {
        let mut tracker = Tracker::new();
        let payload = pack(messages);
        tracker.receive_frame(1.0, &frame(Transport::WifiNan, WIFI_A, 1, &payload));
        tracker.aircraft().next().unwrap().clone()
    };
    let paired = run(&[id, location(1834, 5), extension(1834, check)]);
    let pairing = paired.paired_extension().unwrap();
    assert_eq!(pairing.location.timestamp().raw(), 1834);
    assert_eq!(pairing.extension.body().uas_id_check, check);
    assert_eq!(paired.extension_count(), 1);
    assert_eq!(paired.count(MessageType::SelfId), 0, "the extension has its own slot");
    // Another Location timestamp, another UAS ID, no Location, no Basic ID.
    assert!(run(&[id, location(1835, 5), extension(1834, check)]).paired_extension().is_none());
    assert!(run(&[id, location(1834, 5), extension(1834, check ^ 1)]).paired_extension().is_none());
    assert!(run(&[id, extension(1834, check)]).paired_extension().is_none());
    assert!(run(&[location(1834, 5), extension(1834, check)]).paired_extension().is_none());
    // "Unknown" timestamps (0xFFFF) pair with each other.
    assert!(run(&[id, location(0xFFFF, 5), extension(0xFFFF, check)]).paired_extension().is_some());
    // The latest Location counts: a newer fix breaks the pairing.
    let mut tracker = Tracker::new();
    let payload = pack(&[id, location(1834, 5), extension(1834, check)]);
    tracker.receive_frame(1.0, &frame(Transport::WifiNan, WIFI_A, 1, &payload));
    let newer = pack(&[location(1844, 6)]);
    tracker.receive_frame(2.0, &frame(Transport::WifiNan, WIFI_A, 2, &newer));
    assert!(tracker.aircraft().next().unwrap().paired_extension().is_none());
}

#[test]
fn two_basic_ids() {
    let mut tracker = Tracker::new();
    let serial = basic_id(b"SERIAL1");
    let caa: Message =
        BasicId::new(IdType::CAA_REGISTRATION_ID, UaType::AEROPLANE, UasId::from_text(b"FIN87astrdge12k8").unwrap())
            .into();
    let payload = pack(&[serial, caa]);
    tracker.receive_frame(1.0, &frame(Transport::WifiBeacon, WIFI_A, 1, &payload));
    let ids: Vec<_> = tracker.aircraft().next().unwrap().basic_ids().map(|(b, _)| b.id_type()).collect();
    assert_eq!(ids.len(), 2);
    // The CAA ID heard on BLE merges the BLE transmitter in.
    let bytes = caa.encode();
    tracker.receive_frame(2.0, &frame(Transport::BleLegacy, BLE_A, 1, &bytes));
    assert_eq!(tracker.len(), 1);
    assert_eq!(tracker.aircraft().next().unwrap().basic_ids().next().unwrap().1.time, 2.0);
}

#[test]
fn caps_evict_the_least_recently_heard() {
    let mut tracker = Tracker::with_config(TrackerConfig { max_aircraft: 4, ..TrackerConfig::default() });
    let bytes = location(1, 1).encode();
    for i in 0..10u8 {
        tracker.receive_frame(f64::from(i), &frame(Transport::BleLegacy, [0xC0, 0, 0, 0, 2, i], i, &bytes));
    }
    assert_eq!(tracker.len(), 4);
    assert_eq!(tracker.stats().evicted, 6);
    let ids: Vec<_> = tracker.aircraft().map(|a| a.id().0).collect();
    assert_eq!(ids, [6, 7, 8, 9]);
    assert!(tracker.by_transmitter(Transport::BleLegacy, [0xC0, 0, 0, 0, 2, 0]).is_none());

    // One UAS ID from twelve addresses: one aircraft, at most eight transmitters.
    let mut tracker = Tracker::new();
    let id = basic_id(b"CLONED").encode();
    for i in 0..12u8 {
        tracker.receive_frame(f64::from(i), &frame(Transport::BleLegacy, [0xC0, 0, 0, 0, 3, i], i, &id));
    }
    assert_eq!(tracker.len(), 1);
    let aircraft = tracker.aircraft().next().unwrap();
    assert_eq!(aircraft.transmitters().len(), MAX_TRANSMITTERS);
    assert_eq!(aircraft.transmitters().last().unwrap().address()[5], 11);
    assert_eq!(tracker.stats().evicted, 4);
    assert!(tracker.by_transmitter(Transport::BleLegacy, [0xC0, 0, 0, 0, 3, 0]).is_none());
}

#[test]
fn history_identity_and_counters() {
    let mut tracker = Tracker::new();
    for i in 0..40u16 {
        let bytes = location(i, i32::from(i)).encode();
        tracker.receive_frame(f64::from(i), &frame(Transport::BleLegacy, BLE_A, i as u8, &bytes));
    }
    let aircraft = tracker.aircraft().next().unwrap();
    let lats: Vec<i32> = aircraft.history().map(|f| f.location.latitude().raw()).collect();
    assert_eq!(lats, (24..40).collect::<Vec<_>>());
    assert_eq!(aircraft.transmitters()[0].counter_anomalies(), (0, 0));
    // The counter stands still while the Location changes, then goes back.
    let bytes = location(100, 100).encode();
    tracker.receive_frame(40.0, &frame(Transport::BleLegacy, BLE_A, 39, &bytes));
    let bytes = location(101, 101).encode();
    tracker.receive_frame(41.0, &frame(Transport::BleLegacy, BLE_A, 3, &bytes));
    assert_eq!(tracker.aircraft().next().unwrap().transmitters()[0].counter_anomalies(), (1, 1));
    // Three serial numbers in turn from one transmitter: three aircraft
    // (the first keeps the Locations heard before), each knowing that its
    // transmitter announced three.
    for (i, serial) in [&b"SN-A"[..], b"SN-B", b"SN-C", b"SN-C"].iter().enumerate() {
        let bytes = basic_id(serial).encode();
        tracker.receive_frame(50.0 + i as f64, &frame(Transport::BleLegacy, BLE_A, i as u8, &bytes));
    }
    assert_eq!(tracker.len(), 3);
    for aircraft in tracker.aircraft() {
        assert_eq!(aircraft.identity_changes(), 0);
        assert_eq!(aircraft.transmitters()[0].identities(), 3);
        assert_eq!(aircraft.basic_ids().count(), 1);
    }
    assert_eq!(tracker.aircraft().next().unwrap().history().count(), HISTORY);
}

/// Locations of a shared BLE legacy transmitter go to the identity whose
/// Basic ID came just before; a second Location after one Basic ID, or one
/// long after it, is counted as unattributed.
#[test]
fn several_identities_behind_one_transmitter() {
    let mut tracker = Tracker::new();
    let (a, b) = (basic_id(b"SN-A").encode(), basic_id(b"SN-B").encode());
    for tick in 0..10u16 {
        let t = f64::from(tick);
        let c = tick as u8;
        tracker.receive_frame(t, &frame(Transport::BleLegacy, BLE_A, c, &a));
        tracker.receive_frame(t + 0.01, &frame(Transport::BleLegacy, BLE_A, c, &location(tick, 1000).encode()));
        tracker.receive_frame(t + 0.02, &frame(Transport::BleLegacy, BLE_A, c, &b));
        tracker.receive_frame(t + 0.03, &frame(Transport::BleLegacy, BLE_A, c, &location(tick, -1000).encode()));
    }
    assert_eq!(tracker.len(), 2);
    let [first, second]: [&Aircraft; 2] = tracker.aircraft().collect::<Vec<_>>().try_into().unwrap();
    assert!(first.history().all(|f| f.location.latitude().raw() == 1000), "A's fixes only");
    assert!(second.history().all(|f| f.location.latitude().raw() == -1000), "B's fixes only");
    assert_eq!((first.history().count(), second.history().count()), (10, 10));
    assert_eq!(tracker.stats().unattributed, 0);
    // A second Location right after B's: it could be either's.
    tracker.receive_frame(10.5, &frame(Transport::BleLegacy, BLE_A, 99, &location(105, 0).encode()));
    // One long after any Basic ID.
    tracker.receive_frame(20.0, &frame(Transport::BleLegacy, BLE_A, 100, &location(200, 0).encode()));
    assert_eq!(tracker.stats().unattributed, 2);
    let shared: Vec<SharedTransmitter> = tracker.shared_transmitters().collect();
    assert_eq!(shared.len(), 1);
    assert_eq!((shared[0].announced, shared[0].unattributed, shared[0].aircraft.len()), (2, 2, 2));
    assert!(tracker.aircraft().all(|a| a.history().all(|f| f.location.latitude().raw() != 0)));
}

/// A pack belongs to the identity of the Basic ID inside it, whatever came before.
#[test]
fn a_pack_belongs_to_its_basic_id() {
    let mut tracker = Tracker::new();
    for tick in 0..6u16 {
        for (serial, lat) in [(&b"SN-A"[..], 1000), (b"SN-B", -1000), (b"SN-C", 5)] {
            let mut payload = alloc::vec![0xF2, 25, 2];
            payload.extend_from_slice(&location(tick, lat).encode());
            payload.extend_from_slice(&basic_id(serial).encode());
            tracker.receive_frame(f64::from(tick), &frame(Transport::WifiBeacon, WIFI_A, tick as u8, &payload));
        }
    }
    assert_eq!(tracker.len(), 3);
    for (aircraft, lat) in tracker.aircraft().zip([1000, -1000, 5]) {
        assert_eq!(aircraft.history().count(), 6);
        assert!(aircraft.history().all(|f| f.location.latitude().raw() == lat));
    }
}

/// One radio announcing many UAS IDs keeps at most the cap of them and
/// evicts no other aircraft.
#[test]
fn identities_per_transmitter_are_capped() {
    let mut tracker = Tracker::with_config(TrackerConfig { max_aircraft: 40, ..TrackerConfig::default() });
    tracker.receive_frame(0.0, &frame(Transport::BleLegacy, [7; 6], 0, &basic_id(b"HONEST").encode()));
    for i in 0..200u32 {
        let serial = alloc::format!("FAKE{i:04}");
        let bytes = basic_id(serial.as_bytes()).encode();
        tracker.receive_frame(1.0 + f64::from(i) * 0.01, &frame(Transport::BleLegacy, BLE_A, i as u8, &bytes));
    }
    assert_eq!(tracker.len(), 1 + MAX_IDENTITIES_PER_TRANSMITTER);
    assert!(tracker.by_transmitter(Transport::BleLegacy, [7; 6]).is_some(), "the honest aircraft stays");
    let shared: Vec<SharedTransmitter> = tracker.shared_transmitters().collect();
    assert_eq!(shared[0].announced, 200);
    assert_eq!(shared[0].aircraft.len(), MAX_IDENTITIES_PER_TRANSMITTER);
}

#[test]
fn merged_history_is_the_newest_by_time() {
    // Two transmitters, Locations interleaved in time, then one UAS ID merges them.
    let mut tracker = Tracker::new();
    for i in 0..12u16 {
        let bytes = location(i, i32::from(i)).encode();
        let address = if i % 2 == 0 { BLE_A } else { [9; 6] };
        tracker.receive_frame(f64::from(i), &frame(Transport::BleLegacy, address, i as u8, &bytes));
    }
    let id = basic_id(b"SAME").encode();
    tracker.receive_frame(20.0, &frame(Transport::BleLegacy, BLE_A, 50, &id));
    tracker.receive_frame(20.1, &frame(Transport::BleLegacy, [9; 6], 50, &id));
    assert_eq!(tracker.len(), 1);
    let times: Vec<f64> = tracker.aircraft().next().unwrap().history().map(|f| f.time).collect();
    assert_eq!(times, (0..12).map(f64::from).collect::<Vec<_>>());
    // More than HISTORY after the merge: the oldest go first.
    for i in 12..30u16 {
        let bytes = location(i, i32::from(i)).encode();
        tracker.receive_frame(f64::from(i) + 10.0, &frame(Transport::BleLegacy, BLE_A, i as u8, &bytes));
    }
    let times: Vec<f64> = tracker.aircraft().next().unwrap().history().map(|f| f.time).collect();
    assert_eq!(times.len(), HISTORY);
    assert_eq!(times.first(), Some(&24.0));
    assert_eq!(times.last(), Some(&39.0));
}

#[test]
fn authentication_pages_stay_small() {
    // 16 page numbers × CANDIDATES pages and 4 pack frames, whatever is received.
    let size = core::mem::size_of::<super::authentication::AuthPages>();
    assert!(size <= 8 * 1024, "{size} octets");
    std::println!("AuthPages: {size} octets");
}
