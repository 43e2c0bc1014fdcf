//! The Wi-Fi half of the C API (`wifi.c`): beacon, NAN synchronisation
//! beacon and NAN Service Discovery Frame builders, and the NAN receiver.
//!
//! The frames are ridx's (`ridx::transport::wifi`); this module checks the
//! lengths in the reference's order, so each short buffer gets the
//! reference's code, and only then hands ridx a buffer of exactly the
//! frame's length. Offsets (`../shared/design/TRANSPORTS.md`) count from the
//! 802.11 header.

use crate::types::*;
use crate::{build_pack_into, bytes, bytes_mut, process_pack, read, uas_ref};
use core::ffi::{c_char, c_int};
use ridx::transport::TransportError;
use ridx::transport::wifi::{
    self, ACTION_VENDOR_SPECIFIC, CATEGORY_PUBLIC, DEFAULT_CLUSTER_ID, FC_ACTION, NAN_NETWORK_ID, NAN_OUI_TYPE,
    REMOTE_ID_SERVICE_ID, WFA_OUI, nan_attribute, service_control,
};

/// The management header (FC, duration, 3 addresses, sequence control).
const MGMT_HEADER: usize = 24;
/// TSF (8), beacon interval (2), capability (2).
const BEACON_FIXED: usize = 12;
/// Where the beacon interval sits (after the header and the TSF).
const BEACON_INTERVAL: core::ops::Range<usize> = 32..34;
/// SSID element header (id, length).
const SSID_HEADER: usize = 2;
/// Supported Rates element: id, length 1, one rate.
const SUPPORTED_RATES: usize = 3;
/// Vendor element header: id, length, OUI (3), OUI type.
const VENDOR_HEADER: usize = 6;
/// `ODID_service_info`: the message counter.
const SERVICE_INFO: usize = 1;
/// NAN action header: category, action, OUI (3), OUI type.
const NAN_ACTION_HEADER: usize = 6;
/// Service Descriptor Attribute up to and with its service-info length byte:
/// id, length (2), service ID (6), instance, requestor instance, control, info length.
const SDA_HEADER: usize = 13;
/// The SDA's length field counts the bytes after its 3-byte header: 10 + info.
const SDA_FIXED_BODY: usize = SDA_HEADER - 3;
/// Service Descriptor Extension Attribute: id, length (2), instance, control (2), update indicator.
const SDEA: usize = 7;
/// The NAN synchronisation beacon: header, fixed fields, vendor header and
/// the Master Indication (5), Cluster (16) and Service ID List (9) attributes.
const NAN_SYNC_BEACON: usize = MGMT_HEADER + BEACON_FIXED + VENDOR_HEADER + 5 + 16 + 9;
/// Where the SDA starts in a NAN SDF, and where the pack starts.
const SDA_START: usize = MGMT_HEADER + NAN_ACTION_HEADER;
const NAN_PACK_START: usize = SDA_START + SDA_HEADER + SERVICE_INFO;
/// The longest SSID (802.11-2020 9.4.2.2).
const MAX_SSID: usize = 32;

/// The TSF a beacon carries: microseconds of a monotonic clock, as the
/// reference (`CLOCK_MONOTONIC`). With `std` it counts from the first frame
/// this process builds; without `std` there is no clock and it is 0, as in
/// the reference built without one.
fn tsf_microseconds() -> u64 {
    #[cfg(feature = "std")]
    {
        static EPOCH: std::sync::OnceLock<std::time::Instant> = std::sync::OnceLock::new();
        let epoch = EPOCH.get_or_init(std::time::Instant::now);
        u64::try_from(epoch.elapsed().as_micros()).unwrap_or(u64::MAX)
    }
    #[cfg(not(feature = "std"))]
    {
        0
    }
}

/// The 6-byte MAC address behind a `const char *mac`.
///
/// # Safety
/// `mac` is NULL or points to 6 readable bytes.
unsafe fn mac_of(mac: *const c_char) -> Option<[u8; 6]> {
    // SAFETY: the caller's contract, passed on (c_char and u8 have one layout).
    unsafe { read(mac.cast::<[u8; 6]>()) }
}

fn frame_code(result: Result<usize, TransportError>) -> c_int {
    match result {
        Ok(len) => c_int::try_from(len).unwrap_or(NEG_EINVAL),
        Err(TransportError::BufferTooSmall { .. }) => NEG_ENOMEM,
        Err(_) => NEG_EINVAL,
    }
}

/// `odid_wifi_build_nan_sync_beacon_frame`: the 72-byte NAN synchronisation
/// beacon announcing the Remote ID service from `mac`. Returns its length,
/// `-ENOMEM` if `buf_size` is below 72, `-EINVAL` for a NULL pointer.
///
/// # Safety
/// `mac` is NULL or points to 6 bytes; `buf` is NULL or points to `buf_size`
/// writable bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn odid_wifi_build_nan_sync_beacon_frame(
    mac: *const c_char,
    buf: *mut u8,
    buf_size: usize,
) -> c_int {
    // SAFETY: the caller's contract, passed on.
    let Some(mac) = (unsafe { mac_of(mac) }) else { return NEG_EINVAL };
    if buf.is_null() {
        return NEG_EINVAL;
    }
    if NAN_SYNC_BEACON > buf_size {
        return NEG_ENOMEM;
    }
    // SAFETY: NAN_SYNC_BEACON ≤ buf_size (checked): the caller's contract covers it.
    let Some(out) = (unsafe { bytes_mut(buf, NAN_SYNC_BEACON) }) else { return NEG_EINVAL };
    frame_code(wifi::build_nan_sync_beacon(mac, DEFAULT_CLUSTER_ID, tsf_microseconds(), out))
}

/// `odid_wifi_build_message_pack_nan_action_frame`: a NAN Service Discovery
/// Frame carrying the pack of every valid member of `uas`. Returns the frame
/// length; `-ENOMEM` if it does not fit; `-EINVAL` if no member (or more than
/// 9) is valid or a pointer is NULL.
///
/// # Safety
/// `uas` is NULL or points to an `ODID_UAS_Data`; `mac` is NULL or points to
/// 6 bytes; `buf` is NULL or points to `buf_size` writable bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn odid_wifi_build_message_pack_nan_action_frame(
    uas: *const ODID_UAS_Data,
    mac: *const c_char,
    send_counter: u8,
    buf: *mut u8,
    buf_size: usize,
) -> c_int {
    // SAFETY: the caller's contract, passed on.
    let (Some(uas), Some(mac)) = (unsafe { uas_ref(uas) }, unsafe { mac_of(mac) }) else { return NEG_EINVAL };
    if buf.is_null() {
        return NEG_EINVAL;
    }
    // The reference checks the header, the action header, the SDA and the
    // counter byte one after another, each with -ENOMEM.
    if NAN_PACK_START > buf_size {
        return NEG_ENOMEM;
    }
    let mut pack = [0u8; 228];
    // SAFETY: `pack` is a local 228-byte buffer.
    let pack_len = unsafe { build_pack_into(uas, pack.as_mut_ptr(), pack.len()) };
    let Ok(pack_len) = usize::try_from(pack_len) else { return pack_len };
    let (Some(pack), Some(needed)) = (pack.get(..pack_len), (NAN_PACK_START + SDEA).checked_add(pack_len)) else {
        return NEG_EINVAL;
    };
    // The pack builder's own -ENOMEM, then the SDEA's: either way -ENOMEM.
    if needed > buf_size {
        return NEG_ENOMEM;
    }
    // SAFETY: needed ≤ buf_size (checked): the caller's contract covers it;
    // `uas` was used for the last time above, so `buf` may overlap it.
    let Some(out) = (unsafe { bytes_mut(buf, needed) }) else { return NEG_EINVAL };
    frame_code(wifi::build_nan_sdf(mac, DEFAULT_CLUSTER_ID, send_counter, pack, out))
}

/// `odid_wifi_build_message_pack_beacon_frame`: a beacon from `mac` with the
/// SSID element, the Supported Rates element and the ASD-STAN vendor element
/// carrying the pack. Returns the frame length; `-EINVAL` for an SSID that is
/// NULL, empty or longer than 32 bytes, for no (or more than 9) valid
/// members and for a NULL pointer; `-ENOMEM` if the frame does not fit —
/// checked before the SSID is copied (the reference copies first).
///
/// # Safety
/// `uas` is NULL or points to an `ODID_UAS_Data`; `mac` is NULL or points to
/// 6 bytes; `ssid` is NULL or points to `ssid_len` bytes; `buf` is NULL or
/// points to `buf_size` writable bytes.
#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)] // the C signature
pub unsafe extern "C" fn odid_wifi_build_message_pack_beacon_frame(
    uas: *const ODID_UAS_Data,
    mac: *const c_char,
    ssid: *const c_char,
    ssid_len: usize,
    interval_tu: u16,
    send_counter: u8,
    buf: *mut u8,
    buf_size: usize,
) -> c_int {
    // SAFETY: the caller's contract, passed on.
    let (Some(uas), Some(mac)) = (unsafe { uas_ref(uas) }, unsafe { mac_of(mac) }) else { return NEG_EINVAL };
    if buf.is_null() {
        return NEG_EINVAL;
    }
    // Header, fixed fields and the SSID element header, each with -ENOMEM.
    if MGMT_HEADER + BEACON_FIXED + SSID_HEADER > buf_size {
        return NEG_ENOMEM;
    }
    if ssid.is_null() || ssid_len == 0 || ssid_len > MAX_SSID {
        return NEG_EINVAL;
    }
    // SAFETY: non-NULL, and 1 ≤ ssid_len ≤ 32 bytes by the caller's contract.
    let Some(ssid_bytes) = (unsafe { bytes(ssid.cast::<u8>(), ssid_len) }) else { return NEG_EINVAL };
    // Copied before `buf` is written: the two may overlap.
    let mut ssid_copy = [0u8; MAX_SSID];
    let Some(ssid) = ssid_copy.get_mut(..ssid_len) else { return NEG_EINVAL };
    ssid.copy_from_slice(ssid_bytes);
    let ssid = &*ssid;
    let before_pack =
        MGMT_HEADER + BEACON_FIXED + SSID_HEADER + ssid_len + SUPPORTED_RATES + VENDOR_HEADER + SERVICE_INFO;
    if before_pack > buf_size {
        return NEG_ENOMEM;
    }
    let mut pack = [0u8; 228];
    // SAFETY: `pack` is a local 228-byte buffer.
    let pack_len = unsafe { build_pack_into(uas, pack.as_mut_ptr(), pack.len()) };
    let Ok(pack_len) = usize::try_from(pack_len) else { return pack_len };
    let (Some(pack), Some(needed)) = (pack.get(..pack_len), before_pack.checked_add(pack_len)) else {
        return NEG_EINVAL;
    };
    if needed > buf_size {
        return NEG_ENOMEM;
    }
    // SAFETY: needed ≤ buf_size (checked): the caller's contract covers it;
    // `uas` was used for the last time above, so `buf` may overlap it.
    let Some(out) = (unsafe { bytes_mut(buf, needed) }) else { return NEG_EINVAL };
    let code = frame_code(wifi::build_beacon(mac, ssid, send_counter, pack, tsf_microseconds(), out));
    // ridx writes its default interval; the C API takes it as an argument.
    if let (true, Some(interval)) = (code > 0, out.get_mut(BEACON_INTERVAL)) {
        interval.copy_from_slice(&interval_tu.to_le_bytes());
    }
    code
}

/// Byte `at` of `frame`, or 0 past its end (callers check lengths first).
fn byte(frame: &[u8], at: usize) -> u8 {
    frame.get(at).copied().unwrap_or(0)
}

fn u16_at(frame: &[u8], at: usize) -> u16 {
    u16::from_le_bytes([byte(frame, at), byte(frame, at + 1)])
}

fn matches(frame: &[u8], at: usize, expected: &[u8]) -> bool {
    frame.get(at..at + expected.len()) == Some(expected)
}

/// `odid_wifi_receive_message_pack_nan_action_frame`: checks a received NAN
/// Service Discovery Frame as the reference does (frame control, DA = NAN
/// network ID, public action / vendor / Wi-Fi Alliance NAN, SDA id, service
/// ID, instance 1, control 0x10, both lengths, the SDEA's id, length,
/// instance and control), writes the transmitter's MAC to `mac` and decodes
/// the pack into `uas` (initialised first). Returns 0, `-EINVAL` for a frame
/// that fails a check (or a NULL pointer), `-ENOMEM` for one that lacks only
/// the last byte of its SDEA (as the reference, which gives the pack decoder
/// `buf_size − 50` bytes). Nothing past `buf_size` is read: a frame cut
/// shorter is `-EINVAL`, where the reference may read on.
///
/// # Safety
/// `uas` is NULL or points to writable memory for an `ODID_UAS_Data`; `mac`
/// is NULL or points to 6 writable bytes; `buf` is NULL or points to
/// `buf_size` readable bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn odid_wifi_receive_message_pack_nan_action_frame(
    uas: *mut ODID_UAS_Data,
    mac: *mut c_char,
    buf: *const u8,
    buf_size: usize,
) -> c_int {
    if uas.is_null() || mac.is_null() {
        return NEG_EINVAL;
    }
    // SAFETY: the caller's contract: `buf_size` readable bytes.
    let Some(frame) = (unsafe { bytes(buf, buf_size) }) else { return NEG_EINVAL };
    if frame.len() < MGMT_HEADER {
        return NEG_EINVAL;
    }
    // IEEE80211_FCTL_FTYPE | IEEE80211_FCTL_STYPE = 0x00FC: management, action.
    if u16_at(frame, 0) & 0x00FC != u16::from(FC_ACTION) || !matches(frame, 4, &NAN_NETWORK_ID) {
        return NEG_EINVAL;
    }
    let mut transmitter = [0u8; 6];
    if let Some(sa) = frame.get(10..16) {
        transmitter.copy_from_slice(sa);
    }
    // SAFETY: `mac` is non-NULL (checked) and 6 writable bytes by the caller's contract.
    unsafe { mac.cast::<[u8; 6]>().write_unaligned(transmitter) };

    let action_header = [CATEGORY_PUBLIC, ACTION_VENDOR_SPECIFIC, WFA_OUI[0], WFA_OUI[1], WFA_OUI[2], NAN_OUI_TYPE];
    if frame.len() < SDA_START || !matches(frame, MGMT_HEADER, &action_header) {
        return NEG_EINVAL;
    }
    if frame.len() < SDA_START + SDA_HEADER
        || byte(frame, SDA_START) != nan_attribute::SERVICE_DESCRIPTOR
        || !matches(frame, SDA_START + 3, &REMOTE_ID_SERVICE_ID)
        || byte(frame, SDA_START + 9) != 0x01
        || byte(frame, SDA_START + 11) != service_control::SERVICE_INFO
    {
        return NEG_EINVAL;
    }
    let sda_length = usize::from(u16_at(frame, SDA_START + 1));
    let service_info_length = usize::from(byte(frame, SDA_START + 12));

    // The reference gives the pack decoder buf_size − 43 − 7 bytes (and, on
    // a frame shorter than 50 bytes, a wrapped-around size_t). Here the pack
    // gets what is there, less the SDEA, and never more.
    let pack_room = buf_size.saturating_sub(NAN_PACK_START - SERVICE_INFO + SDEA);
    let pack_start = buf.wrapping_add(NAN_PACK_START);
    let pack_len = if buf_size < NAN_PACK_START {
        -1
    } else {
        // SAFETY: `uas` is writable by the caller's contract; the pack starts
        // at offset 44 ≤ buf_size (checked) and `pack_room` ≤ buf_size − 44
        // bytes of it are readable (buf_size − 50 < buf_size − 44).
        unsafe { process_pack(uas, pack_start, pack_room) }
    };
    let Ok(pack_len) = usize::try_from(pack_len) else { return NEG_EINVAL };
    if service_info_length != SERVICE_INFO + pack_len || sda_length != SDA_FIXED_BODY + service_info_length {
        return NEG_EINVAL;
    }
    let sdea = NAN_PACK_START + pack_len;
    if sdea + SDEA > buf_size {
        return NEG_ENOMEM;
    }
    if byte(frame, sdea) != nan_attribute::SERVICE_DESCRIPTOR_EXTENSION
        || u16_at(frame, sdea + 1) != 4
        || byte(frame, sdea + 3) != 0x01
        || u16_at(frame, sdea + 4) != 0x0200
    {
        return NEG_EINVAL;
    }
    0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn offsets_match_transports_md() {
        // TRANSPORTS.md: the SDA id at 30, the pack at 44, the sync beacon 72 bytes long.
        assert_eq!(SDA_START, 30);
        assert_eq!(NAN_PACK_START, 44);
        assert_eq!(NAN_SYNC_BEACON, 72);
        assert_eq!(BEACON_INTERVAL, 32..34);
    }
}
