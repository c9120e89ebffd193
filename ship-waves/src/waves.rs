//! Waves, section 2.2 of the paper: the Pierson-Moskowitz spectrum (eq. 6), its peak
//! frequency (eq. 9) and the second-order linear wave model fitted to it (eqs. 8, 10).

use serde::{Deserialize, Serialize};

/// Acceleration of gravity used by the paper [m/s^2].
pub const GRAVITY: f64 = 9.81;

/// Pierson-Moskowitz constant A = 8.1e-3 g^2 (eq. 6).
pub const PIERSON_MOSKOWITZ_A: f64 = 8.1e-3 * GRAVITY * GRAVITY;

/// Pierson-Moskowitz constant B = 3.11 / Hs^2 (eq. 6) [rad^4/s^4].
pub fn pierson_moskowitz_b(significant_wave_height: f64) -> f64 {
    3.11 / (significant_wave_height * significant_wave_height)
}

/// Wave spectrum S(w) = A w^-5 exp(-B w^-4) (eq. 6) [m^2 s]; 0 in calm water or at w <= 0.
pub fn pierson_moskowitz_spectrum(frequency: f64, significant_wave_height: f64) -> f64 {
    if significant_wave_height <= 0.0 || frequency <= 0.0 {
        return 0.0;
    }
    let b = pierson_moskowitz_b(significant_wave_height);
    PIERSON_MOSKOWITZ_A * frequency.powi(-5) * (-b * frequency.powi(-4)).exp()
}

/// Peak frequency wp = (4B/5)^(1/4) of the spectrum (eq. 9) [rad/s]; 0 in calm water.
pub fn peak_frequency(significant_wave_height: f64) -> f64 {
    if significant_wave_height <= 0.0 {
        return 0.0;
    }
    (0.8 * pierson_moskowitz_b(significant_wave_height)).powf(0.25)
}

/// Gain Kw = 2 lambda wp sqrt(S(wp)) of the linear wave model (Fossen's choice: it
/// makes |h(j wp)|^2 = S(wp), the transfer function touches the spectrum at its peak).
pub fn wave_gain(significant_wave_height: f64, damping: f64) -> f64 {
    let wp = peak_frequency(significant_wave_height);
    2.0 * damping * wp * pierson_moskowitz_spectrum(wp, significant_wave_height).sqrt()
}

/// The linear wave model h(s) = Kw s / (s^2 + 2 lambda wp s + wp^2) (eq. 8) in state
/// form (eq. 10): x_w1' = x_w2, x_w2' = -wp^2 x_w1 - 2 lambda wp x_w2 + Kw n, y_w = x_w2.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct LinearWaveModel {
    /// wp [rad/s]; 0 in calm water.
    pub peak_frequency: f64,
    /// lambda, relative damping.
    pub damping: f64,
    /// Kw; 0 in calm water, so the wave states stay exactly 0.
    pub gain: f64,
}

impl LinearWaveModel {
    /// `Err` when a sea too small for f64 (0 < Hs < ~1e-154 m) made the peak frequency
    /// infinite and the gain NaN: the rule every hull keeps on its calculated parameters.
    pub fn check_finite(&self, significant_wave_height: f64) -> Result<(), String> {
        if self.peak_frequency.is_finite() && self.gain.is_finite() {
            Ok(())
        } else {
            Err(format!(
                "significantWaveHeight {significant_wave_height} m gives no finite wave model (wavePeakFrequency {}, waveGain {}): use 0 for calm water",
                self.peak_frequency, self.gain
            ))
        }
    }

    /// The model fitted to a Pierson-Moskowitz sea of significant height Hs (0 = calm).
    pub fn for_sea(significant_wave_height: f64, damping: f64) -> Self {
        Self {
            peak_frequency: peak_frequency(significant_wave_height),
            damping,
            gain: wave_gain(significant_wave_height, damping),
        }
    }

    /// d/dt (x_w1, x_w2) without the white-noise term Kw n (eq. 10).
    #[inline]
    pub fn drift(&self, x_w1: f64, x_w2: f64) -> (f64, f64) {
        let wp = self.peak_frequency;
        (x_w2, -wp * wp * x_w1 - 2.0 * self.damping * wp * x_w2)
    }

    /// d/dt (x_w1, x_w2) with the white-noise sample n (eq. 10).
    #[inline]
    pub fn derivative(&self, x_w1: f64, x_w2: f64, noise: f64) -> (f64, f64) {
        let (d1, d2) = self.drift(x_w1, x_w2);
        (d1, d2 + self.gain * noise)
    }

    /// Stationary variance of y_w for unit-intensity white noise:
    /// (1/2pi) integral |h(jw)|^2 dw = Kw^2 / (4 lambda wp); 0 in calm water.
    pub fn output_variance(&self) -> f64 {
        if self.peak_frequency == 0.0 {
            return 0.0;
        }
        self.gain * self.gain / (4.0 * self.damping * self.peak_frequency)
    }

    /// |h(jw)|^2 of eq. 8.
    pub fn squared_magnitude(&self, frequency: f64) -> f64 {
        let wp = self.peak_frequency;
        let real = wp * wp - frequency * frequency;
        let imaginary = 2.0 * self.damping * wp * frequency;
        (self.gain * frequency).powi(2) / (real * real + imaginary * imaginary)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const PAPER_DAMPING: f64 = 0.2567;

    #[test]
    fn peak_frequency_matches_table_1() {
        let table_1 = [
            (3.0, 0.725),
            (4.0, 0.628),
            (5.0, 0.562),
            (6.0, 0.513),
            (7.0, 0.475),
        ];
        for (height, printed) in table_1 {
            let wp = peak_frequency(height);
            assert!(
                (wp - printed).abs() < 0.0005,
                "Hs {height}: wp {wp}, Table 1 {printed}"
            );
        }
    }

    #[test]
    fn peak_frequency_is_the_maximum_of_the_spectrum() {
        for height in [0.5, 3.0, 7.0, 15.0] {
            let wp = peak_frequency(height);
            let peak = pierson_moskowitz_spectrum(wp, height);
            for factor in [0.99, 0.999, 1.001, 1.01] {
                assert!(pierson_moskowitz_spectrum(wp * factor, height) < peak);
            }
        }
    }

    #[test]
    fn wave_gain_matches_paper_notes() {
        // PAPER-NOTES.md section 2 (the paper prints 0.743 for 7 m).
        let expected = [
            (3.0, 0.393),
            (4.0, 0.488),
            (5.0, 0.576),
            (6.0, 0.661),
            (7.0, 0.742),
        ];
        for (height, value) in expected {
            let kw = wave_gain(height, PAPER_DAMPING);
            assert!(
                (kw - value).abs() < 0.0005,
                "Hs {height}: Kw {kw}, expected {value}"
            );
        }
    }

    #[test]
    fn transfer_function_touches_the_spectrum_at_the_peak() {
        for height in [1.0, 3.0, 7.0] {
            let model = LinearWaveModel::for_sea(height, PAPER_DAMPING);
            let wp = model.peak_frequency;
            let spectrum = pierson_moskowitz_spectrum(wp, height);
            assert!((model.squared_magnitude(wp) / spectrum - 1.0).abs() < 1e-12);
        }
    }

    /// Closed-form variance against a numerical integral of |h(jw)|^2 / (2 pi).
    #[test]
    fn output_variance_matches_the_integral_of_the_transfer_function() {
        let model = LinearWaveModel::for_sea(7.0, PAPER_DAMPING);
        let (upper, steps) = (200.0, 2_000_000);
        let dw = upper / steps as f64;
        // Midpoint rule on [0, upper], doubled for the negative frequencies; the tail
        // beyond `upper` is ~ Kw^2 / (pi upper).
        let integral: f64 = (0..steps)
            .map(|i| model.squared_magnitude((i as f64 + 0.5) * dw) * dw)
            .sum::<f64>()
            / std::f64::consts::PI
            + model.gain.powi(2) / (std::f64::consts::PI * upper);
        let closed_form = model.output_variance();
        assert!(
            (integral / closed_form - 1.0).abs() < 1e-4,
            "{integral} vs {closed_form}"
        );
        assert!(
            (closed_form - 1.129).abs() < 0.001,
            "PAPER-NOTES: 1.13 at 7 m"
        );
    }

    #[test]
    fn calm_water_has_no_waves() {
        let model = LinearWaveModel::for_sea(0.0, PAPER_DAMPING);
        assert_eq!(model.peak_frequency, 0.0);
        assert_eq!(model.gain, 0.0);
        assert_eq!(model.derivative(0.0, 0.0, 123.0), (0.0, 0.0));
        assert_eq!(model.output_variance(), 0.0);
        assert_eq!(pierson_moskowitz_spectrum(0.5, 0.0), 0.0);
    }

    #[test]
    fn a_sea_too_small_for_f64_has_no_finite_model() {
        LinearWaveModel::for_sea(0.0, 0.2567).check_finite(0.0).unwrap();
        LinearWaveModel::for_sea(7.0, 0.2567).check_finite(7.0).unwrap();
        let error = LinearWaveModel::for_sea(1e-200, 0.2567).check_finite(1e-200).unwrap_err();
        assert!(error.starts_with("significantWaveHeight 0.0") && error.contains(" m gives no finite wave model"), "{error}");
        // Either one not finite is enough.
        let model = LinearWaveModel::for_sea(7.0, 0.2567);
        assert!(LinearWaveModel { gain: f64::NAN, ..model }.check_finite(7.0).is_err());
        assert!(LinearWaveModel { peak_frequency: f64::INFINITY, ..model }.check_finite(7.0).is_err());
    }

    /// Without noise eq. 10 is x'' + 2 lambda wp x' + wp^2 x = 0: from x = 1 at rest,
    /// x = e^{-lambda wp t} (cos wd t + lambda wp / wd sin wd t), wd = wp sqrt(1 - lambda^2);
    /// integrated here with RK4 on the drift, against that closed form.
    #[test]
    fn the_drift_is_a_damped_oscillator_at_wp_and_the_noise_enters_through_kw() {
        let model = LinearWaveModel::for_sea(5.0, 0.3);
        let (wp, lambda) = (model.peak_frequency, model.damping);
        let wd = wp * (1.0 - lambda * lambda).sqrt();
        let h = 0.01;
        let mut x = [1.0, 0.0];
        for _ in 0..2000 {
            x = crate::hull::runge_kutta(&x, h, |x, _| {
                let (a, b) = model.drift(x[0], x[1]);
                [a, b]
            });
        }
        let t = 20.0;
        let decay = (-lambda * wp * t).exp();
        let expected = decay * ((wd * t).cos() + lambda * wp / wd * (wd * t).sin());
        let expected_rate = -decay * wp * wp / wd * (wd * t).sin();
        assert!((x[0] - expected).abs() < 1e-9 && (x[1] - expected_rate).abs() < 1e-9, "{x:?} vs {expected}, {expected_rate}");
        let (d1, d2) = model.drift(0.2, -0.1);
        assert_eq!(model.derivative(0.2, -0.1, 3.0), (d1, d2 + model.gain * 3.0));
    }
}
