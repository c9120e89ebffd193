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
