//! Setpoint reference model of the paper's eq. 45: the step setpoint phi_r is shaped
//! into a smooth desired heading phi_d by
//!     phi_d / phi_r = wn^2 / (s^2 + 2 xi wn s + wn^2),
//! in state form x = (phi_d, phi_d'), x' = [[0, 1], [-wn^2, -2 xi wn]] x + [0, wn^2] phi_r,
//! and phi_d'' = wn^2 (phi_r - phi_d) - 2 xi wn phi_d'.
//!
//! The setpoint is held between samples, which is exactly what a zero-order-hold
//! discretization assumes, so the sampled phi_d and phi_d' equal the continuous model's
//! at the sample instants for any sample period.

use serde::{Deserialize, Serialize};

use crate::zoh::zero_order_hold;

/// The desired heading, its rate and acceleration at one sample instant.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DesiredHeading {
    /// phi_d, continuous (not wrapped) [rad]
    pub heading: f64,
    /// phi_d' [rad/s]
    pub rate: f64,
    /// phi_d'' [rad/s^2]
    pub acceleration: f64,
}

/// The state (phi_d, phi_d') of the reference model.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ReferenceState {
    pub heading: f64,
    pub rate: f64,
}

impl ReferenceState {
    /// At rest at `heading`: the bumpless start, phi_d = measured heading, phi_d' = 0.
    pub fn at_rest(heading: f64) -> Self {
        Self { heading, rate: 0.0 }
    }
}

/// The discretized reference model for one (xi, wn, sample period).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ReferenceModel {
    damping: f64,
    natural_frequency: f64,
    phi: [[f64; 2]; 2],
    gamma: [f64; 2],
}

impl ReferenceModel {
    pub fn new(damping: f64, natural_frequency: f64, sample_period: f64) -> Self {
        let (xi, wn) = (damping, natural_frequency);
        let a = [[0.0, 1.0], [-wn * wn, -2.0 * xi * wn]];
        let b = [0.0, wn * wn];
        let (phi, gamma) = zero_order_hold(&a, &b, sample_period);
        Self {
            damping,
            natural_frequency,
            phi,
            gamma,
        }
    }

    /// phi_d, phi_d' and phi_d'' (eq. 45) now, for the (unwrapped) setpoint `setpoint`.
    pub fn desired(&self, state: &ReferenceState, setpoint: f64) -> DesiredHeading {
        let (xi, wn) = (self.damping, self.natural_frequency);
        DesiredHeading {
            heading: state.heading,
            rate: state.rate,
            acceleration: wn * wn * (setpoint - state.heading) - 2.0 * xi * wn * state.rate,
        }
    }

    /// The state one sample period later, with `setpoint` held.
    pub fn advance(&self, state: &ReferenceState, setpoint: f64) -> ReferenceState {
        let [p0, p1] = self.phi;
        ReferenceState {
            heading: p0[0] * state.heading + p0[1] * state.rate + self.gamma[0] * setpoint,
            rate: p1[0] * state.heading + p1[1] * state.rate + self.gamma[1] * setpoint,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Step response of the critically damped model (xi = 1) from rest, closed form:
    /// phi_d = phi_r (1 - (1 + wn t) e^{-wn t}), phi_d' = phi_r wn^2 t e^{-wn t}.
    fn critically_damped_step(wn: f64, t: f64, step: f64) -> (f64, f64) {
        let e = (-wn * t).exp();
        (step * (1.0 - (1.0 + wn * t) * e), step * wn * wn * t * e)
    }

    #[test]
    fn samples_equal_the_continuous_step_response() {
        let wn = 0.03;
        for &h in &[0.1, 1.0, 7.0] {
            let model = ReferenceModel::new(1.0, wn, h);
            let mut state = ReferenceState::at_rest(0.0);
            for k in 1..=(400.0 / h) as usize {
                state = model.advance(&state, 0.35);
                let (heading, rate) = critically_damped_step(wn, k as f64 * h, 0.35);
                assert!((state.heading - heading).abs() < 1e-12, "h = {h}, k = {k}");
                assert!((state.rate - rate).abs() < 1e-13, "h = {h}, k = {k}");
            }
        }
    }

    #[test]
    fn acceleration_is_the_derivative_of_the_rate() {
        // Underdamped, to exercise the damping term too.
        let (xi, wn, h) = (0.5, 0.05, 0.01);
        let model = ReferenceModel::new(xi, wn, h);
        let mut state = ReferenceState {
            heading: 0.2,
            rate: -0.01,
        };
        for _ in 0..2000 {
            let now = model.desired(&state, 1.0);
            let next = model.advance(&state, 1.0);
            let after = model.desired(&next, 1.0);
            let central = (next.rate - state.rate) / h;
            let mean = (now.acceleration + after.acceleration) / 2.0;
            assert!((central - mean).abs() < 1e-8, "{central} vs {mean}");
            state = next;
        }
    }

    #[test]
    fn settles_at_the_setpoint() {
        let model = ReferenceModel::new(1.0, 0.03, 0.1);
        let mut state = ReferenceState::at_rest(2.0);
        for _ in 0..20_000 {
            state = model.advance(&state, -2.5);
        }
        assert!((state.heading + 2.5).abs() < 1e-9 && state.rate.abs() < 1e-10);
    }
}
