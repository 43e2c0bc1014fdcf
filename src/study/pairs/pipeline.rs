//! A batch's events: each row pre-filtered, its kept pairs gathered and evaluated exactly, the verdicts counted.

use super::{Fleet, PROFILES};

/// `SPREAD[b]` has byte `l` equal to bit `l` of `b`: eight verdict bits
/// become eight byte counters, added with one instruction.
const SPREAD: [u64; 256] = {
    let mut t = [0u64; 256];
    let mut b = 0;
    while b < 256 {
        let mut l = 0;
        while l < 8 {
            t[b] |= (((b >> l) & 1) as u64) << (8 * l);
            l += 1;
        }
        b += 1;
    }
    t
};

/// Bit `l` of the result is byte `l` of `word`, for bytes that are 0 or 1:
/// the product's top byte collects byte `l` times `2^l` with no carry into it
/// (every lower byte of the product sums to below 256).
#[inline(always)]
pub(super) const fn flag_mask(word: u64) -> u8 {
    (word.wrapping_mul(0x0102_0408_1020_4080) >> 56) as u8
}

/// `SET_POSITIONS[m][r]`: the position of the `r`-th set bit of `m` (then
/// zeros): a mask's kept offsets in order (8 KiB).
pub(super) static SET_POSITIONS: [[u32; 8]; 256] = {
    let mut t = [[0u32; 8]; 256];
    let mut m = 0;
    while m < 256 {
        let (mut l, mut r) = (0, 0);
        while l < 8 {
            if (m >> l) & 1 == 1 {
                t[m][r] = l as u32;
                r += 1;
            }
            l += 1;
        }
        m += 1;
    }
    t
};

/// `SET_COUNTS[m]`: the number of set bits of `m`.
pub(super) const SET_COUNTS: [u8; 256] = {
    let mut t = [0u8; 256];
    let mut m = 0;
    while m < 256 {
        t[m] = (m as u32).count_ones() as u8;
        m += 1;
    }
    t
};

/// Per-bit event counters of [`Fleet::count_events`]: byte counters, emptied
/// into `u64`s before any byte can overflow.
struct Tally<'a> {
    bytes: [u64; 8],
    /// Additions since the last flush (at most 255).
    pending: u32,
    /// Bytes of the verdict word in use (`⌈6·intervals/8⌉`).
    words: usize,
    out: &'a mut [u64; 64],
}

impl Tally<'_> {
    #[inline]
    fn add(&mut self, v: u64) {
        for (c, acc) in self.bytes.iter_mut().enumerate().take(self.words) {
            *acc += SPREAD[((v >> (8 * c)) & 0xFF) as usize];
        }
        self.pending += 1;
        if self.pending == 255 {
            self.flush();
        }
    }

    fn flush(&mut self) {
        for (c, acc) in self.bytes.iter_mut().enumerate().take(self.words) {
            for l in 0..8 {
                self.out[8 * c + l] += (*acc >> (8 * l)) & 0xFF;
            }
            *acc = 0;
        }
        self.pending = 0;
    }
}

impl Fleet {
    /// Calls `f(i, j, verdicts)` for every pair with at least one violation,
    /// `i < j`, in order of `i` then `j`: the pre-filtered pipeline.
    pub fn for_each_event(&mut self, mut f: impl FnMut(usize, usize, u64)) {
        let n = self.len();
        let mut flags = core::mem::take(&mut self.flags);
        flags.resize(n, 0);
        let mut events = Vec::new();
        for a in 0..n {
            let end = self.sweep_end[a] as usize;
            self.prefilter_row(a, &mut flags[a + 1..end]);
            for (off, &keep) in flags[a + 1..end].iter().enumerate() {
                if keep != 0 {
                    let (i, j) = (self.order[a] as usize, self.order[a + 1 + off] as usize);
                    let (i, j) = (i.min(j), i.max(j));
                    let v = self.evaluate(i, j);
                    if v != 0 {
                        events.push((i, j, v));
                    }
                }
            }
        }
        self.flags = flags;
        events.sort_unstable_by_key(|&(i, j, _)| (i, j));
        for (i, j, v) in events {
            f(i, j, v);
        }
    }

    /// Calls `f(i, j, verdicts)` for every pair with at least one violation,
    /// evaluating every pair (the reference for the pre-filter).
    pub fn for_each_event_exhaustive(&self, mut f: impl FnMut(usize, usize, u64)) {
        for i in 0..self.len() {
            for j in i + 1..self.len() {
                let v = self.evaluate(i, j);
                if v != 0 {
                    f(i, j, v);
                }
            }
        }
    }

    /// Adds one to `counts[b]` for every set verdict bit `b` of every pair:
    /// the sweep's pipeline. Row by row, the pre-filter flags the kept
    /// pairs, they are gathered into a list, and only those are evaluated
    /// exactly ([`Fleet::evaluate`]); the verdicts are counted eight bits
    /// at a time.
    pub fn count_events(&mut self, counts: &mut [u64; 64]) {
        let n = self.len();
        let mut flags = core::mem::take(&mut self.flags);
        let mut survivors = core::mem::take(&mut self.survivors);
        let mut pending = core::mem::take(&mut self.pending);
        let mut verdicts = core::mem::take(&mut self.verdicts);
        flags.resize(n, 0);
        // Room for a whole row and the eight candidates a chunk writes past
        // the kept ones: sized once per batch, never zeroed per row.
        survivors.resize(n + 8, 0);
        let mut tally = Tally {
            bytes: [0; 8],
            pending: 0,
            words: (self.intervals.len() * PROFILES.len()).div_ceil(8),
            out: counts,
        };
        for a in 0..n {
            let end = self.sweep_end[a] as usize;
            let row = &mut flags[a + 1..end];
            self.prefilter_row(a, row);
            // Eight flags at a time and without branches (a row's kept pairs
            // are too scattered for a branch per flag or per word to be
            // predicted): the eight 0/1 bytes become an 8-bit mask, the
            // mask's set positions come from a table, all eight candidates
            // are written and the length advances by the mask's popcount.
            let mut kept = 0usize;
            let (chunks, remainder) = row.as_chunks::<8>();
            let mut base = (a + 1) as u32;
            for chunk in chunks {
                let word = u64::from_le_bytes(*chunk);
                let mask = flag_mask(word);
                // Whole u32 lanes from the table, so that the eight additions
                // and stores vectorise.
                let p = &SET_POSITIONS[mask as usize];
                let candidates = [
                    base + p[0],
                    base + p[1],
                    base + p[2],
                    base + p[3],
                    base + p[4],
                    base + p[5],
                    base + p[6],
                    base + p[7],
                ];
                if let Some(slot) = survivors.get_mut(kept..kept + 8) {
                    slot.copy_from_slice(&candidates);
                }
                // A table, not `count_ones`: x86-64's baseline has no POPCNT.
                kept += usize::from(SET_COUNTS[mask as usize]);
                base += 8;
            }
            for (o, &keep) in remainder.iter().enumerate() {
                if let Some(s) = survivors.get_mut(kept) {
                    *s = base + o as u32;
                }
                kept += usize::from(keep);
            }
            let row_survivors = survivors.get_mut(..kept).unwrap_or_default();
            // Sorted positions to aircraft.
            for s in row_survivors.iter_mut() {
                *s = self.order.get(*s as usize).copied().unwrap_or(0);
            }
            let i = self.order[a] as usize;
            self.evaluate_row(i, row_survivors, &mut pending, &mut verdicts);
            for &v in &verdicts {
                tally.add(v);
            }
        }
        tally.flush();
        self.flags = flags;
        self.survivors = survivors;
        self.pending = pending;
        self.verdicts = verdicts;
    }
}
