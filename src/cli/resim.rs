//! The re-run that `mobot replay --verify` compares a recording with, as a stream: the embedded
//! scenario re-simulated with the recorded seed into a recorder (exactly as `mobot run --record`
//! records: a sample after every tick), ticked only as far as the comparison reads its messages,
//! so that nothing of it is held beyond the messages of one log time. The recorder writes
//! unchunked MCAP into a small buffer that the stream reader drains.

use std::cell::RefCell;
use std::collections::VecDeque;
use std::io::{self, Read, Seek, SeekFrom, Write};
use std::rc::Rc;

use mobot_sim::record::{RecordOptions, Recorder, RecordingMeta};
use mobot_sim::session::Session;

/// Where the recorder writes: bytes not yet read, and how many were ever written.
#[derive(Clone, Default)]
struct Tap(Rc<RefCell<(VecDeque<u8>, u64)>>);

impl Write for Tap {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        let mut t = self.0.borrow_mut();
        t.0.extend(buf);
        t.1 += buf.len() as u64;
        Ok(buf.len())
    }

    fn flush(&mut self) -> io::Result<()> {
        Ok(())
    }
}

impl Seek for Tap {
    /// Only where it is: an unchunked recorder never goes back.
    fn seek(&mut self, to: SeekFrom) -> io::Result<u64> {
        let at = self.0.borrow().1;
        match to {
            SeekFrom::Current(0) | SeekFrom::End(0) => Ok(at),
            SeekFrom::Start(p) if p == at => Ok(at),
            _ => Err(io::Error::other("the re-run's recording is a stream")),
        }
    }
}

/// The re-run, read as an MCAP byte stream.
pub struct Resim {
    session: Session,
    recorder: Option<Recorder<Tap>>,
    tap: Tap,
    started: bool,
}

impl Resim {
    /// Starts re-running `session` (the embedded scenario, seeded as recorded) under `meta`.
    pub fn new(session: Session, meta: &RecordingMeta) -> Result<Resim, String> {
        let tap = Tap::default();
        let options = RecordOptions {
            chunk_size: 0,
            ..RecordOptions::default()
        };
        let recorder = Recorder::with_options(tap.clone(), meta, session.runner(), options)
            .map_err(|e| e.to_string())?;
        Ok(Resim {
            session,
            recorder: Some(recorder),
            tap,
            started: false,
        })
    }

    /// One more tick of the re-run (and its samples); at the end, the recording's end.
    fn advance(&mut self) -> io::Result<()> {
        let Some(recorder) = &mut self.recorder else {
            return Ok(());
        };
        let stopped = if !self.started {
            self.started = true;
            self.session.check().is_some()
        } else {
            match self.session.step() {
                Ok(stop) => {
                    recorder
                        .record_tick(self.session.runner())
                        .map_err(io::Error::other)?;
                    stop.is_some()
                }
                Err(e) => {
                    // A blow-up reproduces as a blow-up: the recording says so and ends.
                    let _ = recorder.record_error(self.session.runner(), &e);
                    true
                }
            }
        };
        if stopped {
            if let Some(r) = self.recorder.take() {
                r.finish().map_err(io::Error::other)?;
            }
        }
        Ok(())
    }
}

impl Read for Resim {
    fn read(&mut self, buf: &mut [u8]) -> io::Result<usize> {
        while self.tap.0.borrow().0.is_empty() && self.recorder.is_some() {
            self.advance()?;
        }
        let mut t = self.tap.0.borrow_mut();
        let n = buf.len().min(t.0.len());
        for (b, x) in buf.iter_mut().zip(t.0.drain(..n)) {
            *b = x;
        }
        Ok(n)
    }
}
