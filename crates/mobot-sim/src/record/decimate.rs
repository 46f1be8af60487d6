//! At most a fixed number of items of a stream of unknown length, evenly spaced, and always its
//! last: the renderer keeps a recording's poses and events this way, so that its memory does not
//! grow with the recording's length.
//!
//! Every `stride`-th item is kept (starting with the first); when `cap` are kept, every other one
//! is dropped and the stride doubles. So what is kept is items `0, s, 2s, ...` for a power of two
//! `s`, fewer than `cap` of them, plus the stream's last item.

/// Items of a stream, decimated evenly to fewer than `cap` (plus the last).
pub(super) struct Decimated<T> {
    cap: usize,
    stride: u64,
    seen: u64,
    kept: Vec<T>,
    /// The newest item, when it is not among `kept`.
    last: Option<T>,
}

impl<T> Decimated<T> {
    /// Keeps fewer than `cap` items (`cap` is made even and at least 2).
    pub(super) fn new(cap: usize) -> Self {
        Decimated {
            cap: cap.max(2).next_multiple_of(2),
            stride: 1,
            seen: 0,
            kept: Vec::new(),
            last: None,
        }
    }

    /// Takes the next item of the stream.
    pub(super) fn push(&mut self, x: T) {
        if self.seen % self.stride == 0 {
            self.kept.push(x);
            self.last = None;
            if self.kept.len() == self.cap {
                // The newest is at an odd index: it goes, but stays the last.
                self.last = self.kept.pop();
                let mut i = 0;
                self.kept.retain(|_| {
                    i += 1;
                    i % 2 == 1
                });
                self.stride *= 2;
            }
        } else {
            self.last = Some(x);
        }
        self.seen += 1;
    }

    /// How many items the stream has had.
    pub(super) fn seen(&self) -> u64 {
        self.seen
    }

    /// How many are held now (fewer than the cap, plus the last).
    #[cfg(test)]
    pub(super) fn held(&self) -> usize {
        self.kept.len() + usize::from(self.last.is_some())
    }

    /// What was kept, in stream order, ending with the stream's last item.
    pub(super) fn into_vec(self) -> Vec<T> {
        let mut v = self.kept;
        v.extend(self.last);
        v
    }
}

#[cfg(test)]
mod tests {
    use super::Decimated;

    #[test]
    fn a_short_stream_is_kept_whole() {
        let mut d = Decimated::new(16);
        (0..15u64).for_each(|i| d.push(i));
        assert_eq!(d.into_vec(), (0..15).collect::<Vec<_>>());
    }

    #[test]
    fn a_long_stream_is_kept_evenly_with_its_first_and_last() {
        for n in [16u64, 17, 100, 1000, 1 << 20, (1 << 20) + 3] {
            let mut d = Decimated::new(16);
            for i in 0..n {
                d.push(i);
                assert!(d.held() <= 16, "{n}: {} held after {i}", d.held());
            }
            assert_eq!(d.seen(), n);
            let v = d.into_vec();
            assert_eq!(v[0], 0);
            assert_eq!(*v.last().unwrap(), n - 1, "{n}: the last is kept");
            assert!(
                v.len() >= 8,
                "{n}: at least half the cap is used ({})",
                v.len()
            );
            // Evenly spaced, but for the last.
            let stride = v[1] - v[0];
            assert!(stride.is_power_of_two());
            assert!(v[..v.len() - 1].windows(2).all(|w| w[1] - w[0] == stride));
            assert!(
                n - 1 - v[v.len() - 2] <= stride,
                "{n}: no gap before the last"
            );
        }
    }
}
