//! Byte-level mutations (flips, interesting values, inserted dictionary tokens, deleted,
//! duplicated and spliced ranges), driven by a seeded xorshift generator.

/// Inputs never grow past this many bytes.
pub const MAX_LEN: usize = 1 << 16;

pub struct Mutator {
    state: u64,
    dictionary: &'static [&'static str],
}

const INTERESTING: [u8; 8] = [0, 1, 0x7f, 0x80, 0xff, b'\n', b' ', b'9'];

impl Mutator {
    pub fn new(seed: u64, dictionary: &'static [&'static str]) -> Self {
        Mutator {
            state: seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1,
            dictionary,
        }
    }

    /// xorshift64*.
    pub fn next_u64(&mut self) -> u64 {
        let mut x = self.state;
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        self.state = x;
        x.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }

    fn below(&mut self, n: usize) -> usize {
        if n == 0 {
            0
        } else {
            (self.next_u64() % n as u64) as usize
        }
    }

    /// One to four stacked mutations of `base`; `others` are spliced from.
    pub fn mutate(&mut self, base: &[u8], others: &[Vec<u8>]) -> Vec<u8> {
        let mut v = base.to_vec();
        for _ in 0..1 + self.below(4) {
            self.once(&mut v, others);
        }
        v.truncate(MAX_LEN);
        v
    }

    fn once(&mut self, v: &mut Vec<u8>, others: &[Vec<u8>]) {
        let at = self.below(v.len() + 1);
        match self.below(9) {
            0 if !v.is_empty() => {
                let i = self.below(v.len());
                v[i] ^= 1 << self.below(8);
            }
            1 if !v.is_empty() => {
                let i = self.below(v.len());
                v[i] = INTERESTING[self.below(INTERESTING.len())];
            }
            2 if !v.is_empty() => {
                let i = self.below(v.len());
                v[i] = self.next_u64() as u8;
            }
            3 if !self.dictionary.is_empty() => {
                let token = self.dictionary[self.below(self.dictionary.len())];
                v.splice(at..at, token.bytes());
            }
            4 => {
                let n = self.below(v.len() - at + 1).min(64);
                v.drain(at..at + n);
            }
            5 => {
                let n = self.below(v.len() - at + 1).min(256);
                let copy = v[at..at + n].to_vec();
                v.splice(at..at, copy);
            }
            6 => v.truncate(at),
            7 if !others.is_empty() => {
                let o = &others[self.below(others.len())];
                let from = self.below(o.len() + 1);
                let n = self.below(o.len() - from + 1).min(512);
                v.splice(at..at, o[from..from + n].iter().copied());
            }
            _ if v.len() >= 8 => {
                // Overwrite an aligned little-endian word with an extreme value (lengths, counts).
                let i = self.below(v.len() - 7);
                let word: u64 = match self.below(4) {
                    0 => u64::MAX,
                    1 => 0,
                    2 => 1 << self.below(64),
                    _ => self.next_u64(),
                };
                v[i..i + 8].copy_from_slice(&word.to_le_bytes());
            }
            _ => v.push(self.next_u64() as u8),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn deterministic_for_a_seed_and_bounded() {
        let base = b"version: 1\ncase: x\n".to_vec();
        let run = |seed| {
            let mut m = Mutator::new(seed, &["[", "&a"]);
            (0..200)
                .map(|_| m.mutate(&base, std::slice::from_ref(&base)))
                .collect::<Vec<_>>()
        };
        assert_eq!(run(7), run(7));
        assert_ne!(run(7), run(8));
        assert!(run(7).iter().all(|v| v.len() <= MAX_LEN));
        assert!(run(7).iter().any(|v| *v != base));
    }
}
