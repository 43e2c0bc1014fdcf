//! Authentication message (type 0x2): one page of a signature or other
//! authentication data.
//!
//! | byte | bits | field |
//! |---|---|---|
//! | 0 | 7–4 / 3–0 | message type 0x2 / protocol version |
//! | 1 | 7–4 | `auth_type` |
//! | 1 | 3–0 | `data_page` (0–15) |
//! | page 0: 2 | | `last_page_index` (< 16) |
//! | page 0: 3 | | `length` of the whole authentication data (≤ 17 + 23·last_page_index) |
//! | page 0: 4–7 | | `timestamp` (u32, s since 2019-01-01) |
//! | page 0: 8–24 | | `auth_data`, 17 bytes |
//! | pages 1–15: 2–24 | | `auth_data`, 23 bytes |

use crate::wire::{self, Bytes, FieldSpec};
use crate::{AuthType, DecodeError, EncodeError, ProtocolVersion, Since2019};

/// Field tables (see `spec/fields.csv`): page 0 and pages 1–15.
#[allow(missing_docs)]
pub mod field {
    use super::FieldSpec;
    pub use crate::wire::{MESSAGE_TYPE, PROTOCOL_VERSION};
    pub const AUTH_TYPE: FieldSpec = FieldSpec::bits("auth_type", 1, 4, 4);
    pub const DATA_PAGE: FieldSpec = FieldSpec::bits("data_page", 1, 0, 4);
    pub const LAST_PAGE_INDEX: FieldSpec = FieldSpec::bytes("last_page_index", 2, 1);
    pub const LENGTH: FieldSpec = FieldSpec::bytes("length", 3, 1);
    pub const TIMESTAMP: FieldSpec = FieldSpec::bytes("timestamp", 4, 4);
    pub const FIRST_PAGE_DATA: FieldSpec = FieldSpec::bytes("auth_data", 8, 17);
    pub const PAGE_DATA: FieldSpec = FieldSpec::bytes("auth_data", 2, 23);
    /// Page 0.
    pub const FIELDS_PAGE_0: &[FieldSpec] =
        &[MESSAGE_TYPE, PROTOCOL_VERSION, DATA_PAGE, AUTH_TYPE, LAST_PAGE_INDEX, LENGTH, TIMESTAMP, FIRST_PAGE_DATA];
    /// Pages 1–15.
    pub const FIELDS_PAGE_N: &[FieldSpec] = &[MESSAGE_TYPE, PROTOCOL_VERSION, DATA_PAGE, AUTH_TYPE, PAGE_DATA];
}

/// Message type code.
pub const MESSAGE_TYPE: u8 = 0x2;
/// Pages per authentication (`ODID_AUTH_MAX_PAGES`).
pub const MAX_PAGES: u8 = 16;
/// Data bytes on page 0.
pub const FIRST_PAGE_DATA_LEN: usize = 17;
/// Data bytes on pages 1–15.
pub const PAGE_DATA_LEN: usize = 23;

/// The largest `length` a page 0 may announce for `last_page_index`.
pub const fn max_length(last_page_index: u8) -> u32 {
    FIRST_PAGE_DATA_LEN as u32 + PAGE_DATA_LEN as u32 * last_page_index as u32
}

/// The header of an authentication, carried on page 0.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct FirstPageHeader {
    /// Index of the last page (0–15).
    pub last_page_index: u8,
    /// Length of the whole authentication data, bytes (≤ 17 + 23·last_page_index).
    pub length: u8,
    /// Time of the authentication.
    pub timestamp: Since2019,
}

/// One page of authentication data. Built only by [`AuthPage::first`] and
/// [`AuthPage::other`] (or decoded), so the page number and page 0's limits
/// always hold and encoding cannot produce another page.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct AuthPage {
    number: u8,
    header: FirstPageHeader,
    data: [u8; PAGE_DATA_LEN],
}

impl AuthPage {
    /// Page 0, checked as `encodeAuthMessage` does: `last_page_index` < 16 and
    /// `length` ≤ 17 + 23·`last_page_index`.
    pub fn first(
        last_page_index: u8,
        length: u8,
        timestamp: Since2019,
        data: [u8; FIRST_PAGE_DATA_LEN],
    ) -> Result<Self, EncodeError> {
        check_first(last_page_index, length).map_err(|PageZeroLimit { field, value, max }| {
            EncodeError::OutOfRange { field, value: value as f64, min: 0.0, max: max as f64, unknown: None }
        })?;
        let mut padded = [0u8; PAGE_DATA_LEN];
        padded[..FIRST_PAGE_DATA_LEN].copy_from_slice(&data);
        Ok(Self { number: 0, header: FirstPageHeader { last_page_index, length, timestamp }, data: padded })
    }

    /// Page 1–15.
    pub fn other(page: u8, data: [u8; PAGE_DATA_LEN]) -> Result<Self, EncodeError> {
        if !(1..MAX_PAGES).contains(&page) {
            return Err(EncodeError::OutOfRange {
                field: "data_page",
                value: page as f64,
                min: 1.0,
                max: 15.0,
                unknown: None,
            });
        }
        Ok(Self { number: page, header: NO_HEADER, data })
    }

    /// The page number, 0–15.
    pub fn number(&self) -> u8 {
        self.number
    }

    /// Page 0's header, `None` on other pages.
    pub fn header(&self) -> Option<FirstPageHeader> {
        (self.number == 0).then_some(self.header)
    }

    /// The page's data bytes (17 on page 0, 23 on the others).
    pub fn data(&self) -> &[u8] {
        if self.number == 0 { &self.data[..FIRST_PAGE_DATA_LEN] } else { &self.data }
    }
}

const NO_HEADER: FirstPageHeader = FirstPageHeader { last_page_index: 0, length: 0, timestamp: Since2019(0) };

/// A page 0 limit that does not hold: the field, its value, its maximum.
struct PageZeroLimit {
    field: &'static str,
    value: u32,
    max: u32,
}

impl From<PageZeroLimit> for DecodeError {
    fn from(PageZeroLimit { field, value, max }: PageZeroLimit) -> Self {
        DecodeError::OutOfRange { field, value, max }
    }
}

fn check_first(last_page_index: u8, length: u8) -> Result<(), PageZeroLimit> {
    // F3411 / reference `decodeAuthMessage`: "LastPageIndex < ODID_AUTH_MAX_PAGES".
    if last_page_index >= MAX_PAGES {
        return Err(PageZeroLimit {
            field: "last_page_index",
            value: last_page_index as u32,
            max: MAX_PAGES as u32 - 1,
        });
    }
    // The announced length must fit in the pages announced.
    if length as u32 > max_length(last_page_index) {
        return Err(PageZeroLimit { field: "length", value: length as u32, max: max_length(last_page_index) });
    }
    Ok(())
}

/// A decoded or built Authentication message: its 25-byte wire image, read
/// and written through typed accessors (see [`crate::Location`]). A value
/// always holds a valid page: page 0's limits are checked when it is decoded
/// or when its [`AuthPage`] is built.
///
/// ```
/// use ridx::{AuthPage, AuthType, Authentication, Since2019};
///
/// // Page 0 of a 2-page signature of 40 bytes (17 on page 0, 23 on page 1).
/// let page = AuthPage::first(1, 40, Since2019(250_000_000), *b"signature, part 1")?;
/// let auth = Authentication::new(AuthType::UAS_ID_SIGNATURE, page);
/// let received = Authentication::decode(&auth.encode())?;
/// assert_eq!(received.page().number(), 0);
/// assert_eq!(received.page().header().map(|h| h.length), Some(40));
/// // Page 0's limits: 40 bytes do not fit in 1 + 0 pages.
/// assert!(AuthPage::first(0, 40, Since2019(0), [0; 17]).is_err());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
pub struct Authentication(Bytes);

wire_image!(Authentication);

impl Authentication {
    /// An authentication page with protocol version 2.
    pub fn new(auth_type: AuthType, page: AuthPage) -> Self {
        let mut b = [0u8; 25];
        b[0] = wire::header(MESSAGE_TYPE, ProtocolVersion::F3411_22);
        let mut m = Self(b);
        m.set_auth_type(auth_type);
        m.set_page(page);
        m
    }

    /// Decodes an Authentication page. Page 0 is refused, as by the
    /// reference, if `last_page_index` ≥ 16 or `length` > 17 + 23·`last_page_index`.
    #[inline]
    pub fn decode(bytes: &Bytes) -> Result<Self, DecodeError> {
        wire::expect_type(bytes, MESSAGE_TYPE)?;
        Self::check_page(bytes)?;
        Ok(Self(*bytes))
    }

    /// The page rules of [`Authentication::decode`], the type aside.
    #[inline]
    pub(crate) fn check_page(b: &Bytes) -> Result<(), DecodeError> {
        if wire::get_bits(b, field::DATA_PAGE) == 0 {
            check_first(wire::get_u8(b, field::LAST_PAGE_INDEX), wire::get_u8(b, field::LENGTH))?;
        }
        Ok(())
    }

    code_field! {
        /// Authentication type.
        auth_type / set_auth_type / with_auth_type: AuthType = field::AUTH_TYPE
    }

    /// The page number, 0–15.
    #[inline(always)]
    pub const fn page_number(&self) -> u8 {
        wire::get_bits(&self.0, field::DATA_PAGE)
    }

    /// The page's data bytes (17 on page 0, 23 on the others).
    #[inline]
    pub fn data(&self) -> &[u8] {
        let f = if self.page_number() == 0 { field::FIRST_PAGE_DATA } else { field::PAGE_DATA };
        &self.0[f.byte..f.byte + f.len()]
    }

    /// The page.
    pub fn page(&self) -> AuthPage {
        let b = &self.0;
        let number = self.page_number();
        if number == 0 {
            let first: [u8; FIRST_PAGE_DATA_LEN] = wire::get_array(b, field::FIRST_PAGE_DATA);
            let mut data = [0u8; PAGE_DATA_LEN];
            data[..FIRST_PAGE_DATA_LEN].copy_from_slice(&first);
            let header = FirstPageHeader {
                last_page_index: wire::get_u8(b, field::LAST_PAGE_INDEX),
                length: wire::get_u8(b, field::LENGTH),
                timestamp: Since2019(wire::get_u32(b, field::TIMESTAMP)),
            };
            AuthPage { number, header, data }
        } else {
            AuthPage { number, header: NO_HEADER, data: wire::get_array(b, field::PAGE_DATA) }
        }
    }

    /// Replaces the page (number, page 0's header, data).
    pub fn set_page(&mut self, page: AuthPage) {
        let b = &mut self.0;
        wire::put_bits(b, field::DATA_PAGE, page.number);
        if let Some(header) = page.header() {
            wire::put_u8(b, field::LAST_PAGE_INDEX, header.last_page_index);
            wire::put_u8(b, field::LENGTH, header.length);
            wire::put_u32(b, field::TIMESTAMP, header.timestamp.0);
            let mut first = [0u8; FIRST_PAGE_DATA_LEN];
            first.copy_from_slice(page.data());
            wire::put_array(b, field::FIRST_PAGE_DATA, &first);
        } else {
            wire::put_array(b, field::PAGE_DATA, &page.data);
        }
    }

    /// This message with its page replaced.
    #[must_use]
    pub fn with_page(mut self, page: AuthPage) -> Self {
        self.set_page(page);
        self
    }
}

impl core::fmt::Debug for Authentication {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Authentication")
            .field("protocol_version", &self.protocol_version())
            .field("auth_type", &self.auth_type())
            .field("page", &self.page())
            .finish()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn page_zero_limits() {
        assert!(AuthPage::first(0, 17, Since2019(0), [0; 17]).is_ok());
        assert!(AuthPage::first(0, 18, Since2019(0), [0; 17]).is_err());
        assert!(AuthPage::first(15, 255, Since2019(0), [0; 17]).is_ok());
        assert!(AuthPage::first(16, 0, Since2019(0), [0; 17]).is_err());
        assert!(AuthPage::other(0, [0; 23]).is_err());
        assert!(AuthPage::other(16, [0; 23]).is_err());
        let mut b = [0u8; 25];
        b[0] = 0x22;
        b[2] = 1;
        b[3] = 41;
        assert_eq!(Authentication::decode(&b), Err(DecodeError::OutOfRange { field: "length", value: 41, max: 40 }));
    }

    proptest! {
        #[test]
        fn page_round_trips(mut b in proptest::array::uniform25(any::<u8>())) {
            b[0] = (b[0] & 0x0F) | (MESSAGE_TYPE << 4);
            if let Ok(m) = Authentication::decode(&b) {
                let rebuilt = Authentication::new(m.auth_type(), m.page()).with_protocol_version(m.protocol_version());
                prop_assert_eq!(rebuilt, m);
                let page = m.page();
                prop_assert_eq!(page.data(), m.data());
                prop_assert_eq!(m.page().number(), m.page_number());
            }
        }

        #[test]
        fn decode_encode_is_identity(mut b in proptest::array::uniform25(any::<u8>())) {
            b[0] = (b[0] & 0x0F) | (MESSAGE_TYPE << 4);
            if let Ok(m) = Authentication::decode(&b) {
                prop_assert_eq!(m.encode(), b);
            } else {
                prop_assert!(b[1] & 0x0F == 0);
            }
        }
    }
}
