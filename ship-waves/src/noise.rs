//! Deterministic Gaussian white noise for the wave model (eq. 10 is driven by
//! zero-mean Gaussian white noise n(t)).
//!
//! Written here instead of taken from a crate so that the sequence for a given seed is
//! fixed by this file alone and the whole generator state serializes with serde (the
//! FMU state of the ship includes it):
//!
//! * [`SplitMix64`] turns the user's seed into the 256-bit state of
//! * [`Xoshiro256StarStar`] (Blackman and Vigna), which gives uniform numbers, and
//! * [`NormalGenerator`] turns pairs of them into standard normal samples by
//!   Marsaglia's polar method (keeping the second sample of each pair).

use serde::{Deserialize, Serialize};

/// SplitMix64 (Steele, Lea, Flood 2014), used only to expand a seed.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    pub fn new(seed: u64) -> Self {
        Self { state: seed }
    }

    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
}

/// xoshiro256** 1.0, the general-purpose generator of Blackman and Vigna.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Xoshiro256StarStar {
    state: [u64; 4],
}

impl Xoshiro256StarStar {
    /// The state is four consecutive SplitMix64 outputs, as the authors recommend
    /// (never all zero, since SplitMix64 is a bijection of its counter).
    pub fn from_seed(seed: u64) -> Self {
        let mut expander = SplitMix64::new(seed);
        let state = [
            expander.next_u64(),
            expander.next_u64(),
            expander.next_u64(),
            expander.next_u64(),
        ];
        Self { state }
    }

    /// A generator with an explicit state (must not be all zero).
    pub fn from_state(state: [u64; 4]) -> Self {
        assert!(
            Self::is_valid_state(&state),
            "xoshiro256** state must not be all zero"
        );
        Self { state }
    }

    /// The all-zero state is a fixed point (the generator would give 0 forever).
    fn is_valid_state(state: &[u64; 4]) -> bool {
        *state != [0; 4]
    }

    pub fn next_u64(&mut self) -> u64 {
        let s = &mut self.state;
        let result = s[1].wrapping_mul(5).rotate_left(7).wrapping_mul(9);
        let t = s[1] << 17;
        s[2] ^= s[0];
        s[3] ^= s[1];
        s[1] ^= s[2];
        s[0] ^= s[3];
        s[2] ^= t;
        s[3] = s[3].rotate_left(45);
        result
    }

    /// Uniform in [0, 1), from the top 53 bits.
    pub fn next_unit_interval(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}

/// The largest |sample| the polar method can give: u sqrt(-2 ln s / s) with
/// |u| <= sqrt(s) is at most sqrt(-2 ln s), and the smallest s > 0 that two uniforms of
/// 53 bits give is 2^-104, so |sample| <= sqrt(208 ln 2) = 12.007.
pub const LARGEST_STANDARD_NORMAL: f64 = 12.01;

/// Standard normal samples N(0, 1), Marsaglia's polar method.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct NormalGenerator {
    uniform: Xoshiro256StarStar,
    /// The second sample of the last accepted pair, not yet handed out.
    spare: Option<f64>,
}

impl NormalGenerator {
    pub fn new(seed: u64) -> Self {
        Self {
            uniform: Xoshiro256StarStar::from_seed(seed),
            spare: None,
        }
    }

    /// `Err` unless this is a state the generator can be in: a uniform generator that
    /// is not stuck at zero (the polar method would then never return) and a spare
    /// sample the method can give.
    pub fn check_state(&self) -> Result<(), String> {
        if !Xoshiro256StarStar::is_valid_state(&self.uniform.state) {
            return Err(
                "the noise generator state is all zero (it would never give a sample)".into(),
            );
        }
        match self.spare {
            Some(spare) if !(spare.abs() <= LARGEST_STANDARD_NORMAL) => Err(format!(
                "the spare noise sample {spare} is not a standard normal sample of the polar method (|x| <= {LARGEST_STANDARD_NORMAL})"
            )),
            _ => Ok(()),
        }
    }

    pub fn next_standard_normal(&mut self) -> f64 {
        if let Some(spare) = self.spare.take() {
            return spare;
        }
        loop {
            let u = 2.0 * self.uniform.next_unit_interval() - 1.0;
            let v = 2.0 * self.uniform.next_unit_interval() - 1.0;
            let s = u * u + v * v;
            if s > 0.0 && s < 1.0 {
                let factor = (-2.0 * s.ln() / s).sqrt();
                self.spare = Some(v * factor);
                return u * factor;
            }
        }
    }
}

/// The generator seed for the FMI `waveSeed` (an Integer): sign-extended, so every
/// distinct Integer gives a distinct seed.
pub fn seed_from_integer(seed: i32) -> u64 {
    i64::from(seed) as u64
}

#[cfg(test)]
mod tests {
    use super::*;

    // Reference outputs computed with an independent Python implementation of the
    // published algorithms (they agree with the known vectors: SplitMix64(0) starts
    // 0xe220a8397b1dcdaf, xoshiro256** from [1, 2, 3, 4] starts 11520, 0, ...).
    #[test]
    fn splitmix64_matches_reference() {
        let mut g = SplitMix64::new(0);
        assert_eq!(g.next_u64(), 0xe220a8397b1dcdaf);
        assert_eq!(g.next_u64(), 0x6e789e6aa1b965f4);
        assert_eq!(g.next_u64(), 0x06c45d188009454f);
    }

    #[test]
    fn xoshiro256starstar_matches_reference() {
        let mut g = Xoshiro256StarStar::from_state([1, 2, 3, 4]);
        let outputs: Vec<u64> = (0..4).map(|_| g.next_u64()).collect();
        assert_eq!(outputs, [11520, 0, 1509978240, 1215971899390074240]);
        let mut g = Xoshiro256StarStar::from_seed(42);
        assert_eq!(g.next_u64(), 0x15780b2e0c2ec716);
        assert_eq!(g.next_u64(), 0x6104d9866d113a7e);
        assert_eq!(g.next_u64(), 0xae17533239e499a1);
    }

    #[test]
    fn unit_interval_stays_in_range() {
        let mut g = Xoshiro256StarStar::from_seed(7);
        for _ in 0..10_000 {
            let x = g.next_unit_interval();
            assert!((0.0..1.0).contains(&x));
        }
    }

    #[test]
    fn normal_samples_have_unit_variance() {
        let mut g = NormalGenerator::new(seed_from_integer(1));
        let n = 200_000;
        let samples: Vec<f64> = (0..n).map(|_| g.next_standard_normal()).collect();
        let mean = samples.iter().sum::<f64>() / n as f64;
        let variance = samples.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64;
        let within_one_sigma = samples.iter().filter(|x| x.abs() < 1.0).count() as f64 / n as f64;
        let fourth_moment = samples.iter().map(|x| x.powi(4)).sum::<f64>() / n as f64;
        // Standard errors for n = 2e5: mean 0.0022, variance 0.0032, fraction 0.001.
        assert!(mean.abs() < 0.01, "mean {mean}");
        assert!((variance - 1.0).abs() < 0.015, "variance {variance}");
        assert!(
            (within_one_sigma - 0.682_689).abs() < 0.005,
            "{within_one_sigma}"
        );
        assert!(
            (fourth_moment - 3.0).abs() < 0.1,
            "kurtosis {fourth_moment}"
        );
    }

    #[test]
    fn seeds_give_different_reproducible_sequences() {
        let draw = |seed| {
            let mut g = NormalGenerator::new(seed_from_integer(seed));
            (0..8).map(|_| g.next_standard_normal()).collect::<Vec<_>>()
        };
        assert_eq!(draw(1), draw(1));
        assert_ne!(draw(1), draw(2));
        assert_ne!(draw(-1), draw(1));
        assert_ne!(seed_from_integer(-1), seed_from_integer(i32::MAX));
    }

    #[test]
    fn generator_state_survives_serde() {
        let mut g = NormalGenerator::new(3);
        g.next_standard_normal(); // leaves a spare behind
        let json = serde_json::to_string(&g).unwrap();
        let mut restored: NormalGenerator = serde_json::from_str(&json).unwrap();
        for _ in 0..10 {
            assert_eq!(
                g.next_standard_normal().to_bits(),
                restored.next_standard_normal().to_bits()
            );
        }
    }

    /// A state the generator can be in passes; one it cannot be in (all zero, where
    /// the polar method never returns, or a spare beyond the method's largest
    /// sample, or not a number) is refused, and says which.
    #[test]
    fn check_state_refuses_what_the_generator_cannot_reach() {
        let mut g = NormalGenerator::new(5);
        assert_eq!(g.check_state(), Ok(()));
        g.next_standard_normal();
        assert!(g.spare.is_some());
        assert_eq!(g.check_state(), Ok(()));
        for spare in [LARGEST_STANDARD_NORMAL, -LARGEST_STANDARD_NORMAL, 0.0] {
            let edited = NormalGenerator { spare: Some(spare), ..g.clone() };
            assert_eq!(edited.check_state(), Ok(()), "spare {spare}");
        }
        for spare in [12.02, -12.02, f64::NAN, f64::INFINITY] {
            let edited = NormalGenerator { spare: Some(spare), ..g.clone() };
            let refusal = edited.check_state().unwrap_err();
            assert!(refusal.contains("spare noise sample"), "{refusal}");
        }
        let stuck = NormalGenerator { uniform: Xoshiro256StarStar { state: [0; 4] }, spare: None };
        assert!(stuck.check_state().unwrap_err().contains("all zero"));
        // One bit set anywhere is a state the generator can run from.
        for word in 0..4 {
            let mut state = [0; 4];
            state[word] = 1 << 63;
            let running = NormalGenerator { uniform: Xoshiro256StarStar::from_state(state), spare: None };
            assert_eq!(running.check_state(), Ok(()), "word {word}");
        }
    }

    /// The polar method draws again for a pair at the centre (u = v = 0) or on the
    /// unit circle (u^2 + v^2 = 1), where its factor is infinite or 0. No seed makes
    /// one soon, but a restored state can: these two give U = 0.5, 0.5 (the centre)
    /// and U = 0, 0.5 (u = -1, v = 0) as their first uniforms.
    #[test]
    fn pairs_at_the_centre_or_on_the_circle_are_drawn_again() {
        for state in [[0, 0xcd00_0000_0000_0000, 0, 0], [0xcd00_0000_0000_0000, 0, 0, 0]] {
            let mut uniform = Xoshiro256StarStar::from_state(state);
            let (u, v) = (2.0 * uniform.next_unit_interval() - 1.0, 2.0 * uniform.next_unit_interval() - 1.0);
            assert!(u * u + v * v == 0.0 || u * u + v * v == 1.0, "{state:x?}: u {u}, v {v}");
            let mut g = NormalGenerator { uniform: Xoshiro256StarStar::from_state(state), spare: None };
            let (first, second) = (g.next_standard_normal(), g.next_standard_normal());
            assert!(first.is_finite() && first != 0.0, "{state:x?}: {first}");
            assert!(second.is_finite() && second != 0.0, "{state:x?}: {second}");
        }
    }

    #[test]
    #[should_panic(expected = "must not be all zero")]
    fn an_all_zero_state_is_refused() {
        Xoshiro256StarStar::from_state([0; 4]);
    }
}
