//! The Wilson score interval for a binomial proportion: with `k` successes in `n` trials and
//! `z` the normal quantile, the interval is the set of `p` with
//! `(k/n − p)² ≤ z² p (1 − p) / n`, whose bounds are
//!
//! ```text
//!   ( p̂ + z²/2n  ±  z √( p̂(1−p̂)/n + z²/4n² ) ) / (1 + z²/n),   p̂ = k/n.
//! ```
//!
//! Unlike the normal (Wald) interval it stays inside [0, 1] and is not empty at 0/n or n/n,
//! which is where a completely supermodular circuit lands.

/// The two-sided 95 % normal quantile, Φ⁻¹(0.975).
pub const Z95: f64 = 1.959_963_984_540_054;

/// A proportion's estimate and interval.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Estimate {
    /// Successes.
    pub successes: u64,
    /// Trials.
    pub trials: u64,
    /// `successes / trials`.
    pub fraction: f64,
    /// Lower bound of the interval.
    pub low: f64,
    /// Upper bound of the interval.
    pub high: f64,
}

impl Estimate {
    /// Whether this interval lies entirely below `other`'s.
    pub fn below(&self, other: &Estimate) -> bool {
        self.high < other.low
    }
}

/// The Wilson score interval of `successes` in `trials` at quantile `z`; `None` if there are no
/// trials or more successes than trials.
pub fn wilson(successes: u64, trials: u64, z: f64) -> Option<Estimate> {
    if trials == 0 || successes > trials {
        return None;
    }
    let n = trials as f64;
    let p = successes as f64 / n;
    let z2 = z * z;
    let denominator = 1.0 + z2 / n;
    let centre = (p + z2 / (2.0 * n)) / denominator;
    let half = z / denominator * (p * (1.0 - p) / n + z2 / (4.0 * n * n)).sqrt();
    // At 0/n and n/n one bound is exactly 0 or 1 in exact arithmetic; say so exactly.
    let low = if successes == 0 {
        0.0
    } else {
        (centre - half).max(0.0)
    };
    let high = if successes == trials {
        1.0
    } else {
        (centre + half).min(1.0)
    };
    Some(Estimate {
        successes,
        trials,
        fraction: p,
        low,
        high,
    })
}

/// [`wilson`] at 95 %.
pub fn wilson95(successes: u64, trials: u64) -> Option<Estimate> {
    wilson(successes, trials, Z95)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The defining quadratic: a bound `p` of the interval satisfies
    /// `(p̂ − p)² = z² p (1 − p) / n`.
    fn residual(k: u64, n: u64, p: f64) -> f64 {
        let ph = k as f64 / n as f64;
        (ph - p).powi(2) - Z95 * Z95 * p * (1.0 - p) / n as f64
    }

    #[test]
    fn bounds_are_the_roots_of_the_score_quadratic() {
        for (k, n) in [(1, 10), (8, 10), (47, 100), (99, 100), (3, 7), (500, 1000)] {
            let e = wilson95(k, n).unwrap();
            assert!(residual(k, n, e.low).abs() < 1e-12, "{k}/{n}: {e:?}");
            assert!(residual(k, n, e.high).abs() < 1e-12, "{k}/{n}: {e:?}");
            assert!(e.low < e.fraction && e.fraction < e.high, "{k}/{n}: {e:?}");
        }
    }

    #[test]
    fn the_closed_form_by_hand_at_8_of_10() {
        // p̂ = 0.8, z² = 3.8415: centre = (0.8 + 0.19207) / 1.38415, half-width
        // = z / 1.38415 · √(0.016 + 0.0096036).
        let z2 = Z95 * Z95;
        let d = 1.0 + z2 / 10.0;
        let centre = (0.8 + z2 / 20.0) / d;
        let half = Z95 / d * (0.8f64 * 0.2 / 10.0 + z2 / 400.0).sqrt();
        let e = wilson95(8, 10).unwrap();
        assert!((e.low - (centre - half)).abs() < 1e-15);
        assert!((e.high - (centre + half)).abs() < 1e-15);
        // The textbook figures, to four places: [0.4902, 0.9433].
        assert!(
            (e.low - 0.4902).abs() < 5e-5 && (e.high - 0.9433).abs() < 5e-5,
            "{e:?}"
        );
    }

    #[test]
    fn none_and_all_succeeding_keep_a_nonempty_interval_inside_0_1() {
        for n in [1u64, 5, 30, 200] {
            let z2 = Z95 * Z95;
            let none = wilson95(0, n).unwrap();
            assert_eq!(none.low, 0.0);
            assert!((none.high - z2 / (n as f64 + z2)).abs() < 1e-15, "{none:?}");
            let all = wilson95(n, n).unwrap();
            assert_eq!(all.high, 1.0);
            assert!(
                (all.low - n as f64 / (n as f64 + z2)).abs() < 1e-15,
                "{all:?}"
            );
        }
    }

    #[test]
    fn no_trials_or_too_many_successes_have_no_interval() {
        assert_eq!(wilson95(0, 0), None);
        assert_eq!(wilson95(4, 3), None);
    }

    #[test]
    fn more_trials_narrow_the_interval() {
        let a = wilson95(5, 10).unwrap();
        let b = wilson95(50, 100).unwrap();
        assert!(b.high - b.low < a.high - a.low);
        assert!(wilson95(2, 100).unwrap().below(&wilson95(98, 100).unwrap()));
    }
}
