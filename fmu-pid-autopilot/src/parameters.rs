//! The autopilot's parameters, their defaults and the rules their values must keep.

pub use heading_control::rules::{check_rudder_direction, Rule};
use serde::{Deserialize, Serialize};

/// All parameters, in SI units (angles in rad). The defaults equal the start values of
/// `model-descriptions/PidAutopilot.xml` (a unit test keeps them in step).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Parameters {
    /// wn of the pole placement [rad/s]
    pub design_natural_frequency: f64,
    /// zeta of the pole placement
    pub design_damping: f64,
    /// K of the design ship [1/s], > 0
    pub ship_gain: f64,
    /// T of the design ship [s]
    pub ship_time_constant: f64,
    /// xi of the reference model (eq. 45)
    pub reference_damping: f64,
    /// wn of the reference model (eq. 45) [rad/s]
    pub reference_natural_frequency: f64,
    /// Filter the heading error through the notch and the low-pass
    pub wave_filter: bool,
    /// Notch centre w, the wave peak (encounter) frequency [rad/s]
    pub wave_frequency: f64,
    /// zeta_n of the notch, its gain at w
    pub notch_damping: f64,
    /// wf of the low-pass [rad/s]
    pub low_pass_frequency: f64,
    /// zeta_f of the low-pass
    pub low_pass_damping: f64,
    /// Limit of the rudder command [rad]
    pub rudder_limit: f64,
    /// Controller sample period [s]
    pub sample_period: f64,
    /// Off-heading alarm limit [rad]
    pub off_heading_limit: f64,
    /// Off-heading alarm delay [s]
    pub off_heading_delay: f64,
    /// +1: positive rudder turns the hull to increasing heading; -1: the other way. The
    /// controller works in turning rudder u = rudderDirection delta.
    pub rudder_direction: i32,
}

/// The parameters that may change after initialization (FMI variability "tunable");
/// a change takes effect at the next sample.
pub const TUNABLE: [&str; 3] = ["rudderLimit", "offHeadingLimit", "offHeadingDelay"];

impl Default for Parameters {
    /// Fossen's design (wn 0.025 rad/s, zeta 0.8) for the paper's ship at full load
    /// (Table 5: K = 0.0702 1/s, T = 141.6738 s), LadrcAutopilot's reference model
    /// (xi 1, wn 0.03 rad/s), the wave filter on (notch at 0.5 rad/s, zeta_n 0.1;
    /// Butterworth low-pass at 0.12 rad/s), a 35 deg rudder limit, 0.1 s sampling and a
    /// 10 deg / 20 s off-heading alarm.
    fn default() -> Self {
        Self {
            design_natural_frequency: 0.025,
            design_damping: 0.8,
            ship_gain: 0.0702,
            ship_time_constant: 141.6738,
            reference_damping: 1.0,
            reference_natural_frequency: 0.03,
            wave_filter: true,
            wave_frequency: 0.5,
            notch_damping: 0.1,
            low_pass_frequency: 0.12,
            low_pass_damping: std::f64::consts::FRAC_1_SQRT_2,
            rudder_limit: 35.0_f64.to_radians(),
            sample_period: 0.1,
            off_heading_limit: 10.0_f64.to_radians(),
            off_heading_delay: 20.0,
            rudder_direction: 1,
        }
    }
}

impl Parameters {
    /// Every Real parameter as (model-description name, value, rule); rudderDirection
    /// and waveFilter are not Reals.
    pub fn table(&self) -> [(&'static str, f64, Rule); 14] {
        use Rule::*;
        [
            (
                "designNaturalFrequency",
                self.design_natural_frequency,
                Positive,
            ),
            ("designDamping", self.design_damping, Positive),
            ("shipGain", self.ship_gain, Positive),
            ("shipTimeConstant", self.ship_time_constant, Positive),
            ("referenceDamping", self.reference_damping, Positive),
            (
                "referenceNaturalFrequency",
                self.reference_natural_frequency,
                Positive,
            ),
            ("waveFrequency", self.wave_frequency, Positive),
            ("notchDamping", self.notch_damping, UnitInterval),
            ("lowPassFrequency", self.low_pass_frequency, Positive),
            ("lowPassDamping", self.low_pass_damping, Positive),
            ("rudderLimit", self.rudder_limit, Positive),
            ("samplePeriod", self.sample_period, Positive),
            ("offHeadingLimit", self.off_heading_limit, Positive),
            ("offHeadingDelay", self.off_heading_delay, NonNegative),
        ]
    }

    /// `Err("<name>: <rule>")` for the first parameter that breaks its rule.
    pub fn validate(&self) -> Result<(), String> {
        for (name, value, rule) in self.table() {
            rule.check(value).map_err(|e| format!("{name}: {e}"))?;
        }
        check_rudder_direction(self.rudder_direction)
    }

    /// The names of the parameters that differ between `self` and `other`.
    pub fn changed(&self, other: &Self) -> Vec<&'static str> {
        let mut names: Vec<&'static str> = self
            .table()
            .iter()
            .zip(other.table().iter())
            .filter(|(a, b)| a.1.to_bits() != b.1.to_bits())
            .map(|(a, _)| a.0)
            .collect();
        if self.rudder_direction != other.rudder_direction {
            names.push("rudderDirection");
        }
        if self.wave_filter != other.wave_filter {
            names.push("waveFilter");
        }
        names
    }

    /// rudderDirection as a factor.
    pub fn direction(&self) -> f64 {
        f64::from(self.rudder_direction)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid() {
        Parameters::default().validate().unwrap();
    }

    #[test]
    fn every_rule_is_enforced() {
        type Breaks = fn(&mut Parameters);
        let breaking: [(&str, Breaks, &str); 15] = [
            (
                "designNaturalFrequency",
                |p| p.design_natural_frequency = 0.0,
                "> 0",
            ),
            ("designDamping", |p| p.design_damping = -0.8, "> 0"),
            ("shipGain", |p| p.ship_gain = 0.0, "> 0"),
            ("shipGain", |p| p.ship_gain = -0.07, "> 0"),
            ("shipTimeConstant", |p| p.ship_time_constant = 0.0, "> 0"),
            ("referenceDamping", |p| p.reference_damping = 0.0, "> 0"),
            (
                "referenceNaturalFrequency",
                |p| p.reference_natural_frequency = 0.0,
                "> 0",
            ),
            ("waveFrequency", |p| p.wave_frequency = 0.0, "> 0"),
            ("notchDamping", |p| p.notch_damping = 1.5, "[0, 1]"),
            ("lowPassFrequency", |p| p.low_pass_frequency = 0.0, "> 0"),
            ("lowPassDamping", |p| p.low_pass_damping = 0.0, "> 0"),
            ("rudderLimit", |p| p.rudder_limit = 0.0, "> 0"),
            ("samplePeriod", |p| p.sample_period = 0.0, "> 0"),
            ("offHeadingLimit", |p| p.off_heading_limit = 0.0, "> 0"),
            ("offHeadingDelay", |p| p.off_heading_delay = -1.0, ">= 0"),
        ];
        for (name, breaks, rule) in breaking {
            let mut p = Parameters::default();
            breaks(&mut p);
            let error = p.validate().unwrap_err();
            assert!(
                error.starts_with(&format!("{name}: ")) && error.contains(rule),
                "{error}"
            );
        }
        let p = Parameters {
            notch_damping: 0.0,
            off_heading_delay: 0.0,
            ..Parameters::default()
        };
        p.validate().unwrap();
        let p = Parameters {
            wave_frequency: f64::NAN,
            ..Parameters::default()
        };
        assert!(p.validate().is_err());
        let p = Parameters {
            rudder_direction: 0,
            ..Parameters::default()
        };
        assert!(p.validate().unwrap_err().starts_with("rudderDirection: "));
    }

    #[test]
    fn changed_names_the_parameters_that_differ() {
        let a = Parameters::default();
        let b = Parameters {
            rudder_limit: 0.3,
            wave_filter: false,
            rudder_direction: -1,
            ..a.clone()
        };
        assert_eq!(
            a.changed(&b),
            vec!["rudderLimit", "rudderDirection", "waveFilter"]
        );
        assert!(a.changed(&a.clone()).is_empty());
    }
}
