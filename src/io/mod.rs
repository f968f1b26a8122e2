//! Output files: VTU point clouds, the ParaView collection that indexes them, CSV time series,
//! checkpoints.
//! Every writer replaces its file atomically (see [`atomic`]), so a crash or a full disk never
//! leaves a torn file behind, and a previous version survives a failed write.

pub mod atomic;
pub mod binary;
pub mod checkpoint;
pub mod csv;
pub mod particles_file;
pub mod pvd;
pub mod state_codec;
pub mod text_csv;
pub mod vtp;
pub mod vtu;

#[cfg(test)]
mod test_dir;

pub use atomic::{write_atomic, write_atomic_with, IoError};
pub use csv::{parse_csv, read_csv, CsvTable};
pub use pvd::{read_pvd, PvdCollection};
pub use text_csv::{number, parse_text_csv, text_csv};
pub use vtp::write_vtp;
pub use vtu::{read_vtu, write_vtu};
