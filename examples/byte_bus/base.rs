//! The base's firmware: reads request frames, acts on its body ([`StandIn`]) and writes reply
//! frames. On a real robot this runs on the base's own processor.

use std::collections::VecDeque;

use mobot_core::bus::{Axis, Direction, Drive};

use crate::protocol::{Fields, Frame, MAX_PAYLOAD, NAK, Nak, Parsed, Parser, REPLY, cmd, drive};
use crate::stand_in::{self, SONARS, SWITCHES, StandIn};

/// The firmware and the body it drives.
pub struct Base {
    parser: Parser,
    /// Reply bytes not yet read by the host.
    pub outbox: VecDeque<u8>,
    /// The body.
    pub body: StandIn,
}

impl Base {
    /// Firmware for `body`.
    pub fn new(body: StandIn) -> Base {
        Base {
            parser: Parser::default(),
            outbox: VecDeque::new(),
            body,
        }
    }

    /// One byte from the line.
    pub fn receive(&mut self, byte: u8) {
        let mut payload = [0u8; MAX_PAYLOAD];
        let (command, len) = match self.parser.push(byte) {
            Parsed::More => return,
            Parsed::BadChecksum => return self.refuse(Nak::BadChecksum),
            Parsed::Frame(c, p) => {
                payload[..p.len()].copy_from_slice(p);
                (c, p.len())
            }
        };
        match self.serve(command, Fields(&payload[..len])) {
            Ok(mut reply) => self.outbox.extend(reply.finish()),
            Err(nak) => self.refuse(nak),
        }
    }

    fn refuse(&mut self, nak: Nak) {
        self.outbox.extend(Frame::new(NAK).u8(nak as u8).finish());
    }

    fn serve(&mut self, command: u8, mut f: Fields<'_>) -> Result<Frame, Nak> {
        let bad = Nak::BadArgument;
        let reply = Frame::new(command | REPLY);
        let body = &mut self.body;
        Ok(match command {
            cmd::WRITE_PARAM => {
                let axis = axis(f.u8().ok_or(bad)?)?;
                let kind = f.u8().ok_or(bad)? as usize;
                let value = f.f32().ok_or(bad)?;
                if kind > 2 || !value.is_finite() || value <= 0.0 {
                    return Err(bad);
                }
                body.axes[axis.index()].params[kind] = value;
                reply
            }
            cmd::START => {
                let axis = axis(f.u8().ok_or(bad)?)?;
                let how = match (f.u8().ok_or(bad)?, f.f32().ok_or(bad)?) {
                    (drive::FORWARD, _) => Drive::Velocity(Direction::Forward),
                    (drive::REVERSE, _) => Drive::Velocity(Direction::Reverse),
                    (drive::DISTANCE, d) if d.is_finite() => Drive::Distance(d),
                    (drive::COMPLIANT, _) if axis == Axis::Translation => Drive::Compliant,
                    (drive::COMPLIANT, _) => return Err(Nak::NotSupported),
                    _ => return Err(bad),
                };
                body.axes[axis.index()].start(how);
                reply
            }
            cmd::STOP => {
                body.axes[axis(f.u8().ok_or(bad)?)?.index()].drive = None;
                reply
            }
            cmd::STATUS => {
                let a = &body.axes[axis(f.u8().ok_or(bad)?)?.index()];
                let flags = a.stalled as u8 | (a.done as u8) << 1;
                reply.f32(a.position).f32(a.velocity).u8(flags)
            }
            // This stand-in never resets.
            cmd::RESET_COUNT => reply.put(&0u32.to_le_bytes()),
            cmd::BUMPERS => reply.put(&body.bumpers().to_le_bytes()),
            cmd::SONAR => {
                let id = f.u8().ok_or(bad)? as usize;
                if id >= SONARS {
                    return Err(bad);
                }
                reply.f32(body.sonar(id).unwrap_or(f32::NAN))
            }
            cmd::ODOMETRY => {
                let [x, y, h] = body.odometry();
                reply.f32(x).f32(y).f32(h)
            }
            cmd::BUTTON => match f.u8().ok_or(bad)? {
                0 | 1 => reply.u8(0),
                _ => return Err(bad),
            },
            cmd::SET_LED => {
                let id = f.u8().ok_or(bad)? as usize;
                let colour = f.u8().ok_or(bad)?;
                *body.leds.get_mut(id).ok_or(bad)? = colour;
                reply
            }
            cmd::NOW => reply.put(&body.time_us.to_le_bytes()),
            cmd::DESCRIBE => {
                let mut r = reply.put(&[SWITCHES as u8, SONARS as u8, 2, 2, 0]);
                for i in 0..SWITCHES {
                    r = r.put(&centidegrees(stand_in::switch_bearing(i)));
                }
                for i in 0..SONARS {
                    r = r.put(&centidegrees(stand_in::sonar_bearing(i)));
                }
                r
            }
            _ => return Err(Nak::UnknownCommand),
        })
    }
}

fn axis(code: u8) -> Result<Axis, Nak> {
    Axis::ALL
        .get(code as usize)
        .copied()
        .ok_or(Nak::BadArgument)
}

fn centidegrees(deg: f32) -> [u8; 2] {
    ((deg * 100.0).round() as i16).to_le_bytes()
}
