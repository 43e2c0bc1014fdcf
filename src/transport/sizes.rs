//! Bytes, frames, air time and duty cycle of standard Remote ID and of the
//! uNMAC Candidates on each transport (`spec/airtime.md` derives every
//! number used here).
//!
//! Core arithmetic is `no_std` and allocation-free; the text tables
//! (`format_table`, `sizes_table`, `technologies_table`) need the `alloc`
//! feature.
//!
//! Definitions:
//! - *message set*: Basic ID, Location, System, Operator ID (4 messages);
//!   a Candidate adds the one extension message (5). Self-ID is not in the
//!   set: in the compatible carriage the extension *is* the pack's Self-ID.
//! - *frame*: one link-layer frame carrying Remote ID: an ADV_NONCONN_IND
//!   or AUX_ADV_IND PDU, or an 802.11 MPDU.
//! - *event*: what one frame costs on air. BLE legacy: the PDU on the 3
//!   primary channels. BLE extended: ADV_EXT_IND on the 3 primary channels
//!   plus one AUX_ADV_IND. Wi-Fi: the frame once.
//! - *rates*: Location every Δt. The extension names the timestamp of the
//!   Location it qualifies (spec/extension.md §3.3), so it is sent every Δt
//!   too. Packs carry the whole set, so packs go every Δt. On BLE legacy,
//!   where each message is its own advertisement, Basic ID, System and
//!   Operator ID go once per max(Δt, 1 s).

/// Bytes of one Remote ID message.
pub const MESSAGE_LEN: u32 = 25;
/// Pack header: `0xF? 0x19 n`.
pub const PACK_HEADER_LEN: u32 = 3;
/// Most messages a pack holds.
pub const PACK_MAX_MESSAGES: u32 = 9;
/// The message counter byte before every payload.
pub const COUNTER_LEN: u32 = 1;
/// BLE Service Data AD header: length, type 0x16, UUID 0xFFFA, app code 0x0D.
pub const BLE_AD_HEADER_LEN: u32 = 5;
/// BLE PDU header (type/flags byte + length byte).
pub const BLE_PDU_HEADER_LEN: u32 = 2;
/// BLE advertiser address.
pub const BLE_ADVA_LEN: u32 = 6;
/// Messages of the standard set (Basic ID, Location, System, Operator ID).
pub const STANDARD_SET: u32 = 4;
/// Messages sent every Δt in the standard set (Location).
const PER_DT_STANDARD: u32 = 1;
/// SSID length assumed for Wi-Fi beacons: 14, as in `odid_wifi_sample.pcap`.
pub const WIFI_BEACON_SSID_LEN: u32 = 14;

/// Bluetooth LE PHY of the auxiliary (and, for Coded, primary) channel.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum BlePhy {
    /// LE 1M on primary and secondary channels.
    #[cfg_attr(feature = "serde", serde(rename = "1m"))]
    Le1M,
    /// ADV_EXT_IND on LE 1M, AUX_ADV_IND on LE 2M.
    #[cfg_attr(feature = "serde", serde(rename = "2m"))]
    Le2M,
    /// LE Coded S=8 on primary and secondary channels (long range).
    #[cfg_attr(feature = "serde", serde(rename = "coded"))]
    LeCoded,
}

impl BlePhy {
    /// `1m`, `2m` or `coded`.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Le1M => "1m",
            Self::Le2M => "2m",
            Self::LeCoded => "coded",
        }
    }

    /// Parse [`BlePhy::name`].
    pub fn from_name(name: &str) -> Option<Self> {
        [Self::Le1M, Self::Le2M, Self::LeCoded].into_iter().find(|p| p.name() == name)
    }
}

/// How Remote ID is framed on air (`design/TRANSPORTS.md`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(tag = "transport", rename_all = "snake_case"))]
pub enum Transport {
    /// BLE 4 legacy ADV_NONCONN_IND, one message per advertisement, LE 1M
    /// only (legacy advertising PDUs are not sent on 2M or Coded).
    BleLegacy,
    /// BLE 5 extended advertising: ADV_EXT_IND + AUX_ADV_IND with a pack.
    BleExtended {
        /// PHY used.
        phy: BlePhy,
    },
    /// Wi-Fi beacon with the ASD-STAN vendor IE.
    WifiBeacon,
    /// Wi-Fi NAN Service Discovery Frame.
    WifiNan,
}

impl Transport {
    /// Every transport and PHY, in table order.
    pub const ALL: [Self; 6] = [
        Self::BleLegacy,
        Self::BleExtended { phy: BlePhy::Le1M },
        Self::BleExtended { phy: BlePhy::Le2M },
        Self::BleExtended { phy: BlePhy::LeCoded },
        Self::WifiBeacon,
        Self::WifiNan,
    ];

    /// `ble_legacy`, `ble_extended`, `wifi_beacon` or `wifi_nan`.
    pub const fn name(self) -> &'static str {
        match self {
            Self::BleLegacy => "ble_legacy",
            Self::BleExtended { .. } => "ble_extended",
            Self::WifiBeacon => "wifi_beacon",
            Self::WifiNan => "wifi_nan",
        }
    }

    /// The BLE PHY (`1m` for legacy), `None` for Wi-Fi.
    pub const fn phy(self) -> Option<BlePhy> {
        match self {
            Self::BleLegacy => Some(BlePhy::Le1M),
            Self::BleExtended { phy } => Some(phy),
            Self::WifiBeacon | Self::WifiNan => None,
        }
    }

    /// Parse a [`Transport::name`] and, for `ble_extended`, a PHY name
    /// (default `1m`). `ble_legacy` accepts only `1m` or none.
    pub fn from_name(name: &str, phy: Option<&str>) -> Option<Self> {
        let phy = match phy {
            None => None,
            Some(p) => Some(BlePhy::from_name(p)?),
        };
        match (name, phy) {
            ("ble_legacy", None | Some(BlePhy::Le1M)) => Some(Self::BleLegacy),
            ("ble_extended", p) => Some(Self::BleExtended { phy: p.unwrap_or(BlePhy::Le1M) }),
            ("wifi_beacon", None) => Some(Self::WifiBeacon),
            ("wifi_nan", None) => Some(Self::WifiNan),
            _ => None,
        }
    }
}

/// Standard Remote ID or one of the paper's Candidates.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Format {
    /// F3411-22a messages only.
    #[cfg_attr(feature = "serde", serde(rename = "remote_id"))]
    RemoteId,
    /// + the extension, Candidate 1.
    #[cfg_attr(feature = "serde", serde(rename = "candidate_1"))]
    Candidate1,
    /// + the extension, Candidate 2.
    #[cfg_attr(feature = "serde", serde(rename = "candidate_2"))]
    Candidate2,
    /// + the extension, Candidate 3.
    #[cfg_attr(feature = "serde", serde(rename = "candidate_3"))]
    Candidate3,
}

impl Format {
    /// All formats, in table order.
    pub const ALL: [Self; 4] = [Self::RemoteId, Self::Candidate1, Self::Candidate2, Self::Candidate3];

    /// `remote_id`, `candidate_1`, `candidate_2` or `candidate_3`.
    pub const fn name(self) -> &'static str {
        match self {
            Self::RemoteId => "remote_id",
            Self::Candidate1 => "candidate_1",
            Self::Candidate2 => "candidate_2",
            Self::Candidate3 => "candidate_3",
        }
    }

    /// Parse [`Format::name`].
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|f| f.name() == name)
    }

    /// Messages in the set: 4, plus the extension for every Candidate. The
    /// three Candidates cost the same bytes; they differ only in what the
    /// extension declares.
    pub const fn messages(self) -> u32 {
        match self {
            Self::RemoteId => STANDARD_SET,
            _ => STANDARD_SET + 1,
        }
    }

    /// Messages that must be refreshed every Δt: Location, and the
    /// extension, which names that Location's timestamp.
    pub const fn messages_per_interval(self) -> u32 {
        match self {
            Self::RemoteId => PER_DT_STANDARD,
            _ => PER_DT_STANDARD + 1,
        }
    }
}

/// The Δt given is not a positive finite number of seconds.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("interval {interval_s} s is not a positive finite number")]
pub struct IntervalError {
    /// The value given.
    pub interval_s: f64,
}

/// LE 1M packet: 1 octet preamble + 4 AA + PDU + 3 CRC, 1 µs per bit
/// (Core v5.x Vol 6 Part B §2.1).
pub const fn airtime_le_1m_us(pdu_len: u32) -> u32 {
    (1 + 4 + pdu_len + 3) * 8
}

/// LE 2M packet: 2 octet preamble + 4 AA + PDU + 3 CRC, 0.5 µs per bit
/// (§2.1).
pub const fn airtime_le_2m_us(pdu_len: u32) -> u32 {
    (2 + 4 + pdu_len + 3) * 8 / 2
}

/// LE Coded S=8 packet (§2.2): 80 µs preamble; AA (32 bits), CI (2) and
/// TERM1 (3) at 8 µs/bit = 256 + 16 + 24 µs; PDU + CRC at 8 µs/bit × 8
/// bits; TERM2 3 bits = 24 µs. Total 400 + 64 · (PDU + 3) µs.
pub const fn airtime_le_coded_s8_us(pdu_len: u32) -> u32 {
    80 + 256 + 16 + 24 + (pdu_len + 3) * 8 * 8 + 24
}

/// 802.11b DSSS 1 Mb/s with the long PLCP preamble and header
/// (144 + 48 µs), then 8 µs per MPDU byte.
pub const fn airtime_dsss_1m_long_us(mpdu_len: u32) -> u32 {
    144 + 48 + 8 * mpdu_len
}

/// 802.11a/g OFDM at 6 Mb/s (24 data bits per 4 µs symbol): 16 µs
/// preamble + 4 µs SIGNAL + 4 µs × ⌈(16 SERVICE + 8·L + 6 tail) / 24⌉. On
/// 2.4 GHz (ERP-OFDM) add the 6 µs signal extension.
pub const fn airtime_ofdm_6m_us(mpdu_len: u32) -> u32 {
    20 + 4 * (16 + 8 * mpdu_len + 6).div_ceil(24)
}

/// Length of the Remote ID payload: counter + one message (BLE legacy) or
/// counter + pack of `messages`.
pub const fn payload_len(transport: Transport, messages: u32) -> u32 {
    match transport {
        Transport::BleLegacy => COUNTER_LEN + MESSAGE_LEN,
        _ => COUNTER_LEN + PACK_HEADER_LEN + MESSAGE_LEN * messages,
    }
}

/// ADV_EXT_IND PDU: header 2 + ext. header length/mode 1 + flags 1 +
/// ADI 2 + AuxPtr 3 (no AdvA: it travels in the AUX_ADV_IND).
pub const ADV_EXT_IND_PDU_LEN: u32 = BLE_PDU_HEADER_LEN + 1 + 1 + 2 + 3;

/// Bytes of the frame carrying Remote ID (BLE PDU with header, or 802.11
/// MPDU with FCS) for a set of `messages`.
pub const fn frame_len(transport: Transport, messages: u32) -> u32 {
    let payload = payload_len(transport, messages);
    match transport {
        // 2 + AdvA 6 + AdvData 31 (AD header 5 + counter + message).
        Transport::BleLegacy => BLE_PDU_HEADER_LEN + BLE_ADVA_LEN + BLE_AD_HEADER_LEN + payload,
        // 2 + ext. header length/mode 1 + flags 1 + AdvA 6 + ADI 2, then the AD.
        Transport::BleExtended { .. } => BLE_PDU_HEADER_LEN + 1 + 1 + BLE_ADVA_LEN + 2 + BLE_AD_HEADER_LEN + payload,
        // 24 MAC header + 12 fixed (TSF, interval, capability) + 3 (Supported
        // Rates or DS Parameter IE) + SSID IE + vendor IE (DD len FA0BBC 0D
        // counter pack) + 4 FCS.
        Transport::WifiBeacon => 24 + 12 + 3 + (2 + WIFI_BEACON_SSID_LEN) + (2 + 4) + payload + 4,
        // 24 MAC header + 6 (category, action, OUI, type) + SDA 13 (id, len 2,
        // service ID 6, instance, requestor, control, info length) + counter +
        // pack + SDEA 7 + 4 FCS.
        Transport::WifiNan => 24 + 6 + 13 + payload + 7 + 4,
    }
}

/// Frames needed for a full message set: one per message on BLE legacy,
/// one pack (up to 9 messages) otherwise.
pub const fn frames_per_set(transport: Transport, messages: u32) -> u32 {
    match transport {
        Transport::BleLegacy => messages,
        _ => messages.div_ceil(PACK_MAX_MESSAGES),
    }
}

/// Air time of one event (see the module docs) in µs; `None` for Wi-Fi
/// (see `spec/airtime.md` for 802.11 figures).
pub const fn event_airtime_us(transport: Transport, messages: u32) -> Option<u32> {
    let frame = frame_len(transport, messages);
    match transport {
        Transport::BleLegacy => Some(3 * airtime_le_1m_us(frame)),
        Transport::BleExtended { phy } => {
            let primary = match phy {
                BlePhy::Le1M | BlePhy::Le2M => airtime_le_1m_us(ADV_EXT_IND_PDU_LEN),
                BlePhy::LeCoded => airtime_le_coded_s8_us(ADV_EXT_IND_PDU_LEN),
            };
            let aux = match phy {
                BlePhy::Le1M => airtime_le_1m_us(frame),
                BlePhy::Le2M => airtime_le_2m_us(frame),
                BlePhy::LeCoded => airtime_le_coded_s8_us(frame),
            };
            Some(3 * primary + aux)
        }
        Transport::WifiBeacon | Transport::WifiNan => None,
    }
}

/// Link-layer bytes sent per event: the 3 primary-channel copies and, on
/// BLE extended, the ADV_EXT_IND PDUs too.
pub const fn event_len(transport: Transport, messages: u32) -> u32 {
    let frame = frame_len(transport, messages);
    match transport {
        Transport::BleLegacy => 3 * frame,
        Transport::BleExtended { .. } => 3 * ADV_EXT_IND_PDU_LEN + frame,
        Transport::WifiBeacon | Transport::WifiNan => frame,
    }
}

/// The cost of one format on one transport at one Δt.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Budget {
    /// Transport (and PHY).
    #[cfg_attr(feature = "serde", serde(flatten))]
    pub transport: Transport,
    /// Format.
    pub format: Format,
    /// Δt in seconds.
    pub interval_s: f64,
    /// Messages in the set.
    pub messages: u32,
    /// Frames for one full set.
    pub frames_per_set: u32,
    /// Bytes of one frame (BLE PDU incl. header; 802.11 MPDU incl. FCS).
    pub frame_bytes: u32,
    /// Link-layer bytes of one event (all channel copies, ADV_EXT_IND).
    pub event_bytes: u32,
    /// Events (= frames carrying Remote ID) per second.
    pub frames_per_second: f64,
    /// Link-layer bytes per second.
    pub bytes_per_second: f64,
    /// Air time of one event in µs (BLE only).
    pub airtime_us_per_frame: Option<u32>,
    /// Air time per second in µs (BLE only).
    pub airtime_us_per_second: Option<f64>,
    /// Air time per second / 1 s (BLE only). Above 1 the PHY cannot carry it.
    pub duty_cycle: Option<f64>,
}

/// Bytes, frames and air time of `format` on `transport` when Location is
/// refreshed every `interval_s` seconds (rates: see the module docs).
pub fn budget(transport: Transport, format: Format, interval_s: f64) -> Result<Budget, IntervalError> {
    if !interval_s.is_finite() || interval_s <= 0.0 {
        return Err(IntervalError { interval_s });
    }
    let messages = format.messages();
    let per_dt = 1.0 / interval_s;
    let frames_per_second = match transport {
        Transport::BleLegacy => {
            let fast = f64::from(format.messages_per_interval());
            let slow = f64::from(messages - format.messages_per_interval());
            // Static messages once per max(Δt, 1 s).
            fast * per_dt + slow * per_dt.min(1.0)
        }
        // One pack carries the whole set, every Δt.
        _ => f64::from(frames_per_set(transport, messages)) * per_dt,
    };
    let event_bytes = event_len(transport, messages);
    let airtime = event_airtime_us(transport, messages);
    let airtime_per_second = airtime.map(|a| f64::from(a) * frames_per_second);
    Ok(Budget {
        transport,
        format,
        interval_s,
        messages,
        frames_per_set: frames_per_set(transport, messages),
        frame_bytes: frame_len(transport, messages),
        event_bytes,
        frames_per_second,
        bytes_per_second: f64::from(event_bytes) * frames_per_second,
        airtime_us_per_frame: airtime,
        airtime_us_per_second: airtime_per_second,
        duty_cycle: airtime_per_second.map(|a| a / 1e6),
    })
}

/// The technologies of the paper's Table "WIRELESS TECHNOLOGIES FOR
/// UAV-TO-UAV COMMUNICATIONS".
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Technology {
    /// Bluetooth LE: 50 m, 100 Hz, 10 ms.
    BluetoothLe,
    /// Bluetooth (BR/EDR): 100 m, 100 Hz, 10 ms.
    Bluetooth,
    /// LoRa: 10 km, 0.2 Hz, 5 s.
    Lora,
    /// FLARM: 10 km, 0.33 Hz, 3 s.
    Flarm,
    /// Wi-Fi SSID: 1 km, 60 Hz, 16 ms.
    WifiSsid,
    /// 5G NR sidelink: 1 km, up to 1–8 kHz, 0.125–1 ms.
    NrSidelink,
}

impl Technology {
    /// The paper's rows, in its order.
    pub const ALL: [Self; 6] =
        [Self::BluetoothLe, Self::Bluetooth, Self::Lora, Self::Flarm, Self::WifiSsid, Self::NrSidelink];

    /// Name as in the paper.
    pub const fn name(self) -> &'static str {
        match self {
            Self::BluetoothLe => "Bluetooth LE",
            Self::Bluetooth => "Bluetooth",
            Self::Lora => "LoRa",
            Self::Flarm => "FLARM",
            Self::WifiSsid => "Wi-Fi SSID",
            Self::NrSidelink => "5G NR Sidelink",
        }
    }

    /// Range in metres, as in the paper.
    pub const fn range_m(self) -> u32 {
        match self {
            Self::BluetoothLe => 50,
            Self::Bluetooth => 100,
            Self::Lora | Self::Flarm => 10_000,
            Self::WifiSsid | Self::NrSidelink => 1_000,
        }
    }

    /// The paper's Δt_com: minimum update interval in seconds (for NR
    /// sidelink the lower end of 0.125–1 ms).
    pub const fn min_interval_s(self) -> f64 {
        match self {
            Self::BluetoothLe | Self::Bluetooth => 0.010,
            Self::Lora => 5.0,
            Self::Flarm => 3.0,
            Self::WifiSsid => 0.016,
            Self::NrSidelink => 0.000_125,
        }
    }
}

/// Whether `tech` sustains Location updates every `interval_s`: its
/// minimum update interval is at most Δt and, for Bluetooth LE, the air
/// time `format` needs on BLE legacy advertising (LE 1M) fits in the
/// channel (duty cycle ≤ 100 %). The duty test is necessary, not
/// sufficient: it ignores inter-frame spacing, advDelay and the 20 ms
/// minimum advertising interval per advertising set.
///
/// Takes `format` (unlike a bare `sustains(tech, dt)`) because the BLE air
/// time depends on the message set.
pub fn sustains(tech: Technology, format: Format, interval_s: f64) -> bool {
    if !interval_s.is_finite() || interval_s <= 0.0 || tech.min_interval_s() > interval_s {
        return false;
    }
    match tech {
        Technology::BluetoothLe => {
            budget(Transport::BleLegacy, format, interval_s).ok().and_then(|b| b.duty_cycle).is_some_and(|d| d <= 1.0)
        }
        _ => true,
    }
}

#[cfg(feature = "alloc")]
mod table {
    use super::*;
    use alloc::string::String;
    use core::fmt::Write;

    /// A text table of `budgets`, one line each.
    pub fn format_table(budgets: &[Budget]) -> String {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "{:>8} {:<12} {:<5} {:<11} {:>4} {:>6} {:>7} {:>7} {:>9} {:>10} {:>9} {:>7}",
            "dt_s",
            "transport",
            "phy",
            "format",
            "msgs",
            "frames",
            "frame_B",
            "event_B",
            "frames/s",
            "B/s",
            "air_us",
            "duty_%"
        );
        for b in budgets {
            let phy = match b.transport {
                Transport::WifiBeacon | Transport::WifiNan => "-",
                t => t.phy().map_or("-", BlePhy::name),
            };
            let _ = write!(
                s,
                "{:>8} {:<12} {:<5} {:<11} {:>4} {:>6} {:>7} {:>7} {:>9.1} {:>10.0}",
                b.interval_s,
                b.transport.name(),
                phy,
                b.format.name(),
                b.messages,
                b.frames_per_set,
                b.frame_bytes,
                b.event_bytes,
                b.frames_per_second,
                b.bytes_per_second,
            );
            match (b.airtime_us_per_frame, b.duty_cycle) {
                (Some(a), Some(d)) => {
                    let _ = writeln!(s, " {:>9} {:>7.2}", a, d * 100.0);
                }
                _ => {
                    let _ = writeln!(s, " {:>9} {:>7}", "-", "-");
                }
            }
        }
        s
    }

    /// Every transport × format at each Δt in `intervals_s`, as text. Δt
    /// values that are not positive and finite are skipped.
    pub fn sizes_table(intervals_s: &[f64]) -> String {
        let mut rows = alloc::vec::Vec::new();
        for &dt in intervals_s {
            for t in Transport::ALL {
                for f in Format::ALL {
                    if let Ok(b) = budget(t, f, dt) {
                        rows.push(b);
                    }
                }
            }
        }
        format_table(&rows)
    }

    /// The paper's technologies and whether each sustains each Δt with
    /// `format`.
    pub fn technologies_table(format: Format, intervals_s: &[f64]) -> String {
        let mut s = String::new();
        let _ = write!(s, "{:<15} {:>8} {:>10}", "technology", "range_m", "min_dt_s");
        for dt in intervals_s {
            let _ = write!(s, " {:>9}", dt);
        }
        let _ = writeln!(s);
        for t in Technology::ALL {
            let _ = write!(s, "{:<15} {:>8} {:>10}", t.name(), t.range_m(), t.min_interval_s());
            for &dt in intervals_s {
                let yes = if sustains(t, format, dt) { "yes" } else { "no" };
                let _ = write!(s, " {:>9}", yes);
            }
            let _ = writeln!(s);
        }
        s
    }
}

#[cfg(feature = "alloc")]
#[cfg_attr(docsrs, doc(cfg(feature = "alloc")))]
pub use table::{format_table, sizes_table, technologies_table};

#[cfg(test)]
mod tests {
    use super::*;

    const EXT_1M: Transport = Transport::BleExtended { phy: BlePhy::Le1M };
    const EXT_2M: Transport = Transport::BleExtended { phy: BlePhy::Le2M };
    const EXT_CODED: Transport = Transport::BleExtended { phy: BlePhy::LeCoded };

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-9 * b.abs().max(1.0)
    }

    #[test]
    fn phy_packet_times() {
        // Legacy ADV_NONCONN_IND: 2 header + 37 payload; (1+4+2+37+3)·8 = 376 µs.
        assert_eq!(airtime_le_1m_us(39), 376);
        // Same PDU on 2M: (2+4+39+3)·4 = 192 µs.
        assert_eq!(airtime_le_2m_us(39), 192);
        // Coded S=8: 80+256+16+24 + 42·64 + 24 = 400 + 2688 = 3088 µs.
        assert_eq!(airtime_le_coded_s8_us(39), 3088);
        // Core spec: uncoded packets take 44..=2128 µs (PDU 2..=258 on 1M).
        assert_eq!(airtime_le_1m_us(2), 80);
        assert_eq!(airtime_le_2m_us(2), 44);
        assert_eq!(airtime_le_1m_us(258), 2128);
        // 802.11: 169-byte MPDU at DSSS 1 Mb/s: 192 + 1352 = 1544 µs;
        // OFDM 6 Mb/s: ⌈(16+1352+6)/24⌉ = ⌈57.25⌉ = 58 symbols → 20 + 232 = 252 µs.
        assert_eq!(airtime_dsss_1m_long_us(169), 1544);
        assert_eq!(airtime_ofdm_6m_us(169), 252);
        // The other rows of spec/airtime.md §4.
        assert_eq!((airtime_dsss_1m_long_us(194), airtime_ofdm_6m_us(194)), (1744, 284));
        assert_eq!((airtime_dsss_1m_long_us(158), airtime_ofdm_6m_us(158)), (1456, 236));
        assert_eq!((airtime_dsss_1m_long_us(183), airtime_ofdm_6m_us(183)), (1656, 268));
        // 9-slot padded long-range event: 3 · 1168 + 400 + 64 · 249 = 19 840 µs.
        assert_eq!(
            3 * airtime_le_coded_s8_us(ADV_EXT_IND_PDU_LEN) + airtime_le_coded_s8_us(frame_len(EXT_CODED, 9)),
            19_840
        );
    }

    #[test]
    fn frame_sizes() {
        // BLE legacy: AdvData = 5 + 1 + 25 = 31 fills the legacy AdvData
        // exactly; PDU = 2 + 6 + 31 = 39 (length field 37).
        assert_eq!(frame_len(Transport::BleLegacy, 4), 39);
        assert_eq!(frame_len(Transport::BleLegacy, 5), 39);
        // AUX_ADV_IND: 2 + 10 + 5 + 1 + 3 + 25n = 21 + 25n: 121 / 146.
        assert_eq!(frame_len(EXT_1M, 4), 121);
        assert_eq!(frame_len(EXT_CODED, 5), 146);
        // The captured 9-slot padded pack: 21 + 225 = 246 = 2 + the 244 length field.
        assert_eq!(frame_len(EXT_CODED, 9), 246);
        // Beacon: 69 + 25n; odid_wifi_sample.pcap frame 3 (n = 1) is 90 bytes without FCS.
        assert_eq!(frame_len(Transport::WifiBeacon, 1), 90 + 4);
        assert_eq!(frame_len(Transport::WifiBeacon, 4), 169);
        // NAN SDF: 58 + 25n; the capture's NAN frames (n = 1) are 79 bytes without FCS.
        assert_eq!(frame_len(Transport::WifiNan, 1), 79 + 4);
        assert_eq!(frame_len(Transport::WifiNan, 5), 183);
        // TRANSPORTS.md: beacon vendor IE len = 3 + 1 + 1 + (3 + 25n) = 33 for n = 1.
        assert_eq!(4 + payload_len(Transport::WifiBeacon, 1), 33);
        assert_eq!(ADV_EXT_IND_PDU_LEN, 9);
    }

    #[test]
    fn candidates_cost_the_same() {
        for t in Transport::ALL {
            let c1 = budget(t, Format::Candidate1, 0.1).unwrap();
            for f in [Format::Candidate2, Format::Candidate3] {
                let c = budget(t, f, 0.1).unwrap();
                assert_eq!(c.frame_bytes, c1.frame_bytes);
                assert_eq!(c.bytes_per_second, c1.bytes_per_second);
                assert_eq!(c.duty_cycle, c1.duty_cycle);
            }
        }
    }

    #[test]
    fn ble_legacy_budget() {
        // Δt = 1 s: 4 adverts/s, 4 · 1128 µs = 4512 µs → 0.4512 %.
        let b = budget(Transport::BleLegacy, Format::RemoteId, 1.0).unwrap();
        assert_eq!(b.frames_per_set, 4);
        assert_eq!(b.airtime_us_per_frame, Some(1128));
        assert!(close(b.frames_per_second, 4.0));
        assert!(close(b.duty_cycle.unwrap(), 0.004512));
        assert!(close(b.bytes_per_second, 4.0 * 117.0));
        // Δt = 20 ms, Candidate: Location + extension 50/s each, 3 static 1/s
        // → 103 adverts/s · 1128 µs = 116 184 µs → 11.6184 %.
        let b = budget(Transport::BleLegacy, Format::Candidate2, 0.02).unwrap();
        assert!(close(b.frames_per_second, 103.0));
        assert!(close(b.duty_cycle.unwrap(), 0.116184));
        // Δt = 5 s: everything once per 5 s → 5 / 5 = 1 advert/s.
        let b = budget(Transport::BleLegacy, Format::Candidate1, 5.0).unwrap();
        assert!(close(b.frames_per_second, 1.0));
    }

    #[test]
    fn ble_extended_budget() {
        // 1M: 3 · 136 (ADV_EXT_IND 9 B) + (8 + 121)·8 = 408 + 1032 = 1440 µs.
        let b = budget(EXT_1M, Format::RemoteId, 1.0).unwrap();
        assert_eq!(b.frames_per_set, 1);
        assert_eq!(b.airtime_us_per_frame, Some(1440));
        assert_eq!(b.event_bytes, 27 + 121);
        // 2M aux: (9 + 146)·4 = 620; + 408 = 1028 µs.
        let b = budget(EXT_2M, Format::Candidate3, 1.0).unwrap();
        assert_eq!(b.airtime_us_per_frame, Some(1028));
        // Coded: 3 · (400 + 64·12) + 400 + 64·149 = 3504 + 9936 = 13 440 µs.
        let b = budget(EXT_CODED, Format::Candidate1, 0.02).unwrap();
        assert_eq!(b.airtime_us_per_frame, Some(13_440));
        // 50 events/s · 13 440 µs = 0.672 s/s.
        assert!(close(b.duty_cycle.unwrap(), 0.672));
        // At 10 ms the long-range PHY cannot carry a Candidate: 134.4 %.
        let b = budget(EXT_CODED, Format::Candidate1, 0.01).unwrap();
        assert!(close(b.duty_cycle.unwrap(), 1.344));
    }

    #[test]
    fn wifi_budget_has_bytes_only() {
        let b = budget(Transport::WifiNan, Format::Candidate2, 0.1).unwrap();
        assert_eq!(b.frame_bytes, 183);
        assert!(close(b.bytes_per_second, 1830.0));
        assert_eq!(b.duty_cycle, None);
    }

    #[test]
    fn bad_intervals() {
        for dt in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert!(budget(Transport::BleLegacy, Format::RemoteId, dt).is_err());
            assert!(!sustains(Technology::NrSidelink, Format::RemoteId, dt));
        }
    }

    #[test]
    fn paper_technologies() {
        use Technology::*;
        let f = Format::Candidate2;
        assert!(sustains(BluetoothLe, f, 0.01)); // 203 · 1128 µs = 22.9 %
        assert!(!sustains(BluetoothLe, f, 0.005));
        assert!(sustains(Bluetooth, f, 0.02));
        assert!(!sustains(Lora, f, 1.0));
        assert!(sustains(Lora, f, 5.0));
        assert!(!sustains(Flarm, f, 1.0));
        assert!(sustains(Flarm, f, 3.0));
        assert!(sustains(WifiSsid, f, 0.1));
        assert!(!sustains(WifiSsid, f, 0.01));
        assert!(sustains(WifiSsid, f, 0.016));
        assert!(sustains(NrSidelink, f, 0.000_125));
        assert!(!sustains(NrSidelink, f, 0.0001));
    }

    #[test]
    fn names_round_trip() {
        for t in Transport::ALL {
            assert_eq!(Transport::from_name(t.name(), t.phy().map(BlePhy::name)), Some(t));
        }
        assert_eq!(Transport::from_name("ble_legacy", Some("coded")), None);
        assert_eq!(Transport::from_name("wifi_nan", Some("1m")), None);
        assert_eq!(Transport::from_name("ble_extended", None), Some(EXT_1M));
        for f in Format::ALL {
            assert_eq!(Format::from_name(f.name()), Some(f));
        }
    }

    #[cfg(feature = "alloc")]
    #[test]
    fn table_text() {
        let t = sizes_table(&[1.0, f64::NAN]);
        assert_eq!(t.lines().count(), 1 + 6 * 4);
        assert!(t.contains("ble_legacy"));
        let t = technologies_table(Format::Candidate1, &[1.0, 0.02]);
        assert_eq!(t.lines().count(), 7);
    }

    #[cfg(feature = "serde")]
    #[test]
    fn budget_json() {
        let b = budget(EXT_CODED, Format::Candidate3, 1.0).unwrap();
        let v = serde_json::to_value(b).unwrap();
        assert_eq!(v["transport"], "ble_extended");
        assert_eq!(v["phy"], "coded");
        assert_eq!(v["format"], "candidate_3");
        let w = serde_json::to_value(budget(Transport::WifiBeacon, Format::RemoteId, 1.0).unwrap()).unwrap();
        assert_eq!(w["transport"], "wifi_beacon");
        assert!(w["duty_cycle"].is_null());
        let back: Budget = serde_json::from_value(v).unwrap();
        assert_eq!(back, b);
    }
}
