// Why one file of ~830 lines: the 802.11 management-frame walk is shared by the beacon, the probe
// response, the NAN frames and the vendor IEs found beside F3411's; its tests are in wifi/tests.rs.
//! Wi-Fi Remote ID: 802.11 beacons with the ASD-STAN vendor IE, NAN Service
//! Discovery Frames, and NAN synchronisation beacons; parsers and builders.
//!
//! Offsets count from the start of the 802.11 header (after radiotap, FCS
//! removed). Multi-byte fields are little-endian.
//!
//! # Management header (IEEE 802.11-2020 9.3.3.2)
//!
//! | offset | bytes | field |
//! |---|---|---|
//! | 0 | 2 | Frame Control: `80 00` beacon, `D0 00` action |
//! | 2 | 2 | Duration |
//! | 4 | 6 | A1 = DA |
//! | 10 | 6 | A2 = SA (the transmitter, [`RemoteIdFrame::address`]) |
//! | 16 | 6 | A3 = BSSID (NAN: the cluster ID) |
//! | 22 | 2 | Sequence Control |
//! | 24 | 4 | HT Control, only when FC byte 1 has the +HTC/Order bit 0x80 |
//!
//! # Beacon body (9.3.3.3; `odid_wifi_build_message_pack_beacon_frame`)
//!
//! | offset | bytes | field |
//! |---|---|---|
//! | 24 | 8 | TSF timestamp |
//! | 32 | 2 | beacon interval (TU) |
//! | 34 | 2 | capability (C writes 0x0420) |
//! | 36 | … | IEs `id len body` |
//!
//! Probe responses have the beacon's body (Timestamp, Beacon Interval,
//! Capability, elements: 802.11-2020 9.3.3.11), and Remote ID modules answer
//! active scans with the same vendor IE they beacon. The vendor IE is read from
//! every management frame whose body is fixed fields then elements
//! ([`ManagementSubtype`]: beacon, probe response and request, (re)association
//! request and response); the transport is still [`Transport::WifiBeacon`]
//! (F3411's Wi-Fi Beacon mode), and [`management_subtype`] tells which frame it was.
//!
//! Remote ID vendor IE: `DD len FA 0B BC 0D counter pack` (OUI FA:0B:BC = ASD-STAN,
//! type 0x0D = ODID; OUI 90:3A:E6 with type 0x0D is accepted too, as the
//! dissector does). A beacon whose vendor IE is `DD len 50 6F 9A 13` (Wi-Fi
//! Alliance, NAN) is a NAN synchronisation beacon.
//!
//! # NAN Service Discovery Frame (`odid_wifi_build_message_pack_nan_action_frame`)
//!
//! | offset | bytes | field |
//! |---|---|---|
//! | 24 | 1 | category 0x04 (Public Action) |
//! | 25 | 1 | action 0x09 (vendor specific) |
//! | 26 | 3 | OUI 50:6F:9A (Wi-Fi Alliance) |
//! | 29 | 1 | OUI type 0x13 (NAN) |
//! | 30 | … | NAN attributes `id len(2, LE) body` |
//!
//! Service Descriptor Attribute (id 0x03) body: service ID (6) — for Remote ID
//! the first 48 bits of SHA-256("org.opendroneid.remoteid") = `88 69 19 9D 92 09` —,
//! instance ID (1), requestor instance ID (1), service control (1), then,
//! as the control bits say: binding bitmap (2, bit 6), matching filter
//! (len + bytes, bit 2), service response filter (len + bytes, bit 3),
//! service info (len + bytes, bit 4). The service info is counter + pack.
//!
//! The attributes are walked by id and length: the SDA need not come first.

use super::{Reader, RemoteIdFrame, Transport, TransportError, Writer, check_pack_for_build, trim_message_pack};

/// Byte offsets of the management header and bodies.
mod field {
    pub const ADDRESS_2: core::ops::Range<usize> = 10..16;
    pub const ADDRESS_3: core::ops::Range<usize> = 16..22;
    pub const HEADER_SIZE: usize = 24;
    pub const HT_CONTROL_SIZE: usize = 4;
    /// TSF (8) + beacon interval (2) + capability (2).
    pub const BEACON_FIXED_SIZE: usize = 12;
}

/// Frame Control byte 0 of a beacon: type 0 (management), subtype 8.
pub const FC_BEACON: u8 = 0x80;
/// Frame Control byte 0 of an action frame: type 0, subtype 13.
pub const FC_ACTION: u8 = 0xD0;
/// FC byte 1 bit 0x40: Protected Frame (the body is encrypted).
const FC_PROTECTED: u8 = 0x40;
/// FC byte 1 bit 0x80: +HTC/Order; in a management frame an HT Control field follows
/// Sequence Control (802.11-2020 9.2.4.1.10).
const FC_ORDER: u8 = 0x80;

/// Element ID of a vendor-specific IE (802.11-2020 Table 9-92).
pub const VENDOR_SPECIFIC_IE: u8 = 0xDD;
/// ASD-STAN OUI used by Open Drone ID beacons.
pub const ASD_STAN_OUI: [u8; 3] = [0xFA, 0x0B, 0xBC];
/// The Parrot OUI the Wireshark dissector accepts as well.
pub const PARROT_OUI: [u8; 3] = [0x90, 0x3A, 0xE6];
/// OUI type of Open Drone ID in the vendor IE.
pub const ODID_OUI_TYPE: u8 = 0x0D;
/// Wi-Fi Alliance OUI.
pub const WFA_OUI: [u8; 3] = [0x50, 0x6F, 0x9A];
/// OUI type of NAN (in SDFs and in the NAN beacon IE).
pub const NAN_OUI_TYPE: u8 = 0x13;
/// Public Action category (802.11-2020 Table 9-51).
pub const CATEGORY_PUBLIC: u8 = 0x04;
/// Public Action "vendor specific" (802.11-2020 Table 9-364).
pub const ACTION_VENDOR_SPECIFIC: u8 = 0x09;
/// DA of NAN SDFs: the NAN Network ID 51:6F:9A:01:00:00.
pub const NAN_NETWORK_ID: [u8; 6] = [0x51, 0x6F, 0x9A, 0x01, 0x00, 0x00];
/// The first 48 bits of SHA-256("org.opendroneid.remoteid").
pub const REMOTE_ID_SERVICE_ID: [u8; 6] = [0x88, 0x69, 0x19, 0x9D, 0x92, 0x09];
/// The cluster ID the C library uses (ASTM F3411 v1.1): 50:6F:9A:01:00:FF.
pub const DEFAULT_CLUSTER_ID: [u8; 6] = [0x50, 0x6F, 0x9A, 0x01, 0x00, 0xFF];
/// Beacon interval written by [`build_beacon`], in TU.
pub const BEACON_INTERVAL_TU: u16 = 100;
/// Beacon interval of NAN synchronisation beacons: 512 TU.
pub const NAN_SYNC_BEACON_INTERVAL_TU: u16 = 512;
/// Capability written by the C library: short slot time + short preamble.
pub const CAPABILITY: u16 = 0x0420;

/// NAN attribute IDs (Wi-Fi Aware 4.0 Table 42).
pub mod nan_attribute {
    /// Master Indication: master preference, random factor.
    pub const MASTER_INDICATION: u8 = 0x00;
    /// Cluster: anchor master information.
    pub const CLUSTER: u8 = 0x01;
    /// Service ID List.
    pub const SERVICE_ID_LIST: u8 = 0x02;
    /// Service Descriptor Attribute.
    pub const SERVICE_DESCRIPTOR: u8 = 0x03;
    /// Service Descriptor Extension Attribute.
    pub const SERVICE_DESCRIPTOR_EXTENSION: u8 = 0x0E;
}

/// Service Control bits of the SDA (Wi-Fi Aware 4.0 Table 52).
pub mod service_control {
    /// Bits 1..0: 0 publish, 1 subscribe, 2 follow-up.
    pub const TYPE_MASK: u8 = 0x03;
    /// Publish.
    pub const PUBLISH: u8 = 0x00;
    /// Matching Filter present.
    pub const MATCHING_FILTER: u8 = 0x04;
    /// Service Response Filter present.
    pub const RESPONSE_FILTER: u8 = 0x08;
    /// Service Info present.
    pub const SERVICE_INFO: u8 = 0x10;
    /// Binding Bitmap present.
    pub const BINDING_BITMAP: u8 = 0x40;
}

const SSID_IE: u8 = 0x00;
const SUPPORTED_RATES_IE: u8 = 0x01;
/// 6 Mb/s, basic rate: what the C library advertises.
const SUPPORTED_RATE_6_MBPS_BASIC: u8 = 0x8C;
const MAX_SSID_LEN: usize = 32;
const BROADCAST: [u8; 6] = [0xFF; 6];

/// What an 802.11 frame turned out to be.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WifiFrame<'a> {
    /// A beacon or NAN SDF carrying Open Drone ID.
    RemoteId(RemoteIdFrame<'a>),
    /// A NAN synchronisation (or discovery) beacon: it announces the NAN
    /// cluster, it carries no Remote ID.
    NanSyncBeacon(NanSyncBeacon),
    /// Anything else, well formed as far as it was read.
    Other,
}

impl<'a> WifiFrame<'a> {
    /// The Remote ID frame, if this is one.
    pub fn remote_id(self) -> Option<RemoteIdFrame<'a>> {
        match self {
            WifiFrame::RemoteId(frame) => Some(frame),
            _ => None,
        }
    }
}

/// What a NAN beacon says about its cluster.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct NanSyncBeacon {
    /// A3 (BSSID): the NAN cluster ID.
    pub cluster_id: [u8; 6],
    /// A2: the transmitter.
    pub address: [u8; 6],
    /// The TSF timestamp.
    pub tsf: u64,
    /// Master Indication attribute: master preference.
    pub master_preference: Option<u8>,
    /// Master Indication attribute: random factor.
    pub random_factor: Option<u8>,
    /// Cluster attribute: the anchor master's interface address.
    pub anchor_master: Option<[u8; 6]>,
    /// Cluster attribute: hop count to the anchor master.
    pub hop_count: Option<u8>,
    /// The Service ID List attribute names the Remote ID service.
    pub announces_remote_id: bool,
}

/// Parses an 802.11 frame (no FCS) and says whether it carries Remote ID,
/// is a NAN synchronisation beacon, or is something else.
///
/// ```
/// use ridx::transport::wifi::{self, WifiFrame};
///
/// let mut frame = [0u8; 128];
/// let n = wifi::build_nan_sync_beacon([0x02, 1, 2, 3, 4, 5], [0x50, 0x6F, 0x9A, 0x01, 0, 1], 0, &mut frame)?;
/// assert!(matches!(wifi::parse_80211(&frame[..n])?, WifiFrame::NanSyncBeacon(_)));
/// assert!(wifi::parse_remote_id(&frame[..n])?.is_none()); // no Remote ID in a sync beacon
/// assert!(wifi::parse_80211(&frame[..10]).is_err()); // cut short: a typed error
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn parse_80211(frame: &[u8]) -> Result<WifiFrame<'_>, TransportError> {
    let mut reader = Reader::new(frame);
    let [fc_type, fc_flags] = reader.array::<2>("802.11 frame control")?;
    let subtype = ManagementSubtype::from_frame_control(fc_type);
    if subtype.is_none() && fc_type != FC_ACTION {
        return Ok(WifiFrame::Other);
    }
    // A protected body cannot be read.
    if fc_flags & FC_PROTECTED != 0 {
        return Ok(WifiFrame::Other);
    }
    let header_len = field::HEADER_SIZE + if fc_flags & FC_ORDER != 0 { field::HT_CONTROL_SIZE } else { 0 };
    let (header, body) = frame.split_at_checked(header_len).ok_or(TransportError::Truncated {
        what: "802.11 management header",
        needed: header_len,
        have: frame.len(),
    })?;
    let address_2 = address_at(header, field::ADDRESS_2)?;
    let address_3 = address_at(header, field::ADDRESS_3)?;
    match subtype {
        Some(subtype) => parse_element_body(subtype, body, address_2, address_3),
        None => parse_action_body(body, address_2),
    }
}

/// The management frame subtypes whose body is fixed fields followed by
/// elements (IEEE 802.11-2020 9.3.3), which is where a Remote ID vendor IE
/// can sit. Remote ID modules put the beacon's vendor IE in their probe
/// responses too (F3411 Wi-Fi Beacon mode answers active scans).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ManagementSubtype {
    /// Subtype 0 (9.3.3.6): Capability, Listen Interval, elements.
    AssociationRequest,
    /// Subtype 1 (9.3.3.7): Capability, Status Code, AID, elements.
    AssociationResponse,
    /// Subtype 2 (9.3.3.8): Capability, Listen Interval, Current AP, elements.
    ReassociationRequest,
    /// Subtype 3 (9.3.3.9): Capability, Status Code, AID, elements.
    ReassociationResponse,
    /// Subtype 4 (9.3.3.10): elements only.
    ProbeRequest,
    /// Subtype 5 (9.3.3.11): Timestamp, Beacon Interval, Capability, elements.
    ProbeResponse,
    /// Subtype 8 (9.3.3.3): Timestamp, Beacon Interval, Capability, elements.
    Beacon,
}

impl ManagementSubtype {
    /// The subtype of Frame Control byte 0 (protocol version 0, type 0
    /// management, subtype in bits 7..4); None for any other frame.
    pub const fn from_frame_control(byte_0: u8) -> Option<Self> {
        // 802.11-2020 9.2.4.1.1: bits 1..0 protocol version (0), bits 3..2 type (0 = management).
        if byte_0 & 0x0F != 0 {
            return None;
        }
        match byte_0 >> 4 {
            0 => Some(ManagementSubtype::AssociationRequest),
            1 => Some(ManagementSubtype::AssociationResponse),
            2 => Some(ManagementSubtype::ReassociationRequest),
            3 => Some(ManagementSubtype::ReassociationResponse),
            4 => Some(ManagementSubtype::ProbeRequest),
            5 => Some(ManagementSubtype::ProbeResponse),
            8 => Some(ManagementSubtype::Beacon),
            _ => None,
        }
    }

    /// Frame Control byte 0 of this subtype.
    pub const fn frame_control(self) -> u8 {
        let subtype: u8 = match self {
            ManagementSubtype::AssociationRequest => 0,
            ManagementSubtype::AssociationResponse => 1,
            ManagementSubtype::ReassociationRequest => 2,
            ManagementSubtype::ReassociationResponse => 3,
            ManagementSubtype::ProbeRequest => 4,
            ManagementSubtype::ProbeResponse => 5,
            ManagementSubtype::Beacon => 8,
        };
        subtype << 4
    }

    /// Bytes of fixed fields between the MAC header and the first element.
    pub const fn fixed_fields_len(self) -> usize {
        match self {
            // Capability (2) + Listen Interval (2).
            ManagementSubtype::AssociationRequest => 4,
            // Capability (2) + Status Code (2) + AID (2).
            ManagementSubtype::AssociationResponse | ManagementSubtype::ReassociationResponse => 6,
            // Capability (2) + Listen Interval (2) + Current AP Address (6).
            ManagementSubtype::ReassociationRequest => 10,
            ManagementSubtype::ProbeRequest => 0,
            // Timestamp (8) + Beacon Interval (2) + Capability (2).
            ManagementSubtype::ProbeResponse | ManagementSubtype::Beacon => field::BEACON_FIXED_SIZE,
        }
    }

    /// The name in JSON output: `beacon`, `probe_response`, …
    pub const fn as_str(self) -> &'static str {
        match self {
            ManagementSubtype::AssociationRequest => "association_request",
            ManagementSubtype::AssociationResponse => "association_response",
            ManagementSubtype::ReassociationRequest => "reassociation_request",
            ManagementSubtype::ReassociationResponse => "reassociation_response",
            ManagementSubtype::ProbeRequest => "probe_request",
            ManagementSubtype::ProbeResponse => "probe_response",
            ManagementSubtype::Beacon => "beacon",
        }
    }
}

impl core::fmt::Display for ManagementSubtype {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// The management subtype of an 802.11 frame (no radio header), when it is
/// one whose body carries elements; None for action, control and data frames.
pub fn management_subtype(frame: &[u8]) -> Option<ManagementSubtype> {
    ManagementSubtype::from_frame_control(*frame.first()?)
}

/// [`parse_80211`], keeping only Remote ID.
pub fn parse_remote_id(frame: &[u8]) -> Result<Option<RemoteIdFrame<'_>>, TransportError> {
    parse_80211(frame).map(WifiFrame::remote_id)
}

fn address_at(header: &[u8], range: core::ops::Range<usize>) -> Result<[u8; 6], TransportError> {
    let end = range.end;
    let bytes = header.get(range).ok_or(TransportError::Truncated {
        what: "802.11 address",
        needed: end,
        have: header.len(),
    })?;
    Reader::new(bytes).array::<6>("802.11 address")
}

fn parse_element_body<'a>(
    subtype: ManagementSubtype,
    body: &'a [u8],
    transmitter: [u8; 6],
    bssid: [u8; 6],
) -> Result<WifiFrame<'a>, TransportError> {
    let mut reader = Reader::new(body);
    // 802.11-2020 Table 9-34 (Beacon frame body), Table 9-40 (Probe Response):
    // Timestamp, Beacon Interval, Capability Information, then elements.
    // The other subtypes: their fixed fields (9.3.3.6–9.3.3.10), then elements.
    let tsf = if subtype == ManagementSubtype::Beacon || subtype == ManagementSubtype::ProbeResponse {
        let tsf = reader.u64_le("beacon timestamp")?;
        let _interval = reader.u16_le("beacon interval")?;
        let _capability = reader.u16_le("capability information")?;
        tsf
    } else {
        let _fixed = reader.take(subtype.fixed_fields_len(), "management frame fixed fields")?;
        0
    };
    let mut elements = reader;
    while !elements.is_empty() {
        let id = elements.u8("element ID")?;
        let length = usize::from(elements.u8("element length")?);
        if length > elements.remaining() {
            return Err(TransportError::BadLength {
                field: "element length",
                value: length,
                max: elements.remaining(),
            });
        }
        let element = elements.take(length, "element")?;
        if id != VENDOR_SPECIFIC_IE {
            continue;
        }
        match element {
            // TRANSPORTS.md: `DD len FA 0B BC 0D counter pack…`; the dissector
            // also accepts OUI 90:3A:E6.
            [a, b, c, ODID_OUI_TYPE, counter_and_pack @ ..]
                if [*a, *b, *c] == ASD_STAN_OUI || [*a, *b, *c] == PARROT_OUI =>
            {
                let mut data = Reader::new(counter_and_pack);
                let counter = data.u8("message counter")?;
                let pack = trim_message_pack(data.rest())?;
                return Ok(WifiFrame::RemoteId(RemoteIdFrame {
                    transport: Transport::WifiBeacon,
                    address: transmitter,
                    counter,
                    payload: pack,
                    phy: None,
                    crc_ok: None,
                }));
            }
            // Wi-Fi Aware 4.0 9.5.1: the NAN IE in beacons is `DD len 50 6F 9A 13 attributes`.
            [a, b, c, NAN_OUI_TYPE, attributes @ ..]
                if [*a, *b, *c] == WFA_OUI && subtype == ManagementSubtype::Beacon =>
            {
                return parse_nan_beacon_attributes(attributes, transmitter, bssid, tsf).map(WifiFrame::NanSyncBeacon);
            }
            _ => {}
        }
    }
    Ok(WifiFrame::Other)
}

/// OUI of the French electronic-signalling vendor IE (SGDSN).
pub const FRENCH_OUI: [u8; 3] = [0x6A, 0x5C, 0x35];
/// OUI type of the French vendor IE.
pub const FRENCH_OUI_TYPE: u8 = 0x01;
/// DJI's OUI in the DroneID vendor IE.
pub const DJI_OUI: [u8; 3] = [0x26, 0x37, 0x12];

/// A broadcast that is not F3411 but rides in a vendor IE of the same
/// management frames.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum VendorFormat {
    /// French electronic signalling: `DD len 6A 5C 35 01 TLVs` (`crate::french`).
    FrenchRemoteId,
    /// DJI DroneID: `DD len 26 37 12 vendor-type …` (`crate::dji`).
    DjiDroneId,
}

impl VendorFormat {
    /// The transport the tracker files it under.
    pub const fn transport(self) -> Transport {
        match self {
            VendorFormat::FrenchRemoteId => Transport::WifiFrench,
            VendorFormat::DjiDroneId => Transport::WifiDji,
        }
    }
}

/// A French or DJI vendor IE found in a management frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct VendorBroadcast<'a> {
    /// Which format.
    pub format: VendorFormat,
    /// A2, the transmitter.
    pub address: [u8; 6],
    /// The management frame it came in.
    pub subtype: ManagementSubtype,
    /// French: the TLVs after `6A 5C 35 01`. DJI: everything after the OUI
    /// (vendor type, two bytes, subcommand, record).
    pub body: &'a [u8],
}

/// Finds a French or DJI vendor IE in an 802.11 management frame (no radio
/// header), in any subtype [`ManagementSubtype`] names, beside or without an
/// F3411 IE. Other frames give `Ok(None)`; lying element lengths are errors.
pub fn find_vendor_broadcast(frame: &[u8]) -> Result<Option<VendorBroadcast<'_>>, TransportError> {
    let mut reader = Reader::new(frame);
    let [fc_type, fc_flags] = reader.array::<2>("802.11 frame control")?;
    let Some(subtype) = ManagementSubtype::from_frame_control(fc_type) else {
        return Ok(None);
    };
    if fc_flags & FC_PROTECTED != 0 {
        return Ok(None);
    }
    let header_len = field::HEADER_SIZE + if fc_flags & FC_ORDER != 0 { field::HT_CONTROL_SIZE } else { 0 };
    let (header, body) = frame.split_at_checked(header_len).ok_or(TransportError::Truncated {
        what: "802.11 management header",
        needed: header_len,
        have: frame.len(),
    })?;
    let address = address_at(header, field::ADDRESS_2)?;
    let mut elements = Reader::new(body);
    let _fixed = elements.take(subtype.fixed_fields_len(), "management frame fixed fields")?;
    while !elements.is_empty() {
        let id = elements.u8("element ID")?;
        let length = usize::from(elements.u8("element length")?);
        if length > elements.remaining() {
            return Err(TransportError::BadLength {
                field: "element length",
                value: length,
                max: elements.remaining(),
            });
        }
        let element = elements.take(length, "element")?;
        let found = match element {
            [a, b, c, FRENCH_OUI_TYPE, tlvs @ ..] if [*a, *b, *c] == FRENCH_OUI => {
                Some((VendorFormat::FrenchRemoteId, tlvs))
            }
            [a, b, c, rest @ ..] if id == VENDOR_SPECIFIC_IE && [*a, *b, *c] == DJI_OUI => {
                Some((VendorFormat::DjiDroneId, rest))
            }
            _ => None,
        };
        if id == VENDOR_SPECIFIC_IE
            && let Some((format, body)) = found
        {
            return Ok(Some(VendorBroadcast { format, address, subtype, body }));
        }
    }
    Ok(None)
}

/// Builds a French beacon as `frdid_wifi_build_beacon_frame` does: broadcast
/// DA, SA = BSSID = `mac`, sequence 0, the TSF, `interval_tu`, capability
/// 0x0420, the SSID (1–32 bytes), Supported Rates `01 01 8C`, then the vendor
/// IE `DD L 6A 5C 35 01` and the TLVs (at most 251 bytes, so that L fits; the
/// reference lets L wrap). No FCS.
pub fn build_french_beacon(
    mac: [u8; 6],
    ssid: &[u8],
    interval_tu: u16,
    tsf: u64,
    tlvs: &[u8],
    out: &mut [u8],
) -> Result<usize, TransportError> {
    if ssid.is_empty() || ssid.len() > MAX_SSID_LEN {
        return Err(TransportError::BadLength { field: "SSID length (1–32)", value: ssid.len(), max: MAX_SSID_LEN });
    }
    let vendor_len = FRENCH_OUI.len() + 1 + tlvs.len();
    let vendor_len_byte = length_byte(vendor_len, "vendor IE length")?;
    let needed = field::HEADER_SIZE + field::BEACON_FIXED_SIZE + 2 + ssid.len() + 3 + 2 + vendor_len;
    let mut writer = Writer::new(out, needed)?;
    put_management_header(&mut writer, FC_BEACON, BROADCAST, mac, mac)?;
    writer.put(&tsf.to_le_bytes())?;
    writer.u16_le(interval_tu)?;
    writer.u16_le(CAPABILITY)?;
    writer.u8(SSID_IE)?;
    writer.u8(length_byte(ssid.len(), "SSID length")?)?;
    writer.put(ssid)?;
    writer.put(&[SUPPORTED_RATES_IE, 1, SUPPORTED_RATE_6_MBPS_BASIC])?;
    writer.put(&[VENDOR_SPECIFIC_IE, vendor_len_byte])?;
    writer.put(&FRENCH_OUI)?;
    writer.u8(FRENCH_OUI_TYPE)?;
    writer.put(tlvs)?;
    Ok(writer.len())
}

/// Walks NAN attributes: `id (1) length (2, LE) body`, calling `visit` on each.
fn walk_nan_attributes<'a>(
    attributes: &'a [u8],
    mut visit: impl FnMut(u8, &'a [u8]) -> Result<(), TransportError>,
) -> Result<(), TransportError> {
    let mut reader = Reader::new(attributes);
    while !reader.is_empty() {
        let id = reader.u8("NAN attribute ID")?;
        let length = usize::from(reader.u16_le("NAN attribute length")?);
        if length > reader.remaining() {
            return Err(TransportError::BadLength {
                field: "NAN attribute length",
                value: length,
                max: reader.remaining(),
            });
        }
        visit(id, reader.take(length, "NAN attribute")?)?;
    }
    Ok(())
}

fn parse_nan_beacon_attributes(
    attributes: &[u8],
    transmitter: [u8; 6],
    cluster_id: [u8; 6],
    tsf: u64,
) -> Result<NanSyncBeacon, TransportError> {
    let mut beacon = NanSyncBeacon { cluster_id, address: transmitter, tsf, ..NanSyncBeacon::default() };
    walk_nan_attributes(attributes, |id, body| {
        let mut reader = Reader::new(body);
        match id {
            // Master Indication: Master Preference (1), Random Factor (1).
            nan_attribute::MASTER_INDICATION => {
                beacon.master_preference = Some(reader.u8("master preference")?);
                beacon.random_factor = Some(reader.u8("random factor")?);
            }
            // Cluster: Anchor Master Rank (8: interface address, random
            // factor, master preference), hop count (1), AMBTT (4).
            nan_attribute::CLUSTER => {
                beacon.anchor_master = Some(reader.array::<6>("anchor master address")?);
                let _random_factor = reader.u8("anchor master random factor")?;
                let _preference = reader.u8("anchor master preference")?;
                beacon.hop_count = Some(reader.u8("hop count to anchor master")?);
            }
            nan_attribute::SERVICE_ID_LIST => {
                while !reader.is_empty() {
                    if reader.array::<6>("service ID")? == REMOTE_ID_SERVICE_ID {
                        beacon.announces_remote_id = true;
                    }
                }
            }
            _ => {}
        }
        Ok(())
    })?;
    Ok(beacon)
}

fn parse_action_body(body: &[u8], transmitter: [u8; 6]) -> Result<WifiFrame<'_>, TransportError> {
    let mut reader = Reader::new(body);
    let category = reader.u8("action category")?;
    let action = reader.u8("public action")?;
    if category != CATEGORY_PUBLIC || action != ACTION_VENDOR_SPECIFIC {
        return Ok(WifiFrame::Other);
    }
    let oui = reader.array::<3>("action OUI")?;
    let oui_type = reader.u8("action OUI type")?;
    // TRANSPORTS.md NAN offsets 24–29: `04 09 50 6F 9A 13`.
    if oui != WFA_OUI || oui_type != NAN_OUI_TYPE {
        return Ok(WifiFrame::Other);
    }
    let mut found: Option<RemoteIdFrame<'_>> = None;
    walk_nan_attributes(reader.rest(), |id, body| {
        if id == nan_attribute::SERVICE_DESCRIPTOR && found.is_none() {
            found = parse_service_descriptor(body, transmitter)?;
        }
        Ok(())
    })?;
    Ok(found.map_or(WifiFrame::Other, WifiFrame::RemoteId))
}

/// Reads a Service Descriptor Attribute body; Some when it is the Remote ID
/// service and carries service info.
fn parse_service_descriptor(body: &[u8], transmitter: [u8; 6]) -> Result<Option<RemoteIdFrame<'_>>, TransportError> {
    let mut reader = Reader::new(body);
    let service_id = reader.array::<6>("service ID")?;
    if service_id != REMOTE_ID_SERVICE_ID {
        return Ok(None);
    }
    let _instance_id = reader.u8("instance ID")?;
    let _requestor_instance_id = reader.u8("requestor instance ID")?;
    let control = reader.u8("service control")?;
    // Wi-Fi Aware 4.0 Table 51: the optional fields follow in this order.
    if control & service_control::BINDING_BITMAP != 0 {
        let _binding = reader.u16_le("binding bitmap")?;
    }
    if control & service_control::MATCHING_FILTER != 0 {
        let length = usize::from(reader.u8("matching filter length")?);
        let _filter = reader.take(length, "matching filter")?;
    }
    if control & service_control::RESPONSE_FILTER != 0 {
        let length = usize::from(reader.u8("service response filter length")?);
        let _filter = reader.take(length, "service response filter")?;
    }
    if control & service_control::SERVICE_INFO == 0 {
        return Ok(None);
    }
    let info_length = usize::from(reader.u8("service info length")?);
    if info_length > reader.remaining() {
        return Err(TransportError::BadLength {
            field: "service info length",
            value: info_length,
            max: reader.remaining(),
        });
    }
    let mut info = Reader::new(reader.take(info_length, "service info")?);
    // TRANSPORTS.md NAN offsets 42–44: service_info_len = 1 + pack_len, then counter, pack.
    let counter = info.u8("message counter")?;
    let pack = trim_message_pack(info.rest())?;
    Ok(Some(RemoteIdFrame {
        transport: Transport::WifiNan,
        address: transmitter,
        counter,
        payload: pack,
        phy: None,
        crc_ok: None,
    }))
}

/// Writes the 24-byte management header (duration and sequence control 0).
fn put_management_header(
    writer: &mut Writer<'_>,
    fc_type: u8,
    destination: [u8; 6],
    source: [u8; 6],
    bssid: [u8; 6],
) -> Result<(), TransportError> {
    writer.put(&[fc_type, 0x00])?;
    writer.put(&[0x00, 0x00])?;
    writer.put(&destination)?;
    writer.put(&source)?;
    writer.put(&bssid)?;
    writer.put(&[0x00, 0x00])
}

/// Builds a Remote ID beacon as `odid_wifi_build_message_pack_beacon_frame`
/// does: broadcast DA, SA = BSSID = `mac`, interval [`BEACON_INTERVAL_TU`],
/// capability 0x0420, SSID IE, Supported Rates IE (6 Mb/s), ODID vendor IE.
/// `ssid` is 1–32 bytes; `pack` is exactly `3 + 25 × n` bytes. No FCS.
///
/// ```
/// use ridx::transport::{Transport, wifi};
/// use ridx::{Location, MessagePack};
///
/// let pack = MessagePack::new(&[Location::default().into()])?.encode();
/// let mut frame = [0u8; 256];
/// let n = wifi::build_beacon([0x02, 1, 2, 3, 4, 5], b"RID-SN1", 3, pack.as_bytes(), 0, &mut frame)?;
/// let remote_id = wifi::parse_remote_id(&frame[..n])?.expect("a Remote ID beacon");
/// assert_eq!((remote_id.transport, remote_id.address), (Transport::WifiBeacon, [0x02, 1, 2, 3, 4, 5]));
/// assert_eq!((remote_id.counter, remote_id.payload), (3, pack.as_bytes()));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn build_beacon(
    mac: [u8; 6],
    ssid: &[u8],
    counter: u8,
    pack: &[u8],
    tsf: u64,
    out: &mut [u8],
) -> Result<usize, TransportError> {
    check_pack_for_build(pack)?;
    // 802.11-2020 9.4.2.2: the SSID element holds 0 to 32 octets; the C
    // library requires at least one.
    if ssid.is_empty() || ssid.len() > MAX_SSID_LEN {
        return Err(TransportError::BadLength { field: "SSID length (1–32)", value: ssid.len(), max: MAX_SSID_LEN });
    }
    let vendor_len = ASD_STAN_OUI.len() + 1 + 1 + pack.len();
    let vendor_len_byte = length_byte(vendor_len, "vendor IE length")?;
    let needed = field::HEADER_SIZE + field::BEACON_FIXED_SIZE + 2 + ssid.len() + 3 + 2 + vendor_len;
    let mut writer = Writer::new(out, needed)?;
    put_management_header(&mut writer, FC_BEACON, BROADCAST, mac, mac)?;
    writer.put(&tsf.to_le_bytes())?;
    writer.u16_le(BEACON_INTERVAL_TU)?;
    writer.u16_le(CAPABILITY)?;
    writer.u8(SSID_IE)?;
    writer.u8(length_byte(ssid.len(), "SSID length")?)?;
    writer.put(ssid)?;
    writer.put(&[SUPPORTED_RATES_IE, 1, SUPPORTED_RATE_6_MBPS_BASIC])?;
    writer.u8(VENDOR_SPECIFIC_IE)?;
    writer.u8(vendor_len_byte)?;
    writer.put(&ASD_STAN_OUI)?;
    writer.put(&[ODID_OUI_TYPE, counter])?;
    writer.put(pack)?;
    Ok(writer.len())
}

/// Builds a NAN Service Discovery Frame as
/// `odid_wifi_build_message_pack_nan_action_frame` does: DA = NAN Network
/// ID, A3 = `cluster_id`, one SDA (instance 1, publish with service info)
/// and one SDEA whose service update indicator is the counter. No FCS.
///
/// ```
/// use ridx::transport::{Transport, wifi};
/// use ridx::{Location, MessagePack};
///
/// let pack = MessagePack::new(&[Location::default().into()])?.encode();
/// let mut frame = [0u8; 256];
/// let cluster = [0x50, 0x6F, 0x9A, 0x01, 0x00, 0x01];
/// let n = wifi::build_nan_sdf([0x02, 1, 2, 3, 4, 5], cluster, 4, pack.as_bytes(), &mut frame)?;
/// let remote_id = wifi::parse_remote_id(&frame[..n])?.expect("a Remote ID NAN frame");
/// assert_eq!((remote_id.transport, remote_id.payload), (Transport::WifiNan, pack.as_bytes()));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn build_nan_sdf(
    mac: [u8; 6],
    cluster_id: [u8; 6],
    counter: u8,
    pack: &[u8],
    out: &mut [u8],
) -> Result<usize, TransportError> {
    check_pack_for_build(pack)?;
    let service_info_len = 1 + pack.len();
    let sda_len = REMOTE_ID_SERVICE_ID.len() + 3 + 1 + service_info_len;
    let sdea = [
        nan_attribute::SERVICE_DESCRIPTOR_EXTENSION,
        0x04,
        0x00, // length 4
        0x01, // instance ID
        0x00,
        0x02, // control 0x0200
        counter,
    ];
    let needed = field::HEADER_SIZE + 6 + 3 + sda_len + sdea.len();
    let mut writer = Writer::new(out, needed)?;
    put_management_header(&mut writer, FC_ACTION, NAN_NETWORK_ID, mac, cluster_id)?;
    writer.put(&[CATEGORY_PUBLIC, ACTION_VENDOR_SPECIFIC])?;
    writer.put(&WFA_OUI)?;
    writer.u8(NAN_OUI_TYPE)?;
    writer.u8(nan_attribute::SERVICE_DESCRIPTOR)?;
    writer.u16_le(u16::try_from(sda_len).map_err(|_| TransportError::BadLength {
        field: "SDA length",
        value: sda_len,
        max: usize::from(u16::MAX),
    })?)?;
    writer.put(&REMOTE_ID_SERVICE_ID)?;
    writer.put(&[0x01, 0x00, service_control::PUBLISH | service_control::SERVICE_INFO])?;
    writer.u8(length_byte(service_info_len, "service info length")?)?;
    writer.u8(counter)?;
    writer.put(pack)?;
    writer.put(&sdea)?;
    Ok(writer.len())
}

/// Builds a NAN synchronisation beacon as `odid_wifi_build_nan_sync_beacon_frame`
/// does: BSSID = cluster ID, interval 512 TU, NAN IE with Master Indication
/// (preference 0xFE, random factor 0xEA), Cluster (anchor master = `mac`) and
/// a Service ID List naming the Remote ID service. No FCS.
pub fn build_nan_sync_beacon(
    mac: [u8; 6],
    cluster_id: [u8; 6],
    tsf: u64,
    out: &mut [u8],
) -> Result<usize, TransportError> {
    const MASTER_PREFERENCE: u8 = 0xFE;
    const RANDOM_FACTOR: u8 = 0xEA;
    // OUI (3) + type (1) + Master Indication (3 + 2) + Cluster (3 + 13) + Service ID List (3 + 6).
    const NAN_IE_LEN: u8 = 34;
    let needed = field::HEADER_SIZE + field::BEACON_FIXED_SIZE + 2 + usize::from(NAN_IE_LEN);
    let mut writer = Writer::new(out, needed)?;
    put_management_header(&mut writer, FC_BEACON, BROADCAST, mac, cluster_id)?;
    writer.put(&tsf.to_le_bytes())?;
    writer.u16_le(NAN_SYNC_BEACON_INTERVAL_TU)?;
    writer.u16_le(CAPABILITY)?;
    writer.put(&[VENDOR_SPECIFIC_IE, NAN_IE_LEN])?;
    writer.put(&WFA_OUI)?;
    writer.u8(NAN_OUI_TYPE)?;
    writer.u8(nan_attribute::MASTER_INDICATION)?;
    writer.u16_le(2)?;
    writer.put(&[MASTER_PREFERENCE, RANDOM_FACTOR])?;
    writer.u8(nan_attribute::CLUSTER)?;
    writer.u16_le(13)?;
    writer.put(&mac)?;
    writer.put(&[RANDOM_FACTOR, MASTER_PREFERENCE, 0x00])?; // rank tail, hop count 0
    writer.put(&[0x00; 4])?; // AMBTT
    writer.u8(nan_attribute::SERVICE_ID_LIST)?;
    writer.u16_le(6)?;
    writer.put(&REMOTE_ID_SERVICE_ID)?;
    Ok(writer.len())
}

fn length_byte(value: usize, field: &'static str) -> Result<u8, TransportError> {
    u8::try_from(value).map_err(|_| TransportError::BadLength { field, value, max: usize::from(u8::MAX) })
}

#[cfg(test)]
mod tests;
