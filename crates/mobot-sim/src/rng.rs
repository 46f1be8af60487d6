//! Seeded, platform-independent random streams.
//!
//! Every source of randomness in the world is one of these streams, derived from the scenario seed
//! and a fixed stream label, so the same seed gives the same bits on every machine and thread count.

/// A SplitMix64 stream (Steele, Lea & Flood 2014): tiny state, good statistical quality for noise,
/// and trivially reproducible. Not cryptographic.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SeededStream {
    state: u64,
}

impl SeededStream {
    /// A stream starting from `seed`.
    pub fn new(seed: u64) -> Self {
        Self { state: seed }
    }

    /// A stream derived from a parent seed and a label (e.g. a body index and a purpose), so that
    /// independent consumers never share or shift each other's draws.
    pub fn derive(seed: u64, label: u64) -> Self {
        // Mix both through one SplitMix output each so nearby labels give unrelated streams.
        let mut a = Self::new(seed);
        let s = a.next_u64();
        let mut b = Self::new(s ^ label.wrapping_mul(0x9E37_79B9_7F4A_7C15));
        Self::new(b.next_u64())
    }

    /// The raw state, for hashing the world state.
    pub fn state(&self) -> u64 {
        self.state
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1), with 53 random bits.
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.uniform()
    }

    /// A standard normal draw (Box–Muller through libm, so it is bit-identical everywhere).
    pub fn gaussian(&mut self) -> f64 {
        // 1 - u is in (0, 1], so the log is finite.
        let u1 = 1.0 - self.uniform();
        let u2 = self.uniform();
        libm::sqrt(-2.0 * libm::log(u1)) * libm::cos(2.0 * core::f64::consts::PI * u2)
    }
}
