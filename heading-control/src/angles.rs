//! Heading arithmetic on the circle (what the paper leaves out, PAPER-NOTES section 7):
//! compass headings wrap at 2 pi, while the observer and the reference model run on a
//! continuous (unwrapped) heading and errors are smallest signed angles.

use std::f64::consts::{PI, TAU};

/// `angle` wrapped to [0, 2 pi), like a gyrocompass reading.
pub fn wrap_to_two_pi(angle: f64) -> f64 {
    let wrapped = angle.rem_euclid(TAU);
    // rem_euclid may round up to exactly 2 pi for tiny negative inputs.
    if wrapped >= TAU {
        0.0
    } else {
        wrapped
    }
}

/// The smallest signed angle equivalent to `angle`, in [-pi, pi):
/// 359 deg - 1 deg -> -2 deg.
pub fn smallest_signed_angle(angle: f64) -> f64 {
    // wrap_to_two_pi gives at most the double below 2 pi, and that less pi is exact
    // (Sterbenz) and below pi: the result stays in [-pi, pi) without a correction.
    wrap_to_two_pi(angle + PI) - PI
}

/// The value of `angle` (any range) nearest to `reference` on the real line: the
/// continuation of `reference` by the smallest signed step to `angle`.
pub fn unwrap_towards(reference: f64, angle: f64) -> f64 {
    reference + smallest_signed_angle(angle - reference)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn deg(x: f64) -> f64 {
        x.to_radians()
    }

    #[test]
    fn wrap_maps_into_zero_to_two_pi() {
        for k in -5..=5 {
            let a = deg(30.0) + f64::from(k) * TAU;
            assert!((wrap_to_two_pi(a) - deg(30.0)).abs() < 1e-12, "k = {k}");
        }
        assert_eq!(wrap_to_two_pi(0.0), 0.0);
        assert_eq!(wrap_to_two_pi(TAU), 0.0);
        let tiny_negative = wrap_to_two_pi(-1e-300);
        assert!((0.0..TAU).contains(&tiny_negative));
    }

    #[test]
    fn smallest_signed_angle_takes_the_short_way() {
        assert!((smallest_signed_angle(deg(359.0) - deg(1.0)) - deg(-2.0)).abs() < 1e-12);
        assert!((smallest_signed_angle(deg(1.0) - deg(359.0)) - deg(2.0)).abs() < 1e-12);
        assert!((smallest_signed_angle(deg(350.0) - deg(10.0)) - deg(-20.0)).abs() < 1e-12);
        assert!((smallest_signed_angle(deg(-190.0)) - deg(170.0)).abs() < 1e-12);
        assert_eq!(smallest_signed_angle(PI), -PI);
        // Just below pi (it rounds onto the wrap: -pi, the same angle to a rounding)
        // and just below -pi: always inside [-pi, pi).
        assert_eq!(smallest_signed_angle(PI.next_down()), -PI);
        let below = smallest_signed_angle((-PI).next_down());
        assert!((-PI..PI).contains(&below), "{below}");
        for x in [-20.0, -PI, -3.0, 0.0, 3.0, PI, 7.0, 1e6] {
            let s = smallest_signed_angle(x);
            assert!((-PI..PI).contains(&s), "{x} -> {s}");
            let turns = (x - s) / TAU;
            assert!(
                (turns - turns.round()).abs() < 1e-9,
                "{x} -> {s} is not equivalent"
            );
        }
    }

    #[test]
    fn unwrap_continues_the_reference() {
        // A gyro reading of 1 deg after a continuous heading of 359 deg + 2 turns.
        let reference = deg(359.0) + 2.0 * TAU;
        let unwrapped = unwrap_towards(reference, deg(1.0));
        assert!((unwrapped - (deg(361.0) + 2.0 * TAU)).abs() < 1e-9);
        // A setpoint of 350 deg seen from 10 deg is 20 deg to port.
        assert!((unwrap_towards(deg(10.0), deg(350.0)) - deg(-10.0)).abs() < 1e-12);
    }
}
