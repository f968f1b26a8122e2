//! Checkpoint files: a versioned, checksummed container around an opaque payload (the
//! simulation state and the driver's counters, see `stages::progress`), kept in two slots.
//!
//! Layout, little-endian: magic `WASHCKPT`, format version (u32), code version (length-prefixed
//! string), dimension (u32), input hash of the run (u64), thread count (u32), payload length
//! (u64), payload, FNV-1a 64 checksum of every preceding byte (u64). The magic, format and code
//! version come first and never move, so a file of another version is named as such before its
//! length or checksum are looked at.
//!
//! Slots: a new checkpoint is written whole to `checkpoint.next.bin` (temporary file, fsync,
//! rename), then `checkpoint.bin` is renamed to `checkpoint.prev.bin` and the new one to
//! `checkpoint.bin`. At every instant at least one whole checkpoint exists under one of the
//! three names, and [`SLOTS`] lists them newest first.

use super::atomic::{write_atomic, IoError};
use super::binary::{fnv1a, Reader, Writer};
use std::path::{Path, PathBuf};

pub const MAGIC: &[u8; 8] = b"WASHCKPT";
/// Bumped whenever the payload layout changes.
pub const FORMAT_VERSION: u32 = 8;
pub const CODE_VERSION: &str = env!("CARGO_PKG_VERSION");

/// Slot file names in a stage folder, newest first.
pub const SLOTS: [&str; 3] = [
    "checkpoint.next.bin",
    "checkpoint.bin",
    "checkpoint.prev.bin",
];

/// What identifies the run a checkpoint belongs to.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Header {
    pub code_version: String,
    pub dimension: u32,
    /// Hash of the resolved case, the code version and the thread count (the stage's hash).
    pub input_hash: u64,
    pub threads: u32,
}

impl Header {
    /// The header this build writes for a run.
    pub fn current(dimension: usize, input_hash: u64, threads: usize) -> Self {
        Header {
            code_version: CODE_VERSION.to_owned(),
            dimension: dimension as u32,
            input_hash,
            threads: threads as u32,
        }
    }
}

/// Why a checkpoint file cannot be used. Each names what was found and what is expected.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Problem {
    #[error("not a washout checkpoint (expected the bytes WASHCKPT at the start)")]
    NotACheckpoint,
    #[error("checkpoint format version {found}, this washout reads version {FORMAT_VERSION}")]
    FormatVersion { found: u32 },
    #[error("written by washout {found}, this is washout {CODE_VERSION}; checkpoints do not carry over between code versions: rerun without --resume")]
    CodeVersion { found: String },
    #[error("truncated: {0}")]
    Truncated(String),
    #[error(
        "checksum mismatch (stored {stored:016x}, computed {computed:016x}): the file is corrupt"
    )]
    Checksum { stored: u64, computed: u64 },
    #[error("of a {found}D run, this case is {expected}D")]
    Dimension { found: u32, expected: u32 },
    #[error("written with --threads {found}, this run has {expected} threads; results are reproducible only for the same count: resume with --threads {found}")]
    Threads { found: u32, expected: u32 },
    #[error("of other inputs (input hash {found:016x}, this case {expected:016x}): the case file or a --set override changed since it was written")]
    OtherCase { found: u64, expected: u64 },
    #[error("not found: run without --resume (and with simulate.checkpoint in the case to write checkpoints)")]
    Missing,
    #[error("lists {0}, which is missing: rerun without --resume")]
    MissingFrame(String),
    #[error("cannot read: {0}")]
    Read(String),
    #[error("malformed payload: {0}")]
    Payload(String),
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("checkpoint {}: {problem}", .path.display())]
pub struct CheckpointError {
    pub path: PathBuf,
    pub problem: Problem,
}

/// The whole file for `header` and `payload`.
pub fn encode(header: &Header, payload: &[u8]) -> Vec<u8> {
    let mut w = Writer::default();
    w.bytes.extend_from_slice(MAGIC);
    w.u32(FORMAT_VERSION);
    w.str(&header.code_version);
    w.u32(header.dimension);
    w.u64(header.input_hash);
    w.u32(header.threads);
    w.u64(payload.len() as u64);
    w.bytes.extend_from_slice(payload);
    let sum = fnv1a(&w.bytes);
    w.u64(sum);
    w.bytes
}

/// Split a file into header and payload, checking magic, versions, length and checksum (in this
/// order); the header is not yet compared with a run (see [`check_header`]).
pub fn decode(bytes: &[u8]) -> Result<(Header, &[u8]), Problem> {
    let mut r = Reader::new(bytes);
    let trunc = Problem::Truncated;
    if r.take(8, "magic").ok() != Some(MAGIC.as_slice()) {
        return Err(Problem::NotACheckpoint);
    }
    let found = r.u32("format version").map_err(trunc)?;
    if found != FORMAT_VERSION {
        return Err(Problem::FormatVersion { found });
    }
    let code_version = r.str("code version").map_err(trunc)?;
    if code_version != CODE_VERSION {
        return Err(Problem::CodeVersion {
            found: code_version,
        });
    }
    let dimension = r.u32("dimension").map_err(trunc)?;
    let input_hash = r.u64("input hash").map_err(trunc)?;
    let threads = r.u32("thread count").map_err(trunc)?;
    let declared = r.u64("payload length").map_err(trunc)?;
    let body = r.position();
    let present = r.remaining().saturating_sub(8) as u64;
    if declared > present || r.remaining() < 8 {
        return Err(Problem::Truncated(format!(
            "the header declares {declared} payload bytes and a checksum, the file holds {present} bytes after the header"
        )));
    }
    let payload = r.take(declared as usize, "payload").map_err(trunc)?;
    let stored = r.u64("checksum").map_err(trunc)?;
    let computed = fnv1a(&bytes[..body + payload.len()]);
    if stored != computed {
        return Err(Problem::Checksum { stored, computed });
    }
    if r.remaining() > 0 {
        return Err(Problem::Payload(format!(
            "{} bytes after the checksum",
            r.remaining()
        )));
    }
    let header = Header {
        code_version,
        dimension,
        input_hash,
        threads,
    };
    Ok((header, payload))
}

/// Whether a checkpoint with header `found` may continue the run described by `expected`.
pub fn check_header(found: &Header, expected: &Header) -> Result<(), Problem> {
    if found.dimension != expected.dimension {
        return Err(Problem::Dimension {
            found: found.dimension,
            expected: expected.dimension,
        });
    }
    if found.threads != expected.threads {
        return Err(Problem::Threads {
            found: found.threads,
            expected: expected.threads,
        });
    }
    if found.input_hash != expected.input_hash {
        return Err(Problem::OtherCase {
            found: found.input_hash,
            expected: expected.input_hash,
        });
    }
    Ok(())
}

/// Write a new checkpoint into `dir`, keeping the previous one until the new one is whole.
pub fn save(dir: &Path, header: &Header, payload: &[u8]) -> Result<(), IoError> {
    let [next, current, prev] = SLOTS.map(|s| dir.join(s));
    write_atomic(&next, &encode(header, payload))?;
    let rename = |from: &Path, to: &Path| {
        std::fs::rename(from, to).map_err(|source| IoError::Rename {
            from: from.to_path_buf(),
            path: to.to_path_buf(),
            source,
        })
    };
    if current.exists() {
        rename(&current, &prev)?;
    }
    rename(&next, &current)
}

/// Read and check the checkpoint at `path` against the run `expected`.
pub fn load(path: &Path, expected: &Header) -> Result<Vec<u8>, CheckpointError> {
    let err = |problem| CheckpointError {
        path: path.to_path_buf(),
        problem,
    };
    let bytes = std::fs::read(path).map_err(|e| err(Problem::Read(e.to_string())))?;
    let (header, payload) = decode(&bytes).map_err(err)?;
    check_header(&header, expected).map_err(err)?;
    Ok(payload.to_vec())
}

/// The slot files present in `dir`, newest first.
pub fn present(dir: &Path) -> Vec<PathBuf> {
    SLOTS
        .iter()
        .map(|s| dir.join(s))
        .filter(|p| p.is_file())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn header() -> Header {
        Header::current(2, 0x1234, 1)
    }

    fn file() -> Vec<u8> {
        encode(&header(), b"payload bytes")
    }

    #[test]
    fn round_trip() {
        let bytes = file();
        let (h, p) = decode(&bytes).unwrap();
        assert_eq!(h, header());
        assert_eq!(p, b"payload bytes");
        check_header(&h, &header()).unwrap();
    }

    #[test]
    fn every_flipped_byte_is_detected() {
        let good = file();
        for i in 0..good.len() {
            let mut bad = good.clone();
            bad[i] ^= 0x10;
            assert!(decode(&bad).is_err(), "flip at byte {i} not detected");
        }
    }

    #[test]
    fn corrupt_truncated_and_other_version_have_their_own_error() {
        let good = file();
        let mut flipped = good.clone();
        let n = flipped.len();
        flipped[n - 12] ^= 1;
        assert!(matches!(decode(&flipped), Err(Problem::Checksum { .. })));
        for cut in [n - 1, n - 9, 40] {
            let e = decode(&good[..cut]).unwrap_err();
            assert!(matches!(e, Problem::Truncated(_)), "cut {cut}: {e}");
        }
        let mut other = header();
        other.code_version = "0.0.9".into();
        let e = decode(&encode(&other, b"x")).unwrap_err();
        assert_eq!(
            e,
            Problem::CodeVersion {
                found: "0.0.9".into()
            }
        );
        assert!(e.to_string().contains("washout 0.0.9, this is washout"));
        let mut other_version = good.clone();
        other_version[8] = (FORMAT_VERSION + 1) as u8;
        assert_eq!(
            decode(&other_version),
            Err(Problem::FormatVersion {
                found: FORMAT_VERSION + 1
            })
        );
        assert_eq!(decode(b"PK\x03\x04"), Err(Problem::NotACheckpoint));
    }

    #[test]
    fn header_of_another_run_is_refused() {
        let h = header();
        let mut e = h.clone();
        e.threads = 2;
        assert!(matches!(check_header(&h, &e), Err(Problem::Threads { .. })));
        let mut e = h.clone();
        e.dimension = 3;
        assert!(matches!(
            check_header(&h, &e),
            Err(Problem::Dimension { .. })
        ));
        let mut e = h.clone();
        e.input_hash = 1;
        assert!(matches!(
            check_header(&h, &e),
            Err(Problem::OtherCase { .. })
        ));
    }

    #[test]
    fn save_keeps_the_previous_checkpoint() {
        let dir = crate::io::test_dir::TestDir::new("ckpt_slots");
        save(dir.path(), &header(), b"one").unwrap();
        save(dir.path(), &header(), b"two").unwrap();
        let got = |slot: &str| load(&dir.path().join(slot), &header()).unwrap();
        assert_eq!(got("checkpoint.bin"), b"two");
        assert_eq!(got("checkpoint.prev.bin"), b"one");
        assert_eq!(
            present(dir.path()),
            ["checkpoint.bin", "checkpoint.prev.bin"].map(|s| dir.path().join(s))
        );
    }
}
