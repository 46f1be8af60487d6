//! The line model of the built-in scenario files, and which values make each key invalid.

use std::ops::Range;
use std::sync::OnceLock;

use mobot_sim::builtin;

/// What a key's value is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Kind {
    /// A string (names, models, programs, shapes, roles).
    Str,
    /// An integer (`seed`).
    Int,
    /// A number.
    Num,
    /// A boolean.
    Bool,
    /// A fixed number of numbers (`pose`, `size`, `cof`, `reach`, `start`, `end`).
    Exact,
    /// A list of points (`path`, `points`).
    Points,
    /// A list of lists of points (`plan`).
    Plan,
    /// The goal's inline table `follow = { path = [...], tolerance_mm = ... }`.
    Follow,
}

/// The kind of `key` in `table` (`""` the top level, `robot.params`), as the loader reads it.
pub(crate) fn kind(table: &str, key: &str) -> Option<Kind> {
    use Kind::*;
    let k = match (table, key) {
        ("", "name" | "description") => Str,
        ("", "seed") => Int,
        ("world", "physics_hz" | "control_hz" | "floor_friction") => Num,
        ("robot", "name" | "model" | "program") => Str,
        ("robot", "pose") => Exact,
        ("robot.params", "path") => Points,
        ("robot.params", "plan") => Plan,
        ("robot.params", "role" | "slide") => Str,
        ("robot.params", "fine") => Bool,
        (
            "robot.params",
            "vel" | "accel" | "torque" | "approach_vel" | "rotate_vel" | "reach" | "push" | "angle"
            | "step" | "tolerance" | "retrack",
        ) => Num,
        ("object", "name" | "shape") => Str,
        ("object", "size" | "pose" | "cof") => Exact,
        ("object", "points") => Points,
        ("object", "mass" | "friction" | "surface_friction") => Num,
        ("wall", "name") => Str,
        ("wall", "start" | "end") => Exact,
        ("wall", "thickness") => Num,
        ("goal", "object") => Str,
        ("goal", "turned" | "timeout") => Num,
        ("goal", "reach") => Exact,
        ("goal", "follow") => Follow,
        _ => return None,
    };
    Some(k)
}

/// Whether `key` is a key (or sub-table) of `table`.
pub(crate) fn known(table: &str, key: &str) -> bool {
    kind(table, key).is_some()
        || matches!(
            (table, key),
            ("", "world" | "robot" | "object" | "wall" | "goal") | ("robot", "params")
        )
}

/// A line of a base file, as the mutations see it.
#[derive(Clone, Debug)]
pub(crate) struct Line {
    /// 1-based.
    pub(crate) no: usize,
    /// Its bytes, without the newline.
    pub(crate) span: Range<usize>,
    pub(crate) what: What,
}

#[derive(Clone, Debug)]
pub(crate) enum What {
    /// `[table]` or `[[table]]`: its schema name (`robot.params`) and path (`robot[1].params`).
    Header { table: String, path: String },
    /// `key = value`, in `table` (schema name) under `header` (path; `""` at the top).
    Key {
        table: String,
        header: String,
        key: String,
        kind: Kind,
        value: Range<usize>,
    },
    /// A comment or a blank line.
    Other,
}

impl Line {
    /// The key's path as the loader names it (`robot[1].params.push`).
    pub(crate) fn path(&self) -> String {
        match &self.what {
            What::Key { header, key, .. } if header.is_empty() => key.clone(),
            What::Key { header, key, .. } => format!("{header}.{key}"),
            What::Header { path, .. } => path.clone(),
            What::Other => String::new(),
        }
    }
}

/// A built-in scenario file and its lines.
pub(crate) struct Base {
    pub(crate) name: &'static str,
    pub(crate) text: String,
    pub(crate) lines: Vec<Line>,
}

impl Base {
    fn parse(name: &'static str, text: &str) -> Base {
        let mut lines = Vec::new();
        let (mut table, mut header) = (String::new(), String::new());
        let mut counts: Vec<(String, usize)> = Vec::new();
        let mut at = 0;
        for (i, raw) in text.split_inclusive('\n').enumerate() {
            let body = raw.strip_suffix('\n').unwrap_or(raw);
            let t = body.trim();
            let array = t.strip_prefix("[[").and_then(|r| r.strip_suffix("]]"));
            let single = t.strip_prefix('[').and_then(|r| r.strip_suffix(']'));
            let what = if let Some(n) = array {
                let n = n.trim().to_string();
                let k = match counts.iter_mut().find(|(c, _)| *c == n) {
                    Some((_, k)) => {
                        *k += 1;
                        *k
                    }
                    None => {
                        counts.push((n.clone(), 0));
                        0
                    }
                };
                header = format!("{n}[{k}]");
                table = n;
                What::Header {
                    table: table.clone(),
                    path: header.clone(),
                }
            } else if let Some(n) = single {
                let n = n.trim();
                header = match n.split_once('.') {
                    Some((parent, child)) => {
                        let k = counts.iter().find(|(c, _)| c == parent).unwrap().1;
                        format!("{parent}[{k}].{child}")
                    }
                    None => n.to_string(),
                };
                table = n.to_string();
                What::Header {
                    table: table.clone(),
                    path: header.clone(),
                }
            } else if let (false, Some(eq)) = (t.starts_with('#'), body.find('=')) {
                let key = body[..eq].trim().to_string();
                let after = &body[eq + 1..];
                let start = at + eq + 1 + (after.len() - after.trim_start().len());
                let end = at + body.trim_end().len();
                let kind = kind(&table, &key)
                    .unwrap_or_else(|| panic!("{name}: a key the schema lacks: {table}.{key}"));
                What::Key {
                    table: table.clone(),
                    header: header.clone(),
                    key,
                    kind,
                    value: start..end,
                }
            } else {
                What::Other
            };
            lines.push(Line {
                no: i + 1,
                span: at..at + body.len(),
                what,
            });
            at += raw.len();
        }
        Base {
            name,
            text: text.to_string(),
            lines,
        }
    }

    pub(crate) fn keys(&self) -> Vec<&Line> {
        let key = |l: &&Line| matches!(l.what, What::Key { .. });
        self.lines.iter().filter(key).collect()
    }

    pub(crate) fn arrays(&self) -> Vec<&Line> {
        let array = |l: &&Line| {
            matches!(
                l.what,
                What::Key {
                    kind: Kind::Exact | Kind::Points | Kind::Plan | Kind::Follow,
                    ..
                }
            )
        };
        self.lines.iter().filter(array).collect()
    }

    pub(crate) fn headers(&self) -> Vec<&Line> {
        let header = |l: &&Line| matches!(l.what, What::Header { .. });
        self.lines.iter().filter(header).collect()
    }

    pub(crate) fn names(&self) -> Vec<&Line> {
        let name = |l: &&Line| matches!(&l.what, What::Key { key, .. } if key == "name");
        self.lines.iter().filter(name).collect()
    }

    /// The value of `line` (a key line).
    pub(crate) fn value(&self, line: &Line) -> &str {
        match &line.what {
            What::Key { value, .. } => &self.text[value.clone()],
            _ => unreachable!(),
        }
    }

    /// Whether some line has this key in this table path.
    pub(crate) fn has(&self, header: &str, key: &str) -> bool {
        self.lines.iter().any(
            |l| matches!(&l.what, What::Key { header: h, key: k, .. } if h == header && k == key),
        )
    }

    /// Whether a header with this path exists.
    pub(crate) fn has_table(&self, path: &str) -> bool {
        self.lines
            .iter()
            .any(|l| matches!(&l.what, What::Header { path: p, .. } if p == path))
    }
}

/// The built-in scenario files, each as a base to mutate.
pub(crate) fn bases() -> &'static [Base] {
    static BASES: OnceLock<Vec<Base>> = OnceLock::new();
    BASES.get_or_init(|| {
        builtin::builtins()
            .iter()
            .map(|b| Base::parse(b.name, b.toml))
            .collect()
    })
}

/// A value put in place of a key's value, or of one number in it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Value {
    Nan,
    Inf,
    NegInf,
    Huge,
    NegHuge,
    Negative,
    Zero,
    NegZero,
    Tiny,
    Text,
    Empty,
    Bool,
    EmptyArray,
    Table,
    /// An integer beyond TOML's (2^63; toml reads it as a u64).
    BigInt,
    /// A number as a string (`"600"`), a string as a number.
    Swap,
    Double,
    Half,
}

pub(crate) const VALUES: &[Value] = &[
    Value::Nan,
    Value::Inf,
    Value::NegInf,
    Value::Huge,
    Value::NegHuge,
    Value::Negative,
    Value::Zero,
    Value::NegZero,
    Value::Tiny,
    Value::Text,
    Value::Empty,
    Value::Bool,
    Value::EmptyArray,
    Value::Table,
    Value::BigInt,
    Value::Swap,
    Value::Double,
    Value::Half,
];

/// `v` written in TOML, in place of `orig`.
pub(crate) fn literal(v: Value, orig: &str) -> String {
    let scale = |k: f64| {
        if let Ok(i) = orig.parse::<i64>() {
            if k > 1.0 {
                (i.saturating_mul(2)).to_string()
            } else {
                (i / 2).to_string()
            }
        } else if let Ok(x) = orig.parse::<f64>() {
            format!("{:?}", x * k)
        } else {
            // Not a number: unchanged.
            orig.to_string()
        }
    };
    match v {
        Value::Nan => "nan".into(),
        Value::Inf => "inf".into(),
        Value::NegInf => "-inf".into(),
        Value::Huge => "1e300".into(),
        Value::NegHuge => "-1e300".into(),
        Value::Negative => "-1".into(),
        Value::Zero => "0".into(),
        Value::NegZero => "-0.0".into(),
        Value::Tiny => "1e-300".into(),
        Value::Text => "\"text\"".into(),
        Value::Empty => "\"\"".into(),
        Value::Bool => "true".into(),
        Value::EmptyArray => "[]".into(),
        Value::Table => "{}".into(),
        Value::BigInt => "9223372036854775808".into(),
        Value::Swap if orig.starts_with('"') => "1".into(),
        Value::Swap => format!("\"{orig}\""),
        Value::Double => scale(2.0),
        Value::Half => scale(0.5),
    }
}

/// Whether setting `key` (of `kind`) to `v` makes the file invalid, whatever else it holds.
pub(crate) fn set_is_invalid(v: Value, kind: Kind, key: &str) -> bool {
    use Value::*;
    match kind {
        // Every number's range has a lower bound of zero or more and (but `turned`) an upper one.
        Kind::Num => match v {
            Double | Half | Tiny => false,
            // toml reads 2^63 (beyond TOML's integers) as a u64, which an f64 takes: huge.
            Huge | BigInt => key != "turned",
            Zero | NegZero => !matches!(
                key,
                "floor_friction" | "friction" | "surface_friction" | "push" | "angle" | "retrack"
            ),
            _ => true,
        },
        Kind::Int => !matches!(v, Zero | Double | Half),
        Kind::Str => match v {
            // A name may be any text (an object's then misses the goal's `object`: refused
            // there, at `goal.object`).
            Text => !matches!(key, "name" | "description"),
            Empty => key != "description",
            Double | Half => false,
            _ => true,
        },
        Kind::Bool => !matches!(v, Bool | Double | Half),
        Kind::Exact | Kind::Points | Kind::Plan | Kind::Follow => !matches!(v, Double | Half),
    }
}

/// What a number inside an array (or inline table) is, for its range.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Role {
    /// A coordinate, heading or offset: any finite number in a wide range.
    Free,
    /// A box's side: 1 mm or more.
    Size,
    /// A tolerance: positive, no upper bound.
    Tolerance,
}

/// Whether putting `v` in place of a number of role `role` makes the file invalid.
pub(crate) fn element_is_invalid(v: Value, role: Role) -> bool {
    use Value::*;
    match v {
        Double | Half => false,
        Huge | BigInt => role != Role::Tolerance,
        Negative | Zero | NegZero => role != Role::Free,
        Tiny => role == Role::Size,
        _ => true,
    }
}

/// The numbers of `value` (byte ranges within it).
pub(crate) fn numbers(value: &str) -> Vec<Range<usize>> {
    let b = value.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        let starts =
            b[i].is_ascii_digit() || (b[i] == b'-' && b.get(i + 1).is_some_and(u8::is_ascii_digit));
        let after_word = i > 0 && (b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'_');
        if starts && !after_word {
            let start = i;
            i += 1;
            while i < b.len()
                && (b[i].is_ascii_digit()
                    || matches!(b[i], b'.' | b'e' | b'E' | b'_')
                    || (matches!(b[i], b'-' | b'+') && matches!(b[i - 1], b'e' | b'E')))
            {
                i += 1;
            }
            out.push(start..i);
        } else {
            i += 1;
        }
    }
    out
}
