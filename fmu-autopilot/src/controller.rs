//! One sample of the LADRC autopilot: observer (eqs. 14-15), reference model (eq. 45),
//! control law (eq. 16), rudder limit, servo law (eqs. 30-33) and off-heading alarm,
//! as a function of the previous sample's state, the parameters and the inputs.
//!
//! Bumpless start: at the first sample phi_d and z1 start at the measured heading, with
//! phi_d' = z2 = z3 = 0, so the controller starts from the ship's present heading and
//! the turn is the reference model's smooth one.
//!
//! Bumpless parameter change: when the parameters differ from those of the previous
//! sample, the new ones are used from this sample on with the states kept, and
//! - a change of b0 re-bases the disturbance estimate, z3 -= (b0_new - b0_old) delta,
//!   with delta the rudder angle the observer holds over the past sample period. That
//!   keeps the observer's estimated yaw acceleration z3 + b0 delta (the physics) as it
//!   was; z3 is the total disturbance f of eq. 13, which contains (b - b0) delta, so it
//!   must move when b0 does. In a steady state (rudder at the demand) this alone keeps
//!   the demand continuous.
//! - whatever jump of the unlimited rudder demand remains (from wc, wo, b0, xi, wn) is
//!   taken up by a transfer offset added to the demand, which then decays as
//!   e^{-wc t}: the demand moves from the old parameters' value to the new one
//!   monotonically, on the time scale of the control loop itself, without disturbing
//!   the estimates (a faster or slower observer then settles at its own new lag,
//!   smoothly, at the new observer bandwidth).
//! - rudderDirection is fixed once initialized, so the turning rudder the states hold
//!   keeps its meaning.
//! - the servo-law parameters (k1, k2, T_E), the rudder limit and the alarm parameters
//!   act at once. The servo law is memoryless: its command moves by the change of
//!   T_E k1 tanh(k2 (delta - delta_d)), which is nil once the rudder has reached the
//!   demand; a lower rudder limit clips the demand at once, and the rudder then
//!   follows at no more than k1.

use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

use crate::alarm::OffHeadingAlarm;
use crate::angles::{smallest_signed_angle, unwrap_towards, wrap_to_two_pi};
use crate::control_law::{limit_rudder, PdLaw, ServoLaw};
use crate::observer::DiscreteObserver;
use crate::parameters::Parameters;
use crate::reference::{DesiredHeading, ReferenceModel, ReferenceState};
use crate::signals::{Inputs, Outputs};

/// The parameters of one sample and everything derived from them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Design {
    pub parameters: Parameters,
    observer: DiscreteObserver,
    reference: ReferenceModel,
    law: PdLaw,
    servo: ServoLaw,
    /// Per-sample decay e^{-wc h} of the bumpless transfer offset.
    offset_decay: f64,
}

impl Design {
    pub fn new(parameters: &Parameters) -> Self {
        let p = parameters;
        Self {
            parameters: p.clone(),
            observer: DiscreteObserver::new(p.observer_bandwidth, p.control_gain, p.sample_period),
            reference: ReferenceModel::new(
                p.reference_damping,
                p.reference_natural_frequency,
                p.sample_period,
            ),
            law: PdLaw::new(p.control_bandwidth, p.control_gain),
            servo: ServoLaw {
                rate_limit: p.servo_rate_limit,
                gain: p.servo_gain,
                steering_time_constant: p.steering_time_constant,
            },
            offset_decay: (-p.control_bandwidth * p.sample_period).exp(),
        }
    }
}

/// What one sample hands to the next.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ControllerState {
    /// Observer states z1 (continuous heading), z2, z3.
    pub z: [f64; 3],
    /// phi_d (continuous) and phi_d' for the next sample.
    pub reference: ReferenceState,
    /// The setpoint, unwrapped against phi_d when the input last changed.
    pub setpoint: f64,
    /// The setpoint input as last seen, to detect a change.
    pub setpoint_input: f64,
    /// The measured rudder angle as turning rudder (times rudderDirection), held over
    /// the next sample period by the observer.
    pub rudder: f64,
    /// Bumpless transfer offset of the rudder demand after a parameter change [rad].
    pub demand_offset: f64,
    pub alarm: OffHeadingAlarm,
}

/// Observer update, setpoint and reference, and the unlimited demand of one sample.
struct Estimate {
    z: [f64; 3],
    reference: ReferenceState,
    setpoint: f64,
    desired: DesiredHeading,
    demand: f64,
}

fn estimate(design: &Design, previous: Option<&ControllerState>, inputs: &Inputs) -> Estimate {
    let (z, reference, setpoint) = match previous {
        None => {
            // Bumpless start at the measured heading (taken in [0, 2 pi): an input of
            // any range, however large, starts the continuous heading near zero).
            let heading = wrap_to_two_pi(inputs.heading);
            let setpoint = unwrap_towards(heading, inputs.heading_setpoint);
            (
                [heading, 0.0, 0.0],
                ReferenceState::at_rest(heading),
                setpoint,
            )
        }
        Some(state) => {
            let predicted = design.observer.predict(&state.z, state.rudder);
            // The observer runs on a continuous heading: unwrap the measurement.
            let heading = unwrap_towards(predicted[0], inputs.heading);
            let z = design.observer.correct(&predicted, heading);
            // A new setpoint is reached the short way from the present phi_d.
            let setpoint = if inputs.heading_setpoint == state.setpoint_input {
                state.setpoint
            } else {
                unwrap_towards(state.reference.heading, inputs.heading_setpoint)
            };
            (z, state.reference, setpoint)
        }
    };
    let desired = design.reference.desired(&reference, setpoint);
    let demand = design.law.demand(&z, &desired);
    Estimate {
        z,
        reference,
        setpoint,
        desired,
        demand,
    }
}

/// The transfer offset carried over from the previous sample, decayed by one period.
fn decayed_offset(design: &Design, previous: &ControllerState) -> f64 {
    previous.demand_offset * design.offset_decay
}

/// Sample number `index` with `design`. `previous` is the state left by the previous
/// sample (None at the first), `previous_design` the design that sample used.
pub fn sample(
    design: &Design,
    previous_design: Option<&Design>,
    previous: Option<&ControllerState>,
    inputs: &Inputs,
    index: u64,
) -> (ControllerState, Outputs) {
    let p = &design.parameters;
    let (now, demand_offset) = match (previous_design, previous) {
        (Some(old), Some(state)) if old.parameters != design.parameters => {
            // What the previous parameters would demand now ...
            let before = estimate(old, Some(state), inputs);
            let demand_before = before.demand + decayed_offset(old, state);
            // ... and the new ones, with z3 consistent with the new b0.
            let mut rebased = state.clone();
            rebased.z[2] -= (p.control_gain - old.parameters.control_gain) * state.rudder;
            let now = estimate(design, Some(&rebased), inputs);
            let offset = demand_before - now.demand;
            (now, offset)
        }
        _ => {
            let offset = previous.map_or(0.0, |state| decayed_offset(design, state));
            (estimate(design, previous, inputs), offset)
        }
    };
    // The law and the observer work in turning rudder u = rudderDirection delta; the
    // limit is symmetric, and the servo law is odd in (delta - delta_d), so it acts on
    // the hull's own rudder angle with the demand turned back into it.
    let unlimited_demand = now.demand + demand_offset;
    let (turning_demand, limit_reached) = limit_rudder(unlimited_demand, p.rudder_limit);
    let demand = p.direction() * turning_demand;
    let command = design.servo.command(inputs.rudder_angle, demand);

    let mut alarm = previous.map(|s| s.alarm.clone()).unwrap_or_default();
    let deviation = smallest_signed_angle(inputs.heading - now.desired.heading);
    let alarm_raised = alarm.update(
        index,
        p.sample_period,
        deviation,
        p.off_heading_limit,
        p.off_heading_delay,
    );

    let outputs = Outputs {
        rudder_command: command,
        rudder_demand: demand,
        heading_reference: wrap_to_two_pi(now.desired.heading),
        heading_reference_rate: now.desired.rate,
        estimated_heading: wrap_to_two_pi(now.z[0]),
        estimated_yaw_rate: now.z[1],
        estimated_disturbance: now.z[2],
        heading_error: smallest_signed_angle(inputs.heading - inputs.heading_setpoint),
        rudder_limit_reached: limit_reached,
        off_heading_alarm: alarm_raised,
    };
    let state = ControllerState {
        z: now.z,
        reference: design.reference.advance(&now.reference, now.setpoint),
        setpoint: now.setpoint,
        setpoint_input: inputs.heading_setpoint,
        rudder: p.direction() * inputs.rudder_angle,
        demand_offset,
        alarm,
    };
    (rebased_near_zero(state), outputs)
}

/// Turns past which the continuous headings are moved back by whole turns.
const REBASE_TURNS: f64 = 4.0;

/// The continuous headings (z1, phi_d, the unwrapped setpoint) moved together by whole
/// turns once the ship has turned round more than [`REBASE_TURNS`] times, so that a
/// ship circling for days keeps full precision. Everything the controller computes
/// depends only on their differences and on angles modulo 2 pi.
fn rebased_near_zero(mut state: ControllerState) -> ControllerState {
    let turns = (state.z[0] / TAU).round();
    if turns.abs() >= REBASE_TURNS {
        let shift = turns * TAU;
        state.z[0] -= shift;
        state.reference.heading -= shift;
        state.setpoint -= shift;
    }
    state
}
