//! Bumpless start and bumpless parameter changes.

use crate::autopilot::Autopilot;
use crate::sampled::{sample, Design};
use crate::parameters::Parameters;
use crate::tests::test_ship::{closed_loop, started_autopilot, TestShip};

fn deg(x: f64) -> f64 {
    x.to_radians()
}

#[test]
fn start_on_heading_is_quiet() {
    let mut autopilot = Autopilot::new();
    autopilot.inputs.heading = deg(123.0);
    autopilot.inputs.heading_setpoint = deg(123.0) + std::f64::consts::TAU;
    autopilot.initialize(0.0).unwrap();
    let preview = *autopilot.outputs();
    autopilot.step(0.0, 0.1).unwrap();
    let o = *autopilot.outputs();
    assert_eq!(
        preview, o,
        "initialize shows what the first sample computes"
    );
    assert_eq!(autopilot.samples_taken(), 1);
    assert!(o.rudder_demand.abs() < 1e-12 && o.rudder_command.abs() < 1e-12);
    assert!((o.heading_reference - deg(123.0)).abs() < 1e-12);
    assert!((o.estimated_heading - deg(123.0)).abs() < 1e-12);
    assert_eq!(
        (
            o.estimated_yaw_rate,
            o.estimated_disturbance,
            o.heading_reference_rate
        ),
        (0.0, 0.0, 0.0)
    );
    assert!(o.heading_error.abs() < 1e-12 && !o.rudder_limit_reached && !o.off_heading_alarm);
}

#[test]
fn start_with_a_new_setpoint_asks_only_the_reference_acceleration() {
    // phi_d and z1 start at the heading, so the first demand is the feed-forward
    // phi_d''/b0 = wn^2 (phi_r - phi)/b0 alone; 350 deg -> 10 deg is +20 deg.
    let p = Parameters::default();
    for (heading, setpoint, turn) in [
        (deg(350.0), deg(10.0), deg(20.0)),
        (0.0, 0.2, 0.2),
        (0.0, 1.0, 1.0),
    ] {
        let mut autopilot = Autopilot::new();
        autopilot.inputs.heading = heading;
        autopilot.inputs.heading_setpoint = setpoint;
        autopilot.initialize(0.0).unwrap();
        autopilot.step(0.0, 0.1).unwrap();
        let o = autopilot.outputs();
        let wn = p.reference_natural_frequency;
        let unlimited = wn * wn * turn / p.control_gain;
        let demand = unlimited.min(p.rudder_limit);
        assert!(
            (o.rudder_demand - demand).abs() < 1e-12,
            "{} vs {demand}",
            o.rudder_demand
        );
        assert_eq!(o.rudder_limit_reached, unlimited > p.rudder_limit);
        let command =
            p.steering_time_constant * p.servo_rate_limit * (p.servo_gain * demand).tanh();
        assert!((o.rudder_command - command).abs() < 1e-12);
        assert!(
            (o.estimated_heading - heading).abs() < 1e-12
                && (o.heading_reference - heading).abs() < 1e-12
        );
    }
}

/// Closed loop to `change_at`, then one autopilot keeps its parameters and a clone gets
/// `change`; both continue with their own ship. Returns (unchanged, changed) records
/// from the change on, and the command the changed one would have given at the change
/// without the bumpless re-basing.
fn run_with_change(
    change_at: f64,
    disturbance: f64,
    change: fn(&mut Parameters),
) -> (
    Vec<crate::tests::test_ship::Record>,
    Vec<crate::tests::test_ship::Record>,
    f64,
) {
    let mut ship = TestShip::full_load(0.0);
    ship.disturbance = disturbance;
    let mut autopilot = started_autopilot(&ship, 1.0);
    closed_loop(&mut autopilot, &mut ship, 1.0, 0.0, change_at, 0.1);

    let mut changed = autopilot.clone();
    let mut parameters = changed.parameters().clone();
    change(&mut parameters);
    changed.set_parameters(parameters.clone()).unwrap();

    let mut inputs = changed.inputs;
    inputs.heading = ship.measured_heading();
    inputs.rudder_angle = ship.rudder;
    let index = changed.samples_taken();
    let (_, naive) = sample(
        &Design::new(&parameters),
        None,
        changed.controller_state(),
        &inputs,
        index,
    );

    let mut changed_ship = ship.clone();
    let kept = closed_loop(&mut autopilot, &mut ship, 1.0, change_at, 200.0, 0.1);
    let new = closed_loop(&mut changed, &mut changed_ship, 1.0, change_at, 200.0, 0.1);
    (kept, new, naive.rudder_command)
}

/// Largest change of `signal` from one sample to the next.
fn largest_step(
    records: &[crate::tests::test_ship::Record],
    signal: fn(&crate::signals::Outputs) -> f64,
) -> f64 {
    records
        .windows(2)
        .map(|w| (signal(&w[1].outputs) - signal(&w[0].outputs)).abs())
        .fold(0.0, f64::max)
}

#[test]
fn parameter_changes_during_a_turn_do_not_bump_the_rudder() {
    type Change = fn(&mut Parameters);
    let changes: [(&str, Change); 5] = [
        ("wo", |p| p.observer_bandwidth = 0.6),
        ("wc", |p| p.control_bandwidth = 0.08),
        ("b0", |p| p.control_gain = 0.0005),
        ("wn", |p| p.reference_natural_frequency = 0.05),
        ("xi", |p| p.reference_damping = 0.7),
    ];
    for (name, change) in changes {
        // At 100 s the ship is mid-turn, the rudder about -12 deg and not limited.
        let (kept, new, naive) = run_with_change(100.0, 0.0, change);
        assert!(!kept[0].outputs.rudder_limit_reached);
        let (before, after) = (
            kept[0].outputs.rudder_command,
            new[0].outputs.rudder_command,
        );
        assert!(
            (after - before).abs() < 1e-12,
            "{name}: command {before} -> {after}"
        );
        if name != "wo" {
            // Without re-basing z3 the command would have jumped.
            assert!(
                (naive - before).abs() > deg(1.0),
                "{name}: naive jump only {}",
                naive - before
            );
        }
        // Afterwards demand and command move on smoothly: a demand jump of 1 deg would
        // move the command by about T_E k1 tanh(k2 1 deg) = 2.4 deg.
        let demand_step = largest_step(&new, |o| o.rudder_demand);
        let command_step = largest_step(&new, |o| o.rudder_command);
        assert!(
            demand_step < deg(0.1),
            "{name}: demand step {} deg",
            demand_step.to_degrees()
        );
        assert!(
            command_step < deg(0.5),
            "{name}: command step {} deg",
            command_step.to_degrees()
        );
        // ... and the new parameter does take effect.
        let divergence = kept
            .iter()
            .zip(&new)
            .map(|(a, b)| (a.heading - b.heading).abs())
            .fold(0.0, f64::max);
        assert!(divergence > deg(0.01), "{name}: no effect ({divergence})");
    }
}

#[test]
fn control_gain_change_in_steady_state_has_no_transient() {
    // A constant yaw disturbance held by a steady rudder angle; then b0 changes.
    let (kept, new, _) = run_with_change(900.0, 2e-5, |p| p.control_gain = 0.0005);
    let steady_rudder = kept[0].rudder;
    assert!(
        steady_rudder.abs() > deg(1.0),
        "the disturbance needs rudder: {steady_rudder}"
    );
    for (a, b) in kept.iter().zip(&new) {
        assert!(
            (a.outputs.rudder_command - b.outputs.rudder_command).abs() < 1e-5,
            "at {}",
            a.time
        );
        assert!((a.heading - b.heading).abs() < 1e-6);
    }
    // z3 was re-based to the consistent value -b0_new delta.
    let z3 = new[0].outputs.estimated_disturbance;
    assert!(
        (z3 + 0.0005 * steady_rudder).abs() < 1e-3 * 0.0005 * steady_rudder.abs(),
        "z3 = {z3}"
    );
}
