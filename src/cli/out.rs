//! Writing to the terminal: data (`--json`, tables, descriptions) to stdout and status lines
//! ("recorded", "drew", "wrote") and errors to stderr, neither of which panics when the reader
//! has gone (`mobot scenarios | head -1`): the command carries on and exits with its own status,
//! writing nothing more there. Names from files are shown [`escaped`].

use std::fmt;
use std::io::Write;
use std::sync::atomic::{AtomicBool, Ordering};

static STDOUT_GONE: AtomicBool = AtomicBool::new(false);
static STDERR_GONE: AtomicBool = AtomicBool::new(false);

fn write_to(mut w: impl Write, gone: &AtomicBool, args: fmt::Arguments<'_>) {
    if gone.load(Ordering::Relaxed) {
        return;
    }
    if w.write_fmt(args).and_then(|()| w.flush()).is_err() {
        // A closed pipe (or a full disk): nothing more is written there.
        gone.store(true, Ordering::Relaxed);
    }
}

/// Writes data to stdout.
pub fn out(args: fmt::Arguments<'_>) {
    write_to(std::io::stdout().lock(), &STDOUT_GONE, args);
}

/// Writes a status line or an error to stderr.
pub fn status(args: fmt::Arguments<'_>) {
    write_to(std::io::stderr().lock(), &STDERR_GONE, args);
}

/// A line of data on stdout (`println!` that does not panic).
macro_rules! say {
    ($($t:tt)*) => {
        $crate::cli::out::out(format_args!("{}\n", format_args!($($t)*)))
    };
}
pub(crate) use say;

/// A status line on stderr (`eprintln!` that does not panic).
macro_rules! note {
    ($($t:tt)*) => {
        $crate::cli::out::status(format_args!("{}\n", format_args!($($t)*)))
    };
}
pub(crate) use note;

/// `s` with its control characters (and the invisible ones that reorder text) escaped as Rust
/// writes them (`\n`, `\u{7}`): a name from a file is shown, never obeyed by the terminal.
pub fn escaped(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        let invisible = matches!(c, '\u{200e}' | '\u{200f}' | '\u{202a}'..='\u{202e}' | '\u{2066}'..='\u{2069}');
        if c.is_control() || invisible {
            o.extend(c.escape_debug());
        } else {
            o.push(c);
        }
    }
    o
}

#[cfg(test)]
mod tests {
    use super::escaped;

    #[test]
    fn control_characters_are_escaped_and_the_rest_kept() {
        assert_eq!(escaped("a\u{1b}[2Jb\n\t\u{7}"), "a\\u{1b}[2Jb\\n\\t\\u{7}");
        assert_eq!(escaped("x\u{202e}y"), "x\\u{202e}y");
        assert_eq!(escaped("café \"lily\" \\ 1"), "café \"lily\" \\ 1");
    }
}
