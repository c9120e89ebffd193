//! Issue 14: every parameter of NomotoShip.xml matters. Each test sets a non-default
//! value through the FMI model interface (the value references of the description, as
//! an importer does), runs the ship, and checks the behaviour against a value computed
//! here from the physics (the paper's equations), not read from the model.

use crate::vr;
use crate::Ship;
use fmi2_export::model::Model;
use std::f64::consts::TAU;

/// A ship with `reals` and `integers` set through the model interface, initialized at 0.
pub(super) fn ship(reals: &[(u32, f64)], integers: &[(u32, i32)]) -> Ship {
    let mut ship = <Ship as Model>::new();
    for &(reference, value) in integers {
        ship.set_integer(reference, value).unwrap();
    }
    for &(reference, value) in reals {
        ship.set_real(reference, value).unwrap();
    }
    Model::initialize(&mut ship, 0.0).unwrap();
    ship
}

pub(super) fn out(ship: &Ship, reference: u32) -> f64 {
    ship.get_real(reference).unwrap()
}

/// Steps of `h` from the ship's current time; returns the new time.
pub(super) fn run(ship: &mut Ship, time: f64, h: f64, steps: usize) -> f64 {
    let mut t = time;
    for _ in 0..steps {
        Model::step(ship, t, h).unwrap();
        t += h;
    }
    t
}

/// Pierson-Moskowitz (eq. 6) with the paper's constants, written out here.
pub(super) fn pm_spectrum(w: f64, hs: f64) -> f64 {
    let (a, b) = (8.1e-3 * 9.81 * 9.81, 3.11 / (hs * hs));
    a * w.powi(-5) * (-b * w.powi(-4)).exp()
}

pub(super) fn pm_peak(hs: f64) -> f64 {
    (0.8 * 3.11 / (hs * hs)).powf(0.25)
}

/// Stationary variance of y_w for the linear model h(s) = Kw s / (s^2 + 2 l wp s + wp^2)
/// with Kw = 2 l wp sqrt(S(wp)) (eq. 8) and unit white noise: Kw^2 / (4 l wp) =
/// l wp S(wp). Proportional to the damping l: the parameter must show in it.
pub(super) fn linear_model_variance(hs: f64, damping: f64) -> f64 {
    let wp = pm_peak(hs);
    damping * wp * pm_spectrum(wp, hs)
}

/// Mean square of y_w over `duration` s after `warm_up` s, sampled every 0.1 s.
pub(super) fn mean_square(ship: &mut Ship, warm_up: f64, duration: f64) -> f64 {
    let t = run(ship, 0.0, 0.1, (warm_up / 0.1) as usize);
    let n = (duration / 0.1) as usize;
    let mut sum = 0.0;
    let mut time = t;
    for _ in 0..n {
        time = run(ship, time, 0.1, 1);
        sum += out(ship, vr::WAVE_ELEVATION_RESPONSE).powi(2);
    }
    sum / n as f64
}

/// eq. 5 with a large command: the rudder moves at the rate limit R, so its slope
/// during the ramp is R, for rates other than the default 4 deg/s and with another T_E.
#[test]
fn rudder_rate_limit_is_the_slope_of_the_ramp() {
    for (rate_deg, time_constant) in [(2.0_f64, 1.0), (6.5, 2.0)] {
        let rate = rate_deg.to_radians();
        let mut ship = ship(
            &[
                (vr::RUDDER_RATE_LIMIT, rate),
                (vr::STEERING_TIME_CONSTANT, time_constant),
            ],
            &[],
        );
        ship.set_real(vr::RUDDER_COMMAND, 30.0_f64.to_radians())
            .unwrap();
        // The ramp lasts until 30 deg - R T_E: well past 2 s for both.
        let t = run(&mut ship, 0.0, 0.5, 2);
        let a = out(&ship, vr::RUDDER_ANGLE);
        run(&mut ship, t, 0.5, 2);
        let b = out(&ship, vr::RUDDER_ANGLE);
        assert!(
            (a - rate * 1.0).abs() < 1e-12,
            "R {rate_deg} deg/s: {a} at 1 s"
        );
        assert!(
            ((b - a) / 1.0 - rate).abs() < 1e-12,
            "R {rate_deg} deg/s: slope {}",
            b - a
        );
    }
}

/// eq. 5 with a small command (below R T_E, never rate-limited): delta = c (1 - exp(-t/T_E)).
#[test]
fn steering_time_constant_is_the_lag_of_the_rudder() {
    for time_constant in [1.0, 6.0] {
        let mut ship = ship(&[(vr::STEERING_TIME_CONSTANT, time_constant)], &[]);
        let command = 0.01;
        ship.set_real(vr::RUDDER_COMMAND, command).unwrap();
        let mut t = 0.0;
        for _ in 0..20 {
            t = run(&mut ship, t, 0.25, 1);
            let exact = command * (1.0 - (-t / time_constant).exp());
            assert!(
                (out(&ship, vr::RUDDER_ANGLE) - exact).abs() < 1e-9,
                "T_E {time_constant}, t {t}"
            );
        }
    }
}

/// The rudder stops at rudderLimit for a command beyond it.
#[test]
fn rudder_limit_is_where_the_rudder_stops() {
    for limit_deg in [10.0_f64, 45.0] {
        let limit = limit_deg.to_radians();
        let mut ship = ship(&[(vr::RUDDER_LIMIT, limit)], &[]);
        ship.set_real(vr::RUDDER_COMMAND, 1.5).unwrap();
        run(&mut ship, 0.0, 1.0, 60);
        let angle = out(&ship, vr::RUDDER_ANGLE);
        assert!(
            angle <= limit && limit - angle < 1e-9,
            "{limit_deg} deg: {angle}"
        );
        ship.set_real(vr::RUDDER_COMMAND, -1.5).unwrap();
        run(&mut ship, 60.0, 1.0, 120);
        let angle = out(&ship, vr::RUDDER_ANGLE);
        assert!(
            angle >= -limit && limit + angle < 1e-9,
            "{limit_deg} deg: {angle}"
        );
    }
}

/// Rudder amidships, r_LF(0) = r0: r_LF = r0 exp(-t/T), psi_LF = psi0 + r0 T (1 - exp(-t/T))
/// (eq. 3); T from Table 5 (condition 1, ballast 6.3 m: T = 166.191 s), or the custom one.
#[test]
fn time_constant_initial_heading_and_yaw_rate_shape_the_coasting_turn() {
    let (r0, psi0) = (0.01, 1.0);
    let cases: [(&[(u32, f64)], &[(u32, i32)], f64); 3] = [
        (&[], &[(vr::LOADING_CONDITION, 1)], 166.191),
        (
            &[(vr::NOMOTO_TIME_CONSTANT, 50.0)],
            &[(vr::LOADING_CONDITION, 0)],
            50.0,
        ),
        (&[], &[], 141.6738),
    ];
    for (reals, integers, time_constant) in cases {
        let mut all = reals.to_vec();
        all.extend([(vr::INITIAL_YAW_RATE, r0), (vr::INITIAL_HEADING, psi0)]);
        let mut ship = ship(&all, integers);
        assert_eq!(out(&ship, vr::HEADING), psi0);
        assert_eq!(out(&ship, vr::YAW_RATE), r0);
        let t = run(&mut ship, 0.0, 1.0, 100);
        let decay = (-t / time_constant).exp();
        let r = out(&ship, vr::LOW_FREQUENCY_YAW_RATE);
        let psi = out(&ship, vr::LOW_FREQUENCY_HEADING);
        let expected_psi = (psi0 + r0 * time_constant * (1.0 - decay)).rem_euclid(TAU);
        assert!(
            (r / (r0 * decay) - 1.0).abs() < 1e-10,
            "T {time_constant}: r {r}"
        );
        assert!(
            (psi - expected_psi).abs() < 1e-10,
            "T {time_constant}: psi {psi}"
        );
    }
}

/// Steady turn on a held rudder: r_LF -> K delta (eq. 3); K from Table 5 (condition 3,
/// ballast 8.0 m: K = 0.412 1/s, T = 525.1182 s) or the custom one.
#[test]
fn nomoto_gain_is_the_steady_turn_rate_per_rudder_angle() {
    let delta = 0.02;
    let cases: [(&[(u32, f64)], &[(u32, i32)], f64, f64); 3] = [
        (&[], &[(vr::LOADING_CONDITION, 3)], 0.412, 525.1182),
        (
            &[(vr::NOMOTO_GAIN, 0.25), (vr::NOMOTO_TIME_CONSTANT, 40.0)],
            &[(vr::LOADING_CONDITION, 0)],
            0.25,
            40.0,
        ),
        (
            &[(vr::NOMOTO_GAIN, 0.25), (vr::NOMOTO_TIME_CONSTANT, 40.0)],
            &[],
            0.0702,
            141.6738,
        ),
    ];
    for (reals, integers, gain, time_constant) in cases {
        let mut ship = ship(reals, integers);
        ship.set_real(vr::RUDDER_COMMAND, delta).unwrap();
        let steps = (40.0 * time_constant) as usize / 10;
        run(&mut ship, 0.0, 10.0, steps);
        let r = out(&ship, vr::LOW_FREQUENCY_YAW_RATE);
        assert!((r / (gain * delta) - 1.0).abs() < 1e-9, "K {gain}: r {r}");
    }
}

/// var(y_w) = lambda wp S(wp) (eq. 8): proportional to waveDamping lambda and set by Hs
/// through the Pierson-Moskowitz spectrum; measured over a long run, 10 %.
#[test]
fn wave_damping_and_wave_height_set_the_wave_variance() {
    for (hs, damping, seed) in [
        (7.0, 0.2567, 3),
        (7.0, 0.8, 4),
        (3.0, 0.1, 5),
        (4.0, 1.5, 6),
    ] {
        let mut ship = ship(
            &[
                (vr::SIGNIFICANT_WAVE_HEIGHT, hs),
                (vr::WAVE_DAMPING, damping),
            ],
            &[(vr::WAVE_SEED, seed)],
        );
        let expected = linear_model_variance(hs, damping);
        let measured = mean_square(&mut ship, 300.0, 20_000.0);
        assert!(
            (measured / expected - 1.0).abs() < 0.1,
            "Hs {hs} lambda {damping}: {measured} vs {expected}"
        );
    }
}

/// waveDamping shapes the spectrum too: the autocorrelation of y_w at lag tau is
/// exp(-l wp tau) (cos(wd tau) - l wp / wd sin(wd tau)), wd = wp sqrt(1 - l^2), for the
/// linear model driven by white noise. Checked at one lag where lambda 0.2567 and 0.6
/// differ by far more than the estimate's scatter.
#[test]
fn wave_damping_sets_the_autocorrelation() {
    for (damping, seed) in [(0.2567, 8), (0.6, 9)] {
        let hs = 7.0;
        let mut ship = ship(
            &[
                (vr::SIGNIFICANT_WAVE_HEIGHT, hs),
                (vr::WAVE_DAMPING, damping),
            ],
            &[(vr::WAVE_SEED, seed)],
        );
        let mut t = run(&mut ship, 0.0, 0.1, 3000);
        let samples: Vec<f64> = (0..200_000)
            .map(|_| {
                t = run(&mut ship, t, 0.1, 1);
                out(&ship, vr::WAVE_ELEVATION_RESPONSE)
            })
            .collect();
        let wp = pm_peak(hs);
        let wd = wp * (1.0 - damping * damping).sqrt();
        let lag_steps = 40; // 4 s, about a third of the peak period
        let tau = lag_steps as f64 * 0.1;
        let expected =
            (-damping * wp * tau).exp() * ((wd * tau).cos() - damping * wp / wd * (wd * tau).sin());
        let c0: f64 = samples.iter().map(|y| y * y).sum::<f64>();
        let c: f64 = samples
            .windows(lag_steps + 1)
            .map(|w| w[0] * w[lag_steps])
            .sum::<f64>();
        let measured = c / c0;
        assert!(
            (measured - expected).abs() < 0.05,
            "lambda {damping}: rho(4 s) {measured} vs {expected}"
        );
    }
}

/// The seed chooses the sea: the same seed gives the same trajectory bit for bit,
/// another seed another one.
#[test]
fn wave_seed_chooses_the_realisation() {
    let sample = |seed: i32| {
        let mut ship = ship(
            &[(vr::SIGNIFICANT_WAVE_HEIGHT, 5.0)],
            &[(vr::WAVE_SEED, seed)],
        );
        run(&mut ship, 0.0, 0.5, 100);
        out(&ship, vr::WAVE_ELEVATION_RESPONSE)
    };
    assert_eq!(sample(42).to_bits(), sample(42).to_bits());
    assert_ne!(sample(42), sample(43));
    assert_ne!(sample(42), sample(1));
}

/// heading = psi_LF + waveHeadingGain y_w and w = waveYawGain y_w (eq. 3), for gains
/// other than the defaults.
#[test]
fn wave_gains_scale_the_wave_heading_and_yaw_disturbance() {
    let (heading_gain, yaw_gain) = (0.05, -0.002);
    let mut ship = ship(
        &[
            (vr::SIGNIFICANT_WAVE_HEIGHT, 7.0),
            (vr::WAVE_HEADING_GAIN, heading_gain),
            (vr::WAVE_YAW_GAIN, yaw_gain),
            (vr::INITIAL_HEADING, 2.0),
        ],
        &[],
    );
    let mut t = 0.0;
    for _ in 0..50 {
        t = run(&mut ship, t, 0.3, 1);
        let y = out(&ship, vr::WAVE_ELEVATION_RESPONSE);
        assert!(y != 0.0);
        assert!((out(&ship, vr::WAVE_HEADING) - heading_gain * y).abs() < 1e-15);
        assert!((out(&ship, vr::WAVE_YAW_ACCELERATION) - yaw_gain * y).abs() < 1e-15);
        let expected = (out(&ship, vr::LOW_FREQUENCY_HEADING) + heading_gain * y).rem_euclid(TAU);
        assert!((out(&ship, vr::HEADING) - expected).abs() < 1e-12);
    }
}

/// waveYawGain moves the low-frequency ship: with the rudder amidships, r_LF' = -r_LF / T
/// + g y_w (eq. 3). The gain g is estimated here by least squares from the recorded r_LF
/// and y_w (trapezoidal rule on 0.01 s samples) and must be the one set.
#[test]
fn wave_yaw_gain_drives_the_low_frequency_yaw() {
    for gain in [0.001, -0.0005] {
        let mut ship = ship(
            &[
                (vr::SIGNIFICANT_WAVE_HEIGHT, 7.0),
                (vr::WAVE_YAW_GAIN, gain),
            ],
            &[],
        );
        let time_constant = 141.6738;
        let h = 0.01;
        let mut t = run(&mut ship, 0.0, 1.0, 50);
        let (mut r, mut y) = (
            out(&ship, vr::LOW_FREQUENCY_YAW_RATE),
            out(&ship, vr::WAVE_ELEVATION_RESPONSE),
        );
        let (mut sxy, mut sxx) = (0.0, 0.0);
        for _ in 0..20_000 {
            t = run(&mut ship, t, h, 1);
            let (r1, y1) = (
                out(&ship, vr::LOW_FREQUENCY_YAW_RATE),
                out(&ship, vr::WAVE_ELEVATION_RESPONSE),
            );
            let forced = r1 - r + h * 0.5 * (r + r1) / time_constant;
            let x = h * 0.5 * (y + y1);
            sxy += forced * x;
            sxx += x * x;
            (r, y) = (r1, y1);
        }
        let estimate = sxy / sxx;
        assert!(
            (estimate / gain - 1.0).abs() < 0.02,
            "g {gain}: estimated {estimate}"
        );
    }
    // With the gain 0 the low-frequency ship does not move at all.
    let mut calm_yaw = ship(
        &[(vr::SIGNIFICANT_WAVE_HEIGHT, 7.0), (vr::WAVE_YAW_GAIN, 0.0)],
        &[],
    );
    run(&mut calm_yaw, 0.0, 1.0, 100);
    assert_eq!(out(&calm_yaw, vr::LOW_FREQUENCY_YAW_RATE), 0.0);
    assert!(out(&calm_yaw, vr::WAVE_ELEVATION_RESPONSE) != 0.0);
}

/// internalStepSize is the RK4 step: coasting with T = 1 s (custom) and h = 0.5 s, one
/// RK4 step multiplies r_LF by 1 - x + x^2/2 - x^3/6 + x^4/24, x = h / T, which differs
/// from exp(-x) by 2.4e-4, far more than the rounding.
#[test]
fn internal_step_size_is_the_runge_kutta_step() {
    for h in [0.5, 0.25] {
        let mut ship = ship(
            &[
                (vr::NOMOTO_TIME_CONSTANT, 1.0),
                (vr::INITIAL_YAW_RATE, 0.01),
                (vr::INTERNAL_STEP_SIZE, h),
                (vr::STEERING_TIME_CONSTANT, 2.5),
            ],
            &[(vr::LOADING_CONDITION, 0)],
        );
        run(&mut ship, 0.0, 1.0, 1);
        let x: f64 = h;
        let factor = 1.0 - x + x * x / 2.0 - x.powi(3) / 6.0 + x.powi(4) / 24.0;
        let expected = 0.01 * factor.powf(1.0 / h);
        let r = out(&ship, vr::LOW_FREQUENCY_YAW_RATE);
        assert!(
            (r / expected - 1.0).abs() < 1e-13,
            "h {h}: {r} vs {expected}"
        );
        assert!((r / (0.01 * (-1.0_f64).exp()) - 1.0).abs() > 1e-5);
    }
}
