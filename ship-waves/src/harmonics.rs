//! The JONSWAP sea realised as a sum of harmonics, seen from the moving ship.
//!
//! y_w(t) = a sum_i cos(phi_i(t)), one harmonic per equal-energy band (jonswap.rs), with
//! random initial phases. A long-crested deep-water sea travelling towards the
//! direction chi is eta(x, t) = sum a_i cos(w_i t - k_i x_chi + phi_i0), k_i = w_i^2 / g,
//! x_chi the position along chi. The ship at speed U and heading psi moves along chi at
//! v = U cos(psi - chi), so each phase advances at the encounter frequency
//!
//! ```text
//! d phi_i / dt = w_e,i = w_i - k_i v = w_i - w_i^2 U cos(beta) / g,   beta = psi - chi
//! ```
//!
//! (the frequency of encounter, Fossen 2011, Handbook of Marine Craft Hydrodynamics and
//! Motion Control, ch. 8):
//! beta = pi (head seas) raises the frequency, beta = 0 (following seas) lowers it and,
//! for w_i > g / (U cos beta), makes it negative: the phase then runs backwards, the
//! harmonic is seen at |w_e,i| and overtaken by the ship, which the phase integration
//! handles without a special case.
//!
//! # Integration, exactly and cheaply
//!
//! Inside one cell of the ship's grid the ship's speed along chi is held at v of the
//! heading predicted for the middle of the cell (the midpoint rule for the phase
//! integral, second order; a turn changes the frequencies cell by cell, smoothly).
//! Then each harmonic turns at a constant rate over the cell, and the ship's RK4 needs
//! y_w at the start, middle and end of the cell. Each phase is kept as its unit phasor
//! (cos phi, sin phi) and turned twice by the half-cell rotation (cos, sin)(w_e dt/2):
//! two complex products and no sine per harmonic. The rotation itself only changes
//! with v, by (cos, sin)(-k_i dv dt/2) of a tiny angle, taken from its Taylor series
//! to 5th order (error < 1e-20 below [`TAYLOR_LIMIT`]); larger changes, and every
//! [`RESYNC_CELLS`] cells, recompute the rotations from sin/cos and renormalise the
//! phasors, so rounding cannot accumulate. Cells cut short by a communication step
//! turn by (cos, sin)(w_e h/2) computed directly and renormalise their phasors, so a
//! master whose every step is shorter than a cell drifts no more. Everything depends
//! only on the state and the cell index: bit-identical for any communication step
//! that is a multiple of dt.

use crate::waves::GRAVITY;
use serde::{Deserialize, Serialize};

/// The largest rotation change (rad) taken from the Taylor series.
pub const TAYLOR_LIMIT: f64 = 1e-3;

/// Every this many cells the rotations are recomputed exactly and the phasors
/// renormalised.
pub const RESYNC_CELLS: u64 = 256;

/// The values of y_w the ship's RK4 step needs: at the start, middle and end of it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WaveSamples {
    pub start: f64,
    pub middle: f64,
    pub end: f64,
}

/// w - w^2 v / g, the encounter frequency of a harmonic of frequency w for a ship
/// moving at v along the wave direction [rad/s].
pub fn encounter_frequency(frequency: f64, along_wave_speed: f64) -> f64 {
    frequency - frequency * frequency / GRAVITY * along_wave_speed
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct HarmonicSea {
    /// w_i [rad/s], ascending.
    frequency: Vec<f64>,
    /// k_i = w_i^2 / g [rad/m] (deep water).
    wavenumber: Vec<f64>,
    /// a, the same for every harmonic (each carries the same energy) [m].
    amplitude: f64,
    /// cos phi_i, sin phi_i now.
    cos_phase: Vec<f64>,
    sin_phase: Vec<f64>,
    /// cos, sin of w_e,i dt / 2 at the along-wave speed `rotation_speed`.
    half_cell_cos: Vec<f64>,
    half_cell_sin: Vec<f64>,
    /// v [m/s] the half-cell rotations belong to.
    rotation_speed: f64,
    /// dt [s], the full cell.
    cell: f64,
}

impl HarmonicSea {
    /// Harmonics at `frequencies` (ascending: the Taylor guard takes the last as the
    /// largest) of amplitude `amplitude` each, initial phases 2 pi `uniform()`, on
    /// cells of `cell` seconds, the ship at rest (v = 0).
    pub fn new(
        frequencies: Vec<f64>,
        amplitude: f64,
        cell: f64,
        mut uniform: impl FnMut() -> f64,
    ) -> Self {
        let (cos_phase, sin_phase) = frequencies
            .iter()
            .map(|_| {
                let (sin, cos) = (std::f64::consts::TAU * uniform()).sin_cos();
                (cos, sin)
            })
            .unzip();
        let count = frequencies.len();
        let mut sea = Self {
            wavenumber: frequencies.iter().map(|w| w * w / GRAVITY).collect(),
            frequency: frequencies,
            amplitude,
            cos_phase,
            sin_phase,
            half_cell_cos: vec![1.0; count],
            half_cell_sin: vec![0.0; count],
            rotation_speed: 0.0,
            cell,
        };
        sea.recompute_rotations(0.0);
        sea
    }

    pub fn frequencies(&self) -> &[f64] {
        &self.frequency
    }

    pub fn amplitude(&self) -> f64 {
        self.amplitude
    }

    /// The phases phi_i now, in (-pi, pi].
    pub fn phases(&self) -> Vec<f64> {
        self.sin_phase
            .iter()
            .zip(&self.cos_phase)
            .map(|(s, c)| s.atan2(*c))
            .collect()
    }

    /// y_w = a sum cos phi_i [m].
    pub fn elevation(&self) -> f64 {
        self.amplitude * self.cos_phase.iter().sum::<f64>()
    }

    /// d y_w / dt = -a sum w_e,i sin phi_i at the along-wave speed v [m/s].
    pub fn elevation_rate(&self, along_wave_speed: f64) -> f64 {
        let sum: f64 = self
            .sin_phase
            .iter()
            .zip(&self.frequency)
            .map(|(s, &w)| encounter_frequency(w, along_wave_speed) * s)
            .sum();
        -self.amplitude * sum
    }

    fn recompute_rotations(&mut self, along_wave_speed: f64) {
        let half = 0.5 * self.cell;
        for i in 0..self.frequency.len() {
            let angle = encounter_frequency(self.frequency[i], along_wave_speed) * half;
            (self.half_cell_sin[i], self.half_cell_cos[i]) = angle.sin_cos();
            let norm = self.cos_phase[i].hypot(self.sin_phase[i]);
            self.cos_phase[i] /= norm;
            self.sin_phase[i] /= norm;
        }
        self.rotation_speed = along_wave_speed;
    }

    /// Advances the phases over one full cell at along-wave speed v; `resync` asks for
    /// the exact recomputation of the rotations (the ship passes cell index %
    /// RESYNC_CELLS == 0). Returns y_w at the middle and the end of the cell.
    pub fn advance_full_cell(&mut self, along_wave_speed: f64, resync: bool) -> (f64, f64) {
        let change = along_wave_speed - self.rotation_speed;
        let largest_wavenumber = self.wavenumber.last().copied().unwrap_or(0.0);
        let largest_angle = (change * largest_wavenumber * 0.5 * self.cell).abs();
        if resync || largest_angle > TAYLOR_LIMIT {
            self.recompute_rotations(along_wave_speed);
        }
        // The rotation change of each harmonic: -k_i dv dt / 2 (0 after a recompute).
        let scale = -(along_wave_speed - self.rotation_speed) * 0.5 * self.cell;
        self.rotation_speed = along_wave_speed;
        // First the rotations (a plain loop over three arrays, which vectorises),
        // skipped when v has not changed.
        if scale != 0.0 {
            for ((k, rc), rs) in self
                .wavenumber
                .iter()
                .zip(self.half_cell_cos.iter_mut())
                .zip(self.half_cell_sin.iter_mut())
            {
                let angle = k * scale;
                let squared = angle * angle;
                let change_cos = 1.0 - squared * (0.5 - squared * (1.0 / 24.0));
                let change_sin = angle * (1.0 - squared * (1.0 / 6.0 - squared * (1.0 / 120.0)));
                let (c, s) = (*rc, *rs);
                *rc = c * change_cos - s * change_sin;
                *rs = s * change_cos + c * change_sin;
            }
        }
        // Then the phasors, in four lanes with their own partial sums: a fixed order
        // (deterministic) that still vectorises (written on [f64; 4], 25 % faster than
        // lane by lane); the last n % 4 harmonics go to lane 0.
        let (mut middle, mut end) = ([0.0; 4], [0.0; 4]);
        let lanes = self.frequency.len() / 4 * 4;
        let turn = |c: f64, s: f64, pc: &mut f64, ps: &mut f64| {
            let (x, y) = (*pc, *ps);
            let (x_middle, y_middle) = (x * c - y * s, y * c + x * s);
            let (x_end, y_end) = (x_middle * c - y_middle * s, y_middle * c + x_middle * s);
            *pc = x_end;
            *ps = y_end;
            (x_middle, x_end)
        };
        let (rc, rc_tail) = self.half_cell_cos.split_at(lanes);
        let (rs, rs_tail) = self.half_cell_sin.split_at(lanes);
        let (pc, pc_tail) = self.cos_phase.split_at_mut(lanes);
        let (ps, ps_tail) = self.sin_phase.split_at_mut(lanes);
        for (((rc, rs), pc), ps) in rc
            .chunks_exact(4)
            .zip(rs.chunks_exact(4))
            .zip(pc.chunks_exact_mut(4))
            .zip(ps.chunks_exact_mut(4))
        {
            let c: [f64; 4] = [rc[0], rc[1], rc[2], rc[3]];
            let s: [f64; 4] = [rs[0], rs[1], rs[2], rs[3]];
            let x: [f64; 4] = [pc[0], pc[1], pc[2], pc[3]];
            let y: [f64; 4] = [ps[0], ps[1], ps[2], ps[3]];
            let xm: [f64; 4] = std::array::from_fn(|l| x[l] * c[l] - y[l] * s[l]);
            let ym: [f64; 4] = std::array::from_fn(|l| y[l] * c[l] + x[l] * s[l]);
            let xe: [f64; 4] = std::array::from_fn(|l| xm[l] * c[l] - ym[l] * s[l]);
            let ye: [f64; 4] = std::array::from_fn(|l| ym[l] * c[l] + xm[l] * s[l]);
            pc.copy_from_slice(&xe);
            ps.copy_from_slice(&ye);
            middle = std::array::from_fn(|l| middle[l] + xm[l]);
            end = std::array::from_fn(|l| end[l] + xe[l]);
        }
        for i in 0..rc_tail.len() {
            let (m, e) = turn(rc_tail[i], rs_tail[i], &mut pc_tail[i], &mut ps_tail[i]);
            middle[0] += m;
            end[0] += e;
        }
        let sum = |p: [f64; 4]| (p[0] + p[1]) + (p[2] + p[3]);
        (self.amplitude * sum(middle), self.amplitude * sum(end))
    }

    /// Advances the phases over a part `step` < dt of a cell at along-wave speed v
    /// (sin/cos computed directly; the full-cell rotations are kept). Returns y_w at
    /// the middle and the end of the part. Each phasor leaves renormalised (one Newton
    /// step of 1/|p|, exact to rounding for |p| within 1e-8 of 1): a master whose every
    /// step is shorter than a cell never reaches the full-cell resync, and without it
    /// the rounding of the products would grow by about 2e-16 a step.
    pub fn advance_part_of_cell(&mut self, along_wave_speed: f64, step: f64) -> (f64, f64) {
        let (mut middle, mut end) = (0.0, 0.0);
        for i in 0..self.frequency.len() {
            let angle = encounter_frequency(self.frequency[i], along_wave_speed) * 0.5 * step;
            let (s, c) = angle.sin_cos();
            let (x, y) = (self.cos_phase[i], self.sin_phase[i]);
            let (x, y) = (x * c - y * s, y * c + x * s);
            middle += x;
            let (x, y) = (x * c - y * s, y * c + x * s);
            end += x;
            let correction = 1.5 - 0.5 * (x * x + y * y);
            self.cos_phase[i] = x * correction;
            self.sin_phase[i] = y * correction;
        }
        (self.amplitude * middle, self.amplitude * end)
    }

    /// Whether `self` could be `design` run on: the same frequencies, wavenumbers,
    /// amplitude and cell bit for bit, phasors and rotations of unit length (to 1e-9,
    /// far above the rounding the renormalisation leaves) and a speed the ship can
    /// have (at most `largest_speed`, named `bound` in the error). For a state read back
    /// from outside (a serialized FMU state).
    pub fn check_against(&self, design: &HarmonicSea, largest_speed: f64, bound: &str) -> Result<(), String> {
        if self.frequency != design.frequency
            || self.wavenumber != design.wavenumber
            || self.amplitude.to_bits() != design.amplitude.to_bits()
            || self.cell.to_bits() != design.cell.to_bits()
        {
            return Err("the harmonics are not those of the parameters".into());
        }
        let n = self.frequency.len();
        let pairs = [
            (&self.cos_phase, &self.sin_phase),
            (&self.half_cell_cos, &self.half_cell_sin),
        ];
        for (cos, sin) in pairs {
            if cos.len() != n || sin.len() != n {
                return Err("the harmonics' phases do not match their number".into());
            }
            if !cos
                .iter()
                .zip(sin)
                .all(|(c, s)| (c * c + s * s - 1.0).abs() < 1e-9)
            {
                return Err("a harmonic's phasor or rotation is not of unit length".into());
            }
        }
        if !(self.rotation_speed.abs() <= largest_speed) {
            return Err(format!(
                "the speed along the waves {} m/s exceeds {bound}",
                self.rotation_speed
            ));
        }
        Ok(())
    }

    /// Whether every number is finite.
    pub fn is_finite(&self) -> bool {
        [
            &self.cos_phase,
            &self.sin_phase,
            &self.half_cell_cos,
            &self.half_cell_sin,
        ]
        .iter()
        .all(|v| v.iter().all(|x| x.is_finite()))
    }
}

#[cfg(test)]
mod tests;
