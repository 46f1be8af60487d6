//! The robot computer's side: mobot-core's bus traits, each call one request over the byte
//! protocol. This is what someone with a real robot writes: nothing here knows the simulator.

use mobot_core::bus::{
    Axis, AxisStatus, BumperMask, BumperRing, BumperShape, Buttons, Clock, Color, Direction, Drive,
    Error, ErrorKind, ErrorType, Leds, Odometry, Param, ParamKind, Pose, SonarRing, Wheelbase,
};
use mobot_core::units::{ButtonId, Degrees, Instant, LedId, Millimetres, SonarId, SwitchId};

use crate::protocol::{Fields, Frame, NAK, Nak, Parsed, Parser, REPLY, cmd, drive};

/// A serial line to the base.
pub trait Line {
    /// Sends bytes.
    fn write(&mut self, bytes: &[u8]);
    /// The next byte received, or `None` when none came in time (a real line waits a few
    /// milliseconds here).
    fn read(&mut self) -> Option<u8>;
}

/// What can go wrong on the line.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LinkError {
    /// No (whole) reply came.
    Timeout,
    /// A reply arrived with a wrong checksum.
    BadChecksum,
    /// The base refused the request.
    Refused(Nak),
    /// A reply to another command, an unknown refusal code, or a payload too short.
    Garbled,
}

impl Error for LinkError {
    fn kind(&self) -> ErrorKind {
        match self {
            LinkError::Timeout => ErrorKind::Timeout,
            LinkError::Refused(Nak::NotSupported) => ErrorKind::NotSupported,
            LinkError::Refused(Nak::BadArgument) => ErrorKind::InvalidArgument,
            _ => ErrorKind::Other,
        }
    }
}

/// Traffic on the line so far.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct LinkStats {
    /// Requests sent.
    pub requests: u32,
    /// Bytes sent.
    pub sent: u64,
    /// Bytes received.
    pub received: u64,
}

/// Read once at connection: what the base has and where it sits. The bus traits ask for it
/// without a fallible call.
struct Layout {
    switches: u8,
    sonars: u8,
    buttons: u8,
    leds: u8,
    shape: BumperShape,
    switch_bearing: [f32; 32],
    sonar_bearing: [f32; 32],
}

/// mobot-core's bus over a byte line.
pub struct ByteBus<L> {
    line: L,
    parser: Parser,
    layout: Layout,
    stats: LinkStats,
}

impl<L: Line> ByteBus<L> {
    /// Asks the base what it has (`DESCRIBE`) and returns the bus.
    pub fn connect(line: L) -> Result<Self, LinkError> {
        let mut bus = ByteBus {
            line,
            parser: Parser::default(),
            layout: Layout {
                switches: 0,
                sonars: 0,
                buttons: 0,
                leds: 0,
                shape: BumperShape::Ring,
                switch_bearing: [0.0; 32],
                sonar_bearing: [0.0; 32],
            },
            stats: LinkStats::default(),
        };
        bus.layout = bus.call(Frame::new(cmd::DESCRIBE), |mut f| {
            let mut l = Layout {
                switches: f.u8()?.min(32),
                sonars: f.u8()?.min(32),
                buttons: f.u8()?,
                leds: f.u8()?,
                shape: if f.u8()? == 1 {
                    BumperShape::Blade
                } else {
                    BumperShape::Ring
                },
                switch_bearing: [0.0; 32],
                sonar_bearing: [0.0; 32],
            };
            for i in 0..l.switches as usize {
                l.switch_bearing[i] = f.i16()? as f32 / 100.0;
            }
            for i in 0..l.sonars as usize {
                l.sonar_bearing[i] = f.i16()? as f32 / 100.0;
            }
            Some(l)
        })?;
        Ok(bus)
    }

    /// Traffic so far.
    pub fn stats(&self) -> LinkStats {
        self.stats
    }

    /// The line (to reach a stand-in base behind it).
    pub fn line_mut(&mut self) -> &mut L {
        &mut self.line
    }

    /// Sends `request`, waits for its reply and decodes the payload with `decode`.
    fn call<R>(
        &mut self,
        mut request: Frame,
        decode: impl FnOnce(Fields<'_>) -> Option<R>,
    ) -> Result<R, LinkError> {
        // A reply left over from a call that failed half-way must not be taken for this one's.
        while self.line.read().is_some() {}
        self.parser = Parser::default();
        let bytes = request.finish();
        let command = bytes[2];
        self.stats.requests += 1;
        self.stats.sent += bytes.len() as u64;
        self.line.write(bytes);
        loop {
            let byte = self.line.read().ok_or(LinkError::Timeout)?;
            self.stats.received += 1;
            match self.parser.push(byte) {
                Parsed::More => {}
                Parsed::BadChecksum => return Err(LinkError::BadChecksum),
                Parsed::Frame(NAK, payload) => {
                    let code = payload.first().copied().and_then(Nak::from_code);
                    return Err(code.map_or(LinkError::Garbled, LinkError::Refused));
                }
                Parsed::Frame(c, payload) if c == command | REPLY => {
                    return decode(Fields(payload)).ok_or(LinkError::Garbled);
                }
                Parsed::Frame(..) => return Err(LinkError::Garbled),
            }
        }
    }
}

fn axis_code(axis: Axis) -> u8 {
    axis.index() as u8
}

impl<L> ErrorType for ByteBus<L> {
    type Error = LinkError;
}

impl<L: Line> Wheelbase for ByteBus<L> {
    fn write_param(&mut self, param: Param, value: f32) -> Result<(), LinkError> {
        let kind = match param.kind {
            ParamKind::Speed => 0,
            ParamKind::Accel => 1,
            ParamKind::Torque => 2,
        };
        let f = Frame::new(cmd::WRITE_PARAM)
            .u8(axis_code(param.axis))
            .u8(kind)
            .f32(value);
        self.call(f, |_| Some(()))
    }

    fn start(&mut self, axis: Axis, how: Drive) -> Result<(), LinkError> {
        let (code, value) = match how {
            Drive::Velocity(Direction::Forward) => (drive::FORWARD, 0.0),
            Drive::Velocity(Direction::Reverse) => (drive::REVERSE, 0.0),
            Drive::Distance(d) => (drive::DISTANCE, d),
            Drive::Compliant => (drive::COMPLIANT, 0.0),
        };
        let f = Frame::new(cmd::START)
            .u8(axis_code(axis))
            .u8(code)
            .f32(value);
        self.call(f, |_| Some(()))
    }

    fn stop(&mut self, axis: Axis) -> Result<(), LinkError> {
        self.call(Frame::new(cmd::STOP).u8(axis_code(axis)), |_| Some(()))
    }

    fn status(&mut self, axis: Axis) -> Result<AxisStatus, LinkError> {
        self.call(Frame::new(cmd::STATUS).u8(axis_code(axis)), |mut f| {
            let (position, velocity, flags) = (f.f32()?, f.f32()?, f.u8()?);
            Some(AxisStatus {
                position,
                velocity,
                stalled: flags & 1 != 0,
                done: flags & 2 != 0,
            })
        })
    }

    fn reset_count(&mut self) -> Result<u32, LinkError> {
        self.call(Frame::new(cmd::RESET_COUNT), |mut f| f.u32())
    }
}

impl<L: Line> BumperRing for ByteBus<L> {
    fn switch_count(&self) -> u8 {
        self.layout.switches
    }
    fn switch_bearing(&self, id: SwitchId) -> Degrees {
        Degrees(
            self.layout
                .switch_bearing
                .get(id.0 as usize)
                .copied()
                .unwrap_or(0.0),
        )
    }
    fn bumper_shape(&self) -> BumperShape {
        self.layout.shape
    }
    fn read_bumpers(&mut self) -> Result<BumperMask, LinkError> {
        self.call(Frame::new(cmd::BUMPERS), |mut f| f.u32().map(BumperMask))
    }
}

impl<L: Line> SonarRing for ByteBus<L> {
    fn sonar_count(&self) -> u8 {
        self.layout.sonars
    }
    fn sonar_bearing(&self, id: SonarId) -> Degrees {
        Degrees(
            self.layout
                .sonar_bearing
                .get(id.0 as usize)
                .copied()
                .unwrap_or(0.0),
        )
    }
    fn read_sonar(&mut self, id: SonarId) -> Result<Option<Millimetres>, LinkError> {
        self.call(Frame::new(cmd::SONAR).u8(id.0), |mut f| {
            let range = f.f32()?;
            Some((!range.is_nan()).then_some(Millimetres(range)))
        })
    }
}

impl<L: Line> Odometry for ByteBus<L> {
    fn odometry(&mut self) -> Result<Pose, LinkError> {
        self.call(Frame::new(cmd::ODOMETRY), |mut f| {
            Some(Pose {
                x: Millimetres(f.f32()?),
                y: Millimetres(f.f32()?),
                heading: Degrees(f.f32()?),
            })
        })
    }
}

impl<L: Line> Buttons for ByteBus<L> {
    fn button_count(&self) -> u8 {
        self.layout.buttons
    }
    fn is_pressed(&mut self, id: ButtonId) -> Result<bool, LinkError> {
        self.call(Frame::new(cmd::BUTTON).u8(id.0), |mut f| {
            f.u8().map(|b| b != 0)
        })
    }
}

impl<L: Line> Leds for ByteBus<L> {
    fn led_count(&self) -> u8 {
        self.layout.leds
    }
    fn set_led(&mut self, id: LedId, color: Color) -> Result<(), LinkError> {
        let code = Color::ALL.iter().position(|c| *c == color).unwrap_or(0) as u8;
        self.call(Frame::new(cmd::SET_LED).u8(id.0).u8(code), |_| Some(()))
    }
}

impl<L: Line> Clock for ByteBus<L> {
    fn now(&mut self) -> Result<Instant, LinkError> {
        self.call(Frame::new(cmd::NOW), |mut f| f.u64().map(Instant))
    }
}
