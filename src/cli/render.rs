//! `mobot render FILE.mcap -o OUT.svg`: a picture of a recording.

use std::path::Path;

use mobot_sim::record::{self, RecordError};

use super::Failure;

/// Reads `file` and draws it into `out`.
pub fn render(file: &Path, out: &Path) -> Result<(), Failure> {
    let rec = record::read(file).map_err(bad_input)?;
    record::render(&rec, out).map_err(bad_input)?;
    eprintln!("wrote {}", out.display());
    Ok(())
}

/// A recording that cannot be read, or a picture that cannot be written, is bad input.
pub fn bad_input(e: RecordError) -> Failure {
    Failure::BadInput(e.to_string())
}
