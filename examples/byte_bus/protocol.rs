//! The byte protocol between the robot's computer and its base, as the report's robots reached
//! their modules over a serial line (section 6.2.2): every bus call is one request frame and one
//! reply frame, `[SYNC, LEN, CMD, payload…, CRC-8]`. A reply echoes the command with its top bit
//! set; a refusal is `NAK` with one code byte.

/// First byte of every frame.
pub const SYNC: u8 = 0x7E;
/// Longest payload a frame carries.
pub const MAX_PAYLOAD: usize = 60;
/// Longest frame: sync, length, command, payload, checksum.
pub const MAX_FRAME: usize = MAX_PAYLOAD + 4;
/// The reply bit.
pub const REPLY: u8 = 0x80;
/// A refusal; its payload is one [`Nak`] code.
pub const NAK: u8 = 0xFF;

/// Requests (the payload layout follows each name, little-endian).
pub mod cmd {
    /// axis u8, param kind u8, value f32 → (empty)
    pub const WRITE_PARAM: u8 = 0x01;
    /// axis u8, drive u8 (see [`super::drive`]), value f32 → (empty)
    pub const START: u8 = 0x02;
    /// axis u8 → (empty)
    pub const STOP: u8 = 0x03;
    /// axis u8 → position f32, velocity f32, flags u8 (bit 0 stalled, bit 1 done)
    pub const STATUS: u8 = 0x04;
    /// → resets u32
    pub const RESET_COUNT: u8 = 0x05;
    /// → mask u32
    pub const BUMPERS: u8 = 0x06;
    /// sonar u8 → range f32 (NaN: no echo)
    pub const SONAR: u8 = 0x07;
    /// → x f32, y f32, heading f32
    pub const ODOMETRY: u8 = 0x08;
    /// button u8 → pressed u8
    pub const BUTTON: u8 = 0x09;
    /// led u8, colour u8 → (empty)
    pub const SET_LED: u8 = 0x0A;
    /// → microseconds u64
    pub const NOW: u8 = 0x0B;
    /// → switches u8, sonars u8, buttons u8, leds u8, blade u8, then each switch's and each
    /// sonar's bearing as i16 hundredths of a degree
    pub const DESCRIBE: u8 = 0x0C;
}

/// How `START` encodes a [`mobot_core::bus::Drive`].
pub mod drive {
    /// Run forward (counter-clockwise) until stopped.
    pub const FORWARD: u8 = 0;
    /// Run in reverse until stopped.
    pub const REVERSE: u8 = 1;
    /// Move the signed distance in the value.
    pub const DISTANCE: u8 = 2;
    /// Leave the axis free.
    pub const COMPLIANT: u8 = 3;
}

/// Why the base refused a request.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Nak {
    /// It does not know the command.
    UnknownCommand = 1,
    /// An argument out of range (axis, sensor id, drive, NaN).
    BadArgument = 2,
    /// It cannot do this (a compliant rotation).
    NotSupported = 3,
    /// The request's checksum was wrong.
    BadChecksum = 4,
}

impl Nak {
    /// The code's meaning, if it has one.
    pub fn from_code(code: u8) -> Option<Nak> {
        [
            Nak::UnknownCommand,
            Nak::BadArgument,
            Nak::NotSupported,
            Nak::BadChecksum,
        ]
        .into_iter()
        .find(|n| *n as u8 == code)
    }
}

/// CRC-8 (polynomial 0x07) over `bytes`: catches any single flipped bit and every burst of up
/// to eight.
pub fn crc8(bytes: &[u8]) -> u8 {
    let mut crc = 0u8;
    for &b in bytes {
        crc ^= b;
        for _ in 0..8 {
            crc = if crc & 0x80 != 0 {
                (crc << 1) ^ 0x07
            } else {
                crc << 1
            };
        }
    }
    crc
}

/// A frame being written: fixed size, no allocation (the host side could run on the robot's
/// microcontroller).
pub struct Frame {
    bytes: [u8; MAX_FRAME],
    len: usize,
}

impl Frame {
    /// An empty frame for `command`.
    pub fn new(command: u8) -> Frame {
        let mut bytes = [0; MAX_FRAME];
        bytes[0] = SYNC;
        bytes[2] = command;
        Frame { bytes, len: 3 }
    }

    /// Appends bytes to the payload (panics past [`MAX_PAYLOAD`]: every command's payload is
    /// far shorter).
    pub fn put(mut self, data: &[u8]) -> Frame {
        self.bytes[self.len..self.len + data.len()].copy_from_slice(data);
        self.len += data.len();
        self
    }

    /// Appends one byte.
    pub fn u8(self, v: u8) -> Frame {
        self.put(&[v])
    }

    /// Appends an f32.
    pub fn f32(self, v: f32) -> Frame {
        self.put(&v.to_le_bytes())
    }

    /// Closes the frame (length and checksum) and returns its bytes.
    pub fn finish(&mut self) -> &[u8] {
        self.bytes[1] = (self.len - 3) as u8;
        self.bytes[self.len] = crc8(&self.bytes[1..self.len]);
        &self.bytes[..self.len + 1]
    }
}

/// Reads frames byte by byte (resynchronising on `SYNC` after garbage).
pub struct Parser {
    bytes: [u8; MAX_FRAME],
    len: usize,
}

/// What one byte did to the parser.
#[derive(Debug, PartialEq, Eq)]
pub enum Parsed<'a> {
    /// Not a whole frame yet.
    More,
    /// A whole frame with a good checksum: its command and payload.
    Frame(u8, &'a [u8]),
    /// A whole frame whose checksum is wrong.
    BadChecksum,
}

impl Default for Parser {
    fn default() -> Self {
        Parser {
            bytes: [0; MAX_FRAME],
            len: 0,
        }
    }
}

impl Parser {
    /// Feeds one byte.
    pub fn push(&mut self, byte: u8) -> Parsed<'_> {
        if self.len == 0 && byte != SYNC {
            return Parsed::More;
        }
        if self.len == 1 && byte as usize > MAX_PAYLOAD {
            // Not a length: start over.
            self.len = 0;
            return Parsed::More;
        }
        self.bytes[self.len] = byte;
        self.len += 1;
        if self.len < 4 || self.len < self.bytes[1] as usize + 4 {
            return Parsed::More;
        }
        let n = self.len;
        self.len = 0;
        if crc8(&self.bytes[1..n - 1]) != self.bytes[n - 1] {
            return Parsed::BadChecksum;
        }
        Parsed::Frame(self.bytes[2], &self.bytes[3..n - 1])
    }
}

/// Reads the payload of a frame field by field.
pub struct Fields<'a>(pub &'a [u8]);

impl Fields<'_> {
    fn take<const N: usize>(&mut self) -> Option<[u8; N]> {
        let (head, rest) = self.0.split_at_checked(N)?;
        self.0 = rest;
        head.try_into().ok()
    }
    /// The next byte.
    pub fn u8(&mut self) -> Option<u8> {
        self.take::<1>().map(|b| b[0])
    }
    /// The next i16.
    pub fn i16(&mut self) -> Option<i16> {
        self.take().map(i16::from_le_bytes)
    }
    /// The next u32.
    pub fn u32(&mut self) -> Option<u32> {
        self.take().map(u32::from_le_bytes)
    }
    /// The next u64.
    pub fn u64(&mut self) -> Option<u64> {
        self.take().map(u64::from_le_bytes)
    }
    /// The next f32.
    pub fn f32(&mut self) -> Option<f32> {
        self.take().map(f32::from_le_bytes)
    }
}
