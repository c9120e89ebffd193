//! The wave filter: a notch at the wave peak (encounter) frequency w in series with a
//! second-order low-pass (Fossen, Handbook, wave filtering by cascaded notch and low-pass),
//!     h(s) = h_n(s) h_lp(s),
//!     h_n(s)  = (s^2 + 2 zeta_n w s + w^2) / (s^2 + 2 w s + w^2),   |h_n(jw)| = zeta_n,
//!     h_lp(s) = wf^2 / (s^2 + 2 zeta_f wf s + wf^2),
//! applied to the heading error e = psi - psi_d. Its DC gain is 1, and it gives both the
//! filtered error e_f and its derivative e_f' (the low-pass states), so the PID law needs
//! no differentiation of the measurement.
//!
//! State x = (x_n1, x_n2, e_f, e_f'), the notch in controllable canonical form
//! (x_n1'' + 2 w x_n1' + w^2 x_n1 = e, output y_n = e + 2 (zeta_n - 1) w x_n1') feeding
//! the low-pass:
//!     x' = A x + B e,
//!     A = [[0, 1, 0, 0], [-w^2, -2 w, 0, 0], [0, 0, 0, 1],
//!          [0, 2 (zeta_n - 1) w wf^2, -wf^2, -2 zeta_f wf]],   B = [0, 1, 0, wf^2].
//!
//! Discretization: exact for a first-order (triangle) hold, i.e. for the measured error
//! interpolated linearly between samples:
//!     x_k = Phi x_{k-1} + Gamma0 e_{k-1} + Gamma1 (e_k - e_{k-1}),
//! Phi = e^{A h}, Gamma0 = int_0^h e^{A s} ds B, Gamma1 = (1/h) int_0^h e^{A (h - s)} s ds B,
//! read off one matrix exponential of [[A h, B h, 0], [0, 0, 1], [0, 0, 0]] (Van Loan
//! 1978). Unlike a zero-order hold it adds no half-sample delay and uses the measurement
//! of the present sample; unlike Tustin it needs no prewarping: the notch stays at w and
//! its depth at zeta_n to within (w h)^2 / 12 of the continuous filter (0.02 % at
//! w = 0.5 rad/s, h = 0.1 s; unit-tested), and any h is stable.

use heading_control::zoh::SquareMatrix;
use serde::{Deserialize, Serialize};

/// The continuous filter's parameters.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct WaveFilterDesign {
    /// w [rad/s], > 0
    pub notch_frequency: f64,
    /// zeta_n in [0, 1]
    pub notch_damping: f64,
    /// wf [rad/s], > 0
    pub low_pass_frequency: f64,
    /// zeta_f, > 0
    pub low_pass_damping: f64,
}

impl WaveFilterDesign {
    /// (A, B) of the continuous filter in the state of the module comment.
    pub fn continuous(&self) -> ([[f64; 4]; 4], [f64; 4]) {
        let (w, zn) = (self.notch_frequency, self.notch_damping);
        let (wf, zf) = (self.low_pass_frequency, self.low_pass_damping);
        let a = [
            [0.0, 1.0, 0.0, 0.0],
            [-w * w, -2.0 * w, 0.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
            [
                0.0,
                2.0 * (zn - 1.0) * w * wf * wf,
                -wf * wf,
                -2.0 * zf * wf,
            ],
        ];
        (a, [0.0, 1.0, 0.0, wf * wf])
    }

    /// The state at rest for a constant input `value` (e_f = value, everything still).
    pub fn at_rest(&self, value: f64) -> [f64; 4] {
        let w = self.notch_frequency;
        [value / (w * w), 0.0, value, 0.0]
    }
}

/// The discretized filter for one design and sample period.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WaveFilter {
    design: WaveFilterDesign,
    phi: [[f64; 4]; 4],
    gamma0: [f64; 4],
    gamma1: [f64; 4],
}

impl WaveFilter {
    pub fn new(design: WaveFilterDesign, sample_period: f64) -> Self {
        let (a, b) = design.continuous();
        let h = sample_period;
        let mut augmented = SquareMatrix::zeros(6);
        for (i, (row, b_i)) in a.iter().zip(&b).enumerate() {
            for (j, a_ij) in row.iter().enumerate() {
                augmented.set(i, j, a_ij * h);
            }
            augmented.set(i, 4, b_i * h);
        }
        augmented.set(4, 5, 1.0);
        let e = augmented.exponential();
        let mut phi = [[0.0; 4]; 4];
        let (mut gamma0, mut gamma1) = ([0.0; 4], [0.0; 4]);
        for (i, row) in phi.iter_mut().enumerate() {
            for (j, phi_ij) in row.iter_mut().enumerate() {
                *phi_ij = e.get(i, j);
            }
            gamma0[i] = e.get(i, 4);
            gamma1[i] = e.get(i, 5);
        }
        Self {
            design,
            phi,
            gamma0,
            gamma1,
        }
    }

    pub fn design(&self) -> &WaveFilterDesign {
        &self.design
    }

    /// The state one sample later, for the input `previous` at the last sample and
    /// `input` now (linear in between).
    pub fn advance(&self, x: &[f64; 4], previous: f64, input: f64) -> [f64; 4] {
        let step = input - previous;
        let mut next = [0.0; 4];
        for (i, next_i) in next.iter_mut().enumerate() {
            *next_i = self.gamma0[i] * previous
                + self.gamma1[i] * step
                + (0..4).map(|j| self.phi[i][j] * x[j]).sum::<f64>();
        }
        next
    }

    /// (e_f, e_f') of a state.
    pub fn output(x: &[f64; 4]) -> (f64, f64) {
        (x[2], x[3])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn default_design() -> WaveFilterDesign {
        WaveFilterDesign {
            notch_frequency: 0.5,
            notch_damping: 0.1,
            low_pass_frequency: 0.12,
            low_pass_damping: std::f64::consts::FRAC_1_SQRT_2,
        }
    }

    /// |h(j w)| and arg h(j w) of the continuous filter, from its transfer function.
    fn continuous_response(d: &WaveFilterDesign, w: f64) -> (f64, f64) {
        let (wn, zn, wf, zf) = (
            d.notch_frequency,
            d.notch_damping,
            d.low_pass_frequency,
            d.low_pass_damping,
        );
        // (re, im) of a second-order polynomial s^2 + 2 z c s + c^2 at s = j w.
        let poly = |z: f64, c: f64| (c * c - w * w, 2.0 * z * c * w);
        let (nr, ni) = poly(zn, wn);
        let (dr, di) = poly(1.0, wn);
        let (lr, li) = poly(zf, wf);
        let magnitude = (nr.hypot(ni) / dr.hypot(di)) * wf * wf / lr.hypot(li);
        let phase = ni.atan2(nr) - di.atan2(dr) - li.atan2(lr);
        (magnitude, phase)
    }

    /// Gain and phase of the discrete filter for a sinusoid of frequency `w`, measured:
    /// run it until the transients are gone, then fit a sin + b cos to e_f over whole
    /// periods.
    fn measured_response(filter: &WaveFilter, h: f64, w: f64) -> (f64, f64) {
        let settle = 60.0 / (0.12 * 0.7 * 0.7) + 20.0 / w;
        let periods = (200.0 * w / std::f64::consts::TAU).ceil().max(3.0);
        let fit_time = periods * std::f64::consts::TAU / w;
        let n_settle = (settle / h).ceil() as usize;
        let n_fit = (fit_time / h).round() as usize;
        let mut x = [0.0; 4];
        let mut previous = 0.0;
        let (mut ss, mut sc, mut cc, mut ys, mut yc) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for k in 1..=(n_settle + n_fit) {
            let t = k as f64 * h;
            let input = (w * t).sin();
            x = filter.advance(&x, previous, input);
            previous = input;
            if k > n_settle {
                let (s, c) = (w * t).sin_cos();
                let y = WaveFilter::output(&x).0;
                ss += s * s;
                sc += s * c;
                cc += c * c;
                ys += y * s;
                yc += y * c;
            }
        }
        // Least squares y = a sin + b cos.
        let det = ss * cc - sc * sc;
        let a = (ys * cc - yc * sc) / det;
        let b = (yc * ss - ys * sc) / det;
        (a.hypot(b), b.atan2(a))
    }

    #[test]
    fn the_notch_attenuates_the_wave_peak_by_zeta_n() {
        let d = default_design();
        for &w in &[0.35, 0.5, 0.8] {
            let design = WaveFilterDesign {
                notch_frequency: w,
                ..d
            };
            let filter = WaveFilter::new(design, 0.1);
            let (gain, _) = measured_response(&filter, 0.1, w);
            let (continuous, _) = continuous_response(&design, w);
            // |h(jw)| = zeta_n |h_lp(jw)|: -20 dB of the notch on top of the low-pass.
            let lp =
                0.12 * 0.12 / ((0.12f64 * 0.12 - w * w).hypot(2.0 * d.low_pass_damping * 0.12 * w));
            assert!((continuous - 0.1 * lp).abs() < 1e-12);
            // What the linear interpolation of a sampled sinusoid loses, (w h)^2 / 12,
            // and nothing more.
            let interpolation = (w * 0.1) * (w * 0.1) / 12.0;
            assert!(
                (gain / continuous - 1.0).abs() < 1.1 * interpolation + 1e-6,
                "w {w}: {gain} vs {continuous}"
            );
            // The wave motion is cut to 1.2 % (-38 dB) or less at the peak.
            assert!(gain < 0.012, "w {w}: {gain}");
        }
        // The notch alone, without the low-pass' help: with a very fast low-pass the
        // gain at w is zeta_n.
        let notch_only = WaveFilterDesign {
            low_pass_frequency: 50.0,
            ..d
        };
        let (gain, _) = measured_response(&WaveFilter::new(notch_only, 0.01), 0.01, 0.5);
        assert!((gain - 0.1).abs() < 2e-3, "{gain}");
    }

    #[test]
    fn the_pass_band_below_0_03_rad_s_is_kept() {
        let d = default_design();
        let filter = WaveFilter::new(d, 0.1);
        for &w in &[0.005, 0.01, 0.02, 0.03] {
            let (gain, phase) = measured_response(&filter, 0.1, w);
            let (continuous, continuous_phase) = continuous_response(&d, w);
            assert!(gain > 0.99 && gain < 1.001, "w {w}: gain {gain}");
            assert!(
                (gain - continuous).abs() < 1e-3,
                "w {w}: {gain} vs {continuous}"
            );
            // The price: phase lag, 27 deg at 0.03 rad/s (21 deg of it the low-pass'),
            // which the PID's phase margin pays.
            assert!(
                (phase - continuous_phase).abs() < 0.2_f64.to_radians(),
                "w {w}"
            );
        }
        let (_, lag) = continuous_response(&d, 0.03);
        assert!(
            (-lag.to_degrees() - 26.84).abs() < 0.01,
            "{}",
            lag.to_degrees()
        );
    }

    /// Classical RK4 of the continuous filter over one sample period, the input linear
    /// from `u0` to `u1`.
    fn rk4_linear_input(
        d: &WaveFilterDesign,
        x: [f64; 4],
        u0: f64,
        u1: f64,
        h: f64,
        steps: usize,
    ) -> [f64; 4] {
        let (a, b) = d.continuous();
        let f = |x: &[f64; 4], u: f64| {
            let mut dx = [0.0; 4];
            for i in 0..4 {
                dx[i] = b[i] * u + (0..4).map(|j| a[i][j] * x[j]).sum::<f64>();
            }
            dx
        };
        let along = |x: &[f64; 4], k: &[f64; 4], c: f64| {
            let mut y = *x;
            for i in 0..4 {
                y[i] += c * k[i];
            }
            y
        };
        let dt = h / steps as f64;
        let u = |s: f64| u0 + (u1 - u0) * s / h;
        let mut x = x;
        for n in 0..steps {
            let s = n as f64 * dt;
            let k1 = f(&x, u(s));
            let k2 = f(&along(&x, &k1, dt / 2.0), u(s + dt / 2.0));
            let k3 = f(&along(&x, &k2, dt / 2.0), u(s + dt / 2.0));
            let k4 = f(&along(&x, &k3, dt), u(s + dt));
            for i in 0..4 {
                x[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
        }
        x
    }

    #[test]
    fn the_discrete_filter_is_exact_for_a_linearly_interpolated_input() {
        // Against a fine integration of the continuous filter fed with the same samples
        // joined by straight lines, for small to large sample periods.
        for &(h, d) in &[
            (0.1, default_design()),
            (1.0, default_design()),
            (
                5.0,
                WaveFilterDesign {
                    notch_frequency: 0.8,
                    notch_damping: 0.0,
                    low_pass_frequency: 0.3,
                    low_pass_damping: 1.0,
                },
            ),
        ] {
            let filter = WaveFilter::new(d, h);
            let mut seed = 12345u64;
            let mut random = || {
                seed = seed
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
            };
            let (mut discrete, mut continuous) = ([0.0; 4], [0.0; 4]);
            let mut previous = 0.0;
            for k in 0..200 {
                let input = 0.1 * random() + 0.02 * (0.05 * k as f64 * h).sin();
                discrete = filter.advance(&discrete, previous, input);
                continuous = rk4_linear_input(&d, continuous, previous, input, h, 400);
                previous = input;
                for i in 0..4 {
                    assert!(
                        (discrete[i] - continuous[i]).abs() < 1e-11,
                        "h {h}, k {k}, x[{i}]"
                    );
                }
            }
        }
    }

    #[test]
    fn dc_gain_is_one_and_rest_is_rest() {
        let d = default_design();
        let filter = WaveFilter::new(d, 0.1);
        let x = d.at_rest(0.3);
        let next = filter.advance(&x, 0.3, 0.3);
        for i in 0..4 {
            assert!((next[i] - x[i]).abs() < 1e-14, "x[{i}]");
        }
        assert_eq!(WaveFilter::output(&x), (0.3, 0.0));
        // A step settles at the step.
        let mut x = [0.0; 4];
        let mut previous = 0.0;
        for _ in 0..20_000 {
            x = filter.advance(&x, previous, 1.0);
            previous = 1.0;
        }
        let (y, rate) = WaveFilter::output(&x);
        assert!((y - 1.0).abs() < 1e-9 && rate.abs() < 1e-10, "{y} {rate}");
    }

    #[test]
    fn the_derivative_state_is_the_derivative_of_the_output() {
        let filter = WaveFilter::new(default_design(), 0.01);
        let mut x = [0.0; 4];
        let mut previous = 0.0;
        for k in 1..20_000 {
            let input = (0.04 * k as f64 * 0.01).sin() + if k > 5000 { 0.2 } else { 0.0 };
            let next = filter.advance(&x, previous, input);
            let central = (next[2] - x[2]) / 0.01;
            let mean = (next[3] + x[3]) / 2.0;
            assert!((central - mean).abs() < 1e-5, "k {k}: {central} vs {mean}");
            x = next;
            previous = input;
        }
    }
}
