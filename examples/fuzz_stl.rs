//! `cargo run --release --example fuzz_stl -- [INPUTS] [SEED]`: feeds INPUTS (default 10⁶)
//! random and mutated STL files to the loader; a panic is a bug.

#[path = "../tests/common/stl_fuzz.rs"]
mod stl_fuzz;

fn main() {
    let mut args = std::env::args().skip(1);
    let inputs = args
        .next()
        .and_then(|a| a.parse().ok())
        .unwrap_or(1_000_000);
    let seed = args
        .next()
        .and_then(|a| a.parse().ok())
        .unwrap_or(0x9E37_79B9_7F4A_7C15);
    let (ok, errors) = stl_fuzz::fuzz(inputs, seed);
    println!("{inputs} inputs: {ok} loaded, {errors} rejected, no panic");
}
