//! A small deterministic mutation fuzzer for the parsers of user input (stable Rust has no
//! cargo-fuzz). Each target takes bytes; [`run`] feeds it a corpus and mutations of it and
//! records panics (caught) and inputs slower than a limit. The regression corpus lives in
//! `tests/fuzz/corpus/<target>/`; `tests/fuzz.rs` runs it with 10⁴ mutations per target and
//! `examples/fuzz.rs` runs 10⁶ (VALIDATION.md).

mod alloc;
mod mutate;
mod targets;

pub use alloc::LimitAlloc;
pub use mutate::Mutator;
pub use targets::{targets, Target};

use std::panic::{self, AssertUnwindSafe};
use std::time::{Duration, Instant};

/// What a fuzzing run found.
#[derive(Debug, Default)]
pub struct Report {
    pub inputs: u64,
    /// Inputs that panicked, with the panic message (the first few).
    pub panics: Vec<(Vec<u8>, String)>,
    pub panic_count: u64,
    /// Inputs slower than the limit (the first few).
    pub slow: Vec<(Vec<u8>, Duration)>,
    pub slowest: Duration,
    pub slowest_input: Vec<u8>,
    pub elapsed: Duration,
}

impl Report {
    pub fn clean(&self) -> bool {
        self.panic_count == 0 && self.slow.is_empty()
    }

    pub fn summary(&self, name: &str) -> String {
        format!(
            "fuzz {name}: {} inputs in {:.1} s, {} panics, {} slower than the limit, slowest {:.2} ms CPU",
            self.inputs,
            self.elapsed.as_secs_f64(),
            self.panic_count,
            self.slow.len(),
            self.slowest.as_secs_f64() * 1e3
        )
    }
}

const KEEP: usize = 5;

/// CPU time of the calling thread: what an input costs, unaffected by other processes taking
/// the cores (wall time on a shared machine flagged 20 ms inputs as 2 s "hangs").
fn thread_cpu_time() -> Duration {
    let mut t = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: clock_gettime writes the timespec it is given.
    unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut t) };
    Duration::new(t.tv_sec as u64, t.tv_nsec as u32)
}

/// Run `target` on every corpus entry, then on `mutations` mutated inputs (deterministic for a
/// seed). An input taking more than `limit` of CPU time counts as a hang.
pub fn run(
    target: &Target,
    corpus: &[Vec<u8>],
    mutations: u64,
    seed: u64,
    limit: Duration,
) -> Report {
    let start = Instant::now();
    let mut report = Report::default();
    let hook = panic::take_hook();
    panic::set_hook(Box::new(|_| {}));
    let once = |input: &[u8], report: &mut Report| {
        let t = thread_cpu_time();
        let outcome = panic::catch_unwind(AssertUnwindSafe(|| (target.run)(input)));
        let took = thread_cpu_time().saturating_sub(t);
        report.inputs += 1;
        if took > report.slowest {
            report.slowest = took;
            report.slowest_input = input.to_vec();
        }
        if let Err(payload) = outcome {
            report.panic_count += 1;
            if report.panics.len() < KEEP {
                let msg = payload
                    .downcast_ref::<String>()
                    .cloned()
                    .or_else(|| payload.downcast_ref::<&str>().map(|s| s.to_string()))
                    .unwrap_or_default();
                report.panics.push((input.to_vec(), msg));
            }
        }
        if took > limit && report.slow.len() < KEEP {
            report.slow.push((input.to_vec(), took));
        }
    };
    for input in corpus {
        once(input, &mut report);
    }
    let mut m = Mutator::new(seed, target.dictionary);
    let seeds: Vec<Vec<u8>> = if corpus.is_empty() {
        vec![Vec::new()]
    } else {
        corpus.to_vec()
    };
    for k in 0..mutations {
        let input = m.mutate(&seeds[(k as usize) % seeds.len()], &seeds);
        once(&input, &mut report);
    }
    panic::set_hook(hook);
    report.elapsed = start.elapsed();
    report
}

/// The corpus files of a target under `dir` (sorted by name, so runs are reproducible).
pub fn corpus(dir: &std::path::Path) -> std::io::Result<Vec<Vec<u8>>> {
    let mut paths: Vec<_> = std::fs::read_dir(dir)?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_file())
        .collect();
    paths.sort();
    paths.iter().map(std::fs::read).collect()
}
