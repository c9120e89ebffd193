//! Tests of one sample (`sampled.rs`): the restored wave state, the turn and seaway
//! decisions, the wave observer kept or redesigned, the switch between the LESO and the
//! wave observer, and the bumpless parameter changes.

use super::*;

fn design(wave_filter: bool) -> Design {
    Design::new(&Parameters { wave_filter, ..Parameters::default() })
}

/// The state `samples` samples from the start with `design` and the inputs of each.
fn run(design: &Design, samples: u64, inputs: impl Fn(u64) -> Inputs) -> ControllerState {
    let mut state = sample(design, None, None, &inputs(0), 0).0;
    for index in 1..samples {
        state = sample(design, Some(design), Some(&state), &inputs(index), index).0;
    }
    state
}

/// The state after a few samples of a ship swinging about its heading.
fn state_after_samples(design: &Design) -> ControllerState {
    run(design, 20, |index| {
        let heading = 0.3 + 0.01 * (0.7 * index as f64).sin();
        Inputs { heading_setpoint: 0.4, heading, rudder_angle: 0.01, ..Inputs::default() }
    })
}

fn edited(state: &ControllerState, edit: impl FnOnce(&mut WaveState)) -> ControllerState {
    let mut edited = state.clone();
    edit(edited.wave.as_mut().unwrap());
    edited
}

/// `check_wave_state` (a restored FMU state) takes exactly the wave filter's memory
/// that the design can leave behind, and names what is wrong otherwise.
#[test]
fn a_restored_wave_state_must_be_one_the_design_leaves() {
    let (on, off) = (design(true), design(false));
    let filtered = state_after_samples(&on);
    let plain = state_after_samples(&off);
    assert_eq!(filtered.check_wave_state(&on), Ok(()));
    assert_eq!(plain.check_wave_state(&off), Ok(()));
    assert!(filtered.check_wave_state(&off).unwrap_err().contains("waveFilter is off"));
    assert!(plain.check_wave_state(&on).unwrap_err().contains("no wave state"));

    let not_finite = |state: ControllerState| {
        assert_eq!(state.check_wave_state(&on), Err("the wave filter's state is not finite".to_string()));
    };
    for i in 0..STATES {
        not_finite(edited(&filtered, |w| w.estimates[i] = f64::INFINITY));
    }
    for i in 0..2 {
        not_finite(edited(&filtered, |w| w.measurement[i] = f64::NAN));
    }
    not_finite(edited(&filtered, |w| w.estimator.frequency = f64::NAN));

    // The observer's and the estimator's frequency each in (0, 3], the top included.
    let frequency = filtered.wave.as_ref().unwrap().observer.wave_frequency;
    let outside = |state: ControllerState| {
        let error = state.check_wave_state(&on).unwrap_err();
        assert!(error.contains("is outside (0, 3]"), "{error}");
    };
    for bad in [0.0, -0.1, 3.0 + 1e-9] {
        outside(edited(&filtered, |w| w.observer.wave_frequency = bad));
        outside(edited(&filtered, |w| w.estimator.frequency = bad));
    }
    let at_the_top = edited(&filtered, |w| {
        w.observer = on.wave_observer(3.0, Turn::None).unwrap();
        w.estimator.frequency = 3.0;
    });
    assert_eq!(at_the_top.check_wave_state(&on), Ok(()));

    // The observer must be the design's for its frequency, in a turn of any kind or not.
    let turning = edited(&filtered, |w| w.observer = on.wave_observer(frequency, Turn::Turning).unwrap());
    let limited = edited(&filtered, |w| w.observer = on.wave_observer(frequency, Turn::RudderLimited).unwrap());
    assert_eq!(turning.check_wave_state(&on), Ok(()));
    assert_eq!(limited.check_wave_state(&on), Ok(()));
    let other_gain = Design::new(&Parameters { control_gain: 2.0 * on.parameters.control_gain, ..on.parameters.clone() });
    let foreign = edited(&filtered, |w| w.observer = other_gain.wave_observer(frequency, Turn::None).unwrap());
    assert_eq!(
        foreign.check_wave_state(&on),
        Err("the wave observer is not the one the design gives for its frequency".to_string())
    );
}

/// A turn for the wave observer's bandwidth and for the frequency estimator: a
/// reference moving faster than, or a setpoint further than, each threshold (either
/// sign), and not at the threshold itself.
#[test]
fn a_turn_is_the_reference_moving_or_the_setpoint_away() {
    let degrees = f64::to_radians;
    for (is_turn, rate, away) in [
        (still_turning as fn(&ReferenceState, f64) -> bool, degrees(0.01), degrees(0.2)),
        (turning, degrees(0.05), degrees(1.0)),
    ] {
        let at = |rate: f64, away: f64| is_turn(&ReferenceState { heading: 0.0, rate }, away);
        assert!(!at(0.0, 0.0));
        for sign in [1.0, -1.0] {
            assert!(!at(sign * rate, 0.0) && at(sign * rate * 1.001, 0.0));
            assert!(!at(0.0, sign * away) && at(0.0, sign * away * 1.001));
        }
    }
}

/// The wave observer is kept while it is the design's for the turn or its absence
/// and the wave frequency has moved by at most `REDESIGN_FRACTION`, and designed
/// anew otherwise.
#[test]
fn the_wave_observer_is_redesigned_when_the_frequency_or_the_turn_moves_it() {
    let on = design(true);
    let old = on.wave_observer(0.5, Turn::None).unwrap();
    let kept = |frequency: f64, turn: Turn| on.wave_observer_for(&old, frequency, turn) == old;
    for within in [0.5, 0.5 * (1.0 + 0.8 * REDESIGN_FRACTION), 0.5 * (1.0 - 0.8 * REDESIGN_FRACTION)] {
        assert!(kept(within, Turn::None), "{within}");
    }
    for outside in [0.5 * (1.0 + 1.2 * REDESIGN_FRACTION), 0.5 * (1.0 - 1.2 * REDESIGN_FRACTION), 0.7] {
        let new = on.wave_observer_for(&old, outside, Turn::None);
        assert_eq!(new, on.wave_observer(outside, Turn::None).unwrap(), "{outside}");
    }
    // A turn widens the bandwidth, at the same frequency: to the precise mode's, and in
    // a rudder-limited turn to RUDDER_LIMITED_TURN_BANDWIDTH; the speed schedule scales it.
    assert_eq!(on.wave_observer_bandwidth(Turn::None), SteeringMode::Normal.observer_bandwidth());
    assert_eq!(on.wave_observer_bandwidth(Turn::Turning), SteeringMode::Precise.observer_bandwidth());
    assert_eq!(on.wave_observer_bandwidth(Turn::RudderLimited), RUDDER_LIMITED_TURN_BANDWIDTH);
    let scheduled = Design::scheduled(&on.parameters, 0.5);
    assert_eq!(scheduled.wave_observer_bandwidth(Turn::RudderLimited), 0.5 * RUDDER_LIMITED_TURN_BANDWIDTH);
    for turn in [Turn::Turning, Turn::RudderLimited] {
        assert!(!kept(0.5, turn));
        assert_eq!(on.wave_observer_for(&old, 0.5, turn), on.wave_observer(0.5, turn).unwrap());
        let turning = on.wave_observer(0.5, turn).unwrap();
        assert_eq!(on.wave_observer_for(&turning, 0.501, turn), turning);
    }
}

/// In a seaway from 0.01 deg RMS of wave motion, back in calm water below 0.005
/// deg, and in between as before (docs/wave-filtering.md).
#[test]
fn the_seaway_starts_at_a_hundredth_of_a_degree_and_ends_at_half_that() {
    let degrees = f64::to_radians;
    for was in [false, true] {
        assert!(in_seaway(degrees(0.01) * 1.001, was) && in_seaway(degrees(0.05), was));
        assert!(!in_seaway(degrees(0.005) * 0.999, was) && !in_seaway(0.0, was));
        assert_eq!(in_seaway(degrees(0.01) * 0.999, was), was);
        assert_eq!(in_seaway(degrees(0.005) * 1.001, was), was);
    }
}

/// A new setpoint input is taken at the sample that sees it, unwrapped the short way
/// from phi_d; an unchanged one keeps its unwrapped value.
#[test]
fn a_new_setpoint_is_taken_at_once_the_short_way() {
    let off = design(false);
    let inputs = |heading_setpoint: f64| Inputs { heading_setpoint, heading: 0.1, rudder_angle: 0.0, ..Inputs::default() };
    let (first, _) = sample(&off, None, None, &inputs(0.1), 0);
    assert_eq!(first.setpoint, 0.1);
    let (turned, _) = sample(&off, Some(&off), Some(&first), &inputs(TAU - 0.2), 1);
    assert!((turned.setpoint + 0.2).abs() < 1e-12, "{}", turned.setpoint);
    assert_eq!(turned.setpoint_input, TAU - 0.2);
    // Kept while the input stays, wherever phi_d goes meanwhile.
    let mut moved = turned.clone();
    moved.reference.heading = 3.5;
    let (kept, _) = sample(&off, Some(&off), Some(&moved), &inputs(TAU - 0.2), 2);
    assert_eq!(kept.setpoint, turned.setpoint);
}

/// Where the autopilot switches between the paper's LESO and the wave observer
/// (into a seaway as wave motion appears, and back as it dies away), the demand is
/// the one the previous sample's choice of estimates gives, so the switch is
/// bumpless; elsewhere no offset is added.
#[test]
fn the_switch_into_and_out_of_a_seaway_keeps_the_demand() {
    let on = design(true);
    let faster = with(&on, |p| p.control_bandwidth *= 1.5);
    let mut state: Option<ControllerState> = None;
    let mut switches = Vec::new();
    for index in 0..15_000u64 {
        let t = index as f64 * on.parameters.sample_period;
        let waves = if t < 300.0 { 0.05_f64.to_radians() * (0.6 * t).sin() } else { 0.0 };
        let inputs = Inputs { heading_setpoint: 0.3, heading: 0.3 + waves, rudder_angle: 0.0, ..Inputs::default() };
        if let Some(previous) = state.as_ref() {
            let was = previous.wave.as_ref().unwrap().seaway;
            let now = estimate(&on, Some(previous), &inputs);
            let wave = now.wave.as_ref().unwrap();
            let choice = |seaway: bool| if seaway { [wave.estimates[0], wave.estimates[1], wave.estimates[2]] } else { now.z };
            if wave.seaway == was {
                assert_eq!(now.switch_offset, 0.0, "sample {index}");
            } else {
                let before = on.law.demand(&choice(was), &now.desired);
                assert_ne!(now.switch_offset, 0.0, "sample {index}: no jump to take up");
                assert!((now.demand + now.switch_offset - before).abs() < 1e-15, "sample {index}");
                switches.push(wave.seaway);
                // A parameter change at the switch is bumpless too.
                let (_, kept) = sample(&on, Some(&on), Some(previous), &inputs, index);
                let (_, retuned) = sample(&faster, Some(&on), Some(previous), &inputs, index);
                assert!((retuned.rudder_demand - kept.rudder_demand).abs() < 1e-15, "sample {index}");
                let carried = previous.demand_offset * on.offset_decay;
                assert!((kept.rudder_demand - (before + carried)).abs() < 1e-15, "sample {index}");
            }
        }
        state = Some(sample(&on, Some(&on), state.as_ref(), &inputs, index).0);
    }
    assert_eq!(switches, [true, false]);
}

/// Samples of a ship 0.2 rad off its setpoint with `design`, and the inputs.
fn off_the_setpoint(design: &Design, samples: u64) -> (ControllerState, Inputs) {
    // Started with the rudder amidships, then held at 0.02 rad.
    let inputs = Inputs { heading_setpoint: 0.3, heading: 0.1, rudder_angle: 0.02, ..Inputs::default() };
    let started = |k: u64| if k == 0 { Inputs { rudder_angle: 0.0, ..inputs } } else { inputs };
    (run(design, samples, started), inputs)
}

fn with(design: &Design, change: impl FnOnce(&mut Parameters)) -> Design {
    let mut parameters = design.parameters.clone();
    change(&mut parameters);
    Design::new(&parameters)
}

/// After a parameter change, the transfer offset decays by exactly e^{-wc h} a
/// sample while the parameters stay; a second change while it decays is bumpless
/// too: the demand is the one the parameters before it would give, offset included.
#[test]
fn the_transfer_offset_decays_and_a_second_change_is_bumpless_too() {
    let first = design(false);
    let (state, inputs) = off_the_setpoint(&first, 50);
    let second = with(&first, |p| p.control_bandwidth *= 2.0);
    let (mut changed, outputs) = sample(&second, Some(&first), Some(&state), &inputs, 50);
    let (_, unchanged) = sample(&first, Some(&first), Some(&state), &inputs, 50);
    assert!((outputs.rudder_demand - unchanged.rudder_demand).abs() < 1e-12);
    assert!(changed.demand_offset.abs() > 1e-3 && outputs.rudder_demand.abs() < 0.5 * first.parameters.rudder_limit);

    let third = with(&second, |p| p.observer_bandwidth *= 0.5);
    let (_, keeps) = sample(&second, Some(&second), Some(&changed), &inputs, 51);
    let (_, again) = sample(&third, Some(&second), Some(&changed), &inputs, 51);
    assert!((again.rudder_demand - keeps.rudder_demand).abs() < 1e-12, "{} vs {}", again.rudder_demand, keeps.rudder_demand);

    for index in 51..61 {
        let (next, _) = sample(&second, Some(&second), Some(&changed), &inputs, index);
        assert_eq!(next.demand_offset, changed.demand_offset * second.offset_decay, "sample {index}");
        changed = next;
    }
}

/// estimatedWaveHeading is the measured heading less the LF heading estimate with
/// the wave filter, 0 without.
#[test]
fn the_wave_heading_is_the_measurement_less_the_low_frequency_heading() {
    let on = design(true);
    let state = state_after_samples(&on);
    let inputs = Inputs { heading_setpoint: 0.4, heading: 0.31, rudder_angle: 0.01, ..Inputs::default() };
    let (_, outputs) = sample(&on, Some(&on), Some(&state), &inputs, 20);
    assert!(outputs.estimated_wave_heading.abs() > 1e-4);
    assert!((outputs.estimated_wave_heading - (0.31 - outputs.estimated_low_frequency_heading)).abs() < 1e-15);
    let off = design(false);
    let (_, plain) = sample(&off, Some(&off), Some(&state_after_samples(&off)), &inputs, 20);
    assert_eq!(plain.estimated_wave_heading, 0.0);
}

/// In a steady state (rudder at the demand, the observer converged), a change of b0
/// re-bases the disturbance estimate so that the demand stays as it was by itself:
/// no transfer offset is needed.
#[test]
fn a_change_of_b0_in_a_steady_state_needs_no_transfer_offset() {
    let off = design(false);
    let rudder = 0.05;
    let inputs = Inputs { heading_setpoint: 0.3, heading: 0.3, rudder_angle: rudder, ..Inputs::default() };
    let state = run(&off, 3000, |_| inputs);
    let (_, steady) = sample(&off, Some(&off), Some(&state), &inputs, 3000);
    assert!((steady.rudder_demand - rudder).abs() < 1e-9, "{}", steady.rudder_demand);
    let doubled = with(&off, |p| p.control_gain *= 2.0);
    let (changed, outputs) = sample(&doubled, Some(&off), Some(&state), &inputs, 3000);
    assert!((outputs.rudder_demand - rudder).abs() < 1e-9);
    assert!(changed.demand_offset.abs() < 1e-9, "{}", changed.demand_offset);
    assert!((changed.z[2] + doubled.parameters.control_gain * rudder).abs() < 1e-12, "{:?}", changed.z);
}

/// The same in a seaway, where the wave observer's disturbance estimate steers: it
/// is re-based as the LESO's is.
#[test]
fn a_change_of_b0_in_a_seaway_rebases_the_wave_observer_too() {
    let on = design(true);
    let rudder = 0.05;
    let inputs = |index: u64| {
        let t = index as f64 * on.parameters.sample_period;
        Inputs { heading_setpoint: 0.3, heading: 0.3 + 0.5_f64.to_radians() * (0.6 * t).sin(), rudder_angle: rudder, ..Inputs::default() }
    };
    let state = run(&on, 6000, inputs);
    assert!(state.wave.as_ref().unwrap().seaway);
    let doubled = with(&on, |p| p.control_gain *= 2.0);
    let (changed, outputs) = sample(&doubled, Some(&on), Some(&state), &inputs(6000), 6000);
    assert!((outputs.rudder_demand - rudder).abs() < 0.02 * rudder, "{}", outputs.rudder_demand);
    assert!(changed.demand_offset.abs() < 0.02 * rudder, "{}", changed.demand_offset);
}

/// rudderTravel adds up the measured rudder's movement either way, from the first
/// sample on.
#[test]
fn the_rudder_travel_adds_up_the_measured_movement() {
    let off = design(false);
    let mut state: Option<ControllerState> = None;
    let mut travelled = Vec::new();
    for (index, rudder_angle) in [0.02, 0.1, 0.05, -0.15, -0.15].into_iter().enumerate() {
        let inputs = Inputs { heading_setpoint: 0.3, heading: 0.3, rudder_angle, ..Inputs::default() };
        let (next, outputs) = sample(&off, Some(&off), state.as_ref(), &inputs, index as u64);
        travelled.push(outputs.rudder_travel);
        state = Some(next);
    }
    let expected = [0.0, 0.08, 0.13, 0.33, 0.33];
    for (travel, expected) in travelled.iter().zip(expected) {
        assert!((travel - expected).abs() < 1e-15, "{travelled:?}");
    }
}

/// Past `REBASE_TURNS` turns of the observer heading, every continuous heading (z1,
/// phi_d, the unwrapped setpoint and the wave filter's headings) moves back by the same
/// whole turns, and nothing else changes; short of it nothing moves.
#[test]
fn the_continuous_headings_move_back_together_by_whole_turns() {
    let on = design(true);
    let base = state_after_samples(&on);
    let at = |turns: f64| {
        let mut state = base.clone();
        let shift = turns * TAU;
        state.z[0] += shift;
        state.reference.heading += shift;
        state.setpoint += shift;
        let wave = state.wave.as_mut().unwrap();
        wave.estimates[0] += shift;
        wave.estimates[5] += shift;
        wave.measurement[0] += shift;
        state
    };
    let headings = |s: &ControllerState| {
        let w = s.wave.as_ref().unwrap();
        [s.z[0], s.reference.heading, s.setpoint, w.estimates[0], w.estimates[5], w.measurement[0]]
    };
    for (turns, back) in [(3.0, 0.0), (-3.0, 0.0), (4.0, 4.0), (-4.0, -4.0), (7.0, 7.0)] {
        let state = at(turns);
        let rebased = rebased_near_zero(state.clone());
        for (moved, before) in headings(&rebased).iter().zip(headings(&state)) {
            assert!((moved - (before - back * TAU)).abs() < 1e-12, "{turns} turns: {moved} from {before}");
        }
        let mut rest = rebased.clone();
        rest.z[0] = state.z[0];
        rest.reference.heading = state.reference.heading;
        rest.setpoint = state.setpoint;
        let (w, v) = (rest.wave.as_mut().unwrap(), state.wave.as_ref().unwrap());
        (w.estimates[0], w.estimates[5], w.measurement[0]) = (v.estimates[0], v.estimates[5], v.measurement[0]);
        assert_eq!(rest, state, "{turns} turns: only the headings move");
    }
    // z1 at 3.5 turns rounds to 4: moved back.
    let mut half = base.clone();
    half.z[0] = 3.5 * TAU + 1e-9;
    assert!((rebased_near_zero(half).z[0] - (-0.5 * TAU + 1e-9)).abs() < 1e-12);
}

/// The first sample demands the rudder it measures (z3 balances it), with or without
/// the wave filter and for either rudderDirection.
#[test]
fn the_first_demand_is_the_measured_rudder() {
    for wave_filter in [false, true] {
        for direction in [1, -1] {
            let d = with(&design(wave_filter), |p| p.rudder_direction = direction);
            let inputs = Inputs { heading_setpoint: 0.3, heading: 0.3, rudder_angle: 0.05, ..Inputs::default() };
            let (_, outputs) = sample(&d, None, None, &inputs, 0);
            assert!((outputs.rudder_demand - 0.05).abs() < 1e-12, "{} {direction}", outputs.rudder_demand);
        }
    }
}

/// A turn is rudder-limited from the sample whose demand reaches the limit to the end of
/// the turn; a turn the rudder follows is not.
#[test]
fn a_large_turn_is_rudder_limited_and_a_small_one_is_not() {
    let design = design(true);
    let on_course = Inputs { heading_setpoint: 0.2, heading: 0.2, ..Inputs::default() };
    let start = run(&design, 10, |_| on_course);
    assert!(!start.rudder_limited_turn);
    for (degrees, limited) in [(2.0, false), (60.0, true)] {
        let inputs = Inputs { heading_setpoint: 0.2 + f64::to_radians(degrees), ..on_course };
        let (next, outputs) = sample(&design, Some(&design), Some(&start), &inputs, 10);
        assert_eq!((outputs.rudder_limit_reached, next.rudder_limited_turn), (limited, limited), "{degrees} deg");
    }
    // On course again with the rudder at its limit (a hard-over order held): no turn.
    let mut held = start.clone();
    held.rudder_limited_turn = true;
    let (next, _) = sample(&design, Some(&design), Some(&held), &on_course, 10);
    assert!(!next.rudder_limited_turn);
}
