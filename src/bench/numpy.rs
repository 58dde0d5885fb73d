//! `numpy.random.default_rng(seed)`: numpy's `SeedSequence` seeding a PCG64 (XSL-RR
//! 128/64) generator, and its `uniform`, so the benchmark's candidates are the same as
//! every other implementation's (SCENE.md § 7).

const INIT_A: u32 = 0x43b0_d7e5;
const MULT_A: u32 = 0x931e_8875;
const INIT_B: u32 = 0x8b51_f9dd;
const MULT_B: u32 = 0x58f3_8ded;
const MIX_MULT_L: u32 = 0xca01_f9dd;
const MIX_MULT_R: u32 = 0x4973_f715;
const XSHIFT: u32 = 16;
const POOL_SIZE: usize = 4;
const PCG_MULT: u128 = 0x2360_ED05_1FC6_5DA4_4385_DF64_9FCC_F645;

fn hashmix(value: u32, hash_const: &mut u32) -> u32 {
    let mut v = value ^ *hash_const;
    *hash_const = hash_const.wrapping_mul(MULT_A);
    v = v.wrapping_mul(*hash_const);
    v ^ (v >> XSHIFT)
}

fn mix(x: u32, y: u32) -> u32 {
    let r = MIX_MULT_L
        .wrapping_mul(x)
        .wrapping_sub(MIX_MULT_R.wrapping_mul(y));
    r ^ (r >> XSHIFT)
}

/// numpy's `SeedSequence(seed).generate_state(n, uint64)`.
fn seed_sequence(seed: u64, n: usize) -> Vec<u64> {
    // The seed as little-endian 32-bit words (0 is one zero word).
    let mut entropy = vec![seed as u32];
    if seed >> 32 != 0 {
        entropy.push((seed >> 32) as u32);
    }
    let mut pool = [0u32; POOL_SIZE];
    let mut hash_const = INIT_A;
    for (i, p) in pool.iter_mut().enumerate() {
        *p = hashmix(entropy.get(i).copied().unwrap_or(0), &mut hash_const);
    }
    for src in 0..POOL_SIZE {
        for dst in 0..POOL_SIZE {
            if src != dst {
                let h = hashmix(pool[src], &mut hash_const);
                pool[dst] = mix(pool[dst], h);
            }
        }
    }
    for &e in entropy.iter().skip(POOL_SIZE) {
        for p in pool.iter_mut() {
            let h = hashmix(e, &mut hash_const);
            *p = mix(*p, h);
        }
    }
    let mut hash_const = INIT_B;
    let words: Vec<u32> = (0..2 * n)
        .map(|i| {
            let mut v = pool[i % POOL_SIZE] ^ hash_const;
            hash_const = hash_const.wrapping_mul(MULT_B);
            v = v.wrapping_mul(hash_const);
            v ^ (v >> XSHIFT)
        })
        .collect();
    words
        .chunks(2)
        .map(|w| u64::from(w[0]) | (u64::from(w[1]) << 32))
        .collect()
}

/// `numpy.random.default_rng(seed)`.
#[derive(Clone, Debug)]
pub struct NumpyRng {
    state: u128,
    inc: u128,
}

impl NumpyRng {
    /// The generator `numpy.random.default_rng(seed)` makes.
    pub fn new(seed: u64) -> NumpyRng {
        let v = seed_sequence(seed, 4);
        let init_state = (u128::from(v[0]) << 64) | u128::from(v[1]);
        let init_seq = (u128::from(v[2]) << 64) | u128::from(v[3]);
        let mut r = NumpyRng {
            state: 0,
            inc: (init_seq << 1) | 1,
        };
        r.step();
        r.state = r.state.wrapping_add(init_state);
        r.step();
        r
    }

    fn step(&mut self) {
        self.state = self.state.wrapping_mul(PCG_MULT).wrapping_add(self.inc);
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.step();
        let s = self.state;
        let x = ((s >> 64) as u64) ^ (s as u64);
        x.rotate_right((s >> 122) as u32)
    }

    /// A double in `[0, 1)`, as numpy makes it.
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / 9_007_199_254_740_992.0)
    }

    /// `rng.uniform(low, high)` for one value.
    pub fn uniform(&mut self, low: f64, high: f64) -> f64 {
        low + (high - low) * self.next_f64()
    }
}

#[cfg(test)]
mod test {
    use super::*;

    /// SCENE.md § 7: the candidate rule and the first candidates of seeds 0 and 1.
    fn candidates(seed: u64, n: usize) -> Vec<(f64, f64)> {
        let mut r = NumpyRng::new(seed);
        let mut out = Vec::new();
        while out.len() < n {
            let x = r.uniform(1.2475, 1.8225);
            let y = r.uniform(0.30, 1.10);
            if (x - 0.55).powi(2) + (y - 0.70).powi(2) <= 1.05 * 1.05 {
                out.push((x, y));
            }
        }
        out
    }

    #[test]
    // The URDF's limits are these decimals, not π/6.
    #[allow(clippy::approx_constant)]
    fn the_ik_starts_are_numpys() {
        // SCENE.md § 9.3: right arm, start 1, with the URDF's limits (the file's table
        // rounds them to 4 decimals).
        let limits = [
            (-2.285_398_163_4, 0.714_601_836_603),
            (-0.5236, 1.3963),
            (-3.9, 0.8),
            (-2.321_3, 0.0),
        ];
        let want = [-0.749933, 1.301195, -3.22245, -0.1192];
        let mut r = NumpyRng::new(1);
        for ((lo, hi), w) in limits.iter().zip(want) {
            let v = r.uniform(*lo, *hi);
            assert!((v - w).abs() < 1e-6, "{v} vs {w}");
        }
    }

    #[test]
    fn the_candidates_are_numpys() {
        let seed0 = [
            (1.271060, 0.313222),
            (1.419834, 0.638150),
            (1.263784, 0.399427),
            (1.325180, 0.877191),
            (1.549579, 0.548194),
            (1.526855, 1.011590),
            (1.576130, 0.557496),
            (1.589223, 0.570329),
            (1.472681, 1.012219),
            (1.378116, 0.798550),
        ];
        for (got, want) in candidates(0, 10).iter().zip(seed0) {
            assert!(
                (got.0 - want.0).abs() < 1e-6 && (got.1 - want.1).abs() < 1e-6,
                "{got:?} vs {want:?}"
            );
        }
        let seed1 = [
            (1.330392, 1.058920),
            (1.426803, 0.638661),
            (1.437096, 0.930743),
        ];
        for (got, want) in candidates(1, 3).iter().zip(seed1) {
            assert!(
                (got.0 - want.0).abs() < 1e-6 && (got.1 - want.1).abs() < 1e-6,
                "{got:?} vs {want:?}"
            );
        }
    }
}
