use super::*;

/// RK4 on x' = -x agrees with exp(-h) to O(h^5), and samples the stages in order.
#[test]
fn runge_kutta_is_fourth_order() {
    let stages = std::cell::RefCell::new(Vec::new());
    let next = runge_kutta(&[1.0], 0.1, |x, stage| {
        stages.borrow_mut().push(stage);
        [-x[0]]
    });
    assert!((next[0] - (-0.1_f64).exp()).abs() < 0.1_f64.powi(5) / 100.0);
    assert_eq!(*stages.borrow(), [Stage::Start, Stage::Middle, Stage::Middle, Stage::End]);
}

#[test]
fn long_steps_are_refused() {
    assert!(check_step(1e6, 0.01).is_ok());
    assert!(check_step(1e6 + 1.0, 0.01).is_err());
}

fn linear_sea() -> SeaParameters {
    SeaParameters {
        wave_spectrum: LINEAR_MODEL,
        significant_wave_height: 7.0,
        jonswap_gamma: 3.3,
        wave_components: 200,
        wave_seed: 1,
        internal_step_size: 0.01,
        waves: LinearWaveModel::for_sea(7.0, 0.2567),
    }
}

#[test]
fn a_restored_clock_keeps_its_rules() {
    let (mut seaway, y_w) = Seaway::new(&linear_sea());
    assert_eq!(y_w, 0.0);
    assert!(seaway.sea.is_none() && seaway.noise_sample != 0.0);
    seaway.check_restored(0.01).unwrap();
    assert!(seaway.check_restored_clock(0.01, 0.0, 0.0).is_err());
    seaway.initialized = true;
    seaway.cell_index = 100;
    seaway.check_restored_clock(0.01, 0.0, 1.0).unwrap();
    assert!(seaway.check_restored_clock(0.01, 0.0, 1.02).is_err());
    assert!(seaway.check_restored_clock(0.01, 0.5, 1.0).is_err());
    seaway.cell_elapsed = 0.01;
    assert!(seaway.check_restored(0.01).is_err());
    seaway.cell_elapsed = 0.0;
    seaway.noise_sample = 1e9;
    assert!(seaway.check_restored(0.01).is_err());
}

#[test]
fn the_jonswap_sea_has_harmonics_and_the_linear_model_none() {
    let jonswap = SeaParameters { wave_spectrum: JONSWAP, ..linear_sea() };
    let (seaway, y_w) = Seaway::new(&jonswap);
    let sea = seaway.sea.as_ref().unwrap();
    assert_eq!(sea.frequencies().len(), 200);
    assert_eq!((y_w, seaway.noise_sample), (sea.elevation(), 0.0));
    seaway.check_sea(&jonswap, 10.0).unwrap();
    assert!(seaway.check_sea(&linear_sea(), 10.0).is_err());
    let calm = SeaParameters { waves: LinearWaveModel::for_sea(0.0, 0.2567), ..jonswap };
    assert!(calm.harmonic_sea().is_none());
}
