//! Codec throughput: decode and encode of every message type, and of a full
//! 9-message pack; a Location encoded from and decoded to physical values
//! (the work the reference's `encodeLocationMessage` / `decodeLocationMessage`
//! do), and a pack decoded with every message read.
//!
//! ```text
//! cargo bench --bench codec -- --measurement-time 3
//! ```
//!
//! The inputs are `roundtrip` lines of `tests/data/reference_dev.jsonl` with
//! few zero bytes, so no field is trivially zero. Every input goes through
//! `black_box` (the optimiser cannot fold the decode into a constant) and
//! every result is materialised in memory and handed to `black_box` by
//! reference (the work cannot be dropped as dead). Not by value: criterion's
//! by-value `black_box` of a returned 40-byte `Result` reloads it with wide
//! loads that straddle the narrower stores that wrote it, a store-forwarding
//! stall that would be measured instead of the decode (a bare type check and
//! 25-byte copy measured 8.3 ns per call that way, and 2.8 ns per message over
//! a stream of 1024 with each result kept by reference).

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};

#[path = "../examples/support/codec_inputs.rs"]
mod codec_inputs;
use codec_inputs::{LOCATION, PACK_9, encode_by_constructors, unhex};
use ridx::wire::Bytes;
use ridx::{
    Authentication, BasicId, Location, LocationReserved, LocationValues, Message, MessagePack, OperatorId, PackMode,
    PackView, SelfId, System,
};

/// Materialises `value` in memory and hands it to `black_box` by reference.
#[inline(always)]
fn keep<T>(value: T) {
    black_box(&value);
}

fn message(s: &str) -> Bytes {
    unhex(s).try_into().expect("25 bytes")
}

// One non-trivial round-trip vector per message type.
const BASIC_ID: &str = "02144039666151505a7836374a41214b346d5935515f000000";
const AUTH_PAGE_0: &str = "222009e0ffffffff03ee544febb1234bfae82abc3a31d53d16";
const AUTH_PAGE_N: &str = "22117c0c4c607494c201b7444dbfcbf7119b9ee4c5993b8299";
const SELF_ID: &str = "32033524323433496b38403430424d36303039643433393147";
const SYSTEM: &str = "4204ffffffffffd1496bc56902d007d0077cd0072f0e660a00";
const OPERATOR_ID: &str = "52c764543445446b335f3a61767e433730513836332e000000";
/// Decode with the type's own decoder and with `Message::decode`; encode
/// with the type's own encoder and with `Message::encode`.
macro_rules! bench_type {
    ($c:expr, $name:literal, $ty:ty, $hex:expr) => {{
        let bytes = message($hex);
        let value = <$ty>::decode(&bytes).expect("vector decodes");
        let any = Message::decode(&bytes).expect("vector decodes");
        assert_eq!(value.encode(), bytes);
        let mut group = $c.benchmark_group($name);
        group.bench_function("decode", |b| b.iter(|| keep(<$ty>::decode(black_box(&bytes)))));
        group.bench_function("decode_message", |b| b.iter(|| keep(Message::decode(black_box(&bytes)))));
        group.bench_function("encode", |b| b.iter(|| keep(black_box(&value).encode())));
        group.bench_function("encode_message", |b| b.iter(|| keep(black_box(&any).encode())));
        group.finish();
    }};
}

fn messages(c: &mut Criterion) {
    bench_type!(c, "basic_id", BasicId, BASIC_ID);
    bench_type!(c, "location", Location, LOCATION);
    bench_type!(c, "auth_page_0", Authentication, AUTH_PAGE_0);
    bench_type!(c, "auth_page_n", Authentication, AUTH_PAGE_N);
    bench_type!(c, "self_id", SelfId, SELF_ID);
    bench_type!(c, "system", System, SYSTEM);
    bench_type!(c, "operator_id", OperatorId, OPERATOR_ID);
}

fn pack(c: &mut Criterion) {
    let bytes = unhex(PACK_9);
    assert_eq!(bytes.len(), 3 + 9 * 25);
    let pack = MessagePack::decode(&bytes, PackMode::Strict).expect("strict pack");
    assert_eq!(pack.len(), 9);
    assert_eq!(pack.errors().count(), 0);
    assert_eq!(pack.encode().as_bytes(), &bytes[..]);
    let mut group = c.benchmark_group("pack_9");
    for (name, mode) in [("strict", PackMode::Strict), ("lenient", PackMode::Lenient)] {
        group.bench_with_input(BenchmarkId::new("decode", name), &mode, |b, &mode| {
            b.iter(|| keep(MessagePack::decode(black_box(&bytes), black_box(mode))))
        });
    }
    // A receiver's scratch pack, reused frame after frame: nothing is moved.
    for (name, mode) in [("strict", PackMode::Strict), ("lenient", PackMode::Lenient)] {
        let mut scratch = MessagePack::EMPTY;
        group.bench_with_input(BenchmarkId::new("decode_into", name), &mode, |b, &mode| {
            b.iter(|| {
                keep(scratch.decode_into(black_box(&bytes), black_box(mode)));
                black_box(&scratch);
            })
        });
    }
    group.bench_function("encode", |b| b.iter(|| keep(black_box(&pack).encode())));
    group.finish();
}

/// Every field of a Location as a receiver reads it through the per-field
/// accessors: physical values (`None`: the field's "unknown") and the
/// enumeration codes ([`ridx::LocationValues`] by the accessors).
#[allow(dead_code)] // read through black_box only
struct AccessorValues {
    status: u8,
    height_type: u8,
    direction_degrees: Option<f32>,
    speed_horizontal_mps: Option<f32>,
    speed_vertical_mps: Option<f32>,
    latitude_degrees: f64,
    longitude_degrees: f64,
    altitude_baro_m: Option<f32>,
    altitude_geo_m: Option<f32>,
    height_m: Option<f32>,
    horiz_accuracy: u8,
    vert_accuracy: u8,
    baro_accuracy: u8,
    speed_accuracy: u8,
    timestamp_s: Option<f32>,
    ts_accuracy: u8,
}

/// Every field of a decoded Location as a physical value or a code, one
/// accessor per field.
#[inline(always)]
fn physical_values_by_accessor(m: &Location) -> AccessorValues {
    AccessorValues {
        status: m.status().code(),
        height_type: m.height_type().code(),
        direction_degrees: m.direction().degrees(),
        speed_horizontal_mps: m.speed_horizontal().metres_per_second(),
        speed_vertical_mps: m.speed_vertical().metres_per_second(),
        latitude_degrees: m.latitude().degrees(),
        longitude_degrees: m.longitude().degrees(),
        altitude_baro_m: m.altitude_baro().metres(),
        altitude_geo_m: m.altitude_geo().metres(),
        height_m: m.height().metres(),
        horiz_accuracy: m.horiz_accuracy().code(),
        vert_accuracy: m.vert_accuracy().code(),
        baro_accuracy: m.baro_accuracy().code(),
        speed_accuracy: m.speed_accuracy().code(),
        timestamp_s: m.timestamp().seconds(),
        ts_accuracy: m.ts_accuracy().code(),
    }
}

/// Decode to physical values (what `decodeLocationMessage` does), the lazy
/// decode alone (bytes checked, values deferred), and encode from physical
/// values (what `encodeLocationMessage` does).
fn location_physical(c: &mut Criterion) {
    let bytes = message(LOCATION);
    let decoded = Location::decode(&bytes).expect("vector decodes");
    // The physical values a transmitter holds (an `ODID_Location_data`).
    let physical: LocationValues = decoded.values();
    let encoded = Location::from_values(&physical).expect("in range").encode();
    let without_reserved = decoded.with_reserved(LocationReserved::default()).encode();
    assert_eq!(encoded, without_reserved, "the physical values re-encode to the vector's bytes");
    assert_eq!(encode_by_constructors(&physical), Ok(encoded));
    let mut group = c.benchmark_group("location");
    group.bench_function("encode_from_physical_values", |b| {
        b.iter(|| keep(Location::from_values(black_box(&physical))))
    });
    group.bench_function("encode_from_physical_values_by_constructors", |b| {
        b.iter(|| keep(encode_by_constructors(black_box(&physical))))
    });
    group.bench_function("decode_to_physical_values", |b| b.iter(|| keep(LocationValues::decode(black_box(&bytes)))));
    // Into the caller's value, as `decodeLocationMessage(&out, &in)`.
    let mut values = physical;
    group.bench_function("decode_to_physical_values_into", |b| {
        b.iter(|| {
            keep(values.decode_into(black_box(&bytes)));
            black_box(&values);
        })
    });
    group.bench_function("decode_to_physical_values_in_two_steps", |b| {
        b.iter(|| keep(Location::decode(black_box(&bytes)).map(|m| m.values())))
    });
    group.bench_function("decode_to_physical_values_by_accessor", |b| {
        b.iter(|| keep(Location::decode(black_box(&bytes)).map(|m| physical_values_by_accessor(&m))))
    });
    group.bench_function("decode_lazy (bytes checked, values deferred)", |b| {
        b.iter(|| keep(Location::decode(black_box(&bytes))))
    });
    group.finish();

    // The top-level decoder against the one-message decoder, on one Location.
    let mut group = c.benchmark_group("decode");
    group.bench_function("ridx_decode_one_location", |b| b.iter(|| keep(ridx::decode(black_box(&bytes[..])))));
    group.bench_function("message_decode_one_location", |b| b.iter(|| keep(Message::decode(black_box(&bytes)))));
    group.finish();
}

/// A receiver's work on a 9-message pack: decode it, build every message,
/// and read the Location's physical values.
fn pack9_every_message(c: &mut Criterion) {
    let bytes = unhex(PACK_9);
    let mut group = c.benchmark_group("pack9");
    // In place (`PackView`, what a receiver reading each frame once wants).
    group.bench_function("decode_every_message_and_location_values", |b| {
        b.iter(|| {
            let Ok(pack) = PackView::decode(black_box(&bytes), PackMode::Lenient) else { return };
            for message in pack.messages() {
                if let Message::Location(location) = &message {
                    keep(location.values());
                }
                keep(message);
            }
        })
    });
    // The same into an owned `MessagePack` (the slots copied out of the input).
    group.bench_function("decode_owned_every_message_and_location_values", |b| {
        b.iter(|| {
            let Ok(pack) = MessagePack::decode(black_box(&bytes), PackMode::Lenient) else { return };
            for message in pack.messages() {
                if let Message::Location(location) = &message {
                    keep(location.values());
                }
                keep(message);
            }
        })
    });
    group.finish();
}

criterion_group!(benches, messages, pack, location_physical, pack9_every_message);
criterion_main!(benches);
