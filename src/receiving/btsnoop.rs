//! The btsnoop file format (feature `capture`): Android's Bluetooth HCI snoop
//! log (`btsnoop_hci.log`) and BlueZ's `btmon -w`. [`CaptureReader`] reads
//! these files as it reads pcap (it tells them by their magic); this module
//! holds the format.
//!
//! Every multi-byte field is big-endian (RFC 1761, the snoop format btsnoop
//! follows, with Bluetooth's datalink types).
//!
//! # File header
//!
//! | offset | bytes | field |
//! |---|---|---|
//! | 0 | 8 | identification `btsnoop\0` |
//! | 8 | 4 | version, 1 |
//! | 12 | 4 | datalink: 1001 HCI un-encapsulated (H1), 1002 HCI UART (H4, Android), 1003 HCI BCSP, 1004 HCI Serial (H5), 2001 Linux monitor (btmon) |
//!
//! # Record
//!
//! | offset | bytes | field |
//! |---|---|---|
//! | 0 | 4 | original length |
//! | 4 | 4 | included length |
//! | 8 | 4 | packet flags: H1/H4 bit 0 direction (0 sent, 1 received), bit 1 command or event (else data); Linux monitor: adapter index << 16 \| opcode |
//! | 12 | 4 | cumulative drops |
//! | 16 | 8 | timestamp, µs since "midnight, January 1st, 0 AD": the Unix epoch is 0x00DCDDB30F2F8000, the constant Android's logger and Wireshark's reader use |
//! | 24 | included length | the packet |
//!
//! # As pcap packets
//!
//! Each record is handed on as Wireshark maps it to a pcap link type, so the
//! same parsers read a btsnoop log and a pcap of the same packets:
//!
//! | datalink | link type | packet |
//! |---|---|---|
//! | 1002 H4 | 201 HCI H4 with PHDR | direction (flags bit 0, 4 bytes) + the H4 packet |
//! | 1001 H1 | 201 HCI H4 with PHDR | direction + H4 packet type from the flags (0x04 event, 0x01 command, 0x02 data) + the packet |
//! | 2001 Linux monitor | 254 Linux monitor | adapter index (2) + opcode (2) + the packet |
//! | 1003 BCSP, 1004 H5 | the datalink number (no parser reads it) | the record's bytes |
//!
//! [`CaptureReader`]: super::capture::CaptureReader

use std::vec::Vec;

use pcap_file::PcapError;

/// The first eight bytes of a btsnoop file.
pub const MAGIC: [u8; 8] = *b"btsnoop\0";
/// The only version there is.
pub const VERSION: u32 = 1;
/// File header size.
pub const HEADER_SIZE: usize = 16;
/// Record header size.
pub const RECORD_HEADER_SIZE: usize = 24;
/// The Unix epoch in btsnoop time (Wireshark's `KUnixTimeBase`; tshark's times of
/// the same records agree, `cli/tests/btsnoop.rs`).
pub const UNIX_EPOCH_US: i64 = 0x00DC_DDB3_0F2F_8000;
/// pcap LINKTYPE_BLUETOOTH_HCI_H4_WITH_PHDR.
pub const LINKTYPE_HCI_H4_WITH_PHDR: u32 = 201;
/// pcap LINKTYPE_BLUETOOTH_LINUX_MONITOR.
pub const LINKTYPE_LINUX_MONITOR: u32 = 254;

/// Byte offsets of the file header and of a record header.
mod field {
    use core::ops::Range;
    pub const IDENTIFICATION: Range<usize> = 0..8;
    pub const VERSION: Range<usize> = 8..12;
    pub const DATALINK: Range<usize> = 12..16;
    pub const ORIGINAL_LENGTH: Range<usize> = 0..4;
    pub const INCLUDED_LENGTH: Range<usize> = 4..8;
    pub const FLAGS: Range<usize> = 8..12;
    pub const DROPS: Range<usize> = 12..16;
    pub const TIMESTAMP: Range<usize> = 16..24;
}

/// H1/H4 flags bit 0: the packet was received by the host.
const FLAG_RECEIVED: u32 = 0x1;
/// H1/H4 flags bit 1: a command or an event (else ACL/SCO data).
const FLAG_COMMAND_OR_EVENT: u32 = 0x2;

/// The btsnoop datalink types.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Datalink {
    /// 1001: un-encapsulated HCI (H1); the packet type is in the flags.
    H1,
    /// 1002: HCI UART (H4): each packet starts with its H4 type. Android writes it.
    H4,
    /// 1003: HCI BCSP.
    Bcsp,
    /// 1004: HCI Serial (H5).
    H5,
    /// 2001: the Linux Bluetooth monitor (`btmon -w`); the opcode is in the flags.
    LinuxMonitor,
}

impl Datalink {
    /// The datalink of the file header; None for an unassigned value.
    pub const fn from_u32(value: u32) -> Option<Self> {
        match value {
            1001 => Some(Datalink::H1),
            1002 => Some(Datalink::H4),
            1003 => Some(Datalink::Bcsp),
            1004 => Some(Datalink::H5),
            2001 => Some(Datalink::LinuxMonitor),
            _ => None,
        }
    }

    /// The number in the file header.
    pub const fn as_u32(self) -> u32 {
        match self {
            Datalink::H1 => 1001,
            Datalink::H4 => 1002,
            Datalink::Bcsp => 1003,
            Datalink::H5 => 1004,
            Datalink::LinuxMonitor => 2001,
        }
    }
}

/// The file header.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Header {
    /// The datalink every record has.
    pub datalink: Datalink,
}

fn be_u32(bytes: &[u8], range: core::ops::Range<usize>) -> Option<u32> {
    Some(u32::from_be_bytes(bytes.get(range)?.try_into().ok()?))
}

/// Parses the 16-byte file header; returns the rest of `bytes`.
/// `PcapError::IncompleteBuffer` when fewer than 16 bytes are given.
pub fn parse_header(bytes: &[u8]) -> Result<(&[u8], Header), PcapError> {
    let header = bytes.get(..HEADER_SIZE).ok_or(PcapError::IncompleteBuffer)?;
    if header.get(field::IDENTIFICATION) != Some(&MAGIC[..]) {
        return Err(PcapError::InvalidField("btsnoop identification is not \"btsnoop\\0\""));
    }
    if be_u32(header, field::VERSION) != Some(VERSION) {
        return Err(PcapError::InvalidField("btsnoop version is not 1"));
    }
    let datalink = be_u32(header, field::DATALINK)
        .and_then(Datalink::from_u32)
        .ok_or(PcapError::InvalidField("btsnoop datalink is not 1001-1004 or 2001"))?;
    Ok((bytes.get(HEADER_SIZE..).unwrap_or(&[]), Header { datalink }))
}

/// One record, borrowing its packet.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Record<'a> {
    /// The packet's length before the logger cut it.
    pub original_len: u32,
    /// The flags word (its meaning depends on the datalink).
    pub flags: u32,
    /// Packets dropped since the log began.
    pub drops: u32,
    /// µs in btsnoop time ([`UNIX_EPOCH_US`] is 1970).
    pub timestamp_us: i64,
    /// The packet.
    pub data: &'a [u8],
}

impl Record<'_> {
    /// Seconds since the Unix epoch.
    pub fn unix_time(&self) -> f64 {
        let since = self.timestamp_us.wrapping_sub(UNIX_EPOCH_US);
        since.div_euclid(1_000_000) as f64 + since.rem_euclid(1_000_000) as f64 / 1e6
    }

    /// The record as the pcap packet Wireshark makes of it: its link type and
    /// bytes (module docs).
    pub fn to_pcap(&self, datalink: Datalink) -> (u32, Vec<u8>) {
        let direction = self.flags & FLAG_RECEIVED;
        let mut out = Vec::with_capacity(self.data.len() + 5);
        match datalink {
            Datalink::H4 => {
                out.extend_from_slice(&direction.to_be_bytes());
                out.extend_from_slice(self.data);
                (LINKTYPE_HCI_H4_WITH_PHDR, out)
            }
            Datalink::H1 => {
                let h4_type = match (self.flags & FLAG_COMMAND_OR_EVENT != 0, direction != 0) {
                    (true, true) => 0x04,
                    (true, false) => 0x01,
                    (false, _) => 0x02,
                };
                out.extend_from_slice(&direction.to_be_bytes());
                out.push(h4_type);
                out.extend_from_slice(self.data);
                (LINKTYPE_HCI_H4_WITH_PHDR, out)
            }
            Datalink::LinuxMonitor => {
                // BlueZ monitor: flags = adapter index << 16 | opcode.
                out.extend_from_slice(&((self.flags >> 16) as u16).to_be_bytes());
                out.extend_from_slice(&(self.flags as u16).to_be_bytes());
                out.extend_from_slice(self.data);
                (LINKTYPE_LINUX_MONITOR, out)
            }
            Datalink::Bcsp | Datalink::H5 => {
                out.extend_from_slice(self.data);
                (datalink.as_u32(), out)
            }
        }
    }
}

/// Parses one record at the start of `bytes`: the record and the bytes it
/// took. `PcapError::IncompleteBuffer` when the record is not all there;
/// an included length above `max_len` is refused before any byte of it is
/// needed, so a lying length never makes the caller buffer it.
pub fn parse_record(bytes: &[u8], max_len: usize) -> Result<(Record<'_>, usize), PcapError> {
    let header = bytes.get(..RECORD_HEADER_SIZE).ok_or(PcapError::IncompleteBuffer)?;
    let word = |range| be_u32(header, range).ok_or(PcapError::IncompleteBuffer);
    let original_len = word(field::ORIGINAL_LENGTH)?;
    let included = usize::try_from(word(field::INCLUDED_LENGTH)?).unwrap_or(usize::MAX);
    if included > max_len {
        return Err(PcapError::InvalidField("btsnoop included length above the packet size limit"));
    }
    let flags = word(field::FLAGS)?;
    let drops = word(field::DROPS)?;
    let timestamp =
        header.get(field::TIMESTAMP).and_then(|b| <[u8; 8]>::try_from(b).ok()).ok_or(PcapError::IncompleteBuffer)?;
    let end = RECORD_HEADER_SIZE + included;
    let data = bytes.get(RECORD_HEADER_SIZE..end).ok_or(PcapError::IncompleteBuffer)?;
    Ok((Record { original_len, flags, drops, timestamp_us: i64::from_be_bytes(timestamp), data }, end))
}

/// Writes a btsnoop file header.
pub fn write_header(datalink: Datalink, out: &mut Vec<u8>) {
    out.extend_from_slice(&MAGIC);
    out.extend_from_slice(&VERSION.to_be_bytes());
    out.extend_from_slice(&datalink.as_u32().to_be_bytes());
}

/// Writes one record (original length = the packet's length, no drops) with
/// a Unix time in µs.
pub fn write_record(flags: u32, unix_time_us: i64, packet: &[u8], out: &mut Vec<u8>) {
    let len = u32::try_from(packet.len()).unwrap_or(u32::MAX);
    out.extend_from_slice(&len.to_be_bytes());
    out.extend_from_slice(&len.to_be_bytes());
    out.extend_from_slice(&flags.to_be_bytes());
    out.extend_from_slice(&0u32.to_be_bytes());
    out.extend_from_slice(&unix_time_us.saturating_add(UNIX_EPOCH_US).to_be_bytes());
    out.extend_from_slice(packet);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unix_time_round_trips_through_records() {
        for us in [0i64, 1, 999_999, 1_000_000, 1_700_000_000_123_456, -1] {
            let mut file = Vec::new();
            write_record(0, us, &[], &mut file);
            let (record, _) = parse_record(&file, 0).unwrap();
            assert_eq!(record.timestamp_us - UNIX_EPOCH_US, us);
            assert!((record.unix_time() - us as f64 / 1e6).abs() < 1e-6, "{us}");
        }
    }

    #[test]
    fn header_and_records() {
        let mut file = Vec::new();
        write_header(Datalink::H4, &mut file);
        write_record(3, 1_700_000_000_250_000, &[0x04, 0x0E, 0x01, 0x00], &mut file);
        let (rest, header) = parse_header(&file).unwrap();
        assert_eq!(header.datalink, Datalink::H4);
        let (record, used) = parse_record(rest, 1000).unwrap();
        assert_eq!((used, record.flags, record.data), (28, 3, &[0x04, 0x0E, 0x01, 0x00][..]));
        assert_eq!(record.unix_time(), 1_700_000_000.25);
        assert_eq!(record.to_pcap(Datalink::H4), (201, std::vec![0, 0, 0, 1, 0x04, 0x0E, 0x01, 0x00]));
        assert_eq!(record.to_pcap(Datalink::H1).1[..5], [0, 0, 0, 1, 0x04]);
        let monitor = Record { flags: 0x0002_0003, ..record };
        assert_eq!(monitor.to_pcap(Datalink::LinuxMonitor).1[..4], [0, 2, 0, 3]);
        // Cut anywhere: more bytes needed, never a panic.
        for cut in 0..rest.len() {
            assert!(matches!(parse_record(&rest[..cut], 1000), Err(PcapError::IncompleteBuffer)));
        }
        assert!(matches!(parse_record(rest, 3), Err(PcapError::InvalidField(_))));
        assert!(matches!(parse_header(&file[..15]), Err(PcapError::IncompleteBuffer)));
        let mut bad = file.clone();
        bad[15] = 0;
        assert!(matches!(parse_header(&bad), Err(PcapError::InvalidField(_))));
    }
}
