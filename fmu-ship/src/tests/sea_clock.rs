//! The ship's clock and state in the sea, for both spectra: the same seed and any
//! multiple of the internal step give the same trajectory bit for bit, long steps
//! count whole cells (issue 12, item 3), and the FMU state carries the phases.

use super::sea::jonswap_ship;
use crate::parameters::{JONSWAP, LINEAR_MODEL};
use crate::Ship;

/// The same seed gives the same sea; 0.1 s steps and 0.01 s steps are bit-identical;
/// other seeds give other frequencies and phases.
#[test]
fn the_harmonic_sea_is_deterministic() {
    let mut coarse = jonswap_ship(|p| p.wave_seed = 5);
    let mut fine = jonswap_ship(|p| p.wave_seed = 5);
    assert_eq!(coarse, fine);
    for i in 0..3000 {
        let command = 0.3 * (0.01 * i as f64).sin();
        coarse.set_rudder_command(command);
        fine.set_rudder_command(command);
        coarse.step(0.1).unwrap();
        for _ in 0..10 {
            fine.step(0.01).unwrap();
        }
        assert_eq!(coarse.state(), fine.state(), "step {i}");
    }
    assert_eq!(coarse, fine);
    let other = jonswap_ship(|p| p.wave_seed = 6);
    assert_ne!(
        other.harmonics().unwrap().frequencies(),
        fine.harmonics().unwrap().frequencies()
    );
    let more = jonswap_ship(|p| {
        p.wave_seed = 5;
        p.wave_components = 300;
    });
    assert_eq!(more.harmonics().unwrap().frequencies().len(), 300);
}

/// Issue 12, item 3: one 100, 1000 or 10000 s step ends exactly where 10^4, 10^5 or
/// 10^6 steps of 0.01 s do, bit for bit, for both spectra.
#[test]
fn long_steps_equal_short_steps_bit_for_bit() {
    for spectrum in [LINEAR_MODEL, JONSWAP] {
        let make = || {
            let mut ship = jonswap_ship(|p| {
                p.wave_spectrum = spectrum;
                p.wave_seed = 8;
            });
            ship.set_rudder_command(0.05);
            ship
        };
        let (mut fine, mut hundreds, mut thousands, mut once) = (make(), make(), make(), make());
        once.step(10_000.0).unwrap();
        for thousand in 1..=10 {
            for _ in 0..10 {
                hundreds.step(100.0).unwrap();
            }
            thousands.step(1_000.0).unwrap();
            for _ in 0..100_000 {
                fine.step(0.01).unwrap();
            }
            assert_eq!(
                hundreds, fine,
                "spectrum {spectrum}, 100 s steps, t = {thousand}000 s"
            );
            assert_eq!(thousands, fine, "spectrum {spectrum}, 1000 s steps");
        }
        assert_eq!(once, fine, "spectrum {spectrum}, one 10000 s step");
        assert_eq!(fine.seaway.cell_index, 1_000_000);
        assert_eq!(fine.seaway.cell_elapsed, 0.0);
    }
}

/// The FMU state is the serialized ship: the phases and their rotations continue bit
/// for bit from inside a cell.
#[test]
fn the_state_round_trip_includes_the_phases() {
    let mut ship = jonswap_ship(|p| p.wave_seed = 9);
    ship.set_rudder_command(0.2);
    ship.step(123.456).unwrap();
    assert!(ship.seaway.cell_elapsed > 0.0);
    let json = serde_json::to_string(&ship).unwrap();
    let mut restored: Ship = serde_json::from_str(&json).unwrap();
    assert_eq!(restored, ship);
    for _ in 0..2000 {
        ship.step(0.07).unwrap();
        restored.step(0.07).unwrap();
    }
    assert_eq!(restored, ship);
    assert!(ship.heading() != 0.0);
    assert_eq!(restored.check_sea(), Ok(()));
    // A state whose harmonics do not belong to its parameters is recognised.
    let mut other_seed = restored.clone();
    other_seed.parameters.wave_seed = 10;
    assert!(other_seed.check_sea().is_err());
    let mut linear = restored.clone();
    linear.parameters.wave_spectrum = LINEAR_MODEL;
    assert!(linear.check_sea().is_err());
    let mut missing = restored;
    missing.seaway.sea = None;
    assert!(missing.check_sea().is_err());
    assert_eq!(
        jonswap_ship(|p| p.wave_spectrum = LINEAR_MODEL).check_sea(),
        Ok(())
    );
}

