//! One axis's servo, run at physics rate.
//!
//! Each axis is a force-limited velocity servo. A reference velocity `v_ref` moves toward the
//! commanded velocity by at most `accel · dt` per step (the trapezoidal profile; a `'by` move
//! follows the braking curve `√(2·accel·remaining)` of the encoder distance so it stops on
//! target, the reference being allowed to fall at up to `2·accel` to stay on that curve in the
//! last steps; `stop` ramps the reference down at `accel`). A reference that must pass through
//! zero (a stop, a drive the other way) while something holds the robot back starts its ramp
//! from the velocity the robot has: the anti-windup of a rate-limited reference, so a robot
//! stopped against a wall can back off at once. The servo asks for the generalised force
//! that would bring the measured velocity to `v_ref` within the step,
//! `F_req = m (v_ref − v)/dt` (or `I (ω_ref − ω)/dt`), and applies it clamped to the torque
//! limit. It is therefore a very stiff servo that saturates whenever the axis lags its
//! reference by more than `F_max·dt/m` (12 mm/s for TOMMY at the default torque).
//!
//! **Stall detector** (footnote 7, the impediment signal): while a `Velocity` or `Distance`
//! drive runs, if the servo is saturated (`|F_req| > F_max`) for `stall_debounce` seconds without
//! a break, the axis reports `stalled`, and the module stops the motor: the reference drops to
//! zero and the drive ends (the axis then holds still, again force-limited). A compliant axis
//! never stalls; a stopped axis that is pushed resists up to its limit but does not report a
//! stall (no motion was commanded).

/// What an axis's motor is doing, as its drive electronics would report it (the motor-current
/// signal the stall detector watches).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MotorReading {
    /// Force (N, translation) or torque (N·m, rotation) applied in the last physics step.
    pub effort: f64,
    /// The same in the axis's torque units (Figure 14's "obscure units").
    pub effort_units: f64,
    /// Whether the servo was at its limit in the last physics step.
    pub saturated: bool,
    /// How long it has been at its limit without a break, seconds.
    pub saturated_for: f64,
}

#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(super) enum Mode {
    /// Stopped: the servo holds zero velocity (decelerating at the axis's acceleration).
    #[default]
    Hold,
    /// Run at the axis speed with this sign.
    Velocity(f64),
    /// Move to this position (SI) from the start, then hold.
    Distance(f64),
    /// No drive at all.
    Compliant,
}

#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(super) struct AxisState {
    pub(super) mode: Mode,
    /// Encoder travel since the last start, SI.
    pub(super) position: f64,
    /// Measured velocity, SI.
    pub(super) velocity: f64,
    pub(super) v_ref: f64,
    /// The servo's integral term, N or N·m: the load it has learnt to hold.
    pub(super) bias: f64,
    pub(super) stalled: bool,
    pub(super) done: bool,
    pub(super) motor: MotorReading,
}

/// Time constant of the servos' integral action, seconds.
pub const SERVO_INTEGRAL_TIME: f64 = 0.02;

/// One physics step of one axis's servo; returns the force (or torque) applied.
#[allow(clippy::too_many_arguments)] // one servo's inputs, kept as plain numbers
pub(super) fn servo(
    a: &mut AxisState,
    speed: f64,
    accel: f64,
    limit: f64,
    v: f64,
    inertia: f64,
    dt: f64,
    debounce: f64,
) -> f64 {
    let target = match a.mode {
        Mode::Compliant => {
            a.v_ref = v;
            a.motor = MotorReading::default();
            return 0.0;
        }
        Mode::Hold => 0.0,
        Mode::Velocity(sign) => sign * speed,
        Mode::Distance(target) => {
            let remaining = target - a.position;
            let braking = libm::sqrt(2.0 * accel * remaining.abs());
            // The floor of one step's acceleration keeps the last micrometres from taking
            // forever; a speed of 0 still means no motion.
            remaining.signum() * speed.min(braking.max(accel * dt))
        }
    };
    // On the braking curve of a `'by` move, let the reference follow the curve: in discrete
    // steps the curve falls slightly faster than `accel·dt` per step (by (accel·dt)²/2v), and
    // clamping at exactly `accel·dt` would leave the robot ahead of it, arriving early with a
    // velocity step. Twice the acceleration is ample and is reached only in the last steps.
    let braking = matches!(a.mode, Mode::Distance(_))
        && target.abs() < a.v_ref.abs()
        && target * a.v_ref >= 0.0;
    // Anti-windup of the rate-limited reference: a reference that must pass through zero (a
    // stop, or a drive the other way) while something holds the robot back (the servo at its
    // limit, the robot moving the reference's way but slower) starts its ramp from the velocity
    // the robot actually has. Without this a robot stopped against a wall would go on pressing
    // it until the reference had ramped down from the old speed (`speed/accel`, 1.3 s at the
    // defaults) and a drive back would stall against the wall meanwhile. A robot pushed back
    // against its reference is overpowered, not held: it keeps resisting. A braking `'by` move
    // keeps its sign and is left alone: held, it stalls.
    let held = a.motor.saturated && v * a.v_ref >= 0.0 && v.abs() < a.v_ref.abs();
    if held && target * a.v_ref <= 0.0 {
        a.v_ref = v;
    }
    let max_dv = if braking {
        2.0 * accel * dt
    } else {
        accel * dt
    };
    a.v_ref += (target - a.v_ref).clamp(-max_dv, max_dv);
    // Proportional on the robot's own inertia (reach v_ref within the step), plus an integral
    // term with time constant SERVO_INTEGRAL_TIME for the load it pushes: without it a slow push
    // against a heavy object asks for only inertia·v/dt, neither moving it nor saturating (so it
    // would never stall either); with it the servo holds its speed under load and a load beyond
    // the limit saturates it.
    let error = a.v_ref - v;
    a.bias = (a.bias + inertia * error / SERVO_INTEGRAL_TIME).clamp(-limit, limit);
    let required = inertia * error / dt + a.bias;
    let effort = required.clamp(-limit, limit);
    let saturated = required.abs() > limit;
    let running = matches!(a.mode, Mode::Velocity(_) | Mode::Distance(_));
    let saturated_for = if saturated {
        a.motor.saturated_for + dt
    } else {
        0.0
    };
    a.motor = MotorReading {
        effort,
        effort_units: 0.0,
        saturated,
        saturated_for,
    };
    if running && saturated && saturated_for >= debounce - 0.5 * dt {
        // Footnote 7: the impediment detector fires and the module stops the motor.
        a.stalled = true;
        a.mode = Mode::Hold;
        a.v_ref = 0.0;
        a.bias = 0.0;
    }
    effort
}
