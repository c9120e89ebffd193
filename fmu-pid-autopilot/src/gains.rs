//! Fossen's pole placement for a PID heading autopilot on the first-order Nomoto model
//!     T r' + r = K delta,   psi' = r.
//! With delta = -Kp e - Kd e' - Ki int e (e = psi - psi_d) the closed loop of the PD part
//! is T e'' + (1 + K Kd) e' + K Kp e = 0; matching it to s^2 + 2 zeta wn s + wn^2 gives
//!     Kp = T wn^2 / K,   Kd = (2 zeta wn T - 1) / K,
//! and the integral is placed a decade below the natural frequency, Ki = Kp wn / 10.
//! The reference feed-forward delta_ff = (T r_d' + r_d) / K is the rudder that makes the
//! design ship follow the reference model exactly.

use serde::{Deserialize, Serialize};

/// Kp [rad/rad], Kd [rad/(rad/s)], Ki [rad/(rad s)], and the design ship (K, T).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Gains {
    pub proportional: f64,
    pub derivative: f64,
    pub integral: f64,
    /// K of the design ship [1/s], > 0 (in turning rudder: the sign is rudderDirection).
    pub ship_gain: f64,
    /// T of the design ship [s].
    pub ship_time_constant: f64,
}

impl Gains {
    /// The pole placement for the ship (K, T) at closed-loop natural frequency `wn` and
    /// relative damping `zeta`.
    pub fn pole_placement(ship_gain: f64, ship_time_constant: f64, wn: f64, zeta: f64) -> Self {
        let (k, t) = (ship_gain, ship_time_constant);
        let proportional = t * wn * wn / k;
        Self {
            proportional,
            derivative: (2.0 * zeta * wn * t - 1.0) / k,
            integral: proportional * wn / 10.0,
            ship_gain: k,
            ship_time_constant: t,
        }
    }

    /// delta_ff = (T r_d' + r_d) / K [rad].
    pub fn feed_forward(&self, rate: f64, acceleration: f64) -> f64 {
        (self.ship_time_constant * acceleration + rate) / self.ship_gain
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gains_of_the_full_load_design_by_hand() {
        // K = 0.0702 1/s, T = 141.6738 s, wn = 0.025 rad/s, zeta = 0.8:
        // Kp = 141.6738 * 0.000625 / 0.0702 = 1.261341,
        // Kd = (2 * 0.8 * 0.025 * 141.6738 - 1) / 0.0702 = (5.666952 - 1) / 0.0702 = 66.4808 s,
        // Ki = 1.261341 * 0.025 / 10 = 0.00315335 1/s.
        let g = Gains::pole_placement(0.0702, 141.6738, 0.025, 0.8);
        assert!((g.proportional - 1.261341).abs() < 1e-6, "{g:?}");
        assert!((g.derivative - 66.48080).abs() < 1e-4, "{g:?}");
        assert!((g.integral - 0.003153352).abs() < 1e-9, "{g:?}");
    }

    #[test]
    fn the_pd_loop_on_the_nomoto_model_has_the_wanted_poles() {
        // T s^2 + (1 + K Kd) s + K Kp = T (s^2 + 2 zeta wn s + wn^2).
        for &(k, t, wn, zeta) in &[
            (0.0702, 141.6738, 0.025, 0.8),
            (0.4359, 616.5128, 0.05, 1.0),
            (2.0, 30.0, 0.2, 0.7),
        ] {
            let g = Gains::pole_placement(k, t, wn, zeta);
            assert!(((1.0 + k * g.derivative) / t - 2.0 * zeta * wn).abs() < 1e-12);
            assert!((k * g.proportional / t - wn * wn).abs() < 1e-12);
            assert!((g.integral - g.proportional * wn / 10.0).abs() < 1e-15);
        }
    }

    #[test]
    fn feed_forward_makes_the_design_ship_follow_the_reference() {
        // With delta = delta_ff, T r' + r = K delta_ff = T r_d' + r_d: r = r_d.
        let g = Gains::pole_placement(0.0702, 141.6738, 0.025, 0.8);
        let (r_d, r_d_dot) = (0.004, -0.0001);
        let delta = g.feed_forward(r_d, r_d_dot);
        let r_dot = (0.0702 * delta - r_d) / 141.6738;
        assert!((r_dot - r_d_dot).abs() < 1e-15);
    }
}
