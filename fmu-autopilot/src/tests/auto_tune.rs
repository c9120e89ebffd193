//! autoTune (section 5) and rudderDirection: the choices keep every constraint they
//! claim and are the largest wo that does; a request that cannot be met says which
//! constraint failed; a hull with negative K is steered with rudderDirection = -1.

use crate::design::auto_tune::{auto_tune, control_bandwidth, Request};
use crate::autopilot::Autopilot;
use crate::design::loop_analysis::{max_control_bandwidth, LoopModel};
use crate::parameters::Parameters;
use crate::tests::test_ship::{closed_loop, TestShip, LOADING_CONDITIONS};

fn tuning(k: f64, t: f64) -> Parameters {
    Parameters {
        ship_gain: k,
        ship_time_constant: t,
        auto_tune: true,
        ..Default::default()
    }
}

fn request(tuning: &Parameters) -> Request<'_> {
    Request {
        parameters: tuning,
        turning_ship_gain: tuning.ship_gain,
        steering_time_constant: 2.5,
    }
}

#[test]
fn the_nine_loading_conditions_are_tuned_within_every_constraint() {
    for (draft, k, t) in LOADING_CONDITIONS {
        let p = tuning(k, t);
        let r = request(&p);
        let g = auto_tune(&r).unwrap_or_else(|e| panic!("{draft} m: {e}"));
        // Rules 1-3.
        assert_eq!(g.control_gain, k / t);
        assert_eq!(
            (g.servo_rate_limit, g.servo_gain),
            (p.wanted_rudder_rate, 1.0 / p.wanted_rudder_rate)
        );
        let wc_max = max_control_bandwidth(k, p.turn_rudder_limit, p.design_heading_change);
        assert_eq!(g.control_bandwidth, (8.0 / p.convergence_time).min(wc_max));
        assert!(g.control_bandwidth <= wc_max && g.observer_bandwidth >= g.control_bandwidth);
        // Rule 4: every constraint, and wo the largest that keeps them.
        let analyse = |wo: f64| {
            LoopModel {
                ship_gain: k,
                ship_time_constant: t,
                steering_time_constant: 2.5,
                control_bandwidth: g.control_bandwidth,
                observer_bandwidth: wo,
                control_gain: g.control_gain,
            }
            .analyse()
            .unwrap()
        };
        let a = analyse(g.observer_bandwidth);
        assert!(
            a.margins.stable && a.bandwidth < p.wave_band_edge,
            "{draft} m: {a:?}"
        );
        assert!(a.margins.gain_margin.unwrap().value >= p.minimum_gain_margin);
        assert!(
            a.margins.lower_gain_margin.map_or(0.0, |m| m.value) <= 1.0 / p.minimum_gain_margin
        );
        assert!(a.margins.phase_margin.value >= p.minimum_phase_margin);
        assert!(!r
            .failed_constraints(&analyse(g.observer_bandwidth * 1.0001))
            .is_empty());
    }
}

#[test]
fn a_request_that_cannot_be_met_says_which_constraint_failed() {
    let (_, k, t) = LOADING_CONDITIONS[8];
    type Change = fn(&mut Parameters);
    let cases: [(Change, &str); 4] = [
        (
            |p| p.minimum_phase_margin = 60f64.to_radians(),
            "phase margin",
        ),
        (|p| p.wave_band_edge = 0.05, "waveBandEdge"),
        (|p| p.minimum_gain_margin = 10.0, "minimumGainMargin"),
        (
            |p| p.ship_gain = -p.ship_gain,
            "rudderDirection must be > 0",
        ),
    ];
    for (change, expected) in cases {
        let mut p = tuning(k, t);
        change(&mut p);
        let error = auto_tune(&request(&p)).unwrap_err();
        assert!(
            error.starts_with("autoTune: ") && error.contains(expected),
            "{error}"
        );
    }
    // Through the autopilot: initialize fails with the message, and so does a turn
    // rudder limit above the rudder limit.
    let mut autopilot = Autopilot::new();
    let mut p = tuning(k, t);
    p.wave_band_edge = 0.05;
    autopilot.set_parameters(p).unwrap();
    assert!(autopilot
        .initialize(0.0)
        .unwrap_err()
        .contains("waveBandEdge"));
    let mut autopilot = Autopilot::new();
    autopilot
        .set_parameters(Parameters {
            turn_rudder_limit: 0.7,
            ..tuning(k, t)
        })
        .unwrap();
    assert!(autopilot
        .initialize(0.0)
        .unwrap_err()
        .contains("turnRudderLimit"));
}

#[test]
fn wc_is_kept_below_the_eq_29_bound() {
    let (_, k, t) = LOADING_CONDITIONS[8];
    // 60 s to 98 % asks for wc = 0.133; eq. 29 allows 2 K 20 deg / 1 rad = 0.049.
    let p = Parameters {
        convergence_time: 60.0,
        ..tuning(k, t)
    };
    let wc = control_bandwidth(&request(&p));
    assert!((wc - 2.0 * k * 20f64.to_radians()).abs() < 1e-15, "{wc}");
}

#[test]
fn autopilot_uses_and_holds_the_tuned_gains() {
    let (_, k, t) = LOADING_CONDITIONS[3];
    let mut autopilot = Autopilot::new();
    autopilot.set_parameters(tuning(k, t)).unwrap();
    autopilot.initialize(0.0).unwrap();
    let c = autopilot.calculated().unwrap().clone();
    let in_use = autopilot.parameters_in_use();
    assert_eq!(in_use.observer_bandwidth, c.gains.observer_bandwidth);
    assert_eq!(in_use.control_gain, k / t);
    assert_eq!(
        autopilot.parameters(),
        &tuning(k, t),
        "the parameters stay as set"
    );
    let retuned = Parameters {
        control_bandwidth: 0.05,
        ..tuning(k, t)
    };
    let error = autopilot.set_parameters(retuned).unwrap_err();
    assert!(
        error.starts_with("controlBandwidth: is chosen by autoTune"),
        "{error}"
    );
    autopilot
        .set_parameters(Parameters {
            rudder_limit: 0.5,
            ..tuning(k, t)
        })
        .unwrap();
    // Without autoTune the gains are the parameters' and may be retuned.
    let mut manual = Autopilot::new();
    manual.initialize(0.0).unwrap();
    assert!(!manual.calculated().unwrap().auto_tuned);
    manual
        .set_parameters(Parameters {
            control_bandwidth: 0.05,
            ..Parameters::default()
        })
        .unwrap();
}

#[test]
fn a_hull_with_negative_k_is_steered_with_rudder_direction_minus_one() {
    let run = |nomoto_gain: f64, rudder_direction: i32| {
        let mut ship = TestShip::full_load(0.0);
        ship.nomoto_gain = nomoto_gain;
        let mut autopilot = Autopilot::with_parameters(Parameters {
            rudder_direction,
            ship_gain: nomoto_gain,
            ..Parameters::default()
        })
        .unwrap();
        autopilot.inputs.heading_setpoint = 1.0;
        autopilot.initialize(0.0).unwrap();
        let analysed_stable = autopilot.calculated().unwrap().analysis.margins.stable;
        (
            closed_loop(&mut autopilot, &mut ship, 1.0, 0.0, 400.0, 0.1),
            analysed_stable,
        )
    };
    let (positive, stable) = run(0.0702, 1);
    let (negative, stable_negative) = run(-0.0702, -1);
    assert!(stable && stable_negative);
    // The mirrored hull turns exactly as the ordinary one, with the rudder mirrored.
    for (p, n) in positive.iter().zip(&negative) {
        assert!(
            (p.heading - n.heading).abs() < 1e-9,
            "{} vs {} at {}",
            p.heading,
            n.heading,
            p.time
        );
        assert!((p.rudder + n.rudder).abs() < 1e-9);
        assert!((p.outputs.rudder_demand + n.outputs.rudder_demand).abs() < 1e-9);
        assert!((p.outputs.estimated_disturbance - n.outputs.estimated_disturbance).abs() < 1e-12);
    }
    let last = negative.last().unwrap();
    assert!(
        (last.heading - 1.0).abs() < 1f64.to_radians(),
        "{}",
        last.heading
    );
    // Without rudderDirection the same hull runs away, as the analysis says.
    let (wrong, stable_wrong) = run(-0.0702, 1);
    assert!(!stable_wrong);
    assert!(
        wrong
            .iter()
            .map(|r| (r.heading - 1.0).abs())
            .fold(0.0, f64::max)
            > 1.5
    );
}
