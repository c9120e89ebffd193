//! The sampled-data LADRC autopilot: heading-control's [`AutopilotShell`] (parameters,
//! inputs, held outputs, the sample clock and the run, the same for PidAutopilot) around
//! the LADRC law ([`Ladrc`]).
//!
//! The sample clock is heading-control's `SampleClock`: samples fall at t_k = startTime
//! + k samplePeriod (an integer counter, so no time drift accumulates), and `step(time,
//! h)` executes every sample not yet taken with t_k < time + h (less a tolerance of 1e-4
//! samplePeriod, so a communication point that drifted to just below or above k
//! samplePeriod neither takes sample k early nor two samples in one step): with h =
//! samplePeriod that is exactly one sample, at the start of the step, with the inputs as
//! set. Outputs are held between samples. Trajectories are therefore the same for any
//! communication step sizes that see the same inputs at the sample instants.
//!
//! `initialize` takes no sample: it works out the `CalculatedParameters` (autoTune's
//! gains, the loop analysis of section 4) and computes the outputs the first sample
//! would give with the inputs and parameters as they are then (a preview); the first
//! sample proper is taken by the first `step`, with the inputs as set at that time.
//!
//! Parameters may change at any time (in FMI only the tunable ones after
//! initialization); a change takes effect at the next sample, bumplessly (see
//! `sampled`). The parameters of variability "fixed" (the sample period,
//! rudderDirection, waveFilter, waveFrequency and the loop design's) are fixed once
//! initialized; with autoTune on, so are the gains it chose.

use serde::{Deserialize, Serialize};

use crate::calculated::CalculatedParameters;
use crate::parameters::{Parameters, TUNABLE, TUNED_PARAMETERS};
use crate::sampled::{engage, sample, track, ControllerState, Design};
use crate::signals::{Inputs, Outputs};

mod restored;

pub use heading_control::clock::MAX_SAMPLES_PER_STEP;
use heading_control::run::SampledRun;
use heading_control::shell::{AutopilotShell, ControlLaw};
use heading_control::system::steering_gear::Gear;
use heading_control::system::{HeadingControlSystem, LawRun, SystemParameters};

/// The LADRC heading autopilot of Li, Cao, Li 2018 as a sampled-data controller: the
/// [`Ladrc`] law in heading-control's [`AutopilotShell`], whose methods it has (`Deref`).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(transparent)]
pub struct Autopilot(pub AutopilotShell<Ladrc>);

impl std::ops::Deref for Autopilot {
    type Target = AutopilotShell<Ladrc>;
    fn deref(&self) -> &Self::Target {
        &self.0
    }
}

impl std::ops::DerefMut for Autopilot {
    fn deref_mut(&mut self) -> &mut Self::Target {
        &mut self.0
    }
}

impl Autopilot {
    /// An autopilot with the default parameters (`Parameters::default()`), inputs at
    /// their start values.
    pub fn new() -> Self {
        Self::default()
    }

    /// An autopilot with `parameters`, or the first rule they break.
    pub fn with_parameters(parameters: Parameters) -> Result<Self, String> {
        AutopilotShell::with_parameters(parameters).map(Self)
    }

    /// The parameters of the design the last sample used (scheduled on the speed).
    pub fn design_parameters(&self) -> Option<&Parameters> {
        self.design().map(|design| &design.parameters)
    }
}

/// `Err` if the parameter `name` is one that autoTune chose and holds.
fn check_tunable(autopilot: &AutopilotShell<Ladrc>, name: &str) -> Result<(), String> {
    let held = autopilot.calculated.as_ref().is_some_and(|c| c.auto_tuned);
    if held && TUNED_PARAMETERS.contains(&name) {
        Err(format!(
            "{name}: is chosen by autoTune and held after initialization (its value in use: the tuned* calculated parameters)"
        ))
    } else {
        Ok(())
    }
}

/// During the run, autoTune's design rule turnRudderLimit <= rudderLimit (checked
/// across parameters at initialization) also holds for a retuned rudderLimit.
fn check_rudder_limit_against_the_tuning(autopilot: &AutopilotShell<Ladrc>) -> Result<(), String> {
    let p = autopilot.parameters();
    let limit = p.rudder_limit;
    if autopilot.is_initialized() && p.auto_tune && limit < p.turn_rudder_limit {
        return Err(format!(
            "rudderLimit: must not go below turnRudderLimit {:.2} deg while autoTune is on (got {:.2} deg)",
            p.turn_rudder_limit.to_degrees(),
            limit.to_degrees()
        ));
    }
    Ok(())
}

/// The LADRC law (`sampled`): the extended state observer, the PD law with bandwidth
/// parameterization, the reference model, the rudder servo, the wave filter; its
/// calculated parameters are autoTune's gains and the loop analysis.
#[derive(Debug, Clone, PartialEq)]
pub struct Ladrc;

impl ControlLaw for Ladrc {
    type Parameters = Parameters;
    type Calculated = CalculatedParameters;
    type Design = Design;
    type State = ControllerState;
    type Outputs = Outputs;

    const TUNABLE: &'static [&'static str] = &TUNABLE;

    fn validate(parameters: &Parameters) -> Result<(), String> {
        parameters.validate()
    }

    fn changed(old: &Parameters, new: &Parameters) -> Vec<&'static str> {
        old.changed(new)
    }

    fn sample_period(parameters: &Parameters) -> f64 {
        parameters.sample_period
    }

    fn nominal_speed(parameters: &Parameters) -> f64 {
        parameters.nominal_speed
    }

    fn calculate(parameters: &Parameters) -> Result<CalculatedParameters, String> {
        CalculatedParameters::new(parameters)
    }

    /// With autoTune's gains when it is on.
    fn in_use(parameters: &Parameters, calculated: Option<&CalculatedParameters>) -> Parameters {
        match calculated {
            Some(c) => c.apply(parameters),
            None => parameters.clone(),
        }
    }

    fn at_speed(parameters: &Parameters, ratio: f64) -> Parameters {
        parameters.at_speed(ratio)
    }

    fn design(parameters: &Parameters, ratio: f64) -> Design {
        Design::scheduled(parameters, ratio)
    }

    fn is_design_of(design: &Design, parameters: &Parameters, ratio: f64) -> bool {
        design.parameters == *parameters && design.speed_ratio() == ratio
    }

    /// One sample of the LADRC law inside the heading control system. A restart (after
    /// manual steering or a time without heading) starts the law afresh, bumplessly from
    /// the measured rudder; the rudder travel carries on.
    fn sample_in_system(
        system: &mut HeadingControlSystem,
        design: &Design,
        previous_design: Option<&Design>,
        previous: Option<&ControllerState>,
        inputs: &Inputs,
        index: u64,
    ) -> (ControllerState, Outputs) {
        let p = &design.parameters;
        let system_parameters = SystemParameters {
            heading_monitor_limit: p.heading_monitor_limit,
            steering_gear: Gear { rate: p.steering_gear_rate, time_constant: p.steering_time_constant },
            rudder_limit: p.rudder_limit,
        };
        let law = |law_previous: Option<&ControllerState>, inputs: &Inputs, run: LawRun| {
            let (mut state, mut outputs) = match (run, law_previous) {
                (LawRun::Engage, Some(tracked)) => engage(design, previous_design, tracked, inputs, index),
                _ => sample(design, previous_design, law_previous, inputs, index),
            };
            if let (None, Some(before)) = (law_previous, previous) {
                state.rudder_travel = before.rudder_travel + (inputs.rudder_angle - before.measured_rudder).abs();
                outputs.rudder_travel = state.rudder_travel;
            }
            if run == LawRun::Track {
                state = track(design, state, inputs);
            }
            (state, outputs)
        };
        system.sample(
            index,
            inputs,
            &system_parameters,
            p.sample_period,
            previous,
            law,
            |outputs| &mut outputs.rudder_command,
        )
    }

    fn outputs_finite(outputs: &Outputs) -> bool {
        outputs.all_finite()
    }

    fn check_change(autopilot: &AutopilotShell<Self>, name: &str) -> Result<(), String> {
        check_tunable(autopilot, name)
    }

    fn check_across(autopilot: &AutopilotShell<Self>) -> Result<(), String> {
        check_rudder_limit_against_the_tuning(autopilot)
    }

    fn check_restored_law(
        autopilot: &AutopilotShell<Self>,
        calculated: &CalculatedParameters,
        run: &SampledRun<Design, ControllerState>,
    ) -> Result<(), String> {
        restored::check_law(autopilot, calculated, run)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn initialized() -> Autopilot {
        let mut autopilot = Autopilot::new();
        autopilot.inputs.heading_setpoint = 0.3;
        autopilot.initialize(0.0).unwrap();
        autopilot
    }

    /// Engaged after manual steering, the law takes over at the rudder as measured at
    /// that very sample, even when the rudder has moved since the last tracked sample.
    #[test]
    fn engaging_puts_the_demand_where_the_rudder_is_now() {
        let mut autopilot = initialized();
        let h = autopilot.parameters().sample_period;
        autopilot.inputs.autopilot_engaged = false;
        autopilot.inputs.rudder_angle = 0.05;
        autopilot.inputs.manual_rudder_command = 0.05;
        autopilot.step(0.0, 30.0).unwrap();
        let samples = autopilot.samples_taken();
        autopilot.inputs.autopilot_engaged = true;
        autopilot.inputs.rudder_angle = 0.08;
        autopilot.step(30.0, h).unwrap();
        assert_eq!(autopilot.samples_taken(), samples + 1);
        let demand = autopilot.outputs().rudder_demand;
        assert!((demand - 0.08).abs() < 1e-9, "demand {demand}");
    }

    /// The rudder travel goes on through a time without a heading, in which the law
    /// restarts at every sample: it is the sum of the measured rudder's movements.
    #[test]
    fn the_rudder_travel_carries_on_through_restarts() {
        let mut autopilot = initialized();
        let h = autopilot.parameters().sample_period;
        let rudder = |k: u64| 0.02 * (k as f64 * 0.7).sin() + 0.01;
        let mut expected = 0.0;
        for k in 0..200u64 {
            autopilot.inputs.heading_valid = !(50..150).contains(&k);
            autopilot.inputs.rudder_angle = rudder(k);
            if k > 0 {
                expected += (rudder(k) - rudder(k - 1)).abs();
            }
            autopilot.step(k as f64 * h, h).unwrap();
            assert_eq!(autopilot.samples_taken(), k + 1);
            let travel = autopilot.outputs().rudder_travel;
            assert!((travel - expected).abs() < 1e-12, "sample {k}: travel {travel}, expected {expected}");
        }
    }
}
