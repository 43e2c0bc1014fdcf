//! DJI DroneID on arbitrary bytes, as a Wi-Fi vendor IE body and as an
//! OcuSync payload: never panics; the CRC verdict is the CRC's.
#![no_main]

use libfuzzer_sys::fuzz_target;
use ridx::dji::{OcuSyncPayload, WifiDroneId, ocusync_crc};

fuzz_target!(|data: &[u8]| {
    if let Ok(ie) = WifiDroneId::decode(data) {
        let _ = ie.as_f3411().messages().count();
    }
    if let Ok(payload) = OcuSyncPayload::decode(data) {
        // The verdict is the received CRC against the CRC of the first 89 bytes.
        assert_eq!(payload.crc_ok(), payload.crc_received == ocusync_crc(&data[..89]));
        assert_eq!(OcuSyncPayload::decode_checked(data).is_ok(), payload.crc_ok());
    }
});
