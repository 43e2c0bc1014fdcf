//! The BLE CRC-24 (Core Vol 6 Part B 3.1.1).

/// The CRC preset for advertising physical channel PDUs (Vol 6 Part B 3.1.1:
/// "the shift register shall be preset with 0x555555").
pub const ADVERTISING_CRC_INIT: u32 = 0x55_5555;
/// CRC polynomial x^24 + x^10 + x^9 + x^6 + x^4 + x^3 + x + 1 (Vol 6 Part B
/// 3.1.1), without the x^24 term.
pub const CRC_POLYNOMIAL: u32 = 0x00_065B;
/// Bytes of CRC after the PDU.
pub const CRC_SIZE: usize = 3;

/// Computes the BLE CRC-24 of `pdu` (PDU header + payload) and returns the
/// three CRC bytes as they appear in the packet, right after the PDU.
///
/// Core Vol 6 Part B 3.1.1: a 24-bit LFSR with polynomial 0x00065B, preset
/// with `init` ("position 0 shall be set as the least significant bit of
/// the initialization value"); the PDU enters least significant bit of each
/// byte first; the CRC "shall be transmitted most significant bit first",
/// i.e. from position 23 down to 0. Bytes in a packet are sent LSB first, so
/// the returned byte 0 holds positions 23..16 bit-reversed.
pub fn crc24(init: u32, pdu: &[u8]) -> [u8; 3] {
    // The LFSR above, several bits at a time: keep the register bit-reversed
    // (position 0 in bit 23), so each input bit meets the feedback in bit 0
    // and the register shifts right with the reversed polynomial
    // (`super::crc_tables`: sixteen bytes per round with `fast-crc`, four
    // bits per step on firmware). The reversed register
    // is then already in transmission order. Tests check it against the
    // bit-serial LFSR and a second reflected implementation.
    let register = super::reflected_crc(&CRC24_TABLES, reverse24(init), pdu);
    let [first, second, third, _] = register.to_le_bytes();
    [first, second, third]
}

/// The low 24 bits of `value`, bit-reversed.
const fn reverse24(value: u32) -> u32 {
    (value & 0x00FF_FFFF).reverse_bits() >> 8
}

/// Tables of the reversed CRC-24 register.
static CRC24_TABLES: super::CrcTables = super::crc_tables(reverse24(CRC_POLYNOMIAL));
