//! The implemented loop's analysis against a state-space model written here from the
//! time-domain equations, sharing none of its polynomials: ship T r' = K delta - r,
//! phi' = r; steering machine T_E delta' = delta_r - delta with the servo law
//! delta_r = T_E (-k1 k2 (delta - delta_d)) + delta (eqs. 30-33, tanh linearized);
//! observer (eq. 14) fed with the measured heading and the measured rudder delta; law
//! delta_d = (-kp z1 - kd z2 - z3)/b0 (eq. 16).

use nalgebra::{Complex, DMatrix, DVector};

use super::*;
use crate::design::loop_analysis::LoopModel;

const FULL_LOAD: (f64, f64) = crate::tests::test_ship::SHIPS[8];

#[allow(clippy::too_many_arguments)]
fn implemented(
    k: f64,
    t: f64,
    te: f64,
    wc: f64,
    wo: f64,
    b0: f64,
    k1: f64,
    k2: f64,
) -> ImplementedLoop {
    ImplementedLoop {
        model: LoopModel {
            ship_gain: k,
            ship_time_constant: t,
            steering_time_constant: te,
            control_bandwidth: wc,
            observer_bandwidth: wo,
            control_gain: b0,
        },
        servo_rate_limit: k1,
        servo_gain: k2,
    }
}

fn cases() -> Vec<ImplementedLoop> {
    let (k, t) = FULL_LOAD;
    vec![
        implemented(k, t, 2.5, 0.04, 0.3, k / t, 0.05, 20.0),
        implemented(k, t, 2.5, 0.04, 0.3, 0.00065, 0.05, 20.0),
        implemented(
            k,
            t,
            2.5,
            0.04,
            0.4287,
            k / t,
            3f64.to_radians(),
            1.0 / 3f64.to_radians(),
        ),
        implemented(
            0.4359,
            616.5128,
            1.0,
            0.03,
            0.15,
            0.4359 / 616.5128,
            0.1,
            5.0,
        ),
        implemented(0.1385, 166.191, 4.0, 0.02, 1.0, 0.0009, 0.05, 20.0),
        implemented(4.0 * k, t, 2.5, 0.04, 0.3, k / t, 0.05, 20.0), // unstable (K x 4)
        implemented(k, t, 2.5, 0.1, 10.0, k / t, 0.05, 20.0),
    ]
}

/// x = [delta, r, phi, z1, z2, z3]; (A, b, c, e): x' = A x + b v + e w with the loop
/// open at the rudder demand (v replaces delta_d in the servo law, the demand is c x)
/// and, for `e`, at the heading measurement (w replaces phi in the observer).
struct StateSpace {
    a_open_u: DMatrix<f64>,
    a_open_y: DMatrix<f64>,
    b: DVector<f64>,
    c: DVector<f64>,
    e: DVector<f64>,
}

fn state_space(m: &ImplementedLoop, actuator_factor: f64) -> StateSpace {
    let p = &m.model;
    let (wc, wo, b0) = (p.control_bandwidth, p.observer_bandwidth, p.control_gain);
    let (k, t, te) = (p.ship_gain, p.ship_time_constant, p.steering_time_constant);
    let (k1, k2) = (m.servo_rate_limit, m.servo_gain);
    let l = [3.0 * wo, 3.0 * wo * wo, wo.powi(3)];
    let mut c = DVector::<f64>::zeros(6);
    c[3] = -wc * wc / b0;
    c[4] = -2.0 * wc / b0;
    c[5] = -1.0 / b0;
    // Servo law: delta_r = te (-k1 k2 (delta - g v)) + delta, g the actuator factor;
    // steering machine: delta' = (delta_r - delta) / te.
    let mut a = DMatrix::<f64>::zeros(6, 6);
    let mut b = DVector::<f64>::zeros(6);
    let delta_r_per_delta = -te * k1 * k2 + 1.0;
    a[(0, 0)] = (delta_r_per_delta - 1.0) / te;
    b[0] = te * k1 * k2 * actuator_factor / te;
    a[(1, 0)] = k / t;
    a[(1, 1)] = -1.0 / t;
    a[(2, 1)] = 1.0;
    // z1' = z2 + l1 (y - z1), z2' = z3 + l2 (y - z1) + b0 delta, z3' = l3 (y - z1).
    for (row, li) in [(3, l[0]), (4, l[1]), (5, l[2])] {
        a[(row, 3)] -= li;
    }
    a[(3, 4)] = 1.0;
    a[(4, 5)] = 1.0;
    a[(4, 0)] += b0;
    let mut e = DVector::<f64>::zeros(6);
    e[3] = l[0];
    e[4] = l[1];
    e[5] = l[2];
    let a_open_u = {
        let mut x = a.clone();
        for row in 3..6 {
            x[(row, 2)] += e[row];
        }
        x
    };
    let a_open_y = &a + &b * c.transpose();
    StateSpace {
        a_open_u,
        a_open_y,
        b,
        c,
        e,
    }
}

fn closed_loop_matrix(m: &ImplementedLoop, actuator_factor: f64) -> DMatrix<f64> {
    let ss = state_space(m, actuator_factor);
    &ss.a_open_u + &ss.b * ss.c.transpose()
}

/// -(output)/(input) of the open loop: c^T (jw - A)^-1 b.
fn transfer(a: &DMatrix<f64>, b: &DVector<f64>, c: &DVector<f64>, w: f64) -> Complex<f64> {
    let n = a.nrows();
    let m = DMatrix::<Complex<f64>>::identity(n, n) * Complex::new(0.0, w)
        - a.map(|x| Complex::new(x, 0.0));
    let x = m.lu().solve(&b.map(|x| Complex::new(x, 0.0))).unwrap();
    -(0..n).map(|i| x[i] * c[i]).sum::<Complex<f64>>()
}

fn stable(a: &DMatrix<f64>) -> bool {
    a.complex_eigenvalues().iter().all(|z| z.re < 0.0)
}

#[test]
fn characteristic_polynomial_roots_are_the_state_space_eigenvalues() {
    for m in cases() {
        let key = |z: &Complex<f64>| (z.re, z.im);
        let mut ours = crate::design::polynomial::roots(&m.characteristic_polynomial());
        let mut theirs: Vec<_> = closed_loop_matrix(&m, 1.0)
            .complex_eigenvalues()
            .iter()
            .copied()
            .collect();
        assert_eq!(ours.len(), 6);
        ours.sort_by(|a, b| key(a).partial_cmp(&key(b)).unwrap());
        theirs.sort_by(|a, b| key(a).partial_cmp(&key(b)).unwrap());
        for (a, b) in ours.iter().zip(&theirs) {
            assert!(
                (a - b).norm() <= 1e-6 * b.norm().max(1e-3),
                "{m:?}: {a} vs {b}"
            );
        }
        let analysis = m.analyse().unwrap();
        let largest = theirs.iter().map(|z| z.re).fold(f64::MIN, f64::max);
        for at in [&analysis.at_rudder_demand, &analysis.at_heading] {
            assert_eq!(at.stable, largest < 0.0, "{m:?}");
            assert!((at.largest_pole_real_part - largest).abs() <= 1e-6 * largest.abs().max(1e-4));
        }
    }
}

#[test]
fn open_loops_are_the_state_space_transfers() {
    for m in cases() {
        let ss = state_space(&m, 1.0);
        let (nu, du) = m.open_loop_at_rudder_demand();
        let (ny, dy) = m.open_loop_at_heading();
        let mut phi = DVector::<f64>::zeros(6);
        phi[2] = 1.0;
        for w in [1e-4, 0.003, 0.05, 0.3, 2.0, 30.0] {
            let ours = crate::design::loop_analysis::ratio_at(&nu, &du, w);
            let theirs = transfer(&ss.a_open_u, &ss.b, &ss.c, w);
            assert!(
                (ours - theirs).norm() <= 1e-8 * theirs.norm(),
                "{m:?} at {w}: {ours} vs {theirs}"
            );
            let ours = crate::design::loop_analysis::ratio_at(&ny, &dy, w);
            let theirs = transfer(&ss.a_open_y, &ss.e, &phi, w);
            assert!(
                (ours - theirs).norm() <= 1e-8 * theirs.norm(),
                "{m:?} at {w}: {ours} vs {theirs}"
            );
        }
    }
}

#[test]
fn the_implemented_loop_does_not_depend_on_the_steering_time_constant() {
    let (k, t) = FULL_LOAD;
    let base = implemented(k, t, 2.5, 0.04, 0.3, k / t, 0.05, 20.0)
        .analyse()
        .unwrap();
    for te in [0.5, 10.0] {
        let other = implemented(k, t, te, 0.04, 0.3, k / t, 0.05, 20.0)
            .analyse()
            .unwrap();
        assert_eq!(other, base);
    }
}

#[test]
fn margins_bound_the_stable_ranges_of_the_actuator_gain_and_of_k() {
    let mut checked = 0;
    for m in cases() {
        let a = m.analyse().unwrap();
        if !a.at_heading.stable {
            assert!(a.at_heading.gain_margin.is_none() && a.at_rudder_demand.gain_margin.is_none());
            assert!(a.at_heading.lower_gain_margin.is_none());
            continue;
        }
        let with_k = |f: f64| {
            let mut scaled = m;
            scaled.model.ship_gain *= f;
            stable(&closed_loop_matrix(&scaled, 1.0))
        };
        let upper = a.at_heading.gain_margin.expect("K bounded above").value;
        assert!(with_k(upper * 0.999) && !with_k(upper * 1.001), "{m:?}");
        let lower = a
            .at_heading
            .lower_gain_margin
            .expect("K bounded below")
            .value;
        assert!(with_k(lower * 1.001) && !with_k(lower * 0.999), "{m:?}");
        let with_actuator = |f: f64| stable(&closed_loop_matrix(&m, f));
        match a.at_rudder_demand.gain_margin {
            Some(g) => assert!(with_actuator(g.value * 0.999) && !with_actuator(g.value * 1.001)),
            None => assert!(
                [1.5, 3.0, 10.0, 100.0, 1e4]
                    .iter()
                    .all(|&f| with_actuator(f)),
                "{m:?}"
            ),
        }
        match a.at_rudder_demand.lower_gain_margin {
            Some(g) => assert!(with_actuator(g.value * 1.001) && !with_actuator(g.value * 0.999)),
            None => assert!(
                [0.5, 0.1, 1e-2, 1e-3].iter().all(|&f| with_actuator(f)),
                "{m:?}"
            ),
        }
        checked += 1;
    }
    assert!(checked >= 5);
}

#[test]
fn full_load_paper_gains_margins() {
    // The reviewer's numpy check: phase margin 79.5 deg at 0.077 rad/s at the rudder
    // demand; stable for K from 0.089x to 3.67x (the paper's loop: 0.095x to 2.58x).
    let (k, t) = FULL_LOAD;
    let a = implemented(k, t, 2.5, 0.04, 0.3, k / t, 0.05, 20.0)
        .analyse()
        .unwrap();
    let pm = a.at_rudder_demand.phase_margin;
    assert!((pm.value.to_degrees() - 79.47).abs() < 0.05, "{pm:?}");
    assert!((pm.frequency - 0.0771).abs() < 5e-4, "{pm:?}");
    assert!(
        a.at_rudder_demand.gain_margin.is_none() && a.at_rudder_demand.lower_gain_margin.is_none()
    );
    let upper = a.at_heading.gain_margin.unwrap().value;
    let lower = a.at_heading.lower_gain_margin.unwrap().value;
    assert!(
        (upper - 3.672).abs() < 1e-3 && (lower - 0.0891).abs() < 1e-3,
        "{upper} {lower}"
    );
}

/// The analysis refuses servo gains that are not finite and > 0, and the paper's
/// loop numbers its own check refuses, naming the number.
#[test]
fn the_analysis_refuses_bad_servo_gains_and_loop_numbers() {
    let good = implemented(FULL_LOAD.0, FULL_LOAD.1, 2.5, 0.05, 0.5, 0.0005, 0.05, 10.0);
    assert!(good.analyse().is_ok());
    for bad in [0.0, -0.05, f64::NAN, f64::INFINITY] {
        let mut rate = good;
        rate.servo_rate_limit = bad;
        let refusal = rate.analyse().unwrap_err();
        assert!(refusal.contains("servo rate limit must be finite and > 0"), "{refusal}");
        let mut gain = good;
        gain.servo_gain = bad;
        let refusal = gain.analyse().unwrap_err();
        assert!(refusal.contains("servo gain must be finite and > 0"), "{refusal}");
        let mut loop_number = good;
        loop_number.model.observer_bandwidth = bad;
        let refusal = loop_number.analyse().unwrap_err();
        assert!(refusal.contains("observer bandwidth must be finite and > 0"), "{refusal}");
    }
}
