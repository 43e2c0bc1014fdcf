//! # ridx-ffi — the reference Open Drone ID C API, implemented by ridx
//!
//! A drop-in replacement for opendroneid-core-c's `libopendroneid`: every
//! function, type and constant of `include/opendroneid.h` (the list in
//! `C_API.md`), with the same names, signatures, struct layouts and return
//! codes. The encoders and decoders are ridx's codec, which matches the
//! reference bit for bit; this crate only moves values between the C structs
//! and ridx's types ([`convert`]) and between C pointers and Rust slices
//! (here, the only `unsafe` code of the project).
//!
//! Where the reference reads or writes out of bounds, this library returns the
//! reference's own error code instead (the header's "Differences" section and
//! `ffi/README.md` list each case).
//!
//! ## Soundness and panics
//! - Every pointer is checked for NULL and for its type's alignment before
//!   use; a buffer is only ever viewed up to the length the caller gave
//!   (`buflen`, `buf_size`), and only after the length needed is known to fit.
//! - Inputs are copied out of C memory with `read` before anything is written,
//!   so overlapping in/out pointers cannot alias a Rust reference — except an
//!   input `ODID_UAS_Data` (920 bytes: too much stack to copy on firmware),
//!   which is borrowed and used for the last time before any output is written
//!   (so an output buffer may overlap it).
//!   Outputs are written with `write` (no reference to possibly uninitialised
//!   C memory), except an `ODID_UAS_Data` being decoded into, which the
//!   reference requires initialised.
//! - No entry point can panic: the crate denies indexing, `unwrap`, `expect`,
//!   `panic!` and `unreachable!` (clippy lints below); arithmetic is on bounded
//!   values (counts ≤ 9, lengths ≤ 279) or checked. Should one panic anyway,
//!   Rust ≥ 1.81 aborts on unwinding out of an `extern "C"` function, so no
//!   unwind crosses into C. On bare-metal targets (no `std`) the crate's own
//!   `#[panic_handler]` (thumbv7em's target default is `panic = "abort"`)
//!   parks the core; it is unreachable for the same reasons.
#![cfg_attr(not(feature = "std"), no_std)]
#![deny(
    unsafe_op_in_unsafe_fn,
    clippy::undocumented_unsafe_blocks,
    clippy::indexing_slicing,
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::unreachable,
    clippy::todo
)]
// The exported names are the C API's.
#![allow(non_snake_case)]

pub mod convert;
pub mod types;
pub mod wifi;

use convert::Bytes;
use core::ffi::{c_int, c_void};
use core::ptr;
use types::*;

/// Reads a `T` out of C memory; `None` for NULL or a misaligned pointer.
///
/// # Safety
/// A non-NULL, aligned `p` must point to a readable `T` (the C API's contract).
unsafe fn read<T>(p: *const T) -> Option<T> {
    require_caller_layout();
    if p.is_null() || !p.is_aligned() {
        return None;
    }
    // SAFETY: non-NULL and aligned (checked above); readable by the caller's contract.
    Some(unsafe { p.read() })
}

/// Writes a `T` into C memory; false for NULL or a misaligned pointer.
///
/// # Safety
/// A non-NULL, aligned `p` must point to writable memory for a `T`.
unsafe fn write<T>(p: *mut T, value: T) -> bool {
    if p.is_null() || !p.is_aligned() {
        return false;
    }
    // SAFETY: non-NULL and aligned (checked above); writable by the caller's
    // contract. `write` does not read or drop the old value, so the memory may
    // be uninitialised.
    unsafe { p.write(value) };
    true
}

/// Views `len` bytes of C memory; `None` for NULL.
///
/// # Safety
/// A non-NULL `p` must point to at least `len` readable bytes that C does not
/// change during the call.
unsafe fn bytes<'a>(p: *const u8, len: usize) -> Option<&'a [u8]> {
    if p.is_null() || len > isize::MAX as usize {
        return None;
    }
    // SAFETY: non-NULL, `len` bytes readable by the caller's contract, and at
    // most isize::MAX bytes (checked above); u8 has alignment 1.
    Some(unsafe { core::slice::from_raw_parts(p, len) })
}

/// Views `len` bytes of C memory for writing; `None` for NULL.
///
/// # Safety
/// A non-NULL `p` must point to at least `len` writable bytes that nothing
/// else reads or writes during the call.
unsafe fn bytes_mut<'a>(p: *mut u8, len: usize) -> Option<&'a mut [u8]> {
    if p.is_null() || len > isize::MAX as usize {
        return None;
    }
    // SAFETY: as for `bytes`, and the caller gives this call the buffer alone.
    Some(unsafe { core::slice::from_raw_parts_mut(p, len) })
}

/// A shared view of the caller's `ODID_UAS_Data` (not a copy: 920 bytes of
/// stack matter on firmware); `None` for NULL or misalignment.
///
/// # Safety
/// A non-NULL, aligned `p` must point to an initialised `ODID_UAS_Data` that
/// nothing writes while the view is used. (The builders use it last before
/// they write their output, so the output may overlap it, as the
/// reference's `odid_message_build_pack` allows.)
unsafe fn uas_ref<'a>(p: *const ODID_UAS_Data) -> Option<&'a ODID_UAS_Data> {
    if !p.is_aligned() {
        return None;
    }
    // SAFETY: aligned (checked), NULL gives None (`as_ref`), initialised and
    // unchanged while used by the caller's contract.
    unsafe { p.as_ref() }
}

/// A mutable view of the caller's `ODID_UAS_Data`.
///
/// # Safety
/// A non-NULL, aligned `p` must point to an initialised `ODID_UAS_Data` (the
/// reference requires the caller to have run `odid_initUasData` on it) that
/// nothing else uses during the call.
unsafe fn uas_mut<'a>(p: *mut ODID_UAS_Data) -> Option<&'a mut ODID_UAS_Data> {
    if !p.is_aligned() {
        return None;
    }
    // SAFETY: aligned (checked), NULL gives None (`as_mut`), initialised and
    // exclusive by the caller's contract.
    unsafe { p.as_mut() }
}

// ----------------------------------------------------------------------------
// Initialisers
// ----------------------------------------------------------------------------

/// `odid_initBasicIDData`: zero the struct (NULL: nothing).
///
/// # Safety
/// `data` is NULL or points to writable memory for the struct.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn odid_initBasicIDData(data: *mut ODID_BasicID_data) {
    // SAFETY: the caller's contract, passed on.
    unsafe { write(data, ODID_BasicID_data::default()) };
}

/// `odid_initLocationData`: zero, then the "unknown" values (361°, 255 m/s, 63 m/s, −1000 m).
///
/// # Safety
/// `data` is NULL or points to writable memory for the struct.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn odid_initLocationData(data: *mut ODID_Location_data) {
    // SAFETY: the caller's contract, passed on.
    unsafe { write(data, convert::initial_location()) };
}

/// `odid_initAuthData`: zero the struct.
///
/// # Safety
/// `data` is NULL or points to writable memory for the struct.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn odid_initAuthData(data: *mut ODID_Auth_data) {
    // SAFETY: the caller's contract, passed on.
    unsafe { write(data, ODID_Auth_data::default()) };
}

/// `odid_initSelfIDData`: zero the struct.
///
/// # Safety
/// `data` is NULL or points to writable memory for the struct.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn odid_initSelfIDData(data: *mut ODID_SelfID_data) {
    // SAFETY: the caller's contract, passed on.
    unsafe { write(data, ODID_SelfID_data::default()) };
}

/// `odid_initSystemData`: zero, then AreaCount 1 and −1000 m for the altitudes.
///
/// # Safety
/// `data` is NULL or points to writable memory for the struct.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn odid_initSystemData(data: *mut ODID_System_data) {
    // SAFETY: the caller's contract, passed on.
    unsafe { write(data, convert::initial_system()) };
}

/// `odid_initOperatorIDData`: zero the struct.
///
/// # Safety
/// `data` is NULL or points to writable memory for the struct.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn odid_initOperatorIDData(data: *mut ODID_OperatorID_data) {
    // SAFETY: the caller's contract, passed on.
    unsafe { write(data, ODID_OperatorID_data::default()) };
}

/// `odid_initMessagePackData`: zero, then SingleMessageSize 25.
///
/// # Safety
/// `data` is NULL or points to writable memory for the struct.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn odid_initMessagePackData(data: *mut ODID_MessagePack_data) {
    let value = ODID_MessagePack_data { SingleMessageSize: ODID_MESSAGE_SIZE as u8, ..Default::default() };
    // SAFETY: the caller's contract, passed on.
    unsafe { write(data, value) };
}

/// `odid_initUasData`: every Valid flag 0, every member initialised as above.
///
/// # Safety
/// `data` is NULL or points to writable memory for the struct.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn odid_initUasData(data: *mut ODID_UAS_Data) {
    // SAFETY: the caller's contract, passed on.
    unsafe { write(data, convert::initial_uas()) };
}

// ----------------------------------------------------------------------------
// Single messages
// ----------------------------------------------------------------------------

/// Reads the input, encodes it, writes the 25 bytes: `ODID_FAIL` on NULL,
/// misalignment or a range violation (then `out` is untouched).
///
/// # Safety
/// Non-NULL pointers point to a readable `D` and 25 writable bytes.
unsafe fn encode_one<D>(
    out: *mut ODID_Message_encoded,
    input: *const D,
    encode: fn(&D) -> Result<Bytes, ridx::EncodeError>,
) -> c_int {
    // SAFETY: the caller's contract, passed on.
    let Some(data) = (unsafe { read(input) }) else { return ODID_FAIL };
    let Ok(rawData) = encode(&data) else { return ODID_FAIL };
    // SAFETY: the caller's contract, passed on.
    if unsafe { write(out, ODID_Message_encoded { rawData }) } { ODID_SUCCESS } else { ODID_FAIL }
}

/// Reads 25 bytes, decodes them into a fresh `D`, writes it whole.
///
/// # Safety
/// Non-NULL pointers point to 25 readable bytes and a writable `D`.
unsafe fn decode_one<D: Default>(
    out: *mut D,
    input: *const ODID_Message_encoded,
    decode: fn(&Bytes, &mut D) -> Result<(), ridx::DecodeError>,
) -> c_int {
    // SAFETY: the caller's contract, passed on.
    let Some(message) = (unsafe { read(input) }) else { return ODID_FAIL };
    let mut data = D::default();
    if out.is_null() || decode(&message.rawData, &mut data).is_err() {
        return ODID_FAIL;
    }
    // SAFETY: the caller's contract, passed on.
    if unsafe { write(out, data) } { ODID_SUCCESS } else { ODID_FAIL }
}

/// `encodeBasicIDMessage`.
///
/// # Safety
/// `out` and `inData` are NULL or point to their types.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn encodeBasicIDMessage(
    out: *mut ODID_BasicID_encoded,
    inData: *const ODID_BasicID_data,
) -> c_int {
    // SAFETY: the caller's contract, passed on.
    unsafe { encode_one(out, inData, convert::encode_basic_id) }
}

/// `encodeLocationMessage`. A NaN anywhere is refused (`ODID_FAIL`; the
/// reference encodes a platform-specific value).
///
/// # Safety
/// `out` and `inData` are NULL or point to their types.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn encodeLocationMessage(
    out: *mut ODID_Location_encoded,
    inData: *const ODID_Location_data,
) -> c_int {
    // SAFETY: the caller's contract, passed on.
    unsafe { encode_one(out, inData, convert::encode_location) }
}

/// `encodeAuthMessage`.
///
/// # Safety
/// `out` and `inData` are NULL or point to their types.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn encodeAuthMessage(out: *mut ODID_Auth_encoded, inData: *const ODID_Auth_data) -> c_int {
    // SAFETY: the caller's contract, passed on.
    unsafe { encode_one(out, inData, convert::encode_auth) }
}

/// `encodeSelfIDMessage`.
///
/// # Safety
/// `out` and `inData` are NULL or point to their types.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn encodeSelfIDMessage(out: *mut ODID_SelfID_encoded, inData: *const ODID_SelfID_data) -> c_int {
    // SAFETY: the caller's contract, passed on.
    unsafe { encode_one(out, inData, convert::encode_self_id) }
}

/// `encodeSystemMessage`.
///
/// # Safety
/// `out` and `inData` are NULL or point to their types.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn encodeSystemMessage(out: *mut ODID_System_encoded, inData: *const ODID_System_data) -> c_int {
    // SAFETY: the caller's contract, passed on.
    unsafe { encode_one(out, inData, convert::encode_system) }
}

/// `encodeOperatorIDMessage`.
///
/// # Safety
/// `out` and `inData` are NULL or point to their types.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn encodeOperatorIDMessage(
    out: *mut ODID_OperatorID_encoded,
    inData: *const ODID_OperatorID_data,
) -> c_int {
    // SAFETY: the caller's contract, passed on.
    unsafe { encode_one(out, inData, convert::encode_operator_id) }
}

/// `decodeBasicIDMessage`.
///
/// # Safety
/// `out` and `inEncoded` are NULL or point to their types.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn decodeBasicIDMessage(
    out: *mut ODID_BasicID_data,
    inEncoded: *const ODID_BasicID_encoded,
) -> c_int {
    // SAFETY: the caller's contract, passed on.
    unsafe { decode_one(out, inEncoded, convert::decode_basic_id) }
}

/// `decodeLocationMessage`.
///
/// # Safety
/// `out` and `inEncoded` are NULL or point to their types.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn decodeLocationMessage(
    out: *mut ODID_Location_data,
    inEncoded: *const ODID_Location_encoded,
) -> c_int {
    // SAFETY: the caller's contract, passed on.
    unsafe { decode_one(out, inEncoded, convert::decode_location) }
}

/// `decodeAuthMessage`. As the reference, a page other than 0 leaves
/// `LastPageIndex`, `Length` and `Timestamp` of `out` unwritten.
///
/// # Safety
/// `out` and `inEncoded` are NULL or point to their types.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn decodeAuthMessage(out: *mut ODID_Auth_data, inEncoded: *const ODID_Auth_encoded) -> c_int {
    // SAFETY: the caller's contract, passed on.
    let Some(message) = (unsafe { read(inEncoded) }) else { return ODID_FAIL };
    let mut data = ODID_Auth_data::default();
    if out.is_null() || !out.is_aligned() || convert::decode_auth(&message.rawData, &mut data).is_err() {
        return ODID_FAIL;
    }
    // SAFETY: `out` is non-NULL and aligned (checked above) and points to a
    // writable ODID_Auth_data by the caller's contract; each field is written
    // through a raw place, without reading or referencing the old contents.
    unsafe {
        (&raw mut (*out).DataPage).write(data.DataPage);
        (&raw mut (*out).AuthType).write(data.AuthType);
        (&raw mut (*out).AuthData).write(data.AuthData);
        if data.DataPage == 0 {
            (&raw mut (*out).LastPageIndex).write(data.LastPageIndex);
            (&raw mut (*out).Length).write(data.Length);
            (&raw mut (*out).Timestamp).write(data.Timestamp);
        }
    }
    ODID_SUCCESS
}

/// `decodeSelfIDMessage`.
///
/// # Safety
/// `out` and `inEncoded` are NULL or point to their types.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn decodeSelfIDMessage(
    out: *mut ODID_SelfID_data,
    inEncoded: *const ODID_SelfID_encoded,
) -> c_int {
    // SAFETY: the caller's contract, passed on.
    unsafe { decode_one(out, inEncoded, convert::decode_self_id) }
}

/// `decodeSystemMessage`.
///
/// # Safety
/// `out` and `inEncoded` are NULL or point to their types.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn decodeSystemMessage(
    out: *mut ODID_System_data,
    inEncoded: *const ODID_System_encoded,
) -> c_int {
    // SAFETY: the caller's contract, passed on.
    unsafe { decode_one(out, inEncoded, convert::decode_system) }
}

/// `decodeOperatorIDMessage`.
///
/// # Safety
/// `out` and `inEncoded` are NULL or point to their types.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn decodeOperatorIDMessage(
    out: *mut ODID_OperatorID_data,
    inEncoded: *const ODID_OperatorID_encoded,
) -> c_int {
    // SAFETY: the caller's contract, passed on.
    unsafe { decode_one(out, inEncoded, convert::decode_operator_id) }
}

/// `getBasicIDType`: the ID type of an encoded Basic ID, without decoding.
///
/// # Safety
/// `inEncoded` and `idType` are NULL or point to their types.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn getBasicIDType(inEncoded: *const ODID_BasicID_encoded, idType: *mut CEnum) -> c_int {
    // SAFETY: the caller's contract, passed on.
    let Some(message) = (unsafe { read(inEncoded) }) else { return ODID_FAIL };
    let Ok(basic_id) = ridx::BasicId::decode(&message.rawData) else { return ODID_FAIL };
    // SAFETY: the caller's contract, passed on.
    if unsafe { write(idType, CEnum::from(basic_id.id_type().code())) } { ODID_SUCCESS } else { ODID_FAIL }
}

/// `getAuthPageNum`: the page number of an encoded Auth message (page 0's
/// LastPageIndex and Length limits apply, as in `decodeAuthMessage`).
///
/// # Safety
/// `inEncoded` and `pageNum` are NULL or point to their types.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn getAuthPageNum(inEncoded: *const ODID_Auth_encoded, pageNum: *mut c_int) -> c_int {
    // SAFETY: the caller's contract, passed on.
    let Some(message) = (unsafe { read(inEncoded) }) else { return ODID_FAIL };
    let Ok(auth) = ridx::Authentication::decode(&message.rawData) else { return ODID_FAIL };
    // SAFETY: the caller's contract, passed on.
    if unsafe { write(pageNum, c_int::from(auth.page_number())) } { ODID_SUCCESS } else { ODID_FAIL }
}

/// `decodeMessageType`: the type nibble of byte 0 (6–14: `ODID_MESSAGETYPE_INVALID`).
#[unsafe(no_mangle)]
pub extern "C" fn decodeMessageType(byte: u8) -> c_int {
    convert::message_type(byte)
}

/// `decodeOpenDroneID`: one 25-byte message, or a pack, into `uas`.
///
/// Reads byte 0 first, then only as many bytes as that type has: 25, or for
/// a pack 3 and then `3 + 25·n` once n ≤ 9 is known.
///
/// # Safety
/// `uas` is NULL or an initialised `ODID_UAS_Data`; `msgData` is NULL or
/// points to a whole message (25 bytes) or a whole pack (`3 + 25·n`).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn decodeOpenDroneID(uas: *mut ODID_UAS_Data, msgData: *const u8) -> c_int {
    // SAFETY: the caller's contract, passed on.
    let (Some(uas), Some(&[byte0])) = (unsafe { uas_mut(uas) }, unsafe { bytes(msgData, 1) }) else {
        return ODID_MESSAGETYPE_INVALID;
    };
    match convert::message_type(byte0) {
        ODID_MESSAGETYPE_INVALID => ODID_MESSAGETYPE_INVALID,
        ODID_MESSAGETYPE_PACKED => {
            // SAFETY: a pack, by its type nibble: the caller's contract covers its bytes.
            match unsafe { pack_bytes(msgData) } {
                Some(pack) if convert::decode_pack_into_uas(pack, uas) == ODID_SUCCESS => ODID_MESSAGETYPE_PACKED,
                _ => ODID_MESSAGETYPE_INVALID,
            }
        }
        _ => {
            // SAFETY: one message: the caller's contract covers its 25 bytes.
            match unsafe { read(msgData.cast::<Bytes>()) } {
                Some(message) => convert::decode_into_uas(&message, uas),
                None => ODID_MESSAGETYPE_INVALID,
            }
        }
    }
}

/// The `3 + 25·n` bytes of a pack whose count byte n is at most 9; `None`
/// otherwise (the bytes past the header are then never read).
///
/// # Safety
/// `pack` is NULL or points to a pack header followed by its n messages.
unsafe fn pack_bytes<'a>(pack: *const u8) -> Option<&'a [u8]> {
    // SAFETY: the caller's contract covers the 3 header bytes.
    let header = unsafe { bytes(pack, 3) }?;
    let count = usize::from(*header.get(2)?);
    if count > ODID_PACK_MAX_MESSAGES {
        return None;
    }
    // SAFETY: count ≤ 9: the caller's contract covers these 3 + 25·count ≤ 228 bytes.
    unsafe { bytes(pack, 3 + ODID_MESSAGE_SIZE * count) }
}

// ----------------------------------------------------------------------------
// Message packs
// ----------------------------------------------------------------------------

/// `encodeMessagePack`: the header `0xF2, 25, n` and the n messages, copied.
/// `ODID_FAIL` if SingleMessageSize ≠ 25, n is 0 or above 9, or the
/// messages break the pack rules (types ≤ 5, per-type limits). Writes only
/// the `3 + 25·n` bytes of the pack.
///
/// # Safety
/// `outEncoded` and `inData` are NULL or point to their types.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn encodeMessagePack(
    outEncoded: *mut ODID_MessagePack_encoded,
    inData: *const ODID_MessagePack_data,
) -> c_int {
    // SAFETY: the caller's contract, passed on.
    let Some(data) = (unsafe { read(inData) }) else { return ODID_FAIL };
    let count = usize::from(data.MsgPackSize);
    if usize::from(data.SingleMessageSize) != ODID_MESSAGE_SIZE || count == 0 || count > ODID_PACK_MAX_MESSAGES {
        return ODID_FAIL;
    }
    let mut pack = [0u8; 228];
    let [header, size, n, slots @ ..] = &mut pack;
    (*header, *size, *n) = (0xF0 | ridx::ProtocolVersion::F3411_22.code(), data.SingleMessageSize, data.MsgPackSize);
    for (slot, message) in slots.chunks_exact_mut(ODID_MESSAGE_SIZE).zip(&data.Messages).take(count) {
        slot.copy_from_slice(&message.rawData);
    }
    let Some(pack) = pack.get(..3 + ODID_MESSAGE_SIZE * count) else { return ODID_FAIL };
    if !convert::check_pack(pack) || outEncoded.is_null() {
        return ODID_FAIL;
    }
    // SAFETY: `outEncoded` is non-NULL and points to a writable 228-byte
    // ODID_MessagePack_encoded (alignment 1) by the caller's contract; the
    // pack is at most 228 bytes and lives on this stack frame, so the two
    // cannot overlap.
    unsafe { ptr::copy_nonoverlapping(pack.as_ptr(), outEncoded.cast::<u8>(), pack.len()) };
    ODID_SUCCESS
}

/// `decodeMessagePack`: check the pack, decode each message into `uas`.
///
/// # Safety
/// `uas` is NULL or an initialised `ODID_UAS_Data`; `pack` is NULL or points
/// to a pack header and its n messages.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn decodeMessagePack(uas: *mut ODID_UAS_Data, pack: *const ODID_MessagePack_encoded) -> c_int {
    // SAFETY: the caller's contract, passed on.
    let (Some(uas), Some(pack)) = (unsafe { uas_mut(uas) }, unsafe { pack_bytes(pack.cast::<u8>()) }) else {
        return ODID_FAIL;
    };
    convert::decode_pack_into_uas(pack, uas)
}

/// `odid_message_build_pack`: every valid member of `uas`, encoded, in one
/// pack. Returns its length `3 + 25·n`; `-EINVAL` if none or more than 9
/// members are valid (or a pointer is NULL); `-ENOMEM` if `buflen` is too small.
///
/// # Safety
/// `uas` is NULL or points to an `ODID_UAS_Data`; `pack` is NULL or points
/// to `buflen` writable bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn odid_message_build_pack(uas: *const ODID_UAS_Data, pack: *mut c_void, buflen: usize) -> c_int {
    // SAFETY: the caller's contract, passed on.
    let Some(uas) = (unsafe { uas_ref(uas) }) else { return NEG_EINVAL };
    if pack.is_null() {
        return NEG_EINVAL;
    }
    // SAFETY: `pack` is non-NULL and holds `buflen` bytes by the caller's contract.
    unsafe { build_pack_into(uas, pack.cast::<u8>(), buflen) }
}

/// `odid_message_build_pack` into `buf[..buf_size]`; also the pack part of
/// the Wi-Fi frame builders. Returns the pack length or the negative code.
///
/// # Safety
/// `buf` is non-NULL and points to `buf_size` writable bytes.
pub(crate) unsafe fn build_pack_into(uas: &ODID_UAS_Data, buf: *mut u8, buf_size: usize) -> c_int {
    let Ok((pack, count)) = convert::collect_pack(uas) else { return NEG_EINVAL };
    let len = 3 + ODID_MESSAGE_SIZE * count;
    if len > buf_size {
        return NEG_ENOMEM;
    }
    let Some(pack) = pack.get(..len) else { return NEG_EINVAL };
    if !convert::check_pack(pack) {
        return -1;
    }
    // SAFETY: len ≤ buf_size (checked above), so the caller's contract covers
    // it; `uas` is not used from here on, so the bytes may overlap it.
    let Some(out) = (unsafe { bytes_mut(buf, len) }) else { return NEG_EINVAL };
    out.copy_from_slice(pack);
    len as c_int
}

/// `odid_message_process_pack`: initialise `uas`, then `decodeMessagePack`.
/// Returns the pack length `3 + 25·n`, `-ENOMEM` if `buflen` is shorter than
/// that (or than the 3 header bytes: the reference reads the count byte
/// before checking), −1 if decoding fails or a pointer is NULL.
///
/// # Safety
/// `uas` is NULL or points to writable memory for an `ODID_UAS_Data`; `pack`
/// is NULL or points to `buflen` readable bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn odid_message_process_pack(uas: *mut ODID_UAS_Data, pack: *const u8, buflen: usize) -> c_int {
    if pack.is_null() {
        return -1;
    }
    // SAFETY: the caller's contract, passed on.
    unsafe { process_pack(uas, pack, buflen) }
}

/// The body of `odid_message_process_pack`.
///
/// # Safety
/// As `odid_message_process_pack`, with `pack` non-NULL.
pub(crate) unsafe fn process_pack(uas: *mut ODID_UAS_Data, pack: *const u8, buflen: usize) -> c_int {
    if buflen < 3 {
        return NEG_ENOMEM;
    }
    // SAFETY: 3 ≤ buflen (checked above): the caller's contract covers them.
    let Some(&[_, _, count]) = (unsafe { bytes(pack, 3) }) else { return -1 };
    let size = 3 + ODID_MESSAGE_SIZE * usize::from(count);
    if size > buflen {
        return NEG_ENOMEM;
    }
    // SAFETY: the caller's contract, passed on.
    if !unsafe { write(uas, convert::initial_uas()) } {
        return -1;
    }
    // SAFETY: `uas` was just written whole (initialised), non-NULL and aligned.
    let Some(uas) = (unsafe { uas_mut(uas) }) else { return -1 };
    // SAFETY: size ≤ buflen (checked above): the caller's contract covers it.
    let Some(pack) = (unsafe { bytes(pack, size) }) else { return -1 };
    if convert::decode_pack_into_uas(pack, uas) != ODID_SUCCESS {
        return -1;
    }
    size as c_int
}

// ----------------------------------------------------------------------------
// Accuracy helpers
// ----------------------------------------------------------------------------

/// `createEnumHorizontalAccuracy`: metres (95 %) to the class.
#[unsafe(no_mangle)]
pub extern "C" fn createEnumHorizontalAccuracy(accuracy: f32) -> c_int {
    c_int::from(ridx::HorizontalAccuracy::from_metres(accuracy).code())
}

/// `createEnumVerticalAccuracy`: metres to the class.
#[unsafe(no_mangle)]
pub extern "C" fn createEnumVerticalAccuracy(accuracy: f32) -> c_int {
    c_int::from(ridx::VerticalAccuracy::from_metres(accuracy).code())
}

/// `createEnumSpeedAccuracy`: m/s to the class.
#[unsafe(no_mangle)]
pub extern "C" fn createEnumSpeedAccuracy(accuracy: f32) -> c_int {
    c_int::from(ridx::SpeedAccuracy::from_metres_per_second(accuracy).code())
}

/// `createEnumTimestampAccuracy`: seconds to the class.
#[unsafe(no_mangle)]
pub extern "C" fn createEnumTimestampAccuracy(accuracy: f32) -> c_int {
    c_int::from(ridx::TimestampAccuracy::from_seconds(accuracy).code())
}

/// The class of a C enum value, or `None` outside 0..=15 (the reference's
/// `default:` branch).
fn class<T>(value: CEnum, make: fn(i64) -> Result<T, ridx::EncodeError>) -> Option<T> {
    make(i64::from(value)).ok()
}

/// `decodeHorizontalAccuracy`: the class's bound in metres; unknown and
/// unassigned classes give 18520 as in the reference. 4 NM gives 7408 m
/// (the reference's 7808 is a typo this library does not reproduce).
#[unsafe(no_mangle)]
pub extern "C" fn decodeHorizontalAccuracy(accuracy: CEnum) -> f32 {
    class(accuracy, ridx::HorizontalAccuracy::try_from_i64).and_then(|c| c.bound_metres()).unwrap_or(18520.0)
}

/// `decodeVerticalAccuracy`: metres; unknown and unassigned give 150.
#[unsafe(no_mangle)]
pub extern "C" fn decodeVerticalAccuracy(accuracy: CEnum) -> f32 {
    class(accuracy, ridx::VerticalAccuracy::try_from_i64).and_then(|c| c.bound_metres()).unwrap_or(150.0)
}

/// `decodeSpeedAccuracy`: m/s; unknown and unassigned give 10.
#[unsafe(no_mangle)]
pub extern "C" fn decodeSpeedAccuracy(accuracy: CEnum) -> f32 {
    class(accuracy, ridx::SpeedAccuracy::try_from_i64).and_then(|c| c.bound_metres_per_second()).unwrap_or(10.0)
}

/// `decodeTimestampAccuracy`: seconds; unknown gives 0.
#[unsafe(no_mangle)]
pub extern "C" fn decodeTimestampAccuracy(accuracy: CEnum) -> f32 {
    class(accuracy, ridx::TimestampAccuracy::try_from_i64).and_then(|c| c.bound_seconds()).unwrap_or(0.0)
}

/// Without `std` nothing can unwind and nothing can panic (see the crate
/// docs); should it happen anyway, the core stops here rather than return
/// into C with broken state. Only on bare-metal targets (`target_os =
/// "none"`): on a host, a build without this crate's `std` feature still gets
/// `std` (and its handler) through ridx when another workspace member asks
/// for it.
#[cfg(all(not(feature = "std"), target_os = "none"))]
#[panic_handler]
fn panic(_: &core::panic::PanicInfo<'_>) -> ! {
    loop {
        core::hint::spin_loop();
    }
}
