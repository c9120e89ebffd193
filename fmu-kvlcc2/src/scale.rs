//! The two ships of the FMU: the 7 m free-running model of the paper's tests and the
//! 320 m full-scale KVLCC2, geometrically similar (Froude scaling, scale ratio
//! lambda = 320 / 7): lengths scale by lambda, times and the rudder rate by
//! sqrt(lambda), speeds by sqrt(lambda), so the non-dimensional MMG model and every
//! manoeuvre measured in ship lengths and degrees are the same at both scales.

use crate::binding::Scale;

/// `scale` = model7m: the 7 m model of the free-running tests (the item value of the
/// XML's `Scale`, through its generated enum).
pub const MODEL_7M: i32 = Scale::Model7m as i32;
/// `scale` = fullScale: the 320 m ship, Froude-scaled from the model.
pub const FULL_SCALE: i32 = Scale::FullScale as i32;

/// Length between perpendiculars of the full-scale ship [m].
pub const FULL_SCALE_LENGTH: f64 = 320.0;

/// The IMO rudder rate at full scale, 2.32 deg/s (35 deg port to 30 deg starboard in
/// 28 s, SOLAS II-1/29) [rad/s].
pub const FULL_SCALE_RUDDER_RATE: f64 = 2.32 * std::f64::consts::PI / 180.0;

/// Principal particulars at one scale (Yasukawa & Yoshimura 2015, Table 1, 7 m model).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShipGeometry {
    /// L, length between perpendiculars [m].
    pub length: f64,
    /// B [m].
    pub breadth: f64,
    /// d, draft [m].
    pub draft: f64,
    /// nabla, displacement volume [m^3].
    pub displacement: f64,
    /// xG, centre of gravity forward of midship [m].
    pub centre_of_gravity: f64,
    /// DP, propeller diameter [m].
    pub propeller_diameter: f64,
    /// HR, rudder span [m].
    pub rudder_span: f64,
    /// AR, rudder area [m^2].
    pub rudder_area: f64,
    /// rho [kg/m^3]: fresh water in the tank, sea water at full scale.
    pub water_density: f64,
    /// U0, the approach speed of the paper's tests (Froude number 0.142) [m/s].
    pub service_speed: f64,
    /// The steering gear's rate limit [rad/s]: the IMO 2.32 deg/s at full scale,
    /// Froude-scaled (x sqrt(lambda) = 15.7 deg/s) for the model.
    pub rudder_rate_limit: f64,
}

/// The 7 m model (Table 1).
pub const MODEL: ShipGeometry = ShipGeometry {
    length: 7.0,
    breadth: 1.27,
    draft: 0.46,
    displacement: 3.27,
    centre_of_gravity: 0.25,
    propeller_diameter: 0.216,
    rudder_span: 0.345,
    rudder_area: 0.0539,
    water_density: 1000.0,
    service_speed: 1.179,
    rudder_rate_limit: 0.0, // set by `geometry` from the full-scale rate
};

/// lambda = 320 / 7.
pub fn scale_ratio() -> f64 {
    FULL_SCALE_LENGTH / MODEL.length
}

/// The geometry of `scale` ([`MODEL_7M`] or [`FULL_SCALE`]); None for any other value.
pub fn geometry(scale: i32) -> Option<ShipGeometry> {
    let ratio = scale_ratio();
    let model = ShipGeometry {
        rudder_rate_limit: FULL_SCALE_RUDDER_RATE * ratio.sqrt(),
        ..MODEL
    };
    match scale {
        MODEL_7M => Some(model),
        FULL_SCALE => Some(ShipGeometry {
            length: model.length * ratio,
            breadth: model.breadth * ratio,
            draft: model.draft * ratio,
            displacement: model.displacement * ratio.powi(3),
            centre_of_gravity: model.centre_of_gravity * ratio,
            propeller_diameter: model.propeller_diameter * ratio,
            rudder_span: model.rudder_span * ratio,
            rudder_area: model.rudder_area * ratio * ratio,
            water_density: 1025.0,
            service_speed: model.service_speed * ratio.sqrt(),
            rudder_rate_limit: FULL_SCALE_RUDDER_RATE,
        }),
        _ => None,
    }
}


#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn full_scale_is_the_froude_scaled_model() {
        let full = geometry(FULL_SCALE).unwrap();
        assert_eq!(full.length, 320.0);
        // 15.5 kn (the paper's full-scale speed) to 0.1 kn.
        assert!((full.service_speed / 0.514444 - 15.5).abs() < 0.1);
        // The published full-scale particulars to 1.5 %.
        for (ours, published) in [
            (full.breadth, 58.0),
            (full.draft, 20.8),
            (full.displacement, 312_600.0),
            (full.propeller_diameter, 9.86),
            (full.rudder_area, 112.5),
        ] {
            assert!(
                (ours / published - 1.0).abs() < 0.015,
                "{ours} vs {published}"
            );
        }
        let model = geometry(MODEL_7M).unwrap();
        assert!((model.rudder_rate_limit.to_degrees() - 15.69).abs() < 0.01);
        // Geometric similarity: every length in the ratio of the lengths, the area in
        // its square, the volume in its cube.
        let lambda = full.length / model.length;
        for (name, at_full, at_model, power) in [
            ("breadth", full.breadth, model.breadth, 1),
            ("draft", full.draft, model.draft, 1),
            ("xG", full.centre_of_gravity, model.centre_of_gravity, 1),
            ("DP", full.propeller_diameter, model.propeller_diameter, 1),
            ("HR", full.rudder_span, model.rudder_span, 1),
            ("AR", full.rudder_area, model.rudder_area, 2),
            ("nabla", full.displacement, model.displacement, 3),
        ] {
            let ratio = at_full / (at_model * lambda.powi(power));
            assert!((ratio - 1.0).abs() < 1e-14, "{name}: {ratio}");
        }
        assert!(geometry(0).is_none() && geometry(3).is_none());
    }
}
