//! The loop analysis against computations that share none of its code:
//! - closed-loop poles: eigenvalues of the state-space loop written from the time-domain
//!   equations (plant eqs. 2 and 5, LESO eq. 14, law eq. 16), which also checks the
//!   corrected coefficients of eq. 40;
//! - C(jw): the observer and law solved as a complex linear system at each frequency;
//! - crossovers and bandwidth: a dense frequency sweep of L(jw) from the state space,
//!   each sign change refined by bisection;
//! - margins by their meaning: the loop gain scaled just inside / outside the margin
//!   gives a stable / unstable closed loop;
//! - and the two -3 dB figures of section 4.1, 0.267 and 0.313 rad/s, within 1 %.

use nalgebra::{Complex, DMatrix, Matrix3, Vector3};

use super::*;

const FULL_LOAD: (f64, f64) = crate::tests::test_ship::SHIPS[8];

fn model(k: f64, t: f64, wc: f64, wo: f64, b0: f64) -> LoopModel {
    LoopModel {
        ship_gain: k,
        ship_time_constant: t,
        steering_time_constant: 2.5,
        control_bandwidth: wc,
        observer_bandwidth: wo,
        control_gain: b0,
    }
}

/// The cases: the paper's set, others across the loading conditions, unstable ones.
fn cases() -> Vec<LoopModel> {
    let (k, t) = FULL_LOAD;
    vec![
        model(k, t, 0.04, 0.3, 0.00065),
        model(k, t, 0.04, 0.3, k / t),
        model(k, t, 0.08, 0.3, k / t),
        model(0.4359, 616.5128, 0.04, 0.15, 0.4359 / 616.5128),
        model(0.1385, 166.191, 0.02, 1.0, 0.0009),
        model(4.0 * k, t, 0.04, 0.3, k / t), // unstable (K x 4)
        model(k, 8.0 * t, 0.04, 0.3, k / t), // unstable (T x 8)
        model(k, t, 0.1, 10.0, k / t),
    ]
}

/// The closed loop x' = A x, x = [delta, r, phi, z1, z2, z3] with phi_d = 0: steering
/// machine T_E delta' = u - delta, ship T r' = K delta - r, phi' = r, observer fed with
/// the controller's u (eq. 14), u = (-kp z1 - kd z2 - z3)/b0 (eq. 16).
fn closed_loop_matrix(m: &LoopModel) -> DMatrix<f64> {
    let (wc, wo, b0) = (m.control_bandwidth, m.observer_bandwidth, m.control_gain);
    let (l1, l2, l3) = (3.0 * wo, 3.0 * wo * wo, wo.powi(3));
    let u = [0.0, 0.0, 0.0, -wc * wc / b0, -2.0 * wc / b0, -1.0 / b0];
    let mut a = DMatrix::<f64>::zeros(6, 6);
    let te = m.steering_time_constant;
    for j in 0..6 {
        a[(0, j)] = u[j] / te;
        a[(4, j)] = b0 * u[j];
    }
    a[(0, 0)] -= 1.0 / te;
    a[(1, 0)] = m.ship_gain / m.ship_time_constant;
    a[(1, 1)] = -1.0 / m.ship_time_constant;
    a[(2, 1)] = 1.0;
    // z1' = z2 - l1 (z1 - phi), z2' = z3 - l2 (z1 - phi) + b0 u, z3' = -l3 (z1 - phi)
    for (row, l) in [(3, l1), (4, l2), (5, l3)] {
        a[(row, 3)] -= l;
        a[(row, 2)] += l;
    }
    a[(3, 4)] += 1.0;
    a[(4, 5)] += 1.0;
    a
}

/// C(jw) = -u/phi from the observer and law: z' = (Az - b0 e2 f) z + l phi, u = f z.
fn controller_by_state_space(m: &LoopModel, w: f64) -> Complex<f64> {
    let (wc, wo, b0) = (m.control_bandwidth, m.observer_bandwidth, m.control_gain);
    let l = Vector3::new(3.0 * wo, 3.0 * wo * wo, wo.powi(3));
    let f = [-wc * wc / b0, -2.0 * wc / b0, -1.0 / b0];
    let mut a = Matrix3::new(-l[0], 1.0, 0.0, -l[1], 0.0, 1.0, -l[2], 0.0, 0.0);
    for j in 0..3 {
        a[(1, j)] += b0 * f[j];
    }
    let s = Complex::new(0.0, w);
    let m_c: Matrix3<Complex<f64>> = Matrix3::identity() * s - a.map(|x| Complex::new(x, 0.0));
    let z = m_c.try_inverse().unwrap() * l.map(|x| Complex::new(x, 0.0));
    -(z[0] * f[0] + z[1] * f[1] + z[2] * f[2])
}

fn open_loop_by_state_space(m: &LoopModel, w: f64) -> Complex<f64> {
    let s = Complex::new(0.0, w);
    let plant =
        m.ship_gain / ((s * m.steering_time_constant + 1.0) * (s * m.ship_time_constant + 1.0) * s);
    controller_by_state_space(m, w) * plant
}

/// Sign changes of f(L(jw), w) over a log sweep of 50,000 points in [1e-5, 1e2] rad/s
/// (L evaluated once per point), each refined by bisection.
fn sweep(l: &impl Fn(f64) -> Complex<f64>, f: impl Fn(Complex<f64>) -> f64) -> Vec<f64> {
    let n = 50_000;
    let at = |i: usize| 1e-5 * 1e7f64.powf(i as f64 / n as f64);
    let signs: Vec<f64> = (0..=n).map(|i| f(l(at(i))).signum()).collect();
    let mut found = Vec::new();
    for i in 0..n {
        if signs[i] == signs[i + 1] {
            continue;
        }
        let (mut a, mut b) = (at(i), at(i + 1));
        for _ in 0..100 {
            let mid = 0.5 * (a + b);
            if f(l(mid)).signum() == signs[i] {
                a = mid;
            } else {
                b = mid;
            }
        }
        found.push(0.5 * (a + b));
    }
    found
}

fn assert_close(a: f64, b: f64, relative: f64, what: &str) {
    assert!((a - b).abs() <= relative * b.abs(), "{what}: {a} vs {b}");
}

#[test]
fn closed_loop_poles_are_the_state_space_eigenvalues() {
    for m in cases() {
        let mut ours: Vec<Complex<f64>> = m.closed_loop_poles();
        let mut theirs: Vec<Complex<f64>> = closed_loop_matrix(&m)
            .complex_eigenvalues()
            .iter()
            .copied()
            .collect();
        assert_eq!(ours.len(), 6);
        let key = |z: &Complex<f64>| (z.re, z.im);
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
        assert_eq!(analysis.margins.stable, largest < 0.0, "{m:?}");
        assert_close(
            analysis.margins.largest_pole_real_part,
            largest,
            1e-6,
            "largest real part",
        );
    }
}

#[test]
fn corrected_eq_40_is_the_observer_and_law() {
    for m in cases() {
        let (num, den) = m.controller();
        for w in [1e-4, 0.003, 0.05, 0.3, 2.0, 30.0] {
            let s = Complex::new(0.0, w);
            let ours = crate::design::polynomial::evaluate_complex(&num, s)
                / crate::design::polynomial::evaluate_complex(&den, s);
            let theirs = controller_by_state_space(&m, w);
            assert!(
                (ours - theirs).norm() <= 1e-9 * theirs.norm(),
                "{m:?} at {w}: {ours} vs {theirs}"
            );
            let l = m.open_loop_at(w);
            assert!((l - open_loop_by_state_space(&m, w)).norm() <= 1e-9 * l.norm());
        }
    }
}

#[test]
fn crossovers_and_bandwidth_match_a_dense_sweep() {
    for m in cases() {
        let a = m.analyse().unwrap();
        let l = |w: f64| open_loop_by_state_space(&m, w);
        let gain = sweep(&l, |l| l.norm() - 1.0);
        // Im L changes sign where L crosses the real axis; keep the negative crossings.
        let phase: Vec<f64> = sweep(&l, |l| l.im)
            .into_iter()
            .filter(|&w| l(w).re < 0.0)
            .collect();
        let bandwidth = sweep(&l, |l| (l / (l + 1.0)).norm() - 0.5f64.sqrt());
        assert_eq!(a.margins.gain_crossovers.len(), gain.len(), "{m:?}");
        assert_eq!(
            a.margins.phase_crossovers.len(),
            phase.len(),
            "{m:?}: {:?} vs {phase:?}",
            a.margins.phase_crossovers
        );
        for (x, y) in a
            .margins
            .gain_crossovers
            .iter()
            .zip(&gain)
            .chain(a.margins.phase_crossovers.iter().zip(&phase))
        {
            assert_close(*x, *y, 1e-9, "crossover");
        }
        assert_close(a.bandwidth, *bandwidth.last().unwrap(), 1e-9, "bandwidth");
        // Phase margin by its definition at the sweep's crossovers.
        let pm = gain
            .iter()
            .map(|&w| {
                let p = l(w).arg() + std::f64::consts::PI;
                p.sin().atan2(p.cos())
            })
            .fold(f64::MAX, f64::min);
        assert!((a.margins.phase_margin.value - pm).abs() < 1e-9, "{m:?}");
        // L/(1+L) (eq. 38) against the state-space loop's, across the band and at the
        // bandwidth, where its magnitude is 1/sqrt 2.
        for w in [1e-3, 0.03, a.bandwidth, 3.0 * a.bandwidth] {
            let (ours, theirs) = (m.complementary_sensitivity_at(w), l(w) / (l(w) + 1.0));
            assert!((ours - theirs).norm() <= 1e-9 * theirs.norm(), "{m:?} at {w}: {ours} vs {theirs}");
        }
        assert_close(m.complementary_sensitivity_at(a.bandwidth).norm(), 0.5f64.sqrt(), 1e-9, "|T| at the bandwidth");
    }
}

#[test]
fn gain_margins_bound_the_stable_range_of_the_loop_gain() {
    let stable_with_gain = |m: &LoopModel, factor: f64| {
        let scaled = LoopModel {
            ship_gain: m.ship_gain * factor,
            ..*m
        };
        let a = closed_loop_matrix(&scaled);
        a.complex_eigenvalues().iter().all(|z| z.re < 0.0)
    };
    let mut checked = 0;
    for m in cases() {
        let a = m.analyse().unwrap();
        if !a.margins.stable {
            assert!(a.margins.gain_margin.is_none() && a.margins.lower_gain_margin.is_none());
            continue;
        }
        let upper = a
            .margins
            .gain_margin
            .expect("a phase crossover above the gain crossover")
            .value;
        assert!(upper > 1.0);
        assert!(
            stable_with_gain(&m, upper * 0.999) && !stable_with_gain(&m, upper * 1.001),
            "{m:?}"
        );
        let lower = a
            .margins
            .lower_gain_margin
            .expect("the double integrator: conditionally stable")
            .value;
        assert!(lower < 1.0);
        assert!(
            stable_with_gain(&m, lower * 1.001) && !stable_with_gain(&m, lower * 0.999),
            "{m:?}"
        );
        checked += 1;
    }
    assert!(checked >= 5);
}

#[test]
fn section_4_1_minus_3_db_figures_are_reproduced() {
    // wo = 0.3 with wc = 0.04 -> 0.267 rad/s and with wc = 0.08 -> 0.313 rad/s, b0 = K/T
    // (full load; PAPER-NOTES section 4).
    let (k, t) = FULL_LOAD;
    for (wc, paper) in [(0.04, 0.267), (0.08, 0.313)] {
        let a = model(k, t, wc, 0.3, k / t).analyse().unwrap();
        assert_close(a.bandwidth, paper, 0.01, "-3 dB frequency");
    }
}

// Phase wrapping and eq. 29.
#[test]
fn phase_wrap_is_half_open() {
    assert!((wrap_phase(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-15);
    assert_eq!(wrap_phase(PI), PI);
    assert_eq!(wrap_phase(-PI), PI);
    assert!((wrap_phase(-0.3) + 0.3).abs() < 1e-15);
}

#[test]
fn eq_29_uses_0_09_rad_for_small_changes() {
    assert!((max_control_bandwidth(0.0702, 0.35, 1.0) - 2.0 * 0.0702 * 0.35).abs() < 1e-15);
    let small = max_control_bandwidth(0.0702, 0.35, 3f64.to_radians());
    assert!((small - 2.0 * 0.0702 * 0.35 / 0.09).abs() < 1e-15);
    assert_eq!(
        max_control_bandwidth(-0.1, 0.3, -1.0),
        max_control_bandwidth(0.1, 0.3, 1.0)
    );
    assert!(max_control_bandwidth(0.1, 0.3, 0.0).is_finite());
}

/// The loop's numbers must be finite and > 0, but the ship gain, which may be negative
/// (rudderDirection) and must be finite and non-zero; a refusal names the number.
#[test]
fn the_analysis_refuses_numbers_that_mean_nothing() {
    let good = model(0.0702, 107.0, 0.05, 0.5, 0.00065);
    good.check().unwrap();
    LoopModel { ship_gain: -0.0702, ..good }.check().unwrap();
    for bad in [0.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let error = LoopModel { ship_gain: bad, ..good }.analyse().unwrap_err();
        assert!(error.contains("ship gain must be finite and non-zero"), "{bad}: {error}");
    }
    type Edit = fn(&mut LoopModel, f64);
    let edits: [(Edit, &str); 5] = [
        (|m, v| m.ship_time_constant = v, "ship time constant"),
        (|m, v| m.steering_time_constant = v, "steering time constant"),
        (|m, v| m.control_bandwidth = v, "control bandwidth"),
        (|m, v| m.observer_bandwidth = v, "observer bandwidth"),
        (|m, v| m.control_gain = v, "control gain"),
    ];
    for (edit, name) in edits {
        for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            let mut m = good;
            edit(&mut m, bad);
            let error = m.check().unwrap_err();
            assert!(error.contains(&format!("{name} must be finite and > 0")), "{name} {bad}: {error}");
        }
    }
}

/// `loop_margins` takes any loop: one whose L is imaginary all along the axis (N even,
/// D odd: L = (1 + s^2) / (s (2 + s^2))) never crosses the negative real axis, not even
/// where L is 0 (w = 1) or infinite (w = sqrt 2); and a double integrator under a pure
/// gain (L = 1/s^2) has its closed-loop poles on the axis (+-j): it is not stable, and
/// has no gain margins.
#[test]
fn loop_margins_of_two_edge_loops() {
    let imaginary = loop_margins(&[1.0, 0.0, 1.0], &[0.0, 2.0, 0.0, 1.0]).unwrap();
    assert!(imaginary.stable, "{imaginary:?}");
    assert!(imaginary.phase_crossovers.is_empty(), "{:?}", imaginary.phase_crossovers);
    let double_integrator = loop_margins(&[1.0], &[0.0, 0.0, 1.0]).unwrap();
    assert!(!double_integrator.stable, "{double_integrator:?}");
    assert!(double_integrator.largest_pole_real_part.abs() < 1e-12);
    assert_eq!((double_integrator.gain_margin, double_integrator.lower_gain_margin), (None, None));
}
