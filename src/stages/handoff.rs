//! Files passed from the voxelize stage to the simulate stage: simulate starts from the
//! voxelize stage's `particles.bin` when that stage's last run is complete and had the inputs
//! of the current case; otherwise it rebuilds the (identical, deterministic) particles.

use super::{recorded_hash, stage_dir};
use crate::config::model::Case;
use crate::io::particles_file;
use crate::particles::{FluidSet, WallSet};
use crate::scenario::SetupError;
use std::path::{Path, PathBuf};

/// The particle file in the voxelize stage's folder.
pub const PARTICLES: &str = "particles.bin";

/// The voxelize stage's input hash: the resolved case and the code version.
pub fn voxelize_hash(case: &Case) -> u64 {
    // The post settings change nothing the simulation makes.
    let case = Case {
        post: None,
        ..case.clone()
    };
    super::fnv1a(format!("{case:?}{}", env!("CARGO_PKG_VERSION")).as_bytes())
}

/// Where the simulate stage's particles come from.
#[derive(Debug, Clone)]
pub enum Source {
    /// Build them from the case, and why the particle file is not used.
    Rebuild(String),
    /// The voxelize stage's particle file, read whole (decoded by the simulate stage).
    File { path: PathBuf, bytes: Vec<u8> },
}

impl Source {
    /// The voxelize stage's particle file for `case` under `out_root`, if it is usable.
    pub fn find(case: &Case, out_root: &Path) -> Result<Self, SetupError> {
        let dir = stage_dir(out_root, &case.name, "voxelize");
        let path = dir.join(PARTICLES);
        let why = match recorded_hash(&dir) {
            None => format!("{} holds no complete voxelize run", dir.display()),
            Some(h) if h != voxelize_hash(case) => format!(
                "{} was voxelized from other inputs (case or code version)",
                dir.display()
            ),
            Some(_) => match std::fs::read(&path) {
                Ok(bytes) => return Ok(Source::File { path, bytes }),
                Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                    format!("{} is missing", path.display())
                }
                Err(e) => {
                    return Err(SetupError {
                        file: path.display().to_string(),
                        message: format!("cannot read: {e}"),
                    })
                }
            },
        };
        Ok(Source::Rebuild(why))
    }

    /// The particle file's stored checksum (its last 8 bytes), part of the simulate stage's
    /// input hash when the file is used.
    pub fn checksum(&self) -> Option<u64> {
        match self {
            Source::Rebuild(_) => None,
            Source::File { bytes, .. } => {
                let tail = bytes.get(bytes.len().saturating_sub(8)..)?;
                Some(u64::from_le_bytes(tail.try_into().ok()?))
            }
        }
    }

    /// The particle sets of the file; None to rebuild. A corrupt file is an error naming it.
    pub fn sets<const D: usize>(&self) -> Result<Option<(FluidSet<D>, WallSet<D>)>, SetupError> {
        match self {
            Source::Rebuild(_) => Ok(None),
            Source::File { path, bytes } => {
                particles_file::decode::<D>(bytes)
                    .map(Some)
                    .map_err(|message| SetupError {
                        file: path.display().to_string(),
                        message,
                    })
            }
        }
    }

    /// What `-v` says about the choice.
    pub fn describe(&self) -> String {
        match self {
            Source::Rebuild(why) => {
                format!("simulate: rebuilding the particles from the case: {why}")
            }
            Source::File { path, .. } => {
                format!(
                    "simulate: starting from the voxelize stage's {}",
                    path.display()
                )
            }
        }
    }
}
