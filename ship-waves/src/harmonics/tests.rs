use super::*;

fn sea(cell: f64) -> HarmonicSea {
    let frequencies: Vec<f64> = (0..150).map(|i| 0.3 + 0.013 * i as f64).collect();
    let mut state = 0.1_f64;
    HarmonicSea::new(frequencies, 0.1, cell, || {
        state = (state * 991.0 + 0.317).fract();
        state
    })
}

/// With v held, cell after cell, the phases are phi_i0 + w_e,i t (the recurrence
/// against sin/cos of the accumulated angle).
#[test]
fn phases_turn_at_the_encounter_frequency() {
    for speed in [0.0, 7.0, -7.0] {
        let mut recurrence = sea(0.01);
        let start = recurrence.phases();
        let cells = 100_000;
        for index in 0..cells {
            recurrence.advance_full_cell(speed, index % RESYNC_CELLS == 0);
        }
        let t = cells as f64 * 0.01;
        for (i, phase) in recurrence.phases().iter().enumerate() {
            let w = recurrence.frequencies()[i];
            let expected = start[i] + encounter_frequency(w, speed) * t;
            let error = (phase - expected + std::f64::consts::PI)
                .rem_euclid(std::f64::consts::TAU)
                - std::f64::consts::PI;
            assert!(error.abs() < 1e-9, "v {speed}, w {w}: error {error}");
        }
    }
}

/// A speed that changes every cell (a turn) takes the Taylor path; it agrees with
/// recomputing the rotations from sin/cos every cell.
#[test]
fn taylor_updates_agree_with_exact_rotations() {
    let mut taylor = sea(0.01);
    let mut exact = sea(0.01);
    let mut largest: f64 = 0.0;
    for index in 0..20_000u64 {
        let speed = 7.0 * (1e-4 * index as f64).cos();
        let (m1, e1) = taylor.advance_full_cell(speed, index % RESYNC_CELLS == 0);
        let (m2, e2) = exact.advance_full_cell(speed, true);
        largest = largest.max((m1 - m2).abs()).max((e1 - e2).abs());
    }
    // Rounding only: y_w is ~1, and a phase error of 1e-12 rad per harmonic is
    // ~1e-11 on the sum.
    assert!(largest < 1e-11, "largest difference {largest}");
    println!("largest difference {largest:e}");
}

/// The middle value is the value half a cell on; a part of a cell turns like a
/// full cell of that length.
#[test]
fn middle_and_part_of_cell_values() {
    let mut full = sea(0.02);
    let mut halves = sea(0.02);
    let (middle, end) = full.advance_full_cell(3.0, true);
    let (_, first) = halves.advance_part_of_cell(3.0, 0.01);
    let (_, second) = halves.advance_part_of_cell(3.0, 0.01);
    assert!((middle - first).abs() < 1e-13, "{middle} vs {first}");
    assert!((end - second).abs() < 1e-13);
    assert!((full.elevation() - end).abs() < 1e-13);
}

#[test]
fn check_against_accepts_a_sea_run_on_and_refuses_edits() {
    let design = sea(0.01);
    let mut run_on = design.clone();
    for index in 0..1000 {
        run_on.advance_full_cell(
            6.0 * (0.001 * index as f64).cos(),
            index % RESYNC_CELLS == 0,
        );
    }
    assert_eq!(run_on.check_against(&design, 7.0), Ok(()));
    // The last speed along the waves was 6 cos(0.999) = 3.25 m/s.
    assert!(run_on.check_against(&design, 3.0).is_err());
    type Edit = fn(&mut HarmonicSea);
    let edits: [Edit; 5] = [
        |s| s.frequency[3] *= 1.0 + 1e-15,
        |s| s.amplitude = -s.amplitude,
        |s| s.cos_phase[0] = 2.0,
        |s| s.half_cell_sin[1] = f64::NAN,
        |s| {
            s.sin_phase.pop();
        },
    ];
    for edit in edits {
        let mut edited = run_on.clone();
        edit(&mut edited);
        assert!(edited.check_against(&design, 7.0).is_err());
    }
}

/// The rate is the derivative of the elevation.
#[test]
fn elevation_rate_is_the_derivative() {
    let mut sea = sea(1e-4);
    for _ in 0..10 {
        let before = sea.elevation();
        let rate = sea.elevation_rate(5.0);
        sea.advance_part_of_cell(5.0, 2e-4);
        let after_rate = sea.elevation_rate(5.0);
        let difference = (sea.elevation() - before) / 2e-4;
        assert!((difference - 0.5 * (rate + after_rate)).abs() < 1e-6 * rate.abs().max(1.0));
    }
}

/// Issue 14 (cargo-mutants: `is_finite` -> true survived): one NaN or infinity in
/// any phase or rotation makes the sea not finite.
#[test]
fn is_finite_looks_at_every_phase_and_rotation() {
    let good = sea(0.01);
    assert!(good.is_finite());
    for field in 0..4 {
        for bad in [f64::NAN, f64::INFINITY] {
            let mut s = good.clone();
            let v = match field {
                0 => &mut s.cos_phase,
                1 => &mut s.sin_phase,
                2 => &mut s.half_cell_cos,
                _ => &mut s.half_cell_sin,
            };
            let last = v.len() - 1;
            v[last] = bad;
            assert!(!s.is_finite(), "field {field} = {bad}");
        }
    }
}
