//! The shell around a toy hull: psi' = r, r' = delta - r with the rudder delta the command
//! clipped to the limit, and the linear wave model's two states; its along-wave speed is
//! its yaw rate times 100 (so that it moves with the state).

use super::*;
use crate::harmonics::WaveSamples;
use crate::hull::{runge_kutta, JONSWAP, LINEAR_MODEL};
use fmi2_export::Restored;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct ToyParameters {
    wave_spectrum: i32,
    significant_wave_height: f64,
    jonswap_gamma: f64,
    wave_components: i32,
    wave_seed: i32,
    internal_step_size: f64,
    rudder_limit: f64,
    initial_heading: f64,
    wave_heading_gain: f64,
}

impl Default for ToyParameters {
    fn default() -> Self {
        Self {
            wave_spectrum: LINEAR_MODEL,
            significant_wave_height: 5.0,
            jonswap_gamma: 3.3,
            wave_components: 20,
            wave_seed: 3,
            internal_step_size: 0.05,
            rudder_limit: 0.5,
            initial_heading: 0.25,
            wave_heading_gain: 0.01,
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct ToyCalculated {
    waves: LinearWaveModel,
    /// Twice the wave-heading gain: the yaw gain, to tell the two readings apart.
    wave_yaw_gain: f64,
}

/// [psi, r, delta, x_w1, y_w].
type ToyState = [f64; 5];

struct ToyEquations {
    waves: LinearWaveModel,
    rudder_limit: f64,
}

impl Hull for ToyEquations {
    type State = ToyState;
    fn runge_kutta_step(&self, x: &ToyState, rudder_command: f64, noise: f64, step: f64) -> ToyState {
        let delta = rudder_command.clamp(-self.rudder_limit, self.rudder_limit);
        let [psi, r, x1, x2] = runge_kutta(&[x[0], x[1], x[3], x[4]], step, |s, _| {
            let (d1, d2) = self.waves.derivative(s[2], s[3], noise);
            [s[1], delta - s[1], d1, d2]
        });
        [psi, r, delta, x1, x2]
    }
    fn runge_kutta_step_in_sea(&self, x: &ToyState, rudder_command: f64, _wave: WaveSamples, step: f64) -> ToyState {
        let delta = rudder_command.clamp(-self.rudder_limit, self.rudder_limit);
        let [psi, r] = runge_kutta(&[x[0], x[1]], step, |s, _| [s[1], delta - s[1]]);
        [psi, r, delta, x[3], x[4]]
    }
    fn along_wave_speed(&self, x: &ToyState, _step: f64) -> f64 {
        100.0 * x[1]
    }
    fn wave_elevation_response(x: &ToyState) -> f64 {
        x[4]
    }
    fn with_wave_elevation_response(x: ToyState, y_w: f64) -> ToyState {
        [x[0], x[1], x[2], x[3], y_w]
    }
    fn is_finite(x: &ToyState) -> bool {
        x.iter().all(|v| v.is_finite())
    }
}

#[derive(Debug, Clone, PartialEq)]
struct Toy;

impl HullModel for Toy {
    type Parameters = ToyParameters;
    type Calculated = ToyCalculated;
    type Equations = ToyEquations;
    type State = ToyState;

    fn validate(p: &ToyParameters) -> Result<(), String> {
        if p.internal_step_size > 0.0 && p.rudder_limit > 0.0 {
            Ok(())
        } else {
            Err("internalStepSize: must be > 0".into())
        }
    }
    fn calculated(p: &ToyParameters) -> Result<ToyCalculated, String> {
        let waves = LinearWaveModel::for_sea(p.significant_wave_height, 0.25);
        waves.check_finite(p.significant_wave_height)?;
        Ok(ToyCalculated { waves, wave_yaw_gain: 2.0 * p.wave_heading_gain })
    }
    fn check_step_size(p: &ToyParameters, _c: &ToyCalculated) -> Result<(), String> {
        if p.internal_step_size <= 0.1 {
            Ok(())
        } else {
            Err(format!("internalStepSize {} s is too large", p.internal_step_size))
        }
    }
    fn sea(p: &ToyParameters, c: &ToyCalculated) -> SeaParameters {
        crate::sea_parameters!(p, c.waves)
    }
    fn waves(c: &ToyCalculated) -> &LinearWaveModel {
        &c.waves
    }
    fn equations(p: &ToyParameters, c: &ToyCalculated) -> ToyEquations {
        ToyEquations { waves: c.waves, rudder_limit: p.rudder_limit }
    }
    fn initial_state(p: &ToyParameters, _c: &ToyCalculated) -> ToyState {
        [p.initial_heading, 0.0, 0.0, 0.0, 0.0]
    }
    fn internal_step_size(p: &ToyParameters) -> f64 {
        p.internal_step_size
    }
    fn rudder_limit(p: &ToyParameters) -> f64 {
        p.rudder_limit
    }
    fn wave_heading_gain(p: &ToyParameters, _c: &ToyCalculated) -> f64 {
        p.wave_heading_gain
    }
    fn wave_yaw_gain(_p: &ToyParameters, c: &ToyCalculated) -> f64 {
        c.wave_yaw_gain
    }
    fn along_wave_speed(_p: &ToyParameters, x: &ToyState) -> f64 {
        100.0 * x[1]
    }
    fn largest_speed(_p: &ToyParameters, _c: &ToyCalculated) -> (f64, &'static str) {
        (50.0, "the toy's top speed")
    }
    fn check_state(_p: &ToyParameters, _c: &ToyCalculated, x: &ToyState) -> Result<(), String> {
        if x[1].abs() <= 0.5 {
            Ok(())
        } else {
            Err("the yaw rate is beyond the toy's".into())
        }
    }
    fn low_frequency_heading(x: &ToyState) -> f64 {
        x[0]
    }
    fn low_frequency_yaw_rate(x: &ToyState) -> f64 {
        x[1]
    }
    fn rudder_angle(x: &ToyState) -> f64 {
        x[2]
    }
    fn wave_elevation_integral(x: &ToyState) -> f64 {
        x[3]
    }
}

type ToyShip = HullShell<Toy>;

fn stepped(spectrum: i32) -> ToyShip {
    let mut ship = ToyShip::with_parameters(ToyParameters { wave_spectrum: spectrum, ..ToyParameters::default() }).unwrap();
    ship.initialize(2.0).unwrap();
    ship.set_rudder_command(0.2);
    ship.step(10.0).unwrap();
    ship
}

#[test]
fn a_new_ship_is_in_the_initial_state_of_its_parameters() {
    let ship = ToyShip::new();
    assert!(!ship.is_initialized());
    assert_eq!(*ship.parameters(), ToyParameters::default());
    assert_eq!(ship.calculated().wave_yaw_gain, 0.02);
    assert_eq!(ship.state()[0], 0.25);
    assert_eq!((ship.time(), ship.rudder_command(), ship.rudder_angle()), (0.0, 0.0, 0.0));
    assert!(ship.harmonics().is_none());
    let jonswap = ToyShip::with_parameters(ToyParameters { wave_spectrum: JONSWAP, ..ToyParameters::default() }).unwrap();
    // The harmonic sea starts at its own elevation, which the state holds.
    assert_eq!(jonswap.wave_elevation_response(), jonswap.harmonics().unwrap().elevation());
    assert_ne!(jonswap.wave_elevation_response(), 0.0);
    let error = ToyShip::with_parameters(ToyParameters { rudder_limit: 0.0, ..ToyParameters::default() }).unwrap_err();
    assert_eq!(error, "internalStepSize: must be > 0");
}

#[test]
fn parameters_change_before_initialization_only_and_restart_the_state() {
    let mut ship = ToyShip::new();
    ship.set_parameters(ToyParameters { initial_heading: 1.0, ..ToyParameters::default() }).unwrap();
    assert_eq!(ship.state()[0], 1.0);
    let calm = ToyParameters { significant_wave_height: 0.0, ..ToyParameters::default() };
    assert_eq!(ship.set_parameter(|p| Some(Ok(*p = calm.clone()))), Some(Ok(())));
    assert_eq!(ship.calculated().waves.gain, 0.0);
    assert_eq!(ship.set_parameter(|_| None), None);
    let refused = ship.set_parameter(|p| {
        p.rudder_limit = -1.0;
        Some(Ok(()))
    });
    assert_eq!(refused, Some(Err("internalStepSize: must be > 0".into())));
    assert_eq!(*ship.parameters(), calm);
    assert_eq!(ship.set_parameter(|_| Some(Err("told so".into()))), Some(Err("told so".into())));
    ship.initialize(0.0).unwrap();
    let error = ship.set_parameters(ToyParameters::default()).unwrap_err();
    assert!(error.contains("only be set before initialization"), "{error}");
    // initialize checks the step rule and starts the clock.
    let mut coarse = ToyShip::with_parameters(ToyParameters { internal_step_size: 0.2, ..ToyParameters::default() }).unwrap();
    assert_eq!(coarse.initialize(0.0).unwrap_err(), "internalStepSize 0.2 s is too large");
    assert!(!coarse.is_initialized());
}

#[test]
fn a_step_integrates_the_hull_and_counts_the_time() {
    let ship = stepped(LINEAR_MODEL);
    assert!(ship.is_initialized());
    assert!((ship.time() - 12.0).abs() < 1e-9, "{}", ship.time());
    assert_eq!((ship.rudder_command(), ship.rudder_angle()), (0.2, 0.2));
    // r = 0.2 (1 - e^-t): 10 s of it.
    assert!((ship.low_frequency_yaw_rate() - 0.2 * (1.0 - (-10.0_f64).exp())).abs() < 1e-6);
    assert_eq!(ship.check_step(1.0), Ok(()));
    assert!(ship.check_step(1e12).unwrap_err().contains("internal steps"));
    let mut fresh = ToyShip::new();
    assert!(fresh.step(1.0).is_err(), "not initialized");
    let mut limited = ToyShip::new();
    limited.initialize(0.0).unwrap();
    limited.set_rudder_command(2.0);
    limited.step(0.1).unwrap();
    assert_eq!(limited.rudder_angle(), 0.5);
}

#[test]
fn the_outputs_read_the_state_as_every_hull_does() {
    let ship = stepped(LINEAR_MODEL);
    let x = *ship.state();
    let y_w = x[4];
    assert_ne!(y_w, 0.0);
    assert_eq!(ship.wave_elevation_response(), y_w);
    assert_eq!(ship.wave_heading(), 0.01 * y_w);
    assert_eq!(ship.wave_yaw_acceleration(), 0.02 * y_w);
    assert_eq!(ship.continuous_heading(), x[0] + 0.01 * y_w);
    assert_eq!(ship.heading(), wrap_to_two_pi(x[0] + 0.01 * y_w));
    assert_eq!(ship.low_frequency_heading(), wrap_to_two_pi(x[0]));
    let waves = ship.calculated().waves;
    let (_, rate) = waves.drift(x[3], x[4]);
    assert_eq!(ship.yaw_rate(), x[1] + 0.01 * rate);
    // In the linear model's sea the peak is met at its own frequency.
    assert_eq!(ship.peak_encounter_frequency(), waves.peak_frequency);
    let mut turned = ship.clone();
    turned.state[0] = -0.1;
    assert!((turned.low_frequency_heading() - (2.0 * std::f64::consts::PI - 0.1)).abs() < 1e-12);
}

#[test]
fn in_the_harmonic_sea_the_encounter_moves_with_the_hull() {
    let ship = stepped(JONSWAP);
    let sea = ship.harmonics().unwrap();
    assert!((ship.wave_elevation_response() - sea.elevation()).abs() < 1e-12);
    let waves = ship.calculated().waves;
    let speed = 100.0 * ship.low_frequency_yaw_rate();
    let expected = (waves.peak_frequency - waves.peak_frequency.powi(2) * speed / 9.81).abs();
    assert!((ship.peak_encounter_frequency() - expected).abs() < 1e-3 * expected, "{}", ship.peak_encounter_frequency());
    let rate = sea.elevation_rate(speed);
    assert_ne!(rate, 0.0);
    assert_eq!(ship.yaw_rate(), ship.low_frequency_yaw_rate() + 0.01 * rate);
}

#[test]
fn a_restored_ship_must_be_one_the_methods_make() {
    let at = Restored::Initialized { start_time: 2.0, time: 12.0, drift: 0.0 };
    for spectrum in [LINEAR_MODEL, JONSWAP] {
        assert_eq!(stepped(spectrum).check_restored(at), Ok(()));
        assert_eq!(stepped(spectrum).check_restored(Restored::InError), Ok(()));
    }
    let mut fresh = ToyShip::new();
    fresh.set_rudder_command(0.4);
    assert_eq!(fresh.check_restored(Restored::BeforeInitialization), Ok(()));
    type Edit = fn(&mut ToyShip);
    let edits: [(Edit, &str); 9] = [
        (|s| s.parameters.rudder_limit = 0.0, "internalStepSize: must be > 0"),
        (|s| s.calculated.wave_yaw_gain = 1.0, "the calculated parameters are not those"),
        (|s| s.parameters.internal_step_size = 0.2, "internalStepSize 0.2 s is too large"),
        (|s| s.seaway.cell_elapsed = 1.0, "the time spent in the current noise cell"),
        (|s| s.state[3] = f64::NAN, "the state is not finite"),
        (|s| s.state[1] = 0.6, "the yaw rate is beyond the toy's"),
        (|s| s.state[2] = 0.7, "the rudder angle 0.7 rad is beyond rudderLimit 0.5 rad"),
        (|s| s.seaway.initialized = false, "the ship is not initialized"),
        (|s| s.seaway.start_time = 1.0, "the ship started at 1 s"),
    ];
    for (edit, why) in edits {
        let mut ship = stepped(LINEAR_MODEL);
        edit(&mut ship);
        let error = ship.check_restored(at).unwrap_err();
        assert!(error.starts_with(why), "{why}: {error}");
    }
    // The sea's bound on the speed along the waves is named as the hull names it.
    let mut fast = stepped(JONSWAP);
    fast.seaway.sea = ToyShip::with_parameters(ToyParameters { wave_spectrum: JONSWAP, ..ToyParameters::default() })
        .unwrap()
        .seaway
        .sea;
    let mut sea = fast.seaway.sea.take().unwrap();
    let mut json: serde_json::Value = serde_json::to_value(&sea).unwrap();
    json["rotation_speed"] = serde_json::json!(60.0);
    sea = serde_json::from_value(json).unwrap();
    fast.seaway.sea = Some(sea);
    let error = fast.check_restored(at).unwrap_err();
    assert!(error.contains("exceeds the toy's top speed"), "{error}");
    let mut moved = ToyShip::new();
    moved.state[0] = 0.5;
    let error = moved.check_restored(Restored::BeforeInitialization).unwrap_err();
    assert!(error.contains("the initial state of its parameters"), "{error}");
}
