//! Authentication pages and their assembly (module docs, "Authentication").

use alloc::vec::Vec;

use super::{AUTH_PAGES, Aircraft};
use crate::auth::Authentication;
use crate::{AuthType, Since2019};

/// A complete authentication, assembled from its pages.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AssembledAuth {
    /// The authentication type.
    pub auth_type: AuthType,
    /// Page 0's timestamp.
    pub timestamp: Since2019,
    /// The data: page 0's 17 bytes and 23 per further page, cut to page 0's length.
    pub data: Vec<u8>,
}

/// The Authentication pages of an aircraft: the newest of each page number,
/// with its receive time.
#[derive(Debug, Clone, Copy)]
pub(super) struct AuthPages([Option<(f64, Authentication)>; AUTH_PAGES]);

impl AuthPages {
    pub(super) const EMPTY: AuthPages = AuthPages([None; AUTH_PAGES]);

    /// Files one page received at `time`.
    pub(super) fn file(&mut self, auth: &Authentication, time: f64) {
        let auth_pages = &mut self.0;
        let page = usize::from(auth.page().number());
        if page == 0 {
            let changed = match auth_pages.first() {
                Some(Some((_, old))) => old.auth_type() != auth.auth_type() || old.page() != auth.page(),
                _ => true,
            };
            if changed {
                // A new signature: pages received before it belong to the old one.
                for entry in auth_pages.iter_mut().skip(1) {
                    if entry.is_some_and(|(t, _)| t < time) {
                        *entry = None;
                    }
                }
            }
        }
        if let Some(entry) = auth_pages.get_mut(page) {
            *entry = Some((time, *auth));
        }
    }

    /// Takes the other aircraft's pages in (a merge): page by page, the newer.
    pub(super) fn absorb(&mut self, other: AuthPages) {
        for (mine, theirs) in self.0.iter_mut().zip(other.0) {
            if let Some(theirs) = theirs
                && mine.is_none_or(|(t, _)| t < theirs.0)
            {
                *mine = Some(theirs);
            }
        }
    }

    /// The assembled authentication (module docs).
    fn assemble(&self) -> Option<AssembledAuth> {
        let auth_pages = &self.0;
        let (_, first) = auth_pages.first()?.as_ref()?;
        let header = first.page().header()?;
        let (last_page_index, length, timestamp) = (header.last_page_index, header.length, header.timestamp);
        let mut out = Vec::with_capacity(crate::auth::max_length(last_page_index) as usize);
        out.extend_from_slice(first.page().data());
        for page in 1..=usize::from(last_page_index) {
            let (_, auth) = auth_pages.get(page)?.as_ref()?;
            if auth.auth_type() != first.auth_type() {
                return None;
            }
            out.extend_from_slice(auth.page().data());
        }
        out.truncate(usize::from(length));
        Some(AssembledAuth { auth_type: first.auth_type(), timestamp, data: out })
    }
}

impl Aircraft {
    /// The authentication, when all its pages are there (module docs).
    pub fn authentication(&self) -> Option<AssembledAuth> {
        self.auth_pages.assemble()
    }
}
