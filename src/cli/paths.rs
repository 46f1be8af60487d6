//! Output files checked before anything runs, so that a mistake costs no simulation and loses no
//! summary: each output's name ends in a known extension, its directory exists, it is not a
//! directory, it can be written, and it is neither another output nor an input of the command.
//! Errors name the flag and the path (exit 2).

use std::fs::OpenOptions;
use std::path::{Path, PathBuf};

use super::Failure;
use super::out::escaped;

/// An output: its flag, its path, the extensions it may have (lower case, without the dot).
pub struct Output<'a> {
    /// The flag that names it (`--record`).
    pub flag: &'static str,
    /// The file.
    pub path: &'a Path,
    /// What its name may end in.
    pub exts: &'static [&'static str],
}

fn bad(flag: &str, path: &Path, why: impl std::fmt::Display) -> Failure {
    Failure::BadInput(format!(
        "{flag} {}: {why}",
        escaped(&path.display().to_string())
    ))
}

/// The file `path` names, whether it exists or not (its directory resolved), for comparing.
fn identity(path: &Path) -> Option<PathBuf> {
    if let Ok(p) = std::fs::canonicalize(path) {
        return Some(p);
    }
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    Some(std::fs::canonicalize(dir).ok()?.join(path.file_name()?))
}

/// Checks one output.
fn check(o: &Output<'_>) -> Result<(), Failure> {
    let ext = o
        .path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    if !ext.is_some_and(|e| o.exts.contains(&e.as_str())) {
        let list: Vec<String> = o.exts.iter().map(|e| format!(".{e}")).collect();
        return Err(bad(
            o.flag,
            o.path,
            format!("the file name must end in {}", list.join(" or ")),
        ));
    }
    if o.path.is_dir() {
        return Err(bad(o.flag, o.path, "is a directory"));
    }
    let dir = match o.path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    if !dir.is_dir() {
        return Err(bad(
            o.flag,
            o.path,
            format!(
                "its directory {} does not exist",
                escaped(&dir.display().to_string())
            ),
        ));
    }
    // Writable: an existing file opened to append (nothing changes), or a new one made and removed.
    let probe = if o.path.exists() {
        OpenOptions::new().append(true).open(o.path).map(drop)
    } else {
        OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(o.path)
            .and_then(|f| {
                drop(f);
                std::fs::remove_file(o.path)
            })
    };
    probe.map_err(|e| bad(o.flag, o.path, format!("cannot be written: {e}")))
}

/// Checks `outputs`, and that none is another of them or one of `inputs` (what each is).
pub fn check_outputs(outputs: &[Output<'_>], inputs: &[(&str, &Path)]) -> Result<(), Failure> {
    for (i, o) in outputs.iter().enumerate() {
        let me = identity(o.path);
        for (what, input) in inputs {
            if me.is_some() && identity(input) == me {
                return Err(bad(
                    o.flag,
                    o.path,
                    format!("is {what}: it would be overwritten"),
                ));
            }
        }
        for earlier in &outputs[..i] {
            if me.is_some() && identity(earlier.path) == me {
                return Err(bad(
                    o.flag,
                    o.path,
                    format!("is also {}'s file", earlier.flag),
                ));
            }
        }
    }
    outputs.iter().try_for_each(check)
}
