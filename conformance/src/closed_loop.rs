//! The closed loop of python/shipcosim/closed_loop.py in Rust, through the C API of both
//! FMUs, FMI 2.0 or FMI 3.0 (any [`Host`]): per communication step, ship outputs at t
//! -> autopilot inputs, autopilot step, rudderCommand -> ship, ship step (Gauss-Seidel,
//! autopilot first). Value references are looked up once, so a step is 6 FMI calls.

use crate::host::{Host, Status};
use fmi2_host::Slave;

pub struct ClosedLoop<H: Host = Slave> {
    pub ship: H,
    pub autopilot: H,
    ship_outputs: [u32; 2],
    autopilot_inputs: [u32; 3],
    rudder_command_out: u32,
    rudder_command_in: u32,
}

fn check<H: Host>(status: Status, what: &str, slave: &H) -> Result<(), String> {
    if status == Status::Ok {
        Ok(())
    } else {
        Err(format!("{} {what}: {status:?}; log {:?}", slave.abi(), slave.take_log()))
    }
}

impl<H: Host> ClosedLoop<H> {
    /// Both initialized at t = 0; the autopilot starts from the ship's initial outputs.
    pub fn new(mut ship: H, mut autopilot: H, ship_parameters: &[(&str, f64)], autopilot_parameters: &[(&str, f64)], setpoint: f64) -> ClosedLoop<H> {
        ship.initialize(None, ship_parameters);
        let mut parameters = autopilot_parameters.to_vec();
        parameters.extend([("headingSetpoint", setpoint), ("heading", ship.get("heading")), ("rudderAngle", ship.get("rudderAngle"))]);
        autopilot.initialize(None, &parameters);
        ClosedLoop {
            ship_outputs: [ship.vr("heading"), ship.vr("rudderAngle")],
            autopilot_inputs: [autopilot.vr("headingSetpoint"), autopilot.vr("heading"), autopilot.vr("rudderAngle")],
            rudder_command_out: autopilot.vr("rudderCommand"),
            rudder_command_in: ship.vr("rudderCommand"),
            ship,
            autopilot,
        }
    }

    pub fn time(&self) -> f64 {
        self.ship.time()
    }

    /// One communication step of `h` with the heading setpoint held at `setpoint`.
    pub fn step(&mut self, h: f64, setpoint: f64) -> Result<(), String> {
        let (s, a) = (&mut self.ship, &mut self.autopilot);
        let mut measured = [0.0; 2];
        check(s.get_reals(Some(&self.ship_outputs), Some(&mut measured)), "ship get Real", s)?;
        let inputs = [setpoint, measured[0], measured[1]];
        check(a.set_reals(&self.autopilot_inputs, &inputs), "autopilot set Real", a)?;
        check(a.step(h), "autopilot doStep", a)?;
        let mut command = [0.0];
        check(a.get_reals(Some(&[self.rudder_command_out]), Some(&mut command)), "autopilot get Real", a)?;
        check(s.set_reals(&[self.rudder_command_in], &command), "ship set Real", s)?;
        check(s.step(h), "ship doStep", s)
    }
}
