//! MCAP records one at a time from a byte stream, so that a reader never holds the whole file,
//! with the framing checked as it is read, so that a damaged file is told apart from one cut off.
//!
//! Every record is an opcode, a little-endian `u64` length and a body. What the reader takes as
//! **corruption** (an error naming the byte offset):
//! - an opcode outside the MCAP specification's (`0x01`-`0x0F`), or one that has no place where it
//!   is (only schemas, channels and messages inside a chunk);
//! - a length above [`MAX_RECORD_BYTES`] (mobot writes chunks of a few hundred kB; the cap keeps
//!   memory bounded whatever a file claims);
//! - a chunk whose record length disagrees with its own compressed size, whose sizes disagree,
//!   whose CRC does not match, or whose records run past its end;
//! - a record that runs past the footer of a *finished* file (one that ends with a footer and the
//!   closing magic).
//!
//! A record that runs past the end of a file that is *not* finished is a **cut**: the file was
//! cut off while it was written, and everything before that record is good.

use std::io::{self, Read};

use super::RecordError;

/// The largest record a reader takes, bytes.
pub const MAX_RECORD_BYTES: u64 = 64 << 20;

/// Opcodes of the MCAP specification.
pub mod op {
    /// Header.
    pub const HEADER: u8 = 0x01;
    /// Footer.
    pub const FOOTER: u8 = 0x02;
    /// Schema.
    pub const SCHEMA: u8 = 0x03;
    /// Channel.
    pub const CHANNEL: u8 = 0x04;
    /// Message.
    pub const MESSAGE: u8 = 0x05;
    /// Chunk.
    pub const CHUNK: u8 = 0x06;
    /// Metadata.
    pub const METADATA: u8 = 0x0C;
    /// Data end, the last of the specification's opcodes.
    pub const DATA_END: u8 = 0x0F;
}

/// A footer record with its opcode and length, then the closing magic.
const TAIL_BYTES: u64 = 9 + 20 + 8;

/// One record: where it starts, its opcode, its body.
pub struct Raw {
    /// Byte offset of its opcode in the file.
    pub at: u64,
    /// Its opcode.
    pub op: u8,
    /// Its body.
    pub body: Vec<u8>,
}

/// What comes next in the file.
pub enum Next {
    /// A whole record.
    Record(Raw),
    /// The closing magic after the footer: the file is whole.
    End,
    /// The file is cut off here (`at`: bytes of whole records before it).
    Cut {
        /// Bytes of whole records.
        at: u64,
        /// What is cut.
        reason: String,
    },
}

/// Where the footer of a finished file of `len` bytes starts, given its last bytes: `Some` when
/// the file ends with a footer record and the closing magic.
pub fn footer_at(len: u64, tail: &[u8]) -> Option<u64> {
    let magic = mcap::MAGIC;
    let ok = len >= magic.len() as u64 + TAIL_BYTES
        && tail.len() as u64 == TAIL_BYTES
        && tail[0] == op::FOOTER
        && tail[1..9] == 20u64.to_le_bytes()
        && &tail[29..] == magic;
    ok.then(|| len - TAIL_BYTES)
}

/// The records of a stream, after its opening magic.
pub struct Frames<R> {
    src: R,
    file: String,
    at: u64,
    footer_at: Option<u64>,
    footer_seen: bool,
    /// Bytes taken from the stream.
    seen: u64,
}

/// Reads until `buf` is full or the stream ends; how many bytes it read.
fn read_full(src: &mut impl Read, buf: &mut [u8]) -> io::Result<usize> {
    let mut n = 0;
    while n < buf.len() {
        match src.read(&mut buf[n..]) {
            Ok(0) => break,
            Ok(k) => n += k,
            Err(e) if e.kind() == io::ErrorKind::Interrupted => {}
            Err(e) => return Err(e),
        }
    }
    Ok(n)
}

impl<R: Read> Frames<R> {
    /// Checks the opening magic of `src` (a file named `file`; `footer_at` from [`footer_at`]).
    pub fn start(mut src: R, file: &str, footer_at: Option<u64>) -> Result<Self, RecordError> {
        let magic = mcap::MAGIC;
        let mut head = [0u8; 8];
        let n = read_full(&mut src, &mut head).map_err(|e| io_error(file, e))?;
        let head = &head[..n];
        if head != magic {
            return Err(if n == 0 {
                RecordError::NotMcap {
                    file: file.into(),
                    reason: "the file is empty".into(),
                }
            } else if n < magic.len() && magic.starts_with(head) {
                RecordError::Truncated {
                    file: file.into(),
                    valid_bytes: 0,
                    reason: "cut inside the MCAP magic".into(),
                }
            } else {
                RecordError::NotMcap {
                    file: file.into(),
                    reason: "it does not start with the MCAP magic".into(),
                }
            });
        }
        Ok(Frames {
            src,
            file: file.into(),
            at: magic.len() as u64,
            footer_at,
            footer_seen: false,
            seen: n as u64,
        })
    }

    /// Bytes taken from the stream so far.
    pub fn bytes_read(&self) -> u64 {
        self.seen
    }

    /// A corruption error naming the file.
    pub fn corrupt(&self, reason: String) -> RecordError {
        RecordError::Corrupt {
            file: self.file.clone(),
            reason,
        }
    }

    /// A cut at the current offset, or corruption if the file is finished.
    fn cut(&self, reason: String) -> Result<Next, RecordError> {
        match self.footer_at {
            Some(f) => Err(self.corrupt(format!(
                "{reason}, but the file is finished (its footer is at byte {f})"
            ))),
            None => Ok(Next::Cut {
                at: self.at,
                reason,
            }),
        }
    }

    /// The next record.
    pub fn next(&mut self) -> Result<Next, RecordError> {
        let at = self.at;
        let magic = mcap::MAGIC;
        if self.footer_seen {
            let mut rest = [0u8; 9];
            let n = read_full(&mut self.src, &mut rest).map_err(|e| io_error(&self.file, e))?;
            self.seen += n as u64;
            return if &rest[..n] == magic {
                Ok(Next::End)
            } else if n < magic.len() && magic.starts_with(&rest[..n]) {
                self.cut(format!("cut inside the closing magic at byte {at}"))
            } else {
                Err(self.corrupt(format!(
                    "the bytes after the footer, at byte {at}, are not the closing magic"
                )))
            };
        }
        let mut head = [0u8; 9];
        let n = read_full(&mut self.src, &mut head).map_err(|e| io_error(&self.file, e))?;
        self.seen += n as u64;
        if n == 0 {
            return self.cut("no footer: the file ends after a whole record".into());
        }
        let opcode = head[0];
        if !(op::HEADER..=op::DATA_END).contains(&opcode) {
            return Err(self.corrupt(format!(
                "unknown opcode {opcode:#04x} at byte {at} (not an MCAP record)"
            )));
        }
        if (at == magic.len() as u64) != (opcode == op::HEADER) {
            return Err(self.corrupt(format!(
                "a record with opcode {opcode:#04x} at byte {at}: an MCAP file starts with \
                 its header, once"
            )));
        }
        if n < head.len() {
            return self.cut(format!("cut inside a record header at byte {at}"));
        }
        let len = u64::from_le_bytes(head[1..9].try_into().unwrap_or([0; 8]));
        if len > MAX_RECORD_BYTES {
            return Err(self.corrupt(format!(
                "the record (opcode {opcode:#04x}) at byte {at} claims {len} bytes, more than \
                 any recording's ({MAX_RECORD_BYTES})"
            )));
        }
        let end = at + 9 + len;
        if let Some(f) = self.footer_at {
            if at < f && end > f {
                return Err(self.corrupt(format!(
                    "the record (opcode {opcode:#04x}) at byte {at} claims {len} bytes, past \
                     the footer at byte {f}"
                )));
            }
            if at == f && opcode != op::FOOTER {
                return Err(self.corrupt(format!(
                    "the record at byte {at} should be the footer, but its opcode is \
                     {opcode:#04x}"
                )));
            }
        }
        let mut body = Vec::with_capacity(len.min(1 << 20) as usize);
        (&mut self.src)
            .take(len)
            .read_to_end(&mut body)
            .map_err(|e| io_error(&self.file, e))?;
        self.seen += body.len() as u64;
        if opcode == op::CHUNK {
            check_chunk_sizes(&body, len)
                .map_err(|r| self.corrupt(format!("chunk at byte {at}: {r}")))?;
        }
        if (body.len() as u64) < len {
            return self.cut(format!(
                "the record (opcode {opcode:#04x}) at byte {at} needs {len} bytes, {} remain",
                body.len()
            ));
        }
        self.at = end;
        self.footer_seen = opcode == op::FOOTER;
        Ok(Next::Record(Raw {
            at,
            op: opcode,
            body,
        }))
    }
}

fn io_error(file: &str, source: io::Error) -> RecordError {
    RecordError::Io {
        file: file.into(),
        source,
    }
}

/// A chunk's fixed fields: times, sizes, CRC, compression.
pub struct ChunkHead {
    /// Size of its records, uncompressed.
    pub uncompressed_size: u64,
    /// CRC-32 of its records (0: none).
    pub crc: u32,
    /// Its compression (`""`: none).
    pub compression: String,
    /// Where its records start in the body.
    pub records_at: usize,
    /// Size of its records as stored.
    pub compressed_size: u64,
}

fn le_u64(b: &[u8], at: usize) -> Option<u64> {
    Some(u64::from_le_bytes(b.get(at..at + 8)?.try_into().ok()?))
}

fn le_u32(b: &[u8], at: usize) -> Option<u32> {
    Some(u32::from_le_bytes(b.get(at..at + 4)?.try_into().ok()?))
}

/// A chunk body's fixed fields (`None` while fewer bytes than they take are there).
pub fn chunk_head(body: &[u8]) -> Result<Option<ChunkHead>, String> {
    let (Some(uncompressed_size), Some(crc), Some(clen)) =
        (le_u64(body, 16), le_u32(body, 24), le_u32(body, 28))
    else {
        return Ok(None);
    };
    if clen > 64 {
        return Err(format!("a compression name of {clen} bytes"));
    }
    let name_at = 32usize;
    let records_at = name_at + clen as usize + 8;
    let (Some(name), Some(compressed_size)) = (
        body.get(name_at..name_at + clen as usize),
        le_u64(body, name_at + clen as usize),
    ) else {
        return Ok(None);
    };
    Ok(Some(ChunkHead {
        uncompressed_size,
        crc,
        compression: String::from_utf8_lossy(name).into_owned(),
        records_at,
        compressed_size,
    }))
}

/// A chunk's record length must be its fixed fields and its stored records; an uncompressed
/// chunk's two sizes must agree. Checked on what there is of the body (a cut one too).
fn check_chunk_sizes(body: &[u8], len: u64) -> Result<(), String> {
    let Some(h) = chunk_head(body)? else {
        return Ok(());
    };
    let want = (h.records_at as u64).checked_add(h.compressed_size);
    if want != Some(len) {
        return Err(format!(
            "its record length {len} disagrees with its compressed size {} (which makes {} bytes)",
            h.compressed_size,
            want.map_or("too many".to_string(), |w| w.to_string())
        ));
    }
    if h.compression.is_empty() && h.uncompressed_size != h.compressed_size {
        return Err(format!(
            "uncompressed, yet its sizes disagree ({} and {})",
            h.uncompressed_size, h.compressed_size
        ));
    }
    Ok(())
}

/// The records inside a chunk (uncompressed, CRC checked): each one's file offset, opcode and
/// body's range in `body`. `at` is the chunk record's offset.
pub fn chunk_records(
    at: u64,
    body: &[u8],
) -> Result<Vec<(u64, u8, std::ops::Range<usize>)>, String> {
    let h = chunk_head(body)?.ok_or("its fixed fields are cut")?;
    if !h.compression.is_empty() {
        return Err(format!(
            "it is compressed (`{}`), and mobot reads uncompressed recordings",
            h.compression
        ));
    }
    let records = &body[h.records_at..];
    if h.crc != 0 {
        let computed = crc32fast::hash(records);
        if computed != h.crc {
            return Err(format!(
                "its CRC is {:#010x}, its records' is {computed:#010x}",
                h.crc
            ));
        }
    }
    let base = at + 9 + h.records_at as u64;
    let mut out = Vec::new();
    let mut pos = 0usize;
    while pos < records.len() {
        let abs = base + pos as u64;
        let (Some(&opcode), Some(len)) = (records.get(pos), le_u64(records, pos + 1)) else {
            return Err(format!(
                "the record header at byte {abs} runs past the chunk's end"
            ));
        };
        if !matches!(opcode, op::SCHEMA | op::CHANNEL | op::MESSAGE) {
            return Err(format!(
                "opcode {opcode:#04x} at byte {abs} has no place in a chunk"
            ));
        }
        let start = pos + 9;
        let end = (start as u64)
            .checked_add(len)
            .filter(|&e| e <= records.len() as u64);
        let Some(end) = end else {
            return Err(format!(
                "the record at byte {abs} claims {len} bytes, past the chunk's end"
            ));
        };
        let r = h.records_at + start..h.records_at + end as usize;
        out.push((abs, opcode, r));
        pos = end as usize;
    }
    Ok(out)
}
