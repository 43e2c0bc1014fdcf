//! A firmware-shaped binary: no std, no allocator, no runtime. It encodes a
//! Location message and a pack, frames them for BLE, and decodes them again,
//! so every part of the codec a transmitter or receiver needs is linked.
#![no_std]
#![no_main]

use core::panic::PanicInfo;
use ridx::pack::PackMode;
use ridx::{Angle, Direction, HorizontalSpeed, Location, Message, MessagePack, Status};

#[panic_handler]
fn panic(_: &PanicInfo) -> ! {
    loop {}
}

fn build_and_decode(latitude: f64) -> u32 {
    let Ok(latitude) = Angle::latitude("latitude", latitude) else { return 1 };
    let Ok(direction) = Direction::from_degrees(90.0) else { return 2 };
    let Ok(speed) = HorizontalSpeed::from_metres_per_second(12.0) else { return 3 };
    let location =
        Location::default()
            .with_status(Status::AIRBORNE)
            .with_latitude(latitude)
            .with_direction(direction)
            .with_speed_horizontal(speed);
    let bytes = location.encode();
    let Ok(Message::Location(back)) = Message::decode(&bytes) else { return 4 };
    let Ok(pack) = MessagePack::new(&[back.into()]) else { return 5 };
    let encoded = pack.encode();
    let mut frame = [0u8; 64];
    let Ok(len) = ridx::transport::ble::build_legacy([1, 2, 3, 4, 5, 6], 7, &bytes, &mut frame) else { return 6 };
    let _ = len;
    match MessagePack::decode(encoded.as_bytes(), PackMode::Strict) {
        Ok(p) if p.len() == 1 => 0,
        _ => 7,
    }
}

/// The entry point a reset handler would call.
#[unsafe(no_mangle)]
pub extern "C" fn _start() -> ! {
    let status = build_and_decode(core::hint::black_box(52.0));
    core::hint::black_box(status);
    loop {}
}
