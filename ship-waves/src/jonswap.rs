//! The JONSWAP spectrum and the frequencies of its harmonic realisation.
//!
//! # Form
//!
//! The standard JONSWAP form of DNV-RP-C205 (Environmental conditions and environmental
//! loads, 2010, section 3.5.5.2), built on the paper's Pierson-Moskowitz spectrum
//! (eq. 6, alpha = 8.1e-3, B = 3.11 / Hs^2, the fully developed sea) so that it has the
//! same peak frequency wp (eq. 9):
//!
//! ```text
//! S_J(w) = A_gamma S_PM(w) gamma^r,   r = exp(-(w - wp)^2 / (2 sigma^2 wp^2)),
//! sigma = 0.07 for w <= wp, 0.09 for w > wp,   A_gamma = 1 - 0.287 ln(gamma)
//! ```
//!
//! A_gamma is Goda's normalisation (quoted by DNV-RP-C205): gamma = 1 gives S_PM
//! exactly, and the area stays that of S_PM (Hs^2/16 to 0.3 %) within 1 % for
//! 1 <= gamma <= 5, the range of DNV's gamma(Tp, Hs) (a test measures it; at gamma = 7
//! it is 1.8 % low). Both factors peak at wp with zero slope, so
//! S_J peaks at wp exactly.
//!
//! # Harmonics
//!
//! [`harmonic_frequencies`] splits [`LOWEST_PEAK_MULTIPLE`] wp ..
//! [`HIGHEST_PEAK_MULTIPLE`] wp into N bands of equal energy and draws one frequency in
//! each, with density proportional to S inside the band (stratified sampling of the
//! spectrum): every harmonic carries m0 / N, and the expected spectrum of the sum is S
//! itself, not a comb. The frequencies are random reals, so the sum has no period (an
//! equally spaced comb of spacing dw would repeat after 2 pi / dw).

use crate::waves::{peak_frequency, pierson_moskowitz_spectrum};

/// Default peak enhancement factor gamma (JONSWAP mean, DNV-RP-C205).
pub const DEFAULT_GAMMA: f64 = 3.3;

/// The harmonics span [0.5 wp, 6 wp]: for S_PM the energy below 0.5 wp is
/// exp(-1.25 * 16) = 2e-9 of m0 and above 6 wp 1 - exp(-1.25 / 6^4) = 9.6e-4; JONSWAP
/// (gamma > 1) is more concentrated still. The range holds 99.9 % of the energy.
pub const LOWEST_PEAK_MULTIPLE: f64 = 0.5;
pub const HIGHEST_PEAK_MULTIPLE: f64 = 6.0;

/// Points of the grid on which the cumulative spectrum is tabulated for the bands.
const CUMULATIVE_GRID_POINTS: usize = 4096;

/// Spectral width sigma below / above the peak (DNV-RP-C205 3.5.5.2).
const SIGMA_BELOW_PEAK: f64 = 0.07;
const SIGMA_ABOVE_PEAK: f64 = 0.09;

/// Goda's normalisation A_gamma = 1 - 0.287 ln(gamma).
pub fn normalisation(gamma: f64) -> f64 {
    1.0 - 0.287 * gamma.ln()
}

/// S_J(w) [m^2 s] for significant height Hs and peak enhancement gamma; 0 in calm water
/// or at w <= 0.
pub fn jonswap_spectrum(frequency: f64, significant_wave_height: f64, gamma: f64) -> f64 {
    let pierson_moskowitz = pierson_moskowitz_spectrum(frequency, significant_wave_height);
    if pierson_moskowitz == 0.0 {
        return 0.0;
    }
    let wp = peak_frequency(significant_wave_height);
    let sigma = if frequency <= wp {
        SIGMA_BELOW_PEAK
    } else {
        SIGMA_ABOVE_PEAK
    };
    let offset = (frequency - wp) / (sigma * wp);
    let exponent = (-0.5 * offset * offset).exp();
    normalisation(gamma) * pierson_moskowitz * gamma.powf(exponent)
}

/// `count` frequencies [rad/s], ascending, one per equal-energy band of S_J over
/// [0.5 wp, 6 wp], each drawn from S_J restricted to its band by the uniform numbers
/// `uniform()` in [0, 1) supplies (one per harmonic, in order). Empty in calm water.
pub fn harmonic_frequencies(
    significant_wave_height: f64,
    gamma: f64,
    count: usize,
    mut uniform: impl FnMut() -> f64,
) -> Vec<f64> {
    let wp = peak_frequency(significant_wave_height);
    if wp == 0.0 || count == 0 {
        return Vec::new();
    }
    // Cumulative energy on a uniform grid by the trapezoidal rule, inverted by linear
    // interpolation: inside a grid cell the sampled density is constant, a
    // 0.0013 wp fine staircase of S_J (the peak's width sigma wp is 50 cells).
    let (low, high) = (LOWEST_PEAK_MULTIPLE * wp, HIGHEST_PEAK_MULTIPLE * wp);
    let spacing = (high - low) / (CUMULATIVE_GRID_POINTS - 1) as f64;
    let grid: Vec<f64> = (0..CUMULATIVE_GRID_POINTS)
        .map(|i| low + i as f64 * spacing)
        .collect();
    let mut cumulative = vec![0.0; CUMULATIVE_GRID_POINTS];
    let mut previous = jonswap_spectrum(low, significant_wave_height, gamma);
    for i in 1..CUMULATIVE_GRID_POINTS {
        let current = jonswap_spectrum(grid[i], significant_wave_height, gamma);
        cumulative[i] = cumulative[i - 1] + 0.5 * (previous + current) * spacing;
        previous = current;
    }
    let total = cumulative[CUMULATIVE_GRID_POINTS - 1];
    let mut cell = 0;
    (0..count)
        .map(|band| {
            let target = (band as f64 + uniform()) / count as f64 * total;
            // The targets ascend, so the search walks forward only.
            while cell + 2 < CUMULATIVE_GRID_POINTS && cumulative[cell + 1] < target {
                cell += 1;
            }
            // The cumulative energy rises in every cell: S_J > 0 on [0.5 wp, 6 wp], where
            // a cell holds at least 1e-7 of the total, far above the rounding.
            let (below, above) = (cumulative[cell], cumulative[cell + 1]);
            let fraction = ((target - below) / (above - below)).clamp(0.0, 1.0);
            grid[cell] + fraction * spacing
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::waves::pierson_moskowitz_b;
    use crate::waves::PIERSON_MOSKOWITZ_A;

    #[test]
    fn nothing_in_calm_water_and_at_no_frequency() {
        for w in [0.0, -0.5] {
            assert_eq!(pierson_moskowitz_spectrum(w, 7.0), 0.0);
            assert_eq!(jonswap_spectrum(w, 7.0, 3.3), 0.0);
        }
        assert_eq!(pierson_moskowitz_spectrum(0.5, 0.0), 0.0);
        assert!(pierson_moskowitz_spectrum(0.5, 7.0) > 0.0);
    }

    #[test]
    fn the_peak_is_narrower_below_wp_than_above() {
        // S_J / S_PM = alpha gamma^exp(-(w - wp)^2 / (2 sigma^2 wp^2)), sigma 0.07 below
        // the peak and 0.09 above (DNV-RP-C205 3.5.5): at wp -+ 10 %, the exponent is
        // exp(-0.5 (0.1 / 0.07)^2) below and exp(-0.5 (0.1 / 0.09)^2) above.
        let (height, gamma) = (5.0, 3.3);
        let wp = peak_frequency(height);
        for (w, sigma) in [(0.9 * wp, 0.07), (wp, 0.07), (1.1 * wp, 0.09)] {
            let ratio = jonswap_spectrum(w, height, gamma) / pierson_moskowitz_spectrum(w, height);
            let offset: f64 = (w / wp - 1.0) / sigma;
            let expected = normalisation(gamma) * gamma.powf((-0.5 * offset * offset).exp());
            assert!((ratio - expected).abs() < 1e-12 * expected, "w/wp {}: {ratio} vs {expected}", w / wp);
        }
    }

    /// Midpoint rule of S_J over [0, upper].
    fn area(height: f64, gamma: f64, upper: f64) -> f64 {
        let steps = 400_000;
        let dw = upper / steps as f64;
        (0..steps)
            .map(|i| jonswap_spectrum((i as f64 + 0.5) * dw, height, gamma) * dw)
            .sum()
    }

    #[test]
    fn gamma_one_is_the_pierson_moskowitz_spectrum() {
        assert_eq!(normalisation(1.0), 1.0);
        for w in [0.2, 0.4, 0.475, 0.6, 1.0, 2.5] {
            assert_eq!(
                jonswap_spectrum(w, 7.0, 1.0),
                pierson_moskowitz_spectrum(w, 7.0)
            );
        }
    }

    #[test]
    fn the_spectrum_peaks_at_the_pierson_moskowitz_peak_frequency() {
        for (height, gamma) in [(3.0, 3.3), (7.0, 3.3), (7.0, 7.0), (5.0, 1.5)] {
            let wp = peak_frequency(height);
            let peak = jonswap_spectrum(wp, height, gamma);
            for factor in [0.99, 0.999, 1.001, 1.01] {
                assert!(jonswap_spectrum(wp * factor, height, gamma) < peak);
            }
            // The peak is gamma A_gamma times that of S_PM.
            let ratio = peak / pierson_moskowitz_spectrum(wp, height);
            assert!((ratio / (gamma * normalisation(gamma)) - 1.0).abs() < 1e-12);
        }
    }

    /// The area of S_PM is A / (4 B) in closed form (the integrand is the derivative
    /// of (A / 4B) exp(-B w^-4)), 0.0627 Hs^2 = Hs^2 / 15.96; A_gamma keeps the area of
    /// S_J within 1 % of it for gamma <= 5.
    #[test]
    fn the_area_is_hs_squared_over_sixteen() {
        let height = 7.0;
        let closed_form = PIERSON_MOSKOWITZ_A / (4.0 * pierson_moskowitz_b(height));
        assert!((closed_form / (height * height / 16.0) - 1.0).abs() < 0.003);
        let pierson_moskowitz = area(height, 1.0, 40.0);
        assert!((pierson_moskowitz / closed_form - 1.0).abs() < 1e-4);
        for gamma in [2.0, 3.3, 5.0] {
            let jonswap = area(height, gamma, 40.0);
            assert!(
                (jonswap / closed_form - 1.0).abs() < 0.01,
                "gamma {gamma}: area {jonswap}, S_PM {closed_form}"
            );
        }
    }

    #[test]
    fn the_harmonic_range_holds_essentially_all_the_energy() {
        for (height, gamma) in [(7.0, 1.0), (7.0, 3.3), (2.0, 3.3)] {
            let wp = peak_frequency(height);
            let total = area(height, gamma, 40.0 * wp);
            let inside = area(height, gamma, HIGHEST_PEAK_MULTIPLE * wp)
                - area(height, gamma, LOWEST_PEAK_MULTIPLE * wp);
            assert!(
                inside / total > 0.999,
                "Hs {height}, gamma {gamma}: {}",
                inside / total
            );
        }
    }

    /// Equal-energy bands: the fraction of harmonics below w is the fraction of the
    /// energy (in range) below w.
    #[test]
    fn harmonics_follow_the_cumulative_spectrum() {
        let (height, gamma, count) = (7.0, 3.3, 400);
        let mut state = 0.37_f64;
        let frequencies = harmonic_frequencies(height, gamma, count, || {
            state = (state * 997.0 + 0.123).fract();
            state
        });
        assert_eq!(frequencies.len(), count);
        assert!(frequencies.windows(2).all(|w| w[0] <= w[1]));
        let wp = peak_frequency(height);
        let low = LOWEST_PEAK_MULTIPLE * wp;
        assert!(frequencies[0] >= low && frequencies[count - 1] <= HIGHEST_PEAK_MULTIPLE * wp);
        let in_range = area(height, gamma, HIGHEST_PEAK_MULTIPLE * wp) - area(height, gamma, low);
        for factor in [0.9, 1.0, 1.1, 1.3, 2.0] {
            let w = factor * wp;
            let harmonics_below = frequencies.iter().filter(|&&f| f < w).count() as f64;
            let energy_below = (area(height, gamma, w) - area(height, gamma, low)) / in_range;
            assert!(
                (harmonics_below / count as f64 - energy_below).abs() <= 1.0 / count as f64,
                "w {w}: {harmonics_below} of {count} harmonics, energy fraction {energy_below}"
            );
        }
        assert!(harmonic_frequencies(0.0, gamma, count, || 0.5).is_empty());
    }

    /// Each harmonic where its uniform number puts it in its band: the energy in range
    /// below harmonic i is (i + u_i) / N of the energy in range, against a fine
    /// Simpson quadrature of S_J (independent of the 4096-point grid it is drawn on).
    #[test]
    fn each_harmonic_sits_at_its_share_of_the_energy() {
        for (height, gamma) in [(7.0, 3.3), (2.0, 1.0), (4.0, 7.0)] {
            let wp = peak_frequency(height);
            let (low, high) = (LOWEST_PEAK_MULTIPLE * wp, HIGHEST_PEAK_MULTIPLE * wp);
            let intervals = 200_000;
            let dw = (high - low) / intervals as f64;
            let s = |w: f64| jonswap_spectrum(w, height, gamma);
            let mut below = vec![0.0; intervals + 1];
            for i in 0..intervals {
                let w = low + i as f64 * dw;
                below[i + 1] = below[i] + dw / 6.0 * (s(w) + 4.0 * s(w + dw / 2.0) + s(w + dw));
            }
            let fraction_below = |w: f64| {
                let x = (w - low) / dw;
                let i = (x.floor() as usize).min(intervals - 1);
                (below[i] + (x - i as f64) * (below[i + 1] - below[i])) / below[intervals]
            };
            let count = 300;
            let mut state = 0.61_f64;
            let mut drawn = Vec::new();
            let frequencies = harmonic_frequencies(height, gamma, count, || {
                state = (state * 997.0 + 0.123).fract();
                drawn.push(state);
                state
            });
            let worst = frequencies
                .iter()
                .zip(&drawn)
                .enumerate()
                .map(|(i, (&w, u))| (fraction_below(w) - (i as f64 + u) / count as f64).abs())
                .fold(0.0, f64::max);
            assert!(worst < 3e-5, "Hs {height}, gamma {gamma}: {worst:e}");
            // The ends of the range: the first band's lowest draw at 0.5 wp, the last
            // band's highest at 6 wp.
            let mut ends = [0.0, 0.0, 1.0 - 1e-15].into_iter();
            let edge = harmonic_frequencies(height, gamma, 3, || ends.next().unwrap());
            assert!((edge[0] / low - 1.0).abs() < 1e-12, "{} wp", edge[0] / wp);
            assert!((edge[2] / high - 1.0).abs() < 1e-9, "{} wp", edge[2] / wp);
        }
    }
}
