/*
 * opendroneid.h — the Open Drone ID C API (ASTM F3411-22a / ASD-STAN EN 4709-002),
 * implemented by ridx (libridx_ffi.a / libridx_ffi.so).
 *
 * Source-compatible with the header of the reference library opendroneid-core-c:
 * the same constants, enumerations, structures (same field order, sizes and
 * offsets, checked below) and functions, with the same return codes. Link
 * libridx_ffi in place of libopendroneid; no caller changes a line.
 *
 * Written for ridx from the interface description in ridx's C_API.md; no text
 * of the reference header is reproduced.
 *
 * ---------------------------------------------------------------------------
 * Differences from the reference (each one deliberate; ffi/README.md has more)
 * ---------------------------------------------------------------------------
 * 1. NULL or misaligned pointers never crash. Message encoders, decoders and
 *    getBasicIDType/getAuthPageNum return ODID_FAIL; decodeOpenDroneID returns
 *    ODID_MESSAGETYPE_INVALID; odid_message_build_pack and the Wi-Fi functions
 *    return -EINVAL; odid_message_process_pack returns -1.
 * 2. A pack count byte above 9 is refused before any message is read
 *    (decodeMessagePack, decodeOpenDroneID: ODID_FAIL / INVALID;
 *    odid_message_process_pack: -ENOMEM if buflen < 3 + 25*n, else -1).
 * 3. odid_message_process_pack with buflen < 3 returns -ENOMEM without reading
 *    the count byte (the reference reads it first), and never reads more than
 *    3 + 25*n bytes, n being the count byte, once that fits in buflen.
 * 4. odid_wifi_receive_message_pack_nan_action_frame never reads past
 *    buf_size: a frame cut short is -EINVAL, or -ENOMEM when only the last byte
 *    of its Service Descriptor Extension Attribute is missing, the codes the
 *    reference gives wherever it stays in bounds (it computes buf_size - 50 as
 *    a size_t, which wraps on frames shorter than 50 bytes, and reads on).
 * 5. odid_wifi_build_message_pack_beacon_frame checks that the SSID fits in
 *    buf before copying it (-ENOMEM); the reference copies it first.
 * 6. decodeHorizontalAccuracy(ODID_HOR_ACC_4NM) returns 7408 m (4 NM). The
 *    reference returns 7808, a typo; it is not reproduced.
 * 7. The encoders refuse NaN in any float or double field (ODID_FAIL). The
 *    reference lets NaN through its range checks and encodes a
 *    platform-specific value.
 * 8. encodeMessagePack writes the 3 + 25*n bytes of the pack and leaves the
 *    remaining slots of the 228-byte struct as they were.
 * 9. The beacon TSF (frame bytes 24-31) is a monotonic microsecond count
 *    starting at the first frame the process builds (reference: the
 *    CLOCK_MONOTONIC value); the no_std (firmware) build writes 0, as the
 *    reference does where it has no clock.
 * 10. ODID_AUTH_MAX_PAGES and ODID_BASIC_ID_MAX_MESSAGES are fixed at 16 and 2:
 *    they change the layout of ODID_UAS_Data, and this library is prebuilt.
 *    Defining them to other values is an error.
 * 11. Not provided: drone_export_gps_data, printByteArray and the print*_data
 *    debugging helpers (text output), and the FRDID_* functions of the French
 *    national format (not Open Drone ID).
 * 12. The encoded (wire) types are 25-byte images reached as `rawData`
 *    (ODID_MessagePack_encoded keeps its named header fields); the reference's
 *    per-field bit-field views of each message are not declared. Their bit
 *    layout depends on the compiler's bit-field allocation; ridx's codec reads
 *    and writes the bytes (see ridx's spec/ for the layout).
 * 13. Input pointers are const (the reference's mostly are not): callers
 *    passing non-const pointers compile unchanged.
 * 14. Both enum layouts of arm-none-eabi-gcc are supported, one per build of
 *    the library (cargo feature short-enums for its default -fshort-enums);
 *    a caller compiled for the other one fails to compile or to link (see
 *    "The ABI, pinned").
 * The float semantics (rounding, clamping, the invalid values) are the
 * reference's, bit for bit: ridx's codec is checked against vectors the
 * reference produced.
 */
#ifndef _OPENDRONEID_H_
#define _OPENDRONEID_H_

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define ODID_MESSAGE_SIZE 25
#define ODID_ID_SIZE 20
#define ODID_STR_SIZE 23
#define ODID_PROTOCOL_VERSION 2

#if defined(ODID_AUTH_MAX_PAGES) && (ODID_AUTH_MAX_PAGES != 16)
#error "libridx_ffi is built with ODID_AUTH_MAX_PAGES 16 (it sets the layout of ODID_UAS_Data)"
#endif
#ifndef ODID_AUTH_MAX_PAGES
#define ODID_AUTH_MAX_PAGES 16
#endif
#if defined(ODID_BASIC_ID_MAX_MESSAGES) && (ODID_BASIC_ID_MAX_MESSAGES != 2)
#error "libridx_ffi is built with ODID_BASIC_ID_MAX_MESSAGES 2 (it sets the layout of ODID_UAS_Data)"
#endif
#ifndef ODID_BASIC_ID_MAX_MESSAGES
#define ODID_BASIC_ID_MAX_MESSAGES 2
#endif

#define ODID_AUTH_PAGE_ZERO_DATA_SIZE 17
#define ODID_AUTH_PAGE_NONZERO_DATA_SIZE 23
/* Bytes of authentication data the pages can carry. */
#define MAX_AUTH_LENGTH (ODID_AUTH_PAGE_ZERO_DATA_SIZE + ODID_AUTH_PAGE_NONZERO_DATA_SIZE * (ODID_AUTH_MAX_PAGES - 1))
#define ODID_PACK_MAX_MESSAGES 9

#define ODID_SUCCESS 0
#define ODID_FAIL 1

/* Ranges the encoders check, and the "invalid / unknown" values. */
#define MIN_DIR 0
#define MAX_DIR 360
#define INV_DIR 361
#define MIN_SPEED_H 0
#define MAX_SPEED_H 254.25f
#define INV_SPEED_H 255
#define MIN_SPEED_V (-62)
#define MAX_SPEED_V 62
#define INV_SPEED_V 63
#define MIN_LAT (-90)
#define MAX_LAT 90
#define MIN_LON (-180)
#define MAX_LON 180
#define MIN_ALT (-1000)
#define MAX_ALT 31767.5f
#define INV_ALT MIN_ALT
#define MAX_TIMESTAMP (60 * 60)
#define INV_TIMESTAMP 0xFFFF
#define MAX_AREA_RADIUS 2550

typedef enum ODID_messagetype {
    ODID_MESSAGETYPE_BASIC_ID = 0,
    ODID_MESSAGETYPE_LOCATION = 1,
    ODID_MESSAGETYPE_AUTH = 2,
    ODID_MESSAGETYPE_SELF_ID = 3,
    ODID_MESSAGETYPE_SYSTEM = 4,
    ODID_MESSAGETYPE_OPERATOR_ID = 5,
    ODID_MESSAGETYPE_PACKED = 15,
    ODID_MESSAGETYPE_INVALID = 255,
} ODID_messagetype_t;

/* One message counter per type; increment it when the content changes. */
typedef enum ODID_msg_counter {
    ODID_MSG_COUNTER_BASIC_ID = 0,
    ODID_MSG_COUNTER_LOCATION = 1,
    ODID_MSG_COUNTER_AUTH = 2,
    ODID_MSG_COUNTER_SELF_ID = 3,
    ODID_MSG_COUNTER_SYSTEM = 4,
    ODID_MSG_COUNTER_OPERATOR_ID = 5,
    ODID_MSG_COUNTER_PACKED = 6,
    ODID_MSG_COUNTER_AMOUNT = 7,
} ODID_msg_counter_t;

typedef enum ODID_idtype {
    ODID_IDTYPE_NONE = 0,
    ODID_IDTYPE_SERIAL_NUMBER = 1,
    ODID_IDTYPE_CAA_REGISTRATION_ID = 2,
    ODID_IDTYPE_UTM_ASSIGNED_UUID = 3,
    ODID_IDTYPE_SPECIFIC_SESSION_ID = 4,
} ODID_idtype_t;

typedef enum ODID_uatype {
    ODID_UATYPE_NONE = 0,
    ODID_UATYPE_AEROPLANE = 1,
    ODID_UATYPE_HELICOPTER_OR_MULTIROTOR = 2,
    ODID_UATYPE_GYROPLANE = 3,
    ODID_UATYPE_HYBRID_LIFT = 4,
    ODID_UATYPE_ORNITHOPTER = 5,
    ODID_UATYPE_GLIDER = 6,
    ODID_UATYPE_KITE = 7,
    ODID_UATYPE_FREE_BALLOON = 8,
    ODID_UATYPE_CAPTIVE_BALLOON = 9,
    ODID_UATYPE_AIRSHIP = 10,
    ODID_UATYPE_FREE_FALL_PARACHUTE = 11,
    ODID_UATYPE_ROCKET = 12,
    ODID_UATYPE_TETHERED_POWERED_AIRCRAFT = 13,
    ODID_UATYPE_GROUND_OBSTACLE = 14,
    ODID_UATYPE_OTHER = 15,
} ODID_uatype_t;

typedef enum ODID_status {
    ODID_STATUS_UNDECLARED = 0,
    ODID_STATUS_GROUND = 1,
    ODID_STATUS_AIRBORNE = 2,
    ODID_STATUS_EMERGENCY = 3,
    ODID_STATUS_REMOTE_ID_SYSTEM_FAILURE = 4,
} ODID_status_t;

typedef enum ODID_Height_reference {
    ODID_HEIGHT_REF_OVER_TAKEOFF = 0,
    ODID_HEIGHT_REF_OVER_GROUND = 1,
} ODID_Height_reference_t;

typedef enum ODID_Horizontal_accuracy {
    ODID_HOR_ACC_UNKNOWN = 0,
    ODID_HOR_ACC_10NM = 1,
    ODID_HOR_ACC_4NM = 2,
    ODID_HOR_ACC_2NM = 3,
    ODID_HOR_ACC_1NM = 4,
    ODID_HOR_ACC_0_5NM = 5,
    ODID_HOR_ACC_0_3NM = 6,
    ODID_HOR_ACC_0_1NM = 7,
    ODID_HOR_ACC_0_05NM = 8,
    ODID_HOR_ACC_30_METER = 9,
    ODID_HOR_ACC_10_METER = 10,
    ODID_HOR_ACC_3_METER = 11,
    ODID_HOR_ACC_1_METER = 12,
} ODID_Horizontal_accuracy_t;

typedef enum ODID_Vertical_accuracy {
    ODID_VER_ACC_UNKNOWN = 0,
    ODID_VER_ACC_150_METER = 1,
    ODID_VER_ACC_45_METER = 2,
    ODID_VER_ACC_25_METER = 3,
    ODID_VER_ACC_10_METER = 4,
    ODID_VER_ACC_3_METER = 5,
    ODID_VER_ACC_1_METER = 6,
} ODID_Vertical_accuracy_t;

typedef enum ODID_Speed_accuracy {
    ODID_SPEED_ACC_UNKNOWN = 0,
    ODID_SPEED_ACC_10_METERS_PER_SECOND = 1,
    ODID_SPEED_ACC_3_METERS_PER_SECOND = 2,
    ODID_SPEED_ACC_1_METERS_PER_SECOND = 3,
    ODID_SPEED_ACC_0_3_METERS_PER_SECOND = 4,
} ODID_Speed_accuracy_t;

typedef enum ODID_Timestamp_accuracy {
    ODID_TIME_ACC_UNKNOWN = 0,
    ODID_TIME_ACC_0_1_SECOND = 1,
    ODID_TIME_ACC_0_2_SECOND = 2,
    ODID_TIME_ACC_0_3_SECOND = 3,
    ODID_TIME_ACC_0_4_SECOND = 4,
    ODID_TIME_ACC_0_5_SECOND = 5,
    ODID_TIME_ACC_0_6_SECOND = 6,
    ODID_TIME_ACC_0_7_SECOND = 7,
    ODID_TIME_ACC_0_8_SECOND = 8,
    ODID_TIME_ACC_0_9_SECOND = 9,
    ODID_TIME_ACC_1_0_SECOND = 10,
    ODID_TIME_ACC_1_1_SECOND = 11,
    ODID_TIME_ACC_1_2_SECOND = 12,
    ODID_TIME_ACC_1_3_SECOND = 13,
    ODID_TIME_ACC_1_4_SECOND = 14,
    ODID_TIME_ACC_1_5_SECOND = 15,
} ODID_Timestamp_accuracy_t;

typedef enum ODID_authtype {
    ODID_AUTH_NONE = 0,
    ODID_AUTH_UAS_ID_SIGNATURE = 1,
    ODID_AUTH_OPERATOR_ID_SIGNATURE = 2,
    ODID_AUTH_MESSAGE_SET_SIGNATURE = 3,
    ODID_AUTH_NETWORK_REMOTE_ID = 4,
    ODID_AUTH_SPECIFIC_AUTHENTICATION = 5,
} ODID_authtype_t;

typedef enum ODID_desctype {
    ODID_DESC_TYPE_TEXT = 0,
    ODID_DESC_TYPE_EMERGENCY = 1,
    ODID_DESC_TYPE_EXTENDED_STATUS = 2,
} ODID_desctype_t;

typedef enum ODID_operatorIdType {
    ODID_OPERATOR_ID = 0,
} ODID_operatorIdType_t;

typedef enum ODID_operator_location_type {
    ODID_OPERATOR_LOCATION_TYPE_TAKEOFF = 0,
    ODID_OPERATOR_LOCATION_TYPE_LIVE_GNSS = 1,
    ODID_OPERATOR_LOCATION_TYPE_FIXED = 2,
} ODID_operator_location_type_t;

typedef enum ODID_classification_type {
    ODID_CLASSIFICATION_TYPE_UNDECLARED = 0,
    ODID_CLASSIFICATION_TYPE_EU = 1,
} ODID_classification_type_t;

typedef enum ODID_category_EU {
    ODID_CATEGORY_EU_UNDECLARED = 0,
    ODID_CATEGORY_EU_OPEN = 1,
    ODID_CATEGORY_EU_SPECIFIC = 2,
    ODID_CATEGORY_EU_CERTIFIED = 3,
} ODID_category_EU_t;

typedef enum ODID_class_EU {
    ODID_CLASS_EU_UNDECLARED = 0,
    ODID_CLASS_EU_CLASS_0 = 1,
    ODID_CLASS_EU_CLASS_1 = 2,
    ODID_CLASS_EU_CLASS_2 = 3,
    ODID_CLASS_EU_CLASS_3 = 4,
    ODID_CLASS_EU_CLASS_4 = 5,
    ODID_CLASS_EU_CLASS_5 = 6,
    ODID_CLASS_EU_CLASS_6 = 7,
} ODID_class_EU_t;

/* ---- The messages' values, unpacked (what a program fills in and reads) ---- */

typedef struct ODID_BasicID_data {
    ODID_uatype_t UAType;
    ODID_idtype_t IDType;
    char UASID[ODID_ID_SIZE + 1]; /* text for serial/CAA IDs, 20 raw bytes otherwise */
} ODID_BasicID_data;

typedef struct ODID_Location_data {
    ODID_status_t Status;
    float Direction;       /* degrees over ground, 0..360; 361: unknown */
    float SpeedHorizontal; /* m/s, 0..254.25; 255: unknown */
    float SpeedVertical;   /* m/s, up positive, -62..62; 63: unknown */
    double Latitude;       /* degrees; 0,0: unknown */
    double Longitude;
    float AltitudeBaro; /* m; -1000: unknown */
    float AltitudeGeo;  /* m (WGS-84 HAE); -1000: unknown */
    ODID_Height_reference_t HeightType;
    float Height; /* m; -1000: unknown */
    ODID_Horizontal_accuracy_t HorizAccuracy;
    ODID_Vertical_accuracy_t VertAccuracy;
    ODID_Vertical_accuracy_t BaroAccuracy;
    ODID_Speed_accuracy_t SpeedAccuracy;
    ODID_Timestamp_accuracy_t TSAccuracy;
    float TimeStamp; /* s after the full hour, 0..3600; 0xFFFF: unknown */
} ODID_Location_data;

typedef struct ODID_Auth_data {
    uint8_t DataPage; /* 0..15 */
    ODID_authtype_t AuthType;
    uint8_t LastPageIndex; /* page 0 only */
    uint8_t Length;        /* page 0 only: bytes of authentication data */
    uint32_t Timestamp;    /* page 0 only: s since 2019-01-01 00:00 UTC */
    uint8_t AuthData[ODID_AUTH_PAGE_NONZERO_DATA_SIZE + 1]; /* page 0 sends 17 bytes, others 23 */
} ODID_Auth_data;

typedef struct ODID_SelfID_data {
    ODID_desctype_t DescType;
    char Desc[ODID_STR_SIZE + 1];
} ODID_SelfID_data;

typedef struct ODID_System_data {
    ODID_operator_location_type_t OperatorLocationType;
    ODID_classification_type_t ClassificationType;
    double OperatorLatitude;
    double OperatorLongitude;
    uint16_t AreaCount;
    uint16_t AreaRadius; /* m, 0..2550, sent in steps of 10 */
    float AreaCeiling;   /* m; -1000: unknown */
    float AreaFloor;
    ODID_category_EU_t CategoryEU;
    ODID_class_EU_t ClassEU;
    float OperatorAltitudeGeo;
    uint32_t Timestamp; /* s since 2019-01-01 00:00 UTC */
} ODID_System_data;

typedef struct ODID_OperatorID_data {
    ODID_operatorIdType_t OperatorIdType;
    char OperatorId[ODID_ID_SIZE + 1];
} ODID_OperatorID_data;

/* ---- Encoded (wire) messages: 25-byte images ---- */

typedef struct ODID_BasicID_encoded {
    uint8_t rawData[ODID_MESSAGE_SIZE];
} ODID_BasicID_encoded;

typedef struct ODID_Location_encoded {
    uint8_t rawData[ODID_MESSAGE_SIZE];
} ODID_Location_encoded;

typedef union ODID_Auth_encoded {
    uint8_t rawData[ODID_MESSAGE_SIZE];
} ODID_Auth_encoded;

typedef struct ODID_SelfID_encoded {
    uint8_t rawData[ODID_MESSAGE_SIZE];
} ODID_SelfID_encoded;

typedef struct ODID_System_encoded {
    uint8_t rawData[ODID_MESSAGE_SIZE];
} ODID_System_encoded;

typedef struct ODID_OperatorID_encoded {
    uint8_t rawData[ODID_MESSAGE_SIZE];
} ODID_OperatorID_encoded;

typedef union ODID_Message_encoded {
    uint8_t rawData[ODID_MESSAGE_SIZE];
    ODID_BasicID_encoded basicId;
    ODID_Location_encoded location;
    ODID_Auth_encoded auth;
    ODID_SelfID_encoded selfId;
    ODID_System_encoded system;
    ODID_OperatorID_encoded operatorId;
} ODID_Message_encoded;

typedef struct ODID_MessagePack_encoded {
    uint8_t ProtoVersion : 4; /* byte 0, low nibble */
    uint8_t MessageType : 4;  /* byte 0, high nibble: 0xF */
    uint8_t SingleMessageSize; /* 25 */
    uint8_t MsgPackSize;       /* n, 1..9 */
    ODID_Message_encoded Messages[ODID_PACK_MAX_MESSAGES];
} ODID_MessagePack_encoded;

/* Already-encoded messages to put in a pack (encodeMessagePack). */
typedef struct ODID_MessagePack_data {
    uint8_t SingleMessageSize; /* must be ODID_MESSAGE_SIZE */
    uint8_t MsgPackSize;       /* 1..9 */
    ODID_Message_encoded Messages[ODID_PACK_MAX_MESSAGES];
} ODID_MessagePack_data;

/* Everything one aircraft sends, and which parts of it are valid. */
typedef struct ODID_UAS_Data {
    ODID_BasicID_data BasicID[ODID_BASIC_ID_MAX_MESSAGES];
    ODID_Location_data Location;
    ODID_Auth_data Auth[ODID_AUTH_MAX_PAGES];
    ODID_SelfID_data SelfID;
    ODID_System_data System;
    ODID_OperatorID_data OperatorID;

    uint8_t BasicIDValid[ODID_BASIC_ID_MAX_MESSAGES];
    uint8_t LocationValid;
    uint8_t AuthValid[ODID_AUTH_MAX_PAGES];
    uint8_t SelfIDValid;
    uint8_t SystemValid;
    uint8_t OperatorIDValid;
} ODID_UAS_Data;

/* ---- The ABI, pinned (C_API.md; the Rust side asserts the same numbers) ---- */
#if defined(__cplusplus)
#define ODID_STATIC_ASSERT(cond, msg) static_assert(cond, msg)
#else
#define ODID_STATIC_ASSERT(cond, msg) _Static_assert(cond, msg)
#endif
/* Two layouts, chosen by the compiler's enum size (C_API.md, "ARM enums"):
 * int-sized enums (x86-64, arm-linux-gnueabihf, arm-none-eabi-gcc with
 * -fno-short-enums), and one-byte enums (arm-none-eabi-gcc's default
 * -fshort-enums; every ODID enum fits in unsigned char). GCC and Clang on ARM
 * say which through __ARM_SIZEOF_MINIMAL_ENUM (ACLE). The library is built for
 * one of them (cargo feature short-enums) and needs the marker symbol this
 * header defines below for the same enum size, so linking a caller against
 * the other build fails with an undefined reference to
 * ridx_odid_caller_short_enums or ridx_odid_caller_int_enums instead of
 * corrupting memory. */
#if defined(__ARM_SIZEOF_MINIMAL_ENUM) && __ARM_SIZEOF_MINIMAL_ENUM == 1
#define ODID_SHORT_ENUMS 1
#define ODID_ABI(int_enums, short_enums) (short_enums)
#define ODID_ABI_MARKER ridx_odid_caller_short_enums
#else
#define ODID_SHORT_ENUMS 0
#define ODID_ABI(int_enums, short_enums) (int_enums)
#define ODID_ABI_MARKER ridx_odid_caller_int_enums
#endif
ODID_STATIC_ASSERT(sizeof(int) == 4, "int must be 4 bytes (AAPCS / SysV)");
ODID_STATIC_ASSERT(sizeof(ODID_status_t) == ODID_ABI(4, 1) && sizeof(ODID_Timestamp_accuracy_t) == ODID_ABI(4, 1),
                   "C enums must be int-sized, or one byte where __ARM_SIZEOF_MINIMAL_ENUM is 1 (-fshort-enums)");
ODID_STATIC_ASSERT(sizeof(ODID_BasicID_data) == ODID_ABI(32, 23), "ODID_BasicID_data");
ODID_STATIC_ASSERT(sizeof(ODID_Location_data) == ODID_ABI(72, 64), "ODID_Location_data");
ODID_STATIC_ASSERT(sizeof(ODID_Auth_data) == ODID_ABI(40, 32), "ODID_Auth_data");
ODID_STATIC_ASSERT(sizeof(ODID_SelfID_data) == ODID_ABI(28, 25), "ODID_SelfID_data");
ODID_STATIC_ASSERT(sizeof(ODID_System_data) == ODID_ABI(56, 48), "ODID_System_data");
ODID_STATIC_ASSERT(sizeof(ODID_OperatorID_data) == ODID_ABI(28, 22), "ODID_OperatorID_data");
ODID_STATIC_ASSERT(sizeof(ODID_UAS_Data) == ODID_ABI(920, 752), "ODID_UAS_Data");
ODID_STATIC_ASSERT(sizeof(ODID_Message_encoded) == ODID_MESSAGE_SIZE, "ODID_Message_encoded");
ODID_STATIC_ASSERT(sizeof(ODID_Auth_encoded) == ODID_MESSAGE_SIZE, "ODID_Auth_encoded");
ODID_STATIC_ASSERT(sizeof(ODID_MessagePack_encoded) == 228, "ODID_MessagePack_encoded");
ODID_STATIC_ASSERT(sizeof(ODID_MessagePack_data) == 227, "ODID_MessagePack_data");
ODID_STATIC_ASSERT(offsetof(ODID_BasicID_data, UAType) == 0, "ODID_BasicID_data.UAType");
ODID_STATIC_ASSERT(offsetof(ODID_BasicID_data, IDType) == ODID_ABI(4, 1), "ODID_BasicID_data.IDType");
ODID_STATIC_ASSERT(offsetof(ODID_BasicID_data, UASID) == ODID_ABI(8, 2), "ODID_BasicID_data.UASID");
ODID_STATIC_ASSERT(offsetof(ODID_Location_data, Status) == 0, "ODID_Location_data.Status");
ODID_STATIC_ASSERT(offsetof(ODID_Location_data, Direction) == 4, "ODID_Location_data.Direction");
ODID_STATIC_ASSERT(offsetof(ODID_Location_data, SpeedHorizontal) == 8, "ODID_Location_data.SpeedHorizontal");
ODID_STATIC_ASSERT(offsetof(ODID_Location_data, SpeedVertical) == 12, "ODID_Location_data.SpeedVertical");
ODID_STATIC_ASSERT(offsetof(ODID_Location_data, Latitude) == 16, "ODID_Location_data.Latitude");
ODID_STATIC_ASSERT(offsetof(ODID_Location_data, Longitude) == 24, "ODID_Location_data.Longitude");
ODID_STATIC_ASSERT(offsetof(ODID_Location_data, AltitudeBaro) == 32, "ODID_Location_data.AltitudeBaro");
ODID_STATIC_ASSERT(offsetof(ODID_Location_data, AltitudeGeo) == 36, "ODID_Location_data.AltitudeGeo");
ODID_STATIC_ASSERT(offsetof(ODID_Location_data, HeightType) == 40, "ODID_Location_data.HeightType");
ODID_STATIC_ASSERT(offsetof(ODID_Location_data, Height) == 44, "ODID_Location_data.Height");
ODID_STATIC_ASSERT(offsetof(ODID_Location_data, HorizAccuracy) == ODID_ABI(48, 48), "ODID_Location_data.HorizAccuracy");
ODID_STATIC_ASSERT(offsetof(ODID_Location_data, VertAccuracy) == ODID_ABI(52, 49), "ODID_Location_data.VertAccuracy");
ODID_STATIC_ASSERT(offsetof(ODID_Location_data, BaroAccuracy) == ODID_ABI(56, 50), "ODID_Location_data.BaroAccuracy");
ODID_STATIC_ASSERT(offsetof(ODID_Location_data, SpeedAccuracy) == ODID_ABI(60, 51), "ODID_Location_data.SpeedAccuracy");
ODID_STATIC_ASSERT(offsetof(ODID_Location_data, TSAccuracy) == ODID_ABI(64, 52), "ODID_Location_data.TSAccuracy");
ODID_STATIC_ASSERT(offsetof(ODID_Location_data, TimeStamp) == ODID_ABI(68, 56), "ODID_Location_data.TimeStamp");
ODID_STATIC_ASSERT(offsetof(ODID_Auth_data, DataPage) == 0, "ODID_Auth_data.DataPage");
ODID_STATIC_ASSERT(offsetof(ODID_Auth_data, AuthType) == ODID_ABI(4, 1), "ODID_Auth_data.AuthType");
ODID_STATIC_ASSERT(offsetof(ODID_Auth_data, LastPageIndex) == ODID_ABI(8, 2), "ODID_Auth_data.LastPageIndex");
ODID_STATIC_ASSERT(offsetof(ODID_Auth_data, Length) == ODID_ABI(9, 3), "ODID_Auth_data.Length");
ODID_STATIC_ASSERT(offsetof(ODID_Auth_data, Timestamp) == ODID_ABI(12, 4), "ODID_Auth_data.Timestamp");
ODID_STATIC_ASSERT(offsetof(ODID_Auth_data, AuthData) == ODID_ABI(16, 8), "ODID_Auth_data.AuthData");
ODID_STATIC_ASSERT(offsetof(ODID_SelfID_data, DescType) == 0, "ODID_SelfID_data.DescType");
ODID_STATIC_ASSERT(offsetof(ODID_SelfID_data, Desc) == ODID_ABI(4, 1), "ODID_SelfID_data.Desc");
ODID_STATIC_ASSERT(offsetof(ODID_OperatorID_data, OperatorIdType) == 0, "ODID_OperatorID_data.OperatorIdType");
ODID_STATIC_ASSERT(offsetof(ODID_OperatorID_data, OperatorId) == ODID_ABI(4, 1), "ODID_OperatorID_data.OperatorId");
ODID_STATIC_ASSERT(offsetof(ODID_System_data, OperatorLocationType) == 0, "ODID_System_data.OperatorLocationType");
ODID_STATIC_ASSERT(offsetof(ODID_System_data, ClassificationType) == ODID_ABI(4, 1), "ODID_System_data.ClassificationType");
ODID_STATIC_ASSERT(offsetof(ODID_System_data, OperatorLatitude) == 8, "ODID_System_data.OperatorLatitude");
ODID_STATIC_ASSERT(offsetof(ODID_System_data, OperatorLongitude) == 16, "ODID_System_data.OperatorLongitude");
ODID_STATIC_ASSERT(offsetof(ODID_System_data, AreaCount) == 24, "ODID_System_data.AreaCount");
ODID_STATIC_ASSERT(offsetof(ODID_System_data, AreaRadius) == 26, "ODID_System_data.AreaRadius");
ODID_STATIC_ASSERT(offsetof(ODID_System_data, AreaCeiling) == 28, "ODID_System_data.AreaCeiling");
ODID_STATIC_ASSERT(offsetof(ODID_System_data, AreaFloor) == 32, "ODID_System_data.AreaFloor");
ODID_STATIC_ASSERT(offsetof(ODID_System_data, CategoryEU) == 36, "ODID_System_data.CategoryEU");
ODID_STATIC_ASSERT(offsetof(ODID_System_data, ClassEU) == ODID_ABI(40, 37), "ODID_System_data.ClassEU");
ODID_STATIC_ASSERT(offsetof(ODID_System_data, OperatorAltitudeGeo) == ODID_ABI(44, 40), "ODID_System_data.OperatorAltitudeGeo");
ODID_STATIC_ASSERT(offsetof(ODID_System_data, Timestamp) == ODID_ABI(48, 44), "ODID_System_data.Timestamp");
ODID_STATIC_ASSERT(offsetof(ODID_UAS_Data, BasicID) == 0, "ODID_UAS_Data.BasicID");
ODID_STATIC_ASSERT(offsetof(ODID_UAS_Data, Location) == ODID_ABI(64, 48), "ODID_UAS_Data.Location");
ODID_STATIC_ASSERT(offsetof(ODID_UAS_Data, Auth) == ODID_ABI(136, 112), "ODID_UAS_Data.Auth");
ODID_STATIC_ASSERT(offsetof(ODID_UAS_Data, SelfID) == ODID_ABI(776, 624), "ODID_UAS_Data.SelfID");
ODID_STATIC_ASSERT(offsetof(ODID_UAS_Data, System) == ODID_ABI(808, 656), "ODID_UAS_Data.System");
ODID_STATIC_ASSERT(offsetof(ODID_UAS_Data, OperatorID) == ODID_ABI(864, 704), "ODID_UAS_Data.OperatorID");
ODID_STATIC_ASSERT(offsetof(ODID_UAS_Data, BasicIDValid) == ODID_ABI(892, 726), "ODID_UAS_Data.BasicIDValid");
ODID_STATIC_ASSERT(offsetof(ODID_UAS_Data, LocationValid) == ODID_ABI(894, 728), "ODID_UAS_Data.LocationValid");
ODID_STATIC_ASSERT(offsetof(ODID_UAS_Data, AuthValid) == ODID_ABI(895, 729), "ODID_UAS_Data.AuthValid");
ODID_STATIC_ASSERT(offsetof(ODID_UAS_Data, SelfIDValid) == ODID_ABI(911, 745), "ODID_UAS_Data.SelfIDValid");
ODID_STATIC_ASSERT(offsetof(ODID_UAS_Data, SystemValid) == ODID_ABI(912, 746), "ODID_UAS_Data.SystemValid");
ODID_STATIC_ASSERT(offsetof(ODID_UAS_Data, OperatorIDValid) == ODID_ABI(913, 747), "ODID_UAS_Data.OperatorIDValid");
ODID_STATIC_ASSERT(offsetof(ODID_MessagePack_data, SingleMessageSize) == 0, "ODID_MessagePack_data.SingleMessageSize");
ODID_STATIC_ASSERT(offsetof(ODID_MessagePack_data, MsgPackSize) == 1, "ODID_MessagePack_data.MsgPackSize");
ODID_STATIC_ASSERT(offsetof(ODID_MessagePack_data, Messages) == 2, "ODID_MessagePack_data.Messages");
ODID_STATIC_ASSERT(offsetof(ODID_MessagePack_encoded, SingleMessageSize) == 1, "ODID_MessagePack_encoded.SingleMessageSize");
ODID_STATIC_ASSERT(offsetof(ODID_MessagePack_encoded, MsgPackSize) == 2, "ODID_MessagePack_encoded.MsgPackSize");
ODID_STATIC_ASSERT(offsetof(ODID_MessagePack_encoded, Messages) == 3, "ODID_MessagePack_encoded.Messages");
#undef ODID_STATIC_ASSERT
/* The marker the library built for this enum size needs (a weak definition
 * in every file including this header, so any number of them link): the
 * short-enums build of libridx_ffi.a refers to ridx_odid_caller_short_enums,
 * the int build for bare metal to ridx_odid_caller_int_enums. */
extern const unsigned char ODID_ABI_MARKER;
#if defined(__GNUC__)
__attribute__((weak))
#endif
#if defined(__cplusplus)
extern /* a const at namespace scope is file-local in C++ without it */
#endif
const unsigned char ODID_ABI_MARKER = ODID_ABI(4, 1);
#undef ODID_ABI
#undef ODID_ABI_MARKER

/* ---- Initialisers: zero, then the "unknown" values. NULL: nothing. ---- */
void odid_initBasicIDData(ODID_BasicID_data *data);
void odid_initLocationData(ODID_Location_data *data);
void odid_initAuthData(ODID_Auth_data *data);
void odid_initSelfIDData(ODID_SelfID_data *data);
void odid_initSystemData(ODID_System_data *data);
void odid_initOperatorIDData(ODID_OperatorID_data *data);
void odid_initMessagePackData(ODID_MessagePack_data *data);
void odid_initUasData(ODID_UAS_Data *data);

/* ---- Encoders: range-check, then encode. ODID_SUCCESS, or ODID_FAIL. ---- */
int encodeBasicIDMessage(ODID_BasicID_encoded *outEncoded, const ODID_BasicID_data *inData);
int encodeLocationMessage(ODID_Location_encoded *outEncoded, const ODID_Location_data *inData);
int encodeAuthMessage(ODID_Auth_encoded *outEncoded, const ODID_Auth_data *inData);
int encodeSelfIDMessage(ODID_SelfID_encoded *outEncoded, const ODID_SelfID_data *inData);
int encodeSystemMessage(ODID_System_encoded *outEncoded, const ODID_System_data *inData);
int encodeOperatorIDMessage(ODID_OperatorID_encoded *outEncoded, const ODID_OperatorID_data *inData);
int encodeMessagePack(ODID_MessagePack_encoded *outEncoded, const ODID_MessagePack_data *inData);

/* ---- Decoders: ODID_SUCCESS, or ODID_FAIL (wrong type, bad Auth page 0). ---- */
int decodeBasicIDMessage(ODID_BasicID_data *outData, const ODID_BasicID_encoded *inEncoded);
int decodeLocationMessage(ODID_Location_data *outData, const ODID_Location_encoded *inEncoded);
int decodeAuthMessage(ODID_Auth_data *outData, const ODID_Auth_encoded *inEncoded);
int decodeSelfIDMessage(ODID_SelfID_data *outData, const ODID_SelfID_encoded *inEncoded);
int decodeSystemMessage(ODID_System_data *outData, const ODID_System_encoded *inEncoded);
int decodeOperatorIDMessage(ODID_OperatorID_data *outData, const ODID_OperatorID_encoded *inEncoded);
/* The caller initialises uas (odid_initUasData) before decoding into it. */
int decodeMessagePack(ODID_UAS_Data *uasData, const ODID_MessagePack_encoded *pack);

int getBasicIDType(const ODID_BasicID_encoded *inEncoded, enum ODID_idtype *idType);
int getAuthPageNum(const ODID_Auth_encoded *inEncoded, int *pageNum);
ODID_messagetype_t decodeMessageType(uint8_t byte);
/* One 25-byte message, or a whole pack, into uas; the type decoded or INVALID. */
ODID_messagetype_t decodeOpenDroneID(ODID_UAS_Data *uasData, const uint8_t *msgData);

/* ---- Accuracy classes ---- */
ODID_Horizontal_accuracy_t createEnumHorizontalAccuracy(float Accuracy);
ODID_Vertical_accuracy_t createEnumVerticalAccuracy(float Accuracy);
ODID_Speed_accuracy_t createEnumSpeedAccuracy(float Accuracy);
ODID_Timestamp_accuracy_t createEnumTimestampAccuracy(float Accuracy);
/* The class's bound. ODID_HOR_ACC_4NM gives 7408 m (not the reference's 7808). */
float decodeHorizontalAccuracy(ODID_Horizontal_accuracy_t Accuracy);
float decodeVerticalAccuracy(ODID_Vertical_accuracy_t Accuracy);
float decodeSpeedAccuracy(ODID_Speed_accuracy_t Accuracy);
float decodeTimestampAccuracy(ODID_Timestamp_accuracy_t Accuracy);

/* ---- Packs and Wi-Fi frames (reference: wifi.c). EINVAL = 22, ENOMEM = 12. ---- */
/* Every valid member of uas in one pack: 3 + 25*n, -EINVAL (none or > 9 valid), -ENOMEM. */
int odid_message_build_pack(const ODID_UAS_Data *UAS_Data, void *pack, size_t buflen);
/* Initialise uas and decode a pack: 3 + 25*n, -ENOMEM (buflen too short), -1. */
int odid_message_process_pack(ODID_UAS_Data *UAS_Data, const uint8_t *pack, size_t buflen);
/* The frame's length (no FCS), or < 0. mac is 6 bytes. */
int odid_wifi_build_nan_sync_beacon_frame(const char *mac, uint8_t *buf, size_t buf_size);
int odid_wifi_build_message_pack_nan_action_frame(const ODID_UAS_Data *UAS_Data, const char *mac,
                                                  uint8_t send_counter, uint8_t *buf, size_t buf_size);
int odid_wifi_build_message_pack_beacon_frame(const ODID_UAS_Data *UAS_Data, const char *mac, const char *SSID,
                                              size_t SSID_len, uint16_t interval_tu, uint8_t send_counter,
                                              uint8_t *buf, size_t buf_size);
/* 0, or < 0; writes the transmitter's 6-byte MAC and decodes the pack into uas. */
int odid_wifi_receive_message_pack_nan_action_frame(ODID_UAS_Data *UAS_Data, char *mac, const uint8_t *buf,
                                                    size_t buf_size);

#ifdef __cplusplus
}
#endif

#endif /* _OPENDRONEID_H_ */
