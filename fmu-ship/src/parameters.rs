//! The parameters of the ship: the struct, its defaults (the start values) and its
//! single-parameter rules (`min`, `max`, the `Rule` annotations) are generated from
//! `model-descriptions/NomotoShip.xml` by the build script, so each parameter is
//! declared once, there (the reasons for the defaults: README.md, "Parameters"). Here:
//! what the parameters give, the calculated parameters, and the one rule that
//! involves several parameters.

use crate::dynamics::ShipDynamics;
use crate::loading;
use crate::steering::SteeringMachine;
use crate::waves::LinearWaveModel;
use serde::{Deserialize, Serialize};
use ship_waves::hull::SeaParameters;

pub use crate::interface::parameters::{check_integer, check_real, Parameters};
/// The items of `waveSpectrum`.
pub use ship_waves::hull::{JONSWAP, LINEAR_MODEL};

impl Parameters {
    /// The ship's speed along the waves' direction of travel, v = U cos(psi - chi)
    /// [m/s], at the heading psi (the low-frequency heading).
    pub fn along_wave_speed(&self, heading: f64) -> f64 {
        self.ship_speed * (heading - self.wave_direction).cos()
    }

    pub fn steering_machine(&self) -> SteeringMachine {
        SteeringMachine {
            time_constant: self.steering_time_constant,
            rudder_limit: self.rudder_limit,
            rudder_rate_limit: self.rudder_rate_limit,
        }
    }

    /// The sea of these parameters (ship-waves), with its linear wave model.
    pub fn sea(&self, calculated: &CalculatedParameters) -> SeaParameters {
        ship_waves::sea_parameters!(self, calculated.waves)
    }
}

/// The calculated parameters (`calculatedParameter` variables of NomotoShip.xml).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CalculatedParameters {
    /// `effectiveNomotoGain` K in use [1/s].
    pub nomoto_gain: f64,
    /// `effectiveNomotoTimeConstant` T in use [s].
    pub nomoto_time_constant: f64,
    /// `draft` [m], 0 when custom.
    pub draft: f64,
    /// `loadingConditionSpeed` [m/s] of Table 5, 0 when custom.
    pub loading_condition_speed: f64,
    /// wp (`wavePeakFrequency`), lambda and Kw (`waveGain`).
    pub waves: LinearWaveModel,
}

impl CalculatedParameters {
    pub fn of(parameters: &Parameters) -> Self {
        let waves =
            LinearWaveModel::for_sea(parameters.significant_wave_height, parameters.wave_damping);
        match loading::loading_condition(parameters.loading_condition) {
            Some(condition) => Self {
                nomoto_gain: condition.nomoto_gain,
                nomoto_time_constant: condition.nomoto_time_constant,
                draft: condition.draft,
                loading_condition_speed: condition.ship_speed,
                waves,
            },
            None => Self {
                nomoto_gain: parameters.nomoto_gain,
                nomoto_time_constant: parameters.nomoto_time_constant,
                draft: 0.0,
                loading_condition_speed: 0.0,
                waves,
            },
        }
    }

    /// The calculated parameters, refused when a sea too small for f64 (0 < Hs <
    /// ~1e-154 m) would make the wave peak frequency infinite and the wave gain NaN.
    pub fn finite(parameters: &Parameters) -> Result<Self, String> {
        let calculated = Self::of(parameters);
        calculated.waves.check_finite(parameters.significant_wave_height)?;
        Ok(calculated)
    }
}

/// The rule that involves several parameters, checked by `Ship::initialize`: classic
/// RK4 is stable on a mode of time constant tau for step/tau < 2.78 and accurate well
/// below that; demand internalStepSize <= the shortest time scale of the model
/// (T_E, T and 1/wp).
pub fn check_step_size(
    parameters: &Parameters,
    calculated: &CalculatedParameters,
) -> Result<(), String> {
    // In calm water wp = 0 (never -0) and 1/wp = +inf: no wave time scale.
    let wave_period_scale = 1.0 / calculated.waves.peak_frequency;
    let shortest = parameters
        .steering_time_constant
        .min(calculated.nomoto_time_constant)
        .min(wave_period_scale);
    if parameters.internal_step_size <= shortest {
        Ok(())
    } else {
        Err(format!(
            "internalStepSize {} s is too large: it must not exceed the shortest time scale \
             of the model, {shortest} s (min of steeringTimeConstant, the Nomoto time \
             constant and 1/wavePeakFrequency)",
            parameters.internal_step_size
        ))
    }
}

/// The right-hand side for these parameters.
pub fn dynamics(parameters: &Parameters, calculated: &CalculatedParameters) -> ShipDynamics {
    ShipDynamics {
        nomoto_gain: calculated.nomoto_gain,
        nomoto_time_constant: calculated.nomoto_time_constant,
        steering_machine: parameters.steering_machine(),
        waves: calculated.waves,
        wave_yaw_gain: parameters.wave_yaw_gain,
        ship_speed: parameters.ship_speed,
        wave_direction: parameters.wave_direction,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_obey_every_rule() {
        let p = Parameters::default();
        assert_eq!(p.validate(), Ok(()));
        assert_eq!(check_step_size(&p, &CalculatedParameters::of(&p)), Ok(()));
    }

    #[test]
    fn the_speed_along_the_waves_is_u_in_following_and_minus_u_in_head_seas() {
        use std::f64::consts::{FRAC_PI_2, PI};
        let p = Parameters { ship_speed: 7.0, wave_direction: 1.0, ..Parameters::default() };
        for (heading, expected) in [(1.0, 7.0), (1.0 + PI, -7.0), (1.0 - PI, -7.0), (1.0 + FRAC_PI_2, 0.0)] {
            assert!((p.along_wave_speed(heading) - expected).abs() < 1e-12, "heading {heading}");
        }
    }

    #[test]
    fn in_calm_water_the_step_is_bounded_by_the_ship_alone() {
        let p = Parameters { significant_wave_height: 0.0, ..Parameters::default() };
        let calculated = CalculatedParameters::of(&p);
        assert_eq!(calculated.waves.peak_frequency, 0.0);
        let shortest = p.steering_time_constant.min(calculated.nomoto_time_constant);
        assert_eq!(check_step_size(&Parameters { internal_step_size: shortest, ..p.clone() }, &calculated), Ok(()));
        let error = check_step_size(&Parameters { internal_step_size: 1.01 * shortest, ..p }, &calculated).unwrap_err();
        assert!(error.contains(&format!("{shortest} s")), "{error}");
    }

    #[test]
    fn rules_reject_what_the_physics_forbids() {
        let base = Parameters::default();
        type Change = fn(&mut Parameters);
        let cases: [(Change, &str); 19] = [
            (|p| p.nomoto_gain = 0.0, "nomotoGain: must be > 0"),
            (
                |p| p.nomoto_time_constant = -1.0,
                "nomotoTimeConstant: must be > 0",
            ),
            (
                |p| p.steering_time_constant = 0.0,
                "steeringTimeConstant: must be > 0",
            ),
            (|p| p.rudder_limit = 0.0, "rudderLimit: must be > 0"),
            (
                |p| p.rudder_rate_limit = 0.0,
                "rudderRateLimit: must be > 0",
            ),
            (|p| p.wave_damping = 0.0, "waveDamping: must be > 0"),
            (
                |p| p.significant_wave_height = -0.1,
                "significantWaveHeight: must be >= 0",
            ),
            (|p| p.loading_condition = 10, ""),
            (|p| p.wave_spectrum = 0, "waveSpectrum: must be >= 1"),
            (|p| p.wave_spectrum = 3, "waveSpectrum: must be <= 2"),
            (|p| p.jonswap_gamma = 0.9, "jonswapGamma: must be >= 1"),
            (|p| p.jonswap_gamma = 5.5, "jonswapGamma: must be <= 5"),
            (
                |p| p.jonswap_gamma = f64::NAN,
                "jonswapGamma: must be a finite number",
            ),
            (
                |p| p.wave_components = 99,
                "waveComponents: must be >= 100",
            ),
            (
                |p| p.wave_components = 5001,
                "waveComponents: must be <= 5000",
            ),
            (|p| p.ship_speed = -0.1, "shipSpeed: must be >= 0 m/s"),
            (
                |p| p.ship_speed = f64::INFINITY,
                "shipSpeed: must be a finite number",
            ),
            (
                |p| p.wave_direction = 6.3,
                "waveDirection: must be <= 6.283185307179586 rad",
            ),
            (
                |p| p.wave_direction = f64::NAN,
                "waveDirection: must be a finite number",
            ),
        ];
        for (change, message) in cases {
            let mut p = base.clone();
            change(&mut p);
            let error = p.validate().unwrap_err();
            assert!(error.starts_with(message), "{error}");
        }
        let mut p = base.clone();
        p.significant_wave_height = 0.0;
        assert_eq!(p.validate(), Ok(()));
        // The edges of the ranges are allowed.
        let p = Parameters {
            wave_spectrum: JONSWAP,
            jonswap_gamma: 1.0,
            wave_components: 100,
            ship_speed: 0.0,
            wave_direction: -std::f64::consts::TAU,
            ..base.clone()
        };
        assert_eq!(p.validate(), Ok(()));
        let p = Parameters {
            jonswap_gamma: 5.0,
            wave_components: 5000,
            ship_speed: 25.0,
            wave_direction: std::f64::consts::TAU,
            ..base
        };
        assert_eq!(p.validate(), Ok(()));
    }

    #[test]
    fn custom_condition_uses_the_user_gain_and_time_constant() {
        let p = Parameters {
            loading_condition: loading::CUSTOM,
            nomoto_gain: 0.05,
            nomoto_time_constant: 80.0,
            ..Parameters::default()
        };
        let c = CalculatedParameters::of(&p);
        assert_eq!((c.nomoto_gain, c.nomoto_time_constant), (0.05, 80.0));
        assert_eq!((c.draft, c.loading_condition_speed), (0.0, 0.0));
    }

    #[test]
    fn too_large_internal_step_is_rejected() {
        let p = Parameters {
            steering_time_constant: 0.005,
            ..Parameters::default()
        };
        assert!(check_step_size(&p, &CalculatedParameters::of(&p)).is_err());
        // Short waves: Hs = 0.01 m peaks at 12.6 rad/s, so a 0.1 s step is too long.
        let p = Parameters {
            significant_wave_height: 0.01,
            internal_step_size: 0.1,
            ..Parameters::default()
        };
        assert!(check_step_size(&p, &CalculatedParameters::of(&p)).is_err());
    }
}
