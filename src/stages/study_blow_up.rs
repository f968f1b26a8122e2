//! A sweep point whose run blew up (a CFL number past the stable limit is a result, not a
//! failure of the study): `<point>/blow_up.json` records the step, time and message with the
//! simulate stage's input hash, so a rerun with the same inputs reports it without running the
//! point again, and the particle count is read from the frames the run wrote before it stopped.

use crate::io::{read_vtu, write_atomic, IoError};
use std::path::Path;

pub const BLOW_UP_JSON: &str = "blow_up.json";

/// What a run that blew up left: where it stopped, after how long, and why.
#[derive(Debug, Clone, PartialEq)]
pub struct BlowUp {
    pub step: u64,
    pub time: f64,
    pub wall_s: f64,
    pub particles: u64,
    pub message: String,
}

/// The record in `point`, if it was written for the simulate stage with input hash `hash`.
pub fn recorded(point: &Path, hash: u64) -> Option<BlowUp> {
    let text = std::fs::read_to_string(point.join(BLOW_UP_JSON)).ok()?;
    let v: serde_json::Value = serde_json::from_str(&text).ok()?;
    if u64::from_str_radix(v["input_hash"].as_str()?, 16).ok()? != hash {
        return None;
    }
    Some(BlowUp {
        step: v["step"].as_u64()?,
        time: v["time"].as_f64()?,
        wall_s: v["wall_seconds"].as_f64()?,
        particles: v["particles"].as_u64()?,
        message: v["message"].as_str()?.to_owned(),
    })
}

/// Record a blow-up of the simulate stage with input hash `hash` in `point`.
pub fn record(point: &Path, hash: u64, b: &BlowUp) -> Result<(), IoError> {
    let v = serde_json::json!({
        "input_hash": format!("{hash:016x}"),
        "step": b.step, "time": b.time, "wall_seconds": b.wall_s,
        "particles": b.particles, "message": b.message,
    });
    write_atomic(
        &point.join(BLOW_UP_JSON),
        serde_json::to_string_pretty(&v)
            .unwrap_or_default()
            .as_bytes(),
    )
}

/// Remove a stale record (the point has since run to the end).
pub fn clear(point: &Path) -> Result<(), IoError> {
    let path = point.join(BLOW_UP_JSON);
    match std::fs::remove_file(&path) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => {
            Err(IoError::Write { path, source: e })
        }
        _ => Ok(()),
    }
}

/// Fluid and wall particles of a simulate stage that stopped: its first frame and walls.vtu.
pub fn particles(sim_dir: &Path) -> Result<u64, IoError> {
    let fluid = read_vtu(&sim_dir.join(super::outputs::frame_name(0)))?
        .points
        .len();
    let walls = read_vtu(&sim_dir.join("walls.vtu"))?.points.len();
    Ok((fluid + walls) as u64)
}
