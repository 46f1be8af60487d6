//! `mobot render FILE.mcap -o OUT.svg`: a picture of a recording.

use std::path::Path;

use mobot_sim::record::{self, RecordError};

use super::Failure;
use super::out::{escaped, note};
use super::paths::{Output, check_outputs};

/// Reads `file` and draws it into `out`.
pub fn render(file: &Path, out: &Path) -> Result<(), Failure> {
    let output = Output {
        flag: "--output",
        path: out,
        exts: &["svg", "png"],
    };
    check_outputs(&[output], &[("the recording being drawn", file)])?;
    let rec = record::read(file).map_err(bad_input)?;
    record::render(&rec, out).map_err(bad_input)?;
    note!("wrote {}", escaped(&out.display().to_string()));
    Ok(())
}

/// A recording that cannot be read, or a picture that cannot be written, is bad input.
pub fn bad_input(e: RecordError) -> Failure {
    Failure::BadInput(e.to_string())
}
