//! Authentication pages and their assembly (module docs, "Authentication").
//!
//! Pages are kept per aircraft and page number, several distinct pages per
//! number ([`CANDIDATES`]), each with when it was first and last heard, its
//! counter, transmitter and place in the aircraft's sequence of received
//! pages. Nothing is dropped because a page 0 arrived: several messages are
//! in flight at once (RFC 9575's schedule sends a Manifest as a burst every
//! second while a Link or a Wrapper trickles in one page per second, all of
//! Authentication type 5 with overlapping page numbers), so messages are
//! assembled per page 0, not per aircraft.
//!
//! For each page 0 heard, [`Aircraft::authentications`] proposes page sets,
//! each with how its pages are known to belong together
//! ([`Provenance`]):
//!
//! 1. **one frame**: every page in the Message Pack that carried page 0;
//! 2. **one burst**: page 0 and then pages 1, 2, … received one right after
//!    the other from its transmitter (no other Authentication page from the
//!    aircraft in between), their counters either all page 0's or page 0's
//!    plus the page number, within [`BURST_SPAN_S`];
//! 3. **parity**: when page 0 announces a FEC page (RFC 9575 §5: a Last
//!    Page Index beyond what its Length needs), the set of candidates, one
//!    per page, whose Authentication Payloads XOR to zero — a search over at
//!    most [`PARITY_SEARCH_LEAVES`] sets, nearest in time to page 0 first;
//! 4. **scattered**: for each page the candidate heard nearest in time to
//!    page 0 — pages that may come from two messages.
//!
//! A set may lack one page when page 0 announces FEC (it can be rebuilt).
//! One frame and one burst count as together only when a FEC page, if
//! announced, matches; parity counts as together only when no page is
//! missing. The verifier (`trust::drip`) calls a failing signature a
//! forgery only over pages that are together.

use alloc::vec::Vec;

use super::{AUTH_PAGES, Aircraft, Received};
use crate::auth::Authentication;
use crate::transport::{MAX_PACK_MESSAGES, MESSAGE_SIZE, Transport};
use crate::{AuthType, Since2019};

/// Distinct pages kept per page number (the least recently heard goes).
pub const CANDIDATES: usize = 6;
/// Frames of the pack transports kept with their messages (what an
/// extended-transport DRIP Wrapper signs).
const FRAMES: usize = 4;
/// Longest a burst of pages may take from page 0 to its last page (s).
pub const BURST_SPAN_S: f64 = 2.0;
/// Most page sets the parity search looks at per page 0.
pub const PARITY_SEARCH_LEAVES: usize = 1024;
/// Octets of a page's Authentication Payload (bytes 2–24).
const PAYLOAD: core::ops::Range<usize> = 2..25;
/// Page 0 data octets, and octets of data on every further page.
const FIRST_DATA: usize = 17;
const PAGE_DATA: usize = 23;

/// How the pages of an assembled message are known to belong together.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Provenance {
    /// Every page in one frame (a Message Pack).
    OneFrame,
    /// One contiguous burst from one transmitter (module docs).
    Burst,
    /// A FEC parity page that matches the other pages.
    Parity,
    /// Pages heard apart that may belong to two messages.
    Scattered,
}

/// A complete authentication, assembled from its pages.
#[derive(Debug, Clone, PartialEq)]
pub struct AssembledAuth {
    /// The authentication type.
    pub auth_type: AuthType,
    /// Page 0's timestamp.
    pub timestamp: Since2019,
    /// The data: page 0's 17 bytes and 23 per further page, cut to page 0's
    /// length (a missing page's share is zeros: see `pages`).
    pub data: Vec<u8>,
    /// The pages chosen, 0..=last page index, as received (`None`: missing,
    /// to be rebuilt from the FEC page).
    pub pages: Vec<Option<[u8; MESSAGE_SIZE]>>,
    /// How the pages are known to belong together.
    pub provenance: Provenance,
    /// Whether the pages are together: one frame or one burst with a
    /// matching FEC page if one is announced, or a matching FEC page with
    /// no page missing.
    pub together: bool,
    /// When page 0 was first heard (s).
    pub first_heard: f64,
    /// When the newest page was last heard (s).
    pub time: f64,
    /// The other messages of the frame page 0 came in, when it came in a
    /// Message Pack with all its pages (what an extended Wrapper signs).
    pub pack: Vec<[u8; MESSAGE_SIZE]>,
}

/// One distinct page as received.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Page {
    bytes: [u8; MESSAGE_SIZE],
    first: f64,
    last: f64,
    counter: u8,
    transport: Transport,
    address: [u8; 6],
    /// Place of its latest reception in the aircraft's sequence of pages.
    seq: u32,
}

impl Page {
    fn same_frame(&self, other: &Page) -> bool {
        self.last == other.last
            && self.counter == other.counter
            && self.address == other.address
            && self.transport == other.transport
    }
}

/// The messages of one frame (pack transports).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Frame {
    time: f64,
    counter: u8,
    transport: Transport,
    address: [u8; 6],
    messages: [[u8; MESSAGE_SIZE]; MAX_PACK_MESSAGES],
    count: usize,
}

/// The Authentication pages of an aircraft (module docs).
#[derive(Debug, Clone, Copy)]
pub(super) struct AuthPages {
    pages: [[Option<Page>; CANDIDATES]; AUTH_PAGES],
    seq: u32,
    frames: [Option<Frame>; FRAMES],
}

fn parity_of<'a>(pages: impl Iterator<Item = &'a [u8; MESSAGE_SIZE]>) -> [u8; PAGE_DATA] {
    let mut parity = [0u8; PAGE_DATA];
    for page in pages {
        for (p, b) in parity.iter_mut().zip(&page[PAYLOAD]) {
            *p ^= b;
        }
    }
    parity
}

/// Whether page 0 announces a FEC page: its Last Page Index exceeds what
/// its Length needs (RFC 9575 §5.2).
fn announces_fec(first: &[u8; MESSAGE_SIZE]) -> bool {
    let (last_page_index, length) = (usize::from(first[2]), usize::from(first[3]));
    last_page_index > length.saturating_sub(FIRST_DATA).div_ceil(PAGE_DATA)
}

impl AuthPages {
    pub(super) const EMPTY: AuthPages =
        AuthPages { pages: [[None; CANDIDATES]; AUTH_PAGES], seq: 0, frames: [None; FRAMES] };

    /// Files one page.
    pub(super) fn file(&mut self, auth: &Authentication, received: &Received) {
        self.seq = self.seq.wrapping_add(1);
        let page = Page {
            bytes: *auth.as_bytes(),
            first: received.time,
            last: received.time,
            counter: received.counter,
            transport: received.transport,
            address: received.address,
            seq: self.seq,
        };
        self.insert(usize::from(auth.page().number()), page);
    }

    fn insert(&mut self, number: usize, page: Page) {
        let Some(slots) = self.pages.get_mut(number) else { return };
        if let Some(known) = slots.iter_mut().flatten().find(|p| p.bytes == page.bytes) {
            let first = known.first.min(page.first);
            if page.last >= known.last {
                *known = page;
            }
            known.first = first;
            return;
        }
        let slot = match slots.iter().position(Option::is_none) {
            Some(free) => free,
            None => {
                let oldest = slots
                    .iter()
                    .enumerate()
                    .min_by(|a, b| a.1.map_or(f64::MIN, |p| p.last).total_cmp(&b.1.map_or(f64::MIN, |p| p.last)));
                match oldest {
                    Some((i, Some(old))) if old.last <= page.last => i,
                    _ => return,
                }
            }
        };
        if let Some(entry) = slots.get_mut(slot) {
            *entry = Some(page);
        }
    }

    /// Notes a message of a pack-transport frame (for the extended Wrapper).
    pub(super) fn note_frame_message(&mut self, received: &Received) {
        if !received.transport.carries_pack() {
            return;
        }
        let bytes = received.message.encode();
        let same = |f: &Frame| {
            f.time == received.time
                && f.counter == received.counter
                && f.address == received.address
                && f.transport == received.transport
        };
        if let Some(frame) = self.frames.iter_mut().flatten().find(|f| same(f)) {
            if let Some(slot) = frame.messages.get_mut(frame.count) {
                *slot = bytes;
                frame.count += 1;
            }
            return;
        }
        let mut frame = Frame {
            time: received.time,
            counter: received.counter,
            transport: received.transport,
            address: received.address,
            messages: [[0; MESSAGE_SIZE]; MAX_PACK_MESSAGES],
            count: 1,
        };
        frame.messages[0] = bytes;
        self.frames.rotate_right(1);
        self.frames[0] = Some(frame);
    }

    /// Takes the other aircraft's pages in (a merge).
    pub(super) fn absorb(&mut self, other: AuthPages) {
        for (number, slots) in other.pages.iter().enumerate() {
            for page in slots.iter().flatten() {
                self.insert(number, *page);
            }
        }
        for frame in other.frames.iter().flatten() {
            if let Some(slot) = self.frames.iter_mut().find(|f| f.is_none_or(|f| f.time < frame.time)) {
                *slot = Some(*frame);
            }
        }
    }

    fn candidates(&self, number: usize) -> impl Iterator<Item = &Page> {
        self.pages.get(number).into_iter().flatten().flatten()
    }

    /// The page sets proposed for one page 0 (module docs).
    fn proposals(&self, first: &Page) -> Vec<(Vec<Option<Page>>, Provenance)> {
        let last_page_index = usize::from(first.bytes[2]);
        let auth_type = first.bytes[1] >> 4;
        let fits = |p: &&Page| p.bytes[1] >> 4 == auth_type;
        let fec = announces_fec(&first.bytes);
        let complete = |set: &[Option<Page>]| set.iter().filter(|p| p.is_none()).count() <= usize::from(fec);
        let mut out: Vec<(Vec<Option<Page>>, Provenance)> = Vec::new();
        let mut propose = |set: Vec<Option<Page>>, provenance| {
            if complete(&set) && !out.iter().any(|(s, _)| *s == set) {
                out.push((set, provenance));
            }
        };
        // 1. One frame.
        let one_frame = (0..=last_page_index)
            .map(|n| {
                if n == 0 {
                    Some(*first)
                } else {
                    self.candidates(n).filter(fits).find(|p| p.same_frame(first)).copied()
                }
            })
            .collect();
        propose(one_frame, Provenance::OneFrame);
        // 2. One burst.
        let mut burst = alloc::vec![Some(*first)];
        let mut previous = *first;
        for n in 1..=last_page_index {
            let next = self.candidates(n).filter(fits).find(|p| {
                p.seq == previous.seq.wrapping_add(1)
                    && p.address == first.address
                    && p.transport == first.transport
                    && p.last - first.last <= BURST_SPAN_S
                    && p.last >= first.last
                    && (p.counter == first.counter || p.counter == first.counter.wrapping_add(n as u8))
            });
            // A lost page was never received: the next one follows the one
            // before the gap in the sequence (its counter still counts it).
            if let Some(page) = next {
                previous = *page;
            }
            burst.push(next.copied());
        }
        propose(burst, Provenance::Burst);
        // 3. Parity, nearest in time first.
        let nearest = |n: usize| {
            let mut pages: Vec<Page> = self.candidates(n).filter(fits).copied().collect();
            pages.sort_by(|a, b| (a.last - first.last).abs().total_cmp(&(b.last - first.last).abs()));
            pages
        };
        let lists: Vec<Vec<Page>> = (1..=last_page_index).map(nearest).collect();
        if fec && let Some(set) = parity_search(first, &lists) {
            propose(set, Provenance::Parity);
        }
        // 4. Scattered: the nearest of each.
        let scattered = core::iter::once(Some(*first)).chain(lists.iter().map(|l| l.first().copied())).collect();
        propose(scattered, Provenance::Scattered);
        out
    }

    /// The assembled authentications (module docs).
    fn assemble(&self) -> Vec<AssembledAuth> {
        let mut firsts: Vec<&Page> = self.candidates(0).collect();
        firsts.sort_by(|a, b| b.last.total_cmp(&a.last));
        let mut out = Vec::new();
        for first in firsts {
            let Ok(decoded) = Authentication::decode(&first.bytes) else { continue };
            let Some(header) = decoded.page().header() else { continue };
            let fec = announces_fec(&first.bytes);
            for (set, provenance) in self.proposals(first) {
                let complete = set.iter().all(Option::is_some);
                let pages: Vec<Option<[u8; MESSAGE_SIZE]>> = set.iter().map(|p| p.map(|p| p.bytes)).collect();
                let parity_holds = !fec || (complete && parity_of(pages.iter().flatten()) == [0; PAGE_DATA]);
                let together = match provenance {
                    Provenance::OneFrame | Provenance::Burst => parity_holds,
                    Provenance::Parity => complete,
                    Provenance::Scattered => false,
                };
                let mut data = Vec::with_capacity(FIRST_DATA + PAGE_DATA * pages.len());
                for (n, page) in pages.iter().enumerate() {
                    let range = if n == 0 { 8..25 } else { PAYLOAD };
                    match page {
                        Some(bytes) => data.extend_from_slice(&bytes[range]),
                        None => data.extend(core::iter::repeat_n(0, range.len())),
                    }
                }
                data.truncate(usize::from(header.length));
                let pack = match provenance {
                    Provenance::OneFrame if complete => self
                        .frames
                        .iter()
                        .flatten()
                        .find(|f| {
                            f.time == first.last
                                && f.counter == first.counter
                                && f.address == first.address
                                && f.transport == first.transport
                        })
                        .map(|f| f.messages.iter().take(f.count).copied().collect())
                        .unwrap_or_default(),
                    _ => Vec::new(),
                };
                out.push(AssembledAuth {
                    auth_type: decoded.auth_type(),
                    timestamp: header.timestamp,
                    data,
                    time: set.iter().flatten().map(|p| p.last).fold(first.last, f64::max),
                    first_heard: first.first,
                    pages,
                    provenance,
                    together,
                    pack,
                });
            }
        }
        out
    }
}

/// A set of one candidate per page (page 0 given) whose payloads XOR to
/// zero, depth first over `lists` (nearest first), at most
/// [`PARITY_SEARCH_LEAVES`] complete sets looked at.
fn parity_search(first: &Page, lists: &[Vec<Page>]) -> Option<Vec<Option<Page>>> {
    let mut chosen: Vec<usize> = Vec::with_capacity(lists.len());
    let mut leaves = 0usize;
    let start = parity_of(core::iter::once(&first.bytes));
    fn walk(
        lists: &[Vec<Page>],
        depth: usize,
        parity: [u8; PAGE_DATA],
        chosen: &mut Vec<usize>,
        leaves: &mut usize,
    ) -> bool {
        let Some(list) = lists.get(depth) else {
            *leaves += 1;
            return parity == [0; PAGE_DATA];
        };
        for (i, page) in list.iter().enumerate() {
            if *leaves >= PARITY_SEARCH_LEAVES {
                return false;
            }
            let mut next = parity;
            for (p, b) in next.iter_mut().zip(&page.bytes[PAYLOAD]) {
                *p ^= b;
            }
            chosen.push(i);
            if walk(lists, depth + 1, next, chosen, leaves) {
                return true;
            }
            chosen.pop();
        }
        false
    }
    if !walk(lists, 0, start, &mut chosen, &mut leaves) {
        return None;
    }
    let mut set = alloc::vec![Some(*first)];
    set.extend(chosen.iter().zip(lists).map(|(&i, list)| list.get(i).copied()));
    Some(set)
}

impl Aircraft {
    /// Every authentication assembled from the pages received, one or more
    /// page sets per page 0 heard, most recently heard page 0 first (module
    /// docs).
    pub fn authentications(&self) -> Vec<AssembledAuth> {
        self.auth_pages.assemble()
    }

    /// The most recent complete authentication whose pages are together, else
    /// the most recent one (module docs).
    pub fn authentication(&self) -> Option<AssembledAuth> {
        let all = self.authentications();
        let together = all.iter().position(|a| a.together && a.pages.iter().all(Option::is_some));
        let complete = all.iter().position(|a| a.pages.iter().all(Option::is_some));
        together.or(complete).and_then(|i| all.into_iter().nth(i))
    }
}
