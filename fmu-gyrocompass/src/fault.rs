//! The scripted fault: which one (the `fault` enumeration), when it acts and what it
//! does to the outputs of an update.

use crate::Parameters;
use heading_control::clock::TOLERANCE;

/// The items of the `GyroFault` enumeration of GyroCompass.xml, generated from it:
/// `None`; `Freeze` (heading and rateOfTurn held, flags valid); `Invalid`
/// (headingValid and rateOfTurnValid false, heading and rateOfTurn held); `Jump`
/// (heading plus faultSize [rad]); `Drift` (heading plus faultSize [rad/s] times the
/// time since faultTime).
pub use crate::binding::GyroFault as Fault;

impl Fault {
    /// The fault of the parameters.
    pub fn of(parameters: &Parameters) -> Result<Fault, String> {
        Fault::from_item(parameters.fault).ok_or_else(|| format!("fault: {} is no item of GyroFault", parameters.fault))
    }
}

/// What the fault does at one update.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Effect {
    None,
    /// Hold heading and rateOfTurn; `valid` is what the flags say.
    Hold { valid: bool },
    /// Add this angle [rad] to the heading.
    Offset(f64),
}

/// The effect of the parameters' fault at the update instant `time` [s] of a clock with
/// `sample_period` [s]. The fault acts at the updates at or after faultTime and, unless
/// faultDuration is 0 (until the end), before faultTime + faultDuration; an instant
/// within `TOLERANCE` sample periods early counts as reaching it, as the sample clock
/// counts communication points.
pub fn effect(parameters: &Parameters, time: f64, sample_period: f64) -> Effect {
    let Some(fault) = Fault::from_item(parameters.fault) else { return Effect::None };
    let early = TOLERANCE * sample_period;
    let since = time - parameters.fault_time;
    let started = since >= -early;
    let ended = parameters.fault_duration > 0.0 && since >= parameters.fault_duration - early;
    if fault == Fault::None || !started || ended {
        return Effect::None;
    }
    match fault {
        Fault::None => Effect::None,
        Fault::Freeze => Effect::Hold { valid: true },
        Fault::Invalid => Effect::Hold { valid: false },
        Fault::Jump => Effect::Offset(parameters.fault_size),
        // Not before faultTime, even at an instant that counts as reaching it.
        Fault::Drift => Effect::Offset(parameters.fault_size * since.max(0.0)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn script(fault: Fault, time: f64, duration: f64, size: f64) -> Parameters {
        let item = [Fault::None, Fault::Freeze, Fault::Invalid, Fault::Jump, Fault::Drift]
            .iter()
            .position(|&f| f == fault)
            .unwrap() as i32;
        Parameters { fault: item, fault_time: time, fault_duration: duration, fault_size: size, ..Parameters::default() }
    }

    #[test]
    fn each_item_is_its_fault() {
        for (item, fault) in [(0, Fault::None), (1, Fault::Freeze), (2, Fault::Invalid), (3, Fault::Jump), (4, Fault::Drift)] {
            assert_eq!(Fault::from_item(item), Some(fault));
            assert_eq!(Fault::of(&Parameters { fault: item, ..Parameters::default() }), Ok(fault));
        }
        assert_eq!(Fault::from_item(5), None);
        assert!(Fault::of(&Parameters { fault: -1, ..Parameters::default() }).unwrap_err().contains("no item"));
    }

    #[test]
    fn a_fault_acts_from_its_time_for_its_duration() {
        let jump = script(Fault::Jump, 10.0, 5.0, 0.1);
        let at = |t: f64| effect(&jump, t, 0.1);
        assert_eq!(at(9.9), Effect::None);
        assert_eq!(at(10.0), Effect::Offset(0.1));
        assert_eq!(at(10.0 - 0.5e-5), Effect::Offset(0.1), "within the tolerance counts as reached");
        assert_eq!(at(14.9), Effect::Offset(0.1));
        assert_eq!(at(15.0), Effect::None, "ended at faultTime + faultDuration");
        // Duration 0: until the end.
        let forever = script(Fault::Jump, 10.0, 0.0, 0.1);
        assert_eq!(effect(&forever, 1e9, 0.1), Effect::Offset(0.1));
        assert_eq!(effect(&forever, 9.0, 0.1), Effect::None);
    }

    #[test]
    fn each_fault_has_its_effect() {
        assert_eq!(effect(&script(Fault::None, 0.0, 0.0, 1.0), 5.0, 0.1), Effect::None);
        assert_eq!(effect(&script(Fault::Freeze, 0.0, 0.0, 1.0), 5.0, 0.1), Effect::Hold { valid: true });
        assert_eq!(effect(&script(Fault::Invalid, 0.0, 0.0, 1.0), 5.0, 0.1), Effect::Hold { valid: false });
        assert_eq!(effect(&script(Fault::Jump, 0.0, 0.0, -0.2), 5.0, 0.1), Effect::Offset(-0.2));
        let drift = script(Fault::Drift, 2.0, 0.0, 0.01);
        let Effect::Offset(offset) = effect(&drift, 5.0, 0.1) else { panic!() };
        assert!((offset - 0.03).abs() < 1e-15);
        assert_eq!(effect(&drift, 2.0 - 1e-6, 0.1), Effect::Offset(0.0), "no drift before faultTime");
    }
}
