//! The rules a ship read from a serialized FMU state must keep (ship-waves'
//! `HullShell::check_restored`, which both hulls share), each refusing the edit of
//! this hull's fields that breaks it.

use super::Ship;
use fmi2_export::Restored;
use crate::parameters::{JONSWAP, LINEAR_MODEL};

/// A ship at Hs 5 m, turning, 10 s after its start at 0.
fn stepped(spectrum: i32) -> Ship {
    let mut ship = Ship::with_parameters(crate::Parameters {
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
    let mut fresh = Ship::new();
    fresh.set_rudder_command(0.3); // the input may be anything before initialization
    fresh.check_restored(Restored::BeforeInitialization).unwrap();
}

/// Each rule refuses the edit that breaks it, naming the rule.
#[test]
fn each_rule_refuses_its_edit() {
    type Edit = fn(&mut Ship);
    let edits: [(Edit, &str); 9] = [
        (|s| s.parameters.nomoto_gain = -1.0, "nomotoGain: must be > 0"),
        (|s| s.calculated.nomoto_gain = 5.0, "the calculated parameters are not those"),
        (|s| s.parameters.steering_time_constant = 0.005, "internalStepSize 0.01 s is too large"),
        (|s| s.seaway.cell_elapsed = 1.0, "the time spent in the current noise cell"),
        (|s| s.state.low_frequency_yaw_rate = f64::NAN, "the state is not finite"),
        (|s| s.state.rudder_angle = 2.0, "the rudder angle 2 rad is beyond rudderLimit"),
        (|s| s.seaway.initialized = false, "the ship is not initialized"),
        (|s| s.seaway.cell_index = 7, "the ship's clock, 0.07 s after its start, is not at 10 s"),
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
    let mut moved = Ship::new();
    moved.state.low_frequency_heading = 0.5;
    let error = moved.check_restored(Restored::BeforeInitialization).unwrap_err();
    assert!(error.contains("the initial state of its parameters"), "{error}");
}
