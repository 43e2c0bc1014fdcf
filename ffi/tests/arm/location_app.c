/*
 * A firmware-style program linked against libridx_ffi.a (thumbv7em): encodes
 * a Location through the library, decodes it back, decodes it into an
 * ODID_UAS_Data, and checks every field on the C side. Built by .ci/arm-abi
 * with arm-none-eabi-gcc, once with the compiler's default short enums against
 * the short-enums build and once with -fno-short-enums against the int build;
 * run under qemu-arm when present (linux_user_entry.c: the entry point and
 * app_print). A struct laid out differently on the two sides shows up as a
 * wrong field here. Exit status 0 and "... OK" on success. It is C++ as well:
 * .ci/arm-abi also builds it with arm-none-eabi-g++ (the header's C++ path).
 */
#include <math.h>
#include <string.h>
#include "opendroneid.h"

#ifdef __cplusplus
extern "C"
#endif
    void app_print(const char *text); /* the platform's output */

static int failures;

static void check(int ok, const char *what) {
    if (!ok) {
        app_print("FAIL: ");
        app_print(what);
        app_print("\n");
        failures++;
    }
}

static int near(double a, double b, double tolerance) { return fabs(a - b) <= tolerance; }

int main(void) {
    ODID_Location_data in;
    odid_initLocationData(&in);
    in.Status = ODID_STATUS_AIRBORNE;
    in.Direction = 90.0f;
    in.SpeedHorizontal = 10.0f;
    in.SpeedVertical = 2.5f;
    in.Latitude = 52.5;
    in.Longitude = -4.25;
    in.AltitudeBaro = 120.5f;
    in.AltitudeGeo = 130.0f;
    in.HeightType = ODID_HEIGHT_REF_OVER_GROUND;
    in.Height = 30.0f;
    in.HorizAccuracy = ODID_HOR_ACC_10_METER;
    in.VertAccuracy = ODID_VER_ACC_10_METER;
    in.BaroAccuracy = ODID_VER_ACC_3_METER;
    in.SpeedAccuracy = ODID_SPEED_ACC_1_METERS_PER_SECOND;
    in.TSAccuracy = ODID_TIME_ACC_0_5_SECOND;
    in.TimeStamp = 1234.5f;

    ODID_Location_encoded encoded;
    memset(&encoded, 0, sizeof encoded);
    check(encodeLocationMessage(&encoded, &in) == ODID_SUCCESS, "encodeLocationMessage succeeds");
    /* Wire layout (ridx spec/): byte 0 = type 1 << 4 | protocol version 2;
     * byte 1 = status << 4 | height type << 2 | E/W direction << 1 | speed multiplier. */
    check(encoded.rawData[0] == 0x12, "byte 0: Location, version 2");
    check(encoded.rawData[1] >> 4 == ODID_STATUS_AIRBORNE, "byte 1: status airborne");
    check(((encoded.rawData[1] >> 2) & 1) == ODID_HEIGHT_REF_OVER_GROUND, "byte 1: height over ground");
    check(decodeMessageType(encoded.rawData[0]) == ODID_MESSAGETYPE_LOCATION, "decodeMessageType");

    ODID_Location_data out;
    memset(&out, 0xA5, sizeof out);
    check(decodeLocationMessage(&out, &encoded) == ODID_SUCCESS, "decodeLocationMessage succeeds");
    check(out.Status == ODID_STATUS_AIRBORNE, "Status");
    check(near(out.Direction, 90.0, 0.5), "Direction");
    check(near(out.SpeedHorizontal, 10.0, 0.25), "SpeedHorizontal");
    check(near(out.SpeedVertical, 2.5, 0.5), "SpeedVertical");
    check(near(out.Latitude, 52.5, 1e-7), "Latitude");
    check(near(out.Longitude, -4.25, 1e-7), "Longitude");
    check(near(out.AltitudeBaro, 120.5, 0.5), "AltitudeBaro");
    check(near(out.AltitudeGeo, 130.0, 0.5), "AltitudeGeo");
    check(out.HeightType == ODID_HEIGHT_REF_OVER_GROUND, "HeightType");
    check(near(out.Height, 30.0, 0.5), "Height");
    check(out.HorizAccuracy == ODID_HOR_ACC_10_METER, "HorizAccuracy");
    check(out.VertAccuracy == ODID_VER_ACC_10_METER, "VertAccuracy");
    check(out.BaroAccuracy == ODID_VER_ACC_3_METER, "BaroAccuracy");
    check(out.SpeedAccuracy == ODID_SPEED_ACC_1_METERS_PER_SECOND, "SpeedAccuracy");
    check(out.TSAccuracy == ODID_TIME_ACC_0_5_SECOND, "TSAccuracy");
    check(near(out.TimeStamp, 1234.5, 0.1), "TimeStamp");

    /* The whole aircraft: the Location lands at its offset, only its flag is set. */
    static ODID_UAS_Data uas;
    odid_initUasData(&uas);
    check(decodeOpenDroneID(&uas, encoded.rawData) == ODID_MESSAGETYPE_LOCATION, "decodeOpenDroneID");
    check(uas.LocationValid == 1, "LocationValid");
    check(uas.BasicIDValid[0] == 0 && uas.BasicIDValid[1] == 0 && uas.SelfIDValid == 0 && uas.SystemValid == 0 &&
              uas.OperatorIDValid == 0 && uas.AuthValid[15] == 0,
          "no other Valid flag");
    check(near(uas.Location.TimeStamp, 1234.5, 0.1) && uas.Location.TSAccuracy == ODID_TIME_ACC_0_5_SECOND,
          "UAS_Data.Location's last fields");
    check(near(uas.System.AreaCeiling, -1000.0, 0) && uas.System.AreaCount == 1, "UAS_Data.System initialised");

    /* getBasicIDType writes one enum: nothing beside it. */
    ODID_BasicID_data basic;
    odid_initBasicIDData(&basic);
    basic.IDType = ODID_IDTYPE_SERIAL_NUMBER;
    basic.UAType = ODID_UATYPE_HELICOPTER_OR_MULTIROTOR;
    strcpy(basic.UASID, "1596A1234567");
    ODID_BasicID_encoded basic_encoded;
    check(encodeBasicIDMessage(&basic_encoded, &basic) == ODID_SUCCESS, "encodeBasicIDMessage");
    struct { ODID_idtype_t id_type; unsigned char after[4]; } slot;
    memset(&slot, 0x5A, sizeof slot);
    check(getBasicIDType(&basic_encoded, &slot.id_type) == ODID_SUCCESS, "getBasicIDType");
    check(slot.id_type == ODID_IDTYPE_SERIAL_NUMBER, "getBasicIDType's value");
    check(slot.after[0] == 0x5A && slot.after[3] == 0x5A, "getBasicIDType writes only its enum");
    check(decodeVerticalAccuracy(ODID_VER_ACC_3_METER) == 3.0f, "decodeVerticalAccuracy");
    check(createEnumHorizontalAccuracy(8.0f) == ODID_HOR_ACC_10_METER, "createEnumHorizontalAccuracy");

    app_print(ODID_SHORT_ENUMS ? "arm-abi location app, short enums (ODID_UAS_Data 752 bytes): "
                               : "arm-abi location app, int enums (ODID_UAS_Data 920 bytes): ");
    app_print(failures ? "FAILED\n" : "OK\n");
    return failures ? 1 : 0;
}
