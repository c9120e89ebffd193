//! Linear extended state observer (LESO) of the paper's eqs. 14-15, in the exact
//! sampled-data "current estimator" form of Miklosovic, Radke and Gao (ACC 2006).
//!
//! The controller's model of the ship (eq. 13) is a triple integrator with the total
//! disturbance f as the third state:
//!     z1' = z2,  z2' = z3 + b0 delta,  z3' = 0   (z1 heading, z2 yaw rate, z3 = f)
//! Each sample first predicts with the exact zero-order-hold discretization of that
//! model (rudder held at the angle measured at the previous sample), then corrects with
//! the heading measured now:
//!     zbar_k = Phi z_{k-1} + Gamma delta_{k-1}
//!     z_k    = zbar_k + L (phi_k - zbar1_k)
//! L puts the three poles of the estimation error e_k = (I - L C) Phi e_{k-1} at
//! beta = exp(-wo h), the exact image of the continuous triple pole at -wo of eq. 15
//! (l1 = 3 wo, l2 = 3 wo^2, l3 = wo^3). The error dynamics are stable for every
//! wo h > 0, and for small h the observer tends to the continuous one of eq. 14.
//!
//! The rudder fed to the observer is the measured actual angle, not the command: the
//! estimate of f stays right while the steering gear saturates or rate-limits, so the
//! loop needs no separate anti-windup.

use serde::{Deserialize, Serialize};

use crate::zoh::zero_order_hold;

/// The continuous observer gains of eq. 15, l1 = 3 wo, l2 = 3 wo^2, l3 = wo^3
/// (all three poles of the observer error at -wo).
pub fn continuous_gains(observer_bandwidth: f64) -> [f64; 3] {
    let wo = observer_bandwidth;
    [3.0 * wo, 3.0 * wo * wo, wo * wo * wo]
}

/// The discrete LESO for one observer bandwidth, control gain and sample period.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DiscreteObserver {
    /// e^{A h} of the triple integrator.
    phi: [[f64; 3]; 3],
    /// Input column of the rudder, b0 (int_0^h e^{A s} ds) [0, 1, 0]^T.
    gamma: [f64; 3],
    /// Current-estimator gain L.
    gain: [f64; 3],
}

impl DiscreteObserver {
    pub fn new(observer_bandwidth: f64, control_gain: f64, sample_period: f64) -> Self {
        let a = [[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, 0.0]];
        let b = [0.0, control_gain, 0.0];
        let (phi, gamma) = zero_order_hold(&a, &b, sample_period);
        Self {
            phi,
            gamma,
            gain: current_estimator_gain(observer_bandwidth, sample_period),
        }
    }

    /// Time update over one sample period with the rudder angle held (eq. 13, f const.).
    pub fn predict(&self, z: &[f64; 3], rudder: f64) -> [f64; 3] {
        let mut predicted = [0.0; 3];
        for (i, row) in self.phi.iter().enumerate() {
            predicted[i] = row[0] * z[0] + row[1] * z[1] + row[2] * z[2] + self.gamma[i] * rudder;
        }
        predicted
    }

    /// Measurement update with the heading measured now, already unwrapped to be
    /// continuous with `predicted[0]`.
    pub fn correct(&self, predicted: &[f64; 3], heading: f64) -> [f64; 3] {
        let innovation = heading - predicted[0];
        [
            predicted[0] + self.gain[0] * innovation,
            predicted[1] + self.gain[1] * innovation,
            predicted[2] + self.gain[2] * innovation,
        ]
    }

    #[cfg(test)]
    pub(crate) fn error_matrix(&self) -> [[f64; 3]; 3] {
        // (I - L C) Phi with C = [1, 0, 0].
        let mut m = self.phi;
        for (i, row) in m.iter_mut().enumerate() {
            for (j, entry) in row.iter_mut().enumerate() {
                *entry -= self.gain[i] * self.phi[0][j];
            }
        }
        m
    }
}

/// L of the current estimator with a triple pole at beta = exp(-wo h) (Miklosovic,
/// Radke, Gao 2006): l1 = 1 - beta^3, l2 = (3/2)(1 - beta)^2 (1 + beta) / h,
/// l3 = (1 - beta)^3 / h^2. Written with expm1 so that small wo h loses no digits.
fn current_estimator_gain(observer_bandwidth: f64, sample_period: f64) -> [f64; 3] {
    let x = observer_bandwidth * sample_period;
    let h = sample_period;
    let one_minus_beta = -(-x).exp_m1();
    let beta = 1.0 - one_minus_beta;
    [
        -(-3.0 * x).exp_m1(),
        1.5 * one_minus_beta * one_minus_beta * (1.0 + beta) / h,
        one_minus_beta.powi(3) / (h * h),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Coefficients (c2, c1, c0) of det(zI - M) = z^3 + c2 z^2 + c1 z + c0.
    fn characteristic_polynomial(m: &[[f64; 3]; 3]) -> [f64; 3] {
        let trace = m[0][0] + m[1][1] + m[2][2];
        let minors = m[0][0] * m[1][1] - m[0][1] * m[1][0] + m[0][0] * m[2][2] - m[0][2] * m[2][0]
            + m[1][1] * m[2][2]
            - m[1][2] * m[2][1];
        let det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
        [-trace, minors, -det]
    }

    #[test]
    fn error_poles_are_the_exact_image_of_minus_wo() {
        for &(wo, h) in &[(0.3, 0.1), (0.3, 1.0), (0.3, 10.0), (30.0, 0.1), (2.0, 5.0)] {
            let observer = DiscreteObserver::new(wo, 0.00065, h);
            let c = characteristic_polynomial(&observer.error_matrix());
            let beta = (-wo * h).exp();
            let expected = [-3.0 * beta, 3.0 * beta * beta, -beta.powi(3)];
            for i in 0..3 {
                assert!(
                    (c[i] - expected[i]).abs() < 1e-12,
                    "wo = {wo}, h = {h}: {c:?} vs {expected:?}"
                );
            }
        }
    }

    /// Exact samples of phi'' = f + b0 delta with f and delta constant.
    fn triple_integrator(t: f64, phi0: f64, r0: f64, acceleration: f64) -> [f64; 2] {
        [
            phi0 + r0 * t + acceleration * t * t / 2.0,
            r0 + acceleration * t,
        ]
    }

    #[test]
    fn stable_and_convergent_for_wo_h_three() {
        let (wo, b0, h) = (0.3, 0.00065, 10.0); // wo h = 3: forward Euler would diverge
        let observer = DiscreteObserver::new(wo, b0, h);
        let (f, delta, phi0, r0) = (2e-4, 0.1, 1.0, 0.01);
        let mut z = [0.0, 0.0, 0.0];
        let mut worst_late_error: f64 = 0.0;
        for k in 1..=30 {
            let t = k as f64 * h;
            let truth = triple_integrator(t, phi0, r0, f + b0 * delta);
            z = observer.correct(&observer.predict(&z, delta), truth[0]);
            if k > 20 {
                worst_late_error = worst_late_error
                    .max((z[0] - truth[0]).abs())
                    .max((z[1] - truth[1]).abs() * h)
                    .max((z[2] - f).abs() * h * h);
            }
            assert!(
                z.iter().all(|x| x.is_finite() && x.abs() < 1e3),
                "diverges at k = {k}"
            );
        }
        assert!(
            worst_late_error < 1e-9,
            "error after 20 samples: {worst_late_error}"
        );
    }

    /// The continuous LESO of eq. 14 integrated with RK4 on a fine grid, driven by a
    /// known heading and rudder signal.
    fn continuous_observer(
        wo: f64,
        b0: f64,
        z0: [f64; 3],
        heading: impl Fn(f64) -> f64,
        rudder: impl Fn(f64) -> f64,
        until: f64,
        dt: f64,
    ) -> Vec<(f64, [f64; 3])> {
        let l = continuous_gains(wo);
        let f = |t: f64, z: &[f64; 3]| {
            let e = z[0] - heading(t);
            [z[1] - l[0] * e, z[2] - l[1] * e + b0 * rudder(t), -l[2] * e]
        };
        let add = |z: &[f64; 3], k: &[f64; 3], c: f64| {
            [z[0] + c * k[0], z[1] + c * k[1], z[2] + c * k[2]]
        };
        let steps = (until / dt).round() as usize;
        let mut z = z0;
        let mut out = vec![(0.0, z)];
        for n in 0..steps {
            let t = n as f64 * dt;
            let k1 = f(t, &z);
            let k2 = f(t + dt / 2.0, &add(&z, &k1, dt / 2.0));
            let k3 = f(t + dt / 2.0, &add(&z, &k2, dt / 2.0));
            let k4 = f(t + dt, &add(&z, &k3, dt));
            for i in 0..3 {
                z[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
            out.push(((n + 1) as f64 * dt, z));
        }
        out
    }

    /// Largest difference (scaled per state) between the discrete observer with period
    /// h and the continuous one, over 0..until.
    fn deviation_from_continuous(h: f64) -> [f64; 3] {
        let (wo, b0) = (0.3, 0.00065);
        let heading = |t: f64| 0.5 * (0.05 * t).sin() + 0.01 * t;
        let rudder = |t: f64| 0.1 * (0.02 * t).cos();
        let until = 100.0;
        let dt = 0.001;
        let z0 = [heading(0.0), 0.0, 0.0];
        let reference = continuous_observer(wo, b0, z0, heading, rudder, until, dt);
        let observer = DiscreteObserver::new(wo, b0, h);
        let per_sample = (h / dt).round() as usize;
        let mut z = z0;
        let mut worst = [0.0_f64; 3];
        for k in 1..=((until / h).round() as usize) {
            let t_previous = (k - 1) as f64 * h;
            z = observer.correct(
                &observer.predict(&z, rudder(t_previous)),
                heading(k as f64 * h),
            );
            let (t, zc) = reference[k * per_sample];
            assert!((t - k as f64 * h).abs() < 1e-9);
            for i in 0..3 {
                worst[i] = worst[i].max((z[i] - zc[i]).abs());
            }
        }
        worst
    }

    #[test]
    fn matches_the_continuous_observer_for_small_sample_periods() {
        // Signal scales: heading ~1 rad, yaw rate ~0.035 rad/s, z3 ~ phi'' - b0 delta ~ 1.3e-3.
        let fine = deviation_from_continuous(0.01);
        let coarse = deviation_from_continuous(0.05);
        // About 1e-4 of each state's scale at h = 0.01 ...
        assert!(
            fine[0] < 2e-4 && fine[1] < 5e-5 && fine[2] < 5e-6,
            "h = 0.01: {fine:?}"
        );
        // ... and first-order convergence towards the continuous observer as h -> 0.
        for i in 0..3 {
            let ratio = coarse[i] / fine[i];
            assert!(
                (4.0..6.0).contains(&ratio),
                "state {i}: {coarse:?} vs {fine:?}"
            );
        }
    }
}
