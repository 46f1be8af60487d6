//! Figure 10 from measurements: circuit X is below circuit Y ("Y is more supermodular") when
//! X's 95 % interval lies entirely below Y's; and a picture of that order with the intervals.

use std::fmt::Write;

use crate::measure::Measurement;

/// The pairs `(lower, higher)` of indices into `ms` whose intervals do not overlap, the lower
/// entirely below, keeping only the covering pairs (no `(a, c)` when `(a, b)` and `(b, c)` are
/// there): the arrows of a Hasse diagram.
pub fn covering_pairs(ms: &[Measurement]) -> Vec<(usize, usize)> {
    let below = |a: usize, b: usize| ms[a].estimate.below(&ms[b].estimate);
    let n = ms.len();
    let mut out = Vec::new();
    for a in 0..n {
        for b in 0..n {
            if below(a, b) && !(0..n).any(|c| below(a, c) && below(c, b)) {
                out.push((a, b));
            }
        }
    }
    out
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// An SVG picture: one row per circuit, highest fraction at the top, its 95 % interval as a bar
/// on a 0-1 axis with the estimate as a dot, and an arrow "more supermodular" from each circuit
/// to those just above it in the order.
pub fn svg(ms: &[Measurement]) -> String {
    let (left, width, row, top) = (150.0, 500.0, 50.0, 50.0);
    let mut rows: Vec<usize> = (0..ms.len()).collect();
    rows.sort_by(|&a, &b| ms[b].estimate.fraction.total_cmp(&ms[a].estimate.fraction));
    let y_of = |i: usize| top + row * rows.iter().position(|&r| r == i).unwrap() as f64;
    let x_of = |p: f64| left + width * p;
    let height = top + row * ms.len() as f64 + 30.0;
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{height}" viewBox="0 0 {w} {height}" font-family="sans-serif" font-size="13">"#,
        w = left + width + 60.0
    );
    let _ = writeln!(
        s,
        r##"<defs><marker id="arrow" markerWidth="8" markerHeight="8" refX="7" refY="4" orient="auto"><path d="M0,0 L8,4 L0,8 z" fill="#555"/></marker></defs>"##
    );
    let _ = writeln!(
        s,
        r#"<text x="{}" y="20" text-anchor="middle">Fraction of configuration space where the circuit functions correctly (95% Wilson)</text>"#,
        left + width / 2.0
    );
    // The axis, at the bottom.
    let axis_y = top + row * ms.len() as f64 - 15.0;
    let _ = writeln!(
        s,
        r##"<line x1="{}" y1="{axis_y}" x2="{}" y2="{axis_y}" stroke="#000"/>"##,
        x_of(0.0),
        x_of(1.0)
    );
    for t in 0..=10 {
        let p = t as f64 / 10.0;
        let _ = writeln!(
            s,
            r##"<line x1="{x}" y1="{axis_y}" x2="{x}" y2="{}" stroke="#000"/><text x="{x}" y="{}" text-anchor="middle" font-size="11">{p:.1}</text>"##,
            axis_y + 4.0,
            axis_y + 17.0,
            x = x_of(p)
        );
    }
    for (i, m) in ms.iter().enumerate() {
        let y = y_of(i);
        let e = &m.estimate;
        let _ = writeln!(
            s,
            r##"<text x="{}" y="{}" text-anchor="end">{} {}/{}</text><line x1="{}" y1="{y}" x2="{}" y2="{y}" stroke="#1f5fa8" stroke-width="6" stroke-linecap="round"/><circle cx="{}" cy="{y}" r="4" fill="#000"/>"##,
            left - 12.0,
            y + 4.0,
            escape(m.circuit.name()),
            e.successes,
            e.trials,
            x_of(e.low),
            x_of(e.high),
            x_of(e.fraction),
        );
    }
    for (a, b) in covering_pairs(ms) {
        // From the top of a's interval to the bottom of b's, on the left margin's side.
        let (ea, eb) = (&ms[a].estimate, &ms[b].estimate);
        let _ = writeln!(
            s,
            r##"<line x1="{}" y1="{}" x2="{}" y2="{}" stroke="#555" stroke-width="1.5" marker-end="url(#arrow)"/>"##,
            x_of(ea.high),
            y_of(a) - 6.0,
            x_of(eb.low),
            y_of(b) + 8.0
        );
    }
    s.push_str("</svg>\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::measure::{Options, Sample, summarise};
    use crate::model::Models;
    use crate::spaces::{Circuit, Trial};

    /// A measurement of `circuit` with `k` of `n` samples succeeding.
    fn measured(circuit: Circuit, k: u64, n: u64) -> Measurement {
        let options = Options {
            samples: n,
            jobs: 1,
            seed: 0,
            models: Models::Ring,
        };
        let samples = (0..n)
            .map(|i| Sample {
                index: i,
                seed: i,
                model: options.models.for_sample(i),
                trial: Trial {
                    success: i < k,
                    value: 0.0,
                    detail: String::new(),
                },
            })
            .collect();
        summarise(circuit, options, samples)
    }

    #[test]
    fn a_chain_keeps_only_its_covering_arrows_and_overlaps_have_none() {
        let ms = [
            measured(Circuit::PrimPush, 40, 100),
            measured(Circuit::PushTrack, 75, 100),
            measured(Circuit::Align, 99, 100),
            measured(Circuit::AsyncOnline, 40, 40),
        ];
        // align and ASYNC-ONLINE overlap: both cover push-track, neither is above the other;
        // prim-push → align is implied through push-track, so not drawn.
        assert_eq!(covering_pairs(&ms), vec![(0, 1), (1, 2), (1, 3)]);
        let picture = svg(&ms);
        assert_eq!(picture.matches("marker-end").count(), 3);
        assert_eq!(picture.matches("<circle").count(), 4);
        assert!(picture.contains("prim-push 40/100") && picture.contains("async-online 40/40"));
    }
}
