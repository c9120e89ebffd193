//! The loop as implemented, linearized and continuous-time, beside the paper's eq. 44
//! loop of `loop_analysis` (which autoTune keeps using as its conservative design model).
//!
//! The shipped controller differs from the paper's loop in two ways:
//! - its observer is fed with the measured rudder delta, not with the demand u = delta_d;
//! - it drives the steering machine through the servo law of eqs. 30-33,
//!   delta_r = T_E (-k1 tanh(k2 (delta - delta_d))) + delta, so the steering machine
//!   T_E delta' = delta_r - delta moves the rudder at delta' = -k1 tanh(k2 (delta - delta_d)):
//!   in small signals the actuator is delta/delta_d = a/(s + a), a = k1 k2, whatever
//!   T_E is (as long as the hull's steering machine has the T_E the autopilot assumes).
//!
//! The observer (eq. 14, l1 = 3 wo, l2 = 3 wo^2, l3 = wo^3, D(s) = (s + wo)^3) and the
//! law (eq. 16, kp = wc^2, kd = 2 wc) give, with phi_d = 0,
//!     delta_d = -(Ny(s) y + Nu(s) delta) / (b0 D(s))
//!     Ny = (kp l1 + kd l2 + l3) s^2 + (kp l2 + kd l3) s + kp l3
//!     Nu = b0 (kd s^2 + (kp + kd l1) s - l3)
//! around the ship y/delta = P(s) = K / ((T s + 1) s). (With u fed to the observer and
//! delta = u/(T_E s + 1) instead, this is the paper's C = Ny / (b0 D + Nu).)
//!
//! Two break points, one closed loop (both characteristic polynomials are
//!     b0 D (s + a) (T s + 1) s + a (K Ny + Nu (T s + 1) s)):
//! - at the rudder demand delta_d (the controller output, the usual plant-input break):
//!   L_u = (Ny P + Nu) a / ((s + a) b0 D)
//!   its margins are the `implemented*` phase margin and gain margins: a factor on the
//!   actuator's gain (the rudder moving k times the demand, seen by ship and observer);
//! - at the heading measurement y:
//!   L_y = P a Ny / ((s + a) b0 D + a Nu)
//!   which is proportional to K alone: its gain margins are the factors by which the
//!   ship's K may grow or fall before the loop goes unstable (`implementedShipGainMargin`,
//!   `implementedLowerShipGainMargin`). In the paper's loop the two break points give the
//!   same L, so there `gainMargin` is both.
//!
//! Not modelled: the sampling (0.1 s, ZOH), the rudder limit and the tanh saturation.

use serde::{Deserialize, Serialize};

use crate::design::loop_analysis::{loop_margins, LoopMargins, LoopModel, Margin};
use crate::design::polynomial as poly;

/// The implemented loop: the paper's `LoopModel` numbers (its T_E is not used: it
/// cancels) and the servo law gains.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ImplementedLoop {
    pub model: LoopModel,
    /// k1 [rad/s]
    pub servo_rate_limit: f64,
    /// k2 [1/rad]
    pub servo_gain: f64,
}

/// What the analysis finds for one `ImplementedLoop`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ImplementedAnalysis {
    /// Broken at the rudder demand delta_d: L_u.
    pub at_rudder_demand: LoopMargins,
    /// Broken at the heading measurement: L_y, whose gain margins are factors on K.
    pub at_heading: LoopMargins,
}

impl ImplementedAnalysis {
    /// What the FMU reports when the analysis of the implemented loop cannot be
    /// computed numerically (extreme parameters): every figure 0, every flag false.
    /// It is informational, so it never fails initialization.
    pub fn not_computed() -> Self {
        let none = LoopMargins {
            stable: false,
            largest_pole_real_part: 0.0,
            gain_margin: None,
            lower_gain_margin: None,
            phase_margin: Margin { value: 0.0, frequency: 0.0 },
            gain_crossovers: Vec::new(),
            phase_crossovers: Vec::new(),
        };
        Self { at_rudder_demand: none.clone(), at_heading: none }
    }
}

impl ImplementedLoop {
    /// a = k1 k2 [rad/s], the bandwidth of the small-signal actuator a/(s + a).
    pub fn actuator_bandwidth(&self) -> f64 {
        self.servo_rate_limit * self.servo_gain
    }

    /// (Ny, Nu, b0 D) of the module comment.
    pub fn controller_polynomials(&self) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let m = &self.model;
        let (wc, wo, b0) = (m.control_bandwidth, m.observer_bandwidth, m.control_gain);
        let (kp, kd) = (wc * wc, 2.0 * wc);
        let (l1, l2, l3) = (3.0 * wo, 3.0 * wo * wo, wo.powi(3));
        let ny = vec![kp * l3, kp * l2 + kd * l3, kp * l1 + kd * l2 + l3];
        let nu = poly::scale(&[-l3, kp + kd * l1, kd], b0);
        let d = poly::scale(&[l3, l2, l1, 1.0], b0);
        (ny, nu, d)
    }

    /// (K, (T s + 1) s): the ship without its steering machine.
    fn ship(&self) -> (f64, Vec<f64>) {
        (
            self.model.ship_gain,
            poly::multiply(&[1.0, self.model.ship_time_constant], &[0.0, 1.0]),
        )
    }

    /// L_u = N/D, broken at the rudder demand.
    pub fn open_loop_at_rudder_demand(&self) -> (Vec<f64>, Vec<f64>) {
        let (ny, nu, b0d) = self.controller_polynomials();
        let (k, ship_den) = self.ship();
        let a = self.actuator_bandwidth();
        let numerator = poly::scale(
            &poly::add(&poly::scale(&ny, k), &poly::multiply(&nu, &ship_den)),
            a,
        );
        let denominator = poly::multiply(&poly::multiply(&b0d, &[a, 1.0]), &ship_den);
        (numerator, denominator)
    }

    /// L_y = N/D, broken at the heading measurement.
    pub fn open_loop_at_heading(&self) -> (Vec<f64>, Vec<f64>) {
        let (ny, nu, b0d) = self.controller_polynomials();
        let (k, ship_den) = self.ship();
        let a = self.actuator_bandwidth();
        let inner = poly::add(&poly::multiply(&b0d, &[a, 1.0]), &poly::scale(&nu, a));
        (poly::scale(&ny, a * k), poly::multiply(&ship_den, &inner))
    }

    /// The characteristic polynomial of the closed loop, N + D of L_u.
    pub fn characteristic_polynomial(&self) -> Vec<f64> {
        let (n, d) = self.open_loop_at_rudder_demand();
        poly::add(&n, &d)
    }

    /// The rules of `LoopModel::check`, and k1, k2 > 0.
    pub fn check(&self) -> Result<(), String> {
        self.model.check()?;
        for (name, value) in [
            ("servo rate limit", self.servo_rate_limit),
            ("servo gain", self.servo_gain),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(format!(
                    "implemented loop analysis: {name} must be finite and > 0, got {value}"
                ));
            }
        }
        Ok(())
    }

    /// Margins at both break points, poles and stability (see the module comment).
    pub fn analyse(&self) -> Result<ImplementedAnalysis, String> {
        self.check()?;
        let (nu, du) = self.open_loop_at_rudder_demand();
        let (ny, dy) = self.open_loop_at_heading();
        let with_name = |e: String| format!("implemented {e}");
        Ok(ImplementedAnalysis {
            at_rudder_demand: loop_margins(&nu, &du).map_err(with_name)?,
            at_heading: loop_margins(&ny, &dy).map_err(with_name)?,
        })
    }
}

#[cfg(test)]
mod tests;
