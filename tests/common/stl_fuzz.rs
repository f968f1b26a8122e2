//! Deterministic STL fuzzing: random bytes, truncations and byte mutations of valid files fed
//! to the loader and the checks. Used by tests/mesh_errors.rs (10⁴ inputs) and
//! `cargo run --release --example fuzz_stl -- 1000000` (10⁶).

use std::path::Path;
use washout::geometry::{generate, stl, MeshSolid};

fn cube() -> stl::RawMesh {
    generate::cuboid([0.0; 3], [1.0, 1.0, 1.0])
}

/// xorshift64* (Vigna 2016): a deterministic byte source for the fuzz test.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

/// Random and mutated STL inputs; shared with examples/fuzz_stl.rs.
pub fn fuzz(inputs: usize, seed: u64) -> (usize, usize) {
    let seeds = [
        stl::to_binary(&cube()),
        stl::to_ascii(&cube(), "cube"),
        stl::to_binary(&generate::girder_trapezoid_model()),
    ];
    let mut rng = Rng(seed);
    let (mut ok, mut errors) = (0, 0);
    for _ in 0..inputs {
        let mut bytes = seeds[rng.below(seeds.len())].clone();
        match rng.below(4) {
            0 => bytes = (0..rng.below(400)).map(|_| rng.next() as u8).collect(),
            1 => bytes.truncate(rng.below(bytes.len() + 1)),
            _ => {
                for _ in 0..1 + rng.below(8) {
                    let i = rng.below(bytes.len());
                    bytes[i] = rng.next() as u8;
                }
            }
        }
        let loaded = stl::parse(&bytes).and_then(|m| {
            MeshSolid::from_mesh(m, Path::new("fuzz.stl"), "m").map_err(|e| e.to_string())
        });
        match loaded {
            Ok(_) => ok += 1,
            Err(_) => errors += 1,
        }
    }
    (ok, errors)
}
