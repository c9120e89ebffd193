//! The rules a ship read from a serialized FMU state must keep (the export layer's
//! `Model::check_restored`), as in NomotoShip: those that `set_parameters`,
//! `initialize` and `step` keep, run again on its fields; the sea's and the clock's
//! part is shared with NomotoShip (`Seaway::check_restored`).

use super::Kvlcc2Ship;
use crate::parameters::{self, CalculatedParameters};
use fmi2_export::Restored;

impl Kvlcc2Ship {
    /// `Err` with the broken rule unless this ship is one the normal path can produce
    /// in the FMI state that `restored` describes.
    pub(crate) fn check_restored(&self, restored: Restored) -> Result<(), String> {
        self.parameters.validate()?;
        if self.calculated != CalculatedParameters::finite(&self.parameters)? {
            return Err("the calculated parameters are not those of the parameters".into());
        }
        let dt = self.parameters.internal_step_size;
        if self.seaway.initialized {
            parameters::check_step_size(&self.parameters, &self.calculated)?;
        }
        self.seaway.check_restored(dt)?;
        if !self.state.is_finite() {
            return Err("the state is not finite".into());
        }
        if !(self.speed() <= self.largest_speed()) {
            return Err(format!(
                "the speed {} m/s exceeds ten times the approach speed",
                self.speed()
            ));
        }
        self.check_sea()?;
        if !(self.state.rudder_angle.abs() <= self.parameters.rudder_limit) {
            return Err(format!(
                "the rudder angle {} rad is beyond rudderLimit {} rad",
                self.state.rudder_angle, self.parameters.rudder_limit
            ));
        }
        match restored {
            Restored::BeforeInitialization => {
                let mut fresh = Kvlcc2Ship::with_parameters(self.parameters.clone())?;
                fresh.rudder_command = self.rudder_command;
                if fresh != *self {
                    return Err("before initialization the ship must be in the initial state of its parameters".into());
                }
            }
            Restored::Initialized { start_time, time } => {
                self.seaway.check_restored_clock(dt, start_time, time)?
            }
            Restored::InError => {}
        }
        Ok(())
    }
}
