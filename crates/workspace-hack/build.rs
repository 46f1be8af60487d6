//! Empty: `syn` is a build-dependency only so that its host features match the wheel's.
fn main() {}
