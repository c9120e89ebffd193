//! The FMI face of the autopilot: value references of `LadrcAutopilot.xml` mapped to
//! the fields of `Autopilot`. The export layer does the FMI state machine and checks
//! types, causality, variability, finiteness and min/max before calling these.

use fmi2_export::model::{Model, Restored};

use crate::autopilot::Autopilot;
use crate::configuration::Configuration;
use crate::parameters::{check_real, check_rudder_direction, Parameters, SteeringMode};
use crate::design::sampling_bound::{stable_when_sampled, stable_when_sampled_with, warning, warning_with, WAVE_FILTER_DELAY_SAMPLES};
use crate::tuning_parameters::TuningParameters;
use crate::vr;

/// The parameter field behind a value reference (its rule is the XML's: `check_real`).
fn parameter_field(p: &mut Parameters, value_reference: u32) -> Option<&mut f64> {
    Some(match value_reference {
        vr::OBSERVER_BANDWIDTH => &mut p.observer_bandwidth,
        vr::CONTROL_BANDWIDTH => &mut p.control_bandwidth,
        vr::CONTROL_GAIN => &mut p.control_gain,
        vr::SERVO_RATE_LIMIT => &mut p.servo_rate_limit,
        vr::SERVO_GAIN => &mut p.servo_gain,
        vr::STEERING_TIME_CONSTANT => &mut p.steering_time_constant,
        vr::REFERENCE_DAMPING => &mut p.reference_damping,
        vr::REFERENCE_NATURAL_FREQUENCY => &mut p.reference_natural_frequency,
        vr::RUDDER_LIMIT => &mut p.rudder_limit,
        vr::SAMPLE_PERIOD => &mut p.sample_period,
        vr::OFF_HEADING_LIMIT => &mut p.off_heading_limit,
        vr::OFF_HEADING_DELAY => &mut p.off_heading_delay,
        vr::WAVE_FREQUENCY => &mut p.wave_frequency,
        _ => return None,
    })
}

/// The tuning parameter field behind a value reference.
fn tuning_field(t: &mut TuningParameters, value_reference: u32) -> Option<&mut f64> {
    Some(match value_reference {
        vr::SHIP_GAIN => &mut t.ship_gain,
        vr::SHIP_TIME_CONSTANT => &mut t.ship_time_constant,
        vr::CONVERGENCE_TIME => &mut t.convergence_time,
        vr::WANTED_RUDDER_RATE => &mut t.wanted_rudder_rate,
        vr::TURN_RUDDER_LIMIT => &mut t.turn_rudder_limit,
        vr::DESIGN_HEADING_CHANGE => &mut t.design_heading_change,
        vr::WAVE_BAND_EDGE => &mut t.wave_band_edge,
        vr::MINIMUM_GAIN_MARGIN => &mut t.minimum_gain_margin,
        vr::MINIMUM_PHASE_MARGIN => &mut t.minimum_phase_margin,
        _ => return None,
    })
}

/// The model-description name of a gain that autoTune sets.
fn tuned_name(value_reference: u32) -> Option<&'static str> {
    Some(match value_reference {
        vr::OBSERVER_BANDWIDTH => "observerBandwidth",
        vr::CONTROL_BANDWIDTH => "controlBandwidth",
        vr::CONTROL_GAIN => "controlGain",
        vr::SERVO_RATE_LIMIT => "servoRateLimit",
        vr::SERVO_GAIN => "servoGain",
        _ => return None,
    })
}

/// A calculated Real parameter (all 0 before initialization; a margin that does not
/// exist is 0, see the model description). closedLoopBandwidth..largestClosedLoopPoleRealPart
/// are the paper's eq. 44 loop (`Configuration::analysis`), implemented* the loop as
/// implemented (`Configuration::implemented`), waveFilter* the loop as implemented
/// with the wave filter (`Configuration::wave_loop`; all 0 with the filter off).
fn calculated_real(c: Option<&Configuration>, value_reference: u32) -> Option<f64> {
    let Some(c) = c else {
        let calculated = (vr::CLOSED_LOOP_BANDWIDTH..=vr::IMPLEMENTED_LARGEST_CLOSED_LOOP_POLE_REAL_PART)
            .contains(&value_reference)
            || (vr::WAVE_FILTER_PHASE_MARGIN..=vr::WAVE_FILTER_ANALYSIS_FREQUENCY).contains(&value_reference);
        return calculated.then_some(0.0);
    };
    let w = &c.wave_loop.margins;
    let a = &c.analysis;
    let (iu, iy) = (&c.implemented.at_rudder_demand, &c.implemented.at_heading);
    let value = |m: Option<crate::design::loop_analysis::Margin>| m.map_or(0.0, |m| m.value);
    let frequency = |m: Option<crate::design::loop_analysis::Margin>| m.map_or(0.0, |m| m.frequency);
    Some(match value_reference {
        vr::CLOSED_LOOP_BANDWIDTH => a.bandwidth,
        vr::GAIN_MARGIN => value(a.margins.gain_margin),
        vr::PHASE_CROSSOVER_FREQUENCY => frequency(a.margins.gain_margin),
        vr::LOWER_GAIN_MARGIN => value(a.margins.lower_gain_margin),
        vr::LOWER_PHASE_CROSSOVER_FREQUENCY => frequency(a.margins.lower_gain_margin),
        vr::PHASE_MARGIN => a.margins.phase_margin.value,
        vr::GAIN_CROSSOVER_FREQUENCY => a.margins.phase_margin.frequency,
        vr::LARGEST_CLOSED_LOOP_POLE_REAL_PART => a.margins.largest_pole_real_part,
        vr::MAX_CONTROL_BANDWIDTH => c.max_control_bandwidth,
        vr::TUNED_OBSERVER_BANDWIDTH => c.gains.observer_bandwidth,
        vr::TUNED_CONTROL_BANDWIDTH => c.gains.control_bandwidth,
        vr::TUNED_CONTROL_GAIN => c.gains.control_gain,
        vr::TUNED_SERVO_RATE_LIMIT => c.gains.servo_rate_limit,
        vr::TUNED_SERVO_GAIN => c.gains.servo_gain,
        vr::IMPLEMENTED_PHASE_MARGIN => iu.phase_margin.value,
        vr::IMPLEMENTED_GAIN_CROSSOVER_FREQUENCY => iu.phase_margin.frequency,
        vr::IMPLEMENTED_GAIN_MARGIN => value(iu.gain_margin),
        vr::IMPLEMENTED_LOWER_GAIN_MARGIN => value(iu.lower_gain_margin),
        vr::IMPLEMENTED_SHIP_GAIN_MARGIN => value(iy.gain_margin),
        vr::IMPLEMENTED_LOWER_SHIP_GAIN_MARGIN => value(iy.lower_gain_margin),
        vr::IMPLEMENTED_LARGEST_CLOSED_LOOP_POLE_REAL_PART => iu.largest_pole_real_part,
        vr::WAVE_FILTER_PHASE_MARGIN => w.phase_margin.value,
        vr::WAVE_FILTER_GAIN_CROSSOVER_FREQUENCY => w.phase_margin.frequency,
        vr::WAVE_FILTER_GAIN_MARGIN => value(w.gain_margin),
        vr::WAVE_FILTER_LOWER_GAIN_MARGIN => value(w.lower_gain_margin),
        vr::WAVE_FILTER_LARGEST_CLOSED_LOOP_POLE_REAL_PART => w.largest_pole_real_part,
        vr::WAVE_FILTER_ANALYSIS_FREQUENCY => c.wave_loop.wave_frequency,
        _ => return None,
    })
}

impl Model for Autopilot {
    const MODEL_DESCRIPTION: &'static str = crate::MODEL_DESCRIPTION;

    fn new() -> Self {
        Autopilot::new()
    }

    fn get_real(&self, value_reference: u32) -> Option<f64> {
        let i = &self.inputs;
        let o = self.outputs();
        Some(match value_reference {
            vr::HEADING_SETPOINT => i.heading_setpoint,
            vr::HEADING => i.heading,
            vr::RUDDER_ANGLE => i.rudder_angle,
            vr::RUDDER_COMMAND => o.rudder_command,
            vr::RUDDER_DEMAND => o.rudder_demand,
            vr::HEADING_REFERENCE => o.heading_reference,
            vr::HEADING_REFERENCE_RATE => o.heading_reference_rate,
            vr::ESTIMATED_HEADING => o.estimated_heading,
            vr::ESTIMATED_YAW_RATE => o.estimated_yaw_rate,
            vr::ESTIMATED_DISTURBANCE => o.estimated_disturbance,
            vr::HEADING_ERROR => o.heading_error,
            vr::ESTIMATED_WAVE_FREQUENCY => o.estimated_wave_frequency,
            vr::ESTIMATED_WAVE_HEADING => o.estimated_wave_heading,
            vr::ESTIMATED_LOW_FREQUENCY_HEADING => o.estimated_low_frequency_heading,
            vr::RUDDER_TRAVEL => o.rudder_travel,
            other => {
                let mut parameters = self.parameters().clone();
                let mut tuning = self.tuning_parameters().clone();
                return parameter_field(&mut parameters, other)
                    .or_else(|| tuning_field(&mut tuning, other))
                    .map(|value| *value)
                    .or_else(|| calculated_real(self.configuration(), other));
            }
        })
    }

    fn get_integer(&self, value_reference: u32) -> Option<i32> {
        match value_reference {
            vr::RUDDER_DIRECTION => Some(self.parameters().rudder_direction),
            vr::STEERING_MODE => Some(self.parameters().steering_mode as i32),
            _ => None,
        }
    }

    fn set_integer(&mut self, value_reference: u32, value: i32) -> Result<(), String> {
        match value_reference {
            vr::RUDDER_DIRECTION => {
                check_rudder_direction(value)?;
                self.parameters_mut().rudder_direction = value;
            }
            vr::STEERING_MODE => self.parameters_mut().steering_mode = SteeringMode::from_value(value)?,
            _ => {
                return Err(format!(
                    "value reference {value_reference} is not a settable Integer"
                ))
            }
        }
        Ok(())
    }

    fn get_boolean(&self, value_reference: u32) -> Option<bool> {
        let o = self.outputs();
        // The loop figures are continuous-time: "stable" only where they hold at this
        // sample period (see sampling_bound).
        let h = self.parameters().sample_period;
        match value_reference {
            vr::RUDDER_LIMIT_REACHED => Some(o.rudder_limit_reached),
            vr::OFF_HEADING_ALARM => Some(o.off_heading_alarm),
            vr::RUDDER_RATE_LIMITED => Some(o.rudder_rate_limited),
            vr::WAVE_FILTER => Some(self.parameters().wave_filter),
            vr::AUTO_TUNE => Some(self.tuning_parameters().auto_tune),
            vr::CLOSED_LOOP_STABLE => Some(
                self.configuration()
                    .is_some_and(|c| stable_when_sampled(&c.analysis.margins, h)),
            ),
            vr::GAIN_MARGIN_EXISTS => Some(
                self.configuration()
                    .is_some_and(|c| c.analysis.margins.gain_margin.is_some()),
            ),
            vr::IMPLEMENTED_CLOSED_LOOP_STABLE => Some(self.configuration().is_some_and(|c| {
                let i = &c.implemented;
                stable_when_sampled(&i.at_rudder_demand, h) && stable_when_sampled(&i.at_heading, h)
            })),
            vr::WAVE_FILTER_CLOSED_LOOP_STABLE => Some(self.configuration().is_some_and(|c| {
                stable_when_sampled_with(&c.wave_loop.margins, h, WAVE_FILTER_DELAY_SAMPLES)
            })),
            vr::IMPLEMENTED_GAIN_MARGIN_EXISTS => Some(
                self.configuration()
                    .is_some_and(|c| c.implemented.at_rudder_demand.gain_margin.is_some()),
            ),
            _ => None,
        }
    }

    fn set_boolean(&mut self, value_reference: u32, value: bool) -> Result<(), String> {
        match value_reference {
            vr::AUTO_TUNE => self.tuning_parameters_mut().auto_tune = value,
            vr::WAVE_FILTER => self.parameters_mut().wave_filter = value,
            _ => {
                return Err(format!(
                    "value reference {value_reference} is not a settable Boolean"
                ))
            }
        }
        Ok(())
    }

    fn set_real(&mut self, value_reference: u32, value: f64) -> Result<(), String> {
        match value_reference {
            vr::HEADING_SETPOINT => self.inputs.heading_setpoint = value,
            vr::HEADING => self.inputs.heading = value,
            vr::RUDDER_ANGLE => self.inputs.rudder_angle = value,
            other => {
                if let Some(name) = tuned_name(other) {
                    self.check_tunable(name)?;
                }
                check_real(other, value)?;
                let field = match parameter_field(self.parameters_mut(), other) {
                    Some(found) => found,
                    None => tuning_field(self.tuning_parameters_mut(), other)
                        .ok_or_else(|| format!("value reference {other} is not a settable Real"))?,
                };
                *field = value;
                if other == vr::RUDDER_LIMIT {
                    self.check_rudder_limit_against_the_tuning()?;
                }
            }
        }
        Ok(())
    }

    fn initialize(&mut self, start_time: f64) -> Result<(), String> {
        Autopilot::initialize(self, start_time)
    }

    /// A warning for each loop whose continuous figures do not hold at samplePeriod.
    fn initialization_warnings(&self) -> Vec<String> {
        let Some(c) = self.configuration() else { return Vec::new() };
        let h = self.parameters().sample_period;
        [
            ("the paper's loop (closedLoopStable)", &c.analysis.margins),
            ("the loop as implemented, broken at the rudder demand (implementedClosedLoopStable)", &c.implemented.at_rudder_demand),
            ("the loop as implemented, broken at the heading (implementedClosedLoopStable)", &c.implemented.at_heading),
        ]
        .into_iter()
        .filter_map(|(which, margins)| warning(which, margins, h))
        .chain(warning_with(
            "the loop with the wave filter (waveFilterClosedLoopStable)",
            &c.wave_loop.margins,
            h,
            WAVE_FILTER_DELAY_SAMPLES,
        ))
        .collect()
    }

    fn check_restored(&self, restored: Restored) -> Result<(), String> {
        Autopilot::check_restored(self, restored)
    }

    fn check_step(&self, time: f64, step_size: f64) -> Result<(), String> {
        Autopilot::check_step(self, time, step_size)
    }

    fn step(&mut self, time: f64, step_size: f64) -> Result<(), String> {
        Autopilot::step(self, time, step_size)
    }
}

#[cfg(test)]
mod tests;
