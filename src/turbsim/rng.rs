//! Random numbers for the phases: RANLUX as TurbSim uses it, and a fast generator otherwise.
//!
//! RANLUX (Lüscher 1994, James' Fortran 90 version in TurbSim's `Ran_Lux_Mod`) is a
//! subtract-with-borrow generator on 24-bit fractions with luxury-level skipping. Its state and
//! output are exact multiples of 2^-24 in single precision, so this port in `f32` produces the
//! very numbers TurbSim's does. TurbSim's copy has one quirk kept here: the small-number fix
//! (`x < 2^-12 => x + 2^-24 * seed(J24)`) uses the seed value taken once at the start of each
//! `RanLux` call, not the current one.
//!
//! For TurbSim's "intrinsic" generator (RandSeed2 an integer, the Fortran compiler's
//! `RANDOM_NUMBER`, which differs between compilers and cannot be reproduced) and for
//! "RNSNLW", [`FastRng`] is used: xoshiro256++ (Blackman and Vigna 2019) seeded from both seeds
//! through SplitMix64; uniform numbers in [0, 1) with 53 random bits.

const NSEEDS: usize = 25;
const NDSKIP: [usize; 5] = [0, 24, 73, 199, 365];
const IGIGA: i64 = 1_000_000_000;
const ICONS: i64 = 2_147_483_563;
const ITWO24: i64 = 1 << 24;

/// TurbSim's RANLUX (`RLuxGo` to start, `RanLux` to draw, `RLuxAt` for the counters).
#[derive(Debug, Clone)]
pub struct Ranlux {
    /// seeds(1..=24) as in Fortran; index 0 unused.
    seeds: [f32; NSEEDS],
    next: [usize; NSEEDS],
    i24: usize,
    j24: usize,
    in24: usize,
    kount: i64,
    mkount: i64,
    nskip: usize,
    carry: f32,
    two_m24: f32,
    two_m12: f32,
    /// The luxury level and the initial seed (for the summary).
    pub lux: usize,
    pub seed: i64,
}

impl Ranlux {
    /// `RLuxGo(lux, seed, 0, 0)`: luxury level `lux` (0-4), seed > 0 (0 picks the default).
    pub fn new(lux: usize, seed: i64) -> Ranlux {
        let lux = lux.min(4);
        let mut jseed: i64 = if seed > 0 { seed } else { 314_159_265 };
        let inseed = jseed;
        let mut two_m24: f32 = 1.0;
        let mut seeds = [0f32; NSEEDS];
        for s in seeds.iter_mut().skip(1) {
            two_m24 *= 0.5;
            let k = jseed / 53668;
            jseed = 40014 * (jseed - k * 53668) - k * 12211;
            if jseed < 0 {
                jseed += ICONS;
            }
            *s = (jseed % ITWO24) as f32;
        }
        // Seeds = Real(ISeeds) * TwoM24, with the final TwoM24 = 2^-24.
        for s in seeds.iter_mut().skip(1) {
            *s *= two_m24;
        }
        // Next(1..24) = (24, 1, 2, ..., 23)
        let mut next = [0usize; NSEEDS];
        next[1] = NSEEDS - 1;
        for (i, n) in next.iter_mut().enumerate().skip(2) {
            *n = i - 1;
        }
        let carry = if seeds[NSEEDS - 1] == 0.0 { two_m24 } else { 0.0 };
        Ranlux {
            seeds,
            next,
            i24: NSEEDS - 1,
            j24: 10,
            in24: 0,
            kount: 0,
            mkount: 0,
            nskip: NDSKIP[lux],
            carry,
            two_m24,
            two_m12: two_m24 * 4096.0,
            lux,
            seed: inseed,
        }
    }

    fn rcarry(&mut self, n: usize) -> f32 {
        let mut uni = 0.0f32;
        for _ in 0..n {
            uni = self.seeds[self.j24] - self.seeds[self.i24] - self.carry;
            if uni < 0.0 {
                uni += 1.0;
                self.carry = self.two_m24;
            } else {
                self.carry = 0.0;
            }
            self.seeds[self.i24] = uni;
            self.i24 = self.next[self.i24];
            self.j24 = self.next[self.j24];
        }
        uni
    }

    /// One `RanLux(RVec)` call filling `out`.
    pub fn fill(&mut self, out: &mut [f32]) {
        let tmp_seed = self.two_m24 * self.seeds[self.j24];
        let tmp_24 = self.two_m24 * self.two_m24;
        for r in out.iter_mut() {
            let mut v = self.rcarry(1);
            self.in24 += 1;
            if self.in24 == NSEEDS - 1 {
                self.in24 = 0;
                self.kount += self.nskip as i64;
                self.rcarry(self.nskip);
            }
            if v < self.two_m12 {
                v += tmp_seed;
            }
            if v == 0.0 {
                v = tmp_24;
            }
            *r = v;
        }
        self.kount += out.len() as i64;
        if self.kount >= IGIGA {
            self.mkount += 1;
            self.kount -= IGIGA;
        }
    }

    /// `RLuxAt`: the counters K1 (numbers drawn, skips included, modulo 10^9) and K2.
    pub fn counters(&self) -> (i64, i64) {
        (self.kount, self.mkount)
    }
}

/// xoshiro256++ seeded through SplitMix64 from TurbSim's two seeds.
#[derive(Debug, Clone)]
pub struct FastRng {
    s: [u64; 4],
}

impl FastRng {
    pub fn new(seed1: i64, seed2: i64) -> FastRng {
        let mut x = (seed1 as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ (seed2 as u64).rotate_left(32);
        let mut s = [0u64; 4];
        for v in s.iter_mut() {
            x = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = x;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            *v = z ^ (z >> 31);
        }
        FastRng { s }
    }

    pub fn next_u64(&mut self) -> u64 {
        let r = self.s[0].wrapping_add(self.s[3]).rotate_left(23).wrapping_add(self.s[0]);
        let t = self.s[1] << 17;
        self.s[2] ^= self.s[0];
        self.s[3] ^= self.s[1];
        self.s[1] ^= self.s[2];
        self.s[0] ^= self.s[3];
        self.s[2] ^= t;
        self.s[3] = self.s[3].rotate_left(45);
        r
    }

    /// Uniform in [0, 1).
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranlux_counters_match_turbsim_summary() {
        // IECKAI_Large: 3 components x 169 points x 6000 frequencies drawn in one call; TurbSim
        // reports "28265250 K 1" and "0 K 2" as harvested seeds.
        let mut r = Ranlux::new(3, 2318573);
        let mut v = vec![0f32; 3 * 169 * 6000];
        r.fill(&mut v);
        assert_eq!(r.counters(), (28_265_250, 0));
        assert!(v.iter().all(|&x| x > 0.0 && x < 1.0));
        let mean = v.iter().map(|&x| x as f64).sum::<f64>() / v.len() as f64;
        assert!((mean - 0.5).abs() < 1e-3);
    }

    #[test]
    fn ranlux_values_are_24_bit_fractions() {
        let mut r = Ranlux::new(3, 1);
        let mut v = vec![0f32; 1000];
        r.fill(&mut v);
        // Numbers >= 2^-12 are exact multiples of 2^-24.
        for &x in v.iter().filter(|&&x| x >= 1.0 / 4096.0) {
            let k = x as f64 * (1u64 << 24) as f64;
            assert_eq!(k, k.round());
        }
    }

    #[test]
    fn fast_rng_is_uniform_and_seeded() {
        let mut a = FastRng::new(1, 2);
        let mut b = FastRng::new(1, 2);
        let mut c = FastRng::new(1, 3);
        let xa: Vec<f64> = (0..10000).map(|_| a.uniform()).collect();
        let xb: Vec<f64> = (0..10000).map(|_| b.uniform()).collect();
        let xc: Vec<f64> = (0..10).map(|_| c.uniform()).collect();
        assert_eq!(xa, xb);
        assert_ne!(xa[..10], xc[..]);
        let mean = xa.iter().sum::<f64>() / xa.len() as f64;
        assert!((mean - 0.5).abs() < 0.01);
    }
}
