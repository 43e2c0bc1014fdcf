use super::values::round_half_away;
use super::*;
use proptest::prelude::*;

#[test]
fn crc_check_value() {
    // The catalogue check value of CRC-16/CCITT-FALSE.
    assert_eq!(crc16_ccitt_false(b"123456789"), 0x29B1);
    assert_eq!(crc16_ccitt_false(b""), 0xFFFF);
    let mut id = [0u8; 20];
    id[..9].copy_from_slice(b"123456789");
    // Padding counts: the 20-byte check differs from the 9-byte one.
    assert_ne!(uas_id_check(&id), 0x29B1);
}

#[test]
fn known_bytes() {
    // Candidate 2, 0.35 m, 1.9 m / 3.5 m error, Δt = 100 ms,
    // Location TimeStamp 12345 (0x3039), check 0xBEEF.
    let body = ExtensionBody {
        candidate: Candidate::Two,
        airframe_size: Some(AirframeSize::from_metres(0.35).unwrap()),
        horizontal_error: Some(PositionError::from_metres(1.9).unwrap()),
        vertical_error: Some(PositionError::from_metres(3.5).unwrap()),
        interval: Some(BroadcastInterval::from_seconds(0.1).unwrap()),
        location_timestamp: 12345,
        uas_id_check: 0xBEEF,
        reserved_flag: false,
        reserved: [0; 8],
    };
    let bytes = body.encode();
    // byte 4 = version 1 | candidate 2 << 4 | actual << 6 = 0x61.
    // 35 cm = 0x0023; 1900 mm = 0x076C; 3500 mm = 0x0DAC;
    // 0.1 s = 800 units = 0x0320.
    assert_eq!(
        bytes,
        [0x61, 0x23, 0x00, 0x6C, 0x07, 0xAC, 0x0D, 0x20, 0x03, 0x39, 0x30, 0xEF, 0xBE, 0, 0, 0, 0, 0, 0, 0, 0]
    );
    assert_eq!(ExtensionBody::decode(&bytes), Ok(body));
}

#[test]
fn unknowns_are_ffff() {
    let bytes = ExtensionBody::new(Candidate::One).encode();
    assert_eq!(bytes[0], 0x11);
    // Message bytes 5–14 (body 1–10): size, errors, Δt, timestamp.
    assert!(bytes[1..11].iter().all(|&b| b == 0xFF));
    assert_eq!(&bytes[11..], &[0; 10]);
}

#[test]
fn decode_errors() {
    let good = ExtensionBody::new(Candidate::Three).encode();
    for version in (0..16u8).filter(|&v| v != 1) {
        let mut b = good;
        b[0] = (b[0] & 0xF0) | version;
        assert_eq!(ExtensionBody::decode(&b), Err(ExtensionError::UnknownVersion { version }));
    }
    let mut b = good;
    b[0] = 0x41; // candidate 0, actual
    assert_eq!(ExtensionBody::decode(&b), Err(ExtensionError::ReservedCandidate));
    let mut b = good;
    b[0] = 0x31; // candidate 3, upper bound
    assert_eq!(
        ExtensionBody::decode(&b),
        Err(ExtensionError::Inconsistent {
            candidate: 3,
            airframe_kind: AirframeKind::UpperBound,
            expected: AirframeKind::Actual
        })
    );
    let mut b = ExtensionBody::new(Candidate::One).encode();
    b[0] = 0x51; // candidate 1, actual
    assert!(matches!(ExtensionBody::decode(&b), Err(ExtensionError::Inconsistent { candidate: 1, .. })));
    let mut b = good;
    b[7] = 0;
    b[8] = 0;
    assert_eq!(ExtensionBody::decode(&b), Err(ExtensionError::ReservedInterval));
}

#[test]
fn reserved_content_is_kept() {
    let mut b = ExtensionBody::new(Candidate::Two).encode();
    b[0] |= 0x80;
    b[13..].copy_from_slice(&[1, 2, 3, 4, 5, 6, 7, 8]);
    let body = ExtensionBody::decode(&b).unwrap();
    assert!(body.reserved_flag);
    assert_eq!(body.reserved, [1, 2, 3, 4, 5, 6, 7, 8]);
    assert_eq!(body.encode(), b);
}

#[test]
fn metres_rounding_and_limits() {
    let m = |x| AirframeSize::from_metres(x).map(AirframeSize::cm);
    assert_eq!(m(0.0), Ok(0));
    assert_eq!(m(-0.0), Ok(0));
    assert_eq!(m(0.004_999), Ok(0));
    assert_eq!(m(0.005), Ok(1)); // 0.005 * 100 = 0.5 exactly in f64: half away from zero
    assert_eq!(m(655.34), Ok(65534));
    assert_eq!(m(655.344), Ok(65534));
    assert!(m(655.345).is_err()); // would round to the "unknown" code
    assert!(m(655.35).is_err());
    assert!(m(-0.001).is_err());
    assert!(m(f64::NAN).is_err());
    assert!(m(f64::INFINITY).is_err());
    assert!(m(f64::NEG_INFINITY).is_err());
    assert_eq!(
        AirframeSize::from_metres(700.0),
        Err(ExtensionError::OutOfRange { field: "airframe_size", value: 700.0, min: 0.0, max: 655.34 })
    );
    // The classic (x + 0.5) trap: 0.49999999999999994 must round down.
    assert_eq!(round_half_away(0.499_999_999_999_999_94), 0);
    assert_eq!(round_half_away(2.5), 3);

    let p = |x| PositionError::from_metres(x).map(PositionError::mm);
    assert_eq!(p(65.534), Ok(65534));
    assert!(p(65.535).is_err());
    assert!(p(100.0).is_err());
    assert_eq!(p(1.0), Ok(1000));
}

#[test]
fn interval_rounding_and_limits() {
    let i = |x| BroadcastInterval::from_seconds(x).map(BroadcastInterval::units);
    assert_eq!(i(0.000_125), Ok(1)); // 5G NR sidelink
    assert_eq!(i(5.0), Ok(40000)); // LoRa
    assert_eq!(i(8.191_75), Ok(65534));
    assert!(i(8.2).is_err());
    assert!(i(0.0).is_err());
    assert!(i(0.000_062_4).is_err()); // rounds to the reserved code 0
    assert_eq!(i(0.000_062_5), Ok(1)); // exactly half a unit: away from zero
    assert_eq!(i(0.016), Ok(128)); // Wi-Fi SSID
    assert_eq!(
        BroadcastInterval::from_units(0),
        Err(ExtensionError::RawOutOfRange { field: "interval", raw: 0, min: 1, max: 65534 })
    );
    assert!(BroadcastInterval::from_units(0xFFFF).is_err());
    assert!(AirframeSize::from_cm(0xFFFF).is_err());
    assert!(PositionError::from_mm(0xFFFF).is_err());
    // Resolution argument of the spec: worst rounding is half a unit.
    assert_eq!(0.5 / f64::from(BroadcastInterval::UNITS_PER_SECOND), 62.5e-6);
}

#[test]
fn candidate_rules() {
    assert_eq!(Candidate::One.airframe_kind(), AirframeKind::UpperBound);
    assert_eq!(Candidate::Two.airframe_kind(), AirframeKind::Actual);
    assert_eq!(Candidate::Three.airframe_kind(), AirframeKind::Actual);
    assert!(Candidate::Three.declares_track());
    assert!(!Candidate::Two.declares_track());
    assert_eq!(Candidate::from_code(0), Err(ExtensionError::ReservedCandidate));
    assert_eq!(Candidate::from_code(4), Err(ExtensionError::ReservedCandidate));
}

fn candidate() -> impl Strategy<Value = Candidate> {
    prop_oneof![Just(Candidate::One), Just(Candidate::Two), Just(Candidate::Three)]
}

fn body() -> impl Strategy<Value = ExtensionBody> {
    (
        candidate(),
        proptest::option::of(0..=AirframeSize::MAX_CM),
        proptest::option::of(0..=PositionError::MAX_MM),
        proptest::option::of(0..=PositionError::MAX_MM),
        proptest::option::of(1..=BroadcastInterval::MAX_UNITS),
        any::<u16>(),
        any::<u16>(),
        any::<bool>(),
        any::<[u8; 8]>(),
    )
        .prop_map(|(c, a, h, v, i, ts, crc, flag, reserved)| ExtensionBody {
            candidate: c,
            airframe_size: a.map(|x| AirframeSize::from_cm(x).unwrap()),
            horizontal_error: h.map(|x| PositionError::from_mm(x).unwrap()),
            vertical_error: v.map(|x| PositionError::from_mm(x).unwrap()),
            interval: i.map(|x| BroadcastInterval::from_units(x).unwrap()),
            location_timestamp: ts,
            uas_id_check: crc,
            reserved_flag: flag,
            reserved,
        })
}

proptest! {
    #[test]
    fn value_round_trip(b in body()) {
        prop_assert_eq!(ExtensionBody::decode(&b.encode()), Ok(b));
    }

    #[test]
    fn canonical_bytes_round_trip(b in body()) {
        // Every valid byte string is canonical: decode then encode gives it back.
        let bytes = b.encode();
        let again = ExtensionBody::decode(&bytes).unwrap().encode();
        prop_assert_eq!(again, bytes);
    }

    #[test]
    fn arbitrary_bytes_never_panic(bytes in any::<[u8; BODY_LEN]>()) {
        if let Ok(b) = ExtensionBody::decode(&bytes) {
            // Nothing is lost: reserved content is kept.
            prop_assert_eq!(b.encode(), bytes);
        }
    }

    #[test]
    fn arbitrary_bytes_with_valid_header(mut bytes in any::<[u8; BODY_LEN]>(), c in candidate()) {
        bytes[0] = (bytes[0] & 0x80) | 1 | (c.code() << 4) | ((c.airframe_kind() as u8) << 6);
        match ExtensionBody::decode(&bytes) {
            Ok(b) => prop_assert_eq!(b.encode(), bytes),
            Err(e) => prop_assert_eq!(e, ExtensionError::ReservedInterval),
        }
    }

    #[test]
    fn metres_round_trip(cm in 0..=AirframeSize::MAX_CM, mm in 0..=PositionError::MAX_MM,
                         units in 1..=BroadcastInterval::MAX_UNITS) {
        let a = AirframeSize::from_cm(cm).unwrap();
        prop_assert_eq!(AirframeSize::from_metres(a.metres()), Ok(a));
        let p = PositionError::from_mm(mm).unwrap();
        prop_assert_eq!(PositionError::from_metres(p.metres()), Ok(p));
        let i = BroadcastInterval::from_units(units).unwrap();
        prop_assert_eq!(BroadcastInterval::from_seconds(i.seconds()), Ok(i));
    }

    #[test]
    fn from_metres_never_panics(x in any::<f64>()) {
        let _ = AirframeSize::from_metres(x);
        let _ = PositionError::from_metres(x);
        let _ = BroadcastInterval::from_seconds(x);
    }

    #[test]
    fn rounding_error_is_at_most_half_a_unit(x in 0.0..655.34f64) {
        let a = AirframeSize::from_metres(x).unwrap();
        prop_assert!((a.metres() - x).abs() <= 0.005 + 1e-12);
    }
}

#[cfg(feature = "serde")]
#[test]
fn serde_shape() {
    let mut b = ExtensionBody::new(Candidate::One);
    b.airframe_size = Some(AirframeSize::from_metres(7.5).unwrap());
    b.interval = Some(BroadcastInterval::from_seconds(0.02).unwrap());
    b.location_timestamp = 100;
    let json = serde_json::to_value(b).unwrap();
    assert_eq!(
        json,
        serde_json::json!({
            "version": 1, "candidate": 1, "airframe_kind": "upper_bound",
            "airframe_size_m": 7.5, "horizontal_error_m": null, "vertical_error_m": null,
            "interval_s": 0.02, "location_timestamp": 100, "uas_id_check": 0,
            "reserved_flag": false, "reserved": [0, 0, 0, 0, 0, 0, 0, 0]
        })
    );
    let back: ExtensionBody = serde_json::from_value(json).unwrap();
    assert_eq!(back, b);
    let bad = serde_json::json!({
        "version": 1, "candidate": 2, "airframe_kind": "upper_bound",
        "airframe_size_m": null, "horizontal_error_m": null, "vertical_error_m": null,
        "interval_s": null, "location_timestamp": null, "uas_id_check": 0,
        "reserved_flag": false, "reserved": [0, 0, 0, 0, 0, 0, 0, 0]
    });
    assert!(serde_json::from_value::<ExtensionBody>(bad).is_err());
}

#[cfg(feature = "serde")]
proptest! {
    #[test]
    fn serde_round_trip(b in body()) {
        let json = serde_json::to_string(&b).unwrap();
        let back: ExtensionBody = serde_json::from_str(&json).unwrap();
        prop_assert_eq!(back, b);
    }
}
