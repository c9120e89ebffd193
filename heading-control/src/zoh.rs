//! Exact zero-order-hold discretization of a linear system x' = A x + B u:
//! with u held constant over a sample period h,
//!     x(t + h) = Phi x(t) + Gamma u,   Phi = e^{A h},   Gamma = (int_0^h e^{A s} ds) B,
//! both read off one matrix exponential of the augmented matrix [[A, B], [0, 0]] h
//! (Van Loan 1978). Unlike forward Euler this is exact for any h, so a discrete
//! observer stays stable however large wo h is (PAPER-NOTES section 7).
//!
//! The matrices here are tiny (at most 4 x 4), so a plain dense implementation with
//! scaling and squaring of a Taylor series is accurate to rounding and needs no
//! linear-algebra crate.

/// A square matrix, row-major.
#[derive(Debug, Clone, PartialEq)]
pub struct SquareMatrix {
    n: usize,
    entries: Vec<f64>,
}

impl SquareMatrix {
    pub fn zeros(n: usize) -> Self {
        Self {
            n,
            entries: vec![0.0; n * n],
        }
    }

    pub fn identity(n: usize) -> Self {
        let mut m = Self::zeros(n);
        for i in 0..n {
            m.set(i, i, 1.0);
        }
        m
    }

    pub fn get(&self, row: usize, column: usize) -> f64 {
        self.entries[row * self.n + column]
    }

    pub fn set(&mut self, row: usize, column: usize, value: f64) {
        self.entries[row * self.n + column] = value;
    }

    pub fn product(&self, other: &Self) -> Self {
        assert_eq!(self.n, other.n, "matrix dimensions");
        let n = self.n;
        let mut out = Self::zeros(n);
        for i in 0..n {
            for j in 0..n {
                let mut sum = 0.0;
                for k in 0..n {
                    sum += self.get(i, k) * other.get(k, j);
                }
                out.set(i, j, sum);
            }
        }
        out
    }

    fn scaled(&self, factor: f64) -> Self {
        Self {
            n: self.n,
            entries: self.entries.iter().map(|x| x * factor).collect(),
        }
    }

    fn add_assign(&mut self, other: &Self) {
        for (a, b) in self.entries.iter_mut().zip(&other.entries) {
            *a += b;
        }
    }

    /// The maximum absolute row sum.
    fn norm_inf(&self) -> f64 {
        (0..self.n)
            .map(|i| (0..self.n).map(|j| self.get(i, j).abs()).sum::<f64>())
            .fold(0.0, f64::max)
    }

    /// e^M by scaling and squaring: e^M = (e^{M / 2^s})^{2^s}, with ||M / 2^s|| <= 1/2
    /// so that 30 Taylor terms are far below rounding (0.5^30 / 30! ~ 1e-42).
    pub fn exponential(&self) -> Self {
        let norm = self.norm_inf();
        assert!(
            norm.is_finite(),
            "matrix exponential of a non-finite matrix"
        );
        // None when the norm is within 1/2 already (log2 <= 0, or -inf for a zero matrix).
        let squarings = (norm / 0.5).log2().ceil().max(0.0) as i32;
        let scaled = self.scaled(0.5_f64.powi(squarings));
        let mut sum = Self::identity(self.n);
        let mut term = Self::identity(self.n);
        for k in 1..=30 {
            term = term.product(&scaled).scaled(1.0 / f64::from(k));
            sum.add_assign(&term);
        }
        for _ in 0..squarings {
            sum = sum.product(&sum);
        }
        sum
    }
}

/// Phi and Gamma of the exact zero-order-hold discretization of x' = A x + B u, u scalar.
pub fn zero_order_hold<const N: usize>(
    a: &[[f64; N]; N],
    b: &[f64; N],
    period: f64,
) -> ([[f64; N]; N], [f64; N]) {
    let mut augmented = SquareMatrix::zeros(N + 1);
    for (i, (row, b_i)) in a.iter().zip(b).enumerate() {
        for (j, a_ij) in row.iter().enumerate() {
            augmented.set(i, j, a_ij * period);
        }
        augmented.set(i, N, b_i * period);
    }
    let exponential = augmented.exponential();
    let mut phi = [[0.0; N]; N];
    let mut gamma = [0.0; N];
    for (i, (row, gamma_i)) in phi.iter_mut().zip(gamma.iter_mut()).enumerate() {
        for (j, phi_ij) in row.iter_mut().enumerate() {
            *phi_ij = exponential.get(i, j);
        }
        *gamma_i = exponential.get(i, N);
    }
    (phi, gamma)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Classical RK4 of x' = A x + B u over `period` in `steps` steps, u constant.
    fn rk4<const N: usize>(
        a: &[[f64; N]; N],
        b: &[f64; N],
        x0: [f64; N],
        u: f64,
        period: f64,
        steps: usize,
    ) -> [f64; N] {
        let f = |x: &[f64; N]| {
            let mut dx = [0.0; N];
            for i in 0..N {
                dx[i] = b[i] * u + (0..N).map(|j| a[i][j] * x[j]).sum::<f64>();
            }
            dx
        };
        let dt = period / steps as f64;
        let mut x = x0;
        let along = |x: &[f64; N], k: &[f64; N], c: f64| {
            let mut y = *x;
            for i in 0..N {
                y[i] += c * k[i];
            }
            y
        };
        for _ in 0..steps {
            let k1 = f(&x);
            let k2 = f(&along(&x, &k1, dt / 2.0));
            let k3 = f(&along(&x, &k2, dt / 2.0));
            let k4 = f(&along(&x, &k3, dt));
            for i in 0..N {
                x[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
        }
        x
    }

    fn apply<const N: usize>(
        phi: &[[f64; N]; N],
        gamma: &[f64; N],
        x: [f64; N],
        u: f64,
    ) -> [f64; N] {
        let mut y = [0.0; N];
        for i in 0..N {
            y[i] = gamma[i] * u + (0..N).map(|j| phi[i][j] * x[j]).sum::<f64>();
        }
        y
    }

    #[test]
    fn exponential_of_a_rotation_generator_is_a_rotation() {
        let w = 2.7;
        let mut m = SquareMatrix::zeros(2);
        m.set(0, 1, w);
        m.set(1, 0, -w);
        let e = m.exponential();
        assert!((e.get(0, 0) - w.cos()).abs() < 1e-13);
        assert!((e.get(0, 1) - w.sin()).abs() < 1e-13);
        assert!((e.get(1, 0) + w.sin()).abs() < 1e-13);
        assert!((e.get(1, 1) - w.cos()).abs() < 1e-13);
    }

    #[test]
    fn zoh_of_the_triple_integrator_is_the_closed_form() {
        let h = 0.7;
        let a = [[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, 0.0]];
        let b = [0.0, 2.0, 0.0];
        let (phi, gamma) = zero_order_hold(&a, &b, h);
        let expected = [[1.0, h, h * h / 2.0], [0.0, 1.0, h], [0.0, 0.0, 1.0]];
        for i in 0..3 {
            for j in 0..3 {
                assert!((phi[i][j] - expected[i][j]).abs() < 1e-15, "phi[{i}][{j}]");
            }
        }
        assert!((gamma[0] - h * h).abs() < 1e-15 && (gamma[1] - 2.0 * h).abs() < 1e-15);
        assert_eq!(gamma[2], 0.0);
    }

    #[test]
    fn zoh_matches_fine_rk4_integration() {
        // A stiff-ish observer-like system (triple pole at -3) and an oscillator, with
        // sample periods from small to large against the system's time scales.
        let observer = [[-9.0, 1.0, 0.0], [-27.0, 0.0, 1.0], [-27.0, 0.0, 0.0]];
        let observer_b = [9.0, 27.0, 27.0];
        for &h in &[0.01, 0.1, 1.0, 5.0] {
            let (phi, gamma) = zero_order_hold(&observer, &observer_b, h);
            let x0 = [0.3, -1.0, 2.0];
            let discrete = apply(&phi, &gamma, x0, 0.8);
            let continuous = rk4(&observer, &observer_b, x0, 0.8, h, 20_000);
            for i in 0..3 {
                assert!(
                    (discrete[i] - continuous[i]).abs() < 1e-9,
                    "h = {h}, x[{i}]"
                );
            }
        }
        let wn: f64 = 0.03;
        let xi = 0.4;
        let oscillator = [[0.0, 1.0], [-wn * wn, -2.0 * xi * wn]];
        let oscillator_b = [0.0, wn * wn];
        for &h in &[0.1, 10.0, 300.0] {
            let (phi, gamma) = zero_order_hold(&oscillator, &oscillator_b, h);
            let discrete = apply(&phi, &gamma, [0.2, 0.01], 1.0);
            let continuous = rk4(&oscillator, &oscillator_b, [0.2, 0.01], 1.0, h, 20_000);
            for i in 0..2 {
                assert!(
                    (discrete[i] - continuous[i]).abs() < 1e-10,
                    "h = {h}, x[{i}]"
                );
            }
        }
    }
}
