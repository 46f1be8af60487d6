//! The number of threads changes the wall time and nothing else: 1 and 2 jobs give the same
//! samples, bit for bit, and so the same estimates.

use mobot_supermodularity::measure::{Options, measure};
use mobot_supermodularity::model::Models;
use mobot_supermodularity::spaces::Circuit;

#[test]
fn one_and_two_jobs_give_identical_samples_and_estimates() {
    // prim-push: the cheapest space (a few simulated seconds a sample); every model.
    let options = |jobs| Options {
        samples: 9,
        jobs,
        seed: 11,
        models: Models::Any,
    };
    let one = measure(Circuit::PrimPush, &options(1)).unwrap();
    let two = measure(Circuit::PrimPush, &options(2)).unwrap();
    for (a, b) in one.samples.iter().zip(&two.samples) {
        println!("{} {} {}", a.index, a.model, a.trial.detail);
        assert_eq!(a, b);
        assert_eq!(a.trial.value.to_bits(), b.trial.value.to_bits());
    }
    assert_eq!(one.samples.len(), 9);
    assert_eq!(one.estimate, two.estimate);
    assert_eq!(one.per_model, two.per_model);
    // Three samples per model, in turn.
    assert!(
        one.per_model.iter().all(|(_, e)| e.trials == 3),
        "{:?}",
        one.per_model
    );
}

#[test]
fn no_samples_or_no_jobs_is_an_error() {
    let o = Options {
        samples: 0,
        jobs: 1,
        seed: 0,
        models: Models::Ring,
    };
    assert!(measure(Circuit::Align, &o).is_err());
    assert!(
        measure(
            Circuit::Align,
            &Options {
                samples: 1,
                jobs: 0,
                ..o
            }
        )
        .is_err()
    );
}
