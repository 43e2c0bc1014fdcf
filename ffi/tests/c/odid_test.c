/*
 * The C API of libridx_ffi, exercised from C, written against
 * include/opendroneid.h as a user of the reference library would.
 *
 *   odid_test selftest   every entry point: values, packs, Wi-Fi frames, and
 *                        NULL / short-buffer / bad-count cases; buffers are
 *                        malloc'd at their exact size so AddressSanitizer sees
 *                        any access past them. Ends "selftest: N passed, M failed".
 *   odid_test vectors    reads requests on stdin, one a line, and answers each
 *                        on stdout (ffi/tests/c_api.rs sends the reference
 *                        vectors through it and checks the answers):
 *     E <type> <hex of ODID_*_data>  -> "<rc> <hex of the 25 encoded bytes | ->"
 *     D <hex of 25 bytes>            -> "<rc of decode*Message> <hex of ODID_*_data>
 *                                        <type from decodeOpenDroneID> <hex of ODID_UAS_Data>"
 *     M <hex of ODID_MessagePack_data> -> "<rc> <hex of 3 + 25n bytes | ->"
 *     P <hex of a pack>              -> "<rc of decodeMessagePack> <hex of ODID_UAS_Data>
 *                                        <odid_message_process_pack> <decodeOpenDroneID type>"
 *   Every buffer handed to the library is exactly as long as the request's bytes.
 */
#include "opendroneid.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int passed, failed;

#define CHECK(cond)                                                                                                    \
    do {                                                                                                               \
        if (cond) {                                                                                                    \
            passed++;                                                                                                  \
        } else {                                                                                                       \
            failed++;                                                                                                  \
            fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond);                                  \
        }                                                                                                              \
    } while (0)

static const char MAC[6] = {0x12, 0x34, 0x56, 0x78, (char)0x9A, (char)0xBC};

/* A heap copy of exactly len bytes (ASan flags any access past it). */
static uint8_t *exact_copy(const uint8_t *src, size_t len) {
    uint8_t *p = malloc(len ? len : 1);
    if (len)
        memcpy(p, src, len);
    return p;
}

static void fill_uas(ODID_UAS_Data *uas) {
    odid_initUasData(uas);
    uas->BasicID[0].UAType = ODID_UATYPE_HELICOPTER_OR_MULTIROTOR;
    uas->BasicID[0].IDType = ODID_IDTYPE_SERIAL_NUMBER;
    strcpy(uas->BasicID[0].UASID, "1596F3A7B2C4D5E6");
    uas->BasicIDValid[0] = 1;
    uas->Location.Status = ODID_STATUS_AIRBORNE;
    uas->Location.Direction = 215.7f;
    uas->Location.SpeedHorizontal = 12.3f;
    uas->Location.SpeedVertical = -1.3f;
    uas->Location.Latitude = 51.4791;
    uas->Location.Longitude = -0.0013;
    uas->Location.AltitudeBaro = 100.3f;
    uas->Location.AltitudeGeo = 110.2f;
    uas->Location.HeightType = ODID_HEIGHT_REF_OVER_GROUND;
    uas->Location.Height = 80.0f;
    uas->Location.HorizAccuracy = createEnumHorizontalAccuracy(5.0f);
    uas->Location.VertAccuracy = createEnumVerticalAccuracy(3.5f);
    uas->Location.BaroAccuracy = createEnumVerticalAccuracy(1.5f);
    uas->Location.SpeedAccuracy = createEnumSpeedAccuracy(0.5f);
    uas->Location.TSAccuracy = createEnumTimestampAccuracy(0.2f);
    uas->Location.TimeStamp = 360.5f;
    uas->LocationValid = 1;
    uas->Auth[0].AuthType = ODID_AUTH_UAS_ID_SIGNATURE;
    uas->Auth[0].DataPage = 0;
    uas->Auth[0].LastPageIndex = 1;
    uas->Auth[0].Length = 40;
    uas->Auth[0].Timestamp = 28000000;
    memset(uas->Auth[0].AuthData, 0xA5, 17);
    uas->AuthValid[0] = 1;
    uas->Auth[1].AuthType = ODID_AUTH_UAS_ID_SIGNATURE;
    uas->Auth[1].DataPage = 1;
    memset(uas->Auth[1].AuthData, 0x5A, 23);
    uas->AuthValid[1] = 1;
    uas->SelfID.DescType = ODID_DESC_TYPE_TEXT;
    strcpy(uas->SelfID.Desc, "Survey flight");
    uas->SelfIDValid = 1;
    uas->System.OperatorLocationType = ODID_OPERATOR_LOCATION_TYPE_LIVE_GNSS;
    uas->System.ClassificationType = ODID_CLASSIFICATION_TYPE_EU;
    uas->System.OperatorLatitude = 51.4790;
    uas->System.OperatorLongitude = -0.0012;
    uas->System.AreaCount = 1;
    uas->System.AreaRadius = 250;
    uas->System.AreaCeiling = 120.0f;
    uas->System.AreaFloor = 0.0f;
    uas->System.CategoryEU = ODID_CATEGORY_EU_OPEN;
    uas->System.ClassEU = ODID_CLASS_EU_CLASS_1;
    uas->System.OperatorAltitudeGeo = 45.5f;
    uas->System.Timestamp = 250000000;
    uas->SystemValid = 1;
    uas->OperatorID.OperatorIdType = ODID_OPERATOR_ID;
    strcpy(uas->OperatorID.OperatorId, "FIN87astrdge12k8");
    uas->OperatorIDValid = 1;
}

static void test_init(void) {
    ODID_Location_data l;
    memset(&l, 0x55, sizeof l);
    odid_initLocationData(&l);
    CHECK(l.Direction == INV_DIR && l.SpeedHorizontal == INV_SPEED_H && l.SpeedVertical == INV_SPEED_V);
    CHECK(l.AltitudeBaro == INV_ALT && l.AltitudeGeo == INV_ALT && l.Height == INV_ALT);
    CHECK(l.Latitude == 0 && l.Status == 0 && l.TimeStamp == 0);
    ODID_System_data s;
    memset(&s, 0x55, sizeof s);
    odid_initSystemData(&s);
    CHECK(s.AreaCount == 1 && s.AreaCeiling == INV_ALT && s.AreaFloor == INV_ALT && s.OperatorAltitudeGeo == INV_ALT);
    CHECK(s.AreaRadius == 0 && s.Timestamp == 0);
    ODID_MessagePack_data p;
    memset(&p, 0x55, sizeof p);
    odid_initMessagePackData(&p);
    CHECK(p.SingleMessageSize == ODID_MESSAGE_SIZE && p.MsgPackSize == 0 && p.Messages[8].rawData[24] == 0);
    ODID_UAS_Data *uas = malloc(sizeof *uas);
    memset(uas, 0x55, sizeof *uas);
    odid_initUasData(uas);
    CHECK(uas->BasicIDValid[0] == 0 && uas->BasicIDValid[1] == 0 && uas->LocationValid == 0);
    CHECK(uas->AuthValid[15] == 0 && uas->OperatorIDValid == 0 && uas->Location.Direction == INV_DIR);
    CHECK(uas->System.AreaCount == 1 && uas->BasicID[1].UASID[20] == 0);
    free(uas);
    ODID_BasicID_data b;
    memset(&b, 0x55, sizeof b);
    odid_initBasicIDData(&b);
    CHECK(b.UAType == 0 && b.UASID[0] == 0);
    /* NULL: nothing. */
    odid_initBasicIDData(NULL);
    odid_initLocationData(NULL);
    odid_initAuthData(NULL);
    odid_initSelfIDData(NULL);
    odid_initSystemData(NULL);
    odid_initOperatorIDData(NULL);
    odid_initMessagePackData(NULL);
    odid_initUasData(NULL);
}

static void test_messages(void) {
    ODID_UAS_Data *uas = malloc(sizeof *uas), *back = malloc(sizeof *back);
    fill_uas(uas);
    ODID_BasicID_encoded be;
    ODID_BasicID_data bd;
    CHECK(encodeBasicIDMessage(&be, &uas->BasicID[0]) == ODID_SUCCESS);
    CHECK(be.rawData[0] == 0x02 && be.rawData[1] == 0x12 && memcmp(&be.rawData[2], "1596F3A7B2C4D5E6", 16) == 0);
    CHECK(decodeBasicIDMessage(&bd, &be) == ODID_SUCCESS && strcmp(bd.UASID, "1596F3A7B2C4D5E6") == 0);
    CHECK(bd.UAType == ODID_UATYPE_HELICOPTER_OR_MULTIROTOR && bd.IDType == ODID_IDTYPE_SERIAL_NUMBER);
    enum ODID_idtype id_type = ODID_IDTYPE_NONE;
    CHECK(getBasicIDType(&be, &id_type) == ODID_SUCCESS && id_type == ODID_IDTYPE_SERIAL_NUMBER);

    ODID_Location_encoded le;
    ODID_Location_data ld;
    CHECK(encodeLocationMessage(&le, &uas->Location) == ODID_SUCCESS);
    CHECK(le.rawData[0] == 0x12 && decodeMessageType(le.rawData[0]) == ODID_MESSAGETYPE_LOCATION);
    CHECK(decodeLocationMessage(&ld, &le) == ODID_SUCCESS);
    /* 215.7 rounds to 216 = 180 + 36 (west); 12.3 m/s to 49 quarters; -1.3 to -1.5 m/s. */
    CHECK(ld.Direction == 216.0f && ld.SpeedHorizontal == 12.25f && ld.SpeedVertical == -1.5f);
    CHECK(fabs(ld.Latitude - 51.4791) < 1e-7 && fabs(ld.Longitude + 0.0013) < 1e-7);
    CHECK(ld.AltitudeBaro == 100.5f && ld.AltitudeGeo == 110.0f && ld.Height == 80.0f);
    CHECK(ld.HorizAccuracy == ODID_HOR_ACC_10_METER && ld.VertAccuracy == ODID_VER_ACC_10_METER);
    CHECK(ld.BaroAccuracy == ODID_VER_ACC_3_METER && ld.SpeedAccuracy == ODID_SPEED_ACC_1_METERS_PER_SECOND);
    CHECK(ld.TSAccuracy == ODID_TIME_ACC_0_2_SECOND && ld.TimeStamp == 360.5f && ld.Status == ODID_STATUS_AIRBORNE);
    ODID_Location_data bad = uas->Location;
    bad.Direction = 360.5f;
    CHECK(encodeLocationMessage(&le, &bad) == ODID_FAIL);
    bad = uas->Location;
    bad.Latitude = NAN;
    CHECK(encodeLocationMessage(&le, &bad) == ODID_FAIL);
    bad = uas->Location;
    bad.HorizAccuracy = 16;
    CHECK(encodeLocationMessage(&le, &bad) == ODID_FAIL);
    bad = uas->Location;
    bad.TimeStamp = INV_TIMESTAMP;
    CHECK(encodeLocationMessage(&le, &bad) == ODID_SUCCESS && le.rawData[21] == 0xFF && le.rawData[22] == 0xFF);
    CHECK(decodeLocationMessage(&ld, &le) == ODID_SUCCESS && ld.TimeStamp == INV_TIMESTAMP);

    ODID_Auth_encoded ae;
    ODID_Auth_data ad;
    int page = -1;
    CHECK(encodeAuthMessage(&ae, &uas->Auth[0]) == ODID_SUCCESS && getAuthPageNum(&ae, &page) == ODID_SUCCESS);
    CHECK(page == 0 && decodeAuthMessage(&ad, &ae) == ODID_SUCCESS);
    CHECK(ad.LastPageIndex == 1 && ad.Length == 40 && ad.Timestamp == 28000000 && ad.AuthData[16] == 0xA5);
    CHECK(ad.AuthData[17] == 0);
    CHECK(encodeAuthMessage(&ae, &uas->Auth[1]) == ODID_SUCCESS && getAuthPageNum(&ae, &page) == ODID_SUCCESS);
    ad.Length = 77; /* a later page leaves it as it was */
    CHECK(page == 1 && decodeAuthMessage(&ad, &ae) == ODID_SUCCESS && ad.Length == 77 && ad.AuthData[22] == 0x5A);
    ODID_Auth_data bad_auth = uas->Auth[0];
    bad_auth.Length = 41; /* > 17 + 23 * 1 */
    CHECK(encodeAuthMessage(&ae, &bad_auth) == ODID_FAIL);
    bad_auth = uas->Auth[1];
    bad_auth.DataPage = 16;
    CHECK(encodeAuthMessage(&ae, &bad_auth) == ODID_FAIL);

    ODID_SelfID_encoded se;
    ODID_SelfID_data sd;
    CHECK(encodeSelfIDMessage(&se, &uas->SelfID) == ODID_SUCCESS && decodeSelfIDMessage(&sd, &se) == ODID_SUCCESS);
    CHECK(strcmp(sd.Desc, "Survey flight") == 0 && sd.DescType == ODID_DESC_TYPE_TEXT);

    ODID_System_encoded ye;
    ODID_System_data yd;
    CHECK(encodeSystemMessage(&ye, &uas->System) == ODID_SUCCESS && decodeSystemMessage(&yd, &ye) == ODID_SUCCESS);
    CHECK(yd.AreaRadius == 250 && yd.AreaCeiling == 120.0f && yd.OperatorAltitudeGeo == 45.5f);
    CHECK(yd.Timestamp == 250000000 && yd.ClassEU == ODID_CLASS_EU_CLASS_1 && yd.CategoryEU == ODID_CATEGORY_EU_OPEN);
    ODID_System_data bad_system = uas->System;
    bad_system.AreaRadius = 2551;
    CHECK(encodeSystemMessage(&ye, &bad_system) == ODID_FAIL);

    ODID_OperatorID_encoded oe;
    ODID_OperatorID_data od;
    CHECK(encodeOperatorIDMessage(&oe, &uas->OperatorID) == ODID_SUCCESS);
    CHECK(decodeOperatorIDMessage(&od, &oe) == ODID_SUCCESS && strcmp(od.OperatorId, "FIN87astrdge12k8") == 0);

    /* A decoder refuses another type's message. */
    CHECK(decodeLocationMessage(&ld, (const ODID_Location_encoded *)&be) == ODID_FAIL);
    CHECK(decodeMessageType(0x62) == ODID_MESSAGETYPE_INVALID && decodeMessageType(0xF2) == ODID_MESSAGETYPE_PACKED);

    /* decodeOpenDroneID sets the Valid flags. */
    odid_initUasData(back);
    CHECK(decodeOpenDroneID(back, be.rawData) == ODID_MESSAGETYPE_BASIC_ID && back->BasicIDValid[0] == 1);
    CHECK(decodeOpenDroneID(back, ae.rawData) == ODID_MESSAGETYPE_AUTH && back->AuthValid[1] == 1);
    CHECK(decodeOpenDroneID(back, oe.rawData) == ODID_MESSAGETYPE_OPERATOR_ID && back->OperatorIDValid == 1);
    uint8_t reserved[ODID_MESSAGE_SIZE] = {0x72};
    CHECK(decodeOpenDroneID(back, reserved) == ODID_MESSAGETYPE_INVALID);

    /* NULL pointers, on each side of each message function. */
    CHECK(encodeBasicIDMessage(NULL, &uas->BasicID[0]) == ODID_FAIL && encodeBasicIDMessage(&be, NULL) == ODID_FAIL);
    CHECK(encodeLocationMessage(NULL, &uas->Location) == ODID_FAIL && encodeLocationMessage(&le, NULL) == ODID_FAIL);
    CHECK(encodeAuthMessage(NULL, &uas->Auth[0]) == ODID_FAIL && encodeAuthMessage(&ae, NULL) == ODID_FAIL);
    CHECK(encodeSelfIDMessage(NULL, &uas->SelfID) == ODID_FAIL && encodeSelfIDMessage(&se, NULL) == ODID_FAIL);
    CHECK(encodeSystemMessage(NULL, &uas->System) == ODID_FAIL && encodeSystemMessage(&ye, NULL) == ODID_FAIL);
    CHECK(encodeOperatorIDMessage(NULL, &uas->OperatorID) == ODID_FAIL && encodeOperatorIDMessage(&oe, NULL) == ODID_FAIL);
    CHECK(decodeBasicIDMessage(NULL, &be) == ODID_FAIL && decodeBasicIDMessage(&bd, NULL) == ODID_FAIL);
    CHECK(decodeLocationMessage(NULL, &le) == ODID_FAIL && decodeLocationMessage(&ld, NULL) == ODID_FAIL);
    CHECK(decodeAuthMessage(NULL, &ae) == ODID_FAIL && decodeAuthMessage(&ad, NULL) == ODID_FAIL);
    CHECK(decodeSelfIDMessage(NULL, &se) == ODID_FAIL && decodeSelfIDMessage(&sd, NULL) == ODID_FAIL);
    CHECK(decodeSystemMessage(NULL, &ye) == ODID_FAIL && decodeSystemMessage(&yd, NULL) == ODID_FAIL);
    CHECK(decodeOperatorIDMessage(NULL, &oe) == ODID_FAIL && decodeOperatorIDMessage(&od, NULL) == ODID_FAIL);
    CHECK(getBasicIDType(NULL, &id_type) == ODID_FAIL && getBasicIDType(&be, NULL) == ODID_FAIL);
    CHECK(getAuthPageNum(NULL, &page) == ODID_FAIL && getAuthPageNum(&ae, NULL) == ODID_FAIL);
    CHECK(decodeOpenDroneID(NULL, be.rawData) == ODID_MESSAGETYPE_INVALID);
    CHECK(decodeOpenDroneID(back, NULL) == ODID_MESSAGETYPE_INVALID);
    free(uas);
    free(back);
}

static void test_accuracy(void) {
    CHECK(createEnumHorizontalAccuracy(0.5f) == ODID_HOR_ACC_1_METER);
    CHECK(createEnumHorizontalAccuracy(20000.0f) == ODID_HOR_ACC_UNKNOWN);
    CHECK(createEnumVerticalAccuracy(0.0f) == ODID_VER_ACC_UNKNOWN);
    CHECK(createEnumSpeedAccuracy(0.2f) == ODID_SPEED_ACC_0_3_METERS_PER_SECOND);
    CHECK(createEnumTimestampAccuracy(1.5f) == ODID_TIME_ACC_1_5_SECOND);
    CHECK(createEnumTimestampAccuracy(1.6f) == ODID_TIME_ACC_UNKNOWN);
    CHECK(decodeHorizontalAccuracy(ODID_HOR_ACC_4NM) == 7408.0f); /* the reference says 7808 */
    CHECK(decodeHorizontalAccuracy(ODID_HOR_ACC_UNKNOWN) == 18520.0f);
    CHECK(decodeHorizontalAccuracy((ODID_Horizontal_accuracy_t)99) == 18520.0f);
    CHECK(decodeVerticalAccuracy(ODID_VER_ACC_1_METER) == 1.0f && decodeVerticalAccuracy(ODID_VER_ACC_UNKNOWN) == 150.0f);
    CHECK(decodeSpeedAccuracy(ODID_SPEED_ACC_0_3_METERS_PER_SECOND) == 0.3f);
    CHECK(decodeTimestampAccuracy(ODID_TIME_ACC_1_3_SECOND) == 1.3f && decodeTimestampAccuracy(ODID_TIME_ACC_UNKNOWN) == 0);
}

static void test_packs(void) {
    ODID_UAS_Data *uas = malloc(sizeof *uas), *back = malloc(sizeof *back);
    fill_uas(uas);
    /* encodeMessagePack from three encoded messages. */
    ODID_MessagePack_data pd;
    odid_initMessagePackData(&pd);
    CHECK(encodeBasicIDMessage((ODID_BasicID_encoded *)&pd.Messages[0], &uas->BasicID[0]) == ODID_SUCCESS);
    CHECK(encodeLocationMessage((ODID_Location_encoded *)&pd.Messages[1], &uas->Location) == ODID_SUCCESS);
    CHECK(encodeSystemMessage((ODID_System_encoded *)&pd.Messages[2], &uas->System) == ODID_SUCCESS);
    pd.MsgPackSize = 3;
    ODID_MessagePack_encoded pe;
    CHECK(encodeMessagePack(&pe, &pd) == ODID_SUCCESS);
    CHECK(pe.MessageType == ODID_MESSAGETYPE_PACKED && pe.ProtoVersion == ODID_PROTOCOL_VERSION);
    CHECK(pe.SingleMessageSize == 25 && pe.MsgPackSize == 3 && ((uint8_t *)&pe)[0] == 0xF2);
    CHECK(memcmp(pe.Messages[1].rawData, pd.Messages[1].rawData, 25) == 0);
    odid_initUasData(back);
    CHECK(decodeMessagePack(back, &pe) == ODID_SUCCESS);
    CHECK(back->BasicIDValid[0] && back->LocationValid && back->SystemValid && !back->SelfIDValid);
    CHECK(strcmp(back->BasicID[0].UASID, "1596F3A7B2C4D5E6") == 0 && back->System.AreaRadius == 250);
    odid_initUasData(back);
    CHECK(decodeOpenDroneID(back, (const uint8_t *)&pe) == ODID_MESSAGETYPE_PACKED && back->LocationValid);

    /* Bad counts and contents. */
    ODID_MessagePack_data bad = pd;
    bad.SingleMessageSize = 24;
    CHECK(encodeMessagePack(&pe, &bad) == ODID_FAIL);
    bad = pd;
    bad.MsgPackSize = 0;
    CHECK(encodeMessagePack(&pe, &bad) == ODID_FAIL);
    bad.MsgPackSize = 10;
    CHECK(encodeMessagePack(&pe, &bad) == ODID_FAIL);
    bad.MsgPackSize = 255;
    CHECK(encodeMessagePack(&pe, &bad) == ODID_FAIL);
    bad = pd;
    bad.Messages[2] = bad.Messages[1]; /* two Location messages */
    CHECK(encodeMessagePack(&pe, &bad) == ODID_FAIL);
    bad = pd;
    bad.Messages[2].rawData[0] = 0xF2; /* a nested pack */
    CHECK(encodeMessagePack(&pe, &bad) == ODID_FAIL);
    CHECK(encodeMessagePack(NULL, &pd) == ODID_FAIL && encodeMessagePack(&pe, NULL) == ODID_FAIL);
    CHECK(decodeMessagePack(NULL, &pe) == ODID_FAIL && decodeMessagePack(back, NULL) == ODID_FAIL);

    /* A count byte of 200 behind only the 3 header bytes: refused, nothing past them read. */
    const uint8_t big_count[3] = {0xF2, 25, 200};
    uint8_t *p = exact_copy(big_count, 3);
    odid_initUasData(back);
    CHECK(decodeMessagePack(back, (const ODID_MessagePack_encoded *)p) == ODID_FAIL);
    CHECK(decodeOpenDroneID(back, p) == ODID_MESSAGETYPE_INVALID);
    CHECK(odid_message_process_pack(back, p, 3) == -ENOMEM);
    free(p);

    /* odid_message_build_pack: every valid member (2 Auth pages: 7 messages). */
    uint8_t full[3 + 9 * 25];
    int len = odid_message_build_pack(uas, full, sizeof full);
    CHECK(len == 3 + 7 * 25 && full[0] == 0xF2 && full[1] == 25 && full[2] == 7);
    CHECK(full[3] >> 4 == 0 && full[3 + 25] >> 4 == 1 && full[3 + 50] >> 4 == 2 && full[3 + 150] >> 4 == 5);
    p = malloc((size_t)len);
    CHECK(odid_message_build_pack(uas, p, (size_t)len) == len && memcmp(p, full, (size_t)len) == 0);
    free(p);
    p = malloc((size_t)len - 1);
    CHECK(odid_message_build_pack(uas, p, (size_t)len - 1) == -ENOMEM);
    free(p);
    CHECK(odid_message_build_pack(uas, NULL, 300) == -EINVAL && odid_message_build_pack(NULL, full, 300) == -EINVAL);
    /* An output buffer overlapping the input: the input is read whole first. */
    ODID_UAS_Data *twin = malloc(sizeof *twin);
    *twin = *uas;
    CHECK(odid_message_build_pack(twin, (uint8_t *)twin + 100, 300) == len);
    CHECK(memcmp((uint8_t *)twin + 100, full, (size_t)len) == 0);
    *twin = *uas;
    CHECK(odid_wifi_build_message_pack_nan_action_frame(twin, MAC, 7, (uint8_t *)twin + 8, 400) == 44 + len + 7);
    CHECK(memcmp((uint8_t *)twin + 8 + 44, full, (size_t)len) == 0);
    free(twin);
    ODID_UAS_Data *none = malloc(sizeof *none);
    odid_initUasData(none);
    CHECK(odid_message_build_pack(none, full, sizeof full) == -EINVAL);
    /* A member whose encoder fails is skipped. */
    none->LocationValid = 1;
    none->Location.Direction = 400;
    none->SelfIDValid = 1;
    CHECK(odid_message_build_pack(none, full, sizeof full) == 3 + 25 && full[3] >> 4 == 3);
    /* Ten valid members: -EINVAL. */
    *none = *uas;
    for (int i = 2; i < 7; i++) {
        none->Auth[i] = uas->Auth[1];
        none->Auth[i].DataPage = (uint8_t)i;
        none->AuthValid[i] = 1;
    }
    CHECK(odid_message_build_pack(none, full, sizeof full) == -EINVAL);
    free(none);

    /* odid_message_process_pack, on buffers of exactly the given length. */
    len = odid_message_build_pack(uas, full, sizeof full);
    for (size_t cut = 0; cut <= (size_t)len; cut++) {
        p = exact_copy(full, cut);
        int rc = odid_message_process_pack(back, p, cut);
        CHECK(cut == (size_t)len ? rc == len : rc == -ENOMEM);
        free(p);
    }
    CHECK(back->AuthValid[0] && back->AuthValid[1] && back->OperatorIDValid && back->Auth[1].AuthData[22] == 0x5A);
    CHECK(back->Location.Direction == 216.0f && back->SelfIDValid && strcmp(back->SelfID.Desc, "Survey flight") == 0);
    uint8_t count10[3 + 10 * 25];
    memset(count10, 0, sizeof count10);
    memcpy(count10, full, (size_t)len);
    count10[2] = 10;
    p = exact_copy(count10, sizeof count10);
    CHECK(odid_message_process_pack(back, p, sizeof count10) == -1);
    free(p);
    CHECK(odid_message_process_pack(back, NULL, 100) == -1 && odid_message_process_pack(NULL, full, (size_t)len) == -1);
    free(uas);
    free(back);
}

static void test_wifi(void) {
    ODID_UAS_Data *uas = malloc(sizeof *uas), *back = malloc(sizeof *back);
    fill_uas(uas);
    uint8_t frame[512];
    char mac_back[6];

    /* NAN synchronisation beacon: TRANSPORTS.md's layout, byte for byte (TSF aside). */
    int len = odid_wifi_build_nan_sync_beacon_frame(MAC, frame, sizeof frame);
    static const uint8_t sync_tail[] = {0x00, 0x02, 0x20, 0x04, 0xDD, 0x22, 0x50, 0x6F, 0x9A, 0x13, 0x00, 0x02, 0x00,
                                        0xFE, 0xEA, 0x01, 0x0D, 0x00, 0x12, 0x34, 0x56, 0x78, 0x9A, 0xBC, 0xEA, 0xFE,
                                        0x00, 0x00, 0x00, 0x00, 0x00, 0x02, 0x06, 0x00, 0x88, 0x69, 0x19, 0x9D, 0x92,
                                        0x09};
    static const uint8_t cluster[6] = {0x50, 0x6F, 0x9A, 0x01, 0x00, 0xFF};
    CHECK(len == 72 && frame[0] == 0x80 && frame[1] == 0 && memcmp(&frame[10], MAC, 6) == 0);
    CHECK(memcmp(&frame[16], cluster, 6) == 0 && memcmp(&frame[32], sync_tail, sizeof sync_tail) == 0);
    uint8_t *p = malloc(71);
    CHECK(odid_wifi_build_nan_sync_beacon_frame(MAC, p, 71) == -ENOMEM);
    free(p);
    CHECK(odid_wifi_build_nan_sync_beacon_frame(NULL, frame, sizeof frame) == -EINVAL);
    CHECK(odid_wifi_build_nan_sync_beacon_frame(MAC, NULL, 100) == -EINVAL);

    /* NAN Service Discovery Frame. */
    uint8_t pack[228];
    int pack_len = odid_message_build_pack(uas, pack, sizeof pack);
    len = odid_wifi_build_message_pack_nan_action_frame(uas, MAC, 7, frame, sizeof frame);
    static const uint8_t da[6] = {0x51, 0x6F, 0x9A, 0x01, 0x00, 0x00};
    static const uint8_t sda[] = {0x04, 0x09, 0x50, 0x6F, 0x9A, 0x13, 0x03};
    static const uint8_t service[] = {0x88, 0x69, 0x19, 0x9D, 0x92, 0x09, 0x01, 0x00, 0x10};
    CHECK(len == 44 + pack_len + 7 && frame[0] == 0xD0 && memcmp(&frame[4], da, 6) == 0);
    CHECK(memcmp(&frame[10], MAC, 6) == 0 && memcmp(&frame[16], cluster, 6) == 0);
    CHECK(memcmp(&frame[24], sda, sizeof sda) == 0 && frame[31] == 10 + 1 + pack_len && frame[32] == 0);
    CHECK(memcmp(&frame[33], service, sizeof service) == 0 && frame[42] == 1 + pack_len && frame[43] == 7);
    CHECK(memcmp(&frame[44], pack, (size_t)pack_len) == 0);
    static const uint8_t sdea[] = {0x0E, 0x04, 0x00, 0x01, 0x00, 0x02, 0x07};
    CHECK(memcmp(&frame[44 + pack_len], sdea, sizeof sdea) == 0);
    for (int cut = 0; cut < len; cut++) {
        p = malloc((size_t)cut + 1);
        CHECK(odid_wifi_build_message_pack_nan_action_frame(uas, MAC, 7, p, (size_t)cut) == -ENOMEM);
        free(p);
    }
    CHECK(odid_wifi_build_message_pack_nan_action_frame(NULL, MAC, 7, frame, sizeof frame) == -EINVAL);
    CHECK(odid_wifi_build_message_pack_nan_action_frame(uas, NULL, 7, frame, sizeof frame) == -EINVAL);
    CHECK(odid_wifi_build_message_pack_nan_action_frame(uas, MAC, 7, NULL, sizeof frame) == -EINVAL);
    ODID_UAS_Data *none = malloc(sizeof *none);
    odid_initUasData(none);
    CHECK(odid_wifi_build_message_pack_nan_action_frame(none, MAC, 7, frame, sizeof frame) == -EINVAL);
    CHECK(odid_wifi_build_message_pack_nan_action_frame(none, MAC, 7, frame, 43) == -ENOMEM);

    /* Receiving it back, from a buffer of exactly its length. */
    len = odid_wifi_build_message_pack_nan_action_frame(uas, MAC, 7, frame, sizeof frame);
    p = exact_copy(frame, (size_t)len);
    memset(mac_back, 0, 6);
    CHECK(odid_wifi_receive_message_pack_nan_action_frame(back, mac_back, p, (size_t)len) == 0);
    CHECK(memcmp(mac_back, MAC, 6) == 0 && back->BasicIDValid[0] && back->LocationValid && back->AuthValid[1]);
    CHECK(back->SystemValid && back->OperatorIDValid && back->System.AreaCeiling == 120.0f);
    free(p);
    /* Cut short anywhere: an error, and nothing read past the cut. */
    for (int cut = 0; cut < len; cut++) {
        p = exact_copy(frame, (size_t)cut);
        int rc = odid_wifi_receive_message_pack_nan_action_frame(back, mac_back, p, (size_t)cut);
        /* As the reference: the pack decoder is given buf_size - 50 bytes, so a
         * frame missing any of the SDEA's first 6 bytes fails there (-EINVAL);
         * one missing only its last byte fails the SDEA check (-ENOMEM). */
        CHECK(rc == (cut >= 50 + pack_len ? -ENOMEM : -EINVAL));
        free(p);
    }
    /* Corrupted fields. */
    static const int corrupt_at[] = {0, 4, 24, 25, 29, 30, 31, 33, 39, 41, 42, 45 /* count byte */};
    for (size_t i = 0; i < sizeof corrupt_at / sizeof corrupt_at[0]; i++) {
        p = exact_copy(frame, (size_t)len);
        p[corrupt_at[i]] ^= 0x40;
        CHECK(odid_wifi_receive_message_pack_nan_action_frame(back, mac_back, p, (size_t)len) == -EINVAL);
        free(p);
    }
    p = exact_copy(frame, (size_t)len);
    p[46] = 200; /* the count byte */
    CHECK(odid_wifi_receive_message_pack_nan_action_frame(back, mac_back, p, (size_t)len) == -EINVAL);
    p[46] = frame[46];
    p[44 + pack_len] = 0x0F; /* the SDEA id */
    CHECK(odid_wifi_receive_message_pack_nan_action_frame(back, mac_back, p, (size_t)len) == -EINVAL);
    CHECK(odid_wifi_receive_message_pack_nan_action_frame(NULL, mac_back, p, (size_t)len) == -EINVAL);
    CHECK(odid_wifi_receive_message_pack_nan_action_frame(back, NULL, p, (size_t)len) == -EINVAL);
    CHECK(odid_wifi_receive_message_pack_nan_action_frame(back, mac_back, NULL, (size_t)len) == -EINVAL);
    free(p);

    /* Beacon. */
    len = odid_wifi_build_message_pack_beacon_frame(uas, MAC, "RID-1", 5, 0x1234, 9, frame, sizeof frame);
    static const uint8_t broadcast[6] = {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF};
    static const uint8_t ies[] = {0x00, 0x05, 'R', 'I', 'D', '-', '1', 0x01, 0x01, 0x8C, 0xDD};
    static const uint8_t vendor[] = {0xFA, 0x0B, 0xBC, 0x0D, 0x09};
    CHECK(len == 36 + 7 + 3 + 7 + pack_len && frame[0] == 0x80 && memcmp(&frame[4], broadcast, 6) == 0);
    CHECK(memcmp(&frame[10], MAC, 6) == 0 && memcmp(&frame[16], MAC, 6) == 0);
    CHECK(frame[32] == 0x34 && frame[33] == 0x12 && frame[34] == 0x20 && frame[35] == 0x04);
    CHECK(memcmp(&frame[36], ies, sizeof ies) == 0 && frame[47] == 5 + pack_len);
    CHECK(memcmp(&frame[48], vendor, sizeof vendor) == 0 && memcmp(&frame[53], pack, (size_t)pack_len) == 0);
    for (int cut = 0; cut < len; cut++) {
        p = malloc((size_t)cut + 1);
        CHECK(odid_wifi_build_message_pack_beacon_frame(uas, MAC, "RID-1", 5, 100, 9, p, (size_t)cut) == -ENOMEM);
        free(p);
    }
    CHECK(odid_wifi_build_message_pack_beacon_frame(uas, MAC, NULL, 5, 100, 9, frame, sizeof frame) == -EINVAL);
    CHECK(odid_wifi_build_message_pack_beacon_frame(uas, MAC, "RID-1", 0, 100, 9, frame, sizeof frame) == -EINVAL);
    char long_ssid[33];
    memset(long_ssid, 'x', sizeof long_ssid);
    CHECK(odid_wifi_build_message_pack_beacon_frame(uas, MAC, long_ssid, 33, 100, 9, frame, sizeof frame) == -EINVAL);
    CHECK(odid_wifi_build_message_pack_beacon_frame(uas, MAC, long_ssid, 32, 100, 9, frame, sizeof frame) > 0);
    CHECK(odid_wifi_build_message_pack_beacon_frame(none, MAC, "RID-1", 5, 100, 9, frame, sizeof frame) == -EINVAL);
    CHECK(odid_wifi_build_message_pack_beacon_frame(NULL, MAC, "RID-1", 5, 100, 9, frame, sizeof frame) == -EINVAL);
    CHECK(odid_wifi_build_message_pack_beacon_frame(uas, NULL, "RID-1", 5, 100, 9, frame, sizeof frame) == -EINVAL);
    CHECK(odid_wifi_build_message_pack_beacon_frame(uas, MAC, "RID-1", 5, 100, 9, NULL, sizeof frame) == -EINVAL);
    free(none);
    free(uas);
    free(back);
}

/* ---- vectors mode ---- */

static size_t unhex(const char *s, uint8_t *out, size_t max) {
    size_t n = 0;
    while (s[0] && s[1] && n < max) {
        unsigned int v;
        if (sscanf(s, "%2x", &v) != 1)
            break;
        out[n++] = (uint8_t)v;
        s += 2;
    }
    return n;
}

static void put_hex(const void *p, size_t n) {
    const uint8_t *b = p;
    for (size_t i = 0; i < n; i++)
        printf("%02x", b[i]);
}

static int encode_image(int type, const uint8_t *image, size_t n, ODID_Message_encoded *out) {
    union {
        ODID_BasicID_data b;
        ODID_Location_data l;
        ODID_Auth_data a;
        ODID_SelfID_data s;
        ODID_System_data y;
        ODID_OperatorID_data o;
    } in;
    memset(&in, 0, sizeof in);
    memcpy(&in, image, n < sizeof in ? n : sizeof in);
    switch (type) {
    case 0: return encodeBasicIDMessage(&out->basicId, &in.b);
    case 1: return encodeLocationMessage(&out->location, &in.l);
    case 2: return encodeAuthMessage(&out->auth, &in.a);
    case 3: return encodeSelfIDMessage(&out->selfId, &in.s);
    case 4: return encodeSystemMessage(&out->system, &in.y);
    case 5: return encodeOperatorIDMessage(&out->operatorId, &in.o);
    default: return -100;
    }
}

static void decode_one(const uint8_t *msg, ODID_UAS_Data *uas) {
    ODID_Message_encoded *m = malloc(sizeof *m);
    memcpy(m, msg, ODID_MESSAGE_SIZE);
    int rc = -100;
    switch (msg[0] >> 4) {
    case 0: { ODID_BasicID_data d; odid_initBasicIDData(&d); rc = decodeBasicIDMessage(&d, &m->basicId); printf("%d ", rc); put_hex(&d, sizeof d); break; }
    case 1: { ODID_Location_data d; odid_initLocationData(&d); rc = decodeLocationMessage(&d, &m->location); printf("%d ", rc); put_hex(&d, sizeof d); break; }
    case 2: { ODID_Auth_data d; odid_initAuthData(&d); rc = decodeAuthMessage(&d, &m->auth); printf("%d ", rc); put_hex(&d, sizeof d); break; }
    case 3: { ODID_SelfID_data d; odid_initSelfIDData(&d); rc = decodeSelfIDMessage(&d, &m->selfId); printf("%d ", rc); put_hex(&d, sizeof d); break; }
    case 4: { ODID_System_data d; odid_initSystemData(&d); rc = decodeSystemMessage(&d, &m->system); printf("%d ", rc); put_hex(&d, sizeof d); break; }
    case 5: { ODID_OperatorID_data d; odid_initOperatorIDData(&d); rc = decodeOperatorIDMessage(&d, &m->operatorId); printf("%d ", rc); put_hex(&d, sizeof d); break; }
    default: printf("%d -", rc);
    }
    odid_initUasData(uas);
    printf(" %d ", (int)decodeOpenDroneID(uas, m->rawData));
    put_hex(uas, sizeof *uas);
    free(m);
}

static int vectors(void) {
    static char line[8192];
    static uint8_t bytes[4096];
    ODID_UAS_Data *uas = malloc(sizeof *uas);
    while (fgets(line, sizeof line, stdin)) {
        line[strcspn(line, "\r\n")] = 0;
        if (line[0] == 'E') {
            int type = line[2] - '0';
            size_t n = unhex(line + 4, bytes, sizeof bytes);
            ODID_Message_encoded out;
            int rc = encode_image(type, bytes, n, &out);
            printf("%d ", rc);
            if (rc == ODID_SUCCESS)
                put_hex(&out, sizeof out);
            else
                printf("-");
        } else if (line[0] == 'D') {
            size_t n = unhex(line + 2, bytes, sizeof bytes);
            if (n != ODID_MESSAGE_SIZE) {
                printf("bad request");
            } else {
                decode_one(bytes, uas);
            }
        } else if (line[0] == 'M') {
            ODID_MessagePack_data in;
            size_t n = unhex(line + 2, bytes, sizeof bytes);
            memcpy(&in, bytes, n < sizeof in ? n : sizeof in);
            ODID_MessagePack_encoded out;
            int rc = encodeMessagePack(&out, &in);
            printf("%d ", rc);
            if (rc == ODID_SUCCESS)
                put_hex(&out, 3 + 25 * (size_t)in.MsgPackSize);
            else
                printf("-");
        } else if (line[0] == 'P') {
            size_t n = unhex(line + 2, bytes, sizeof bytes);
            /* decodeMessagePack takes a 228-byte struct: give it one, zero-padded. */
            ODID_MessagePack_encoded *pack = calloc(1, sizeof *pack);
            memcpy(pack, bytes, n < sizeof *pack ? n : sizeof *pack);
            odid_initUasData(uas);
            printf("%d ", decodeMessagePack(uas, pack));
            put_hex(uas, sizeof *uas);
            uint8_t *exact = exact_copy(bytes, n);
            printf(" %d", odid_message_process_pack(uas, exact, n));
            odid_initUasData(uas);
            printf(" %d", (int)decodeOpenDroneID(uas, (const uint8_t *)pack));
            free(exact);
            free(pack);
        } else {
            printf("bad request");
        }
        printf("\n");
    }
    free(uas);
    return 0;
}

int main(int argc, char **argv) {
    if (argc == 2 && strcmp(argv[1], "vectors") == 0)
        return vectors();
    if (argc == 2 && strcmp(argv[1], "selftest") == 0) {
        test_init();
        test_messages();
        test_accuracy();
        test_packs();
        test_wifi();
        printf("selftest: %d passed, %d failed\n", passed, failed);
        return failed == 0 ? 0 : 1;
    }
    fprintf(stderr, "usage: %s selftest | vectors\n", argv[0]);
    return 2;
}
