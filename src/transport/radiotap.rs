//! The radiotap header in front of captured 802.11 frames (pcap link type 127,
//! LINKTYPE_IEEE802_11_RADIOTAP).
//!
//! # Layout (radiotap.org, "Radiotap header"; Linux `ieee80211_radiotap.h`)
//!
//! | offset | bytes | field |
//! |---|---|---|
//! | 0 | 1 | `it_version`, always 0 |
//! | 1 | 1 | `it_pad`, unused (captures hold junk here: the sample has 0x7E, 0xFF, …) |
//! | 2 | 2 | `it_len`, LE: the whole header, fields included |
//! | 4 | 4 × k | `it_present` words, LE; bit 31 set = another word follows |
//! | 4 + 4k | … | the fields, in bit order, each aligned to its natural size **relative to the start of the header** |
//!
//! Only the fields of the first present word that come before bit 6 are
//! read (they always come first in the data):
//!
//! | bit | field | align | size |
//! |---|---|---|---|
//! | 0 | TSFT (µs) | 8 | 8 |
//! | 1 | Flags | 1 | 1 |
//! | 2 | Rate | 1 | 1 |
//! | 3 | Channel (MHz u16, flags u16) | 2 | 4 |
//! | 4 | FHSS | 1 | 2 |
//! | 5 | dBm antenna signal (i8) | 1 | 1 |
//!
//! Flags bit 0x10: "the frame includes FCS" (4 bytes at the end of the
//! 802.11 frame); bit 0x40: the frame failed the FCS check. The FCS is
//! checked here (CRC-32, IEEE 802.11-2020 9.2.4.8) and cut off.

use super::{Reader, TransportError};

/// Radiotap `it_present` bits of the fields read here.
mod present {
    pub const TSFT: u32 = 1 << 0;
    pub const FLAGS: u32 = 1 << 1;
    pub const RATE: u32 = 1 << 2;
    pub const CHANNEL: u32 = 1 << 3;
    pub const FHSS: u32 = 1 << 4;
    pub const ANTENNA_SIGNAL_DBM: u32 = 1 << 5;
    /// "Bit 31 … indicates that another 32-bit bitmap follows."
    pub const EXTENDED: u32 = 1 << 31;
}

/// Radiotap Flags field bits.
pub mod flags {
    /// "The frame includes FCS" (the last 4 bytes).
    pub const FCS_AT_END: u8 = 0x10;
    /// "Frame failed FCS check."
    pub const BAD_FCS: u8 = 0x40;
}

const FIXED_HEADER_SIZE: usize = 8;
const FCS_SIZE: usize = 4;

/// What the radiotap header says about the frame behind it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct RadiotapInfo {
    /// `it_len`: bytes of radiotap header before the 802.11 frame.
    pub len: usize,
    /// The Flags field, when present.
    pub flags: Option<u8>,
    /// Flags 0x10: the captured frame ended with a 4-byte FCS (now removed).
    pub has_fcs: bool,
    /// Flags 0x40: the capturing driver says the FCS was bad.
    pub fcs_failed_flag: bool,
    /// The FCS recomputed here matches the one captured (None without FCS).
    pub fcs_ok: Option<bool>,
    /// TSFT: the MAC's 64-bit timer in µs when the frame arrived.
    pub tsft: Option<u64>,
    /// Channel frequency in MHz.
    pub channel_mhz: Option<u16>,
    /// Antenna signal in dBm.
    pub antenna_signal_dbm: Option<i8>,
}

/// Parses the radiotap header and returns it with the 802.11 frame behind it
/// (without the FCS when the Flags field says one is there).
///
/// ```
/// use ridx::transport::radiotap;
///
/// let ieee80211 = [0x80u8, 0, 0, 0];
/// let mut out = [0u8; 32];
/// let n = radiotap::build(&ieee80211, false, &mut out)?;
/// let (info, frame) = radiotap::parse(&out[..n])?;
/// assert_eq!((info.len, info.fcs_ok, frame), (n - ieee80211.len(), None, &ieee80211[..]));
/// assert!(radiotap::parse(&out[..3]).is_err());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
// Inlined into `sniffer::parse_remote_id`, which keeps only the FCS verdict
// and the 802.11 frame: the other fields are then never stored.
#[inline]
pub fn parse(frame: &[u8]) -> Result<(RadiotapInfo, &[u8]), TransportError> {
    let mut reader = Reader::new(frame);
    let version = reader.u8("radiotap version")?;
    // radiotap.org: "it_version … is always 0"; a new version would change the layout.
    if version != 0 {
        return Err(TransportError::UnsupportedVersion { what: "radiotap", version });
    }
    let _pad = reader.u8("radiotap pad")?;
    let header_len = usize::from(reader.u16_le("radiotap it_len")?);
    if header_len < FIXED_HEADER_SIZE {
        return Err(TransportError::Truncated {
            what: "radiotap header (it_len)",
            needed: FIXED_HEADER_SIZE,
            have: header_len,
        });
    }
    if header_len > frame.len() {
        return Err(TransportError::BadLength { field: "radiotap it_len", value: header_len, max: frame.len() });
    }
    let (header, ieee80211) = frame.split_at_checked(header_len).ok_or(TransportError::Truncated {
        what: "radiotap header",
        needed: header_len,
        have: frame.len(),
    })?;

    // Read the present words inside it_len; the chain ends at a word without bit 31.
    let mut words = Reader::new(header.get(4..).unwrap_or(&[]));
    let first_present = words.u32_le("radiotap it_present")?;
    let mut word = first_present;
    while word & present::EXTENDED != 0 {
        word = words.u32_le("radiotap extended it_present")?;
    }
    let data_start = header_len - words.remaining();

    let mut info = RadiotapInfo { len: header_len, ..RadiotapInfo::default() };
    // The first fields, in data order, written out one by one (a loop over
    // a table of them cost a third of the parse).
    let mut offset = data_start;
    let mut field = |bit: u32, align: usize, size: usize| -> Result<Option<&[u8]>, TransportError> {
        if first_present & bit == 0 {
            return Ok(None);
        }
        // radiotap.org "Alignment in radiotap": each field is aligned to its
        // natural size, counted from the start of the radiotap header.
        offset = offset.next_multiple_of(align);
        let field = header.get(offset..offset + size).ok_or(TransportError::Truncated {
            what: "radiotap field",
            needed: offset + size,
            have: header_len,
        })?;
        offset += size;
        Ok(Some(field))
    };
    if let Some(value) = field(present::TSFT, 8, 8)? {
        info.tsft = Some(Reader::new(value).u64_le("TSFT")?);
    }
    if let Some(value) = field(present::FLAGS, 1, 1)? {
        info.flags = Some(Reader::new(value).u8("Flags")?);
    }
    field(present::RATE, 1, 1)?;
    if let Some(value) = field(present::CHANNEL, 2, 4)? {
        info.channel_mhz = Some(Reader::new(value).u16_le("Channel")?);
    }
    field(present::FHSS, 1, 2)?;
    if let Some(value) = field(present::ANTENNA_SIGNAL_DBM, 1, 1)? {
        info.antenna_signal_dbm = Some(i8::from_le_bytes([Reader::new(value).u8("antenna signal")?]));
    }

    let radio_flags = info.flags.unwrap_or(0);
    info.has_fcs = radio_flags & flags::FCS_AT_END != 0;
    info.fcs_failed_flag = radio_flags & flags::BAD_FCS != 0;
    if !info.has_fcs {
        return Ok((info, ieee80211));
    }
    let body_len = ieee80211.len().checked_sub(FCS_SIZE).ok_or(TransportError::Truncated {
        what: "802.11 FCS",
        needed: FCS_SIZE,
        have: ieee80211.len(),
    })?;
    let (body, fcs) = ieee80211.split_at_checked(body_len).ok_or(TransportError::Truncated {
        what: "802.11 FCS",
        needed: FCS_SIZE,
        have: ieee80211.len(),
    })?;
    let captured = Reader::new(fcs).u32_le("802.11 FCS")?;
    info.fcs_ok = Some(captured == fcs32(body));
    Ok((info, body))
}

/// The 802.11 FCS: CRC-32 (IEEE 802.3 polynomial, reflected 0xEDB88320,
/// preset and final XOR 0xFFFFFFFF), sent least significant byte first.
pub fn fcs32(bytes: &[u8]) -> u32 {
    // Sixteen bytes per round with `fast-crc`, four bits per step without
    // (tests check both against the bit-serial form).
    !super::reflected_crc(&FCS32_TABLES, u32::MAX, bytes)
}

/// The reflected CRC-32 polynomial of IEEE 802.3 / 802.11.
const FCS32_POLYNOMIAL: u32 = 0xEDB8_8320;

/// Tables of the CRC-32.
static FCS32_TABLES: super::CrcTables = super::crc_tables(FCS32_POLYNOMIAL);

/// Writes a minimal radiotap header (present = Flags only) in front of an
/// 802.11 frame, appending the FCS when `with_fcs`. Test and simulation aid.
///
/// ```
/// use ridx::transport::radiotap;
///
/// let ieee80211 = [0x80u8, 0, 0, 0, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF]; // any 802.11 bytes
/// let mut out = [0u8; 64];
/// let n = radiotap::build(&ieee80211, true, &mut out)?;
/// let (info, frame) = radiotap::parse(&out[..n])?;
/// assert_eq!((info.has_fcs, info.fcs_ok, frame), (true, Some(true), &ieee80211[..]));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn build(ieee80211: &[u8], with_fcs: bool, out: &mut [u8]) -> Result<usize, TransportError> {
    const HEADER_LEN: u16 = 9;
    let needed = usize::from(HEADER_LEN) + ieee80211.len() + if with_fcs { FCS_SIZE } else { 0 };
    let mut writer = super::Writer::new(out, needed)?;
    writer.put(&[0, 0])?;
    writer.u16_le(HEADER_LEN)?;
    writer.put(&present::FLAGS.to_le_bytes())?;
    writer.u8(if with_fcs { flags::FCS_AT_END } else { 0 })?;
    writer.put(ieee80211)?;
    if with_fcs {
        writer.put(&fcs32(ieee80211).to_le_bytes())?;
    }
    Ok(writer.len())
}

#[cfg(test)]
mod tests {
    extern crate std;

    use super::*;
    use proptest::prelude::*;
    use std::vec::Vec;

    fn hex(s: &str) -> Vec<u8> {
        let s: std::string::String = s.chars().filter(|c| !c.is_whitespace()).collect();
        (0..s.len()).step_by(2).map(|i| u8::from_str_radix(&s[i..i + 2], 16).unwrap()).collect()
    }

    #[test]
    fn header_of_the_sample_capture() {
        // Frame 1 of odid_wifi_sample.pcap: pad 0x7E, it_len 17, present
        // 0x0000182E (Flags, Rate, Channel, dBm signal, Antenna, dB signal).
        let frame = hex("007e11002e18000000028509a000db0101 80000000ffffffffffff");
        let (info, rest) = parse(&frame).unwrap();
        assert_eq!(info.len, 17);
        assert_eq!(info.flags, Some(0));
        assert!(!info.has_fcs);
        assert_eq!(info.fcs_ok, None);
        assert_eq!(info.channel_mhz, Some(2437));
        assert_eq!(info.antenna_signal_dbm, Some(-37));
        assert_eq!(info.tsft, None);
        assert_eq!(rest, &frame[17..]);
    }

    #[test]
    fn tsft_is_eight_byte_aligned_before_flags() {
        // Two present words (bit 31 in the first), TSFT + Flags in the first:
        // the data starts at 12, so TSFT is padded to 16 and Flags sits at 24.
        let mut frame = hex("0000 1900 03000080 00000000 00000000");
        frame.extend_from_slice(&0x1122_3344_5566_7788u64.to_le_bytes());
        frame.push(flags::FCS_AT_END);
        assert_eq!(frame.len(), 25);
        let body = hex("80000000ffffffffffff");
        frame.extend_from_slice(&body);
        frame.extend_from_slice(&fcs32(&body).to_le_bytes());
        let (info, rest) = parse(&frame).unwrap();
        assert_eq!(info.tsft, Some(0x1122_3344_5566_7788));
        assert_eq!(info.flags, Some(flags::FCS_AT_END));
        assert!(info.has_fcs);
        assert_eq!(info.fcs_ok, Some(true));
        assert_eq!(rest, &body[..]);
        // A corrupted FCS is reported, and still cut off.
        let last = frame.len() - 1;
        frame[last] ^= 1;
        let (info, rest) = parse(&frame).unwrap();
        assert_eq!(info.fcs_ok, Some(false));
        assert_eq!(rest, &body[..]);
    }

    /// The CRC-32 one bit at a time, as IEEE 802.3 defines it (reflected).
    fn fcs32_bit_serial(bytes: &[u8]) -> u32 {
        let mut crc = u32::MAX;
        for &byte in bytes {
            crc ^= u32::from(byte);
            for _ in 0..8 {
                crc = if crc & 1 != 0 { (crc >> 1) ^ 0xEDB8_8320 } else { crc >> 1 };
            }
        }
        !crc
    }

    #[test]
    fn fcs_of_a_known_string() {
        // CRC-32 check value of "123456789".
        assert_eq!(fcs32(b"123456789"), 0xCBF4_3926);
        // Against the bit-serial form.
        let data: Vec<u8> = (0..=255u8).chain((0..=255u8).rev()).collect();
        for len in [0, 1, 2, 7, 64, 300, 512] {
            assert_eq!(fcs32(&data[..len]), fcs32_bit_serial(&data[..len]), "{len} bytes");
        }
    }

    #[test]
    fn lying_lengths_are_errors() {
        assert_eq!(
            parse(&hex("0000 2000 00000000")),
            Err(TransportError::BadLength { field: "radiotap it_len", value: 32, max: 8 })
        );
        assert!(matches!(parse(&hex("0000 0400 00000000")), Err(TransportError::Truncated { .. })));
        // Bit 31 set but it_len leaves no room for the next word.
        assert!(matches!(parse(&hex("0000 0800 00000080")), Err(TransportError::Truncated { .. })));
        // Flags announced but not inside it_len.
        assert!(matches!(parse(&hex("0000 0800 02000000 10")), Err(TransportError::Truncated { .. })));
        assert_eq!(
            parse(&hex("0100 0800 00000000")),
            Err(TransportError::UnsupportedVersion { what: "radiotap", version: 1 })
        );
        // FCS flagged but fewer than 4 bytes behind the header.
        assert!(matches!(parse(&hex("0000 0900 02000000 10 aabb")), Err(TransportError::Truncated { .. })));
    }

    proptest! {
        #[test]
        fn fcs_equals_the_bit_serial_form(data in proptest::collection::vec(any::<u8>(), 0..300)) {
            // Every length up to 300: each mix of 16-, 8- and 4-byte rounds and single bytes.
            prop_assert_eq!(fcs32(&data), fcs32_bit_serial(&data));
        }

        #[test]
        fn arbitrary_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
            let _ = parse(&bytes);
            let mut with_version = bytes.clone();
            if let Some(first) = with_version.first_mut() {
                *first = 0;
            }
            let _ = parse(&with_version);
        }

        #[test]
        fn build_round_trip(body in proptest::collection::vec(any::<u8>(), 0..300), with_fcs in any::<bool>()) {
            let mut out = [0u8; 320];
            let len = build(&body, with_fcs, &mut out).unwrap();
            let (info, rest) = parse(&out[..len]).unwrap();
            prop_assert_eq!(rest, &body[..]);
            prop_assert_eq!(info.has_fcs, with_fcs);
            prop_assert_eq!(info.fcs_ok, with_fcs.then_some(true));
        }

        #[test]
        fn mutated_headers_never_panic(body in proptest::collection::vec(any::<u8>(), 0..40), index in 0usize..9, value in any::<u8>()) {
            let mut out = [0u8; 60];
            let len = build(&body, true, &mut out).unwrap();
            for cut in 0..=len {
                let _ = parse(&out[..cut]);
            }
            let mut mutated = out[..len].to_vec();
            mutated[index] = value;
            let _ = parse(&mutated);
        }
    }
}
