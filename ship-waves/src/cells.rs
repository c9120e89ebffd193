//! The ship's clock: whole cells of the internal grid, counted as an integer.

/// A step that ends within this fraction of dt of a cell boundary ends on it
/// (h = 0.1 with dt = 0.01 is ten full cells, whatever the rounding of 0.1).
pub const BOUNDARY_SNAP: f64 = 1e-9;

/// How a communication step of `step` from `elapsed` into a cell of length `cell`
/// splits into cells: `boundaries` cell boundaries crossed (whole cells counted as an
/// integer, issue 12), then `remainder` in [0, cell) into the last cell. An end within
/// BOUNDARY_SNAP cell (or the rounding of elapsed + step) of a boundary is on it.
pub fn split_into_cells(elapsed: f64, step: f64, cell: f64) -> (u64, f64) {
    let end = elapsed + step;
    let tolerance = (BOUNDARY_SNAP * cell).max(8.0 * f64::EPSILON * end);
    // When end is within rounding of a boundary, end / cell may round up to it and the
    // remainder is a rounding error below 0, far inside the tolerance: it snaps to 0
    // below, the same as stepping back a cell and snapping up. (This holds while the
    // tolerance is below a cell, end / cell < 1 / (8 eps) = 5.6e14 cells: 177,000
    // years of 0.01 s cells; the hulls' check_step bounds a call far below that.)
    let mut boundaries = (end / cell).floor();
    let mut remainder = end - boundaries * cell;
    if remainder >= cell - tolerance {
        boundaries += 1.0;
        remainder = 0.0;
    } else if remainder <= tolerance {
        remainder = 0.0;
    }
    (boundaries as u64, remainder)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn split_into_cells_counts_whole_cells() {
        assert_eq!(split_into_cells(0.0, 0.1, 0.01), (10, 0.0));
        assert_eq!(split_into_cells(0.0, 10_000.0, 0.01), (1_000_000, 0.0));
        assert_eq!(split_into_cells(0.0, 0.005, 0.01), (0, 0.005));
        assert_eq!(split_into_cells(0.007, 0.003, 0.01), (1, 0.0));
        let (boundaries, remainder) = split_into_cells(0.0, 0.037, 0.01);
        assert_eq!(boundaries, 3);
        assert!((remainder - 0.007).abs() < 1e-15);
        let (boundaries, remainder) = split_into_cells(0.004, 1e6 + 0.003, 0.01);
        assert_eq!(boundaries, 100_000_000);
        assert!((remainder - 0.007).abs() < 1e-9, "{remainder}");
        // Just short of a boundary by less than the snap: on it.
        assert_eq!(split_into_cells(0.0, 0.01 - 1e-13, 0.01), (1, 0.0));
        assert_eq!(split_into_cells(0.0, 0.01 + 1e-13, 0.01), (1, 0.0));
        // The snap is a fraction of the cell (1e-9 of 0.01 s = 1e-11 s), not more
        // (issue 14, cargo-mutants: BOUNDARY_SNAP / cell survived): 1e-10 s off a
        // boundary is a real remainder.
        let (boundaries, remainder) = split_into_cells(0.0, 0.01 - 1e-10, 0.01);
        assert_eq!(boundaries, 0);
        assert!((remainder - (0.01 - 1e-10)).abs() < 1e-17, "{remainder}");
        assert_eq!(split_into_cells(0.0, 1e-10, 0.01), (0, 1e-10));
        // An end whose quotient rounds up onto a boundary (0.35 / 0.01 is 35 in floating
        // point, and 35 * 0.01 is above 0.35): on it, never a negative remainder.
        assert!(0.35 - 35.0 * 0.01 < 0.0 && (0.35_f64 / 0.01).floor() == 35.0);
        assert_eq!(split_into_cells(0.0, 0.35, 0.01), (35, 0.0));
        assert_eq!(split_into_cells(0.3, 0.05, 0.01), (35, 0.0));
    }
}
