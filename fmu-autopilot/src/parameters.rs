//! The autopilot's parameters: the struct, its defaults (the start values: the paper's
//! section 6.3 set, a 35 deg rudder limit, a 0.1 s sample period, a 10 deg / 20 s
//! off-heading alarm; for the loop analysis and autoTune the full-load ship of Table 5
//! and the specification of docs/analysis.md), its rules (`min`, `max` and the `Rule`
//! annotations) and `TUNABLE` are all generated from
//! `model-descriptions/LadrcAutopilot.xml` by the build script, so each parameter is
//! declared once, there. What the XML cannot say is here: the steering modes' observer
//! bandwidths, and which parameters autoTune chooses.

pub use crate::interface::parameters::{Parameters, TUNABLE};

/// The parameters autoTune sets, by model-description name: with autoTune on they are
/// chosen at initialization and held from then on.
pub const TUNED_PARAMETERS: [&str; 5] = [
    "observerBandwidth",
    "controlBandwidth",
    "controlGain",
    "servoRateLimit",
    "servoGain",
];

/// The steering modes of the wave-filtering autopilot (the `SteeringMode` items of the
/// XML, generated from it): a lower LF observer bandwidth behind the wave filter asks
/// for less rudder in waves and holds the course less tightly. The calm-water turn is set
/// by the reference model and feed-forward.
pub use crate::binding::SteeringMode;

impl SteeringMode {
    /// The LF observer bandwidth wo of the wave observer [rad/s]: chosen on the
    /// linearized loop with the Pierson-Moskowitz wave heading of NomotoShip
    /// (docs/wave-filtering.md: rudder travel against LF heading error, Hs 3-7 m).
    pub fn observer_bandwidth(self) -> f64 {
        match self {
            Self::Economy => 0.05,
            Self::Normal => 0.08,
            Self::Precise => 0.15,
        }
    }
}

impl Parameters {
    /// rudderDirection as a factor: +1, positive rudder turns the hull to increasing
    /// heading (Nomoto K > 0); -1 the other way. The controller works in "turning
    /// rudder" u = rudderDirection delta: the measured rudder fed to the observer is
    /// multiplied by it, and so are the demand and the command it gives, so b0 > 0 for
    /// either hull.
    pub fn direction(&self) -> f64 {
        f64::from(self.rudder_direction)
    }

    /// The design at rho = U / nominalSpeed (`heading_control::speed`, the Nomoto
    /// scaling): the design ship's K times rho and T over rho, b0 times rho^2, the
    /// control, observer and reference bandwidths times rho (and, in `Design`, the
    /// steering modes' LF observer bandwidths). At rho = 1 the parameters themselves.
    pub fn at_speed(&self, ratio: f64) -> Parameters {
        Parameters {
            control_gain: self.control_gain * ratio * ratio,
            control_bandwidth: self.control_bandwidth * ratio,
            observer_bandwidth: self.observer_bandwidth * ratio,
            reference_natural_frequency: self.reference_natural_frequency * ratio,
            ship_gain: self.ship_gain * ratio,
            ship_time_constant: self.ship_time_constant / ratio,
            ..self.clone()
        }
    }

    /// steeringMode as a mode. The XML's items are 1..3 (its min and max), which
    /// `validate` and the export layer keep; any other value counts as normal.
    pub fn mode(&self) -> SteeringMode {
        SteeringMode::from_item(self.steering_mode).unwrap_or(SteeringMode::Normal)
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
        let breaking: [(&str, Breaks, &str); 22] = [
            ("observerBandwidth", |p| p.observer_bandwidth = 0.0, "> 0"),
            ("controlBandwidth", |p| p.control_bandwidth = -0.04, "> 0"),
            ("controlGain", |p| p.control_gain = 0.0, ">= 0.000000001"),
            ("controlGain", |p| p.control_gain = -0.00065, ">= 0.000000001"),
            ("servoRateLimit", |p| p.servo_rate_limit = 0.0, "> 0"),
            ("servoGain", |p| p.servo_gain = 0.0, "> 0"),
            ("steeringTimeConstant", |p| p.steering_time_constant = 0.0, "> 0"),
            ("referenceDamping", |p| p.reference_damping = 0.0, "> 0"),
            ("referenceNaturalFrequency", |p| p.reference_natural_frequency = 0.0, "> 0"),
            ("rudderLimit", |p| p.rudder_limit = 0.0, "> 0"),
            ("samplePeriod", |p| p.sample_period = 0.0, ">= 0.001"),
            ("offHeadingLimit", |p| p.off_heading_limit = 0.0, "> 0"),
            ("offHeadingDelay", |p| p.off_heading_delay = -1.0, ">= 0"),
            ("waveFrequency", |p| p.wave_frequency = -0.5, ">= 0"),
            ("shipGain", |p| p.ship_gain = 0.0, "!= 0"),
            ("shipTimeConstant", |p| p.ship_time_constant = 0.0, "> 0"),
            ("designHeadingChange", |p| p.design_heading_change = -0.1, ">= 0"),
            ("minimumGainMargin", |p| p.minimum_gain_margin = 0.5, ">= 1"),
            ("waveBandEdge", |p| p.wave_band_edge = f64::NAN, "finite"),
            ("rudderDirection", |p| p.rudder_direction = 0, "!= 0"),
            ("steeringMode", |p| p.steering_mode = 0, ">= 1"),
            ("steeringMode", |p| p.steering_mode = 4, "<= 3"),
        ];
        for (name, breaks, rule) in breaking {
            let mut p = Parameters::default();
            breaks(&mut p);
            let error = p.validate().unwrap_err();
            assert!(error.starts_with(&format!("{name}: ")) && error.contains(rule), "{error}");
        }
        let mut p = Parameters { off_heading_delay: 0.0, ..Parameters::default() };
        p.validate().unwrap();
        p.observer_bandwidth = f64::NAN;
        assert!(p.validate().is_err());
        let negative_hull = Parameters { rudder_direction: -1, ship_gain: -0.07, ..Parameters::default() };
        negative_hull.validate().unwrap();
    }

    #[test]
    fn the_modes_are_the_items_of_the_xml() {
        for (value, mode) in [(1, SteeringMode::Economy), (2, SteeringMode::Normal), (3, SteeringMode::Precise)] {
            let p = Parameters { steering_mode: value, ..Parameters::default() };
            assert_eq!(p.mode(), mode);
            assert_eq!(mode as i32, value);
        }
        assert_eq!(Parameters::default().mode(), SteeringMode::Normal);
    }
}
