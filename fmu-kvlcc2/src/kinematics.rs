//! The motion quantities the MMG force models share (Yasukawa & Yoshimura 2015,
//! section 2.1): total speed U, drift angle beta = atan(-vm / u) at midship and the
//! non-dimensional velocities v'm = vm / U, r' = r L / U.

/// One moment's motion, dimensional and non-dimensional.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Kinematics {
    /// u, surge velocity [m/s].
    pub surge: f64,
    /// vm, sway velocity at midship [m/s] (positive to starboard).
    pub sway: f64,
    /// r, yaw rate [rad/s] (positive to starboard).
    pub yaw_rate: f64,
    /// U = sqrt(u^2 + vm^2) [m/s].
    pub speed: f64,
    /// beta = atan2(-vm, u) [rad] (eq. 1: vm = -U sin beta).
    pub drift_angle: f64,
    /// v'm = vm / U (0 at rest).
    pub sway_dash: f64,
    /// r' = r L / U (0 at rest).
    pub yaw_rate_dash: f64,
}

impl Kinematics {
    #[inline(always)]
    pub fn of(surge: f64, sway: f64, yaw_rate: f64, length: f64) -> Self {
        // sqrt, not hypot: no overflow at ship speeds, and a third of the cost.
        let speed = (surge * surge + sway * sway).sqrt();
        let (sway_dash, yaw_rate_dash) = if speed > 0.0 {
            (sway / speed, yaw_rate * length / speed)
        } else {
            (0.0, 0.0)
        };
        Self {
            surge,
            sway,
            yaw_rate,
            speed,
            drift_angle: (-sway).atan2(surge),
            sway_dash,
            yaw_rate_dash,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn at_rest_the_non_dimensional_velocities_are_zero_and_under_way_their_definitions() {
        // A yaw rate with no speed (turning on the spot) has no r' = r L / U: 0, not NaN.
        let rest = Kinematics::of(0.0, 0.0, 0.01, 320.0);
        assert_eq!((rest.speed, rest.sway_dash, rest.yaw_rate_dash), (0.0, 0.0, 0.0));
        // u = 4, vm = -3: U = 5, beta = atan(3 / 4), v'm = -0.6, r' = 0.01 x 320 / 5.
        let moving = Kinematics::of(4.0, -3.0, 0.01, 320.0);
        assert_eq!(moving.speed, 5.0);
        assert!((moving.drift_angle - 0.75f64.atan()).abs() < 1e-15);
        assert!((moving.sway_dash + 0.6).abs() < 1e-15);
        assert!((moving.yaw_rate_dash - 0.64).abs() < 1e-15);
    }
}
