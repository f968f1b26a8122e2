//! Long fuzzing runs of the parsers of user input (issue #2):
//!
//! `cargo run --release --example fuzz -- [TARGET|all] [ITERATIONS] [SEED]`
//!
//! Runs the corpus of `tests/fuzz/corpus/<target>/` and ITERATIONS mutations (default 10⁶),
//! prints what it found, writes any panicking or slow input to `tests/fuzz/found/<target>/`
//! (move it into the corpus once fixed) and exits 1 if there was any. With
//! `WASHOUT_FUZZ_SLOWEST=DIR` the slowest input of each target is written to DIR. Single allocations above
//! 256 MiB are refused, which aborts the run with the size.

use std::path::Path;
use std::time::Duration;
use washout::fuzz;

#[global_allocator]
static ALLOC: fuzz::LimitAlloc = fuzz::LimitAlloc::new(256 << 20);

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let which = args.first().map_or("all", String::as_str);
    let iterations: u64 = args
        .get(1)
        .map_or(1_000_000, |s| s.parse().expect("ITERATIONS"));
    let seed: u64 = args.get(2).map_or(1, |s| s.parse().expect("SEED"));
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fuzz");
    let targets: Vec<_> = fuzz::targets()
        .into_iter()
        .filter(|t| which == "all" || t.name == which)
        .collect();
    if targets.is_empty() {
        let names: Vec<_> = fuzz::targets().iter().map(|t| t.name).collect();
        eprintln!("unknown target {which}; expected all or one of {names:?}");
        std::process::exit(2);
    }
    let mut clean = true;
    for t in &targets {
        let corpus = fuzz::corpus(&root.join("corpus").join(t.name)).expect("corpus folder");
        let report = fuzz::run(t, &corpus, iterations, seed, Duration::from_secs(1));
        println!("{}", report.summary(t.name));
        let found = root.join("found").join(t.name);
        let inputs = report.panics.iter().map(|(i, m)| (i, m.clone()));
        let slow = report.slow.iter().map(|(i, d)| (i, format!("{d:?}")));
        for (k, (input, why)) in inputs.chain(slow).enumerate() {
            std::fs::create_dir_all(&found).expect("found folder");
            let path = found.join(format!("seed{seed}-{k}"));
            std::fs::write(&path, input).expect("write finding");
            println!("  {why}: {}", path.display());
        }
        if let Some(dir) = std::env::var_os("WASHOUT_FUZZ_SLOWEST") {
            let path = Path::new(&dir).join(format!("{}-slowest", t.name));
            std::fs::write(&path, &report.slowest_input).expect("write slowest input");
            println!("  slowest input: {}", path.display());
        }
        clean &= report.clean();
    }
    std::process::exit(if clean { 0 } else { 1 });
}
