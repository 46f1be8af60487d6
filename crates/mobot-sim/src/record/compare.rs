//! Comparing two recordings message by message, as `mobot replay --verify` does, in bounded
//! memory: both streams are read in log-time order one log time at a time, and the messages of
//! one log time are compared whatever their order (a faithful copy of a recording sorted by log
//! time, as MCAP readers give messages by default, compares equal to it). A stream whose log
//! times go back cannot be compared this way: [`compare`] says where.

use std::fmt;

use serde_json::Value;

use super::{RecordedMessage, Recording};

/// Where two recordings first differ.
#[derive(Clone, Debug, PartialEq)]
pub struct Divergence {
    /// Index of the first differing message.
    pub index: usize,
    /// Its topic (the first recording's, or the second's if the first has ended).
    pub topic: String,
    /// Its log time, simulated nanoseconds.
    pub log_time: u64,
    /// The first differing field inside the message (`transforms[1].translation.x`), empty when
    /// the topics, times or counts differ.
    pub field: String,
    /// The first recording's value there (`<none>` past its end).
    pub a: String,
    /// The second recording's value there.
    pub b: String,
}

impl fmt::Display for Divergence {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "recordings diverge at message {} on {} at t = {:.6} s",
            self.index,
            self.topic,
            self.log_time as f64 * 1e-9
        )?;
        if !self.field.is_empty() {
            write!(f, ", field {}", self.field)?;
        }
        write!(f, ": {} vs {}", self.a, self.b)
    }
}

/// `s` cut to a readable length for a message.
fn clip(s: String) -> String {
    const MAX: usize = 240;
    if s.len() <= MAX {
        return s;
    }
    let mut end = MAX;
    while !s.is_char_boundary(end) {
        end -= 1;
    }
    format!("{}...", &s[..end])
}

/// The first differing leaf of two JSON values: (path, a, b).
fn first_difference(a: &Value, b: &Value, path: &mut String) -> Option<(String, String, String)> {
    match (a, b) {
        (Value::Object(x), Value::Object(y)) => {
            for (k, va) in x {
                let n = path.len();
                if !path.is_empty() {
                    path.push('.');
                }
                path.push_str(k);
                let found = match y.get(k) {
                    Some(vb) => first_difference(va, vb, path),
                    None => Some((path.clone(), va.to_string(), "<missing>".into())),
                };
                path.truncate(n);
                if found.is_some() {
                    return found;
                }
            }
            y.iter()
                .find(|(k, _)| !x.contains_key(*k))
                .map(|(k, vb)| (format!("{path}.{k}"), "<missing>".into(), vb.to_string()))
        }
        (Value::Array(x), Value::Array(y)) => {
            for (i, (va, vb)) in x.iter().zip(y).enumerate() {
                let n = path.len();
                path.push_str(&format!("[{i}]"));
                let found = first_difference(va, vb, path);
                path.truncate(n);
                if found.is_some() {
                    return found;
                }
            }
            (x.len() != y.len()).then(|| {
                (
                    format!("{path}.len"),
                    x.len().to_string(),
                    y.len().to_string(),
                )
            })
        }
        _ => (a != b).then(|| (path.clone(), a.to_string(), b.to_string())),
    }
}

/// What [`compare`] found.
#[derive(Clone, Debug, PartialEq)]
pub enum Compared {
    /// Every message of the one is in the other: how many.
    Same {
        /// Messages compared.
        messages: u64,
    },
    /// The first difference.
    Diverged(Divergence),
}

/// Which of the two streams.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    /// The first.
    A,
    /// The second.
    B,
}

/// A stream whose log times go back: message `index` of it (counted from 0) is at `log_time`,
/// after one at `after`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct OutOfOrder {
    /// Which stream.
    pub side: Side,
    /// The message's index in its stream.
    pub index: u64,
    /// Its log time, ns.
    pub log_time: u64,
    /// The log time before it, ns.
    pub after: u64,
}

/// One stream, read a log time at a time.
struct Groups<F> {
    next: F,
    side: Side,
    ahead: Option<RecordedMessage>,
    index: u64,
    started: bool,
}

impl<E, F: FnMut() -> Result<Option<RecordedMessage>, E>> Groups<F> {
    fn pull(&mut self) -> Result<Option<RecordedMessage>, E> {
        (self.next)()
    }

    /// The messages of the next log time, with the stream's index of the first.
    fn group(
        &mut self,
        disorder: &impl Fn(OutOfOrder) -> E,
    ) -> Result<Option<(u64, Vec<RecordedMessage>)>, E> {
        if !self.started {
            self.started = true;
            self.ahead = self.pull()?;
        }
        let Some(first) = self.ahead.take() else {
            return Ok(None);
        };
        let start = self.index;
        let t = first.log_time;
        let mut group = vec![first];
        self.index += 1;
        loop {
            match self.pull()? {
                Some(m) if m.log_time == t => {
                    group.push(m);
                    self.index += 1;
                }
                Some(m) if m.log_time < t => {
                    return Err(disorder(OutOfOrder {
                        side: self.side,
                        index: self.index,
                        log_time: m.log_time,
                        after: t,
                    }));
                }
                other => {
                    self.ahead = other;
                    return Ok(Some((start, group)));
                }
            }
        }
    }
}

fn ended(index: u64, m: &RecordedMessage, side: Side) -> Divergence {
    let none = match side {
        Side::A => "<none: the second recording ends here>",
        Side::B => "<none: the first recording ends here>",
    };
    let (a, b) = match side {
        Side::A => (clip(m.data.to_string()), none.to_string()),
        Side::B => (none.to_string(), clip(m.data.to_string())),
    };
    Divergence {
        index: index as usize,
        topic: m.topic.clone(),
        log_time: m.log_time,
        field: String::new(),
        a,
        b,
    }
}

/// The messages of one log time compared whatever their order: `None` when they are the same.
/// A difference is named at the first pair that differs, in file order when both have their
/// topics in the same order, else in topic order.
fn compare_group(
    start: u64,
    a: &mut [RecordedMessage],
    b: &mut [RecordedMessage],
) -> Option<Divergence> {
    let same = |x: &RecordedMessage, y: &RecordedMessage| x.topic == y.topic && x.data == y.data;
    if a.len() == b.len() && a.iter().zip(b.iter()).all(|(x, y)| same(x, y)) {
        return None;
    }
    let key = |m: &RecordedMessage| (m.topic.clone(), m.data.to_string());
    let mut ka: Vec<_> = a.iter().map(key).collect();
    let mut kb: Vec<_> = b.iter().map(key).collect();
    ka.sort();
    kb.sort();
    if ka == kb {
        return None;
    }
    if !a.iter().map(|m| &m.topic).eq(b.iter().map(|m| &m.topic)) {
        a.sort_by(|x, y| x.topic.cmp(&y.topic));
        b.sort_by(|x, y| x.topic.cmp(&y.topic));
    }
    for (i, (x, y)) in a.iter().zip(b.iter()).enumerate() {
        let index = (start + i as u64) as usize;
        if x.topic != y.topic {
            return Some(Divergence {
                index,
                topic: x.topic.clone(),
                log_time: x.log_time,
                field: String::new(),
                a: format!("{} at {} ns", x.topic, x.log_time),
                b: format!("{} at {} ns", y.topic, y.log_time),
            });
        }
        if x.data != y.data {
            let (field, va, vb) =
                first_difference(&x.data, &y.data, &mut String::new()).unwrap_or_default();
            return Some(Divergence {
                index,
                topic: x.topic.clone(),
                log_time: x.log_time,
                field,
                a: clip(va),
                b: clip(vb),
            });
        }
    }
    let n = a.len().min(b.len());
    let index = start + n as u64;
    Some(match (a.get(n), b.get(n)) {
        (Some(x), _) => ended(index, x, Side::A),
        (None, Some(y)) => ended(index, y, Side::B),
        (None, None) => unreachable!("the groups differ"),
    })
}

/// Compares the message streams `a` and `b` (each read by calling it until `None`), one log
/// time at a time; `disorder` makes the error for a stream whose log times go back. With
/// `until_a_ends`, `b` is read only up to `a`'s last log time (`b` is a re-run that is stopped
/// where the recording `a` ends, however it was stopped).
pub fn compare<E>(
    a: impl FnMut() -> Result<Option<RecordedMessage>, E>,
    b: impl FnMut() -> Result<Option<RecordedMessage>, E>,
    disorder: impl Fn(OutOfOrder) -> E,
    until_a_ends: bool,
) -> Result<Compared, E> {
    let mut ga = Groups {
        next: a,
        side: Side::A,
        ahead: None,
        index: 0,
        started: false,
    };
    let mut gb = Groups {
        next: b,
        side: Side::B,
        ahead: None,
        index: 0,
        started: false,
    };
    loop {
        let x = ga.group(&disorder)?;
        if x.is_none() && until_a_ends {
            return Ok(Compared::Same { messages: ga.index });
        }
        let y = gb.group(&disorder)?;
        match (x, y) {
            (None, None) => return Ok(Compared::Same { messages: ga.index }),
            (Some((i, x)), None) => return Ok(Compared::Diverged(ended(i, &x[0], Side::A))),
            (None, Some((i, y))) => return Ok(Compared::Diverged(ended(i, &y[0], Side::B))),
            (Some((i, mut x)), Some((_, mut y))) => {
                if x[0].log_time != y[0].log_time {
                    let (p, q) = (&x[0], &y[0]);
                    return Ok(Compared::Diverged(Divergence {
                        index: i as usize,
                        topic: if p.log_time < q.log_time { p } else { q }.topic.clone(),
                        log_time: p.log_time.min(q.log_time),
                        field: String::new(),
                        a: format!("{} at {} ns", p.topic, p.log_time),
                        b: format!("{} at {} ns", q.topic, q.log_time),
                    }));
                }
                if let Some(d) = compare_group(i, &mut x, &mut y) {
                    return Ok(Compared::Diverged(d));
                }
            }
        }
    }
}

/// The first message at which `a` and `b` differ (topic, log time or content), or `None` when
/// they hold the same messages at the same log times, whatever their order in the files.
/// Metadata is not compared: a replay under another mobot version that reproduces every message
/// is a match.
pub fn first_divergence(a: &Recording, b: &Recording) -> Option<Divergence> {
    fn sorted(r: &Recording) -> std::vec::IntoIter<&RecordedMessage> {
        let mut m: Vec<&RecordedMessage> = r.messages.iter().collect();
        m.sort_by_key(|m| m.log_time);
        m.into_iter()
    }
    let (mut x, mut y) = (sorted(a), sorted(b));
    let never = |_: OutOfOrder| unreachable!("sorted by log time");
    match compare::<()>(
        || Ok(x.next().cloned()),
        || Ok(y.next().cloned()),
        never,
        false,
    ) {
        Ok(Compared::Diverged(d)) => Some(d),
        _ => None,
    }
}
