//! Hex as people paste it: `0212…`, `0x0212…`, `02 12 …`, `02:12:…`,
//! `02-12-…`, `0x02 0x12 …`, either case.
//!
//! A separator (space, tab, `:` or `-`) may stand between bytes, never inside
//! one, and each separated group may start with `0x`. When a line is not hex
//! the error says which character and where (1-based column, in characters),
//! so that a stray `O` for `0` in a 456-digit pack is found at once.
//!
//! Written here rather than taken from the `hex` crate: that crate takes
//! digits only, so its positions would count in the line with its
//! separators removed, not in the line as typed.

use std::string::String;
use std::vec::Vec;

/// Why a line is not hex.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct HexError {
    /// 1-based column (in characters) of the character at fault.
    pub column: usize,
    /// What is wrong there.
    pub message: String,
}

impl core::fmt::Display for HexError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(&self.message)
    }
}

fn is_separator(c: char) -> bool {
    matches!(c, ' ' | '\t' | ':' | '-')
}

/// The bytes of `text` (see the module documentation for what is accepted).
pub fn parse(text: &str) -> Result<Vec<u8>, HexError> {
    let chars: Vec<(usize, char)> = text.chars().enumerate().map(|(i, c)| (i + 1, c)).collect();
    let mut bytes = Vec::with_capacity(chars.len() / 2);
    let mut rest = chars.as_slice();
    loop {
        // Separators before a group (any number of them).
        while let [(_, c), tail @ ..] = rest
            && is_separator(*c)
        {
            rest = tail;
        }
        let Some(&(group_start, _)) = rest.first() else { break };
        if let [(_, '0'), (_, 'x' | 'X'), tail @ ..] = rest {
            rest = tail;
        }
        let end = rest.iter().position(|(_, c)| is_separator(*c)).unwrap_or(rest.len());
        let (group, tail) = rest.split_at(end);
        if group.is_empty() {
            return Err(HexError {
                column: group_start,
                message: std::format!("column {group_start}: `0x` with no hex digits after it"),
            });
        }
        let mut digits = Vec::with_capacity(group.len());
        for &(column, c) in group {
            match c.to_digit(16) {
                Some(d) => digits.push(d as u8),
                None => {
                    return Err(HexError {
                        column,
                        message: std::format!("column {column}: {c:?} is not a hex digit"),
                    });
                }
            }
        }
        if digits.len() % 2 == 1 {
            let (column, _) = group[group.len() - 1];
            return Err(HexError {
                column,
                message: std::format!(
                    "column {column}: odd number of hex digits ({}) in the group starting at column {group_start}; \
                     a byte is two digits and separators go between bytes",
                    digits.len()
                ),
            });
        }
        bytes.extend(digits.chunks_exact(2).map(|pair| pair[0] << 4 | pair[1]));
        rest = tail;
    }
    Ok(bytes)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_usual_spellings_give_the_same_bytes() {
        let want = std::vec![0x02, 0x12, 0x4d, 0xAB];
        for text in [
            "02124dab",
            "02124DAB",
            "0x02124dab",
            "0X02124dab",
            "02 12 4d ab",
            "02:12:4d:ab",
            "02-12-4D-AB",
            "0x02 0x12 0x4d 0xab",
            "02  12\t4d ab",
            "0212 4dab",
            "0x0212:0x4dab",
        ] {
            assert_eq!(parse(text), Ok(want.clone()), "{text}");
        }
        assert_eq!(parse(""), Ok(std::vec![]));
    }

    #[test]
    fn errors_say_which_character_and_where() {
        let e = parse("0212zz").unwrap_err();
        assert_eq!(e.column, 5);
        assert_eq!(e.message, "column 5: 'z' is not a hex digit");
        assert_eq!(parse("02 12 O4").unwrap_err().column, 7);
        assert_eq!(parse("é0").unwrap_err().message, "column 1: 'é' is not a hex digit");
        // A separator inside a byte.
        let e = parse("02 1 2").unwrap_err();
        assert_eq!(e.column, 4);
        assert!(e.message.contains("odd number of hex digits (1)"), "{}", e.message);
        assert_eq!(parse("021").unwrap_err().column, 3);
        assert_eq!(parse("02 0x").unwrap_err().column, 4);
        // `0x` only at the start of a group.
        assert_eq!(parse("020x12").unwrap_err().column, 4);
        assert_eq!(parse("02,12").unwrap_err().message, "column 3: ',' is not a hex digit");
    }
}
