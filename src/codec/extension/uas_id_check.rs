//! The UAS ID check of bytes 15–16: CRC-16/CCITT-FALSE.

/// CRC-16/CCITT-FALSE: polynomial 0x1021, initial value 0xFFFF, no
/// reflection, no final XOR. Check value: 0x29B1 for `"123456789"`.
pub const fn crc16_ccitt_false(data: &[u8]) -> u16 {
    let mut crc: u16 = 0xFFFF;
    let mut i = 0;
    while i < data.len() {
        crc ^= (data[i] as u16) << 8;
        let mut bit = 0;
        while bit < 8 {
            crc = if crc & 0x8000 != 0 { (crc << 1) ^ 0x1021 } else { crc << 1 };
            bit += 1;
        }
        i += 1;
    }
    crc
}

/// The UAS ID check of bytes 15–16: CRC-16/CCITT-FALSE over the 20 UAS ID
/// bytes of the aircraft's Basic ID message (its bytes 2–21), padding
/// included.
pub const fn uas_id_check(uas_id: &[u8; 20]) -> u16 {
    crc16_ccitt_false(uas_id)
}
