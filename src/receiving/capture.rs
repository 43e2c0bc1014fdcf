// Why one file of ~950 lines: one reader for pcap and pcapng, which share the record loop, the
// link-type dispatch and the no-read-ahead contract; about 870 lines are code and its docs.
//! Remote ID frames out of capture files: pcap and pcapng (feature `capture`).
//!
//! [`CaptureReader`] reads a capture made by Wireshark, tcpdump, the nRF
//! Sniffer for Bluetooth LE or any libpcap tool, one packet at a time, and
//! hands every packet back as a [`CapturedFrame`]: its frame number, its
//! timestamp, its link type, its bytes and what [`sniffer::parse_remote_id`]
//! found in it.
//!
//! ```no_run
//! use ridx::capture::CaptureReader;
//!
//! let mut reader = CaptureReader::open("drone.pcapng")?;
//! for packet in &mut reader {
//!     let packet = packet?;
//!     if let Some(frame) = packet.remote_id() {
//!         println!("frame {} {} counter {}", packet.frame, frame.transport, frame.counter);
//!     }
//! }
//! eprintln!("{}", reader.stats());
//! # Ok::<(), ridx::capture::CaptureError>(())
//! ```
//!
//! # Formats
//!
//! The file format is told by its first four bytes: the four pcap magics
//! (µs or ns, either byte order), the pcapng Section Header Block type
//! `0A 0D 0D 0A`, or `btsn` of the btsnoop identification (Android's HCI
//! snoop log, `btmon -w`: [`btsnoop`], whose records are handed on as the
//! pcap link types 201 and 254, and whose HCI advertising reports give the
//! RSSI, [`RemoteIdInfo::rssi_dbm`]). The records are delimited and decoded by the `pcap-file`
//! crate's parsers; this module only feeds them bytes, so the memory it
//! holds is one fixed read buffer plus each packet's own bytes.
//!
//! | record | link type | timestamp |
//! |---|---|---|
//! | pcap record | global header | `ts_sec` + `ts_frac` (µs or ns by magic) |
//! | pcapng Enhanced Packet Block | its interface's IDB | 64-bit count of the IDB's `if_tsresol` units (default µs, `2^-n` when bit 7 is set), plus `if_tsoffset` |
//! | pcapng (obsolete) Packet Block | its interface's IDB | as above |
//! | pcapng Simple Packet Block | interface 0 | none (`time` is `None`) |
//!
//! # Frame numbers
//!
//! Frames are numbered from 1 as Wireshark numbers them: every packet record
//! counts (pcap records; pcapng EPB, SPB and PB), Remote ID or not, and so
//! does a record this module refuses ([`CaptureError::PacketTooLarge`],
//! [`CaptureError::UnknownInterface`], [`CaptureError::BadRecord`]).
//!
//! # Errors
//!
//! A record that can be skipped (its bytes are delimited, but its content is
//! refused) is reported as an `Err` and reading goes on. An error that leaves
//! no way to find the next record ([`CaptureError::is_fatal`]: I/O, a
//! truncated file, a record whose length field is unusable) is reported once
//! and ends the iteration. Nothing panics, whatever the bytes.
//!
//! Packets larger than [`MAX_PACKET_SIZE`] (64 KiB) are refused with
//! [`CaptureError::PacketTooLarge`]: no Remote ID frame comes near that size
//! (the largest, a BLE extended advertisement, is under 270 bytes), and the
//! bound keeps the reader's memory fixed on any input.
//!
//! # Frame check
//!
//! A frame whose BLE CRC-24 or 802.11 FCS fails is still handed back, with
//! [`RemoteIdFrame::crc_ok`] `Some(false)`; it is up to the caller not to
//! believe it (the tracker ignores such frames). [`CaptureStats`] counts them.

use std::collections::BTreeMap;
use std::io::Read;
use std::path::Path;
use std::string::{String, ToString};
use std::vec::Vec;

use pcap_file::pcap::PcapParser;
use pcap_file::pcapng::blocks::interface_description::InterfaceDescriptionOption;
use pcap_file::pcapng::{Block, PcapNgParser};
use pcap_file::{Endianness, PcapError, TsResolution};

use super::btsnoop;
use crate::transport::sniffer::{self, LinkType};
use crate::transport::{BlePhy, RemoteIdFrame, Transport, TransportError};
use crate::transport::{hci, radiotap, wifi};

/// The largest packet accepted, in bytes (64 KiB).
pub const MAX_PACKET_SIZE: usize = 64 * 1024;

/// The largest record the reader buffers: a packet of [`MAX_PACKET_SIZE`]
/// plus room for the record header, padding and pcapng options.
const MAX_RECORD_SIZE: usize = MAX_PACKET_SIZE + 4096;

/// Bytes asked of the source per read.
const READ_CHUNK: usize = 64 * 1024;

/// pcapng block types that hold a packet (pcapng draft, section 11.1).
const PACKET_BLOCK: u32 = 0x0000_0002;
const SIMPLE_PACKET_BLOCK: u32 = 0x0000_0003;
const ENHANCED_PACKET_BLOCK: u32 = 0x0000_0006;
const SECTION_HEADER_BLOCK: u32 = 0x0A0D_0D0A;
const INTERFACE_DESCRIPTION_BLOCK: u32 = 0x0000_0001;

/// What went wrong while reading a capture.
#[non_exhaustive]
#[derive(Debug, thiserror::Error)]
pub enum CaptureError {
    /// The source could not be read.
    #[error("cannot read the capture: {0}")]
    Io(#[from] std::io::Error),
    /// The first four bytes are neither a pcap magic, a pcapng section header nor btsnoop's.
    #[error("not a pcap, pcapng or btsnoop file (it starts with {magic:02x?})")]
    UnknownFormat {
        /// The first bytes of the file (fewer than four if it is that short).
        magic: Vec<u8>,
    },
    /// The file ends inside a record.
    #[error("the capture ends inside a record ({have} bytes left over)")]
    Truncated {
        /// Bytes after the last complete record.
        have: usize,
    },
    /// A packet (or a record that must hold one) is larger than [`MAX_PACKET_SIZE`].
    #[error("frame {frame}: a record of {len} bytes is larger than the {max}-byte limit")]
    PacketTooLarge {
        /// The frame number the record has.
        frame: u64,
        /// Its length (the packet's captured length, or the record's length field).
        len: u64,
        /// The limit.
        max: usize,
    },
    /// A pcapng packet names an interface that no Interface Description Block described.
    #[error("frame {frame}: interface {interface} was never described")]
    UnknownInterface {
        /// The frame number.
        frame: u64,
        /// The interface ID in the packet block.
        interface: u32,
    },
    /// A packet record whose content is refused; it is skipped.
    #[error("frame {frame}: bad {format} packet record: {reason}")]
    BadRecord {
        /// "pcap" or "pcapng".
        format: &'static str,
        /// The frame number.
        frame: u64,
        /// What the parser said.
        reason: String,
    },
    /// A file header or a record the reader cannot delimit: reading stops.
    #[error("bad {format} file at byte {offset}: {reason}")]
    Malformed {
        /// "pcap", "pcapng" or "btsnoop".
        format: &'static str,
        /// Offset of the record in the file.
        offset: u64,
        /// What the parser said.
        reason: String,
    },
}

impl CaptureError {
    /// True when reading cannot go on after this error.
    pub fn is_fatal(&self) -> bool {
        match self {
            CaptureError::Io(_)
            | CaptureError::UnknownFormat { .. }
            | CaptureError::Truncated { .. }
            | CaptureError::Malformed { .. } => true,
            // A record too large to buffer has no end the reader can find;
            // one that was buffered whole (BadRecord-like) is skipped.
            CaptureError::PacketTooLarge { len, .. } => *len > MAX_RECORD_SIZE as u64,
            CaptureError::UnknownInterface { .. } | CaptureError::BadRecord { .. } => false,
        }
    }
}

/// The Remote ID part of a captured packet: [`RemoteIdFrame`] without the
/// borrow (the payload is a range of [`CapturedFrame::data`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RemoteIdInfo {
    /// The transport.
    pub transport: Transport,
    /// The transmitter address, display order.
    pub address: [u8; 6],
    /// The message counter byte.
    pub counter: u8,
    /// The BLE PHY, when known.
    pub phy: Option<BlePhy>,
    /// Whether the CRC / FCS passed; None when the frame had none.
    pub crc_ok: Option<bool>,
    /// Wi-Fi: the management frame the vendor IE came in (beacon, probe
    /// response, …); None for BLE and NAN.
    pub wifi_subtype: Option<wifi::ManagementSubtype>,
    /// The RSSI in dBm, when the capture records it (HCI advertising reports).
    pub rssi_dbm: Option<i8>,
    payload_start: usize,
    payload_len: usize,
}

/// What the transport parsers made of a packet.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// A Remote ID frame (possibly with a failed CRC: see [`RemoteIdInfo::crc_ok`]).
    RemoteId(RemoteIdInfo),
    /// A well-formed frame without Remote ID.
    NoRemoteId,
    /// A link type [`sniffer::parse_remote_id`] does not read.
    UnknownLinkType,
    /// The frame is truncated or a length field in it lies.
    Malformed(TransportError),
}

/// One packet of a capture, with its own bytes.
#[derive(Debug, Clone, PartialEq)]
pub struct CapturedFrame {
    /// Frame number, from 1, counting every packet record.
    pub frame: u64,
    /// Seconds since the Unix epoch (or whatever the capture's clock counts),
    /// None for a pcapng Simple Packet Block.
    pub time: Option<f64>,
    /// The pcap link type (LINKTYPE_*): 127 radiotap, 105 802.11, 272 nRF
    /// Sniffer, 256 BLE LL with PHDR, 251 BLE LL, or any other.
    pub link_type: u32,
    /// The packet's length on the wire, as the capture records it.
    pub original_len: u32,
    /// The captured bytes.
    pub data: Vec<u8>,
    /// What [`sniffer::parse_remote_id`] found.
    pub outcome: Outcome,
    /// Wi-Fi: a French or DJI vendor IE in the frame, beside or without
    /// F3411 ([`wifi::find_vendor_broadcast`]).
    pub vendor: Option<VendorInfo>,
}

/// A French or DJI vendor IE of a captured frame: [`wifi::VendorBroadcast`]
/// without the borrow.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct VendorInfo {
    /// French or DJI.
    pub format: wifi::VendorFormat,
    /// The transmitter (A2).
    pub address: [u8; 6],
    /// The management frame it came in.
    pub subtype: wifi::ManagementSubtype,
    /// Whether the FCS passed, when the capture kept it.
    pub crc_ok: Option<bool>,
    body_start: usize,
    body_len: usize,
}

impl CapturedFrame {
    /// Builds a frame from its bytes, running the transport parsers.
    pub fn new(frame: u64, time: Option<f64>, link_type: u32, original_len: u32, data: Vec<u8>) -> Self {
        let outcome = classify(link_type, &data);
        let vendor = find_vendor(link_type, &data);
        CapturedFrame { frame, time, link_type, original_len, data, outcome, vendor }
    }

    /// The Remote ID frame, borrowing the payload from [`CapturedFrame::data`].
    pub fn remote_id(&self) -> Option<RemoteIdFrame<'_>> {
        match self.outcome {
            Outcome::RemoteId(info) => {
                let payload = self.data.get(info.payload_start..info.payload_start + info.payload_len)?;
                Some(RemoteIdFrame {
                    transport: info.transport,
                    address: info.address,
                    counter: info.counter,
                    payload,
                    phy: info.phy,
                    crc_ok: info.crc_ok,
                })
            }
            _ => None,
        }
    }
}

impl CapturedFrame {
    /// The French or DJI vendor IE, borrowing its body from [`CapturedFrame::data`].
    pub fn vendor_broadcast(&self) -> Option<wifi::VendorBroadcast<'_>> {
        let info = self.vendor?;
        let body = self.data.get(info.body_start..info.body_start + info.body_len)?;
        Some(wifi::VendorBroadcast { format: info.format, address: info.address, subtype: info.subtype, body })
    }
}

fn find_vendor(link_type: u32, data: &[u8]) -> Option<VendorInfo> {
    let (ieee80211, crc_ok) = match LinkType::from_u32(link_type)? {
        LinkType::Ieee80211 => (data, None),
        LinkType::Ieee80211Radiotap => {
            let (info, frame) = radiotap::parse(data).ok()?;
            (frame, info.fcs_ok)
        }
        _ => return None,
    };
    let found = wifi::find_vendor_broadcast(ieee80211).ok()??;
    let body_start = (found.body.as_ptr() as usize).wrapping_sub(data.as_ptr() as usize);
    if data.get(body_start..body_start + found.body.len()) != Some(found.body) {
        return None;
    }
    Some(VendorInfo {
        format: found.format,
        address: found.address,
        subtype: found.subtype,
        crc_ok,
        body_start,
        body_len: found.body.len(),
    })
}

fn classify(link_type: u32, data: &[u8]) -> Outcome {
    let Some(link) = LinkType::from_u32(link_type) else {
        return Outcome::UnknownLinkType;
    };
    match sniffer::parse_remote_id(link, data) {
        Ok(Some(frame)) => {
            // The payload is a subslice of `data`: its offset is the distance
            // between the two starts (no unsafe code needed to compute it).
            let payload_start = (frame.payload.as_ptr() as usize).wrapping_sub(data.as_ptr() as usize);
            if data.get(payload_start..payload_start + frame.payload.len()) != Some(frame.payload) {
                return Outcome::Malformed(TransportError::UnsupportedValue { field: "payload offset", value: 0 });
            }
            Outcome::RemoteId(RemoteIdInfo {
                transport: frame.transport,
                address: frame.address,
                counter: frame.counter,
                phy: frame.phy,
                crc_ok: frame.crc_ok,
                wifi_subtype: (frame.transport == Transport::WifiBeacon)
                    .then(|| ieee80211_subtype(link, data))
                    .flatten(),
                rssi_dbm: rssi_of(link, data),
                payload_start,
                payload_len: frame.payload.len(),
            })
        }
        Ok(None) => Outcome::NoRemoteId,
        Err(e) => Outcome::Malformed(e),
    }
}

/// The management subtype of an 802.11 packet, behind its radiotap header if any.
fn ieee80211_subtype(link: LinkType, data: &[u8]) -> Option<wifi::ManagementSubtype> {
    match link {
        LinkType::Ieee80211 => wifi::management_subtype(data),
        LinkType::Ieee80211Radiotap => wifi::management_subtype(radiotap::parse(data).ok()?.1),
        _ => None,
    }
}

/// The RSSI a capture records with the packet: the HCI report's.
fn rssi_of(link: LinkType, data: &[u8]) -> Option<i8> {
    let report = match link {
        LinkType::BluetoothHciH4WithPhdr => hci::parse_h4_with_phdr(data),
        LinkType::BluetoothLinuxMonitor => hci::parse_linux_monitor(data),
        _ => return None,
    };
    report.ok().flatten()?.rssi_dbm
}

/// Counts kept while reading, for a summary.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct CaptureStats {
    /// Packet records seen (the last frame number).
    pub packets: u64,
    /// Packets with a Remote ID frame whose check passed or was absent.
    pub remote_id: u64,
    /// Remote ID frames whose CRC / FCS failed.
    pub bad_crc: u64,
    /// Well-formed packets without Remote ID.
    pub no_remote_id: u64,
    /// Packets the transport parsers refused (truncated, lying lengths).
    pub malformed: u64,
    /// Packets of link types the parsers do not read, by link type.
    pub unknown_link_types: BTreeMap<u32, u64>,
    /// Records refused by the reader (too large, unknown interface, bad record).
    pub record_errors: u64,
}

impl CaptureStats {
    fn count(&mut self, frame: &CapturedFrame) {
        match frame.outcome {
            Outcome::RemoteId(RemoteIdInfo { crc_ok: Some(false), .. }) => self.bad_crc += 1,
            Outcome::RemoteId(_) => self.remote_id += 1,
            Outcome::NoRemoteId => self.no_remote_id += 1,
            Outcome::Malformed(_) => self.malformed += 1,
            Outcome::UnknownLinkType => *self.unknown_link_types.entry(frame.link_type).or_default() += 1,
        }
    }

    /// Packets of unknown link types, all types together.
    pub fn unknown_link_type(&self) -> u64 {
        self.unknown_link_types.values().sum()
    }
}

impl core::fmt::Display for CaptureStats {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(
            f,
            "{} packets: {} Remote ID, {} with a bad CRC, {} other, {} malformed, {} refused records",
            self.packets, self.remote_id, self.bad_crc, self.no_remote_id, self.malformed, self.record_errors
        )?;
        if !self.unknown_link_types.is_empty() {
            f.write_str(", unknown link types:")?;
            for (link_type, count) in &self.unknown_link_types {
                write!(f, " {link_type} ({count})")?;
            }
        }
        Ok(())
    }
}

/// How one pcapng interface stamps and frames its packets.
#[derive(Debug, Clone, Copy)]
struct Interface {
    link_type: u32,
    /// `if_tsresol`: units per second.
    resolution: Resolution,
    /// `if_tsoffset`, seconds.
    offset_s: u64,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Resolution {
    /// 10^n units per second that fit a u64 (n ≤ 19).
    Integer(u64),
    /// Any other resolution, as a float.
    Float(f64),
}

impl Resolution {
    /// pcapng `if_tsresol`: bit 7 clear, 10^-n s; set, 2^-n s.
    fn from_tsresol(code: u8) -> Self {
        let exponent = u32::from(code & 0x7F);
        let integer = if code & 0x80 == 0 {
            10u64.checked_pow(exponent)
        } else {
            1u64.checked_shl(exponent).filter(|_| exponent < 64)
        };
        match integer {
            Some(units) => Resolution::Integer(units),
            None if code & 0x80 == 0 => Resolution::Float(10f64.powi(exponent as i32)),
            None => Resolution::Float(2f64.powi(exponent as i32)),
        }
    }

    /// Seconds for `raw` units, keeping the sub-second part exact where it can.
    fn seconds(self, raw: u64) -> f64 {
        match self {
            Resolution::Integer(units) => (raw / units) as f64 + (raw % units) as f64 / units as f64,
            Resolution::Float(units) => raw as f64 / units,
        }
    }
}

enum Format {
    Pcap { parser: PcapParser, link_type: u32, nanoseconds: bool },
    PcapNg { parser: PcapNgParser, interfaces: Vec<Interface> },
    Btsnoop { datalink: btsnoop::Datalink },
}

impl Format {
    fn name(&self) -> &'static str {
        match self {
            Format::Pcap { .. } => "pcap",
            Format::PcapNg { .. } => "pcapng",
            Format::Btsnoop { .. } => "btsnoop",
        }
    }
}

/// What one record turned out to be.
enum Record {
    /// A packet: interface link type and time resolved.
    Packet { time: Option<f64>, link_type: u32, original_len: u32, data: Vec<u8> },
    /// A packet record that is refused (it still takes a frame number).
    Refused(CaptureError),
    /// A record without a packet (section header, interface description, statistics, …).
    NoPacket,
}

/// Reads a pcap or pcapng capture; an iterator of packets.
///
/// ```
/// use ridx::capture::CaptureReader;
/// use ridx::transport::ble;
/// use ridx::{Location, Message};
///
/// // A pcap file (link type 251, BLE link layer) of one legacy advertisement.
/// let message = Message::from(Location::default()).encode();
/// let mut air = [0u8; 64];
/// let n = ble::build_legacy([0xC0, 1, 2, 3, 4, 5], 7, &message, &mut air)?;
/// let mut file = Vec::new();
/// file.extend(0xA1B2_C3D4u32.to_le_bytes());
/// file.extend([2u16, 4].iter().flat_map(|v| v.to_le_bytes()));
/// file.extend([0u32, 0, 65535, 251].iter().flat_map(|v| v.to_le_bytes()));
/// file.extend([1_700_000_000u32, 0, n as u32, n as u32].iter().flat_map(|v| v.to_le_bytes()));
/// file.extend_from_slice(&air[..n]);
///
/// let mut reader = CaptureReader::from_reader(&file[..])?;
/// let frame = reader.next().expect("one packet")?;
/// assert_eq!((frame.link_type, frame.time), (251, Some(1_700_000_000.0)));
/// let remote_id = frame.remote_id().expect("a Remote ID frame");
/// assert_eq!((remote_id.counter, remote_id.payload), (7, &message[..]));
/// assert!(reader.next().is_none());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub struct CaptureReader<R> {
    source: R,
    buffer: Vec<u8>,
    start: usize,
    end: usize,
    eof: bool,
    done: bool,
    /// File offset of `buffer[start]`.
    offset: u64,
    format: Format,
    frame: u64,
    stats: CaptureStats,
}

impl<R> core::fmt::Debug for CaptureReader<R> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("CaptureReader")
            .field("format", &self.format.name())
            .field("offset", &self.offset)
            .field("frame", &self.frame)
            .finish_non_exhaustive()
    }
}

impl CaptureReader<std::fs::File> {
    /// Opens a capture file.
    pub fn open(path: impl AsRef<Path>) -> Result<Self, CaptureError> {
        Self::from_reader(std::fs::File::open(path)?)
    }
}

impl<R: Read> CaptureReader<R> {
    /// Reads the file header from `source` and gets ready to read packets.
    /// The reader buffers by itself: a plain `File` is fine.
    pub fn from_reader(source: R) -> Result<Self, CaptureError> {
        let mut reader = CaptureReader {
            source,
            buffer: std::vec![0; MAX_RECORD_SIZE + READ_CHUNK],
            start: 0,
            end: 0,
            eof: false,
            done: false,
            offset: 0,
            // Replaced below once the magic is known.
            format: Format::Pcap { parser: placeholder_pcap_parser(), link_type: 0, nanoseconds: false },
            frame: 0,
            stats: CaptureStats::default(),
        };
        while reader.end < 4 && !reader.eof {
            reader.fill()?;
        }
        let magic = reader.buffer.get(..reader.end.min(4)).unwrap_or(&[]).to_vec();
        reader.format = match magic.as_slice() {
            [0xD4, 0xC3, 0xB2, 0xA1]
            | [0xA1, 0xB2, 0xC3, 0xD4]
            | [0x4D, 0x3C, 0xB2, 0xA1]
            | [0xA1, 0xB2, 0x3C, 0x4D] => {
                let parser = reader.parse_header(PcapParser::new, "pcap")?;
                let header = parser.header();
                Format::Pcap {
                    link_type: u32::from(header.datalink),
                    nanoseconds: header.ts_resolution == TsResolution::NanoSecond,
                    parser,
                }
            }
            [0x0A, 0x0D, 0x0D, 0x0A] => {
                let parser = reader.parse_header(PcapNgParser::new, "pcapng")?;
                Format::PcapNg { parser, interfaces: Vec::new() }
            }
            // The first four bytes of btsnoop's "btsnoop\0".
            [b'b', b't', b's', b'n'] => {
                let header = reader.parse_header(btsnoop::parse_header, "btsnoop")?;
                Format::Btsnoop { datalink: header.datalink }
            }
            _ => return Err(CaptureError::UnknownFormat { magic }),
        };
        Ok(reader)
    }

    /// The counts so far.
    pub fn stats(&self) -> &CaptureStats {
        &self.stats
    }

    /// Bytes of the source consumed so far (for a progress bar).
    pub fn bytes_read(&self) -> u64 {
        self.offset
    }

    /// "pcap", "pcapng" or "btsnoop".
    pub fn format(&self) -> &'static str {
        self.format.name()
    }

    /// Reads more bytes into the buffer, after moving what is left to its start.
    fn fill(&mut self) -> Result<(), CaptureError> {
        if self.start > 0 {
            self.buffer.copy_within(self.start..self.end, 0);
            self.end -= self.start;
            self.start = 0;
        }
        let free = self.buffer.get_mut(self.end..).unwrap_or(&mut []);
        if free.is_empty() {
            return Ok(());
        }
        loop {
            match self.source.read(free) {
                Ok(0) => {
                    self.eof = true;
                    return Ok(());
                }
                Ok(n) => {
                    self.end += n;
                    return Ok(());
                }
                Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
                Err(e) => return Err(CaptureError::Io(e)),
            }
        }
    }

    /// Parses the file header with `parse`, reading until it is complete.
    fn parse_header<P>(
        &mut self,
        parse: impl Fn(&[u8]) -> Result<(&[u8], P), PcapError>,
        format: &'static str,
    ) -> Result<P, CaptureError> {
        loop {
            let available = self.buffer.get(self.start..self.end).unwrap_or(&[]);
            match parse(available) {
                Ok((rest, parser)) => {
                    let used = available.len() - rest.len();
                    self.start += used;
                    self.offset += used as u64;
                    return Ok(parser);
                }
                Err(PcapError::IncompleteBuffer) if !self.eof && available.len() < MAX_RECORD_SIZE => self.fill()?,
                Err(PcapError::IncompleteBuffer) if self.eof => {
                    return Err(CaptureError::Truncated { have: available.len() });
                }
                Err(e) => {
                    return Err(CaptureError::Malformed { format, offset: self.offset, reason: e.to_string() });
                }
            }
        }
    }

    /// The next record, or None at the end of the file.
    fn next_record(&mut self) -> Option<Result<Record, CaptureError>> {
        loop {
            let available = self.buffer.get(self.start..self.end).unwrap_or(&[]);
            if available.is_empty() && self.eof {
                return None;
            }
            let frame = self.frame + 1;
            match parse_record(&mut self.format, available, frame) {
                Ok((used, record)) => {
                    self.start += used;
                    self.offset += used as u64;
                    return Some(Ok(record));
                }
                Err(PcapError::IncompleteBuffer) => {
                    if available.len() >= MAX_RECORD_SIZE {
                        let len = declared_length(&self.format, available);
                        self.frame += u64::from(self.is_packet_record(available));
                        return Some(Err(CaptureError::PacketTooLarge { frame, len, max: MAX_PACKET_SIZE }));
                    }
                    if self.eof {
                        return Some(Err(CaptureError::Truncated { have: available.len() }));
                    }
                    if let Err(e) = self.fill() {
                        return Some(Err(e));
                    }
                }
                Err(e) => {
                    let format = self.format.name();
                    return Some(Err(CaptureError::Malformed { format, offset: self.offset, reason: e.to_string() }));
                }
            }
        }
    }

    /// Whether the record at the start of `bytes` holds a packet.
    fn is_packet_record(&self, bytes: &[u8]) -> bool {
        match &self.format {
            Format::Pcap { .. } | Format::Btsnoop { .. } => true,
            Format::PcapNg { parser, .. } => {
                let block_type = read_u32(bytes, 0, parser.section().endianness).unwrap_or(0);
                matches!(block_type, PACKET_BLOCK | SIMPLE_PACKET_BLOCK | ENHANCED_PACKET_BLOCK)
            }
        }
    }
}

impl<R: Read> Iterator for CaptureReader<R> {
    type Item = Result<CapturedFrame, CaptureError>;

    fn next(&mut self) -> Option<Self::Item> {
        while !self.done {
            let record = match self.next_record() {
                None => {
                    self.done = true;
                    return None;
                }
                Some(Err(e)) => {
                    self.done |= e.is_fatal();
                    self.stats.record_errors += 1;
                    self.stats.packets = self.frame;
                    return Some(Err(e));
                }
                Some(Ok(record)) => record,
            };
            match record {
                Record::NoPacket => continue,
                Record::Refused(e) => {
                    self.frame += 1;
                    self.stats.packets = self.frame;
                    self.stats.record_errors += 1;
                    return Some(Err(e));
                }
                Record::Packet { time, link_type, original_len, data } => {
                    self.frame += 1;
                    self.stats.packets = self.frame;
                    let frame = CapturedFrame::new(self.frame, time, link_type, original_len, data);
                    self.stats.count(&frame);
                    return Some(Ok(frame));
                }
            }
        }
        None
    }
}

impl<R: Read> core::iter::FusedIterator for CaptureReader<R> {}

/// A parser for the placeholder format, never used to parse: the real one
/// replaces it before `from_reader` returns.
fn placeholder_pcap_parser() -> PcapParser {
    const HEADER: [u8; 24] = [0xD4, 0xC3, 0xB2, 0xA1, 2, 0, 4, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0xFF, 0xFF, 0, 0, 0, 0, 0, 0];
    match PcapParser::new(&HEADER) {
        Ok((_, parser)) => parser,
        // A valid 24-byte header always parses.
        Err(_) => unreachable!("the placeholder pcap header is valid"),
    }
}

fn read_u32(bytes: &[u8], at: usize, endianness: Endianness) -> Option<u32> {
    let raw: [u8; 4] = bytes.get(at..at + 4)?.try_into().ok()?;
    Some(if endianness.is_little() { u32::from_le_bytes(raw) } else { u32::from_be_bytes(raw) })
}

/// The length a record too large to buffer says it has (for the error).
fn declared_length(format: &Format, bytes: &[u8]) -> u64 {
    let length = match format {
        Format::Pcap { parser, .. } => read_u32(bytes, 8, parser.header().endianness),
        Format::PcapNg { parser, .. } => read_u32(bytes, 4, parser.section().endianness),
        Format::Btsnoop { .. } => read_u32(bytes, 4, Endianness::Big),
    };
    length.map_or(u64::MAX, u64::from)
}

/// Parses one record from `bytes`: how many bytes it took, and what it was.
fn parse_record(format: &mut Format, bytes: &[u8], frame: u64) -> Result<(usize, Record), PcapError> {
    match format {
        Format::Pcap { parser, link_type, nanoseconds } => {
            let (rest, raw) = parser.next_raw_packet(bytes)?;
            let used = bytes.len() - rest.len();
            // The record is delimited; its content is checked here rather than
            // by `PcapPacket::try_from_raw_packet`, which refuses an orig_len
            // above the snap length (that is what a truncated capture has).
            let units: u32 = if *nanoseconds { 1_000_000_000 } else { 1_000_000 };
            let record = if raw.data.len() > MAX_PACKET_SIZE {
                Record::Refused(CaptureError::PacketTooLarge {
                    frame,
                    len: raw.data.len() as u64,
                    max: MAX_PACKET_SIZE,
                })
            } else if raw.ts_frac >= units {
                Record::Refused(CaptureError::BadRecord {
                    format: "pcap",
                    frame,
                    reason: std::format!("timestamp fraction {} is not below {units}", raw.ts_frac),
                })
            } else {
                Record::Packet {
                    time: Some(f64::from(raw.ts_sec) + f64::from(raw.ts_frac) / f64::from(units)),
                    link_type: *link_type,
                    original_len: raw.orig_len,
                    data: raw.data.to_vec(),
                }
            };
            Ok((used, record))
        }
        Format::Btsnoop { datalink } => {
            let (record, used) = btsnoop::parse_record(bytes, MAX_PACKET_SIZE)?;
            let (link_type, data) = record.to_pcap(*datalink);
            let time = Some(record.unix_time());
            Ok((used, Record::Packet { time, link_type, original_len: record.original_len, data }))
        }
        Format::PcapNg { parser, interfaces } => {
            let (rest, raw) = parser.next_raw_block(bytes)?;
            let used = bytes.len() - rest.len();
            let block_type = raw.type_;
            if matches!(block_type, SECTION_HEADER_BLOCK | INTERFACE_DESCRIPTION_BLOCK) {
                // The parser keeps the interfaces of the current section.
                *interfaces = parser.interfaces().iter().map(interface_of).collect();
                return Ok((used, Record::NoPacket));
            }
            if !matches!(block_type, PACKET_BLOCK | SIMPLE_PACKET_BLOCK | ENHANCED_PACKET_BLOCK) {
                return Ok((used, Record::NoPacket));
            }
            // The block is delimited; now decode its body. Parsing the same
            // bytes again as a typed block leaves the parser's state alone
            // (only section headers and interface descriptions change it).
            let block = parser.next_block(bytes).map(|(_, block)| block);
            let refused = |reason: String| Record::Refused(CaptureError::BadRecord { format: "pcapng", frame, reason });
            let record = match block {
                Err(e) => refused(e.to_string()),
                Ok(block) => packet_of(block, interfaces, frame),
            };
            Ok((used, record))
        }
    }
}

fn interface_of(idb: &pcap_file::pcapng::blocks::interface_description::InterfaceDescriptionBlock<'_>) -> Interface {
    let mut interface =
        Interface { link_type: u32::from(idb.linktype), resolution: Resolution::Integer(1_000_000), offset_s: 0 };
    for option in &idb.options {
        match option {
            InterfaceDescriptionOption::IfTsResol(code) => interface.resolution = Resolution::from_tsresol(*code),
            InterfaceDescriptionOption::IfTsOffset(offset) => interface.offset_s = *offset,
            _ => {}
        }
    }
    interface
}

fn packet_of(block: Block<'_>, interfaces: &[Interface], frame: u64) -> Record {
    let (interface_id, raw_time, original_len, data): (u32, Option<u64>, u32, &[u8]) = match &block {
        Block::EnhancedPacket(epb) => {
            // pcap-file stores the raw 64-bit count as nanoseconds; it is in
            // the interface's units.
            let raw = u64::try_from(epb.timestamp.as_nanos()).unwrap_or(u64::MAX);
            (epb.interface_id, Some(raw), epb.original_len, &epb.data)
        }
        Block::Packet(pb) => (u32::from(pb.interface_id), Some(pb.timestamp), pb.original_len, &pb.data),
        Block::SimplePacket(spb) => {
            // The SPB's data runs to the end of the block, padding included:
            // the packet is the first original_len bytes (snap length aside).
            let len = spb.data.len().min(usize::try_from(spb.original_len).unwrap_or(usize::MAX));
            (0, None, spb.original_len, spb.data.get(..len).unwrap_or(&[]))
        }
        _ => return Record::NoPacket,
    };
    let Some(interface) = interfaces.get(usize::try_from(interface_id).unwrap_or(usize::MAX)) else {
        return Record::Refused(CaptureError::UnknownInterface { frame, interface: interface_id });
    };
    if data.len() > MAX_PACKET_SIZE {
        return Record::Refused(CaptureError::PacketTooLarge { frame, len: data.len() as u64, max: MAX_PACKET_SIZE });
    }
    let time = raw_time.map(|raw| interface.resolution.seconds(raw) + interface.offset_s as f64);
    Record::Packet { time, link_type: interface.link_type, original_len, data: data.to_vec() }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tsresol() {
        assert_eq!(Resolution::from_tsresol(6), Resolution::Integer(1_000_000));
        assert_eq!(Resolution::from_tsresol(9), Resolution::Integer(1_000_000_000));
        assert_eq!(Resolution::from_tsresol(0x80 | 10), Resolution::Integer(1024));
        assert_eq!(Resolution::from_tsresol(0x80 | 70), Resolution::Float(2f64.powi(70)));
        assert_eq!(Resolution::from_tsresol(30), Resolution::Float(1e30));
        assert_eq!(Resolution::from_tsresol(6).seconds(1_700_000_000_123_456), 1_700_000_000.123_456);
        assert_eq!(Resolution::from_tsresol(0x80 | 10).seconds(3 * 1024 + 512), 3.5);
    }

    #[test]
    fn not_a_capture() {
        let error = CaptureReader::from_reader(&b"hello world"[..]).unwrap_err();
        assert!(matches!(error, CaptureError::UnknownFormat { ref magic } if magic == b"hell"));
        let error = CaptureReader::from_reader(&b"\x0a"[..]).unwrap_err();
        assert!(matches!(error, CaptureError::UnknownFormat { ref magic } if magic == b"\x0a"));
        let error = CaptureReader::from_reader(&[0xD4, 0xC3, 0xB2, 0xA1, 2, 0][..]).unwrap_err();
        assert!(matches!(error, CaptureError::Truncated { have: 6 }), "{error:?}");
    }

    /// A source that hands out one chunk per read and counts the reads.
    struct Chunks {
        chunks: Vec<Vec<u8>>,
        reads: std::rc::Rc<core::cell::Cell<usize>>,
    }

    impl Read for Chunks {
        fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
            self.reads.set(self.reads.get() + 1);
            if self.chunks.is_empty() {
                return Ok(0);
            }
            let chunk = self.chunks.remove(0);
            assert!(chunk.len() <= buf.len());
            buf[..chunk.len()].copy_from_slice(&chunk);
            Ok(chunk.len())
        }
    }

    /// A packet is handed back as soon as its record is complete: the
    /// reader does not read the next chunk (on a pipe: wait for the next
    /// record) first.
    #[test]
    fn no_read_ahead() {
        let mut header = Vec::new();
        header.extend(0xA1B2_C3D4u32.to_le_bytes());
        header.extend([2u16, 4].iter().flat_map(|v| v.to_le_bytes()));
        header.extend([0u32, 0, 65535, 251].iter().flat_map(|v| v.to_le_bytes()));
        let record = |i: u32| {
            let mut r = Vec::new();
            r.extend([i, 0, 3, 3].iter().flat_map(|v| v.to_le_bytes()));
            r.extend([1, 2, 3]);
            r
        };
        // The header, then each record split in two reads.
        let mut chunks = std::vec![header];
        for i in 0..3 {
            let r = record(i);
            chunks.push(r[..5].to_vec());
            chunks.push(r[5..].to_vec());
        }
        let reads = std::rc::Rc::new(core::cell::Cell::new(0));
        let mut reader = CaptureReader::from_reader(Chunks { chunks, reads: reads.clone() }).unwrap();
        assert_eq!(reads.get(), 1);
        for i in 0..3u32 {
            let frame = reader.next().unwrap().unwrap();
            assert_eq!(frame.time, Some(f64::from(i)));
            assert_eq!(reads.get(), 1 + 2 * (i as usize + 1), "record {i}");
        }
        assert!(reader.next().is_none());
    }
}
