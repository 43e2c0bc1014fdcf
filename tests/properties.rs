//! Properties beyond the unit tests in `src/`:
//!
//! - decode ∘ encode = id on typed values of every message, built from
//!   random raw fields and from random physical values via the constructors;
//! - the physical constructors round as `spec/README.md` says: the decoded
//!   value is within half a step of the input (area radius: truncated);
//! - encode ∘ decode = id on canonical bytes (what a conforming encoder
//!   sends), and the JSON view of a message is a fixed point after one trip;
//! - no panic, and consistent answers, on arbitrary bytes of any length
//!   through `ridx::decode` and `MessagePack::decode` in both modes.

use proptest::prelude::*;
use ridx::pack::{MessagePack, PackMode};
use ridx::wire::FieldSpec;
use ridx::*;
use ridx::{LocationReserved, SystemReserved};

fn version() -> impl Strategy<Value = ProtocolVersion> {
    (0u8..=2).prop_map(|v| ProtocolVersion::new(v).unwrap())
}

// ---- typed values from raw fields ----

fn basic_id_raw() -> impl Strategy<Value = Message> {
    (version(), 0u8..16, 0u8..16, any::<[u8; 20]>(), any::<[u8; 3]>()).prop_map(|(v, id, ua, uas_id, reserved)| {
        BasicId::default()
            .with_protocol_version(v)
            .with_id_type(IdType::new(id).unwrap())
            .with_ua_type(UaType::new(ua).unwrap())
            .with_uas_id(UasId(uas_id))
            .with_reserved(reserved)
            .into()
    })
}

fn location_raw() -> impl Strategy<Value = Message> {
    let flags = (version(), 0u8..16, 0u8..2, any::<(u8, bool)>(), any::<(u8, bool)>(), any::<i8>());
    let position = (any::<i32>(), any::<i32>(), any::<u16>(), any::<u16>(), any::<u16>());
    let accuracy = (0u8..16, 0u8..16, 0u8..16, 0u8..16, 0u8..16, any::<u16>());
    let reserved = (any::<bool>(), 0u8..16, any::<u8>());
    (flags, position, accuracy, reserved).prop_map(
        |((v, status, height_type, dir, speed, vs), (lat, lon, baro, geo, height), acc, (flag, nibble, byte))| {
            Location::default()
                .with_protocol_version(v)
                .with_status(Status::new(status).unwrap())
                .with_height_type(HeightType::new(height_type).unwrap())
                .with_direction(Direction::from_raw(dir.0, dir.1))
                .with_speed_horizontal(HorizontalSpeed::from_raw(speed.0, speed.1))
                .with_speed_vertical(VerticalSpeed::from_raw(vs))
                .with_latitude(Angle::from_raw(lat))
                .with_longitude(Angle::from_raw(lon))
                .with_altitude_baro(Altitude::from_raw(baro))
                .with_altitude_geo(Altitude::from_raw(geo))
                .with_height(Altitude::from_raw(height))
                .with_horiz_accuracy(HorizontalAccuracy::new(acc.0).unwrap())
                .with_vert_accuracy(VerticalAccuracy::new(acc.1).unwrap())
                .with_baro_accuracy(VerticalAccuracy::new(acc.2).unwrap())
                .with_speed_accuracy(SpeedAccuracy::new(acc.3).unwrap())
                .with_ts_accuracy(TimestampAccuracy::new(acc.4).unwrap())
                .with_timestamp(TenthsAfterHour::from_raw(acc.5))
                .with_reserved(LocationReserved::new(flag, nibble, byte).unwrap())
                .into()
        },
    )
}

fn auth_page() -> impl Strategy<Value = AuthPage> {
    let first = (0u8..16, any::<prop::sample::Index>(), any::<u32>(), any::<[u8; 17]>()).prop_map(
        |(last_page_index, length, timestamp, data)| {
            let max = ridx::auth::max_length(last_page_index).min(255) as usize;
            AuthPage::first(last_page_index, length.index(max + 1) as u8, Since2019(timestamp), data).unwrap()
        },
    );
    let other = (1u8..16, any::<[u8; 23]>()).prop_map(|(page, data)| AuthPage::other(page, data).unwrap());
    prop_oneof![first, other]
}

fn auth_raw() -> impl Strategy<Value = Message> {
    (version(), 0u8..16, auth_page())
        .prop_map(|(v, t, page)| Authentication::new(AuthType::new(t).unwrap(), page).with_protocol_version(v).into())
}

fn self_id_raw() -> impl Strategy<Value = Message> {
    (version(), any::<u8>(), any::<[u8; 23]>()).prop_map(|(v, t, desc)| {
        SelfId::default().with_protocol_version(v).with_desc_type(DescType::new(t).unwrap()).with_desc(desc).into()
    })
}

fn system_raw() -> impl Strategy<Value = Message> {
    let head = (version(), 0u8..4, 0u8..8, 0u8..8, any::<i32>(), any::<i32>());
    let area = (any::<u16>(), any::<u8>(), any::<u16>(), any::<u16>());
    let rest = (0u8..16, 0u8..16, any::<u16>(), any::<u32>(), any::<u8>());
    (head, area, rest).prop_map(
        |((v, olt, ct, r1, lat, lon), (count, radius, ceiling, floor), (class, category, alt, ts, r24))| {
            System::default()
                .with_protocol_version(v)
                .with_operator_location_type(OperatorLocationType::new(olt).unwrap())
                .with_classification_type(ClassificationType::new(ct).unwrap())
                .with_operator_latitude(Angle::from_raw(lat))
                .with_operator_longitude(Angle::from_raw(lon))
                .with_area_count(count)
                .with_area_radius(AreaRadius::from_raw(radius))
                .with_area_ceiling(Altitude::from_raw(ceiling))
                .with_area_floor(Altitude::from_raw(floor))
                .with_category_eu(CategoryEu::new(category).unwrap())
                .with_class_eu(ClassEu::new(class).unwrap())
                .with_operator_altitude_geo(Altitude::from_raw(alt))
                .with_timestamp(Since2019(ts))
                .with_reserved(SystemReserved::new(r1, r24).unwrap())
                .into()
        },
    )
}

fn operator_id_raw() -> impl Strategy<Value = Message> {
    (version(), any::<u8>(), any::<[u8; 20]>(), any::<[u8; 3]>()).prop_map(|(v, t, id, reserved)| {
        OperatorId::default()
            .with_protocol_version(v)
            .with_operator_id_type(OperatorIdType::new(t).unwrap())
            .with_operator_id(id)
            .with_reserved(reserved)
            .into()
    })
}

fn reserved_raw() -> impl Strategy<Value = Message> {
    (0x6u8..=0xE, version(), any::<[u8; 24]>())
        .prop_map(|(t, v, payload)| ReservedMessage::new(t, v, payload).unwrap().into())
}

fn any_raw_message() -> impl Strategy<Value = Message> {
    prop_oneof![
        basic_id_raw(),
        location_raw(),
        auth_raw(),
        self_id_raw(),
        system_raw(),
        operator_id_raw(),
        reserved_raw()
    ]
}

// ---- typed values from physical values ----

/// Physical inputs of a Location, as a sender has them.
#[derive(Debug, Clone)]
struct LocationInput {
    direction: f32,
    speed: f32,
    vertical: f32,
    latitude: f64,
    longitude: f64,
    altitudes: [f32; 3],
    seconds: f32,
    status: u8,
}

fn altitudes() -> impl Strategy<Value = [f32; 3]> {
    [-1000.0f32..=31767.5, -1000.0f32..=31767.5, -1000.0f32..=31767.5]
}

fn location_input() -> impl Strategy<Value = LocationInput> {
    (
        prop_oneof![9 => 0.0f32..=360.0, 1 => Just(361.0)],
        prop_oneof![9 => 0.0f32..=254.25, 1 => Just(255.0)],
        prop_oneof![9 => -62.0f32..=62.0, 1 => Just(63.0)],
        -90.0f64..=90.0,
        -180.0f64..=180.0,
        altitudes(),
        prop_oneof![9 => 0.0f32..=3600.0, 1 => Just(65535.0)],
        0u8..16,
    )
        .prop_map(|(direction, speed, vertical, latitude, longitude, altitudes, seconds, status)| LocationInput {
            direction,
            speed,
            vertical,
            latitude,
            longitude,
            altitudes,
            seconds,
            status,
        })
}

fn build_location(i: &LocationInput) -> Location {
    Location::default()
        .with_protocol_version(ProtocolVersion::default())
        .with_status(Status::new(i.status).unwrap())
        .with_height_type(HeightType::OVER_GROUND)
        .with_direction(Direction::from_degrees(i.direction).unwrap())
        .with_speed_horizontal(HorizontalSpeed::from_metres_per_second(i.speed).unwrap())
        .with_speed_vertical(VerticalSpeed::from_metres_per_second(i.vertical).unwrap())
        .with_latitude(Angle::latitude("latitude", i.latitude).unwrap())
        .with_longitude(Angle::longitude("longitude", i.longitude).unwrap())
        .with_altitude_baro(Altitude::from_metres("altitude_baro", i.altitudes[0]).unwrap())
        .with_altitude_geo(Altitude::from_metres("altitude_geo", i.altitudes[1]).unwrap())
        .with_height(Altitude::from_metres("height", i.altitudes[2]).unwrap())
        .with_horiz_accuracy(HorizontalAccuracy::from_metres(i.altitudes[0].abs()))
        .with_vert_accuracy(VerticalAccuracy::from_metres(i.altitudes[1].abs()))
        .with_baro_accuracy(VerticalAccuracy::METER_3)
        .with_speed_accuracy(SpeedAccuracy::from_metres_per_second(i.speed))
        .with_timestamp(TenthsAfterHour::from_seconds(i.seconds).unwrap())
        .with_ts_accuracy(TimestampAccuracy::from_seconds(i.seconds / 2400.0))
}

#[derive(Debug, Clone)]
struct SystemInput {
    latitude: f64,
    longitude: f64,
    radius: u32,
    altitudes: [f32; 3],
    timestamp: u32,
    count: u16,
}

fn system_input() -> impl Strategy<Value = SystemInput> {
    (-90.0f64..=90.0, -180.0f64..=180.0, 0u32..=2550, altitudes(), any::<u32>(), any::<u16>()).prop_map(
        |(latitude, longitude, radius, altitudes, timestamp, count)| SystemInput {
            latitude,
            longitude,
            radius,
            altitudes,
            timestamp,
            count,
        },
    )
}

fn build_system(i: &SystemInput) -> System {
    System::default()
        .with_protocol_version(ProtocolVersion::default())
        .with_operator_location_type(OperatorLocationType::LIVE_GNSS)
        .with_classification_type(ClassificationType::EU)
        .with_operator_latitude(Angle::latitude("operator_latitude", i.latitude).unwrap())
        .with_operator_longitude(Angle::longitude("operator_longitude", i.longitude).unwrap())
        .with_area_count(i.count)
        .with_area_radius(AreaRadius::from_metres(i.radius).unwrap())
        .with_area_ceiling(Altitude::from_metres("area_ceiling", i.altitudes[0]).unwrap())
        .with_area_floor(Altitude::from_metres("area_floor", i.altitudes[1]).unwrap())
        .with_category_eu(CategoryEu::OPEN)
        .with_class_eu(ClassEu::CLASS_1)
        .with_operator_altitude_geo(Altitude::from_metres("operator_altitude_geo", i.altitudes[2]).unwrap())
        .with_timestamp(Since2019(i.timestamp))
}

/// Printable ASCII text of at most `max` bytes.
fn text(max: usize) -> impl Strategy<Value = Vec<u8>> {
    proptest::collection::vec(0x20u8..0x7F, 0..=max)
}

fn text_messages() -> impl Strategy<Value = Vec<Message>> {
    (text(20), text(23), text(20), 0u8..16, any::<u8>()).prop_map(|(uas, desc, op, ua, desc_type)| {
        vec![
            BasicId::new(IdType::SERIAL_NUMBER, UaType::new(ua).unwrap(), UasId::from_text(&uas).unwrap()).into(),
            SelfId::from_text(DescType::new(desc_type).unwrap(), &desc).unwrap().into(),
            OperatorId::from_text(OperatorIdType::OPERATOR_ID, &op).unwrap().into(),
        ]
    })
}

/// Within half a step `step`, allowing for the binary32 arithmetic of the
/// reference (`slack`).
fn within_half_step(decoded: f64, input: f64, step: f64, slack: f64) -> bool {
    (decoded - input).abs() <= step / 2.0 + slack
}

// ---- canonical bytes ----

fn table_of(b: &[u8; 25]) -> &'static [FieldSpec] {
    match b[0] >> 4 {
        0x0 => ridx::basic_id::field::FIELDS,
        0x1 => ridx::location::field::FIELDS,
        0x2 if b[1] & 0x0F == 0 => ridx::auth::field::FIELDS_PAGE_0,
        0x2 => ridx::auth::field::FIELDS_PAGE_N,
        0x3 => ridx::self_id::field::FIELDS,
        0x4 => ridx::system::field::FIELDS,
        _ => ridx::operator_id::field::FIELDS,
    }
}

/// Random bytes made canonical, as a conforming encoder sends them: a
/// standard type, version 2, every reserved bit (by the code's own field
/// tables) zero, and a page 0 that announces a length its pages can hold.
fn canonical_bytes() -> impl Strategy<Value = [u8; 25]> {
    (0u8..6, proptest::array::uniform25(any::<u8>())).prop_map(|(t, mut b)| {
        b[0] = (t << 4) | 2;
        for f in table_of(&b).iter().filter(|f| f.reserved) {
            for i in f.byte * 8 + f.bit as usize..f.byte * 8 + f.bit as usize + f.width as usize {
                b[i / 8] &= !(1 << (i % 8));
            }
        }
        if t == 0x2 && b[1] & 0x0F == 0 {
            b[2] %= 16;
            b[3] = (b[3] as u32 % (ridx::auth::max_length(b[2]).min(255) + 1)) as u8;
        }
        b
    })
}

/// Bytes that get past the first checks of a pack decoder often.
fn pack_like() -> impl Strategy<Value = Vec<u8>> {
    (0u8..16, prop_oneof![Just(25u8), any::<u8>()], 0u8..=12, proptest::collection::vec(any::<u8>(), 0..260))
        .prop_map(|(v, size, count, rest)| [vec![0xF0 | v, size, count], rest].concat())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1000))]

    #[test]
    fn decode_encode_is_identity_on_raw_typed_values(m in any_raw_message()) {
        prop_assert_eq!(Message::decode(&m.encode()), Ok(m));
        prop_assert_eq!(ridx::decode(&m.encode()), Ok(Payload::Message(m)));
    }

    #[test]
    fn decode_encode_is_identity_on_physical_values(i in location_input(), s in system_input(), texts in text_messages()) {
        let location = build_location(&i);
        let system = build_system(&s);
        for m in [Message::from(location), Message::from(system)].into_iter().chain(texts) {
            prop_assert_eq!(Message::decode(&m.encode()), Ok(m));
        }
    }

    #[test]
    fn location_is_within_half_a_step(i in location_input()) {
        let Ok(Message::Location(l)) = Message::decode(&build_location(&i).encode()) else {
            return Err(TestCaseError::fail("not a location"));
        };
        // Sentinels in, sentinels out.
        prop_assert_eq!(l.direction().degrees().is_none(), i.direction == 361.0);
        prop_assert_eq!(l.speed_horizontal().metres_per_second().is_none(), i.speed == 255.0);
        prop_assert_eq!(l.speed_vertical().metres_per_second().is_none(), i.vertical == 63.0);
        prop_assert_eq!(l.timestamp().seconds().is_none(), i.seconds == 65535.0);
        if let Some(d) = l.direction().degrees() {
            // 1° steps, and 360° is sent as 0°.
            let distance = (d - i.direction).abs();
            prop_assert!(distance.min(360.0 - distance) <= 0.5, "{} → {}", i.direction, d);
            prop_assert!(d < 360.0);
        }
        if let Some(v) = l.speed_horizontal().metres_per_second() {
            let step = if i.speed <= 63.75 { 0.25 } else { 0.75 };
            prop_assert!(within_half_step(v as f64, i.speed as f64, step, 1e-4), "{} → {}", i.speed, v);
        }
        if let Some(v) = l.speed_vertical().metres_per_second() {
            prop_assert!(within_half_step(v as f64, i.vertical as f64, 0.5, 1e-5), "{} → {}", i.vertical, v);
        }
        if let Some(t) = l.timestamp().seconds() {
            // binary32: seconds·10 near 36000 is off by up to 2^-9.
            prop_assert!(within_half_step(t as f64, i.seconds as f64, 0.1, 5e-4), "{} → {}", i.seconds, t);
        }
        // binary64: degrees·1e7 is exact to ~2e-7 of a unit.
        prop_assert!(within_half_step(l.latitude().degrees(), i.latitude, 1e-7, 1e-13));
        prop_assert!(within_half_step(l.longitude().degrees(), i.longitude, 1e-7, 1e-13));
        for (a, m) in [l.altitude_baro(), l.altitude_geo(), l.height()].into_iter().zip(i.altitudes) {
            // −1000 m is the sentinel, so only inputs that round to it have no value.
            match a.metres() {
                Some(out) => prop_assert!(within_half_step(out as f64, m as f64, 0.5, 4e-3), "{} → {}", m, out),
                None => prop_assert!(m < -999.75 + 4e-3, "{} is unknown", m),
            }
        }
    }

    #[test]
    fn system_is_within_half_a_step(s in system_input()) {
        let Ok(Message::System(d)) = Message::decode(&build_system(&s).encode()) else {
            return Err(TestCaseError::fail("not a system message"));
        };
        prop_assert!(within_half_step(d.operator_latitude().degrees(), s.latitude, 1e-7, 1e-13));
        prop_assert!(within_half_step(d.operator_longitude().degrees(), s.longitude, 1e-7, 1e-13));
        // The reference truncates the radius to 10 m (2549 → 2540).
        let radius = d.area_radius().metres() as u32;
        prop_assert!(radius <= s.radius && s.radius < radius + 10, "{} → {}", s.radius, radius);
        for (a, m) in [d.area_ceiling(), d.area_floor(), d.operator_altitude_geo()].into_iter().zip(s.altitudes) {
            prop_assert!(within_half_step(a.wire_metres() as f64, m as f64, 0.5, 4e-3), "{} → {:?}", m, a);
        }
        prop_assert_eq!((d.timestamp(), d.area_count()), (Since2019(s.timestamp), s.count));
    }

    #[test]
    fn encode_decode_is_identity_on_canonical_bytes(b in canonical_bytes()) {
        let m = Message::decode(&b).unwrap();
        prop_assert_eq!(m.encode(), b);
        prop_assert_eq!(m.protocol_version(), ProtocolVersion::F3411_22);
    }

    /// JSON drops what a conforming sender never sets (reserved bits, text
    /// after a NUL) and can pick the other wire form of the same value
    /// (both wire forms of 63.75 m/s are the speed 63.75): after one trip
    /// through JSON the view no longer changes.
    #[test]
    fn json_view_is_a_fixed_point(i in location_input(), s in system_input(), texts in text_messages()) {
        use ridx::json::MessageJson;
        let messages = [Message::from(build_location(&i)), Message::from(build_system(&s))].into_iter().chain(texts);
        for m in messages {
            let view = serde_json::to_string(&MessageJson::from(&m)).unwrap();
            let back = from_json(&m, &view);
            // Lossless but for the one value with two wire forms.
            let two_forms = matches!(&m, Message::Location(l) if l.speed_horizontal() == HorizontalSpeed::from_raw(0, true));
            if !two_forms {
                prop_assert_eq!(&back, &m);
            }
            let again = serde_json::to_string(&MessageJson::from(&back)).unwrap();
            prop_assert_eq!(&again, &view);
            prop_assert_eq!(from_json(&back, &again), back);
        }
    }

    #[test]
    fn no_panic_on_any_bytes(bytes in proptest::collection::vec(any::<u8>(), 0..600)) {
        check_consistent(&bytes)?;
    }

    #[test]
    fn no_panic_on_pack_like_bytes(bytes in pack_like()) {
        check_consistent(&bytes)?;
    }
}

/// Parses a view as the JSON type of `like` and builds the message back.
fn from_json(like: &Message, view: &str) -> Message {
    use ridx::json::*;
    match like {
        Message::Location(_) => {
            Location::try_from(&serde_json::from_str::<LocationJson>(view).unwrap()).unwrap().into()
        }
        Message::System(_) => System::try_from(&serde_json::from_str::<SystemJson>(view).unwrap()).unwrap().into(),
        Message::BasicId(_) => BasicId::try_from(&serde_json::from_str::<BasicIdJson>(view).unwrap()).unwrap().into(),
        Message::SelfId(_) => SelfId::try_from(&serde_json::from_str::<SelfIdJson>(view).unwrap()).unwrap().into(),
        Message::OperatorId(_) => {
            OperatorId::try_from(&serde_json::from_str::<OperatorIdJson>(view).unwrap()).unwrap().into()
        }
        other => panic!("no JSON path for {other:?}"),
    }
}

/// The decoders never panic, and their answers agree with each other.
fn check_consistent(bytes: &[u8]) -> Result<(), TestCaseError> {
    let payload = ridx::decode(bytes);
    let strict = MessagePack::decode(bytes, PackMode::Strict);
    let lenient = MessagePack::decode(bytes, PackMode::Lenient);
    match bytes.first().map(|b| b >> 4) {
        Some(0xF) => {
            // ridx::decode is the lenient pack decoder.
            prop_assert_eq!(
                payload.map(|p| match p {
                    Payload::Pack(p) => p,
                    Payload::Message(m) => panic!("a pack decoded as {m:?}"),
                }),
                lenient.clone()
            );
        }
        Some(_) => {
            prop_assert!(strict.is_err() && lenient.is_err(), "not a pack");
            if let Ok(p) = &payload {
                prop_assert!(bytes.len() == 25 && matches!(p, Payload::Message(_)));
            }
        }
        None => prop_assert!(payload.is_err() && strict.is_err() && lenient.is_err()),
    }
    if let Ok(pack) = &lenient {
        prop_assert!(pack.len() <= 9);
        prop_assert!(pack.errors().all(|(i, _)| i < pack.len()));
        prop_assert_eq!(pack.messages().count() + pack.errors().count(), pack.len());
    }
    if let Ok(pack) = &strict {
        // What strict accepts, lenient accepts the same way.
        prop_assert_eq!(Some(pack), lenient.as_ref().ok());
        prop_assert!(!pack.is_empty());
        prop_assert!(pack.messages().all(|m| !matches!(m.message_type(), MessageType::Reserved(_))));
        // …and the only slot it can hold undecoded is an Authentication page 0 out of range.
        let only_out_of_range = pack.errors().all(|(_, e)| matches!(e, DecodeError::OutOfRange { .. }));
        prop_assert!(only_out_of_range);
    }
    Ok(())
}

#[test]
fn speed_multiplier_1_raw_0_is_63_75_in_json() {
    // (63.75, 64.125) m/s → multiplier 1, raw 0, which the reference decodes
    // as raw·0.75 + 63.75 = 63.75 m/s exactly; 63.75 m/s itself encodes as
    // multiplier 0, raw 255. JSON holds the decoded speed, 63.75, for both,
    // and building from it gives the second form (spec/README.md §3).
    let m = Location::default().with_speed_horizontal(HorizontalSpeed::from_metres_per_second(64.0).unwrap());
    assert_eq!(m.speed_horizontal(), HorizontalSpeed::from_raw(0, true));
    let view = ridx::json::LocationJson::from(&m);
    assert_eq!(view.speed_horizontal, Some(63.75));
    let text = serde_json::to_string(&view).unwrap();
    assert!(text.contains(r#""speed_horizontal":63.75,"#), "{text}");
    let Message::Location(back) = from_json(&Message::from(m), &text) else { unreachable!() };
    let canonical = m.with_speed_horizontal(HorizontalSpeed::from_raw(255, false));
    assert_eq!(back, canonical);
    // The second form is a fixed point.
    let view = serde_json::to_string(&ridx::json::LocationJson::from(&canonical)).unwrap();
    assert_eq!(view, text);
    let Message::Location(back) = from_json(&Message::from(canonical), &view) else { unreachable!() };
    assert_eq!(back, canonical);
}
