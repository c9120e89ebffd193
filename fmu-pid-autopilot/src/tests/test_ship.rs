//! For tests only: a Nomoto ship (T r' + r = K delta + T w) with a first-order, rate- and
//! angle-limited steering gear, written independently of the autopilot, an optional
//! sinusoidal wave-frequency heading added to the measurement, and a closed-loop driver.

use heading_control::angles::wrap_to_two_pi;

use crate::autopilot::PidAutopilot;
use crate::signals::Outputs;

#[derive(Debug, Clone)]
pub struct TestShip {
    pub nomoto_gain: f64,
    pub nomoto_time_constant: f64,
    pub steering_time_constant: f64,
    pub rudder_rate_limit: f64,
    pub rudder_limit: f64,
    /// Constant yaw-acceleration disturbance w [rad/s^2].
    pub disturbance: f64,
    /// Wave-frequency heading in the measurement: (amplitude [rad], frequency [rad/s]).
    pub wave: (f64, f64),
    pub time: f64,
    /// Continuous low-frequency heading [rad].
    pub heading: f64,
    pub yaw_rate: f64,
    pub rudder: f64,
}

impl TestShip {
    /// Full load, 12.8 m draft (Table 5): K = 0.0702 1/s, T = 141.67 s; T_E = 2.5 s,
    /// 4 deg/s and 35 deg steering-gear limits.
    pub fn full_load(heading: f64) -> Self {
        Self {
            nomoto_gain: 0.0702,
            nomoto_time_constant: 141.6738,
            steering_time_constant: 2.5,
            rudder_rate_limit: 4.0_f64.to_radians(),
            rudder_limit: 35.0_f64.to_radians(),
            disturbance: 0.0,
            wave: (0.0, 0.5),
            time: 0.0,
            heading,
            yaw_rate: 0.0,
            rudder: 0.0,
        }
    }

    /// Ballast, 6.8 m (Table 5 condition 2): K = 0.1663 1/s, T = 202.64 s.
    pub fn ballast(heading: f64) -> Self {
        Self {
            nomoto_gain: 0.1663,
            nomoto_time_constant: 202.6424,
            ..Self::full_load(heading)
        }
    }

    /// Gyrocompass reading in [0, 2 pi): low-frequency plus wave-frequency heading.
    pub fn measured_heading(&self) -> f64 {
        let (amplitude, frequency) = self.wave;
        wrap_to_two_pi(self.heading + amplitude * (frequency * self.time).sin())
    }

    /// Integrates over `duration` with `command` held (explicit Euler, 1 ms steps).
    pub fn advance(&mut self, command: f64, duration: f64) {
        let steps = (duration / 1e-3).round().max(1.0) as usize;
        let dt = duration / steps as f64;
        for _ in 0..steps {
            let wanted = (command.clamp(-self.rudder_limit, self.rudder_limit) - self.rudder)
                / self.steering_time_constant;
            let rate = wanted.clamp(-self.rudder_rate_limit, self.rudder_rate_limit);
            let rudder = (self.rudder + dt * rate).clamp(-self.rudder_limit, self.rudder_limit);
            let yaw_acceleration = (self.nomoto_gain * self.rudder - self.yaw_rate)
                / self.nomoto_time_constant
                + self.disturbance;
            self.heading += dt * self.yaw_rate;
            self.yaw_rate += dt * yaw_acceleration;
            self.rudder = rudder;
        }
        self.time += duration;
    }
}

/// One communication step of a closed-loop run.
#[derive(Debug, Clone)]
pub struct Record {
    /// Time at the end of the step.
    pub time: f64,
    /// Low-frequency heading, continuous.
    pub heading: f64,
    pub rudder: f64,
    /// The autopilot's outputs during the step.
    pub outputs: Outputs,
}

/// Runs autopilot and ship in closed loop for `duration` with communication step `h`,
/// the setpoint a function of time: at each step the autopilot reads the ship, then the
/// ship runs with the autopilot's command.
pub fn closed_loop(
    autopilot: &mut PidAutopilot,
    ship: &mut TestShip,
    setpoint: impl Fn(f64) -> f64,
    duration: f64,
    h: f64,
) -> Vec<Record> {
    let steps = (duration / h).round() as usize;
    let start = ship.time;
    let mut records = Vec::with_capacity(steps);
    for n in 0..steps {
        let time = start + n as f64 * h;
        autopilot.inputs.heading_setpoint = setpoint(time);
        autopilot.inputs.heading = ship.measured_heading();
        autopilot.inputs.rudder_angle = ship.rudder;
        autopilot.step(time, h).unwrap();
        let outputs = *autopilot.outputs();
        ship.advance(outputs.rudder_command, h);
        records.push(Record {
            time: time + h,
            heading: ship.heading,
            rudder: ship.rudder,
            outputs,
        });
    }
    records
}

/// An initialized autopilot with `parameters`, reading `ship`.
pub fn started_autopilot(
    ship: &TestShip,
    setpoint: f64,
    parameters: crate::Parameters,
) -> PidAutopilot {
    let mut autopilot = PidAutopilot::with_parameters(parameters).unwrap();
    autopilot.inputs.heading_setpoint = setpoint;
    autopilot.inputs.heading = ship.measured_heading();
    autopilot.inputs.rudder_angle = ship.rudder;
    autopilot.initialize(ship.time).unwrap();
    autopilot
}
