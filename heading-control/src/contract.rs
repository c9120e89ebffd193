//! The FMI mapping of the autopilots' connection contract (`signals::Inputs` and
//! `signals::SystemOutputs`), written once: each autopilot makes its [`Contract`] from
//! the value-reference constants its build script generated (`contract_of!(vr)`), and
//! its `Model` asks the contract first.

use crate::signals::{Inputs, SystemOutputs};

/// The value references of the contract's variables in one model description (Real,
/// Boolean and Integer value references are separate namespaces in FMI 2.0).
#[derive(Debug, Clone, Copy)]
pub struct Contract {
    pub heading_setpoint: u32,
    pub heading: u32,
    pub second_heading: u32,
    pub rate_of_turn: u32,
    pub rudder_angle: u32,
    pub manual_rudder_command: u32,
    pub ship_speed: u32,
    pub heading_valid: u32,
    pub second_heading_valid: u32,
    pub rate_of_turn_valid: u32,
    pub autopilot_engaged: u32,
    pub heading_sensor_alarm: u32,
    pub heading_monitor_alarm: u32,
    pub steering_failure_alarm: u32,
    pub heading_source: u32,
}

/// The [`Contract`] of a model description whose value-reference constants are in the
/// module `$vr` (each FMU crate's generated `vr`): `contract_of!(vr)`.
#[macro_export]
macro_rules! contract_of {
    ($vr:ident) => {
        $crate::contract::Contract {
            heading_setpoint: $vr::HEADING_SETPOINT,
            heading: $vr::HEADING,
            second_heading: $vr::SECOND_HEADING,
            rate_of_turn: $vr::RATE_OF_TURN,
            rudder_angle: $vr::RUDDER_ANGLE,
            manual_rudder_command: $vr::MANUAL_RUDDER_COMMAND,
            ship_speed: $vr::SHIP_SPEED,
            heading_valid: $vr::HEADING_VALID,
            second_heading_valid: $vr::SECOND_HEADING_VALID,
            rate_of_turn_valid: $vr::RATE_OF_TURN_VALID,
            autopilot_engaged: $vr::AUTOPILOT_ENGAGED,
            heading_sensor_alarm: $vr::HEADING_SENSOR_ALARM,
            heading_monitor_alarm: $vr::HEADING_MONITOR_ALARM,
            steering_failure_alarm: $vr::STEERING_FAILURE_ALARM,
            heading_source: $vr::HEADING_SOURCE,
        }
    };
}

impl Contract {
    fn real<'a>(&self, vr: u32, inputs: &'a mut Inputs) -> Option<&'a mut f64> {
        Some(match vr {
            v if v == self.heading_setpoint => &mut inputs.heading_setpoint,
            v if v == self.heading => &mut inputs.heading,
            v if v == self.second_heading => &mut inputs.second_heading,
            v if v == self.rate_of_turn => &mut inputs.rate_of_turn,
            v if v == self.rudder_angle => &mut inputs.rudder_angle,
            v if v == self.manual_rudder_command => &mut inputs.manual_rudder_command,
            v if v == self.ship_speed => &mut inputs.ship_speed,
            _ => return None,
        })
    }

    fn boolean<'a>(&self, vr: u32, inputs: &'a mut Inputs) -> Option<&'a mut bool> {
        Some(match vr {
            v if v == self.heading_valid => &mut inputs.heading_valid,
            v if v == self.second_heading_valid => &mut inputs.second_heading_valid,
            v if v == self.rate_of_turn_valid => &mut inputs.rate_of_turn_valid,
            v if v == self.autopilot_engaged => &mut inputs.autopilot_engaged,
            _ => return None,
        })
    }

    /// A Real input of the contract.
    pub fn get_real(&self, vr: u32, inputs: &Inputs) -> Option<f64> {
        self.real(vr, &mut inputs.clone()).map(|x| *x)
    }

    /// Sets a Real input of the contract; false if `vr` is none of them.
    pub fn set_real(&self, vr: u32, inputs: &mut Inputs, value: f64) -> bool {
        self.real(vr, inputs).map(|x| *x = value).is_some()
    }

    /// A Boolean input or alarm of the contract.
    pub fn get_boolean(&self, vr: u32, inputs: &Inputs, outputs: &SystemOutputs) -> Option<bool> {
        match vr {
            v if v == self.heading_sensor_alarm => Some(outputs.heading_sensor_alarm),
            v if v == self.heading_monitor_alarm => Some(outputs.heading_monitor_alarm),
            v if v == self.steering_failure_alarm => Some(outputs.steering_failure_alarm),
            _ => self.boolean(vr, &mut inputs.clone()).map(|x| *x),
        }
    }

    /// Sets a Boolean input of the contract; false if `vr` is none of them.
    pub fn set_boolean(&self, vr: u32, inputs: &mut Inputs, value: bool) -> bool {
        self.boolean(vr, inputs).map(|x| *x = value).is_some()
    }

    /// The headingSource Enumeration.
    pub fn get_integer(&self, vr: u32, outputs: &SystemOutputs) -> Option<i32> {
        (vr == self.heading_source).then_some(outputs.heading_source as i32)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const CONTRACT: Contract = Contract {
        heading_setpoint: 0,
        heading: 1,
        second_heading: 2,
        rate_of_turn: 3,
        rudder_angle: 4,
        manual_rudder_command: 5,
        ship_speed: 6,
        heading_valid: 0,
        second_heading_valid: 1,
        rate_of_turn_valid: 2,
        autopilot_engaged: 3,
        heading_sensor_alarm: 4,
        heading_monitor_alarm: 5,
        steering_failure_alarm: 6,
        heading_source: 0,
    };

    #[test]
    fn every_input_reads_back_as_set_and_nothing_else_is_taken() {
        let mut inputs = Inputs::default();
        for vr in 0..7 {
            assert!(CONTRACT.set_real(vr, &mut inputs, 0.5 + vr as f64));
        }
        for vr in 0..7 {
            assert_eq!(CONTRACT.get_real(vr, &inputs), Some(0.5 + vr as f64));
        }
        assert_eq!(inputs.manual_rudder_command, 5.5);
        assert_eq!(inputs.ship_speed, 6.5);
        assert!(!CONTRACT.set_real(7, &mut inputs, 1.0));
        assert_eq!(CONTRACT.get_real(7, &inputs), None);
        let defaults = Inputs::default();
        let outputs = SystemOutputs { heading_monitor_alarm: true, ..SystemOutputs::default() };
        let read: Vec<_> = (0..8).map(|vr| CONTRACT.get_boolean(vr, &defaults, &outputs)).collect();
        assert_eq!(read, [Some(true), Some(false), Some(false), Some(true), Some(false), Some(true), Some(false), None]);
        for vr in 0..4 {
            assert!(CONTRACT.set_boolean(vr, &mut inputs, vr % 2 == 1));
        }
        assert!(!CONTRACT.set_boolean(4, &mut inputs, true), "an alarm is no input");
        assert!(!inputs.heading_valid && inputs.second_heading_valid && inputs.autopilot_engaged);
        let none = SystemOutputs { heading_source: crate::signals::HeadingSource::None, ..outputs };
        assert_eq!(CONTRACT.get_integer(0, &none), Some(4));
        assert_eq!(CONTRACT.get_integer(1, &none), None);
    }
}
