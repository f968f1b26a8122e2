//! The fuzz regression suite (issue #2): every target's corpus in `tests/fuzz/corpus/<target>/`
//! plus 10⁴ deterministic mutations of it, with no panic, no input slower than 2 s and no single
//! allocation above 256 MiB (the allocator refuses it, which aborts this test binary). The
//! 10⁶-input runs are `cargo run --release --example fuzz` (VALIDATION.md).

use std::path::Path;
use std::time::Duration;
use washout::fuzz;

#[global_allocator]
static ALLOC: fuzz::LimitAlloc = fuzz::LimitAlloc::new(256 << 20);

const MUTATIONS: u64 = 10_000;

#[test]
fn corpus_and_mutations_of_every_target() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fuzz/corpus");
    let mut failures = Vec::new();
    for target in fuzz::targets() {
        let corpus = fuzz::corpus(&root.join(target.name))
            .unwrap_or_else(|e| panic!("corpus of {}: {e}", target.name));
        assert!(!corpus.is_empty(), "no corpus for {}", target.name);
        let report = fuzz::run(&target, &corpus, MUTATIONS, 1, Duration::from_secs(2));
        println!("{}", report.summary(target.name));
        assert_eq!(report.inputs, corpus.len() as u64 + MUTATIONS);
        for (input, msg) in &report.panics {
            failures.push(format!(
                "{}: panic {msg:?} on {} bytes starting {:?}",
                target.name,
                input.len(),
                String::from_utf8_lossy(&input[..input.len().min(80)])
            ));
        }
        for (input, took) in &report.slow {
            failures.push(format!(
                "{}: {took:?} on {} bytes",
                target.name,
                input.len()
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn a_panicking_target_is_caught_and_reported() {
    let target = fuzz::Target {
        name: "panics_on_x",
        run: |b| assert!(!b.contains(&b'x'), "found an x"),
        dictionary: &["x"],
    };
    let report = fuzz::run(&target, &[b"abc".to_vec()], 500, 3, Duration::from_secs(2));
    assert!(report.panic_count > 0, "{}", report.summary("panics_on_x"));
    assert!(!report.clean());
    assert_eq!(report.panics[0].1, "found an x");
}
