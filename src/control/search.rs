//! The choice of the lock value (Sec. 4), one candidate per control tick: evenly spaced
//! values inside `K_i` are tried in order, and the middle of the longest run of usable
//! ones is chosen, as `swingarm::plan` does in one go.

use super::LockRange;

/// An incremental search over `count` candidates strictly inside a [`LockRange`] (its
/// ends, where `ⁱ∇θ̂_i = 0`, are left out): the balancing phase's progress in choosing
/// `ℓ`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LockSearch {
    range: LockRange,
    count: usize,
    next: usize,
    run: Option<usize>,
    best: Option<Span>,
}

/// Candidates `start..end`, all usable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Span {
    start: usize,
    end: usize,
}

impl LockSearch {
    /// A search of `count` candidates in `range`.
    pub(super) fn new(range: LockRange, count: usize) -> Self {
        LockSearch {
            range,
            count: count.max(1),
            next: 0,
            run: None,
            best: None,
        }
    }

    /// Candidate `k` (from 0).
    fn candidate(&self, k: usize) -> f64 {
        let LockRange { lower, upper } = self.range;
        lower + (upper - lower) * (k + 1) as f64 / (self.count + 1) as f64
    }

    /// The range searched.
    pub fn range(&self) -> LockRange {
        self.range
    }

    /// How many candidates were tried.
    pub fn tried(&self) -> usize {
        self.next
    }

    /// How many candidates there are.
    pub fn count(&self) -> usize {
        self.count
    }

    /// The candidate to try next; `None` once all were tried.
    pub fn pending(&self) -> Option<f64> {
        (self.next < self.count).then(|| self.candidate(self.next))
    }

    /// Records whether the pending candidate is usable.
    pub(super) fn record(&mut self, usable: bool) {
        if usable {
            self.run = self.run.or(Some(self.next));
            self.next += 1;
            if self.next >= self.count {
                self.close(self.next);
            }
        } else {
            self.close(self.next);
            self.next += 1;
        }
    }

    /// Ends the current run of usable candidates at `end` (exclusive).
    fn close(&mut self, end: usize) {
        if let Some(start) = self.run.take()
            && self.best.is_none_or(|best| end - start > best.end - best.start)
        {
            self.best = Some(Span { start, end });
        }
    }

    /// The middle of the longest run of usable candidates, once the search is over.
    pub fn chosen(&self) -> Option<f64> {
        let best = self.best.filter(|_| self.pending().is_none())?;
        Some(self.candidate((best.start + best.end - 1) / 2))
    }
}
