//! The rules a ship read from a serialized FMU state must keep (ship-waves'
//! `HullShell::check_restored`, which both hulls share), each refusing the edit of
//! this hull's fields that breaks it.

use super::Kvlcc2Ship;
use fmi2_export::Restored;
use crate::parameters::{CalculatedParameters, JONSWAP, LINEAR_MODEL};

/// A ship at Hs 5 m, turning, 10 s after its start at 0.
fn stepped(spectrum: i32) -> Kvlcc2Ship {
    let mut ship = Kvlcc2Ship::with_parameters(crate::Parameters {
        significant_wave_height: 5.0,
        wave_spectrum: spectrum,
        ..crate::Parameters::default()
    })
    .unwrap();
    ship.initialize(0.0).unwrap();
    ship.set_rudder_command(0.2);
    ship.step(10.0).unwrap();
    ship
}

const AT_10_S: Restored = Restored::Initialized { start_time: 0.0, time: 10.0, drift: 0.0 };

#[test]
fn a_ship_of_the_normal_path_passes() {
    for spectrum in [LINEAR_MODEL, JONSWAP] {
        stepped(spectrum).check_restored(AT_10_S).unwrap();
        stepped(spectrum).check_restored(Restored::InError).unwrap();
    }
    let mut fresh = Kvlcc2Ship::new();
    fresh.set_rudder_command(0.3); // the input may be anything before initialization
    fresh.check_restored(Restored::BeforeInitialization).unwrap();
}

/// Each rule refuses the edit that breaks it, naming the rule.
#[test]
fn each_rule_refuses_its_edit() {
    type Edit = fn(&mut Kvlcc2Ship);
    let edits: [(Edit, &str); 10] = [
        (|s| s.parameters.wave_damping = -1.0, "waveDamping: must be > 0"),
        (|s| s.calculated.length = 7.0, "the calculated parameters are not those"),
        (
            |s| {
                s.parameters.steering_time_constant = 0.01;
                s.calculated = CalculatedParameters::of(&s.parameters);
            },
            "internalStepSize 0.05 s is too large",
        ),
        (|s| s.seaway.cell_elapsed = 1.0, "the time spent in the current noise cell"),
        (|s| s.state.yaw_rate = f64::NAN, "the state is not finite"),
        (|s| s.state.surge_velocity = 100.0, "the speed 100"),
        (|s| s.state.rudder_angle = 2.0, "the rudder angle 2 rad is beyond rudderLimit"),
        (|s| s.seaway.initialized = false, "the ship is not initialized"),
        (|s| s.seaway.cell_index = 7, "the ship's clock, 0.35000000000000003 s after its start, is not at 10 s"),
        (|s| s.seaway.start_time = 1.0, "the ship started at 1 s"),
    ];
    for (edit, why) in edits {
        let mut ship = stepped(LINEAR_MODEL);
        edit(&mut ship);
        let error = ship.check_restored(AT_10_S).unwrap_err();
        assert!(error.starts_with(why), "{why}: {error}");
    }
    let mut ship = stepped(JONSWAP);
    ship.seaway.sea = None;
    let error = ship.check_restored(AT_10_S).unwrap_err();
    assert!(error.starts_with("the state lacks the harmonics"), "{error}");
    // Before initialization the ship is the one its parameters give.
    let mut moved = Kvlcc2Ship::new();
    moved.state.heading = 0.5;
    let error = moved.check_restored(Restored::BeforeInitialization).unwrap_err();
    assert!(error.contains("the initial state of its parameters"), "{error}");
}

/// The speed bound is ten times the approach speed, at either scale.
#[test]
fn the_speed_bound_is_ten_times_the_approach_speed() {
    for scale in [crate::scale::FULL_SCALE, crate::scale::MODEL_7M] {
        let mut ship = Kvlcc2Ship::with_parameters(crate::Parameters { scale, ..crate::Parameters::default() }).unwrap();
        ship.initialize(0.0).unwrap();
        let approach = ship.calculated.service_speed;
        let at = Restored::Initialized { start_time: 0.0, time: 0.0, drift: 0.0 };
        ship.state.surge_velocity = 9.99 * approach;
        ship.check_restored(at).unwrap();
        ship.state.surge_velocity = 10.01 * approach;
        let error = ship.check_restored(at).unwrap_err();
        assert!(error.starts_with("the speed ") && error.ends_with("exceeds ten times the approach speed"), "{error}");
    }
}
