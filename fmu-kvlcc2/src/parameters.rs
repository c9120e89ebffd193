//! The parameters of Kvlcc2Ship: the struct, its defaults (the start values) and its
//! single-parameter rules are generated from `model-descriptions/Kvlcc2Ship.xml` by
//! the build script, so each parameter is declared once, there. Here: the calculated
//! parameters and the dimensional model derived from them, and the one rule that
//! involves several parameters.
//!
//! The parameters that describe the ship (rudder rate limit, steering time constant,
//! wave gains) are given for the full-scale ship and Froude-scaled when
//! `scale` = model7m, so one set of start values serves both scales; the sea (Hs, its
//! direction) is the water around the chosen ship, in its own metres. The default wave
//! gains are NomotoShip's Froude-scaled from its 185 m bulk carrier to the 320 m ship:
//! `waveHeadingGain` 0.0164 rad/m x 185 / 320 (an angle per metre of wave scales as
//! 1 / L), `waveYawGain` 0.0003 1/(m s^2) x (185 / 320)^2 (an angular acceleration per
//! metre of wave, as 1 / L^2).

use crate::coefficients::KVLCC2;
use crate::motion::ManoeuvringModel;
use crate::rudder::RudderGeometry;
use crate::scale::{self, ShipGeometry};
use crate::self_propulsion::self_propulsion_speed;
use crate::steering::SteeringGear;
use serde::{Deserialize, Serialize};
use ship_waves::hull::SeaParameters;
use ship_waves::waves::LinearWaveModel;

pub use crate::interface::parameters::{check_integer, check_real, Parameters};
/// The items of `waveSpectrum`, as in NomotoShip.
pub use ship_waves::hull::{JONSWAP, LINEAR_MODEL};

impl Parameters {
    /// The sea of these parameters (ship-waves), with its linear wave model.
    pub fn sea(&self, calculated: &CalculatedParameters) -> SeaParameters {
        ship_waves::sea_parameters!(self, calculated.waves)
    }
}

/// The calculated parameters (`calculatedParameter` variables of Kvlcc2Ship.xml).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CalculatedParameters {
    /// `shipLength` L [m].
    pub length: f64,
    /// `serviceSpeed` U0 [m/s], the initial speed.
    pub service_speed: f64,
    /// `effectivePropellerSpeed` n in use [1/s].
    pub propeller_speed: f64,
    /// `effectiveRudderRateLimit` [rad/s] at the chosen scale.
    pub rudder_rate_limit: f64,
    /// `effectiveSteeringTimeConstant` [s] at the chosen scale.
    pub steering_time_constant: f64,
    /// Wave gains at the chosen scale.
    pub wave_heading_gain: f64,
    pub wave_yaw_gain: f64,
    /// wp, lambda, Kw.
    pub waves: LinearWaveModel,
}

impl CalculatedParameters {
    /// For parameters that obey the rules (`scale` valid).
    pub fn of(p: &Parameters) -> Self {
        let g = geometry_of(p);
        // Froude scaling from full scale: lengths / lambda, times / sqrt(lambda).
        let lambda = scale::FULL_SCALE_LENGTH / g.length;
        let propeller_speed = if p.propeller_speed > 0.0 {
            p.propeller_speed
        } else {
            self_propulsion_speed(&KVLCC2, &g)
        };
        Self {
            length: g.length,
            service_speed: g.service_speed,
            propeller_speed,
            rudder_rate_limit: p.rudder_rate_limit * lambda.sqrt(),
            steering_time_constant: p.steering_time_constant / lambda.sqrt(),
            wave_heading_gain: p.wave_heading_gain * lambda,
            wave_yaw_gain: p.wave_yaw_gain * lambda * lambda,
            waves: LinearWaveModel::for_sea(p.significant_wave_height, p.wave_damping),
        }
    }

    /// The calculated parameters, refused when a sea too small for f64 gives no finite
    /// wave model (as NomotoShip).
    pub fn finite(p: &Parameters) -> Result<Self, String> {
        let c = Self::of(p);
        c.waves.check_finite(p.significant_wave_height)?;
        Ok(c)
    }
}

/// The geometry of the chosen scale (the model's for an invalid scale, never used:
/// the rules refuse it first).
pub fn geometry_of(p: &Parameters) -> ShipGeometry {
    scale::geometry(p.scale).unwrap_or(scale::MODEL)
}

/// RK4 must resolve the fastest time scale of the model: internalStepSize <= the
/// steering time constant at the chosen scale and <= 1 / wp.
pub fn check_step_size(p: &Parameters, c: &CalculatedParameters) -> Result<(), String> {
    // Calm water has no wave time scale: wp is 0 there, and may be -0.0 in a restored
    // state (equal to +0.0 for the calculated parameters' check), where 1 / wp is -inf.
    let wave = if c.waves.peak_frequency > 0.0 {
        1.0 / c.waves.peak_frequency
    } else {
        f64::INFINITY
    };
    let shortest = c.steering_time_constant.min(wave);
    if p.internal_step_size <= shortest {
        Ok(())
    } else {
        Err(format!(
            "internalStepSize {} s is too large: it must not exceed the shortest time scale \
             of the model, {shortest} s (min of the steering time constant at this scale and \
             1/wavePeakFrequency)",
            p.internal_step_size
        ))
    }
}

/// The dimensional MMG model for these parameters (Table 1 masses: m = rho nabla,
/// IzG = m (0.25 L)^2, the paper's radius of gyration).
pub fn model(p: &Parameters, c: &CalculatedParameters) -> ManoeuvringModel {
    let g = geometry_of(p);
    let k = KVLCC2;
    let (l, d, rho) = (g.length, g.draft, g.water_density);
    let mass_scale = 0.5 * rho * l * l * d;
    let mass = rho * g.displacement;
    let xg = g.centre_of_gravity;
    let radius_of_gyration = 0.25 * l;
    ManoeuvringModel {
        coefficients: k,
        length: l,
        force_scale: 0.5 * rho * l * d,
        mass,
        added_mass_x: k.added_mass_x * mass_scale,
        added_mass_y: k.added_mass_y * mass_scale,
        centre_of_gravity: xg,
        yaw_inertia: mass * radius_of_gyration * radius_of_gyration
            + xg * xg * mass
            + k.added_inertia_z * mass_scale * l * l,
        rudder: RudderGeometry {
            area: g.rudder_area,
            propeller_to_span: g.propeller_diameter / g.rudder_span,
            propeller_diameter: g.propeller_diameter,
            length: l,
            density: rho,
        },
        propeller_speed: c.propeller_speed,
        steering_gear: SteeringGear {
            time_constant: c.steering_time_constant,
            rudder_limit: p.rudder_limit,
            rudder_rate_limit: c.rudder_rate_limit,
        },
        waves: c.waves,
        wave_yaw_gain: c.wave_yaw_gain,
        wave_direction: p.wave_direction,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Equal to rounding (1e-14 relative).
    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-14 * b.abs()
    }

    /// propellerSpeed > 0 is the propeller speed in use; 0 (the default) asks for the
    /// self-propulsion point of the chosen scale.
    #[test]
    fn a_positive_propeller_speed_is_used_and_zero_asks_for_self_propulsion() {
        let default = Parameters::default();
        assert_eq!(default.propeller_speed, 0.0);
        let self_propelled = CalculatedParameters::of(&default).propeller_speed;
        assert_eq!(self_propelled, self_propulsion_speed(&KVLCC2, &geometry_of(&default)));
        assert!(self_propelled > 0.0);
        let given = Parameters { propeller_speed: 1.3, ..default };
        assert_eq!(CalculatedParameters::of(&given).propeller_speed, 1.3);
    }

    /// The wave gains and the steering gear are Froude-scaled from full scale
    /// (lambda = 320 m / L): heading gain x lambda, yaw-acceleration gain x lambda^2,
    /// rate limit x sqrt(lambda), time constant / sqrt(lambda).
    #[test]
    fn the_model_scale_takes_the_full_scale_values_froude_scaled() {
        let full = Parameters::default();
        let model = Parameters { scale: crate::scale::MODEL_7M, ..full };
        let (f, m) = (CalculatedParameters::of(&full), CalculatedParameters::of(&model));
        let lambda = 320.0 / m.length;
        assert_eq!(f.length, 320.0);
        assert!(full.wave_heading_gain != 0.0 && full.wave_yaw_gain != 0.0 && lambda > 40.0);
        assert!(close(m.wave_heading_gain, full.wave_heading_gain * lambda));
        assert!(close(m.wave_yaw_gain, full.wave_yaw_gain * lambda * lambda));
        assert!(close(m.rudder_rate_limit, full.rudder_rate_limit * lambda.sqrt()));
        assert!(close(m.steering_time_constant, full.steering_time_constant / lambda.sqrt()));
        assert!(close(f.wave_heading_gain, full.wave_heading_gain) && close(f.wave_yaw_gain, full.wave_yaw_gain));
    }

    /// internalStepSize may not exceed the shortest time scale: the steering time
    /// constant, and 1 / wp in a sea (none in calm water).
    #[test]
    fn the_internal_step_is_bounded_by_the_steering_gear_and_the_wave_period() {
        let with_step = |p: &Parameters, h: f64| {
            let p = Parameters { internal_step_size: h, ..*p };
            check_step_size(&p, &CalculatedParameters::of(&p))
        };
        let calm = Parameters { significant_wave_height: 0.0, ..Parameters::default() };
        let steering = CalculatedParameters::of(&calm).steering_time_constant;
        assert!(with_step(&calm, steering).is_ok());
        assert!(with_step(&calm, steering * (1.0 + 1e-12)).is_err());
        // A sea whose 1 / wp is below the steering time constant: it binds.
        let rough = Parameters { significant_wave_height: 0.5, ..calm };
        let wave_period = 1.0 / LinearWaveModel::for_sea(0.5, rough.wave_damping).peak_frequency;
        assert!(wave_period < steering, "{wave_period} vs {steering}");
        assert!(with_step(&rough, wave_period).is_ok());
        let error = with_step(&rough, wave_period * (1.0 + 1e-12)).unwrap_err();
        assert!(error.contains("internalStepSize"), "{error}");
        // A restored calm state may hold wp = -0.0 (serde keeps the sign; it equals
        // +0.0): still no wave time scale.
        let mut restored = CalculatedParameters::of(&calm);
        restored.waves.peak_frequency = -0.0;
        assert_eq!(restored, CalculatedParameters::of(&calm));
        let at_steering = Parameters { internal_step_size: steering, ..calm };
        assert!(check_step_size(&at_steering, &restored).is_ok());
    }

    /// The masses of Table 1 made dimensional at each scale: m = rho nabla; mx, my =
    /// m'x, m'y (1/2 rho L^2 d); the yaw inertia about midship = m ((L/4)^2 + xG^2)
    /// (radius of gyration L/4 about G moved to midship) + J'z (1/2 rho L^4 d).
    #[test]
    fn the_masses_are_table_1_made_dimensional() {
        for scale in [crate::scale::FULL_SCALE, crate::scale::MODEL_7M] {
            let p = Parameters { scale, ..Parameters::default() };
            let (model, g) = (model(&p, &CalculatedParameters::of(&p)), geometry_of(&p));
            let (l, half_rho_d) = (g.length, 0.5 * g.water_density * g.draft);
            let mass = g.water_density * g.displacement;
            assert!(close(model.mass, mass));
            assert!(close(model.added_mass_x, KVLCC2.added_mass_x * half_rho_d * l * l));
            assert!(close(model.added_mass_y, KVLCC2.added_mass_y * half_rho_d * l * l));
            let about_midship = mass * ((0.25 * l).powi(2) + g.centre_of_gravity.powi(2));
            let added = KVLCC2.added_inertia_z * half_rho_d * l.powi(4);
            assert!(close(model.yaw_inertia, about_midship + added), "{scale}");
            assert!(g.centre_of_gravity.powi(2) > 0.01 * (0.25 * l).powi(2), "xG matters");
            assert!(close(model.force_scale, half_rho_d * l));
        }
    }
}
