//! `mobot render FILE.mcap -o OUT.svg`: a picture of a recording, read as a stream (memory does
//! not grow with its length: see `mobot_sim::record::render_file`).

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
    record::render_file(file, out, &record::RenderOptions::default()).map_err(bad_input)?;
    note!("wrote {}", escaped(&out.display().to_string()));
    Ok(())
}

/// A recording that cannot be read, or a picture that cannot be written, is bad input.
pub fn bad_input(e: RecordError) -> Failure {
    Failure::BadInput(e.to_string())
}
