extern crate std;

use super::*;
use proptest::prelude::*;
use std::string::ToString;
use std::vec;
use std::vec::Vec;

fn hex(s: &str) -> Vec<u8> {
    let s: std::string::String = s.chars().filter(|c| !c.is_whitespace()).collect();
    (0..s.len()).step_by(2).map(|i| u8::from_str_radix(&s[i..i + 2], 16).unwrap()).collect()
}

const MAC: [u8; 6] = [0x84, 0xcc, 0xa8, 0x60, 0x43, 0x24];
const CLUSTER: [u8; 6] = [0x50, 0x6f, 0x9a, 0x01, 0x01, 0x79];

/// Frames 1–3 of odid_wifi_sample.pcap without their 17-byte radiotap header.
const SYNC_BEACON: &str = "80000000ffffffffffff84cca8604324506f9a0101794006000000000000000000022004\
    dd22506f9a13000200feea010d0084cca8604324eafe00000000000206008869199d9209";
const NAN_SDF: &str = "d0000000516f9a01000084cca8604324506f9a01017950060409506f9a130327008869199d9209\
    0100101d22f0190150004742522d4f502d313233414243440000000000000000000e040001000222";
const BEACON: &str = "80000000ffffffffffff84cca860432484cca860432460060000000000000000b80b2104\
    030106000e4742522d4f502d31323341424344dd21fa0bbc0d22f0190150004742522d4f502d31323341424344000000000000000004";
const PACK: &str = "f0190150004742522d4f502d31323341424344000000000000000000";

#[test]
fn service_id_is_the_sha256_prefix() {
    use sha2::{Digest, Sha256};
    let digest = Sha256::digest(b"org.opendroneid.remoteid");
    assert_eq!(&digest[..6], &REMOTE_ID_SERVICE_ID);
}

#[test]
fn captured_nan_sdf() {
    let frame = hex(NAN_SDF);
    let parsed = parse_remote_id(&frame).unwrap().unwrap();
    assert_eq!(parsed.transport, Transport::WifiNan);
    assert_eq!(parsed.address, MAC);
    assert_eq!(parsed.counter, 0x22);
    assert_eq!(parsed.payload, &hex(PACK)[..]);
    assert_eq!(parsed.phy, None);
}

#[test]
fn captured_beacon() {
    let frame = hex(BEACON);
    let parsed = parse_remote_id(&frame).unwrap().unwrap();
    assert_eq!(parsed.transport, Transport::WifiBeacon);
    assert_eq!(parsed.address, MAC);
    assert_eq!(parsed.counter, 0x22);
    assert_eq!(parsed.payload.len(), 28);
}

#[test]
fn captured_sync_beacon_is_not_remote_id() {
    let frame = hex(SYNC_BEACON);
    let WifiFrame::NanSyncBeacon(beacon) = parse_80211(&frame).unwrap() else {
        panic!("not a NAN sync beacon");
    };
    assert_eq!(beacon.cluster_id, CLUSTER);
    assert_eq!(beacon.address, MAC);
    assert_eq!(beacon.master_preference, Some(0xFE));
    assert_eq!(beacon.random_factor, Some(0xEA));
    assert_eq!(beacon.anchor_master, Some(MAC));
    assert_eq!(beacon.hop_count, Some(0));
    assert!(beacon.announces_remote_id);
    assert_eq!(parse_remote_id(&frame), Ok(None));
}

#[test]
fn builders_reproduce_the_captured_nan_frames() {
    // Byte for byte, except the sequence control field (22–23), which the capture numbers.
    let mut out = [0u8; 256];
    let len = build_nan_sync_beacon(MAC, CLUSTER, 0, &mut out).unwrap();
    let mut expected = hex(SYNC_BEACON);
    expected[22..24].fill(0);
    assert_eq!(&out[..len], &expected[..]);

    let len = build_nan_sdf(MAC, CLUSTER, 0x22, &hex(PACK), &mut out).unwrap();
    let mut expected = hex(NAN_SDF);
    expected[22..24].fill(0);
    assert_eq!(&out[..len], &expected[..]);
}

#[test]
fn probe_responses_and_other_management_frames_carry_the_vendor_ie() {
    let beacon = hex(BEACON);
    // A probe response has the beacon's body: FC 0x50, DA = the prober.
    let mut probe_response = beacon.clone();
    probe_response[0] = 0x50;
    probe_response[4..10].copy_from_slice(&[0x02, 0xAA, 0xBB, 0xCC, 0xDD, 0xEE]);
    assert_eq!(management_subtype(&probe_response), Some(ManagementSubtype::ProbeResponse));
    let parsed = parse_remote_id(&probe_response).unwrap().unwrap();
    assert_eq!((parsed.transport, parsed.address, parsed.counter), (Transport::WifiBeacon, MAC, 0x22));
    assert_eq!(parsed.payload, parse_remote_id(&beacon).unwrap().unwrap().payload);
    // The elements of the beacon behind each subtype's own fixed fields.
    let elements = &beacon[36..];
    for subtype in [
        ManagementSubtype::AssociationRequest,
        ManagementSubtype::AssociationResponse,
        ManagementSubtype::ReassociationRequest,
        ManagementSubtype::ReassociationResponse,
        ManagementSubtype::ProbeRequest,
    ] {
        let mut frame = beacon[..24].to_vec();
        frame[0] = subtype.frame_control();
        frame.extend(core::iter::repeat_n(0x5A, subtype.fixed_fields_len()));
        frame.extend_from_slice(elements);
        assert_eq!(management_subtype(&frame), Some(subtype));
        let parsed = parse_remote_id(&frame).unwrap().unwrap_or_else(|| panic!("{subtype}"));
        assert_eq!((parsed.counter, parsed.payload.len()), (0x22, 28), "{subtype}");
        // Cut inside the fixed fields: a typed error, not a panic.
        if subtype.fixed_fields_len() > 0 {
            assert!(matches!(parse_80211(&frame[..25]), Err(TransportError::Truncated { .. })), "{subtype}");
        }
    }
    // A NAN IE makes a sync beacon only in a beacon.
    let mut sync = hex(SYNC_BEACON);
    sync[0] = 0x50;
    assert_eq!(parse_80211(&sync), Ok(WifiFrame::Other));
    // Other frames: control (RTS 0xB4), data (0x08), management subtypes without elements (ATIM 0x90).
    for fc in [0xB4u8, 0x08, 0x90, 0x81] {
        assert_eq!(management_subtype(&[fc, 0]), None);
        let mut frame = beacon.clone();
        frame[0] = fc;
        assert_eq!(parse_80211(&frame), Ok(WifiFrame::Other), "{fc:#04x}");
    }
    assert_eq!(management_subtype(&[]), None);
    assert_eq!(ManagementSubtype::ProbeResponse.to_string(), "probe_response");
}

#[test]
fn french_beacon_is_the_reference_beacon_of_vector_b() {
    // ../shared/design/C_API.md, "Beacon of B": mac 12 34 56 21 43 65, SSID "FRDID",
    // interval 100, 71 bytes; the TSF (bytes 24..32) is the reference's clock, 0 here.
    let tlvs = hex("01 01 01 04 04 FF CC 51 FF 05 04 00 E6 BA 22 07 02 FF FB");
    let mac = [0x12, 0x34, 0x56, 0x21, 0x43, 0x65];
    let mut expected = hex("80000000 ffffffffffff 123456214365 123456214365 0000 0000000000000000");
    expected.extend_from_slice(&hex("6400 2004 0005 4652444944 01018C DD17 6A5C3501"));
    expected.extend_from_slice(&tlvs);
    assert_eq!(expected.len(), 71);
    let mut out = [0u8; 128];
    let n = build_french_beacon(mac, b"FRDID", 100, 0, &tlvs, &mut out).unwrap();
    assert_eq!(&out[..n], &expected[..]);
    let found = find_vendor_broadcast(&out[..n]).unwrap().unwrap();
    assert_eq!(
        (found.format, found.address, found.subtype),
        (VendorFormat::FrenchRemoteId, mac, ManagementSubtype::Beacon)
    );
    assert_eq!(found.body, &tlvs[..]);
    // Not F3411: parse_80211 sees no Remote ID in it.
    assert_eq!(parse_80211(&out[..n]), Ok(WifiFrame::Other));
    // In a probe response too; and beside an F3411 IE in the same beacon.
    let mut probe = out[..n].to_vec();
    probe[0] = 0x50;
    assert_eq!(find_vendor_broadcast(&probe).unwrap().unwrap().subtype, ManagementSubtype::ProbeResponse);
    let mut both = hex(BEACON);
    both.extend_from_slice(&out[46..n]);
    assert!(parse_remote_id(&both).unwrap().is_some());
    assert_eq!(find_vendor_broadcast(&both).unwrap().unwrap().body, &tlvs[..]);
    assert_eq!(find_vendor_broadcast(&hex(BEACON)), Ok(None));
    let mut lying = out[..n].to_vec();
    lying[47] = 0xFF; // the vendor IE length
    assert!(find_vendor_broadcast(&lying).is_err());
}

#[test]
fn sda_optional_fields_are_skipped() {
    // Binding bitmap, matching filter and response filter before the service info,
    // and a foreign attribute before the SDA.
    let pack = hex(PACK);
    let mut attributes = hex("0a 0300 aabbcc");
    let mut sda = REMOTE_ID_SERVICE_ID.to_vec();
    sda.extend_from_slice(&[0x01, 0x00, 0x10 | 0x40 | 0x04 | 0x08]);
    sda.extend_from_slice(&[0x11, 0x22]);
    sda.extend_from_slice(&[0x02, 0xAA, 0xBB]);
    sda.extend_from_slice(&[0x01, 0xCC]);
    sda.push((1 + pack.len()) as u8);
    sda.push(9);
    sda.extend_from_slice(&pack);
    attributes.push(0x03);
    attributes.extend_from_slice(&(sda.len() as u16).to_le_bytes());
    attributes.extend_from_slice(&sda);
    let mut frame = hex(NAN_SDF)[..30].to_vec();
    frame.extend_from_slice(&attributes);
    let parsed = parse_remote_id(&frame).unwrap().unwrap();
    assert_eq!(parsed.counter, 9);
    assert_eq!(parsed.payload, &pack[..]);
}

#[test]
fn other_frames() {
    // A beacon without any vendor IE.
    let beacon = &hex(BEACON)[..36 + 3 + 16];
    assert_eq!(parse_80211(beacon), Ok(WifiFrame::Other));
    // Another service ID.
    let mut sdf = hex(NAN_SDF);
    sdf[33] ^= 0xFF;
    assert_eq!(parse_80211(&sdf), Ok(WifiFrame::Other));
    // A data frame.
    assert_eq!(parse_80211(&hex("0801")), Ok(WifiFrame::Other));
    // A vendor IE of another OUI.
    let mut beacon = hex(BEACON);
    beacon[36 + 3 + 16 + 2] = 0x00;
    assert_eq!(parse_80211(&beacon), Ok(WifiFrame::Other));
}

#[test]
fn lying_lengths_are_errors() {
    let mut beacon = hex(BEACON);
    beacon[36 + 3 + 16 + 1] = 0x40; // vendor IE length past the end
    assert!(matches!(parse_80211(&beacon), Err(TransportError::BadLength { field: "element length", .. })));
    let mut sdf = hex(NAN_SDF);
    sdf[31] = 0xFF; // SDA length past the end
    assert!(matches!(parse_80211(&sdf), Err(TransportError::BadLength { field: "NAN attribute length", .. })));
    let mut sdf = hex(NAN_SDF);
    sdf[44 + 2] = 2; // pack claims 2 messages, the service info holds 1
    assert!(matches!(parse_80211(&sdf), Err(TransportError::Truncated { .. })));
    assert!(matches!(parse_80211(&hex("8000")), Err(TransportError::Truncated { .. })));
}

#[test]
fn builders_check_their_inputs() {
    let mut out = [0u8; 400];
    let pack = hex(PACK);
    assert!(matches!(build_beacon(MAC, b"", 0, &pack, 0, &mut out), Err(TransportError::BadLength { .. })));
    assert!(matches!(build_beacon(MAC, &[b'a'; 33], 0, &pack, 0, &mut out), Err(TransportError::BadLength { .. })));
    assert!(matches!(build_nan_sdf(MAC, CLUSTER, 0, &pack[..27], &mut out), Err(TransportError::Truncated { .. })));
    assert_eq!(
        build_nan_sdf(MAC, CLUSTER, 0, &pack, &mut out[..10]),
        Err(TransportError::BufferTooSmall { needed: 79, have: 10 })
    );
}

fn arb_pack() -> impl Strategy<Value = Vec<u8>> {
    (1usize..=9).prop_flat_map(|n| {
        proptest::collection::vec(any::<u8>(), n * 25).prop_map(move |messages| {
            let mut pack = vec![0xF0, 0x19, n as u8];
            pack.extend_from_slice(&messages);
            pack
        })
    })
}

proptest! {
    #[test]
    fn arbitrary_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
        let _ = parse_80211(&bytes);
        for prefix in [&hex(BEACON)[..36], &hex(NAN_SDF)[..30], &hex(NAN_SDF)[..33]] {
            let mut frame = prefix.to_vec();
            frame.extend_from_slice(&bytes);
            let _ = parse_80211(&frame);
        }
    }

    #[test]
    fn beacon_round_trip(
        mac in any::<[u8; 6]>(),
        ssid in proptest::collection::vec(any::<u8>(), 1..=32),
        counter in any::<u8>(),
        pack in arb_pack(),
        tsf in any::<u64>(),
    ) {
        let mut out = [0u8; 400];
        let len = build_beacon(mac, &ssid, counter, &pack, tsf, &mut out).unwrap();
        let frame = parse_remote_id(&out[..len]).unwrap().unwrap();
        prop_assert_eq!(frame.transport, Transport::WifiBeacon);
        prop_assert_eq!(frame.address, mac);
        prop_assert_eq!(frame.counter, counter);
        prop_assert_eq!(frame.payload, &pack[..]);
    }

    #[test]
    fn nan_sdf_round_trip(mac in any::<[u8; 6]>(), cluster in any::<[u8; 6]>(), counter in any::<u8>(), pack in arb_pack()) {
        let mut out = [0u8; 400];
        let len = build_nan_sdf(mac, cluster, counter, &pack, &mut out).unwrap();
        let frame = parse_remote_id(&out[..len]).unwrap().unwrap();
        prop_assert_eq!(frame.transport, Transport::WifiNan);
        prop_assert_eq!(frame.address, mac);
        prop_assert_eq!(frame.counter, counter);
        prop_assert_eq!(frame.payload, &pack[..]);
    }

    #[test]
    fn nan_sync_beacon_round_trip(mac in any::<[u8; 6]>(), cluster in any::<[u8; 6]>(), tsf in any::<u64>()) {
        let mut out = [0u8; 100];
        let len = build_nan_sync_beacon(mac, cluster, tsf, &mut out).unwrap();
        let WifiFrame::NanSyncBeacon(beacon) = parse_80211(&out[..len]).unwrap() else {
            return Err(TestCaseError::fail("not a NAN sync beacon"));
        };
        prop_assert_eq!(beacon.cluster_id, cluster);
        prop_assert_eq!(beacon.address, mac);
        prop_assert_eq!(beacon.tsf, tsf);
        prop_assert_eq!(beacon.anchor_master, Some(mac));
        prop_assert!(beacon.announces_remote_id);
    }

    #[test]
    fn mutated_frames_never_panic(pack in arb_pack(), index in any::<prop::sample::Index>(), value in any::<u8>()) {
        let mut out = [0u8; 400];
        let beacon_len = build_beacon(MAC, b"ssid", 1, &pack, 2, &mut out).unwrap();
        let beacon = out[..beacon_len].to_vec();
        let sdf_len = build_nan_sdf(MAC, CLUSTER, 1, &pack, &mut out).unwrap();
        let sdf = out[..sdf_len].to_vec();
        // Length bytes: SSID len (37), vendor IE len (46), pack type (52), pack count (54);
        // SDA length (31, 32), service info length (42), pack count (46).
        for (frame, length_bytes) in [(&beacon, [37, 46, 52, 54]), (&sdf, [31, 32, 42, 46])] {
            for cut in 0..=frame.len() {
                let _ = parse_80211(&frame[..cut]);
            }
            for i in length_bytes.into_iter().chain([index.index(frame.len())]) {
                let mut mutated = frame.clone();
                mutated[i] = value;
                let _ = parse_80211(&mutated);
            }
        }
    }
}
