//! For tests only: a Nomoto ship (eq. 2, T r' + r = K delta + T w) with a first-order,
//! rate- and angle-limited steering machine (eq. 5), written independently of the
//! autopilot, and a closed-loop driver.

use crate::angles::wrap_to_two_pi;
use crate::autopilot::Autopilot;
use crate::signals::Outputs;

/// Table 5: (draft m, K 1/s, T s) of the nine loading conditions (as
/// fmu-ship/src/loading.rs has them).
pub const LOADING_CONDITIONS: [(f64, f64, f64); 9] = [
    (6.3, 0.1385, 166.191),
    (6.8, 0.1663, 202.6424),
    (8.0, 0.412, 525.1182),
    (9.5, 0.4359, 616.5128),
    (10.0, 0.2285, 343.1596),
    (10.5, 0.1567, 248.712),
    (10.9, 0.1258, 215.5702),
    (11.4, 0.1033, 185.6271),
    (12.8, 0.0702, 141.6738),
];

/// Table 5's (K, T), the nominal ships of the loop analyses.
pub const SHIPS: [(f64, f64); 9] = {
    let mut ships = [(0.0, 0.0); 9];
    let mut i = 0;
    while i < 9 {
        ships[i] = (LOADING_CONDITIONS[i].1, LOADING_CONDITIONS[i].2);
        i += 1;
    }
    ships
};

#[derive(Debug, Clone)]
pub struct TestShip {
    pub nomoto_gain: f64,
    pub nomoto_time_constant: f64,
    pub steering_time_constant: f64,
    pub rudder_rate_limit: f64,
    pub rudder_limit: f64,
    /// Constant yaw-acceleration disturbance w [rad/s^2].
    pub disturbance: f64,
    /// Continuous heading [rad].
    pub heading: f64,
    pub yaw_rate: f64,
    pub rudder: f64,
    /// Largest |rudder rate| seen in the last `advance`.
    pub largest_rudder_rate: f64,
}

impl TestShip {
    /// Full load, 12.8 m draft (Table 5): K = 0.0702 1/s, T = 141.67 s; T_E = 2.5 s,
    /// 4 deg/s and 35 deg steering-gear limits.
    pub fn full_load(heading: f64) -> Self {
        Self {
            nomoto_gain: 0.0702,
            nomoto_time_constant: 141.67,
            steering_time_constant: 2.5,
            rudder_rate_limit: 4.0_f64.to_radians(),
            rudder_limit: 35.0_f64.to_radians(),
            disturbance: 0.0,
            heading,
            yaw_rate: 0.0,
            rudder: 0.0,
            largest_rudder_rate: 0.0,
        }
    }

    /// Gyrocompass reading in [0, 2 pi).
    pub fn measured_heading(&self) -> f64 {
        wrap_to_two_pi(self.heading)
    }

    /// Integrates over `duration` with `command` held (explicit Euler, 1 ms steps).
    pub fn advance(&mut self, command: f64, duration: f64) {
        let steps = (duration / 1e-3).round().max(1.0) as usize;
        let dt = duration / steps as f64;
        self.largest_rudder_rate = 0.0;
        for _ in 0..steps {
            let wanted = (command - self.rudder) / self.steering_time_constant;
            let rate = wanted.clamp(-self.rudder_rate_limit, self.rudder_rate_limit);
            let rudder = (self.rudder + dt * rate).clamp(-self.rudder_limit, self.rudder_limit);
            self.largest_rudder_rate = self
                .largest_rudder_rate
                .max(((rudder - self.rudder) / dt).abs());
            let yaw_acceleration = (self.nomoto_gain * self.rudder - self.yaw_rate)
                / self.nomoto_time_constant
                + self.disturbance;
            self.heading += dt * self.yaw_rate;
            self.yaw_rate += dt * yaw_acceleration;
            self.rudder = rudder;
        }
    }
}

/// One communication step of a closed-loop run.
#[derive(Debug, Clone)]
pub struct Record {
    /// Time at the end of the step.
    pub time: f64,
    pub heading: f64,
    pub yaw_rate: f64,
    pub rudder: f64,
    pub largest_rudder_rate: f64,
    /// The autopilot's outputs during the step.
    pub outputs: Outputs,
}

/// Runs autopilot and ship in closed loop from `start` for `duration` with
/// communication step `h`: at each step the autopilot reads the ship, then the ship
/// runs with the autopilot's command.
pub fn closed_loop(
    autopilot: &mut Autopilot,
    ship: &mut TestShip,
    setpoint: f64,
    start: f64,
    duration: f64,
    h: f64,
) -> Vec<Record> {
    let steps = (duration / h).round() as usize;
    let mut records = Vec::with_capacity(steps);
    for n in 0..steps {
        let time = start + n as f64 * h;
        autopilot.inputs.heading_setpoint = setpoint;
        autopilot.inputs.heading = ship.measured_heading();
        autopilot.inputs.rudder_angle = ship.rudder;
        autopilot.step(time, h).unwrap();
        let outputs = *autopilot.outputs();
        ship.advance(outputs.rudder_command, h);
        records.push(Record {
            time: time + h,
            heading: ship.heading,
            yaw_rate: ship.yaw_rate,
            rudder: ship.rudder,
            largest_rudder_rate: ship.largest_rudder_rate,
            outputs,
        });
    }
    records
}

/// An initialized autopilot with default parameters, reading `ship`.
pub fn started_autopilot(ship: &TestShip, setpoint: f64) -> Autopilot {
    let mut autopilot = Autopilot::new();
    autopilot.inputs.heading_setpoint = setpoint;
    autopilot.inputs.heading = ship.measured_heading();
    autopilot.inputs.rudder_angle = ship.rudder;
    autopilot.initialize(0.0).unwrap();
    autopilot
}
