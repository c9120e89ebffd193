//! The wave-filtering extended state observer (not in the paper; docs/wave-filtering.md): the LESO of eqs. 13-15 grown by a wave model and by the low-pass
//! filter its measurement goes through, so that first-order wave motion stops reaching
//! the control law while the low-frequency estimates keep no lag.
//!
//! Model (continuous time), state x = (psi_LF, r_LF, f, xi1, xi2, q1, q2):
//!     psi_LF' = r_LF,  r_LF' = f + b0 delta,  f' = 0          (eq. 13, the ADRC idea)
//!     xi1' = xi2,  xi2' = -w0^2 xi1 - 2 lambda w0 xi2          (wave heading xi1, eq. 10 form)
//!     q'' + 2 wf q' + wf^2 q = wf^2 (psi_LF + xi1)             (the measurement low-pass)
//!     measurement: q1 = q, the measured heading psi = psi_LF + xi1 low-passed.
//! The total disturbance f still holds everything slow the triple integrator leaves
//! out (Nomoto damping, b - b0, the slowly varying wave yaw moment of eq. 3); the wave
//! states hold the first-order wave motion around the peak (encounter) frequency w0;
//! the low-pass (corner wf, critically damped) cuts the wave band's high-frequency tail
//! before the observer sees it, and because the observer's model contains the filter,
//! its low-frequency estimates do not lag.
//!
//! Sampled form: the plant part by the exact zero-order hold (`zoh`), the wave part by
//! its exact transition matrix, and the low-pass exactly as the autopilot computes it:
//! driven by the heading measured at each sample, held over the period. Each sample
//! predicts with the rudder of the previous sample and corrects with the filtered
//! measurement (current estimator, as `observer`); the gain L places the seven error
//! poles of (I - L C) Phi at e^{p h}: a triple pole at -wo (the LF observer bandwidth,
//! as eq. 15), a double pole at -w0 for the wave states and a double pole at -wf for
//! the filter states. By the separation principle the closed loop of the nominal model
//! has the controller's poles and these.

use nalgebra::{SMatrix, SVector};
use serde::{Deserialize, Serialize};

use crate::zoh::zero_order_hold;

pub const STATES: usize = 7;
type Matrix = SMatrix<f64, STATES, STATES>;
type Vector = SVector<f64, STATES>;

/// Relative damping lambda of the observer's wave model: lighter than the sea's
/// (0.2567 for the Pierson-Moskowitz fit), so the model's resonance marks the peak.
pub const WAVE_MODEL_DAMPING: f64 = 0.1;

/// The low-pass corner wf of the measurement [rad/s].
pub const MEASUREMENT_LOW_PASS: f64 = 0.12;

/// The observer for one (wo, b0, w0, h).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WaveObserver {
    /// The wave frequency w0 this design is for [rad/s].
    pub wave_frequency: f64,
    /// wo, b0 and h of the design.
    design: [f64; 3],
    phi: [[f64; STATES]; STATES],
    gamma: [f64; STATES],
    gain: [f64; STATES],
    /// The measurement low-pass, sampled: q <- filter_phi q + filter_gamma psi.
    filter_phi: [[f64; 2]; 2],
    filter_gamma: [f64; 2],
}

impl WaveObserver {
    /// `None` if the poles cannot be placed (a model that is not observable).
    pub fn new(observer_bandwidth: f64, control_gain: f64, wave_frequency: f64, sample_period: f64) -> Option<Self> {
        let h = sample_period;
        let (wo, w0, wf) = (observer_bandwidth, wave_frequency, MEASUREMENT_LOW_PASS);
        let (plant_phi, plant_gamma) = zero_order_hold(
            &[[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, 0.0]],
            &[0.0, control_gain, 0.0],
            h,
        );
        let (wave_phi, _) = zero_order_hold(
            &[[0.0, 1.0], [-w0 * w0, -2.0 * WAVE_MODEL_DAMPING * w0]],
            &[0.0, 0.0],
            h,
        );
        let (filter_phi, filter_gamma) = zero_order_hold(&[[0.0, 1.0], [-wf * wf, -2.0 * wf]], &[0.0, wf * wf], h);
        let mut phi = Matrix::zeros();
        let mut gamma = Vector::zeros();
        for i in 0..3 {
            gamma[i] = plant_gamma[i];
            for j in 0..3 {
                phi[(i, j)] = plant_phi[i][j];
            }
        }
        for i in 0..2 {
            for j in 0..2 {
                phi[(3 + i, 3 + j)] = wave_phi[i][j];
                phi[(5 + i, 5 + j)] = filter_phi[i][j];
            }
            // The filter's input is the heading psi_LF + xi1 at the sample.
            phi[(5 + i, 0)] = filter_gamma[i];
            phi[(5 + i, 3)] = filter_gamma[i];
        }
        let poles = [wo, wo, wo, w0, w0, wf, wf].map(|p| (-p * h).exp());
        let gain = current_estimator_gain(&phi, &poles)?;
        Some(Self {
            wave_frequency,
            design: [observer_bandwidth, control_gain, sample_period],
            phi: phi.into(),
            gamma: gamma.into(),
            gain: gain.into(),
            filter_phi,
            filter_gamma,
        })
    }

    /// Whether this observer is designed for wo, b0 and h.
    pub fn is_for(&self, observer_bandwidth: f64, control_gain: f64, sample_period: f64) -> bool {
        self.design == [observer_bandwidth, control_gain, sample_period]
    }

    /// Time update with the rudder held over the past period.
    pub fn predict(&self, x: &[f64; STATES], rudder: f64) -> [f64; STATES] {
        let mut predicted = [0.0; STATES];
        for (i, p) in predicted.iter_mut().enumerate() {
            *p = (0..STATES).map(|j| self.phi[j][i] * x[j]).sum::<f64>() + self.gamma[i] * rudder;
        }
        predicted
    }

    /// Measurement update with the filtered heading `filtered` (q1 now).
    pub fn correct(&self, predicted: &[f64; STATES], filtered: f64) -> [f64; STATES] {
        let innovation = filtered - predicted[5];
        let mut x = *predicted;
        for (xi, li) in x.iter_mut().zip(self.gain) {
            *xi += li * innovation;
        }
        x
    }

    /// The measurement low-pass one sample on, driven by the heading `heading` now.
    pub fn filter(&self, q: &[f64; 2], heading: f64) -> [f64; 2] {
        let p = &self.filter_phi;
        [
            p[0][0] * q[0] + p[0][1] * q[1] + self.filter_gamma[0] * heading,
            p[1][0] * q[0] + p[1][1] * q[1] + self.filter_gamma[1] * heading,
        ]
    }

    #[cfg(test)]
    pub(crate) fn error_matrix(&self) -> Matrix {
        // (I - L C) Phi with C = e_6 (q1); nalgebra stores column-major, so
        // `phi` as an array is indexed [column][row].
        let phi = Matrix::from(self.phi);
        let gain = Vector::from(self.gain);
        let c = phi.row(5).into_owned();
        phi - gain * c
    }
}

/// Ackermann's formula for the current estimator: L = a(Phi) O^-1 e_n with
/// O = [C Phi; C Phi^2; ...; C Phi^n], C = e_6, a the polynomial with roots `poles`.
fn current_estimator_gain(phi: &Matrix, poles: &[f64; STATES]) -> Option<Vector> {
    let mut observability = Matrix::zeros();
    let mut power = *phi;
    for k in 0..STATES {
        observability.set_row(k, &power.row(5));
        power *= phi;
    }
    // a(Phi) = prod (Phi - p I)
    let mut polynomial = Matrix::identity();
    for &p in poles {
        polynomial *= phi - Matrix::identity() * p;
    }
    let mut last = Vector::zeros();
    last[STATES - 1] = 1.0;
    let gain = polynomial * observability.lu().solve(&last)?;
    gain.iter().all(|g| g.is_finite()).then_some(gain)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn error_poles_are_placed() {
        for &(wo, w0, h) in &[(0.15, 0.475, 0.1), (0.09, 0.35, 0.1), (0.2, 0.8, 0.5)] {
            let observer = WaveObserver::new(wo, 0.00065, w0, h).unwrap();
            let eigenvalues = observer.error_matrix().complex_eigenvalues();
            let mut expected: Vec<f64> = [wo, wo, wo, w0, w0, MEASUREMENT_LOW_PASS, MEASUREMENT_LOW_PASS]
                .iter()
                .map(|p| (-p * h).exp())
                .collect();
            expected.sort_by(f64::total_cmp);
            // Repeated poles are sensitive (a triple pole moves by ~eps^(1/3)); compare
            // the characteristic polynomial's roots through their products and sums.
            let sum: f64 = eigenvalues.iter().map(|e| e.re).sum();
            let product: f64 = eigenvalues.iter().map(|e| e.re).product();
            assert!((sum - expected.iter().sum::<f64>()).abs() < 1e-8, "{eigenvalues:?}");
            assert!((product / expected.iter().product::<f64>() - 1.0).abs() < 1e-6);
            for e in eigenvalues.iter() {
                assert!(e.norm() < 1.0);
            }
        }
    }

    /// Runs the observer on a signal: LF heading, a wave, and a rudder held.
    fn run(observer: &WaveObserver, lf: impl Fn(f64) -> f64, wave: impl Fn(f64) -> f64, rudder: f64, until: f64, h: f64) -> [f64; STATES] {
        let mut x = [0.0; STATES];
        let mut q = [0.0; 2];
        for k in 0..(until / h) as usize {
            let t = k as f64 * h;
            let predicted = observer.predict(&x, rudder);
            x = observer.correct(&predicted, q[0]);
            q = observer.filter(&q, lf(t) + wave(t));
        }
        x
    }

    #[test]
    fn estimates_a_turning_ship_without_lag_and_ignores_the_waves() {
        let (b0, h, w0) = (0.00065, 0.1, 0.5);
        let observer = WaveObserver::new(0.15, b0, w0, h).unwrap();
        // A ship accelerating at a = f + b0 delta, plus 1 deg of waves at w0.
        let (f, delta) = (-2e-5, 0.05);
        let a = f + b0 * delta;
        let until = 600.0;
        let lf = |t: f64| 0.2 + 0.001 * t + a * t * t / 2.0;
        let wave = |t: f64| 0.0175 * (w0 * t).sin();
        let x = run(&observer, lf, wave, delta, until, h);
        let t = until - h; // the last measurement entered the filter at t
        // The LF heading and rate without lag (the filter is in the model); the wave
        // is at the notch, so what is left of it is small.
        assert!((x[0] - lf(t)).abs() < 0.002, "heading {} vs {}", x[0], lf(t));
        assert!((x[1] - (0.001 + a * t)).abs() < 2e-4, "rate {}", x[1]);
        assert!((x[2] - f).abs() < 5e-6, "disturbance {} vs {f}", x[2]);
    }

    /// A wave observer can be designed across the model description's ranges of
    /// observerBandwidth, controlGain, waveFrequency and samplePeriod (a grid from end
    /// to end): `WaveObserver::new` returning None, which a restored state without a
    /// wave state is allowed for (`ControllerState::check_wave_state`), is a safeguard
    /// no such parameters reach.
    #[test]
    fn an_observer_is_designed_across_the_parameter_ranges() {
        for h in [0.001, 0.01, 0.1, 0.5, 1.0, 2.0, 5.0, 10.0, 30.0, 60.0] {
            for i in 1..=100 {
                let w0 = 0.03 * f64::from(i);
                for wo in [0.0, 0.01, 0.09, 0.3, 1.0, 10.0, 100.0] {
                    for b0 in [1e-9, 0.00065, 1.0] {
                        assert!(WaveObserver::new(wo, b0, w0, h).is_some(), "wo {wo}, b0 {b0}, w0 {w0}, h {h}");
                    }
                }
            }
        }
    }
}
