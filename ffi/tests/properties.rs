//! Properties of the C entry points on arbitrary input, called in-process
//! through the same `extern "C"` symbols C links: every buffer is exactly as
//! long as the length passed (`.ci/ffi` runs these with everything built with
//! `-Zsanitizer=address`, where a read past one fails the run), the return
//! codes are the documented ones, and the answers agree with ridx's Rust API.

use proptest::prelude::*;
use ridx::pack::PackMode;
use ridx::{Message, MessagePack};
use ridx_ffi::types::*;
use ridx_ffi::*;

fn fresh_uas() -> ODID_UAS_Data {
    let mut uas = ODID_UAS_Data::default();
    // SAFETY: a live, aligned local.
    unsafe { odid_initUasData(&mut uas) };
    uas
}

proptest! {
    /// `odid_message_process_pack`: the pack length exactly when ridx's strict
    /// decoder accepts the first 3 + 25·n bytes, -ENOMEM when they are not
    /// all there, -1 otherwise.
    #[test]
    fn process_pack_agrees_with_the_rust_api(
        header in (0u8..=255, prop_oneof![Just(25u8), any::<u8>()], prop_oneof![0u8..=10, any::<u8>()]),
        body in proptest::collection::vec(any::<u8>(), 0..260),
        cut in 0usize..300,
    ) {
        let mut bytes = vec![header.0 | 0xF0, header.1, header.2];
        bytes.extend(body);
        bytes.truncate(cut);
        let mut uas = fresh_uas();
        // SAFETY: `uas` is a live local; `bytes` holds exactly `bytes.len()` bytes.
        let rc = unsafe { odid_message_process_pack(&mut uas, bytes.as_ptr(), bytes.len()) };
        let needed = bytes.get(2).map(|&n| 3 + 25 * usize::from(n));
        match needed {
            Some(needed) if needed <= bytes.len() => {
                let rust = MessagePack::decode(&bytes[..needed], PackMode::Strict);
                prop_assert_eq!(rc, if rust.is_ok() { needed as i32 } else { -1 });
            }
            _ => prop_assert_eq!(rc, NEG_ENOMEM),
        }
    }

    /// `decodeOpenDroneID` on any 25 bytes: the type nibble when ridx decodes
    /// a standard message, INVALID when it does not (or the type is 6–14).
    #[test]
    fn decode_open_drone_id_agrees_with_the_rust_api(bytes in proptest::array::uniform25(any::<u8>())) {
        prop_assume!(bytes[0] >> 4 != 0xF);
        let mut uas = fresh_uas();
        // SAFETY: `uas` is a live local; `bytes` is a whole 25-byte message.
        let t = unsafe { decodeOpenDroneID(&mut uas, bytes.as_ptr()) };
        let rust = Message::decode(&bytes).ok().filter(|m| !matches!(m, Message::Reserved(_)));
        prop_assert_eq!(t, if rust.is_some() { i32::from(bytes[0] >> 4) } else { ODID_MESSAGETYPE_INVALID });
    }

    /// The NAN receiver on arbitrary frames, and on a valid frame cut or
    /// corrupted anywhere: 0, -EINVAL or -ENOMEM, and 0 only for a frame
    /// whose pack ridx decodes.
    #[test]
    fn nan_receiver_never_reads_past_the_frame(
        junk in proptest::collection::vec(any::<u8>(), 0..120),
        cut in 0usize..400,
        flip in (0usize..400, any::<u8>()),
    ) {
        let mut uas = fresh_uas();
        uas.OperatorIDValid = 1;
        uas.OperatorID.OperatorId[..5].copy_from_slice(b"OP-42");
        let mac = [0x02u8, 0, 0, 0, 0, 1];
        let mut frame = vec![0u8; 400];
        // SAFETY: live locals; `frame` holds 400 bytes.
        let len = unsafe {
            wifi::odid_wifi_build_message_pack_nan_action_frame(&uas, mac.as_ptr().cast(), 3, frame.as_mut_ptr(), frame.len())
        };
        prop_assert!(len > 0);
        frame.truncate(len as usize);
        if let Some(byte) = frame.get_mut(flip.0) {
            *byte ^= flip.1;
        }
        frame.truncate(cut);
        for input in [&frame, &junk] {
            let exact = input.clone().into_boxed_slice();
            let mut back = fresh_uas();
            let mut mac_back = [0 as core::ffi::c_char; 6];
            // SAFETY: live locals; `exact` holds exactly `exact.len()` bytes.
            let rc = unsafe {
                wifi::odid_wifi_receive_message_pack_nan_action_frame(&mut back, mac_back.as_mut_ptr(), exact.as_ptr(), exact.len())
            };
            prop_assert!(rc == 0 || rc == NEG_EINVAL || rc == NEG_ENOMEM, "rc {}", rc);
            // (FC byte 1 holds flags the reference ignores and ridx's parser
            // reads: +HTC moves the body, Protected hides it.)
            if rc == 0 && exact.get(1) == Some(&0) {
                let found = ridx::transport::wifi::parse_remote_id(&exact).ok().flatten();
                let pack = found.and_then(|f| MessagePack::decode(f.payload, PackMode::Strict).ok());
                prop_assert!(pack.is_some(), "accepted a frame ridx cannot read: {:02x?}", exact);
            }
        }
    }
}
