use super::*;

const DEG: f64 = std::f64::consts::PI / 180.0;

/// The full-load bulk carrier of the paper (K, T), a 35 deg rudder limit.
fn design(mode: TurnMode, turn_rate: f64) -> TurnDesign {
    TurnDesign { mode, turn_rate, turn_radius: 1852.0, ship_gain: 0.0702, ship_time_constant: 141.6738, rudder_limit: 35.0 * DEG }
}

/// The desired headings and rates from rest at 0 to `target`, sample by sample, until
/// at rest on it (or `limit` samples).
fn profile(turn: &TurnDesign, target: f64, speed: f64, h: f64, limit: usize) -> Vec<ReferenceState> {
    let shaper = SetpointShaper::new(1.0, 0.03, h, Some(*turn));
    let mut states = vec![ReferenceState::at_rest(0.0)];
    while states.len() < limit {
        let last = *states.last().unwrap();
        if states.len() > 1 && last.heading == target && last.rate == 0.0 {
            break;
        }
        states.push(shaper.advance(&last, target, speed));
    }
    states
}

#[test]
fn a_turn_ramps_in_holds_the_rate_ramps_out_and_lands_on_the_setpoint() {
    let cases = [
        (0.1, 20.0 * DEG, 10.0 * DEG / 60.0),
        (1.0, -90.0 * DEG, 30.0 * DEG / 60.0),
        (0.1, 170.0 * DEG, 60.0 * DEG / 60.0),
        (0.1, 170.0 * DEG, 5.0 * DEG / 60.0),
        (1.0, -120.0 * DEG, 8.0 * DEG / 60.0),
    ];
    let mut trapezoids = 0;
    for (h, target, rate) in cases {
        let turn = design(TurnMode::RateOfTurn, rate);
        let a = turn.acceleration(rate);
        let states = profile(&turn, target, 0.0, h, 1_000_000);
        let last = states.last().unwrap();
        assert_eq!((last.heading, last.rate), (target, 0.0), "h = {h}: lands at rest");
        let s = target.signum();
        for pair in states.windows(2) {
            assert!((pair[1].rate - pair[0].rate).abs() <= a * h * (1.0 + 1e-9), "no jump in rate");
            assert!(s * pair[1].rate >= 0.0 && s * pair[1].rate <= rate * (1.0 + 1e-12), "{:?}", pair[1]);
            assert!(s * (pair[1].heading - pair[0].heading) >= 0.0 && s * (target - pair[1].heading) >= -1e-15, "never past the setpoint");
            // The heading moves by the mean rate, the landing included (no jump).
            let mean = (pair[0].rate + pair[1].rate) / 2.0 * h;
            assert!((pair[1].heading - pair[0].heading - mean).abs() <= a * h * h, "{pair:?}");
        }
        // The duration: of the trapezoid, the angle at the rate plus one ramp time; of
        // a turn too short to reach the rate, the triangle of two ramps.
        let duration = (states.len() - 1) as f64 * h;
        let trapezoid = target.abs() >= rate * rate / a;
        let expected = if trapezoid { target.abs() / rate + rate / a } else { 2.0 * (target.abs() / a).sqrt() };
        assert!((duration - expected).abs() <= 2.0 * h, "h = {h}: {duration} s, expected {expected} s");
        let steady = states.iter().filter(|x| (x.rate.abs() - rate).abs() < 1e-12).count();
        assert_eq!(steady as f64 * h > 0.2 * duration, trapezoid, "a steady part at the turn rate");
        trapezoids += usize::from(trapezoid);
    }
    assert_eq!(trapezoids, 2);
}

#[test]
fn a_short_turn_is_a_triangle_at_a_lower_rate() {
    let turn = design(TurnMode::RateOfTurn, 60.0 * DEG / 60.0);
    let a = turn.acceleration(turn.turn_rate);
    let states = profile(&turn, 5.0 * DEG, 0.0, 0.1, 100_000);
    let peak = states.iter().map(|x| x.rate).fold(0.0, f64::max);
    // Half the angle at the ramp of a: the peak rate sqrt(a angle).
    let expected = (a * 5.0 * DEG).sqrt();
    assert!((peak - expected).abs() < 0.01 * expected, "{peak} vs {expected}");
    assert_eq!(states.last().unwrap().heading, 5.0 * DEG);
}

#[test]
fn the_acceleration_is_the_rate_over_t_within_the_rudder_budget() {
    let turn = design(TurnMode::RateOfTurn, 0.0);
    let (k, t, budget) = (turn.ship_gain, turn.ship_time_constant, TURN_RUDDER_SHARE * turn.rudder_limit);
    let slow = 10.0 * DEG / 60.0;
    assert!((turn.acceleration(slow) - slow / (RAMP_TIME_FACTOR * t)).abs() < 1e-15);
    // Near the budget (F T a + r) / K is the budget, and the feed-forward at the ramp's
    // end, (T a + r) / K, below it.
    let fast = 0.7 * k * budget;
    let a = turn.acceleration(fast);
    assert!(a < fast / (RAMP_TIME_FACTOR * t));
    assert!(((RAMP_TIME_FACTOR * t * a + fast) / k - budget).abs() < 1e-12);
    assert!((t * a + fast) / k < budget);
    // A rate beyond what the budget turns the ship at is cut.
    let cut = MAX_RATE_SHARE * k * budget;
    assert_eq!(design(TurnMode::RateOfTurn, 10.0 * cut).rate(0.0), cut);
    assert_eq!(design(TurnMode::RateOfTurn, 0.5 * cut).rate(7.0), 0.5 * cut);
}

#[test]
fn the_radius_mode_turns_at_the_speed_over_the_radius() {
    let turn = design(TurnMode::Radius, 1.0);
    assert!((turn.rate(7.0) - 7.0 / 1852.0).abs() < 1e-15);
    assert!((turn.rate(-3.5) - 3.5 / 1852.0).abs() < 1e-15, "astern the same radius");
    // A ship slowing down in the turn turns slower, without a jump in rate.
    let shaper = SetpointShaper::new(1.0, 0.03, 0.5, Some(turn));
    let a = turn.acceleration(turn.rate(7.0));
    let mut state = ReferenceState::at_rest(0.0);
    let mut speed: f64 = 7.0;
    for _ in 0..2000 {
        speed = (speed - 0.002).max(4.0);
        let next = shaper.advance(&state, 3.0, speed);
        assert!((next.rate - state.rate).abs() <= a * 0.5 * (1.0 + 1e-9));
        state = next;
    }
    assert!((state.rate - 4.0 / 1852.0).abs() < 1e-12, "{}", state.rate);
}

#[test]
fn a_setpoint_changed_in_the_turn_is_reached_from_where_the_turn_is() {
    let turn = design(TurnMode::RateOfTurn, 20.0 * DEG / 60.0);
    let shaper = SetpointShaper::new(1.0, 0.03, 0.1, Some(turn));
    let a = turn.acceleration(turn.turn_rate);
    let mut state = ReferenceState::at_rest(0.0);
    for _ in 0..600 {
        state = shaper.advance(&state, 40.0 * DEG, 0.0);
    }
    assert!(state.rate > 0.0);
    // Back to -10 deg: the rate reverses smoothly, and the heading lands on it.
    for _ in 0..100_000 {
        let next = shaper.advance(&state, -10.0 * DEG, 0.0);
        assert!((next.rate - state.rate).abs() <= a * 0.1 * (1.0 + 1e-9));
        state = next;
    }
    assert_eq!((state.heading, state.rate), (-10.0 * DEG, 0.0));
}

#[test]
fn the_desired_acceleration_is_the_next_rate_less_this_over_h() {
    let turn = design(TurnMode::RateOfTurn, 10.0 * DEG / 60.0);
    let shaper = SetpointShaper::new(1.0, 0.03, 0.2, Some(turn));
    let mut state = ReferenceState::at_rest(1.0);
    for _ in 0..3000 {
        let desired = shaper.desired(&state, 1.5, 0.0);
        let next = shaper.advance(&state, 1.5, 0.0);
        assert_eq!((desired.heading, desired.rate), (state.heading, state.rate));
        assert!((desired.acceleration - (next.rate - state.rate) / 0.2).abs() < 1e-15);
        state = next;
    }
}

#[test]
fn the_heading_mode_is_the_reference_model() {
    let model = ReferenceModel::new(0.9, 0.04, 0.1);
    for turn in [None, Some(design(TurnMode::Heading, 1.0))] {
        let shaper = SetpointShaper::new(0.9, 0.04, 0.1, turn);
        let mut state = ReferenceState::at_rest(0.3);
        for _ in 0..500 {
            assert_eq!(shaper.desired(&state, 1.0, 5.0), model.desired(&state, 1.0));
            let next = shaper.advance(&state, 1.0, 5.0);
            assert_eq!(next, model.advance(&state, 1.0));
            state = next;
        }
    }
}

#[test]
fn a_commanded_turn_lasts_while_the_reference_moves_or_is_off_the_setpoint() {
    let at = |heading: f64, rate: f64| ReferenceState { heading, rate };
    assert!(!commanded_turn(&at(1.0, 0.0), 1.0));
    assert!(!commanded_turn(&at(1.0 - 0.19 * DEG, 0.009 * DEG), 1.0));
    assert!(commanded_turn(&at(1.0 - 0.21 * DEG, 0.0), 1.0));
    assert!(commanded_turn(&at(1.0, -0.011 * DEG), 1.0));
    assert_eq!(TurnMode::from_item(2), TurnMode::RateOfTurn);
    assert_eq!(TurnMode::from_item(3), TurnMode::Radius);
    assert_eq!(TurnMode::from_item(1), TurnMode::Heading);
    assert_eq!(TurnMode::Radius as i32, 3);
}

#[test]
fn a_turn_faster_than_its_ramp_can_brake_brakes_harder_and_does_not_pass_the_setpoint() {
    let turn = design(TurnMode::RateOfTurn, 10.0 * DEG / 60.0);
    let shaper = SetpointShaper::new(1.0, 0.03, 0.1, Some(turn));
    // Turning at 30 deg/min, 10 deg short of the setpoint: the ramp of 10 deg/min would
    // need far more than 10 deg to brake.
    let rate = 30.0 * DEG / 60.0;
    assert!(rate * rate / (2.0 * turn.acceleration(turn.turn_rate)) > 100.0 * DEG);
    let mut state = ReferenceState { heading: 0.0, rate };
    let mut previous = state;
    for _ in 0..100_000 {
        state = shaper.advance(&state, 10.0 * DEG, 0.0);
        assert!(state.heading <= 10.0 * DEG && state.rate >= 0.0 && state.rate <= previous.rate, "{state:?}");
        previous = state;
    }
    assert_eq!((state.heading, state.rate), (10.0 * DEG, 0.0));
}

#[test]
fn a_setpoint_put_on_the_desired_heading_in_a_turn_stops_it_there() {
    let turn = design(TurnMode::RateOfTurn, 10.0 * DEG / 60.0);
    let shaper = SetpointShaper::new(1.0, 0.03, 0.1, Some(turn));
    for rate in [10.0 * DEG / 60.0, -10.0 * DEG / 60.0] {
        let state = ReferenceState { heading: 0.4, rate };
        assert_eq!(shaper.advance(&state, 0.4, 0.0), ReferenceState::at_rest(0.4), "{rate}");
    }
}

#[test]
fn a_small_setpoint_change_is_a_small_triangle_and_a_tiny_one_is_taken_at_once() {
    let turn = design(TurnMode::RateOfTurn, 10.0 * DEG / 60.0);
    let (h, a) = (0.1, turn.acceleration(turn.turn_rate));
    let shaper = SetpointShaper::new(1.0, 0.03, h, Some(turn));
    // Ten times a h^2: ramps in and out over a few samples, no jump.
    let states = profile(&turn, 10.0 * a * h * h, 0.0, h, 1000);
    assert!(states.len() > 5, "{}", states.len());
    assert!(states[1].heading < a * h * h && states[1].rate > 0.0);
    // Within a h^2: on it at once.
    let tiny = shaper.advance(&ReferenceState::at_rest(0.0), 0.9 * a * h * h, 0.0);
    assert_eq!(tiny, ReferenceState::at_rest(0.9 * a * h * h));
}

#[test]
fn a_turn_is_rudder_limited_from_the_limit_to_its_end() {
    assert!(!rudder_limited_turn(false, true, false));
    assert!(rudder_limited_turn(false, true, true));
    assert!(rudder_limited_turn(true, true, false), "it stays limited for the rest of the turn");
    assert!(!rudder_limited_turn(true, false, false) && !rudder_limited_turn(true, false, true), "and ends with it");
    assert!(!rudder_limited_turn(false, false, true), "the limit on course is no turn's");
}
