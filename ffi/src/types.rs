//! The C types of `opendroneid.h`, field for field (C_API.md, "Structures").
//!
//! Every enum-typed field is a [`CEnum`], never a Rust enum (a C caller may
//! store any value of the enum's storage type in one, and a Rust enum holding
//! an undeclared value would be undefined behaviour). [`CEnum`] is `int` on
//! hosts and wherever C enums are `int`-sized; with the feature `short-enums`
//! it is a byte, the layout arm-none-eabi-gcc gives by default
//! (`-fshort-enums`: every ODID enum's values fit in `unsigned char`). `char` arrays
//! are `u8` arrays: same size and alignment as C `char` on every target.
//! The layouts are pinned by the tests at the bottom of this file and by the
//! `_Static_assert`s in `include/opendroneid.h`.
#![allow(non_camel_case_types, non_snake_case)]

use core::ffi::c_int;

/// The storage of a C enum in the structs: `int` (C_API.md's table; x86-64,
/// arm-linux-gnueabihf, arm-none-eabi with `-fno-short-enums`).
#[cfg(not(feature = "short-enums"))]
pub type CEnum = c_int;
/// The storage of a C enum in the structs: one byte, as arm-none-eabi-gcc
/// lays out an enum whose values fit in `unsigned char` under its default
/// `-fshort-enums` (C_API.md, "ARM enums").
#[cfg(feature = "short-enums")]
pub type CEnum = u8;

/// Bytes of one message on the wire (`ODID_MESSAGE_SIZE`).
pub const ODID_MESSAGE_SIZE: usize = 25;
/// `ODID_ID_SIZE`.
pub const ODID_ID_SIZE: usize = 20;
/// `ODID_STR_SIZE`.
pub const ODID_STR_SIZE: usize = 23;
/// `ODID_AUTH_MAX_PAGES` (fixed at 16: the ABI of `ODID_UAS_Data` depends on it).
pub const ODID_AUTH_MAX_PAGES: usize = 16;
/// `ODID_BASIC_ID_MAX_MESSAGES` (fixed at 2 for the same reason).
pub const ODID_BASIC_ID_MAX_MESSAGES: usize = 2;
/// `ODID_PACK_MAX_MESSAGES`.
pub const ODID_PACK_MAX_MESSAGES: usize = 9;
/// `ODID_SUCCESS`.
pub const ODID_SUCCESS: c_int = 0;
/// `ODID_FAIL`.
pub const ODID_FAIL: c_int = 1;
/// `ODID_MESSAGETYPE_PACKED`.
pub const ODID_MESSAGETYPE_PACKED: c_int = 0xF;
/// `ODID_MESSAGETYPE_INVALID`.
pub const ODID_MESSAGETYPE_INVALID: c_int = 0xFF;
/// `-EINVAL` (Linux errno 22, negated), as the reference's Wi-Fi functions return it.
pub const NEG_EINVAL: c_int = -22;
/// `-ENOMEM` (Linux errno 12, negated).
pub const NEG_ENOMEM: c_int = -12;

/// `ODID_BasicID_data`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ODID_BasicID_data {
    pub UAType: CEnum,
    pub IDType: CEnum,
    pub UASID: [u8; ODID_ID_SIZE + 1],
}

/// `ODID_Location_data`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ODID_Location_data {
    pub Status: CEnum,
    pub Direction: f32,
    pub SpeedHorizontal: f32,
    pub SpeedVertical: f32,
    pub Latitude: f64,
    pub Longitude: f64,
    pub AltitudeBaro: f32,
    pub AltitudeGeo: f32,
    pub HeightType: CEnum,
    pub Height: f32,
    pub HorizAccuracy: CEnum,
    pub VertAccuracy: CEnum,
    pub BaroAccuracy: CEnum,
    pub SpeedAccuracy: CEnum,
    pub TSAccuracy: CEnum,
    pub TimeStamp: f32,
}

/// `ODID_Auth_data`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ODID_Auth_data {
    pub DataPage: u8,
    pub AuthType: CEnum,
    pub LastPageIndex: u8,
    pub Length: u8,
    pub Timestamp: u32,
    pub AuthData: [u8; 24],
}

/// `ODID_SelfID_data`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ODID_SelfID_data {
    pub DescType: CEnum,
    pub Desc: [u8; ODID_STR_SIZE + 1],
}

/// `ODID_System_data`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ODID_System_data {
    pub OperatorLocationType: CEnum,
    pub ClassificationType: CEnum,
    pub OperatorLatitude: f64,
    pub OperatorLongitude: f64,
    pub AreaCount: u16,
    pub AreaRadius: u16,
    pub AreaCeiling: f32,
    pub AreaFloor: f32,
    pub CategoryEU: CEnum,
    pub ClassEU: CEnum,
    pub OperatorAltitudeGeo: f32,
    pub Timestamp: u32,
}

/// `ODID_OperatorID_data`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ODID_OperatorID_data {
    pub OperatorIdType: CEnum,
    pub OperatorId: [u8; ODID_ID_SIZE + 1],
}

/// `ODID_UAS_Data`: everything one aircraft sends.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ODID_UAS_Data {
    pub BasicID: [ODID_BasicID_data; ODID_BASIC_ID_MAX_MESSAGES],
    pub Location: ODID_Location_data,
    pub Auth: [ODID_Auth_data; ODID_AUTH_MAX_PAGES],
    pub SelfID: ODID_SelfID_data,
    pub System: ODID_System_data,
    pub OperatorID: ODID_OperatorID_data,
    pub BasicIDValid: [u8; ODID_BASIC_ID_MAX_MESSAGES],
    pub LocationValid: u8,
    pub AuthValid: [u8; ODID_AUTH_MAX_PAGES],
    pub SelfIDValid: u8,
    pub SystemValid: u8,
    pub OperatorIDValid: u8,
}

/// One encoded message, any type (`union ODID_Message_encoded`; C code
/// reaches the bytes as `rawData`).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct ODID_Message_encoded {
    pub rawData: [u8; ODID_MESSAGE_SIZE],
}

/// The encoded (wire) types: 25-byte images, alignment 1. The header declares
/// them as structs (unions for Auth and Message) holding `rawData[25]`.
pub type ODID_BasicID_encoded = ODID_Message_encoded;
/// See [`ODID_BasicID_encoded`].
pub type ODID_Location_encoded = ODID_Message_encoded;
/// See [`ODID_BasicID_encoded`].
pub type ODID_Auth_encoded = ODID_Message_encoded;
/// See [`ODID_BasicID_encoded`].
pub type ODID_SelfID_encoded = ODID_Message_encoded;
/// See [`ODID_BasicID_encoded`].
pub type ODID_System_encoded = ODID_Message_encoded;
/// See [`ODID_BasicID_encoded`].
pub type ODID_OperatorID_encoded = ODID_Message_encoded;

/// `ODID_MessagePack_data`: already-encoded messages to pack.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct ODID_MessagePack_data {
    pub SingleMessageSize: u8,
    pub MsgPackSize: u8,
    pub Messages: [ODID_Message_encoded; ODID_PACK_MAX_MESSAGES],
}

/// `ODID_MessagePack_encoded`: header byte (type 0xF, version), message size,
/// count, 9 slots. 228 bytes.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct ODID_MessagePack_encoded {
    pub TypeAndVersion: u8,
    pub SingleMessageSize: u8,
    pub MsgPackSize: u8,
    pub Messages: [ODID_Message_encoded; ODID_PACK_MAX_MESSAGES],
}

/// The short-enum layout, pinned at compile time on the target the library is
/// built for (the thumbv7em build of `.ci/arm-abi` compiles these). The
/// numbers are arm-none-eabi-gcc's for C_API.md's reference declarations
/// (`tests/arm/reference_layout.h`, default flags); `.ci/arm-abi` checks the
/// header against that compiler's own layout of those declarations.
#[cfg(feature = "short-enums")]
const _: () = {
    use core::mem::{offset_of, size_of};
    assert!(size_of::<CEnum>() == 1);
    assert!(size_of::<ODID_BasicID_data>() == 23);
    assert!(offset_of!(ODID_BasicID_data, IDType) == 1);
    assert!(offset_of!(ODID_BasicID_data, UASID) == 2);
    assert!(size_of::<ODID_Location_data>() == 64);
    assert!(offset_of!(ODID_Location_data, Latitude) == 16);
    assert!(offset_of!(ODID_Location_data, HeightType) == 40);
    assert!(offset_of!(ODID_Location_data, Height) == 44);
    assert!(offset_of!(ODID_Location_data, HorizAccuracy) == 48);
    assert!(offset_of!(ODID_Location_data, TSAccuracy) == 52);
    assert!(offset_of!(ODID_Location_data, TimeStamp) == 56);
    assert!(size_of::<ODID_Auth_data>() == 32);
    assert!(offset_of!(ODID_Auth_data, AuthType) == 1);
    assert!(offset_of!(ODID_Auth_data, Timestamp) == 4);
    assert!(offset_of!(ODID_Auth_data, AuthData) == 8);
    assert!(size_of::<ODID_SelfID_data>() == 25);
    assert!(size_of::<ODID_System_data>() == 48);
    assert!(offset_of!(ODID_System_data, CategoryEU) == 36);
    assert!(offset_of!(ODID_System_data, ClassEU) == 37);
    assert!(offset_of!(ODID_System_data, Timestamp) == 44);
    assert!(size_of::<ODID_OperatorID_data>() == 22);
    assert!(size_of::<ODID_UAS_Data>() == 752);
    assert!(offset_of!(ODID_UAS_Data, Location) == 48);
    assert!(offset_of!(ODID_UAS_Data, Auth) == 112);
    assert!(offset_of!(ODID_UAS_Data, System) == 656);
    assert!(offset_of!(ODID_UAS_Data, BasicIDValid) == 726);
    assert!(offset_of!(ODID_UAS_Data, OperatorIDValid) == 747);
};

// The layout this library was built for, as a symbol it needs from its C
// callers: `opendroneid.h` defines `ridx_odid_caller_short_enums` in every file
// compiled with one-byte enums and `ridx_odid_caller_int_enums` in every file
// compiled with int-sized ones (its section "The ABI, pinned"). A caller
// compiled with the other enum size then fails to link, naming the symbol,
// instead of the two sides reading each other's structs at the wrong offsets.
// The reference sits in `read` (lib.rs), which every encoder, decoder and
// pack function goes through, so `--gc-sections` cannot drop it (8 bytes a
// call site: 0.2 KB of the whole API's flash; `write` as well doubled that). Only on bare
// metal for the int layout: on a host the Rust tests and dynamic loaders
// (ctypes, dlopen) call the library without the header.
#[cfg(feature = "short-enums")]
unsafe extern "C" {
    static ridx_odid_caller_short_enums: u8;
}
#[cfg(all(not(feature = "short-enums"), target_os = "none"))]
unsafe extern "C" {
    static ridx_odid_caller_int_enums: u8;
}

/// Keeps the reference to the caller's layout marker (see above): two
/// instructions, the symbol's address.
#[inline(always)]
pub(crate) fn require_caller_layout() {
    #[cfg(feature = "short-enums")]
    core::hint::black_box(&raw const ridx_odid_caller_short_enums);
    #[cfg(all(not(feature = "short-enums"), target_os = "none"))]
    core::hint::black_box(&raw const ridx_odid_caller_int_enums);
}

// The table below is the int layout's.
#[cfg(all(test, not(feature = "short-enums")))]
mod tests {
    //! C_API.md's table, as Rust sees it: sizes, alignments and the offset of
    //! every field. The header holds the same numbers as `_Static_assert`s.
    use super::*;
    use core::mem::{align_of, offset_of, size_of};

    #[test]
    fn basic_id_data_layout() {
        assert_eq!(size_of::<ODID_BasicID_data>(), 32);
        assert_eq!(align_of::<ODID_BasicID_data>(), 4);
        assert_eq!(offset_of!(ODID_BasicID_data, UAType), 0);
        assert_eq!(offset_of!(ODID_BasicID_data, IDType), 4);
        assert_eq!(offset_of!(ODID_BasicID_data, UASID), 8);
    }

    #[test]
    fn location_data_layout() {
        assert_eq!(size_of::<ODID_Location_data>(), 72);
        assert_eq!(align_of::<ODID_Location_data>(), 8);
        let offsets = [
            (offset_of!(ODID_Location_data, Status), 0),
            (offset_of!(ODID_Location_data, Direction), 4),
            (offset_of!(ODID_Location_data, SpeedHorizontal), 8),
            (offset_of!(ODID_Location_data, SpeedVertical), 12),
            (offset_of!(ODID_Location_data, Latitude), 16),
            (offset_of!(ODID_Location_data, Longitude), 24),
            (offset_of!(ODID_Location_data, AltitudeBaro), 32),
            (offset_of!(ODID_Location_data, AltitudeGeo), 36),
            (offset_of!(ODID_Location_data, HeightType), 40),
            (offset_of!(ODID_Location_data, Height), 44),
            (offset_of!(ODID_Location_data, HorizAccuracy), 48),
            (offset_of!(ODID_Location_data, VertAccuracy), 52),
            (offset_of!(ODID_Location_data, BaroAccuracy), 56),
            (offset_of!(ODID_Location_data, SpeedAccuracy), 60),
            (offset_of!(ODID_Location_data, TSAccuracy), 64),
            (offset_of!(ODID_Location_data, TimeStamp), 68),
        ];
        for (i, (actual, expected)) in offsets.iter().enumerate() {
            assert_eq!(actual, expected, "field {i}");
        }
    }

    #[test]
    fn auth_data_layout() {
        assert_eq!(size_of::<ODID_Auth_data>(), 40);
        assert_eq!(offset_of!(ODID_Auth_data, DataPage), 0);
        assert_eq!(offset_of!(ODID_Auth_data, AuthType), 4);
        assert_eq!(offset_of!(ODID_Auth_data, LastPageIndex), 8);
        assert_eq!(offset_of!(ODID_Auth_data, Length), 9);
        assert_eq!(offset_of!(ODID_Auth_data, Timestamp), 12);
        assert_eq!(offset_of!(ODID_Auth_data, AuthData), 16);
    }

    #[test]
    fn self_id_and_operator_id_data_layout() {
        assert_eq!(size_of::<ODID_SelfID_data>(), 28);
        assert_eq!(offset_of!(ODID_SelfID_data, DescType), 0);
        assert_eq!(offset_of!(ODID_SelfID_data, Desc), 4);
        assert_eq!(size_of::<ODID_OperatorID_data>(), 28);
        assert_eq!(offset_of!(ODID_OperatorID_data, OperatorIdType), 0);
        assert_eq!(offset_of!(ODID_OperatorID_data, OperatorId), 4);
    }

    #[test]
    fn system_data_layout() {
        assert_eq!(size_of::<ODID_System_data>(), 56);
        assert_eq!(align_of::<ODID_System_data>(), 8);
        let offsets = [
            (offset_of!(ODID_System_data, OperatorLocationType), 0),
            (offset_of!(ODID_System_data, ClassificationType), 4),
            (offset_of!(ODID_System_data, OperatorLatitude), 8),
            (offset_of!(ODID_System_data, OperatorLongitude), 16),
            (offset_of!(ODID_System_data, AreaCount), 24),
            (offset_of!(ODID_System_data, AreaRadius), 26),
            (offset_of!(ODID_System_data, AreaCeiling), 28),
            (offset_of!(ODID_System_data, AreaFloor), 32),
            (offset_of!(ODID_System_data, CategoryEU), 36),
            (offset_of!(ODID_System_data, ClassEU), 40),
            (offset_of!(ODID_System_data, OperatorAltitudeGeo), 44),
            (offset_of!(ODID_System_data, Timestamp), 48),
        ];
        for (i, (actual, expected)) in offsets.iter().enumerate() {
            assert_eq!(actual, expected, "field {i}");
        }
    }

    #[test]
    fn uas_data_layout() {
        assert_eq!(size_of::<ODID_UAS_Data>(), 920);
        let offsets = [
            (offset_of!(ODID_UAS_Data, BasicID), 0),
            (offset_of!(ODID_UAS_Data, Location), 64),
            (offset_of!(ODID_UAS_Data, Auth), 136),
            (offset_of!(ODID_UAS_Data, SelfID), 776),
            (offset_of!(ODID_UAS_Data, System), 808),
            (offset_of!(ODID_UAS_Data, OperatorID), 864),
            (offset_of!(ODID_UAS_Data, BasicIDValid), 892),
            (offset_of!(ODID_UAS_Data, LocationValid), 894),
            (offset_of!(ODID_UAS_Data, AuthValid), 895),
            (offset_of!(ODID_UAS_Data, SelfIDValid), 911),
            (offset_of!(ODID_UAS_Data, SystemValid), 912),
            (offset_of!(ODID_UAS_Data, OperatorIDValid), 913),
        ];
        for (i, (actual, expected)) in offsets.iter().enumerate() {
            assert_eq!(actual, expected, "field {i}");
        }
    }

    #[test]
    fn encoded_layouts() {
        assert_eq!(size_of::<ODID_Message_encoded>(), ODID_MESSAGE_SIZE);
        assert_eq!(align_of::<ODID_Message_encoded>(), 1);
        assert_eq!(size_of::<ODID_MessagePack_data>(), 227);
        assert_eq!(offset_of!(ODID_MessagePack_data, SingleMessageSize), 0);
        assert_eq!(offset_of!(ODID_MessagePack_data, MsgPackSize), 1);
        assert_eq!(offset_of!(ODID_MessagePack_data, Messages), 2);
        assert_eq!(size_of::<ODID_MessagePack_encoded>(), 228);
        assert_eq!(align_of::<ODID_MessagePack_encoded>(), 1);
        assert_eq!(offset_of!(ODID_MessagePack_encoded, SingleMessageSize), 1);
        assert_eq!(offset_of!(ODID_MessagePack_encoded, MsgPackSize), 2);
        assert_eq!(offset_of!(ODID_MessagePack_encoded, Messages), 3);
    }
}
