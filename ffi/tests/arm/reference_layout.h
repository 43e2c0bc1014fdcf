/*
 * The reference structs of C_API.md's table ("Structures"), declared from that
 * table alone (field order and C types), with enums of the same value ranges.
 * Compiled by the same compiler with the same flags as the probe, they give
 * the layout a firmware built against the reference header gets; the probe
 * (layout_probe.c) checks opendroneid.h against them field by field.
 * Prefixed REF_ so both can be included in one file.
 */
#ifndef REF_LAYOUT_H
#define REF_LAYOUT_H
#include <stdint.h>

typedef enum { REF_UATYPE_MAX = 15 } REF_uatype_t;
typedef enum { REF_IDTYPE_MAX = 4 } REF_idtype_t;
typedef enum { REF_STATUS_MAX = 4 } REF_status_t;
typedef enum { REF_HEIGHT_REF_MAX = 1 } REF_Height_reference_t;
typedef enum { REF_HOR_ACC_MAX = 12 } REF_Horizontal_accuracy_t;
typedef enum { REF_VER_ACC_MAX = 6 } REF_Vertical_accuracy_t;
typedef enum { REF_SPEED_ACC_MAX = 4 } REF_Speed_accuracy_t;
typedef enum { REF_TIME_ACC_MAX = 15 } REF_Timestamp_accuracy_t;
typedef enum { REF_AUTH_MAX = 5 } REF_authtype_t;
typedef enum { REF_DESC_MAX = 2 } REF_desctype_t;
typedef enum { REF_OPERATOR_ID = 0 } REF_operatorIdType_t;
typedef enum { REF_OPLOC_MAX = 2 } REF_operator_location_type_t;
typedef enum { REF_CLASSIFICATION_MAX = 1 } REF_classification_type_t;
typedef enum { REF_CATEGORY_MAX = 3 } REF_category_EU_t;
typedef enum { REF_CLASS_MAX = 7 } REF_class_EU_t;
typedef enum { REF_MESSAGETYPE_INVALID = 255 } REF_messagetype_t;

typedef struct { REF_uatype_t UAType; REF_idtype_t IDType; char UASID[21]; } REF_BasicID_data;
typedef struct {
    REF_status_t Status; float Direction; float SpeedHorizontal; float SpeedVertical;
    double Latitude; double Longitude; float AltitudeBaro; float AltitudeGeo;
    REF_Height_reference_t HeightType; float Height; REF_Horizontal_accuracy_t HorizAccuracy;
    REF_Vertical_accuracy_t VertAccuracy; REF_Vertical_accuracy_t BaroAccuracy;
    REF_Speed_accuracy_t SpeedAccuracy; REF_Timestamp_accuracy_t TSAccuracy; float TimeStamp;
} REF_Location_data;
typedef struct {
    uint8_t DataPage; REF_authtype_t AuthType; uint8_t LastPageIndex; uint8_t Length;
    uint32_t Timestamp; uint8_t AuthData[24];
} REF_Auth_data;
typedef struct { REF_desctype_t DescType; char Desc[24]; } REF_SelfID_data;
typedef struct {
    REF_operator_location_type_t OperatorLocationType; REF_classification_type_t ClassificationType;
    double OperatorLatitude; double OperatorLongitude; uint16_t AreaCount; uint16_t AreaRadius;
    float AreaCeiling; float AreaFloor; REF_category_EU_t CategoryEU; REF_class_EU_t ClassEU;
    float OperatorAltitudeGeo; uint32_t Timestamp;
} REF_System_data;
typedef struct { REF_operatorIdType_t OperatorIdType; char OperatorId[21]; } REF_OperatorID_data;
typedef struct {
    REF_BasicID_data BasicID[2]; REF_Location_data Location; REF_Auth_data Auth[16];
    REF_SelfID_data SelfID; REF_System_data System; REF_OperatorID_data OperatorID;
    uint8_t BasicIDValid[2]; uint8_t LocationValid; uint8_t AuthValid[16];
    uint8_t SelfIDValid; uint8_t SystemValid; uint8_t OperatorIDValid;
} REF_UAS_Data;
#endif
