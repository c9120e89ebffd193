//! The nine loading conditions of the simulated ship "M" (57,000 dwt bulk carrier,
//! Lpp 185 m, beam 32.26 m), Table 5 of the paper, in order of increasing draft.
//! The FMI Enumeration `loadingCondition` indexes them 1..9; 0 means custom K and T.

/// One row of Table 5.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoadingCondition {
    /// The item name of the `LoadingCondition` enumeration in NomotoShip.xml.
    pub name: &'static str,
    /// Draft [m].
    pub draft: f64,
    /// Displacement volume [m^3].
    pub displacement: f64,
    /// Ship speed [m/s] (ballast 14.0 kn, full load 13.5 kn).
    pub ship_speed: f64,
    /// Nomoto gain K [1/s] (eq. 2).
    pub nomoto_gain: f64,
    /// Nomoto time constant T [s] (eq. 2).
    pub nomoto_time_constant: f64,
}

/// The enumeration value that selects the user's `nomotoGain` and `nomotoTimeConstant`
/// (the item value of the XML's `LoadingCondition`, through its generated enum).
pub const CUSTOM: i32 = crate::binding::LoadingCondition::Custom as i32;

const fn row(
    name: &'static str,
    draft: f64,
    displacement: f64,
    ship_speed: f64,
    nomoto_gain: f64,
    nomoto_time_constant: f64,
) -> LoadingCondition {
    LoadingCondition {
        name,
        draft,
        displacement,
        ship_speed,
        nomoto_gain,
        nomoto_time_constant,
    }
}

/// Table 5, enumeration values 1..9 in this order.
pub const LOADING_CONDITIONS: [LoadingCondition; 9] = [
    row("ballast_6_3m", 6.3, 30046.3, 7.2, 0.1385, 166.191),
    row("ballast_6_8m", 6.8, 32655.0, 7.2, 0.1663, 202.6424),
    row("ballast_8_0m", 8.0, 39011.6, 7.2, 0.412, 525.1182),
    row("half_9_5m", 9.5, 47165.7, 7.07, 0.4359, 616.5128),
    row("half_10_0m", 10.0, 49934.8, 7.07, 0.2285, 343.1596),
    row("half_10_5m", 10.5, 52729.8, 7.07, 0.1567, 248.712),
    row("full_10_9m", 10.9, 54979.4, 6.945, 0.1258, 215.5702),
    row("full_11_4m", 11.4, 57803.8, 6.945, 0.1033, 185.6271),
    row("full_12_8m", 12.8, 65773.5, 6.945, 0.0702, 141.6738),
];

/// The condition for enumeration value 1..9; `None` for [`CUSTOM`] and anything else.
pub fn loading_condition(value: i32) -> Option<&'static LoadingCondition> {
    usize::try_from(value)
        .ok()
        .and_then(|i| i.checked_sub(1))
        .and_then(|i| LOADING_CONDITIONS.get(i))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conditions_are_indexed_by_increasing_draft() {
        assert!(loading_condition(CUSTOM).is_none());
        assert!(loading_condition(10).is_none());
        assert!(loading_condition(-1).is_none());
        assert_eq!(loading_condition(1).unwrap().draft, 6.3);
        assert_eq!(loading_condition(9).unwrap().draft, 12.8);
        for pair in LOADING_CONDITIONS.windows(2) {
            assert!(pair[0].draft < pair[1].draft);
            assert!(pair[0].displacement < pair[1].displacement);
        }
        // The rule of the XML (its enumeration items) allows custom and exactly these.
        let rule = |value| crate::parameters::check_integer(crate::vr::LOADING_CONDITION, value);
        assert!(rule(CUSTOM).is_ok() && rule(LOADING_CONDITIONS.len() as i32).is_ok());
        assert!(rule(LOADING_CONDITIONS.len() as i32 + 1).is_err() && rule(-1).is_err());
    }

    /// The K/T column of PAPER-NOTES.md Table 5 was computed separately from K and T;
    /// agreement to its printed digits catches a transcription slip in either column.
    #[test]
    fn gain_over_time_constant_matches_the_printed_ratio() {
        let printed = [
            0.000833, 0.000821, 0.000785, 0.000707, 0.000666, 0.000630, 0.000584, 0.000556,
            0.000496,
        ];
        for (condition, ratio) in LOADING_CONDITIONS.iter().zip(printed) {
            let computed = condition.nomoto_gain / condition.nomoto_time_constant;
            assert!(
                (computed - ratio).abs() <= 0.6e-6,
                "{}: K/T = {computed}, printed {ratio}",
                condition.name
            );
        }
    }

    /// Speeds by loading: ballast 7.2 m/s (14.0 kn), half 7.07 m/s, full 6.945 m/s (13.5 kn).
    #[test]
    fn speeds_follow_the_loading_group() {
        for condition in &LOADING_CONDITIONS {
            let expected = match condition.name.split('_').next().unwrap() {
                "ballast" => 14.0 * 1852.0 / 3600.0,
                "half" => 7.07,
                "full" => 13.5 * 1852.0 / 3600.0,
                other => panic!("unknown group {other}"),
            };
            assert!(
                (condition.ship_speed - expected).abs() < 0.005,
                "{}",
                condition.name
            );
        }
    }

    #[test]
    fn names_match_the_model_description_enumeration() {
        let xml = crate::MODEL_DESCRIPTION;
        let description = fmi2_description::parse(xml).unwrap();
        let variable = description.by_name("loadingCondition").unwrap();
        let mut expected = vec![("custom".to_string(), CUSTOM)];
        for (i, condition) in LOADING_CONDITIONS.iter().enumerate() {
            expected.push((condition.name.to_string(), i as i32 + 1));
        }
        assert_eq!(variable.enumeration_items, expected);
        // The generated enum has the same items, in the same order.
        let generated: Vec<(String, i32)> =
            crate::binding::LoadingCondition::ITEMS.iter().map(|item| (item.name().to_string(), item.item())).collect();
        assert_eq!(generated, expected);
    }
}
