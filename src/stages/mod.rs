//! Pipeline stages: one `run()` per stage, files passed between stages through
//! `outputs/<case>/<stage>/`, and a stage skipped when the hash of its inputs (the resolved
//! configuration and the code version) matches the one its last complete run recorded.
//! This is the only code that knows the file names in outputs/.

mod body_rows;
pub mod handoff;
pub(crate) mod outputs;
pub mod post;
pub mod post_rows;
pub mod report;
pub mod report_motion;
pub mod report_sections;
pub(crate) mod restart;
pub mod simulate;
pub mod study;
pub mod study_blow_up;
pub mod study_plot;
pub mod study_quantities;
pub mod study_recommendation;
pub mod voxelize;

use std::path::{Path, PathBuf};

/// Where a stage of a case writes.
pub fn stage_dir(out_root: &Path, case: &str, stage: &str) -> PathBuf {
    out_root.join(case).join(stage)
}

pub use crate::io::binary::fnv1a;

const MARKER: &str = "stage.json";

/// The input hash recorded by the stage's last complete run, if any.
pub fn recorded_hash(dir: &Path) -> Option<u64> {
    let text = std::fs::read_to_string(dir.join(MARKER)).ok()?;
    let v: serde_json::Value = serde_json::from_str(&text).ok()?;
    if v.get("complete")?.as_bool()? {
        u64::from_str_radix(v.get("input_hash")?.as_str()?, 16).ok()
    } else {
        None
    }
}

/// Mark the stage incomplete before it starts, so an interrupted run is redone. Creates
/// nothing: the stage makes its folder only once its set-up has succeeded.
pub fn mark_started(dir: &Path) -> std::io::Result<()> {
    match std::fs::remove_file(dir.join(MARKER)) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => Err(e),
        _ => Ok(()),
    }
}

/// Make the stage folder and remove the files a previous run left that this run may not
/// rewrite (frames beyond its own last one), so that the folder holds one run only.
pub fn prepare(dir: &Path, stale: impl Fn(&str) -> bool) -> Result<(), crate::io::IoError> {
    let err = |source| crate::io::IoError::Write {
        path: dir.to_path_buf(),
        source,
    };
    std::fs::create_dir_all(dir).map_err(err)?;
    for entry in std::fs::read_dir(dir).map_err(err)? {
        let path = entry.map_err(err)?.path();
        if path
            .file_name()
            .and_then(|n| n.to_str())
            .is_some_and(&stale)
        {
            std::fs::remove_file(&path)
                .map_err(|source| crate::io::IoError::Write { path, source })?;
        }
    }
    Ok(())
}

/// Record a complete run with its input hash.
pub fn mark_complete(
    dir: &Path,
    hash: u64,
    extra: serde_json::Value,
) -> Result<(), crate::io::IoError> {
    let v = serde_json::json!({
        "complete": true,
        "input_hash": format!("{hash:016x}"),
        "code_version": env!("CARGO_PKG_VERSION"),
        "run": extra,
    });
    crate::io::write_atomic(
        &dir.join(MARKER),
        serde_json::to_string_pretty(&v)
            .unwrap_or_default()
            .as_bytes(),
    )
}
