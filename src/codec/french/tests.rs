extern crate std;

use super::*;
use proptest::prelude::*;
use std::vec::Vec;

fn hex(s: &str) -> Vec<u8> {
    let s: std::string::String = s.chars().filter(|c| !c.is_whitespace()).collect();
    (0..s.len()).step_by(2).map(|i| u8::from_str_radix(&s[i..i + 2], 16).unwrap()).collect()
}

/// The reference builder's conversion: `trunc(1e5·deg + 0.5)` (x86-64).
fn reference_raw(degrees: f64) -> i32 {
    (degrees * 1e5 + 0.5).trunc() as i32
}

/// `../shared/design/C_API.md`, French test vector A (x86-64 output of `frdid_build`).
#[test]
fn reference_vector_a() {
    let mut expected = hex("010101 021E");
    expected.extend_from_slice(&b"XXXFR1234567890ABCDEFGHIJKLMNOP"[..30]);
    expected.extend_from_slice(&hex("030E"));
    expected.extend_from_slice(b"1596F3Q4R7ABCD");
    expected.extend_from_slice(&hex(
        "0404004A8D4D 050400038048 06020078 0702002D 0804004A8D4C 090400038048 0A010C 0B02010E",
    ));
    assert_eq!(expected.len(), 90);
    let beacon = FrenchRemoteId {
        version: Some(1),
        french_id: Some(FrenchId::from_text(b"XXXFR1234567890ABCDEFGHIJKLMNOP")),
        ansi_cta2063_id: Some(b"1596F3Q4R7ABCD"),
        latitude: Some(Latitude::try_new("latitude", reference_raw(48.858370)).unwrap()),
        longitude: Some(Longitude::try_new("longitude", reference_raw(2.294481)).unwrap()),
        altitude_m: Some(120),
        height_m: Some(45),
        takeoff_latitude: Some(Latitude::from_degrees("takeoff_latitude", 48.85836).unwrap()),
        takeoff_longitude: Some(Longitude::from_degrees("takeoff_longitude", 2.29448).unwrap()),
        speed_m_s: Some(12),
        course: Some(Course::try_new(270).unwrap()),
        unknown: UnknownTlvs::NONE,
    };
    let mut out = [0u8; 128];
    let n = beacon.encode(&mut out).unwrap();
    assert_eq!(&out[..n], &expected[..]);
    let decoded = FrenchRemoteId::decode(&expected).unwrap();
    assert_eq!(decoded, FrenchRemoteId { unknown: UnknownTlvs { area: &expected }, ..beacon });
    assert_eq!(decoded.french_id.unwrap().manufacturer(), b"XXX");
    assert_eq!(decoded.french_id.unwrap().model(), b"FR1");
    assert_eq!(decoded.latitude.unwrap().degrees(), 48.85837);
    // The reference's 40-byte buffer: ours refuses before writing.
    assert_eq!(beacon.encode(&mut out[..40]), Err(FrenchError::BufferTooSmall { needed: 90, have: 40 }));
}

/// Vectors B and C: the reference's rounding toward zero of negative
/// values, its low 16 bits of 70000, its omissions.
#[test]
fn reference_vectors_b_and_c() {
    let b = hex("01 01 01 04 04 FF CC 51 FF 05 04 00 E6 BA 22 07 02 FF FB");
    let decoded = FrenchRemoteId::decode(&b).unwrap();
    assert_eq!(decoded.latitude.unwrap().raw(), reference_raw(-33.868820));
    assert_eq!(decoded.latitude.unwrap().raw(), -3_386_881);
    // Rounded to the nearest, −33.868820° is −3386882: the reference is one unit off.
    assert_eq!(Latitude::from_degrees("latitude", -33.868820).unwrap().raw(), -3_386_882);
    assert_eq!(decoded.longitude.unwrap().raw(), reference_raw(151.209296));
    assert_eq!((decoded.altitude_m, decoded.height_m, decoded.speed_m_s, decoded.course), (None, Some(-5), None, None));
    let mut out = [0u8; 128];
    let n = decoded.encode(&mut out).unwrap();
    assert_eq!(&out[..n], &b[..]);

    let mut c = hex("01 01 01 02 1E 46 52");
    c.extend_from_slice(&[0; 28]);
    c.extend_from_slice(&hex(
        "03 00 04 04 00 00 00 00 05 04 00 00 00 00 06 02 FC 17 07 02 11 70 08 04 FF ED 29 79 09 04 FF FF FF FF 0A 01 FE 0B 02 00 00",
    ));
    assert_eq!(c.len(), 76);
    let decoded = FrenchRemoteId::decode(&c).unwrap();
    assert_eq!(decoded.french_id.unwrap().text(), b"FR");
    assert_eq!(decoded.ansi_cta2063_id, Some(&b""[..]));
    assert_eq!(decoded.altitude_m, Some(-1001));
    assert_eq!(decoded.height_m, Some(0x1170)); // 70000's low 16 bits
    assert_eq!(decoded.takeoff_latitude.unwrap().raw(), reference_raw(-12.345675));
    assert_eq!(decoded.takeoff_longitude.unwrap().raw(), -1);
    assert_eq!((decoded.speed_m_s, decoded.course.map(Course::degrees)), (Some(0xFE), Some(0)));
    let n = decoded.encode(&mut out).unwrap();
    assert_eq!(&out[..n], &c[..]);
}

#[test]
fn as_f3411_messages() {
    let mut tlvs = hex("010101 030E");
    tlvs.extend_from_slice(b"1596F3Q4R7ABCD");
    tlvs.extend_from_slice(&hex(
        "0404004A8D4D 050400038048 06020078 0702002D 0804004A8D4C 090400038048 0A010C 0B02010E",
    ));
    let f3411 = FrenchRemoteId::decode(&tlvs).unwrap().as_f3411();
    let basic = f3411.basic_id.unwrap();
    assert_eq!((basic.id_type(), basic.uas_id_text()), (IdType::SERIAL_NUMBER, &b"1596F3Q4R7ABCD"[..]));
    let location = f3411.location.unwrap();
    assert_eq!((location.latitude().degrees(), location.longitude().degrees()), (48.85837, 2.29448));
    assert_eq!(location.height().metres(), Some(45.0));
    assert_eq!(location.speed_horizontal().metres_per_second(), Some(12.0));
    assert_eq!(location.direction().degrees(), Some(270.0));
    let system = f3411.system.unwrap();
    assert_eq!((system.operator_latitude().degrees(), system.operator_longitude().degrees()), (48.85836, 2.29448));
    assert_eq!(system.operator_location_type(), OperatorLocationType::TAKEOFF);
    assert_eq!(f3411.messages().count(), 3);
    assert_eq!(FrenchRemoteId::default().as_f3411().messages().count(), 0);
}

#[test]
fn errors_name_the_field() {
    assert_eq!(
        FrenchRemoteId::decode(&hex("04 04 00 89 54 41")),
        Err(FrenchError::OutOfRange { field: "latitude", value: 9_000_001, min: -9_000_000, max: 9_000_000 })
    );
    assert_eq!(
        FrenchRemoteId::decode(&hex("09 04 FE EA A2 FF")),
        Err(FrenchError::OutOfRange {
            field: "takeoff_longitude",
            value: -18_177_281,
            min: -18_000_000,
            max: 18_000_000
        })
    );
    assert_eq!(
        FrenchRemoteId::decode(&hex("0B 02 01 68")),
        Err(FrenchError::OutOfRange { field: "true_course", value: 360, min: 0, max: 359 })
    );
    assert_eq!(
        FrenchRemoteId::decode(&hex("06 01 00")),
        Err(FrenchError::BadLength { field: "altitude", kind: 6, length: 1, expected: 2 })
    );
    assert_eq!(FrenchRemoteId::decode(&hex("01 01 02")), Err(FrenchError::UnsupportedVersion { version: 2 }));
    assert_eq!(
        FrenchRemoteId::decode(&hex("0A 01 05 0A 01 06")),
        Err(FrenchError::Duplicate { field: "horizontal_speed", kind: 10 })
    );
    assert_eq!(FrenchRemoteId::decode(&hex("02 1E 41")), Err(FrenchError::Truncated { kind: 2, needed: 30, have: 1 }));
    assert_eq!(FrenchRemoteId::decode(&hex("07")), Err(FrenchError::Truncated { kind: 7, needed: 1, have: 0 }));
    assert!(Latitude::from_degrees("latitude", f64::NAN).is_err());
    assert!(Longitude::from_degrees("longitude", 180.000_01).is_err());
}

#[test]
fn unknown_tlvs_are_kept_as_bytes() {
    let tlvs = hex("01 01 01 20 03 AA BB CC 0A 01 07 FF 00");
    let decoded = FrenchRemoteId::decode(&tlvs).unwrap();
    let unknown: Vec<(u8, &[u8])> = decoded.unknown.iter().collect();
    assert_eq!(unknown, [(0x20, &[0xAA, 0xBB, 0xCC][..]), (0xFF, &[][..])]);
    let mut out = [0u8; 64];
    let n = decoded.encode(&mut out).unwrap();
    assert_eq!(&out[..n], &hex("01 01 01 0A 01 07 20 03 AA BB CC FF 00")[..]);
}

fn arb_beacon() -> impl Strategy<Value = (FrenchRemoteId<'static>, Vec<u8>)> {
    (
        (
            proptest::option::of(Just(1u8)),
            proptest::option::of(any::<[u8; 30]>()),
            proptest::option::of(proptest::collection::vec(any::<u8>(), 0..=255)),
        ),
        (proptest::option::of(-MAX_LATITUDE..=MAX_LATITUDE), proptest::option::of(-MAX_LONGITUDE..=MAX_LONGITUDE)),
        (proptest::option::of(any::<i16>()), proptest::option::of(any::<i16>())),
        (proptest::option::of(-MAX_LATITUDE..=MAX_LATITUDE), proptest::option::of(-MAX_LONGITUDE..=MAX_LONGITUDE)),
        (proptest::option::of(any::<u8>()), proptest::option::of(0u16..=MAX_COURSE)),
    )
        .prop_map(|((version, id, ansi), (lat, lon), (alt, height), (tlat, tlon), (speed, course))| {
            let ansi: Option<&'static [u8]> = ansi.map(|a| &*Vec::leak(a));
            let beacon = FrenchRemoteId {
                version,
                french_id: id.map(FrenchId),
                ansi_cta2063_id: ansi,
                latitude: lat.map(|v| Latitude::try_new("latitude", v).unwrap()),
                longitude: lon.map(|v| Longitude::try_new("longitude", v).unwrap()),
                altitude_m: alt,
                height_m: height,
                takeoff_latitude: tlat.map(|v| Latitude::try_new("takeoff_latitude", v).unwrap()),
                takeoff_longitude: tlon.map(|v| Longitude::try_new("takeoff_longitude", v).unwrap()),
                speed_m_s: speed,
                course: course.map(|v| Course::try_new(v).unwrap()),
                unknown: UnknownTlvs::NONE,
            };
            let mut out = std::vec![0u8; beacon.encoded_len()];
            beacon.encode(&mut out).unwrap();
            (beacon, out)
        })
}

proptest! {
    #[test]
    fn encode_decode_round_trip((beacon, bytes) in arb_beacon()) {
        let decoded = FrenchRemoteId::decode(&bytes).unwrap();
        prop_assert_eq!(FrenchRemoteId { unknown: UnknownTlvs::NONE, ..decoded }, beacon);
        prop_assert!(decoded.unknown.is_empty());
        let mut again = std::vec![0u8; decoded.encoded_len()];
        decoded.encode(&mut again).unwrap();
        prop_assert_eq!(again, bytes);
    }

    #[test]
    fn arbitrary_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..300)) {
        if let Ok(decoded) = FrenchRemoteId::decode(&bytes) {
            let mut out = std::vec![0u8; decoded.encoded_len()];
            let n = decoded.encode(&mut out).unwrap();
            // Whatever decodes re-encodes to something that decodes the same.
            let again = FrenchRemoteId::decode(&out[..n]).unwrap();
            prop_assert_eq!(FrenchRemoteId { unknown: UnknownTlvs::NONE, ..again }, FrenchRemoteId { unknown: UnknownTlvs::NONE, ..decoded });
        }
    }

    #[test]
    fn degrees_round_to_the_nearest(raw in -MAX_LATITUDE..=MAX_LATITUDE) {
        let degrees = f64::from(raw) / 1e5;
        prop_assert_eq!(Latitude::from_degrees("latitude", degrees).unwrap().raw(), raw);
    }
}
