//! The rules a ship read from a serialized FMU state must keep (the export layer's
//! `Model::check_restored`): those that `set_parameters`, `initialize` and `step`
//! keep, run again on its fields, so that an edited and re-sealed state is refused
//! instead of hanging or silently corrupting a simulation. The sea's and the clock's
//! part is shared with Kvlcc2Ship (`Seaway::check_restored`).

use super::Ship;
use crate::parameters::{self, CalculatedParameters};
use fmi2_export::Restored;

impl Ship {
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
        self.check_sea()?;
        if !(self.state.rudder_angle.abs() <= self.parameters.rudder_limit) {
            return Err(format!(
                "the rudder angle {} rad is beyond rudderLimit {} rad",
                self.state.rudder_angle, self.parameters.rudder_limit
            ));
        }
        match restored {
            // set_parameters restarts the state from the parameters: before
            // initialization the ship is the one its parameters give.
            Restored::BeforeInitialization => {
                let mut fresh = Ship::with_parameters(self.parameters.clone())?;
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
