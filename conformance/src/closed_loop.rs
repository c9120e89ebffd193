//! The closed loop of python/shipcosim/closed_loop.py in Rust, through the C API of both
//! FMUs: per communication step, ship outputs at t -> autopilot inputs, autopilot step,
//! rudderCommand -> ship, ship step (Gauss-Seidel, autopilot first). Value references
//! are looked up once, so a step is 6 FMI calls.

use fmi2_host::Slave;
use fmi2_export::ffi::*;

pub struct ClosedLoop {
    pub ship: Slave,
    pub autopilot: Slave,
    ship_outputs: [u32; 2],
    autopilot_inputs: [u32; 3],
    rudder_command_out: u32,
    rudder_command_in: u32,
}

fn check(status: fmi2Status, what: &str, slave: &Slave) -> Result<(), String> {
    if status == fmi2Status::fmi2OK {
        Ok(())
    } else {
        Err(format!("{what}: {status:?}; log {:?}", slave.log.lines()))
    }
}

impl ClosedLoop {
    /// Both initialized at t = 0; the autopilot starts from the ship's initial outputs.
    pub fn new(mut ship: Slave, mut autopilot: Slave, ship_parameters: &[(&str, f64)], autopilot_parameters: &[(&str, f64)], setpoint: f64) -> ClosedLoop {
        ship.initialize(None, ship_parameters);
        let mut parameters = autopilot_parameters.to_vec();
        parameters.extend([("headingSetpoint", setpoint), ("heading", ship.get("heading")), ("rudderAngle", ship.get("rudderAngle"))]);
        autopilot.initialize(None, &parameters);
        ClosedLoop {
            ship_outputs: [ship.vr("heading").0, ship.vr("rudderAngle").0],
            autopilot_inputs: [autopilot.vr("headingSetpoint").0, autopilot.vr("heading").0, autopilot.vr("rudderAngle").0],
            rudder_command_out: autopilot.vr("rudderCommand").0,
            rudder_command_in: ship.vr("rudderCommand").0,
            ship,
            autopilot,
        }
    }

    pub fn time(&self) -> f64 {
        self.ship.time
    }

    /// One communication step of `h` with the heading setpoint held at `setpoint`.
    pub fn step(&mut self, h: f64, setpoint: f64) -> Result<(), String> {
        let (s, a) = (&mut self.ship, &mut self.autopilot);
        let mut measured = [0.0; 2];
        unsafe {
            check((s.api.fmi2GetReal)(s.c, self.ship_outputs.as_ptr(), 2, measured.as_mut_ptr()), "ship fmi2GetReal", s)?;
            let inputs = [setpoint, measured[0], measured[1]];
            check((a.api.fmi2SetReal)(a.c, self.autopilot_inputs.as_ptr(), 3, inputs.as_ptr()), "autopilot fmi2SetReal", a)?;
            check(a.step(h), "autopilot fmi2DoStep", a)?;
            let mut command = 0.0;
            check((a.api.fmi2GetReal)(a.c, &self.rudder_command_out, 1, &mut command), "autopilot fmi2GetReal", a)?;
            check((s.api.fmi2SetReal)(s.c, &self.rudder_command_in, 1, &command), "ship fmi2SetReal", s)?;
        }
        check(s.step(h), "ship fmi2DoStep", s)
    }
}
