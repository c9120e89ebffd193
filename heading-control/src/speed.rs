//! The design scheduled on the ship's speed (MSC.64(67) Annex 3 3.1), by the Nomoto
//! scaling: the nondimensional K' = K L / U and T' = T U / L of a hull stay about
//! constant with its speed U, so at U = rho U0 (U0 = nominalSpeed, the speed the design
//! was given for)
//!     K = rho K0,   T = T0 / rho,   b0 = K / T = rho^2 b0(U0),
//! and the same design in the ship's own time scale L / U has its frequencies (the
//! control, observer and reference bandwidths, the pole placement's natural frequency)
//! times rho. The rudder it asks for a given heading error is then the nominal one, and
//! the loop is the nominal loop run faster or slower.
//!
//! The speed in use is `shipSpeed` when it is above 0 and finite; at 0 or below (no
//! speed log, or a stopped ship, where no design holds) the design is the nominal one.
//! rho is kept within [`MIN_SPEED_RATIO`, `MAX_SPEED_RATIO`], and the design moves only
//! when rho has moved by more than [`RESCHEDULE_FRACTION`] (so a noisy log does not
//! redesign at every sample); each move is bumpless, as any change of parameters.

use serde::{Deserialize, Serialize};

/// The bounds of rho = U / U0 the design is scheduled within.
pub const MIN_SPEED_RATIO: f64 = 0.25;
pub const MAX_SPEED_RATIO: f64 = 2.0;
/// The design moves when rho has moved by more than this fraction.
pub const RESCHEDULE_FRACTION: f64 = 0.005;

/// The speed the ship is taken to have [m/s]: `ship_speed` when above 0 and finite,
/// else `nominal_speed`.
pub fn speed_in_use(ship_speed: f64, nominal_speed: f64) -> f64 {
    if ship_speed.is_finite() && ship_speed > 0.0 {
        ship_speed
    } else {
        nominal_speed
    }
}

/// rho = U / U0 within its bounds.
pub fn speed_ratio(ship_speed: f64, nominal_speed: f64) -> f64 {
    (speed_in_use(ship_speed, nominal_speed) / nominal_speed).clamp(MIN_SPEED_RATIO, MAX_SPEED_RATIO)
}

/// The rho the design is scheduled at.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SpeedSchedule {
    pub ratio: f64,
}

impl Default for SpeedSchedule {
    fn default() -> Self {
        Self { ratio: 1.0 }
    }
}

impl SpeedSchedule {
    /// The rho for this sample: the present one, or the speed's when it has moved by
    /// more than `RESCHEDULE_FRACTION`.
    pub fn update(&mut self, ship_speed: f64, nominal_speed: f64) -> f64 {
        let ratio = speed_ratio(ship_speed, nominal_speed);
        if (ratio / self.ratio - 1.0).abs() > RESCHEDULE_FRACTION {
            self.ratio = ratio;
        }
        self.ratio
    }

    /// Whether rho is one `update` can leave (for a restored state).
    pub fn is_consistent(&self) -> bool {
        (MIN_SPEED_RATIO..=MAX_SPEED_RATIO).contains(&self.ratio)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_speed_in_use_is_the_log_s_when_it_has_one() {
        assert_eq!(speed_in_use(5.0, 7.0), 5.0);
        for none in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert_eq!(speed_in_use(none, 7.0), 7.0, "{none}");
        }
        assert_eq!(speed_ratio(3.5, 7.0), 0.5);
        assert_eq!(speed_ratio(0.1, 7.0), MIN_SPEED_RATIO);
        assert_eq!(speed_ratio(70.0, 7.0), MAX_SPEED_RATIO);
        assert_eq!(speed_ratio(0.0, 7.0), 1.0);
    }

    #[test]
    fn the_schedule_moves_past_its_fraction_only() {
        let mut schedule = SpeedSchedule::default();
        assert_eq!(schedule.update(7.0 * 1.004, 7.0), 1.0);
        assert_eq!(schedule.update(7.0 * 0.996, 7.0), 1.0);
        assert_eq!(schedule.update(7.0 * 1.006, 7.0), 7.0 * 1.006 / 7.0);
        assert_eq!(schedule.update(3.5, 7.0), 0.5);
        // The fraction is of the ratio in use, not of the nominal speed.
        assert_eq!(schedule.update(3.5 * 1.004, 7.0), 0.5);
        assert_eq!(schedule.update(3.5 * 0.996, 7.0), 0.5);
        assert!(schedule.is_consistent());
        assert!(!SpeedSchedule { ratio: 0.2 }.is_consistent());
        assert!(!SpeedSchedule { ratio: f64::NAN }.is_consistent());
    }
}
