//! The wave loop's analysis against a closed loop written here from the time-domain
//! equations (ship, servo-law actuator, the low-pass computed from the heading, the
//! wave observer's model of `wave_observer` and the law of eq. 16), sharing none of
//! `wave_loop`'s matrices: its open-loop transfer, a direct frequency sweep of it, and
//! its eigenvalues with the actuator gain scaled across the reported gain margins.

use nalgebra::{Complex, DMatrix, DVector};

use super::*;
use crate::design::implemented_loop::ImplementedLoop;
use crate::design::loop_analysis::LoopModel;
use crate::parameters::SteeringMode;
// Table 5's (K, T).
use crate::tests::test_ship::SHIPS as LOADING;

mod numerics;

const MODES: [SteeringMode; 3] = [SteeringMode::Economy, SteeringMode::Normal, SteeringMode::Precise];

/// The default gains (wc 0.04, b0 0.00065, k1 0.05, k2 20) around ship (K, T).
pub(crate) fn default_loop(ship: (f64, f64), wo: f64, w0: f64) -> WaveLoop {
    WaveLoop {
        ship_gain: ship.0,
        ship_time_constant: ship.1,
        control_bandwidth: 0.04,
        control_gain: 0.00065,
        observer_bandwidth: wo,
        wave_frequency: w0,
        servo_rate_limit: 0.05,
        servo_gain: 20.0,
    }
}

/// Full load with b0 three times too large: three gain crossovers, an upper gain
/// margin.
pub(crate) fn with_upper_gain_margin() -> WaveLoop {
    WaveLoop { control_gain: 0.002, ..default_loop(LOADING[8], 0.1, 0.6) }
}

/// Full load, conditionally stable (a faster law, the actuator 20 times slower,
/// b0 = K/T, economy wo, a low sea): a lower gain margin.
pub(crate) fn with_lower_gain_margin() -> WaveLoop {
    let full = LOADING[8];
    WaveLoop {
        control_bandwidth: 0.08,
        servo_gain: 1.0,
        control_gain: full.0 / full.1,
        ..default_loop(full, 0.05, 0.3)
    }
}

fn cases() -> Vec<WaveLoop> {
    let mut cases = Vec::new();
    for &ship in &[LOADING[8], LOADING[1], LOADING[3]] {
        for mode in MODES {
            for w0 in [0.475, 0.6] {
                cases.push(default_loop(ship, mode.observer_bandwidth(), w0));
            }
        }
    }
    let full = LOADING[8];
    // A faster law, a slow actuator, b0 three times too large (three gain
    // crossovers, an upper gain margin), the ship 4 x K (unstable), a low sea, and a
    // conditionally stable loop (a faster law, the actuator 20 times slower, b0 = K/T,
    // economy wo, a low sea: a lower gain margin).
    cases.push(WaveLoop { control_bandwidth: 0.1, ..default_loop(full, 0.1, 0.6) });
    cases.push(WaveLoop { servo_gain: 1.0, ..default_loop(full, 0.1, 0.6) });
    cases.push(with_upper_gain_margin());
    cases.push(WaveLoop { ship_gain: 4.0 * full.0, control_gain: full.0 / full.1, ..default_loop(full, 0.1, 0.6) });
    cases.push(WaveLoop { control_bandwidth: 0.08, ..default_loop(full, 0.15, 0.3) });
    cases.push(with_lower_gain_margin());
    cases
}

/// The closed loop from the equations, x = (psi, r, delta, q1, q2, psi_LF, r_LF, f,
/// xi1, xi2, q1^, q2^), opened at the rudder demand: x' = A x + b v, the law's demand
/// delta_d = c x; closed with v = factor delta_d.
fn open_loop(m: &WaveLoop, gain: &DVector<f64>) -> (DMatrix<f64>, DVector<f64>, DVector<f64>) {
    let (k, t, a) = (m.ship_gain, m.ship_time_constant, m.servo_rate_limit * m.servo_gain);
    let (wc, b0, w0) = (m.control_bandwidth, m.control_gain, m.wave_frequency);
    let (wf, lambda) = (0.12, 0.1);
    let mut x = DMatrix::<f64>::zeros(12, 12);
    x[(0, 1)] = 1.0; // psi' = r
    x[(1, 1)] = -1.0 / t; // T r' = K delta - r
    x[(1, 2)] = k / t;
    x[(2, 2)] = -a; // delta' = k1 k2 (v - delta): the servo law, tanh linearized
    x[(3, 4)] = 1.0; // the low-pass of the measured heading
    x[(4, 3)] = -wf * wf;
    x[(4, 4)] = -2.0 * wf;
    x[(4, 0)] = wf * wf;
    // The observer's model: psi_LF' = r_LF, r_LF' = f + b0 delta, f' = 0,
    // xi1' = xi2, xi2' = -w0^2 xi1 - 2 lambda w0 xi2,
    // q1^' = q2^, q2^' = wf^2 (psi_LF + xi1 - q1^) - 2 wf q2^; corrected by
    // gain (q1 - q1^).
    let o = 5;
    x[(o, o + 1)] = 1.0;
    x[(o + 1, o + 2)] = 1.0;
    x[(o + 1, 2)] = b0;
    x[(o + 3, o + 4)] = 1.0;
    x[(o + 4, o + 3)] = -w0 * w0;
    x[(o + 4, o + 4)] = -2.0 * lambda * w0;
    x[(o + 5, o + 6)] = 1.0;
    x[(o + 6, o)] = wf * wf;
    x[(o + 6, o + 3)] = wf * wf;
    x[(o + 6, o + 5)] = -wf * wf;
    x[(o + 6, o + 6)] = -2.0 * wf;
    for i in 0..7 {
        x[(o + i, 3)] += gain[i];
        x[(o + i, o + 5)] -= gain[i];
    }
    let mut b = DVector::<f64>::zeros(12);
    b[2] = a;
    let mut c = DVector::<f64>::zeros(12);
    c[o] = -wc * wc / b0;
    c[o + 1] = -2.0 * wc / b0;
    c[o + 2] = -1.0 / b0;
    (x, b, c)
}

fn closed_loop(m: &WaveLoop, gain: &DVector<f64>, factor: f64) -> DMatrix<f64> {
    let (a, b, c) = open_loop(m, gain);
    a + b * c.transpose() * factor
}

fn largest_real_part(a: &DMatrix<f64>) -> f64 {
    a.complex_eigenvalues().iter().map(|z| z.re).fold(f64::NEG_INFINITY, f64::max)
}

/// L(jw) = -c (jw - A)^-1 b of the open loop.
fn transfer(m: &WaveLoop, gain: &DVector<f64>, w: f64) -> Complex<f64> {
    let (a, b, c) = open_loop(m, gain);
    let s = DMatrix::<Complex<f64>>::identity(12, 12) * Complex::new(0.0, w) - a.map(Complex::from);
    let x = s.lu().solve(&b.map(Complex::from)).unwrap();
    -(0..12).map(|i| x[i] * c[i]).sum::<Complex<f64>>()
}

fn figures(a: &WaveLoopAnalysis) -> String {
    let m = &a.margins;
    let gm = |g: Option<Margin>| g.map_or("none".to_string(), |g| format!("{:.3} at {:.4}", g.value, g.frequency));
    format!(
        "PM {:.1} deg at {:.4} rad/s, GM {}, lower GM {}, largest pole {:.4}, stable {}",
        m.phase_margin.value.to_degrees(),
        m.phase_margin.frequency,
        gm(m.gain_margin),
        gm(m.lower_gain_margin),
        m.largest_pole_real_part,
        m.stable
    )
}

#[test]
fn the_observer_gain_places_the_error_poles() {
    for m in cases() {
        let gain = m.observer_gain().unwrap();
        // det(sI - (A - G C)) against prod (s + p) at points off the poles.
        let (a, _, _) = open_loop(&m, &gain);
        let error = a.view((5, 5), (7, 7)).into_owned();
        let (wo, w0, wf) = (m.observer_bandwidth, m.wave_frequency, 0.12);
        for s in [Complex::new(0.0, 0.05), Complex::new(-0.02, 0.3), Complex::new(0.1, 1.0), Complex::new(0.0, 5.0)] {
            let det = (DMatrix::<Complex<f64>>::identity(7, 7) * s - error.map(Complex::from)).determinant();
            let expected: Complex<f64> = [wo, wo, wo, w0, w0, wf, wf].iter().map(|p| s + p).product();
            assert!((det - expected).norm() <= 1e-7 * expected.norm(), "{m:?} at {s}: {det} vs {expected}");
        }
    }
}

#[test]
fn the_loop_transfer_is_the_state_space_loop_opened_at_the_rudder_demand() {
    for m in cases() {
        let gain = m.observer_gain().unwrap();
        for w in [1e-5, 1e-3, 0.02, 0.1, 0.475, 0.6, 3.0, 100.0] {
            let ours = m.open_loop_at(&gain, w).unwrap();
            let theirs = transfer(&m, &gain, w);
            assert!((ours - theirs).norm() <= 1e-8 * theirs.norm(), "{m:?} at {w}: {ours} vs {theirs}");
        }
        // The poles from wave_loop's own closed-loop matrix are the eigenvalues of
        // this one.
        let a = m.analyse().unwrap();
        let largest = largest_real_part(&closed_loop(&m, &gain, 1.0));
        assert!((a.margins.largest_pole_real_part - largest).abs() <= 1e-6 * largest.abs().max(1e-3), "{m:?}");
        assert_eq!(a.margins.stable, largest < 0.0);
    }
}

#[test]
fn the_phase_margin_is_that_of_a_direct_frequency_sweep() {
    for m in cases() {
        let gain = m.observer_gain().unwrap();
        let a = m.analyse().unwrap();
        // |L| = 1 on a grid ten times coarser than the analysis's, of the state-space
        // transfer, refined by bisection on log w.
        let grid: Vec<f64> = (0..=360).map(|i| 10f64.powf(-6.0 + 9.0 * i as f64 / 360.0)).collect();
        let above = |w: f64| transfer(&m, &gain, w).norm() > 1.0;
        let mut crossovers = Vec::new();
        for pair in grid.windows(2) {
            if above(pair[0]) != above(pair[1]) {
                let (mut lo, mut hi) = (pair[0], pair[1]);
                for _ in 0..80 {
                    let mid = (lo * hi).sqrt();
                    if above(mid) == above(pair[0]) { lo = mid } else { hi = mid }
                }
                crossovers.push(lo);
            }
        }
        assert_eq!(crossovers.len(), a.margins.gain_crossovers.len(), "{m:?}");
        for (ours, theirs) in a.margins.gain_crossovers.iter().zip(&crossovers) {
            assert!((ours / theirs - 1.0).abs() < 1e-9, "{m:?}: {ours} vs {theirs}");
        }
        let pm = crossovers
            .iter()
            .map(|&w| {
                let phase = transfer(&m, &gain, w).arg().to_degrees() + 180.0;
                (if phase > 180.0 { phase - 360.0 } else { phase }, w)
            })
            .min_by(|x, y| x.0.total_cmp(&y.0))
            .unwrap();
        assert!((a.margins.phase_margin.value.to_degrees() - pm.0).abs() < 1e-6, "{m:?}: {} vs {pm:?}", figures(&a));
        assert!((a.margins.phase_margin.frequency / pm.1 - 1.0).abs() < 1e-9);
    }
}

/// The gain margins bound the stable range of the actuator gain (the rudder moving
/// `factor` times the demand): just inside each margin the closed loop's eigenvalues
/// are stable, just outside not; where a margin does not exist the loop stays stable
/// from 1e-3 to 1e3 times the gain on that side.
#[test]
fn the_gain_margins_bound_the_stable_actuator_gains() {
    let (mut upper, mut lower) = (0, 0);
    for m in cases() {
        let gain = m.observer_gain().unwrap();
        let a = m.analyse().unwrap();
        let stable = |factor: f64| largest_real_part(&closed_loop(&m, &gain, factor)) < 0.0;
        if !a.margins.stable {
            assert!(!stable(1.0) && a.margins.gain_margin.is_none() && a.margins.lower_gain_margin.is_none());
            continue;
        }
        match a.margins.gain_margin {
            Some(g) => {
                upper += 1;
                assert!(stable(g.value * 0.98) && !stable(g.value * 1.02), "{m:?}: {}", figures(&a));
            }
            None => assert!((1..=30).all(|i| stable(10f64.powf(0.1 * i as f64))), "{m:?}: {}", figures(&a)),
        }
        match a.margins.lower_gain_margin {
            Some(g) => {
                lower += 1;
                assert!(stable(g.value * 1.02) && !stable(g.value * 0.98), "{m:?}: {}", figures(&a));
            }
            None => assert!((1..=30).all(|i| stable(10f64.powf(-0.1 * i as f64))), "{m:?}: {}", figures(&a)),
        }
    }
    assert!(upper >= 1 && lower >= 1, "cases with an upper gain margin: {upper}, with a lower: {lower}");
}

/// "The filter adds phase lag at crossover": with the same gains and the same LF
/// observer bandwidth, the loop with the wave observer has less phase margin than the
/// loop with the paper's LESO (`implemented_loop`), for the nine loading conditions in
/// economy and normal mode (wo 0.05, 0.08 rad/s). Not in precise mode
/// around the two smallest-K ships (LC 8, 9: 84.6 and 85.8 deg with the filter, 77.3
/// and 74.3 without): there the LESO at wo = 0.15 crosses over at 0.05-0.06 rad/s,
/// where its own lag is larger, while the wave loop crosses over at 0.1 rad/s; so
/// precise mode is printed, not asserted.
#[test]
fn the_wave_filter_costs_phase_margin() {
    for &ship in &LOADING {
        for mode in MODES {
            let wo = mode.observer_bandwidth();
            let with = default_loop(ship, wo, 0.6).analyse().unwrap();
            let without = ImplementedLoop {
                model: LoopModel {
                    ship_gain: ship.0,
                    ship_time_constant: ship.1,
                    steering_time_constant: 2.5,
                    control_bandwidth: 0.04,
                    observer_bandwidth: wo,
                    control_gain: 0.00065,
                },
                servo_rate_limit: 0.05,
                servo_gain: 20.0,
            }
            .analyse()
            .unwrap()
            .at_rudder_demand;
            println!(
                "{ship:?} {mode:?}: with the filter {:.1} deg at {:.4} rad/s, without {:.1} deg at {:.4} rad/s",
                with.margins.phase_margin.value.to_degrees(),
                with.margins.phase_margin.frequency,
                without.phase_margin.value.to_degrees(),
                without.phase_margin.frequency
            );
            if mode == SteeringMode::Precise {
                continue;
            }
            assert!(
                with.margins.phase_margin.value < without.phase_margin.value,
                "{ship:?} {mode:?}: {} vs {:.1} deg",
                figures(&with),
                without.phase_margin.value.to_degrees()
            );
        }
    }
}

/// One setting for every loading condition: the default gains give a stable wave loop
/// for the nine conditions in each mode, at wave frequencies 0.475 and 0.6 rad/s, with
/// at least 30 deg of phase margin.
#[test]
fn the_nine_loading_conditions_are_stable_in_every_mode() {
    for (i, &ship) in LOADING.iter().enumerate() {
        for mode in MODES {
            for w0 in [0.475, 0.6] {
                let a = default_loop(ship, mode.observer_bandwidth(), w0).analyse().unwrap();
                println!("LC {} {mode:?} w0 {w0}: {}", i + 1, figures(&a));
                assert!(a.margins.stable, "LC {}", i + 1);
                assert!(a.margins.phase_margin.value > 30f64.to_radians(), "LC {}: {}", i + 1, figures(&a));
            }
        }
    }
}

/// The analysis predicts the sampled autopilot: the factor on the ship's K at which
/// the wave loop goes unstable (bisection on the closed-loop eigenvalues, with the
/// paper's gains and normal mode at w0 = 0.6 rad/s) separates, in a closed-loop run of
/// the shipped controller (sampled at 0.1 s, servo law with its tanh, wave filter on
/// in a seaway: 0.3 deg of wave heading at 0.6 rad/s on the measurement) around a test
/// ship with that K, a 1 deg course change that settles from one that grows into a
/// rudder limit cycle. Both factors are below the limit of the paper's LESO loop
/// (3.67 x K, `implemented_loop`), so it is the wave loop that decides.
#[test]
fn the_sampled_autopilot_is_stable_where_the_wave_loop_is() {
    use crate::tests::test_ship::TestShip;
    use crate::{Autopilot, Parameters};
    let (k, t) = LOADING[8];
    let base = default_loop((k, t), SteeringMode::Normal.observer_bandwidth(), 0.6);
    let pole = |f: f64| WaveLoop { ship_gain: k * f, ..base }.analyse().unwrap().margins.largest_pole_real_part;
    let (mut lo, mut hi) = (1.0, 10.0);
    assert!(pole(lo) < 0.0 && pole(hi) > 0.0);
    for _ in 0..40 {
        let mid = 0.5 * (lo + hi);
        if pole(mid) < 0.0 { lo = mid } else { hi = mid }
    }
    let limit = lo;
    assert!((1.5..3.5).contains(&limit), "{limit}");
    let h = 0.1;
    for (factor, stable) in [(0.8, true), (1.25, false)] {
        let mut ship = TestShip::full_load(0.0);
        ship.nomoto_gain = k * limit * factor;
        ship.nomoto_time_constant = t;
        let mut autopilot = Autopilot::new();
        autopilot.set_parameters(Parameters { wave_frequency: 0.6, ..Parameters::default() }).unwrap();
        let setpoint = 1f64.to_radians();
        let mut worst_late = 0.0_f64;
        let duration = 3000.0;
        for n in 0..(duration / h) as usize {
            let time = n as f64 * h;
            let wave = 0.3f64.to_radians() * (0.6 * time).sin();
            autopilot.inputs.heading_setpoint = setpoint;
            autopilot.inputs.heading = crate::angles::wrap_to_two_pi(ship.heading + wave);
            autopilot.inputs.rudder_angle = ship.rudder;
            if n == 0 {
                autopilot.initialize(0.0).unwrap();
            }
            autopilot.step(time, h).unwrap();
            ship.advance(autopilot.outputs().rudder_command, h);
            if time > duration - 600.0 {
                worst_late = worst_late.max((ship.heading - setpoint).abs());
            }
        }
        println!(
            "K x {:.3} ({factor} x the wave loop's limit {limit:.3}, pole {:.4}): largest |error| over the last 600 s {:.3} deg",
            limit * factor,
            pole(limit * factor),
            worst_late.to_degrees()
        );
        if stable {
            assert!(worst_late < 0.1f64.to_radians(), "{}", worst_late.to_degrees());
        } else {
            assert!(worst_late > 1f64.to_radians(), "{}", worst_late.to_degrees());
        }
    }
}
