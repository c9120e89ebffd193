//! The wave loop's numerics: bad numbers refused, an overflowed response refused,
//! the sweep's grid.

use nalgebra::Complex;

use super::*;

#[test]
fn bad_numbers_are_errors_not_panics() {
    let base = default_loop(LOADING[8], 0.1, 0.6);
    for bad in [f64::NAN, f64::INFINITY, 0.0, -1.0] {
        for m in [
            WaveLoop { ship_time_constant: bad, ..base },
            WaveLoop { control_bandwidth: bad, ..base },
            WaveLoop { control_gain: bad, ..base },
            WaveLoop { observer_bandwidth: bad, ..base },
            WaveLoop { wave_frequency: bad, ..base },
            WaveLoop { servo_rate_limit: bad, ..base },
            WaveLoop { servo_gain: bad, ..base },
        ] {
            assert!(m.analyse().is_err(), "{m:?}");
        }
    }
    assert!(WaveLoop { ship_gain: 0.0, ..base }.analyse().is_err());
    assert!(WaveLoop { ship_gain: f64::NAN, ..base }.analyse().is_err());
    // Extreme but valid numbers: an answer or an error, never a panic.
    for m in [
        WaveLoop { control_gain: 1e-9, ..base },
        WaveLoop { control_bandwidth: 10.0, observer_bandwidth: 100.0, ..base },
        WaveLoop { wave_frequency: 0.12, ..base },
        WaveLoop { wave_frequency: 0.1, observer_bandwidth: 0.1, ..base },
        WaveLoop { ship_gain: -10.0, ship_time_constant: 1e5, ..base },
        WaveLoop { servo_rate_limit: 1.0, servo_gain: 1e4, ..base },
    ] {
        let _ = m.analyse();
    }
}

/// `open_loop_at` refuses an L with one part finite and the other not, as it refuses
/// one with both non-finite. That happens where the last product, -A (G_u + G_y P),
/// overflows in one part only: the ship gain is chosen near f64::MAX over |G_y P| at
/// K = 1 (b0 small, so that this K is finite), so that the sum's two parts are finite
/// and Im L overflows while Re L does not (checked here with `open_loop_at`'s own
/// expression, operation for operation).
#[test]
fn an_l_with_one_part_overflowed_is_refused() {
    let unit = WaveLoop { ship_gain: 1.0, control_gain: 1e-6, ..default_loop(LOADING[8], 0.1, 0.6) };
    let gain = unit.observer_gain().unwrap();
    let a = unit.actuator_bandwidth();
    let mut tried = 0;
    for i in 1..400 {
        // w below the actuator bandwidth, where |A| > 1/sqrt 2.
        let w = a * i as f64 / 400.0;
        let s = Complex::new(0.0, w);
        let (g_y, g_u) = unit.controller_at(&gain, w).unwrap();
        let per_gain = g_y / (s * (s * unit.ship_time_constant + 1.0));
        let actuator = Complex::from(a) / (s + a);
        for scale in [1.2, 1.3, 1.4, -1.2, -1.3, -1.4] {
            let ship_gain = f64::MAX / per_gain.norm() * scale;
            let ship = Complex::from(ship_gain) / (s * (s * unit.ship_time_constant + 1.0));
            let sum = g_u + g_y * ship;
            let l = -actuator * sum;
            if !(ship_gain.is_finite() && sum.re.is_finite() && sum.im.is_finite())
                || !(l.re.is_finite() && !l.im.is_finite())
            {
                continue;
            }
            tried += 1;
            let m = WaveLoop { ship_gain, ..unit };
            assert!(m.check().is_ok());
            assert_eq!(m.open_loop_at(&gain, w), None, "w {w}, K {ship_gain:e}, L {l}");
        }
    }
    assert!(tried > 0, "no frequency where Im L alone overflows");
}

/// The sweep's grid: from LOWEST_FREQUENCY to HIGHEST_FREQUENCY with GRID_PER_DECADE
/// equal log steps in every decade.
#[test]
fn the_sweep_has_its_density_in_every_decade() {
    let grid = frequency_grid();
    let decades = (HIGHEST_FREQUENCY.log10() - LOWEST_FREQUENCY.log10()).round() as usize;
    assert_eq!(grid.len(), decades * GRID_PER_DECADE + 1);
    assert_eq!(grid[0], LOWEST_FREQUENCY);
    assert!((grid[grid.len() - 1] / HIGHEST_FREQUENCY - 1.0).abs() < 1e-12);
    let step = 10f64.powf(1.0 / GRID_PER_DECADE as f64);
    assert!(grid.windows(2).all(|pair| (pair[1] / pair[0] / step - 1.0).abs() < 1e-12));
}
