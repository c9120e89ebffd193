//! The paper's frequency analysis (section 4): the LADRC as a linear 2-DOF loop around
//! the nominal ship, its closed-loop bandwidth, stability margins and poles, and the
//! control-bandwidth bound of eq. 29 (section 3.2).
//!
//! This is the paper's eq. 44 loop: the observer is fed with the controller output u
//! (= delta_d) and the actuator is the steering machine lag 1/(T_E s + 1). It is the
//! design model autoTune uses (the conservative one). The loop the autopilot runs
//! differs (observer fed with the measured rudder, servo-law actuator): that one is
//! analysed in `implemented_loop`, with the same machinery (`loop_margins`).
//!
//! Feedback part of the controller (eq. 40 with the two misprints corrected, see
//! PAPER-NOTES section 4; it is eq. 35 over the integrating form of eq. 34):
//!     C(s)  = (1/b0) (Cn2 s^2 + Cn1 s + Cn0) / (s (s^2 + Cd1 s + Cd0))
//!     Cn2 = 3 wc^2 wo + 6 wc wo^2 + wo^3,  Cn1 = 3 wc^2 wo^2 + 2 wc wo^3,  Cn0 = wc^2 wo^3
//!     Cd1 = 2 wc + 3 wo,                   Cd0 = wc^2 + 3 wo^2 + 6 wc wo
//! Plant with steering machine (eq. 36): Gp(s) = K / ((T_E s + 1)(T s + 1) s).
//! Open loop (eq. 44) L = C Gp = N/D; complementary sensitivity (eqs. 38, 43) L/(1+L);
//! closed-loop poles: the roots of N + D.
//!
//! Every crossing is a root of a polynomial in w^2 (see `polynomial`):
//! - gain crossover, |L(jw)| = 1:           |N(jw)|^2 - |D(jw)|^2 = 0
//! - phase crossover, L(jw) real negative:  Im N(jw) conj D(jw) = 0, Re < 0
//! - -3 dB of L/(1+L):                      2 |N(jw)|^2 - |N(jw) + D(jw)|^2 = 0
//!
//! Margins, for a stable closed loop only (the margins tell how far a stable loop is
//! from instability). The loop has a double integrator (L ~ 1/s^2 at low frequency,
//! phase -180 deg), so it is conditionally stable: there is a lower phase crossover
//! where |L| > 1 (a loop gain reduced below 1/|L| there destabilizes) and an upper one
//! where |L| < 1. With g = 1/|L(j w_pc)| at each phase crossover, the loop gain may be
//! multiplied by any factor in (lower, upper), where
//!     upper gain margin = min g over g > 1 (none: the gain may grow without bound),
//!     lower gain margin = max g over g < 1 (none: the gain may fall to zero),
//! since closed-loop poles cross the imaginary axis only where k L(jw) = -1.
//! Phase margin: the smallest 180 deg + arg L(j w_gc) (wrapped to (-180, 180] deg) over
//! the gain crossovers. |L| falls from infinity (double integrator) to zero (relative
//! degree 4), so there is always a gain crossover; the phase margin is computed for an
//! unstable loop too, where it is negative or meaningless.

use nalgebra::Complex;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

use crate::design::polynomial as poly;

/// The linear loop of section 4 (the paper's eq. 44: observer fed with u, T_E lag):
/// nominal ship, steering machine and controller gains.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LoopModel {
    /// K [1/s], as the controller sees it (rudderDirection times the hull's K).
    pub ship_gain: f64,
    /// T [s]
    pub ship_time_constant: f64,
    /// T_E [s]
    pub steering_time_constant: f64,
    /// wc [rad/s]
    pub control_bandwidth: f64,
    /// wo [rad/s]
    pub observer_bandwidth: f64,
    /// b0 [1/s^2]
    pub control_gain: f64,
}

/// The coefficients of eq. 40, corrected: [Cn0, Cn1, Cn2] and [Cd0, Cd1].
pub fn controller_coefficients(wc: f64, wo: f64) -> ([f64; 3], [f64; 2]) {
    let numerator = [
        wc * wc * wo.powi(3),
        3.0 * wc * wc * wo * wo + 2.0 * wc * wo.powi(3),
        3.0 * wc * wc * wo + 6.0 * wc * wo * wo + wo.powi(3),
    ];
    let denominator = [wc * wc + 3.0 * wo * wo + 6.0 * wc * wo, 2.0 * wc + 3.0 * wo];
    (numerator, denominator)
}

/// A stability margin and the frequency where it is read.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Margin {
    /// Gain factor [1] or phase [rad].
    pub value: f64,
    /// [rad/s]
    pub frequency: f64,
}

/// What the analysis finds for one `LoopModel`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Analysis {
    /// The highest frequency where |L/(1+L)| = 1/sqrt(2) (-3 dB of its DC gain 1);
    /// above it |L/(1+L)| stays below -3 dB [rad/s].
    pub bandwidth: f64,
    /// Poles, stability and margins of the loop.
    pub margins: LoopMargins,
}

impl LoopModel {
    /// Controller C(s) = num/den (eq. 40, corrected).
    pub fn controller(&self) -> (Vec<f64>, Vec<f64>) {
        let ([n0, n1, n2], [d0, d1]) =
            controller_coefficients(self.control_bandwidth, self.observer_bandwidth);
        let b0 = self.control_gain;
        (vec![n0 / b0, n1 / b0, n2 / b0], vec![0.0, d0, d1, 1.0])
    }

    /// Plant Gp(s) = num/den (eq. 36).
    pub fn plant(&self) -> (Vec<f64>, Vec<f64>) {
        let lags = poly::multiply(
            &[1.0, self.steering_time_constant],
            &[1.0, self.ship_time_constant],
        );
        (vec![self.ship_gain], poly::multiply(&lags, &[0.0, 1.0]))
    }

    /// Open loop L = N/D (eq. 44), with b0 moved into D for balanced coefficients.
    pub fn open_loop(&self) -> (Vec<f64>, Vec<f64>) {
        let ([n0, n1, n2], [d0, d1]) =
            controller_coefficients(self.control_bandwidth, self.observer_bandwidth);
        let (plant_num, plant_den) = self.plant();
        let numerator = poly::multiply(&[n0, n1, n2], &plant_num);
        let controller_den = poly::scale(&[0.0, d0, d1, 1.0], self.control_gain);
        (numerator, poly::multiply(&controller_den, &plant_den))
    }

    /// L(jw).
    pub fn open_loop_at(&self, w: f64) -> Complex<f64> {
        let (n, d) = self.open_loop();
        ratio_at(&n, &d, w)
    }

    /// L/(1+L) at jw (eq. 38).
    pub fn complementary_sensitivity_at(&self, w: f64) -> Complex<f64> {
        let (n, d) = self.open_loop();
        let s = Complex::new(0.0, w);
        let n = poly::evaluate_complex(&n, s);
        n / (n + poly::evaluate_complex(&d, s))
    }

    /// The closed-loop poles, roots of N + D.
    pub fn closed_loop_poles(&self) -> Vec<Complex<f64>> {
        let (n, d) = self.open_loop();
        poly::roots(&poly::add(&n, &d))
    }

    /// The rule the model's numbers must keep for the analysis to mean anything.
    pub fn check(&self) -> Result<(), String> {
        let values = [
            ("ship gain", self.ship_gain),
            ("ship time constant", self.ship_time_constant),
            ("steering time constant", self.steering_time_constant),
            ("control bandwidth", self.control_bandwidth),
            ("observer bandwidth", self.observer_bandwidth),
            ("control gain", self.control_gain),
        ];
        for (name, value) in values {
            if name == "ship gain" && !(value.is_finite() && value != 0.0) {
                return Err(format!(
                    "loop analysis: {name} must be finite and non-zero, got {value}"
                ));
            }
            if name != "ship gain" && !(value.is_finite() && value > 0.0) {
                return Err(format!(
                    "loop analysis: {name} must be finite and > 0, got {value}"
                ));
            }
        }
        Ok(())
    }

    /// Bandwidth, poles, stability and margins (see the module comment).
    pub fn analyse(&self) -> Result<Analysis, String> {
        self.check()?;
        let (n, d) = self.open_loop();
        let n2 = poly::squared_magnitude_on_imaginary_axis(&n);
        let closed2 = poly::squared_magnitude_on_imaginary_axis(&poly::add(&n, &d));
        let bandwidth = poly::positive_sign_changes(&poly::add(
            &poly::scale(&n2, 2.0),
            &poly::scale(&closed2, -1.0),
        ))
        .into_iter()
        .map(f64::sqrt)
        .next_back()
        .ok_or("loop analysis: |L/(1+L)| never crosses -3 dB")?;
        let m = loop_margins(&n, &d)?;
        Ok(Analysis {
            bandwidth,
            margins: m,
        })
    }
}

/// Poles, stability and margins of a loop L = n/d broken at one point, whatever loop
/// it is (the paper's of eq. 44 here, the implemented one in `implemented_loop`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LoopMargins {
    /// All closed-loop poles (the roots of n + d) lie in the open left half plane.
    pub stable: bool,
    /// The largest real part of the closed-loop poles [1/s].
    pub largest_pole_real_part: f64,
    /// Upper gain margin (> 1); None when the gain may grow without bound, or when the
    /// closed loop is unstable.
    pub gain_margin: Option<Margin>,
    /// Lower gain margin (< 1); None when the gain may fall to zero, or when the closed
    /// loop is unstable.
    pub lower_gain_margin: Option<Margin>,
    /// The smallest phase margin [rad] over the gain crossovers.
    pub phase_margin: Margin,
    /// All gain crossovers [rad/s], ascending.
    pub gain_crossovers: Vec<f64>,
    /// All phase crossovers (L real negative) [rad/s], ascending.
    pub phase_crossovers: Vec<f64>,
}

/// n(jw)/d(jw).
pub fn ratio_at(n: &[f64], d: &[f64], w: f64) -> Complex<f64> {
    let s = Complex::new(0.0, w);
    poly::evaluate_complex(n, s) / poly::evaluate_complex(d, s)
}

/// Crossovers, poles and margins of L = n/d (see the module comment). L must fall
/// through |L| = 1 somewhere, as every loop here does (|L| from infinity at w -> 0 to
/// zero at w -> infinity).
pub fn loop_margins(n: &[f64], d: &[f64]) -> Result<LoopMargins, String> {
    let n2 = poly::squared_magnitude_on_imaginary_axis(n);
    let d2 = poly::squared_magnitude_on_imaginary_axis(d);
    let to_frequency = |x: f64| x.sqrt();
    let gain_crossovers: Vec<f64> =
        poly::positive_sign_changes(&poly::add(&n2, &poly::scale(&d2, -1.0)))
            .into_iter()
            .map(to_frequency)
            .collect();
    let (re, im) = poly::product_on_imaginary_axis(n, d);
    let phase_crossovers: Vec<f64> = poly::positive_sign_changes(&im)
        .into_iter()
        .filter(|x| poly::evaluate(&re, *x) < 0.0)
        .map(to_frequency)
        .collect();

    let poles = poly::roots(&poly::add(n, d));
    let largest_pole_real_part = poles.iter().map(|p| p.re).fold(f64::NEG_INFINITY, f64::max);
    let stable = largest_pole_real_part < 0.0;

    let phase_margin = gain_crossovers
        .iter()
        .map(|&w| Margin {
            value: wrap_phase(ratio_at(n, d, w).arg() + PI),
            frequency: w,
        })
        .min_by(|a, b| a.value.total_cmp(&b.value))
        .ok_or("loop analysis: |L| never crosses 1")?;

    let factors = phase_crossovers.iter().map(|&w| Margin {
        value: 1.0 / ratio_at(n, d, w).norm(),
        frequency: w,
    });
    let (gain_margin, lower_gain_margin) = if stable {
        let upper = factors
            .clone()
            .filter(|m| m.value > 1.0)
            .min_by(|a, b| a.value.total_cmp(&b.value));
        let lower = factors
            .filter(|m| m.value < 1.0)
            .max_by(|a, b| a.value.total_cmp(&b.value));
        (upper, lower)
    } else {
        (None, None)
    };
    Ok(LoopMargins {
        stable,
        largest_pole_real_part,
        gain_margin,
        lower_gain_margin,
        phase_margin,
        gain_crossovers,
        phase_crossovers,
    })
}

/// An angle wrapped to (-pi, pi].
pub(crate) fn wrap_phase(angle: f64) -> f64 {
    let wrapped = (angle + PI).rem_euclid(2.0 * PI) - PI;
    if wrapped <= -PI {
        wrapped + 2.0 * PI
    } else {
        wrapped
    }
}

/// The heading change of eq. 29 as the paper applies it: |phi_d - phi_0| <= 5 deg is
/// taken as 0.09 rad, so the bound stays finite for small changes.
pub fn eq29_heading_change(heading_change: f64) -> f64 {
    let change = heading_change.abs();
    if change <= 5f64.to_radians() {
        0.09
    } else {
        change
    }
}

/// (wc)max of eq. 29: wc < |2 K delta_0 / (phi_d - phi_0)|. The heading converges like
/// e^{-t/T1}, T1 = 2/wc, so it starts turning at wc (phi_d - phi_0)/2, which the ship
/// can do only if that is below its steady turning rate K delta_0 at the rudder
/// limit delta_0 (eqs. 25-28).
pub fn max_control_bandwidth(ship_gain: f64, turn_rudder_limit: f64, heading_change: f64) -> f64 {
    (2.0 * ship_gain * turn_rudder_limit / eq29_heading_change(heading_change)).abs()
}

#[cfg(test)]
mod tests;
