//! Identity formats where the standards give them structure
//! (`spec/trust.md`, "Identity").
//!
//! - **Serial number** (Basic ID, ID type 1): ANSI/CTA-2063-A, the format
//!   F3411 names for it: a 4-character manufacturer code, one length
//!   character `1`–`9`, `A`–`F` (the number of characters that follow,
//!   1–15), then that many serial characters; every character is a digit or
//!   an upper-case letter other than `O` and `I`. Nothing may follow.
//! - **EU operator registration number** (Operator ID, type 0, when it
//!   begins with the ISO 3166 alpha-3 code of an EASA member state):
//!   EN 4709-002 / EU 2019/945: the country code, 12 characters `0`–`9`,
//!   `a`–`z`, and one checksum character of the same set — 16 in all (the 3
//!   secret characters that complete the checksum are never broadcast, so
//!   the checksum itself cannot be checked). Operator IDs from elsewhere
//!   are not judged.

/// CTA-2063-A serial-number characters: digits and upper-case letters but `O` and `I`.
fn is_serial_char(c: u8) -> bool {
    c.is_ascii_digit() || (c.is_ascii_uppercase() && c != b'O' && c != b'I')
}

/// Why a serial number does not follow ANSI/CTA-2063-A; `None` when it does.
pub fn serial_number_problem(text: &[u8]) -> Option<&'static str> {
    if text.len() < 6 {
        return Some("shorter than manufacturer code, length character and one serial character");
    }
    let (code, rest) = text.split_at(4);
    if !code.iter().all(|&c| is_serial_char(c)) {
        return Some("manufacturer code not of 0-9, A-Z without O and I");
    }
    let (&length_char, serial) = rest.split_first()?;
    let length = match length_char {
        b'1'..=b'9' => usize::from(length_char - b'0'),
        b'A'..=b'F' => usize::from(length_char - b'A') + 10,
        _ => return Some("length character not 1-9 or A-F"),
    };
    if serial.len() != length {
        return Some("length character does not match the serial characters");
    }
    if !serial.iter().all(|&c| is_serial_char(c)) {
        return Some("serial characters not of 0-9, A-Z without O and I");
    }
    None
}

/// ISO 3166-1 alpha-3 codes of the EASA member states (the EU 27, Iceland,
/// Liechtenstein, Norway, Switzerland).
const EASA_STATES: [&[u8; 3]; 31] = [
    b"AUT", b"BEL", b"BGR", b"HRV", b"CYP", b"CZE", b"DNK", b"EST", b"FIN", b"FRA", b"DEU", b"GRC", b"HUN", b"IRL",
    b"ITA", b"LVA", b"LTU", b"LUX", b"MLT", b"NLD", b"POL", b"PRT", b"ROU", b"SVK", b"SVN", b"ESP", b"SWE", b"ISL",
    b"LIE", b"NOR", b"CHE",
];

/// Why an operator ID that claims an EASA state does not follow the EU
/// format; `None` when it does or when it claims no EASA state.
pub fn operator_id_problem(text: &[u8]) -> Option<&'static str> {
    let country = text.get(..3)?;
    if !EASA_STATES.iter().any(|s| s.as_slice() == country) {
        return None;
    }
    if text.len() != 16 {
        return Some("EU operator ID not 16 characters");
    }
    if !text.iter().skip(3).all(|&c| c.is_ascii_digit() || c.is_ascii_lowercase()) {
        return Some("EU operator ID characters after the country code not of 0-9, a-z");
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn serial_numbers() {
        assert_eq!(
            serial_number_problem(b"1596F3A7C2D84E0B"),
            Some("length character does not match the serial characters")
        );
        assert_eq!(serial_number_problem(b"MFR1C123456789ABC"), None);
        assert_eq!(
            serial_number_problem(b"MFR11"),
            Some("shorter than manufacturer code, length character and one serial character")
        );
        assert_eq!(serial_number_problem(b"MFR15X"), Some("length character does not match the serial characters"));
        assert_eq!(serial_number_problem(b"MFR14ABCD"), None);
        assert_eq!(serial_number_problem(b"MFO14ABCD"), Some("manufacturer code not of 0-9, A-Z without O and I"));
        assert_eq!(serial_number_problem(b"MFR14ABCI"), Some("serial characters not of 0-9, A-Z without O and I"));
        assert_eq!(
            serial_number_problem(b"MFR1G"),
            Some("shorter than manufacturer code, length character and one serial character")
        );
        assert_eq!(serial_number_problem(b"MFR1G2"), Some("length character not 1-9 or A-F"));
        assert_eq!(serial_number_problem(b"mfr14ABCD"), Some("manufacturer code not of 0-9, A-Z without O and I"));
    }

    #[test]
    fn operator_ids() {
        assert_eq!(operator_id_problem(b"FIN87astrdge12k8"), None);
        assert_eq!(operator_id_problem(b"FIN87astrdge12k"), Some("EU operator ID not 16 characters"));
        assert_eq!(
            operator_id_problem(b"FIN87ASTRDGE12K8"),
            Some("EU operator ID characters after the country code not of 0-9, a-z")
        );
        assert_eq!(operator_id_problem(b"USA-anything"), None);
        assert_eq!(operator_id_problem(b""), None);
    }
}
