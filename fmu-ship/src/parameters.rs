//! The parameters of the ship (the `parameter` variables of NomotoShip.xml), the rules
//! each must obey, and the calculated parameters derived from them.

use crate::dynamics::ShipDynamics;
use crate::loading::{self, check_loading_condition};
use crate::steering::SteeringMachine;
use crate::waves::LinearWaveModel;
use serde::{Deserialize, Serialize};

/// The user-set parameters. `Default` is the start values of NomotoShip.xml (a test
/// checks that they agree), so a `Ship` works without FMI as well.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ShipParameters {
    /// `loadingCondition`: 1..9 = Table 5 by increasing draft, 0 = custom K and T.
    pub loading_condition: i32,
    /// `nomotoGain` K [1/s], used when custom.
    pub nomoto_gain: f64,
    /// `nomotoTimeConstant` T [s], used when custom.
    pub nomoto_time_constant: f64,
    /// `steeringTimeConstant` T_E [s] (eq. 5).
    pub steering_time_constant: f64,
    /// `rudderLimit` [rad].
    pub rudder_limit: f64,
    /// `rudderRateLimit` [rad/s].
    pub rudder_rate_limit: f64,
    /// `significantWaveHeight` Hs [m]; 0 = calm water.
    pub significant_wave_height: f64,
    /// `waveDamping` lambda (eq. 10).
    pub wave_damping: f64,
    /// `waveSeed`: seed of the white noise.
    pub wave_seed: i32,
    /// `waveHeadingGain` [rad/m]: wave-frequency heading = gain * y_w.
    pub wave_heading_gain: f64,
    /// `waveYawGain` [1/(m s^2)]: w(t) of eq. 3 = gain * y_w.
    pub wave_yaw_gain: f64,
    /// `initialHeading` psi_LF(start) [rad].
    pub initial_heading: f64,
    /// `initialYawRate` r_LF(start) [rad/s].
    pub initial_yaw_rate: f64,
    /// `internalStepSize` [s]: RK4 step and white-noise sample period.
    pub internal_step_size: f64,
    /// `waveSpectrum`: [`LINEAR_MODEL`] (the paper's eqs. 8, 10) or [`JONSWAP`].
    pub wave_spectrum: i32,
    /// `jonswapGamma`: peak enhancement factor gamma of the JONSWAP spectrum.
    pub jonswap_gamma: f64,
    /// `waveComponents`: number N of harmonics of the JONSWAP sea.
    pub wave_components: i32,
    /// `shipSpeed` U [m/s]: speed through the water, for the encounter frequency.
    pub ship_speed: f64,
    /// `waveDirection` chi [rad]: the direction the waves travel towards, in the
    /// heading's frame (gyro: 0 = north, clockwise).
    pub wave_direction: f64,
}

/// `waveSpectrum` = linearModel: the paper's second-order linear wave model driven by
/// white noise (eqs. 8, 10), fitted to the Pierson-Moskowitz spectrum.
pub const LINEAR_MODEL: i32 = 1;
/// `waveSpectrum` = jonswap: a JONSWAP spectrum (jonswap.rs) as a sum of harmonics seen
/// at their encounter frequencies (harmonics.rs).
pub const JONSWAP: i32 = 2;

/// Default of `waveComponents`: 200 harmonics, each 0.5 % of the energy.
pub const DEFAULT_WAVE_COMPONENTS: i32 = 200;
/// The fewest and most harmonics allowed: fewer than 100 is a visibly lumpy spectrum,
/// more than 5000 costs 25 x the default for nothing.
pub const WAVE_COMPONENTS_RANGE: (i32, i32) = (100, 5000);
/// gamma from 1 (Pierson-Moskowitz) to 5, the range of DNV-RP-C205's gamma(Tp, Hs)
/// (section 3.5.5.5), in which Goda's A_gamma keeps the area within 1 % (tested).
pub const JONSWAP_GAMMA_RANGE: (f64, f64) = (1.0, 5.0);
/// Default of `shipSpeed` [m/s]: 6.945 m/s (13.5 kn), the speed of the default
/// loading condition 9 (full load, Table 5), at which its K and T were identified.
pub const DEFAULT_SHIP_SPEED: f64 = 6.945;
/// The largest `shipSpeed` [m/s] (about 50 kn): beyond any displacement ship.
pub const MAXIMUM_SHIP_SPEED: f64 = 25.0;

/// Default of `waveHeadingGain` [rad/m]. At Hs = 7 m, std(y_w) = sqrt(Kw^2/(4 lambda
/// wp)) = 1.063 m, so the wave-frequency heading has a standard deviation of
/// 0.0164 * 1.063 = 0.0174 rad, about 1 deg: a plausible first-order yaw motion for a
/// 185 m bulk carrier in a rough sea, and the level the paper's 1 deg heading
/// specification (section 5, rule 4) is about.
pub const DEFAULT_WAVE_HEADING_GAIN: f64 = 0.0164;

/// Default of `waveYawGain` [1/(m s^2)]. With the rudder fixed at 0, the low-frequency
/// heading it causes is psi_LF = waveYawGain * x_w1 / (s + 1/T) (x_w1 is the integral
/// of y_w), dominated by the near-zero-frequency content of x_w1:
/// var(psi_LF) ~ waveYawGain^2 Kw^2 T / (2 wp^4). For the full-load ship (T = 141.7 s)
/// at Hs = 7 m, 0.0003 gives a standard deviation of about 0.48 deg (measured, see
/// README.md and the `wave_statistics` example); 0.001 would give 1.6 deg, a ship that
/// wanders noticeably with the rudder amidships.
pub const DEFAULT_WAVE_YAW_GAIN: f64 = 0.0003;

impl Default for ShipParameters {
    fn default() -> Self {
        Self {
            loading_condition: 9,
            nomoto_gain: 0.0702,
            nomoto_time_constant: 141.6738,
            steering_time_constant: 2.5,
            rudder_limit: 35.0_f64.to_radians(),
            rudder_rate_limit: 4.0_f64.to_radians(),
            significant_wave_height: 0.0,
            wave_damping: 0.2567,
            wave_seed: 1,
            wave_heading_gain: DEFAULT_WAVE_HEADING_GAIN,
            wave_yaw_gain: DEFAULT_WAVE_YAW_GAIN,
            initial_heading: 0.0,
            initial_yaw_rate: 0.0,
            internal_step_size: 0.01,
            wave_spectrum: LINEAR_MODEL,
            jonswap_gamma: crate::jonswap::DEFAULT_GAMMA,
            wave_components: DEFAULT_WAVE_COMPONENTS,
            ship_speed: DEFAULT_SHIP_SPEED,
            wave_direction: std::f64::consts::PI,
        }
    }
}

/// Rule of K, T, T_E, the limits, lambda and the internal step.
pub fn must_be_positive(value: f64) -> Result<(), String> {
    if value > 0.0 && value.is_finite() {
        Ok(())
    } else {
        Err("must be > 0".into())
    }
}

/// Rule of `waveSpectrum`.
pub fn check_wave_spectrum(value: i32) -> Result<(), String> {
    if value == LINEAR_MODEL || value == JONSWAP {
        Ok(())
    } else {
        Err(format!(
            "must be {LINEAR_MODEL} (linearModel) or {JONSWAP} (jonswap), not {value}"
        ))
    }
}

/// Rule of `waveComponents`.
pub fn check_wave_components(value: i32) -> Result<(), String> {
    let (fewest, most) = WAVE_COMPONENTS_RANGE;
    if (fewest..=most).contains(&value) {
        Ok(())
    } else {
        Err(format!("must be in [{fewest}, {most}], not {value}"))
    }
}

/// Rule of `jonswapGamma`.
pub fn check_jonswap_gamma(value: f64) -> Result<(), String> {
    let (low, high) = JONSWAP_GAMMA_RANGE;
    if (low..=high).contains(&value) {
        Ok(())
    } else {
        Err(format!("must be in [{low}, {high}]"))
    }
}

/// Rule of `shipSpeed`.
pub fn check_ship_speed(value: f64) -> Result<(), String> {
    if (0.0..=MAXIMUM_SHIP_SPEED).contains(&value) {
        Ok(())
    } else {
        Err(format!("must be in [0, {MAXIMUM_SHIP_SPEED}] m/s"))
    }
}

/// Rule of `waveDirection`: one turn either way (a direction, not a count of turns).
pub fn check_wave_direction(value: f64) -> Result<(), String> {
    if value.abs() <= std::f64::consts::TAU {
        Ok(())
    } else {
        Err("must be in [-2 pi, 2 pi]".into())
    }
}

/// Rule of Hs.
pub fn must_be_non_negative(value: f64) -> Result<(), String> {
    if value >= 0.0 && value.is_finite() {
        Ok(())
    } else {
        Err("must be >= 0".into())
    }
}

/// Rule of the gains and the initial state.
pub fn must_be_finite(value: f64) -> Result<(), String> {
    if value.is_finite() {
        Ok(())
    } else {
        Err("must be finite".into())
    }
}

impl ShipParameters {
    /// Every single-parameter rule, each error prefixed with the FMI variable name.
    pub fn check(&self) -> Result<(), String> {
        let rules: [(&str, Result<(), String>); 19] = [
            (
                "loadingCondition",
                check_loading_condition(self.loading_condition),
            ),
            ("nomotoGain", must_be_positive(self.nomoto_gain)),
            (
                "nomotoTimeConstant",
                must_be_positive(self.nomoto_time_constant),
            ),
            (
                "steeringTimeConstant",
                must_be_positive(self.steering_time_constant),
            ),
            ("rudderLimit", must_be_positive(self.rudder_limit)),
            ("rudderRateLimit", must_be_positive(self.rudder_rate_limit)),
            (
                "significantWaveHeight",
                must_be_non_negative(self.significant_wave_height),
            ),
            ("waveDamping", must_be_positive(self.wave_damping)),
            ("waveSeed", Ok(())),
            ("waveHeadingGain", must_be_finite(self.wave_heading_gain)),
            ("waveYawGain", must_be_finite(self.wave_yaw_gain)),
            ("initialHeading", must_be_finite(self.initial_heading)),
            ("initialYawRate", must_be_finite(self.initial_yaw_rate)),
            (
                "internalStepSize",
                must_be_positive(self.internal_step_size),
            ),
            ("waveSpectrum", check_wave_spectrum(self.wave_spectrum)),
            ("jonswapGamma", check_jonswap_gamma(self.jonswap_gamma)),
            (
                "waveComponents",
                check_wave_components(self.wave_components),
            ),
            ("shipSpeed", check_ship_speed(self.ship_speed)),
            ("waveDirection", check_wave_direction(self.wave_direction)),
        ];
        for (name, rule) in rules {
            rule.map_err(|e| format!("{name}: {e}"))?;
        }
        Ok(())
    }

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
    pub fn of(parameters: &ShipParameters) -> Self {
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
}

/// The rule that involves several parameters, checked by `Ship::initialize`: classic
/// RK4 is stable on a mode of time constant tau for step/tau < 2.78 and accurate well
/// below that; demand internalStepSize <= the shortest time scale of the model
/// (T_E, T and 1/wp).
pub fn check_step_size(
    parameters: &ShipParameters,
    calculated: &CalculatedParameters,
) -> Result<(), String> {
    let wave_period_scale = if calculated.waves.peak_frequency > 0.0 {
        1.0 / calculated.waves.peak_frequency
    } else {
        f64::INFINITY
    };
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
pub fn dynamics(parameters: &ShipParameters, calculated: &CalculatedParameters) -> ShipDynamics {
    ShipDynamics {
        nomoto_gain: calculated.nomoto_gain,
        nomoto_time_constant: calculated.nomoto_time_constant,
        steering_machine: parameters.steering_machine(),
        waves: calculated.waves,
        wave_yaw_gain: parameters.wave_yaw_gain,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_obey_every_rule() {
        let p = ShipParameters::default();
        assert_eq!(p.check(), Ok(()));
        assert_eq!(check_step_size(&p, &CalculatedParameters::of(&p)), Ok(()));
    }

    #[test]
    fn rules_reject_what_the_physics_forbids() {
        let base = ShipParameters::default();
        type Change = fn(&mut ShipParameters);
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
            (|p| p.wave_spectrum = 0, "waveSpectrum: must be 1"),
            (|p| p.wave_spectrum = 3, "waveSpectrum: must be 1"),
            (|p| p.jonswap_gamma = 0.9, "jonswapGamma: must be in [1, 5]"),
            (|p| p.jonswap_gamma = 5.5, "jonswapGamma: must be in [1, 5]"),
            (
                |p| p.jonswap_gamma = f64::NAN,
                "jonswapGamma: must be in [1, 5]",
            ),
            (
                |p| p.wave_components = 99,
                "waveComponents: must be in [100, 5000]",
            ),
            (
                |p| p.wave_components = 5001,
                "waveComponents: must be in [100, 5000]",
            ),
            (|p| p.ship_speed = -0.1, "shipSpeed: must be in [0, 25] m/s"),
            (
                |p| p.ship_speed = f64::INFINITY,
                "shipSpeed: must be in [0, 25] m/s",
            ),
            (
                |p| p.wave_direction = 6.3,
                "waveDirection: must be in [-2 pi, 2 pi]",
            ),
            (
                |p| p.wave_direction = f64::NAN,
                "waveDirection: must be in [-2 pi, 2 pi]",
            ),
        ];
        for (change, message) in cases {
            let mut p = base.clone();
            change(&mut p);
            let error = p.check().unwrap_err();
            assert!(error.starts_with(message), "{error}");
        }
        let mut p = base.clone();
        p.significant_wave_height = 0.0;
        assert_eq!(p.check(), Ok(()));
        // The edges of the ranges are allowed.
        let p = ShipParameters {
            wave_spectrum: JONSWAP,
            jonswap_gamma: 1.0,
            wave_components: 100,
            ship_speed: 0.0,
            wave_direction: -std::f64::consts::TAU,
            ..base.clone()
        };
        assert_eq!(p.check(), Ok(()));
        let p = ShipParameters {
            jonswap_gamma: 5.0,
            wave_components: 5000,
            ship_speed: 25.0,
            wave_direction: std::f64::consts::TAU,
            ..base
        };
        assert_eq!(p.check(), Ok(()));
    }

    #[test]
    fn custom_condition_uses_the_user_gain_and_time_constant() {
        let p = ShipParameters {
            loading_condition: loading::CUSTOM,
            nomoto_gain: 0.05,
            nomoto_time_constant: 80.0,
            ..ShipParameters::default()
        };
        let c = CalculatedParameters::of(&p);
        assert_eq!((c.nomoto_gain, c.nomoto_time_constant), (0.05, 80.0));
        assert_eq!((c.draft, c.loading_condition_speed), (0.0, 0.0));
    }

    #[test]
    fn too_large_internal_step_is_rejected() {
        let p = ShipParameters {
            steering_time_constant: 0.005,
            ..ShipParameters::default()
        };
        assert!(check_step_size(&p, &CalculatedParameters::of(&p)).is_err());
        // Short waves: Hs = 0.01 m peaks at 12.6 rad/s, so a 0.1 s step is too long.
        let p = ShipParameters {
            significant_wave_height: 0.01,
            internal_step_size: 0.1,
            ..ShipParameters::default()
        };
        assert!(check_step_size(&p, &CalculatedParameters::of(&p)).is_err());
    }
}
