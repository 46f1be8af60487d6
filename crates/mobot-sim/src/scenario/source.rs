//! Where in the file: byte spans turned into lines, columns and key paths (`robot[2].mass`) for
//! the errors.

use std::ops::Range;

use super::ScenarioError;

/// The file being read, to turn byte spans into lines, columns and keys.
#[derive(Clone, Copy)]
pub(super) struct Source<'a> {
    pub(super) file: &'a str,
    pub(super) text: &'a str,
}

impl Source<'_> {
    pub(super) fn error(&self, span: Range<usize>, message: impl Into<String>) -> ScenarioError {
        let at = span.start.min(self.text.len());
        let before = &self.text[..at];
        let line = before.matches('\n').count() + 1;
        let column = before.rfind('\n').map_or(at, |nl| at - nl - 1) + 1;
        ScenarioError {
            file: self.file.to_string(),
            line,
            column,
            key: key_path_at(self.text, at),
            message: message.into(),
        }
    }
}

/// The dotted key at byte `at`: the table header in force there (with the index of an array of
/// tables, `robot[1]`) and the key on that line, if the line is `key = value`.
fn key_path_at(text: &str, at: usize) -> String {
    let mut header = String::new();
    let mut counts: Vec<(String, usize)> = Vec::new();
    let mut key = String::new();
    let mut offset = 0;
    // Brackets still open from earlier lines: inside a multi-line array no line is a header.
    let mut depth: i32 = 0;
    for line in text.split_inclusive('\n') {
        let end = offset + line.len();
        let t = line.trim();
        let in_value = depth > 0;
        depth += bracket_balance(line);
        if in_value {
            // A continuation line of a value: keep the key of the line that opened it.
        } else if let Some(name) = t.strip_prefix("[[").and_then(|r| r.split("]]").next()) {
            let name = name.trim().to_string();
            let n = match counts.iter_mut().find(|(k, _)| *k == name) {
                Some((_, n)) => {
                    *n += 1;
                    *n
                }
                None => {
                    counts.push((name.clone(), 0));
                    0
                }
            };
            header = format!("{name}[{n}]");
        } else if let Some(name) = t.strip_prefix('[').and_then(|r| r.split(']').next()) {
            // A sub-table of the last array element (`[robot.params]`) keeps the element's index.
            let name = name.trim();
            header = match name.split_once('.') {
                Some((parent, child)) => match counts.iter().find(|(k, _)| k == parent) {
                    Some((_, n)) => format!("{parent}[{n}].{child}"),
                    None => name.to_string(),
                },
                None => name.to_string(),
            };
        }
        if !in_value && !t.starts_with('[') {
            if let Some((k, _)) = t.split_once('=') {
                key = k.trim().trim_matches('"').to_string();
            }
        } else if !in_value {
            key.clear();
        }
        if at < end || end == text.len() {
            break;
        }
        offset = end;
    }
    match (header.is_empty(), key.is_empty()) {
        (true, _) => key,
        (false, true) => header,
        (false, false) => format!("{header}.{key}"),
    }
}

/// `[` minus `]` on `line` outside strings and comments (table headers balance to zero).
fn bracket_balance(line: &str) -> i32 {
    let (mut n, mut in_string) = (0, false);
    for c in line.chars() {
        match c {
            '"' => in_string = !in_string,
            '#' if !in_string => break,
            '[' if !in_string => n += 1,
            ']' if !in_string => n -= 1,
            _ => {}
        }
    }
    n
}
