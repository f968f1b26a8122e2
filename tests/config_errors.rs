//! Every `tests/data/config/bad/*.yaml` must fail to load with the message in its sibling
//! `*.expected` file: the whole Display string, or a part of it that names the line and path.

use std::fs;
use std::path::{Path, PathBuf};
use washout::config::load_case;

fn bad_cases() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/config/bad");
    let mut files: Vec<PathBuf> = fs::read_dir(&dir)
        .expect("bad fixtures folder")
        .map(|entry| entry.expect("directory entry").path())
        .filter(|path| path.extension().is_some_and(|ext| ext == "yaml"))
        .collect();
    files.sort();
    files
}

/// Paths in messages are shown relative to the crate root, as a user would type them.
fn relative(path: &Path) -> PathBuf {
    path.strip_prefix(env!("CARGO_MANIFEST_DIR"))
        .expect("fixture inside the crate")
        .to_path_buf()
}

#[test]
fn every_bad_fixture_fails_with_its_expected_message() {
    let cases = bad_cases();
    assert!(cases.len() >= 13, "expected the full set of bad fixtures");
    let mut failures = Vec::new();
    for path in &cases {
        let expected_path = path.with_extension("expected");
        let expected = fs::read_to_string(&expected_path)
            .unwrap_or_else(|e| panic!("{}: {e}", expected_path.display()));
        let expected = expected.trim_end_matches('\n');
        match load_case(&relative(path), &[]) {
            Ok(_) => failures.push(format!("{}: loaded, expected an error", path.display())),
            Err(error) => {
                let message = error.to_string();
                if !message.contains(expected) {
                    failures.push(format!(
                        "{}:\n  expected: {expected}\n  actual:   {message}",
                        path.display()
                    ));
                }
                if message.contains('\n') {
                    failures.push(format!("{}: message is not one line", path.display()));
                }
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn missing_file_names_the_path_and_os_error() {
    let error = load_case(Path::new("tests/data/config/none.yaml"), &[]).unwrap_err();
    let message = error.to_string();
    assert!(
        message.starts_with("tests/data/config/none.yaml: cannot read: "),
        "{message}"
    );
    assert!(message.contains("os error"), "{message}");
}
