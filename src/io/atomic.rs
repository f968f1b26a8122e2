//! Atomic file replacement: write a temporary file beside the target, fsync it, rename it over
//! the target. A reader sees either the old file or the complete new one, never a torn write.

use std::ffi::OsString;
use std::fs::{self, File};
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

/// Errors of the output module. Each names the file concerned and says what failed, on one line.
#[derive(Debug, thiserror::Error)]
pub enum IoError {
    /// Creating, writing or syncing a file failed.
    #[error("cannot write {}: {source}", .path.display())]
    Write {
        /// The destination file.
        path: PathBuf,
        /// The underlying OS error.
        source: io::Error,
    },
    /// Renaming the finished temporary file over the destination failed.
    #[error("cannot rename {} to {}: {source}", .from.display(), .path.display())]
    Rename {
        /// The temporary file (already removed when this error is returned).
        from: PathBuf,
        /// The destination file.
        path: PathBuf,
        /// The underlying OS error.
        source: io::Error,
    },
    /// Opening or reading a file failed.
    #[error("cannot read {}: {source}", .path.display())]
    Read {
        /// The file being read.
        path: PathBuf,
        /// The underlying OS error.
        source: io::Error,
    },
    /// The data given to a writer is inconsistent or cannot be encoded.
    #[error("cannot encode {}: {message}", .path.display())]
    Encode {
        /// The destination file.
        path: PathBuf,
        /// What is wrong with the data.
        message: String,
    },
    /// A file was read but its contents are not what the reader expects.
    #[error("cannot parse {}: {message}", .path.display())]
    Parse {
        /// The file being read.
        path: PathBuf,
        /// What is wrong, with a line number where one is known.
        message: String,
    },
}

/// Atomically replace `path` with `bytes`. See [`write_atomic_with`].
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), IoError> {
    write_atomic_with(path, |w| w.write_all(bytes))
}

/// Atomically replace `path` with what `fill` writes.
///
/// `fill` writes into a buffered `path.tmp-<pid>` in the same folder; the file is then flushed,
/// fsynced and renamed over `path`, and the folder is fsynced (best effort: some file systems
/// refuse to sync a directory). On any failure, including an error returned by `fill`, the
/// temporary file is removed and a previous `path` is left untouched.
pub fn write_atomic_with<F>(path: &Path, fill: F) -> Result<(), IoError>
where
    F: FnOnce(&mut dyn Write) -> io::Result<()>,
{
    let tmp = temp_path(path);
    let write_err = |source| IoError::Write {
        path: path.to_path_buf(),
        source,
    };
    let file = File::create(&tmp).map_err(write_err)?;
    if let Err(source) = fill_and_sync(file, fill) {
        let _ = fs::remove_file(&tmp);
        return Err(write_err(source));
    }
    if let Err(source) = fs::rename(&tmp, path) {
        let _ = fs::remove_file(&tmp);
        return Err(IoError::Rename {
            from: tmp,
            path: path.to_path_buf(),
            source,
        });
    }
    sync_parent(path);
    Ok(())
}

/// The temporary name used while writing `path`: `path.tmp-<pid>`.
pub fn temp_path(path: &Path) -> PathBuf {
    let mut name = OsString::from(path.as_os_str());
    name.push(format!(".tmp-{}", std::process::id()));
    PathBuf::from(name)
}

fn fill_and_sync<F>(file: File, fill: F) -> io::Result<()>
where
    F: FnOnce(&mut dyn Write) -> io::Result<()>,
{
    let mut w = BufWriter::new(file);
    fill(&mut w)?;
    let file = w.into_inner().map_err(|e| e.into_error())?;
    file.sync_all()
}

fn sync_parent(path: &Path) {
    let parent = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    if let Ok(dir) = File::open(parent) {
        let _ = dir.sync_all();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::test_dir::TestDir;

    fn leftovers(dir: &Path) -> Vec<String> {
        fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .filter(|n| n.contains(".tmp-"))
            .collect()
    }

    #[test]
    fn replaces_existing_file() {
        let dir = TestDir::new("atomic_ok");
        let p = dir.path().join("a.txt");
        write_atomic(&p, b"old").unwrap();
        write_atomic(&p, b"new contents").unwrap();
        assert_eq!(fs::read(&p).unwrap(), b"new contents");
        assert!(leftovers(dir.path()).is_empty());
    }

    #[test]
    fn parent_is_a_regular_file() {
        let dir = TestDir::new("atomic_notdir");
        let blocker = dir.path().join("blocker");
        write_atomic(&blocker, b"keep").unwrap();
        let p = blocker.join("x.vtu");
        let err = write_atomic(&p, b"data").unwrap_err();
        let msg = err.to_string();
        assert!(
            msg.starts_with(&format!("cannot write {}: ", p.display())),
            "{msg}"
        );
        assert!(!msg.contains('\n'));
        assert_eq!(fs::read(&blocker).unwrap(), b"keep");
        assert!(leftovers(dir.path()).is_empty());
    }

    #[test]
    fn failing_writer_keeps_old_file() {
        let dir = TestDir::new("atomic_fill_err");
        let p = dir.path().join("fluid_000003.vtu");
        write_atomic(&p, b"previous").unwrap();
        let err = write_atomic_with(&p, |w| {
            w.write_all(b"partial")?;
            Err(io::Error::from_raw_os_error(28))
        })
        .unwrap_err();
        assert_eq!(
            err.to_string(),
            format!(
                "cannot write {}: No space left on device (os error 28)",
                p.display()
            )
        );
        assert_eq!(fs::read(&p).unwrap(), b"previous");
        assert!(leftovers(dir.path()).is_empty());
    }

    #[test]
    fn failing_rename_keeps_old_target_and_removes_temp() {
        let dir = TestDir::new("atomic_rename_err");
        let p = dir.path().join("occupied");
        fs::create_dir(&p).unwrap();
        fs::write(p.join("inside"), b"x").unwrap();
        let err = write_atomic(&p, b"data").unwrap_err();
        assert!(matches!(err, IoError::Rename { .. }), "{err}");
        assert_eq!(fs::read(p.join("inside")).unwrap(), b"x");
        assert!(leftovers(dir.path()).is_empty());
    }

    #[test]
    fn unwritable_proc_path() {
        let p = Path::new("/proc/washout-io-test/x.csv");
        let err = write_atomic(p, b"data").unwrap_err();
        assert!(matches!(err, IoError::Write { .. }), "{err}");
        assert!(!temp_path(p).exists());
    }
}
