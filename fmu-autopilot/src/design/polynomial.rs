//! Real polynomials and their roots, for the frequency analysis of the loop
//! (`loop_analysis`). A polynomial is a slice of coefficients in ascending order,
//! p(s) = c[0] + c[1] s + c[2] s^2 + ...
//!
//! Roots are the eigenvalues of the companion matrix (nalgebra's real Schur form), after
//! the variable is scaled so that the coefficients are balanced (the loop's coefficients
//! span many decades: b0 ~ 1e-3, T ~ 1e2 s). Where a real crossing is wanted (a
//! crossover frequency), every root candidate is then confirmed and refined by
//! bisection on a bracket where the polynomial changes sign: no frequency grid, so no
//! crossing can fall between grid points.

use nalgebra::{Complex, DMatrix};

/// a(s) b(s).
pub fn multiply(a: &[f64], b: &[f64]) -> Vec<f64> {
    if a.is_empty() || b.is_empty() {
        return Vec::new();
    }
    let mut product = vec![0.0; a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            product[i + j] += x * y;
        }
    }
    product
}

/// a(s) + b(s).
pub fn add(a: &[f64], b: &[f64]) -> Vec<f64> {
    (0..a.len().max(b.len()))
        .map(|i| a.get(i).unwrap_or(&0.0) + b.get(i).unwrap_or(&0.0))
        .collect()
}

/// k p(s).
pub fn scale(p: &[f64], k: f64) -> Vec<f64> {
    p.iter().map(|c| k * c).collect()
}

/// p(-s).
pub fn mirror(p: &[f64]) -> Vec<f64> {
    p.iter()
        .enumerate()
        .map(|(k, c)| if k % 2 == 1 { -c } else { *c })
        .collect()
}

/// p(x) at a real x (Horner).
pub fn evaluate(p: &[f64], x: f64) -> f64 {
    p.iter().rev().fold(0.0, |acc, c| acc * x + c)
}

/// p(s) at a complex s (Horner).
pub fn evaluate_complex(p: &[f64], s: Complex<f64>) -> Complex<f64> {
    p.iter()
        .rev()
        .fold(Complex::new(0.0, 0.0), |acc, c| acc * s + c)
}

/// The even polynomial q(s) = a(s) b(-s) evaluated on s = j w, split into its real and
/// imaginary parts as polynomials in x = w^2:
///     a(jw) conj(b(jw)) = re(w^2) + j w im(w^2).
pub fn product_on_imaginary_axis(a: &[f64], b: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let q = multiply(a, &mirror(b));
    let sign = |m: usize| if m.is_multiple_of(2) { 1.0 } else { -1.0 };
    // (j w)^(2m) = (-1)^m x^m and (j w)^(2m+1) = j w (-1)^m x^m.
    let re = q
        .iter()
        .step_by(2)
        .enumerate()
        .map(|(m, c)| sign(m) * c)
        .collect();
    let im = q
        .iter()
        .skip(1)
        .step_by(2)
        .enumerate()
        .map(|(m, c)| sign(m) * c)
        .collect();
    (re, im)
}

/// |p(jw)|^2 as a polynomial in x = w^2.
pub fn squared_magnitude_on_imaginary_axis(p: &[f64]) -> Vec<f64> {
    product_on_imaginary_axis(p, p).0
}

/// All complex roots of p, with multiplicity (roots at 0 included). Empty for a
/// constant or zero polynomial.
pub fn roots(p: &[f64]) -> Vec<Complex<f64>> {
    let largest = p.iter().fold(0.0_f64, |m, c| m.max(c.abs()));
    if largest == 0.0 {
        return Vec::new();
    }
    // Drop negligible top coefficients, then factor out the roots at zero.
    let tiny = largest * 1e-300;
    let top = p.iter().rposition(|c| c.abs() > tiny).unwrap();
    let zeros = p.iter().position(|c| c.abs() > tiny).unwrap();
    let mut found = vec![Complex::new(0.0, 0.0); zeros];
    let core = &p[zeros..=top];
    let n = core.len() - 1;
    if n == 0 {
        return found;
    }
    // s = sigma y with sigma = |c0/cn|^(1/n), the geometric mean of the root moduli:
    // then the first and last coefficients of the polynomial in y are equal in size.
    let sigma = (core[0] / core[n]).abs().powf(1.0 / n as f64);
    let scaled: Vec<f64> = core
        .iter()
        .enumerate()
        .map(|(k, c)| c * sigma.powi(k as i32))
        .collect();
    let lead = scaled[n];
    // Companion matrix of the monic polynomial: ones below the diagonal, -c_k/c_n in
    // the last column.
    let mut companion = DMatrix::<f64>::zeros(n, n);
    for i in 1..n {
        companion[(i, i - 1)] = 1.0;
    }
    for k in 0..n {
        companion[(k, n - 1)] = -scaled[k] / lead;
    }
    // A bounded number of QR iterations: an importer must never wait on a companion
    // matrix that does not converge. Then the roots are NaN, which every caller treats
    // as "no crossing / not computed".
    match nalgebra::linalg::Schur::try_new(companion, f64::EPSILON, 1000 * n) {
        Some(schur) => found.extend(schur.complex_eigenvalues().iter().map(|z| z * sigma)),
        None => found.extend(std::iter::repeat_n(Complex::new(f64::NAN, f64::NAN), n)),
    }
    found
}

/// The positive real x where p changes sign, ascending: the roots of odd multiplicity
/// on (0, inf), each bracketed and refined by bisection to full precision.
pub fn positive_sign_changes(p: &[f64]) -> Vec<f64> {
    let mut crossings: Vec<f64> = Vec::new();
    for root in roots(p) {
        // Real candidates; a close pair of real roots may come back as a complex pair
        // with a small imaginary part, so accept those too and let the bracket decide.
        if !(root.re > 0.0 && root.im.abs() <= 1e-4 * root.norm()) {
            continue;
        }
        if let Some(x) = refine(p, root.re) {
            if !crossings.iter().any(|c| (c - x).abs() <= 1e-10 * x) {
                crossings.push(x);
            }
        }
    }
    crossings.sort_by(f64::total_cmp);
    crossings
}

/// The sign change of p nearest to the candidate x0, refined by bisection; None where
/// p keeps its sign around x0 (an even root, a tangency, or a spurious candidate).
fn refine(p: &[f64], x0: f64) -> Option<f64> {
    let value_at_candidate = evaluate(p, x0);
    if value_at_candidate == 0.0 {
        return Some(x0);
    }
    // The smallest relative bracket [x0 (1 - d), x0 (1 + d)] with a sign change, and
    // within it the half that holds it.
    for exponent in (1..=12).rev() {
        let d = 10f64.powi(-exponent);
        let (lo, hi) = (x0 * (1.0 - d), x0 * (1.0 + d));
        let (p_lo, p_hi) = (evaluate(p, lo), evaluate(p, hi));
        let bracket = if p_lo.signum() != value_at_candidate.signum() {
            Some((lo, x0))
        } else if p_hi.signum() != value_at_candidate.signum() {
            Some((x0, hi))
        } else {
            None
        };
        if let Some((a, b)) = bracket {
            return Some(bisect(p, a, b));
        }
    }
    None
}

/// The sign change of p in [a, b] (p(a), p(b) of opposite signs) by bisection.
pub fn bisect(p: &[f64], mut a: f64, mut b: f64) -> f64 {
    let sign_a = evaluate(p, a).signum();
    for _ in 0..200 {
        let mid = 0.5 * (a + b);
        if mid <= a || mid >= b {
            break;
        }
        let value = evaluate(p, mid);
        if value == 0.0 {
            return mid;
        }
        if value.signum() == sign_a {
            a = mid;
        } else {
            b = mid;
        }
    }
    0.5 * (a + b)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn from_roots(roots: &[f64]) -> Vec<f64> {
        roots
            .iter()
            .fold(vec![1.0], |p, r| multiply(&p, &[-r, 1.0]))
    }

    #[test]
    fn arithmetic() {
        assert_eq!(multiply(&[1.0, 2.0], &[3.0, 1.0]), vec![3.0, 7.0, 2.0]);
        // The empty polynomial (no coefficients) times any is the empty one.
        assert!(multiply(&[], &[1.0, 2.0]).is_empty() && multiply(&[3.0], &[]).is_empty());
        assert_eq!(add(&[1.0], &[0.0, 2.0]), vec![1.0, 2.0]);
        assert_eq!(mirror(&[1.0, 2.0, 3.0, 4.0]), vec![1.0, -2.0, 3.0, -4.0]);
        assert_eq!(evaluate(&[1.0, 2.0, 3.0], 2.0), 17.0);
        let z = evaluate_complex(&[1.0, 0.0, 1.0], Complex::new(0.0, 1.0));
        assert!(z.norm() < 1e-15);
        // 1 + 2 s + 3 s^2 at s = 1 + j: 1 + (2 + 2j) + 6j.
        assert_eq!(evaluate_complex(&[1.0, 2.0, 3.0], Complex::new(1.0, 1.0)), Complex::new(3.0, 8.0));
    }

    #[test]
    fn values_on_the_imaginary_axis_match_complex_evaluation() {
        let a = [0.3, -1.2, 2.5, 0.7, 1.1];
        let b = [2.0, 0.5, -0.25, 3.0];
        for w in [0.01, 0.3, 1.0, 4.0] {
            let s = Complex::new(0.0, w);
            let direct = evaluate_complex(&a, s) * evaluate_complex(&b, s).conj();
            let (re, im) = product_on_imaginary_axis(&a, &b);
            let x = w * w;
            assert!((evaluate(&re, x) - direct.re).abs() < 1e-12 * (1.0 + direct.norm()));
            assert!((w * evaluate(&im, x) - direct.im).abs() < 1e-12 * (1.0 + direct.norm()));
            let m = evaluate(&squared_magnitude_on_imaginary_axis(&a), x);
            assert!((m - evaluate_complex(&a, s).norm_sqr()).abs() < 1e-12 * (1.0 + m));
        }
    }

    #[test]
    fn roots_over_many_decades_are_found() {
        // Roots from 1e-4 to 1e2 and at zero, with a leading coefficient of 1e-9.
        let wanted = [-1e-4, -0.007, -0.4, -2.5, -130.0];
        let p = scale(&multiply(&from_roots(&wanted), &[0.0, 0.0, 1.0]), 1e-9);
        let mut found: Vec<f64> = roots(&p).iter().map(|z| z.re).collect();
        found.sort_by(f64::total_cmp);
        let mut expected = wanted.to_vec();
        expected.extend([0.0, 0.0]);
        expected.sort_by(f64::total_cmp);
        for (f, e) in found.iter().zip(&expected) {
            assert!((f - e).abs() <= 1e-9 * e.abs().max(1e-12), "{f} vs {e}");
        }
    }

    /// Bisection narrows a wide bracket down to the last bits: x^2 - 2 on [0, 2] gives
    /// sqrt(2) to an ulp, and x - 1 on [0, 64] its root, which a midpoint hits exactly.
    #[test]
    fn bisection_finds_the_sign_change_to_full_precision() {
        let root = bisect(&[-2.0, 0.0, 1.0], 0.0, 2.0);
        assert!((root - std::f64::consts::SQRT_2).abs() <= f64::EPSILON * root, "{root}");
        assert!((bisect(&[-1.0, 1.0], 0.0, 64.0) - 1.0).abs() <= f64::EPSILON, "x - 1 on [0, 64]");
    }

    /// Exact zeros at the bottom are roots at 0 and at the top are dropped, however
    /// small the other coefficients: 1e-30 s^2 (s + 1), with a zero s^4 term, where
    /// 1e-300 of the largest coefficient underflows to 0.
    #[test]
    fn roots_of_a_tiny_polynomial_with_zero_end_coefficients() {
        let mut found: Vec<f64> = roots(&[0.0, 0.0, 1e-30, 1e-30, 0.0]).iter().map(|z| z.re).collect();
        found.sort_by(f64::total_cmp);
        assert_eq!(found.len(), 3, "{found:?}");
        assert!((found[0] + 1.0).abs() < 1e-12 && found[1..] == [0.0, 0.0], "{found:?}");
    }

    #[test]
    fn sign_changes_include_close_pairs_and_skip_complex_pairs() {
        // Odd roots at 0.01, 1, 1 + 1e-6 (a close pair) and 50; a negative root -2;
        // a complex pair 3 +- 0.01 j (a near-tangency, no crossing).
        let p = multiply(
            &from_roots(&[0.01, 1.0, 1.0 + 1e-6, 50.0, -2.0]),
            &[9.0001, -6.0, 1.0],
        );
        let found = positive_sign_changes(&p);
        let expected = [0.01, 1.0, 1.0 + 1e-6, 50.0];
        assert_eq!(found.len(), expected.len(), "{found:?}");
        for (f, e) in found.iter().zip(expected) {
            assert!((f - e).abs() <= 1e-9 * e, "{f} vs {e}");
        }
        assert!(positive_sign_changes(&[1.0, 0.0, 1.0]).is_empty());
        // A complex pair near a real root (1.05 +- 1e-5 j beside 1, at 10 % of its
        // modulus): its two candidates refine to the root's crossing, which is one.
        for scale_x in [1.0_f64, 50.0] {
            let pair = [1.05f64.powi(2) + 1e-10, -2.1, 1.0];
            let p = multiply(&[-1.0, 1.0], &pair);
            let p: Vec<f64> = p.iter().enumerate().map(|(k, c)| c / scale_x.powi(k as i32)).collect();
            let found = positive_sign_changes(&p);
            assert_eq!(found.len(), 1, "x scaled by {scale_x}: {found:?}");
            assert!((found[0] / scale_x - 1.0).abs() < 1e-12, "{found:?}");
        }
        // A closer pair, at 1000 (1000 and 1000.000001), which the eigenvalues give as
        // a complex pair: its crossings are found, at any modulus.
        let far = from_roots(&[1000.0, 1000.0 * (1.0 + 1e-9)]);
        let found = positive_sign_changes(&far);
        assert!(!found.is_empty(), "none from {:?}", roots(&far));
        assert!(found.iter().all(|x| (x / 1000.0 - 1.0).abs() < 1e-8), "{found:?}");
        // Beside a root at -2 the same pair does come back complex, with an imaginary
        // part (2.7e-5) above 1e-4 / |z| and below 1e-4 |z|: the filter is relative to
        // the modulus, so the pair is still refined to its crossing.
        let beside = from_roots(&[1000.0, 1000.0 * (1.0 + 1e-9), -2.0]);
        let pair: Vec<_> = roots(&beside).into_iter().filter(|z| z.re > 0.0).collect();
        assert!(
            pair.len() == 2
                && pair.iter().all(|z| z.im.abs() > 1e-4 / z.norm() && z.im.abs() < 1e-4 * z.norm()),
            "the case needs a complex pair between the two bounds: {pair:?}"
        );
        let found = positive_sign_changes(&beside);
        assert!(!found.is_empty(), "none from {pair:?}");
        assert!(found.iter().all(|x| (x / 1000.0 - 1.0).abs() < 1e-8), "{found:?}");
        // A root at 0 is no positive crossing: s (s - 1) crosses at 1 only.
        assert_eq!(positive_sign_changes(&[0.0, -1.0, 1.0]), [1.0]);
        // An exact double root (a tangency) is at most reported as a pair of crossings
        // at the same place, never anywhere else.
        for x in positive_sign_changes(&from_roots(&[3.0, 3.0, 0.5])) {
            assert!((x - 3.0).abs() < 1e-6 || (x - 0.5).abs() < 1e-12, "{x}");
        }
    }
}
