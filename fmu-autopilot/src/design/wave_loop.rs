//! The loop as implemented WITH the wave filter (`wave_observer`), continuous-time and
//! linearized, around the nominal ship: what runs in a seaway when `waveFilter` is on.
//! `implemented_loop` is the same loop with the paper's 3-state LESO (calm water, or
//! the filter off); `loop_analysis` the paper's eq. 44 loop (autoTune's design model).
//!
//! The controller, with phi_d = 0 (the reference model and feed-forward are outside
//! the feedback loop):
//! - the measurement low-pass F(s) = wf^2 / (s + wf)^2 the measured heading y goes
//!   through (wf = `MEASUREMENT_LOW_PASS`): y_f = F y;
//! - the 7-state wave observer, x = (psi_LF, r_LF, f, xi1, xi2, q1, q2) of
//!   `wave_observer`, in its continuous form
//!   x' = A x + B delta + G (y_f - C x), C x = q1, B = b0 e_2,
//!   fed with the measured rudder delta (as the sampled observer is); A is the model of
//!   `wave_observer` (triple integrator of eq. 13, wave oscillator at w0 with damping
//!   `WAVE_MODEL_DAMPING`, the low-pass driven by psi_LF + xi1);
//! - the PD law of eq. 16 on the LF estimates: delta_d = -(kp psi_LF + kd r_LF + f)/b0,
//!   kp = wc^2, kd = 2 wc;
//!
//! so delta_d = G_y(s) y + G_u(s) delta with
//!     G_y = -k (sI - A + G C)^-1 G F,   G_u = -k (sI - A + G C)^-1 B,
//! k = (kp, kd, 1, 0, 0, 0, 0)/b0. Around it: the ship y = P delta,
//! P = K / (s (T s + 1)), and the servo-law actuator delta = a/(s + a) delta_d,
//! a = k1 k2 (`implemented_loop`). Broken at the rudder demand,
//!     L(jw) = -A(jw) (G_u(jw) + G_y(jw) P(jw))
//! (negative-feedback convention, closed-loop poles where 1 + L = 0): its gain margins
//! are factors on the actuator gain, as `implementedGainMargin`'s are.
//!
//! The gain G is the CONTINUOUS one that places the error poles of A - G C where the
//! sampled observer places those of its (I - L C) Phi at e^{p h}: a triple pole at -wo
//! (the steering mode's LF bandwidth), a double pole at -w0, a double pole at -wf
//! (Ackermann's formula). The sampled observer tends to this one as h -> 0; at the
//! default 0.1 s the difference is a delay of about half a sample in the filter's input
//! (the heading measured at a sample enters the filter for the next one), which, with
//! the hold and coupling delay, is what `sampling_bound` accounts for.
//!
//! The wave frequency w0 is fixed for the analysis: waveFrequency when given, else the
//! estimator's starting value `wave_frequency::INITIAL_FREQUENCY` (0.6 rad/s); an
//! online estimate moves it while the autopilot runs, and the analysis of another w0 is
//! `WaveLoop { wave_frequency, .. }.analyse()`.
//!
//! Figures: the frequency response L(jw) on a log grid (`GRID_PER_DECADE` points per
//! decade from `LOWEST_FREQUENCY` to `HIGHEST_FREQUENCY`), crossings refined by
//! bisection: gain crossovers |L| = 1, phase crossovers Im L = 0 with Re L < 0. Phase
//! margin and gain margins as `loop_analysis::loop_margins` defines them. Stability:
//! the eigenvalues of the closed loop's state matrix (ship, actuator, low-pass,
//! observer and law in one 12 x 12 matrix), not the frequency response.
//!
//! Not modelled: the sampling, the rudder limit, the tanh saturation, the seaway
//! detection (in calm water the LESO steers: `implemented_loop`), the wave-frequency
//! estimator's motion.

use nalgebra::{Complex, DMatrix, DVector};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

use crate::design::loop_analysis::{wrap_phase, LoopMargins, Margin};
use crate::sampled::wave_observer::{MEASUREMENT_LOW_PASS, STATES, WAVE_MODEL_DAMPING};

/// Frequency range and density of the sweep [rad/s].
pub const LOWEST_FREQUENCY: f64 = 1e-6;
pub const HIGHEST_FREQUENCY: f64 = 1e3;
pub const GRID_PER_DECADE: usize = 400;

/// The index of the measured filter state q1 in the observer's state.
const MEASURED: usize = 5;

/// The wave loop's numbers: nominal ship (K as the controller sees it:
/// rudderDirection times the hull's), the gains in use, the steering mode's wo and the
/// wave frequency.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct WaveLoop {
    /// K [1/s]
    pub ship_gain: f64,
    /// T [s]
    pub ship_time_constant: f64,
    /// wc [rad/s]
    pub control_bandwidth: f64,
    /// b0 [1/s^2]
    pub control_gain: f64,
    /// wo of the steering mode [rad/s]
    pub observer_bandwidth: f64,
    /// w0 [rad/s]
    pub wave_frequency: f64,
    /// k1 [rad/s]
    pub servo_rate_limit: f64,
    /// k2 [1/rad]
    pub servo_gain: f64,
}

/// What the analysis finds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WaveLoopAnalysis {
    /// The w0 analysed [rad/s].
    pub wave_frequency: f64,
    /// Broken at the rudder demand; `stable` and `largest_pole_real_part` from the
    /// closed-loop state matrix.
    pub margins: LoopMargins,
}

impl WaveLoopAnalysis {
    /// What the FMU reports with the wave filter off, or when the analysis cannot be
    /// computed numerically: every figure 0, stability false.
    pub fn not_computed() -> Self {
        Self {
            wave_frequency: 0.0,
            margins: LoopMargins {
                stable: false,
                largest_pole_real_part: 0.0,
                gain_margin: None,
                lower_gain_margin: None,
                phase_margin: Margin { value: 0.0, frequency: 0.0 },
                gain_crossovers: Vec::new(),
                phase_crossovers: Vec::new(),
            },
        }
    }
}

/// The sweep's frequencies: `GRID_PER_DECADE` a decade, log-spaced, from
/// `LOWEST_FREQUENCY` to `HIGHEST_FREQUENCY`.
pub fn frequency_grid() -> Vec<f64> {
    let decades = (HIGHEST_FREQUENCY / LOWEST_FREQUENCY).log10();
    let points = (decades * GRID_PER_DECADE as f64).ceil() as usize;
    (0..=points)
        .map(|i| LOWEST_FREQUENCY * 10f64.powf(decades * i as f64 / points as f64))
        .collect()
}

/// The observer's continuous model (A, B) of the module comment.
struct ObserverModel {
    a: DMatrix<f64>,
    b: DVector<f64>,
}

impl WaveLoop {
    /// a = k1 k2 [rad/s].
    pub fn actuator_bandwidth(&self) -> f64 {
        self.servo_rate_limit * self.servo_gain
    }

    fn observer_model(&self) -> ObserverModel {
        let (w0, wf, lambda) = (self.wave_frequency, MEASUREMENT_LOW_PASS, WAVE_MODEL_DAMPING);
        let mut a = DMatrix::zeros(STATES, STATES);
        // psi_LF' = r_LF, r_LF' = f + b0 delta, f' = 0 (eq. 13)
        a[(0, 1)] = 1.0;
        a[(1, 2)] = 1.0;
        // xi1' = xi2, xi2' = -w0^2 xi1 - 2 lambda w0 xi2
        a[(3, 4)] = 1.0;
        a[(4, 3)] = -w0 * w0;
        a[(4, 4)] = -2.0 * lambda * w0;
        // q1' = q2, q2' = -wf^2 q1 - 2 wf q2 + wf^2 (psi_LF + xi1)
        a[(5, 6)] = 1.0;
        a[(6, 5)] = -wf * wf;
        a[(6, 6)] = -2.0 * wf;
        a[(6, 0)] = wf * wf;
        a[(6, 3)] = wf * wf;
        let mut b = DVector::zeros(STATES);
        b[1] = self.control_gain;
        ObserverModel { a, b }
    }

    /// The continuous observer gain G: the error poles of A - G C at -wo (triple), -w0
    /// (double), -wf (double), by Ackermann's formula G = a(A) O^-1 e_7 with
    /// O = [C; C A; ...; C A^6]. `None` if the model is not observable.
    pub fn observer_gain(&self) -> Option<DVector<f64>> {
        let a = self.observer_model().a;
        let (wo, w0, wf) = (self.observer_bandwidth, self.wave_frequency, MEASUREMENT_LOW_PASS);
        let mut observability = DMatrix::<f64>::zeros(STATES, STATES);
        let mut power = DMatrix::<f64>::identity(STATES, STATES);
        for k in 0..STATES {
            observability.set_row(k, &power.row(MEASURED));
            power = &power * &a;
        }
        let mut polynomial = DMatrix::<f64>::identity(STATES, STATES);
        for p in [wo, wo, wo, w0, w0, wf, wf] {
            polynomial *= &a + DMatrix::identity(STATES, STATES) * p;
        }
        let mut last = DVector::<f64>::zeros(STATES);
        last[STATES - 1] = 1.0;
        let gain: DVector<f64> = polynomial * observability.lu().solve(&last)?;
        gain.iter().all(|g| g.is_finite()).then_some(gain)
    }

    /// The law's row k = (kp, kd, 1, 0, 0, 0, 0)/b0 (eq. 16): delta_d = -k x.
    fn law(&self) -> DVector<f64> {
        let wc = self.control_bandwidth;
        let mut k = DVector::zeros(STATES);
        k[0] = wc * wc / self.control_gain;
        k[1] = 2.0 * wc / self.control_gain;
        k[2] = 1.0 / self.control_gain;
        k
    }

    /// (G_y(jw), G_u(jw)) of the module comment, G_y with the measurement low-pass;
    /// `None` where (jw I - A + G C) is singular.
    pub fn controller_at(&self, gain: &DVector<f64>, w: f64) -> Option<(Complex<f64>, Complex<f64>)> {
        let model = self.observer_model();
        let s = Complex::new(0.0, w);
        let mut error = model.a.clone();
        for i in 0..STATES {
            error[(i, MEASURED)] -= gain[i];
        }
        let m = DMatrix::<Complex<f64>>::identity(STATES, STATES) * s - error.map(Complex::from);
        let lu = m.lu();
        let k = self.law();
        let through = |input: &DVector<f64>| -> Option<Complex<f64>> {
            let x = lu.solve(&input.map(Complex::from))?;
            Some(-(0..STATES).map(|i| x[i] * k[i]).sum::<Complex<f64>>())
        };
        let wf = MEASUREMENT_LOW_PASS;
        let low_pass = Complex::from(wf * wf) / ((s + wf) * (s + wf));
        Some((through(gain)? * low_pass, through(&model.b)?))
    }

    /// L(jw) = -A(jw) (G_u + G_y P), broken at the rudder demand.
    pub fn open_loop_at(&self, gain: &DVector<f64>, w: f64) -> Option<Complex<f64>> {
        let (g_y, g_u) = self.controller_at(gain, w)?;
        let s = Complex::new(0.0, w);
        let a = self.actuator_bandwidth();
        let ship = Complex::from(self.ship_gain) / (s * (s * self.ship_time_constant + 1.0));
        let actuator = Complex::from(a) / (s + a);
        let l = -actuator * (g_u + g_y * ship);
        (l.re.is_finite() && l.im.is_finite()).then_some(l)
    }

    /// The closed loop's state matrix: x = (r, psi, delta, q1, q2 (the computed
    /// low-pass), the observer's 7 states), ship T r' = K delta - r, psi' = r;
    /// actuator delta' = a (delta_d - delta).
    pub fn closed_loop_matrix(&self, gain: &DVector<f64>) -> DMatrix<f64> {
        let (k, t, a) = (self.ship_gain, self.ship_time_constant, self.actuator_bandwidth());
        let wf = MEASUREMENT_LOW_PASS;
        let model = self.observer_model();
        let law = self.law();
        const X: usize = 5; // the observer's first state
        let mut m = DMatrix::zeros(X + STATES, X + STATES);
        m[(0, 0)] = -1.0 / t;
        m[(0, 2)] = k / t;
        m[(1, 0)] = 1.0;
        m[(2, 2)] = -a;
        for j in 0..STATES {
            m[(2, X + j)] = -a * law[j];
        }
        m[(3, 4)] = 1.0;
        m[(4, 3)] = -wf * wf;
        m[(4, 4)] = -2.0 * wf;
        m[(4, 1)] = wf * wf;
        for i in 0..STATES {
            for j in 0..STATES {
                m[(X + i, X + j)] = model.a[(i, j)];
            }
            m[(X + i, X + MEASURED)] -= gain[i];
            m[(X + i, 3)] += gain[i];
            m[(X + i, 2)] += model.b[i];
        }
        m
    }

    /// The rules the numbers must keep for the analysis to mean anything.
    pub fn check(&self) -> Result<(), String> {
        let values = [
            ("ship time constant", self.ship_time_constant),
            ("control bandwidth", self.control_bandwidth),
            ("control gain", self.control_gain),
            ("observer bandwidth", self.observer_bandwidth),
            ("wave frequency", self.wave_frequency),
            ("servo rate limit", self.servo_rate_limit),
            ("servo gain", self.servo_gain),
        ];
        if !(self.ship_gain.is_finite() && self.ship_gain != 0.0) {
            return Err(format!("wave loop analysis: ship gain must be finite and non-zero, got {}", self.ship_gain));
        }
        for (name, value) in values {
            if !(value.is_finite() && value > 0.0) {
                return Err(format!("wave loop analysis: {name} must be finite and > 0, got {value}"));
            }
        }
        Ok(())
    }

    /// Margins, crossovers, poles and stability (see the module comment).
    pub fn analyse(&self) -> Result<WaveLoopAnalysis, String> {
        self.check()?;
        let gain = self
            .observer_gain()
            .ok_or("wave loop analysis: the observer's poles cannot be placed")?;
        let l = |w: f64| {
            self.open_loop_at(&gain, w)
                .ok_or_else(|| format!("wave loop analysis: L(jw) not computable at {w} rad/s"))
        };
        let grid = frequency_grid();
        let points = grid.len() - 1;
        let values = grid.iter().map(|&w| l(w)).collect::<Result<Vec<_>, _>>()?;
        // Sign changes of g(L) between grid points, refined by bisection.
        let crossings = |g: &dyn Fn(Complex<f64>) -> f64| -> Result<Vec<f64>, String> {
            let mut found = Vec::new();
            for i in 0..points {
                let (g_lo, g_hi) = (g(values[i]), g(values[i + 1]));
                if (g_lo > 0.0) == (g_hi > 0.0) {
                    continue;
                }
                let (mut lo, mut hi) = (grid[i], grid[i + 1]);
                for _ in 0..60 {
                    let mid = (lo * hi).sqrt();
                    if (g(l(mid)?) > 0.0) == (g_lo > 0.0) {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                found.push((lo * hi).sqrt());
            }
            Ok(found)
        };
        let gain_crossovers = crossings(&|l| l.norm() - 1.0)?;
        let phase_crossovers: Vec<f64> = crossings(&|l| l.im)?
            .into_iter()
            .map(|w| l(w).map(|lw| (w, lw)))
            .collect::<Result<Vec<_>, _>>()?
            .into_iter()
            .filter(|(_, lw)| lw.re < 0.0)
            .map(|(w, _)| w)
            .collect();
        let phase_margin = gain_crossovers
            .iter()
            .map(|&w| l(w).map(|lw| Margin { value: wrap_phase(lw.arg() + PI), frequency: w }))
            .collect::<Result<Vec<_>, _>>()?
            .into_iter()
            .min_by(|a, b| a.value.total_cmp(&b.value))
            .ok_or("wave loop analysis: |L| never crosses 1")?;

        let poles = self.closed_loop_matrix(&gain).complex_eigenvalues();
        let largest_pole_real_part = poles.iter().map(|p| p.re).fold(f64::NEG_INFINITY, f64::max);
        if !largest_pole_real_part.is_finite() {
            return Err("wave loop analysis: the closed-loop poles are not finite".into());
        }
        let stable = largest_pole_real_part < 0.0;
        let factors = phase_crossovers
            .iter()
            .map(|&w| l(w).map(|lw| Margin { value: 1.0 / lw.norm(), frequency: w }))
            .collect::<Result<Vec<_>, _>>()?;
        let (gain_margin, lower_gain_margin) = if stable {
            (
                factors.iter().copied().filter(|m| m.value > 1.0).min_by(|a, b| a.value.total_cmp(&b.value)),
                factors.iter().copied().filter(|m| m.value < 1.0).max_by(|a, b| a.value.total_cmp(&b.value)),
            )
        } else {
            (None, None)
        };
        Ok(WaveLoopAnalysis {
            wave_frequency: self.wave_frequency,
            margins: LoopMargins {
                stable,
                largest_pole_real_part,
                gain_margin,
                lower_gain_margin,
                phase_margin,
                gain_crossovers,
                phase_crossovers,
            },
        })
    }
}

#[cfg(test)]
pub(crate) mod tests;
