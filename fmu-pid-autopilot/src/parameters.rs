//! The autopilot's parameters: the struct, its defaults (the start values), its rules
//! (`min`, `max` and the `Rule` annotations) and `TUNABLE` (the parameters of variability
//! "tunable", which may change after initialization and take effect at the next sample)
//! are all generated from `model-descriptions/PidAutopilot.xml` by the build script, so
//! each parameter is declared once, there. The defaults: Fossen's design (wn 0.025 rad/s,
//! zeta 0.8) for the paper's ship at full load (Table 5: K = 0.0702 1/s, T = 141.6738 s),
//! LadrcAutopilot's reference model (xi 1, wn 0.03 rad/s), the wave filter on (notch at
//! 0.5 rad/s, zeta_n 0.1; Butterworth low-pass at 0.12 rad/s), a 35 deg rudder limit,
//! 0.1 s sampling and a 10 deg / 20 s off-heading alarm.

pub use crate::interface::parameters::{Parameters, TUNABLE};

impl Parameters {
    /// rudderDirection as a factor: +1, positive rudder turns the hull to increasing
    /// heading; -1 the other way. The controller works in turning rudder
    /// u = rudderDirection delta.
    pub fn direction(&self) -> f64 {
        f64::from(self.rudder_direction)
    }

    /// The design at rho = U / nominalSpeed (`heading_control::speed`, the Nomoto
    /// scaling): the design ship's K times rho and T over rho, the pole placement's and
    /// the reference model's natural frequencies and the wave filter's low-pass corner
    /// (it sits in the loop, so the whole loop keeps its shape) times rho; the notch
    /// stays on the waves. At rho = 1 the parameters themselves.
    pub fn at_speed(&self, ratio: f64) -> Parameters {
        Parameters {
            ship_gain: self.ship_gain * ratio,
            ship_time_constant: self.ship_time_constant / ratio,
            design_natural_frequency: self.design_natural_frequency * ratio,
            reference_natural_frequency: self.reference_natural_frequency * ratio,
            low_pass_frequency: self.low_pass_frequency * ratio,
            ..self.clone()
        }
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
            ("notchDamping", |p| p.notch_damping = 1.5, "<= 1"),
            ("lowPassFrequency", |p| p.low_pass_frequency = 0.0, "> 0"),
            ("lowPassDamping", |p| p.low_pass_damping = 0.0, "> 0"),
            ("rudderLimit", |p| p.rudder_limit = 0.0, "> 0"),
            ("samplePeriod", |p| p.sample_period = 0.0, ">= 0.001"),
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
