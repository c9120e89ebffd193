//! The rules a parameter's value must keep, with the text an FMI error line gives
//! when one is broken (both autopilots check their parameters by them).

/// What a parameter's value must satisfy (besides being finite).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rule {
    Positive,
    NonNegative,
    NonZero,
    AtLeastOne,
    UnitInterval,
}

impl Rule {
    /// `Err` with the rule's text when `value` breaks it.
    pub fn check(self, value: f64) -> Result<(), String> {
        let ok = value.is_finite()
            && match self {
                Rule::Positive => value > 0.0,
                Rule::NonNegative => value >= 0.0,
                Rule::NonZero => value != 0.0,
                Rule::AtLeastOne => value >= 1.0,
                Rule::UnitInterval => (0.0..=1.0).contains(&value),
            };
        if ok {
            Ok(())
        } else {
            Err(match self {
                Rule::Positive => format!("must be > 0 and finite, got {value}"),
                Rule::NonNegative => format!("must be >= 0 and finite, got {value}"),
                Rule::NonZero => format!("must be != 0 and finite, got {value}"),
                Rule::AtLeastOne => format!("must be >= 1 and finite, got {value}"),
                Rule::UnitInterval => format!("must be in [0, 1], got {value}"),
            })
        }
    }
}

/// rudderDirection must be +1 or -1.
pub fn check_rudder_direction(direction: i32) -> Result<(), String> {
    if direction == 1 || direction == -1 {
        Ok(())
    } else {
        Err(format!("rudderDirection: must be +1 or -1, got {direction}"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_rule_accepts_its_values_and_names_itself_otherwise() {
        let cases = [
            (Rule::Positive, 1e-9, 0.0, "> 0"),
            (Rule::NonNegative, 0.0, -1e-9, ">= 0"),
            (Rule::NonZero, -1e-9, 0.0, "!= 0"),
            (Rule::AtLeastOne, 1.0, 0.999, ">= 1"),
            (Rule::UnitInterval, 1.0, 1.001, "[0, 1]"),
        ];
        for (rule, good, bad, text) in cases {
            rule.check(good).unwrap();
            assert!(rule.check(bad).unwrap_err().contains(text), "{rule:?}");
            assert!(rule.check(f64::NAN).is_err() && rule.check(f64::INFINITY).is_err(), "{rule:?}");
        }
        assert!(Rule::UnitInterval.check(-0.1).is_err());
        check_rudder_direction(-1).unwrap();
        check_rudder_direction(1).unwrap();
        assert!(check_rudder_direction(0).unwrap_err().contains("+1 or -1"));
    }
}
