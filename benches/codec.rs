//! Codec throughput: decode and encode of every message type, and of a full
//! 9-message pack.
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
use ridx::wire::Bytes;
use ridx::{Authentication, BasicId, Location, Message, MessagePack, OperatorId, PackMode, SelfId, System};

/// Materialises `value` in memory and hands it to `black_box` by reference.
#[inline(always)]
fn keep<T>(value: T) {
    black_box(&value);
}

fn unhex(s: &str) -> Vec<u8> {
    (0..s.len()).step_by(2).map(|i| u8::from_str_radix(&s[i..i + 2], 16).expect("hex")).collect()
}

fn message(s: &str) -> Bytes {
    unhex(s).try_into().expect("25 bytes")
}

// One non-trivial round-trip vector per message type.
const BASIC_ID: &str = "02144039666151505a7836374a41214b346d5935515f000000";
const LOCATION: &str = "12e1a7fe845cddd1eb6ed1b4b6ffffffffffff2c33633e0d00";
const AUTH_PAGE_0: &str = "222009e0ffffffff03ee544febb1234bfae82abc3a31d53d16";
const AUTH_PAGE_N: &str = "22117c0c4c607494c201b7444dbfcbf7119b9ee4c5993b8299";
const SELF_ID: &str = "32033524323433496b38403430424d36303039643433393147";
const SYSTEM: &str = "4204ffffffffffd1496bc56902d007d0077cd0072f0e660a00";
const OPERATOR_ID: &str = "52c764543445446b335f3a61767e433730513836332e000000";
/// A 9-message pack that the strict (reference) rules accept.
const PACK_9: &str = concat!(
    "f21909",
    "22aa541e9253250ee02467000000000000000000000000000032",
    "fb3138455156535a714f672f2646543943466e313939723022",
    "3896f5459eee144031086c688e9ce6c2623fafc46618d57d42",
    "047cf1672affffffff3b1fe455c128b45048ea000000000052",
    "003078416e46416b4972344b4856354b3a34395c3300000012",
    "221200008348dafa10bf1f11687014b1a9301858a5330f0002",
    "1336474a354f484b57784630616e3239515745550000000022",
    "5c9bf30c582df33e88f66d58ac973d386d1d66d1ca92221d02",
    "325b38346b34454433533230482a524a3700000000000000",
);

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

criterion_group!(benches, messages, pack);
criterion_main!(benches);
