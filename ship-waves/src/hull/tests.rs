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

/// Far from 0 the clock is compared as time since the start: from 958.7e9 s the
/// points are known to 1.2e-4 s, more than a cell of 1e-4 s, but their difference from
/// the start is exact. After 1e12 s of cells the point itself is known only to its
/// rounding, which the caller gives.
#[test]
fn a_restored_clock_far_from_zero_compares_times_since_the_start() {
    let (mut seaway, _) = Seaway::new(&linear_sea());
    let (start, dt) = (958_733_892_524.9197, 1e-4);
    seaway.initialized = true;
    seaway.start_time = start;
    seaway.cell_index = 3;
    seaway.cell_elapsed = 0.5e-4;
    let time = start + 3.5e-4;
    assert!((seaway.time(dt) - time).abs() > 0.1 * dt, "the premise: the absolute clock rounds by a good part of a cell");
    seaway.check_restored_clock(dt, start, time, 0.0, 0.0).unwrap();
    assert!(seaway.check_restored_clock(dt, start, time + 8.0 * dt, 0.0, 0.0).is_err());
    seaway.start_time = 0.0;
    seaway.cell_index = 10_000_000_000_000_000;
    seaway.cell_elapsed = 0.0;
    let counted = seaway.time(dt);
    let ulp = counted.next_up() - counted;
    let time = counted + 3.0 * ulp;
    assert!(3.0 * ulp > dt, "the premise: three ulp of the point are more than a cell");
    assert!(seaway.check_restored_clock(dt, 0.0, time, 0.0, 0.0).is_err());
    seaway.check_restored_clock(dt, 0.0, time, 0.0, 4.0 * ulp).unwrap();
}

#[test]
fn a_restored_clock_keeps_its_rules() {
    let (mut seaway, y_w) = Seaway::new(&linear_sea());
    assert_eq!(y_w, 0.0);
    assert!(seaway.sea.is_none() && seaway.noise_sample != 0.0);
    seaway.check_restored(0.01).unwrap();
    assert!(seaway.check_restored_clock(0.01, 0.0, 0.0, 0.0, 0.0).is_err());
    seaway.initialized = true;
    seaway.cell_index = 100;
    seaway.check_restored_clock(0.01, 0.0, 1.0, 0.0, 0.0).unwrap();
    assert!(seaway.check_restored_clock(0.01, 0.0, 1.02, 0.0, 0.0).is_err());
    assert!(seaway.check_restored_clock(0.01, 0.0, 0.98, 0.0, 0.0).is_err());
    assert!(seaway.check_restored_clock(0.01, 0.5, 1.0, 0.0, 0.0).is_err());
    // The master's points 0.5 s ahead of the sum of its steps: the drift says so.
    seaway.check_restored_clock(0.01, 0.0, 1.5, 0.5, 0.0).unwrap();
    assert!(seaway.check_restored_clock(0.01, 0.0, 1.5, 0.48, 0.0).is_err());
    assert!(seaway.check_restored_clock(0.01, 0.0, 1.0, 0.5, 0.0).is_err());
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
    seaway.check_sea(&jonswap, 10.0, "shipSpeed").unwrap();
    assert!(seaway.check_sea(&linear_sea(), 10.0, "shipSpeed").is_err());
    let calm = SeaParameters { waves: LinearWaveModel::for_sea(0.0, 0.2567), ..jonswap };
    assert!(calm.harmonic_sea().is_none());
}

/// A hull for the seaway's own tests: x = (time integrated, integral of the forcing,
/// y_w). The forcing is the noise (plus the rudder command) in the linear model's sea
/// and y_w at the RK4 stages in the harmonic sea (Simpson's rule over the step), so
/// the second state is what the hull was driven with. Its speed along the waves rises
/// by `rise` at each call (once a cell when stepped cell by cell).
struct Integrator {
    speed: f64,
    rise: f64,
    calls: std::cell::Cell<u32>,
}

impl Integrator {
    fn at(speed: f64) -> Self {
        Self::accelerating(speed, 0.0)
    }

    fn accelerating(speed: f64, rise: f64) -> Self {
        Self { speed, rise, calls: std::cell::Cell::new(0) }
    }
}

impl Hull for Integrator {
    type State = [f64; 3];
    fn runge_kutta_step(&self, x: &[f64; 3], rudder_command: f64, noise: f64, step: f64) -> [f64; 3] {
        let [t, f] = runge_kutta(&[x[0], x[1]], step, |_, _| [1.0, noise + rudder_command]);
        [t, f, x[2]]
    }
    fn runge_kutta_step_in_sea(&self, x: &[f64; 3], rudder_command: f64, wave: WaveSamples, step: f64) -> [f64; 3] {
        let [t, f] = runge_kutta(&[x[0], x[1]], step, |_, stage| [1.0, wave.at(stage) + rudder_command]);
        [t, f, x[2]]
    }
    fn along_wave_speed(&self, _: &[f64; 3], _: f64) -> f64 {
        self.calls.set(self.calls.get() + 1);
        self.speed + self.rise * f64::from(self.calls.get())
    }
    fn wave_elevation_response(x: &[f64; 3]) -> f64 {
        x[2]
    }
    fn with_wave_elevation_response(x: [f64; 3], y_w: f64) -> [f64; 3] {
        [x[0], x[1], y_w]
    }
    fn is_finite(x: &[f64; 3]) -> bool {
        x.iter().all(|v| v.is_finite())
    }
}

fn started(parameters: &SeaParameters, start_time: f64) -> (Seaway, [f64; 3]) {
    let (mut seaway, y_w) = Seaway::new(parameters);
    seaway.initialized = true;
    seaway.start_time = start_time;
    (seaway, [0.0, 0.0, y_w])
}

#[test]
fn stepping_before_initialization_by_a_bad_step_or_into_a_non_finite_state_is_refused() {
    let hull = Integrator::at(0.0);
    let (mut fresh, _) = Seaway::new(&linear_sea());
    let mut x = [0.0; 3];
    let error = fresh.step(&hull, &mut x, 0.0, 0.01, 0.01).unwrap_err();
    assert!(error.contains("must be initialized"), "{error}");
    let (mut seaway, mut x) = started(&linear_sea(), 0.0);
    let before = (seaway.clone(), x);
    for step_size in [0.0, -0.01, f64::NAN, f64::INFINITY, 2e6] {
        assert!(seaway.step(&hull, &mut x, 0.0, step_size, 0.01).is_err(), "{step_size}");
        assert_eq!((seaway.clone(), x), before, "{step_size}");
    }
    let error = seaway.step(&hull, &mut x, f64::NAN, 0.01, 0.01).unwrap_err();
    assert!(error.contains("no longer finite at t = 0.01 s"), "{error}");
}

#[test]
fn the_linear_sea_holds_one_noise_sample_n_0_1_over_dt_a_cell() {
    // The noise the hull integrates over 100 cells is the generator's first 100
    // standard normals / sqrt(dt), each held for dt: sum z_k sqrt(dt).
    let dt: f64 = 0.01;
    let mut generator = NormalGenerator::new(seed_from_integer(linear_sea().wave_seed));
    let draws: Vec<f64> = (0..101).map(|_| generator.next_standard_normal()).collect();
    let expected: f64 = draws[..100].iter().map(|z| z * dt.sqrt()).sum();
    let hull = Integrator::at(0.0);
    let (mut seaway, mut x) = started(&linear_sea(), 0.0);
    for _ in 0..100 {
        seaway.step(&hull, &mut x, 0.0, dt, dt).unwrap();
    }
    assert!((x[1] - expected).abs() < 1e-12, "{} vs {expected}", x[1]);
    assert_eq!(seaway.noise_sample, draws[100] / dt.sqrt());
    // Over many cells the samples have the variance 1/dt.
    let samples: Vec<f64> = (0..20_000).map(|_| seaway.draw_noise_sample(dt)).collect();
    let variance = samples.iter().map(|n| n * n).sum::<f64>() / samples.len() as f64;
    assert!((variance * dt - 1.0).abs() < 0.05, "{}", variance * dt);
}

/// Every partition of 1 s into steps, regular or not, takes the same 100 cells of 0.01 s.
fn partitions() -> Vec<Vec<f64>> {
    let mut all: Vec<Vec<f64>> = [0.01, 0.0025, 0.004, 0.02, 0.05, 0.25, 1.0]
        .iter()
        .map(|&h: &f64| vec![h; (1.0 / h).round() as usize])
        .collect();
    all.push([0.003, 0.007].repeat(100));
    all.push([0.0125, 0.0375, 0.15, 0.3].repeat(2));
    all
}

#[test]
fn any_partition_of_the_steps_crosses_the_same_cells_in_either_sea() {
    for parameters in [linear_sea(), SeaParameters { wave_spectrum: JONSWAP, ..linear_sea() }] {
        let hull = Integrator::at(3.0);
        let run = |steps: &[f64]| {
            let (mut seaway, mut x) = started(&parameters, 100.0);
            for &h in steps {
                seaway.step(&hull, &mut x, 0.0, h, 0.01).unwrap();
            }
            (seaway, x)
        };
        let (reference, x_reference) = run(&partitions()[0]);
        assert_eq!(reference.cell_index, 100);
        assert!((reference.time(0.01) - 101.0).abs() < 1e-12);
        assert!(x_reference[1] != 0.0);
        for steps in partitions() {
            let (seaway, x) = run(&steps);
            let label = format!("{:?} with steps {:?}", parameters.wave_spectrum, &steps[..steps.len().min(2)]);
            assert_eq!(seaway.cell_index, 100, "{label}");
            assert!(seaway.cell_elapsed < 1e-9, "{label}");
            assert!((seaway.time(0.01) - 101.0).abs() < 1e-9, "{label}");
            assert!((x[0] - 1.0).abs() < 1e-12, "{label}: {}", x[0]);
            assert!((x[1] - x_reference[1]).abs() < 1e-9, "{label}: {} vs {}", x[1], x_reference[1]);
            assert!((x[2] - x_reference[2]).abs() < 1e-9, "{label}");
            assert_eq!(seaway.noise_sample, reference.noise_sample, "{label}");
        }
        // Part of a cell: the time in it counts.
        let (mut seaway, mut x) = started(&parameters, 100.0);
        seaway.step(&hull, &mut x, 0.0, 0.0125, 0.01).unwrap();
        assert_eq!(seaway.cell_index, 1);
        assert!((seaway.cell_elapsed - 0.0025).abs() < 1e-15);
        assert!((seaway.time(0.01) - 100.0125).abs() < 1e-12);
    }
}

#[test]
fn in_the_harmonic_sea_the_hull_is_driven_by_y_w_at_each_stage() {
    // The Simpson integral of the harmonic sum over the step, against its closed form
    // a sum (sin phi_i(h) - sin phi_i(0)) / w_e,i at the along-wave speed.
    let jonswap = SeaParameters { wave_spectrum: JONSWAP, ..linear_sea() };
    let speed = 3.0;
    let hull = Integrator::at(speed);
    let (mut seaway, mut x) = started(&jonswap, 0.0);
    let sea = seaway.sea.clone().unwrap();
    let h = 0.01;
    seaway.step(&hull, &mut x, 0.0, h, h).unwrap();
    let exact: f64 = sea
        .frequencies()
        .iter()
        .zip(sea.phases())
        .map(|(&w, phase)| {
            let we = encounter_frequency(w, speed);
            ((phase + we * h).sin() - phase.sin()) / we
        })
        .sum::<f64>()
        * sea.amplitude();
    assert!((x[1] - exact).abs() < 1e-12, "{} vs {exact}", x[1]);
    assert!((x[2] - seaway.sea.as_ref().unwrap().elevation()).abs() < 1e-12);
    let samples = WaveSamples { start: 1.0, middle: 2.0, end: 3.0 };
    assert_eq!([Stage::Start, Stage::Middle, Stage::End].map(|s| samples.at(s)), [1.0, 2.0, 3.0]);
}

#[test]
fn the_harmonics_carry_the_linear_models_variance_in_equal_parts() {
    let jonswap = SeaParameters { wave_spectrum: JONSWAP, wave_components: 150, ..linear_sea() };
    let sea = jonswap.harmonic_sea().unwrap();
    // N a^2 / 2 = Kw^2 / (4 lambda wp), the linear model's (waves.rs tests it against
    // the integral of |h(jw)|^2).
    let variance = jonswap.waves.output_variance();
    assert!((150.0 * sea.amplitude().powi(2) / 2.0 - variance).abs() < 1e-12 * variance);
}

#[test]
fn the_rate_and_the_peak_encounter_frequency_of_each_sea() {
    let linear = linear_sea();
    let waves = linear.waves;
    let (seaway, _) = Seaway::new(&linear);
    // The linear model: its own drift, and wp itself whatever the speed.
    assert_eq!(seaway.wave_elevation_rate(&waves, 0.3, -0.2, || unreachable!()), waves.drift(0.3, -0.2).1);
    assert_eq!(seaway.peak_encounter_frequency(&waves, || unreachable!()), waves.peak_frequency);
    let (seaway, _) = Seaway::new(&SeaParameters { wave_spectrum: JONSWAP, ..linear });
    // The harmonic sea: its own rate at the speed asked for (harmonics.rs tests it as
    // the derivative of y_w).
    let rate = seaway.sea.as_ref().unwrap().elevation_rate(4.0);
    assert!(rate != 0.0 && rate != seaway.sea.as_ref().unwrap().elevation_rate(0.0));
    assert_eq!(seaway.wave_elevation_rate(&waves, 0.3, -0.2, || 4.0), rate);
    // Head seas (v = -6 m/s) raise it, following seas (+6 m/s) lower it.
    let wp = waves.peak_frequency;
    for v in [-6.0, 6.0, 40.0] {
        let expected = (wp - wp * wp * v / 9.81).abs();
        assert!((seaway.peak_encounter_frequency(&waves, || v) - expected).abs() < 1e-3 * expected, "{v}");
    }
}

#[test]
fn the_seaway_resyncs_the_harmonic_sea_on_every_cell_index_multiple_of_resync_cells() {
    // Cell by cell for three resync periods and a bit, the speed rising every cell (so
    // the rotations take the Taylor update between resyncs), against the same sea advanced
    // directly under the documented rule (resync on k % RESYNC_CELLS == 0), bit for
    // bit; other rules give other bits, so the comparison sees the rule.
    let jonswap = SeaParameters { wave_spectrum: JONSWAP, wave_components: 50, ..linear_sea() };
    let dt = jonswap.internal_step_size;
    let cells = 3 * RESYNC_CELLS + 10;
    let hull = Integrator::accelerating(3.0, 1e-5);
    let (mut seaway, mut x) = started(&jonswap, 0.0);
    for _ in 0..cells {
        seaway.step(&hull, &mut x, 0.0, dt, dt).unwrap();
    }
    assert_eq!(seaway.cell_index, cells);
    let advanced_under = |resync: &dyn Fn(u64) -> bool| {
        let speeds = Integrator::accelerating(3.0, 1e-5);
        let mut sea = jonswap.harmonic_sea().unwrap();
        for index in 0..cells {
            sea.advance_full_cell(speeds.along_wave_speed(&[0.0; 3], dt), resync(index));
        }
        sea
    };
    assert_eq!(seaway.sea.as_ref(), Some(&advanced_under(&|k| k % RESYNC_CELLS == 0)));
    let other_rules: [(&str, &dyn Fn(u64) -> bool); 3] = [
        ("never", &|_| false),
        ("in the first period only", &|k| k < RESYNC_CELLS),
        ("on every cell but the multiples", &|k| k % RESYNC_CELLS != 0),
    ];
    for (label, rule) in other_rules {
        assert_ne!(seaway.sea.as_ref(), Some(&advanced_under(rule)), "{label}");
    }
}
