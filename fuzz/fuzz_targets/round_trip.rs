//! Typed values built from fuzz input through the public constructors
//! (`Angle::latitude`, `Altitude::from_metres`, `Direction::from_degrees`, …,
//! with any f32/f64 including NaN and infinities), then:
//!
//! * a constructor accepts exactly the values the reference encoder accepts,
//!   and refuses the others with an `EncodeError` that names the field;
//! * an accepted physical value is represented to within half a wire step;
//! * every message built from them satisfies decode(encode(m)) == m, through
//!   `Message::decode` and the type's own decoder, and so does a pack of them.
#![no_main]

use libfuzzer_sys::arbitrary::{self, Arbitrary};
use libfuzzer_sys::fuzz_target;
use ridx::wire::until_nul;
use ridx::*;

/// A float from the fuzz input: raw bits (any NaN, infinities, subnormals),
/// a value near the field's limits, or a multiple of a quarter wire step
/// (which hits every rounding tie).
#[derive(Arbitrary, Debug, Clone, Copy)]
enum Num {
    Bits(u64),
    Special(u8),
    QuarterSteps(u32),
}

/// What a field accepts: `[min, max]`, one "unknown" sentinel, and the wire step.
#[derive(Clone, Copy)]
struct Range {
    field: &'static str,
    min: f64,
    max: f64,
    unknown: Option<f64>,
    step: f64,
}

impl Num {
    fn value(self, r: Range, single: bool) -> f64 {
        let narrow = |x: f64| if single { x as f32 as f64 } else { x };
        match self {
            Num::Bits(bits) => {
                if single {
                    f32::from_bits(bits as u32) as f64
                } else {
                    f64::from_bits(bits)
                }
            }
            Num::Special(i) => {
                let (down, up) = if single {
                    ((r.min as f32).next_down() as f64, (r.max as f32).next_up() as f64)
                } else {
                    (r.min.next_down(), r.max.next_up())
                };
                let specials = [
                    f64::NAN,
                    -f64::NAN,
                    f64::INFINITY,
                    f64::NEG_INFINITY,
                    0.0,
                    -0.0,
                    r.min,
                    r.max,
                    down,
                    up,
                    r.unknown.unwrap_or(r.max),
                    r.unknown.map_or(up, |u| if single { (u as f32).next_up() as f64 } else { u.next_up() }),
                    r.unknown.map_or(down, |u| if single { (u as f32).next_down() as f64 } else { u.next_down() }),
                    r.min - r.step / 2.0,
                    r.max + r.step / 2.0,
                    f64::MIN_POSITIVE,
                    f64::MAX,
                    f32::MAX as f64,
                ];
                narrow(specials[i as usize % specials.len()])
            }
            Num::QuarterSteps(k) => {
                let steps = (r.max - r.min) / r.step * 4.0;
                narrow(r.min + (k as f64 % (steps + 9.0) - 4.0) * r.step / 4.0)
            }
        }
    }
}

/// Checks a constructor's verdict on `x` and returns what it built.
fn verdict<T>(r: Range, x: f64, built: Result<T, EncodeError>) -> Option<T> {
    let accept = x.is_finite() && ((r.min..=r.max).contains(&x) || r.unknown == Some(x));
    match built {
        Ok(v) => {
            assert!(accept, "{} = {x} accepted", r.field);
            Some(v)
        }
        Err(e) => {
            assert!(!accept, "{} = {x} refused: {e:?}", r.field);
            assert_eq!(e.field(), Some(r.field), "{e:?}");
            if x.is_finite() {
                assert!(matches!(e, EncodeError::OutOfRange { .. }), "{e:?}");
            } else {
                assert_eq!(e, EncodeError::NotFinite { field: r.field });
            }
            None
        }
    }
}

fn close(field: &str, x: f64, got: f64, tolerance: f64) {
    assert!((got - x).abs() <= tolerance, "{field}: {x} became {got}");
}

const ALTITUDE: f64 = 0.5;

fn altitude(field: &'static str, n: Num) -> Altitude {
    let r = Range { field, min: -1000.0, max: 31767.5, unknown: None, step: ALTITUDE };
    let x = n.value(r, true);
    let v = verdict(r, x, Altitude::from_metres(field, x as f32));
    // Half a step, plus the binary32 rounding of (m + 1000) near 32768.
    v.inspect(|v| close(field, x, v.wire_metres() as f64, ALTITUDE / 2.0 + 0.002)).unwrap_or_default()
}

fn angle(field: &'static str, limit: f64, n: Num) -> Angle {
    let r = Range { field, min: -limit, max: limit, unknown: None, step: 1e-7 };
    let x = n.value(r, false);
    let built = if limit == 90.0 { Angle::latitude(field, x) } else { Angle::longitude(field, x) };
    let v = verdict(r, x, built);
    v.inspect(|v| close(field, x, v.degrees(), 0.5e-7 + 1e-12)).unwrap_or_default()
}

fn direction(n: Num) -> Direction {
    let r = Range { field: "direction", min: 0.0, max: 360.0, unknown: Some(361.0), step: 1.0 };
    let x = n.value(r, true);
    let v = verdict(r, x, Direction::from_degrees(x as f32));
    v.inspect(|v| {
        if x == 361.0 {
            assert_eq!(*v, Direction::UNKNOWN);
        } else {
            assert!(v.wire_degrees() < 360.0);
            // 359.5 and up round to 360, sent as 0.
            let got = v.wire_degrees() as f64 + if x >= 359.5 { 360.0 } else { 0.0 };
            close("direction", x, got, 0.5);
        }
    })
    .unwrap_or_default()
}

fn speed_horizontal(n: Num) -> HorizontalSpeed {
    let r = Range { field: "speed_horizontal", min: 0.0, max: 254.25, unknown: Some(255.0), step: 0.25 };
    let x = n.value(r, true);
    let v = verdict(r, x, HorizontalSpeed::from_metres_per_second(x as f32));
    v.inspect(|v| {
        if x == 255.0 {
            assert_eq!(*v, HorizontalSpeed::UNKNOWN);
        } else {
            assert_eq!(v.multiplier(), x > 63.75);
            let step = if v.multiplier() { 0.75 } else { 0.25 };
            close("speed_horizontal", x, v.wire_metres_per_second() as f64, step / 2.0 + 1e-5);
        }
    })
    .unwrap_or_default()
}

fn speed_vertical(n: Num) -> VerticalSpeed {
    let r = Range { field: "speed_vertical", min: -62.0, max: 62.0, unknown: Some(63.0), step: 0.5 };
    let x = n.value(r, true);
    let v = verdict(r, x, VerticalSpeed::from_metres_per_second(x as f32));
    v.inspect(|v| {
        if x == 63.0 {
            assert_eq!(*v, VerticalSpeed::UNKNOWN);
        } else {
            close("speed_vertical", x, v.wire_metres_per_second() as f64, 0.25 + 1e-6);
        }
    })
    .unwrap_or_default()
}

fn timestamp(n: Num) -> TenthsAfterHour {
    let r = Range { field: "timestamp", min: 0.0, max: 3600.0, unknown: Some(65535.0), step: 0.1 };
    let x = n.value(r, true);
    let v = verdict(r, x, TenthsAfterHour::from_seconds(x as f32));
    v.inspect(|v| {
        if x == 65535.0 {
            assert_eq!(*v, TenthsAfterHour::UNKNOWN);
        } else {
            // Half a step, plus the binary32 rounding of s·10.
            close("timestamp", x, v.raw() as f64 / 10.0, 0.05 + 0.001);
        }
    })
    .unwrap_or_default()
}

/// `code_enum!` types: `new` accepts exactly the codes that fit the field.
macro_rules! code {
    ($t:ty, $code:expr) => {{
        let code: u8 = $code;
        match <$t>::new(code) {
            Ok(v) => {
                assert!(code <= <$t>::MAX);
                assert_eq!(v.code(), code);
                v
            }
            Err(e) => {
                assert!(code > <$t>::MAX);
                assert_eq!(e.field(), Some(<$t>::FIELD));
                <$t>::default()
            }
        }
    }};
}

/// `strncpy`-style text slots: accepted iff the text before its first NUL fits.
fn text<T>(
    field: &str,
    max: usize,
    text: &[u8],
    built: Result<T, EncodeError>,
    view: impl Fn(&T) -> &[u8],
) -> Option<T> {
    let fits = until_nul(text).len() <= max;
    match built {
        Ok(v) => {
            assert!(fits);
            assert_eq!(view(&v), until_nul(text));
            Some(v)
        }
        Err(e) => {
            assert!(!fits);
            assert_eq!(e.field(), Some(field), "{e:?}");
            None
        }
    }
}

#[derive(Arbitrary, Debug)]
struct Input {
    version: u8,
    // Location.
    status: u8,
    height_type: u8,
    direction: Num,
    speed_horizontal: Num,
    speed_vertical: Num,
    latitude: Num,
    longitude: Num,
    altitude_baro: Num,
    altitude_geo: Num,
    height: Num,
    accuracy: [u8; 5],
    timestamp: Num,
    location_reserved: (bool, u8, u8),
    // System.
    operator_location_type: u8,
    classification_type: u8,
    operator_latitude: Num,
    operator_longitude: Num,
    area_count: u16,
    area_radius: u32,
    area_ceiling: Num,
    area_floor: Num,
    category_eu: u8,
    class_eu: u8,
    operator_altitude_geo: Num,
    system_timestamp: u32,
    system_reserved: (u8, u8),
    // Basic ID.
    id_type: u8,
    ua_type: u8,
    uas_id: Vec<u8>,
    binary_uas_id: [u8; 20],
    basic_id_reserved: [u8; 3],
    // Self-ID and Operator ID.
    desc_type: u8,
    desc: Vec<u8>,
    operator_id_type: u8,
    operator_id: Vec<u8>,
    operator_id_reserved: [u8; 3],
    // Authentication.
    auth_type: u8,
    page: u8,
    last_page_index: u8,
    length: u8,
    auth_timestamp: u32,
    auth_data: [u8; 23],
    // A reserved-type message.
    reserved_type: u8,
    reserved_payload: [u8; 24],
    // Which messages go into a pack, in order.
    pack: Vec<u8>,
}

fn version(v: u8) -> ProtocolVersion {
    match ProtocolVersion::new(v) {
        Ok(p) => {
            assert!(v <= 2);
            assert_eq!(p.code(), v);
            p
        }
        Err(e) => {
            assert!(v > 2);
            assert_eq!(e.field(), Some("protocol_version"));
            ProtocolVersion::default()
        }
    }
}

fn round_trips(m: Message) {
    let bytes = m.encode();
    assert_eq!(Message::decode(&bytes), Ok(m));
    let typed = match m {
        Message::BasicId(v) => BasicId::decode(&bytes).map(|d| assert_eq!(d, v)),
        Message::Location(v) => Location::decode(&bytes).map(|d| assert_eq!(d, v)),
        Message::Authentication(v) => Authentication::decode(&bytes).map(|d| assert_eq!(d, v)),
        Message::SelfId(v) => SelfId::decode(&bytes).map(|d| assert_eq!(d, v)),
        Message::System(v) => System::decode(&bytes).map(|d| assert_eq!(d, v)),
        Message::OperatorId(v) => OperatorId::decode(&bytes).map(|d| assert_eq!(d, v)),
        Message::Reserved(_) | Message::Extension(_) => Ok(()),
    };
    assert_eq!(typed, Ok(()));
}

fuzz_target!(|input: Input| {
    let v = version(input.version);
    let [horiz, vert, baro, speed, ts] = input.accuracy;
    let location = Location::default()
        .with_protocol_version(v)
        .with_status(code!(Status, input.status))
        .with_height_type(code!(HeightType, input.height_type))
        .with_direction(direction(input.direction))
        .with_speed_horizontal(speed_horizontal(input.speed_horizontal))
        .with_speed_vertical(speed_vertical(input.speed_vertical))
        .with_latitude(angle("latitude", 90.0, input.latitude))
        .with_longitude(angle("longitude", 180.0, input.longitude))
        .with_altitude_baro(altitude("altitude_baro", input.altitude_baro))
        .with_altitude_geo(altitude("altitude_geo", input.altitude_geo))
        .with_height(altitude("height", input.height))
        .with_horiz_accuracy(code!(HorizontalAccuracy, horiz))
        .with_vert_accuracy(code!(VerticalAccuracy, vert))
        .with_baro_accuracy(code!(VerticalAccuracy, baro))
        .with_speed_accuracy(code!(SpeedAccuracy, speed))
        .with_timestamp(timestamp(input.timestamp))
        .with_ts_accuracy(code!(TimestampAccuracy, ts))
        // Reserved bits are bounded: a nibble above 15 is refused, not cut.
        .with_reserved(
            match LocationReserved::new(input.location_reserved.0, input.location_reserved.1, input.location_reserved.2)
            {
                Ok(r) => r,
                Err(e) => {
                    assert!(input.location_reserved.1 > 15, "{e}");
                    LocationReserved::default()
                }
            },
        );

    let area_radius = match AreaRadius::from_metres(input.area_radius) {
        Ok(r) => {
            assert!(input.area_radius <= 2550);
            assert_eq!(r.metres() as u32, input.area_radius / 10 * 10);
            r
        }
        Err(e) => {
            assert!(input.area_radius > 2550);
            assert_eq!(e.field(), Some("area_radius"));
            AreaRadius::default()
        }
    };
    let system = System::default()
        .with_protocol_version(v)
        .with_operator_location_type(code!(OperatorLocationType, input.operator_location_type))
        .with_classification_type(code!(ClassificationType, input.classification_type))
        .with_operator_latitude(angle("operator_latitude", 90.0, input.operator_latitude))
        .with_operator_longitude(angle("operator_longitude", 180.0, input.operator_longitude))
        .with_area_count(input.area_count)
        .with_area_radius(area_radius)
        .with_area_ceiling(altitude("area_ceiling", input.area_ceiling))
        .with_area_floor(altitude("area_floor", input.area_floor))
        .with_category_eu(code!(CategoryEu, input.category_eu))
        .with_class_eu(code!(ClassEu, input.class_eu))
        .with_operator_altitude_geo(altitude("operator_altitude_geo", input.operator_altitude_geo))
        .with_timestamp(Since2019(input.system_timestamp))
        .with_reserved(match SystemReserved::new(input.system_reserved.0, input.system_reserved.1) {
            Ok(r) => r,
            Err(e) => {
                assert!(input.system_reserved.0 > 7, "{e}");
                SystemReserved::default()
            }
        });

    let id_type = code!(IdType, input.id_type);
    let uas_id = if id_type.is_text() {
        text("uas_id", 20, &input.uas_id, UasId::from_text(&input.uas_id), UasId::text).unwrap_or_default()
    } else {
        UasId(input.binary_uas_id)
    };
    let mut basic_id = BasicId::new(id_type, code!(UaType, input.ua_type), uas_id);
    basic_id.set_protocol_version(v);
    basic_id.set_reserved(input.basic_id_reserved);

    let desc_type = code!(DescType, input.desc_type);
    let self_id = text("desc", 23, &input.desc, SelfId::from_text(desc_type, &input.desc), SelfId::text)
        .map(|m| m.with_protocol_version(v))
        .unwrap_or_default();

    let operator_id_type = code!(OperatorIdType, input.operator_id_type);
    let built = OperatorId::from_text(operator_id_type, &input.operator_id);
    let operator_id = text("operator_id", 20, &input.operator_id, built, OperatorId::text)
        .map(|m| m.with_protocol_version(v).with_reserved(input.operator_id_reserved))
        .unwrap_or_default();

    let page = if input.page % 16 == 0 {
        let (lpi, length) = (input.last_page_index, input.length);
        let data: [u8; 17] = input.auth_data[..17].try_into().unwrap();
        let fits = lpi < 16 && length as u32 <= 17 + 23 * lpi as u32;
        match AuthPage::first(lpi, length, Since2019(input.auth_timestamp), data) {
            Ok(p) => {
                assert!(fits);
                Some(p)
            }
            Err(e) => {
                assert!(!fits);
                let field = if lpi >= 16 { "last_page_index" } else { "length" };
                assert_eq!(e.field(), Some(field), "{e:?}");
                None
            }
        }
    } else {
        match AuthPage::other(input.page, input.auth_data) {
            Ok(p) => {
                assert!((1..16).contains(&input.page));
                assert_eq!(p.number(), input.page);
                Some(p)
            }
            Err(e) => {
                assert!(input.page >= 16);
                assert_eq!(e.field(), Some("data_page"));
                None
            }
        }
    };
    let page = page.unwrap_or_else(|| AuthPage::other(1, input.auth_data).expect("page 1 is valid"));
    let authentication = Authentication::new(code!(AuthType, input.auth_type), page).with_protocol_version(v);

    let reserved = match ReservedMessage::new(input.reserved_type, v, input.reserved_payload) {
        Ok(m) => {
            assert!((6..=14).contains(&input.reserved_type));
            Some(m)
        }
        Err(e) => {
            assert!(!(6..=14).contains(&input.reserved_type));
            assert_eq!(e.field(), Some("message_type"));
            None
        }
    };

    let mut all: Vec<Message> = vec![
        basic_id.into(),
        location.into(),
        authentication.into(),
        self_id.into(),
        system.into(),
        operator_id.into(),
    ];
    all.extend(reserved.map(Message::from));
    for m in &all {
        round_trips(*m);
    }

    // A pack of the chosen messages, both as the reference builds it and leniently.
    let chosen: Vec<Message> = input.pack.iter().take(12).map(|&i| all[i as usize % all.len()]).collect();
    match MessagePack::new_lenient(&chosen) {
        Ok(pack) => {
            assert!((1..=9).contains(&chosen.len()));
            let bytes = pack.encode();
            let decoded = MessagePack::decode(bytes.as_bytes(), PackMode::Lenient);
            assert_eq!(decoded.as_ref(), Ok(&pack));
            match MessagePack::new(&chosen) {
                Ok(strict) => {
                    assert_eq!(strict, pack);
                    assert_eq!(MessagePack::decode(bytes.as_bytes(), PackMode::Strict), Ok(pack));
                }
                Err(EncodeError::BadPack { index, reason }) => {
                    let refused = MessagePack::decode(bytes.as_bytes(), PackMode::Strict);
                    assert_eq!(refused, Err(DecodeError::BadPack { index, reason }));
                }
                Err(e) => panic!("{e:?}"),
            }
        }
        Err(e) => {
            assert!(chosen.is_empty() || chosen.len() > 9);
            assert_eq!(e.field(), None);
        }
    }
});
