//! DRIP forward error correction over Authentication pages (RFC 9575 §5):
//! joining the pages of one Authentication message, checking the parity
//! page and rebuilding one lost page from it.
//!
//! Over Bluetooth 4 every page is its own frame, and "FEC ... MUST be used".
//! The sender puts, after the authentication data (page 0's `Length`
//! octets), an Additional Data Length octet (ADL), null padding up to the
//! next page and one page of parity: the XOR of the 23-octet Authentication
//! Payloads of every page before it (page 0's payload is its `Last Page
//! Index`, `Length`, timestamp and first 17 data octets). ADL counts the
//! padding and the parity; `Last Page Index` counts the parity page. So
//! the XOR of all payloads, the parity page's included, is zero, and the
//! XOR of all but one is the missing one.
//!
//! A joined message is accepted only when its layout holds: every page of
//! type 0x2 with its own page number and one authentication type; with
//! FEC, `17 + 23·LastPageIndex = Length + 1 + ADL`, ADL ≥ 23, zero padding
//! and the parity; a rebuilt page 0 with `LastPageIndex` < 16 and
//! `Length` ≤ 201 (§5.2). (The RFC's decode-check pseudo-code is off by
//! one octet: it leaves out the ADL octet; the example messages follow the
//! arithmetic above.)

use alloc::vec::Vec;

use super::DripError;
use crate::MESSAGE_SIZE;

/// Octets of a page's Authentication Payload.
pub const PAYLOAD_LEN: usize = 23;
/// Data octets on page 0.
const FIRST_DATA: usize = 17;
/// The largest DRIP authentication data, SAM Type included (§3.2.3).
pub const MAX_LENGTH: usize = 201;

/// Octet offsets of an Authentication page.
mod field {
    use core::ops::Range;
    /// Message type (high nibble) and protocol version.
    pub const HEADER: usize = 0;
    /// Authentication type (high nibble) and page number.
    pub const PAGE_HEADER: usize = 1;
    /// The Authentication Payload.
    pub const PAYLOAD: Range<usize> = 2..25;
    /// Page 0: Last Page Index, Length, timestamp.
    pub const LAST_PAGE_INDEX: usize = 2;
    pub const LENGTH: usize = 3;
    pub const TIMESTAMP: Range<usize> = 4..8;
    /// Page 0's data.
    pub const FIRST_DATA: Range<usize> = 8..25;
}

/// One Authentication message, joined from its pages.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Joined {
    /// The authentication type (4 bits).
    pub auth_type: u8,
    /// Page 0's timestamp, seconds since 2019.
    pub timestamp: u32,
    /// The authentication data, page 0's `Length` octets.
    pub data: Vec<u8>,
    /// Whether a parity page was present (and checked).
    pub fec: bool,
    /// The page rebuilt from the parity, if one was.
    pub rebuilt: Option<u8>,
}

fn payload(page: &[u8; MESSAGE_SIZE]) -> &[u8] {
    &page[field::PAYLOAD]
}

fn xor_into(acc: &mut [u8; PAYLOAD_LEN], page: &[u8]) {
    for (a, b) in acc.iter_mut().zip(page) {
        *a ^= b;
    }
}

/// The smallest Last Page Index that holds `length` octets, FEC aside.
pub fn pages_for(length: usize) -> usize {
    length.saturating_sub(FIRST_DATA).div_ceil(PAYLOAD_LEN)
}

/// Joins the pages `0..=LastPageIndex` of one message (`None`: not
/// received). At most one may be missing, and only when the message carries
/// FEC (module docs).
pub fn join(pages: &[Option<[u8; MESSAGE_SIZE]>]) -> Result<Joined, DripError> {
    let count = pages.len();
    if count == 0 || count > 16 {
        return Err(DripError::Pages { problem: "a message has 1 to 16 pages" });
    }
    let missing: Vec<usize> = pages.iter().enumerate().filter(|(_, p)| p.is_none()).map(|(i, _)| i).collect();
    let Some(sample) = pages.iter().flatten().next() else {
        return Err(DripError::Pages { problem: "no page received" });
    };
    if missing.len() > 1 {
        return Err(DripError::Pages { problem: "more than one page missing" });
    }
    let auth_type = sample[field::PAGE_HEADER] >> 4;
    let mut full = Vec::with_capacity(count);
    let mut parity = [0u8; PAYLOAD_LEN];
    for (number, page) in pages.iter().enumerate() {
        if let Some(page) = page {
            if page[field::HEADER] >> 4 != 0x2 {
                return Err(DripError::Pages { problem: "a page that is not an Authentication message" });
            }
            if usize::from(page[field::PAGE_HEADER] & 0x0F) != number || page[field::PAGE_HEADER] >> 4 != auth_type {
                return Err(DripError::Pages { problem: "a page out of place or of another authentication type" });
            }
            xor_into(&mut parity, payload(page));
        }
        full.push(*page);
    }
    let rebuilt = missing.first().copied();
    if let Some(lost) = rebuilt {
        let mut page = [0u8; MESSAGE_SIZE];
        page[field::HEADER] = sample[field::HEADER];
        page[field::PAGE_HEADER] = (auth_type << 4) | lost as u8;
        page[field::PAYLOAD].copy_from_slice(&parity);
        full[lost] = Some(page);
        parity = [0; PAYLOAD_LEN];
    }
    let first = full[0].ok_or(DripError::Pages { problem: "page 0 missing" })?;
    let last_page_index = usize::from(first[field::LAST_PAGE_INDEX]);
    let length = usize::from(first[field::LENGTH]);
    // §5.2: a rebuilt page 0's "Last Page Index and Length fields are
    // REQUIRED to be sanity checked": LPI < 16, Length ≤ 201.
    if last_page_index + 1 != count || (rebuilt == Some(0) && length > MAX_LENGTH) {
        return Err(DripError::Pages { problem: "Last Page Index or Length does not fit the pages" });
    }
    let mut data = Vec::with_capacity(FIRST_DATA + PAYLOAD_LEN * last_page_index);
    data.extend_from_slice(&first[field::FIRST_DATA]);
    for page in full.iter().skip(1).flatten() {
        data.extend_from_slice(payload(page));
    }
    let fec = last_page_index > pages_for(length);
    if !fec {
        if rebuilt.is_some() {
            return Err(DripError::Pages { problem: "a page missing and no FEC to rebuild it" });
        }
        if length > data.len() {
            return Err(DripError::Pages { problem: "Length exceeds the pages" });
        }
    } else {
        if parity != [0; PAYLOAD_LEN] {
            return Err(DripError::Pages { problem: "FEC parity does not match the pages" });
        }
        let adl = usize::from(data.get(length).copied().unwrap_or(0));
        let padding = data.get(length + 1..data.len() - PAYLOAD_LEN).unwrap_or(&[1]);
        if adl < PAYLOAD_LEN || length + 1 + adl != data.len() || padding.iter().any(|&b| b != 0) {
            return Err(DripError::Pages { problem: "FEC layout (Additional Data Length, padding) does not hold" });
        }
    }
    let timestamp = u32::from_le_bytes([first[4], first[5], first[6], first[7]]);
    data.truncate(length);
    Ok(Joined { auth_type, timestamp, data, fec, rebuilt: rebuilt.map(|r| r as u8) })
}

/// The pages of authentication `data` (at most 201 octets with FEC, 362
/// without) of `auth_type`, with page 0's `timestamp`, and with the FEC
/// page when `fec`: what a transmitter sends (for tests and test traffic).
pub fn paginate(auth_type: u8, timestamp: u32, data: &[u8], fec: bool) -> Result<Vec<[u8; MESSAGE_SIZE]>, DripError> {
    let too_long = DripError::Pages { problem: "authentication data too long for 16 pages" };
    let length = u8::try_from(data.len()).map_err(|_| too_long.clone())?;
    let mut body = data.to_vec();
    let mut last_page_index = pages_for(data.len());
    if fec {
        // ADL octet, then padding to the next page, then one parity page.
        let before_parity = pages_for(data.len() + 1);
        let total = FIRST_DATA + PAYLOAD_LEN * before_parity;
        body.push((total - data.len() - 1 + PAYLOAD_LEN) as u8);
        body.resize(total, 0);
        last_page_index = before_parity + 1;
    }
    if last_page_index > 15 {
        return Err(too_long);
    }
    body.resize(FIRST_DATA + PAYLOAD_LEN * last_page_index, 0);
    let mut pages = Vec::with_capacity(last_page_index + 1);
    let mut parity = [0u8; PAYLOAD_LEN];
    for number in 0..=last_page_index {
        let mut page = [0u8; MESSAGE_SIZE];
        page[field::HEADER] = 0x22;
        page[field::PAGE_HEADER] = (auth_type << 4) | number as u8;
        if number == 0 {
            page[field::LAST_PAGE_INDEX] = last_page_index as u8;
            page[field::LENGTH] = length;
            page[field::TIMESTAMP].copy_from_slice(&timestamp.to_le_bytes());
            page[field::FIRST_DATA].copy_from_slice(&body[..FIRST_DATA]);
        } else if fec && number == last_page_index {
            page[field::PAYLOAD].copy_from_slice(&parity);
        } else {
            let at = FIRST_DATA + PAYLOAD_LEN * (number - 1);
            page[field::PAYLOAD].copy_from_slice(&body[at..at + PAYLOAD_LEN]);
        }
        xor_into(&mut parity, payload(&page));
        pages.push(page);
    }
    Ok(pages)
}
