//! `washout check`'s cost estimate against the measured run (issue 8: within 2× on particles,
//! steps and memory), on the fast cases: the still tank (water at rest, Δt at its maximum)
//! and the dam break at d₀ = 0.04 (a free face 2 m tall, Δt from the free-fall speed). The
//! wall time is estimated too but not asserted here — speed is measured in benchmarks, not in
//! timed tests; VALIDATION.md ("Cost estimate") compares it for every case.

mod common;

use std::process::Command;

struct Estimate {
    particles: f64,
    steps: f64,
    memory_mb: f64,
}

fn number_after(text: &str, key: &str) -> f64 {
    let rest = text
        .split(key)
        .nth(1)
        .unwrap_or_else(|| panic!("no `{key}` in {text}"));
    let word: String = rest
        .trim_start()
        .chars()
        .take_while(|c| c.is_ascii_digit() || *c == '.')
        .collect();
    word.parse()
        .unwrap_or_else(|_| panic!("no number after `{key}` in {text}"))
}

fn number_before(text: &str, key: &str) -> f64 {
    let head = text
        .split(key)
        .next()
        .filter(|h| h.len() < text.len())
        .unwrap_or_else(|| panic!("no `{key}` in {text}"));
    let word = head.rsplit(' ').next().unwrap_or_default();
    word.parse()
        .unwrap_or_else(|_| panic!("no number before `{key}` in {text}"))
}

fn run(args: &[&str]) -> String {
    let out = Command::new(common::exe()).args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

fn check(case: &str, sets: &[String]) -> Estimate {
    let mut args = vec![
        "--threads".to_string(),
        "2".to_string(),
        "check".to_string(),
        case.to_string(),
    ];
    for s in sets {
        args.extend(["--set".to_string(), s.clone()]);
    }
    let text = run(&args.iter().map(String::as_str).collect::<Vec<_>>());
    Estimate {
        particles: number_after(&text, "particles:") + number_after(&text, "fluid +"),
        steps: number_after(&text, "→ about"),
        memory_mb: number_before(&text, " MB of memory"),
    }
}

fn within_2x(what: &str, estimate: f64, measured: f64) {
    let ratio = estimate / measured;
    eprintln!("{what}: estimated {estimate}, measured {measured} (ratio {ratio:.2})");
    assert!((0.5..=2.0).contains(&ratio), "{what}: ratio {ratio}");
}

fn compare(tag: &str, case: &str, sets: &[&str]) {
    let case = common::root().join("cases").join(case);
    let case = case.to_str().unwrap();
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    let est = check(case, &sets);
    let dir = common::temp_dir(tag);
    let mut args = vec!["--threads", "2", "-q", "--out", dir.to_str().unwrap()];
    args.extend(["simulate", case]);
    for s in &sets {
        args.extend(["--set", s]);
    }
    run(&args);
    let stage = std::fs::read_dir(&dir)
        .unwrap()
        .next()
        .unwrap()
        .unwrap()
        .path();
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(stage.join("simulate/stage.json")).unwrap())
            .unwrap();
    let r = &json["run"];
    let particles = r["fluid_particles"].as_f64().unwrap() + r["wall_particles"].as_f64().unwrap();
    assert_eq!(est.particles, particles, "particles");
    within_2x(
        &format!("{tag} steps"),
        est.steps,
        r["steps"].as_f64().unwrap(),
    );
    within_2x(
        &format!("{tag} memory MB"),
        est.memory_mb,
        r["peak_memory_mb"].as_f64().unwrap(),
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn still_tank_estimate_within_2x() {
    compare(
        "cost-still",
        "hydrostatic_2d.yaml",
        &["simulate.end_time=2"],
    );
}

#[test]
fn dam_break_estimate_within_2x() {
    compare("cost-dam", "dam_break_2d.yaml", &["resolution.d0=0.04"]);
}
