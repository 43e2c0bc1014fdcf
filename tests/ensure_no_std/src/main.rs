//! A firmware-shaped binary: no std, no allocator, no runtime. A transmitter
//! half encodes a Location from physical values (all nine unit constructors,
//! every range check), an extension and a pack, and frames a message for BLE
//! (CRC-24 appended); a receiver half decodes the message and the pack and
//! reads every entry and the Location's physical values. So the codec, the
//! extension and the transport framing a transmitter needs are linked, and
//! `.ci/firmware-image` measures what they cost.
//!
//! No panic path may be linked: the panic handler calls a function that
//! exists nowhere, so if any reachable code can panic (an index out of
//! bounds, an unwrap, an overflow check) the link fails with an undefined
//! reference to `ridx_firmware_image_links_a_panic_path`. With none
//! reachable, the optimiser drops the handler and the reference with it.
#![no_std]
#![no_main]

use core::hint::black_box;
use core::panic::PanicInfo;
use ridx::extension::{Candidate, Carriage, Extension, ExtensionBody};
use ridx::pack::PackMode;
use ridx::transport::ble;
use ridx::{
    Altitude, Angle, Direction, HorizontalSpeed, Location, Message, MessagePack, Status, TenthsAfterHour,
    VerticalSpeed,
};

#[cfg(not(firmware_find_panics))]
unsafe extern "C" {
    fn ridx_firmware_image_links_a_panic_path() -> !;
}

#[cfg(not(firmware_find_panics))]
#[panic_handler]
fn panic(_: &PanicInfo) -> ! {
    unsafe { ridx_firmware_image_links_a_panic_path() }
}

/// `--cfg firmware_find_panics`: a handler that links, so a disassembly
/// can show which functions call into the panic machinery
/// (`.ci/firmware-image` does this when the link check fails).
#[cfg(firmware_find_panics)]
#[panic_handler]
fn panic(_: &PanicInfo) -> ! {
    loop {}
}

/// What a flight controller hands the transmitter, in physical units.
struct Fix {
    latitude: f64,
    longitude: f64,
    altitude_geo: f32,
    height: f32,
    direction: f32,
    speed: f32,
    climb: f32,
    seconds_after_hour: f32,
}

/// Transmitter: physical values → Location (every range check) → bytes.
fn encode_location(fix: &Fix) -> Result<Location, ridx::EncodeError> {
    Ok(Location::default()
        .with_status(Status::AIRBORNE)
        .with_latitude(Angle::latitude("latitude", fix.latitude)?)
        .with_longitude(Angle::longitude("longitude", fix.longitude)?)
        .with_altitude_geo(Altitude::from_metres("altitude_geo", fix.altitude_geo)?)
        .with_height(Altitude::from_metres("height", fix.height)?)
        .with_direction(Direction::from_degrees(fix.direction)?)
        .with_speed_horizontal(HorizontalSpeed::from_metres_per_second(fix.speed)?)
        .with_speed_vertical(VerticalSpeed::from_metres_per_second(fix.climb)?)
        .with_timestamp(TenthsAfterHour::from_seconds(fix.seconds_after_hour)?))
}

/// Receiver: every physical value of a Location but latitude and longitude,
/// handed to `black_box` so none of the work is dropped; f32, in the FPU.
/// Latitude and longitude stay raw here: their degrees are the reference's
/// double division, which links the soft-float `__aeabi_ddiv` and
/// `__aeabi_i2d` (1.0 KiB more; a receiver that displays degrees pays it).
fn read_location(location: &Location) -> bool {
    black_box((location.latitude().raw(), location.longitude().raw()));
    let sum = location.direction().degrees().unwrap_or(0.0)
        + location.speed_horizontal().metres_per_second().unwrap_or(0.0)
        + location.speed_vertical().metres_per_second().unwrap_or(0.0)
        + location.altitude_geo().metres().unwrap_or(0.0)
        + location.height().metres().unwrap_or(0.0)
        + location.timestamp().seconds().unwrap_or(0.0);
    black_box(sum) < 0.0
}

fn transmit_and_receive(fix: &Fix) -> u32 {
    let Ok(location) = encode_location(fix) else { return 1 };
    let mut body = ExtensionBody::new(Candidate::Two);
    body.location_timestamp = location.timestamp().raw();
    let extension = Extension::new(Carriage::SelfId, body);
    let Ok(pack) = MessagePack::new(&[location.into(), extension.into()]) else { return 2 };
    let encoded = pack.encode();

    // One message in a legacy advertisement, as BLE 4 transmitters send it
    // (the CRC-24 appended); the receiver side decodes the message.
    let mut frame = [0u8; 64];
    let Ok(len) = ble::build_legacy([1, 2, 3, 4, 5, 6], 7, &location.encode(), &mut frame) else { return 3 };
    black_box(&frame[..len.min(frame.len())]);
    let Ok(Message::Location(back)) = Message::decode(black_box(&location.encode())) else { return 4 };
    let mut status = u32::from(read_location(&back));

    // The pack, decoded strictly; every entry read.
    let Ok(decoded) = MessagePack::decode(black_box(encoded.as_bytes()), PackMode::Strict) else { return 7 };
    for entry in decoded.entries() {
        match entry.message() {
            Some(Message::Location(location)) => status += u32::from(read_location(location)),
            Some(Message::Extension(_)) => {}
            Some(_) => {}
            None => status += 10,
        }
    }
    status
}

/// The entry point a reset handler would call.
#[unsafe(no_mangle)]
pub extern "C" fn _start() -> ! {
    let fix = Fix {
        latitude: black_box(52.0),
        longitude: black_box(4.5),
        altitude_geo: black_box(120.0),
        height: black_box(40.5),
        direction: black_box(90.0),
        speed: black_box(12.0),
        climb: black_box(-1.5),
        seconds_after_hour: black_box(1234.5),
    };
    black_box(transmit_and_receive(&fix));
    loop {}
}
