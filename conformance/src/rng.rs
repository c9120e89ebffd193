//! SplitMix64: a small, seeded, reproducible generator for the fuzz test.

#[derive(Clone)]
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Rng {
        Rng(seed)
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in 0..n (n > 0).
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }

    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    pub fn uniform(&mut self, low: f64, high: f64) -> f64 {
        low + (high - low) * self.unit()
    }

    /// True with probability p.
    pub fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }

    pub fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }

    /// A Real that is often nasty: NaN, infinities, signed zeros, huge, tiny,
    /// subnormal, or any bit pattern.
    pub fn nasty_real(&mut self) -> f64 {
        const SPECIAL: [f64; 12] = [
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            0.0,
            -0.0,
            f64::MAX,
            f64::MIN,
            f64::MIN_POSITIVE,
            5e-324,
            1e300,
            -1.0,
            1.0,
        ];
        match self.below(4) {
            0 => *self.pick(&SPECIAL),
            1 => f64::from_bits(self.next_u64()),
            2 => self.uniform(-1e6, 1e6),
            _ => self.uniform(-2.0, 2.0),
        }
    }

    pub fn nasty_integer(&mut self) -> i32 {
        match self.below(3) {
            0 => *self.pick(&[i32::MIN, i32::MAX, -1, 0, 1, 9, 10]),
            1 => self.next_u64() as i32,
            _ => self.below(12) as i32 - 1,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The reference splitmix64.c (Vigna) from the state 1234567, as published.
    #[test]
    fn the_stream_is_the_published_splitmix64() {
        let mut rng = Rng::new(1234567);
        let stream: Vec<u64> = (0..5).map(|_| rng.next_u64()).collect();
        assert_eq!(
            stream,
            [6457827717110365317, 3203168211198807973, 9817491932198370423, 4593380528125082431, 16408922859458223821]
        );
    }

    #[test]
    fn draws_stay_in_their_ranges_and_cover_them() {
        let mut rng = Rng::new(11);
        let n = 100_000;
        let units: Vec<f64> = (0..n).map(|_| rng.unit()).collect();
        assert!(units.iter().all(|u| (0.0..1.0).contains(u)));
        assert!(units.iter().any(|&u| u > 0.9999) && units.iter().any(|&u| u < 1e-4));
        let mean = units.iter().sum::<f64>() / n as f64;
        assert!((mean - 0.5).abs() < 0.005, "{mean}");
        let uniform: Vec<f64> = (0..n).map(|_| rng.uniform(-3.0, 5.0)).collect();
        assert!(uniform.iter().all(|u| (-3.0..5.0).contains(u)));
        assert!(uniform.iter().any(|&u| u < -2.99) && uniform.iter().any(|&u| u > 4.99));
        let mut seen = [0usize; 7];
        for _ in 0..7_000 {
            seen[rng.below(7)] += 1;
        }
        assert!(seen.iter().all(|&k| (800..1200).contains(&k)), "{seen:?}");
        let items = ["a", "b", "c"];
        let picked: Vec<&str> = (0..300).map(|_| *rng.pick(&items)).collect();
        assert!(items.iter().all(|i| picked.contains(i)));
        let heads = (0..n).filter(|_| rng.chance(0.25)).count() as f64 / n as f64;
        assert!((heads - 0.25).abs() < 0.005, "{heads}");
        assert!((0..1000).all(|_| !rng.chance(0.0)) && (0..1000).all(|_| rng.chance(1.0)));
    }

    /// Each of the four kinds of nasty Real: every special value; any bit pattern
    /// (beyond 1e6 and not special); the wide (2 to 1e6) and the narrow (below 2)
    /// uniforms, each about a quarter of the draws.
    #[test]
    fn nasty_reals_are_of_every_kind() {
        let mut rng = Rng::new(5);
        let n = 20_000;
        let reals: Vec<f64> = (0..n).map(|_| rng.nasty_real()).collect();
        let specials = [f64::INFINITY, f64::NEG_INFINITY, f64::MAX, f64::MIN, f64::MIN_POSITIVE, 5e-324, 1e300, -1.0, 1.0];
        for s in specials {
            assert!(reals.contains(&s), "{s} never drawn");
        }
        assert!(reals.iter().any(|x| x.is_nan()));
        assert!(reals.iter().any(|x| x.to_bits() == 0) && reals.iter().any(|x| x.to_bits() == (-0.0f64).to_bits()));
        let share = |f: &dyn Fn(f64) -> bool| reals.iter().filter(|&&x| f(x)).count() as f64 / n as f64;
        assert!(share(&|x| x.is_finite() && x.abs() > 1e6 && !specials.contains(&x)) > 0.1);
        assert!(share(&|x| (2.0..1e6).contains(&x.abs())) > 0.2);
        assert!(share(&|x| x.abs() < 2.0 && x != 0.0 && x.abs() != 1.0 && x.abs() > 1e-300) > 0.3);
    }

    /// Nasty integers: the special list, any 32 bits, and the uniform -1..=10 (2 to 8
    /// come only from it; 11 and 12 never from it).
    #[test]
    fn nasty_integers_are_of_every_kind() {
        let mut rng = Rng::new(9);
        let ints: Vec<i32> = (0..20_000).map(|_| rng.nasty_integer()).collect();
        // Each special value a seventh of a third of the draws (4.8 %), and more for
        // those the uniform gives too.
        for s in [i32::MIN, i32::MAX, -1, 0, 1, 9, 10] {
            assert!(ints.iter().filter(|&&i| i == s).count() > 800, "{s} not among the specials");
        }
        for v in 2..=8 {
            assert!(ints.iter().filter(|&&i| i == v).count() > 200, "{v}");
        }
        assert!(!ints.contains(&11) && !ints.contains(&12));
        assert!(ints.iter().filter(|i| i.unsigned_abs() > 1_000_000).count() > 4000);
    }
}
