//! The sampled controller: one sample of the LADRC autopilot, observer (eqs. 14-15,
//! `observer`), reference model (eq. 45, heading-control), control law (eq. 16) and
//! servo law (eqs. 30-33, `control_law`), rudder limit and off-heading alarm, with the
//! wave filter beyond the paper (`wave_observer`, `wave_frequency`), as a function of
//! the previous sample's state, the parameters and the inputs. The loop design that
//! initialization does once is in `design`.
//!
//! Bumpless start: at the first sample phi_d and z1 start at the measured heading, with
//! phi_d' = z2 = 0 and z3 = -b0 u for the measured turning rudder u, so the controller
//! starts from the ship's present heading and rudder (the first demand is u) and the
//! turn is the reference model's smooth one. The heading control system starts the law
//! this way again when it is engaged after manual steering.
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
mod engagement;
pub mod observer;
pub mod wave_frequency;
pub mod wave_observer;

pub use engagement::{engage, track};

use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

use crate::alarm::OffHeadingAlarm;
use crate::angles::{smallest_signed_angle, unwrap_towards, wrap_to_two_pi};
use crate::sampled::control_law::{PdLaw, ServoLaw};
use heading_control::rudder::limit_rudder;
use crate::sampled::observer::DiscreteObserver;
use crate::parameters::{Parameters, SteeringMode};
use crate::reference::{DesiredHeading, ReferenceState};
use heading_control::speed::speed_in_use;
use heading_control::turn::{commanded_turn, rudder_limited_turn, SetpointShaper, TurnDesign, TurnMode};
use crate::signals::{Inputs, Outputs};
use crate::sampled::wave_frequency::{EstimatorDesign, FrequencyEstimator, INITIAL_FREQUENCY};
use crate::sampled::wave_observer::{WaveObserver, STATES};

/// The parameters of one sample and everything derived from them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Design {
    pub parameters: Parameters,
    observer: DiscreteObserver,
    /// The reference model (eq. 45) or the turn at a set rate or radius.
    reference: SetpointShaper,
    law: PdLaw,
    servo: ServoLaw,
    /// Per-sample decay e^{-wc h} of the bumpless transfer offset.
    offset_decay: f64,
    /// The wave-frequency estimator's constants, with the wave filter on.
    estimator: Option<EstimatorDesign>,
    /// rho = U / nominalSpeed the design is scheduled at (`Parameters::at_speed`): the
    /// steering modes' LF observer bandwidths are scaled by it too.
    speed_ratio: f64,
}

impl Design {
    /// The design of `parameters` at the nominal speed.
    pub fn new(parameters: &Parameters) -> Self {
        Self::scheduled(parameters, 1.0)
    }

    /// The design at rho = `speed_ratio`, of the parameters scheduled at it
    /// (`Parameters::at_speed(speed_ratio)`).
    pub fn scheduled(parameters: &Parameters, speed_ratio: f64) -> Self {
        let p = parameters;
        Self {
            parameters: p.clone(),
            observer: DiscreteObserver::new(p.observer_bandwidth, p.control_gain, p.sample_period),
            reference: SetpointShaper::new(
                p.reference_damping,
                p.reference_natural_frequency,
                p.sample_period,
                Some(turn_design(p)),
            ),
            law: PdLaw::new(p.control_bandwidth, p.control_gain),
            servo: ServoLaw {
                rate_limit: p.servo_rate_limit,
                gain: p.servo_gain,
                steering_time_constant: p.steering_time_constant,
            },
            offset_decay: (-p.control_bandwidth * p.sample_period).exp(),
            estimator: p.wave_filter.then(|| EstimatorDesign::new(p.sample_period)),
            speed_ratio,
        }
    }

    pub fn speed_ratio(&self) -> f64 {
        self.speed_ratio
    }

    /// The ship's speed the radius mode turns at.
    fn speed(&self, inputs: &Inputs) -> f64 {
        speed_in_use(inputs.ship_speed, self.parameters.nominal_speed)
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

/// The turn of the turn modes, on the design ship (shipGain, shipTimeConstant).
fn turn_design(p: &Parameters) -> TurnDesign {
    TurnDesign {
        mode: TurnMode::from_item(p.turn_mode),
        turn_rate: p.turn_rate,
        turn_radius: p.turn_radius,
        ship_gain: p.ship_gain.abs(),
        ship_time_constant: p.ship_time_constant,
        rudder_limit: p.rudder_limit,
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
            observer: design.wave_observer(start, Turn::None)?,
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
                } else if !Turn::ALL.iter().any(|&turn| design.wave_observer(frequency, turn).as_ref() == Some(&wave.observer)) {
                    Err("the wave observer is not the one the design gives for its frequency".into())
                } else {
                    Ok(())
                }
            }
            // No wave observer can be designed for these parameters (WaveState::new): the
            // paper's LESO steers alone.
            (None, true) if design.wave_observer(start_frequency(&design.parameters), Turn::None).is_none() => Ok(()),
            (None, true) => Err("waveFilter is on, but the controller has no wave state".into()),
            (Some(_), false) => Err("waveFilter is off, but the controller has a wave state".into()),
        }
    }
}

impl Design {
    /// The wave observer's LF bandwidth: the steering mode's; during a turn at least
    /// the precise mode's, so that the estimate of the disturbance, which changes as the
    /// ship turns, keeps up; in a rudder-limited turn [`RUDDER_LIMITED_TURN_BANDWIDTH`].
    /// Changing the observer's gain moves no estimate: the switch is bumpless by itself.
    fn wave_observer_bandwidth(&self, turn: Turn) -> f64 {
        let mode = self.parameters.mode().observer_bandwidth();
        let bandwidth = match turn {
            Turn::None => mode,
            Turn::Turning => mode.max(SteeringMode::Precise.observer_bandwidth()),
            Turn::RudderLimited => mode.max(RUDDER_LIMITED_TURN_BANDWIDTH),
        };
        bandwidth * self.speed_ratio
    }

    fn wave_observer(&self, wave_frequency: f64, turn: Turn) -> Option<WaveObserver> {
        let p = &self.parameters;
        WaveObserver::new(self.wave_observer_bandwidth(turn), p.control_gain, wave_frequency, p.sample_period)
    }

    /// `observer` if it is designed for these parameters, the turn or its absence and
    /// (within `REDESIGN_FRACTION`) this wave frequency, else a new one.
    fn wave_observer_for(&self, observer: &WaveObserver, wave_frequency: f64, turn: Turn) -> WaveObserver {
        let p = &self.parameters;
        let same = observer.is_for(self.wave_observer_bandwidth(turn), p.control_gain, p.sample_period)
            && (wave_frequency / observer.wave_frequency - 1.0).abs() <= REDESIGN_FRACTION;
        if same {
            observer.clone()
        } else {
            self.wave_observer(wave_frequency, turn).unwrap_or_else(|| observer.clone())
        }
    }
}

/// The wave observer's LF bandwidth in a rudder-limited turn
/// (`heading_control::turn::rudder_limited_turn`) [rad/s]. The ship then accelerates as
/// hard as the rudder lets it, a = K delta_max / T (3e-4 rad/s^2 for the full-load bulk
/// carrier), and an estimate that is to lag the heading by no more than e = 0.2 deg needs
/// a bandwidth of about sqrt(a / e) = 0.3 rad/s. Measured on NomotoShip at Hs 7 m (10
/// seeds, loading conditions 2, 4, 9, 20 deg and 1 rad turns of the heading mode): the
/// worst overshoot is 1.76 deg with the precise mode's 0.15, 0.97 with 0.2, 0.84 with
/// 0.25 and 0.41 with 0.3. A turn the rudder follows (the turn modes, which ramp their
/// rate in over 2 T) keeps the precise mode's: more lets the waves into the rudder.
pub const RUDDER_LIMITED_TURN_BANDWIDTH: f64 = 0.3;

/// How far a turn is under way, for the wave observer's bandwidth.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Turn {
    None,
    /// A commanded turn (`still_turning`).
    Turning,
    /// A rudder-limited one (`ControllerState::rudder_limited_turn`).
    RudderLimited,
}

impl Turn {
    pub const ALL: [Turn; 3] = [Turn::None, Turn::Turning, Turn::RudderLimited];
}

/// A turn, for the wave observer's bandwidth: a commanded turn, until the desired
/// heading has come to within 0.2 deg of the setpoint and nearly to rest (0.01 deg/s).
fn still_turning(reference: &ReferenceState, setpoint: f64) -> bool {
    commanded_turn(reference, setpoint)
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
    /// The commanded turn under way is rudder-limited
    /// (`heading_control::turn::rudder_limited_turn`).
    #[serde(default)]
    pub rudder_limited_turn: bool,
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
        // The rate of turn when one is given (the heading control system gives it when
        // it engages the law on a turning ship): the observer and the reference start
        // with it, and a transfer offset keeps the first demand where it would be at
        // rest (it then decays as after a parameter change).
        let rate = inputs.start_rate();
        let reference = ReferenceState { heading, rate };
        let desired = design.reference.desired(&reference, setpoint, design.speed(inputs));
        // The disturbance that the rudder as measured balances, so that the first
        // demand is that rudder: an autopilot engaged while the ship is held by hand
        // against a steady yaw moment keeps the rudder it finds.
        let balanced = -design.parameters.control_gain * design.parameters.direction() * inputs.rudder_angle;
        let z = [heading, rate, balanced];
        let wave = design.estimator.and_then(|_| WaveState::new(design, heading)).map(|mut wave| {
            wave.estimates[1] = rate;
            wave.estimates[2] = balanced;
            wave
        });
        let demand = design.law.demand(&z, &desired);
        let at_rest = ReferenceState::at_rest(heading);
        let demand_at_rest = design.law.demand(&[heading, 0.0, balanced], &design.reference.desired(&at_rest, setpoint, design.speed(inputs)));
        return Estimate {
            z,
            z_law: z,
            reference,
            setpoint,
            desired,
            demand,
            switch_offset: demand_at_rest - demand,
            wave,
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
    let desired = design.reference.desired(&state.reference, setpoint, design.speed(inputs));
    let (z_law, wave, switch_offset) = match (design.estimator.as_ref(), state.wave.as_ref()) {
        (Some(estimator_design), Some(previous)) => {
            // The wave-filtering observer (wave_observer.rs) on the filtered heading;
            // the heading measured now enters the filter for the next sample.
            let turn = match (still_turning(&state.reference, setpoint), state.rudder_limited_turn) {
                (false, _) => Turn::None,
                (true, false) => Turn::Turning,
                (true, true) => Turn::RudderLimited,
            };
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

    let turn = commanded_turn(&now.reference, now.setpoint);
    let limited_turn = rudder_limited_turn(previous.is_some_and(|s| s.rudder_limited_turn), turn, limit_reached);
    let mut alarm = previous.map(|s| s.alarm.clone()).unwrap_or_default();
    let deviation = smallest_signed_angle(inputs.heading - now.desired.heading);
    let alarm_raised = alarm.update_outside_turns(
        index,
        p.sample_period,
        deviation,
        p.off_heading_limit,
        p.off_heading_delay,
        turn,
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
        rudder_limited_turn: limited_turn,
        z: now.z,
        reference: design.reference.advance(&now.reference, now.setpoint, design.speed(inputs)),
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
mod tests;
