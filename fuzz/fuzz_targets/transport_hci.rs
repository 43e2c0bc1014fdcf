//! HCI advertising report parsing on arbitrary bytes (as an event, behind the
//! H4 and Linux monitor headers): never panics; a Remote ID payload is one
//! message (legacy) or a trimmed pack (extended).
#![no_main]

use libfuzzer_sys::fuzz_target;
use ridx::transport::{Transport, hci};

fuzz_target!(|data: &[u8]| {
    for found in [hci::parse_event(data), hci::parse_h4_with_phdr(data), hci::parse_linux_monitor(data)] {
        if let Ok(Some(found)) = found {
            let payload = found.frame.payload;
            match found.frame.transport {
                Transport::BleLegacy => assert_eq!(payload.len(), 25),
                _ => assert_eq!(payload.len(), 3 + 25 * usize::from(payload[2])),
            }
        }
    }
});
