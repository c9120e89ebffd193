//! The right-hand side of the ship in waves and its classic Runge-Kutta step:
//!
//! ```text
//! psi_LF' = r_LF                                               (eq. 3, phi' = r)
//! r_LF'   = (K delta - r_LF) / T + w(t),  w = waveYawGain * y_w  (eq. 3)
//! delta'  = sat( (sat(delta_r) - delta) / T_E )                  (eq. 5, steering.rs)
//! x_w1'   = x_w2                                                 (eq. 10)
//! x_w2'   = -wp^2 x_w1 - 2 lambda wp x_w2 + Kw n                 (eq. 10), y_w = x_w2
//! ```
//!
//! In the JONSWAP sea y_w is a given function of time inside each step (harmonics.rs):
//! [`ShipDynamics::runge_kutta_step_in_sea`] integrates the first three lines with it,
//! and x_w1 stays 0.

use crate::harmonics::WaveSamples;
use ship_waves::hull::{runge_kutta, Hull};
use crate::steering::SteeringMachine;
use crate::waves::LinearWaveModel;
use serde::{Deserialize, Serialize};

/// The continuous state of the ship.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ShipState {
    /// psi_LF [rad]: low-frequency heading, continuous (not wrapped).
    pub low_frequency_heading: f64,
    /// r_LF [rad/s]: low-frequency yaw rate.
    pub low_frequency_yaw_rate: f64,
    /// delta [rad]: actual rudder angle.
    pub rudder_angle: f64,
    /// x_w1 [m s]: first wave state, the time integral of y_w.
    pub wave_elevation_integral: f64,
    /// x_w2 = y_w [m]: output of the linear wave model.
    pub wave_elevation_response: f64,
}

impl ShipState {
    fn to_array(self) -> [f64; 5] {
        [
            self.low_frequency_heading,
            self.low_frequency_yaw_rate,
            self.rudder_angle,
            self.wave_elevation_integral,
            self.wave_elevation_response,
        ]
    }

    fn from_array(x: [f64; 5]) -> Self {
        Self {
            low_frequency_heading: x[0],
            low_frequency_yaw_rate: x[1],
            rudder_angle: x[2],
            wave_elevation_integral: x[3],
            wave_elevation_response: x[4],
        }
    }

    pub fn is_finite(&self) -> bool {
        self.to_array().iter().all(|x| x.is_finite())
    }
}

/// Everything the right-hand side needs besides the state and the held inputs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShipDynamics {
    /// K [1/s] (eq. 2).
    pub nomoto_gain: f64,
    /// T [s] (eq. 2).
    pub nomoto_time_constant: f64,
    pub steering_machine: SteeringMachine,
    pub waves: LinearWaveModel,
    /// Gain from y_w to the yaw-acceleration disturbance w(t) of eq. 3 [1/(m s^2)].
    pub wave_yaw_gain: f64,
    /// U [m/s] and chi [rad], for the encounter frequencies of the harmonic sea.
    pub ship_speed: f64,
    pub wave_direction: f64,
}

impl ShipDynamics {
    /// The time derivative of the state, with the rudder command delta_r and the
    /// white-noise sample n held.
    #[inline(always)]
    pub fn derivative(&self, state: &ShipState, rudder_command: f64, noise: f64) -> ShipState {
        let (wave_integral_rate, wave_response_rate) = self.waves.derivative(
            state.wave_elevation_integral,
            state.wave_elevation_response,
            noise,
        );
        ShipState {
            wave_elevation_integral: wave_integral_rate,
            wave_elevation_response: wave_response_rate,
            ..self.low_frequency_derivative(state, rudder_command, state.wave_elevation_response)
        }
    }

    /// The derivative of psi_LF, r_LF and delta (eqs. 3, 5) with the wave output y_w
    /// given; the wave states' rates are 0.
    #[inline(always)]
    fn low_frequency_derivative(
        &self,
        state: &ShipState,
        rudder_command: f64,
        wave_elevation_response: f64,
    ) -> ShipState {
        let wave_yaw_acceleration = self.wave_yaw_gain * wave_elevation_response;
        let yaw_acceleration = (self.nomoto_gain * state.rudder_angle
            - state.low_frequency_yaw_rate)
            / self.nomoto_time_constant
            + wave_yaw_acceleration;
        ShipState {
            low_frequency_heading: state.low_frequency_yaw_rate,
            low_frequency_yaw_rate: yaw_acceleration,
            rudder_angle: self
                .steering_machine
                .rudder_rate(rudder_command, state.rudder_angle),
            wave_elevation_integral: 0.0,
            wave_elevation_response: 0.0,
        }
    }

    /// The state after an RK4 step, with the rudder angle limit.
    #[inline(always)]
    fn limited(&self, x: [f64; 5]) -> ShipState {
        let mut next = ShipState::from_array(x);
        next.rudder_angle = self.steering_machine.limit_angle(next.rudder_angle);
        next
    }
}

impl Hull for ShipDynamics {
    type State = ShipState;

    /// One classic fourth-order Runge-Kutta step of length `step`, inputs held, then
    /// the rudder angle limit (see [`SteeringMachine::limit_angle`]).
    fn runge_kutta_step(&self, state: &ShipState, rudder_command: f64, noise: f64, step: f64) -> ShipState {
        self.limited(runge_kutta(&state.to_array(), step, |x, _| {
            self.derivative(&ShipState::from_array(*x), rudder_command, noise).to_array()
        }))
    }

    /// The RK4 step of psi_LF, r_LF and delta in a sea given as y_w at the start,
    /// middle and end of the step (the harmonic sea, harmonics.rs); the wave states
    /// are left as they are.
    fn runge_kutta_step_in_sea(&self, state: &ShipState, rudder_command: f64, wave: WaveSamples, step: f64) -> ShipState {
        self.limited(runge_kutta(&state.to_array(), step, |x, stage| {
            let y_w = wave.at(stage);
            self.low_frequency_derivative(&ShipState::from_array(*x), rudder_command, y_w).to_array()
        }))
    }

    /// U cos(psi - chi) at the heading predicted for the middle of the step,
    /// psi_LF + r_LF step / 2.
    fn along_wave_speed(&self, state: &ShipState, step: f64) -> f64 {
        let middle_heading = state.low_frequency_heading + 0.5 * step * state.low_frequency_yaw_rate;
        self.ship_speed * (middle_heading - self.wave_direction).cos()
    }

    fn wave_elevation_response(state: &ShipState) -> f64 {
        state.wave_elevation_response
    }

    fn with_wave_elevation_response(state: ShipState, wave_elevation_response: f64) -> ShipState {
        ShipState { wave_elevation_response, ..state }
    }

    fn is_finite(state: &ShipState) -> bool {
        state.is_finite()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dynamics() -> ShipDynamics {
        ShipDynamics {
            nomoto_gain: 0.07,
            nomoto_time_constant: 140.0,
            steering_machine: SteeringMachine {
                time_constant: 2.5,
                rudder_limit: 0.6,
                rudder_rate_limit: 0.07,
            },
            waves: LinearWaveModel::for_sea(7.0, 0.2567),
            wave_yaw_gain: 0.001,
            ship_speed: 6.945,
            wave_direction: std::f64::consts::PI,
        }
    }

    #[test]
    fn derivative_follows_the_equations() {
        let d = dynamics();
        let state = ShipState {
            low_frequency_heading: 1.0,
            low_frequency_yaw_rate: 0.01,
            rudder_angle: 0.1,
            wave_elevation_integral: 0.3,
            wave_elevation_response: -0.2,
        };
        let rate = d.derivative(&state, 0.15, 2.0);
        let wp = d.waves.peak_frequency;
        assert_eq!(rate.low_frequency_heading, 0.01);
        let expected_yaw = (0.07 * 0.1 - 0.01) / 140.0 + 0.001 * -0.2;
        assert!((rate.low_frequency_yaw_rate - expected_yaw).abs() < 1e-18);
        assert!((rate.rudder_angle - 0.05 / 2.5).abs() < 1e-15);
        assert_eq!(rate.wave_elevation_integral, -0.2);
        let expected_wave = -wp * wp * 0.3 + 2.0 * 0.2567 * wp * 0.2 + d.waves.gain * 2.0;
        assert!((rate.wave_elevation_response - expected_wave).abs() < 1e-14);
    }

    /// RK4 is exact to fourth order: on x' = r, r' = -r/T with delta = 0 it must agree
    /// with exp(-h/T) to O(h^5).
    #[test]
    fn runge_kutta_step_is_fourth_order() {
        let mut d = dynamics();
        d.waves = LinearWaveModel::default();
        let state = ShipState {
            low_frequency_yaw_rate: 0.02,
            ..ShipState::default()
        };
        let h = 1.0;
        let next = d.runge_kutta_step(&state, 0.0, 0.0, h);
        let exact = 0.02 * (-h / 140.0_f64).exp();
        assert!((next.low_frequency_yaw_rate - exact).abs() < 0.02 * (h / 140.0).powi(5));
    }

    /// A state is finite only when each of its five components is: one NaN or infinity
    /// anywhere (the wave states too) makes it not finite.
    #[test]
    fn is_finite_looks_at_every_component() {
        let finite = ShipState {
            low_frequency_heading: 1.0,
            low_frequency_yaw_rate: -0.01,
            rudder_angle: 0.2,
            wave_elevation_integral: 3.0,
            wave_elevation_response: -0.5,
        };
        assert!(finite.is_finite());
        assert!(ShipState::default().is_finite());
        for index in 0..5 {
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                let mut x = finite.to_array();
                x[index] = bad;
                assert!(!ShipState::from_array(x).is_finite(), "component {index} = {bad}");
            }
        }
    }
}
