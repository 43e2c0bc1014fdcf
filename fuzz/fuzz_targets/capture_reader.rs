//! The capture reader on arbitrary bytes, as pcap, as pcapng and as btsnoop
//! (the first byte picks a magic to put in front, so every parser is
//! reached): never panics, frame numbers increase, and reading ends.
#![no_main]

use libfuzzer_sys::fuzz_target;
use ridx::capture::CaptureReader;

fuzz_target!(|data: &[u8]| {
    let Some((&selector, rest)) = data.split_first() else { return };
    let mut input = Vec::with_capacity(rest.len() + 4);
    match selector % 6 {
        0 => input.extend_from_slice(&[0xD4, 0xC3, 0xB2, 0xA1]),
        1 => input.extend_from_slice(&[0xA1, 0xB2, 0x3C, 0x4D]),
        2 => input.extend_from_slice(&[0x0A, 0x0D, 0x0D, 0x0A]),
        // btsnoop, version 1, datalink H4 (Android) or Linux monitor (btmon).
        3 => input.extend_from_slice(b"btsnoop\0\0\0\0\x01\0\0\x03\xEA"),
        4 => input.extend_from_slice(b"btsnoop\0\0\0\0\x01\0\0\x07\xD1"),
        _ => {}
    }
    input.extend_from_slice(rest);
    let Ok(reader) = CaptureReader::from_reader(&input[..]) else { return };
    let mut last = 0;
    for (n, item) in reader.enumerate() {
        assert!(n <= input.len(), "more items than bytes");
        if let Ok(packet) = item {
            assert!(packet.frame > last);
            last = packet.frame;
            let _ = packet.remote_id();
        }
    }
});
