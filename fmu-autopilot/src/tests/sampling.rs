//! The sample clock (samples at the same instants for any communication step) and the
//! serde round trip of the whole autopilot.

use crate::autopilot::Autopilot;
use crate::signals::Outputs;
use crate::tests::test_ship::{closed_loop, started_autopilot, TestShip};

fn open_loop_autopilot() -> Autopilot {
    let mut autopilot = Autopilot::new();
    autopilot.inputs.heading_setpoint = 1.0;
    autopilot.inputs.rudder_angle = 0.1;
    autopilot.initialize(0.0).unwrap();
    autopilot
}

/// How many instants k * 0.1 (k = 0, 1, ...) lie before `end`, computed with rounding
/// to the nearest whole sample when `end` is (nearly) on one.
fn samples_before(end: f64) -> u64 {
    let x = end / 0.1;
    if (x - x.round()).abs() < 1e-6 {
        x.round() as u64
    } else {
        x.ceil() as u64
    }
}

fn bits(o: &Outputs) -> Vec<u64> {
    [
        o.rudder_command,
        o.rudder_demand,
        o.heading_reference,
        o.heading_reference_rate,
        o.estimated_heading,
        o.estimated_yaw_rate,
        o.estimated_disturbance,
        o.heading_error,
    ]
    .iter()
    .map(|x| x.to_bits())
    .chain([
        u64::from(o.rudder_limit_reached),
        u64::from(o.off_heading_alarm),
    ])
    .collect()
}

#[test]
fn samples_fall_at_the_same_instants_for_any_step_size() {
    // Reference: one sample per step, outputs after sample n at index n - 1.
    let mut reference = open_loop_autopilot();
    let mut after_sample = Vec::new();
    for n in 0..600 {
        reference.step(n as f64 * 0.1, 0.1).unwrap();
        after_sample.push(*reference.outputs());
    }
    for h in [0.05, 0.1, 0.5, 0.03, 0.7] {
        let mut autopilot = open_loop_autopilot();
        // Accumulate time like a master does, drift included.
        let mut time = 0.0;
        while time + h < 59.0 {
            autopilot.step(time, h).unwrap();
            time += h;
            let taken = autopilot.samples_taken();
            assert_eq!(taken, samples_before(time), "h = {h}, t = {time}");
            if taken > 0 {
                assert_eq!(
                    bits(autopilot.outputs()),
                    bits(&after_sample[taken as usize - 1]),
                    "h = {h}, t = {time}"
                );
            }
        }
    }
}

#[test]
fn a_step_equal_to_the_sample_period_takes_one_sample_at_its_start() {
    let mut autopilot = open_loop_autopilot();
    let mut time = 0.0;
    for n in 0..1000 {
        assert!((autopilot.next_sample_time().unwrap() - time).abs() < 1e-9);
        // An input set just before the step is seen by that step's sample.
        autopilot.inputs.heading = 0.001 * n as f64;
        autopilot.step(time, 0.1).unwrap();
        assert_eq!(autopilot.samples_taken(), n + 1);
        assert_eq!(
            autopilot.outputs().heading_error,
            crate::angles::smallest_signed_angle(0.001 * n as f64 - 1.0)
        );
        time += 0.1;
    }
}

#[test]
fn a_late_start_time_shifts_the_samples() {
    let mut autopilot = Autopilot::new();
    autopilot.initialize(1000.25).unwrap();
    autopilot.step(1000.25, 0.05).unwrap();
    assert_eq!(autopilot.samples_taken(), 1);
    autopilot.step(1000.30, 0.05).unwrap();
    assert_eq!(autopilot.samples_taken(), 1, "next sample at 1000.35");
    autopilot.step(1000.35, 0.3).unwrap();
    assert_eq!(autopilot.samples_taken(), 4);
}

#[test]
fn step_before_initialize_and_non_finite_inputs_are_errors() {
    let mut autopilot = Autopilot::new();
    assert!(autopilot.step(0.0, 0.1).is_err());
    autopilot.initialize(0.0).unwrap();
    autopilot.inputs.heading = f64::NAN;
    assert!(autopilot.step(0.0, 0.1).is_err());
}

#[test]
fn serde_round_trip_continues_bit_for_bit() {
    let mut ship = TestShip::full_load(0.3);
    ship.disturbance = 1e-5;
    let mut autopilot = started_autopilot(&ship, 2.0);
    closed_loop(&mut autopilot, &mut ship, 2.0, 0.0, 100.0, 0.1);
    // Change a parameter so the restored design is not the initial one.
    let mut p = autopilot.parameters().clone();
    p.control_bandwidth = 0.05;
    autopilot.set_parameters(p).unwrap();

    let json = serde_json::to_string(&autopilot).unwrap();
    let mut restored: Autopilot = serde_json::from_str(&json).unwrap();
    assert_eq!(restored, autopilot);

    let mut restored_ship = ship.clone();
    let original = closed_loop(&mut autopilot, &mut ship, 2.0, 100.0, 200.0, 0.1);
    let again = closed_loop(&mut restored, &mut restored_ship, 2.0, 100.0, 200.0, 0.1);
    for (a, b) in original.iter().zip(&again) {
        assert_eq!(bits(&a.outputs), bits(&b.outputs), "at {}", a.time);
    }
}

#[test]
fn sample_period_is_fixed_after_initialize() {
    let mut autopilot = Autopilot::new();
    let mut p = autopilot.parameters().clone();
    p.sample_period = 0.2;
    autopilot.set_parameters(p.clone()).unwrap();
    autopilot.initialize(0.0).unwrap();
    p.sample_period = 0.1;
    assert!(autopilot.set_parameters(p).is_err());
    assert_eq!(autopilot.parameters().sample_period, 0.2);
}
