//! One sample of the PID autopilot, as a function of the previous sample's state, the
//! parameters and the inputs.
//!
//! 1. Headings: the measured heading is unwrapped against the previous sample's
//!    (continuous) heading; a new setpoint is reached the short way from the present
//!    psi_d; the reference model (eq. 45) gives psi_d, r_d and r_d'.
//! 2. The heading error e = psi - psi_d goes through the wave filter (`wave_filter`),
//!    giving e_f and e_f'. Filtering the error rather than the heading delays psi_d as
//!    much as psi, so a turn that the feed-forward makes the ship follow shows no
//!    apparent error from the filter's lag (about 15 s at low frequency).
//!    With `waveFilter` false, e_f = e and e_f' is the backward difference of e.
//! 3. delta = delta_ff - Kp e_f - Kd e_f' + I, delta_ff = (T r_d' + r_d) / K (`gains`),
//!    limited to +-rudderLimit. The integral term I (rudder, rad) grows by -Ki h e_f per
//!    sample, except while the demand is clipped and the growth would push it further
//!    into the limit (conditional integration), and except during a rudder-limited turn
//!    (`heading_control::turn::rudder_limited_turn`: from the limit to the end of the
//!    commanded turn): the desired heading then outruns the ship, and the error it
//!    leaves is the turn's, not a steady disturbance's (integrated, it made a 1 rad turn
//!    of the full-load ship overshoot by 0.9 deg in calm water; held, by 0.3 deg). The
//!    integral is kept within +-rudderLimit, so a lowered limit also bounds it at once.
//! 4. Off-heading alarm on heading - psi_d.
//!
//! Bumpless start: at the first sample psi_d starts at the measured heading with
//! r_d = 0, the filter at rest at e = 0, and I at the measured rudder angle (limited):
//! an autopilot switched on while the ship is steered by hand with some rudder against
//! a steady yaw moment keeps that rudder and takes over smoothly.
//!
//! The controller works in turning rudder u = rudderDirection delta, so K > 0 for
//! either hull.

use heading_control::rudder::limit_rudder;
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

use heading_control::alarm::OffHeadingAlarm;
use heading_control::angles::{smallest_signed_angle, unwrap_towards, wrap_to_two_pi};
use heading_control::reference::{DesiredHeading, ReferenceState};
use heading_control::speed::speed_in_use;
use heading_control::turn::{commanded_turn, rudder_limited_turn, SetpointShaper, TurnDesign, TurnMode};

use crate::gains::Gains;
use crate::parameters::Parameters;
use crate::signals::{Inputs, Outputs};
use crate::wave_filter::{WaveFilter, WaveFilterDesign};

/// The parameters of one sample and everything derived from them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Design {
    pub parameters: Parameters,
    pub gains: Gains,
    /// The reference model (eq. 45) or the turn at a set rate or radius.
    reference: SetpointShaper,
    /// Per-sample decay e^{-wn h} of the bumpless transfer offset.
    transfer_decay: f64,
    /// None when waveFilter is false.
    filter: Option<WaveFilter>,
}

impl Design {
    pub fn new(parameters: &Parameters) -> Self {
        let p = parameters;
        let filter = p.wave_filter.then(|| {
            WaveFilter::new(
                WaveFilterDesign {
                    notch_frequency: p.wave_frequency,
                    notch_damping: p.notch_damping,
                    low_pass_frequency: p.low_pass_frequency,
                    low_pass_damping: p.low_pass_damping,
                },
                p.sample_period,
            )
        });
        Self {
            parameters: p.clone(),
            gains: Gains::pole_placement(
                p.ship_gain,
                p.ship_time_constant,
                p.design_natural_frequency,
                p.design_damping,
            ),
            reference: SetpointShaper::new(
                p.reference_damping,
                p.reference_natural_frequency,
                p.sample_period,
                Some(TurnDesign {
                    mode: TurnMode::from_item(p.turn_mode),
                    turn_rate: p.turn_rate,
                    turn_radius: p.turn_radius,
                    ship_gain: p.ship_gain,
                    ship_time_constant: p.ship_time_constant,
                    rudder_limit: p.rudder_limit,
                }),
            ),
            transfer_decay: (-p.design_natural_frequency * p.sample_period).exp(),
            filter,
        }
    }

    /// The ship's speed the radius mode turns at.
    fn speed(&self, inputs: &Inputs) -> f64 {
        speed_in_use(inputs.ship_speed, self.parameters.nominal_speed)
    }

    /// The feed-forward and the unlimited demand (step 3) of this design for the
    /// filtered error and its rate, the integral and the transfer offset.
    fn demand(&self, desired: &DesiredHeading, filtered: f64, filtered_rate: f64, integral: f64) -> (f64, f64) {
        let g = &self.gains;
        let feed_forward = g.feed_forward(desired.rate, desired.acceleration);
        (feed_forward, feed_forward - g.proportional * filtered - g.derivative * filtered_rate + integral)
    }
}

/// What one sample hands to the next.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ControllerState {
    /// The measured heading, continuous (unwrapped).
    pub heading: f64,
    /// psi_d (continuous) and r_d for the next sample.
    pub reference: ReferenceState,
    /// The setpoint, unwrapped against psi_d when the input last changed.
    pub setpoint: f64,
    /// The setpoint input as last seen, to detect a change.
    pub setpoint_input: f64,
    /// The heading error e of this sample (the filter's input, linear to the next).
    pub error: f64,
    /// Wave-filter state (unused when waveFilter is false).
    pub filter: [f64; 4],
    /// The integral term for the next sample [rad of turning rudder].
    pub integral: f64,
    /// The commanded turn under way is rudder-limited (`rudder_limited_turn`).
    #[serde(default)]
    pub rudder_limited_turn: bool,
    /// The bumpless transfer offset of the demand after a change of the design (the
    /// parameters, or their schedule on the speed) [rad of turning rudder]; it decays
    /// as e^{-wn t}.
    pub transfer: f64,
    pub alarm: OffHeadingAlarm,
}

/// Sample number `index` with `design`; `previous` is the state the previous sample
/// left (None at the first), `previous_design` the design it used. A change of the
/// design is bumpless: the demand the previous design would give now less the new
/// one's is added to the transfer offset, which then decays as e^{-wn t}.
pub fn sample(
    design: &Design,
    previous_design: Option<&Design>,
    previous: Option<&ControllerState>,
    inputs: &Inputs,
    index: u64,
) -> (ControllerState, Outputs) {
    let p = &design.parameters;
    let g = &design.gains;
    let h = p.sample_period;
    let (heading, reference, setpoint) = match previous {
        None => {
            // Bumpless start at the measured heading (taken in [0, 2 pi)).
            let heading = wrap_to_two_pi(inputs.heading);
            (
                heading,
                ReferenceState::at_rest(heading),
                unwrap_towards(heading, inputs.heading_setpoint),
            )
        }
        Some(state) => {
            let heading = unwrap_towards(state.heading, inputs.heading);
            let setpoint = if inputs.heading_setpoint == state.setpoint_input {
                state.setpoint
            } else {
                unwrap_towards(state.reference.heading, inputs.heading_setpoint)
            };
            (heading, state.reference, setpoint)
        }
    };
    let desired = design.reference.desired(&reference, setpoint, design.speed(inputs));
    let error = heading - desired.heading;
    let (filter, filtered, filtered_rate) = match (&design.filter, previous) {
        (Some(f), None) => {
            let x = f.design().at_rest(error);
            (x, error, 0.0)
        }
        (Some(f), Some(state)) => {
            let x = f.advance(&state.filter, state.error, error);
            let (e_f, e_f_dot) = WaveFilter::output(&x);
            (x, e_f, e_f_dot)
        }
        (None, None) => ([0.0; 4], error, 0.0),
        (None, Some(state)) => ([0.0; 4], error, (error - state.error) / h),
    };

    let limit = p.rudder_limit;
    let integral = match previous {
        None => limit_rudder(p.direction() * inputs.rudder_angle, limit).0,
        Some(state) => state.integral.clamp(-limit, limit),
    };
    let (feed_forward, demand) = design.demand(&desired, filtered, filtered_rate, integral);
    let transfer = match (previous_design, previous) {
        (Some(old), Some(state)) if old.parameters != design.parameters => {
            let desired_before = old.reference.desired(&reference, setpoint, old.speed(inputs));
            let (_, before) = old.demand(&desired_before, filtered, filtered_rate, integral);
            state.transfer * old.transfer_decay + before - demand
        }
        (_, Some(state)) => state.transfer * design.transfer_decay,
        (_, None) => 0.0,
    };
    let unlimited = demand + transfer;
    let (turning_command, limit_reached) = limit_rudder(unlimited, limit);
    // Conditional integration: no growth deeper into the limit, and none during a
    // rudder-limited turn (see the module comment).
    let growth = -g.integral * h * filtered;
    let turn = commanded_turn(&reference, setpoint);
    let limited_turn = rudder_limited_turn(previous.is_some_and(|s| s.rudder_limited_turn), turn, limit_reached);
    let growth = if (limit_reached && growth * unlimited > 0.0) || limited_turn {
        0.0
    } else {
        growth
    };
    let next_integral = (integral + growth).clamp(-limit, limit);

    let mut alarm = previous.map(|s| s.alarm.clone()).unwrap_or_default();
    let deviation = smallest_signed_angle(inputs.heading - desired.heading);
    let alarm_raised = alarm.update_outside_turns(
        index,
        h,
        deviation,
        p.off_heading_limit,
        p.off_heading_delay,
        turn,
    );

    let direction = p.direction();
    let outputs = Outputs {
        rudder_command: direction * turning_command,
        rudder_demand: direction * unlimited,
        heading_reference: wrap_to_two_pi(desired.heading),
        heading_reference_rate: desired.rate,
        filtered_heading: wrap_to_two_pi(desired.heading + filtered),
        filtered_yaw_rate: desired.rate + filtered_rate,
        heading_error: smallest_signed_angle(inputs.heading - inputs.heading_setpoint),
        integral_rudder: direction * integral,
        feed_forward_rudder: direction * feed_forward,
        rudder_limit_reached: limit_reached,
        off_heading_alarm: alarm_raised,
    };
    let state = ControllerState {
        heading,
        reference: design.reference.advance(&reference, setpoint, design.speed(inputs)),
        setpoint,
        setpoint_input: inputs.heading_setpoint,
        error,
        filter,
        integral: next_integral,
        rudder_limited_turn: limited_turn,
        transfer,
        alarm,
    };
    (rebased_near_zero(state), outputs)
}

/// Turns past which the continuous headings are moved back by whole turns.
const REBASE_TURNS: f64 = 4.0;

/// The continuous headings (psi, psi_d, the unwrapped setpoint) moved together by whole
/// turns once the ship has turned round more than [`REBASE_TURNS`] times, so that a ship
/// circling for days keeps full precision. The error, the filter and the integral depend
/// only on their differences.
fn rebased_near_zero(mut state: ControllerState) -> ControllerState {
    let turns = (state.heading / TAU).round();
    if turns.abs() >= REBASE_TURNS {
        let shift = turns * TAU;
        state.heading -= shift;
        state.reference.heading -= shift;
        state.setpoint -= shift;
    }
    state
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The state `samples` samples from the start with `design` and the same inputs.
    fn run(design: &Design, samples: u64, inputs: &Inputs) -> ControllerState {
        let mut state = sample(design, None, None, inputs, 0).0;
        for index in 1..samples {
            state = sample(design, None, Some(&state), inputs, index).0;
        }
        state
    }

    #[test]
    fn a_new_setpoint_is_taken_at_the_sample_that_first_sees_it() {
        let design = Design::new(&Parameters::default());
        let at_rest = Inputs { heading_setpoint: 0.1, heading: 0.1, rudder_angle: 0.0, ..Inputs::default() };
        let state = run(&design, 5, &at_rest);
        // At rest on 0.1 rad, the setpoint to 0.1 - 0.3 rad the short way (across north):
        // at once, r_d' = wn^2 (psi_r - psi_d) and delta_ff = T r_d' / K.
        let p = &design.parameters;
        let new = Inputs { heading_setpoint: 0.1 - 0.3 + TAU, ..at_rest };
        let (next, outputs) = sample(&design, None, Some(&state), &new, 5);
        let acceleration = p.reference_natural_frequency.powi(2) * -0.3;
        let expected = p.ship_time_constant * acceleration / p.ship_gain;
        assert!((outputs.feed_forward_rudder - expected).abs() < 1e-12, "{outputs:?}");
        assert!((next.setpoint - (0.1 - 0.3)).abs() < 1e-12, "{}", next.setpoint);
        // Held: the same setpoint at the next sample, psi_d on its way to it.
        let (after, _) = sample(&design, None, Some(&next), &new, 6);
        assert_eq!(after.setpoint, next.setpoint);
        assert!(after.reference.heading < next.reference.heading);
    }

    /// A state a few samples into a run on 0.2 rad, its headings moved by `turns`.
    fn at_turns(design: &Design, turns: f64) -> ControllerState {
        let mut state = run(design, 20, &Inputs { heading_setpoint: 0.5, heading: 0.2, rudder_angle: 0.0, ..Inputs::default() });
        let shift = turns * TAU;
        state.heading += shift;
        state.reference.heading += shift;
        state.setpoint += shift;
        state
    }

    #[test]
    fn the_continuous_headings_move_back_together_by_whole_turns() {
        let design = Design::new(&Parameters::default());
        let headings = |s: &ControllerState| [s.heading, s.reference.heading, s.setpoint];
        for (turns, back) in [(3.0, 0.0), (-3.0, 0.0), (4.0, 4.0), (-4.0, -4.0), (7.0, 7.0)] {
            let state = at_turns(&design, turns);
            let rebased = rebased_near_zero(state.clone());
            for (moved, before) in headings(&rebased).iter().zip(headings(&state)) {
                assert!((moved - (before - back * TAU)).abs() < 1e-12, "{turns} turns: {moved} from {before}");
            }
            let mut rest = rebased.clone();
            (rest.heading, rest.reference.heading, rest.setpoint) = (state.heading, state.reference.heading, state.setpoint);
            assert_eq!(rest, state, "{turns} turns: only the headings move");
        }
    }

    /// In a rudder-limited turn the integral holds, to the end of the turn; in a turn
    /// the rudder follows, and on course, it integrates the error.
    #[test]
    fn the_integral_holds_in_a_rudder_limited_turn() {
        // On course 0.06 deg off the setpoint for 300 s: the reference has settled on the
        // setpoint and the integral works on the steady error.
        let on_course = Inputs { heading_setpoint: 0.2, heading: 0.199, rudder_angle: 0.0, ..Inputs::default() };
        let design = Design::new(&Parameters { wave_filter: false, ..Parameters::default() });
        let state = run(&design, 3000, &on_course);
        assert!(!commanded_turn(&state.reference, state.setpoint) && !state.rudder_limited_turn);
        let (steady, _) = sample(&design, None, Some(&state), &on_course, 3000);
        assert!(steady.integral > state.integral);
        // 2 deg to starboard: a turn within the rudder limit integrates.
        let small = Inputs { heading_setpoint: 0.2 + 2_f64.to_radians(), ..on_course };
        let (next, outputs) = sample(&design, None, Some(&state), &small, 3000);
        assert!(!outputs.rudder_limit_reached && commanded_turn(&next.reference, next.setpoint));
        assert!(!next.rudder_limited_turn && next.integral > state.integral);
        // 30 deg: the feed-forward asks for more than the limit, and the integral holds
        // for the rest of the turn, also once the demand is back within the limit.
        let large = Inputs { heading_setpoint: 0.2 + 30_f64.to_radians(), ..on_course };
        let (mut next, outputs) = sample(&design, None, Some(&state), &large, 3000);
        assert!(outputs.rudder_limit_reached && next.rudder_limited_turn);
        assert_eq!(next.integral, state.integral);
        let mut within = 0;
        for index in 3001..3400 {
            // The ship 0.06 deg behind the desired heading.
            let inputs = Inputs { heading: next.reference.heading - 0.001, ..large };
            let (after, outputs) = sample(&design, None, Some(&next), &inputs, index);
            within += usize::from(!outputs.rudder_limit_reached);
            assert!(after.rudder_limited_turn && after.integral == state.integral, "{index}");
            next = after;
        }
        assert!(within > 100, "{within}");
        // Back on course, the turn over: it integrates again.
        let mut settled = next.clone();
        settled.reference = ReferenceState { heading: settled.setpoint, rate: 0.0 };
        settled.error = -0.001;
        let (back, _) = sample(&design, None, Some(&settled), &Inputs { heading: settled.setpoint - 0.001, ..large }, 3400);
        assert!(!back.rudder_limited_turn && back.integral != state.integral);
    }

    #[test]
    fn the_filtered_yaw_rate_is_the_reference_rate_plus_the_filtered_error_rate() {
        for wave_filter in [true, false] {
            let design = Design::new(&Parameters { wave_filter, ..Parameters::default() });
            let turning = Inputs { heading_setpoint: 1.0, heading: 0.0, rudder_angle: 0.0, ..Inputs::default() };
            let (mut state, _) = sample(&design, None, None, &turning, 0);
            for index in 1..50 {
                let inputs = Inputs { heading: 0.001 * index as f64, ..turning };
                let (next, outputs) = sample(&design, None, Some(&state), &inputs, index);
                let error_rate = match wave_filter {
                    true => WaveFilter::output(&next.filter).1,
                    false => (next.error - state.error) / design.parameters.sample_period,
                };
                let expected = outputs.heading_reference_rate + error_rate;
                assert!((outputs.filtered_yaw_rate - expected).abs() < 1e-15, "{outputs:?}");
                assert!(outputs.heading_reference_rate > 0.0 && error_rate != 0.0);
                state = next;
            }
        }
    }
}
