//! A circuit's graph as Graphviz DOT text: sensors as ellipses ranked at the source, computations
//! as boxes, actuators as double octagons ranked at the sink, every data path labelled with what
//! passes along it, names quoted and escaped.
//!
//! Why a file of its own: the DOT text is one rendering of the data of `mod.rs` (what `mobot graph
//! CIRCUIT` prints and writes with `--dot FILE`; the SVG is drawn elsewhere); it needs only
//! `core::fmt`, so it works without std. No settings.

use core::fmt::{self, Write};

use super::{CircuitGraph, VertexKind};

impl CircuitGraph {
    /// Writes the graph in Graphviz DOT: sensors as ellipses on the left, computations as boxes,
    /// actuators as double octagons on the right, edges labelled.
    pub fn write_dot(&self, w: &mut impl Write) -> fmt::Result {
        writeln!(w, "digraph \"{}\" {{", escape(self.name))?;
        writeln!(w, "  rankdir=LR;")?;
        writeln!(
            w,
            "  label=\"{} ({})\";",
            Escaped(self.title),
            Escaped(self.report)
        )?;
        writeln!(w, "  labelloc=t;")?;
        for (kind, shape, rank) in [
            (VertexKind::Sensor, "ellipse", "source"),
            (VertexKind::Computation, "box", ""),
            (VertexKind::Actuator, "doubleoctagon", "sink"),
        ] {
            if rank.is_empty() {
                for v in self.vertices.iter().filter(|v| v.kind == kind) {
                    writeln!(w, "  \"{}\" [shape={shape}];", Escaped(v.name))?;
                }
            } else {
                writeln!(w, "  {{ rank={rank};")?;
                for v in self.vertices.iter().filter(|v| v.kind == kind) {
                    writeln!(w, "    \"{}\" [shape={shape}];", Escaped(v.name))?;
                }
                writeln!(w, "  }}")?;
            }
        }
        for e in self.edges {
            writeln!(
                w,
                "  \"{}\" -> \"{}\" [label=\"{}\"];",
                Escaped(e.from),
                Escaped(e.to),
                Escaped(e.label)
            )?;
        }
        writeln!(w, "}}")
    }
}

/// A name as it goes inside DOT's double quotes.
fn escape(s: &str) -> Escaped<'_> {
    Escaped(s)
}

struct Escaped<'a>(&'a str);

impl fmt::Display for Escaped<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for c in self.0.chars() {
            match c {
                '"' | '\\' => {
                    f.write_char('\\')?;
                    f.write_char(c)?;
                }
                _ => f.write_char(c)?,
            }
        }
        Ok(())
    }
}
