use super::*;

fn sea(cell: f64) -> HarmonicSea {
    sea_of((0..150).map(|i| 0.3 + 0.013 * i as f64).collect(), cell)
}

/// Harmonics at `frequencies`, amplitude 0.1 m, phases from a fixed sequence.
fn sea_of(frequencies: Vec<f64>, cell: f64) -> HarmonicSea {
    let mut state = 0.1_f64;
    HarmonicSea::new(frequencies, 0.1, cell, || {
        state = (state * 991.0 + 0.317).fract();
        state
    })
}

/// A phase difference wrapped into [-pi, pi).
fn wrapped(difference: f64) -> f64 {
    (difference + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI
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
            let error = wrapped(phase - expected);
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
    assert_eq!(run_on.check_against(&design, 7.0, "shipSpeed"), Ok(()));
    // The last speed along the waves was 6 cos(0.999) = 3.25 m/s.
    assert!(run_on.check_against(&design, 3.0, "shipSpeed").unwrap_err().ends_with("exceeds shipSpeed"));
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
        assert!(edited.check_against(&design, 7.0, "shipSpeed").is_err());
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

/// The largest rotation change of each cell just below `TAYLOR_LIMIT`, cell after cell
/// (0.1 s cells, a speed swept from -6.8 to 6.8 m/s and back by 0.037 m/s a cell,
/// one way for longer than the resync period): the Taylor series keeps the rotations
/// those of the speed between the resyncs, and the phases w_e t, to rounding. At
/// 1e-3 rad the series' 3rd- to 5th-order terms are 2e-10 to 8e-18 of a rotation.
#[test]
fn taylor_updates_hold_at_the_limit() {
    let cell = 0.1;
    let mut taylor = sea(cell);
    let largest_wavenumber = *taylor.wavenumber.last().unwrap();
    let step = 0.95 * TAYLOR_LIMIT / (largest_wavenumber * 0.5 * cell);
    let sweep = (13.6 / step) as u64;
    let (mut speed, mut worst_rotation) = (-6.8_f64, 0.0_f64);
    // The expected phases, summed with compensation (Kahan) so that the reference's
    // own rounding stays below the checked error.
    let mut phase = taylor.phases();
    let mut lost = vec![0.0; phase.len()];
    taylor.advance_full_cell(speed, true);
    for i in 0..phase.len() {
        phase[i] += encounter_frequency(taylor.frequency[i], speed) * cell;
    }
    for index in 1..4 * sweep {
        speed += if (index / sweep) % 2 == 0 { step } else { -step };
        taylor.advance_full_cell(speed, index % RESYNC_CELLS == 0);
        for i in 0..phase.len() {
            let w_e = encounter_frequency(taylor.frequency[i], speed);
            let (sin, cos) = (w_e * 0.5 * cell).sin_cos();
            worst_rotation = worst_rotation
                .max((taylor.half_cell_cos[i] - cos).abs())
                .max((taylor.half_cell_sin[i] - sin).abs());
            let term = w_e * cell - lost[i];
            let sum = phase[i] + term;
            lost[i] = (sum - phase[i]) - term;
            phase[i] = sum;
        }
    }
    let mut worst_phase: f64 = 0.0;
    for (i, now) in taylor.phases().iter().enumerate() {
        let error = wrapped(now - phase[i]);
        worst_phase = worst_phase.max(error.abs());
    }
    println!("{sweep} cells a sweep: worst rotation error {worst_rotation:e}, phase error {worst_phase:e}");
    assert!(worst_rotation < 5e-14, "rotation error {worst_rotation:e}");
    assert!(worst_phase < 5e-12, "phase error {worst_phase:e}");
}

/// Changes of the speed beyond the Taylor limit (jumps between 7, -7 and 0 m/s on
/// 0.1 s cells: up to 0.36 rad for the largest harmonic), and the periodic resync,
/// recompute the rotations from sin/cos: the phases stay w_e t to rounding.
#[test]
fn large_speed_changes_recompute_the_rotations() {
    let mut jumping = sea(0.1);
    let mut phase = jumping.phases();
    for index in 0..1_000u64 {
        let speed = [7.0, -7.0, 0.0][(index % 3) as usize];
        jumping.advance_full_cell(speed, index % RESYNC_CELLS == 0);
        for (i, &w) in jumping.frequency.iter().enumerate() {
            phase[i] += encounter_frequency(w, speed) * 0.1;
        }
    }
    for (i, now) in jumping.phases().iter().enumerate() {
        let error = wrapped(now - phase[i]);
        assert!(error.abs() < 1e-11, "harmonic {i}: phase error {error:e}");
    }
}

/// Every drop of the speed (0.0005 to 7 m/s, from 7 m/s, on 1 s cells) whose largest
/// rotation change is beyond the Taylor limit recomputes the rotations: they are
/// sin/cos of the new w_e dt / 2 to rounding, whatever the size of the drop. In the
/// test sea (harmonics to 2.2 rad/s) and in one of a short wind sea's range (to
/// 6 rad/s, where k = 3.7 rad/m).
#[test]
fn every_speed_drop_beyond_the_limit_recomputes_the_rotations() {
    let cell = 1.0;
    let short_sea = sea_of((0..150).map(|i| 0.5 + 5.5 * i as f64 / 149.0).collect(), cell);
    for mut at_speed in [sea(cell), short_sea] {
        at_speed.advance_full_cell(7.0, true);
        let largest_wavenumber = *at_speed.wavenumber.last().unwrap();
        let mut worst: f64 = 0.0;
        for step in 1..=14_000 {
            let drop = 0.0005 * step as f64;
            if drop * largest_wavenumber * 0.5 * cell <= TAYLOR_LIMIT {
                continue;
            }
            let mut dropped = at_speed.clone();
            dropped.advance_full_cell(7.0 - drop, false);
            for i in 0..dropped.frequency.len() {
                let angle = encounter_frequency(dropped.frequency[i], 7.0 - drop) * 0.5 * cell;
                let (sin, cos) = angle.sin_cos();
                worst = worst
                    .max((dropped.half_cell_cos[i] - cos).abs())
                    .max((dropped.half_cell_sin[i] - sin).abs());
            }
        }
        assert!(worst < 1e-15, "k up to {largest_wavenumber}: worst rotation error {worst:e}");
    }
}

/// The resync renormalises the phasors: one restored a little off unit length (as
/// `check_against` lets through, < 1e-9) is of unit length after the next resync.
#[test]
fn the_resync_renormalises_the_phasors() {
    let mut restored = sea(0.01);
    for i in 0..restored.frequency.len() {
        restored.cos_phase[i] *= 1.0 + 4e-10;
        restored.sin_phase[i] *= 1.0 + 4e-10;
    }
    assert_eq!(restored.check_against(&sea(0.01), 7.0, "shipSpeed"), Ok(()));
    restored.advance_full_cell(3.0, true);
    for (c, s) in restored.cos_phase.iter().zip(&restored.sin_phase) {
        assert!((c.hypot(*s) - 1.0).abs() < 1e-15, "|phasor| - 1 = {:e}", c.hypot(*s) - 1.0);
    }
}

/// The full cell's sum has a fixed order, which the golden trajectories pin bit for
/// bit: lane l sums the harmonics i = l mod 4 of the first n - n % 4, the last n % 4
/// go to lane 0, and the lanes add as (0 + 1) + (2 + 3).
#[test]
fn the_full_cell_sum_has_its_fixed_order() {
    for count in [150, 151, 153] {
        let mut sea = sea_of((0..count).map(|i| 0.3 + 0.013 * i as f64).collect(), 0.01);
        let (_, end) = sea.advance_full_cell(2.0, false);
        let mut lanes = [0.0; 4];
        for (i, c) in sea.cos_phase.iter().enumerate() {
            lanes[if i < count / 4 * 4 { i % 4 } else { 0 }] += c;
        }
        let expected = 0.1 * ((lanes[0] + lanes[1]) + (lanes[2] + lanes[3]));
        assert_eq!(end.to_bits(), expected.to_bits(), "{count} harmonics: {end} vs {expected}");
    }
}

/// The largest | |phasor|^2 - 1 | of the sea's harmonics.
fn largest_norm_error(sea: &HarmonicSea) -> f64 {
    sea.cos_phase
        .iter()
        .zip(&sea.sin_phase)
        .map(|(c, s)| (c * c + s * s - 1.0).abs())
        .fold(0.0, f64::max)
}

/// 10^7 part-cell steps (a master stepping at half the internal step for 13.9 hours of
/// 0.01 s cells, at a speed along the waves that makes the rotations irregular): the
/// phasors stay of unit length to rounding, far inside the 1e-9 of `check_against`,
/// and the sea passes its own check. Without the renormalisation the error grows by
/// about 2e-16 a step, past 1e-9 after some 5e6 steps.
#[test]
fn ten_million_part_cell_steps_keep_the_phasors_of_unit_length() {
    let frequencies: Vec<f64> = (0..4).map(|i| 0.35 + 0.29 * i as f64).collect();
    let mut turned = sea_of(frequencies.clone(), 0.01);
    let design = sea_of(frequencies, 0.01);
    let mut largest = 0.0_f64;
    for step in 0..10_000_000_u64 {
        turned.advance_part_of_cell(3.7, 0.005 - 1e-4 * (step % 7) as f64);
        if step % 100_000 == 0 {
            largest = largest.max(largest_norm_error(&turned));
        }
    }
    largest = largest.max(largest_norm_error(&turned));
    assert!(largest < 1e-14, "| |phasor|^2 - 1 | reached {largest:e}");
    assert_eq!(turned.check_against(&design, 7.0, "shipSpeed"), Ok(()));
}
