//! Measures, for docs/notes/world-range.md, how built-in scenarios fare moved away from the
//! origin: `cargo run -p mobot-sim --example world_range`, choosing with `NAMES`
//! (comma-separated built-ins), `SEEDS` and `OFFSETS_M` (metres, each run both ways on both
//! axes together). A moved file with a position beyond the valid range (±16 m) is refused, and
//! the refusal is printed.

#[path = "../tests/world_range/moved.rs"]
mod moved;

use mobot_sim::builtin::builtin;
use mobot_sim::scenario;
use moved::{outcome, translated};

fn main() {
    let env = |k: &str, d: &str| std::env::var(k).unwrap_or(d.into());
    let list = |s: String| -> Vec<f64> { s.split(',').map(|x| x.parse().unwrap()).collect() };
    let names = env("NAMES", "push-straight,couch-reorient");
    let seeds = list(env("SEEDS", "0,1"));
    let offsets = list(env("OFFSETS_M", "1,3,5,10,15"));
    for name in names.split(',') {
        let text = builtin(name).unwrap().toml;
        for &seed in &seeds {
            let seed = seed as u64;
            let home = outcome(text, seed);
            println!("{name} seed {seed}: at home {home:?}");
            for &metres in &offsets {
                for sign in [1.0, -1.0] {
                    let d = sign * metres * 1000.0;
                    let moved = translated(text, d, d);
                    if let Err(e) = scenario::parse("moved.toml", &moved) {
                        println!("{name} moved by ({d}, {d}) mm: refused: {e}");
                        continue;
                    }
                    let moved = outcome(&moved, seed);
                    println!(
                        "{name} seed {seed}: moved by ({d}, {d}) mm: {moved:?}, turn off by {:.3}°",
                        moved.1 - home.1
                    );
                }
            }
        }
    }
}
