//! The autopilots' connection contract: what both read at each sample (SI units,
//! angles in rad), and what the heading control system around their control laws
//! reports.

use serde::{Deserialize, Serialize};

/// What an autopilot reads at each sample.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    /// Wanted heading, any range; a change is reached the short way round.
    pub heading_setpoint: f64,
    /// The primary heading (a gyrocompass), any range.
    pub heading: f64,
    /// The primary heading's status flag: false, its value is ignored.
    pub heading_valid: bool,
    /// An independent second heading source, any range, and its flag.
    pub second_heading: f64,
    pub second_heading_valid: bool,
    /// A rate-of-turn sensor [rad/s], and its flag.
    pub rate_of_turn: f64,
    pub rate_of_turn_valid: bool,
    /// Measured actual rudder angle (positive turns to increasing heading once
    /// rudderDirection is applied).
    pub rudder_angle: f64,
    /// False: manual steering, the command is `manual_rudder_command`.
    pub autopilot_engaged: bool,
    /// The helm's order while not engaged.
    pub manual_rudder_command: f64,
    /// The ship's speed through the water [m/s] (`speed`): the design is scheduled on
    /// it, and the radius mode turns at it; 0 or below (the start: no speed log), the
    /// nominal speed.
    pub ship_speed: f64,
}

impl Default for Inputs {
    /// The start values of the model descriptions: a valid primary heading, no second
    /// source, no rate of turn, no speed log, engaged.
    fn default() -> Self {
        Self {
            heading_setpoint: 0.0,
            heading: 0.0,
            heading_valid: true,
            second_heading: 0.0,
            second_heading_valid: false,
            rate_of_turn: 0.0,
            rate_of_turn_valid: false,
            rudder_angle: 0.0,
            autopilot_engaged: true,
            manual_rudder_command: 0.0,
            ship_speed: 0.0,
        }
    }
}

impl Inputs {
    /// The rate of turn a control law starts with at its first sample: the sensor's
    /// when it is valid and finite, else 0 (at rest).
    pub fn start_rate(&self) -> f64 {
        if self.rate_of_turn_valid && self.rate_of_turn.is_finite() {
            self.rate_of_turn
        } else {
            0.0
        }
    }

    /// The inputs that must be finite whatever the flags say. A heading or rate that is
    /// not finite counts as invalid instead.
    pub fn check(&self) -> Result<(), String> {
        let named = [
            ("headingSetpoint", self.heading_setpoint),
            ("rudderAngle", self.rudder_angle),
            ("manualRudderCommand", self.manual_rudder_command),
        ];
        match named.iter().find(|(_, x)| !x.is_finite()) {
            Some((name, x)) => Err(format!("{name}: must be finite, got {x}")),
            None => Ok(()),
        }
    }
}

/// Which heading is steered on (the `headingSource` Enumeration, items from 1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum HeadingSource {
    #[default]
    Primary = 1,
    Second = 2,
    DeadReckoning = 3,
    None = 4,
}

/// What the heading control system reports at each sample.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct SystemOutputs {
    pub heading_source: HeadingSource,
    /// The primary heading is not in use: invalid, frozen or implausible.
    pub heading_sensor_alarm: bool,
    /// The two heading sources disagree by more than the monitor's limit.
    pub heading_monitor_alarm: bool,
    /// The rudder does not follow the order.
    pub steering_failure_alarm: bool,
}
