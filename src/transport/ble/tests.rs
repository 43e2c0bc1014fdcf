extern crate std;

use super::extended::extended_adv_address_and_data;
use super::*;
use crate::transport::Transport;
use proptest::prelude::*;
use std::vec;
use std::vec::Vec;

fn hex(s: &str) -> Vec<u8> {
    let s: std::string::String = s.chars().filter(|c| !c.is_whitespace()).collect();
    (0..s.len()).step_by(2).map(|i| u8::from_str_radix(&s[i..i + 2], 16).unwrap()).collect()
}

/// The bit-serial LFSR of Core Vol 6 Part B 3.1.1, as written there.
fn crc24_lfsr(init: u32, pdu: &[u8]) -> [u8; 3] {
    const MASK: u32 = 0x00FF_FFFF;
    let mut register = init & MASK;
    for &byte in pdu {
        for bit in 0..8 {
            let input = u32::from((byte >> bit) & 1);
            let feedback = ((register >> 23) & 1) ^ input;
            register = (register << 1) & MASK;
            if feedback == 1 {
                register ^= CRC_POLYNOMIAL;
            }
        }
    }
    // Position 23 goes out first, so it lands in bit 0 of the first CRC byte.
    let on_air = register.reverse_bits() >> 8;
    let [first, second, third, _] = on_air.to_le_bytes();
    [first, second, third]
}

/// A second, independent CRC-24: the "reflected" form that sniffers use
/// (register kept bit-reversed, polynomial bit-reversed to 0xDA6000).
fn crc24_reflected(init: u32, pdu: &[u8]) -> [u8; 3] {
    let mut reflected_init = 0u32;
    for bit in 0..24 {
        if init & (1 << bit) != 0 {
            reflected_init |= 1 << (23 - bit);
        }
    }
    let mut crc = reflected_init;
    for &byte in pdu {
        let mut b = byte;
        for _ in 0..8 {
            let mix = (crc ^ u32::from(b)) & 1;
            crc >>= 1;
            if mix != 0 {
                crc ^= 0xDA_6000;
            }
            b >>= 1;
        }
    }
    [crc as u8, (crc >> 8) as u8, (crc >> 16) as u8]
}

fn sample_pack(n: usize, seed: u8) -> Vec<u8> {
    let mut pack = vec![0xF0, 0x19, n as u8];
    for i in 0..n * MESSAGE_SIZE {
        pack.push(seed.wrapping_add(i as u8));
    }
    pack
}

#[test]
fn crc_of_a_real_advertisement() {
    // A real ADV_IND from an Apple device (scapy documentation, "Inspecting
    // a raw BTLE advertisement frame"); scapy reports crc = 0xb8f7d4.
    let frame = hex("d6be898e4024320cfb574d5a02011a1aff4c000c0e009c6b8f40440f1583ec895148b410050318c0b525b8f7d4");
    let packet = parse_packet(&frame, BlePhy::Le1M).unwrap();
    assert_eq!(packet.crc, Some([0xb8, 0xf7, 0xd4]));
    assert_eq!(crc24(ADVERTISING_CRC_INIT, packet.pdu), [0xb8, 0xf7, 0xd4]);
    assert_eq!(packet.advertising_crc_ok(), Some(true));
    // An ADV_NONCONN_IND captured by a USB sniffer (bleps README).
    let frame = hex("D6BE898E4019C98AD1AE346C02011A020A070CFF4C001007231FADE53AE238C9CB92");
    let packet = parse_packet(&frame, BlePhy::Le1M).unwrap();
    assert_eq!(packet.advertising_crc_ok(), Some(true));
}

#[test]
fn crc_residue_is_zero() {
    // Running the LFSR over the PDU followed by its CRC (sent MSB first)
    // shifts the register back to zero.
    let pdu = hex("4225112233445566");
    let mut with_crc = pdu.clone();
    with_crc.extend_from_slice(&crc24(ADVERTISING_CRC_INIT, &pdu));
    assert_eq!(crc24(ADVERTISING_CRC_INIT, &with_crc), [0, 0, 0]);
}

#[test]
fn synthetic_legacy_frame_from_the_design_notes_has_a_fake_crc() {
    // TRANSPORTS.md: AA onwards of the synthetic nRF-Sniffer frame; its CRC is 000000.
    let ll = hex("d6be898e 4225 112233445566 1e16faff0d5a \
         021e6a4d544c53703576587c77694a36000000000000000000 000000");
    let frame = parse_link_layer(&ll, BlePhy::Le1M).unwrap().unwrap();
    assert_eq!(frame.transport, Transport::BleLegacy);
    assert_eq!(frame.counter, 90);
    assert_eq!(frame.address, [0x66, 0x55, 0x44, 0x33, 0x22, 0x11]);
    assert_eq!(frame.payload, &ll[18..43]);
    assert_eq!(frame.phy, Some(BlePhy::Le1M));
    assert_eq!(frame.crc_ok, Some(false), "000000 is not the CRC of this PDU");
    // The real CRC, from the spec's definition and the second implementation.
    let real = crc24(ADVERTISING_CRC_INIT, &ll[4..43]);
    assert_eq!(real, crc24_reflected(ADVERTISING_CRC_INIT, &ll[4..43]));
    assert_eq!(real, [0x86, 0x65, 0x6f]);
    let mut fixed = ll.clone();
    fixed[43..46].copy_from_slice(&real);
    let frame = parse_link_layer(&fixed, BlePhy::Le1M).unwrap().unwrap();
    assert_eq!(frame.crc_ok, Some(true));
    // Without the CRC bytes the frame still parses; nothing to check.
    let frame = parse_link_layer(&ll[..43], BlePhy::Le1M).unwrap().unwrap();
    assert_eq!(frame.crc_ok, None);
}

#[test]
fn legacy_builder_matches_the_synthetic_frame() {
    let ll = hex("d6be898e 4225 112233445566 1e16faff0d5a \
         021e6a4d544c53703576587c77694a36000000000000000000 86656f");
    let message: [u8; 25] = ll[18..43].try_into().unwrap();
    let mut out = [0u8; 64];
    let len = build_legacy([0x66, 0x55, 0x44, 0x33, 0x22, 0x11], 90, &message, &mut out).unwrap();
    assert_eq!(&out[..len], &ll[..]);
    assert_eq!(
        build_legacy([0; 6], 0, &message, &mut out[..45]),
        Err(TransportError::BufferTooSmall { needed: 46, have: 45 })
    );
}

#[test]
fn other_service_data_is_not_remote_id() {
    let mut ll = hex("d6be898e 4225 112233445566 1e16aaff0d5a \
         021e6a4d544c53703576587c77694a36000000000000000000");
    let crc = crc24(ADVERTISING_CRC_INIT, &ll[4..]);
    ll.extend_from_slice(&crc);
    assert_eq!(parse_link_layer(&ll, BlePhy::Le1M), Ok(None));
    // A scan request (type 3) is not advertising data.
    let scan_req = hex("d6be898e 030c 112233445566 aabbccddeeff");
    assert_eq!(parse_link_layer(&scan_req, BlePhy::Le1M), Ok(None));
    // Another Access Address (a data channel) is not looked at.
    let data = hex("11223344 0200");
    assert_eq!(parse_link_layer(&data, BlePhy::Le1M), Ok(None));
}

#[test]
fn ad_structures_are_walked_by_length() {
    // Flags, then a 16-bit UUID list, then the ODID service data.
    let adv_data = hex("020106 03031a18 08 16faff0d 07 f01900");
    assert_eq!(find_open_drone_id_service_data(&adv_data), Ok(Some(&[0x07, 0xf0, 0x19, 0x00][..])));
    // Zero length ends the significant part.
    assert_eq!(find_open_drone_id_service_data(&hex("020106 00 0816faff0d07f01900")), Ok(None));
    // A length that runs past the end lies.
    assert_eq!(
        find_open_drone_id_service_data(&hex("020106 09 16faff0d")),
        Err(TransportError::BadLength { field: "AD structure length", value: 9, max: 4 })
    );
}

/// A Coded-PHY AUX_ADV_IND laid out like the real long-range capture
/// (TRANSPORTS.md): CI 0, flags AdvA+ADI, AD length 0xE9 with 9 slots.
fn long_range_like_frame(n: u8) -> Vec<u8> {
    let mut pdu = vec![0x47, 244, 0x09, 0x09];
    pdu.extend_from_slice(&[0x66, 0x55, 0x44, 0x33, 0x22, 0x11]); // AdvA, air order
    pdu.extend_from_slice(&[0x34, 0x12]); // ADI
    pdu.extend_from_slice(&[0xE9, 0x16, 0xFA, 0xFF, 0x0D, 0x07]);
    let mut area = vec![0u8; 228];
    area[..3].copy_from_slice(&[0xF0, 0x19, n]);
    for (i, b) in area[3..3 + 25 * usize::from(n)].iter_mut().enumerate() {
        *b = i as u8 | 1;
    }
    pdu.extend_from_slice(&area);
    assert_eq!(pdu.len(), 2 + 244);
    let mut ll = vec![0xd6, 0xbe, 0x89, 0x8e, 0x00];
    ll.extend_from_slice(&pdu);
    ll.extend_from_slice(&crc24(ADVERTISING_CRC_INIT, &pdu));
    ll
}

#[test]
fn coded_phy_aux_adv_ind_is_trimmed_to_the_pack() {
    for n in [0u8, 1, 5, 9] {
        let ll = long_range_like_frame(n);
        let frame = parse_link_layer(&ll, BlePhy::Coded).unwrap().unwrap();
        assert_eq!(frame.transport, Transport::BleExtended);
        assert_eq!(frame.counter, 7);
        assert_eq!(frame.address, [0x11, 0x22, 0x33, 0x44, 0x55, 0x66]);
        assert_eq!(frame.payload.len(), 3 + 25 * usize::from(n));
        assert_eq!(&frame.payload[..3], &[0xF0, 0x19, n]);
        assert_eq!(frame.crc_ok, Some(true));
        assert_eq!(frame.phy, Some(BlePhy::Coded));
    }
}

#[test]
fn a_pack_that_claims_too_much_is_an_error() {
    let mut ll = long_range_like_frame(5);
    ll[5 + 2 + 1 + 1 + 8 + 6 + 2] = 10; // count byte
    assert_eq!(
        parse_link_layer(&ll, BlePhy::Coded),
        Err(TransportError::BadPackHeader { field: "message count", value: 10 })
    );
    let mut ll = long_range_like_frame(5);
    ll[5 + 2 + 1 + 1 + 8 + 6] = 0xF3; // type byte: still a pack (high nibble F)
    assert!(parse_link_layer(&ll, BlePhy::Coded).unwrap().is_some());
    ll[5 + 2 + 1 + 1 + 8 + 6] = 0x10; // a Location message, not a pack
    assert_eq!(
        parse_link_layer(&ll, BlePhy::Coded),
        Err(TransportError::BadPackHeader { field: "message type", value: 0x10 })
    );
}

#[test]
fn extended_header_fields_and_acad_are_skipped() {
    let pack = sample_pack(2, 3);
    let fields = ExtendedHeaderFields {
        target_address: Some([1, 2, 3, 4, 5, 6]),
        cte_info: Some(0x21),
        aux_ptr: Some([7, 8, 9]),
        sync_info: Some([0xAB; 18]),
        tx_power: Some(-20),
        acad: &[0x03, 0xFF, 0x01, 0x02],
    };
    for phy in [BlePhy::Le1M, BlePhy::Le2M, BlePhy::Coded] {
        let mut out = [0u8; 300];
        let len = build_extended(phy, [9, 8, 7, 6, 5, 4], 0x5123, &fields, 42, &pack, &mut out).unwrap();
        let frame = parse_link_layer(&out[..len], phy).unwrap().unwrap();
        assert_eq!(frame.payload, &pack[..]);
        assert_eq!(frame.counter, 42);
        assert_eq!(frame.address, [9, 8, 7, 6, 5, 4]);
        assert_eq!(frame.crc_ok, Some(true));
        let packet = parse_packet(&out[..len], phy).unwrap();
        let (header, _) = parse_extended_payload(packet.payload).unwrap();
        assert_eq!(header.target_address, fields.target_address);
        assert_eq!(header.cte_info, fields.cte_info);
        assert_eq!(header.adi, Some(0x5123));
        assert_eq!(header.aux_ptr, fields.aux_ptr);
        assert_eq!(header.sync_info, fields.sync_info);
        assert_eq!(header.tx_power, fields.tx_power);
        assert_eq!(header.acad, fields.acad);
    }
}

#[test]
fn the_caller_says_the_phy() {
    // The same bytes read as 1M put the CI byte in the PDU header: the
    // PDU type becomes 0 (ADV_IND) and the frame does not parse as ODID.
    let ll = long_range_like_frame(1);
    assert_ne!(parse_link_layer(&ll, BlePhy::Le1M).ok().flatten().map(|f| f.transport), Some(Transport::BleExtended));
}

#[test]
fn builders_refuse_what_does_not_fit() {
    let mut out = [0u8; 400];
    let big_acad = [0u8; 60];
    let fields = ExtendedHeaderFields { acad: &big_acad, ..Default::default() };
    assert_eq!(
        build_extended(BlePhy::Le1M, [0; 6], 0, &fields, 0, &sample_pack(1, 0), &mut out),
        Err(TransportError::BadLength { field: "extended header length", value: 69, max: 63 })
    );
    let fields = ExtendedHeaderFields { sync_info: Some([0; 18]), ..Default::default() };
    assert!(matches!(
        build_extended(BlePhy::Le1M, [0; 6], 0, &fields, 0, &sample_pack(9, 0), &mut out),
        Err(TransportError::BadLength { field: "AUX_ADV_IND PDU length", .. })
    ));
    let mut bad = sample_pack(2, 0);
    bad.push(0);
    assert!(matches!(
        build_extended(BlePhy::Le1M, [0; 6], 0, &ExtendedHeaderFields::default(), 0, &bad, &mut out),
        Err(TransportError::BadLength { .. })
    ));
}

/// TargetA, CTEInfo, AuxPtr, SyncInfo, TxPower, ACAD.
type OptionalFields = (Option<[u8; 6]>, Option<u8>, Option<[u8; 3]>, Option<[u8; 18]>, Option<i8>, Vec<u8>);

fn arb_fields() -> impl Strategy<Value = OptionalFields> {
    (
        proptest::option::of(any::<[u8; 6]>()),
        proptest::option::of(any::<u8>()),
        proptest::option::of(any::<[u8; 3]>()),
        proptest::option::of(any::<[u8; 18]>()),
        proptest::option::of(any::<i8>()),
        proptest::collection::vec(any::<u8>(), 0..30),
    )
}

fn arb_pack() -> impl Strategy<Value = Vec<u8>> {
    (1usize..=9, any::<u8>()).prop_flat_map(|(n, version)| {
        proptest::collection::vec(any::<u8>(), n * MESSAGE_SIZE).prop_map(move |messages| {
            let mut pack = vec![0xF0 | (version & 0x0F), 0x19, n as u8];
            pack.extend_from_slice(&messages);
            pack
        })
    })
}

fn arb_phy() -> impl Strategy<Value = BlePhy> {
    prop_oneof![Just(BlePhy::Le1M), Just(BlePhy::Le2M), Just(BlePhy::Coded)]
}

proptest! {
    #[test]
    fn lean_extended_header_agrees(
        head in any::<u8>(),
        flags in any::<u8>(),
        rest in proptest::collection::vec(any::<u8>(), 0..80),
    ) {
        // The Remote ID path's reading of the extended header gives what
        // the full parser gives, errors included.
        for cut in [0, 1, 2, rest.len() + 2] {
            let mut payload = vec![head, flags];
            payload.extend_from_slice(&rest);
            payload.truncate(cut);
            prop_assert_eq!(
                extended_adv_address_and_data(&payload),
                parse_extended_payload(&payload).map(|(header, adv_data)| (header.adv_address, adv_data))
            );
        }
    }

    #[test]
    fn crc_implementations_agree(init in 0u32..0x100_0000, data in proptest::collection::vec(any::<u8>(), 0..300)) {
        prop_assert_eq!(crc24(init, &data), crc24_reflected(init, &data));
        prop_assert_eq!(crc24(init, &data), crc24_lfsr(init, &data));
    }

    #[test]
    fn arbitrary_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..400), phy in arb_phy()) {
        let _ = parse_link_layer(&bytes, phy);
        let _ = parse_packet(&bytes, phy);
        let _ = parse_extended_payload(&bytes);
        let _ = find_open_drone_id_service_data(&bytes);
        // Also behind a real header, so the deep paths run.
        for header in [[0xd6, 0xbe, 0x89, 0x8e, 0x42], [0xd6, 0xbe, 0x89, 0x8e, 0x07]] {
            let mut ll = header.to_vec();
            ll.extend_from_slice(&bytes);
            let _ = parse_link_layer(&ll, BlePhy::Le1M);
        }
    }

    #[test]
    fn legacy_round_trip(address in any::<[u8; 6]>(), counter in any::<u8>(), message in any::<[u8; 25]>()) {
        let mut out = [0u8; 46];
        let len = build_legacy(address, counter, &message, &mut out).unwrap();
        let frame = parse_link_layer(&out[..len], BlePhy::Le1M).unwrap().unwrap();
        prop_assert_eq!(frame.transport, Transport::BleLegacy);
        prop_assert_eq!(frame.address, address);
        prop_assert_eq!(frame.counter, counter);
        prop_assert_eq!(frame.payload, &message[..]);
        prop_assert_eq!(frame.crc_ok, Some(true));
    }

    #[test]
    fn extended_round_trip(
        phy in arb_phy(),
        address in any::<[u8; 6]>(),
        adi in any::<u16>(),
        (target_address, cte_info, aux_ptr, sync_info, tx_power, acad) in arb_fields(),
        counter in any::<u8>(),
        pack in arb_pack(),
    ) {
        let fields = ExtendedHeaderFields { target_address, cte_info, aux_ptr, sync_info, tx_power, acad: &acad };
        let mut out = [0u8; 300];
        match build_extended(phy, address, adi, &fields, counter, &pack, &mut out) {
            Ok(len) => {
                let frame = parse_link_layer(&out[..len], phy).unwrap().unwrap();
                prop_assert_eq!(frame.transport, Transport::BleExtended);
                prop_assert_eq!(frame.address, address);
                prop_assert_eq!(frame.counter, counter);
                prop_assert_eq!(frame.payload, &pack[..]);
                prop_assert_eq!(frame.crc_ok, Some(true));
                let packet = parse_packet(&out[..len], phy).unwrap();
                let (header, _) = parse_extended_payload(packet.payload).unwrap();
                prop_assert_eq!(header.adi, Some(adi));
                prop_assert_eq!(header.target_address, target_address);
                prop_assert_eq!(header.cte_info, cte_info);
                prop_assert_eq!(header.aux_ptr, aux_ptr);
                prop_assert_eq!(header.sync_info, sync_info);
                prop_assert_eq!(header.tx_power, tx_power);
                prop_assert_eq!(header.acad, &acad[..]);
            }
            // Too many optional bytes for a 63-byte header or a 255-byte PDU.
            Err(TransportError::BadLength { .. }) => {}
            Err(other) => prop_assert!(false, "unexpected {:?}", other),
        }
    }

    #[test]
    fn mutated_frames_never_panic(phy in arb_phy(), pack in arb_pack(), position in any::<prop::sample::Index>(), value in any::<u8>()) {
        let mut out = [0u8; 300];
        let len = build_extended(phy, [1, 2, 3, 4, 5, 6], 7, &ExtendedHeaderFields::default(), 8, &pack, &mut out).unwrap();
        let frame = &out[..len];
        for cut in 0..=len {
            let _ = parse_link_layer(&frame[..cut], phy);
        }
        // Flip the PDU length, the extended header length, the AD length,
        // the pack count, and one random byte.
        let ci = usize::from(phy.is_coded());
        let ad_length = 6 + ci + 1 + 9;
        let length_bytes = [5 + ci, 6 + ci, ad_length, ad_length + 8];
        for index in length_bytes.into_iter().chain([position.index(len)]) {
            let mut mutated = frame.to_vec();
            mutated[index] = value;
            let _ = parse_link_layer(&mutated, phy);
            let _ = parse_link_layer(&mutated, BlePhy::Le1M);
        }
    }
}
