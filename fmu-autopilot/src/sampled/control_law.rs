//! The LADRC control law (eq. 16) and the rudder servo law (eqs. 30-33); the rudder
//! limit between them is heading-control's `rudder::limit_rudder`.

use serde::{Deserialize, Serialize};

use crate::angles::smallest_signed_angle;
use crate::reference::DesiredHeading;

/// Bandwidth-parameterized PD gains (Gao 2003; eq. 16): kp = wc^2, kd = 2 wc, so the
/// closed loop of the observer-compensated plant has a double pole at -wc.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PdLaw {
    pub kp: f64,
    pub kd: f64,
    /// The control gain estimate b0 of eq. 13 [1/s^2].
    pub b0: f64,
}

impl PdLaw {
    pub fn new(control_bandwidth: f64, control_gain: f64) -> Self {
        let wc = control_bandwidth;
        Self {
            kp: wc * wc,
            kd: 2.0 * wc,
            b0: control_gain,
        }
    }

    /// The unlimited rudder demand of eq. 16,
    ///     delta_d = (-kp (z1 - phi_d) - kd (z2 - phi_d') + phi_d'' - z3) / b0,
    /// with the heading error taken as the smallest signed angle.
    pub fn demand(&self, z: &[f64; 3], desired: &DesiredHeading) -> f64 {
        let heading_error = smallest_signed_angle(z[0] - desired.heading);
        let rate_error = z[1] - desired.rate;
        (-self.kp * heading_error - self.kd * rate_error + desired.acceleration - z[2]) / self.b0
    }
}

/// The rudder servo law of eqs. 30-33. With a steering machine T_E delta' = delta_r - delta
/// (eq. 5) the command
///     delta_r = T_E (-k1 tanh(k2 (delta - delta_d))) + delta        (eqs. 31, 32)
/// makes the actual rudder obey delta' = -k1 tanh(k2 (delta - delta_d)) (eq. 33): it
/// moves to the demand with a rate of at most k1 and without overshoot.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ServoLaw {
    /// k1, the largest rudder rate asked for [rad/s]
    pub rate_limit: f64,
    /// k2, the slope of tanh [1/rad]
    pub gain: f64,
    /// T_E of the steering machine as assumed by the autopilot [s]
    pub steering_time_constant: f64,
}

impl ServoLaw {
    /// delta_r from the measured rudder angle `rudder` and the limited demand.
    pub fn command(&self, rudder: f64, demand: f64) -> f64 {
        let rudder_error = rudder - demand; // delta_e, eq. 30
        let wanted_rate = -self.rate_limit * (self.gain * rudder_error).tanh(); // g, eq. 32
        self.steering_time_constant * wanted_rate + rudder
    }

    /// Whether the rudder rate the law asks for is at its limit k1 (at least
    /// `RATE_LIMITED_FRACTION` of it): |tanh(k2 (delta - delta_d))| >= 0.95.
    pub fn is_rate_limited(&self, rudder: f64, demand: f64) -> bool {
        (self.gain * (rudder - demand)).tanh().abs() >= RATE_LIMITED_FRACTION
    }
}

/// The fraction of k1 from which the servo law counts as rate-limited.
pub const RATE_LIMITED_FRACTION: f64 = 0.95;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn demand_is_eq_16_with_the_short_way_error() {
        let law = PdLaw::new(0.04, 0.00065);
        assert_eq!((law.kp, law.kd), (0.04 * 0.04, 0.08));
        let desired = DesiredHeading {
            heading: 0.1,
            rate: 0.002,
            acceleration: 1e-5,
        };
        let z = [0.05, 0.001, -2e-5];
        let by_hand = (-0.0016 * (0.05 - 0.1) - 0.08 * (0.001 - 0.002) + 1e-5 + 2e-5) / 0.00065;
        assert!((law.demand(&z, &desired) - by_hand).abs() < 1e-12);
        // The same situation one turn further round gives the same demand.
        let turned = [0.05 + std::f64::consts::TAU, 0.001, -2e-5];
        assert!((law.demand(&turned, &desired) - by_hand).abs() < 1e-9);
    }

    #[test]
    fn servo_law_gives_a_bounded_rudder_rate_through_the_steering_machine() {
        // Integrate T_E delta' = delta_r - delta with delta_r from the servo law,
        // recomputed continuously (fine steps): the rate obeys eq. 33.
        let servo = ServoLaw {
            rate_limit: 0.05,
            gain: 20.0,
            steering_time_constant: 2.5,
        };
        let demand = 0.6;
        let dt = 1e-3;
        let mut delta: f64 = -0.3;
        let mut largest_rate: f64 = 0.0;
        for _ in 0..(60.0 / dt) as usize {
            let rate = (servo.command(delta, demand) - delta) / servo.steering_time_constant;
            let eq_33 = -0.05 * (20.0 * (delta - demand)).tanh();
            assert!((rate - eq_33).abs() < 1e-12);
            largest_rate = largest_rate.max(rate.abs());
            delta += dt * rate;
            assert!(delta <= demand + 1e-12, "overshoot: {delta}");
        }
        assert!(largest_rate <= 0.05 && largest_rate > 0.049);
        // 0.95 k1 is reached at |k2 delta_e| = atanh(0.95) = 1.8318.
        let edge = 1.8318 / 20.0;
        assert!(servo.is_rate_limited(0.1 + edge + 1e-4, 0.1) && servo.is_rate_limited(0.1 - edge - 1e-4, 0.1));
        assert!(!servo.is_rate_limited(0.1 + edge - 1e-4, 0.1));
        assert!((delta - demand).abs() < 1e-3, "{delta}");
    }
}
