//! How a new setpoint is reached (MSC.64(67) Annex 3 3.2: "at a preset turning rate or
//! radius"): the `turnMode` of both autopilots.
//!
//! - `heading`: the reference model of the paper's eq. 45 (`reference`), unchanged.
//! - `rateOfTurn`: the desired heading turns at `turnRate`.
//! - `radius`: it turns at U / `turnRadius`, U the ship's speed at each sample, so a
//!   ship that slows down in the turn turns slower and keeps the radius.
//!
//! In the two turn modes the desired rate follows a trapezoid: it ramps in at a
//! constant angular acceleration, holds the turn rate and ramps out, so that the turn
//! starts and ends without a jump in rate, and it brakes on the braking curve, so that
//! the desired heading lands on the setpoint without passing it. The profile is worked
//! out online from the present desired heading and rate, so a setpoint or speed that
//! changes in the middle of a turn is followed from where the turn is.
//!
//! The ramps are sized on the Nomoto ship the autopilot is designed for (K, T): a ramp
//! takes at least [`RAMP_TIME_FACTOR`] T, so the feed-forward rudder (T r' + r) / K of
//! its end is at most 1.5 times the turn's steady rudder r / K, and (F T r' + r) / K
//! (F the factor) at most [`TURN_RUDDER_SHARE`] of the rudder limit; a rate of turn that
//! would need more than [`MAX_RATE_SHARE`] of that rudder in the steady turn is cut to
//! it. A ramp of 2 T rather than T leaves the ship's own lag (about T) less to catch up
//! at the ramp out: in a seaway, where the autopilot's estimate of the disturbance
//! lags as well, the overshoot of a 20 deg turn of the full-load bulk carrier at Hs 7 m
//! halves (benchmarks/turns_and_seas.py).

use serde::{Deserialize, Serialize};

use crate::reference::{DesiredHeading, ReferenceModel, ReferenceState};

/// The turnMode Enumeration (items from 1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum TurnMode {
    #[default]
    Heading = 1,
    RateOfTurn = 2,
    Radius = 3,
}

impl TurnMode {
    /// The item `value`; the XML's min and max keep it in 1..=3, anything else counts
    /// as the default.
    pub fn from_item(value: i32) -> Self {
        match value {
            2 => Self::RateOfTurn,
            3 => Self::Radius,
            _ => Self::Heading,
        }
    }
}

/// The ramps take at least this many times the design ship's T.
pub const RAMP_TIME_FACTOR: f64 = 2.0;
/// The share of the rudder limit the feed-forward of a turn may ask for; the rest is
/// left to the feedback, against the sea and the model's error.
pub const TURN_RUDDER_SHARE: f64 = 0.8;
/// The share of that rudder a steady turn may ask for; a faster turn rate is cut.
pub const MAX_RATE_SHARE: f64 = 0.8;

/// A turn at a set rate of turn or radius, on the design ship.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TurnDesign {
    /// `RateOfTurn` or `Radius`.
    pub mode: TurnMode,
    /// turnRate [rad/s], > 0.
    pub turn_rate: f64,
    /// turnRadius [m], > 0.
    pub turn_radius: f64,
    /// |K| of the design ship at the present speed [1/s], > 0.
    pub ship_gain: f64,
    /// T of the design ship at the present speed [s], > 0.
    pub ship_time_constant: f64,
    /// The rudder limit [rad], > 0.
    pub rudder_limit: f64,
}

impl TurnDesign {
    /// The rate of turn the turn is steered at with the ship at `speed` [m/s]: the
    /// wanted one, cut to what the design ship turns at with `MAX_RATE_SHARE` of the
    /// turn's rudder.
    pub fn rate(&self, speed: f64) -> f64 {
        let wanted = match self.mode {
            TurnMode::Radius => speed.abs() / self.turn_radius,
            _ => self.turn_rate,
        };
        wanted.min(MAX_RATE_SHARE * self.ship_gain * self.rudder_budget())
    }

    fn rudder_budget(&self) -> f64 {
        TURN_RUDDER_SHARE * self.rudder_limit
    }

    /// The angular acceleration of the ramps for a turn at `rate` [rad/s^2]:
    /// rate / (F T), or less where (F T r' + r) / K would pass the rudder budget.
    pub fn acceleration(&self, rate: f64) -> f64 {
        let room = self.ship_gain * self.rudder_budget() - rate;
        rate.min(room) / (RAMP_TIME_FACTOR * self.ship_time_constant)
    }
}

/// One sample of the trapezoid: the desired heading and rate one sample period `h`
/// later, from `state`, for the setpoint `target` (continuous), at most `rate`, ramps
/// of `acceleration` (steeper where the present rate could not brake in time). The
/// heading moves by the mean of the two rates times h (exact for a rate that ramps
/// linearly), and the next rate is the largest that keeps the
/// setpoint within the braking distance v^2 / (2 a) of a ramp out, so the heading lands
/// on the setpoint without passing it.
pub fn profile_step(state: &ReferenceState, target: f64, rate: f64, acceleration: f64, h: f64) -> ReferenceState {
    let remaining = target - state.heading;
    // Towards the setpoint; on it, the way the turn goes.
    let direction = if remaining < 0.0 || (remaining == 0.0 && state.rate < 0.0) { -1.0 } else { 1.0 };
    let distance = remaining.abs();
    // The rate towards the setpoint.
    let speed = direction * state.rate;
    // A turn that already goes faster than its ramp can brake from (a setpoint moved
    // nearer, a mode changed in the turn) brakes harder, as hard as it must to stop on
    // the setpoint, rather than pass it; at most to rest in one sample (on the
    // setpoint already: at once).
    let acceleration = if speed > 0.0 {
        acceleration.max((speed * speed / (2.0 * distance)).min(speed / h))
    } else {
        acceleration
    };
    let step = acceleration * h;
    // Largest v with v^2 / (2 a) + v h / 2 <= distance - speed h / 2.
    let half = step / 2.0;
    let radicand = half * half + 2.0 * acceleration * (distance - speed * h / 2.0);
    let braking = if radicand >= 0.0 { -half + radicand.sqrt() } else { f64::NEG_INFINITY };
    let next = rate.min(braking).clamp(speed - step, speed + step);
    // The last step: the rate is down to one ramp step (so stopping is no jump beyond
    // a ramp step) and the setpoint is within a h^2 (on the braking curve it is then
    // within a h^2 / 2, what this step would move); land on it at rest.
    if speed.abs() <= step && distance <= step * h {
        return ReferenceState { heading: target, rate: 0.0 };
    }
    ReferenceState { heading: state.heading + direction * (speed + next) / 2.0 * h, rate: direction * next }
}

/// What shapes the setpoint into the desired heading, its rate and acceleration:
/// eq. 45, or a turn at a set rate or radius.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SetpointShaper {
    model: ReferenceModel,
    /// None in the `heading` mode.
    turn: Option<TurnDesign>,
    sample_period: f64,
}

impl SetpointShaper {
    /// The reference model (xi, wn) at `sample_period`, and the turn design unless the
    /// mode is `heading`.
    pub fn new(damping: f64, natural_frequency: f64, sample_period: f64, turn: Option<TurnDesign>) -> Self {
        Self {
            model: ReferenceModel::new(damping, natural_frequency, sample_period),
            turn: turn.filter(|t| t.mode != TurnMode::Heading),
            sample_period,
        }
    }

    /// phi_d, phi_d' and phi_d'' now for the setpoint `setpoint` (continuous), with the
    /// ship at `speed` (for the radius mode).
    pub fn desired(&self, state: &ReferenceState, setpoint: f64, speed: f64) -> DesiredHeading {
        match &self.turn {
            None => self.model.desired(state, setpoint),
            Some(_) => {
                let next = self.advance(state, setpoint, speed);
                DesiredHeading {
                    heading: state.heading,
                    rate: state.rate,
                    acceleration: (next.rate - state.rate) / self.sample_period,
                }
            }
        }
    }

    /// The state one sample period later, with `setpoint` held.
    pub fn advance(&self, state: &ReferenceState, setpoint: f64, speed: f64) -> ReferenceState {
        match &self.turn {
            None => self.model.advance(state, setpoint),
            Some(turn) => {
                let rate = turn.rate(speed);
                profile_step(state, setpoint, rate, turn.acceleration(rate), self.sample_period)
            }
        }
    }
}

/// A commanded turn is under way: the desired heading is more than 0.2 deg from the
/// setpoint or still moving (more than 0.01 deg/s). The off-heading alarm is suppressed
/// for as long, since the heading lags the desired one by the turn's own dynamics.
pub fn commanded_turn(reference: &ReferenceState, setpoint: f64) -> bool {
    reference.rate.abs() > 0.01_f64.to_radians() || (setpoint - reference.heading).abs() > 0.2_f64.to_radians()
}

/// Whether a commanded turn is rudder-limited: from the first sample of the turn at
/// which the rudder demand reached its limit (`limit_reached`) until the turn ends,
/// given whether the previous sample's was (`was`). In such a turn the desired heading
/// outruns the ship (the paper's reference model asks a large course change of the
/// full-load ship for more than the rudder limit), so the heading error is the turn's,
/// not a disturbance's, and the ship accelerates as hard as it can: PidAutopilot holds
/// its integral and LadrcAutopilot's wave observer widens its LF bandwidth.
pub fn rudder_limited_turn(was: bool, commanded_turn: bool, limit_reached: bool) -> bool {
    commanded_turn && (was || limit_reached)
}

#[cfg(test)]
mod tests;
