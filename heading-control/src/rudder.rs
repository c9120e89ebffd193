//! The rudder limit both autopilots put on their demand.

/// `demand` clipped to +-limit, and whether the clip is active (a demand at the limit
/// itself is not clipped).
pub fn limit_rudder(demand: f64, limit: f64) -> (f64, bool) {
    if demand > limit {
        (limit, true)
    } else if demand < -limit {
        (-limit, true)
    } else {
        (demand, false)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn limit_clips_and_reports() {
        assert_eq!(limit_rudder(0.2, 0.5), (0.2, false));
        assert_eq!(limit_rudder(0.7, 0.5), (0.5, true));
        assert_eq!(limit_rudder(-0.7, 0.5), (-0.5, true));
        assert_eq!(limit_rudder(0.5, 0.5), (0.5, false));
        assert_eq!(limit_rudder(-0.5, 0.5), (-0.5, false));
    }
}
