/*
 * The layout of opendroneid.h, checked against the reference declarations of
 * C_API.md's table (reference_layout.h) compiled by the same compiler with
 * the same flags: every struct's size and alignment and every field's offset
 * and size. .ci/arm-abi compiles it with arm-none-eabi-gcc's defaults
 * (-fshort-enums) and with -fno-short-enums; C_API.md's figures for the
 * short-enum layout are asserted as well.
 */
#include <stddef.h>
#include "opendroneid.h"
#include "reference_layout.h"

#define SAME_STRUCT(t) \
    _Static_assert(sizeof(ODID_##t) == sizeof(REF_##t), "sizeof " #t); \
    _Static_assert(_Alignof(ODID_##t) == _Alignof(REF_##t), "alignment " #t)
#define SAME_FIELD(t, f) \
    _Static_assert(offsetof(ODID_##t, f) == offsetof(REF_##t, f), "offset " #t "." #f); \
    _Static_assert(sizeof(((ODID_##t *)0)->f) == sizeof(((REF_##t *)0)->f), "size " #t "." #f)

SAME_STRUCT(BasicID_data);
SAME_FIELD(BasicID_data, UAType); SAME_FIELD(BasicID_data, IDType); SAME_FIELD(BasicID_data, UASID);

SAME_STRUCT(Location_data);
SAME_FIELD(Location_data, Status); SAME_FIELD(Location_data, Direction);
SAME_FIELD(Location_data, SpeedHorizontal); SAME_FIELD(Location_data, SpeedVertical);
SAME_FIELD(Location_data, Latitude); SAME_FIELD(Location_data, Longitude);
SAME_FIELD(Location_data, AltitudeBaro); SAME_FIELD(Location_data, AltitudeGeo);
SAME_FIELD(Location_data, HeightType); SAME_FIELD(Location_data, Height);
SAME_FIELD(Location_data, HorizAccuracy); SAME_FIELD(Location_data, VertAccuracy);
SAME_FIELD(Location_data, BaroAccuracy); SAME_FIELD(Location_data, SpeedAccuracy);
SAME_FIELD(Location_data, TSAccuracy); SAME_FIELD(Location_data, TimeStamp);

SAME_STRUCT(Auth_data);
SAME_FIELD(Auth_data, DataPage); SAME_FIELD(Auth_data, AuthType); SAME_FIELD(Auth_data, LastPageIndex);
SAME_FIELD(Auth_data, Length); SAME_FIELD(Auth_data, Timestamp); SAME_FIELD(Auth_data, AuthData);

SAME_STRUCT(SelfID_data);
SAME_FIELD(SelfID_data, DescType); SAME_FIELD(SelfID_data, Desc);

SAME_STRUCT(System_data);
SAME_FIELD(System_data, OperatorLocationType); SAME_FIELD(System_data, ClassificationType);
SAME_FIELD(System_data, OperatorLatitude); SAME_FIELD(System_data, OperatorLongitude);
SAME_FIELD(System_data, AreaCount); SAME_FIELD(System_data, AreaRadius);
SAME_FIELD(System_data, AreaCeiling); SAME_FIELD(System_data, AreaFloor);
SAME_FIELD(System_data, CategoryEU); SAME_FIELD(System_data, ClassEU);
SAME_FIELD(System_data, OperatorAltitudeGeo); SAME_FIELD(System_data, Timestamp);

SAME_STRUCT(OperatorID_data);
SAME_FIELD(OperatorID_data, OperatorIdType); SAME_FIELD(OperatorID_data, OperatorId);

SAME_STRUCT(UAS_Data);
SAME_FIELD(UAS_Data, BasicID); SAME_FIELD(UAS_Data, Location); SAME_FIELD(UAS_Data, Auth);
SAME_FIELD(UAS_Data, SelfID); SAME_FIELD(UAS_Data, System); SAME_FIELD(UAS_Data, OperatorID);
SAME_FIELD(UAS_Data, BasicIDValid); SAME_FIELD(UAS_Data, LocationValid); SAME_FIELD(UAS_Data, AuthValid);
SAME_FIELD(UAS_Data, SelfIDValid); SAME_FIELD(UAS_Data, SystemValid); SAME_FIELD(UAS_Data, OperatorIDValid);

_Static_assert(sizeof(ODID_messagetype_t) == sizeof(REF_messagetype_t), "return type of decodeMessageType");

/* C_API.md, "ARM enums": the figures it gives for each layout. */
#if ODID_SHORT_ENUMS
_Static_assert(sizeof(ODID_BasicID_data) == 23, "C_API.md: ODID_BasicID_data 23 with short enums");
_Static_assert(sizeof(ODID_Location_data) == 64, "C_API.md: ODID_Location_data 64 with short enums");
_Static_assert(sizeof(ODID_UAS_Data) == 752, "C_API.md: ODID_UAS_Data 752 with short enums");
#else
_Static_assert(sizeof(ODID_BasicID_data) == 32, "C_API.md: ODID_BasicID_data 32");
_Static_assert(sizeof(ODID_Location_data) == 72, "C_API.md: ODID_Location_data 72");
_Static_assert(sizeof(ODID_UAS_Data) == 920, "C_API.md: ODID_UAS_Data 920");
_Static_assert(offsetof(ODID_Location_data, TimeStamp) == 68, "C_API.md: Location.TimeStamp at 68");
_Static_assert(offsetof(ODID_UAS_Data, OperatorIDValid) == 913, "C_API.md: OperatorIDValid at 913");
#endif
