//! Seeds and draws. Every sample's configuration comes from its own seed, derived from the run
//! seed and the sample's index alone, so a sample is the same whichever thread runs it and
//! however many threads there are.

const GOLDEN_GAMMA: u64 = 0x9E37_79B9_7F4A_7C15;

/// SplitMix64's output function: a bijective mix of 64 bits.
pub const fn mix(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The seed of sample `index` of a run seeded `run_seed`: the `index`-th output of a SplitMix64
/// stream started at `run_seed` (computed directly, without the outputs before it).
pub const fn sample_seed(run_seed: u64, index: u64) -> u64 {
    mix(run_seed.wrapping_add(index.wrapping_add(1).wrapping_mul(GOLDEN_GAMMA)))
}

/// A SplitMix64 stream of draws for one sample's configuration.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Draw(u64);

impl Draw {
    /// A stream seeded with `seed`.
    pub const fn new(seed: u64) -> Self {
        Draw(seed)
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(GOLDEN_GAMMA);
        mix(self.0)
    }

    /// Uniform in [0, 1), 53 bits.
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    /// Uniform in 0..n (n ≥ 1).
    pub fn below(&mut self, n: u64) -> u64 {
        // Multiply-shift: unbiased enough for the handful of choices a space makes (n ≤ 4).
        ((self.next_u64() as u128 * n as u128) >> 64) as u64
    }

    /// True with probability `p`.
    pub fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sample_seeds_are_the_stream_of_the_run_seed() {
        let mut stream = Draw::new(42);
        for i in 0..10 {
            assert_eq!(sample_seed(42, i), stream.next_u64());
        }
    }

    #[test]
    fn draws_stay_in_their_ranges() {
        let mut d = Draw::new(7);
        for _ in 0..1000 {
            let u = d.uniform(-2.0, 3.0);
            assert!((-2.0..3.0).contains(&u));
            assert!(d.below(3) < 3);
        }
    }
}
