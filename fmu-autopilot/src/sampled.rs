//! The sampled controller: one sample of the LADRC autopilot, observer (eqs. 14-15,
//! `observer`), reference model (eq. 45, heading-control), control law (eq. 16) and
//! servo law (eqs. 30-33, `control_law`), rudder limit and off-heading alarm, with the
//! wave filter beyond the paper (`wave_observer`, `wave_frequency`), as a function of
//! the previous sample's state, the parameters and the inputs. The loop design that
//! initialization does once is in `design`.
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

pub mod control_law;
pub mod observer;
pub mod wave_frequency;
pub mod wave_observer;

use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

use crate::alarm::OffHeadingAlarm;
use crate::angles::{smallest_signed_angle, unwrap_towards, wrap_to_two_pi};
use crate::sampled::control_law::{PdLaw, ServoLaw};
use heading_control::rudder::limit_rudder;
use crate::sampled::observer::DiscreteObserver;
use crate::parameters::{Parameters, SteeringMode};
use crate::reference::{DesiredHeading, ReferenceModel, ReferenceState};
use crate::signals::{Inputs, Outputs};
use crate::sampled::wave_frequency::{EstimatorDesign, FrequencyEstimator, INITIAL_FREQUENCY};
use crate::sampled::wave_observer::{WaveObserver, STATES};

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
    /// The wave-frequency estimator's constants, with the wave filter on.
    estimator: Option<EstimatorDesign>,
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
            estimator: p.wave_filter.then(|| EstimatorDesign::new(p.sample_period)),
        }
    }

    /// The notch frequency in use: the given one, else the online estimate.
    fn wave_frequency(&self, estimator: &FrequencyEstimator) -> f64 {
        if self.parameters.wave_frequency > 0.0 {
            self.parameters.wave_frequency
        } else {
            estimator.frequency
        }
    }
}

/// The wave frequency the wave filter starts at, and the wave loop is analysed for
/// (`calculated`): waveFrequency when given, else the online estimator's starting value.
pub fn start_frequency(parameters: &Parameters) -> f64 {
    if parameters.wave_frequency > 0.0 {
        parameters.wave_frequency
    } else {
        INITIAL_FREQUENCY
    }
}

/// What the wave filter carries from one sample to the next.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WaveState {
    /// The wave observer's estimates (psi_LF, r_LF, f, xi1, xi2, q1, q2 of
    /// `wave_observer`).
    pub estimates: [f64; STATES],
    /// The measurement low-pass as computed from the measured heading (q1, q2).
    pub measurement: [f64; 2],
    pub estimator: FrequencyEstimator,
    /// The observer for the wave frequency in use and the design's wo and b0.
    pub observer: WaveObserver,
    /// In a seaway (wave motion seen): the control law uses the wave observer's
    /// estimates; in calm water the paper's LESO's (bumpless either way).
    pub seaway: bool,
}

/// The wave frequency in use moves the observer's notch when it has moved by more than
/// this fraction since the observer was designed.
const REDESIGN_FRACTION: f64 = 0.005;

impl WaveState {
    /// At rest at the measured `heading`, or None if no observer can be designed.
    fn new(design: &Design, heading: f64) -> Option<Self> {
        let start = start_frequency(&design.parameters);
        Some(Self {
            estimates: [heading, 0.0, 0.0, 0.0, 0.0, heading, 0.0],
            measurement: [heading, 0.0],
            estimator: FrequencyEstimator::new(start),
            observer: design.wave_observer(start, false)?,
            seaway: false,
        })
    }
}

impl ControllerState {
    /// `Err` unless the wave filter's memory is one `design` can leave behind: there
    /// exactly when the filter is on, finite, its frequency in range and its observer
    /// the one the design gives for that frequency (for a restored FMU state).
    pub fn check_wave_state(&self, design: &Design) -> Result<(), String> {
        match (&self.wave, design.estimator.is_some()) {
            (None, false) => Ok(()),
            (Some(wave), true) => {
                let frequency = wave.observer.wave_frequency;
                let finite = wave.estimates.iter().chain(&wave.measurement).all(|x| x.is_finite());
                if !(finite && wave.estimator.is_finite()) {
                    Err("the wave filter's state is not finite".into())
                } else if !(frequency > 0.0 && frequency <= 3.0 && wave.estimator.frequency > 0.0 && wave.estimator.frequency <= 3.0) {
                    Err(format!("the wave frequency {frequency} rad/s is outside (0, 3]"))
                } else if ![false, true].iter().any(|&turning| design.wave_observer(frequency, turning).as_ref() == Some(&wave.observer)) {
                    Err("the wave observer is not the one the design gives for its frequency".into())
                } else {
                    Ok(())
                }
            }
            // No wave observer can be designed for these parameters (WaveState::new): the
            // paper's LESO steers alone.
            (None, true) if design.wave_observer(start_frequency(&design.parameters), false).is_none() => Ok(()),
            (None, true) => Err("waveFilter is on, but the controller has no wave state".into()),
            (Some(_), false) => Err("waveFilter is off, but the controller has a wave state".into()),
        }
    }
}

impl Design {
    /// The wave observer's LF bandwidth: the steering mode's, and during a turn at
    /// least the precise mode's, so that the estimate of the disturbance, which changes
    /// as the ship turns, keeps up (the turn's overshoot in a seaway). Changing the
    /// observer's gain moves no estimate: the switch is bumpless by itself.
    fn wave_observer_bandwidth(&self, turning: bool) -> f64 {
        let mode = self.parameters.mode().observer_bandwidth();
        if turning {
            mode.max(SteeringMode::Precise.observer_bandwidth())
        } else {
            mode
        }
    }

    fn wave_observer(&self, wave_frequency: f64, turning: bool) -> Option<WaveObserver> {
        let p = &self.parameters;
        WaveObserver::new(self.wave_observer_bandwidth(turning), p.control_gain, wave_frequency, p.sample_period)
    }

    /// `observer` if it is designed for these parameters, the turn or its absence and
    /// (within `REDESIGN_FRACTION`) this wave frequency, else a new one.
    fn wave_observer_for(&self, observer: &WaveObserver, wave_frequency: f64, turning: bool) -> WaveObserver {
        let p = &self.parameters;
        let same = observer.is_for(self.wave_observer_bandwidth(turning), p.control_gain, p.sample_period)
            && (wave_frequency / observer.wave_frequency - 1.0).abs() <= REDESIGN_FRACTION;
        if same {
            observer.clone()
        } else {
            self.wave_observer(wave_frequency, turning).unwrap_or_else(|| observer.clone())
        }
    }
}

/// A turn, for the wave observer's bandwidth: until the reference model has come to
/// within 0.2 deg of the setpoint and nearly to rest (0.01 deg/s).
fn still_turning(reference: &ReferenceState, setpoint: f64) -> bool {
    reference.rate.abs() > 0.01_f64.to_radians() || (setpoint - reference.heading).abs() > 0.2_f64.to_radians()
}

/// A turn, for the frequency estimator: the reference model is moving (more than
/// 0.05 deg/s) or the setpoint is more than 1 deg away from phi_d.
fn turning(reference: &ReferenceState, setpoint: f64) -> bool {
    reference.rate.abs() > 0.05_f64.to_radians() || (setpoint - reference.heading).abs() > 1.0_f64.to_radians()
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
    /// The wave filter's and estimator's memory (None without the filter).
    pub wave: Option<WaveState>,
    /// Accumulated |d delta| of the measured rudder [rad], and the rudder as measured.
    pub rudder_travel: f64,
    pub measured_rudder: f64,
}

/// Observer update, setpoint and reference, and the unlimited demand of one sample.
struct Estimate {
    /// The paper's LESO (eqs. 14-15), always run.
    z: [f64; 3],
    /// What the control law uses: `z`, or in a seaway the wave observer's LF estimates.
    z_law: [f64; 3],
    reference: ReferenceState,
    setpoint: f64,
    desired: DesiredHeading,
    demand: f64,
    /// The demand with the previous sample's choice of estimates less `demand`: what
    /// keeps the demand continuous when the autopilot switches between them.
    switch_offset: f64,
    wave: Option<WaveState>,
    /// The measured heading less the LF heading estimate (0 without the wave filter).
    wave_heading: f64,
}

/// Wave motion (RMS of the measured less the LF heading) from which the autopilot is in
/// a seaway and steers on the wave observer, and below which it is back in calm water
/// (hysteresis) [rad].
pub const SEAWAY_AMPLITUDE: f64 = 0.01 * std::f64::consts::PI / 180.0;
pub const CALM_AMPLITUDE: f64 = 0.005 * std::f64::consts::PI / 180.0;

/// In a seaway with wave motion of RMS `amplitude` [rad], after a sample in a seaway
/// or not (`was`).
fn in_seaway(amplitude: f64, was: bool) -> bool {
    amplitude >= SEAWAY_AMPLITUDE || (was && amplitude >= CALM_AMPLITUDE)
}

fn estimate(design: &Design, previous: Option<&ControllerState>, inputs: &Inputs) -> Estimate {
    let Some(state) = previous else {
        // Bumpless start at the measured heading (taken in [0, 2 pi): an input of any
        // range, however large, starts the continuous heading near zero).
        let heading = wrap_to_two_pi(inputs.heading);
        let setpoint = unwrap_towards(heading, inputs.heading_setpoint);
        let reference = ReferenceState::at_rest(heading);
        let desired = design.reference.desired(&reference, setpoint);
        let z = [heading, 0.0, 0.0];
        return Estimate {
            z,
            z_law: z,
            reference,
            setpoint,
            desired,
            demand: design.law.demand(&z, &desired),
            switch_offset: 0.0,
            wave: design.estimator.and_then(|_| WaveState::new(design, heading)),
            wave_heading: 0.0,
        };
    };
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
    let desired = design.reference.desired(&state.reference, setpoint);
    let (z_law, wave, switch_offset) = match (design.estimator.as_ref(), state.wave.as_ref()) {
        (Some(estimator_design), Some(previous)) => {
            // The wave-filtering observer (wave_observer.rs) on the filtered heading;
            // the heading measured now enters the filter for the next sample.
            let turn = still_turning(&state.reference, setpoint);
            let observer = design.wave_observer_for(&previous.observer, previous.observer.wave_frequency, turn);
            let predicted = observer.predict(&previous.estimates, state.rudder);
            let estimates = observer.correct(&predicted, previous.measurement[0]);
            let mut estimator = previous.estimator.clone();
            estimator.update(estimator_design, heading - estimates[0], heading - z[0], turning(&state.reference, setpoint));
            let amplitude = estimator.wave_amplitude(estimator_design);
            let seaway = in_seaway(amplitude, previous.seaway);
            let lf = |seaway: bool| if seaway { [estimates[0], estimates[1], estimates[2]] } else { z };
            // Exactly 0 unless the choice of estimates switches.
            let switch_offset =
                design.law.demand(&lf(previous.seaway), &desired) - design.law.demand(&lf(seaway), &desired);
            let wave = WaveState {
                estimates,
                measurement: observer.filter(&previous.measurement, heading),
                observer: design.wave_observer_for(&observer, design.wave_frequency(&estimator), turn),
                estimator,
                seaway,
            };
            (lf(seaway), Some(wave), switch_offset)
        }
        _ => (z, None, 0.0),
    };
    let demand = design.law.demand(&z_law, &desired);
    Estimate {
        z,
        z_law,
        reference: state.reference,
        setpoint,
        desired,
        demand,
        switch_offset,
        wave_heading: if wave.is_some() { heading - z_law[0] } else { 0.0 },
        wave,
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
            let demand_before = before.demand + before.switch_offset + decayed_offset(old, state);
            // ... and the new ones, with z3 consistent with the new b0.
            let mut rebased = state.clone();
            let rebase = (p.control_gain - old.parameters.control_gain) * state.rudder;
            rebased.z[2] -= rebase;
            if let Some(wave) = rebased.wave.as_mut() {
                wave.estimates[2] -= rebase;
            }
            let now = estimate(design, Some(&rebased), inputs);
            let offset = demand_before - now.demand;
            (now, offset)
        }
        _ => {
            let now = estimate(design, previous, inputs);
            let offset = previous.map_or(0.0, |state| decayed_offset(design, state)) + now.switch_offset;
            (now, offset)
        }
    };
    // The law and the observer work in turning rudder u = rudderDirection delta; the
    // limit is symmetric, and the servo law is odd in (delta - delta_d), so it acts on
    // the hull's own rudder angle with the demand turned back into it.
    let unlimited_demand = now.demand + demand_offset;
    let (turning_demand, limit_reached) = limit_rudder(unlimited_demand, p.rudder_limit);
    let demand = p.direction() * turning_demand;
    let command = design.servo.command(inputs.rudder_angle, demand);
    let rudder_travel = previous.map_or(0.0, |state| {
        state.rudder_travel + (inputs.rudder_angle - state.measured_rudder).abs()
    });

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
        estimated_heading: wrap_to_two_pi(now.z_law[0]),
        estimated_yaw_rate: now.z_law[1],
        estimated_disturbance: now.z_law[2],
        heading_error: smallest_signed_angle(inputs.heading - inputs.heading_setpoint),
        rudder_limit_reached: limit_reached,
        off_heading_alarm: alarm_raised,
        estimated_wave_frequency: match (&now.wave, &design.estimator) {
            (Some(wave), Some(_)) => design.wave_frequency(&wave.estimator),
            _ => 0.0,
        },
        estimated_wave_heading: now.wave_heading,
        estimated_low_frequency_heading: wrap_to_two_pi(now.z_law[0]),
        rudder_rate_limited: design.servo.is_rate_limited(inputs.rudder_angle, demand),
        rudder_travel,
    };
    let state = ControllerState {
        z: now.z,
        reference: design.reference.advance(&now.reference, now.setpoint),
        setpoint: now.setpoint,
        setpoint_input: inputs.heading_setpoint,
        rudder: p.direction() * inputs.rudder_angle,
        demand_offset,
        alarm,
        wave: now.wave,
        rudder_travel,
        measured_rudder: inputs.rudder_angle,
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
        if let Some(wave) = state.wave.as_mut() {
            // The filter states q1 (estimated and computed) are headings too.
            wave.estimates[0] -= shift;
            wave.estimates[5] -= shift;
            wave.measurement[0] -= shift;
        }
    }
    state
}

#[cfg(test)]
mod tests {
    use super::*;

    fn design(wave_filter: bool) -> Design {
        Design::new(&Parameters { wave_filter, ..Parameters::default() })
    }

    /// The state after a few samples of a ship swinging about its heading.
    fn state_after_samples(design: &Design) -> ControllerState {
        let mut state: Option<ControllerState> = None;
        for index in 0..20 {
            let heading = 0.3 + 0.01 * (0.7 * index as f64).sin();
            let inputs = Inputs { heading_setpoint: 0.4, heading, rudder_angle: 0.01 };
            state = Some(sample(design, Some(design), state.as_ref(), &inputs, index).0);
        }
        state.unwrap()
    }

    fn edited(state: &ControllerState, edit: impl FnOnce(&mut WaveState)) -> ControllerState {
        let mut edited = state.clone();
        edit(edited.wave.as_mut().unwrap());
        edited
    }

    /// `check_wave_state` (a restored FMU state) takes exactly the wave filter's memory
    /// that the design can leave behind, and names what is wrong otherwise.
    #[test]
    fn a_restored_wave_state_must_be_one_the_design_leaves() {
        let (on, off) = (design(true), design(false));
        let filtered = state_after_samples(&on);
        let plain = state_after_samples(&off);
        assert_eq!(filtered.check_wave_state(&on), Ok(()));
        assert_eq!(plain.check_wave_state(&off), Ok(()));
        assert!(filtered.check_wave_state(&off).unwrap_err().contains("waveFilter is off"));
        assert!(plain.check_wave_state(&on).unwrap_err().contains("no wave state"));

        let not_finite = |state: ControllerState| {
            assert_eq!(state.check_wave_state(&on), Err("the wave filter's state is not finite".to_string()));
        };
        for i in 0..STATES {
            not_finite(edited(&filtered, |w| w.estimates[i] = f64::INFINITY));
        }
        for i in 0..2 {
            not_finite(edited(&filtered, |w| w.measurement[i] = f64::NAN));
        }
        not_finite(edited(&filtered, |w| w.estimator.frequency = f64::NAN));

        // The observer's and the estimator's frequency each in (0, 3], the top included.
        let frequency = filtered.wave.as_ref().unwrap().observer.wave_frequency;
        let outside = |state: ControllerState| {
            let error = state.check_wave_state(&on).unwrap_err();
            assert!(error.contains("is outside (0, 3]"), "{error}");
        };
        for bad in [0.0, -0.1, 3.0 + 1e-9] {
            outside(edited(&filtered, |w| w.observer.wave_frequency = bad));
            outside(edited(&filtered, |w| w.estimator.frequency = bad));
        }
        let at_the_top = edited(&filtered, |w| {
            w.observer = on.wave_observer(3.0, false).unwrap();
            w.estimator.frequency = 3.0;
        });
        assert_eq!(at_the_top.check_wave_state(&on), Ok(()));

        // The observer must be the design's for its frequency, turning or not.
        let turning = edited(&filtered, |w| w.observer = on.wave_observer(frequency, true).unwrap());
        assert_eq!(turning.check_wave_state(&on), Ok(()));
        let other_gain = Design::new(&Parameters { control_gain: 2.0 * on.parameters.control_gain, ..on.parameters.clone() });
        let foreign = edited(&filtered, |w| w.observer = other_gain.wave_observer(frequency, false).unwrap());
        assert_eq!(
            foreign.check_wave_state(&on),
            Err("the wave observer is not the one the design gives for its frequency".to_string())
        );
    }

    /// A turn for the wave observer's bandwidth and for the frequency estimator: a
    /// reference moving faster than, or a setpoint further than, each threshold (either
    /// sign), and not at the threshold itself.
    #[test]
    fn a_turn_is_the_reference_moving_or_the_setpoint_away() {
        let degrees = f64::to_radians;
        for (is_turn, rate, away) in [
            (still_turning as fn(&ReferenceState, f64) -> bool, degrees(0.01), degrees(0.2)),
            (turning, degrees(0.05), degrees(1.0)),
        ] {
            let at = |rate: f64, away: f64| is_turn(&ReferenceState { heading: 0.0, rate }, away);
            assert!(!at(0.0, 0.0));
            for sign in [1.0, -1.0] {
                assert!(!at(sign * rate, 0.0) && at(sign * rate * 1.001, 0.0));
                assert!(!at(0.0, sign * away) && at(0.0, sign * away * 1.001));
            }
        }
    }

    /// The wave observer is kept while it is the design's for the turn or its absence
    /// and the wave frequency has moved by at most `REDESIGN_FRACTION`, and designed
    /// anew otherwise.
    #[test]
    fn the_wave_observer_is_redesigned_when_the_frequency_or_the_turn_moves_it() {
        let on = design(true);
        let old = on.wave_observer(0.5, false).unwrap();
        let kept = |frequency: f64, turning: bool| on.wave_observer_for(&old, frequency, turning) == old;
        for within in [0.5, 0.5 * (1.0 + 0.8 * REDESIGN_FRACTION), 0.5 * (1.0 - 0.8 * REDESIGN_FRACTION)] {
            assert!(kept(within, false), "{within}");
        }
        for outside in [0.5 * (1.0 + 1.2 * REDESIGN_FRACTION), 0.5 * (1.0 - 1.2 * REDESIGN_FRACTION), 0.7] {
            let new = on.wave_observer_for(&old, outside, false);
            assert_eq!(new, on.wave_observer(outside, false).unwrap(), "{outside}");
        }
        // A turn widens the bandwidth (normal mode: to the precise mode's), at the same
        // frequency.
        assert!(on.wave_observer_bandwidth(true) > on.wave_observer_bandwidth(false));
        assert!(!kept(0.5, true));
        assert_eq!(on.wave_observer_for(&old, 0.5, true), on.wave_observer(0.5, true).unwrap());
        let turning = on.wave_observer(0.5, true).unwrap();
        assert_eq!(on.wave_observer_for(&turning, 0.501, true), turning);
    }

    /// In a seaway from 0.01 deg RMS of wave motion, back in calm water below 0.005
    /// deg, and in between as before (docs/wave-filtering.md).
    #[test]
    fn the_seaway_starts_at_a_hundredth_of_a_degree_and_ends_at_half_that() {
        let degrees = f64::to_radians;
        for was in [false, true] {
            assert!(in_seaway(degrees(0.01) * 1.001, was) && in_seaway(degrees(0.05), was));
            assert!(!in_seaway(degrees(0.005) * 0.999, was) && !in_seaway(0.0, was));
            assert_eq!(in_seaway(degrees(0.01) * 0.999, was), was);
            assert_eq!(in_seaway(degrees(0.005) * 1.001, was), was);
        }
    }

    /// A new setpoint input is taken at the sample that sees it, unwrapped the short way
    /// from phi_d; an unchanged one keeps its unwrapped value.
    #[test]
    fn a_new_setpoint_is_taken_at_once_the_short_way() {
        let off = design(false);
        let inputs = |heading_setpoint: f64| Inputs { heading_setpoint, heading: 0.1, rudder_angle: 0.0 };
        let (first, _) = sample(&off, None, None, &inputs(0.1), 0);
        assert_eq!(first.setpoint, 0.1);
        let (turned, _) = sample(&off, Some(&off), Some(&first), &inputs(TAU - 0.2), 1);
        assert!((turned.setpoint + 0.2).abs() < 1e-12, "{}", turned.setpoint);
        assert_eq!(turned.setpoint_input, TAU - 0.2);
        // Kept while the input stays, wherever phi_d goes meanwhile.
        let mut moved = turned.clone();
        moved.reference.heading = 3.5;
        let (kept, _) = sample(&off, Some(&off), Some(&moved), &inputs(TAU - 0.2), 2);
        assert_eq!(kept.setpoint, turned.setpoint);
    }

    /// Where the autopilot switches between the paper's LESO and the wave observer
    /// (into a seaway as wave motion appears, and back as it dies away), the demand is
    /// the one the previous sample's choice of estimates gives, so the switch is
    /// bumpless; elsewhere no offset is added.
    #[test]
    fn the_switch_into_and_out_of_a_seaway_keeps_the_demand() {
        let on = design(true);
        let faster = with(&on, |p| p.control_bandwidth *= 1.5);
        let mut state: Option<ControllerState> = None;
        let mut switches = Vec::new();
        for index in 0..15_000u64 {
            let t = index as f64 * on.parameters.sample_period;
            let waves = if t < 300.0 { 0.05_f64.to_radians() * (0.6 * t).sin() } else { 0.0 };
            let inputs = Inputs { heading_setpoint: 0.3, heading: 0.3 + waves, rudder_angle: 0.0 };
            if let Some(previous) = state.as_ref() {
                let was = previous.wave.as_ref().unwrap().seaway;
                let now = estimate(&on, Some(previous), &inputs);
                let wave = now.wave.as_ref().unwrap();
                let choice = |seaway: bool| if seaway { [wave.estimates[0], wave.estimates[1], wave.estimates[2]] } else { now.z };
                if wave.seaway == was {
                    assert_eq!(now.switch_offset, 0.0, "sample {index}");
                } else {
                    let before = on.law.demand(&choice(was), &now.desired);
                    assert_ne!(now.switch_offset, 0.0, "sample {index}: no jump to take up");
                    assert!((now.demand + now.switch_offset - before).abs() < 1e-15, "sample {index}");
                    switches.push(wave.seaway);
                    // A parameter change at the switch is bumpless too.
                    let (_, kept) = sample(&on, Some(&on), Some(previous), &inputs, index);
                    let (_, retuned) = sample(&faster, Some(&on), Some(previous), &inputs, index);
                    assert!((retuned.rudder_demand - kept.rudder_demand).abs() < 1e-15, "sample {index}");
                    let carried = previous.demand_offset * on.offset_decay;
                    assert!((kept.rudder_demand - (before + carried)).abs() < 1e-15, "sample {index}");
                }
            }
            state = Some(sample(&on, Some(&on), state.as_ref(), &inputs, index).0);
        }
        assert_eq!(switches, [true, false]);
    }

    /// Samples of a ship 0.2 rad off its setpoint with `design`, and the inputs.
    fn off_the_setpoint(design: &Design, samples: u64) -> (ControllerState, Inputs) {
        let inputs = Inputs { heading_setpoint: 0.3, heading: 0.1, rudder_angle: 0.02 };
        let mut state = sample(design, None, None, &inputs, 0).0;
        for index in 1..samples {
            state = sample(design, Some(design), Some(&state), &inputs, index).0;
        }
        (state, inputs)
    }

    fn with(design: &Design, change: impl FnOnce(&mut Parameters)) -> Design {
        let mut parameters = design.parameters.clone();
        change(&mut parameters);
        Design::new(&parameters)
    }

    /// After a parameter change, the transfer offset decays by exactly e^{-wc h} a
    /// sample while the parameters stay; a second change while it decays is bumpless
    /// too: the demand is the one the parameters before it would give, offset included.
    #[test]
    fn the_transfer_offset_decays_and_a_second_change_is_bumpless_too() {
        let first = design(false);
        let (state, inputs) = off_the_setpoint(&first, 50);
        let second = with(&first, |p| p.control_bandwidth *= 2.0);
        let (mut changed, outputs) = sample(&second, Some(&first), Some(&state), &inputs, 50);
        let (_, unchanged) = sample(&first, Some(&first), Some(&state), &inputs, 50);
        assert!((outputs.rudder_demand - unchanged.rudder_demand).abs() < 1e-12);
        assert!(changed.demand_offset.abs() > 1e-3 && outputs.rudder_demand.abs() < 0.5 * first.parameters.rudder_limit);

        let third = with(&second, |p| p.observer_bandwidth *= 0.5);
        let (_, keeps) = sample(&second, Some(&second), Some(&changed), &inputs, 51);
        let (_, again) = sample(&third, Some(&second), Some(&changed), &inputs, 51);
        assert!((again.rudder_demand - keeps.rudder_demand).abs() < 1e-12, "{} vs {}", again.rudder_demand, keeps.rudder_demand);

        for index in 51..61 {
            let (next, _) = sample(&second, Some(&second), Some(&changed), &inputs, index);
            assert_eq!(next.demand_offset, changed.demand_offset * second.offset_decay, "sample {index}");
            changed = next;
        }
    }

    /// estimatedWaveHeading is the measured heading less the LF heading estimate with
    /// the wave filter, 0 without.
    #[test]
    fn the_wave_heading_is_the_measurement_less_the_low_frequency_heading() {
        let on = design(true);
        let state = state_after_samples(&on);
        let inputs = Inputs { heading_setpoint: 0.4, heading: 0.31, rudder_angle: 0.01 };
        let (_, outputs) = sample(&on, Some(&on), Some(&state), &inputs, 20);
        assert!(outputs.estimated_wave_heading.abs() > 1e-4);
        assert!((outputs.estimated_wave_heading - (0.31 - outputs.estimated_low_frequency_heading)).abs() < 1e-15);
        let off = design(false);
        let (_, plain) = sample(&off, Some(&off), Some(&state_after_samples(&off)), &inputs, 20);
        assert_eq!(plain.estimated_wave_heading, 0.0);
    }

    /// In a steady state (rudder at the demand, the observer converged), a change of b0
    /// re-bases the disturbance estimate so that the demand stays as it was by itself:
    /// no transfer offset is needed.
    #[test]
    fn a_change_of_b0_in_a_steady_state_needs_no_transfer_offset() {
        let off = design(false);
        let rudder = 0.05;
        let inputs = Inputs { heading_setpoint: 0.3, heading: 0.3, rudder_angle: rudder };
        let mut state = sample(&off, None, None, &inputs, 0).0;
        for index in 1..3000 {
            state = sample(&off, Some(&off), Some(&state), &inputs, index).0;
        }
        let (_, steady) = sample(&off, Some(&off), Some(&state), &inputs, 3000);
        assert!((steady.rudder_demand - rudder).abs() < 1e-9, "{}", steady.rudder_demand);
        let doubled = with(&off, |p| p.control_gain *= 2.0);
        let (changed, outputs) = sample(&doubled, Some(&off), Some(&state), &inputs, 3000);
        assert!((outputs.rudder_demand - rudder).abs() < 1e-9);
        assert!(changed.demand_offset.abs() < 1e-9, "{}", changed.demand_offset);
        assert!((changed.z[2] + doubled.parameters.control_gain * rudder).abs() < 1e-12, "{:?}", changed.z);
    }

    /// The same in a seaway, where the wave observer's disturbance estimate steers: it
    /// is re-based as the LESO's is.
    #[test]
    fn a_change_of_b0_in_a_seaway_rebases_the_wave_observer_too() {
        let on = design(true);
        let rudder = 0.05;
        let inputs = |index: u64| {
            let t = index as f64 * on.parameters.sample_period;
            Inputs { heading_setpoint: 0.3, heading: 0.3 + 0.5_f64.to_radians() * (0.6 * t).sin(), rudder_angle: rudder }
        };
        let mut state = sample(&on, None, None, &inputs(0), 0).0;
        for index in 1..6000 {
            state = sample(&on, Some(&on), Some(&state), &inputs(index), index).0;
        }
        assert!(state.wave.as_ref().unwrap().seaway);
        let doubled = with(&on, |p| p.control_gain *= 2.0);
        let (changed, outputs) = sample(&doubled, Some(&on), Some(&state), &inputs(6000), 6000);
        assert!((outputs.rudder_demand - rudder).abs() < 0.02 * rudder, "{}", outputs.rudder_demand);
        assert!(changed.demand_offset.abs() < 0.02 * rudder, "{}", changed.demand_offset);
    }
}
