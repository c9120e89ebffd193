//! The autopilot steering the independent test ship (`test_ship`): turns, wrap, waves,
//! anti-windup, rudderDirection, bumpless start, sampling and serialization.

use crate::sampled::{sample, Design};
use crate::tests::test_ship::{closed_loop, started_autopilot, Record, TestShip};
use crate::{Inputs, Parameters, PidAutopilot};

const DEG: f64 = std::f64::consts::PI / 180.0;

/// Time to 98 % of the change and the overshoot beyond the setpoint [rad].
fn turn_figures(records: &[Record], start: f64, setpoint: f64) -> (f64, f64) {
    let change = setpoint - start;
    let progress = |r: &Record| (r.heading - start) / change;
    let reached = records
        .iter()
        .find(|r| progress(r) >= 0.98)
        .map_or(f64::NAN, |r| r.time);
    let overshoot = records
        .iter()
        .map(|r| progress(r) - 1.0)
        .fold(0.0, f64::max)
        * change.abs();
    (reached, overshoot)
}

fn rms(values: impl Iterator<Item = f64>) -> f64 {
    let (sum, n) = values.fold((0.0, 0usize), |(s, n), x| (s + x * x, n + 1));
    (sum / n as f64).sqrt()
}

#[test]
fn calm_water_turns_of_20_deg_follow_the_reference_model() {
    let mut ship = TestShip::full_load(0.0);
    let mut autopilot = started_autopilot(&ship, 20.0 * DEG, Parameters::default());
    let records = closed_loop(&mut autopilot, &mut ship, |_| 20.0 * DEG, 600.0, 0.1);
    let (t98, overshoot) = turn_figures(&records, 0.0, 20.0 * DEG);
    // The critically damped reference (wn 0.03) reaches 98 % at 194.4 s; with the
    // integral held in the turn (sampled.rs) the design ship follows it a little later:
    // measured 202.0 s and 0.003 deg.
    assert!((t98 - 202.0).abs() < 2.0, "{t98} {}", overshoot / DEG);
    assert!(overshoot < 0.1 * DEG, "{}", overshoot / DEG);
    let last = records.last().unwrap();
    assert!((last.heading - 20.0 * DEG).abs() < 0.05 * DEG);
    // The feed-forward asks for T wn^2 20 deg / K = 36 deg at the first sample: the
    // rudder limit is reached at the start of the turn only.
    let limited = records
        .iter()
        .filter(|r| r.outputs.rudder_limit_reached)
        .count();
    assert!(limited < 100, "{limited} samples at the limit");
}

#[test]
fn in_ballast_the_same_setting_turns_with_little_overshoot() {
    // K/T 1.66 times and K 2.4 times the design ship's: the loop with the filter has
    // about 18 deg of phase margin there. The feed-forward, sized for the design ship,
    // turns the ballast ship ahead of the reference, and with the integral held in the
    // turn only the PD holds it back (measured: 98 % at 164.4 s, 0.16 deg overshoot).
    let mut ship = TestShip::ballast(0.0);
    let mut autopilot = started_autopilot(&ship, 20.0 * DEG, Parameters::default());
    let records = closed_loop(&mut autopilot, &mut ship, |_| 20.0 * DEG, 900.0, 0.1);
    let (t98, overshoot) = turn_figures(&records, 0.0, 20.0 * DEG);
    assert!(
        (162.0..=167.0).contains(&t98) && overshoot < 0.25 * DEG,
        "{t98} {}",
        overshoot / DEG
    );
    let late = records
        .iter()
        .filter(|r| r.time > 300.0)
        .map(|r| (r.heading - 20.0 * DEG).abs())
        .fold(0.0, f64::max);
    assert!(late < 0.5 * DEG, "{}", late / DEG);
    assert!((records.last().unwrap().heading - 20.0 * DEG).abs() < 0.05 * DEG);
}

#[test]
fn a_turn_across_north_takes_the_short_way() {
    let mut ship = TestShip::full_load(350.0 * DEG);
    let mut autopilot = started_autopilot(&ship, 10.0 * DEG, Parameters::default());
    let records = closed_loop(&mut autopilot, &mut ship, |_| 10.0 * DEG, 600.0, 0.1);
    // 350 -> 10 deg is 20 deg to starboard: the continuous heading goes 350 -> 370.
    assert!(records
        .iter()
        .all(|r| r.heading > 349.0 * DEG && r.heading < 371.0 * DEG));
    assert!((records.last().unwrap().heading - 370.0 * DEG).abs() < 0.05 * DEG);
    // The gyro reading jumps from 359.9 to 0 deg: no jump in the rudder.
    let largest_step = records
        .windows(2)
        .map(|w| (w[1].outputs.rudder_command - w[0].outputs.rudder_command).abs())
        .fold(0.0, f64::max);
    assert!(largest_step < 0.2 * DEG, "{}", largest_step / DEG);
    // headingError is the smallest angle: about 0 at 370 deg = 10 deg, not 360 deg.
    assert!(records.last().unwrap().outputs.heading_error.abs() < 0.05 * DEG);
    assert!(records
        .iter()
        .all(|r| r.outputs.heading_error.abs() <= 20.0 * DEG + 1e-9));
}

#[test]
fn the_wave_filter_keeps_wave_motion_off_the_rudder() {
    // 1 deg of wave-frequency heading at 0.5 rad/s in the measurement (about Hs 7 m).
    let mut figures = Vec::new();
    for filter in [true, false] {
        let mut ship = TestShip::full_load(0.0);
        ship.wave = (1.0 * DEG, 0.5);
        let parameters = Parameters {
            wave_filter: filter,
            ..Parameters::default()
        };
        let mut autopilot = started_autopilot(&ship, 0.0, parameters);
        let records = closed_loop(&mut autopilot, &mut ship, |_| 0.0, 1200.0, 0.1);
        let settled = &records[3000..];
        let rudder = rms(settled.iter().map(|r| r.rudder));
        let heading = rms(settled.iter().map(|r| r.heading));
        let travel: f64 = settled
            .windows(2)
            .map(|w| (w[1].rudder - w[0].rudder).abs())
            .sum::<f64>()
            / (settled.len() as f64 * 0.1 / 3600.0);
        eprintln!(
            "filter {filter}: rudder RMS {:.3} deg, LF heading RMS {:.4} deg, travel {:.0} deg/h",
            rudder / DEG,
            heading / DEG,
            travel / DEG
        );
        figures.push((rudder, heading, travel));
    }
    let (on, off) = (figures[0], figures[1]);
    assert!(
        on.0 < 0.2 * DEG,
        "rudder RMS with the filter {} deg",
        on.0 / DEG
    );
    // Without it the derivative gain (66 s) puts the wave rate into the rudder, which
    // then runs at the steering gear's rate limit.
    assert!(
        off.0 > 5.0 * DEG,
        "rudder RMS without the filter {} deg",
        off.0 / DEG
    );
    assert!(on.2 < 0.05 * off.2);
}

#[test]
fn anti_windup_holds_the_integral_while_the_rudder_is_at_its_limit() {
    // A steady yaw moment that needs 8 deg of rudder, with the rudder limited to 5 deg:
    // the ship is driven off, the demand sits at the limit, the integral must not wind up.
    let mut ship = TestShip::full_load(0.0);
    let needed = 8.0 * DEG;
    ship.disturbance = -ship.nomoto_gain * needed / ship.nomoto_time_constant;
    let parameters = Parameters {
        rudder_limit: 5.0 * DEG,
        ..Parameters::default()
    };
    let mut autopilot = started_autopilot(&ship, 0.0, parameters);
    let pushed = closed_loop(&mut autopilot, &mut ship, |_| 0.0, 400.0, 0.1);
    let saturated = pushed
        .iter()
        .filter(|r| r.outputs.rudder_limit_reached)
        .count();
    assert!(saturated > 2000, "{saturated}");
    // Without the anti-windup the integral would reach the 5 deg limit in 150 s.
    let largest_integral = pushed
        .iter()
        .map(|r| r.outputs.integral_rudder.abs())
        .fold(0.0, f64::max);
    assert!(largest_integral <= 0.5 * DEG, "{}", largest_integral / DEG);
    let off = ship.heading;
    eprintln!(
        "driven {:.1} deg off, largest integral {:.2} deg",
        off / DEG,
        largest_integral / DEG
    );
    assert!(off < -10.0 * DEG, "{}", off / DEG);
    // The moment goes: back to the setpoint without a wound-up overshoot.
    ship.disturbance = 0.0;
    let back = closed_loop(&mut autopilot, &mut ship, |_| 0.0, 1500.0, 0.1);
    let overshoot = back.iter().map(|r| r.heading).fold(f64::MIN, f64::max);
    eprintln!("overshoot on the way back {:.2} deg", overshoot / DEG);
    // (Measured 2.6 deg: the PD law bringing a ship 65 deg off back with 5 deg of
    // rudder; the integral adds nothing to it.)
    assert!(overshoot < 3.0 * DEG, "{}", overshoot / DEG);
    assert!(back.last().unwrap().heading.abs() < 0.1 * DEG);
}

#[test]
fn conditional_integration_stops_only_the_growth_into_the_limit() {
    let design = Design::new(&Parameters::default());
    let limit = design.parameters.rudder_limit;
    // Far to port of a fixed reference: e < 0, the demand positive and clipped; the
    // integral would grow positive, deeper into the limit: held.
    let inputs = Inputs {
        heading_setpoint: 0.0,
        heading: 0.0,
        rudder_angle: 0.0, ..Inputs::default()
    };
    let (mut state, _) = sample(&design, None, None, &inputs, 0);
    state.heading = -1.0;
    state.error = -1.0;
    state.filter = [-4.0, 0.0, -1.0, 0.0];
    let port = Inputs {
        heading: -1.0,
        ..inputs
    };
    let (next, outputs) = sample(&design, None, Some(&state), &port, 1);
    assert!(outputs.rudder_limit_reached && outputs.rudder_command == limit);
    assert_eq!(next.integral, state.integral);
    // Clipped the other way by a large negative integral (a lowered limit): the growth
    // towards zero goes on.
    state.integral = -limit;
    let (next, outputs) = sample(
        &design,
        None,
        Some(&state),
        &Inputs {
            heading: -0.01,
            ..inputs
        },
        1,
    );
    let _ = outputs;
    assert!(next.integral > -limit, "{}", next.integral);
    // Clipped to starboard by the derivative term while a small positive error pulls
    // the integral back out of the limit: that growth goes on too.
    let mut turning = state.clone();
    turning.integral = limit;
    turning.heading = 0.01;
    turning.error = 0.01;
    turning.filter = [0.0, 0.0, 0.01, -0.01];
    let (next, outputs) = sample(&design, None, Some(&turning), &Inputs { heading: 0.01, ..inputs }, 1);
    assert!(outputs.rudder_limit_reached && outputs.rudder_command == limit);
    assert!(next.integral < limit, "{}", next.integral);
    // Within the limit the integral grows by -Ki h e_f.
    let mut calm = state.clone();
    calm.integral = 0.0;
    calm.heading = -0.001;
    calm.error = -0.001;
    calm.filter = design_at_rest(-0.001);
    let (next, outputs) = sample(
        &design,
        None,
        Some(&calm),
        &Inputs {
            heading: -0.001,
            ..inputs
        },
        1,
    );
    assert!(!outputs.rudder_limit_reached);
    let expected = design.gains.integral * 0.1 * 0.001;
    assert!(
        (next.integral - expected).abs() < 1e-12,
        "{} vs {expected}",
        next.integral
    );
}

fn design_at_rest(error: f64) -> [f64; 4] {
    crate::wave_filter::WaveFilterDesign {
        notch_frequency: 0.5,
        notch_damping: 0.1,
        low_pass_frequency: 0.12,
        low_pass_damping: std::f64::consts::FRAC_1_SQRT_2,
    }
    .at_rest(error)
}

#[test]
fn the_integral_holds_the_ship_against_a_steady_moment() {
    let mut ship = TestShip::full_load(0.0);
    let needed = 3.0 * DEG;
    ship.disturbance = -ship.nomoto_gain * needed / ship.nomoto_time_constant;
    let mut autopilot = started_autopilot(&ship, 0.0, Parameters::default());
    let records = closed_loop(&mut autopilot, &mut ship, |_| 0.0, 3000.0, 0.1);
    let last = records.last().unwrap();
    assert!(last.heading.abs() < 0.02 * DEG, "{}", last.heading / DEG);
    assert!(
        (last.outputs.integral_rudder - needed).abs() < 0.05 * DEG,
        "{}",
        last.outputs.integral_rudder / DEG
    );
}

#[test]
fn rudder_direction_minus_one_steers_a_mirrored_hull_alike() {
    let mut ship = TestShip::full_load(0.0);
    let mut autopilot = started_autopilot(&ship, 20.0 * DEG, Parameters::default());
    let normal = closed_loop(&mut autopilot, &mut ship, |_| 20.0 * DEG, 400.0, 0.1);
    let mut mirrored = TestShip::full_load(0.0);
    mirrored.nomoto_gain = -mirrored.nomoto_gain;
    let parameters = Parameters {
        rudder_direction: -1,
        ..Parameters::default()
    };
    let mut autopilot = started_autopilot(&mirrored, 20.0 * DEG, parameters);
    let flipped = closed_loop(&mut autopilot, &mut mirrored, |_| 20.0 * DEG, 400.0, 0.1);
    for (a, b) in normal.iter().zip(&flipped) {
        assert!((a.heading - b.heading).abs() < 1e-12);
        assert!((a.rudder + b.rudder).abs() < 1e-12);
    }
}

#[test]
fn bumpless_engagement_keeps_the_rudder_found() {
    let mut ship = TestShip::full_load(0.3);
    ship.rudder = 4.0 * DEG;
    let autopilot = started_autopilot(&ship, 0.3, Parameters::default());
    assert_eq!(autopilot.outputs().rudder_command, 4.0 * DEG);
    assert_eq!(autopilot.outputs().integral_rudder, 4.0 * DEG);
    // Beyond the limit: the integral starts at the limit.
    ship.rudder = 40.0 * DEG;
    let autopilot = started_autopilot(&ship, 0.3, Parameters::default());
    assert_eq!(autopilot.outputs().rudder_command, 35.0 * DEG);
}

#[test]
fn any_communication_step_takes_the_same_samples() {
    // The same input at each sample instant; communication steps of 0.1, 0.05 and
    // 0.025 s (times accumulated like a master's), and 0.5 s steps, which take five
    // samples each with the inputs as set at the step's start.
    let input = |k: u64| Inputs {
        heading_setpoint: if k < 100 { 0.0 } else { 0.4 },
        heading: 0.01 * (0.05 * k as f64).sin() + 0.0002 * k as f64,
        rudder_angle: 0.0, ..Inputs::default()
    };
    let run = |step: f64, samples: u64| {
        let mut autopilot = PidAutopilot::new();
        autopilot.inputs = input(0);
        autopilot.initialize(0.0).unwrap();
        let mut outputs = Vec::new();
        let mut t = 0.0;
        while autopilot.samples_taken() < samples {
            let before = autopilot.samples_taken();
            autopilot.inputs = input(before);
            autopilot.step(t, step).unwrap();
            t += step;
            if autopilot.samples_taken() > before {
                outputs.push(*autopilot.outputs());
            }
        }
        outputs
    };
    let reference = run(0.1, 2000);
    assert_eq!(run(0.05, 2000), reference);
    assert_eq!(run(0.025, 2000), reference);
    // With 0.5 s steps the input is held for five samples: the same as 0.1 s steps fed
    // with that held input.
    let coarse = run(0.5, 2000);
    let mut autopilot = PidAutopilot::new();
    autopilot.inputs = input(0);
    autopilot.initialize(0.0).unwrap();
    for k in 0..2000u64 {
        autopilot.inputs = input(k - k % 5);
        autopilot.step(k as f64 * 0.1, 0.1).unwrap();
        if k % 5 == 4 {
            assert_eq!(autopilot.outputs(), &coarse[(k / 5) as usize], "k = {k}");
        }
    }
}

#[test]
fn serialized_mid_run_and_restored_runs_on_identically() {
    let mut ship = TestShip::full_load(0.0);
    ship.wave = (1.0 * DEG, 0.5);
    let mut autopilot = started_autopilot(&ship, 30.0 * DEG, Parameters::default());
    closed_loop(&mut autopilot, &mut ship, |_| 30.0 * DEG, 100.0, 0.1);
    let saved = serde_json::to_string(&autopilot).unwrap();
    let mut restored: PidAutopilot = serde_json::from_str(&saved).unwrap();
    assert_eq!(restored, autopilot);
    let mut twin = ship.clone();
    let a = closed_loop(&mut autopilot, &mut ship, |_| 30.0 * DEG, 100.0, 0.1);
    let b = closed_loop(&mut restored, &mut twin, |_| 30.0 * DEG, 100.0, 0.1);
    for (x, y) in a.iter().zip(&b) {
        assert_eq!(x.outputs, y.outputs);
    }
}

#[test]
fn headings_of_any_range_and_endless_circling_keep_precision() {
    let design = Design::new(&Parameters::default());
    // A ship circling at 1 deg/s for 30 days, the setpoint always 10 deg ahead.
    let mut state = None;
    let mut largest = 0.0f64;
    for k in 0..(30 * 86_400 * 10u64) / 1000 {
        // Every 1000th sample of the run, as if sampled sparsely: heading advances 100 deg.
        let heading = (k as f64 * 100.0 * DEG).rem_euclid(std::f64::consts::TAU);
        let inputs = Inputs {
            heading_setpoint: heading + 10.0 * DEG,
            heading,
            rudder_angle: 0.0, ..Inputs::default()
        };
        let (next, outputs) = sample(&design, None, state.as_ref(), &inputs, k);
        assert!(outputs.all_finite());
        largest = largest.max(next.heading.abs());
        state = Some(next);
    }
    assert!(largest < 5.0 * std::f64::consts::TAU, "{largest}");
    for heading in [1e9, -1e12, 1e300] {
        let inputs = Inputs {
            heading_setpoint: 0.0,
            heading,
            rudder_angle: 0.0, ..Inputs::default()
        };
        let (_, outputs) = sample(&design, None, None, &inputs, 0);
        assert!(outputs.all_finite(), "{heading}");
    }
}
