//! The calculated parameters: autoTune's rules, the wave loop's constraints.

use super::*;
use crate::parameters::SteeringMode;
use crate::sampled::wave_frequency::INITIAL_FREQUENCY;
use crate::design::loop_analysis::{LoopMargins, Margin};
use crate::design::wave_loop::tests::{with_lower_gain_margin, with_upper_gain_margin};
use crate::tests::test_ship::SHIPS;

fn tuned(ship: (f64, f64), convergence_time: f64) -> Parameters {
    Parameters {
        ship_gain: ship.0,
        ship_time_constant: ship.1,
        auto_tune: true,
        convergence_time,
        ..Parameters::default()
    }
}

/// Full load, the paper's gains: the wave loop's figures for the steering mode and
/// waveFrequency (or the estimator's starting value), none with the filter off.
#[test]
fn the_wave_loop_is_analysed_for_the_mode_and_frequency_in_use() {
    let c = CalculatedParameters::new(&Parameters::default()).unwrap();
    assert_eq!(c.wave_loop.wave_frequency, INITIAL_FREQUENCY);
    let expected = wave_loop_model(&Parameters::default(), &c.gains).analyse().unwrap();
    assert_eq!(c.wave_loop, expected);
    assert_eq!(expected.wave_frequency, INITIAL_FREQUENCY);
    let precise = Parameters { steering_mode: SteeringMode::Precise as i32, wave_frequency: 0.475, ..Parameters::default() };
    let p = CalculatedParameters::new(&precise).unwrap();
    assert_eq!(p.wave_loop.wave_frequency, 0.475);
    assert_ne!(p.wave_loop.margins.phase_margin, c.wave_loop.margins.phase_margin);
    // rudderDirection -1 with a hull K < 0 is the same loop.
    let mirrored = CalculatedParameters::new(
        &Parameters { rudder_direction: -1, ship_gain: -0.0702, ..Parameters::default() },
    )
    .unwrap();
    assert_eq!(mirrored.wave_loop, c.wave_loop);
    let off = CalculatedParameters::new(&Parameters { wave_filter: false, ..Parameters::default() }).unwrap();
    assert_eq!(off.wave_loop, WaveLoopAnalysis::not_computed());
}

/// With autoTune, the parameters in use are the given ones with autoTune's five
/// gains in place of theirs; without, the given ones.
#[test]
fn the_tuned_gains_replace_exactly_the_five_gains() {
    let given = tuned((0.0702, 377.0), 100.0);
    let c = CalculatedParameters::new(&given).unwrap();
    let g = &c.gains;
    let in_use = c.apply(&given);
    assert_eq!(
        [in_use.observer_bandwidth, in_use.control_bandwidth, in_use.control_gain, in_use.servo_rate_limit, in_use.servo_gain],
        [g.observer_bandwidth, g.control_bandwidth, g.control_gain, g.servo_rate_limit, g.servo_gain]
    );
    for (gain, given) in [
        (g.observer_bandwidth, given.observer_bandwidth),
        (g.control_bandwidth, given.control_bandwidth),
        (g.control_gain, given.control_gain),
        (g.servo_rate_limit, given.servo_rate_limit),
        (g.servo_gain, given.servo_gain),
    ] {
        assert_ne!(gain, given, "autoTune chose another value than the default");
    }
    let back = Parameters { observer_bandwidth: given.observer_bandwidth, control_bandwidth: given.control_bandwidth, control_gain: given.control_gain, servo_rate_limit: given.servo_rate_limit, servo_gain: given.servo_gain, ..in_use };
    assert_eq!(back, given);
    let plain = CalculatedParameters::new(&Parameters::default()).unwrap();
    assert_eq!(plain.apply(&Parameters::default()), Parameters::default());
}

/// Each loop's sampled stability is its own sampling bound; the loop as implemented
/// needs both break points within theirs, so between the two bounds it is not
/// stable although one of them is.
#[test]
fn the_loops_are_stable_when_sampled_within_their_own_bounds() {
    use crate::design::sampling_bound::{largest_sample_period, largest_sample_period_with};
    let c = CalculatedParameters::new(&Parameters::default()).unwrap();
    let [demand, heading] = [&c.implemented.at_rudder_demand, &c.implemented.at_heading].map(largest_sample_period);
    let (low, high) = (demand.min(heading), demand.max(heading));
    assert!(low < 0.95 * high, "the break points' bounds {demand} and {heading} s");
    let between = 0.5 * (low + high);
    assert!(!c.stable_when_sampled(between).implemented_loop);
    assert!(c.stable_when_sampled(0.99 * low).implemented_loop);
    assert!(!c.stable_when_sampled(high).implemented_loop);
    let paper = largest_sample_period(&c.analysis.margins);
    let wave = largest_sample_period_with(&c.wave_loop.margins, WAVE_FILTER_DELAY_SAMPLES);
    for h in [0.99 * paper, paper, 0.99 * wave, wave] {
        let stability = c.stable_when_sampled(h);
        assert_eq!(stability.paper_loop, h < paper, "{h}");
        assert_eq!(stability.wave_loop, h < wave, "{h}");
    }
}

/// autoTune designs on the paper's loop; its gains keep the wave loop within the
/// constraints for the nine loading conditions (as nominal ships), in every mode,
/// at the starting and at a low wave frequency: with the filter on it tunes
/// whatever it tunes with the filter off, to the same gains.
#[test]
fn auto_tune_gains_keep_the_wave_loop_within_the_constraints() {
    let mut tuned_count = 0;
    for ship in SHIPS {
        for convergence_time in [100.0, 200.0, 400.0] {
            let tuning = tuned(ship, convergence_time);
            let off = CalculatedParameters::new(&Parameters { wave_filter: false, ..tuning.clone() });
            for mode in [SteeringMode::Economy, SteeringMode::Normal, SteeringMode::Precise] {
                for wave_frequency in [0.0, 0.3] {
                    let parameters = Parameters { steering_mode: mode as i32, wave_frequency, ..tuning.clone() };
                    let on = CalculatedParameters::new(&parameters);
                    match (&off, &on) {
                        (Ok(off), Ok(on)) => {
                            assert_eq!(off.gains, on.gains);
                            let m = &on.wave_loop.margins;
                            assert!(m.stable && m.phase_margin.value >= tuning.minimum_phase_margin);
                            tuned_count += 1;
                        }
                        (Err(a), Err(b)) => assert_eq!(a, b),
                        _ => panic!("{ship:?} {convergence_time} {mode:?}: {off:?} vs {on:?}"),
                    }
                }
            }
        }
    }
    assert!(tuned_count >= 6 * 9, "{tuned_count}");
}

/// The wave loop check names the loop and the constraint it breaks.
#[test]
fn a_wave_loop_outside_the_constraints_fails_auto_tune_naming_it() {
    let c = CalculatedParameters::new(&Parameters::default()).unwrap();
    let model = wave_loop_model(&Parameters::default(), &c.gains);
    let pm = c.wave_loop.margins.phase_margin.value;
    let strict = Parameters { minimum_phase_margin: pm + 0.01, ..Parameters::default() };
    let error = check_wave_loop(&model, &Ok(c.wave_loop.clone()), &strict).unwrap_err();
    assert!(error.starts_with("autoTune: ") && error.contains("wave filter") && error.contains("minimumPhaseMargin"), "{error}");
    let loose = Parameters { minimum_phase_margin: pm - 0.01, ..Parameters::default() };
    check_wave_loop(&model, &Ok(c.wave_loop.clone()), &loose).unwrap();
    // The ship 4 x the gain b0 expects: unstable.
    let unstable = WaveLoop { ship_gain: 4.0 * model.ship_gain, control_gain: model.ship_gain / model.ship_time_constant, ..model };
    let error = check_wave_loop(&unstable, &unstable.analyse(), &loose).unwrap_err();
    assert!(error.contains("unstable"), "{error}");
    let error = check_wave_loop(&model, &Err("wave loop analysis: x".into()), &loose).unwrap_err();
    assert!(error.starts_with("autoTune: wave loop analysis"), "{error}");
}

/// The wave loop's constraints bind at their bounds, not inside them: a phase margin
/// equal to minimumPhaseMargin passes; an upper gain margin g passes at
/// minimumGainMargin g and 0.99 g and fails at 1.01 g; a lower gain margin l passes
/// at 0.99 / l and fails at 1.01 / l, and a lower margin of 0.5 passes
/// minimumGainMargin 2 (the product exactly 1). The loops are the wave loop tests'
/// with an upper and with a lower gain margin.
#[test]
fn the_wave_loop_constraints_bind_at_their_bounds() {
    let c = CalculatedParameters::new(&Parameters::default()).unwrap();
    let model = wave_loop_model(&Parameters::default(), &c.gains);
    let pm = c.wave_loop.margins.phase_margin.value;
    let at_pm = Parameters { minimum_phase_margin: pm, ..Parameters::default() };
    check_wave_loop(&model, &Ok(c.wave_loop.clone()), &at_pm).unwrap();

    let check = |m: &WaveLoop, minimum_gain_margin: f64| {
        let tuning = Parameters { minimum_phase_margin: f64::NEG_INFINITY, minimum_gain_margin, ..Parameters::default() };
        check_wave_loop(m, &m.analyse(), &tuning)
    };
    let upper = with_upper_gain_margin();
    let margins = upper.analyse().unwrap().margins;
    assert!(margins.stable && margins.lower_gain_margin.is_none());
    let g = margins.gain_margin.unwrap().value;
    check(&upper, g).unwrap();
    check(&upper, 0.99 * g).unwrap();
    let error = check(&upper, 1.01 * g).unwrap_err();
    assert!(error.contains("< minimumGainMargin") && !error.contains("lower"), "{error}");

    let conditional = with_lower_gain_margin();
    let margins = conditional.analyse().unwrap().margins;
    assert!(margins.stable && margins.gain_margin.is_none());
    let l = margins.lower_gain_margin.unwrap().value;
    check(&conditional, 0.99 / l).unwrap();
    let error = check(&conditional, 1.01 / l).unwrap_err();
    assert!(error.contains("lower gain margin") && error.contains("> 1/minimumGainMargin"), "{error}");
    // At the bound itself, where the product is exactly 1: a lower margin of 0.5 and
    // minimumGainMargin 2 pass, the next float above 2 does not.
    let at_half = LoopMargins {
        lower_gain_margin: Some(Margin { value: 0.5, frequency: 0.01 }),
        ..margins
    };
    let tuning = |minimum_gain_margin: f64| Parameters {
        minimum_phase_margin: f64::NEG_INFINITY,
        minimum_gain_margin,
        ..Parameters::default()
    };
    assert!(failed_margins(&at_half, &tuning(2.0)).is_empty());
    assert_eq!(failed_margins(&at_half, &tuning(2f64.next_up())).len(), 1);
}
