//! Circuit and protocol settings from Python keywords: each field of the Rust `*Params` by its
//! own name (`mobot.circuits.push_track(r, angle=20)`), a nested one (`push`, `align`, `track`,
//! ...) as a dict of its own (`push={"vel": 100}`). Checked at the call: an unknown keyword is a
//! `TypeError` naming it, a NaN, infinite or negative number a `ValueError` naming it (as
//! `push.vel` when nested).

use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString};

use mobot_circuits::{
    AlignParams, AsyncOnlineParams, BracketParams, GrazeParams, PushParams, PushTrackParams,
    PusherParams, Slide, SpinParams, SteerParams, TwoMThetaParams,
};

use crate::errors::invalid;

/// A circuit's or protocol's settings, checked.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Params {
    Align(AlignParams),
    PushTrack(PushTrackParams),
    Spin(SpinParams),
    Graze(GrazeParams),
    PrimPush(PushParams),
    Steer(SteerParams),
    TwoMTheta(TwoMThetaParams),
    AsyncOnline(AsyncOnlineParams),
    Pusher(PusherParams),
}

/// The settings of circuit `name` (as `Robot._circuit` names it): its defaults, then `kwargs`.
pub(crate) fn parse(
    py: Python<'_>,
    name: &str,
    kwargs: Option<&Bound<'_, PyDict>>,
) -> PyResult<Params> {
    let mut f = Fields::new(py, name, String::new(), kwargs)?;
    let params = match name {
        "align" => Params::Align(f.with(AlignParams::default(), align)?),
        "push-track" => Params::PushTrack(f.with(PushTrackParams::default(), push_track)?),
        "spin" => Params::Spin(f.with(SpinParams::default(), spin)?),
        "graze" => Params::Graze(f.with(GrazeParams::default(), graze)?),
        "prim-push" => Params::PrimPush(f.with(PushParams::default(), push)?),
        "steer" => Params::Steer(f.with(SteerParams::default(), steer)?),
        "two-m-theta" => Params::TwoMTheta(f.with(TwoMThetaParams::default(), two_m_theta)?),
        "async-online" => Params::AsyncOnline(f.with(AsyncOnlineParams::default(), async_online)?),
        "pusher" => Params::Pusher(f.with(PusherParams::default(), pusher)?),
        other => return Err(invalid(py, "name", format!("unknown circuit {other:?}"))),
    };
    f.finish()?;
    Ok(params)
}

/// The keywords of one `*Params`, read field by field; what is left over is unknown.
struct Fields<'py> {
    py: Python<'py>,
    circuit: String,
    /// `push.` inside a nested `push={...}`.
    prefix: String,
    given: Vec<(String, Bound<'py, PyAny>)>,
    known: Vec<&'static str>,
}

impl<'py> Fields<'py> {
    fn new(
        py: Python<'py>,
        circuit: &str,
        prefix: String,
        kwargs: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Self> {
        let mut given = Vec::new();
        if let Some(d) = kwargs {
            for (k, v) in d.iter() {
                let key = k.cast::<PyString>().map_err(|_| {
                    PyTypeError::new_err(format!("{circuit}: keywords must be strings, got {k}"))
                })?;
                given.push((key.to_str()?.to_string(), v));
            }
        }
        Ok(Fields {
            py,
            circuit: circuit.to_string(),
            prefix,
            given,
            known: Vec::new(),
        })
    }

    fn with<P>(
        &mut self,
        mut p: P,
        read: fn(&mut Fields<'py>, &mut P) -> PyResult<()>,
    ) -> PyResult<P> {
        read(self, &mut p)?;
        Ok(p)
    }

    fn take(&mut self, name: &'static str) -> Option<(String, Bound<'py, PyAny>)> {
        self.known.push(name);
        let i = self.given.iter().position(|(k, _)| k == name)?;
        let (_, v) = self.given.remove(i);
        Some((format!("{}{name}", self.prefix), v))
    }

    /// A length, speed, angle or time: finite and not negative.
    fn num(&mut self, name: &'static str, slot: &mut f32) -> PyResult<()> {
        let Some((arg, v)) = self.take(name) else {
            return Ok(());
        };
        if v.is_instance_of::<pyo3::types::PyBool>() {
            return Err(self.wrong_type(&arg, "a number", &v));
        }
        let x: f64 = v
            .extract()
            .map_err(|_| self.wrong_type(&arg, "a number", &v))?;
        if !x.is_finite() {
            return Err(invalid(self.py, &arg, format!("must be finite, got {x}")));
        }
        if x < 0.0 {
            return Err(invalid(
                self.py,
                &arg,
                format!("must be zero or more, got {x}"),
            ));
        }
        *slot = x as f32;
        Ok(())
    }

    /// A count (ticks, tries): a whole number, not negative.
    fn count(&mut self, name: &'static str, slot: &mut u32) -> PyResult<()> {
        let mut n = u64::from(*slot);
        self.whole(name, &mut n, u64::from(u32::MAX))?;
        *slot = n as u32;
        Ok(())
    }

    /// A size (a window of ticks).
    fn size(&mut self, name: &'static str, slot: &mut usize) -> PyResult<()> {
        let mut n = *slot as u64;
        self.whole(name, &mut n, u64::from(u32::MAX))?;
        *slot = n as usize;
        Ok(())
    }

    fn whole(&mut self, name: &'static str, slot: &mut u64, max: u64) -> PyResult<()> {
        let Some((arg, v)) = self.take(name) else {
            return Ok(());
        };
        if v.is_instance_of::<pyo3::types::PyBool>() {
            return Err(self.wrong_type(&arg, "a whole number", &v));
        }
        let n: i128 = v
            .extract()
            .map_err(|_| self.wrong_type(&arg, "a whole number", &v))?;
        if n < 0 {
            return Err(invalid(
                self.py,
                &arg,
                format!("must be zero or more, got {n}"),
            ));
        }
        if n > i128::from(max) {
            return Err(invalid(
                self.py,
                &arg,
                format!("must be at most {max}, got {n}"),
            ));
        }
        *slot = n as u64;
        Ok(())
    }

    fn flag(&mut self, name: &'static str, slot: &mut bool) -> PyResult<()> {
        let Some((arg, v)) = self.take(name) else {
            return Ok(());
        };
        *slot = v
            .extract()
            .map_err(|_| self.wrong_type(&arg, "True or False", &v))?;
        Ok(())
    }

    fn slide(&mut self, name: &'static str, slot: &mut Slide) -> PyResult<()> {
        let Some((arg, v)) = self.take(name) else {
            return Ok(());
        };
        let s: String = v
            .extract()
            .map_err(|_| self.wrong_type(&arg, "\"left\" or \"right\"", &v))?;
        *slot = match s.as_str() {
            "left" => Slide::Left,
            "right" => Slide::Right,
            other => {
                return Err(invalid(
                    self.py,
                    &arg,
                    format!("must be \"left\" or \"right\", got {other:?}"),
                ));
            }
        };
        Ok(())
    }

    /// A nested `*Params`, given as a dict of its fields.
    fn nested<P>(
        &mut self,
        name: &'static str,
        slot: &mut P,
        read: fn(&mut Fields<'py>, &mut P) -> PyResult<()>,
    ) -> PyResult<()> {
        let Some((arg, v)) = self.take(name) else {
            return Ok(());
        };
        let d = v
            .cast::<PyDict>()
            .map_err(|_| self.wrong_type(&arg, "a dict of its settings", &v))?;
        let mut inner = Fields::new(self.py, &self.circuit, format!("{arg}."), Some(d))?;
        read(&mut inner, slot)?;
        inner.finish()
    }

    fn wrong_type(&self, arg: &str, want: &str, got: &Bound<'py, PyAny>) -> PyErr {
        let ty = got
            .get_type()
            .name()
            .map(|n| n.to_string())
            .unwrap_or_default();
        PyTypeError::new_err(format!(
            "{}: `{arg}` must be {want}, got {ty}",
            self.circuit
        ))
    }

    /// Any keyword not read is unknown.
    fn finish(self) -> PyResult<()> {
        match self.given.first() {
            None => Ok(()),
            Some((k, _)) => Err(PyTypeError::new_err(format!(
                "{}: unknown keyword `{}{k}` (known: {})",
                self.circuit,
                self.prefix,
                self.known.join(", ")
            ))),
        }
    }
}

type Read<'py, P> = fn(&mut Fields<'py>, &mut P) -> PyResult<()>;

fn align(f: &mut Fields<'_>, p: &mut AlignParams) -> PyResult<()> {
    f.num("approach_vel", &mut p.approach_vel)?;
    f.num("press", &mut p.press)?;
    f.num("rotate_vel", &mut p.rotate_vel)?;
    f.count("tries", &mut p.tries)?;
    f.count("reacquires", &mut p.reacquires)?;
    f.num("back_off", &mut p.back_off)?;
    f.num("reacquire_turn", &mut p.reacquire_turn)?;
    f.num("reach", &mut p.reach)?;
    f.flag("centre", &mut p.centre)?;
    f.num("centre_vel", &mut p.centre_vel)?;
    f.num("press_vel", &mut p.press_vel)?;
    f.num("press_torque", &mut p.press_torque)
}

fn push(f: &mut Fields<'_>, p: &mut PushParams) -> PyResult<()> {
    f.num("vel", &mut p.vel)?;
    f.num("accel", &mut p.accel)?;
    f.num("torque", &mut p.torque)
}

fn push_track(f: &mut Fields<'_>, p: &mut PushTrackParams) -> PyResult<()> {
    f.num("angle", &mut p.angle)?;
    f.slide("slide", &mut p.slide)?;
    f.count("break_ticks", &mut p.break_ticks)?;
    f.num("clear", &mut p.clear)?;
    f.num("blade_margin", &mut p.blade_margin)?;
    f.nested("push", &mut p.push, push as Read<'_, _>)?;
    f.nested("align", &mut p.align, align as Read<'_, _>)
}

fn spin(f: &mut Fields<'_>, p: &mut SpinParams) -> PyResult<()> {
    f.num("clear", &mut p.clear)?;
    f.num("turn", &mut p.turn)?;
    f.num("retry_turn", &mut p.retry_turn)?;
    f.count("retries", &mut p.retries)?;
    f.nested("align", &mut p.align, align as Read<'_, _>)
}

fn graze(f: &mut Fields<'_>, p: &mut GrazeParams) -> PyResult<()> {
    f.num("back_off", &mut p.back_off)?;
    f.num("skim", &mut p.skim)?;
    f.num("angle", &mut p.angle)?;
    f.num("vel", &mut p.vel)?;
    f.num("rotate_vel", &mut p.rotate_vel)?;
    f.num("overshoot", &mut p.overshoot)?;
    f.num("near", &mut p.near)?;
    f.num("jump", &mut p.jump)?;
    f.count("corner_ticks", &mut p.corner_ticks)?;
    f.num("sonar_bearing", &mut p.sonar_bearing)
}

fn steer(f: &mut Fields<'_>, p: &mut SteerParams) -> PyResult<()> {
    f.num("lookahead", &mut p.lookahead)?;
    f.count("retarget_ticks", &mut p.retarget_ticks)?;
    f.num("rotate_vel", &mut p.rotate_vel)?;
    f.num("rotate_accel", &mut p.rotate_accel)?;
    f.num("end_tolerance", &mut p.end_tolerance)?;
    f.size("window", &mut p.window)
}

fn two_m_theta(f: &mut Fields<'_>, p: &mut TwoMThetaParams) -> PyResult<()> {
    f.nested("push", &mut p.push, push as Read<'_, _>)?;
    f.num("tolerance", &mut p.tolerance)?;
    f.count("settle", &mut p.settle)?;
    f.num("grace", &mut p.grace)?;
    f.num("rearm", &mut p.rearm)?;
    f.num("back_off", &mut p.back_off)?;
    f.num("step", &mut p.step)?;
    f.num("turn_vel", &mut p.turn_vel)?;
    f.num("turn_accel", &mut p.turn_accel)?;
    f.num("move_vel", &mut p.move_vel)?;
    f.nested("approach", &mut p.approach, align as Read<'_, _>)?;
    f.flag("halve_on_reversal", &mut p.halve_on_reversal)?;
    f.num("min_step", &mut p.min_step)?;
    f.flag("fine", &mut p.fine)?;
    f.nested("bracket", &mut p.bracket, bracket as Read<'_, _>)?;
    f.count("probes", &mut p.probes)?;
    f.num("probe_push", &mut p.probe_push)?;
    f.num("probe_wait", &mut p.probe_wait)?;
    f.num("fine_tolerance", &mut p.fine_tolerance)?;
    f.num("stall_backoff", &mut p.stall_backoff)
}

fn bracket(f: &mut Fields<'_>, p: &mut BracketParams) -> PyResult<()> {
    f.num("vel", &mut p.vel)?;
    f.num("accel", &mut p.accel)?;
    f.num("reach", &mut p.reach)
}

fn async_online(f: &mut Fields<'_>, p: &mut AsyncOnlineParams) -> PyResult<()> {
    f.nested("track", &mut p.track, push_track as Read<'_, _>)?;
    f.num("cone", &mut p.cone)?;
    f.count("cone_ticks", &mut p.cone_ticks)?;
    f.nested("spin", &mut p.spin, spin as Read<'_, _>)?;
    f.nested("graze", &mut p.graze, graze as Read<'_, _>)?;
    f.num("regraze_along", &mut p.regraze_along)?;
    f.count("regraze", &mut p.regraze)?;
    f.num("clear_angle", &mut p.clear_angle)?;
    f.count("seek", &mut p.seek)?;
    f.num("seek_wait", &mut p.seek_wait)?;
    f.num("seek_reach", &mut p.seek_reach)?;
    f.num("seek_spread", &mut p.seek_spread)?;
    // The scan holds at most four stops' readings (more would be ignored): say so.
    let mut scans = u64::from(p.seek_scans);
    f.whole("seek_scans", &mut scans, 4)?;
    p.seek_scans = scans as u32;
    f.num("seek_beam", &mut p.seek_beam)?;
    f.num("seek_extent", &mut p.seek_extent)?;
    f.num("seek_join", &mut p.seek_join)?;
    f.num("seek_bump", &mut p.seek_bump)?;
    f.num("retrack", &mut p.retrack)
}

fn pusher(f: &mut Fields<'_>, p: &mut PusherParams) -> PyResult<()> {
    f.nested("push", &mut p.push, push as Read<'_, _>)?;
    f.nested("align", &mut p.align, align as Read<'_, _>)
}
