//! The `ODID_*_data` structs to and from ridx's messages. Safe code only:
//! every range check and every rounding rule is the codec's (`ridx`), which
//! implements the reference's float semantics bit for bit
//! (`../shared/vectors/README.md`, "Encoding rules observed").

use crate::types::*;
use core::ffi::c_int;
use ridx::wire::until_nul;
use ridx::*;

/// A wire image.
pub type Bytes = [u8; ODID_MESSAGE_SIZE];

/// The first `N` bytes of `array` (`N` ≤ `M`, checked at compile time by the
/// callers' constant sizes; a mismatch gives zeros, never a panic).
fn prefix<const N: usize, const M: usize>(array: &[u8; M]) -> [u8; N] {
    let mut out = [0u8; N];
    for (slot, byte) in out.iter_mut().zip(array.iter()) {
        *slot = *byte;
    }
    out
}

/// Copies `text` into `out` and zero-fills the rest (`safe_dec_copyfill`).
fn fill<const N: usize>(out: &mut [u8; N], text: &[u8]) {
    *out = [0u8; N];
    for (slot, byte) in out.iter_mut().zip(text) {
        *slot = *byte;
    }
}

fn int(code: CEnum) -> i64 {
    i64::from(code)
}

/// `encodeBasicIDMessage`: IDType and UAType 0..15; text IDs (serial, CAA)
/// are copied up to the first NUL (`strncpy`), other IDs as 20 raw bytes.
pub fn encode_basic_id(d: &ODID_BasicID_data) -> Result<Bytes, EncodeError> {
    let id_type = IdType::try_from_i64(int(d.IDType))?;
    let ua_type = UaType::try_from_i64(int(d.UAType))?;
    let raw: [u8; ODID_ID_SIZE] = prefix(&d.UASID);
    let uas_id = if id_type.is_text() { UasId::from_text(&raw)? } else { UasId(raw) };
    Ok(BasicId::new(id_type, ua_type, uas_id).encode())
}

/// `encodeLocationMessage`, every range of `../vectors/README.md`, by the
/// unit constructors one field after the other. Not `Location::from_values`:
/// its fast path beside its constructor fallback would add 1.2 KB to the
/// library's flash on a Cortex-M4F (24,889 → 26,078 bytes, `.ci/ffi`'s
/// footprint link) for fewer instructions on x86.
pub fn encode_location(d: &ODID_Location_data) -> Result<Bytes, EncodeError> {
    Ok(Location::default()
        .with_status(Status::try_from_i64(int(d.Status))?)
        .with_height_type(HeightType::try_from_i64(int(d.HeightType))?)
        .with_direction(Direction::from_degrees(d.Direction)?)
        .with_speed_horizontal(HorizontalSpeed::from_metres_per_second(d.SpeedHorizontal)?)
        .with_speed_vertical(VerticalSpeed::from_metres_per_second(d.SpeedVertical)?)
        .with_latitude(Angle::latitude("latitude", d.Latitude)?)
        .with_longitude(Angle::longitude("longitude", d.Longitude)?)
        .with_altitude_baro(Altitude::from_metres("altitude_baro", d.AltitudeBaro)?)
        .with_altitude_geo(Altitude::from_metres("altitude_geo", d.AltitudeGeo)?)
        .with_height(Altitude::from_metres("height", d.Height)?)
        .with_horiz_accuracy(HorizontalAccuracy::try_from_i64(int(d.HorizAccuracy))?)
        .with_vert_accuracy(VerticalAccuracy::try_from_i64(int(d.VertAccuracy))?)
        .with_baro_accuracy(VerticalAccuracy::try_from_i64(int(d.BaroAccuracy))?)
        .with_speed_accuracy(SpeedAccuracy::try_from_i64(int(d.SpeedAccuracy))?)
        .with_timestamp(TenthsAfterHour::from_seconds(d.TimeStamp)?)
        .with_ts_accuracy(TimestampAccuracy::try_from_i64(int(d.TSAccuracy))?)
        .encode())
}

/// `encodeAuthMessage`: AuthType 0..15, DataPage < 16; page 0 also
/// LastPageIndex < 16 and Length ≤ 17 + 23·LastPageIndex. Page 0 sends
/// `AuthData[0..17]`, other pages `AuthData[0..23]`.
pub fn encode_auth(d: &ODID_Auth_data) -> Result<Bytes, EncodeError> {
    let auth_type = AuthType::try_from_i64(int(d.AuthType))?;
    let page = if d.DataPage == 0 {
        AuthPage::first(d.LastPageIndex, d.Length, Since2019(d.Timestamp), prefix(&d.AuthData))?
    } else {
        AuthPage::other(d.DataPage, prefix(&d.AuthData))?
    };
    Ok(Authentication::new(auth_type, page).encode())
}

/// `encodeSelfIDMessage`: DescType 0..255, `Desc` up to the first NUL.
pub fn encode_self_id(d: &ODID_SelfID_data) -> Result<Bytes, EncodeError> {
    let desc_type = DescType::try_from_i64(int(d.DescType))?;
    let text: [u8; ODID_STR_SIZE] = prefix(&d.Desc);
    Ok(SelfId::from_text(desc_type, &text)?.encode())
}

/// `encodeSystemMessage`, every range of `../vectors/README.md`.
pub fn encode_system(d: &ODID_System_data) -> Result<Bytes, EncodeError> {
    Ok(System::default()
        .with_operator_location_type(OperatorLocationType::try_from_i64(int(d.OperatorLocationType))?)
        .with_classification_type(ClassificationType::try_from_i64(int(d.ClassificationType))?)
        .with_operator_latitude(Angle::latitude("operator_latitude", d.OperatorLatitude)?)
        .with_operator_longitude(Angle::longitude("operator_longitude", d.OperatorLongitude)?)
        .with_area_count(d.AreaCount)
        .with_area_radius(AreaRadius::from_metres(u32::from(d.AreaRadius))?)
        .with_area_ceiling(Altitude::from_metres("area_ceiling", d.AreaCeiling)?)
        .with_area_floor(Altitude::from_metres("area_floor", d.AreaFloor)?)
        .with_category_eu(CategoryEu::try_from_i64(int(d.CategoryEU))?)
        .with_class_eu(ClassEu::try_from_i64(int(d.ClassEU))?)
        .with_operator_altitude_geo(Altitude::from_metres("operator_altitude_geo", d.OperatorAltitudeGeo)?)
        .with_timestamp(Since2019(d.Timestamp))
        .encode())
}

/// `encodeOperatorIDMessage`: OperatorIdType 0..255, `OperatorId` up to the first NUL.
pub fn encode_operator_id(d: &ODID_OperatorID_data) -> Result<Bytes, EncodeError> {
    let id_type = OperatorIdType::try_from_i64(int(d.OperatorIdType))?;
    let text: [u8; ODID_ID_SIZE] = prefix(&d.OperatorId);
    Ok(OperatorId::from_text(id_type, &text)?.encode())
}

/// `decodeBasicIDMessage`. Text IDs are copied up to the first NUL; other
/// IDs as the reference does: 21 bytes, so `UASID[20]` is wire byte 22.
pub fn decode_basic_id(bytes: &Bytes, out: &mut ODID_BasicID_data) -> Result<(), DecodeError> {
    let m = BasicId::decode(bytes)?;
    out.UAType = CEnum::from(m.ua_type().code());
    out.IDType = CEnum::from(m.id_type().code());
    if m.id_type().is_text() {
        fill(&mut out.UASID, m.uas_id_text());
    } else {
        fill(&mut out.UASID, &m.uas_id().0);
        if let (Some(last), Some(reserved)) = (out.UASID.last_mut(), m.reserved().first()) {
            *last = *reserved;
        }
    }
    Ok(())
}

/// `decodeLocationMessage`: the wire values as the reference's floats
/// ([`LocationValues::decode`]; each reading's `wire()` is the reference's
/// float, sentinel included).
pub fn decode_location(bytes: &Bytes, out: &mut ODID_Location_data) -> Result<(), DecodeError> {
    let v = LocationValues::decode(bytes)?;
    *out = ODID_Location_data {
        Status: CEnum::from(v.status.code()),
        Direction: v.direction.wire(),
        SpeedHorizontal: v.speed_horizontal.wire(),
        SpeedVertical: v.speed_vertical.wire(),
        Latitude: v.latitude,
        Longitude: v.longitude,
        AltitudeBaro: v.altitude_baro.wire(),
        AltitudeGeo: v.altitude_geo.wire(),
        HeightType: CEnum::from(v.height_type.code()),
        Height: v.height.wire(),
        HorizAccuracy: CEnum::from(v.horiz_accuracy.code()),
        VertAccuracy: CEnum::from(v.vert_accuracy.code()),
        BaroAccuracy: CEnum::from(v.baro_accuracy.code()),
        SpeedAccuracy: CEnum::from(v.speed_accuracy.code()),
        TSAccuracy: CEnum::from(v.ts_accuracy.code()),
        // INV_TIMESTAMP (0xFFFF on the wire) decodes as 65535.0f.
        TimeStamp: v.timestamp.wire(),
    };
    Ok(())
}

/// `decodeAuthMessage`. Pages other than 0 leave `LastPageIndex`, `Length`
/// and `Timestamp` as they were (the reference does not write them).
pub fn decode_auth(bytes: &Bytes, out: &mut ODID_Auth_data) -> Result<(), DecodeError> {
    let m = Authentication::decode(bytes)?;
    let page = m.page();
    out.DataPage = page.number();
    out.AuthType = CEnum::from(m.auth_type().code());
    if let Some(header) = page.header() {
        out.LastPageIndex = header.last_page_index;
        out.Length = header.length;
        out.Timestamp = header.timestamp.0;
    }
    fill(&mut out.AuthData, page.data());
    Ok(())
}

/// `decodeSelfIDMessage`.
pub fn decode_self_id(bytes: &Bytes, out: &mut ODID_SelfID_data) -> Result<(), DecodeError> {
    let m = SelfId::decode(bytes)?;
    out.DescType = CEnum::from(m.desc_type().code());
    fill(&mut out.Desc, m.text());
    Ok(())
}

/// `decodeSystemMessage`.
pub fn decode_system(bytes: &Bytes, out: &mut ODID_System_data) -> Result<(), DecodeError> {
    let m = System::decode(bytes)?;
    *out = ODID_System_data {
        OperatorLocationType: CEnum::from(m.operator_location_type().code()),
        ClassificationType: CEnum::from(m.classification_type().code()),
        OperatorLatitude: m.operator_latitude().degrees(),
        OperatorLongitude: m.operator_longitude().degrees(),
        AreaCount: m.area_count(),
        AreaRadius: m.area_radius().metres(),
        AreaCeiling: m.area_ceiling().wire_metres(),
        AreaFloor: m.area_floor().wire_metres(),
        CategoryEU: CEnum::from(m.category_eu().code()),
        ClassEU: CEnum::from(m.class_eu().code()),
        OperatorAltitudeGeo: m.operator_altitude_geo().wire_metres(),
        Timestamp: m.timestamp().0,
    };
    Ok(())
}

/// `decodeOperatorIDMessage`.
pub fn decode_operator_id(bytes: &Bytes, out: &mut ODID_OperatorID_data) -> Result<(), DecodeError> {
    let m = OperatorId::decode(bytes)?;
    out.OperatorIdType = CEnum::from(m.operator_id_type().code());
    fill(&mut out.OperatorId, until_nul(m.text()));
    Ok(())
}

/// `decodeMessageType`: the type nibble; 6–14 are `ODID_MESSAGETYPE_INVALID`.
pub fn message_type(byte0: u8) -> c_int {
    match byte0 >> 4 {
        t @ 0..=5 => c_int::from(t),
        0xF => ODID_MESSAGETYPE_PACKED,
        _ => ODID_MESSAGETYPE_INVALID,
    }
}

/// `decodeOpenDroneID` for one 25-byte message (a pack is the caller's):
/// decodes into the member of `uas` its type names and sets its Valid flag.
/// Basic ID slot rule: the first slot whose stored IDType is NONE or the
/// message's own. Auth: the slot is the page number.
pub fn decode_into_uas(bytes: &Bytes, uas: &mut ODID_UAS_Data) -> c_int {
    let [byte0, byte1, ..] = *bytes;
    let ok = match message_type(byte0) {
        0 => {
            let id_type = CEnum::from(byte1 >> 4);
            let slot = uas.BasicID.iter().position(|b| b.IDType == 0 || b.IDType == id_type);
            match slot.and_then(|i| Some((uas.BasicID.get_mut(i)?, uas.BasicIDValid.get_mut(i)?))) {
                Some((basic, valid)) => decode_basic_id(bytes, basic).is_ok() && set(valid),
                None => false,
            }
        }
        1 => decode_location(bytes, &mut uas.Location).is_ok() && set(&mut uas.LocationValid),
        2 => {
            let page = usize::from(byte1 & 0x0F);
            match (uas.Auth.get_mut(page), uas.AuthValid.get_mut(page)) {
                (Some(auth), Some(valid)) => decode_auth(bytes, auth).is_ok() && set(valid),
                _ => false,
            }
        }
        3 => decode_self_id(bytes, &mut uas.SelfID).is_ok() && set(&mut uas.SelfIDValid),
        4 => decode_system(bytes, &mut uas.System).is_ok() && set(&mut uas.SystemValid),
        5 => decode_operator_id(bytes, &mut uas.OperatorID).is_ok() && set(&mut uas.OperatorIDValid),
        _ => false,
    };
    if ok { message_type(byte0) } else { ODID_MESSAGETYPE_INVALID }
}

fn set(flag: &mut u8) -> bool {
    *flag = 1;
    true
}

/// `checkPackContent` and the header rules of `decodeMessagePack`, through
/// ridx's strict pack decoder: type 0xF, message size 25, 1 ≤ n ≤ 9, types
/// ≤ 5 and the per-type limits. `bytes` is exactly `3 + 25·n` long.
pub fn check_pack(bytes: &[u8]) -> bool {
    MessagePack::decode(bytes, PackMode::Strict).is_ok()
}

/// `decodeMessagePack` on a checked pack: each message into `uas` (a message
/// that fails its own decoder is skipped, as in the reference).
pub fn decode_pack_into_uas(bytes: &[u8], uas: &mut ODID_UAS_Data) -> c_int {
    if !check_pack(bytes) {
        return ODID_FAIL;
    }
    let messages = bytes.get(ridx::transport::MESSAGE_PACK_HEADER_SIZE..).unwrap_or(&[]);
    for message in messages.chunks_exact(ODID_MESSAGE_SIZE) {
        if let Ok(message) = <&Bytes>::try_from(message) {
            decode_into_uas(message, uas);
        }
    }
    ODID_SUCCESS
}

/// `odid_initLocationData`'s values.
pub fn initial_location() -> ODID_Location_data {
    ODID_Location_data {
        Direction: 361.0,
        SpeedHorizontal: 255.0,
        SpeedVertical: 63.0,
        AltitudeBaro: -1000.0,
        AltitudeGeo: -1000.0,
        Height: -1000.0,
        ..ODID_Location_data::default()
    }
}

/// `odid_initSystemData`'s values.
pub fn initial_system() -> ODID_System_data {
    ODID_System_data {
        AreaCount: 1,
        AreaCeiling: -1000.0,
        AreaFloor: -1000.0,
        OperatorAltitudeGeo: -1000.0,
        ..ODID_System_data::default()
    }
}

/// `odid_initUasData`'s values: nothing valid, every member initialised.
pub fn initial_uas() -> ODID_UAS_Data {
    ODID_UAS_Data { Location: initial_location(), System: initial_system(), ..ODID_UAS_Data::default() }
}

/// Why `odid_message_build_pack` has nothing to build (both are `-EINVAL`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BuildPackError {
    /// No member is valid, or every valid member failed its encoder.
    NothingValid,
    /// A tenth valid member: a pack holds 9.
    TooMany,
}

/// The members of `uas` that are valid, encoded in pack order (Basic IDs,
/// Location, Auth pages 0–15, Self ID, System, Operator ID) as
/// `odid_message_build_pack` does: a member whose encoder fails is skipped;
/// a tenth valid member is [`BuildPackError::TooMany`], found
/// before that member is encoded. Returns the pack image and its count.
pub fn collect_pack(uas: &ODID_UAS_Data) -> Result<([u8; 228], usize), BuildPackError> {
    let mut pack = [0u8; 228];
    let mut count = 0usize;
    let mut add = |valid: u8, encode: &dyn Fn() -> Result<Bytes, EncodeError>| -> Result<(), BuildPackError> {
        if valid == 0 {
            return Ok(());
        }
        if count >= ODID_PACK_MAX_MESSAGES {
            return Err(BuildPackError::TooMany);
        }
        if let Ok(bytes) = encode() {
            let start = 3 + count * ODID_MESSAGE_SIZE;
            if let Some(slot) = pack.get_mut(start..start + ODID_MESSAGE_SIZE) {
                slot.copy_from_slice(&bytes);
                count += 1;
            }
        }
        Ok(())
    };
    for (valid, basic) in uas.BasicIDValid.iter().zip(&uas.BasicID) {
        add(*valid, &|| encode_basic_id(basic))?;
    }
    add(uas.LocationValid, &|| encode_location(&uas.Location))?;
    for (valid, auth) in uas.AuthValid.iter().zip(&uas.Auth) {
        add(*valid, &|| encode_auth(auth))?;
    }
    add(uas.SelfIDValid, &|| encode_self_id(&uas.SelfID))?;
    add(uas.SystemValid, &|| encode_system(&uas.System))?;
    add(uas.OperatorIDValid, &|| encode_operator_id(&uas.OperatorID))?;
    if count == 0 {
        return Err(BuildPackError::NothingValid);
    }
    let [header, size, n, ..] = &mut pack;
    *header = 0xF0 | ProtocolVersion::F3411_22.code();
    *size = ODID_MESSAGE_SIZE as u8;
    *n = count as u8;
    Ok((pack, count))
}
