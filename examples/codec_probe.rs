//! A probe for instruction counts: each of the codec's physical-value paths
//! (the benches of `benches/codec.rs`) in its own never-inlined function,
//! called 100,000 times. Criterion's times swing on this class of machine;
//! instruction counts do not:
//!
//! ```text
//! cargo build --release --example codec_probe
//! valgrind --tool=callgrind --callgrind-out-file=probe.out target/release/examples/codec_probe
//! callgrind_annotate --inclusive=yes probe.out | grep '=> .*codec_probe::'
//! ```
//!
//! Each line's count divided by 100,000 is the instructions of one call.

use std::hint::black_box;

#[path = "support/codec_inputs.rs"]
mod codec_inputs;
use codec_inputs::{LOCATION, PACK_9, unhex};

use ridx::wire::Bytes;
use ridx::{DecodeError, EncodeError, Location, LocationValues, Message, PackMode, PackView, Payload};

const CALLS: usize = 100_000;

#[inline(never)]
fn encode_from_physical_values(v: &LocationValues) -> Result<Location, EncodeError> {
    Location::from_values(v)
}

#[inline(never)]
fn encode_by_constructors(v: &LocationValues) -> Result<Bytes, EncodeError> {
    codec_inputs::encode_by_constructors(v)
}

#[inline(never)]
fn decode_to_physical_values(b: &Bytes) -> Result<LocationValues, DecodeError> {
    LocationValues::decode(b)
}

#[inline(never)]
fn decode_lazy(b: &Bytes) -> Result<Location, DecodeError> {
    Location::decode(b)
}

#[inline(never)]
fn message_decode(b: &Bytes) -> Result<Message, DecodeError> {
    Message::decode(b)
}

#[inline(never)]
fn ridx_decode(b: &[u8]) -> Result<Payload, DecodeError> {
    ridx::decode(b)
}

/// `pack9/decode_every_message_and_location_values`.
#[inline(never)]
fn pack9_every_message(bytes: &[u8]) {
    let Ok(pack) = PackView::decode(bytes, PackMode::Lenient) else { return };
    for message in pack.messages() {
        if let Message::Location(location) = &message {
            black_box(&location.values());
        }
        black_box(&message);
    }
}

fn main() {
    let bytes: Bytes = unhex(LOCATION).try_into().expect("25 bytes");
    let values = LocationValues::decode(&bytes).expect("a Location");
    let pack = unhex(PACK_9);
    for _ in 0..CALLS {
        black_box(&encode_from_physical_values(black_box(&values)));
    }
    for _ in 0..CALLS {
        black_box(&encode_by_constructors(black_box(&values)));
    }
    for _ in 0..CALLS {
        black_box(&decode_to_physical_values(black_box(&bytes)));
    }
    for _ in 0..CALLS {
        black_box(&decode_lazy(black_box(&bytes)));
    }
    for _ in 0..CALLS {
        black_box(&message_decode(black_box(&bytes)));
    }
    for _ in 0..CALLS {
        black_box(&ridx_decode(black_box(&bytes[..])));
    }
    for _ in 0..CALLS {
        pack9_every_message(black_box(&pack));
    }
}
