//! The mutations of a scenario file, their strategy, and what each must give.

use std::ops::Range;

use proptest::prelude::*;
use proptest::sample::Index;

use super::schema::{
    Base, Kind, Line, Role, VALUES, Value, What, element_is_invalid, known, literal, numbers,
    set_is_invalid,
};

/// Control and invisible characters put in names (raw in the file, or as a TOML escape).
const SPECIAL: &[char] = &[
    '\0', '\u{7}', '\u{8}', '\t', '\n', '\r', '\u{1b}', '\u{7f}', '\u{85}', '\u{9b}', '\u{202e}',
    '\u{2066}',
];

/// Characters inserted anywhere: TOML's punctuation, multi-byte ones, a BOM, a NUL, a newline.
const INSERTED: &[char] = &[
    '"', '\'', '[', ']', '{', '}', '=', '#', '\\', ',', '.', '-', '+', ' ', '\n', '\0', 'é', '±',
    '€', '𝄞', '\u{feff}', '\u{202e}',
];

/// Unknown keys (or keys of another table).
const UNKNOWN: &[&str] = &[
    "bogus",
    "Mass",
    "physics-hz",
    "mass",
    "timeout",
    "pose",
    "seed",
    "tolerance_mm",
    "shape",
    "params",
    "speed",
];

/// One way to damage a file; each index picks among the base's lines of the kind it needs.
#[derive(Clone, Debug)]
pub(crate) enum Mutation {
    /// Set a key's value.
    Set(Index, Value),
    /// Set one number of an array's (or the inline table's) value.
    SetNumber(Index, Index, Value),
    /// Add an unknown key at the top, after a table header, or in the inline table.
    Unknown(Index, Index),
    /// Add an element to an array key: inside its first element (`inner`), or at its end.
    Extra(Index, bool),
    /// Delete a key's line.
    Delete(Index),
    /// Delete any line.
    DeleteLine(Index),
    /// Write a key's line twice.
    DuplicateKey(Index),
    /// Write a table (with its sub-tables) twice.
    DuplicateTable(Index),
    /// Keep this many bytes.
    Truncate(Index),
    /// Flip a bit of a byte.
    Flip(Index, u8),
    /// Insert [`INSERTED`] character `c` at a byte.
    Insert(Index, Index),
    /// Put [`SPECIAL`] character `c` into a name at `at`, raw or as an escape.
    ControlInName(Index, Index, Index, bool),
}

pub(crate) fn mutation() -> impl Strategy<Value = Mutation> {
    let index = any::<Index>;
    let value = || prop::sample::select(VALUES);
    prop_oneof![
        4 => (index(), value()).prop_map(|(k, v)| Mutation::Set(k, v)),
        3 => (index(), index(), value()).prop_map(|(k, n, v)| Mutation::SetNumber(k, n, v)),
        2 => (index(), index()).prop_map(|(at, n)| Mutation::Unknown(at, n)),
        2 => (index(), any::<bool>()).prop_map(|(k, inner)| Mutation::Extra(k, inner)),
        2 => index().prop_map(Mutation::Delete),
        1 => index().prop_map(Mutation::DeleteLine),
        1 => index().prop_map(Mutation::DuplicateKey),
        1 => index().prop_map(Mutation::DuplicateTable),
        2 => index().prop_map(Mutation::Truncate),
        2 => (index(), 0u8..8).prop_map(|(at, bit)| Mutation::Flip(at, bit)),
        2 => (index(), index()).prop_map(|(at, c)| Mutation::Insert(at, c)),
        2 => (index(), index(), index(), any::<bool>())
            .prop_map(|(k, at, c, raw)| Mutation::ControlInName(k, at, c, raw)),
    ]
}

/// What a mutated file must give.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Expect {
    /// Any of exit 0, 1 and 2 (with the checks every case has).
    Any,
    /// Exit 2, stderr naming each of `keys` and, if given, `FILE:line:`.
    Invalid {
        keys: Vec<String>,
        line: Option<usize>,
    },
}

fn invalid(keys: &[&str], line: Option<usize>) -> Expect {
    Expect::Invalid {
        keys: keys.iter().map(|k| k.to_string()).collect(),
        line,
    }
}

/// `text` with `range` replaced by `with`.
fn splice(text: &str, range: Range<usize>, with: &str) -> String {
    format!("{}{with}{}", &text[..range.start], &text[range.end..])
}

/// The byte range of `line` with its newline.
fn whole(base: &Base, line: &Line) -> Range<usize> {
    line.span.start..(line.span.end + 1).min(base.text.len())
}

/// `base` with the value of key `line` set to `v`, and what that must give.
pub(crate) fn set_value(base: &Base, line: &Line, v: Value) -> (Vec<u8>, Expect) {
    let What::Key {
        key, kind, value, ..
    } = &line.what
    else {
        unreachable!()
    };
    let new = literal(v, base.value(line));
    let expect = if set_is_invalid(v, *kind, key) {
        invalid(&[&line.path()], Some(line.no))
    } else {
        Expect::Any
    };
    (splice(&base.text, value.clone(), &new).into_bytes(), expect)
}

/// `base` with number `i` of the value of key `line` (an array or inline table) set to `v`.
pub(crate) fn set_number(base: &Base, line: &Line, i: usize, v: Value) -> (Vec<u8>, Expect) {
    let What::Key {
        key, kind, value, ..
    } = &line.what
    else {
        unreachable!()
    };
    let text = base.value(line);
    let r = numbers(text)[i].clone();
    let role = match (kind, key.as_str()) {
        (Kind::Exact, "size") => Role::Size,
        (Kind::Exact, "reach") if i == 2 => Role::Tolerance,
        (Kind::Follow, _) if text[..r.start].contains("tolerance_mm") => Role::Tolerance,
        _ => Role::Free,
    };
    let new = literal(v, &text[r.clone()]);
    let at = value.start + r.start..value.start + r.end;
    let expect = if element_is_invalid(v, role) {
        invalid(&[&line.path()], Some(line.no))
    } else {
        Expect::Any
    };
    (splice(&base.text, at, &new).into_bytes(), expect)
}

/// `base` damaged by `m`, and what `mobot run` must make of it.
pub(crate) fn apply(m: &Mutation, base: &Base) -> (Vec<u8>, Expect) {
    let t = &base.text;
    let edit = |range: Range<usize>, with: &str| splice(t, range, with).into_bytes();
    match m {
        Mutation::Set(k, v) => {
            let keys = base.keys();
            set_value(base, keys[k.index(keys.len())], *v)
        }
        Mutation::SetNumber(k, n, v) => {
            let arrays = base.arrays();
            let line = arrays[k.index(arrays.len())];
            let count = numbers(base.value(line)).len();
            set_number(base, line, n.index(count), *v)
        }
        Mutation::Unknown(at, n) => {
            // Places: the top of the file, after each header, inside each inline table.
            let mut places: Vec<Option<&Line>> = vec![None];
            places.extend(base.headers().into_iter().map(Some));
            places.extend(
                base.arrays()
                    .into_iter()
                    .filter(|l| {
                        matches!(
                            l.what,
                            What::Key {
                                kind: Kind::Follow,
                                ..
                            }
                        )
                    })
                    .map(Some),
            );
            let place = places[at.index(places.len())];
            let name = UNKNOWN[n.index(UNKNOWN.len())];
            match place.map(|l| &l.what) {
                None => {
                    let name = if known("", name) { "bogus" } else { name };
                    let bytes = format!("{name} = 1\n{t}").into_bytes();
                    (bytes, invalid(&[name], Some(1)))
                }
                Some(What::Header { table, path }) => {
                    let line = place.unwrap();
                    let name = if known(table, name) { "bogus" } else { name };
                    let r = whole(base, line).end;
                    let key = format!("{path}.{name}");
                    let e = invalid(&[&key], Some(line.no + 1));
                    (edit(r..r, &format!("{name} = 1\n")), e)
                }
                Some(What::Key { value, .. }) => {
                    let line = place.unwrap();
                    let name = if matches!(name, "tolerance_mm") {
                        "bogus"
                    } else {
                        name
                    };
                    let open = value.start + base.value(line).find('{').unwrap() + 1;
                    let e = invalid(&[&line.path(), name], Some(line.no));
                    (edit(open..open, &format!(" {name} = 1,")), e)
                }
                Some(What::Other) => unreachable!(),
            }
        }
        Mutation::Extra(k, inner) => {
            let arrays = base.arrays();
            let line = arrays[k.index(arrays.len())];
            let What::Key { kind, value, .. } = &line.what else {
                unreachable!()
            };
            let text = base.value(line);
            let first = text.find(']').unwrap();
            let last = text.rfind(']').unwrap();
            let (at, with, e) = match (kind, inner) {
                (Kind::Exact, _) | (_, true) => {
                    (first, ", 1.0", invalid(&[&line.path()], Some(line.no)))
                }
                (Kind::Plan, false) => (last, ", [[1.0, 2.0], [3.0, 4.0]]", Expect::Any),
                // A path's last `]` (the inline table's is its path's): one more point.
                _ => (last, ", [1.0, 2.0]", Expect::Any),
            };
            let at = value.start + at;
            (edit(at..at, with), e)
        }
        Mutation::Delete(k) => {
            let keys = base.keys();
            let line = keys[k.index(keys.len())];
            let What::Key {
                table, header, key, ..
            } = &line.what
            else {
                unreachable!()
            };
            let conditions = ["turned", "reach", "follow"];
            let params = format!("{header}.params");
            let expect = match (table.as_str(), key.as_str()) {
                ("", "name")
                | ("robot", "name" | "model" | "pose")
                | ("object", "name" | "shape" | "pose" | "mass" | "size")
                | ("goal", "object")
                | ("robot.params", "path" | "role" | "plan") => invalid(&[key], None),
                // Without a program a robot is idle, which takes no parameters.
                ("robot", "program") if base.has_table(&params) => invalid(&[&params], None),
                // A goal needs a condition.
                ("goal", c)
                    if conditions.contains(&c)
                        && conditions.iter().all(|o| *o == c || !base.has("goal", o)) =>
                {
                    invalid(&[key], None)
                }
                _ => Expect::Any,
            };
            (edit(whole(base, line), ""), expect)
        }
        Mutation::DeleteLine(k) => {
            let line = &base.lines[k.index(base.lines.len())];
            (edit(whole(base, line), ""), Expect::Any)
        }
        Mutation::DuplicateKey(k) => {
            let keys = base.keys();
            let line = keys[k.index(keys.len())];
            let copy = format!("{}\n", &t[line.span.clone()]);
            let r = whole(base, line).end;
            let r2 = if r == line.span.end {
                format!("\n{copy}")
            } else {
                copy
            };
            (edit(r..r, &r2), invalid(&[&line.path()], None))
        }
        Mutation::DuplicateTable(k) => {
            let headers = base.headers();
            let i = k.index(headers.len());
            let What::Header { table, .. } = &headers[i].what else {
                unreachable!()
            };
            // The table and its sub-tables (`[robot.params]` of a `[[robot]]`).
            let sub = format!("{table}.");
            let end = headers[i + 1..]
                .iter()
                .find(|h| !matches!(&h.what, What::Header { table: u, .. } if u.starts_with(&sub)))
                .map_or(t.len(), |h| h.span.start);
            let mut block = t[headers[i].span.start..end].to_string();
            if !block.ends_with('\n') {
                block.insert(0, '\n');
                block.push('\n');
            }
            (edit(end..end, &block), invalid(&[], None))
        }
        Mutation::Truncate(at) => {
            let mut b = t.clone().into_bytes();
            b.truncate(at.index(b.len()));
            (b, Expect::Any)
        }
        Mutation::Flip(at, bit) => {
            let mut b = t.clone().into_bytes();
            let i = at.index(b.len());
            b[i] ^= 1 << bit;
            (b, Expect::Any)
        }
        Mutation::Insert(at, c) => {
            // The files are ASCII: every byte is a character boundary.
            let at = at.index(t.len() + 1);
            let c = INSERTED[c.index(INSERTED.len())];
            (edit(at..at, &c.to_string()), Expect::Any)
        }
        Mutation::ControlInName(k, at, c, raw) => {
            let names = base.names();
            let line = names[k.index(names.len())];
            let What::Key { value, .. } = &line.what else {
                unreachable!()
            };
            // Between the quotes.
            let inside = value.start + 1..value.end - 1;
            let pos = inside.start + at.index(inside.len() + 1);
            let c = SPECIAL[c.index(SPECIAL.len())];
            let with = if *raw {
                c.to_string()
            } else {
                format!("\\u{:04X}", u32::from(c))
            };
            // TOML strings refuse raw control characters but the tab; C1 and bidi are allowed.
            let refused = *raw && (c == '\u{7f}' || (c < ' ' && c != '\t'));
            let e = if refused {
                // A newline ends the line: toml reports the next one (`key with no value`).
                invalid(&[], (c != '\n').then_some(line.no))
            } else {
                Expect::Any
            };
            (edit(pos..pos, &with), e)
        }
    }
}
