//! What a hull in this sea needs besides its own equations, written once for NomotoShip
//! and Kvlcc2Ship: the sea it is in ([`Seaway`]: the white noise of the linear model or
//! the JONSWAP harmonics), its clock in whole cells of `internalStepSize`, the stepping
//! of its state through those cells, classic RK4, and the checks of a restored state.
//!
//! # Time, integration and noise
//!
//! The hull integrates with classic RK4 on a fixed internal grid of cells
//! [k dt, (k+1) dt), dt = `internalStepSize`. The white noise n is unit-intensity and
//! piecewise constant on that grid: cell k holds one sample N(0, 1/dt), so the wave
//! strength does not depend on dt. [`Seaway::step`] accepts any step: it integrates
//! segment by segment, never across a cell boundary, and draws a new sample only when
//! it enters a new cell. The same seed therefore gives the bit-identical trajectory for
//! every communication step that is a multiple of dt, and a consistent one otherwise.
//! The hull counts cells (an integer) and the time spent in the current cell; it never
//! accumulates floating-point time, and a long step is split into a count of whole
//! cells ([`split_into_cells`]), so that 100, 1000 or 10000 s steps equal 0.01 s steps
//! bit for bit. The JONSWAP sea has no white noise: its phases turn cell by cell
//! (harmonics.rs).

use crate::cells::split_into_cells;
use crate::harmonics::{encounter_frequency, HarmonicSea, WaveSamples, RESYNC_CELLS};
use crate::jonswap::harmonic_frequencies;
use crate::noise::{seed_from_integer, NormalGenerator, Xoshiro256StarStar, LARGEST_STANDARD_NORMAL};
use crate::waves::LinearWaveModel;
use serde::{Deserialize, Serialize};

/// `waveSpectrum` = linearModel: the paper's second-order linear wave model driven by
/// white noise (eqs. 8, 10), fitted to the Pierson-Moskowitz spectrum.
pub const LINEAR_MODEL: i32 = 1;
/// `waveSpectrum` = jonswap: a JONSWAP spectrum (jonswap.rs) as a sum of harmonics seen
/// at their encounter frequencies (harmonics.rs).
pub const JONSWAP: i32 = 2;

/// The most internal steps one call of [`Seaway::step`] takes: 1e8 is 11.6 days at
/// 0.01 s, about ten seconds of work. A longer step is refused (see [`check_step`]).
pub const MAX_INTERNAL_STEPS_PER_CALL: f64 = 1e8;

/// Mixed into the seed for the JONSWAP sea's frequencies and phases, so they are a
/// stream of their own ("JONSWAP!" in ASCII); the same for every hull, so the same
/// seed gives the same sea.
const JONSWAP_STREAM: u64 = 0x4A4F_4E53_5741_5021;

/// The parameters of the sea a hull is in (its `waveSpectrum`, `significantWaveHeight`,
/// `jonswapGamma`, `waveComponents`, `waveSeed` and `internalStepSize`) and the linear
/// wave model they give.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SeaParameters {
    pub wave_spectrum: i32,
    pub significant_wave_height: f64,
    pub jonswap_gamma: f64,
    pub wave_components: i32,
    pub wave_seed: i32,
    pub internal_step_size: f64,
    pub waves: LinearWaveModel,
}

/// The [`SeaParameters`] of a hull's parameters struct `$parameters` (generated from
/// its model description, with the fields of the same names) and its linear wave
/// model `$waves`.
#[macro_export]
macro_rules! sea_parameters {
    ($parameters:expr, $waves:expr) => {
        $crate::hull::SeaParameters {
            wave_spectrum: $parameters.wave_spectrum,
            significant_wave_height: $parameters.significant_wave_height,
            jonswap_gamma: $parameters.jonswap_gamma,
            wave_components: $parameters.wave_components,
            wave_seed: $parameters.wave_seed,
            internal_step_size: $parameters.internal_step_size,
            waves: $waves,
        }
    };
}

impl SeaParameters {
    /// The JONSWAP sea: `waveComponents` harmonics in equal-energy bands, frequencies
    /// and phases from `waveSeed`, each of amplitude sqrt(2 var / N) with var = Kw^2 /
    /// (4 lambda wp), the variance of the linear model's y_w: y_w has the same variance
    /// with either spectrum at zero speed (a yaw response normalised to the linear
    /// model, so waveHeadingGain and waveYawGain mean the same). None for the linear
    /// model and in calm water.
    pub fn harmonic_sea(&self) -> Option<HarmonicSea> {
        if self.wave_spectrum != JONSWAP || self.waves.peak_frequency == 0.0 {
            return None;
        }
        let mut uniform =
            Xoshiro256StarStar::from_seed(seed_from_integer(self.wave_seed) ^ JONSWAP_STREAM);
        let count = self.wave_components as usize;
        let frequencies = harmonic_frequencies(
            self.significant_wave_height,
            self.jonswap_gamma,
            count,
            || uniform.next_unit_interval(),
        );
        let amplitude = (2.0 * self.waves.output_variance() / count as f64).sqrt();
        Some(HarmonicSea::new(frequencies, amplitude, self.internal_step_size, || {
            uniform.next_unit_interval()
        }))
    }
}

/// The equations of a hull, as [`Seaway::step`] integrates them: one RK4 step in each
/// kind of sea with the rudder command held, implemented by the hull's right-hand side.
pub trait Hull {
    type State: Copy;
    /// One RK4 step of `step` in the linear model's sea (or calm water), the
    /// white-noise sample `noise` held.
    fn runge_kutta_step(&self, state: &Self::State, rudder_command: f64, noise: f64, step: f64) -> Self::State;
    /// One RK4 step of `step` in a sea given as y_w at the start, middle and end of it;
    /// the wave states are left as they are ([`Seaway::step`] sets y_w to `wave.end`).
    fn runge_kutta_step_in_sea(
        &self,
        state: &Self::State,
        rudder_command: f64,
        wave: WaveSamples,
        step: f64,
    ) -> Self::State;
    /// The hull's speed along the waves' direction of travel [m/s] at the heading
    /// predicted for the middle of a step of `step`.
    fn along_wave_speed(&self, state: &Self::State, step: f64) -> f64;
    /// y_w, the wave output the state holds, and the state with y_w set.
    fn wave_elevation_response(state: &Self::State) -> f64;
    fn with_wave_elevation_response(state: Self::State, y_w: f64) -> Self::State;
    fn is_finite(state: &Self::State) -> bool;
}

/// The sea around a hull and the hull's clock: the noise generator and the sample of
/// the current cell (linear model), or the harmonic sea (JONSWAP), the cell count, the
/// time spent in the current cell, the start time and whether it is initialized.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Seaway {
    pub noise: NormalGenerator,
    /// n for the current cell, N(0, 1/dt).
    pub noise_sample: f64,
    /// Index k of the current noise cell [k dt, (k+1) dt).
    pub cell_index: u64,
    /// Time already integrated inside the current cell, in [0, dt).
    pub cell_elapsed: f64,
    /// The JONSWAP sea (waveSpectrum = jonswap and Hs > 0), else None.
    pub sea: Option<HarmonicSea>,
    pub start_time: f64,
    pub initialized: bool,
}

impl Seaway {
    /// The sea of these parameters at its start, not initialized, at time 0; with the
    /// y_w the hull starts with (0, or the harmonic sea's elevation).
    pub fn new(parameters: &SeaParameters) -> (Self, f64) {
        let mut seaway = Self {
            noise: NormalGenerator::new(0),
            noise_sample: 0.0,
            cell_index: 0,
            cell_elapsed: 0.0,
            sea: None,
            start_time: 0.0,
            initialized: false,
        };
        let y_w = seaway.restart(parameters);
        (seaway, y_w)
    }

    /// Back to cell 0: the noise seeded from waveSeed, the harmonic sea made anew; the
    /// y_w the hull restarts with. The start time and `initialized` stay.
    pub fn restart(&mut self, parameters: &SeaParameters) -> f64 {
        self.noise = NormalGenerator::new(seed_from_integer(parameters.wave_seed));
        self.cell_index = 0;
        self.cell_elapsed = 0.0;
        self.sea = parameters.harmonic_sea();
        match &self.sea {
            None => {
                self.noise_sample = self.draw_noise_sample(parameters.internal_step_size);
                0.0
            }
            Some(sea) => {
                self.noise_sample = 0.0; // not used: no white noise in the harmonic sea
                sea.elevation()
            }
        }
    }

    fn draw_noise_sample(&mut self, dt: f64) -> f64 {
        self.noise.next_standard_normal() / dt.sqrt()
    }

    /// The simulated time, start time + cells * dt + time in the current cell.
    pub fn time(&self, dt: f64) -> f64 {
        self.start_time + self.cell_index as f64 * dt + self.cell_elapsed
    }

    /// Advances `state` by `step_size` > 0 (any value) through the cells of `dt`, with
    /// the rudder command held: to the end of the current cell (a whole cell if at its
    /// start), then whole cells, each into the next one with a new sample, then the
    /// rest.
    pub fn step<H: Hull>(
        &mut self,
        hull: &H,
        state: &mut H::State,
        rudder_command: f64,
        step_size: f64,
        dt: f64,
    ) -> Result<(), String> {
        if !self.initialized {
            return Err("the ship must be initialized before it is stepped".into());
        }
        if !(step_size > 0.0 && step_size.is_finite()) {
            return Err(format!("step size must be finite and > 0, not {step_size}"));
        }
        check_step(step_size, dt)?;
        let (boundaries, remainder) = split_into_cells(self.cell_elapsed, step_size, dt);
        if boundaries == 0 {
            self.integrate(hull, state, rudder_command, step_size, false);
            self.cell_elapsed += step_size;
        } else {
            for _ in 0..boundaries {
                // To the end of the cell: a whole one when at its start (every cell
                // after the first is).
                let whole = self.cell_elapsed == 0.0;
                self.integrate(hull, state, rudder_command, dt - self.cell_elapsed, whole);
                self.cell_index += 1;
                self.cell_elapsed = 0.0;
                if self.sea.is_none() {
                    self.noise_sample = self.draw_noise_sample(dt);
                }
            }
            if remainder > 0.0 {
                self.integrate(hull, state, rudder_command, remainder, false);
                self.cell_elapsed = remainder;
            }
        }
        if H::is_finite(state) && self.sea.as_ref().is_none_or(HarmonicSea::is_finite) {
            Ok(())
        } else {
            Err(format!("the state is no longer finite at t = {} s", self.time(dt)))
        }
    }

    /// One RK4 step of `step` inside the current cell (`whole`: the whole cell), in the
    /// linear model's sea (eq. 10 integrated with the hull) or in the harmonic sea (its
    /// phases turned at the encounter frequencies of the heading predicted for the
    /// middle of the step).
    fn integrate<H: Hull>(&mut self, hull: &H, state: &mut H::State, rudder_command: f64, step: f64, whole: bool) {
        let Some(sea) = self.sea.as_mut() else {
            *state = hull.runge_kutta_step(state, rudder_command, self.noise_sample, step);
            return;
        };
        let speed = hull.along_wave_speed(state, step);
        let (middle, end) = if whole {
            sea.advance_full_cell(speed, self.cell_index % RESYNC_CELLS == 0)
        } else {
            sea.advance_part_of_cell(speed, step)
        };
        let wave = WaveSamples { start: H::wave_elevation_response(state), middle, end };
        let next = hull.runge_kutta_step_in_sea(state, rudder_command, wave, step);
        *state = H::with_wave_elevation_response(next, end);
    }

    /// d y_w / dt without the white-noise feedthrough: the drift of eq. 10 for the
    /// linear model (x_w1, x_w2 the wave states), the exact rate of the harmonic sum at
    /// the along-wave speed `speed` for jonswap.
    pub fn wave_elevation_rate(&self, waves: &LinearWaveModel, x_w1: f64, x_w2: f64, speed: impl FnOnce() -> f64) -> f64 {
        match &self.sea {
            Some(sea) => sea.elevation_rate(speed()),
            None => waves.drift(x_w1, x_w2).1,
        }
    }

    /// `peakEncounterFrequency` [rad/s]: for jonswap |w_e(wp)| = |wp - wp^2 v / g|, the
    /// frequency at which the hull meets the spectrum's peak at the along-wave speed v;
    /// for the linear model wp itself (the paper's model has no encounter shift: its wp
    /// is already the frequency the ship sees); 0 in calm water.
    pub fn peak_encounter_frequency(&self, waves: &LinearWaveModel, speed: impl FnOnce() -> f64) -> f64 {
        match self.sea {
            None => waves.peak_frequency,
            Some(_) => encounter_frequency(waves.peak_frequency, speed()).abs(),
        }
    }

    /// Whether the harmonic sea is the one the parameters make, run on (see
    /// [`HarmonicSea::check_against`], with the largest along-wave speed the hull may
    /// have and that bound's name), or absent where they make none: the check of the
    /// harmonics for a state read back from outside.
    pub fn check_sea(&self, parameters: &SeaParameters, largest_speed: f64, bound: &str) -> Result<(), String> {
        match (&self.sea, parameters.harmonic_sea()) {
            (None, None) => Ok(()),
            (Some(sea), Some(design)) => sea.check_against(&design, largest_speed, bound),
            (Some(_), None) => Err("the state holds harmonics the parameters do not make".into()),
            (None, Some(_)) => Err("the state lacks the harmonics of the JONSWAP sea".into()),
        }
    }

    /// The rules of the clock and the noise that a state read back from outside must
    /// keep (those that [`Seaway::step`] keeps): the time in the cell in [0, dt), the
    /// generator's state, a noise sample the generator can draw.
    pub fn check_restored(&self, dt: f64) -> Result<(), String> {
        if !(0.0..dt).contains(&self.cell_elapsed) {
            return Err(format!(
                "the time spent in the current noise cell, {} s, must be in [0, internalStepSize = {dt} s)",
                self.cell_elapsed
            ));
        }
        self.noise.check_state()?;
        if !(self.noise_sample.abs() * dt.sqrt() <= LARGEST_STANDARD_NORMAL) {
            return Err(format!(
                "the noise sample {} is not a sample N(0, 1/internalStepSize) of the generator",
                self.noise_sample
            ));
        }
        Ok(())
    }

    /// The rules of a restored state that the FMI state says is initialized, started at
    /// `start_time` and at the communication point `time`, `drift` off the start time
    /// plus the sum of the step sizes the hull was given (the rounding of the master's
    /// points, which `Restored::Initialized` carries: a master that adds up its time at
    /// 1e9 s and more is an internal step off after 1e5 steps), the point itself known
    /// to `rounding` (the export layer's `time_tolerance`).
    pub fn check_restored_clock(&self, dt: f64, start_time: f64, time: f64, drift: f64, rounding: f64) -> Result<(), String> {
        if !self.initialized {
            return Err("the ship is not initialized, but its FMI state says it is".into());
        }
        if self.start_time != start_time {
            return Err(format!(
                "the ship started at {} s, the experiment at {start_time} s",
                self.start_time
            ));
        }
        // The hull counts whole cells, the sum of the step sizes adds them: they agree
        // to far better than one internal step (a cell boundary snaps by 1e-9 cell).
        // Compared as times since the start, so that only the communication point's
        // own rounding (a few ulp of it, 5e-4 s at 1e12 s) is added to the cell.
        let stepped = (time - start_time) - drift;
        let counted = self.cell_index as f64 * dt + self.cell_elapsed;
        if !((counted - stepped).abs() <= dt + rounding) {
            return Err(format!(
                "the ship's clock, {counted} s after its start, is not at {stepped} s, the communication point {time} s less the start and the rounding of the master's points",
            ));
        }
        Ok(())
    }
}

/// Whether a step of `step_size` is one a hull takes with internal steps of `dt`:
/// bounded work per call (and past 2^53 internal steps the loop of [`Seaway::step`]
/// would never end).
pub fn check_step(step_size: f64, dt: f64) -> Result<(), String> {
    if step_size / dt > MAX_INTERNAL_STEPS_PER_CALL {
        return Err(format!(
            "more than {MAX_INTERNAL_STEPS_PER_CALL:e} internal steps of {dt} s in one call: use shorter communication steps"
        ));
    }
    Ok(())
}

/// Where an RK4 stage evaluates the derivative: at the start, the middle (twice) or
/// the end of the step (where a sea given in time is sampled).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stage {
    Start,
    Middle,
    End,
}

impl WaveSamples {
    /// y_w where `stage` evaluates the derivative.
    pub fn at(&self, stage: Stage) -> f64 {
        match stage {
            Stage::Start => self.start,
            Stage::Middle => self.middle,
            Stage::End => self.end,
        }
    }
}

/// One classic fourth-order Runge-Kutta step of `step` from `x` with the derivative
/// `f`: x + step/6 (k1 + 2 k2 + 2 k3 + k4).
#[inline(always)]
pub fn runge_kutta<const N: usize>(
    x: &[f64; N],
    step: f64,
    f: impl Fn(&[f64; N], Stage) -> [f64; N],
) -> [f64; N] {
    let along = |k: &[f64; N], h: f64| -> [f64; N] { std::array::from_fn(|i| x[i] + h * k[i]) };
    let k1 = f(x, Stage::Start);
    let k2 = f(&along(&k1, step / 2.0), Stage::Middle);
    let k3 = f(&along(&k2, step / 2.0), Stage::Middle);
    let k4 = f(&along(&k3, step), Stage::End);
    std::array::from_fn(|i| x[i] + step / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
}

#[cfg(test)]
mod tests;
