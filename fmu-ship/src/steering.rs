//! Steering machine (eqs. 4-5): a first-order lag T_E delta' = delta_r - delta with the
//! mechanical limits |delta| <= rudderLimit and |delta'| <= rudderRateLimit.

use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SteeringMachine {
    /// T_E [s], > 0.
    pub time_constant: f64,
    /// Mechanical rudder angle limit [rad], > 0.
    pub rudder_limit: f64,
    /// Mechanical rudder rate limit [rad/s], > 0.
    pub rudder_rate_limit: f64,
}

impl SteeringMachine {
    /// The rudder rate delta' for the commanded angle delta_r at the actual angle delta
    /// (eq. 5): the command is first limited to the angle limit (the rudder cannot be
    /// asked beyond its stops), then the rate to the rate limit. The limited command is
    /// a fixed point, so an exact solution never leaves [-rudderLimit, rudderLimit].
    #[inline]
    pub fn rudder_rate(&self, rudder_command: f64, rudder_angle: f64) -> f64 {
        let limit = self.rudder_limit;
        let target = rudder_command.clamp(-limit, limit);
        let rate_limit = self.rudder_rate_limit;
        ((target - rudder_angle) / self.time_constant).clamp(-rate_limit, rate_limit)
    }

    /// The angle limit |delta| <= rudderLimit, applied after each integration step so
    /// that a numerical overshoot can never put the rudder beyond its stops.
    pub fn limit_angle(&self, rudder_angle: f64) -> f64 {
        rudder_angle.clamp(-self.rudder_limit, self.rudder_limit)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MACHINE: SteeringMachine = SteeringMachine {
        time_constant: 2.5,
        rudder_limit: 0.6,
        rudder_rate_limit: 0.05,
    };

    #[test]
    fn small_errors_follow_the_first_order_lag() {
        assert_eq!(MACHINE.rudder_rate(0.1, 0.0), 0.1 / 2.5);
        assert_eq!(MACHINE.rudder_rate(-0.1, 0.0), -0.1 / 2.5);
        assert_eq!(MACHINE.rudder_rate(0.3, 0.3), 0.0);
    }

    #[test]
    fn large_errors_are_rate_limited() {
        assert_eq!(MACHINE.rudder_rate(0.5, 0.0), 0.05);
        assert_eq!(MACHINE.rudder_rate(-0.5, 0.2), -0.05);
    }

    #[test]
    fn commands_beyond_the_stops_are_limited() {
        // The rudder at the stop does not move for a command beyond it.
        assert_eq!(MACHINE.rudder_rate(2.0, 0.6), 0.0);
        assert_eq!(MACHINE.rudder_rate(-2.0, -0.6), 0.0);
        // Close to the stop it heads for the stop, not for the command.
        assert_eq!(MACHINE.rudder_rate(2.0, 0.59), (0.6 - 0.59) / 2.5);
        assert_eq!(MACHINE.limit_angle(0.7), 0.6);
        assert_eq!(MACHINE.limit_angle(-0.7), -0.6);
        assert_eq!(MACHINE.limit_angle(0.3), 0.3);
    }
}
